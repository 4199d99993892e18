//! Key motions ṽ (eqs. 6-9, Tables I and II) and their matching against a measured motion.
//!
//! # Encoding in YAML
//! A key motion is a 6-vector over the object motion components `(x, y, z, α, β, γ)` (eq. 3;
//! translations m or m/s, rotations rad or rad/s). Each entry is one of:
//!
//! | YAML            | meaning                                                            |
//! |-----------------|--------------------------------------------------------------------|
//! | `"*"`           | don't care                                                         |
//! | `0`, `0.1`      | equal to this value, within the pattern's ε in the sense of eq. (9) |
//! | `"$name"`       | equal to the run-time parameter `name`, within ε                   |
//! | `">0.01"`       | strictly greater than 0.01 (Table I's `ẋ_th > ε_th` side condition) |
//! | `">$name"`      | strictly greater than the run-time parameter `name`                |
//! | `"<…"`          | strictly smaller than a number or parameter                       |
//!
//! The ε of a pattern is a number or `"$name"`. Parameters come from the robot model at run
//! time (eqs. 20, 25), never from the object's physics.
//!
//! # Matching (eq. 9)
//! A measured component may be unobserved (`None`): a probe states what it measures (the
//! tilt/slide probe sees only x and β, eq. 16). Entries on unobserved components are skipped. A
//! pattern matches when (a) at least one of its determined entries is observed, (b) every
//! observed `>`/`<` entry holds, and (c) the Euclidean norm of the observed equality residuals
//! is below ε, eq. (9) restricted to the determined, observed entries. A non-finite measurement
//! never matches.
//!
//! # Where the linear components are taken (`at`)
//! A probe measures the object's motion at the grasp, h above the floor (its `$grasp_height`
//! parameter, m). `at: grasp` (the default) matches that. `at: floor` matches the motion of the
//! object's point below the grasp at floor level: for a rigid object turning by (α̇, β̇) that
//! point moves at `ẋ_h − h β̇` and `ẏ_h + h α̇` (ω × r with r = (0, 0, h), right-handed, z up;
//! first order in the angles for displacements). An object tipping about a bottom edge does not
//! move there at all (the edge is its axis), and a sliding one moves there as at the grasp, so
//! a slide tested at floor level needs no allowance for a tilt (`trees/strategies/push.yaml`).
//! A linear component whose rotation partner is unobserved is unobserved at floor level.
//!
//! # Rate windows (`window_s`)
//! A probe estimates rates as least-squares slopes over a window of sim time
//! ([`SlopeWindow`](crate::spo::SlopeWindow)); a longer window sees a smaller rate above the
//! same noise (the slope's standard deviation falls as W^-3/2 at a fixed sample period) but
//! answers later (at most one window after the onset). A rate pattern may name its own
//! `window_s` (s, a number or `$param`); the probe then keeps one window per distinct length
//! and compares each pattern with the rates over its own. Without it a pattern uses the probe's
//! window. `trees/strategies/push.yaml` tests a slow slide over 0.2 s with a margin half the
//! 0.1 s one, and the tilt patterns keep the probe's 0.1 s. A displacement pattern has no
//! window.

use serde::Deserialize;
use serde::de::{self, Deserializer, Visitor};
use std::collections::BTreeMap;
use std::fmt;

/// Names of the six motion components, in eq. (3) order.
pub const COMPONENT_NAMES: [&str; 6] = ["x", "y", "z", "alpha", "beta", "gamma"];

/// A number, or a parameter bound at run time.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A literal number.
    Number(f64),
    /// A named run-time parameter (written `$name`).
    Param(String),
}

/// Run-time parameters for key motions: name -> value (SI units, as the parameter's name says).
pub type Params = BTreeMap<String, f64>;

impl Value {
    /// The number this value stands for, with `params` bound; errors name the missing parameter.
    pub fn resolve(&self, params: &Params) -> Result<f64, String> {
        match self {
            Value::Number(v) => Ok(*v),
            Value::Param(n) => params
                .get(n)
                .copied()
                .filter(|v| v.is_finite())
                .ok_or_else(|| format!("parameter `${n}` is not bound to a finite number")),
        }
    }

