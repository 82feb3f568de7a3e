//! Blow-up diagnosis and long runs (issue 7, items 2 and 6): an unstable membrane stops with
//! an error naming the step, the likely cause and a suggested dt, keeps its diagnostics and
//! leaves a checkpoint of the last good output; the shipped membrane raises no false alarm;
//! the membrane at 64^2 stays stable over many steps with bounded energy and a small area
//! drift.
//!
//! The full long run (10^5 steps at 64^2, ~45 s in release) runs with the rest; its numbers
//! print with `cargo test -p ib-run --release --test blowup -- --nocapture`.

use ib_run::blowup::{Cause, Trigger};
use ib_run::case::{Case, parse};
use ib_run::checkpoint::{CHECKPOINT_FILE, Checkpoint};
use ib_run::output::read_csv;
use ib_run::{RunError, RunOptions, Silent, resume_case, run_case};
use std::path::{Path, PathBuf};

fn shipped_membrane() -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/membrane_2d.ron");
    std::fs::read_to_string(path).unwrap()
}

fn case(text: &str) -> Case {
    parse(text, Path::new("membrane.ron")).unwrap_or_else(|e| panic!("{e}"))
}

/// The shipped membrane with each `(from, to)` replaced (each must occur).
fn membrane(edits: &[(&str, &str)]) -> Case {
    let mut text = shipped_membrane();
    for (from, to) in edits {
        assert!(text.contains(from), "{from} not in the case");
        text = text.replace(from, to);
    }
    case(&text)
}

fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let k = header.iter().position(|h| h == name).unwrap();
    rows.iter().map(|r| r[k]).collect()
}

#[test]
fn too_stiff_a_membrane_stops_with_a_diagnosis_and_a_checkpoint() {
    // 100 times the shipped stiffness at 32^2 and dt = 2e-3: far past the elastic estimate
    // sqrt(rho h^2 / K) ~ 8e-5.
    let c = membrane(&[
        ("cells: [128, 128]", "cells: [32, 32]"),
        ("dt: 1.25e-4, end_time: 0.55", "dt: 2.0e-3, end_time: 5.0"),
        (
            "stiffness: 387.06482159948945",
            "stiffness: 38706.482159948945",
        ),
        (
            "output: (interval: 220)",
            "output: (interval: 5, vtk: false)",
        ),
    ]);
    let dir = tempfile::tempdir().unwrap();
    let opts = RunOptions::new(dir.path().to_path_buf());
    let err = run_case(&c, &opts, &mut Silent).unwrap_err();
    let msg = err.to_string();
    let RunError::Unstable {
        instability: i,
        last_output,
        checkpoint,
    } = &err
    else {
        panic!("expected an instability, got {err}");
    };
    eprintln!("{msg}");
    assert_eq!(i.cause, Cause::StiffSprings, "{msg}");
    assert!(
        i.suggested_dt < 0.5 * i.dt + 1e-15 && i.suggested_dt < i.dt_elastic,
        "{msg}"
    );
    assert!(i.step < 200, "detected late: {msg}");
    let at = format!("step {}", i.step);
    for needle in [at.as_str(), "springs too stiff", "suggested dt", "CFL"] {
        assert!(msg.contains(needle), "`{needle}` not in: {msg}");
    }
    // The diagnostics are complete up to the last good output, and all finite.
    let (header, rows) = read_csv(&dir.path().join("diagnostics.csv")).unwrap();
    assert_eq!(rows.last().unwrap()[0] as usize, *last_output);
    assert_eq!(rows.len(), last_output / 5 + 1);
    assert!(*last_output < i.step && i.step - last_output <= 5);
    assert!(rows.iter().all(|r| r.len() == header.len()));
    assert!(rows.iter().flatten().all(|v| v.is_finite()));
    // The checkpoint holds the last good output's state: resuming from it reproduces the
    // diagnosis at the same step.
    assert_eq!(checkpoint, &dir.path().join(CHECKPOINT_FILE));
    let ck = Checkpoint::read(checkpoint).unwrap();
    assert_eq!(ck.step().unwrap(), *last_output);
    let again = resume_case(&c, &opts, &mut Silent).unwrap_err();
    let RunError::Unstable { instability: j, .. } = &again else {
        panic!("expected an instability on resume, got {again}");
    };
    assert_eq!((j.step, j.trigger), (i.step, i.trigger));
}

#[test]
fn a_far_too_large_dt_stops_on_the_cfl() {
    // The Taylor-Green vortex (speed about 1) with dt = 2 h: CFL about 2 after the first step.
    let c = case(
        r#"Case(
        name: "fast",
        grid: (cells: [16, 16], lower: [0.0, 0.0], upper: [6.283185307179586, 6.283185307179586]),
        fluid: (density: 1.0, viscosity: 0.05, advection: SkewSymmetric),
        time: (dt: 0.8, end_time: 8.0),
        initial_velocity: TaylorGreen,
        output: (interval: 1, vtk: false),
    )"#,
    );
    let dir = tempfile::tempdir().unwrap();
    let err = run_case(&c, &RunOptions::new(dir.path().to_path_buf()), &mut Silent).unwrap_err();
    let RunError::Unstable { instability: i, .. } = &err else {
        panic!("expected an instability, got {err}");
    };
    assert_eq!(
        (i.trigger, i.cause, i.step),
        (Trigger::CflLimit, Cause::Cfl, 1),
        "{err}"
    );
    assert!(i.suggested_dt <= 0.5 * i.dt, "{err}");
    assert!(dir.path().join(CHECKPOINT_FILE).exists());
}

