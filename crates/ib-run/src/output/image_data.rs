//! Eulerian fields as a VTK ImageData file (`.vti`).

use std::io;
use std::path::Path;

use ib_grid::Grid;

use super::format_f64;
use super::vtk::{Data, Document, duplicate_name, escape_attr};

/// One cell-centred field to write with [`write_image_data`].
///
/// Every slice holds one value per cell of the grid, in ib-grid's C order (last axis fastest),
/// exactly as [`ib_grid::CellField::as_slice`] returns it. The writer reorders the values into
/// VTK's x-fastest order; callers never transpose.
#[derive(Clone, Copy, Debug)]
pub enum CellDataRef<'a, const D: usize> {
    /// A scalar: pressure, divergence, vorticity in 2D, density.
    Scalar(&'a [f64]),
    /// A vector given by its `D` components (for example a face velocity averaged to cell
    /// centres). Written with 3 components, the z component 0 in 2D.
    Vector([&'a [f64]; D]),
}

impl<const D: usize> CellDataRef<'_, D> {
    /// The component slices of the field.
    fn components(&self) -> &[&[f64]] {
        match self {
            CellDataRef::Scalar(s) => std::slice::from_ref(s),
            CellDataRef::Vector(v) => v,
        }
    }
}

/// Writes cell-centred fields on `grid` to the VTK ImageData file `path`, atomically.
///
/// The image's points are the cell corners: `WholeExtent` is `0 n0 0 n1 0 n2` (`0 0` along z
/// in 2D, a flat image), `Origin` is the grid origin (z = 0 in 2D) and `Spacing` is `h` on
/// every axis. Each field becomes a `Float64` `CellData` array: 1 component for a scalar, 3 for
/// a vector. The first scalar and the first vector are marked as the active attributes.
/// Values are binary (raw appended, little endian, UInt64 headers), so the file holds 8 bytes
/// per value plus a small XML head.
///
/// # Errors
///
/// Any I/O error of [`write_atomic_with`](super::write_atomic_with).
///
/// # Panics
///
/// If a field does not have exactly one value per cell of `grid` in every component, or two
/// fields share a name.
#[track_caller]
pub fn write_image_data<const D: usize>(
    path: &Path,
    grid: &Grid<D>,
    cell_fields: &[(&str, CellDataRef<'_, D>)],
) -> io::Result<()> {
    let cells = grid.cell_count();
    for (name, field) in cell_fields {
        for (c, comp) in field.components().iter().enumerate() {
            assert_eq!(
                comp.len(),
                cells,
                "cell field `{name}` component {c} has {} values; the grid has {cells} cells",
                comp.len()
            );
        }
    }
    if let Some(name) = duplicate_name(cell_fields.iter().map(|(n, _)| *n)) {
        panic!("two cell fields are named `{name}`");
    }
    let mut n = [1usize; 3];
    let mut origin = [0.0; 3];
    n[..D].copy_from_slice(&grid.n());
    origin[..D].copy_from_slice(&grid.origin());
    let fields: Vec<(&str, Vec<Option<&[f64]>>)> = cell_fields
        .iter()
        .map(|(name, field)| {
            let comps = match field {
                CellDataRef::Scalar(s) => vec![Some(*s)],
                CellDataRef::Vector(v) => (0..3).map(|d| v.get(d).copied()).collect(),
            };
            (*name, comps)
        })
        .collect();
    write_image(path, n, D, origin, grid.h(), fields)
}

/// The dimension-independent core of [`write_image_data`]: `n[2] = 1` and `dim = 2` in 2D.
fn write_image(
    path: &Path,
    n: [usize; 3],
    dim: usize,
    origin: [f64; 3],
    h: f64,
    fields: Vec<(&str, Vec<Option<&[f64]>>)>,
) -> io::Result<()> {
    let extent_z = if dim == 2 { 0 } else { n[2] };
    let extent = format!("0 {} 0 {} 0 {}", n[0], n[1], extent_z);
    let mut doc = Document::new("ImageData");
    doc.line(
        1,
        &format!(
            "<ImageData WholeExtent=\"{extent}\" Origin=\"{} {} {}\" Spacing=\"{h} {h} {h}\">",
            format_f64(origin[0]),
            format_f64(origin[1]),
            format_f64(origin[2]),
            h = format_f64(h),
        ),
    );
    doc.line(2, &format!("<Piece Extent=\"{extent}\">"));
    let mut active = String::new();
    let scalar = fields.iter().find(|(_, c)| c.len() == 1);
    let vector = fields.iter().find(|(_, c)| c.len() == 3);
    if let Some((name, _)) = scalar {
        active.push_str(&format!(" Scalars=\"{}\"", escape_attr(name)));
    }
    if let Some((name, _)) = vector {
        active.push_str(&format!(" Vectors=\"{}\"", escape_attr(name)));
    }
    doc.line(3, "<PointData/>");
    doc.line(3, &format!("<CellData{active}>"));
    for (name, components) in fields {
        doc.array(4, Some(name), Data::Cells { n, components });
    }
    doc.line(3, "</CellData>");
    doc.line(2, "</Piece>");
    doc.line(1, "</ImageData>");
    doc.write(path)
}
