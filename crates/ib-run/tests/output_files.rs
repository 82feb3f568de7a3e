//! The output files read back: VTK ImageData and PolyData through a minimal reader of raw
//! appended data, `.pvd` indices, atomic replacement, and the diagnostics CSV.

use std::collections::HashMap;
use std::fs;
use std::path::Path;

use ib_grid::{CellField, Grid, linear_index};
use ib_run::output::{
    CellDataRef, DiagnosticsCsv, PointDataRef, PvdCollection, read_csv, read_pvd, write_atomic,
    write_atomic_with, write_image_data, write_poly_data,
};

/// One `DataArray` of a VTK file read back: its attributes and its values as `f64`.
#[derive(Debug)]
struct Array {
    attrs: HashMap<String, String>,
    values: Vec<f64>,
}

/// A VTK XML file with raw appended data, read back independently of the writer.
struct VtkFile {
    head: String,
    arrays: Vec<Array>,
}

impl VtkFile {
    fn read(path: &Path) -> Self {
        let bytes = fs::read(path).unwrap();
        let marker = b"<AppendedData encoding=\"raw\">";
        let at = find(&bytes, marker).expect("no raw AppendedData section");
        let underscore = at + find(&bytes[at..], b"_").expect("no `_` before the data");
        let data = &bytes[underscore + 1..];
        let head = String::from_utf8(bytes[..at].to_vec()).unwrap();
        let tail = String::from_utf8_lossy(&bytes[bytes.len() - 40..]).into_owned();
        assert!(tail.ends_with("</AppendedData>\n</VTKFile>\n"), "{tail:?}");
        assert!(head.contains("byte_order=\"LittleEndian\""));
        assert!(head.contains("header_type=\"UInt64\""));
        check_balanced(&format!("{head}</VTKFile>"), &["VTKFile"]);
        let mut arrays = Vec::new();
        for tag in head.split("<DataArray").skip(1) {
            let attrs = attributes(&tag[..tag.find('>').unwrap()]);
            assert_eq!(attrs["format"], "appended");
            let offset: usize = attrs["offset"].parse().unwrap();
            let nbytes = u64::from_le_bytes(data[offset..offset + 8].try_into().unwrap()) as usize;
            let raw = &data[offset + 8..offset + 8 + nbytes];
            let values = raw
                .chunks_exact(8)
                .map(|b| {
                    let b: [u8; 8] = b.try_into().unwrap();
                    match attrs["type"].as_str() {
                        "Float64" => f64::from_le_bytes(b),
                        "Int64" => i64::from_le_bytes(b) as f64,
                        t => panic!("unexpected type {t}"),
                    }
                })
                .collect();
            arrays.push(Array { attrs, values });
        }
        // The blocks tile the appended section exactly, in order.
        let mut end = 0;
        for a in &arrays {
            assert_eq!(a.attrs["offset"].parse::<usize>().unwrap(), end);
            end += 8 + 8 * a.values.len();
        }
        assert_eq!(&data[end..], b"\n  </AppendedData>\n</VTKFile>\n");
        Self { head, arrays }
    }

    /// The array named `name` inside the element `section` (`CellData`, `Lines`, ...).
    fn array(&self, section: &str, name: &str) -> &Array {
        let start = self.head.find(&format!("<{section}")).unwrap();
        let end = self.head[start..].find(&format!("</{section}>")).unwrap() + start;
        let before = self.head[..start].matches("<DataArray").count();
        let inside = self.head[start..end].matches("<DataArray").count();
        self.arrays[before..before + inside]
            .iter()
            .find(|a| a.attrs.get("Name").map(String::as_str) == Some(name))
            .unwrap_or_else(|| panic!("no array {name} in {section}"))
    }

