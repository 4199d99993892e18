//! The precision of every number in the JSON summary, decided once, by unit.
//!
//! A key's unit is its suffix (the project's naming rule: `sim_time_s`, `x_h_m`,
//! `saturation_left_n`); a number, or every number of an array, under that key is rounded to the
//! unit's step below and printed in its shortest form (`0.138`, not `0.1379999999999999`).
//! Integers are left alone.
//!
//! | suffix | unit | step |
//! |---|---|---|
//! | `_m`, `xyz` | m | 1e-4 (0.1 mm) |
//! | `_m_s` | m/s | 1e-5 |
//! | `_rad`, `rpy` | rad | 1e-5 |
//! | `_rad_s` | rad/s | 1e-5 |
//! | `_deg` | degree | 1e-3 |
//! | `_n` | N | 1e-3 |
//! | `_nm` | N·m | 1e-4 |
//! | `_s` | s | 1e-4 |
//! | `_kg` | kg | 1e-3 |
//! | anything else | (a ratio, a count as float) | 6 significant digits |

use serde_json::{Number, Value};

/// Decimal places for a key, by its unit suffix; `None`: no known unit (6 significant digits).
pub fn decimals_for(key: &str) -> Option<usize> {
    // Longest suffixes first: `_rad_s` before `_s`, `_m_s` before `_s`, `_nm` before `_m`.
    const TABLE: [(&str, usize); 9] = [
        ("_rad_s", 5),
        ("_m_s", 5),
        ("_deg", 3),
        ("_rad", 5),
        ("_nm", 4),
        ("_kg", 3),
        ("_n", 3),
        ("_m", 4),
        ("_s", 4),
    ];
    match key {
        "xyz" => return Some(4),
        "rpy" => return Some(5),
        _ => {}
    }
    TABLE
        .iter()
        .find(|(suffix, _)| key.ends_with(suffix))
        .map(|(_, d)| *d)
}

/// `x` rounded to `decimals` places (or 6 significant digits), as the nearest double to the
/// decimal, so that it prints short; -0 becomes 0.
pub fn round(x: f64, decimals: Option<usize>) -> f64 {
    if !x.is_finite() {
        return x;
    }
    let text = match decimals {
        Some(d) => format!("{x:.d$}"),
        None => format!("{x:.5e}"),
    };
    let r: f64 = text.parse().unwrap_or(x);
    if r == 0.0 { 0.0 } else { r }
}

fn round_value(v: &mut Value, decimals: Option<usize>) {
    match v {
        Value::Number(n) if n.is_f64() => {
            if let Some(x) = n.as_f64()
                && let Some(r) = Number::from_f64(round(x, decimals))
            {
                *n = r;
            }
        }
        Value::Array(items) => items.iter_mut().for_each(|i| round_value(i, decimals)),
        Value::Object(m) => {
            for (k, x) in m.iter_mut() {
                round_value(x, decimals_for(k));
            }
        }
        _ => {}
    }
}

/// Rounds every float in `summary` by its key's unit (see the module doc).
pub fn round_summary(summary: &mut Value) {
    round_value(summary, None);
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn units_pick_their_step_and_numbers_print_short() {
        let mut j = json!({
            "latency_s": 0.11600000000000144,
            "object_displacement_m": [0.1866475720710412, 6.891041843016693e-05, -4.8e-06],
            "saturation_left_n": 19.971185871968427,
            "xdot_m_s": 0.009626110748359515,
            "theta_h_rad": 2.2572651310049513e-05,
            "object_tilt_deg": 3.5807637219738385e-05,
            "by_rate": 0.1379999999999999,
            "ticks": 2980,
            "spo": [{"values": {"x_h_m": 0.001922752652238513}}],
        });
        round_summary(&mut j);
        assert_eq!(
            j.to_string(),
            r#"{"by_rate":0.138,"latency_s":0.116,"object_displacement_m":[0.1866,0.0001,0.0],"object_tilt_deg":0.0,"saturation_left_n":19.971,"spo":[{"values":{"x_h_m":0.0019}}],"theta_h_rad":0.00002,"ticks":2980,"xdot_m_s":0.00963}"#
        );
    }
}
