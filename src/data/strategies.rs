//! Reading a strategy directory (`trees/strategies/`, or `--strategies DIR`): every `*.yaml`
//! file is one strategy. Every error names its file (and line and column when the YAML parser
//! knows them), and all of them are reported at once: a broken file, a name or a priority used
//! twice (naming both files).

use std::fmt::Write;
use std::path::{Path, PathBuf};

use haul_behaviors::strategy::{GraspRule, Strategy, StrategySet};

/// A loaded strategy directory.
#[derive(Clone, Debug)]
pub struct LoadedStrategies {
    /// The strategies, in priority order.
    pub set: StrategySet,
    /// Each strategy's name and file, in file-name order.
    pub files: Vec<(String, PathBuf)>,
}

impl LoadedStrategies {
    /// The strategy names, sorted.
    pub fn names(&self) -> Vec<String> {
        let mut v: Vec<String> = self.files.iter().map(|(n, _)| n.clone()).collect();
        v.sort();
        v
    }

    /// The file of strategy `name`.
    pub fn file_of(&self, name: &str) -> Option<&Path> {
        self.files
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, p)| p.as_path())
    }
}

/// Loads every `*.yaml` file in `dir` (sorted by file name). The error lists every problem,
/// one per line, each starting with the file it is in.
pub fn load_strategies(dir: &Path) -> Result<LoadedStrategies, String> {
    let rd = std::fs::read_dir(dir)
        .map_err(|e| format!("cannot read the strategy folder `{}`: {e}", dir.display()))?;
    let mut paths: Vec<PathBuf> = rd
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .collect();
    paths.sort();
    if paths.is_empty() {
        return Err(format!(
            "the strategy folder `{}` has no strategy files (*.yaml)",
            dir.display()
        ));
    }
    let mut errors = Vec::new();
    let mut loaded: Vec<(Strategy, PathBuf)> = Vec::new();
    for p in paths {
        match Strategy::from_file(&p) {
            Ok(s) => {
                let shown = p.display();
                if let Some((o, op)) = loaded.iter().find(|(o, _)| o.name == s.name) {
                    errors.push(format!(
                        "{shown}: strategy name `{}` is already used by {} (`{}`); names must be unique",
                        s.name,
                        op.display(),
                        o.name
                    ));
                } else if let Some((o, op)) = loaded.iter().find(|(o, _)| o.priority == s.priority)
                {
                    errors.push(format!(
                        "{shown}: priority {} of `{}` is already used by `{}` ({}); priorities must be unique (lower is tried first)",
                        s.priority,
                        s.name,
                        o.name,
                        op.display()
                    ));
                } else {
                    loaded.push((s, p));
                }
            }
            Err(e) => errors.push(format!("{e}")),
        }
    }
    if !errors.is_empty() {
        return Err(errors.join("\n"));
    }
    let files = loaded
        .iter()
        .map(|(s, p)| (s.name.clone(), p.clone()))
        .collect();
    let set = StrategySet::new(loaded.into_iter().map(|(s, _)| s).collect())
        .map_err(|e| format!("{}: {e}", dir.display()))?;
    Ok(LoadedStrategies { set, files })
}

fn grasp_name(g: &GraspRule) -> String {
    match g {
        GraspRule::Lowest => "lowest".into(),
        GraspRule::Highest => "highest".into(),
        GraspRule::NearestCentre => "nearest_centre".into(),
        GraspRule::Named(n) => format!("named {n}"),
    }
}

/// `--list-strategies`: one line per strategy, in priority order: name, priority, the probe
/// verdict that proves it, its grasp rule, its motion's length, its file and description.
pub fn list_strategies(s: &LoadedStrategies) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{:<10} {:>8}  {:<22} {:<15} {:<21} description",
        "strategy", "priority", "proved by", "grasp", "motion"
    );
    for st in s.set.in_priority_order() {
        let proved = st
            .key_motion
            .as_ref()
            .map_or("(chosen by a tree)".to_string(), |k| {
                format!("{} = {}", k.probe, k.verdict)
            });
        let m = &st.motion;
        let motion = format!(
            "{} x {} step(s), {:.1} s",
            m.cycles,
            m.steps.len(),
            m.duration_s()
        );
        let _ = writeln!(
            out,
            "{:<10} {:>8}  {:<22} {:<15} {:<21} {}",
            st.name,
            st.priority,
            proved,
            grasp_name(&st.grasp),
            motion,
            st.description
        );
    }
    if let Some((_, p)) = s.files.first()
        && let Some(dir) = p.parent()
    {
        let _ = writeln!(out, "(from {})", dir.display());
    }
    out
}
