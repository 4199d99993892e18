//! The `bt-run` command line: parsing, loading, running, printing, exit codes.

use std::fs::OpenOptions;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use clap::Parser;
use haul_behaviors::control::gait::ZmpFeedbackParams;
use haul_engine::{Loader, Registry, Status};

use crate::plot::existing_figure_files;
use crate::runner::{RunOptions, render_text, run};
use crate::world::{World, WorldHook};

const AFTER_HELP: &str = "\
Examples:
  bt-run trees/examples/hello.yaml
  bt-run trees/examples/hello.yaml --json --trace /tmp/hello.jsonl
  bt-run trees/carry.yaml --object drawer --seed 7 --max-time 120
  bt-run trees/carry.yaml --object drawer.yaml          # a catalog file name works too
  bt-run trees/carry.yaml --object tests/objects/tip_ahead.yaml   # ... and any object file
  bt-run trees/carry.yaml --object garbage_box --plot /tmp/figs
  bt-run trees/carry.yaml --object drawer --goal 2.6,0      # carry it 1 m on, until its origin is at (2.6, 0)
  bt-run trees/examples/walk.yaml --json                    # the robot alone walks 2 m and turns
  bt-run trees/decide.yaml --object pc_case --json      # decide only (probes), no execution
  bt-run trees/carry.yaml --object cupboard --replay /tmp/cupboard.html   # 3-D replay page
  bt-run trees/tumble.yaml --object panel               # tumbling, a YAML-only strategy
  bt-run trees/examples/key_motion_shove.yaml --object drawer \\
         --strategies trees/examples/key_motion/strategies     # a key motion of your own
  bt-run --list-objects                                 # the catalog, with expected strategies
  bt-run --list-strategies                              # the strategies, priorities, probes
  bt-run --list-nodes
  bt-run trees/carry.yaml --dot | dot -Tsvg > carry.svg # draws the tree; no --object needed
  bt-run /any/where/haul/trees/carry.yaml --object drawer   # data found from the tree's repository
  bt-run my_tree.yaml --root ~/haul --object drawer     # ... or from --root DIR (or HAUL_ROOT)
  bt-run trees/carry.yaml --strategies ~/my_strategies --object drawer
  bt-run trees/examples/hello.xml                       # BehaviorTree.CPP v4 XML in
  bt-run trees/carry.yaml --to-xml /tmp/carry.xml       # ... and out (Groot2 opens it)
  bt-run trees/examples/carry_fsm.yaml --check          # load and check only

Trees live in trees/ (trees/carry.yaml, trees/strategies/, trees/examples/); the format is
described in docs/tree-authoring.md (with every field of a strategy file) and the trace in
docs/trace-format.md. Objects live in objects/ (a `kinematic:` part the robot knows, a
`physical:` part only the simulator reads, which may script disturbances: `disturbances:
[{push: {start_s, duration_s, force_n, point_m}}, {add_mass: {at_s, mass_kg, point_m}}]`).

Data (robots/, objects/, trees/strategies/) comes from --root DIR, else HAUL_ROOT, else the
first folder at or above the tree file that has robots/ and objects/, else the current folder;
bt-run names the one it used on stderr and in --json (`data_root`, `data_root_from`).

