//! Building located YAML-shaped values from XML attributes: scalars at the attribute's
//! position, and BehaviorTree.CPP's `;`-separated lists and poses.

use super::xml_dom::XAttr;
use super::yaml::{YKind, YNode};

/// A scalar (plain, so numbers and bools parse as in YAML, unless it would read as null).
pub(crate) fn sc(text: &str, line: u32, col: u32) -> YNode {
    let plain = !matches!(text, "" | "~" | "null" | "Null" | "NULL");
    YNode {
        kind: YKind::Scalar {
            text: text.to_string(),
            plain,
            quote: super::yaml::XML_QUOTE,
        },
        line,
        col,
    }
}

/// The attribute's value as a scalar at its position.
pub(crate) fn at(a: &XAttr) -> YNode {
    sc(&a.value, a.line, a.col)
}

/// A mapping at a position.
pub(crate) fn map(entries: Vec<(YNode, YNode)>, line: u32, col: u32) -> YNode {
    YNode {
        kind: YKind::Map(entries),
        line,
        col,
    }
}

/// A sequence at a position.
pub(crate) fn seq(items: Vec<YNode>, line: u32, col: u32) -> YNode {
    YNode {
        kind: YKind::Seq(items),
        line,
        col,
    }
}

/// True for `{key}` references.
pub(crate) fn is_ref(v: &str) -> bool {
    v.starts_with('{') && v.ends_with('}')
}

/// `a;b;c` as a list of scalars (BehaviorTree.CPP's `convertFromString` convention).
pub(crate) fn split(a: &XAttr) -> YNode {
    let items = a
        .value
        .split(';')
        .map(|s| sc(s.trim(), a.line, a.col))
        .collect();
    seq(items, a.line, a.col)
}

/// `x;y;z` or `x;y;z;roll;pitch;yaw` as a pose mapping.
pub(crate) fn pose(a: &XAttr) -> YNode {
    let parts: Vec<&str> = a.value.split(';').map(str::trim).collect();
    if parts.len() != 3 && parts.len() != 6 {
        return at(a);
    }
    let v = |s: &[&str]| {
        seq(
            s.iter().map(|x| sc(x, a.line, a.col)).collect(),
            a.line,
            a.col,
        )
    };
    let mut m = vec![(sc("xyz", a.line, a.col), v(&parts[..3]))];
    if parts.len() == 6 {
        m.push((sc("rpy", a.line, a.col), v(&parts[3..])));
    }
    map(m, a.line, a.col)
}

/// A value whose type is inferred (initial values, subtree literals): lists by `;`.
pub(crate) fn inferred(a: &XAttr) -> YNode {
    if is_ref(&a.value) || !a.value.contains(';') {
        return at(a);
    }
    if a.value.split(';').count() == 6 {
        return pose(a);
    }
    split(a)
}