    fn parse(s: &str) -> Result<Value, String> {
        let s = s.trim();
        if let Some(name) = s.strip_prefix('$') {
            let ok =
                !name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
            if ok {
                Ok(Value::Param(name.to_string()))
            } else {
                Err(format!(
                    "`{s}` is not a parameter name (letters, digits, `_`)"
                ))
            }
        } else {
            match s.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(Value::Number(v)),
                _ => Err(format!("`{s}` is neither a finite number nor `$param`")),
            }
        }
    }
}

/// One entry of a key motion.
#[derive(Clone, Debug, PartialEq)]
pub enum Entry {
    /// `*`: don't care.
    DontCare,
    /// Equal within ε (eq. 9).
    Equal(Value),
    /// Strictly greater than.
    Greater(Value),
    /// Strictly smaller than.
    Less(Value),
}

impl Entry {
    /// Parses the string form (`"*"`, `">0.01"`, `"<$p"`, `"$p"`, `"0"`).
    pub fn parse(s: &str) -> Result<Entry, String> {
        let t = s.trim();
        if t == "*" {
            Ok(Entry::DontCare)
        } else if let Some(rest) = t.strip_prefix('>') {
            Value::parse(rest).map(Entry::Greater)
        } else if let Some(rest) = t.strip_prefix('<') {
            Value::parse(rest).map(Entry::Less)
        } else {
            Value::parse(t).map(Entry::Equal).map_err(|e| {
                format!("{e}; a key-motion entry is a number, `*`, `>v`, `<v` or `$param`")
            })
        }
    }
}

struct EntryVisitor;

