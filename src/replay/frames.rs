//! [`Recorder`]: the simulator's ground-truth poses and the controller's signals, sampled at
//! [`SAMPLE_PERIOD_S`] and quantised (see [`super::quant`]) for the replay's 3-D view and plots.
//!
//! The frame groups (`frames.groups` in the file; each `{stride, delta}`, delta-coded):
//!
//! | group | stride | per frame |
//! |---|---|---|
//! | `t_ms` | 1 | sim time, ms |
//! | `links` | 7 per drawn link | world pose of each `scene.links[i]`: x, y, z mm, then `quat` |
//! | `object` | 7 | the object frame's world pose (sim ground truth) |
//! | `hands` | 18 | per hand (left, right): grasp-frame position mm, measured force, target force (0.1 N, world frame, the object's force on the hand) |
//! | `balance` | 8 | measured ZMP x, y mm, 1 if there is a measured ZMP, ZMP reference x, y mm, CoM x, y, z mm (controller estimates) |
//! | `probe` | 2 | x_h (mean hand x) mm and θ_h (mean hand pitch) in 1e-4 rad, as the probes see them |
//! | `holding` | 2 | 1 while the left / right gripper holds |

use haul_behaviors::control::controller::ControllerState;
use haul_behaviors::control::gait::WalkPlan;
use haul_behaviors::leaves::SignalSample;
use haul_sim::GroundTruth;
use nalgebra::Isometry3;
use serde_json::{Value, json};

use super::quant::{Channels, dn, e4, mm, quat};
use super::scene::{RobotScene, SOLE_LINKS};
use super::support::{Footstep, support_polygon_mm};

/// Frame spacing, s (50 Hz: smooth enough to watch; a 40 s mission is under 2 MB with the page).
pub const SAMPLE_PERIOD_S: f64 = 0.02;

/// Records replay frames while the simulation runs.
#[derive(Clone, Debug)]
pub struct Recorder {
    scene: RobotScene,
    object: Value,
    next_s: f64,
    t_ms: Channels,
    links: Channels,
    object_pose: Channels,
    hands: Channels,
    balance: Channels,
    probe: Channels,
    holding: Channels,
    /// `(first frame, polygon mm)`, one entry each time the polygon changes.
    support: Vec<(usize, Vec<i64>)>,
    footsteps: Vec<Footstep>,
    /// The walk being followed: its start time, the index of its first step in `footsteps`,
    /// and how many of its steps have landed.
    walk: Option<(f64, usize, usize)>,
}

fn pose7(p: Option<Isometry3<f64>>) -> [i64; 7] {
    let p = p.unwrap_or_else(Isometry3::identity);
    let t = p.translation.vector;
    let q = quat(&p.rotation);
    [mm(t.x), mm(t.y), mm(t.z), q[0], q[1], q[2], q[3]]
}

impl Recorder {
    /// A recorder for the robot `scene` and the object (JSON of [`super::scene::object_json`],
    /// `null` for none).
    pub fn new(scene: RobotScene, object: Value) -> Self {
        let n = scene.links.len();
        Recorder {
            scene,
            object,
            next_s: 0.0,
            t_ms: Channels::new(1),
            links: Channels::new(7 * n),
            object_pose: Channels::new(7),
            hands: Channels::new(18),
            balance: Channels::new(8),
            probe: Channels::new(2),
            holding: Channels::new(2),
            support: Vec::new(),
            footsteps: Vec::new(),
            walk: None,
        }
    }

    /// Frames recorded so far.
    pub fn frames(&self) -> usize {
        self.t_ms.frames()
    }

    /// Adds a footstep.
    pub fn add_footstep(&mut self, f: Footstep) {
        self.footsteps.push(f);
    }

    /// Follows the controller's walk: a new plan adds its footsteps, each marked landed in the
    /// period its swing ends.
    fn follow_walk(&mut self, t: f64, plan: &WalkPlan) {
        let start = plan.start_s();
        if self.walk.is_none_or(|w| (w.0 - start).abs() > 1e-9) {
            let size = match self.scene.soles[0].as_ref().map(|s| &s.shape) {
                Some(super::scene::Shape::Box(b)) => [b.x, b.y],
                _ => [0.23, 0.131],
            };
            self.walk = Some((start, self.footsteps.len(), 0));
            for f in plan.footsteps() {
                self.footsteps.push(Footstep {
                    side: f.side.index(),
                    planned_s: t,
                    time_s: None,
                    pose: f.pose,
                    size_m: size,
                });
            }
        }
        if let Some((s, first, landed)) = self.walk {
            let n = plan.steps_done(t).min(plan.footsteps().len());
            for k in landed..n {
                if let Some(f) = self.footsteps.get_mut(first + k) {
                    f.time_s = Some(t);
                }
            }
            self.walk = Some((s, first, n.max(landed)));
        }
    }

