//! Pictures of the domain: a vorticity map with contours, and markers on white.

use super::canvas::Canvas;
use super::{Overlays, ScalarImage, contour};
use plotters::prelude::{BLACK, Color};
use std::path::Path;

/// Colour of the most negative values (blue) and the most positive ones (red).
const NEGATIVE: [f64; 3] = [33.0, 102.0, 172.0];
const POSITIVE: [f64; 3] = [178.0, 24.0, 43.0];

/// Diverging colour map: blue for `v <= -vmax`, white at 0, red for `v >= vmax`; grey if `v`
/// is not finite.
fn diverging(v: f64, vmax: f64) -> [u8; 3] {
    if !v.is_finite() {
        return [160; 3];
    }
    let t = (v / vmax).clamp(-1.0, 1.0);
    let end = if t < 0.0 { NEGATIVE } else { POSITIVE };
    end.map(|e| (255.0 + t.abs() * (e - 255.0)).round() as u8)
}

/// Bilinear interpolation of the cell-centred field at `p`, constant beyond the outer centres.
fn sample(f: &ScalarImage, p: [f64; 2]) -> f64 {
    let h = f.spacing();
    let axis = |d: usize, n: usize| {
        let s = ((p[d] - f.lower[d]) / h[d] - 0.5).clamp(0.0, (n - 1) as f64);
        let i = (s.floor() as usize).min(n.saturating_sub(2));
        (i, (i + 1).min(n - 1), s - i as f64)
    };
    let (i0, i1, tx) = axis(0, f.nx);
    let (j0, j1, ty) = axis(1, f.ny);
    let v = |i: usize, j: usize| f.values[i + f.nx * j];
    let bottom = v(i0, j0) + tx * (v(i1, j0) - v(i0, j0));
    let top = v(i0, j1) + tx * (v(i1, j1) - v(i0, j1));
    bottom + ty * (top - bottom)
}

/// Draws the field in colour, its contours at `levels` in black, then the overlays.
fn vorticity_canvas(f: &ScalarImage, levels: &[f64], o: &Overlays) -> anyhow::Result<Canvas> {
    anyhow::ensure!(
        f.nx >= 1 && f.ny >= 1 && f.values.len() == f.nx * f.ny,
        "{} values for a {}x{} field",
        f.values.len(),
        f.nx,
        f.ny
    );
    let largest = |it: &mut dyn Iterator<Item = &f64>| {
        it.filter(|v| v.is_finite())
            .fold(0.0_f64, |m, v| m.max(v.abs()))
    };
    let mut vmax = largest(&mut levels.iter());
    if vmax == 0.0 {
        vmax = largest(&mut f.values.iter());
    }
    if vmax == 0.0 {
        vmax = 1.0;
    }
    let mut c = Canvas::of_domain(f.lower, f.upper)?;
    for py in 0..c.h {
        for px in 0..c.w {
            let colour = diverging(sample(f, c.centre(px, py)), vmax);
            c.set(px, py, colour);
        }
    }
    for &level in levels {
        c.segments(&contour::segments(f, level), BLACK.stroke_width(1))?;
    }
    c.overlays(o)?;
    Ok(c)
}

/// Writes the PNG `path`: `field` in a diverging colour map (blue negative, white zero, red
/// positive, saturated beyond the largest `|level|`, or the largest `|value|` if `levels` is
/// empty), black contour lines at `levels`, then `overlays`.
///
/// The picture has the aspect ratio of the domain, long side [`super::LONG_SIDE_PX`].
///
/// # Errors
///
/// A field whose `values` are not `nx * ny` long, an empty domain, or a failed write.
pub fn vorticity_png(
    path: &Path,
    field: &ScalarImage,
    levels: &[f64],
    overlays: &Overlays,
) -> anyhow::Result<()> {
    vorticity_canvas(field, levels, overlays)?.save(path)
}

