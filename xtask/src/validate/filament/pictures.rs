//! The pictures of the filament validation (Zhu & Peskin 2002, Fig. 4 style): vorticity
//! contours and the hydrogen-bubble markers at a flapping phase, and the tip trajectories.

use super::runs::Record;
use crate::plot::{Overlays, ScalarImage, Series, line_plot_png, markers_png, vorticity_png};
use ib::run::case::Case;
use std::path::Path;

/// Contour levels: `+-k w / 8`, k = 1..8, with `w` the 99th percentile of `|vorticity|`
/// (the wall layers hold a few much larger values).
fn levels(w: &[f64]) -> Vec<f64> {
    let mut a: Vec<f64> = w.iter().map(|v| v.abs()).collect();
    a.sort_by(f64::total_cmp);
    let top = a.get(a.len() * 99 / 100).copied().unwrap_or(1.0).max(1e-12);
    (1..=8)
        .flat_map(|k| {
            let v = top * k as f64 / 8.0;
            [-v, v]
        })
        .collect()
}

/// Writes `vorticity.png` and `markers.png` from `main`'s snapshot (if it has one) and
/// `tip_trajectory.png` with every run's lateral tip offset.
pub fn write(out: &Path, base: &Case, main: &Record, all: &[Record]) -> anyhow::Result<()> {
    let lower = [base.grid.lower[0], base.grid.lower[1]];
    let upper = [base.grid.upper[0], base.grid.upper[1]];
    let walls = [lower[0], upper[0]];
    if let Some(s) = &main.snapshot {
        let curves = [&s.filament[..]];
        let field = ScalarImage {
            nx: s.cells[0],
            ny: s.cells[1],
            values: &s.vorticity,
            lower,
            upper,
        };
        let with_filament = Overlays {
            curves: &curves,
            markers: &[],
            walls_x: &walls,
        };
        vorticity_png(
            &out.join("vorticity.png"),
            &field,
            &levels(&s.vorticity),
            &with_filament,
        )?;
        let bubbles = Overlays {
            markers: &s.markers,
            ..with_filament
        };
        markers_png(&out.join("markers.png"), lower, upper, &bubbles)?;
        println!(
            "   pictures at t = {:.4} s (tip crossing the anchor line): {}",
            s.t,
            out.join("{vorticity,markers,tip_trajectory}.png").display()
        );
    }
    let series: Vec<Series> = all
        .iter()
        .map(|r| Series {
            name: &r.variant.label,
            x: &r.t,
            y: &r.tip_x,
        })
        .collect();
    line_plot_png(
        &out.join("tip_trajectory.png"),
        &series,
        "t (s)",
        "tip x - anchor x (cm)",
        "filament tip, lateral position",
    )
}
