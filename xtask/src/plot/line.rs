//! Line plots (the tip trajectory, the stability map): linear or log axes, ticks, grid,
//! solid and dashed series, optional text.

use super::Series;
use super::canvas::{Canvas, draw_err};
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

/// Picture size and the plot rectangle inside it, in pixels.
const SIZE: (u32, u32) = (800, 500);
const FRAME: [i32; 4] = [80, 40, 780, 440]; // left, top, right, bottom
/// The plot rectangle's right edge when the legend is outside it.
const RIGHT_WITH_LEGEND: i32 = 545;
/// The padded range of the finite values: `(lo, hi)` with `lo < hi`.
fn range<'a>(values: impl Iterator<Item = &'a f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
            (l.min(v), h.max(v))
        });
    let (lo, hi) = match (lo.is_finite(), hi > lo) {
        (false, _) => (0.0, 1.0),
        (true, false) => (lo - 0.1 * lo.abs().max(1.0), hi + 0.1 * hi.abs().max(1.0)),
        (true, true) => (lo, hi),
    };
    let pad = 0.04 * (hi - lo);
    (lo - pad, hi + pad)
}

/// Round tick values inside `lo..=hi` (steps 1, 2 or 5 times a power of ten, 3 to 9 ticks)
/// and the number of decimals that prints them exactly.
fn ticks(lo: f64, hi: f64) -> (Vec<f64>, usize) {
    let raw = (hi - lo) / 8.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .map(|m| m * mag)
        .into_iter()
        .find(|&s| s >= raw * 0.999)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    let values = (first..=last).map(|k| k as f64 * step).collect();
    (values, (-step.log10().floor()).max(0.0) as usize)
}

/// How an axis maps values to positions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scale {
    /// Equal steps for equal differences.
    Linear,
    /// Equal steps for equal ratios (base 10); values `<= 0` are left out.
    Log,
}

impl Scale {
    /// The plotted coordinate of `v` (non-finite if `v` cannot be shown).
    fn coord(self, v: f64) -> f64 {
        match self {
            Scale::Linear => v,
            Scale::Log if v > 0.0 => v.log10(),
            Scale::Log => f64::NAN,
        }
    }

    /// Ticks inside the coordinate range `lo..=hi`: their coordinates and labels.
    fn ticks(self, lo: f64, hi: f64) -> Vec<(f64, String)> {
        match self {
            Scale::Linear => {
                let (v, d) = ticks(lo, hi);
                v.into_iter().map(|x| (x, format!("{x:.d$}"))).collect()
            }
            Scale::Log => log_ticks(lo, hi),
        }
    }
}

/// Ticks of a log axis over the exponents `lo..=hi`: every decade, and 2 and 5 times each
/// if fewer than three decades are inside; labels like `1e-3`, `5e-3`.
fn log_ticks(lo: f64, hi: f64) -> Vec<(f64, String)> {
    let decades = (lo.floor() as i32)..=(hi.ceil() as i32);
    let mantissas: &[f64] = if hi - lo < 3.0 {
        &[1.0, 2.0, 5.0]
    } else {
        &[1.0]
    };
    decades
        .flat_map(|e| mantissas.iter().map(move |&m| (m, e)))
        .map(|(m, e)| (m.log10() + f64::from(e), format!("{m}e{e}")))
        .filter(|(c, _)| *c >= lo - 1e-12 && *c <= hi + 1e-12)
        .collect()
}

/// How a plot is drawn: the axis scales and the dashed series (each in the colour of the
/// solid series of the same index, in the legend only if named).
#[derive(Clone, Copy, Debug)]
struct Layout<'a> {
    scales: [Scale; 2],
    dashed: &'a [Series<'a>],
    /// The legend to the right of the plot rectangle (narrowed), not inside its top right.
    legend_outside: bool,
}

