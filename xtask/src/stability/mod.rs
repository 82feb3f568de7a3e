//! `cargo xtask stability`: the stability map of the explicit IB step.
//!
//! For each structure ([`cases::FAMILIES`]: the membrane and a filament), grid and stiffness
//! multiplier, the largest stable time step is found by geometric bisection
//! ([`probe::largest_stable`]; "stable" as defined in [`probe`]) and compared with the
//! explicit elastic estimate `dt_el = sqrt(rho h^2 / K)` of `ib_run::stability`, `K` the
//! structure's stiffness bound. The advective time step `h / max|u|` (CFL 1, `max|u|` of the
//! largest stable run) is reported for context.
//!
//! Checked, for every point: the measured limit lies between `dt_el` and
//! [`WARN_MARGIN`]` dt_el` (the estimate is pessimistic, and no stable time step lies past the
//! margin at which the case loader warns); for every structure and grid: the fitted exponent of
//! the limit against `K` is within the structure's
//! [`exponent_band`](cases::Family::exponent_band) of the estimate's `-1/2`.
//!
//! Writes `target/validation/stability/{stability.csv, stability.png, summary.json}`.
//! Full: grids 32, 64, 128 and stiffness times 1, 10, 100, 1000. Quick (CI): grid 32 and
//! stiffness times 1 and 100.

mod cases;
mod probe;
mod report;

use crate::validate::util::{fitted_order, positive};
use crate::validate::{Check, Metric};
use ib::run::stability::WARN_MARGIN;
use probe::Limit;
use std::path::Path;
use std::time::Instant;

/// Grids and stiffness multipliers of a sweep.
struct Sweep {
    grids: &'static [usize],
    multipliers: &'static [f64],
}

const FULL: Sweep = Sweep {
    grids: &[32, 64, 128],
    multipliers: &[1.0, 10.0, 100.0, 1000.0],
};

const QUICK: Sweep = Sweep {
    grids: &[32],
    multipliers: &[1.0, 100.0],
};

/// One measured point of the map.
pub struct Point {
    /// The structure ([`cases::Family::name`]).
    pub structure: &'static str,
    /// Cells per axis.
    pub cells: usize,
    /// Grid spacing.
    pub h: f64,
    /// Stiffness multiplier over the shipped case.
    pub multiplier: f64,
    /// The stiffness bound `K`.
    pub stiffness: f64,
    /// The estimate `sqrt(rho h^2 / K)`.
    pub dt_elastic: f64,
    /// The measured limit.
    pub limit: Limit,
    /// Wall time of the search.
    pub wall_s: f64,
}

impl Point {
    /// Largest stable time step over the estimate.
    pub fn ratio(&self) -> f64 {
        self.limit.stable / self.dt_elastic
    }

    /// The advective time step `h / max|u|` of the largest stable run.
    pub fn cfl_dt(&self) -> f64 {
        self.h / self.limit.max_speed
    }

    /// The largest CFL number of the largest stable run: near 1, the limit found is the
    /// watch's CFL limit rather than the elastic one.
    pub fn cfl_at_limit(&self) -> f64 {
        self.limit.stable / self.cfl_dt()
    }
}

/// Runs the sweep; `quick` selects the CI form.
pub fn run(quick: bool, out: &Path) -> anyhow::Result<Vec<Metric>> {
    let sweep = if quick { QUICK } else { FULL };
    let mut points = Vec::new();
    for family in &cases::FAMILIES {
        println!("   {}: {}", family.name, family.about);
        for &cells in sweep.grids {
            for &multiplier in sweep.multipliers {
                let base = (family.make)(cells, multiplier)?;
                let check = ib::run::stability::check(&base)
                    .ok_or_else(|| anyhow::anyhow!("{} has no stiff structure", family.name))?;
                let start = Instant::now();
                let limit = probe::largest_stable(
                    |dt| {
                        let mut c = base.clone();
                        c.time.dt = positive(dt);
                        c.time.end_time = positive(dt * probe::STEPS as f64);
                        Ok(c)
                    },
                    check.dt_elastic,
                )?;
                let p = Point {
                    structure: family.name,
                    cells,
                    h: base.h(),
                    multiplier,
                    stiffness: check.stiffness,
                    dt_elastic: check.dt_elastic,
                    limit,
                    wall_s: start.elapsed().as_secs_f64(),
                };
                println!(
                    "   {:<13} {cells:>4}^2 x{multiplier:<5} dt_stable {:.4e} = {:.2} dt_el ({} runs, {:.1} s)",
                    p.structure,
                    p.limit.stable,
                    p.ratio(),
                    p.limit.probes,
                    p.wall_s
                );
                points.push(p);
            }
        }
    }
    report::print_table(&points);
    report::write_csv(&out.join("stability.csv"), &points)?;
    report::write_png(&out.join("stability.png"), &points)?;
    println!(
        "   wrote {}",
        out.join("{stability.csv, stability.png}").display()
    );
    Ok(metrics(&points, &sweep))
}

/// The checks: each point's ratio in `[1, WARN_MARGIN]`, each line's exponent near `-1/2`.
fn metrics(points: &[Point], sweep: &Sweep) -> Vec<Metric> {
    let mut m = Vec::new();
    for p in points {
        m.push(Metric::new(
            &format!("{}_{}_x{}_ratio", p.structure, p.cells, p.multiplier),
            p.ratio(),
            Check::Between(1.0, WARN_MARGIN),
            format!(
                "dt_stable / dt_el: {:.4e} / {:.4e}; unstable at {:.4e} ({}); CFL dt {:.3e}, CFL {:.2} at the limit",
                p.limit.stable,
                p.dt_elastic,
                p.limit.unstable,
                p.limit.why,
                p.cfl_dt(),
                p.cfl_at_limit()
            ),
        ));
    }
    for family in &cases::FAMILIES {
        for &cells in sweep.grids {
            let line: Vec<&Point> = points
                .iter()
                .filter(|p| p.structure == family.name && p.cells == cells)
                .collect();
            if line.len() < 2 {
                continue;
            }
            let k: Vec<f64> = line.iter().map(|p| p.stiffness).collect();
            let dt: Vec<f64> = line.iter().map(|p| p.limit.stable).collect();
            m.push(Metric::new(
                &format!("{}_{cells}_exponent", family.name),
                fitted_order(&k, &dt),
                Check::Between(-0.5 - family.exponent_band, -0.5 + family.exponent_band),
                format!(
                    "least-squares slope of log dt_stable against log K over {} stiffnesses; the estimate's is -1/2",
                    line.len()
                ),
            ));
        }
    }
    m
}
