//! Lagrangian points, links and triangles as a VTK PolyData file (`.vtp`).

use std::io;
use std::path::Path;

use super::vtk::{Data, Document, duplicate_name, escape_attr};

/// One per-point field to write with [`write_poly_data`].
#[derive(Clone, Copy, Debug)]
pub enum PointDataRef<'a, const D: usize> {
    /// A scalar per point: mass, tension, a material coordinate.
    Scalar(&'a [f64]),
    /// A vector per point: force, velocity. Written with 3 components, z = 0 in 2D.
    Vector(&'a [[f64; D]]),
}

impl<const D: usize> PointDataRef<'_, D> {
    /// Number of points the field covers.
    fn len(&self) -> usize {
        match self {
            PointDataRef::Scalar(s) => s.len(),
            PointDataRef::Vector(v) => v.len(),
        }
    }
}

/// Writes points, line cells and triangle cells to the VTK PolyData file `path`, atomically.
///
/// Points are written in 3D (z = 0 in 2D) as `Float64`. `lines` become `Lines` cells (links,
/// fibre segments), `triangles` become `Polys` cells (surface elements); indices refer to
/// `points`. Every point that no line or triangle uses also gets a vertex cell (`Verts`) so
/// that ParaView draws it: a cloud of tracers or free markers shows up without a glyph filter,
/// and a membrane is drawn as its links only. Cells are ordered verts, lines, polys, as VTK
/// does. Each point field becomes a `Float64` `PointData` array with 1 or 3 components; the
/// first scalar and the first vector are the active attributes. Binary, raw appended, little
/// endian, UInt64 headers, `Int64` connectivity.
///
/// # Errors
///
/// Any I/O error of [`write_atomic_with`](super::write_atomic_with).
///
/// # Panics
///
/// If a line or triangle refers to a point index `>= points.len()`, a point field does not
/// have one entry per point, or two point fields share a name.
#[track_caller]
pub fn write_poly_data<const D: usize>(
    path: &Path,
    points: &[[f64; D]],
    lines: &[[usize; 2]],
    triangles: &[[usize; 3]],
    point_data: &[(&str, PointDataRef<'_, D>)],
) -> io::Result<()> {
    let np = points.len();
    let mut used = vec![false; np];
    for (kind, cells) in [
        ("line", lines.as_flattened()),
        ("triangle", triangles.as_flattened()),
    ] {
        for &p in cells {
            assert!(
                p < np,
                "a {kind} refers to point {p}, but there are only {np} points"
            );
            used[p] = true;
        }
    }
    for (name, field) in point_data {
        assert_eq!(
            field.len(),
            np,
            "point field `{name}` has {} entries; there are {np} points",
            field.len()
        );
    }
    if let Some(name) = duplicate_name(point_data.iter().map(|(n, _)| *n)) {
        panic!("two point fields are named `{name}`");
    }
    let verts: Vec<usize> = (0..np).filter(|&p| !used[p]).collect();
    let fields: Vec<(&str, &[f64], usize)> = point_data
        .iter()
        .map(|(name, field)| match field {
            PointDataRef::Scalar(s) => (*name, *s, 1),
            PointDataRef::Vector(v) => (*name, v.as_flattened(), D),
        })
        .collect();
    write_poly(
        path,
        points.as_flattened(),
        D,
        &verts,
        lines.as_flattened(),
        triangles.as_flattened(),
        &fields,
    )
}

/// The dimension-independent core of [`write_poly_data`]: `points` holds `dim` coordinates a
/// point, `lines` 2 and `triangles` 3 indices a cell, each field 1 or `dim` values a point.
fn write_poly(
    path: &Path,
    points: &[f64],
    dim: usize,
    verts: &[usize],
    lines: &[usize],
    triangles: &[usize],
    fields: &[(&str, &[f64], usize)],
) -> io::Result<()> {
    let np = points.len() / dim;
    let mut doc = Document::new("PolyData");
    doc.line(1, "<PolyData>");
    doc.line(
        2,
        &format!(
            "<Piece NumberOfPoints=\"{np}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" \
             NumberOfStrips=\"0\" NumberOfPolys=\"{}\">",
            verts.len(),
            lines.len() / 2,
            triangles.len() / 3
        ),
    );
    let mut active = String::new();
    if let Some((name, ..)) = fields.iter().find(|f| f.2 == 1) {
        active.push_str(&format!(" Scalars=\"{}\"", escape_attr(name)));
    }
    if let Some((name, ..)) = fields.iter().find(|f| f.2 != 1) {
        active.push_str(&format!(" Vectors=\"{}\"", escape_attr(name)));
    }
    doc.line(3, &format!("<PointData{active}>"));
    for &(name, values, comps) in fields {
        let width = if comps == 1 { 1 } else { 3 };
        let data = Data::Padded {
            values,
            dim: comps,
            width,
        };
        doc.array(4, Some(name), data);
    }
    doc.line(3, "</PointData>");
    doc.line(3, "<CellData/>");
    doc.line(3, "<Points>");
    let data = Data::Padded {
        values: points,
        dim,
        width: 3,
    };
    doc.array(4, Some("Points"), data);
    doc.line(3, "</Points>");
    for (section, connectivity, stride) in [
        ("Verts", verts, 1),
        ("Lines", lines, 2),
        ("Polys", triangles, 3),
    ] {
        if connectivity.is_empty() {
            continue;
        }
        doc.line(3, &format!("<{section}>"));
        doc.array(4, Some("connectivity"), Data::Indices(connectivity));
        let count = connectivity.len() / stride;
        doc.array(4, Some("offsets"), Data::Offsets { count, stride });
        doc.line(3, &format!("</{section}>"));
    }
    doc.line(2, "</Piece>");
    doc.line(1, "</PolyData>");
    doc.write(path)
}
