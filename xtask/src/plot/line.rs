//! Line plots (the tip trajectory): axes, ticks, grid, series, optional text.

use super::Series;
use super::canvas::{Canvas, draw_err};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

/// Picture size and the plot rectangle inside it, in pixels.
const SIZE: (u32, u32) = (800, 500);
const FRAME: [i32; 4] = [80, 40, 780, 440]; // left, top, right, bottom
const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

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

/// Draws the plot; text only if `text` (then a font must be registered).
fn line_canvas(series: &[Series], labels: [&str; 3], text: bool) -> anyhow::Result<Canvas> {
    for s in series {
        anyhow::ensure!(
            s.x.len() == s.y.len(),
            "series {}: x and y differ in length",
            s.name
        );
    }
    let (xlo, xhi) = range(series.iter().flat_map(|s| s.x));
    let (ylo, yhi) = range(series.iter().flat_map(|s| s.y));
    let [l, t, r, b] = FRAME;
    let px = |x: f64| l + ((x - xlo) / (xhi - xlo) * f64::from(r - l)).round() as i32;
    let py = |y: f64| b - ((y - ylo) / (yhi - ylo) * f64::from(b - t)).round() as i32;
    let mut c = Canvas::new(SIZE.0, SIZE.1, [0.0; 2], [1.0; 2]);
    let area = c.area();
    let grey = RGBColor(225, 225, 225);
    let (xt, xd) = ticks(xlo, xhi);
    let (yt, yd) = ticks(ylo, yhi);
    let font = |size: f64, h, v| {
        TextStyle::from((super::font::FAMILY, size).into_font()).pos(Pos::new(h, v))
    };
    let line = |a, z, style: ShapeStyle| area.draw(&PathElement::new(vec![a, z], style));
    for &x in &xt {
        line((px(x), t), (px(x), b), grey.into()).map_err(draw_err)?;
        line((px(x), b), (px(x), b + 6), BLACK.into()).map_err(draw_err)?;
        if text {
            let style = font(15.0, HPos::Center, VPos::Top);
            area.draw_text(&format!("{x:.xd$}"), &style, (px(x), b + 9))
                .map_err(draw_err)?;
        }
    }
    for &y in &yt {
        line((l, py(y)), (r, py(y)), grey.into()).map_err(draw_err)?;
        line((l - 6, py(y)), (l, py(y)), BLACK.into()).map_err(draw_err)?;
        if text {
            let style = font(15.0, HPos::Right, VPos::Center);
            area.draw_text(&format!("{y:.yd$}"), &style, (l - 9, py(y)))
                .map_err(draw_err)?;
        }
    }
    for (k, s) in series.iter().enumerate() {
        let style = PALETTE[k % PALETTE.len()].stroke_width(2);
        let points =
            s.x.iter()
                .zip(s.y)
                .map(|(&x, &y)| (x.is_finite() && y.is_finite()).then(|| (px(x), py(y))));
        let pieces = points.collect::<Vec<_>>();
        for piece in pieces.split(Option::is_none) {
            let piece: Vec<_> = piece.iter().flatten().copied().collect();
            area.draw(&PathElement::new(piece, style))
                .map_err(draw_err)?;
        }
        if text {
            let y = t + 14 + 22 * k as i32;
            line((r - 190, y), (r - 160, y), style).map_err(draw_err)?;
            let label = font(15.0, HPos::Left, VPos::Center);
            area.draw_text(s.name, &label, (r - 152, y))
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
    let text = super::font::found().is_some();
    line_canvas(series, [x_label, y_label, title], text)?.save(path)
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
    fn series_frame_and_text_are_drawn() {
        let x: Vec<f64> = (0..=100).map(|k| f64::from(k) * 0.1).collect();
        let y: Vec<f64> = x.iter().map(|t| t.sin()).collect();
        let s = [Series {
            name: "tip",
            x: &x,
            y: &y,
        }];
        let labels = ["time", "x tip", "Tip"];
        let c = line_canvas(&s, labels, false).unwrap();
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
                !white(&line_canvas(&s, labels, true).unwrap()),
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
