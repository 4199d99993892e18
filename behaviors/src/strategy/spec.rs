//! The strategy data model (`trees/strategies/*.yaml`) and its loader.
//!
//! ```yaml
//! name: push
//! priority: 2                 # lower is tried first: lift 1 > push 2 > pivot 3 (Sec. III-D 1)
//! description: "..."          # optional
//! key_motion: { probe: tilt_slide, verdict: slide, rate: {...}, displacement: {...} }
//! grasp: lowest               # lowest | highest | nearest_centre | { named: NAME }
//! motion: { cycles: 3, steps: [...] }
//! ```
//! See [`crate::strategy::key_motion`] for key motions and [`crate::strategy::primitive`] for
//! the motion primitives. Every error names `file:line:column` and nothing panics.

use super::error::StrategyError;
use super::key_motion::KeyMotion;
use super::primitive::MotionSpec;
use serde::Deserialize;
use std::path::Path;

/// Which grasp-point candidate a strategy uses (Sec. III-D 2).
#[derive(Clone, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GraspRule {
    /// The lowest pair: pushing is more stable the lower the grasp (Fig. 6).
    Lowest,
    /// The highest pair: tilting needs less force the higher the grasp (Fig. 6).
    Highest,
    /// The pair whose midpoint is nearest the shape centre (the stand-in for the unknown CoM).
    NearestCentre,
    /// The candidate with this name.
    Named(String),
}

/// One strategy S_i: key motion, priority, grasp rule and object motion r_i(t).
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Strategy {
    /// Unique name, e.g. `push`.
    pub name: String,
    /// Priority; lower numbers are tried first.
    pub priority: u32,
    /// Free text for people.
    #[serde(default)]
    pub description: String,
    /// Key motion ṽ_i and the probe that proves it. Optional: a strategy chosen by a tree
    /// rather than by a probe (e.g. tumble) needs none.
    #[serde(default)]
    pub key_motion: Option<KeyMotion>,
    /// Grasp-point rule.
    #[serde(with = "serde_yaml::with::singleton_map")]
    pub grasp: GraspRule,
    /// Object motion r_i(t), eq. (1).
    pub motion: MotionSpec,
    /// How the hands hold the object while executing (optional; the defaults suit lifting,
    /// pushing, pivoting and tumbling).
    #[serde(default)]
    pub hands: HandsSpec,
    /// Where the whole-body IK stands the feet while the strategy runs (`feet: estimate` or
    /// `feet: plan`; absent: as the controller is, `ControllerConfig::feet_on_estimate`).
    /// `estimate` keeps the hands on their targets while the feet turn on the floor, which
    /// carries light lifted boxes straight; a strategy that stands through several cycles
    /// between walks (pivoting) keeps `plan` (README, Walking, "The feet on the estimate").
    #[serde(default)]
    pub feet: Option<FeetMode>,
}

/// `feet:` of a strategy.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FeetMode {
    /// The IK's feet where the walk plan put them.
    Plan,
    /// The IK's feet where the base estimate measures them.
    Estimate,
}

/// A strategy's hold on the object during execution (`hands:` in the YAML).
#[derive(Clone, Copy, Debug, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HandsSpec {
    /// Translational stiffness of the hands' impedance, N/m; absent: the controller's default
    /// (400 N/m). The damping is set for ζ = 1 against the axis' virtual mass. A strategy that
    /// moves the hands sideways against a load (pivoting's roll onto one corner) sets it high,
    /// so the hands do not yield the motion away.
    #[serde(default)]
    pub translation_stiffness_n_m: Option<f64>,
    /// Rotational stiffness of the hands' impedance, N·m/rad; absent: the controller's default.
    /// A strategy that must hold the object at an angle (Table III's 7° tilt) sets it high, so
    /// the hands do not yield to the object's moment about the grasp line.
    #[serde(default)]
    pub rotation_stiffness_nm_rad: Option<f64>,
    /// Turn the hands back by the grip's rotational deflection (`Controller::
    /// set_grip_compensation`, with the robot's grip stiffness from the mission config).
    #[serde(default)]
    pub grip_compensation: bool,
}

