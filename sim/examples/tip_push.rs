//! The simulator's statics of tipping, without a robot: an object alone on the floor pushed
//! along +x at a point of its near face (by default its first grasp pair's height and depth)
//! by a force ramping at RATE N/s from t = 1 s; prints every 50 ms the push, the object
//! frame's drift, its forward pitch and the floor's normal and friction forces. Compare the
//! push at which the pitch takes off with `m g c / h` (c the centre of mass's distance behind
//! the far bottom edge, h the push height): issue 12 used it to tell a simulator creep from a
//! probe that misreads a tilt (the box tipped at the statics' 37.5 N, no creep before it).
//!
//! `cargo run --release -p haul-sim --example tip_push -- OBJECT.yaml [RATE_N_S [X_M Z_M]]`
use haul_sim::{Disturbance, GripCommand, JointTargets, ObjectSource, World, WorldConfig};
use nalgebra::Vector3;

fn arg(a: &[String], i: usize, default: f64) -> f64 {
    a.get(i).map_or(default, |s| {
        s.parse().unwrap_or_else(|_| {
            eprintln!("tip_push: argument {i} `{s}` is not a number");
            std::process::exit(2)
        })
    })
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let Some(path) = a.get(1) else {
        eprintln!("usage: tip_push OBJECT.yaml [RATE_N_S [X_M Z_M]]");
        std::process::exit(2)
    };
    let spec =
        haul_sim::objects::load_object_file(std::path::Path::new(path)).unwrap_or_else(|e| {
            eprintln!("tip_push: {e}");
            std::process::exit(2)
        });
    let rate = arg(&a, 2, 8.0);
    let g = &spec.kinematic.grasp_points[0];
    let px = arg(&a, 3, g.left_m[0]);
    let pz = arg(&a, 4, g.left_m[2]);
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
