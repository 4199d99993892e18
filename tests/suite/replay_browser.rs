//! `bt-run --replay` in a real browser: a replay of `trees/decide.yaml --object drawer`, opened
//! in headless Chromium with software WebGL (SwiftShader). Checks that the page raises no
//! console error, draws a non-blank 3-D view with every robot link and object box, shows at
//! three scrubbed times exactly the node statuses of the trace the same run wrote, and that
//! clicking a node jumps to its next status change. Screenshots go to
//! `target/replay-artifacts/`.
//!
//! Needs Chromium (`apt-get install -y chromium`; `scripts/test.sh` installs it); without it the test
//! fails and says so.

mod cdp;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use serde_json::Value;

fn artifacts() -> PathBuf {
    // CARGO_TARGET_TMPDIR is <target>/tmp.
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let dir = tmp.parent().unwrap_or(tmp).join("replay-artifacts");
    std::fs::create_dir_all(&dir).expect("artifact folder");
    dir
}

/// Node path -> status after every status event of the trace at or before `t_ms`.
fn trace_statuses(trace: &str, t_ms: i64) -> BTreeMap<String, String> {
    let mut s = BTreeMap::new();
    for line in trace.lines() {
        let v: Value = serde_json::from_str(line).expect("trace line is JSON");
        if v["event"] != "status" {
            continue;
        }
        let t = (v["t"].as_f64().unwrap() * 1000.0).round() as i64;
        let node = v["node"].as_str().unwrap().to_string();
        s.entry(node.clone()).or_insert_with(|| "idle".to_string());
        if t <= t_ms {
            s.insert(node, v["to"].as_str().unwrap().to_string());
        }
    }
    s
}

/// Times (ms) at which some status changes.
fn change_times(trace: &str) -> Vec<(i64, String)> {
    trace
        .lines()
        .filter_map(|l| serde_json::from_str::<Value>(l).ok())
        .filter(|v| v["event"] == "status")
        .map(|v| {
            (
                (v["t"].as_f64().unwrap() * 1000.0).round() as i64,
                v["node"].as_str().unwrap().to_string(),
            )
        })
        .collect()
}