Output: a few `label: value` lines (strategy and the probes that decided it, what was
executed, how far the object moved and was raised, time), then the last line, `SUCCESS: WHY`
or `FAILURE: WHY` (on a failure WHY starts with the mission's reason). With --json the last
line is one JSON object instead (README, \"The JSON summary\"). RUST_LOG=haul_engine=trace
prints every status change and blackboard write on stderr.

Exit codes:
  0  the tree succeeded
  1  the tree failed (or was halted at --max-time, or the robot fell)
  2  bad input: unreadable or invalid tree, object or strategy file, unknown object or
     strategy name, bad option, trace, figure or replay file already exists, figures or
     replay that cannot be written";

/// Runs a haul mission tree (YAML behaviour tree) in simulation time.
#[derive(Parser, Debug)]
#[command(name = "bt-run", version, about, after_help = AFTER_HELP)]
pub struct Args {
    /// The tree file: YAML, or BehaviorTree.CPP v4 XML (`.xml`). Not needed with --list-nodes.
    #[arg(
        value_name = "TREE.yaml|TREE.xml",
        required_unless_present_any = ["list_nodes", "list_objects", "list_strategies"]
    )]
    pub tree: Option<PathBuf>,
    /// Object to carry: a catalog name (drawer), a catalog file name (drawer.yaml) or a path
    /// to an object file; `--list-objects` lists the catalog.
    #[arg(long, value_name = "NAME|PATH")]
    pub object: Option<String>,
    /// The data root (robots/, objects/, trees/strategies/); by default HAUL_ROOT, else the
    /// tree file's repository, else the current folder.
    #[arg(long, value_name = "DIR")]
    pub root: Option<PathBuf>,
    /// Read the strategies from DIR (every *.yaml file) instead of the data root's
    /// trees/strategies/.
    #[arg(long, value_name = "DIR")]
    pub strategies: Option<PathBuf>,
    /// Print the object catalog (name, the strategy its statics predict, description) and exit.
    #[arg(long)]
    pub list_objects: bool,
    /// Print the strategies (name, priority, the probe verdict that proves each, grasp rule,
    /// motion) and exit.
    #[arg(long)]
    pub list_strategies: bool,
    /// Write every status change and blackboard write as JSON lines to FILE.
    #[arg(long, value_name = "FILE")]
    pub trace: Option<PathBuf>,
    /// Overwrite the --trace file, the --plot figures and the --replay file if they exist (by
    /// default an existing file is never touched).
    #[arg(long)]
    pub force: bool,
    /// After the run (also a failed one: the figures explain failures) write the paper's
    /// figures as PNG into DIR, created if missing: fig10_hand_force_z.png (Fig. 10, hand
    /// z-force in the leaving-floor probe), fig11_tilt_slide.png (Fig. 11, x_h and θ_h with
    /// their thresholds in the tilt/slide probe), fig15_hand_force.png (Fig. 15, measured
    /// against target hand force). A figure without data is skipped. Needs --object. Existing
    /// files of these names are not overwritten unless --force.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// After the run (also a failed one) write FILE.html: one self-contained page (no network
    /// needed) that replays the mission: the robot, the object, hand forces, ZMP, CoM and
    /// support polygon in 3-D (orbit camera, follow-robot toggle); the tree with every node
    /// coloured by its status at the cursor (click a node to jump to its next status change)
    /// and the blackboard then; a timeline (play, pause, 0.25x-8x, scrub) with markers for
    /// probe verdicts, cycles, re-grasps and motion errors; hand-force, x_h/θ_h and ZMP plots.
    /// Sampled at 50 Hz (under 2 MB for a 40 s mission). Needs the simulator (--object, or a
    /// robot tree in the empty world). An existing FILE is not overwritten unless --force
    /// (checked before the run).
    #[arg(long, value_name = "FILE.html")]
    pub replay: Option<PathBuf>,
    /// Print the summary as one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Print the tree as Graphviz DOT and exit without running it (no --object needed;
    /// subtree nodes show their tree's name).
    #[arg(long)]
    pub dot: bool,
    /// Load and check the tree (every error, located), print a one-line summary, and exit
    /// without running it. Robot leaves are known without --object.
    #[arg(long)]
    pub check: bool,
    /// Write the tree as BehaviorTree.CPP v4 XML (with a TreeNodesModel of the haul nodes it
    /// uses) to FILE, or to stdout without FILE, and exit without running it. An existing FILE
    /// is not overwritten unless --force.
    #[arg(long, value_name = "FILE", num_args = 0..=1)]
    pub to_xml: Option<Option<PathBuf>>,
    /// Print every node type with its ports and docs, and exit.
    #[arg(long)]
    pub list_nodes: bool,
    /// Simulation-time cap, s (a finite number > 0): the tree is halted and the run fails past it.
    #[arg(long, value_name = "SECONDS", default_value_t = 300.0,
          allow_hyphen_values = true, value_parser = parse_max_time)]
    pub max_time: f64,
    /// Carry the object so that its frame origin ends at X,Y in the world frame, m (issue 13).
    /// Sets the tree's blackboard key `goal` (trees/carry.yaml declares it; without --goal it
    /// is empty and the strategies work at arm's reach). Needs --object.
    #[arg(long, value_name = "X,Y", allow_hyphen_values = true)]
    pub goal: Option<String>,
    /// Seed for the simulator's randomness: the sensor noise and biases of --noise.
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub seed: u64,
    /// Simulate the sensors with HRP-2-class noise and per-run biases drawn from --seed
    /// (wrist F/T σ 0.3 N, bias up to ±1 N; sole F/T σ 2 N; gyro, accelerometer, encoders:
    /// see ../shared/hrp2/FACTS.md). Without it every sensor is exact. Needs --object.
    #[arg(long)]
    pub noise: bool,
    /// ZMP feedback on the CoM command while walking (Choi's CoM–ZMP regulator,
    /// behaviors/src/control/gait/zmp_feedback.rs): `off`, or gains k_zmp,k_com in 1/s. On by
    /// default at 1.0,4: with the default 0.1 s --plan-ahead it keeps the ZMP 10 mm inside the
    /// sole and survives a 120 N push (README, Walking); `off` walks on the plan alone.
    #[arg(long, value_name = "off|KP,KX", value_parser = parse_zmp_feedback)]
    pub zmp_feedback: Option<ZmpFeedbackParams>,
    /// Hand every walk to preview control this long before its first weight shift, s (default
    /// 0.1, which removes the rocking at a walk's start; 0 hands it over as it starts,
    /// README, Walking).
    #[arg(long, value_name = "SECONDS", value_parser = parse_plan_ahead)]
    pub plan_ahead: Option<f64>,
    /// Where the whole-body IK stands the feet until a strategy says otherwise (its `feet:`;
    /// lift.yaml and push.yaml say `estimate`, pivot.yaml `plan`): `off` (default) where the
    /// walk plan put them, so that where they really landed and their turning on the floor carry
    /// into the hands; `on` where the base estimate measures them (IMU and leg kinematics), each
    /// step landing on the plan's footstep (README, Walking).
    #[arg(long, value_name = "on|off", value_parser = parse_on_off)]
    pub feet_on_estimate: Option<bool>,
}

