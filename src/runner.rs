//! The run loop: tick, record the trace, advance the world, until the root completes, the
//! robot falls, or the sim-time cap is reached.

use std::io::Write;

use haul_engine::{Status, Tree, Value};
use serde_json::{Map, Value as Json, json};

use crate::world::World;

/// Settings of one run.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// Tick period, s (> 0).
    pub dt_s: f64,
    /// Simulation-time cap, s: past it the tree is halted and the run fails.
    pub max_time_s: f64,
}

/// How a run ended.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// `Success` only if the root returned success.
    pub status: Status,
    /// Why the run stopped, in words.
    pub reason: String,
    /// Simulation time of the last tick, s.
    pub sim_time_s: f64,
    /// Ticks done.
    pub ticks: u64,
    /// Whether the robot fell.
    pub fell: bool,
    /// The main-tree blackboard key `strategy`, if the tree set it to a string.
    pub strategy: Option<String>,
    /// The main tree's blackboard at the end of the run: every key that holds a value, as
    /// JSON (see `docs/trace-format.md` for the value forms). Subtree-private keys are left out.
    pub blackboard: Map<String, Json>,
    /// The world's extra summary fields.
    pub extra: Map<String, Json>,
}

/// Writes trace events as JSON lines (see `docs/trace-format.md`).
pub fn write_events<C>(tree: &mut Tree<C>, out: &mut dyn Write) -> std::io::Result<()> {
    for e in tree.take_events() {
        serde_json::to_writer(&mut *out, &tree.event_json(&e))?;
        out.write_all(b"\n")?;
    }
    Ok(())
}

/// Runs `tree` in `world`. Errors are I/O errors of the trace or failures of the world.
pub fn run<C>(
    tree: &mut Tree<C>,
    world: &mut dyn World<C>,
    opts: &RunOptions,
    mut trace: Option<&mut dyn Write>,
) -> Result<Outcome, String> {
    if !(opts.dt_s.is_finite() && opts.dt_s > 0.0) {
        return Err(format!(
            "tick period must be a positive number of seconds, got {}",
            opts.dt_s
        ));
    }
    tree.set_tracing(trace.is_some());
    let mut k: u64 = 0;
    let (status, reason) = loop {
        // Time is k * dt (not a running sum) so that timers of k * dt fire on their tick.
        let t = k as f64 * opts.dt_s;
        let s = tree.tick(t, world.context());
        if let Some(w) = trace.as_deref_mut() {
            write_events(tree, w).map_err(|e| format!("cannot write the trace: {e}"))?;
        }
        if s != Status::Running {
            break (s, format!("the root returned {s}"));
        }
        if world.fell() {
            tree.halt(world.context());
            break (Status::Failure, "the robot fell".to_string());
        }
        let next = (k + 1) as f64 * opts.dt_s;
        if next > opts.max_time_s {
            tree.halt(world.context());
            break (
                Status::Failure,
                format!(
                    "sim time would pass --max-time {} s; the tree was halted",
                    opts.max_time_s
                ),
            );
        }
        world
            .advance(opts.dt_s)
            .map_err(|e| format!("the world failed at t = {next} s: {e}"))?;
        k += 1;
    };
    let mut extra = world.report();
    add_goal_fields(tree.blackboard(), &mut extra);
    if let Some(w) = trace {
        write_events(tree, w).map_err(|e| format!("cannot write the trace: {e}"))?;
        write_spo_events(&extra, opts.dt_s, w)
            .map_err(|e| format!("cannot write the trace: {e}"))?;
    }
    let strategy = match tree.blackboard().get_by_name("strategy") {
        Some(Value::Str(s)) => Some(s.to_string()),
        _ => None,
    };
    let blackboard = tree
        .blackboard()
        .main_entries()
        .map(|(k, v)| (k.to_string(), v.to_json()))
        .collect();
    Ok(Outcome {
        status: if status == Status::Success {
            Status::Success
        } else {
            Status::Failure
        },
        reason,
        sim_time_s: k as f64 * opts.dt_s,
        ticks: tree.tick_count(),
        fell: world.fell(),
        strategy,
        blackboard,
        extra,
    })
}