impl Strategy {
    /// Parses one strategy from YAML; `origin` (e.g. the file path) prefixes error locations.
    pub fn from_yaml_str(src: &str, origin: &str) -> Result<Strategy, StrategyError> {
        let s: Strategy =
            serde_yaml::from_str(src).map_err(|e| StrategyError::from_yaml(origin, &e))?;
        if s.name.trim().is_empty() {
            return Err(StrategyError::new(origin, "strategy name is empty"));
        }
        let stiffnesses = [
            (
                "translation_stiffness_n_m",
                s.hands.translation_stiffness_n_m,
            ),
            (
                "rotation_stiffness_nm_rad",
                s.hands.rotation_stiffness_nm_rad,
            ),
        ];
        for (field, k) in stiffnesses {
            if let Some(k) = k
                && !(k.is_finite() && k > 0.0)
            {
                return Err(StrategyError::new(
                    origin,
                    format!("hands.{field} must be a finite number > 0, got {k}"),
                ));
            }
        }
        Ok(s)
    }

    /// Reads and parses one strategy file.
    pub fn from_file(path: &Path) -> Result<Strategy, StrategyError> {
        let origin = path.display().to_string();
        let src = std::fs::read_to_string(path)
            .map_err(|e| StrategyError::new(&origin, format!("cannot read: {e}")))?;
        Strategy::from_yaml_str(&src, &origin)
    }
}

/// A list of strategies L_S (eq. 4), kept in priority order.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct StrategySet {
    strategies: Vec<Strategy>,
}

impl StrategySet {
    /// Builds a set; errors on a repeated name or a repeated priority (the order of eq. (9)'s
    /// "first match" must be total).
    pub fn new(mut strategies: Vec<Strategy>) -> Result<StrategySet, StrategyError> {
        strategies.sort_by_key(|s| s.priority);
        for w in strategies.windows(2) {
            if w[0].priority == w[1].priority {
                return Err(StrategyError::new(
                    &w[1].name,
                    format!("priority {} also used by `{}`", w[1].priority, w[0].name),
                ));
            }
        }
        for (i, s) in strategies.iter().enumerate() {
            if strategies[..i].iter().any(|o| o.name == s.name) {
                return Err(StrategyError::new(&s.name, "strategy name repeats"));
            }
        }
        Ok(StrategySet { strategies })
    }

    /// Loads every `*.yaml` file of a directory (sorted by file name, then by priority).
    pub fn load_dir(dir: &Path) -> Result<StrategySet, StrategyError> {
        let origin = dir.display().to_string();
        let rd = std::fs::read_dir(dir)
            .map_err(|e| StrategyError::new(&origin, format!("cannot list: {e}")))?;
        let mut paths = Vec::new();
        for entry in rd {
            let entry = entry.map_err(|e| StrategyError::new(&origin, e.to_string()))?;
            let p = entry.path();
            if p.extension().is_some_and(|x| x == "yaml") {
                paths.push(p);
            }
        }
        paths.sort();
        let strategies = paths
            .iter()
            .map(|p| Strategy::from_file(p))
            .collect::<Result<Vec<_>, _>>()?;
        StrategySet::new(strategies)
    }

    /// All strategies, in priority order.
    pub fn in_priority_order(&self) -> &[Strategy] {
        &self.strategies
    }

    /// The strategy with this name.
    pub fn get(&self, name: &str) -> Option<&Strategy> {
        self.strategies.iter().find(|s| s.name == name)
    }

    /// The strategies proved by `probe`, in priority order.
    pub fn for_probe<'a>(&'a self, probe: &'a str) -> impl Iterator<Item = &'a Strategy> + 'a {
        self.strategies
            .iter()
            .filter(move |s| s.key_motion.as_ref().is_some_and(|k| k.probe == probe))
    }

    /// The highest-priority strategy that `probe` reports with `verdict` (e.g. `slide` -> push).
    pub fn for_verdict(&self, probe: &str, verdict: &str) -> Option<&Strategy> {
        self.strategies.iter().find(|s| {
            s.key_motion
                .as_ref()
                .is_some_and(|k| k.probe == probe && k.verdict == verdict)
        })
    }
}
