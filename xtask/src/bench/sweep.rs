//! The work–precision sweep: the validation cases over grids, kernels and time steps, each
//! run timed (wall and thread CPU) and its error measured against the exact or a reference
//! solution with the validations' own case builders and error measures.

use super::clock::Stopwatch;
use crate::validate::util::{curve_case_at, half_widths, load_case, positive, run_to_end};
use crate::validate::{pressurized_circle, taylor_green};
use ib::delta::KernelKind;
use ib::run::case::Case;
use serde::Serialize;

/// The kernels of the sweep (the IB3, IB4 and IB6 of the issue).
pub const KERNELS: [KernelKind; 3] = [KernelKind::Ib3, KernelKind::Ib4, KernelKind::Ib6];

/// The problems of the sweep.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Problem {
    /// 2D Taylor–Green vortex; exact solution.
    TaylorGreen2d,
    /// 3D ABC flow (the `taylor_green_3d` case); exact solution.
    TaylorGreen3d,
    /// Ellipse relaxing towards a circle; a finer reference run.
    Membrane2d,
    /// Static pressurized circle; exact pressure.
    PressurizedCircle2d,
}

impl Problem {
    /// Every problem, in report order.
    pub const ALL: [Problem; 4] = [
        Problem::TaylorGreen2d,
        Problem::TaylorGreen3d,
        Problem::Membrane2d,
        Problem::PressurizedCircle2d,
    ];

    /// The case name (`cases/NAME.ron`).
    pub fn name(self) -> &'static str {
        match self {
            Problem::TaylorGreen2d => "taylor_green_2d",
            Problem::TaylorGreen3d => "taylor_green_3d",
            Problem::Membrane2d => "membrane_2d",
            Problem::PressurizedCircle2d => "pressurized_circle_2d",
        }
    }

    /// What the error of a run is.
    pub fn error_measure(self) -> &'static str {
        match self {
            Problem::TaylorGreen2d | Problem::TaylorGreen3d => {
                "discrete L2 velocity error against the exact solution at the end time"
            }
            Problem::Membrane2d => {
                "largest difference of the membrane's x and y half-widths from the reference run's"
            }
            Problem::PressurizedCircle2d => {
                "L1 pressure error against the exact piecewise-constant Laplace-law pressure"
            }
        }
    }

    /// Whether the problem has an immersed structure (so the kernel matters).
    pub fn has_structure(self) -> bool {
        matches!(self, Problem::Membrane2d | Problem::PressurizedCircle2d)
    }
}

/// The grids, time-step factors and end times of one sweep.
#[derive(Clone, Debug, Serialize)]
pub struct Plan {
    /// Whether this is the `--quick` plan.
    pub quick: bool,
    /// Per problem: grid sizes N (cells per side).
    pub grids: Vec<(Problem, Vec<usize>)>,
    /// Per problem: factors applied to the shipped case's time step (scaled with h).
    pub dt_factors: Vec<(Problem, Vec<f64>)>,
    /// Per problem: the physical end time.
    pub end_times: Vec<(Problem, f64)>,
    /// Grid of the membrane reference run (IB4, shipped time step).
    pub membrane_reference_n: usize,
}

fn lookup<T: Clone>(table: &[(Problem, T)], p: Problem) -> T {
    table
        .iter()
        .find(|(q, _)| *q == p)
        .map(|(_, v)| v.clone())
        .expect("every problem is in the plan")
}

impl Plan {
    /// The full sweep (`cargo xtask bench`) or the tiny one (`--quick`).
    pub fn new(quick: bool) -> Self {
        use Problem::*;
        let (g2, g3, gm, mref) = if quick {
            (vec![16, 32], vec![8, 16], vec![32, 64], 128)
        } else {
            (
                vec![64, 128, 256, 512],
                vec![32, 64, 128],
                vec![64, 128, 256],
                512,
            )
        };
        Self {
            quick,
            grids: vec![
                (TaylorGreen2d, g2.clone()),
                (TaylorGreen3d, g3),
                (Membrane2d, gm),
                (PressurizedCircle2d, g2),
            ],
            // Stokes-like explicit IB runs are limited by the spring stiffness: the shipped
            // 0.016 h and twice it; the fluid alone by the CFL number: the shipped and half.
            dt_factors: vec![
                (TaylorGreen2d, vec![1.0, 0.5]),
                (TaylorGreen3d, vec![1.0, 0.5]),
                (Membrane2d, vec![1.0, 2.0]),
                (PressurizedCircle2d, vec![1.0, 2.0]),
            ],
            end_times: vec![
                (TaylorGreen2d, 0.5),
                (TaylorGreen3d, 0.5),
                (Membrane2d, if quick { 0.02 } else { 0.05 }),
                (PressurizedCircle2d, 0.01),
            ],
            membrane_reference_n: mref,
        }
    }

