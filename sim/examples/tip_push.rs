//! Diagnostic: a box alone on the floor pushed along +x at a point of its near face with a
//! slowly ramping force; prints the object's origin drift, pitch and floor reaction.
//! `cargo run --release -p haul-sim --example tip_push -- OBJECT.yaml [RATE_N_S] [X Z]`
use haul_sim::{Disturbance, GripCommand, JointTargets, ObjectSource, World, WorldConfig};
use nalgebra::Vector3;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let spec = haul_sim::objects::load_object_file(std::path::Path::new(&a[1])).expect("object");
    let rate: f64 = a.get(2).map_or(8.0, |s| s.parse().unwrap());
    let g = &spec.kinematic.grasp_points[0];
    let px: f64 = a.get(3).map_or(g.left_m[0], |s| s.parse().unwrap());
    let pz: f64 = a.get(4).map_or(g.left_m[2], |s| s.parse().unwrap());
    let mut cfg = WorldConfig::objects_only();
    cfg.object = Some(ObjectSource::Spec(Box::new(spec)));
    let mut w = World::new(cfg).expect("world");
    let seg = 0.01;
    for k in 0..(8.0 / seg) as usize {
        let t = k as f64 * seg;
        w.add_disturbance(Disturbance::ObjectForce {
            start_s: 1.0 + t,
            duration_s: seg,
            force_n: Vector3::new(rate * t, 0.0, 0.0),
            point_object_m: Vector3::new(px, 0.0, pz),
        })
        .unwrap();
    }
    let o0 = w.ground_truth().object.unwrap().pose.translation.vector;
    let mut k = 0;
    while w.time_s() < 9.0 {
        w.step(&JointTargets {
            q_rad: vec![],
            grip: [GripCommand::Keep; 2],
        })
        .unwrap();
        k += 1;
        if k % 50 == 0 {
            let o = w.ground_truth().object.unwrap();
            let up = o.pose.rotation * Vector3::z();
            let d = o.pose.translation.vector - o0;
            println!(
                "t {:.2} F {:6.2} dx {:+.5} dz {:+.5} pitch {:+.5} N {:7.2} f {:+7.2} low {:+.5}",
                w.time_s(),
                (rate * (w.time_s() - 1.0)).max(0.0),
                d.x,
                d.z,
                up.x.atan2(up.z),
                o.floor.normal_force_n,
                o.floor.friction_force_n.x,
                o.lowest_corner_z_m
            );
        }
    }
}