/// Draws the plot; text only if `text` (then a font must be registered).
fn line_canvas(
    series: &[Series],
    layout: Layout,
    labels: [&str; 3],
    text: bool,
) -> anyhow::Result<Canvas> {
    let all = || series.iter().chain(layout.dashed);
    for s in all() {
        anyhow::ensure!(
            s.x.len() == s.y.len(),
            "series {}: x and y differ in length",
            s.name
        );
    }
    let [sx, sy] = layout.scales;
    let xs: Vec<f64> = all().flat_map(|s| s.x).map(|&v| sx.coord(v)).collect();
    let ys: Vec<f64> = all().flat_map(|s| s.y).map(|&v| sy.coord(v)).collect();
    let (xlo, xhi) = range(xs.iter());
    let (ylo, yhi) = range(ys.iter());
    let [l, t, mut r, b] = FRAME;
    if layout.legend_outside {
        r = RIGHT_WITH_LEGEND;
    }
    let legend_x = if layout.legend_outside {
        r + 15
    } else {
        r - 190
    };
    let px = |x: f64| l + ((x - xlo) / (xhi - xlo) * f64::from(r - l)).round() as i32;
    let py = |y: f64| b - ((y - ylo) / (yhi - ylo) * f64::from(b - t)).round() as i32;
    let mut c = Canvas::new(SIZE.0, SIZE.1, [0.0; 2], [1.0; 2]);
    let area = c.area();
    let grey = RGBColor(225, 225, 225);
    let font = |size: f64, h, v| {
        TextStyle::from((super::font::FAMILY, size).into_font()).pos(Pos::new(h, v))
    };
    let line = |a, z, style: ShapeStyle| area.draw(&PathElement::new(vec![a, z], style));
    for (x, label) in sx.ticks(xlo, xhi) {
        line((px(x), t), (px(x), b), grey.into()).map_err(draw_err)?;
        line((px(x), b), (px(x), b + 6), BLACK.into()).map_err(draw_err)?;
        if text {
            let style = font(15.0, HPos::Center, VPos::Top);
            area.draw_text(&label, &style, (px(x), b + 9))
                .map_err(draw_err)?;
        }
    }
    for (y, label) in sy.ticks(ylo, yhi) {
        line((l, py(y)), (r, py(y)), grey.into()).map_err(draw_err)?;
        line((l - 6, py(y)), (l, py(y)), BLACK.into()).map_err(draw_err)?;
        if text {
            let style = font(15.0, HPos::Right, VPos::Center);
            area.draw_text(&label, &style, (l - 9, py(y)))
                .map_err(draw_err)?;
        }
    }
    let pieces = |s: &Series| {
        let points =
            s.x.iter()
                .zip(s.y)
                .map(|(&x, &y)| (sx.coord(x), sy.coord(y)))
                .map(|(x, y)| (x.is_finite() && y.is_finite()).then(|| (px(x), py(y))))
                .collect::<Vec<_>>();
        points
            .split(Option::is_none)
            .map(|p| p.iter().flatten().copied().collect::<Vec<_>>())
            .collect::<Vec<_>>()
    };
    let mut legend = 0;
    let solid = series.iter().map(|s| (s, false));
    let dashed = layout.dashed.iter().map(|s| (s, true));
    for (k, (s, dash)) in solid.enumerate().chain(dashed.enumerate()) {
        let style = super::PALETTE[k % super::PALETTE.len()].stroke_width(2);
        for piece in pieces(s) {
            if dash {
                area.draw(&DashedPathElement::new(piece, 8, 6, style))
            } else {
                area.draw(&PathElement::new(piece, style))
            }
            .map_err(draw_err)?;
        }
        if text && !s.name.is_empty() {
            let y = t + 14 + 22 * legend;
            legend += 1;
            let sample = [(legend_x, y), (legend_x + 30, y)];
            if dash {
                area.draw(&DashedPathElement::new(sample, 8, 6, style))
            } else {
                area.draw(&PathElement::new(sample, style))
            }
            .map_err(draw_err)?;
            let label = font(15.0, HPos::Left, VPos::Center);
            area.draw_text(s.name, &label, (legend_x + 38, y))
                .map_err(draw_err)?;
        }
    }
    area.draw(&Rectangle::new([(l, t), (r, b)], BLACK))
        .map_err(draw_err)?;
    if text {
        let [xl, yl, title] = labels;
        let mid = |a: i32, z: i32| (a + z) / 2;
        area.draw_text(
            xl,
            &font(17.0, HPos::Center, VPos::Bottom),
            (mid(l, r), SIZE.1 as i32 - 6),
        )
        .map_err(draw_err)?;
        let vertical = font(17.0, HPos::Center, VPos::Top).transform(FontTransform::Rotate270);
        area.draw_text(yl, &vertical, (8, mid(t, b)))
            .map_err(draw_err)?;
        area.draw_text(
            title,
            &font(19.0, HPos::Center, VPos::Center),
            (mid(l, r), t / 2),
        )
        .map_err(draw_err)?;
    }
    area.present().map_err(draw_err)?;
    drop(area);
    Ok(c)
}

