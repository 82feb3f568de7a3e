//! The scene plan decides which stages run; a skipped stage never runs.

use ib::run::case::parse;
use ib::run::{StageCounts, build};
use std::path::Path;

fn case(text: &str) -> ib::run::case::Case {
    parse(text, Path::new("test.ron")).unwrap()
}

const FLUID_ONLY: &str = r#"Case(
    name: "fluid_only",
    grid: (cells: [16, 16], lower: [0.0, 0.0], upper: [6.283185307179586, 6.283185307179586]),
    fluid: (density: 1.0, viscosity: 0.1, advection: None),
    time: (dt: 0.01, end_time: 0.05),
    initial_velocity: TaylorGreen,
)"#;

#[test]
fn a_stokes_case_without_structures_spreads_interpolates_and_advects_nothing() {
    let c = case(FLUID_ONLY);
    let mut sim = build::<2>(&c).unwrap();
    for _ in 0..c.steps() {
        sim.step().unwrap();
    }
    assert_eq!(
        sim.stage_counts(),
        StageCounts {
            interpolate: 0,
            spread: 0,
            sources: 0,
            advection: 0,
            density: 0,
            fluid: 5
        }
    );
    let plan = sim.plan().to_string();
    assert!(plan.contains("skipped (Stokes)"), "{plan}");
    assert!(
        plan.contains("spreading and interpolation skipped"),
        "{plan}"
    );
}

#[test]
fn planned_stages_do_run() {
    let text = FLUID_ONLY
        .replace("advection: None", "advection: SkewSymmetric")
        .replace(
            "initial_velocity: TaylorGreen,",
            r#"initial_velocity: TaylorGreen,
    structures: [(name: "c", shape: Circle(center: [3.0, 3.0], radius: 1.0, points: 30),
                  forces: [Springs(stiffness: 1.0)])],
    sources: [(name: "q", position: [1.0, 1.0], strength: Constant(0.1))],"#,
        );
    let c = case(&text);
    let mut sim = build::<2>(&c).unwrap();
    for _ in 0..c.steps() {
        sim.step().unwrap();
    }
    let n = c.steps() as u64;
    assert_eq!(
        sim.stage_counts(),
        StageCounts {
            interpolate: 2 * n,
            spread: n,
            sources: n,
            // the first step evaluates N twice (its midpoint predictor), then once per step
            advection: n + 1,
            density: 0,
            fluid: n
        }
    );
}

/// A periodic case with one circle whose mass is `mass` (a RON `mass:` entry or nothing).
fn massive(mass: &str) -> ib::run::case::Case {
    let text = FLUID_ONLY.replace(
        "initial_velocity: TaylorGreen,",
        &format!(
            r#"initial_velocity: TaylorGreen,
    gravity: [0.0, -1.0],
    structures: [(name: "c", shape: Circle(center: [3.0, 3.0], radius: 1.0, points: 30),
                  forces: [Springs(stiffness: 1.0)]{mass})],"#
        ),
    );
    case(&text)
}

#[test]
fn the_density_stage_runs_only_when_mass_is_spread() {
    use ib::run::plan::FluidSolverKind;
    for (mass, spread) in [
        ("", false),
        (
            ", mass: Some((amount: Total(0.5), method: Penalty(stiffness: 100.0)))",
            false,
        ),
        (
            ", mass: Some((amount: PerPoint(0.01), method: Spread))",
            true,
        ),
    ] {
        let c = massive(mass);
        let mut sim = build::<2>(&c).unwrap();
        for _ in 0..c.steps() {
            sim.step().unwrap();
        }
        let n = c.steps() as u64;
        assert_eq!(
            sim.stage_counts().density,
            if spread { n } else { 0 },
            "{mass}"
        );
        let want = if spread {
            FluidSolverKind::Multigrid
        } else {
            FluidSolverKind::PeriodicFft
        };
        assert_eq!(sim.plan().solver, want, "{mass}");
        assert_eq!(
            sim.solver().name(),
            if spread {
                "multigrid projection"
            } else {
                "periodic FFT"
            }
        );
        let plan = sim.plan().to_string();
        if spread {
            assert!(plan.contains("spreads its mass"), "{plan}");
            assert!(plan.contains("mass spreading yes"), "{plan}");
        } else {
            assert!(plan.contains("mass spreading skipped"), "{plan}");
        }
    }
}

#[test]
fn walls_choose_the_multigrid_solver_and_say_why() {
    let text = FLUID_ONLY
        .replace(
            "upper: [6.283185307179586, 6.283185307179586])",
            "upper: [6.283185307179586, 6.283185307179586], boundary: [Periodic, Walls(NoSlip)])",
        )
        .replace("initial_velocity: TaylorGreen,", "");
    let c = case(&text);
    let sim = build::<2>(&c).unwrap();
    let plan = sim.plan().to_string();
    assert!(
        plan.contains("Multigrid (the grid has a bounded axis"),
        "{plan}"
    );
    assert!(
        plan.contains("boundaries     periodic, NoSlip/NoSlip"),
        "{plan}"
    );
}
