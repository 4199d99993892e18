//! The generic key-motion SPO decision (eqs. 6-9): the first strategy, in priority order, whose
//! key motion the measured object motion matches.

use crate::strategy::key_motion::{Measured, Params, ResolvedPattern};
use crate::strategy::{StrategyError, StrategySet};

/// One candidate of a probe: a strategy with its patterns bound to numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Candidate {
    /// Strategy name.
    pub strategy: String,
    /// Verdict label the probe reports for it.
    pub verdict: String,
    /// Strategy priority (lower first).
    pub priority: u32,
    rate: Vec<ResolvedPattern>,
    displacement: Option<ResolvedPattern>,
}

/// The generic matcher for one probe, built from the strategies that name it.
#[derive(Clone, Debug, PartialEq)]
pub struct KeyMotionMatcher {
    probe: String,
    candidates: Vec<Candidate>,
}

/// A matcher's verdict: the strategy matched and what it matched on.
#[derive(Clone, Debug, PartialEq)]
pub struct Match<'a> {
    /// The candidate matched.
    pub candidate: &'a Candidate,
    /// Whether a rate pattern (eqs. 6-9) matched.
    pub by_rate: bool,
    /// The window of the rate pattern that matched, s (`None`: the probe's own, or no match
    /// by rate).
    pub rate_window_s: Option<f64>,
    /// Whether the displacement pattern (Sec. III-B 3) matched.
    pub by_displacement: bool,
}

impl KeyMotionMatcher {
    /// Builds the matcher for `probe` from every strategy of `set` proved by it, binding the
    /// `$parameters` of their key motions from `params`. Errors name the strategy and the
    /// missing parameter, or say that no strategy uses the probe.
    pub fn new(
        set: &StrategySet,
        probe: &str,
        params: &Params,
    ) -> Result<KeyMotionMatcher, StrategyError> {
        let mut candidates = Vec::new();
        for s in set.for_probe(probe) {
            let Some(k) = &s.key_motion else { continue };
            let bind = |p: &Option<crate::strategy::Pattern>, what: &str| {
                p.as_ref()
                    .map(|p| p.resolve(params))
                    .transpose()
                    .map_err(|m| StrategyError::new(&s.name, format!("key_motion.{what}: {m}")))
            };
            let rate = k
                .rate
                .iter()
                .enumerate()
                .map(|(i, p)| {
                    let what = if k.rate.len() == 1 {
                        "rate".to_string()
                    } else {
                        format!("rate[{i}]")
                    };
                    p.resolve(params)
                        .map_err(|m| StrategyError::new(&s.name, format!("key_motion.{what}: {m}")))
                })
                .collect::<Result<Vec<_>, _>>()?;
            let displacement = bind(&k.displacement, "displacement")?;
            if rate.is_empty() && displacement.is_none() {
                return Err(StrategyError::new(
                    &s.name,
                    "key_motion needs a `rate` or a `displacement` pattern",
                ));
            }
            candidates.push(Candidate {
                strategy: s.name.clone(),
                verdict: k.verdict.clone(),
                priority: s.priority,
                rate,
                displacement,
            });
        }
        if candidates.is_empty() {
            return Err(StrategyError::new(probe, "no strategy names this probe"));
        }
        Ok(KeyMotionMatcher {
            probe: probe.to_string(),
            candidates,
        })
    }

    /// The probe name.
    pub fn probe(&self) -> &str {
        &self.probe
    }

    /// The candidates, in priority order.
    pub fn candidates(&self) -> &[Candidate] {
        &self.candidates
    }

    /// The distinct rate windows the candidates' patterns name, s, in increasing order (a
    /// pattern without `window_s` uses the probe's own and is not listed).
    pub fn rate_windows_s(&self) -> Vec<f64> {
        let mut w: Vec<f64> = self
            .candidates
            .iter()
            .flat_map(|c| c.rate.iter().filter_map(ResolvedPattern::window_s))
            .collect();
        w.sort_by(f64::total_cmp);
        w.dedup();
        w
    }

    /// Eq. (9) in priority order, every rate pattern compared with the same rates `rate`
    /// (a probe with one window; see [`KeyMotionMatcher::verdict_windowed`]).
    pub fn verdict(&self, rate: &Measured, displacement: &Measured) -> Option<Match<'_>> {
        self.verdict_windowed(|_| *rate, displacement)
    }

    /// Eq. (9) in priority order: the first candidate one of whose rate patterns matches the
    /// rates over its window, `rate_at(window_s)` (`None`: the probe's own window), or whose
    /// displacement pattern matches `displacement`; `None` when none does.
    pub fn verdict_windowed(
        &self,
        rate_at: impl Fn(Option<f64>) -> Measured,
        displacement: &Measured,
    ) -> Option<Match<'_>> {
        self.candidates.iter().find_map(|c| {
            let matched = c.rate.iter().find(|p| p.matches(&rate_at(p.window_s())));
            let by_rate = matched.is_some();
            let by_displacement = c
                .displacement
                .as_ref()
                .is_some_and(|p| p.matches(displacement));
            (by_rate || by_displacement).then_some(Match {
                candidate: c,
                by_rate,
                rate_window_s: matched.and_then(ResolvedPattern::window_s),
                by_displacement,
            })
        })
    }
}