    /// The value of attribute `key` of the first element `tag`.
    fn attr(&self, tag: &str, key: &str) -> String {
        let start = self.head.find(&format!("<{tag} ")).unwrap() + tag.len() + 1;
        let end = self.head[start..].find('>').unwrap() + start;
        attributes(&self.head[start..end])[key].clone()
    }
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

fn attributes(s: &str) -> HashMap<String, String> {
    let mut out = HashMap::new();
    let mut rest = s;
    while let Some(eq) = rest.find("=\"") {
        let key = rest[..eq].trim().to_owned();
        let close = rest[eq + 2..].find('"').unwrap() + eq + 2;
        out.insert(key, rest[eq + 2..close].to_owned());
        rest = &rest[close + 1..];
    }
    out
}

/// Checks that the tags of an XML text nest properly and that the root is one of `roots`.
fn check_balanced(xml: &str, roots: &[&str]) {
    assert!(xml.starts_with("<?xml version=\"1.0\"?>\n"));
    let mut stack: Vec<&str> = Vec::new();
    let mut seen_root = false;
    for piece in xml.split('<').skip(2) {
        let tag = &piece[..piece.find('>').expect("unclosed tag")];
        if let Some(name) = tag.strip_prefix('/') {
            assert_eq!(stack.pop(), Some(name.trim()), "mismatched </{name}>");
        } else {
            let name = tag.split([' ', '/']).next().unwrap();
            if stack.is_empty() {
                assert!(
                    !seen_root && roots.contains(&name),
                    "unexpected root {name}"
                );
                seen_root = true;
            }
            if !tag.ends_with('/') {
                stack.push(name);
            }
        }
    }
    assert!(stack.is_empty() && seen_root, "unclosed {stack:?}");
}

/// `i + 10 j + 100 k` of cell `idx`.
fn code<const D: usize>(idx: [usize; D]) -> f64 {
    (0..D).map(|d| idx[d] as f64 * 10f64.powi(d as i32)).sum()
}

/// Writes `f = i + 10 j + 100 k` (from a real `CellField`) and a vector field, reads them back
/// in VTK's x-fastest order and compares with the values computed from the VTK index.
fn image_data_is_x_fastest<const D: usize>(n: [usize; D]) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("f.vti");
    let h = 0.5;
    let origin: [f64; D] = std::array::from_fn(|d| -1.0 + d as f64);
    let grid = Grid::<D>::periodic(n, h, origin).unwrap();
    let f = CellField::from_fn(&grid, |x| {
        code::<D>(std::array::from_fn(|d| {
            ((x[d] - origin[d]) / h - 0.5).round() as usize
        }))
    });
    let comps: Vec<Vec<f64>> = (0..D)
        .map(|c| {
            f.as_slice()
                .iter()
                .map(|v| v + 1000.0 * (c + 1) as f64)
                .collect()
        })
        .collect();
    let vector: [&[f64]; D] = std::array::from_fn(|c| comps[c].as_slice());
    write_image_data(
        &path,
        &grid,
        &[
            ("f", CellDataRef::Scalar(f.as_slice())),
            ("u", CellDataRef::Vector(vector)),
        ],
    )
    .unwrap();

    let vtk = VtkFile::read(&path);
    let nz = if D == 3 { n[D - 1] } else { 0 };
    let extent = format!("0 {} 0 {} 0 {nz}", n[0], n[1]);
    assert_eq!(vtk.attr("ImageData", "WholeExtent"), extent);
    assert_eq!(vtk.attr("Piece", "Extent"), extent);
    let z0 = if D == 3 { "1" } else { "0" };
    assert_eq!(vtk.attr("ImageData", "Origin"), format!("-1 0 {z0}"));
    assert_eq!(vtk.attr("ImageData", "Spacing"), "0.5 0.5 0.5");
    assert_eq!(vtk.attr("CellData", "Scalars"), "f");
    assert_eq!(vtk.attr("CellData", "Vectors"), "u");

    let fa = vtk.array("CellData", "f");
    let ua = vtk.array("CellData", "u");
    assert_eq!(fa.attrs["NumberOfComponents"], "1");
    assert_eq!(ua.attrs["NumberOfComponents"], "3");
    let cells = grid.cell_count();
    assert_eq!(fa.values.len(), cells);
    assert_eq!(ua.values.len(), 3 * cells);
    for m in 0..cells {
        // VTK cell index m = i + n0 (j + n1 k).
        let ijk = [m % n[0], (m / n[0]) % n[1], m / (n[0] * n[1])];
        let idx: [usize; D] = std::array::from_fn(|d| ijk[d]);
        let expect = code(idx);
        assert_eq!(fa.values[m], expect, "cell {idx:?}");
        assert_eq!(f.as_slice()[linear_index(n, idx)], expect);
        for c in 0..3 {
            let want = if c < D {
                expect + 1000.0 * (c + 1) as f64
            } else {
                0.0
            };
            assert_eq!(ua.values[3 * m + c], want, "cell {idx:?} component {c}");
        }
    }
}

