//! The simulated world: floor, robot, object, obstacles; one [`World::step`] per control period.

use nalgebra::{Isometry3, Vector3};
use rapier3d_f64::prelude::*;

use crate::config::{ObjectSource, WorldConfig};
use crate::convert::{from_na, pose_from_na, pose_to_na, to_na};
use crate::disturbance::{Disturbance, Obstacle};
use crate::error::SimError;
use crate::grasp::{FrameState, Hold};
use crate::groups;
use crate::io::{ImuReading, Sensors, Wrench};
use crate::noise::Rng;
use crate::objects::{ObjectKinematics, ObjectSpec, load_catalog_object, load_object_file};
use crate::robot::build::{RobotBody, build};
use crate::robot::model::{FrameSpec, RobotModel};
use crate::robot::pose::{half_sitting, start_base_pose};

/// Gravity, m/s^2 (world z up).
pub const GRAVITY_M_S2: f64 = 9.81;
/// Friction of the floor; contact friction is the product with the other collider's.
const FLOOR_FRICTION: f64 = 1.0;

/// The robot's part of the world.
pub(crate) struct RobotState {
    pub model: RobotModel,
    pub body: RobotBody,
    /// `[left, right]` wrist sensor frames.
    pub wrist_frame: [FrameSpec; 2],
    /// `[left, right]` ankle sensor frames.
    pub ankle_frame: [FrameSpec; 2],
    /// Chest IMU frame.
    pub imu_frame: FrameSpec,
    /// `[left, right]` grasp frames.
    pub grasp_frame: [FrameSpec; 2],
    /// Links distal to each wrist sensor (the hand and its finger), `[left, right]`.
    pub wrist_distal: [Vec<usize>; 2],
    /// Links distal to each ankle sensor (the foot), `[left, right]`.
    pub ankle_distal: [Vec<usize>; 2],
    /// Last targets, for the servo target velocity.
    pub prev_target: Option<Vec<f64>>,
    /// IMU point velocity at the previous step, world, m/s.
    pub imu_prev_vel: Vector3<f64>,
    /// Active grasps.
    pub holds: [Option<Hold>; 2],
    /// Spring wrench applied to each hand last step: (force N, torque N*m, point m), world.
    pub spring: [(Vector3<f64>, Vector3<f64>, Vector3<f64>); 2],
    /// Fall latch.
    pub fell: bool,
    /// Joint angles the robot was built at, rad.
    pub q0: Vec<f64>,
}

/// The object's part of the world.
pub(crate) struct ObjectState {
    pub spec: ObjectSpec,
    pub body: RigidBodyHandle,
    pub colliders: Vec<ColliderHandle>,
}

/// The simulated world. See the crate doc for the interface split (robot view, ground truth).
pub struct World {
    pub(crate) phys: PhysicsWorld,
    pub(crate) floor: ColliderHandle,
    pub(crate) robot: Option<RobotState>,
    pub(crate) object: Option<ObjectState>,
    pub(crate) obstacles: Vec<ColliderHandle>,
    pub(crate) disturbances: Vec<(Disturbance, bool)>,
    pub(crate) cfg: WorldConfig,
    pub(crate) time_s: f64,
    /// Steps taken; time is `steps * dt`, so it does not accumulate rounding.
    pub(crate) steps: u64,
    pub(crate) rng: Rng,
    pub(crate) sensors: Sensors,
}

fn frame(model: &RobotModel, name: &str) -> Result<FrameSpec, SimError> {
    model.frame(name).cloned().ok_or_else(|| SimError::Model {
        message: format!("the URDF has no fixed frame {name}"),
    })
}

/// `link` and every link below it.
fn distal(model: &RobotModel, link: usize) -> Vec<usize> {
    let mut out = vec![link];
    let mut i = 0;
    while i < out.len() {
        let l = out[i];
        for j in &model.joints {
            if j.parent == l {
                out.push(j.child);
            }
        }
        i += 1;
    }
    out
}

