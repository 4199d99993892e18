//! The support polygon: the convex hull of the loaded soles' contact rectangles on the floor,
//! and footsteps (planned or taken foot placements, which the walking controller will fill).

use nalgebra::{Isometry3, Point3, Vector3};
use serde_json::{Value, json};

use super::quant::{mm, quat};
use super::scene::{LinkShape, Shape};

/// A foot that carries more than this vertical force, N, is part of the support (10 N is 2 % of
/// the robot's weight: a foot just touching down or lifting off is not support yet).
pub const LOADED_FOOT_N: f64 = 10.0;

/// One foot placement of a walk, drawn as the sole's rectangle on the floor.
#[derive(Clone, Debug, PartialEq)]
pub struct Footstep {
    /// 0 left, 1 right.
    pub side: usize,
    /// Sim time the walk that holds this step was planned, s (the step shows from then on).
    pub planned_s: f64,
    /// Sim time the foot landed there, s; `None` if it never did (the walk was cut short).
    pub time_s: Option<f64>,
    /// The sole frame's world pose at landing.
    pub pose: Isometry3<f64>,
    /// The sole rectangle's length and width, m.
    pub size_m: [f64; 2],
}

impl Footstep {
    /// `{side: "left"|"right", planned_s, t_s, xyz_mm, quat, size_mm}` (`t_s` is the landing
    /// time, `null` if the foot never landed): the replay's `footsteps` entries.
    pub fn to_json(&self) -> Value {
        let t = self.pose.translation.vector;
        let ms = |s: f64| (s * 1000.0).round() / 1000.0;
        json!({
            "side": if self.side == 0 { "left" } else { "right" },
            "planned_s": ms(self.planned_s),
            "t_s": self.time_s.map(ms),
            "xyz_mm": [mm(t.x), mm(t.y), mm(t.z)],
            "quat": quat(&self.pose.rotation),
            "size_mm": [mm(self.size_m[0]), mm(self.size_m[1])],
        })
    }
}

/// The floor corners (x, y, m) of a sole box at `link` pose: its bottom face.
fn sole_corners(link: &Isometry3<f64>, sole: &LinkShape) -> Vec<[f64; 2]> {
    let Shape::Box(size) = sole.shape else {
        return Vec::new();
    };
    let pose = link * sole.origin;
    let mut out = Vec::new();
    for (sx, sy) in [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)] {
        let p = pose * Point3::from(size.component_mul(&Vector3::new(sx, sy, -0.5)));
        out.push([p.x, p.y]);
    }
    out
}

/// Convex hull (counter-clockwise, no repeated end point) of `pts`, by the monotone chain.
pub fn convex_hull(mut pts: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    pts.retain(|p| p[0].is_finite() && p[1].is_finite());
    pts.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<[f64; 2]> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let it: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in it {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

/// The support polygon in integer mm, `[x0, y0, x1, y1, ...]`: the hull of the loaded soles
/// (`foot_force_n` is the floor's force on each foot, `[left, right]`).
pub fn support_polygon_mm(
    soles: &[Option<LinkShape>; 2],
    sole_pose: [Option<Isometry3<f64>>; 2],
    foot_force_n: [Vector3<f64>; 2],
) -> Vec<i64> {
    let mut pts = Vec::new();
    for side in 0..2 {
        if let (Some(s), Some(p)) = (&soles[side], &sole_pose[side])
            && foot_force_n[side].z > LOADED_FOOT_N
        {
            pts.extend(sole_corners(p, s));
        }
    }
    convex_hull(pts)
        .iter()
        .flat_map(|p| [mm(p[0]), mm(p[1])])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hull_of_two_feet_is_their_outer_rectangle() {
        let h = convex_hull(vec![
            [0.0, 0.0],
            [1.0, 0.0],
            [1.0, 1.0],
            [0.0, 1.0],
            [0.5, 0.5],
            [0.5, 0.5],
        ]);
        assert_eq!(h.len(), 4);
        let sole = LinkShape {
            origin: Isometry3::translation(0.0, 0.0, 0.02),
            shape: Shape::Box(Vector3::new(0.2, 0.1, 0.04)),
        };
        let soles = [Some(sole.clone()), Some(sole)];
        let poses = [
            Some(Isometry3::translation(0.0, 0.1, 0.0)),
            Some(Isometry3::translation(0.0, -0.1, 0.0)),
        ];
        let up = Vector3::new(0.0, 0.0, 300.0);
        let both = support_polygon_mm(&soles, poses, [up, up]);
        assert_eq!(both.len(), 8);
        assert!(both.chunks(2).any(|p| p == [100, 150]));
        let left = support_polygon_mm(&soles, poses, [up, Vector3::zeros()]);
        assert!(left.chunks(2).all(|p| p[1] >= 50));
        assert!(support_polygon_mm(&soles, poses, [Vector3::zeros(); 2]).is_empty());
        let f = Footstep {
            side: 1,
            planned_s: 0.5,
            time_s: Some(1.23456),
            pose: Isometry3::identity(),
            size_m: [0.23, 0.131],
        };
        assert_eq!(f.to_json()["side"], "right");
        assert_eq!(f.to_json()["size_mm"], json!([230, 131]));
        assert_eq!(f.to_json()["t_s"], json!(1.235));
    }
}