#[test]
fn image_data_2d_3x4_is_x_fastest() {
    image_data_is_x_fastest::<2>([3, 4]);
}

#[test]
fn image_data_3d_2x3x4_is_x_fastest() {
    image_data_is_x_fastest::<3>([2, 3, 4]);
}

#[test]
#[should_panic(expected = "has 11 values; the grid has 12 cells")]
fn image_data_rejects_a_field_of_the_wrong_length() {
    let grid = Grid::<2>::periodic([3, 4], 1.0, [0.0; 2]).unwrap();
    let short = vec![0.0; 11];
    let _ = write_image_data(
        Path::new("never-written.vti"),
        &grid,
        &[("p", CellDataRef::Scalar(&short))],
    );
}

#[test]
fn poly_data_2d_pads_z_and_lists_cells() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.vtp");
    // Points 0..3 form a closed loop, 0-1-2 a triangle, point 4 is a free marker.
    let points = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.5, 2.5]];
    let lines = [[0, 1], [1, 2], [2, 3], [3, 0]];
    let triangles = [[0, 1, 2]];
    let mass = [1.0, 2.0, 3.0, 4.0, 5.0];
    let force = [
        [1.0, -1.0],
        [2.0, -2.0],
        [3.0, -3.0],
        [4.0, -4.0],
        [5.0, -5.0],
    ];
    write_poly_data(
        &path,
        &points,
        &lines,
        &triangles,
        &[
            ("M", PointDataRef::Scalar(&mass)),
            ("F", PointDataRef::Vector(&force)),
        ],
    )
    .unwrap();
    let vtk = VtkFile::read(&path);
    assert_eq!(vtk.attr("Piece", "NumberOfPoints"), "5");
    assert_eq!(vtk.attr("Piece", "NumberOfVerts"), "1");
    assert_eq!(vtk.attr("Piece", "NumberOfLines"), "4");
    assert_eq!(vtk.attr("Piece", "NumberOfPolys"), "1");
    assert_eq!(vtk.attr("PointData", "Scalars"), "M");
    assert_eq!(vtk.attr("PointData", "Vectors"), "F");
    let xyz: Vec<f64> = points.iter().flat_map(|p| [p[0], p[1], 0.0]).collect();
    assert_eq!(vtk.array("Points", "Points").values, xyz);
    assert_eq!(vtk.array("Verts", "connectivity").values, [4.0]);
    assert_eq!(vtk.array("Verts", "offsets").values, [1.0]);
    let conn = [0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 0.0];
    assert_eq!(vtk.array("Lines", "connectivity").values, conn);
    assert_eq!(vtk.array("Lines", "offsets").values, [2.0, 4.0, 6.0, 8.0]);
    assert_eq!(vtk.array("Polys", "connectivity").values, [0.0, 1.0, 2.0]);
    assert_eq!(vtk.array("Polys", "offsets").values, [3.0]);
    assert_eq!(vtk.array("PointData", "M").values, mass);
    let f3: Vec<f64> = force.iter().flat_map(|f| [f[0], f[1], 0.0]).collect();
    assert_eq!(vtk.array("PointData", "F").values, f3);
}

#[test]
fn poly_data_3d_point_cloud_gets_vertices_only() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("tracers.vtp");
    let points = [[0.1, 0.2, 0.3], [1.5, -2.5, 3.5], [7.0, 8.0, 9.0]];
    write_poly_data::<3>(&path, &points, &[], &[], &[]).unwrap();
    let vtk = VtkFile::read(&path);
    assert_eq!(vtk.attr("Piece", "NumberOfVerts"), "3");
    assert_eq!(vtk.attr("Piece", "NumberOfLines"), "0");
    assert!(!vtk.head.contains("<Lines>") && !vtk.head.contains("<Polys>"));
    assert_eq!(vtk.array("Points", "Points").values, points.as_flattened());
    assert_eq!(vtk.array("Verts", "connectivity").values, [0.0, 1.0, 2.0]);
    assert_eq!(vtk.array("Verts", "offsets").values, [1.0, 2.0, 3.0]);
}