impl World {
    /// Builds the world: floor, robot at half-sitting (if a URDF is given) and the object.
    pub fn new(config: WorldConfig) -> Result<World, SimError> {
        config.validate()?;
        let mut phys = PhysicsWorld::new();
        phys.gravity = Vector::new(0.0, 0.0, -GRAVITY_M_S2);
        let p = &mut phys.integration_parameters;
        p.dt = config.control_period_s;
        p.num_solver_iterations = config.substeps;
        p.num_internal_pgs_iterations = config.pgs_iterations;
        // Without friction in the bias pass the feet creep in yaw (issue 5).
        p.friction_in_bias_pass = true;
        // Per-point Coulomb friction: rapier's default `Simplified` model solves one friction
        // force per manifold plus a twist, not the paper's Coulomb contact at a pivot corner.
        p.friction_model = FrictionModel::Coulomb;
        // Contact points are reused until the pair has moved 2 mm (rapier's default: 5 cm).
        // Reused points keep their lever arms, so an object tipping over an edge held the old
        // contact point still and the real edge slid 3-4 cm towards the robot against friction
        // (measured on the cupboard tipped 0.05 rad). 2 mm makes the single-step foot-force
        // reading jitter by up to 2 % about an exact mean (`tests/suite/standing.rs`).
        p.normalized_contact_recycle_distance = 0.002;

        let floor_body = phys.bodies.insert(
            RigidBodyBuilder::fixed()
                .translation(Vector::new(0.0, 0.0, -0.5))
                .build(),
        );
        let floor = phys.colliders.insert_with_parent(
            ColliderBuilder::cuboid(50.0, 50.0, 0.5)
                .friction(FLOOR_FRICTION)
                .friction_combine_rule(CoefficientCombineRule::Multiply)
                .collision_groups(groups::floor())
                .build(),
            floor_body,
            &mut phys.bodies,
        );

        let mut spec = match &config.object {
            None => None,
            Some(ObjectSource::Catalog(name)) => {
                Some(load_catalog_object(&config.objects_dir, name)?)
            }
            Some(ObjectSource::File(path)) => Some(load_object_file(path)?),
            Some(ObjectSource::Spec(s)) => Some((**s).clone()),
        };
        let robot = match &config.urdf_path {
            None => None,
            Some(path) => Some(Self::build_robot(&mut phys, path, &config, spec.as_mut())?),
        };
        let object = spec.map(|s| Self::build_object(&mut phys, s));
        let n = robot.as_ref().map_or(0, |r| r.model.joints.len());
        let mut world = World {
            phys,
            floor,
            robot,
            object,
            obstacles: Vec::new(),
            disturbances: Vec::new(),
            rng: Rng::new(config.seed),
            cfg: config,
            time_s: 0.0,
            steps: 0,
            sensors: Sensors {
                time_s: 0.0,
                q_rad: vec![0.0; n],
                dq_rad_s: vec![0.0; n],
                wrist: [Wrench::default(); 2],
                ankle: [Wrench::default(); 2],
                imu: ImuReading {
                    orientation: nalgebra::UnitQuaternion::identity(),
                    gyro_rad_s: Vector3::zeros(),
                    accel_m_s2: Vector3::new(0.0, 0.0, GRAVITY_M_S2),
                },
                holding: [false; 2],
            },
        };
        if let Some(r) = world.robot.as_mut() {
            let imu = world.phys.bodies[r.body.link_body[r.imu_frame.link]].clone();
            let p = pose_to_na(imu.position()) * r.imu_frame.origin;
            r.imu_prev_vel = to_na(imu.velocity_at_point(from_na(&p.translation.vector)));
        }
        world.sensors = world.measure();
        let scripted = world
            .object
            .as_ref()
            .map(|o| o.spec.physical.disturbances.clone())
            .unwrap_or_default();
        for d in scripted {
            world.add_disturbance(d)?;
        }
        Ok(world)
    }