#[test]
fn a_velocity_the_solver_finds_non_finite_stops_with_a_diagnosis() {
    // Springs of 1e308 (times 1 / ds) overflow the force in the first step: the fluid solver
    // finds the velocity non-finite, and the run stops as an instability (not as a refused
    // input), with the checkpoint of the start.
    let c = membrane(&[
        ("cells: [128, 128]", "cells: [32, 32]"),
        ("stiffness: 387.06482159948945", "stiffness: 1.0e308"),
        (
            "output: (interval: 220)",
            "output: (interval: 5, vtk: false)",
        ),
    ]);
    let dir = tempfile::tempdir().unwrap();
    let err = run_case(&c, &RunOptions::new(dir.path().to_path_buf()), &mut Silent).unwrap_err();
    let RunError::Unstable {
        instability: i,
        last_output,
        ..
    } = &err
    else {
        panic!("expected an instability, got {err}");
    };
    assert_eq!(
        (i.trigger, i.step, *last_output),
        (Trigger::NonFinite, 1, 0),
        "{err}"
    );
    assert_eq!(i.cause, Cause::StiffSprings, "{err}");
    assert!(err.to_string().contains("velocity is not finite"), "{err}");
    assert!(dir.path().join(CHECKPOINT_FILE).exists());
}

/// Runs `c` in a temporary directory; the diagnostics' header and rows and the wall time.
fn run_ok(c: &Case) -> (Vec<String>, Vec<Vec<f64>>, f64, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let s = run_case(c, &RunOptions::new(dir.path().to_path_buf()), &mut Silent)
        .unwrap_or_else(|e| panic!("{e}"));
    let (h, r) = read_csv(&dir.path().join("diagnostics.csv")).unwrap();
    (h, r, s.wall_s, dir.keep())
}

#[test]
fn the_shipped_membrane_raises_no_false_alarm() {
    let c = membrane(&[(
        "output: (interval: 220)",
        "output: (interval: 220, vtk: false)",
    )]);
    let (_, rows, wall, dir) = run_ok(&c);
    std::fs::remove_dir_all(dir).unwrap();
    assert_eq!(rows.last().unwrap()[0] as usize, 4400);
    eprintln!("membrane_2d: 4400 steps in {wall:.1} s");
}

/// The membrane at 64^2 for `steps` steps: (max energy / initial, max |A - A0| / A0).
fn long_membrane(steps: usize) -> (f64, f64, f64) {
    let end = format!("dt: 1.25e-4, end_time: {}", steps as f64 * 1.25e-4);
    let c = membrane(&[
        ("cells: [128, 128]", "cells: [64, 64]"),
        ("dt: 1.25e-4, end_time: 0.55", &end),
        (
            "output: (interval: 220)",
            "output: (interval: 100, vtk: false)",
        ),
    ]);
    let (header, rows, wall, dir) = run_ok(&c);
    std::fs::remove_dir_all(dir).unwrap();
    assert_eq!(rows.last().unwrap()[0] as usize, steps);
    let e = column(&header, &rows, "elastic_energy");
    let a = column(&header, &rows, "membrane_area");
    let e_ratio = e.iter().fold(0.0f64, |m, &v| m.max(v)) / e[0];
    let drift = a.iter().fold(0.0f64, |m, &v| m.max((v - a[0]).abs())) / a[0];
    eprintln!(
        "membrane 64^2, {steps} steps in {wall:.1} s: max E / E0 = {e_ratio:.6}, final E / E0 = \
         {:.4e}, max |A - A0| / A0 = {drift:.4e}, final (A - A0) / A0 = {:.4e}",
        e.last().unwrap() / e[0],
        (a.last().unwrap() - a[0]) / a[0]
    );
    (e_ratio, drift, wall)
}

#[test]
fn the_membrane_at_64_squared_stays_stable_over_5000_steps() {
    let (e_ratio, drift, _) = long_membrane(5000);
    // The energy only decays (measured: max E / E0 = 1 exactly, E / E0 = 0.83 at the end).
    assert!(e_ratio <= 1.0 + 1e-12, "energy rose to {e_ratio} E0");
    // The area drifts slowly (the interpolated velocity is not exactly divergence-free):
    // measured +1.84e-3 after 5000 steps (t = 0.625; max |A - A0| / A0 = 4.14e-3 over the
    // full 10^5 steps, where it ends at -4.14e-3). The bound is the measurement plus a
    // third, so a change that makes the drift noticeably worse fails.
    assert!(drift < 2.5e-3, "area drift {drift:.3e}");
}

#[test]
fn the_membrane_at_64_squared_stays_stable_over_100000_steps() {
    // Measured (44 s in release): max E / E0 = 1, final E / E0 = 0.807, max |A - A0| / A0 =
    // 4.14e-3 (final -4.14e-3). Bounds: the measurement plus a fifth.
    let (e_ratio, drift, _) = long_membrane(100_000);
    assert!(e_ratio <= 1.0 + 1e-12, "energy rose to {e_ratio} E0");
    assert!(drift < 5e-3, "area drift {drift:.3e}");
}
