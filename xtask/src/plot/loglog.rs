//! Log–log plots in panels (work–precision, scaling): decade ticks, markers or lines.

use super::Series;
use super::canvas::{Canvas, draw_err};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

/// How a series of a log–log panel is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mark {
    /// Filled dots in the series' colour.
    Dots,
    /// A thick black line through the points in order (a Pareto front).
    Front,
    /// A thin grey dashed-looking reference line (a fitted or model law).
    Reference,
    /// A coloured line with dots.
    LineDots,
}

/// One panel of a log–log figure: its series (non-positive or non-finite points are left
/// out) and how each is drawn (`marks[k]` for `series[k]`).
#[derive(Clone, Copy, Debug)]
pub struct Panel<'a> {
    /// Title above the panel.
    pub title: &'a str,
    /// Label of the horizontal axis.
    pub x_label: &'a str,
    /// Label of the vertical axis.
    pub y_label: &'a str,
    /// The series.
    pub series: &'a [Series<'a>],
    /// How each series is drawn.
    pub marks: &'a [Mark],
}

/// The decades `(lo, hi)` (powers of ten, `lo < hi`) around the positive finite values.
fn decades<'a>(values: impl Iterator<Item = &'a f64>) -> (i32, i32) {
    let (lo, hi) = values
        .filter(|v| v.is_finite() && **v > 0.0)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
            (l.min(v), h.max(v))
        });
    if !lo.is_finite() {
        return (0, 1);
    }
    let (a, b) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    (a, b.max(a + 1))
}

/// `10^k` as a short label: `1`, `10`, `0.01`, `1e-5`.
fn decade_label(k: i32) -> String {
    match k {
        0..=3 => format!("{}", 10i64.pow(k as u32)),
        -2..=-1 => format!("{}", 10f64.powi(k)),
        _ => format!("1e{k}"),
    }
}

/// Draws one panel into the pixel rectangle `frame` = [left, top, right, bottom].
fn draw_panel(c: &mut Canvas, frame: [i32; 4], p: &Panel, text: bool) -> anyhow::Result<()> {
    anyhow::ensure!(p.series.len() == p.marks.len(), "one mark per series");
    for s in p.series {
        anyhow::ensure!(s.x.len() == s.y.len(), "series {}: x and y differ", s.name);
    }
    let (x0, x1) = decades(p.series.iter().flat_map(|s| s.x));
    let (y0, y1) = decades(p.series.iter().flat_map(|s| s.y));
    let [l, t, r, b] = frame;
    let px =
        |x: f64| l + ((x.log10() - f64::from(x0)) / f64::from(x1 - x0) * f64::from(r - l)) as i32;
    let py =
        |y: f64| b - ((y.log10() - f64::from(y0)) / f64::from(y1 - y0) * f64::from(b - t)) as i32;
    let area = c.area();
    let font = |size: f64, h, v| {
        TextStyle::from((super::font::FAMILY, size).into_font()).pos(Pos::new(h, v))
    };
    let grey = RGBColor(225, 225, 225);
    let seg = |a, z, style: ShapeStyle| area.draw(&PathElement::new(vec![a, z], style));
    let step = |n: i32| ((n + 5) / 6).max(1);
    for k in (x0..=x1).step_by(step(x1 - x0) as usize) {
        let x = px(10f64.powi(k));
        seg((x, t), (x, b), grey.into()).map_err(draw_err)?;
        if text {
            let st = font(13.0, HPos::Center, VPos::Top);
            area.draw_text(&decade_label(k), &st, (x, b + 6))
                .map_err(draw_err)?;
        }
    }
    for k in (y0..=y1).step_by(step(y1 - y0) as usize) {
        let y = py(10f64.powi(k));
        seg((l, y), (r, y), grey.into()).map_err(draw_err)?;
        if text {
            let st = font(13.0, HPos::Right, VPos::Center);
            area.draw_text(&decade_label(k), &st, (l - 6, y))
                .map_err(draw_err)?;
        }
    }
    let ok = |x: f64, y: f64| x.is_finite() && y.is_finite() && x > 0.0 && y > 0.0;
    let mut colour = 0;
    for (k, (s, &mark)) in p.series.iter().zip(p.marks).enumerate() {
        let pts: Vec<_> =
            s.x.iter()
                .zip(s.y)
                .filter(|(x, y)| ok(**x, **y))
                .map(|(&x, &y)| (px(x), py(y)))
                .collect();
        let col = super::PALETTE[colour % super::PALETTE.len()];
        let style = match mark {
            Mark::Front => BLACK.stroke_width(2),
            Mark::Reference => RGBColor(120, 120, 120).stroke_width(1),
            Mark::Dots | Mark::LineDots => col.stroke_width(2),
        };
        if matches!(mark, Mark::Dots | Mark::LineDots) {
            colour += 1;
            for &q in &pts {
                area.draw(&Circle::new(q, 4, col.filled()))
                    .map_err(draw_err)?;
            }
        }
        if mark != Mark::Dots {
            area.draw(&PathElement::new(pts, style)).map_err(draw_err)?;
        }
        if text && !s.name.is_empty() {
            let y = b - 12 - 18 * (p.series.len() - 1 - k) as i32;
            seg((l + 10, y), (l + 34, y), style).map_err(draw_err)?;
            if matches!(mark, Mark::Dots | Mark::LineDots) {
                area.draw(&Circle::new((l + 22, y), 4, col.filled()))
                    .map_err(draw_err)?;
            }
            area.draw_text(s.name, &font(13.0, HPos::Left, VPos::Center), (l + 40, y))
                .map_err(draw_err)?;
        }
    }
    area.draw(&Rectangle::new([(l, t), (r, b)], BLACK))
        .map_err(draw_err)?;
    if text {
        let mid = |a: i32, z: i32| (a + z) / 2;
        area.draw_text(
            p.x_label,
            &font(14.0, HPos::Center, VPos::Top),
            (mid(l, r), b + 24),
        )
        .map_err(draw_err)?;
        let vertical = font(14.0, HPos::Center, VPos::Bottom).transform(FontTransform::Rotate270);
        area.draw_text(p.y_label, &vertical, (l - 44, mid(t, b)))
            .map_err(draw_err)?;
        area.draw_text(
            p.title,
            &font(15.0, HPos::Center, VPos::Bottom),
            (mid(l, r), t - 6),
        )
        .map_err(draw_err)?;
    }
    area.present().map_err(draw_err)
}

