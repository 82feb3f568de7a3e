//! The per-core speed goals: step times of the fluid solver and of full IB steps at
//! the benchmark resolutions, measured the way the criterion benches set them up.

use super::scaling::{StepTime, time_steps};
use crate::validate::taylor_green;
use crate::validate::util::{curve_case_at, load_case, positive};
use ib::run::build;
use ib::run::case::ShapeSpec;
use serde::Serialize;

/// One goal and what was measured.
#[derive(Clone, Debug, Serialize)]
pub struct Goal {
    /// What is timed.
    pub what: String,
    /// The goal, milliseconds per step on one core.
    pub goal_ms: f64,
    /// The measured step time.
    pub time: StepTime,
    /// Whether the median thread CPU time is within the goal.
    pub met: bool,
}

impl Goal {
    fn new(what: String, goal_ms: f64, time: StepTime) -> Self {
        println!(
            "   {what}: cpu {:.2} ms (goal {goal_ms} ms), wall {:.2} ms",
            time.cpu_ms, time.wall_ms
        );
        Self {
            what,
            goal_ms,
            met: time.cpu_ms <= goal_ms,
            time,
        }
    }
}

/// Measures the four goals; `quick`: at tiny sizes (the goals then do not apply).
pub fn measure(quick: bool) -> anyhow::Result<Vec<Goal>> {
    let (n2, n3, ref3) = if quick { (32, 16, 2) } else { (512, 128, 6) };
    let mut goals = Vec::new();
    let tg2 = taylor_green::case_at::<2>(&load_case("taylor_green_2d")?, n2, 1.0, 1e3);
    let mut sim = build::<2>(&tg2)?;
    sim.set_pressure_output(false);
    let t = time_steps(&mut sim, 2, (10, 40), 1.0)?;
    goals.push(Goal::new(
        format!("2D fluid (projection) step, {n2}^2"),
        2.0,
        t,
    ));
    let tg3 = taylor_green::case_at::<3>(&load_case("taylor_green_3d")?, n3, 1.0, 1e3);
    let mut sim = build::<3>(&tg3)?;
    sim.set_pressure_output(false);
    let t = time_steps(&mut sim, 1, (5, 20), 2.0)?;
    goals.push(Goal::new(
        format!("3D fluid (projection) step, {n3}^3"),
        25.0,
        t,
    ));
    let membrane = curve_case_at(&load_case("membrane_2d")?, n2);
    let mut sim = build::<2>(&membrane)?;
    sim.set_pressure_output(false);
    let np = sim.bodies()[0].x.len();
    let t = time_steps(&mut sim, 2, (10, 40), 1.0)?;
    goals.push(Goal::new(
        format!("full IB step membrane_2d, {n2}^2, {np} points"),
        4.0,
        t,
    ));
    // As crates/ib-run/benches/ib_step.rs: 128^3, icosphere refinement 6, dt / 2.
    let mut sphere = load_case("sphere_membrane_3d")?;
    sphere.grid.cells = vec![n3; 3];
    sphere.time.dt = positive(sphere.time.dt.get() * 64.0 / n3 as f64);
    for s in &mut sphere.structures {
        if let ShapeSpec::Ellipsoid { refinement, .. } = &mut s.shape {
            *refinement = ref3;
        }
    }
    let mut sim = build::<3>(&sphere)?;
    sim.set_pressure_output(false);
    let np = sim.bodies()[0].x.len();
    let t = time_steps(&mut sim, 1, (3, 10), 2.0)?;
    goals.push(Goal::new(
        format!("full IB step sphere_membrane_3d, {n3}^3, {np} points"),
        45.0,
        t,
    ));
    Ok(goals)
}
