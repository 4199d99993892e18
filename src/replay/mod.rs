//! `bt-run --replay FILE.html`: one self-contained HTML file that replays a mission.
//!
//! The page shows the robot and the object in 3-D (three.js, inlined from `vendor/three/`),
//! the tree with every node coloured by its status at the cursor and the blackboard then, and
//! a timeline with markers and plots. It needs no network and no server: open it in a browser.
//!
//! The data is one JSON object inside the page (`<script type="application/json"
//! id="haul-replay-data">`), format `haul-replay/1`:
//!
//! | field | what |
//! |---|---|
//! | `format`, `haul_version`, `tree`, `object`, `seed`, `noise` | what made the file |
//! | `status`, `reason`, `sim_time_s` | how the run ended (`null` if it errored) |
//! | `nodes` | the tree in pre-order: `{path, type, name, tree, depth, children, kind}` (`tree`: a subtree's tree; [`haul_engine::NodeInfo`]) |
//! | `status_changes` | `[t_ms, node, code]` in trace order, codes in [`trace::STATUS_CODES`] |
//! | `blackboard_start`, `writes` | the blackboard before the first tick, then `[t_ms, key, value]` |
//! | `markers` | `{t_s, kind, label}`: `verdict`, `decision`, `cycle`, `regrasp`, `motion`, `note` |
//! | `scene` | robot links and their primitives, the soles, the object's boxes ([`scene`]) |
//! | `frames` | poses and signals at 50 Hz, quantised and delta-coded ([`frames`]) |
//! | `support` | `{frame, poly_mm}`: the support polygon from that frame on ([`support`]) |
//! | `footsteps` | `{side, planned_s, t_s, xyz_mm, quat, size_mm}`: every step of every walk the controller planned, `t_s` its landing ([`support::Footstep`]; empty if the robot never walks) |
//!
//! Nothing in the file depends on the wall clock: the same run gives the same bytes.

pub mod frames;
pub mod html;
pub mod quant;
pub mod scene;
pub mod support;
pub mod trace;
pub mod world_markers;

use std::fs::OpenOptions;
use std::io::Write;
use std::path::Path;

use haul_engine::Tree;
use serde_json::{Map, Value, json};

pub use frames::Recorder;

use crate::runner::Outcome;

/// The data format's name and version, the file's `format` field.
pub const FORMAT: &str = "haul-replay/1";

/// Checks, before the run, that the replay can be written at `path`: an existing file is an
/// error unless `force` (it is never replaced silently), and the folder must exist.
pub fn check_target(path: &Path, force: bool) -> Result<(), String> {
    if path.is_dir() {
        return Err(format!("--replay `{}` is a folder", path.display()));
    }
    if path.exists() && !force {
        return Err(format!(
            "replay file `{}` exists; pass --force to overwrite it",
            path.display()
        ));
    }
    let parent = path.parent().filter(|p| !p.as_os_str().is_empty());
    if let Some(p) = parent
        && !p.is_dir()
    {
        return Err(format!(
            "cannot write the replay `{}`: folder `{}` does not exist",
            path.display(),
            p.display()
        ));
    }
    Ok(())
}

/// What made the run, for the file's header.
#[derive(Clone, Debug, PartialEq)]
pub struct Meta {
    /// The tree file as given.
    pub tree: String,
    /// `--object`, as given.
    pub object: Option<String>,
    /// `--seed`.
    pub seed: u64,
    /// `--noise`.
    pub noise: bool,
}

/// A replay being captured: the blackboard before the run and the trace lines as they come.
#[derive(Clone, Debug, Default)]
pub struct Capture {
    blackboard_start: Map<String, Value>,
    /// The trace's JSON lines, as the runner writes them.
    pub trace: Vec<u8>,
}

impl Capture {
    /// Starts a capture of `tree`'s run (call before the first tick).
    pub fn start<C>(tree: &Tree<C>) -> Self {
        Capture {
            blackboard_start: tree
                .blackboard()
                .entries()
                .filter_map(|(k, v)| Some((k.to_string(), v?.to_json())))
                .collect(),
            trace: Vec::new(),
        }
    }

