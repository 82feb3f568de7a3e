//! The uniform external sink acts inside cavities too: a passive sphere in a periodic box with
//! a point source outside it shrinks by the sink's share, `dV/dt = -Q V / V_domain`, and
//! `Simulation::cavity_sink_volume` (the `vs_NAME` column) accounts for it.

use ib_grid::Grid;
use ib_ns::{Advection, FluidParams, FluidState, PeriodicFftSolver};
use ib_run::case::parse;
use ib_run::cavity::Cavity;
use ib_run::loads::{PointSource, SourceLaw};
use ib_run::tracers::Tracers;
use ib_run::{Body, Plan, Setup, Simulation};
use ib_structure::builders::sphere;
use ib_structure::{Structure, TimeFunction, Topology};
use std::path::Path;

const N: usize = 32;
const DT: f64 = 1.0e-3;
const STEPS: usize = 100;
/// Source strength (volume per time) in the unit box: the sink drains 10% of any volume
/// per unit time.
const Q: f64 = 0.1;
const R: f64 = 0.2;

/// The case text only gives the plan (solver, kernel, schedule); the simulation is set up by
/// hand below, because cases declare no cavities (the heart section adds its own).
fn plan() -> Plan {
    let text = format!(
        r#"Case(
        name: "cavity_sink",
        grid: (cells: [{N}, {N}, {N}], lower: [0.0, 0.0, 0.0], upper: [1.0, 1.0, 1.0]),
        fluid: (density: 1.0, viscosity: 0.1, advection: None),
        time: (dt: {DT:?}, end_time: {end:?}),
        structures: [(name: "ball", shape: Sphere(center: [0.5, 0.5, 0.5], radius: {R:?}, refinement: 4))],
        sources: [(name: "q", position: [0.1, 0.1, 0.1], strength: Constant({Q:?}))],
        output: (interval: 1000, vtk: false),
    )"#,
        end = DT * STEPS as f64
    );
    Plan::new(&parse(&text, Path::new("cavity_sink.ron")).unwrap_or_else(|e| panic!("{e}")))
}

fn simulation(source: bool) -> Simulation<3> {
    let plan = plan();
    let grid = Grid::<3>::periodic([N; 3], 1.0 / N as f64, [0.0; 3]).unwrap();
    let params = FluidParams {
        rho: 1.0,
        mu: 0.1,
        drag: 0.0,
        advection: Advection::None,
    };
    let shape = sphere([0.5; 3], R, 4).unwrap();
    let Topology::Surface { triangles, .. } = shape.topology.clone() else {
        panic!("a sphere is a surface")
    };
    let ball = Structure::from_shape("ball", shape, Vec::new()).unwrap();
    let law = SourceLaw::Prescribed(TimeFunction::Constant(Q));
    Simulation::new(Setup {
        fluid: FluidState::new(&grid),
        solver: Box::new(PeriodicFftSolver::new(&grid, params).unwrap()),
        grid,
        kernel: plan.kernel,
        plan,
        bodies: vec![Body::new(ball)],
        tracers: Tracers::new(Vec::new(), Vec::new()),
        sources: if source {
            vec![PointSource::new("q", [0.1; 3], law)]
        } else {
            Vec::new()
        },
        gauges: Vec::new(),
        meters: Vec::new(),
        cavities: vec![Cavity {
            name: "ball".into(),
            structure: 0,
            triangles,
        }],
        body_force: [0.0; 3],
        gravity: [0.0; 3],
        inflow: Vec::new(),
        dt: DT,
    })
}

#[test]
fn a_cavity_loses_the_external_sinks_share() {
    let mut sim = simulation(true);
    let v0 = sim.cavity_volume(0);
    for _ in 0..STEPS {
        sim.step().unwrap();
    }
    let (v, vs) = (sim.cavity_volume(0), sim.cavity_sink_volume(0));
    let t = sim.time();
    // Exact for the exact flow: V(t) = V0 exp(-Q t), the volume lost V0 (1 - exp(-Q t)). The
    // share integrates the cavity's computed volume, which follows it to 0.4% of the change
    // (measured: -3.3155e-4 against -3.3271e-4), so it agrees to ~1e-5 of itself.
    let exact = -v0 * (1.0 - (-Q * t).exp());
    println!(
        "sphere of {v0:.6e}: changed by {:.6e}, sink share {vs:.6e}, exact {exact:.6e}",
        v - v0
    );
    assert!((vs - exact).abs() < 1e-3 * exact.abs(), "{vs} vs {exact}");
    assert!(
        ((v - v0) - vs).abs() < 0.01 * vs.abs(),
        "the cavity changed by {}, the sink's share is {vs}",
        v - v0
    );
}

#[test]
fn without_sources_the_share_is_zero() {
    let mut sim = simulation(false);
    for _ in 0..3 {
        sim.step().unwrap();
    }
    assert_eq!(sim.cavity_sink_volume(0), 0.0);
    let cols = ib_run::diagnostics::columns(&sim);
    let row = ib_run::diagnostics::row(&sim);
    let k = cols
        .iter()
        .position(|c| c == "vs_ball")
        .expect("a vs_ball column");
    assert_eq!(row[k], 0.0);
}
