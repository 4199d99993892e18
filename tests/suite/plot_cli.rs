//! `--plot DIR`: the paper's Figs. 10, 11 and 15 as PNG, from a synthetic mission record (what
//! each figure shows, files never replaced, absent data skipped) and from `bt-run` itself.

use crate::common::bt_run;
use std::path::{Path, PathBuf};

use haul::World;
use haul::plot::panel::{EVENT, THRESHOLD};
use haul::plot::{FIG10, FIG11, FIG15, FIGURES, FigureSpec, PlotError, fig10, fig11, fig15};
use haul::plot::{mission_figures, write_mission_plots};
use haul_behaviors::leaves::{MissionRecord, SignalSample, VerdictRecord};
use image::RgbImage;

/// A fresh (absent) path under the test target's scratch space.
fn scratch(name: &str) -> PathBuf {
    let p = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("plot-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&p);
    let _ = std::fs::remove_file(&p);
    p
}

// The synthetic mission: samples every 10 ms over 0-8 s.
const LF_START_S: f64 = 1.0;
const LF_VERDICT_S: f64 = 2.4;
/// Per-hand pull at saturation, N (the paper's garbage box: 5.18 N, Fig. 10).
const SATURATION_N: f64 = 5.0;
const F_Z_TH_N: f64 = 20.0;
const TS_START_S: f64 = 4.0;
const TS_VERDICT_S: f64 = 5.7;
/// Hands' forward speed while the object slides, m/s.
const SLIDE_SPEED_M_S: f64 = 0.1;
const X_H_TH_M: f64 = 0.161;
const THETA_H_TH_RAD: f64 = 0.175;
/// Hands' x and pitch before the tilt/slide probe (the reference Fig. 11 subtracts).
const X0_M: f64 = 0.42;
const PITCH0_RAD: f64 = 0.03;

/// Fig. 10/11-like signals: the pull on each hand ramps at 4 N/s and saturates at
/// [`SATURATION_N`] (lifted); later the hands advance at [`SLIDE_SPEED_M_S`] (slide).
fn synthetic_record() -> MissionRecord {
    let mut r = MissionRecord::default();
    for k in 0..=800 {
        let t = f64::from(k) * 0.01;
        let pull = (4.0 * (t - LF_START_S)).clamp(0.0, SATURATION_N);
        let push = (4.0 * (t - TS_START_S)).clamp(0.0, 10.0);
        let x = X0_M + SLIDE_SPEED_M_S * (t - TS_START_S).max(0.0);
        r.samples.push(SignalSample {
            time_s: t,
            hand_force_n: [[-push, 0.0, -pull], [-push, 0.0, -pull]],
            target_force_n: [[-push, 0.0, -pull], [-push, 0.0, -pull]],
            hands_x_m: x,
            hands_pitch_rad: PITCH0_RAD + 0.001 * (t - TS_START_S).max(0.0),
            balance: Default::default(),
        });
    }
    r.verdicts.push(VerdictRecord {
        probe: "leaving_floor".into(),
        verdict: "lifted".into(),
        start_s: LF_START_S,
        time_s: LF_VERDICT_S,
        values: vec![("f_z_th_n".into(), F_Z_TH_N)],
    });
    r.verdicts.push(VerdictRecord {
        probe: "tilt_slide".into(),
        verdict: "slide".into(),
        start_s: TS_START_S,
        time_s: TS_VERDICT_S,
        values: vec![
            (
                "x_h_m".into(),
                SLIDE_SPEED_M_S * (TS_VERDICT_S - TS_START_S),
            ),
            ("theta_h_rad".into(), 0.0017),
            ("x_h_th_m".into(), X_H_TH_M),
            ("theta_h_th_rad".into(), THETA_H_TH_RAD),
        ],
    });
    r
}

/// Decodes `path` as PNG (by content, not by name) and checks its size against `spec`.
fn decode_png(path: &Path, spec: &FigureSpec) -> RgbImage {
    let reader = image::io::Reader::open(path)
        .expect("figure opens")
        .with_guessed_format()
        .expect("format readable");
    assert_eq!(reader.format(), Some(image::ImageFormat::Png), "{path:?}");
    let img = reader.decode().expect("figure decodes").to_rgb8();
    assert_eq!(img.dimensions(), spec.size_px, "{path:?}");
    img
}

fn has_colour(img: &RgbImage, c: plotters::style::RGBColor) -> bool {
    img.pixels().any(|p| p.0 == [c.0, c.1, c.2])
}

#[test]
fn three_figures_are_written_as_pngs_of_their_size_with_thresholds_and_verdicts() {
    let dir = scratch("three");
    let written = write_mission_plots(&synthetic_record(), &[], &dir).expect("figures written");
    // The walking figures are drawn only for a run that walked; this record stands.
    let expected: Vec<PathBuf> = FIGURES[..3].iter().map(|f| dir.join(f.file_name)).collect();
    assert_eq!(written, expected);
    for (path, spec) in written.iter().zip(FIGURES.iter()) {
        let img = decode_png(path, spec);
        // Fig. 10 marks f_z,th and the verdict, Fig. 11 x_h,th / θ_h,th and the verdict;
        // Fig. 15 has neither.
        let marked = spec != &FIG15;
        assert_eq!(has_colour(&img, THRESHOLD), marked, "{path:?}");
        assert_eq!(has_colour(&img, EVENT), marked, "{path:?}");
    }
}

#[test]
fn a_second_call_refuses_to_overwrite_and_leaves_the_files_untouched() {
    let dir = scratch("twice");
    let record = synthetic_record();
    let first = write_mission_plots(&record, &[], &dir).expect("first call writes");
    let before: Vec<Vec<u8>> = first
        .iter()
        .map(|p| std::fs::read(p).expect("readable"))
        .collect();
    let err = write_mission_plots(&record, &[], &dir).expect_err("second call refuses");
    assert_eq!(
        err,
        PlotError::Exists {
            path: dir.join(FIG10.file_name)
        }
    );
    let msg = err.to_string();
    assert!(
        msg.contains(FIG10.file_name) && msg.contains("--force"),
        "{msg}"
    );
    for (p, b) in first.iter().zip(before) {
        assert_eq!(std::fs::read(p).expect("readable"), b, "{p:?} changed");
    }
}

#[test]
fn fig10_spans_the_leaving_floor_probe_and_marks_minus_f_z_th() {
    let f = fig10::build(&synthetic_record()).expect("fig10 has data");
    let p = &f.panels[0];
    let sum = p
        .curves
        .iter()
        .find(|c| c.label.contains("sum"))
        .expect("sum");
    let (t_first, t_last) = (sum.points[0].0, sum.points[sum.points.len() - 1].0);
    // Window: 1 s before the probe start to 1.5 s after the verdict (one 10 ms sample of slack).
    assert!((t_first - (LF_START_S - 1.0)).abs() < 0.011, "{t_first}");
    assert!((t_last - (LF_VERDICT_S + 1.5)).abs() < 0.011, "{t_last}");
    // Both hands pull SATURATION_N at the end: the sum is exactly twice (synthetic data).
    assert_eq!(sum.points[sum.points.len() - 1].1, -2.0 * SATURATION_N);
    assert_eq!(p.hlines.len(), 1);
    assert_eq!(p.hlines[0].value, -F_Z_TH_N);
    assert_eq!(p.vlines[0].value, LF_VERDICT_S);
}

#[test]
fn fig11_shows_changes_since_the_probe_start_against_the_thresholds() {
    let f = fig11::build(&synthetic_record()).expect("fig11 has data");
    let (x, th) = (&f.panels[0], &f.panels[1]);
    let xs = &x.curves[0].points;
    assert_eq!(
        xs[0],
        (TS_START_S, 0.0),
        "x_h starts at 0 at the probe start"
    );
    assert_eq!(th.curves[0].points[0], (TS_START_S, 0.0));
    // At the verdict x_h = v (t_v - t_0) = 0.17 m; 1e-9 m covers the float sums of the samples.
    let at_verdict = xs
        .iter()
        .find(|(t, _)| (t - TS_VERDICT_S).abs() < 0.005)
        .expect("a sample at the verdict");
    let expected = SLIDE_SPEED_M_S * (TS_VERDICT_S - TS_START_S);
    assert!((at_verdict.1 - expected).abs() < 1e-9, "{at_verdict:?}");
    assert_eq!(x.hlines[0].value, X_H_TH_M);
    assert_eq!(th.hlines[0].value, THETA_H_TH_RAD);
    // The window ends 1 s after the verdict.
    assert!((xs[xs.len() - 1].0 - (TS_VERDICT_S + 1.0)).abs() < 0.011);
}

#[test]
fn absent_data_skips_figures_without_failing() {
    let dir = scratch("absent");
    assert_eq!(
        write_mission_plots(&MissionRecord::default(), &[], &dir),
        Ok(vec![])
    );
    assert!(
        dir.is_dir(),
        "the folder is created even when nothing is drawn"
    );
    // Samples but no verdicts (a run halted before any probe decided), one of them NaN.
    let mut r = synthetic_record();
    r.verdicts.clear();
    r.samples[10].hand_force_n[0][2] = f64::NAN;
    assert_eq!(mission_figures(&r, &[]).len(), 2);
    let written = write_mission_plots(&r, &[], &dir).expect("written");
    assert_eq!(
        written,
        vec![dir.join(FIG10.file_name), dir.join(FIG15.file_name)]
    );
    assert!(!dir.join(FIG11.file_name).exists());
    let img = decode_png(&written[0], &FIG10);
    assert!(!has_colour(&img, THRESHOLD), "no verdict, no f_z,th line");
}

#[test]
fn a_world_without_signals_says_so() {
    let dir = scratch("clock");
    let err = haul::ClockOnly::default()
        .write_plots(&dir)
        .expect_err("no signals");
    assert!(err.contains("records no signals"), "{err}");
    assert!(!dir.exists(), "nothing created");
}

#[test]
fn plot_without_object_is_bad_input() {
    let dir = scratch("no-object");
    let o = bt_run(&[
        "trees/examples/hello.yaml",
        "--plot",
        dir.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("--plot needs --object"), "{err}");
    assert!(!dir.exists());
}

#[test]
fn plot_into_a_file_is_bad_input_before_the_run() {
    let file = scratch("a-file");
    std::fs::write(&file, b"mine").expect("scratch writable");
    let f = file.to_str().expect("utf-8");
    let o = bt_run(&["trees/carry.yaml", "--object", "cupboard", "--plot", f]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("is not a folder") && err.contains(f), "{err}");
    assert_eq!(std::fs::read(&file).expect("readable"), b"mine");
    let _ = std::fs::remove_file(&file);
}

#[test]
fn bt_run_writes_the_figures_and_never_overwrites_without_force() {
    let dir = scratch("cli");
    let d = dir.to_str().expect("utf-8");
    let args = [
        "trees/carry.yaml",
        "--object",
        "cupboard",
        "--max-time",
        "6",
        "--plot",
        d,
    ];
    let o = bt_run(&args);
    let (out, err) = (
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr),
    );
    // 1: halted at --max-time (the probes take longer than 6 s); 0 would be a finished mission.
    assert!(matches!(o.status.code(), Some(0 | 1)), "{out}\n{err}");
    let fig15 = dir.join(FIG15.file_name);
    decode_png(&fig15, &FIG15);
    assert!(
        out.contains(&format!("figure: {}", fig15.display())),
        "{out}"
    );
    let before = std::fs::read(&fig15).expect("readable");

    // Again without --force: refused before the run, naming the file; nothing touched.
    let o = bt_run(&args);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains(FIG10.file_name) && err.contains("--force"),
        "{err}"
    );
    assert_eq!(std::fs::read(&fig15).expect("readable"), before);

    // With --force (and a shorter run): replaced.
    let mut forced = args.to_vec();
    forced[4] = "1";
    forced.push("--force");
    let o = bt_run(&forced);
    assert!(matches!(o.status.code(), Some(0 | 1)));
    decode_png(&fig15, &FIG15);
    assert_ne!(std::fs::read(&fig15).expect("readable"), before);
}