/// `on` or `off`.
pub fn parse_on_off(s: &str) -> Result<bool, String> {
    match s.trim() {
        "on" => Ok(true),
        "off" => Ok(false),
        _ => Err(format!("expected `on` or `off`, got `{s}`")),
    }
}

/// `--zmp-feedback`: `off`, or two finite gains > 0, `KP,KX`, 1/s (also `examples/walk`'s).
pub fn parse_zmp_feedback(s: &str) -> Result<ZmpFeedbackParams, String> {
    if s.trim() == "off" {
        return Ok(ZmpFeedbackParams {
            on: false,
            ..ZmpFeedbackParams::default()
        });
    }
    let k: Vec<Option<f64>> = s
        .split(',')
        .map(|x| {
            x.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite() && *v > 0.0)
        })
        .collect();
    match k[..] {
        [Some(kp), Some(kx)] => Ok(ZmpFeedbackParams {
            on: true,
            k_zmp_per_s: kp,
            k_com_per_s: kx,
            ..ZmpFeedbackParams::default()
        }),
        _ => Err(format!(
            "expected `off` or two gains > 0 in 1/s, k_zmp,k_com (e.g. 1.0,4), got `{s}`"
        )),
    }
}

/// `--plan-ahead`: a finite number of seconds, 0 to 1.6 (the preview window).
fn parse_plan_ahead(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && (0.0..=1.6).contains(&v) => Ok(v),
        _ => Err(format!(
            "expected seconds from 0 to 1.6 (the preview window), e.g. 0.1, got `{s}`"
        )),
    }
}

