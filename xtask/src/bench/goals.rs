//! The per-core speed goals: step times of the fluid solver and of full IB steps at
//! the benchmark resolutions, measured the way the criterion benches set them up; and the same
//! steps on one and two threads (the parallel speedup).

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

/// One timed goal case: what it is, its goal, and a closure that builds the simulation (in the
/// calling thread's pool) and times its steps.
struct Case {
    what: String,
    goal_ms: f64,
    time: Box<dyn Fn() -> anyhow::Result<StepTime> + Send + Sync>,
}

/// The four goal cases; `quick`: at tiny sizes (the goals then do not apply).
fn cases(quick: bool) -> anyhow::Result<Vec<Case>> {
    let (n2, n3, ref3) = if quick { (32, 16, 2) } else { (512, 128, 6) };
    let mut cases = Vec::new();
    let tg2 = taylor_green::case_at::<2>(&load_case("taylor_green_2d")?, n2, 1.0, 1e3);
    cases.push(Case {
        what: format!("2D fluid (projection) step, {n2}^2"),
        goal_ms: 2.0,
        time: Box::new(move || {
            let mut sim = build::<2>(&tg2)?;
            sim.set_output_step(false);
            time_steps(&mut sim, 2, (10, 40), 1.0)
        }),
    });
    let tg3 = taylor_green::case_at::<3>(&load_case("taylor_green_3d")?, n3, 1.0, 1e3);
    cases.push(Case {
        what: format!("3D fluid (projection) step, {n3}^3"),
        goal_ms: 25.0,
        time: Box::new(move || {
            let mut sim = build::<3>(&tg3)?;
            sim.set_output_step(false);
            time_steps(&mut sim, 1, (5, 20), 2.0)
        }),
    });
    let membrane = curve_case_at(&load_case("membrane_2d")?, n2);
    let np = build::<2>(&membrane)?.bodies()[0].x.len();
    cases.push(Case {
        what: format!("full IB step membrane_2d, {n2}^2, {np} points"),
        goal_ms: 4.0,
        time: Box::new(move || {
            let mut sim = build::<2>(&membrane)?;
            sim.set_output_step(false);
            time_steps(&mut sim, 2, (10, 40), 1.0)
        }),
    });
    // As crates/ib-run/benches/ib_step.rs: 128^3, icosphere refinement 6, dt / 2.
    let mut sphere = load_case("sphere_membrane_3d")?;
    sphere.grid.cells = vec![n3; 3];
    sphere.time.dt = positive(sphere.time.dt.get() * 64.0 / n3 as f64);
    for s in &mut sphere.structures {
        if let ShapeSpec::Ellipsoid { refinement, .. } = &mut s.shape {
            *refinement = ref3;
        }
    }
    let np = build::<3>(&sphere)?.bodies()[0].x.len();
    cases.push(Case {
        what: format!("full IB step sphere_membrane_3d, {n3}^3, {np} points"),
        goal_ms: 45.0,
        time: Box::new(move || {
            let mut sim = build::<3>(&sphere)?;
            sim.set_output_step(false);
            time_steps(&mut sim, 1, (3, 10), 2.0)
        }),
    });
    Ok(cases)
}

/// Measures the four goals, in the calling thread's pool (the bench's one-thread pool).
pub fn measure(quick: bool) -> anyhow::Result<Vec<Goal>> {
    cases(quick)?
        .into_iter()
        .map(|c| Ok(Goal::new(c.what, c.goal_ms, (c.time)()?)))
        .collect()
}

/// The step of one goal case in pools of 1 and 2 threads.
#[derive(Clone, Debug, Serialize)]
pub struct Speedup {
    /// What is timed.
    pub what: String,
    /// Medians with one thread.
    pub one: StepTime,
    /// Medians with two threads.
    pub two: StepTime,
    /// `one.wall_ms / two.wall_ms`.
    pub wall: f64,
    /// Two-thread CPU time of the whole process per step over two wall steps: the share of
    /// both cores the run had (1 when both were busy with it throughout, spinning included).
    pub utilization: f64,
}

/// Rounds of alternating one- and two-thread timings per case; the fastest of each is kept.
const ROUNDS: usize = 3;

/// Times every goal case in a one-thread and a two-thread pool, alternating [`ROUNDS`] times
/// and keeping each pool's fastest median: on a shared machine another job slows some rounds
/// down, never speeds one up.
pub fn speedups(quick: bool) -> anyhow::Result<Vec<Speedup>> {
    let pool = |t| rayon::ThreadPoolBuilder::new().num_threads(t).build();
    let (p1, p2) = (pool(1)?, pool(2)?);
    let fastest = |a: StepTime, b: StepTime| if b.wall_ms < a.wall_ms { b } else { a };
    let mut out = Vec::new();
    for c in cases(quick)? {
        let mut one = p1.install(|| (c.time)())?;
        let mut two = p2.install(|| (c.time)())?;
        for _ in 1..ROUNDS {
            one = fastest(one, p1.install(|| (c.time)())?);
            two = fastest(two, p2.install(|| (c.time)())?);
        }
        let (wall, utilization) = (
            one.wall_ms / two.wall_ms,
            two.process_cpu_ms / (2.0 * two.wall_ms),
        );
        println!(
            "   {}: wall {:.2} -> {:.2} ms, speedup {wall:.2}, utilization {utilization:.2}",
            c.what, one.wall_ms, two.wall_ms
        );
        out.push(Speedup {
            what: c.what,
            one,
            two,
            wall,
            utilization,
        });
    }
    Ok(out)
}
