//! The stability map's outputs: the table, `stability.csv` and `stability.png`.

use super::Point;
use crate::plot::{Series, log_log_plot_png};
use std::fmt::Write as _;
use std::path::Path;

/// The CSV header (one row per measured point).
const HEADER: &str = "structure,cells,h,stiffness_multiplier,stiffness_bound,dt_stable,dt_unstable,\
                      dt_elastic,ratio,cfl_dt,cfl_at_limit,unstable_by,probes,wall_s";

/// Writes `path` atomically: one row per point.
pub fn write_csv(path: &Path, points: &[Point]) -> anyhow::Result<()> {
    let mut text = format!("{HEADER}\n");
    for p in points {
        writeln!(
            text,
            "{},{},{:e},{},{:e},{:e},{:e},{:e},{:.4},{:e},{:.4},{},{},{:.2}",
            p.structure,
            p.cells,
            p.h,
            p.multiplier,
            p.stiffness,
            p.limit.stable,
            p.limit.unstable,
            p.dt_elastic,
            p.ratio(),
            p.cfl_dt(),
            p.cfl_at_limit(),
            p.limit.why,
            p.limit.probes,
            p.wall_s
        )?;
    }
    ib::run::output::write_atomic(path, text.as_bytes())?;
    Ok(())
}

/// Prints the map as a table.
pub fn print_table(points: &[Point]) {
    println!(
        "   {:<13} {:>5} {:>7} {:>10} {:>11} {:>11} {:>6} {:>10} {:>5}  unstable by",
        "structure", "cells", "stiff x", "K", "dt_stable", "dt_el", "ratio", "CFL dt", "CFL"
    );
    for p in points {
        println!(
            "   {:<13} {:>5} {:>7} {:>10.3e} {:>11.4e} {:>11.4e} {:>6.2} {:>10.3e} {:>5.2}  {}",
            p.structure,
            p.cells,
            p.multiplier,
            p.stiffness,
            p.limit.stable,
            p.dt_elastic,
            p.ratio(),
            p.cfl_dt(),
            p.cfl_at_limit(),
            p.limit.why
        );
    }
}

/// Writes `path`: the largest stable time step against the stiffness bound `K`, log–log, one
/// line per structure and grid, and the estimate `sqrt(rho h^2 / K)` dashed in its colour.
pub fn write_png(path: &Path, points: &[Point]) -> anyhow::Result<()> {
    let mut groups: Vec<(String, Vec<&Point>)> = Vec::new();
    for p in points {
        let name = format!("{} {}^2", p.structure, p.cells);
        match groups.iter_mut().find(|(n, _)| *n == name) {
            Some((_, g)) => g.push(p),
            None => groups.push((name, vec![p])),
        }
    }
    let column = |g: &[&Point], f: fn(&Point) -> f64| g.iter().map(|&p| f(p)).collect::<Vec<_>>();
    let data: Vec<_> = groups
        .iter()
        .map(|(name, g)| {
            let k = column(g, |p| p.stiffness);
            let stable = column(g, |p| p.limit.stable);
            let estimate = column(g, |p| p.dt_elastic);
            (name.as_str(), k, stable, estimate)
        })
        .collect();
    let solid: Vec<Series> = data
        .iter()
        .map(|(name, k, stable, _)| Series {
            name,
            x: k,
            y: stable,
        })
        .collect();
    let dashed: Vec<Series> = data
        .iter()
        .enumerate()
        .map(|(i, (_, k, _, estimate))| Series {
            name: if i == 0 {
                "sqrt(rho h^2 / K), dashed"
            } else {
                ""
            },
            x: k,
            y: estimate,
        })
        .collect();
    log_log_plot_png(
        path,
        &solid,
        &dashed,
        "K: stiffness bound of a point (force / displacement)",
        "largest stable dt",
        "Explicit IB stability: largest stable dt against stiffness",
    )
}