#[test]
#[should_panic(expected = "refers to point 3, but there are only 3 points")]
fn poly_data_rejects_a_link_to_a_missing_point() {
    let points = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]];
    let _ = write_poly_data(Path::new("never.vtp"), &points, &[[2, 3]], &[], &[]);
}

#[test]
fn pvd_lists_entries_per_series_and_resumes() {
    let dir = tempfile::tempdir().unwrap();
    let mut pvd = PvdCollection::new(dir.path());
    pvd.add("fluid", 0.0, "fluid/fluid_000000.vti").unwrap();
    pvd.add("membrane", 0.0, "membrane/membrane_000000.vtp")
        .unwrap();
    pvd.add("fluid", 0.1, "fluid/fluid_000001.vti").unwrap();
    pvd.add("fluid", 1.5e-7 + 0.1, "fluid/a&b \"q\".vti")
        .unwrap();

    let text = fs::read_to_string(dir.path().join("fluid.pvd")).unwrap();
    check_balanced(&text, &["VTKFile"]);
    assert!(text.contains("<VTKFile type=\"Collection\""));
    assert_eq!(text.matches("<DataSet ").count(), 3);
    assert!(text.contains("timestep=\"0.1\""));
    assert!(text.contains("file=\"fluid/fluid_000001.vti\""));
    let back = read_pvd(&dir.path().join("fluid.pvd")).unwrap();
    assert_eq!(back, pvd.entries("fluid"));
    assert_eq!(back[2].file, "fluid/a&b \"q\".vti");
    assert_eq!(back[2].time, 1.5e-7 + 0.1);
    assert_eq!(read_pvd(&dir.path().join("membrane.pvd")).unwrap().len(), 1);
    assert_eq!(
        pvd.series_names().collect::<Vec<_>>(),
        ["fluid", "membrane"]
    );

    // Times must increase; a rejected entry changes nothing.
    assert!(pvd.add("fluid", 0.1, "fluid/again.vti").is_err());
    assert!(pvd.add("fluid", f64::NAN, "fluid/nan.vti").is_err());
    assert!(pvd.add("fluid", 9.0, "/abs/path.vti").is_err());
    assert_eq!(read_pvd(&dir.path().join("fluid.pvd")).unwrap(), back);

    // A restart at t = 0.1 drops the later entry and continues after it.
    let mut again = PvdCollection::new(dir.path());
    assert_eq!(again.resume("fluid", 0.1).unwrap(), 2);
    assert_eq!(again.resume("tracers", 0.1).unwrap(), 0);
    assert!(!dir.path().join("tracers.pvd").exists());
    again.add("fluid", 0.2, "fluid/fluid_000002.vti").unwrap();
    let times: Vec<f64> = read_pvd(&dir.path().join("fluid.pvd"))
        .unwrap()
        .iter()
        .map(|e| e.time)
        .collect();
    assert_eq!(times, [0.0, 0.1, 0.2]);
}

fn dir_entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn atomic_write_replaces_whole_and_leaves_no_temporaries() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("out.bin");
    write_atomic(&path, &vec![7u8; 100_000]).unwrap();
    write_atomic_with(&path, |w| w.write_all(b"new")).unwrap();
    assert_eq!(fs::read(&path).unwrap(), b"new");
    assert_eq!(dir_entries(dir.path()), ["out.bin"]);

    // A callback that panics leaves the old file and no temporary behind.
    let result = std::panic::catch_unwind(|| {
        let _ = write_atomic_with(&path, |w| {
            w.write_all(b"half")?;
            panic!("writer died");
        });
    });
    assert!(result.is_err());
    assert_eq!(fs::read(&path).unwrap(), b"new");
    assert_eq!(dir_entries(dir.path()), ["out.bin"]);
}