/// Writes the PNG `path` (800 x 500): the series as coloured lines in a frame with ticks and a
/// light grid at round values. Tick labels, axis labels, legend and title are drawn if a
/// font was found (see [`super::font`]), else left out.
///
/// # Errors
///
/// A series whose `x` and `y` differ in length, or a failed write.
pub fn line_plot_png(
    path: &Path,
    series: &[Series],
    x_label: &str,
    y_label: &str,
    title: &str,
) -> anyhow::Result<()> {
    let layout = Layout {
        scales: [Scale::Linear; 2],
        dashed: &[],
        legend_outside: false,
    };
    save(path, series, layout, [x_label, y_label, title])
}

/// Writes the PNG `path` (800 x 500) as [`line_plot_png`] does, on log–log axes (ticks at
/// decades, and at 2 and 5 times them over a short range; points with a coordinate `<= 0`
/// are left out), with `dashed[k]` drawn dashed in the colour of `series[k]` (in the legend
/// only if it is named) and the legend to the right of the plot.
///
/// # Errors
///
/// A series whose `x` and `y` differ in length, or a failed write.
pub fn log_log_plot_png(
    path: &Path,
    series: &[Series],
    dashed: &[Series],
    x_label: &str,
    y_label: &str,
    title: &str,
) -> anyhow::Result<()> {
    let layout = Layout {
        scales: [Scale::Log; 2],
        dashed,
        legend_outside: true,
    };
    save(path, series, layout, [x_label, y_label, title])
}

