//! Renders the replay page: `page.html` with the style, the three.js bundle
//! (`vendor/three/`), the data and the page's scripts inlined. The scripts are plain (classic)
//! scripts that share one `HaulReplay` namespace, so the page works from `file://`.

use serde_json::Value;

const PAGE: &str = include_str!("page.html");
const STYLE: &str = include_str!("style.css");
const THREE: &str = include_str!("../../vendor/three/three-replay.min.js");
/// The page's scripts, in load order (each one concept: data decoding, 3-D view, tree,
/// plots, timeline, then the start-up that wires them).
const SCRIPTS: [&str; 6] = [
    include_str!("js/data.js"),
    include_str!("js/view3d.js"),
    include_str!("js/tree.js"),
    include_str!("js/plots.js"),
    include_str!("js/timeline.js"),
    include_str!("js/main.js"),
];

/// Escapes text for HTML element content and attribute values.
pub fn escape_html(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(c),
        }
    }
    out
}

/// JSON that is safe inside a `<script>` element: every `<` (only ever inside a JSON string)
/// becomes `\u003c`, so no `</script>` or `<!--` can end or change the element.
pub fn script_json(v: &Value) -> String {
    v.to_string().replace('<', "\\u003c")
}

/// Script text that cannot end its `<script>` element early.
fn script_text(js: &str) -> String {
    js.replace("</script", "<\\/script")
}

/// The page's title: tree, object and seed.
pub fn title(data: &Value) -> String {
    let s = |k: &str| data[k].as_str().unwrap_or("-").to_string();
    format!(
        "haul replay: {} with {}, seed {}",
        s("tree"),
        s("object"),
        data["seed"].as_u64().unwrap_or(0)
    )
}

/// The whole page for `data` (the replay's JSON, see [`super`]).
pub fn render(data: &Value) -> String {
    let mut scripts = String::new();
    for js in SCRIPTS {
        scripts.push_str("<script>\n");
        scripts.push_str(&script_text(js));
        scripts.push_str("\n</script>\n");
    }
    let parts: [(&str, String); 5] = [
        ("{{TITLE}}", escape_html(&title(data))),
        ("{{STYLE}}", STYLE.to_string()),
        ("{{THREE}}", script_text(THREE)),
        ("{{DATA}}", script_json(data)),
        ("{{SCRIPTS}}", scripts),
    ];
    // One pass over the template: inserted text is never searched for placeholders.
    let mut out = String::with_capacity(THREE.len() + 4096);
    let mut rest = PAGE;
    while let Some(i) = rest.find("{{") {
        out.push_str(&rest[..i]);
        let tail = &rest[i..];
        match parts.iter().find(|(k, _)| tail.starts_with(k)) {
            Some((k, v)) => {
                out.push_str(v);
                rest = &tail[k.len()..];
            }
            None => {
                out.push_str("{{");
                rest = &tail[2..];
            }
        }
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn data_cannot_break_out_of_its_script_and_the_title_is_escaped() {
        let d = json!({"tree": "<b>t</b>", "object": "</script><!--", "seed": 3});
        let page = render(&d);
        assert!(!page.contains("</script><!--"));
        assert!(page.contains("haul replay: &lt;b&gt;t&lt;/b&gt; with"));
        for k in ["{{TITLE}}", "{{STYLE}}", "{{DATA}}", "{{SCRIPTS}}"] {
            assert!(!page.contains(k), "{k} left in the page");
        }
        let back: Value = serde_json::from_str(&script_json(&d)).unwrap();
        assert_eq!(back, d);
    }
}
