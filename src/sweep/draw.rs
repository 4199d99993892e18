//! The objects of a sweep: random boxes (or a mass × friction grid at one shape), each with
//! everything the simulator needs, written as an object file the way `objects/` holds them.
//!
//! Every box stands square to the robot with its near face [`NEAR_FACE_X_M`] ahead of the
//! ankles (the probing stance of the catalog) and one grasp pair on its side faces
//! [`GRASP_BEHIND_FACE_M`] behind the near face, at the drawn grasp height.

use haul_sim::Rng;

/// Distance of every object's near face ahead of the ankles, m (as the catalog's).
pub const NEAR_FACE_X_M: f64 = 0.28;
/// Grasp points sit this far behind the near face, on the side faces, m (as the catalog's).
pub const GRASP_BEHIND_FACE_M: f64 = 0.06;
/// Floor friction at or below which a drawn object stands on casters (the catalog's casters
/// are 0.04-0.05).
pub const CASTER_FRICTION_MAX: f64 = 0.07;

/// One drawn object: shape, grasp height and the physics only the simulator reads.
#[derive(Clone, Debug, PartialEq)]
pub struct DrawnObject {
    /// Index in the sweep (0-based), also its file name.
    pub index: usize,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Floor friction coefficient (rolling resistance on casters).
    pub friction: f64,
    /// Whether it stands on casters (friction at most [`CASTER_FRICTION_MAX`]).
    pub casters: bool,
    /// Box size along x (depth, away from the robot), m.
    pub depth_m: f64,
    /// Box size along y, m.
    pub width_m: f64,
    /// Box height, m.
    pub height_m: f64,
    /// Centre-of-mass offset from the box centre, object frame (x ahead, y left, z up), m.
    pub com_offset_m: [f64; 3],
    /// Height of the grasp pair above the floor, m.
    pub grasp_height_m: f64,
}

/// The ranges of the random draw (issue 12).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrawRanges {
    /// Mass, kg, drawn log-uniformly (so light, liftable objects are not rare).
    pub mass_kg: (f64, f64),
    /// Floor friction, uniform; a fifth of the objects stand on casters instead, with friction
    /// uniform in `(min, CASTER_FRICTION_MAX)`.
    pub friction: (f64, f64),
    /// Depth, m.
    pub depth_m: (f64, f64),
    /// Width, m.
    pub width_m: (f64, f64),
    /// Height, m.
    pub height_m: (f64, f64),
    /// CoM offset bounds as fractions of depth, width and height (± each).
    pub com_fraction: [f64; 3],
    /// Grasp height, m (capped 5 cm under the top).
    pub grasp_height_m: (f64, f64),
}

impl Default for DrawRanges {
    fn default() -> Self {
        DrawRanges {
            mass_kg: (1.0, 40.0),
            friction: (0.02, 0.9),
            depth_m: (0.25, 0.65),
            width_m: (0.25, 0.42),
            height_m: (0.7, 1.9),
            com_fraction: [0.2, 0.1, 0.2],
            grasp_height_m: (0.65, 1.0),
        }
    }
}

fn between(rng: &mut Rng, (lo, hi): (f64, f64)) -> f64 {
    lo + (hi - lo) * rng.uniform()
}

/// Object `index` of the random sweep with seed `seed`: a function of both alone, so a shard
/// draws the same objects as the whole sweep.
pub fn draw_random(seed: u64, index: usize, r: &DrawRanges) -> DrawnObject {
    let mut rng = Rng::new(seed.wrapping_mul(0x2545_F491_4F6C_DD1D) ^ (index as u64));
    let mass_kg = (between(&mut rng, (r.mass_kg.0.ln(), r.mass_kg.1.ln()))).exp();
    let casters = rng.uniform() < 0.2;
    let friction = if casters {
        between(&mut rng, (r.friction.0, CASTER_FRICTION_MAX))
    } else {
        between(&mut rng, (CASTER_FRICTION_MAX, r.friction.1))
    };
    let depth_m = between(&mut rng, r.depth_m);
    let width_m = between(&mut rng, r.width_m);
    let height_m = between(&mut rng, r.height_m);
    let size = [depth_m, width_m, height_m];
    let mut com_offset_m = [0.0; 3];
    for k in 0..3 {
        let b = r.com_fraction[k] * size[k];
        com_offset_m[k] = between(&mut rng, (-b, b));
    }
    let top = (height_m - 0.05).min(r.grasp_height_m.1);
    let grasp_height_m = between(&mut rng, (r.grasp_height_m.0, top.max(r.grasp_height_m.0)));
    DrawnObject {
        index,
        mass_kg,
        friction,
        casters: friction <= CASTER_FRICTION_MAX,
        depth_m,
        width_m,
        height_m,
        com_offset_m,
        grasp_height_m,
    }
}

