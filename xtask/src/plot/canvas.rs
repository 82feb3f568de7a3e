//! An RGB pixel buffer showing a physical rectangle, and the overlays drawn on it.

use super::{LONG_SIDE_PX, Overlays};
use anyhow::anyhow;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Converts a plotters error into an `anyhow` one (its error types are not all `Sync`).
pub(super) fn draw_err<E: std::fmt::Debug>(e: E) -> anyhow::Error {
    anyhow!("drawing failed: {e:?}")
}

/// A white `w x h` RGB image of the rectangle `lower..upper`, `y` up.
pub(super) struct Canvas {
    pub w: u32,
    pub h: u32,
    pub rgb: Vec<u8>,
    lower: [f64; 2],
    upper: [f64; 2],
}

impl Canvas {
    /// A white canvas of `w x h` pixels showing `lower..upper`.
    pub fn new(w: u32, h: u32, lower: [f64; 2], upper: [f64; 2]) -> Self {
        let rgb = vec![255; 3 * w as usize * h as usize];
        Self {
            w,
            h,
            rgb,
            lower,
            upper,
        }
    }

    /// A canvas of `lower..upper` with square pixels and the long side [`LONG_SIDE_PX`].
    pub fn of_domain(lower: [f64; 2], upper: [f64; 2]) -> anyhow::Result<Self> {
        let (lx, ly) = (upper[0] - lower[0], upper[1] - lower[1]);
        anyhow::ensure!(
            lx > 0.0 && ly > 0.0 && (lx / ly).is_finite(),
            "empty domain {lower:?}..{upper:?}"
        );
        let long = f64::from(LONG_SIDE_PX);
        let side = |l: f64| ((long * l / lx.max(ly)).round() as u32).max(1);
        Ok(Self::new(side(lx), side(ly), lower, upper))
    }

    /// The physical point at the centre of pixel `(px, py)` (row `py` from the top).
    pub fn centre(&self, px: u32, py: u32) -> [f64; 2] {
        let f =
            |p: u32, n: u32, lo: f64, hi: f64| lo + (f64::from(p) + 0.5) / f64::from(n) * (hi - lo);
        [
            f(px, self.w, self.lower[0], self.upper[0]),
            f(self.h - 1 - py, self.h, self.lower[1], self.upper[1]),
        ]
    }

    /// The pixel holding the physical point `p`.
    pub fn pixel(&self, p: [f64; 2]) -> (i32, i32) {
        let f = |x: f64, n: u32, lo: f64, hi: f64| ((x - lo) / (hi - lo) * f64::from(n)).floor();
        let px = f(p[0], self.w, self.lower[0], self.upper[0]);
        let py = f64::from(self.h) - 1.0 - f(p[1], self.h, self.lower[1], self.upper[1]);
        // Far-off points are clamped so that the conversion cannot overflow.
        let clamp = |v: f64| v.clamp(-1e6, 1e6) as i32;
        (clamp(px), clamp(py))
    }

    /// The colour of pixel `(px, py)` (for the tests).
    #[cfg(test)]
    pub fn get(&self, px: u32, py: u32) -> [u8; 3] {
        let k = 3 * (px + self.w * py) as usize;
        [self.rgb[k], self.rgb[k + 1], self.rgb[k + 2]]
    }

    /// Sets the colour of pixel `(px, py)`.
    pub fn set(&mut self, px: u32, py: u32, c: [u8; 3]) {
        let k = 3 * (px + self.w * py) as usize;
        self.rgb[k..k + 3].copy_from_slice(&c);
    }

    /// A plotters drawing area on the buffer, in pixel coordinates.
    pub fn area(&mut self) -> DrawingArea<BitMapBackend<'_>, Shift> {
        BitMapBackend::with_buffer(&mut self.rgb, (self.w, self.h)).into_drawing_area()
    }

    /// Draws the segments `segs` (physical coordinates) as thin lines of `style`.
    pub fn segments(&mut self, segs: &[[[f64; 2]; 2]], style: ShapeStyle) -> anyhow::Result<()> {
        let pix: Vec<_> = segs
            .iter()
            .map(|s| [self.pixel(s[0]), self.pixel(s[1])])
            .collect();
        let area = self.area();
        for s in pix {
            area.draw(&PathElement::new(s, style)).map_err(draw_err)?;
        }
        area.present().map_err(draw_err)
    }

    /// Draws walls, then markers, then curves.
    pub fn overlays(&mut self, o: &Overlays) -> anyhow::Result<()> {
        let h = self.h as i32;
        let walls: Vec<_> = o.walls_x.iter().map(|&x| self.pixel([x, 0.0]).0).collect();
        let dots: Vec<_> = o.markers.iter().map(|&p| self.pixel(p)).collect();
        let curves: Vec<Vec<_>> = o
            .curves
            .iter()
            .map(|c| c.iter().map(|&p| self.pixel(p)).collect())
            .collect();
        let area = self.area();
        for x in walls {
            let wall = PathElement::new(vec![(x, 0), (x, h)], BLACK.stroke_width(2));
            area.draw(&wall).map_err(draw_err)?;
        }
        for p in dots {
            area.draw(&Circle::new(p, 1, BLACK.filled()))
                .map_err(draw_err)?;
        }
        for c in curves {
            area.draw(&PathElement::new(c, BLACK.stroke_width(4)))
                .map_err(draw_err)?;
        }
        area.present().map_err(draw_err)
    }

    /// Writes the canvas as the PNG file `path`, atomically.
    pub fn save(&self, path: &std::path::Path) -> anyhow::Result<()> {
        super::png::save_png(path, self.w, self.h, &self.rgb)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn domain_keeps_its_aspect_and_maps_pixels_both_ways() {
        let c = Canvas::of_domain([0.0, -17.0], [8.5, 0.0]).unwrap();
        assert_eq!((c.w, c.h), (425, 850));
        for (px, py) in [(0, 0), (424, 849), (100, 700)] {
            assert_eq!(c.pixel(c.centre(px, py)), (px as i32, py as i32));
        }
        // y points up: the top row shows the upper edge.
        assert!(c.centre(0, 0)[1] > -0.02 && c.centre(0, 849)[1] < -16.98);
        assert!(Canvas::of_domain([0.0, 0.0], [1.0, 0.0]).is_err());
    }
}