    /// Grid sizes of `p`.
    pub fn grids_of(&self, p: Problem) -> Vec<usize> {
        lookup(&self.grids, p)
    }

    /// Time-step factors of `p`.
    pub fn dt_factors_of(&self, p: Problem) -> Vec<f64> {
        lookup(&self.dt_factors, p)
    }

    /// End time of `p`.
    pub fn end_time_of(&self, p: Problem) -> f64 {
        lookup(&self.end_times, p)
    }
}

/// One timed run of the sweep.
#[derive(Clone, Debug, Serialize)]
pub struct Record {
    /// The case name.
    pub case: &'static str,
    /// Cells per side.
    pub n: usize,
    /// Kernel name, or `-` for a flow without a structure.
    pub kernel: String,
    /// Factor applied to the shipped (h-scaled) time step.
    pub dt_factor: f64,
    /// Time step.
    pub dt: f64,
    /// Steps taken.
    pub steps: usize,
    /// Lagrangian points.
    pub points: usize,
    /// The error (NaN for a failed run).
    pub error: f64,
    /// Wall seconds of the run (build plus steps).
    pub wall_s: f64,
    /// Thread CPU seconds of the run (build plus steps).
    pub cpu_s: f64,
    /// `ok`, or why the run failed (e.g. the blow-up detector's message).
    pub status: String,
    /// Whether the run is on its problem's Pareto front (CPU time against error).
    pub pareto: bool,
}

/// The case of one run: the shipped case at `n`, `kernel`, `dt_factor`, ending at `end`.
fn case_for(
    p: Problem,
    base: &Case,
    n: usize,
    kernel: Option<KernelKind>,
    dt_factor: f64,
    end: f64,
) -> Case {
    let mut case = match p {
        Problem::TaylorGreen2d => taylor_green::case_at::<2>(base, n, dt_factor, end),
        Problem::TaylorGreen3d => taylor_green::case_at::<3>(base, n, dt_factor, end),
        Problem::Membrane2d | Problem::PressurizedCircle2d => {
            let mut c = curve_case_at(base, n);
            c.time.dt = positive(c.time.dt.get() * dt_factor);
            c.time.end_time = positive(end);
            c
        }
    };
    if let Some(k) = kernel {
        case.kernel = k;
    }
    case
}

/// The indices of problem `p`'s records and their points (CPU seconds, error).
pub fn cost_and_error(records: &[Record], p: Problem) -> (Vec<usize>, Vec<(f64, f64)>) {
    let idx: Vec<usize> = (0..records.len())
        .filter(|&k| records[k].case == p.name())
        .collect();
    let pts = idx
        .iter()
        .map(|&k| (records[k].cpu_s, records[k].error))
        .collect();
    (idx, pts)
}

/// What a run measured: its error, time step, steps and points.
struct Outcome {
    error: f64,
    steps: usize,
    points: usize,
}

/// Runs a Taylor–Green `case` to its end: its velocity error against the exact solution.
fn taylor_green_outcome<const D: usize>(case: &Case) -> anyhow::Result<Outcome> {
    let sim = run_to_end::<D>(case, |_| {})?;
    Ok(Outcome {
        error: taylor_green::velocity_error(case, &sim),
        steps: sim.step_index(),
        points: 0,
    })
}