/// `goal_m` (the blackboard's `goal` as [x, y], null without one) and `goal_error_m` (the
/// horizontal distance of the object's final frame origin, the world's `object_position_m`,
/// from it), when the world reports an object.
fn add_goal_fields(bb: &haul_engine::Blackboard, extra: &mut Map<String, Json>) {
    let Some(pos) = extra
        .get("object_position_m")
        .and_then(|p| p.as_array())
        .cloned()
    else {
        return;
    };
    let goal = match bb.get_by_name("goal") {
        Some(Value::Str(s)) => haul_behaviors::leaves::execute_strategy::parse_goal(s)
            .ok()
            .flatten(),
        _ => None,
    };
    match goal {
        Some(g) => {
            let x = pos.first().and_then(Json::as_f64).unwrap_or(f64::NAN);
            let y = pos.get(1).and_then(Json::as_f64).unwrap_or(f64::NAN);
            extra.insert("goal_m".into(), json!([g.x, g.y]));
            extra.insert("goal_error_m".into(), json!((x - g.x).hypot(y - g.y)));
        }
        None => {
            extra.insert("goal_m".into(), Json::Null);
            extra.insert("goal_error_m".into(), Json::Null);
        }
    }
}

/// Writes one `spo` trace line per entry of the world's `spo` summary field (the SPO verdicts
/// timed against the simulator's ground truth, see `docs/trace-format.md`). They come after
/// the last tick's events: the world times a verdict from its record at the end of the run.
/// `tick` is the tick of the verdict time (`t = (tick - 1) * dt_s`).
fn write_spo_events(
    extra: &Map<String, Json>,
    dt_s: f64,
    out: &mut dyn Write,
) -> std::io::Result<()> {
    let Some(Json::Array(entries)) = extra.get("spo") else {
        return Ok(());
    };
    for e in entries {
        let Json::Object(fields) = e else { continue };
        let t = fields.get("time_s").and_then(Json::as_f64);
        let mut line = Map::new();
        line.insert("event".into(), json!("spo"));
        line.insert(
            "tick".into(),
            t.map_or(Json::Null, |t| json!((t / dt_s).round() as u64 + 1)),
        );
        line.insert("t".into(), t.map_or(Json::Null, |t| json!(t)));
        for k in ["probe", "verdict", "start_s", "event_s", "latency_s"] {
            line.insert(k.into(), fields.get(k).cloned().unwrap_or(Json::Null));
        }
        line.insert(
            "physical_event".into(),
            fields.get("event").cloned().unwrap_or(Json::Null),
        );
        serde_json::to_writer(&mut *out, &Json::Object(line))?;
        out.write_all(b"\n")?;
    }
    Ok(())
}

impl Outcome {
    /// The JSON summary (`status`, `strategy`, `sim_time_s`, `wall_time_s`, `ticks`, `fell`,
    /// `reason`, `blackboard`, then the world's fields).
    pub fn to_json(&self, wall_time_s: f64) -> Json {
        let mut m = Map::new();
        m.insert(
            "status".into(),
            json!(if self.status == Status::Success {
                "success"
            } else {
                "failure"
            }),
        );
        m.insert(
            "strategy".into(),
            self.strategy.as_ref().map_or(Json::Null, |s| json!(s)),
        );
        m.insert("sim_time_s".into(), json!(self.sim_time_s));
        m.insert("wall_time_s".into(), json!(wall_time_s));
        m.insert("ticks".into(), json!(self.ticks));
        m.insert("fell".into(), json!(self.fell));
        m.insert("reason".into(), json!(self.reason));
        m.insert("blackboard".into(), Json::Object(self.blackboard.clone()));
        for (k, v) in &self.extra {
            m.entry(k.clone()).or_insert_with(|| v.clone());
        }
        Json::Object(m)
    }