    fn build_robot(
        phys: &mut PhysicsWorld,
        path: &std::path::Path,
        cfg: &WorldConfig,
        object: Option<&mut ObjectSpec>,
    ) -> Result<RobotState, SimError> {
        let model = RobotModel::from_urdf_file(path)?;
        let wrist_frame = [frame(&model, "LARM_FT")?, frame(&model, "RARM_FT")?];
        let ankle_frame = [frame(&model, "LLEG_FT")?, frame(&model, "RLEG_FT")?];
        let grasp_frame = [frame(&model, "LARM_GRASP")?, frame(&model, "RARM_GRASP")?];
        let imu_frame = frame(&model, "IMU")?;
        let mut q0 = half_sitting(&model);
        let base = start_base_pose(&model, &q0);
        if cfg.hold_object_at_start
            && let Some(spec) = object
        {
            let Some(pair) = spec.kinematic.grasp_points.first().cloned() else {
                return Err(SimError::Input {
                    message: format!(
                        "object {} has no grasp point to hold it by",
                        spec.kinematic.name
                    ),
                });
            };
            let hold = Vector3::from(crate::config::HOLD_POINT_M);
            q0 = crate::robot::reach::reach_pair(&model, &base, &q0, &grasp_frame, &pair, &hold)?;
            // Put the object where the hands now are.
            let poses = model.forward_kinematics(&base, &q0);
            let hand = |s: usize| {
                (poses[grasp_frame[s].link] * grasp_frame[s].origin)
                    .translation
                    .vector
            };
            let shift = (hand(0) - pair.left_m + hand(1) - pair.right_m) / 2.0;
            spec.kinematic.start_pose = Isometry3::translation(shift.x, shift.y, shift.z);
        }
        // The hand, the wrist link and the forearm of each arm: the forearm (0.04 m radius) is
        // thicker than the palm is deep (0.02 m from grasp frame to the hand's far side), so a
        // forearm parallel to the gripped face would overlap the object.
        let up = |l: usize, n: usize| -> Vec<usize> {
            let mut out = vec![l];
            let mut cur = l;
            for _ in 0..n {
                match model.links[cur].parent_joint {
                    Some(j) => {
                        cur = model.joints[j].parent;
                        out.push(cur);
                    }
                    None => break,
                }
            }
            out
        };
        let hands = [up(grasp_frame[0].link, 2), up(grasp_frame[1].link, 2)];
        let body = build(phys, &model, &base, &q0, &cfg.servo, hands)?;
        let wrist_distal = [
            distal(&model, wrist_frame[0].link),
            distal(&model, wrist_frame[1].link),
        ];
        let ankle_distal = [
            distal(&model, ankle_frame[0].link),
            distal(&model, ankle_frame[1].link),
        ];
        Ok(RobotState {
            model,
            body,
            wrist_frame,
            ankle_frame,
            imu_frame,
            grasp_frame,
            wrist_distal,
            ankle_distal,
            prev_target: None,
            imu_prev_vel: Vector3::zeros(),
            holds: [None, None],
            spring: [(Vector3::zeros(), Vector3::zeros(), Vector3::zeros()); 2],
            fell: false,
            q0,
        })
    }

    pub(crate) fn object_mass_props(
        spec: &ObjectSpec,
        extra: &[(f64, Vector3<f64>)],
    ) -> MassProperties {
        let mut m = spec.physical.mass_kg;
        let mut c = m * spec.com_m();
        for (em, ep) in extra {
            m += em;
            c += *em * ep;
        }
        let com = c / m;
        let d = spec.com_m() - com;
        let pa = |mm: f64, d: Vector3<f64>| {
            mm * (nalgebra::Matrix3::identity() * d.norm_squared() - d * d.transpose())
        };
        let mut inertia = spec.inertia_kgm2() + pa(spec.physical.mass_kg, d);
        for (em, ep) in extra {
            inertia += pa(*em, ep - com);
        }
        let col = |k: usize| Vector::new(inertia[(0, k)], inertia[(1, k)], inertia[(2, k)]);
        MassProperties::with_inertia_matrix(
            from_na(&com),
            m,
            Matrix::from_cols(col(0), col(1), col(2)),
        )
    }

    fn build_object(phys: &mut PhysicsWorld, spec: ObjectSpec) -> ObjectState {
        let rb = RigidBodyBuilder::dynamic()
            .pose(pose_from_na(&spec.kinematic.start_pose))
            .additional_mass_properties(Self::object_mass_props(&spec, &[]))
            .can_sleep(false)
            .build();
        let body = phys.bodies.insert(rb);
        let mut colliders = Vec::new();
        for b in &spec.kinematic.boxes {
            let col = ColliderBuilder::cuboid(b.size_m.x / 2.0, b.size_m.y / 2.0, b.size_m.z / 2.0)
                .translation(from_na(&b.center_m))
                .density(0.0)
                .friction(spec.physical.floor_friction)
                .friction_combine_rule(CoefficientCombineRule::Multiply)
                .collision_groups(groups::object([false; 2]))
                .build();
            colliders.push(
                phys.colliders
                    .insert_with_parent(col, body, &mut phys.bodies),
            );
        }
        ObjectState {
            spec,
            body,
            colliders,
        }
    }

    /// Names of the robot's joints in URDF order (empty without a robot).
    pub fn joint_names(&self) -> Vec<String> {
        self.robot
            .as_ref()
            .map_or_else(Vec::new, |r| r.model.joint_names())
    }

    /// The robot model, if any.
    pub fn model(&self) -> Option<&RobotModel> {
        self.robot.as_ref().map(|r| &r.model)
    }

    /// Simulation time, s.
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// Control period, s.
    pub fn control_period_s(&self) -> f64 {
        self.cfg.control_period_s
    }

    /// The joint angles the robot started at, rad, URDF order (half-sitting, or the holding pose
    /// with [`WorldConfig::hold_object_at_start`]): the natural first targets.
    pub fn initial_q_rad(&self) -> Vec<f64> {
        self.robot.as_ref().map_or_else(Vec::new, |r| r.q0.clone())
    }