#[test]
fn the_replay_page_works_in_headless_chromium() {
    let started = Instant::now();
    let Some(chromium) = cdp::find_chromium() else {
        panic!(
            "Chromium is needed for this test and was not found on PATH (nor in $HAUL_CHROMIUM). \
             Install it with `apt-get install -y chromium` (Debian; scripts/test.sh does this)."
        );
    };
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let out = artifacts();
    let html = out.join("decide_drawer.html");
    let trace_path = out.join("decide_drawer.jsonl");
    let run = Command::new(env!("CARGO_BIN_EXE_bt-run"))
        .current_dir(root)
        .args([
            "trees/decide.yaml",
            "--object",
            "drawer",
            "--force",
            "--replay",
        ])
        .arg(&html)
        .arg("--trace")
        .arg(&trace_path)
        .output()
        .expect("bt-run runs");
    assert!(
        run.status.success(),
        "bt-run failed: {}",
        String::from_utf8_lossy(&run.stderr)
    );
    let trace = std::fs::read_to_string(&trace_path).expect("the trace");
    let size = std::fs::metadata(&html).expect("the replay").len();
    assert!(size < 5_000_000, "replay is {size} bytes");

    let mut b = cdp::Browser::start(&chromium, &out, 1400, 900).expect("Chromium starts");
    let url = format!("file://{}", html.canonicalize().unwrap().display());
    b.open(
        &url,
        "!!(window.haulReplay && window.haulReplay.ready)",
        Duration::from_secs(30),
    )
    .expect("the page loads");

    // The scene: every URDF link with geometry, every box of the object.
    let counts = b.eval("window.haulReplay.counts()").unwrap();
    let urdf = urdf_rs::read_file(root.join("robots/hrp2/hrp2.urdf")).unwrap();
    let drawn = urdf
        .links
        .iter()
        .filter(|l| !l.visual.is_empty() || !l.collision.is_empty())
        .count();
    assert_eq!(counts["robotLinks"], drawn as u64, "{counts}");
    assert_eq!(counts["robotMeshes"], drawn as u64, "{counts}");
    let object = haul_sim::objects::catalog::load_catalog_object(&root.join("objects"), "drawer")
        .expect("the drawer");
    assert_eq!(
        counts["objectBoxes"],
        object.kinematic.boxes.len() as u64,
        "{counts}"
    );
    assert_eq!(counts["forceArrows"], 4);

    let end_s = b
        .eval("window.haulReplay.endTime()")
        .unwrap()
        .as_f64()
        .unwrap();
    assert!(end_s > 5.0, "the run lasted {end_s} s");
    // Three times: before the probe grasps, during the first probe, at the end; each one
    // exactly at a status change (the page must include the changes of that tick).
    let changes = change_times(&trace);
    let pick = |frac: f64| {
        let want = (frac * end_s * 1000.0) as i64;
        changes
            .iter()
            .map(|c| c.0)
            .find(|t| *t >= want)
            .unwrap_or(changes.last().unwrap().0)
    };
    for (k, t_ms) in [pick(0.1), pick(0.5), (end_s * 1000.0).round() as i64]
        .into_iter()
        .enumerate()
    {
        let shown = b
            .eval(&format!(
                "window.haulReplay.setTime({})",
                t_ms as f64 / 1000.0
            ))
            .unwrap();
        assert_eq!(shown.as_f64().unwrap(), t_ms as f64 / 1000.0);
        let page: BTreeMap<String, String> =
            serde_json::from_value(b.eval("window.haulReplay.statuses()").unwrap()).unwrap();
        let want = trace_statuses(&trace, t_ms);
        for (path, status) in &want {
            assert_eq!(
                page.get(path),
                Some(status),
                "node `{path}` at {t_ms} ms: the page shows {:?}, the trace says {status}",
                page.get(path)
            );
        }
        // Nodes the trace never names stay idle.
        for (path, status) in &page {
            if !want.contains_key(path) {
                assert_eq!(status, "idle", "node `{path}` at {t_ms} ms");
            }
        }
        let px = b.eval("window.haulReplay.pixelStats()").unwrap();
        assert!(
            px["distinctColors"].as_u64().unwrap() > 50,
            "the 3-D view looks blank at {t_ms} ms: {px}"
        );
        let png = b.screenshot().expect("a screenshot");
        let img = image::load_from_memory(&png).expect("a PNG").to_rgb8();
        let first = img.get_pixel(0, 0);
        let differing = img.pixels().filter(|p| *p != first).count();
        assert!(
            differing > img.pixels().len() / 10,
            "the screenshot is nearly uniform"
        );
        std::fs::write(out.join(format!("replay_{k}_{t_ms}ms.png")), &png).unwrap();
    }

    // Clicking a node jumps to its next status change.
    let (t0, node) = changes
        .iter()
        .find(|(t, p)| *t > 1000 && p.ends_with("/grasp"))
        .cloned()
        .expect("the grasp starts after 1 s");
    b.eval("window.haulReplay.setTime(0.5)").unwrap();
    let js_path = serde_json::to_string(&node).unwrap();
    let t = b
        .eval(&format!(
            "(function(){{ const li = [...document.querySelectorAll('#tree li')].find(l => l.dataset.path === {js_path}); \
             li.querySelector('.row').click(); return window.haulReplay.time(); }})()"
        ))
        .unwrap();
    assert_eq!(t.as_f64().unwrap(), t0 as f64 / 1000.0, "click on {node}");

    // `]` jumps to the next marker: the first probe verdict comes after the grasp.
    let next = b
        .eval(
            "document.dispatchEvent(new KeyboardEvent('keydown', {key: ']'})); \
             [window.haulReplay.time(), window.haulReplay.markers().map(m => m.t_s)]",
        )
        .unwrap();
    let after: Vec<f64> = serde_json::from_value(next[1].clone()).unwrap();
    let want = after.iter().copied().find(|t| *t > t0 as f64 / 1000.0);
    assert_eq!(next[0].as_f64(), want, "`]` from {t0} ms");

    // Playback advances the clock.
    b.eval(
        "window.haulReplay.setTime(1); window.haulReplay.setSpeed(8); window.haulReplay.play(true)",
    )
    .unwrap();
    // Software WebGL draws a few frames a second: wait for the clock up to 10 s.
    let mut playing = 1.0;
    let until = Instant::now() + Duration::from_secs(10);
    while playing <= 1.0 && Instant::now() < until {
        std::thread::sleep(Duration::from_millis(100));
        playing = b
            .eval("window.haulReplay.time()")
            .unwrap()
            .as_f64()
            .unwrap();
    }
    b.eval("window.haulReplay.play(false)").unwrap();
    assert!(
        playing > 1.0,
        "playback did not advance: {playing}; page errors {}, console {:?}",
        b.eval("window.haulReplay.errors()").unwrap(),
        b.errors
    );

    let page_errors = b.eval("window.haulReplay.errors()").unwrap();
    assert_eq!(page_errors, serde_json::json!([]), "errors in the page");

    // A run halted after its first tick: one frame, one tick of statuses; the page still works.
    let tiny = out.join("decide_drawer_first_tick.html");
    let run = Command::new(env!("CARGO_BIN_EXE_bt-run"))
        .current_dir(root)
        .args([
            "trees/decide.yaml",
            "--object",
            "drawer",
            "--max-time",
            "0.005",
        ])
        .args(["--force", "--replay"])
        .arg(&tiny)
        .output()
        .expect("bt-run runs");
    assert_eq!(
        run.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let url = format!("file://{}", tiny.canonicalize().unwrap().display());
    b.open(
        &url,
        "!!(window.haulReplay && window.haulReplay.ready)",
        Duration::from_secs(30),
    )
    .expect("the one-tick page loads");
    let c = b.eval("window.haulReplay.counts()").unwrap();
    assert_eq!(c["robotLinks"], drawn as u64);
    b.eval("window.haulReplay.setTime(5); window.haulReplay.play(true)")
        .unwrap();
    let page_errors = b.eval("window.haulReplay.errors()").unwrap();
    assert_eq!(
        page_errors,
        serde_json::json!([]),
        "errors in the one-tick page"
    );
    // A last round trip so that late console events are in.
    b.eval("1").unwrap();
    assert!(b.errors.is_empty(), "console errors: {:#?}", b.errors);
    assert!(
        started.elapsed() < Duration::from_secs(60),
        "the browser test took {:?}",
        started.elapsed()
    );
}