    /// The whole replay's data (see the module doc). `world` is the world's
    /// [`crate::World::replay_json`].
    pub fn data<C>(
        &self,
        tree: &Tree<C>,
        world: Option<Value>,
        meta: &Meta,
        outcome: Option<&Outcome>,
    ) -> Value {
        let nodes = tree.node_infos();
        let log = trace::parse_trace(&self.trace, &nodes);
        let mut markers = log.markers;
        let mut d = json!({
            "format": FORMAT,
            "haul_version": env!("CARGO_PKG_VERSION"),
            "tree": meta.tree,
            "object": meta.object,
            "seed": meta.seed,
            "noise": meta.noise,
            "status": outcome.map(|o| if o.status == haul_engine::Status::Success { "success" } else { "failure" }),
            "reason": outcome.map(|o| o.reason.clone()),
            "sim_time_s": outcome.map(|o| o.sim_time_s),
            "nodes": nodes.iter().map(|n| json!({
                "path": n.path, "type": n.type_name, "name": n.name, "tree": n.tree_name,
                "depth": n.depth, "children": n.children, "kind": n.kind,
            })).collect::<Vec<_>>(),
            "status_changes": log.status,
            "blackboard_start": self.blackboard_start,
            "writes": log.writes,
        });
        let m = d.as_object_mut().expect("a json object");
        if let Some(Value::Object(mut w)) = world {
            if let Some(Value::Array(wm)) = w.remove("world_markers") {
                markers.extend(wm);
            }
            m.extend(w);
        }
        markers.sort_by(|a, b| {
            let t = |v: &Value| v["t_s"].as_f64().unwrap_or(0.0);
            t(a).total_cmp(&t(b))
        });
        m.insert("markers".into(), Value::Array(markers));
        for k in ["scene", "frames", "support", "footsteps"] {
            m.entry(k).or_insert(Value::Null);
        }
        d
    }

    /// Writes the replay page to `path` (replacing a file only with `force`); returns its size
    /// in bytes.
    pub fn write<C>(
        &self,
        path: &Path,
        force: bool,
        tree: &Tree<C>,
        world: Option<Value>,
        meta: &Meta,
        outcome: Option<&Outcome>,
    ) -> Result<usize, String> {
        let page = html::render(&self.data(tree, world, meta, outcome));
        let mut o = OpenOptions::new();
        o.write(true);
        if force {
            o.create(true).truncate(true);
        } else {
            o.create_new(true);
        }
        o.open(path)
            .and_then(|mut f| f.write_all(page.as_bytes()))
            .map_err(|e| format!("cannot write the replay `{}`: {e}", path.display()))?;
        Ok(page.len())
    }
}

/// A writer that copies everything to an optional second writer (the `--trace` file) and
/// into a buffer (the replay's capture).
pub struct Tee<'a> {
    file: Option<&'a mut dyn Write>,
    buf: Option<&'a mut Vec<u8>>,
}

impl<'a> Tee<'a> {
    /// Tees to `file` and `buf`, either of which may be absent.
    pub fn new(file: Option<&'a mut dyn Write>, buf: Option<&'a mut Vec<u8>>) -> Self {
        Tee { file, buf }
    }

    /// The writer for the runner: `None` when there is nothing to write to.
    pub fn writer(&mut self) -> Option<&mut dyn Write> {
        if self.file.is_none() && self.buf.is_none() {
            None
        } else {
            Some(self)
        }
    }
}

impl Write for Tee<'_> {
    fn write(&mut self, data: &[u8]) -> std::io::Result<usize> {
        if let Some(f) = self.file.as_deref_mut() {
            f.write_all(data)?;
        }
        if let Some(b) = self.buf.as_deref_mut() {
            b.extend_from_slice(data);
        }
        Ok(data.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.file.as_deref_mut().map_or(Ok(()), Write::flush)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_existing_file_needs_force_and_a_missing_folder_is_an_error() {
        let dir = std::env::temp_dir().join(format!("haul-replay-check-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("r.html");
        assert!(check_target(&f, false).is_ok());
        std::fs::write(&f, "x").unwrap();
        assert!(check_target(&f, false).unwrap_err().contains("--force"));
        assert!(check_target(&f, true).is_ok());
        assert!(check_target(&dir, true).unwrap_err().contains("folder"));
        assert!(check_target(&dir.join("no/r.html"), true).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn the_tee_writes_both_sides() {
        let mut file = Vec::new();
        let mut buf = Vec::new();
        {
            let mut t = Tee::new(Some(&mut file), Some(&mut buf));
            t.writer().unwrap().write_all(b"ab").unwrap();
        }
        assert_eq!((file.as_slice(), buf.as_slice()), (&b"ab"[..], &b"ab"[..]));
        assert!(Tee::new(None, None).writer().is_none());
    }
}
