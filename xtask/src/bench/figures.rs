//! The benchmark's PNG figures: work–precision panels and the two scaling plots.

use super::scaling::ScalingRow;
use super::sweep::{Problem, Record};
use crate::plot::{Mark, Panel, Series, loglog_png};
use std::path::Path;

/// Per-panel data owned while the panel borrows it.
struct PanelData {
    title: String,
    names: Vec<String>,
    xy: Vec<(Vec<f64>, Vec<f64>)>,
    marks: Vec<Mark>,
}

/// The panel of one problem: one dot series per kernel and time-step factor, the front.
fn work_precision_panel(p: Problem, records: &[Record]) -> PanelData {
    let mine: Vec<&Record> = records.iter().filter(|r| r.case == p.name()).collect();
    let mut keys: Vec<(String, f64)> = Vec::new();
    for r in &mine {
        let key = (r.kernel.clone(), r.dt_factor);
        if !keys.contains(&key) {
            keys.push(key);
        }
    }
    let mut d = PanelData {
        title: p.name().to_owned(),
        names: vec![],
        xy: vec![],
        marks: vec![],
    };
    for (kernel, f) in keys {
        let pick: Vec<&&Record> = mine
            .iter()
            .filter(|r| r.kernel == kernel && r.dt_factor == f)
            .collect();
        let label = if kernel == "-" {
            format!("dt x{f}")
        } else {
            format!("{kernel}, dt x{f}")
        };
        d.names.push(label);
        d.xy.push((
            pick.iter().map(|r| r.cpu_s).collect(),
            pick.iter().map(|r| r.error).collect(),
        ));
        d.marks.push(Mark::Dots);
    }
    let mut front: Vec<&&Record> = mine.iter().filter(|r| r.pareto).collect();
    front.sort_by(|a, b| a.cpu_s.total_cmp(&b.cpu_s));
    d.names.push("Pareto front".to_owned());
    d.xy.push((
        front.iter().map(|r| r.cpu_s).collect(),
        front.iter().map(|r| r.error).collect(),
    ));
    d.marks.push(Mark::Front);
    d
}

fn draw(
    path: &Path,
    size: (u32, u32),
    cols: usize,
    data: &[PanelData],
    x: &str,
    y: &str,
) -> anyhow::Result<()> {
    let series: Vec<Vec<Series>> = data
        .iter()
        .map(|d| {
            d.names
                .iter()
                .zip(&d.xy)
                .map(|(name, (x, y))| Series { name, x, y })
                .collect()
        })
        .collect();
    let panels: Vec<Panel> = data
        .iter()
        .zip(&series)
        .map(|(d, s)| Panel {
            title: &d.title,
            x_label: x,
            y_label: y,
            series: s,
            marks: &d.marks,
        })
        .collect();
    loglog_png(path, size, cols, &panels)
}

/// `work_precision.png`: error against thread CPU seconds, one panel per problem.
pub fn work_precision(path: &Path, records: &[Record]) -> anyhow::Result<()> {
    let data: Vec<PanelData> = Problem::ALL
        .iter()
        .map(|&p| work_precision_panel(p, records))
        .collect();
    draw(
        path,
        (1000, 800),
        2,
        &data,
        "CPU time of the run, s",
        "error",
    )
}

/// A model line `c * f(x)` through the first point of `(x, t)`.
fn model_line(x: &[f64], t: &[f64], f: impl Fn(f64) -> f64) -> Vec<f64> {
    let c = t
        .first()
        .zip(x.first())
        .map_or(f64::NAN, |(t0, x0)| t0 / f(*x0));
    x.iter().map(|&v| c * f(v)).collect()
}

/// `scaling_grid.png` (fluid step against cells, 2D and 3D, with N log N lines) and
/// `scaling_points.png` (IB step beyond the fluid step against points, with a linear line).
pub fn scaling(dir: &Path, grid: &[ScalingRow], points: &[ScalingRow]) -> anyhow::Result<()> {
    let mut g = PanelData {
        title: "FFT fluid step against grid size".to_owned(),
        names: vec![],
        xy: vec![],
        marks: vec![],
    };
    for (series, label) in [("grid_2d", "2D"), ("grid_3d", "3D")] {
        let rows: Vec<&ScalingRow> = grid.iter().filter(|r| r.series == series).collect();
        let x: Vec<f64> = rows.iter().map(|r| r.cells as f64).collect();
        let t: Vec<f64> = rows.iter().map(|r| r.time.cpu_ms).collect();
        let model = model_line(&x, &t, |n| n * n.log2());
        g.names.push(format!("{label} measured"));
        g.xy.push((x.clone(), t));
        g.marks.push(Mark::LineDots);
        g.names.push(format!("{label}: N log N"));
        g.xy.push((x, model));
        g.marks.push(Mark::Reference);
    }
    draw(
        &dir.join("scaling_grid.png"),
        (800, 600),
        1,
        &[g],
        "grid cells N",
        "CPU ms per step",
    )?;
    let t0 = points.first().map_or(f64::NAN, |r| r.time.cpu_ms);
    let ib = points.get(1..).unwrap_or(&[]);
    let x: Vec<f64> = ib.iter().map(|r| r.points as f64).collect();
    let t: Vec<f64> = ib.iter().map(|r| r.time.cpu_ms - t0).collect();
    let model = model_line(&x, &t, |p| p);
    let n = points.first().map_or(0, |r| r.n);
    let p = PanelData {
        title: format!("IB step minus fluid step, membrane_2d on {n}^2"),
        names: vec!["measured".to_owned(), "linear".to_owned()],
        xy: vec![(x.clone(), t), (x, model)],
        marks: vec![Mark::LineDots, Mark::Reference],
    };
    draw(
        &dir.join("scaling_points.png"),
        (800, 600),
        1,
        &[p],
        "Lagrangian points",
        "CPU ms per step",
    )
}
