//! End-to-end tests of the `ib` binary: a real run writes every promised output, and bad case
//! files are refused with the file, line, column, field and value.

use std::path::Path;
use std::process::Command;

const SMALL: &str = r#"// a small membrane case
Case(
    name: "small",
    grid: (cells: [16, 16], lower: [0.0, 0.0], upper: [1.0, 1.0]),
    fluid: (density: 1.0, viscosity: 0.05, advection: SkewSymmetric),
    time: (dt: 0.001, end_time: 0.01),
    kernel: Ib4,
    structures: [
        (
            name: "ring",
            shape: Ellipse(center: [0.5, 0.5], semi_axes: [0.2, 0.3], points: 40),
            forces: [Springs(stiffness: 10.0, rest_length: Zero)],
        ),
    ],
    tracers: [Line(start: [0.1, 0.1], end: [0.9, 0.1], points: 5)],
    output: (interval: 5),
)
"#;

fn ib() -> Command {
    Command::new(env!("CARGO_BIN_EXE_ib"))
}

fn write_case(dir: &Path, name: &str, text: &str) -> std::path::PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn run_writes_diagnostics_and_paraview_files() {
    let dir = tempfile::tempdir().unwrap();
    let case = write_case(dir.path(), "small.ron", SMALL);
    let out = dir.path().join("out");
    let status = ib()
        .args([
            "run",
            case.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--quiet",
        ])
        .status()
        .unwrap();
    assert!(status.success());
    let csv = std::fs::read_to_string(out.join("diagnostics.csv")).unwrap();
    let mut lines = csv.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("step,t,dt,kinetic_energy,elastic_energy,max_div"));
    for col in ["ring_area", "ring_extent_x", "ring_extent_y"] {
        assert!(
            header.split(',').any(|c| c == col),
            "missing column {col}: {header}"
        );
    }
    // Rows at steps 0, 5, 10.
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 3, "{csv}");
    assert!(rows[2].starts_with("10,"));
    for f in [
        "fluid.pvd",
        "ring.pvd",
        "tracers.pvd",
        "fluid_000010.vti",
        "ring_000010.vtp",
        "tracers_000005.vtp",
        "plan.txt",
    ] {
        assert!(out.join(f).is_file(), "missing {f}");
    }
    let plan = std::fs::read_to_string(out.join("plan.txt")).unwrap();
    assert!(plan.contains("PeriodicFft"), "{plan}");
    // No temporary files are left behind.
    for e in std::fs::read_dir(&out).unwrap() {
        let name = e.unwrap().file_name().into_string().unwrap();
        assert!(!name.contains(".tmp"), "leftover temporary file {name}");
    }
}