    /// The half-sitting joint angles, rad, URDF order: the start pose and a standing target.
    pub fn half_sitting(&self) -> Vec<f64> {
        self.robot
            .as_ref()
            .map_or_else(Vec::new, |r| half_sitting(&r.model))
    }

    /// What the robot may know about the object: shape, start pose, grasp points.
    pub fn object_view(&self) -> Option<&ObjectKinematics> {
        self.object.as_ref().map(|o| &o.spec.kinematic)
    }

    /// The full object description, physics included (tests and metrics only).
    pub fn object_spec(&self) -> Option<&ObjectSpec> {
        self.object.as_ref().map(|o| &o.spec)
    }

    /// The last sensor readings (those measured at the end of the last step).
    pub fn sensors(&self) -> Sensors {
        self.sensors.clone()
    }

    /// Adds a scripted disturbance.
    pub fn add_disturbance(&mut self, d: Disturbance) -> Result<(), SimError> {
        d.validate()?;
        if let Disturbance::RobotForce { link, .. } = &d {
            let known = self
                .robot
                .as_ref()
                .is_some_and(|r| r.model.link_index(link).is_some());
            if !known {
                return Err(SimError::Input {
                    message: format!(
                        "a push on robot link {link:?}, which the robot does not have"
                    ),
                });
            }
            self.disturbances.push((d, false));
            return Ok(());
        }
        if self.object.is_none() {
            return Err(SimError::Input {
                message: "a disturbance needs an object in the world".into(),
            });
        }
        self.disturbances.push((d, false));
        Ok(())
    }

    /// Adds a fixed obstacle box.
    pub fn add_obstacle(&mut self, o: &Obstacle) -> Result<(), SimError> {
        let ok = o.size_m.iter().all(|s| s.is_finite() && *s > 0.0)
            && o.friction.is_finite()
            && o.friction >= 0.0
            && o.pose.translation.vector.iter().all(|v| v.is_finite());
        if !ok {
            return Err(SimError::Input {
                message: format!("bad obstacle {o:?}"),
            });
        }
        let body = self.phys.bodies.insert(
            RigidBodyBuilder::fixed()
                .pose(pose_from_na(&o.pose))
                .build(),
        );
        let col = ColliderBuilder::cuboid(o.size_m.x / 2.0, o.size_m.y / 2.0, o.size_m.z / 2.0)
            .friction(o.friction)
            .friction_combine_rule(CoefficientCombineRule::Multiply)
            .collision_groups(groups::obstacle())
            .build();
        let h = self
            .phys
            .colliders
            .insert_with_parent(col, body, &mut self.phys.bodies);
        self.obstacles.push(h);
        Ok(())
    }

    /// World pose of a robot frame (link or fixed frame) by URDF name.
    pub fn frame_pose(&self, name: &str) -> Option<Isometry3<f64>> {
        let r = self.robot.as_ref()?;
        if let Some(l) = r.model.link_index(name) {
            return Some(pose_to_na(self.phys.bodies[r.body.link_body[l]].position()));
        }
        let f = r.model.frame(name)?;
        Some(pose_to_na(self.phys.bodies[r.body.link_body[f.link]].position()) * f.origin)
    }

    pub(crate) fn frame_state(&self, f: &FrameSpec) -> Option<FrameState> {
        let r = self.robot.as_ref()?;
        let rb = &self.phys.bodies[r.body.link_body[f.link]];
        let pose = pose_to_na(rb.position()) * f.origin;
        Some(FrameState {
            linvel: to_na(rb.velocity_at_point(from_na(&pose.translation.vector))),
            angvel: to_na(rb.angvel()),
            pose,
        })
    }

    /// The external wrench on the robot links `links` (world, torque about `about`), from contacts
    /// and, for a hand, the grasp spring.
    pub(crate) fn external_wrench(
        &self,
        links: &[usize],
        about: &Vector3<f64>,
        spring_side: Option<usize>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let mut f = Vector3::zeros();
        let mut t = Vector3::zeros();
        let Some(r) = self.robot.as_ref() else {
            return (f, t);
        };
        let h = self.cfg.control_period_s / self.cfg.substeps as f64;
        let mut buf = Vec::new();
        for &l in links {
            for c in &r.body.link_colliders[l] {
                crate::contacts::forces_on(&self.phys, *c, h, &mut buf);
            }
        }
        for cf in &buf {
            f += cf.force_n;
            t += (cf.point_m - about).cross(&cf.force_n);
        }
        if let Some(side) = spring_side
            && r.holds[side].is_some()
        {
            let (sf, st, sp) = r.spring[side];
            f += sf;
            t += st + (sp - about).cross(&sf);
        }
        (f, t)
    }
}
