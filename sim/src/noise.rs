//! Seeded sensor noise: a small deterministic generator and the per-channel noise settings.
//!
//! The generator is SplitMix64 (a public-domain 64-bit mixer) feeding a Box–Muller transform, so
//! a run is a pure function of its seed. With every standard deviation and bias at zero (the
//! default) no random number is ever drawn.

use nalgebra::Vector3;

/// Gaussian noise and constant bias for one kind of sensor channel.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct ChannelNoise {
    /// Standard deviation of the zero-mean white noise, in the channel's unit.
    pub std_dev: f64,
    /// Constant offset added to every reading, in the channel's unit.
    pub bias: f64,
}

impl ChannelNoise {
    /// True when this channel is exact (no noise, no bias).
    pub fn is_off(&self) -> bool {
        self.std_dev == 0.0 && self.bias == 0.0
    }
}

/// Noise for every sensor the robot has. All off by default.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct SensorNoise {
    /// Joint angle, rad.
    pub joint_q_rad: ChannelNoise,
    /// Joint velocity, rad/s.
    pub joint_dq_rad_s: ChannelNoise,
    /// Force of each F/T sensor, N, per axis (wrists and ankles; see also the per-kind
    /// channels below, applied after this one).
    pub force_n: ChannelNoise,
    /// Torque of each F/T sensor, N*m, per axis.
    pub torque_nm: ChannelNoise,
    /// Extra force noise of the wrist F/T sensors, N, per axis.
    pub wrist_force_n: ChannelNoise,
    /// Extra torque noise of the wrist F/T sensors, N*m, per axis.
    pub wrist_torque_nm: ChannelNoise,
    /// Extra force noise of the ankle (sole) F/T sensors, N, per axis.
    pub ankle_force_n: ChannelNoise,
    /// Extra torque noise of the ankle (sole) F/T sensors, N*m, per axis.
    pub ankle_torque_nm: ChannelNoise,
    /// IMU gyro, rad/s, per axis.
    pub gyro_rad_s: ChannelNoise,
    /// IMU accelerometer, m/s^2, per axis.
    pub accel_m_s2: ChannelNoise,
    /// IMU orientation, rad: a small rotation about a random-direction axis of this size.
    pub orientation_rad: ChannelNoise,
}

impl SensorNoise {
    /// Sensor noise of HRP-2's class, for `--noise` (`../shared/hrp2/FACTS.md`, "Sensor noise
    /// for simulation": modelling assumptions typical of strain-gauge F/T sensors and
    /// tactical-grade IMUs, not HRP-2 datasheet values). White noise: wrist force σ 0.3 N and
    /// torque σ 0.01 N·m, ankle force σ 2 N and torque σ 0.2 N·m, gyro σ 0.002 rad/s,
    /// accelerometer σ 0.02 m/s², encoders 1e-5 rad (their quantisation as a σ). Biases are
    /// constant over a run and drawn from `seed`, uniform within the listed bounds: wrist ±1 N,
    /// ±0.05 N·m; ankle ±5 N, ±0.5 N·m; gyro ±0.001 rad/s; accelerometer ±0.05 m/s². One bias
    /// per channel kind (every axis of every sensor of that kind shares it: a simplification).
    pub fn hrp2_class(seed: u64) -> Self {
        // Its own stream (not the one the readings draw from), so the biases depend on the seed
        // alone.
        let mut rng = Rng::new(seed ^ 0xB1A5_B1A5_B1A5_B1A5);
        let mut ch = |std_dev: f64, bias_bound: f64| ChannelNoise {
            std_dev,
            bias: bias_bound * (2.0 * rng.uniform() - 1.0),
        };
        SensorNoise {
            joint_q_rad: ch(1e-5, 0.0),
            joint_dq_rad_s: ChannelNoise::default(),
            force_n: ChannelNoise::default(),
            torque_nm: ChannelNoise::default(),
            wrist_force_n: ch(0.3, 1.0),
            wrist_torque_nm: ch(0.01, 0.05),
            ankle_force_n: ch(2.0, 5.0),
            ankle_torque_nm: ch(0.2, 0.5),
            gyro_rad_s: ch(0.002, 0.001),
            accel_m_s2: ch(0.02, 0.05),
            orientation_rad: ChannelNoise::default(),
        }
    }
}

/// Deterministic pseudo-random source (SplitMix64 + Box–Muller).
#[derive(Clone, Debug)]
pub struct Rng {
    state: u64,
    spare: Option<f64>,
}

impl Rng {
    /// A generator whose whole output is fixed by `seed`.
    pub fn new(seed: u64) -> Self {
        Rng {
            state: seed ^ 0x9E37_79B9_7F4A_7C15,
            spare: None,
        }
    }

    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in the open interval (0, 1).
    pub fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    /// Standard normal sample.
    pub fn gaussian(&mut self) -> f64 {
        if let Some(s) = self.spare.take() {
            return s;
        }
        let r = (-2.0 * self.uniform().ln()).sqrt();
        let a = std::f64::consts::TAU * self.uniform();
        self.spare = Some(r * a.sin());
        r * a.cos()
    }

    /// `value` with this channel's bias and noise added.
    pub fn apply(&mut self, value: f64, noise: &ChannelNoise) -> f64 {
        if noise.is_off() {
            return value;
        }
        value + noise.bias + noise.std_dev * self.gaussian()
    }

    /// `v` with this channel's bias and noise added on each axis.
    pub fn apply3(&mut self, v: Vector3<f64>, noise: &ChannelNoise) -> Vector3<f64> {
        if noise.is_off() {
            return v;
        }
        Vector3::new(
            self.apply(v.x, noise),
            self.apply(v.y, noise),
            self.apply(v.z, noise),
        )
    }
}