/// Draws the plot (with text if a font was found) and writes it to `path`.
fn save(
    path: &Path,
    series: &[Series],
    layout: Layout<'_>,
    labels: [&str; 3],
) -> anyhow::Result<()> {
    let text = super::font::found().is_some();
    line_canvas(series, layout, labels, text)?.save(path)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::png::{png_size, test_dir};

    #[test]
    fn ticks_are_round_and_inside() {
        assert_eq!(
            ticks(0.0, 1.0),
            (vec![0.0, 0.2, 0.4, 0.6000000000000001, 0.8, 1.0], 1)
        );
        let (v, d) = ticks(-0.031, 0.07);
        assert_eq!((v.len(), d), (5, 2));
        assert!((v[0] + 0.02).abs() < 1e-15 && (v[4] - 0.06).abs() < 1e-15);
        let (v, d) = ticks(12.0, 3412.0);
        assert_eq!((v[0], v.len(), d), (500.0, 6, 0));
        let (lo, hi) = range([2.0, f64::NAN].iter());
        assert!((lo - 1.784).abs() < 1e-12 && (hi - 2.216).abs() < 1e-12);
        assert_eq!(range([f64::NAN].iter()), (-0.04, 1.04));
    }

    #[test]
    fn log_axes_tick_decades_and_place_points_by_ratio() {
        let labels = |t: Vec<(f64, String)>| t.into_iter().map(|(_, l)| l).collect::<Vec<_>>();
        assert_eq!(
            labels(log_ticks(-3.2, -0.9)),
            ["1e-3", "2e-3", "5e-3", "1e-2", "2e-2", "5e-2", "1e-1"]
        );
        assert_eq!(labels(log_ticks(-6.0, 1.0)).len(), 8);
        assert!(Scale::Log.coord(0.0).is_nan() && Scale::Log.coord(-1.0).is_nan());
        // y = x^(-1/2) over four decades is a straight line; the dashed twice it is drawn too.
        let x: Vec<f64> = (0..=40).map(|k| 10f64.powf(f64::from(k) / 10.0)).collect();
        let y: Vec<f64> = x.iter().map(|v| v.powf(-0.5)).collect();
        let y2: Vec<f64> = y.iter().map(|v| 2.0 * v).collect();
        let solid = [Series {
            name: "a",
            x: &x,
            y: &y,
        }];
        let dashed = [Series {
            name: "",
            x: &x,
            y: &y2,
        }];
        let layout = Layout {
            scales: [Scale::Log; 2],
            dashed: &dashed,
            legend_outside: false,
        };
        let c = line_canvas(&solid, layout, ["", "", ""], false).unwrap();
        let xs: Vec<f64> = x.iter().map(|v| v.log10()).collect();
        let ys: Vec<f64> = y.iter().chain(&y2).map(|v| v.log10()).collect();
        let ((xlo, xhi), (ylo, yhi)) = (range(xs.iter()), range(ys.iter()));
        let at = |lx: f64, ly: f64| {
            let px = 80.0 + (lx - xlo) / (xhi - xlo) * 700.0;
            let py = 440.0 - (ly - ylo) / (yhi - ylo) * 400.0;
            (px.round() as u32, py.round() as u32)
        };
        // Midway in log x the solid line is at y = 10^-1.
        let (px, py) = at(2.0, -1.0);
        assert_eq!(c.get(px, py), [31, 119, 180]);
        // The dashed line: some pixels of its colour near its path, fewer than a solid one has.
        let hits = |shift: f64| {
            (100..760)
                .filter(|&px| {
                    let lx = xlo + (f64::from(px) - 80.0) / 700.0 * (xhi - xlo);
                    let (_, py) = at(lx, -0.5 * lx + shift);
                    (py.saturating_sub(1)..=py + 1).any(|q| c.get(px, q) == [31, 119, 180])
                })
                .count()
        };
        let (full, dash) = (hits(0.0), hits(2f64.log10()));
        assert!(
            full > 600 && dash > 200 && dash < full - 100,
            "{full} {dash}"
        );
    }

    #[test]
    fn series_frame_and_text_are_drawn() {
        let x: Vec<f64> = (0..=100).map(|k| f64::from(k) * 0.1).collect();
        let y: Vec<f64> = x.iter().map(|t| t.sin()).collect();
        let s = [Series {
            name: "tip",
            x: &x,
            y: &y,
        }];
        let labels = ["time", "x tip", "Tip"];
        let linear = Layout {
            scales: [Scale::Linear; 2],
            dashed: &[],
            legend_outside: false,
        };
        let c = line_canvas(&s, linear, labels, false).unwrap();
        let ((xlo, xhi), (ylo, yhi)) = (range(x.iter()), range(y.iter()));
        for k in [10, 50, 90] {
            let px = 80.0 + (x[k] - xlo) / (xhi - xlo) * 700.0;
            let py = 440.0 - (y[k] - ylo) / (yhi - ylo) * 400.0;
            assert_eq!(c.get(px.round() as u32, py.round() as u32), [31, 119, 180]);
        }
        assert_eq!(c.get(80, 200), [0; 3], "frame");
        let white = |c: &Canvas| (0..800).all(|px| (0..35).all(|py| c.get(px, py) == [255; 3]));
        assert!(white(&c), "no title without text");
        if super::super::font::found().is_some() {
            assert!(
                !white(&line_canvas(&s, linear, labels, true).unwrap()),
                "title drawn"
            );
        }
        let dir = test_dir("line");
        crate::plot::line_plot_png(&dir.join("l.png"), &s, "t", "x", "Tip").unwrap();
        assert_eq!(png_size(&dir.join("l.png")), SIZE);
        let bad = [Series {
            name: "bad",
            x: &x,
            y: &y[1..],
        }];
        assert!(line_plot_png(&dir.join("b.png"), &bad, "", "", "").is_err());
        std::fs::remove_dir_all(dir).unwrap();
    }
}
