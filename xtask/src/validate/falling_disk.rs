//! `falling_disk_2d`: a heavy disk falling in a closed box, its mass given once as spread
//! density (variable-density multigrid solve) and once by penalty ghost points (uniform
//! density); the two terminal velocities must agree within 5%.
//!
//! The terminal velocity is the least-squares slope of the centroid height over the last 40%
//! of the run (the disk has reached it by then: the velocity relaxes on the time scale
//! m / (C mu) ~ 0.2 of the added and excess mass against the drag).

use super::util::{centroid, load_case, run_to_end};
use super::{Check, Metric};
use ib::run::case::{Case, MassMethod};
use std::path::Path;
use std::time::Instant;

/// Runs one mass method; returns the times, centroid heights and wall seconds.
fn fall(case: &Case) -> anyhow::Result<(Vec<f64>, Vec<f64>, f64)> {
    let (mut t, mut y) = (Vec::new(), Vec::new());
    let start = Instant::now();
    run_to_end::<2>(case, |sim| {
        t.push(sim.time());
        y.push(centroid(&sim.bodies()[0].x)[1]);
    })?;
    Ok((t, y, start.elapsed().as_secs_f64()))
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

/// Runs the validation; `quick` stops at t = 1 (the velocity is then within a few percent of
/// terminal, and both methods are compared at the same state).
pub fn run(quick: bool, _out: &Path) -> anyhow::Result<Vec<Metric>> {
    let mut spread = load_case("falling_disk_2d")?;
    if quick {
        spread.time.end_time = super::util::positive(1.0);
    }
    let mut penalty = spread.clone();
    let mass = penalty.structures[0]
        .mass
        .as_mut()
        .expect("the shipped case has a massive disk");
    mass.method = MassMethod::Penalty {
        stiffness: super::util::positive(10.0),
    };
    let end = spread.time.end_time.get();
    let t0 = 0.6 * end;
    let (ts, ys, wall_s) = fall(&spread)?;
    let (tp, yp, wall_p) = fall(&penalty)?;
    let (vs, vp) = (slope(&ts, &ys, t0), slope(&tp, &yp, t0));
    let (rho, mu) = (spread.fluid.density.get(), spread.fluid.viscosity.get());
    let diameter = 0.25;
    let re = rho * vs.abs() * diameter / mu;
    Ok(vec![
        Metric::new(
            "terminal_velocity_spread",
            vs,
            Check::Report,
            format!(
                "mass spread as density (multigrid, variable rho); slope of the centroid height for t >= {t0}; wall {wall_s:.1} s"
            ),
        ),
        Metric::new(
            "terminal_velocity_penalty",
            vp,
            Check::Report,
            format!("penalty ghost points K = 10 (multigrid, uniform rho); wall {wall_p:.1} s"),
        ),
        Metric::new(
            "falls_down",
            -vs.min(vp),
            Check::AtLeast(0.0),
            "minus the slower terminal velocity: positive when both disks fall",
        ),
        Metric::new(
            "mass_methods_relative_difference",
            (vs - vp).abs() / vs.abs().max(vp.abs()),
            Check::AbsAtMost(0.05),
            "|v_spread - v_penalty| / max |v|",
        ),
        Metric::new(
            "reynolds_number",
            re,
            Check::Report,
            "rho |v| d / mu with the spread-mass terminal velocity, d = 2 R = 0.25",
        ),
    ])
}
