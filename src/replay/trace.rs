//! The run's trace, as the replay reads it: the JSON lines `--trace` writes
//! (`docs/trace-format.md`), captured in memory while the tree runs, turned into compact status
//! changes, blackboard writes and timeline markers.

use std::collections::HashMap;

use haul_engine::NodeInfo;
use serde_json::{Value, json};

/// Status names in their code order: a status change is stored as `[t_ms, node, code]`.
pub const STATUS_CODES: [&str; 5] = ["idle", "running", "success", "failure", "skipped"];

/// What the replay keeps of a trace.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TraceLog {
    /// Status changes in trace order: `[t_ms, node index, status code]` ([`STATUS_CODES`]).
    pub status: Vec<[i64; 3]>,
    /// Blackboard writes in trace order: `[t_ms, key, value]`.
    pub writes: Vec<Value>,
    /// Markers for the timeline: `{t_s, kind, label}`.
    pub markers: Vec<Value>,
    /// Lines that were not JSON or lacked a field (counted, never fatal).
    pub skipped_lines: usize,
}

fn t_ms(v: &Value) -> Option<i64> {
    let t = v.get("t")?.as_f64()?;
    t.is_finite().then(|| (t * 1000.0).round() as i64)
}

/// A timeline marker.
pub fn marker(t_s: f64, kind: &str, label: impl Into<String>) -> Value {
    json!({"t_s": (t_s * 1000.0).round() / 1000.0, "kind": kind, "label": label.into()})
}

/// Reads the captured trace `jsonl` of a tree whose nodes are `nodes`.
///
/// Markers: each SPO verdict (`verdict`), each write of `strategy` (`decision`), each
/// `cycles_done` write above 0 (`cycle`: a strategy cycle done), each write of `motion_error`
/// to an `exec_failure` key (`motion`), and each grasp after the first (`regrasp`: a `grasp`
/// leaf, or a node whose path names a regrasp, starting to run).
pub fn parse_trace(jsonl: &[u8], nodes: &[NodeInfo]) -> TraceLog {
    let index: HashMap<&str, usize> = nodes
        .iter()
        .enumerate()
        .map(|(i, n)| (n.path.as_str(), i))
        .collect();
    let mut log = TraceLog::default();
    let mut grasps = 0usize;
    for line in jsonl.split(|b| *b == b'\n') {
        if line.iter().all(u8::is_ascii_whitespace) {
            continue;
        }
        let Ok(v) = serde_json::from_slice::<Value>(line) else {
            log.skipped_lines += 1;
            continue;
        };
        let Some(t) = t_ms(&v) else {
            log.skipped_lines += 1;
            continue;
        };
        let t_s = t as f64 / 1000.0;
        match v.get("event").and_then(Value::as_str) {
            Some("status") => {
                let node = v
                    .get("node")
                    .and_then(Value::as_str)
                    .and_then(|p| index.get(p));
                let to = v.get("to").and_then(Value::as_str);
                let code = to.and_then(|s| STATUS_CODES.iter().position(|c| *c == s));
                let (Some(&node), Some(code)) = (node, code) else {
                    log.skipped_lines += 1;
                    continue;
                };
                log.status.push([t, node as i64, code as i64]);
                let n = &nodes[node];
                if code == 1 && (n.type_name == "grasp") {
                    grasps += 1;
                    if grasps > 1 {
                        log.markers
                            .push(marker(t_s, "regrasp", format!("re-grasp ({})", n.path)));
                    }
                }
            }
            Some("write") => {
                let key = v.get("key").and_then(Value::as_str).unwrap_or("?");
                let value = v.get("value").cloned().unwrap_or(Value::Null);
                let leaf = key.rsplit('/').next().unwrap_or(key);
                match (leaf, &value) {
                    ("strategy", Value::String(s)) => {
                        log.markers
                            .push(marker(t_s, "decision", format!("strategy: {s}")));
                    }
                    ("cycles_done", Value::Number(n)) if n.as_i64().is_some_and(|c| c > 0) => {
                        log.markers
                            .push(marker(t_s, "cycle", format!("cycle {n} done")));
                    }
                    ("exec_failure", Value::String(s)) if s == "motion_error" => {
                        log.markers
                            .push(marker(t_s, "motion", "execution: motion error"));
                    }
                    _ => {}
                }
                log.writes.push(json!([t, key, value]));
            }
            Some("spo") => {
                let probe = v.get("probe").and_then(Value::as_str).unwrap_or("probe");
                let verdict = v.get("verdict").and_then(Value::as_str).unwrap_or("?");
                log.markers
                    .push(marker(t_s, "verdict", format!("{probe}: {verdict}")));
            }
            _ => log.skipped_lines += 1,
        }
    }
    log
}

#[cfg(test)]
mod tests {
    use super::*;

    fn node(path: &str, type_name: &str) -> NodeInfo {
        NodeInfo {
            path: path.into(),
            type_name: type_name.into(),
            name: None,
            tree_name: None,
            depth: 0,
            children: vec![],
            kind: "leaf",
        }
    }

    #[test]
    fn statuses_writes_and_markers_come_out_of_the_lines_and_junk_is_skipped() {
        let nodes = [node("Main", "sequence"), node("Main/grasp", "grasp")];
        let text = br#"{"event":"status","tick":1,"t":0.0,"node":"Main","type":"sequence","from":"idle","to":"running","cause":"tick"}
{"event":"status","tick":1,"t":0.0,"node":"Main/grasp","type":"grasp","from":"idle","to":"running","cause":"tick"}
not json
{"event":"status","tick":2,"t":0.01,"node":"Nope","to":"running"}
{"event":"write","tick":3,"t":0.02,"key":"strategy","value":"push"}
{"event":"write","tick":4,"t":0.03,"key":"Main/x/cycles_done","value":2}
{"event":"status","tick":5,"t":0.04,"node":"Main/grasp","type":"grasp","from":"idle","to":"running","cause":"tick"}
{"event":"spo","tick":6,"t":0.05,"probe":"tilt_slide","verdict":"slide"}
"#;
        let log = parse_trace(text, &nodes);
        assert_eq!(log.status, vec![[0, 0, 1], [0, 1, 1], [40, 1, 1]]);
        assert_eq!(log.writes.len(), 2);
        let kinds: Vec<&str> = log
            .markers
            .iter()
            .map(|m| m["kind"].as_str().unwrap())
            .collect();
        assert_eq!(kinds, ["decision", "cycle", "regrasp", "verdict"]);
        assert_eq!(log.skipped_lines, 2);
    }
}