/// Runs `case` of problem `p` to its end and measures its error (`reference`: the membrane
/// reference half-widths).
fn measure(
    p: Problem,
    case: &Case,
    reference: Option<[f64; 2]>,
) -> anyhow::Result<(Outcome, [f64; 2])> {
    let points = |b: &[ib::run::Body<2>]| b.iter().map(|b| b.x.len()).sum();
    Ok(match p {
        Problem::TaylorGreen2d => (taylor_green_outcome::<2>(case)?, [f64::NAN; 2]),
        Problem::TaylorGreen3d => (taylor_green_outcome::<3>(case)?, [f64::NAN; 2]),
        Problem::Membrane2d => {
            let sim = run_to_end::<2>(case, |_| {})?;
            let w = half_widths(&sim.bodies()[0].x);
            let error = match reference {
                Some(r) => (w[0] - r[0]).abs().max((w[1] - r[1]).abs()),
                None => f64::NAN,
            };
            let n = points(sim.bodies());
            (
                Outcome {
                    error,
                    steps: sim.step_index(),
                    points: n,
                },
                w,
            )
        }
        Problem::PressurizedCircle2d => {
            let sim = run_to_end::<2>(case, |_| {})?;
            let error = pressurized_circle::pressure_l1_error(&sim);
            let n = points(sim.bodies());
            (
                Outcome {
                    error,
                    steps: sim.step_index(),
                    points: n,
                },
                [f64::NAN; 2],
            )
        }
    })
}

/// Runs one configuration, timed; a failed run becomes a record with its reason.
fn run_one(
    p: Problem,
    base: &Case,
    n: usize,
    kernel: Option<KernelKind>,
    dt_factor: f64,
    end: f64,
    reference: Option<[f64; 2]>,
) -> (Record, [f64; 2]) {
    let case = case_for(p, base, n, kernel, dt_factor, end);
    let watch = Stopwatch::start();
    let result = measure(p, &case, reference);
    let t = watch.elapsed();
    let (outcome, widths, status) = match result {
        Ok((o, w)) => (o, w, "ok".to_owned()),
        Err(e) => (
            Outcome {
                error: f64::NAN,
                steps: 0,
                points: 0,
            },
            [f64::NAN; 2],
            format!("{e:#}").replace(['\n', ','], ";"),
        ),
    };
    let record = Record {
        case: p.name(),
        n,
        kernel: kernel.map_or("-".to_owned(), |k| k.to_string()),
        dt_factor,
        dt: case.time.dt.get(),
        steps: outcome.steps,
        points: outcome.points,
        error: outcome.error,
        wall_s: t.wall_s,
        cpu_s: t.cpu_s,
        status,
        pareto: false,
    };
    (record, widths)
}

/// The membrane reference: half-widths of the IB4 run at `plan.membrane_reference_n` with the
/// shipped time step, and its timing record.
pub fn membrane_reference(plan: &Plan) -> anyhow::Result<([f64; 2], Record)> {
    let p = Problem::Membrane2d;
    let base = load_case(p.name())?;
    let n = plan.membrane_reference_n;
    let (rec, w) = run_one(
        p,
        &base,
        n,
        Some(KernelKind::Ib4),
        1.0,
        plan.end_time_of(p),
        None,
    );
    anyhow::ensure!(
        rec.status == "ok",
        "membrane reference run failed: {}",
        rec.status
    );
    Ok((w, rec))
}

/// Runs every configuration of `problem` in `plan`, printing one line per run.
pub fn sweep(
    plan: &Plan,
    problem: Problem,
    membrane_ref: Option<[f64; 2]>,
) -> anyhow::Result<Vec<Record>> {
    let base = load_case(problem.name())?;
    let kernels: Vec<Option<KernelKind>> = if problem.has_structure() {
        KERNELS.iter().copied().map(Some).collect()
    } else {
        vec![None]
    };
    let mut out = Vec::new();
    for n in plan.grids_of(problem) {
        for &k in &kernels {
            for f in plan.dt_factors_of(problem) {
                let end = plan.end_time_of(problem);
                let (r, _) = run_one(problem, &base, n, k, f, end, membrane_ref);
                println!(
                    "   {:<22} N={:<4} {:<4} dt x{:<3} {:>6} steps  error {:>9.3e}  cpu {:>8.3} s  wall {:>8.3} s  {}",
                    r.case,
                    r.n,
                    r.kernel,
                    r.dt_factor,
                    r.steps,
                    r.error,
                    r.cpu_s,
                    r.wall_s,
                    r.status
                );
                out.push(r);
            }
        }
    }
    Ok(out)
}