/// Writes the PNG `path`: the overlays (markers as dots, curves, walls) in black on white,
/// showing the domain `lower..upper` with its aspect ratio.
///
/// # Errors
///
/// An empty domain or a failed write.
pub fn markers_png(
    path: &Path,
    lower: [f64; 2],
    upper: [f64; 2],
    overlays: &Overlays,
) -> anyhow::Result<()> {
    let mut c = Canvas::of_domain(lower, upper)?;
    c.overlays(overlays)?;
    c.save(path)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::png::{png_size, test_dir};

    /// Two Gaussian vortices, +1 at (3, 5) and -1 at (5, 12), width 1, on 8.5 x 17.
    fn blobs() -> Vec<f64> {
        let (nx, ny) = (85, 170);
        let g = |x: f64, y: f64, cx: f64, cy: f64| (-((x - cx).powi(2) + (y - cy).powi(2))).exp();
        let mut v = Vec::with_capacity(nx * ny);
        for j in 0..ny {
            for i in 0..nx {
                let (x, y) = ((i as f64 + 0.5) * 0.1, (j as f64 + 0.5) * 0.1);
                v.push(g(x, y, 3.0, 5.0) - g(x, y, 5.0, 12.0));
            }
        }
        v
    }

    fn field(values: &[f64]) -> ScalarImage<'_> {
        ScalarImage {
            nx: 85,
            ny: 170,
            values,
            lower: [0.0, 0.0],
            upper: [8.5, 17.0],
        }
    }

    #[test]
    fn colour_map_is_blue_white_red_and_clipped() {
        assert_eq!(diverging(0.0, 2.0), [255; 3]);
        assert_eq!(diverging(5.0, 2.0), POSITIVE.map(|c| c as u8));
        assert_eq!(diverging(-2.0, 2.0), NEGATIVE.map(|c| c as u8));
        assert_eq!(diverging(1.0, 2.0), [217, 140, 149]);
    }

    #[test]
    fn bilinear_sampling_is_exact_for_linear_fields() {
        let v: Vec<f64> = (0..12)
            .map(|k| f64::from(k % 4) + 10.0 * f64::from(k / 4))
            .collect();
        let f = ScalarImage {
            nx: 4,
            ny: 3,
            values: &v,
            lower: [0.0, 0.0],
            upper: [4.0, 3.0],
        };
        // Cell (i, j) has value i + 10 j at (i + 0.5, j + 0.5).
        assert!((sample(&f, [1.75, 2.0]) - (1.25 + 15.0)).abs() < 1e-12);
        assert_eq!(sample(&f, [-5.0, -5.0]), 0.0);
        assert_eq!(sample(&f, [9.0, 9.0]), 23.0);
    }

    #[test]
    fn vortices_are_red_and_blue_with_contours_and_overlays() {
        let v = blobs();
        let curve = [[1.0, 15.0], [1.0, 16.0]];
        let o = Overlays {
            curves: &[&curve],
            markers: &[[7.0, 1.0]],
            walls_x: &[0.5],
        };
        let c = vorticity_canvas(&field(&v), &[-0.5, 0.5], &o).unwrap();
        let at = |x: f64, y: f64| {
            let (px, py) = c.pixel([x, y]);
            c.get(px as u32, py as u32)
        };
        assert_eq!(at(3.0, 5.0), [178, 24, 43], "positive vortex is red");
        assert_eq!(at(5.0, 12.0), [33, 102, 172], "negative vortex is blue");
        assert_eq!(at(8.0, 0.5), [255; 3], "quiet corner is white");
        // The 0.5 contour of exp(-r^2) is the circle r = sqrt(ln 2).
        let r = 2f64.ln().sqrt();
        let black_near =
            |x: f64, y: f64| (-3..=3).any(|d| at(x + 0.05 * f64::from(d), y) == [0; 3]);
        assert!(black_near(3.0 + r, 5.0) && black_near(3.0 - r, 5.0));
        assert!(black_near(5.0 + r, 12.0));
        assert!(!black_near(3.0 + r / 2.0, 5.0));
        assert_eq!(at(1.0, 15.5), [0; 3], "filament");
        assert_eq!(at(7.0, 1.0), [0; 3], "marker");
        assert_eq!(at(0.5, 8.0), [0; 3], "wall");

        let dir = test_dir("vorticity");
        let path = dir.join("w.png");
        crate::plot::vorticity_png(&path, &field(&v), &[-0.5, 0.5], &o).unwrap();
        assert_eq!(png_size(&path), (425, 850));
        crate::plot::markers_png(&dir.join("m.png"), [0.0, 0.0], [8.5, 17.0], &o).unwrap();
        assert_eq!(png_size(&dir.join("m.png")), (425, 850));
        assert!(vorticity_png(&path, &field(&v[1..]), &[], &o).is_err());
        std::fs::remove_dir_all(dir).unwrap();
    }
}
