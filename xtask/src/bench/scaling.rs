//! Step time against grid size (the FFT fluid step) and against the number of Lagrangian
//! points at a fixed grid, with fitted exponents.

use super::clock::Stopwatch;
use crate::validate::taylor_green;
use crate::validate::util::{curve_case_at, load_case, positive};
use ib::run::case::{AtLeast3, ForceSpec, ShapeSpec};
use ib::run::{Simulation, build};
use serde::Serialize;

/// Median wall and thread CPU milliseconds of one step.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct StepTime {
    /// Median wall milliseconds per step.
    pub wall_ms: f64,
    /// Median thread CPU milliseconds per step.
    pub cpu_ms: f64,
    /// Median CPU milliseconds per step of the whole process (every thread of the pool).
    pub process_cpu_ms: f64,
    /// Steps timed.
    pub steps: usize,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Times single steps of `sim` after `warmup` untimed ones: as many as fill about
/// `budget_s` seconds of CPU, between `min` and `max` steps; the medians.
pub fn time_steps<const D: usize>(
    sim: &mut Simulation<D>,
    warmup: usize,
    (min, max): (usize, usize),
    budget_s: f64,
) -> anyhow::Result<StepTime> {
    for _ in 0..warmup {
        sim.step()?;
    }
    let (mut wall, mut cpu, mut process) = (Vec::new(), Vec::new(), Vec::new());
    let mut spent = 0.0;
    while wall.len() < min || (wall.len() < max && spent < budget_s) {
        let w = Stopwatch::start();
        sim.step()?;
        let t = w.elapsed();
        spent += if t.cpu_s.is_finite() {
            t.cpu_s
        } else {
            t.wall_s
        };
        wall.push(t.wall_s * 1e3);
        cpu.push(t.cpu_s * 1e3);
        process.push(t.process_cpu_s * 1e3);
    }
    let steps = cpu.len();
    Ok(StepTime {
        wall_ms: median(wall),
        cpu_ms: median(cpu),
        process_cpu_ms: median(process),
        steps,
    })
}

/// One measured size.
#[derive(Clone, Debug, Serialize)]
pub struct ScalingRow {
    /// `grid_2d`, `grid_3d` or `points_2d`.
    pub series: &'static str,
    /// Cells per side.
    pub n: usize,
    /// Grid cells `n^D`.
    pub cells: usize,
    /// Lagrangian points.
    pub points: usize,
    /// Step time.
    pub time: StepTime,
}

/// Fluid step time (Taylor–Green case, FFT solver, skew-symmetric advection) over `grids`.
pub fn grid_scaling<const D: usize>(grids: &[usize]) -> anyhow::Result<Vec<ScalingRow>> {
    let name = if D == 2 {
        "taylor_green_2d"
    } else {
        "taylor_green_3d"
    };
    let base = load_case(name)?;
    let mut rows = Vec::new();
    for &n in grids {
        let case = taylor_green::case_at::<D>(&base, n, 1.0, 1e3);
        let mut sim = build::<D>(&case)?;
        sim.set_output_step(false);
        let time = time_steps(&mut sim, 2, (5, 60), 1.0)?;
        println!(
            "   fluid step {n}^{D}: cpu {:.3} ms, wall {:.3} ms",
            time.cpu_ms, time.wall_ms
        );
        rows.push(ScalingRow {
            series: if D == 2 { "grid_2d" } else { "grid_3d" },
            n,
            cells: n.pow(D as u32),
            points: 0,
            time,
        });
    }
    Ok(rows)
}

/// Full IB step time of `membrane_2d` on `n^2` cells with the shipped points per cell times
/// each of `factors`; first row: no structure at all. The springs' `stiffness` is divided by
/// the factor, so that the link stiffness `stiffness / ds`, the stiffness bound and the step's
/// stability stay those of the shipped membrane while the points multiply: the timing is of
/// the IB work only, on a small grid (its fluid step is a small part of the step).
pub fn points_scaling(n: usize, factors: &[f64]) -> anyhow::Result<Vec<ScalingRow>> {
    let base = curve_case_at(&load_case("membrane_2d")?, n);
    let mut rows = Vec::new();
    let mut fluid_only = base.clone();
    fluid_only.structures.clear();
    let variants = std::iter::once(None).chain(factors.iter().copied().map(Some));
    for f in variants {
        let mut case = if f.is_some() {
            base.clone()
        } else {
            fluid_only.clone()
        };
        if let Some(f) = f {
            for s in &mut case.structures {
                if let ShapeSpec::Ellipse { points, .. } = &mut s.shape {
                    let np = (points.get() as f64 * f).round() as usize;
                    *points = AtLeast3::new(np).expect("at least 3 points");
                }
                for force in &mut s.forces {
                    if let ForceSpec::Springs { stiffness, .. } = force {
                        *stiffness = positive(stiffness.get() / f);
                    }
                }
            }
        }
        let mut sim = build::<2>(&case)?;
        sim.set_output_step(false);
        let points = sim.bodies().iter().map(|b| b.x.len()).sum();
        let time = time_steps(&mut sim, 2, (5, 60), 1.0)?;
        println!(
            "   IB step {n}^2, {points} points: cpu {:.3} ms, wall {:.3} ms",
            time.cpu_ms, time.wall_ms
        );
        rows.push(ScalingRow {
            series: "points_2d",
            n,
            cells: n * n,
            points,
            time,
        });
    }
    Ok(rows)
}