    /// The human summary's items, `(label, value)`, in print order; an item with nothing to
    /// say is left out (never `null` or empty). New items are one line each here.
    pub fn summary_items(&self, wall_time_s: f64) -> Vec<SummaryItem> {
        let mut items: Vec<SummaryItem> = Vec::new();
        if let Some(s) = self.decided() {
            items.push(("strategy", s));
        }
        if let Some(e) = self.executed() {
            items.push(("executed", e));
        }
        if let Some(o) = self.object_motion() {
            items.push(("object", o));
        }
        if let Some(g) = self.goal_line() {
            items.push(("goal", g));
        }
        if let Some(r) = self.robot_motion() {
            items.push(("robot", r));
        }
        items.push((
            "time",
            format!(
                "{:.2} s simulated in {} ticks, {:.1} s wall",
                self.sim_time_s, self.ticks, wall_time_s
            ),
        ));
        items
    }

    /// `goal: (x, y) m, the object ended E m from it`, when the run had a goal.
    fn goal_line(&self) -> Option<String> {
        let g = self.extra.get("goal_m")?.as_array()?;
        let e = self.extra.get("goal_error_m")?.as_f64()?;
        let (x, y) = (g.first()?.as_f64()?, g.get(1)?.as_f64()?);
        Some(format!(
            "({x:.3}, {y:.3}) m; the object's origin ended {e:.3} m from it"
        ))
    }

    /// `robot: walked N footsteps, the waist moved ... and turned ...`, when it stepped.
    fn robot_motion(&self) -> Option<String> {
        let steps = self.extra.get("steps")?.as_u64()?;
        if steps == 0 {
            return None;
        }
        let d = self.extra.get("robot_displacement_m")?.as_array()?;
        let (x, y) = (d.first()?.as_f64()?, d.get(1)?.as_f64()?);
        let yaw = self.extra.get("robot_yaw_rad")?.as_f64()?;
        Some(format!(
            "walked {steps} footsteps; the waist moved {:.3} m (x {x:+.3}, y {y:+.3} m) and turned {:+.1} deg",
            x.hypot(y),
            yaw.to_degrees()
        ))
    }

    /// The last line of the human summary, stable for scripts: `SUCCESS: WHY` or
    /// `FAILURE: WHY`, where WHY on a failure starts with the mission's own reason (the
    /// failing leaf's note, e.g. `mission_failure`'s "still everywhere: ...") when there is one.
    pub fn to_line(&self) -> String {
        if self.status == Status::Success {
            return format!("SUCCESS: {}", self.reason);
        }
        match self.failure_cause() {
            Some((t, cause)) => format!("FAILURE: {cause} (at {t} s); {}", self.reason),
            None => format!("FAILURE: {}", self.reason),
        }
    }

    /// The human summary: one `label: value` line per item, then [`Outcome::to_line`].
    pub fn to_text(&self, wall_time_s: f64) -> String {
        render_text(&self.summary_items(wall_time_s), &self.to_line())
    }

    /// The world's notes as `(time, text)` (`"12.34 s: leaf: text"` in the report).
    fn notes(&self) -> Vec<(&str, &str)> {
        let Some(Json::Array(notes)) = self.extra.get("notes") else {
            return Vec::new();
        };
        notes
            .iter()
            .filter_map(Json::as_str)
            .map(|n| n.split_once(" s: ").unwrap_or(("?", n)))
            .collect()
    }

    /// On a failure: the note that says why (the last `mission_failure` note, else the last
    /// note of all).
    fn failure_cause(&self) -> Option<(&str, &str)> {
        let notes = self.notes();
        let pick = notes
            .iter()
            .rev()
            .find(|(_, n)| n.starts_with("mission_failure: "))
            .or(notes.last())?;
        Some((
            pick.0,
            pick.1.strip_prefix("mission_failure: ").unwrap_or(pick.1),
        ))
    }