/// The grid mode: `masses` × `frictions` at one shape (0.45 × 0.35 × 0.9 m, CoM centred, grasp
/// at 0.75 m), in mass-major order.
pub fn grid(masses: &[f64], frictions: &[f64]) -> Vec<DrawnObject> {
    let mut out = Vec::new();
    for &mass_kg in masses {
        for &friction in frictions {
            out.push(DrawnObject {
                index: out.len(),
                mass_kg,
                friction,
                casters: friction <= CASTER_FRICTION_MAX,
                depth_m: 0.45,
                width_m: 0.35,
                height_m: 0.9,
                com_offset_m: [0.0; 3],
                grasp_height_m: 0.75,
            });
        }
    }
    out
}

/// `n` values from `lo` to `hi`, evenly (`n` ≥ 2) or just `lo`.
pub fn linspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    match n {
        0 => vec![],
        1 => vec![lo],
        _ => (0..n)
            .map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64)
            .collect(),
    }
}

impl DrawnObject {
    /// Its file name stem, `obj_00042`.
    pub fn name(&self) -> String {
        format!("obj_{:05}", self.index)
    }

    /// The x of the object's frame origin in the world, m (its footprint's centre; y is 0).
    pub fn origin_x_m(&self) -> f64 {
        NEAR_FACE_X_M + self.depth_m / 2.0
    }

    /// The object file (the catalog's format: a `kinematic:` part the robot may know, a
    /// `physical:` part only the simulator reads).
    pub fn to_yaml(&self, expected: &str) -> String {
        let x = self.origin_x_m();
        let gx = -self.depth_m / 2.0 + GRASP_BEHIND_FACE_M;
        let w2 = self.width_m / 2.0;
        let [cx, cy, cz] = self.com_offset_m;
        format!(
            "# Drawn by `sweep` (issue 12); statics in the sweep's CSV.\n\
             name: {name}\n\
             description: \"random box {index}\"\n\
             expected_strategy: {expected}\n\
             kinematic:\n\
             \x20 pose: {{ xyz: [{x:.4}, 0.0, 0.0], rpy: [0, 0, 0] }}\n\
             \x20 boxes:\n\
             \x20   - {{ size: [{d:.4}, {w:.4}, {h:.4}], center: [0, 0, {hc:.4}] }}\n\
             \x20 grasp_points:\n\
             \x20   - {{ name: g, left: [{gx:.4}, {w2:.4}, {gh:.4}], right: [{gx:.4}, {mw2:.4}, {gh:.4}] }}\n\
             physical:\n\
             \x20 mass_kg: {m:.4}\n\
             \x20 com_offset_m: [{cx:.4}, {cy:.4}, {cz:.4}]\n\
             \x20 floor_friction: {mu:.4}\n\
             \x20 casters: {casters}\n",
            name = self.name(),
            index = self.index,
            d = self.depth_m,
            w = self.width_m,
            h = self.height_m,
            hc = self.height_m / 2.0,
            gh = self.grasp_height_m,
            mw2 = -w2,
            m = self.mass_kg,
            mu = self.friction,
            casters = self.casters,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_draw_depends_on_seed_and_index_alone_and_stays_in_range() {
        let r = DrawRanges::default();
        for i in 0..200 {
            let a = draw_random(7, i, &r);
            assert_eq!(a, draw_random(7, i, &r));
            assert!((1.0..=40.0).contains(&a.mass_kg));
            assert!((0.02..=0.9).contains(&a.friction));
            assert!((0.25..=0.65).contains(&a.depth_m));
            assert!(a.com_offset_m[0].abs() <= 0.2 * a.depth_m);
            assert!(a.com_offset_m[1].abs() <= 0.1 * a.width_m);
            assert!(a.grasp_height_m >= 0.65 && a.grasp_height_m <= 1.0);
            assert!(a.grasp_height_m <= a.height_m - 0.05 + 1e-12 || a.height_m < 0.70 + 1e-12);
        }
        assert_ne!(draw_random(7, 3, &r), draw_random(8, 3, &r));
    }
}
