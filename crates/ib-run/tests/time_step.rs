//! The IB time step against exact answers: markers in a uniformly accelerated fluid, the area
//! growth of a membrane around a source, and a blow-up that stops with a diagnosis.

use ib_run::case::parse;
use ib_run::{RunError, RunOptions, Silent, build, run_case};
use std::path::Path;

fn case(text: &str) -> ib_run::case::Case {
    parse(text, Path::new("test.ron")).unwrap()
}

#[test]
fn markers_in_a_uniformly_accelerated_fluid_move_exactly() {
    // A uniform body force b accelerates the periodic fluid uniformly: u = b t / rho. The
    // midpoint rule integrates the linear-in-time velocity exactly: X = X0 + b t^2 / (2 rho).
    let c = case(
        r#"Case(
        name: "accel",
        grid: (cells: [16, 8, 8], lower: [0.0, 0.0, 0.0], upper: [2.0, 1.0, 1.0]),
        fluid: (density: 2.0, viscosity: 0.1, advection: SkewSymmetric),
        time: (dt: 0.01, end_time: 0.2),
        body_force: [0.3, -0.2, 0.1],
        tracers: [Line(start: [0.1, 0.2, 0.3], end: [1.9, 0.8, 0.7], points: 7)],
        structures: [(name: "s", shape: Segment(start: [0.5, 0.5, 0.5], end: [1.5, 0.5, 0.5], points: 11),
                      forces: [])],
    )"#,
    );
    let mut sim = build::<3>(&c).unwrap();
    let x0: Vec<[f64; 3]> = sim.tracers().to_vec();
    let s0: Vec<[f64; 3]> = sim.bodies()[0].x.clone();
    for _ in 0..c.steps() {
        sim.step().unwrap();
    }
    let t = sim.time();
    let b = [0.3, -0.2, 0.1];
    for (x, x0) in sim
        .tracers()
        .iter()
        .chain(&sim.bodies()[0].x)
        .zip(x0.iter().chain(&s0))
    {
        for d in 0..3 {
            let exact = x0[d] + b[d] * t * t / (2.0 * 2.0);
            assert!(
                (x[d] - exact).abs() < 1e-13,
                "axis {d}: {} vs {exact}",
                x[d]
            );
        }
    }
    let u = &sim.fluid().u;
    for d in 0..3 {
        for v in u.component(d).as_slice() {
            assert!((v - b[d] * t / 2.0).abs() < 1e-13);
        }
    }
}

#[test]
fn a_membrane_around_a_source_grows_at_the_source_rate() {
    // A point source of strength Q inside a closed curve, balanced by a uniform sink over the
    // box of area V: the enclosed area grows at Q (1 - A / V). The membrane has no force, so
    // it is a passive marker line. The kernel spreads the source over 4h, well inside.
    let q = 0.05;
    let c = case(&format!(
        r#"Case(
        name: "source",
        grid: (cells: [64, 64], lower: [0.0, 0.0], upper: [1.0, 1.0]),
        fluid: (density: 1.0, viscosity: 0.05, advection: None),
        time: (dt: 0.002, end_time: 0.2),
        structures: [(name: "ring", shape: Circle(center: [0.5, 0.5], radius: 0.2, points: 400), forces: [])],
        sources: [(name: "q", position: [0.5, 0.5], strength: Constant({q}))],
    )"#
    ));
    let mut sim = build::<2>(&c).unwrap();
    let body = |s: &ib_run::Simulation<2>| {
        let b = &s.bodies()[0];
        b.structure.enclosed_measure(&b.x).unwrap()
    };
    let a0 = body(&sim);
    for _ in 0..c.steps() {
        let info = sim.step().unwrap();
        assert!(
            info.max_div.unwrap() < 1e-9,
            "div u - s = {}",
            info.max_div.unwrap()
        );
    }
    let t = sim.time();
    // dA/dt = Q (1 - A): A(t) = 1 - (1 - A0) e^{-Q t} (V = 1).
    let exact = 1.0 - (1.0 - a0) * (-q * t).exp();
    let rel = (body(&sim) - exact).abs() / (exact - a0);
    assert!(rel < 0.02, "area growth off by {rel:.3e} of the change");
}

#[test]
fn a_blow_up_stops_the_run_and_keeps_the_last_good_output() {
    // Far too stiff for the time step: the explicit IB step is unstable and the values grow
    // until they are not finite.
    let c = case(
        r#"Case(
        name: "stiff",
        grid: (cells: [16, 16], lower: [0.0, 0.0], upper: [1.0, 1.0]),
        fluid: (density: 1.0, viscosity: 0.01, advection: SkewSymmetric),
        time: (dt: 0.01, end_time: 20.0),
        structures: [(name: "ring", shape: Ellipse(center: [0.5, 0.5], semi_axes: [0.2, 0.3], points: 60),
                      forces: [Springs(stiffness: 1.0e6, rest_length: Zero)])],
        output: (interval: 10, vtk: false),
    )"#,
    );
    let dir = tempfile::tempdir().unwrap();
    let err = run_case(&c, &RunOptions::new(dir.path().to_path_buf()), &mut Silent).unwrap_err();
    // The blow-up watch (`ib_run::blowup`) sees it before the values stop being finite.
    let RunError::Unstable {
        instability,
        last_output,
        ..
    } = &err
    else {
        panic!("expected an instability, got {err}");
    };
    let step = &instability.step;
    assert!(*last_output < *step && *last_output % 10 == 0);
    let (_, rows) = ib_run::output::read_csv(&dir.path().join("diagnostics.csv")).unwrap();
    assert_eq!(rows.last().unwrap()[0] as usize, *last_output);
    assert!(rows.iter().flatten().all(|v| v.is_finite()));
}
