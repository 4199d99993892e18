//! The sweep's ground truth: what the statics of the paper say the probes must find, from the
//! physics the robot never sees (tool side only; nothing in `haul-behaviors` uses it).
//!
//! With the robot's limits f_z,th (per hand, eq. (25) capped) and the push cap (per hand):
//! - **lift** iff `m g < 2 f_z,th` (eq. (21));
//! - otherwise pushed forward at the grasp height `h` with `f_hz = 0` (the lift probe has
//!   unloaded), the object tilts about its far bottom edge at `f_x = c m g / h` (eq. (13), `c`
//!   the CoM's horizontal distance from that edge) and slides at `f_x = μ m g` (eq. (14)):
//!   **pivot** if the tilt force is the smaller, **push** if the slide force is, and **still**
//!   (a clean failure: "still everywhere") if the smaller exceeds both hands' push cap.
//!
//! An object is *in the margin band* when a ratio that decides it lies within 10 % of 1
//! (`max(r, 1/r) < 1.1`): `m g / 2 f_z,th`, the tilt/slide force ratio (for objects not
//! lifted), or the first-motion force over the push cap.

/// Gravity of the simulated world, m/s² (`haul-sim`'s; the statics are the world's truth).
pub const G_M_S2: f64 = 9.81;
/// Half-width of the margin band, as a fraction.
pub const MARGIN: f64 = 0.10;

/// The robot's limits the statics use, N per hand.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// f_z,th: the largest upward pull per hand.
    pub f_z_th_n: f64,
    /// The tilt/slide probe's push cap per hand.
    pub push_cap_n: f64,
}

/// What the statics expect, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct Expected {
    /// `lift`, `push`, `pivot` or `still`.
    pub strategy: &'static str,
    /// Whether a deciding ratio lies within [`MARGIN`] of its threshold.
    pub in_margin_band: bool,
    /// `m g / (2 f_z,th)`.
    pub lift_ratio: f64,
    /// Tilt force over slide force (eq. (13) over eq. (14)).
    pub tilt_slide_ratio: f64,
    /// The first motion's force over both hands' push cap.
    pub push_cap_ratio: f64,
}

/// Within the band: the value and its threshold less than 10 % apart, measured from the
/// smaller (`max(r, 1/r) < 1.1`), so the band is the same on both sides of a threshold.
fn near_one(r: f64) -> bool {
    r.max(1.0 / r) < 1.0 + MARGIN
}

/// The statics of a box of `mass_kg` on a floor of friction `friction`, `depth_m` deep with its
/// CoM `com_ahead_m` ahead of its centre, pushed at `grasp_height_m`.
pub fn expected(
    mass_kg: f64,
    friction: f64,
    depth_m: f64,
    com_ahead_m: f64,
    grasp_height_m: f64,
    limits: &Limits,
) -> Expected {
    let mg = mass_kg * G_M_S2;
    let lift_ratio = mg / (2.0 * limits.f_z_th_n);
    // eq. (13): c, the CoM's distance behind the far bottom edge.
    let c = depth_m / 2.0 - com_ahead_m;
    let f_tilt = c * mg / grasp_height_m;
    // eq. (14)
    let f_slide = friction * mg;
    let tilt_slide_ratio = f_tilt / f_slide;
    let push_cap_ratio = f_tilt.min(f_slide) / (2.0 * limits.push_cap_n);
    if lift_ratio < 1.0 {
        return Expected {
            strategy: "lift",
            in_margin_band: near_one(lift_ratio),
            lift_ratio,
            tilt_slide_ratio,
            push_cap_ratio,
        };
    }
    let strategy = if push_cap_ratio > 1.0 {
        "still"
    } else if f_tilt < f_slide {
        "pivot"
    } else {
        "push"
    };
    let in_margin_band = near_one(lift_ratio)
        || near_one(push_cap_ratio)
        || (push_cap_ratio <= 1.0 && near_one(tilt_slide_ratio));
    Expected {
        strategy,
        in_margin_band,
        lift_ratio,
        tilt_slide_ratio,
        push_cap_ratio,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const L: Limits = Limits {
        f_z_th_n: 20.0,
        push_cap_n: 30.0,
    };

    #[test]
    fn the_catalog_statics_come_out_as_the_catalog_says() {
        // cardboard_box: m g = 36.3 N < 40 N, just outside the band.
        let e = expected(3.7, 0.5, 0.3, 0.0, 0.70, &L);
        assert_eq!((e.strategy, e.in_margin_band), ("lift", false));
        // drawer: slides at 0.05 m g = 13 N, tilts at 0.3 m g / 0.65 = 120 N.
        assert_eq!(expected(26.4, 0.05, 0.6, 0.0, 0.65, &L).strategy, "push");
        // cupboard: tilts at 0.225 m g / 0.9 = 49.5 N < slide 119 N.
        assert_eq!(expected(20.2, 0.6, 0.45, 0.0, 0.90, &L).strategy, "pivot");
        // Heavy and grippy: neither within 60 N.
        assert_eq!(expected(40.0, 0.9, 0.65, 0.0, 0.65, &L).strategy, "still");
    }

    #[test]
    fn a_centre_of_mass_ahead_tilts_sooner_and_the_band_is_ten_percent() {
        let centred = expected(10.0, 0.3, 0.5, 0.0, 0.7, &L);
        let ahead = expected(10.0, 0.3, 0.5, 0.1, 0.7, &L);
        assert!(ahead.tilt_slide_ratio < centred.tilt_slide_ratio);
        assert!(expected(4.0, 0.5, 0.3, 0.0, 0.7, &L).in_margin_band); // 39.2 N of 40
        assert!(!expected(3.0, 0.5, 0.3, 0.0, 0.7, &L).in_margin_band);
    }
}