/// Fig. 15 shades and names the phases (each probe, the re-grasp, the execution, the release)
/// in every panel, and the two hands of a row share one y scale.
#[test]
fn fig15_marks_the_phases_and_shares_the_y_scale_between_hands() {
    let mut r = synthetic_record();
    for s in &mut r.samples {
        s.hand_force_n[1][0] *= 3.0; // the right hand pushes harder: its own range would differ
    }
    r.notes.push((
        6.0,
        "execute_strategy: push with grasp `low`, cycle(s) 1-1 of 1.00 s".into(),
    ));
    r.notes.push((
        7.5,
        "execute_strategy: push: cycle 1 of 1 done, the strategy is complete".into(),
    ));
    let fig = fig15::build(&r).expect("fig15");
    for p in &fig.panels {
        let spans: Vec<(&str, f64, f64)> = p
            .spans
            .iter()
            .map(|s| (s.label.as_str(), s.from, s.to))
            .collect();
        assert_eq!(
            spans,
            vec![
                ("probe: leaving_floor", LF_START_S, LF_VERDICT_S),
                ("probe: tilt_slide", TS_START_S, TS_VERDICT_S),
                ("re-grasp", TS_VERDICT_S, 6.0),
                ("execute", 6.0, 7.5),
                ("release", 7.5, 8.0),
            ]
        );
    }
    assert_eq!(fig.panels[0].y_range(), fig.panels[1].y_range());
    assert_eq!(fig.panels[2].y_range(), fig.panels[3].y_range());
    assert!(
        fig.panels[0].y_range().start < -29.0,
        "{:?}",
        fig.panels[0].y_range()
    );
}
