//! Node-name conventions and "closest known name" hints.
//!
//! Node types are snake_case (`reactive_sequence`, `probe_lift`). Authors coming from
//! BehaviorTree.CPP write PascalCase (`ReactiveSequence`); the hint compares names with case,
//! `_` and `-` removed, so either spelling finds the snake_case name.

/// True for `lower_snake_case` identifiers (ASCII letters, digits, single underscores).
pub fn is_snake_case(s: &str) -> bool {
    !s.is_empty()
        && s.starts_with(|c: char| c.is_ascii_lowercase())
        && s.chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
        && !s.contains("__")
        && !s.ends_with('_')
}

fn normalize(s: &str) -> String {
    s.chars()
        .filter(|c| *c != '_' && *c != '-')
        .flat_map(char::to_lowercase)
        .collect()
}

fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != *cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// The candidate closest to `name` (ignoring case, `_` and `-`), if it is close enough to be a
/// plausible typo: an exact match after normalising, or an edit distance of at most a third of
/// the name's length (at least 1... at most 3 edits).
pub fn closest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let n = normalize(name);
    if n.chars().count() > 64 {
        return None;
    }
    let mut best: Option<(usize, &str)> = None;
    for c in candidates {
        let d = levenshtein(&n, &normalize(c));
        if best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, c));
        }
    }
    let limit = (n.chars().count() / 3).clamp(1, 3);
    best.filter(|(d, _)| *d <= limit).map(|(_, c)| c)
}

/// A looser [`closest`] for a value chosen from a short list (an enum, a strategy name): the
/// [`closest`] name if there is one, else one that starts the value or that the value starts
/// (at least 3 characters: `push_farr` -> `push`), else one with the same letters in another
/// order (`lfit` -> `lift`).
pub fn closest_value<'a>(
    name: &str,
    candidates: impl IntoIterator<Item = &'a str> + Clone,
) -> Option<&'a str> {
    if let Some(c) = closest(name, candidates.clone()) {
        return Some(c);
    }
    let n = normalize(name);
    let sorted = |s: &str| {
        let mut v: Vec<char> = s.chars().collect();
        v.sort_unstable();
        v
    };
    let mut best: Option<&str> = None;
    for c in candidates.clone() {
        let m = normalize(c);
        let prefix = m.len() >= 3 && n.len() >= 3 && (n.starts_with(&m) || m.starts_with(&n));
        if prefix && best.is_none_or(|b| normalize(b).len() < m.len()) {
            best = Some(c);
        }
    }
    best.or_else(|| {
        candidates
            .into_iter()
            .find(|c| n.len() >= 3 && sorted(&normalize(c)) == sorted(&n))
    })
}

/// `snake_case` spelling of a PascalCase or camelCase name (`ReactiveSequence` ->
/// `reactive_sequence`).
pub fn to_snake_case(s: &str) -> String {
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if c.is_ascii_uppercase() {
            if i > 0 && !out.ends_with('_') {
                out.push('_');
            }
            out.push(c.to_ascii_lowercase());
        } else if c == '-' {
            out.push('_');
        } else {
            out.push(c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closest_value_finds_prefixes_and_transpositions_but_not_strangers() {
        let names = ["lift", "pivot", "push", "tilt7", "tumble"];
        assert_eq!(closest_value("push_farr", names), Some("push"));
        assert_eq!(closest_value("lfit", names), Some("lift"));
        assert_eq!(closest_value("tumbel", names), Some("tumble"));
        assert_eq!(closest_value("pusj", names), Some("push"));
        assert_eq!(closest_value("carry", names), None);
        assert_eq!(closest_value("pu", names), None);
    }
}
