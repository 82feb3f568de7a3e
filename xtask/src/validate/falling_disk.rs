//! `falling_disk_2d`: a heavy disk falling in a closed box, its mass given once as spread
//! density (variable-density multigrid solve) and once by penalty ghost points (uniform
//! density); the two terminal velocities must agree within 5%.
//!
//! A second pair runs the disk in a periodic unit box (the excess weight balanced by a uniform
//! mean pressure gradient): there the penalty disk keeps the uniform-density FFT solver while
//! the spread disk needs the multigrid one, so the comparison also crosses the two solvers.
//!
//! The terminal velocity is the least-squares slope of the centroid height over the last 40%
//! of the run (the disk has reached it by then: the velocity relaxes on the time scale
//! m / (C mu) ~ 0.2 of the added and excess mass against the drag).

use super::util::{centroid, load_case, run_to_end};
use super::{Check, Metric};
use ib::run::case::{Case, MassMethod, ShapeSpec};
use std::path::Path;
use std::time::Instant;

/// Runs one mass method; returns the times, centroid heights (unwrapped across a periodic
/// end), wall seconds and the fluid solver's name.
fn fall(case: &Case) -> anyhow::Result<(Vec<f64>, Vec<f64>, f64, &'static str)> {
    let (mut t, mut y) = (Vec::new(), Vec::new());
    let start = Instant::now();
    let sim = run_to_end::<2>(case, |sim| {
        t.push(sim.time());
        y.push(centroid(&sim.bodies()[0].x)[1]);
    })?;
    Ok((t, y, start.elapsed().as_secs_f64(), sim.solver().name()))
}

/// The same case with the penalty method (K = 10 per point).
fn with_penalty(case: &Case) -> Case {
    let mut penalty = case.clone();
    let mass = penalty.structures[0]
        .mass
        .as_mut()
        .expect("the shipped case has a massive disk");
    mass.method = MassMethod::Penalty {
        stiffness: super::util::positive(10.0),
    };
    penalty
}

/// The disk in a periodic unit box, run to t = 1.
fn periodic_box(case: &Case) -> Case {
    let mut c = case.clone();
    c.name = "falling_disk_periodic".into();
    c.grid.boundary.clear();
    c.grid.cells = vec![32, 32];
    c.grid.upper = vec![1.0, 1.0];
    c.time.end_time = super::util::positive(1.0);
    if let ShapeSpec::Circle { center, .. } = &mut c.structures[0].shape {
        *center = vec![0.5, 0.5];
    }
    c
}

/// Terminal velocities of both methods and the metrics comparing them.
fn compare(spread: &Case, label: &str, metrics: &mut Vec<Metric>) -> anyhow::Result<f64> {
    let penalty = with_penalty(spread);
    let t0 = 0.6 * spread.time.end_time.get();
    let (ts, ys, wall_s, solver_s) = fall(spread)?;
    let (tp, yp, wall_p, solver_p) = fall(&penalty)?;
    let (vs, vp) = (slope(&ts, &ys, t0), slope(&tp, &yp, t0));
    metrics.push(Metric::new(
        &format!("terminal_velocity_spread{label}"),
        vs,
        Check::Report,
        format!("mass spread as density ({solver_s}); slope of the centroid height for t >= {t0}; wall {wall_s:.1} s"),
    ));
    metrics.push(Metric::new(
        &format!("terminal_velocity_penalty{label}"),
        vp,
        Check::Report,
        format!("penalty ghost points K = 10 ({solver_p}); wall {wall_p:.1} s"),
    ));
    metrics.push(Metric::new(
        &format!("falls_down{label}"),
        -vs.max(vp),
        Check::AtLeast(0.0),
        "minus the slower terminal velocity: positive when both disks fall",
    ));
    metrics.push(Metric::new(
        &format!("mass_methods_relative_difference{label}"),
        (vs - vp).abs() / vs.abs().max(vp.abs()),
        Check::AbsAtMost(0.05),
        "|v_spread - v_penalty| / max |v|",
    ));
    Ok(vs)
}

/// Least-squares slope of `y(t)` over the samples with `t >= t0`.
fn slope(t: &[f64], y: &[f64], t0: f64) -> f64 {
    let pts: Vec<(f64, f64)> = t
        .iter()
        .zip(y)
        .filter(|(t, _)| **t >= t0)
        .map(|(a, b)| (*a, *b))
        .collect();
    let n = pts.len() as f64;
    let mt = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let sty: f64 = pts.iter().map(|p| (p.0 - mt) * (p.1 - my)).sum();
    let stt: f64 = pts.iter().map(|p| (p.0 - mt).powi(2)).sum();
    sty / stt
}

/// Runs the validation; `quick` stops the closed box at t = 1 (the velocity is then within a
/// few percent of terminal, and both methods are compared at the same state).
pub fn run(quick: bool, _out: &Path) -> anyhow::Result<Vec<Metric>> {
    let mut closed = load_case("falling_disk_2d")?;
    if quick {
        closed.time.end_time = super::util::positive(1.0);
    }
    let mut metrics = Vec::new();
    let vs = compare(&closed, "", &mut metrics)?;
    compare(&periodic_box(&closed), "_periodic", &mut metrics)?;
    let (rho, mu) = (closed.fluid.density.get(), closed.fluid.viscosity.get());
    metrics.push(Metric::new(
        "reynolds_number",
        rho * vs.abs() * 0.25 / mu,
        Check::Report,
        "closed box: rho |v| d / mu with the spread-mass terminal velocity, d = 2 R = 0.25",
    ));
    Ok(metrics)
}
