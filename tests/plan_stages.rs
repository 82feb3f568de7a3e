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
            fluid: n
        }
    );
}