    /// Called every control period: follows the walk `plan` (footsteps), and records a frame
    /// if [`SAMPLE_PERIOD_S`] has passed since the last one. `signal` is the mission record's
    /// last sample (x_h and θ_h).
    pub fn observe(
        &mut self,
        world: &haul_sim::World,
        truth: &GroundTruth,
        state: &ControllerState,
        signal: Option<&SignalSample>,
        plan: Option<&WalkPlan>,
    ) {
        let t = truth.time_s;
        if let Some(p) = plan
            && t.is_finite()
        {
            self.follow_walk(t, p);
        }
        if !t.is_finite() || t < self.next_s - 1e-9 {
            return;
        }
        self.next_s = (t / SAMPLE_PERIOD_S + 1e-6).floor() * SAMPLE_PERIOD_S + SAMPLE_PERIOD_S;
        self.t_ms.push(&[(t * 1000.0).round() as i64]);
        let mut links = Vec::with_capacity(7 * self.scene.links.len());
        for l in &self.scene.links {
            links.extend(pose7(world.frame_pose(&l.name)));
        }
        self.links.push(&links);
        self.object_pose
            .push(&pose7(truth.object.as_ref().map(|o| o.pose)));
        let mut hands = Vec::with_capacity(18);
        for side in 0..2 {
            let p = state.hand_pose[side].translation.vector;
            let f = state.hand_wrench[side].force;
            let g = state.target_wrench[side].force;
            hands.extend([mm(p.x), mm(p.y), mm(p.z)]);
            hands.extend([dn(f.x), dn(f.y), dn(f.z), dn(g.x), dn(g.y), dn(g.z)]);
        }
        self.hands.push(&hands);
        let zmp = state.zmp_m;
        let c = state.com_m;
        self.balance.push(&[
            zmp.map_or(0, |z| mm(z.x)),
            zmp.map_or(0, |z| mm(z.y)),
            i64::from(zmp.is_some()),
            mm(state.zmp_ref_m.x),
            mm(state.zmp_ref_m.y),
            mm(c.x),
            mm(c.y),
            mm(c.z),
        ]);
        self.probe.push(&[
            signal.map_or(0, |s| mm(s.hands_x_m)),
            signal.map_or(0, |s| e4(s.hands_pitch_rad)),
        ]);
        self.holding
            .push(&[i64::from(state.holding[0]), i64::from(state.holding[1])]);
        let poly = support_polygon_mm(
            &self.scene.soles,
            SOLE_LINKS.map(|n| world.frame_pose(n)),
            truth.foot_force_n,
        );
        if self.support.last().is_none_or(|(_, p)| *p != poly) {
            self.support.push((self.frames() - 1, poly));
        }
    }

    /// The replay's `scene`, `frames`, `support` and `footsteps` fields.
    pub fn to_json(&self) -> Value {
        let sole = |s: &Option<super::scene::LinkShape>| {
            s.as_ref().map_or(Value::Null, super::scene::shape_json)
        };
        json!({
            "scene": {
                "links": self.scene.links_json(),
                "soles": [sole(&self.scene.soles[0]), sole(&self.scene.soles[1])],
                "sole_links": SOLE_LINKS,
                "object": self.object,
            },
            "frames": {
                "count": self.frames(),
                "period_s": SAMPLE_PERIOD_S,
                "units": {"length": "mm", "quat": 1e-4, "force": "0.1 N", "angle": 1e-4},
                "groups": {
                    "t_ms": self.t_ms.to_json(),
                    "links": self.links.to_json(),
                    "object": self.object_pose.to_json(),
                    "hands": self.hands.to_json(),
                    "balance": self.balance.to_json(),
                    "probe": self.probe.to_json(),
                    "holding": self.holding.to_json(),
                },
            },
            "support": self.support.iter().map(|(f, p)| json!({"frame": f, "poly_mm": p})).collect::<Vec<_>>(),
            "footsteps": self.footsteps.iter().map(Footstep::to_json).collect::<Vec<_>>(),
        })
    }
}