/// Draws the panels on a `w x h` canvas, `cols` to a row.
fn loglog_canvas(
    w: u32,
    h: u32,
    cols: usize,
    panels: &[Panel],
    text: bool,
) -> anyhow::Result<Canvas> {
    anyhow::ensure!(cols > 0 && !panels.is_empty(), "no panels");
    let rows = panels.len().div_ceil(cols);
    let (cw, ch) = (w as i32 / cols as i32, h as i32 / rows as i32);
    let mut c = Canvas::new(w, h, [0.0; 2], [1.0; 2]);
    for (k, p) in panels.iter().enumerate() {
        let (i, j) = ((k % cols) as i32, (k / cols) as i32);
        let frame = [
            i * cw + 70,
            j * ch + 30,
            (i + 1) * cw - 15,
            (j + 1) * ch - 48,
        ];
        draw_panel(&mut c, frame, p, text)?;
    }
    Ok(c)
}

/// Writes the PNG `path` (`w x h`): the panels, `cols` to a row, on log–log axes with a
/// light grid at the decades. Text (ticks, labels, titles, legends) only if a font was found.
///
/// # Errors
///
/// No panel, a series whose `x` and `y` differ in length, a mark missing, or a failed write.
pub fn loglog_png(
    path: &Path,
    size: (u32, u32),
    cols: usize,
    panels: &[Panel],
) -> anyhow::Result<()> {
    let text = super::font::found().is_some();
    loglog_canvas(size.0, size.1, cols, panels, text)?.save(path)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::png::{png_size, test_dir};

    #[test]
    fn decades_and_labels() {
        assert_eq!(decades([0.02, 3.0, -1.0, f64::NAN].iter()), (-2, 1));
        assert_eq!(decades([10.0].iter()), (1, 2));
        assert_eq!(decades([f64::NAN].iter()), (0, 1));
        let labels: Vec<_> = [-5, -2, -1, 0, 2, 4].map(decade_label).into();
        assert_eq!(labels, ["1e-5", "0.01", "0.1", "1", "100", "1e4"]);
    }

    #[test]
    fn dots_land_on_their_log_positions_and_the_file_is_written() {
        let (x, y) = ([1.0, 10.0, 100.0], [1.0, 0.1, 0.01]);
        let s = [Series {
            name: "",
            x: &x,
            y: &y,
        }];
        let panel = Panel {
            title: "",
            x_label: "",
            y_label: "",
            series: &s,
            marks: &[Mark::Dots],
        };
        let c = loglog_canvas(400, 300, 1, &[panel], false).unwrap();
        // Frame [70, 30, 385, 252]: x decades 0..2, y decades -2..0.
        assert_eq!(
            c.get(70 + 157, 30 + 111),
            [31, 119, 180],
            "(10, 0.1) in the middle"
        );
        assert_eq!(c.get(200, 200), [255; 3]);
        let front = Panel {
            marks: &[Mark::Front],
            ..panel
        };
        let c = loglog_canvas(400, 300, 1, &[front], false).unwrap();
        assert_eq!(c.get(70 + 157, 30 + 111), [0; 3], "the front is black");
        let dir = test_dir("loglog");
        loglog_png(&dir.join("w.png"), (800, 600), 2, &[panel, panel, panel]).unwrap();
        assert_eq!(png_size(&dir.join("w.png")), (800, 600));
        let bad = Panel {
            marks: &[],
            ..panel
        };
        assert!(loglog_png(&dir.join("b.png"), (800, 600), 2, &[bad]).is_err());
        std::fs::remove_dir_all(dir).unwrap();
    }
}