/// Least-squares slope of `log y` against `log x` over the positive finite pairs.
pub fn loglog_slope(x: &[f64], y: &[f64]) -> f64 {
    let (xs, ys): (Vec<f64>, Vec<f64>) = x
        .iter()
        .zip(y)
        .filter(|(a, b)| **a > 0.0 && **b > 0.0 && a.is_finite() && b.is_finite())
        .map(|(a, b)| (a.ln(), b.ln()))
        .unzip();
    let n = xs.len() as f64;
    if xs.len() < 2 {
        return f64::NAN;
    }
    let mx = xs.iter().sum::<f64>() / n;
    let my = ys.iter().sum::<f64>() / n;
    let sxy: f64 = xs.iter().zip(&ys).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = xs.iter().map(|a| (a - mx) * (a - mx)).sum();
    sxy / sxx
}

/// Fitted exponents of one scaling series.
#[derive(Clone, Debug, Serialize)]
pub struct Fit {
    /// The series.
    pub series: &'static str,
    /// Slope of log t against log of the size (cells or points).
    pub exponent: f64,
    /// Slope of log t against log(N log N) (grids; 1 means N log N).
    pub exponent_n_log_n: f64,
    /// Time per unit of the model (ms per N log2 N, or per point), finest size over coarsest.
    pub model_ratio: f64,
}

/// Fits the grid series: t against N = cells and against N log2 N.
pub fn fit_grid(series: &'static str, rows: &[ScalingRow]) -> Fit {
    let n: Vec<f64> = rows.iter().map(|r| r.cells as f64).collect();
    let nlogn: Vec<f64> = n.iter().map(|v| v * v.log2()).collect();
    let t: Vec<f64> = rows.iter().map(|r| r.time.cpu_ms).collect();
    let per = |k: usize| t[k] / nlogn[k];
    Fit {
        series,
        exponent: loglog_slope(&n, &t),
        exponent_n_log_n: loglog_slope(&nlogn, &t),
        model_ratio: per(t.len() - 1) / per(0),
    }
}

/// Fits the points series: the step time beyond the fluid-only step (row 0) against points.
pub fn fit_points(rows: &[ScalingRow]) -> Fit {
    let t0 = rows[0].time.cpu_ms;
    let ib = &rows[1..];
    let p: Vec<f64> = ib.iter().map(|r| r.points as f64).collect();
    let extra: Vec<f64> = ib.iter().map(|r| r.time.cpu_ms - t0).collect();
    let per = |k: usize| extra[k] / p[k];
    Fit {
        series: "points_2d",
        exponent: loglog_slope(&p, &extra),
        exponent_n_log_n: f64::NAN,
        model_ratio: per(p.len() - 1) / per(0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slopes_and_fits_recover_the_model_laws() {
        let x = [1.0, 2.0, 4.0, 8.0];
        let y: Vec<f64> = x.iter().map(|v: &f64| 3.0 * v.powf(1.5)).collect();
        assert!((loglog_slope(&x, &y) - 1.5).abs() < 1e-12);
        assert!(loglog_slope(&[1.0], &[1.0]).is_nan());
        let row = |cells: usize, points: usize, cpu_ms: f64| ScalingRow {
            series: "t",
            n: 0,
            cells,
            points,
            time: StepTime {
                wall_ms: cpu_ms,
                cpu_ms,
                process_cpu_ms: cpu_ms,
                steps: 1,
            },
        };
        let grid: Vec<_> = [64usize, 128, 256, 512]
            .map(|n| n * n)
            .map(|c| row(c, 0, 1e-5 * c as f64 * (c as f64).log2()))
            .into();
        let f = fit_grid("g", &grid);
        assert!((f.exponent_n_log_n - 1.0).abs() < 1e-12 && (f.model_ratio - 1.0).abs() < 1e-12);
        assert!(f.exponent > 1.05 && f.exponent < 1.15, "{}", f.exponent);
        let pts = vec![
            row(1, 0, 5.0),
            row(1, 100, 6.0),
            row(1, 200, 7.0),
            row(1, 400, 9.0),
        ];
        let f = fit_points(&pts);
        assert!((f.exponent - 1.0).abs() < 1e-12 && (f.model_ratio - 1.0).abs() < 1e-12);
    }
}
