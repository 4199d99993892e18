//! A small numerical inverse kinematics for placing a hand: used to start a run with the object
//! already in the hands (`WorldConfig::hold_object_at_start`) and by tests. Damped least squares
//! on a finite-difference Jacobian; the task is the grasp-frame position plus the palm normal
//! (the frame's y axis) kept along the world y axis, so the palms face each other.

use nalgebra::{DMatrix, DVector, Isometry3, Vector3};

use crate::error::SimError;
use crate::objects::GraspPair;

use super::model::{FrameSpec, RobotModel};

/// Both arms reach the grasp pair `pair` with its midpoint at `hold_m` (world): each hand's
/// `grasp_frame` (left, right) goes to `hold_m + pair.point(side) - midpoint`, palms along the
/// world y axis, moving only that arm's joints (from its limb root). Returns the new joint vector
/// (the other joints as in `q0`), or an error if a hand cannot reach.
pub fn reach_pair(
    model: &RobotModel,
    base: &Isometry3<f64>,
    q0: &[f64],
    grasp_frame: &[FrameSpec; 2],
    pair: &GraspPair,
    hold_m: &Vector3<f64>,
) -> Result<Vec<f64>, SimError> {
    let mid = (pair.left_m + pair.right_m) / 2.0;
    let roots = crate::robot::build::limb_roots(model);
    let mut q = q0.to_vec();
    for (side, grasp) in grasp_frame.iter().enumerate() {
        let chain = chain_to(model, grasp.link);
        let start = chain.iter().position(|j| roots[*j]).unwrap_or(0);
        let target = hold_m + pair.point(side) - mid;
        q = reach(
            model,
            base,
            &q,
            &chain[start..],
            grasp,
            &target,
            &Vector3::y(),
        )?;
    }
    Ok(q)
}

/// Joints from the root to `link`, in root-to-tip order.
pub fn chain_to(model: &RobotModel, link: usize) -> Vec<usize> {
    let mut out = Vec::new();
    let mut l = link;
    while let Some(j) = model.links[l].parent_joint {
        out.push(j);
        l = model.joints[j].parent;
    }
    out.reverse();
    out
}

fn task(model: &RobotModel, base: &Isometry3<f64>, q: &[f64], frame: &FrameSpec) -> Vector3<f64> {
    let poses = model.forward_kinematics(base, q);
    (poses[frame.link] * frame.origin).translation.vector
}

fn palm_axis(
    model: &RobotModel,
    base: &Isometry3<f64>,
    q: &[f64],
    frame: &FrameSpec,
) -> Vector3<f64> {
    let poses = model.forward_kinematics(base, q);
    (poses[frame.link] * frame.origin).rotation * Vector3::y()
}

/// Moves the joints in `joints` so that `frame` reaches `target_m` (world), with its y axis along
/// `palm_dir` (world) when the arm allows it. Returns the new joint vector, or an error if the target stays farther than
/// 1 mm away after the iterations (out of reach).
pub fn reach(
    model: &RobotModel,
    base: &Isometry3<f64>,
    q0: &[f64],
    joints: &[usize],
    frame: &FrameSpec,
    target_m: &Vector3<f64>,
    palm_dir: &Vector3<f64>,
) -> Result<Vec<f64>, SimError> {
    // Position first, then position and palm direction from there. The 6-DoF arm has no wrist
    // roll, so the palm direction is not always reachable together with the point: the second
    // stage is kept only if it still reaches the point.
    let q1 = solve(model, base, q0, joints, frame, target_m, &Vector3::zeros());
    let mut best = q1.clone();
    let mut best_rot = f64::INFINITY;
    // Seeds: the position solution, and forearms forward (shoulder pitch -0.5, elbow -1.5 rad).
    let mut seed = q1.clone();
    if joints.len() >= 4 {
        seed[joints[0]] = -0.5;
        seed[joints[3]] = -1.5;
    }
    for start in [q1, seed] {
        let q2 = solve(model, base, &start, joints, frame, target_m, palm_dir);
        let pos = (target_m - task(model, base, &q2, frame)).norm();
        let rot = palm_axis(model, base, &q2, frame).cross(palm_dir).norm();
        if pos < 1e-4 && rot < best_rot {
            best_rot = rot;
            best = q2;
        }
    }
    let q = best;
    let p = task(model, base, &q, frame);
    let miss = (target_m - p).norm();
    if miss > 1e-3 {
        return Err(SimError::Input {
            message: format!(
                "frame {} cannot reach ({:.3}, {:.3}, {:.3}) m: {:.1} mm short",
                frame.name,
                target_m.x,
                target_m.y,
                target_m.z,
                miss * 1e3
            ),
        });
    }
    Ok(q)
}

fn solve(
    model: &RobotModel,
    base: &Isometry3<f64>,
    q0: &[f64],
    joints: &[usize],
    frame: &FrameSpec,
    target_m: &Vector3<f64>,
    palm_dir: &Vector3<f64>,
) -> Vec<f64> {
    let mut q = q0.to_vec();
    let n = joints.len();
    let err = |q: &[f64]| -> DVector<f64> {
        let p = task(model, base, q, frame);
        let a = palm_axis(model, base, q, frame);
        let e_rot = a.cross(palm_dir) * 0.1; // weight: 0.1 m per rad
        DVector::from_vec(vec![
            target_m.x - p.x,
            target_m.y - p.y,
            target_m.z - p.z,
            e_rot.x,
            e_rot.y,
            e_rot.z,
        ])
    };
    for _ in 0..400 {
        let e = err(&q);
        if e.rows(0, 3).norm() < 1e-5 && e.rows(3, 3).norm() < 1e-4 {
            break;
        }
        let mut jac = DMatrix::zeros(6, n);
        let h = 1e-6;
        for (c, &j) in joints.iter().enumerate() {
            let mut qp = q.clone();
            qp[j] += h;
            let ep = err(&qp);
            for r in 0..6 {
                jac[(r, c)] = -(ep[r] - e[r]) / h;
            }
        }
        let lambda2 = 1e-4;
        let jjt = &jac * jac.transpose() + DMatrix::identity(6, 6) * lambda2;
        let Some(inv) = jjt.try_inverse() else { break };
        let dq = jac.transpose() * inv * &e;
        for (c, &j) in joints.iter().enumerate() {
            let js = &model.joints[j];
            q[j] = (q[j] + dq[c].clamp(-0.2, 0.2)).clamp(js.lower_rad, js.upper_rad);
        }
    }
    q
}
