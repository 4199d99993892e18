//! Ground-truth measures of a walk (tests, examples, benches; never the controller): the
//! smallest ZMP margin inside the stance sole in single support, the largest slide of a foot
//! while it supports, and falls.
//!
//! The ZMP is the simulator's, from the floor contact forces; a foot supports while the floor
//! pushes it up with more than [`SUPPORT_LOAD_N`]. Margins are taken against two soles, both
//! from `../shared/hrp2/FACTS.md`, in the sole frame (x forward, y left; left foot, mirrored
//! for the right): the conservative support polygon, x in [−0.08, 0.11] m and y in
//! [−0.045, 0.07] m, and the whole sole, x in [−0.100, 0.130] m, y in [−0.056, 0.075] m.

use haul_sim::World;
use nalgebra::{Isometry3, Point3, Vector2};

/// A foot carrying more than this, N, supports (the sole sensor's bias is up to 5 N).
pub const SUPPORT_LOAD_N: f64 = 50.0;

/// A sole rectangle in the left foot's sole frame, m: (x min, x max, y min, y max).
type Rect = (f64, f64, f64, f64);

/// FACTS.md's conservative support polygon of a foot.
pub const CONSERVATIVE_SOLE: Rect = (-0.08, 0.11, -0.045, 0.07);
/// FACTS.md's whole sole.
pub const WHOLE_SOLE: Rect = (-0.100, 0.130, -0.056, 0.075);

/// Signed distance of `p` (world floor) inside `rect` of `foot` (`left` for the left foot;
/// the right foot's rectangle is mirrored), m: negative outside.
pub fn margin_m(rect: Rect, foot: &Isometry3<f64>, left: bool, p: &Vector2<f64>) -> f64 {
    let l = foot.inverse_transform_point(&Point3::new(p.x, p.y, foot.translation.z));
    let (x0, x1, y0, y1) = rect;
    let (y0, y1) = if left { (y0, y1) } else { (-y1, -y0) };
    (l.x - x0).min(x1 - l.x).min(l.y - y0).min(y1 - l.y)
}

/// Accumulates the measures over a walk, one [`WalkMeter::observe`] per control period.
#[derive(Clone, Debug)]
pub struct WalkMeter {
    /// Smallest margin of the ZMP inside the conservative polygon of the stance foot in single
    /// support, m (`+inf` if there was no single support).
    pub min_margin_conservative_m: f64,
    /// The same inside the whole sole, m.
    pub min_margin_sole_m: f64,
    /// Largest horizontal slide of a foot since it began to support, m.
    pub max_slide_m: f64,
    /// Whether the robot fell (the simulator's rule).
    pub fell: bool,
    /// Where the conservative margin was smallest: sim time, s, and the ZMP in the stance sole's
    /// frame (x forward, y left, m; mirrored for the right foot).
    pub worst: Option<(f64, Vector2<f64>)>,
    anchor: [Option<Vector2<f64>>; 2],
}

impl Default for WalkMeter {
    fn default() -> Self {
        WalkMeter {
            min_margin_conservative_m: f64::INFINITY,
            min_margin_sole_m: f64::INFINITY,
            max_slide_m: 0.0,
            fell: false,
            worst: None,
            anchor: [None, None],
        }
    }
}

impl WalkMeter {
    /// Takes one sample of `world`'s ground truth.
    pub fn observe(&mut self, world: &World) {
        let gt = world.ground_truth();
        self.fell |= gt.fell;
        let (Some(l), Some(r)) = (world.frame_pose("LLEG_FT"), world.frame_pose("RLEG_FT")) else {
            return;
        };
        let feet = [l, r];
        let loaded = [0, 1].map(|i| gt.foot_force_n[i].z > SUPPORT_LOAD_N);
        for i in 0..2 {
            let p = feet[i].translation.vector.xy();
            match (loaded[i], self.anchor[i]) {
                (true, None) => self.anchor[i] = Some(p),
                (true, Some(a)) => self.max_slide_m = self.max_slide_m.max((p - a).norm()),
                (false, _) => self.anchor[i] = None,
            }
        }
        if loaded[0] != loaded[1]
            && let Some(z) = gt.zmp_m
        {
            let i = if loaded[0] { 0 } else { 1 };
            let z = z.xy();
            let c = margin_m(CONSERVATIVE_SOLE, &feet[i], i == 0, &z);
            let w = margin_m(WHOLE_SOLE, &feet[i], i == 0, &z);
            if c < self.min_margin_conservative_m {
                let l =
                    feet[i].inverse_transform_point(&Point3::new(z.x, z.y, feet[i].translation.z));
                let y = if i == 0 { l.y } else { -l.y };
                self.worst = Some((gt.time_s, Vector2::new(l.x, y)));
            }
            self.min_margin_conservative_m = self.min_margin_conservative_m.min(c);
            self.min_margin_sole_m = self.min_margin_sole_m.min(w);
        }
    }
}