/// Runs `ib check` on a mutated case and returns stderr.
fn refused(text: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    let case = write_case(dir.path(), "bad.ron", text);
    let out = ib()
        .args(["check", case.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(!out.status.success(), "the case was accepted:\n{text}");
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("bad.ron:"),
        "the error does not name the file: {err}"
    );
    err
}

#[test]
fn an_unknown_field_is_named_with_its_position() {
    let e = refused(&SMALL.replace("kernel: Ib4,", "kernel: Ib4,\n    colour: 3,"));
    assert!(e.contains("bad.ron:8:5:"), "{e}");
    assert!(e.contains("colour"), "{e}");
}

#[test]
fn a_wrong_type_is_refused() {
    let e = refused(&SMALL.replace("viscosity: 0.05", "viscosity: \"thick\""));
    assert!(e.contains("bad.ron:5:"), "{e}");
}

#[test]
fn an_unknown_kernel_lists_the_allowed_ones() {
    let e = refused(&SMALL.replace("kernel: Ib4", "kernel: Ib5"));
    assert!(e.contains("Ib5") && e.contains("Ib4"), "{e}");
}

#[test]
fn a_negative_or_zero_dt_is_refused() {
    for bad in ["-0.001", "0.0"] {
        let e = refused(&SMALL.replace("dt: 0.001", &format!("dt: {bad}")));
        assert!(e.contains("bad.ron:6:"), "{e}");
        assert!(e.contains("positive"), "{e}");
    }
}

#[test]
fn a_grid_too_small_for_the_kernel_is_refused() {
    let e = refused(&SMALL.replace("kernel: Ib4", "kernel: Ib6").replace(
        "cells: [16, 16], lower: [0.0, 0.0], upper: [1.0, 1.0]",
        "cells: [4, 4], lower: [0.0, 0.0], upper: [1.0, 1.0]",
    ));
    assert!(e.contains("grid.cells[0]") && e.contains("Ib6"), "{e}");
    assert!(e.contains("bad.ron:4:"), "{e}");
}

#[test]
fn a_structure_point_outside_the_domain_is_refused() {
    // Along a bounded axis (along a periodic one the membrane may straddle the boundary).
    let walls = SMALL.replace(
        "upper: [1.0, 1.0])",
        "upper: [1.0, 1.0], boundary: [Walls(NoSlip), Walls(NoSlip)])",
    );
    assert_ne!(walls, SMALL);
    let e = refused(&walls.replace("center: [0.5, 0.5]", "center: [0.9, 0.5]"));
    assert!(
        e.contains("structures[0]") && e.contains("outside the domain"),
        "{e}"
    );
}

#[test]
fn a_closed_curve_with_fewer_than_three_points_is_refused() {
    let e = refused(&SMALL.replace("points: 40", "points: 2"));
    assert!(e.contains("bad.ron:11:"), "{e}");
    assert!(e.contains(">= 3"), "{e}");
}

#[test]
fn a_tether_shake_with_the_wrong_dimension_is_refused() {
    let tethered = SMALL.replace(
        "forces: [Springs(stiffness: 10.0, rest_length: Zero)],",
        "forces: [Springs(stiffness: 10.0, rest_length: Zero),\n                 Tethers(points: [0], stiffness: 5.0, motion: Shake(amplitude: [0.01, 0.0, 0.0], period: 0.1, cycles: 2.0))],",
    );
    let e = refused(&tethered);
    assert!(e.contains("forces[1].motion.amplitude"), "{e}");
    assert!(e.contains("bad.ron:13:69:"), "{e}");
    let ok = tethered.replace("[0.01, 0.0, 0.0]", "[0.01, 0.0]");
    let dir = tempfile::tempdir().unwrap();
    let case = write_case(dir.path(), "ok.ron", &ok);
    let out = ib()
        .args(["check", case.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let e = refused(&tethered.replace("cycles: 2.0", "cycles: 0.0"));
    assert!(
        e.contains("bad.ron:13:119:") && e.contains("positive"),
        "{e}"
    );
}

#[test]
fn a_missing_file_is_reported() {
    let out = ib()
        .args(["check", "/nonexistent/case.ron"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(
        String::from_utf8(out.stderr)
            .unwrap()
            .contains("/nonexistent/case.ron")
    );
}

#[test]
fn every_shipped_case_loads() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases");
    let mut n = 0;
    for e in std::fs::read_dir(root).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "ron") {
            let out = ib().args(["check", p.to_str().unwrap()]).output().unwrap();
            assert!(
                out.status.success(),
                "{}: {}",
                p.display(),
                String::from_utf8_lossy(&out.stderr)
            );
            n += 1;
        }
    }
    assert!(n >= 5);
}

#[test]
fn a_heart_that_does_not_fit_is_refused_by_check() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/heart_left.ron");
    let text = std::fs::read_to_string(root).unwrap();
    let e = refused(&text.replace(
        "    heart: (\n",
        "    heart: (\n        params: (aortic_valve: (ring_radius: 1.3)),\n",
    ));
    assert!(
        e.contains("aortic_valve.ring_radius") && e.contains("does not fit"),
        "{e}"
    );
}