/// `--max-time`: a finite number of seconds > 0.
fn parse_max_time(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("`{s}` is not a number of seconds"))?;
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(format!(
            "the simulation-time cap must be a finite number of seconds > 0 (e.g. 120), got {s}"
        ))
    }
}

fn bad_input(msg: impl std::fmt::Display) -> ExitCode {
    eprintln!("bt-run: {msg}");
    ExitCode::from(2)
}

/// Parses the process arguments and runs; returns the exit code.
pub fn main_with<H: WorldHook>(hook: H) -> ExitCode {
    let args = match Args::try_parse() {
        Ok(a) => a,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    run_args(hook, &args)
}

/// Whether the tree of `args` uses nodes beyond the built-in ones (robot leaves), so that it
/// must run against the simulator even without `--object` (then in an empty world). A tree
/// that does not load at all is left to the normal path, which reports its errors.
pub fn needs_robot(args: &Args) -> bool {
    let Some(tree) = &args.tree else {
        return false;
    };
    if args.dot {
        return false;
    }
    let builtin: Registry<()> = Registry::new();
    match Loader::new(&builtin).load_file(tree) {
        Ok(_) => false,
        Err(e) => e.to_string().contains("unknown node"),
    }
}

/// Runs with already-parsed arguments.
pub fn run_args<H: WorldHook>(hook: H, args: &Args) -> ExitCode {
    let wall = Instant::now();
    let mut registry: Registry<H::Ctx> = Registry::new();
    if let Err(e) = hook.register(&mut registry) {
        return bad_input(e);
    }
    if args.list_nodes {
        print!("{}", registry.describe());
        return ExitCode::SUCCESS;
    }
    for (asked, list) in [
        (args.list_objects, hook.list_objects()),
        (args.list_strategies, hook.list_strategies()),
    ] {
        if asked {
            return match list {
                Ok(text) => {
                    print!("{text}");
                    ExitCode::SUCCESS
                }
                Err(e) => bad_input(e),
            };
        }
    }
    let Some(tree_path) = &args.tree else {
        return bad_input("no tree file given");
    };
    if !(args.max_time.is_finite() && args.max_time > 0.0) {
        return bad_input(format!(
            "--max-time must be a finite number of seconds > 0, got {}",
            args.max_time
        ));
    }
    if let Some(out) = &args.to_xml {
        return write_xml(&registry, tree_path, out.as_deref(), args.force);
    }
    let mut tree = match Loader::new(&registry).load_file(tree_path) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("{e}");
            if !hook.has_simulator() && e.to_string().contains("unknown node") {
                eprintln!(
                    "hint: robot leaves (reach, grasp, leaving_floor_spo, ...) exist only with \
                     the simulator: add --object NAME (`bt-run --list-objects`), and if the \
                     tree is outside the haul repository, --root DIR (or HAUL_ROOT); \
                     `bt-run --list-nodes` lists them"
                );
            }
            return ExitCode::from(2);
        }
    };
    if args.dot {
        print!("{}", tree.to_dot());
        return ExitCode::SUCCESS;
    }
    if args.check {
        println!(
            "{}: ok ({} nodes once subtrees are expanded)",
            tree_path.display(),
            tree.node_count()
        );
        return ExitCode::SUCCESS;
    }
    if args.noise && args.object.is_none() {
        return bad_input("--noise needs --object: only the simulator has sensors to make noisy");
    }
    if let Some(dir) = &args.plot {
        if args.object.is_none() {
            return bad_input("--plot needs --object: only a simulated mission records signals");
        }
        // Checked before the run so that no sim time is spent on figures that cannot be written.
        if dir.exists() && !dir.is_dir() {
            return bad_input(format!("--plot `{}` is not a folder", dir.display()));
        }
        if let (false, Some(p)) = (args.force, existing_figure_files(dir).first()) {
            return bad_input(format!(
                "figure file `{}` exists; pass --force to overwrite it",
                p.display()
            ));
        }
    }
    if let Some(p) = &args.replay {
        if !hook.has_simulator() {
            return bad_input(
                "--replay needs the simulator: --object NAME, or a tree with robot leaves",
            );
        }
        if let Err(e) = crate::replay::check_target(p, args.force) {
            return bad_input(e);
        }
    }
    let object = match args.object.as_deref().map(|o| hook.resolve_object(o)) {
        None => None,
        Some(Ok(o)) => Some(o),
        Some(Err(e)) => return bad_input(e),
    };
    if args.object.is_some() && !hook.has_simulator() {
        eprintln!(
            "bt-run: warning: this build has no simulator; --object is ignored and only built-in nodes exist"
        );
    }
    let mut trace_out = match &args.trace {
        None => None,
        Some(p) => {
            let mut o = OpenOptions::new();
            o.write(true);
            if args.force {
                o.create(true).truncate(true);
            } else {
                // create_new: fails if the file exists, so nothing the user had is lost.
                o.create_new(true);
            }
            match o.open(p) {
                Ok(f) => Some(BufWriter::new(f)),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    return bad_input(format!(
                        "trace file `{}` exists; pass --force to overwrite it",
                        p.display()
                    ));
                }
                Err(e) => {
                    return bad_input(format!("cannot create trace file `{}`: {e}", p.display()));
                }
            }
        }
    };
    let mut world = match hook.make_world(object.as_deref(), args.seed) {
        Ok(w) => w,
        // An object file may have several errors, one per line: each names its file.
        Err(e) if e.contains('\n') => return bad_input(format!("cannot build the world:\n{e}")),
        Err(e) => return bad_input(format!("cannot build the world: {e}")),
    };
    let opts = RunOptions {
        dt_s: hook.tick_period_s(),
        max_time_s: args.max_time,
    };
    if let Some(goal) = &args.goal {
        if args.object.is_none() {
            return bad_input("--goal needs --object: the goal is where the object is carried");
        }
        if let Err(e) = haul_behaviors::leaves::execute_strategy::parse_goal(goal) {
            return bad_input(format!("--goal: {e}"));
        }
        if let Err(e) = tree.set_initial("goal", haul_engine::Value::Str(goal.as_str().into())) {
            return bad_input(format!(
                "--goal: {e} (declare `goal: \"\"` under the tree's `blackboard:`, as trees/carry.yaml does)"
            ));
        }
    }
    // After every initial value is set: the replay's blackboard starts from them.
    let mut capture = args
        .replay
        .as_ref()
        .map(|_| crate::replay::Capture::start(&tree));
    if let Some(Err(e)) = capture.as_ref().map(|_| world.start_replay()) {
        return bad_input(format!("cannot record the replay: {e}"));
    }
    let outcome = run(
        &mut tree,
        world.as_mut(),
        &opts,
        crate::replay::Tee::new(
            trace_out.as_mut().map(|w| w as &mut dyn Write),
            capture.as_mut().map(|c| &mut c.trace),
        )
        .writer(),
    );
    if let Some(Err(e)) = trace_out.as_mut().map(Write::flush) {
        eprintln!("bt-run: cannot write the trace: {e}");
    }
    let plots = args
        .plot
        .as_deref()
        .map(|dir| write_plots(world.as_ref(), dir, args.force));
    if let Some(Err(e)) = &plots {
        eprintln!("bt-run: {e}");
    }
    let plot_failed = matches!(plots, Some(Err(_)));
    let mut replay_written = None;
    let replay_failed = match (&args.replay, &capture) {
        (Some(path), Some(c)) => {
            let meta = crate::replay::Meta {
                tree: tree_path.display().to_string(),
                object: args.object.clone(),
                seed: args.seed,
                noise: args.noise,
            };
            let world_json = world.replay_json();
            match c.write(
                path,
                args.force,
                &tree,
                world_json,
                &meta,
                outcome.as_ref().ok(),
            ) {
                Ok(bytes) => {
                    replay_written =
                        Some(format!("{} ({} kB)", path.display(), bytes.div_ceil(1000)));
                    false
                }
                Err(e) => {
                    eprintln!("bt-run: {e}");
                    true
                }
            }
        }
        _ => false,
    };
    let plots = plots.and_then(Result::ok);
    let outcome = match outcome {
        Ok(o) => o,
        Err(e) => {
            eprintln!("bt-run: {e}");
            for p in plots.iter().flatten() {
                eprintln!("bt-run: figure {}", p.display());
            }
            if let Some(r) = &replay_written {
                eprintln!("bt-run: replay {r}");
            }
            return ExitCode::from(if plot_failed || replay_failed { 2 } else { 1 });
        }
    };
    let wall_s = wall.elapsed().as_secs_f64();
    if args.json {
        let mut j = outcome.to_json(wall_s);
        if let Some(m) = j.as_object_mut() {
            m.insert(
                "tree".into(),
                serde_json::json!(tree_path.display().to_string()),
            );
            m.insert(
                "object".into(),
                args.object
                    .as_ref()
                    .map_or(serde_json::Value::Null, |o| serde_json::json!(o)),
            );
            m.insert("seed".into(), serde_json::json!(args.seed));
            for (k, v) in hook.summary_fields() {
                m.insert(k, v);
            }
            m.insert("noise".into(), serde_json::json!(args.noise));
            if let Some(p) = &plots {
                let names: Vec<String> = p.iter().map(|f| f.display().to_string()).collect();
                m.insert("plots".into(), serde_json::json!(names));
            }
        }
        crate::precision::round_summary(&mut j);
        println!("{j}");
    } else {
        let mut items = outcome.summary_items(wall_s);
        for p in plots.iter().flatten() {
            items.push(("figure", p.display().to_string()));
        }
        if let Some(t) = &args.trace {
            items.push(("trace", t.display().to_string()));
        }
        if let Some(r) = replay_written {
            items.push(("replay", r));
        }
        println!("{}", render_text(&items, &outcome.to_line()));
    }
    if plot_failed || replay_failed {
        ExitCode::from(2)
    } else if outcome.status == Status::Success {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

/// `--to-xml`: loads and checks the tree, then writes its XML to `out` (never over an existing
/// file unless `force`) or to stdout.
fn write_xml<C: 'static>(
    registry: &Registry<C>,
    tree: &Path,
    out: Option<&Path>,
    force: bool,
) -> ExitCode {
    let xml = match Loader::new(registry).file_to_xml(tree) {
        Ok(x) => x,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(2);
        }
    };
    let Some(path) = out else {
        print!("{xml}");
        return ExitCode::SUCCESS;
    };
    let mut o = OpenOptions::new();
    o.write(true);
    if force {
        o.create(true).truncate(true);
    } else {
        o.create_new(true);
    }
    match o.open(path).and_then(|mut f| f.write_all(xml.as_bytes())) {
        Ok(()) => {
            println!("wrote {}", path.display());
            ExitCode::SUCCESS
        }
        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => bad_input(format!(
            "XML file `{}` exists; pass --force to overwrite it",
            path.display()
        )),
        Err(e) => bad_input(format!("cannot write `{}`: {e}", path.display())),
    }
}

/// Writes the world's figures into `dir`; with `force`, first removes the files of the
/// figures' names (and only those). Errors name the file.
fn write_plots<C>(world: &dyn World<C>, dir: &Path, force: bool) -> Result<Vec<PathBuf>, String> {
    if force {
        for p in existing_figure_files(dir) {
            std::fs::remove_file(&p)
                .map_err(|e| format!("cannot replace figure file `{}`: {e}", p.display()))?;
        }
    }
    world.write_plots(dir)
}