impl Visitor<'_> for EntryVisitor {
    type Value = Entry;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a number, \"*\", \">v\", \"<v\" or \"$param\"")
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Entry, E> {
        if v.is_finite() {
            Ok(Entry::Equal(Value::Number(v)))
        } else {
            Err(E::custom("key-motion entry must be finite"))
        }
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Entry, E> {
        Ok(Entry::Equal(Value::Number(v as f64)))
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Entry, E> {
        Ok(Entry::Equal(Value::Number(v as f64)))
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<Entry, E> {
        Entry::parse(v).map_err(E::custom)
    }
}

impl<'de> Deserialize<'de> for Entry {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Entry, D::Error> {
        d.deserialize_any(EntryVisitor)
    }
}

struct ValueVisitor;

impl Visitor<'_> for ValueVisitor {
    type Value = Value;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a number or \"$param\"")
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Value, E> {
        if v.is_finite() {
            Ok(Value::Number(v))
        } else {
            Err(E::custom("value must be finite"))
        }
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Value, E> {
        Ok(Value::Number(v as f64))
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Value, E> {
        Ok(Value::Number(v as f64))
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<Value, E> {
        Value::parse(v).map_err(E::custom)
    }
}

impl<'de> Deserialize<'de> for Value {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Value, D::Error> {
        d.deserialize_any(ValueVisitor)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPattern {
    v: [Entry; 6],
    #[serde(default)]
    epsilon: Option<Value>,
    #[serde(default)]
    at: Level,
    #[serde(default)]
    window_s: Option<Value>,
}

/// Where a pattern's linear components are taken (module doc, "Where the linear components are
/// taken").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Level {
    /// At the grasp, as the probe measures (default).
    #[default]
    Grasp,
    /// At floor level below the grasp: `ẋ − h β̇`, `ẏ + h α̇`, with h = `$grasp_height`.
    Floor,
}

/// Parameter a probe binds to the grasp height above the floor, m; `at: floor` patterns need it.
pub const GRASP_HEIGHT_PARAM: &str = "grasp_height";

/// A key-motion pattern: six entries and the ε of eq. (9).
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(try_from = "RawPattern")]
pub struct Pattern {
    /// Entries in `(x, y, z, α, β, γ)` order.
    pub v: [Entry; 6],
    /// ε of eq. (9); present whenever an entry is an equality.
    pub epsilon: Option<Value>,
    /// Where the linear components are taken (default: at the grasp).
    pub at: Level,
    /// The least-squares window of the rates this pattern is compared with, s (module doc,
    /// "Rate windows"); `None`: the probe's own window.
    pub window_s: Option<Value>,
}

impl TryFrom<RawPattern> for Pattern {
    type Error = String;
    fn try_from(r: RawPattern) -> Result<Pattern, String> {
        if r.v.iter().all(|e| *e == Entry::DontCare) {
            return Err("a key motion with every entry `*` proves nothing".into());
        }
        let has_eq = r.v.iter().any(|e| matches!(e, Entry::Equal(_)));
        if has_eq && r.epsilon.is_none() {
            return Err("a key motion with equality entries needs `epsilon` (eq. 9)".into());
        }
        if let Some(Value::Number(e)) = r.epsilon
            && e <= 0.0
        {
            return Err(format!("epsilon {e} must be positive"));
        }
        if let Some(Value::Number(w)) = r.window_s
            && w <= 0.0
        {
            return Err(format!("window_s {w} must be positive"));
        }
        Ok(Pattern {
            v: r.v,
            epsilon: r.epsilon,
            at: r.at,
            window_s: r.window_s,
        })
    }
}

/// A measured motion sample: one optional value per component (`None` = not observed).
pub type Measured = [Option<f64>; 6];

/// A [`Pattern`] with its parameters bound to numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedPattern {
    entries: [ResolvedEntry; 6],
    epsilon: f64,
    /// Grasp height above the floor, m, for an `at: floor` pattern.
    floor_lever_m: Option<f64>,
    /// Rate window, s; `None`: the probe's own.
    window_s: Option<f64>,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum ResolvedEntry {
    DontCare,
    Equal(f64),
    Greater(f64),
    Less(f64),
}

impl Pattern {
    /// Binds the parameters. Errors name the component and the missing parameter.
    pub fn resolve(&self, params: &Params) -> Result<ResolvedPattern, String> {
        let mut entries = [ResolvedEntry::DontCare; 6];
        for (i, e) in self.v.iter().enumerate() {
            let at = |m: String| format!("component {}: {m}", COMPONENT_NAMES[i]);
            entries[i] = match e {
                Entry::DontCare => ResolvedEntry::DontCare,
                Entry::Equal(v) => ResolvedEntry::Equal(v.resolve(params).map_err(at)?),
                Entry::Greater(v) => ResolvedEntry::Greater(v.resolve(params).map_err(at)?),
                Entry::Less(v) => ResolvedEntry::Less(v.resolve(params).map_err(at)?),
            };
        }
        let epsilon = match &self.epsilon {
            Some(v) => v.resolve(params).map_err(|m| format!("epsilon: {m}"))?,
            None => f64::INFINITY,
        };
        if epsilon <= 0.0 {
            return Err(format!("epsilon {epsilon} must be positive"));
        }
        let floor_lever_m = match self.at {
            Level::Grasp => None,
            Level::Floor => Some(
                Value::Param(GRASP_HEIGHT_PARAM.into())
                    .resolve(params)
                    .map_err(|m| format!("at: floor: {m} (the probe gives no grasp height)"))?,
            ),
        };
        let window_s = match &self.window_s {
            None => None,
            Some(v) => {
                let w = v.resolve(params).map_err(|m| format!("window_s: {m}"))?;
                if w <= 0.0 {
                    return Err(format!("window_s {w} must be positive"));
                }
                Some(w)
            }
        };
        Ok(ResolvedPattern {
            entries,
            epsilon,
            floor_lever_m,
            window_s,
        })
    }
}

impl ResolvedPattern {
    /// The rate window this pattern asks for, s; `None`: the probe's own window.
    pub fn window_s(&self) -> Option<f64> {
        self.window_s
    }

    /// Whether the measured motion matches, in the sense of the module doc (eq. 9).
    pub fn matches(&self, m: &Measured) -> bool {
        let m = match self.floor_lever_m {
            None => *m,
            Some(h) => at_floor(m, h),
        };
        let mut observed_any = false;
        let mut residual2 = 0.0;
        for (e, v) in self.entries.iter().zip(m.iter()) {
            let Some(v) = *v else { continue };
            if matches!(e, ResolvedEntry::DontCare) {
                continue;
            }
            if !v.is_finite() {
                return false;
            }
            observed_any = true;
            match *e {
                ResolvedEntry::DontCare => {}
                ResolvedEntry::Equal(c) => residual2 += (v - c) * (v - c),
                ResolvedEntry::Greater(c) => {
                    if v <= c {
                        return false;
                    }
                }
                ResolvedEntry::Less(c) => {
                    if v >= c {
                        return false;
                    }
                }
            }
        }
        observed_any && residual2.sqrt() < self.epsilon
    }
}

/// The motion `m` measured at the grasp, h_m above the floor, moved to floor level below it
/// (module doc): `x − h β`, `y + h α`; a linear component whose rotation is unobserved becomes
/// unobserved.
fn at_floor(m: &Measured, h_m: f64) -> Measured {
    let mut f = *m;
    f[0] = m[0].zip(m[4]).map(|(x, beta)| x - h_m * beta);
    f[1] = m[1].zip(m[3]).map(|(y, alpha)| y + h_m * alpha);
    f
}

/// A strategy's key motion: the rate patterns of eqs. (6)-(9) and Tables I-II, optionally a
/// displacement pattern (the paper's Sec. III-B 3 implementation compares hand displacements
/// with thresholds), the probe that proves it and the verdict label that probe reports.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(from = "RawKeyMotion")]
pub struct KeyMotion {
    /// Name of the SPO that proves this key motion, e.g. `tilt_slide` or `leaving_floor`.
    pub probe: String,
    /// Verdict label the probe reports when this key motion matches, e.g. `slide`.
    pub verdict: String,
    /// Patterns over the object velocity (m/s, rad/s), eqs. (6)-(9): the key motion matches by
    /// rate when any of them does (YAML: one pattern, or a list of them, typically the same
    /// motion over windows of different lengths; module doc, "Rate windows"). Empty: none.
    pub rate: Vec<Pattern>,
    /// Pattern over the object displacement since the probe started (m, rad), Sec. III-B 3.
    pub displacement: Option<Pattern>,
}

/// `rate:` in YAML: one pattern or a list of them.
struct OneOrMany(Vec<Pattern>);

struct OneOrManyVisitor;

impl<'de> Visitor<'de> for OneOrManyVisitor {
    type Value = OneOrMany;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a rate pattern `{ v: [...], ... }` or a list of them")
    }
    fn visit_map<A: de::MapAccess<'de>>(self, map: A) -> Result<OneOrMany, A::Error> {
        Pattern::deserialize(de::value::MapAccessDeserializer::new(map)).map(|p| OneOrMany(vec![p]))
    }
    fn visit_seq<A: de::SeqAccess<'de>>(self, mut seq: A) -> Result<OneOrMany, A::Error> {
        let mut v = Vec::new();
        while let Some(p) = seq.next_element::<Pattern>()? {
            v.push(p);
        }
        if v.is_empty() {
            return Err(de::Error::custom(
                "an empty `rate` list proves nothing; leave `rate` out instead",
            ));
        }
        Ok(OneOrMany(v))
    }
}

impl<'de> Deserialize<'de> for OneOrMany {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<OneOrMany, D::Error> {
        d.deserialize_any(OneOrManyVisitor)
    }
}

/// A displacement pattern: a [`Pattern`] without `window_s` (refused where it is written).
#[derive(Deserialize)]
#[serde(try_from = "Pattern")]
struct DisplacementPattern(Pattern);

impl TryFrom<Pattern> for DisplacementPattern {
    type Error = String;
    fn try_from(p: Pattern) -> Result<DisplacementPattern, String> {
        if p.window_s.is_some() {
            return Err(
                "`window_s` belongs to a rate pattern; a displacement pattern has no window".into(),
            );
        }
        Ok(DisplacementPattern(p))
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawKeyMotion {
    probe: String,
    verdict: String,
    #[serde(default)]
    rate: Option<OneOrMany>,
    #[serde(default)]
    displacement: Option<DisplacementPattern>,
}

impl From<RawKeyMotion> for KeyMotion {
    fn from(r: RawKeyMotion) -> KeyMotion {
        KeyMotion {
            probe: r.probe,
            verdict: r.verdict,
            rate: r.rate.map_or_else(Vec::new, |r| r.0),
            displacement: r.displacement.map(|d| d.0),
        }
    }
}
