//! PNG pictures of validation and benchmark results: vorticity maps with contours, marker
//! clouds, line plots and log–log panels. A plain-data API: slices of `f64` and points `[x, y]`, no simulation types.
//!
//! Pictures of a physical domain keep its aspect ratio, with the long side
//! [`LONG_SIDE_PX`] pixels, `y` pointing up. Text (tick labels, axis labels, legends) needs a
//! TrueType font, found at run time (see [`font`]); without one, plots are drawn complete
//! but without text. Every file is written atomically (temporary file, then rename).

mod canvas;
pub mod contour;
mod field;
pub mod font;
mod line;
mod loglog;
mod png;

pub use field::{markers_png, vorticity_png};

pub use line::{line_plot_png, log_log_plot_png};
pub use loglog::{Mark, Panel, loglog_png};

use plotters::style::RGBColor;

/// Series colours of the line plots and log–log panels, in order.
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
];

/// The long side of a picture of a physical domain, in pixels.
pub const LONG_SIDE_PX: u32 = 850;

/// A cell-centred scalar field on the rectangle `lower..upper`.
#[derive(Clone, Copy, Debug)]
pub struct ScalarImage<'a> {
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
    /// `nx * ny` values, row-major with x fastest: cell `(i, j)` is `values[i + nx * j]`.
    pub values: &'a [f64],
    /// Lower-left corner of the domain.
    pub lower: [f64; 2],
    /// Upper-right corner of the domain.
    pub upper: [f64; 2],
}

impl ScalarImage<'_> {
    /// Cell widths `[hx, hy]`.
    pub fn spacing(&self) -> [f64; 2] {
        [
            (self.upper[0] - self.lower[0]) / self.nx as f64,
            (self.upper[1] - self.lower[1]) / self.ny as f64,
        ]
    }
}

/// What is drawn over a picture of the domain, in physical coordinates.
#[derive(Clone, Copy, Debug, Default)]
pub struct Overlays<'a> {
    /// Polylines drawn thick and black (the filament).
    pub curves: &'a [&'a [[f64; 2]]],
    /// Small dots (passive markers, "hydrogen bubbles").
    pub markers: &'a [[f64; 2]],
    /// Vertical lines at these x (channel walls).
    pub walls_x: &'a [f64],
}

/// One curve of a line plot: `y` against `x`, equally long. Non-finite points break the line.
#[derive(Clone, Copy, Debug)]
pub struct Series<'a> {
    /// Legend entry.
    pub name: &'a str,
    /// Abscissae.
    pub x: &'a [f64],
    /// Ordinates.
    pub y: &'a [f64],
}