    /// `push, proved by tilt_slide = slide at 13.71 s (...)`, from `{strategy}` and the SPO
    /// verdicts.
    fn decided(&self) -> Option<String> {
        let verdicts: Vec<String> = match self.extra.get("spo") {
            Some(Json::Array(v)) => v
                .iter()
                .map(|e| {
                    let mut s = format!(
                        "{} = {} at {:.2} s",
                        e["probe"].as_str().unwrap_or("?"),
                        e["verdict"].as_str().unwrap_or("?"),
                        e["time_s"].as_f64().unwrap_or(f64::NAN)
                    );
                    if let (Some(ev), Some(l)) = (e["event"].as_str(), e["latency_s"].as_f64()) {
                        s.push_str(&format!(", {l:.2} s after the {ev} began"));
                    }
                    s
                })
                .collect(),
            _ => Vec::new(),
        };
        let probes = (!verdicts.is_empty()).then(|| format!("probes: {}", verdicts.join("; ")));
        let strategy = self.strategy.as_ref().filter(|s| !s.trim().is_empty());
        match (strategy, probes) {
            (Some(s), Some(p)) => Some(format!("{s} ({p})")),
            (Some(s), None) => Some(s.clone()),
            (None, Some(p)) => Some(format!("none proved ({p})")),
            (None, None) => None,
        }
    }

    /// The last `execute_strategy` note, without the object's believed pose.
    fn executed(&self) -> Option<String> {
        let notes = self.notes();
        let (_, n) = notes
            .iter()
            .rev()
            .find(|(_, n)| n.starts_with("execute_strategy: "))?;
        let n = n.strip_prefix("execute_strategy: ").unwrap_or(n);
        let cut = [", object believed", "; object believed"]
            .iter()
            .filter_map(|p| n.find(p))
            .min()
            .unwrap_or(n.len());
        Some(n[..cut].to_string())
    }

    /// `moved 0.187 m (x +0.187, y +0.000, z -0.000 m), tilted 0.0 deg, raised at most 0.0 mm`.
    fn object_motion(&self) -> Option<String> {
        let d: Vec<f64> = self
            .extra
            .get("object_displacement_m")?
            .as_array()?
            .iter()
            .filter_map(Json::as_f64)
            .collect();
        // Rounded first, so that a -0.0001 m drift prints +0.000, not -0.000.
        let r = |v: f64| (v * 1000.0).round() / 1000.0 + 0.0;
        let [x, y, z] = [r(*d.first()?), r(*d.get(1)?), r(*d.get(2)?)];
        let mut s = format!(
            "moved {:.3} m (x {x:+.3}, y {y:+.3}, z {z:+.3} m)",
            x.hypot(y)
        );
        if let Some(t) = self.extra.get("object_tilt_deg").and_then(Json::as_f64) {
            s.push_str(&format!(", tilted {t:.1} deg"));
        }
        if let Some(l) = self.extra.get("object_max_lift_m").and_then(Json::as_f64) {
            s.push_str(&format!(", raised at most {:.1} mm", 1000.0 * l));
        }
        if let Some(l) = self.extra.get("object_lift_m").and_then(Json::as_f64)
            && l > 0.0005
        {
            s.push_str(&format!(" ({:.1} mm at the end)", 1000.0 * l));
        }
        Some(s)
    }
}

/// One item of the human summary: a label and its value in words.
pub type SummaryItem = (&'static str, String);

/// `label: value` lines, then `last`.
pub fn render_text(items: &[SummaryItem], last: &str) -> String {
    let mut out = String::new();
    for (label, value) in items {
        out.push_str(&format!("{label}: {value}\n"));
    }
    out.push_str(last);
    out
}
