//! Output files of a run: VTK files for ParaView, their `.pvd` time indices, and the
//! diagnostics table, every one written atomically.
//!
//! ## Files
//!
//! - [`write_image_data`]: cell-centred Eulerian fields as VTK ImageData (`.vti`).
//! - [`write_poly_data`]: Lagrangian points with their links and triangles as VTK PolyData
//!   (`.vtp`).
//! - [`PvdCollection`]: one `.pvd` index per time series (`fluid.pvd`, `STRUCTURE.pvd`,
//!   `tracers.pvd`), rewritten after each entry so that an interrupted run keeps a valid one.
//! - [`DiagnosticsCsv`]: `diagnostics.csv`, a header and one row of numbers per output
//!   interval; [`read_csv`] reads it back.
//!
//! ## Conventions
//!
//! - Atomic: every file is written to a temporary file in the same directory, synced, then
//!   renamed over the target ([`write_atomic`], [`write_atomic_with`]). A reader sees the old
//!   file or the new one, whole.
//! - VTK files are binary: `format="appended"`, `encoding="raw"`, little endian,
//!   `header_type="UInt64"` (VTK XML file version 1.0, read by VTK >= 6 and ParaView), values
//!   `Float64`, connectivity `Int64`.
//! - Fields come in ib-grid's C order (last axis fastest); the ImageData writer reorders them
//!   into VTK's x-fastest order. In 2D, points and vectors get z = 0 and images are one
//!   point thick along z.
//! - Numbers in text (CSV values, `.pvd` times, XML attributes) are written in their shortest
//!   form that parses back to the same `f64`.
//! - Wrong data shapes (a field of the wrong length, a link to a missing point) are
//!   programmer errors and panic; everything the file system can refuse is an [`std::io::Error`].
//!
//! ```
//! use ib_grid::{CellField, Grid};
//! use ib_run::output::{CellDataRef, DiagnosticsCsv, PvdCollection, read_csv, write_image_data};
//!
//! let dir = std::env::temp_dir().join(format!("ib-output-doc-{}", std::process::id()));
//! std::fs::create_dir_all(dir.join("fluid"))?;
//! let grid = Grid::<2>::periodic([4, 4], 0.25, [0.0, 0.0]).unwrap();
//! let p = CellField::from_fn(&grid, |x| x[0] * x[1]);
//! write_image_data(
//!     &dir.join("fluid/fluid_000000.vti"),
//!     &grid,
//!     &[("p", CellDataRef::Scalar(p.as_slice()))],
//! )?;
//! let mut pvd = PvdCollection::new(&dir);
//! pvd.add("fluid", 0.0, "fluid/fluid_000000.vti")?;
//!
//! let mut csv = DiagnosticsCsv::create(dir.join("diagnostics.csv"), ["step", "t"])?;
//! csv.push_row(&[0.0, 0.0]);
//! csv.flush()?;
//! let (header, rows) = read_csv(&dir.join("diagnostics.csv"))?;
//! assert_eq!((header.len(), rows.len()), (2, 1));
//! std::fs::remove_dir_all(&dir)?;
//! # Ok::<(), std::io::Error>(())
//! ```

mod atomic;
mod csv;
mod image_data;
mod poly_data;
mod pvd;
mod vtk;

pub use atomic::{write_atomic, write_atomic_with};
pub use csv::{DiagnosticsCsv, read_csv};
pub use image_data::{CellDataRef, write_image_data};
pub use poly_data::{PointDataRef, write_poly_data};
pub use pvd::{PvdCollection, PvdEntry, read_pvd};

/// `v` in its shortest text form that parses back to the same `f64`: plain decimal for
/// zero and magnitudes in `[1e-4, 1e15)` (so integers such as step numbers print as `12`),
/// exponent form otherwise (`1.5e-7`, `NaN`, `inf`).
fn format_f64(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 || (1e-4..1e15).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::format_f64;

    #[test]
    fn numbers_round_trip_and_integers_stay_integers() {
        assert_eq!(format_f64(12.0), "12");
        assert_eq!(format_f64(-3.0), "-3");
        assert_eq!(format_f64(0.0), "0");
        assert_eq!(format_f64(0.1), "0.1");
        assert_eq!(format_f64(1.5e-7), "1.5e-7");
        assert_eq!(format_f64(2e20), "2e20");
        assert_eq!(format_f64(f64::NAN), "NaN");
        assert_eq!(format_f64(f64::NEG_INFINITY), "-inf");
        let samples = [
            std::f64::consts::PI,
            -1.0 / 3.0,
            1e-4,
            9.999999999999999e14,
            1e15,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
            -0.0,
            0.1 + 0.2,
        ];
        for v in samples {
            let back: f64 = format_f64(v).parse().unwrap();
            assert_eq!(back.to_bits(), v.to_bits(), "{v:e}");
        }
    }
}