#[test]
fn parallel_atomic_writers_never_mix_contents() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("shared.bin");
    std::thread::scope(|s| {
        for t in 0..4u8 {
            let path = &path;
            s.spawn(move || {
                for _ in 0..25 {
                    write_atomic(path, &vec![t; 50_000]).unwrap();
                    let seen = fs::read(path).unwrap();
                    assert_eq!(seen.len(), 50_000);
                    assert!(seen.iter().all(|&b| b == seen[0]), "mixed contents");
                }
            });
        }
    });
    assert_eq!(dir_entries(dir.path()), ["shared.bin"]);
}

#[test]
fn csv_round_trips_every_value() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("diagnostics.csv");
    let header = ["step", "t", "dt", "E_kin", "area, membrane"];
    let rows = [
        [0.0, 0.0, 1e-3, 0.0, std::f64::consts::PI],
        [12.0, 0.012, 1e-3, 1.5e-17, -1.0 / 3.0],
        [1e6, 1e3 + 0.1, 2.5e-300, f64::INFINITY, f64::NAN],
    ];
    let mut csv = DiagnosticsCsv::create(&path, header).unwrap();
    assert_eq!(
        fs::read_to_string(&path).unwrap(),
        "step,t,dt,E_kin,\"area, membrane\"\n"
    );
    for r in &rows[..2] {
        csv.push_row(r);
    }
    csv.flush().unwrap();
    assert_eq!(read_csv(&path).unwrap().1.len(), 2);
    csv.push_row(&rows[2]);
    csv.flush().unwrap();
    assert_eq!(csv.len(), 3);

    let text = fs::read_to_string(&path).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[2], "12,0.012,0.001,1.5e-17,-0.3333333333333333");
    assert!(lines[3].starts_with("1000000,"));

    let (h, back) = read_csv(&path).unwrap();
    assert_eq!(h, header);
    assert_eq!(back.len(), rows.len());
    for (got, want) in back.iter().zip(&rows) {
        for (g, w) in got.iter().zip(want) {
            assert!(
                g.to_bits() == w.to_bits() || (g.is_nan() && w.is_nan()),
                "{g} vs {w}"
            );
        }
    }
    assert_eq!(dir_entries(dir.path()), ["diagnostics.csv"]);

    // A restart after step 12 keeps the first two rows.
    let resumed = DiagnosticsCsv::resume(&path, header, |r| r[0] <= 12.0).unwrap();
    assert_eq!(resumed.len(), 2);
    assert_eq!(read_csv(&path).unwrap().1.len(), 2);
    // A different set of columns cannot continue the file.
    let err = DiagnosticsCsv::resume(&path, ["step", "t"], |_| true).unwrap_err();
    assert_eq!(err.kind(), std::io::ErrorKind::InvalidData);
}

#[test]
#[should_panic(expected = "a diagnostics row has 2 values; the table has 3 columns")]
fn csv_rejects_a_row_of_the_wrong_length() {
    let dir = tempfile::tempdir().unwrap();
    let mut csv = DiagnosticsCsv::create(dir.path().join("d.csv"), ["a", "b", "c"]).unwrap();
    csv.push_row(&[1.0, 2.0]);
}

#[test]
fn csv_new_writes_nothing_until_flush() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("d.csv");
    let mut csv = DiagnosticsCsv::new(&path, vec!["step".to_string(), "t".to_string()]);
    csv.push_row(&[3.0, 0.25]);
    assert!(!path.exists());
    csv.flush().unwrap();
    assert_eq!(fs::read_to_string(&path).unwrap(), "step,t\n3,0.25\n");
    assert_eq!(csv.rows().collect::<Vec<_>>(), [[3.0, 0.25]]);
}

#[test]
fn a_failed_atomic_write_keeps_the_old_file() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("a.txt");
    write_atomic(&p, b"old").unwrap();
    let err = write_atomic_with(&p, |w| {
        w.write_all(b"partial new contents")?;
        Err(std::io::Error::other("boom"))
    })
    .unwrap_err();
    assert_eq!(err.to_string(), "boom");
    assert_eq!(fs::read(&p).unwrap(), b"old");
    assert_eq!(dir_entries(dir.path()), ["a.txt"]);
}

#[test]
fn an_atomic_write_to_a_path_without_file_name_is_refused() {
    let err = write_atomic(Path::new("/"), b"x").unwrap_err();
    assert_eq!(err.kind(), std::io::ErrorKind::InvalidInput);
}
