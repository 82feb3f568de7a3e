//! Exact discrete identities of the models and builders.

mod common;

use std::f64::consts::PI;

use common::{force, noisy_loop, point, seeded};
use ib_structure::{
    BeamTarget, Beams, ForceModel, RestLength, Springs, Structure, TargetMotion, Tethers, Topology,
    builders, extents,
};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Section 4 of REFERENCES: on a regular N-gon with link tension T, each node feels 2 T sin(pi/N)
/// inward, and the force per chord length is exactly T / r (the discrete Laplace law).
#[test]
fn laplace_law_on_regular_polygons() {
    let (c, r, kappa) = ([0.3, -0.2], 0.25, 1.0);
    for n in [3, 4, 7, 64, 304] {
        let shape = builders::circle(c, r, n).unwrap();
        let chord = 2.0 * r * (PI / n as f64).sin();
        let ds = 2.0 * PI * r / n as f64;
        let k = kappa / ds;
        for (rest, rest_len) in [
            (RestLength::Zero, 0.0),
            (RestLength::Fixed(0.4 * chord), 0.4 * chord),
        ] {
            let s = Springs::along_edges(&shape.edges(), &shape.points, k, rest).unwrap();
            let tension = k * (chord - rest_len);
            let f = force(&s, &shape.points, 0.0);
            // The nodal force is a difference of two nearly opposite link forces: round-off
            // in the positions (eps |X|) is amplified by 1 / (chord 2 sin(pi/N)) ~ N^2.
            let tol = 1e-14 + 2e-16 * (n * n) as f64;
            for (p, fp) in shape.points.iter().zip(&f) {
                let radial = [(p[0] - c[0]) / r, (p[1] - c[1]) / r];
                let mag = fp[0].hypot(fp[1]);
                assert!(
                    rel(mag, 2.0 * tension * (PI / n as f64).sin()) < tol,
                    "n = {n}"
                );
                assert!(rel(mag / chord, tension / r) < tol, "n = {n}");
                // Inward and radial.
                let inward = -(fp[0] * radial[0] + fp[1] * radial[1]);
                assert!(rel(inward, mag) < tol, "n = {n}: not radial");
            }
            let e = s.energy(&shape.points, 0.0);
            let exact = n as f64 * 0.5 * k * (chord - rest_len).powi(2);
            assert!(rel(e, exact) < 1e-12, "n = {n}: energy {e} vs {exact}");
        }
    }
}

/// IBAMR's fiber model: zero-rest-length springs of stiffness kappa/ds give the nodal force
/// kappa (X_{k+1} - 2 X_k + X_{k-1}) / ds on any closed curve.
#[test]
fn zero_rest_springs_are_a_discrete_laplacian() {
    let mut rng = seeded(7);
    let x = noisy_loop::<2>(&mut rng, 40, 0.05);
    let (kappa, ds) = (1.3, 0.02);
    let edges = Topology::ClosedCurve.edges(40);
    let s = Springs::along_edges(&edges, &x, kappa / ds, RestLength::Zero).unwrap();
    let f = force(&s, &x, 0.0);
    for i in 0..40 {
        let (a, c) = ((i + 39) % 40, (i + 1) % 40);
        for d in 0..2 {
            let lap = kappa * (x[a][d] - 2.0 * x[i][d] + x[c][d]) / ds;
            assert!((f[i][d] - lap).abs() < 1e-12 * kappa / ds);
        }
    }
}

#[test]
fn shoelace_area_of_polygons() {
    for n in [3, 5, 64, 1000] {
        for center in [[0.0, 0.0], [1.0e3, -2.0e3]] {
            let (a, b) = (0.3, 0.2);
            let shape = builders::ellipse(center, a, b, n).unwrap();
            let mut rev = shape.points.clone();
            let s = Structure::from_shape("e", shape, vec![]).unwrap();
            let area = s.enclosed_measure(s.points()).unwrap();
            let exact = 0.5 * n as f64 * a * b * (2.0 * PI / n as f64).sin();
            assert!(rel(area, exact) < 1e-12, "n = {n}: {area} vs {exact}");
            rev.reverse();
            let back = s.enclosed_measure(&rev).unwrap();
            assert!(
                rel(-back, exact) < 1e-12,
                "clockwise curve has negative area"
            );
        }
        let circle = builders::circle([0.5, 0.5], 0.25, n).unwrap();
        let s = Structure::from_shape("c", circle, vec![]).unwrap();
        let exact = 0.5 * n as f64 * 0.0625 * (2.0 * PI / n as f64).sin();
        assert!(rel(s.enclosed_measure(s.points()).unwrap(), exact) < 1e-13);
    }
}

#[test]
fn ellipse_extents() {
    let (a, b) = (0.178571, 0.35);
    for n in [4, 64, 304] {
        let shape = builders::ellipse([0.5, 0.5], a, b, n).unwrap();
        let e = extents(&shape.points);
        assert!(rel(e[0], 2.0 * a) < 1e-14, "n = {n}: {e:?}");
        assert!(rel(e[1], 2.0 * b) < 1e-14, "n = {n}: {e:?}");
    }
    assert_eq!(extents::<3>(&[]), [0.0; 3]);
}

#[test]
fn no_enclosed_measure_for_open_shapes() {
    let seg = builders::segment([0.0, 0.0], [1.0, 1.0], 5).unwrap();
    let s = Structure::from_shape("s", seg, vec![]).unwrap();
    assert_eq!(s.enclosed_measure(s.points()), None);
    let tube = builders::tube([0.0; 3], [0.0, 0.0, 1.0], 0.5, 2.0, 8, 4).unwrap();
    let s = Structure::from_shape("t", tube, vec![]).unwrap();
    assert_eq!(s.enclosed_measure(s.points()), None);
    // A closed curve in 3D encloses no volume.
    let mut rng = seeded(3);
    let x = noisy_loop::<3>(&mut rng, 10, 0.0);
    let s = Structure::new("l", x, Topology::ClosedCurve, vec![]).unwrap();
    assert_eq!(s.enclosed_measure(s.points()), None);
}

fn triangle_normal(p: &[[f64; 3]], t: [usize; 3]) -> [f64; 3] {
    let u: [f64; 3] = std::array::from_fn(|d| p[t[1]][d] - p[t[0]][d]);
    let v: [f64; 3] = std::array::from_fn(|d| p[t[2]][d] - p[t[0]][d]);
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

fn triangles(topology: &Topology) -> &[[usize; 3]] {
    match topology {
        Topology::Surface { triangles, .. } => triangles,
        other => panic!("not a surface: {other:?}"),
    }
}

#[test]
fn icosphere_counts_orientation_and_volume() {
    let (c, r) = ([0.5, -1.0, 2.0], 0.7);
    let exact = 4.0 / 3.0 * PI * r * r * r;
    let mut errors = Vec::new();
    for m in 0..=5 {
        let shape = builders::sphere(c, r, m).unwrap();
        let p4 = 4usize.pow(m as u32);
        assert_eq!(shape.points.len(), 10 * p4 + 2);
        let tris = triangles(&shape.topology).to_vec();
        assert_eq!(tris.len(), 20 * p4);
        assert_eq!(shape.edges().len(), 30 * p4);
        for p in &shape.points {
            let d = ((p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2) + (p[2] - c[2]).powi(2)).sqrt();
            assert!(rel(d, r) < 1e-14);
        }
        for &t in &tris {
            let nrm = triangle_normal(&shape.points, t);
            let centroid: [f64; 3] = std::array::from_fn(|d| {
                (shape.points[t[0]][d] + shape.points[t[1]][d] + shape.points[t[2]][d]) / 3.0 - c[d]
            });
            assert!(nrm.iter().zip(&centroid).map(|(a, b)| a * b).sum::<f64>() > 0.0);
        }
        let s = Structure::from_shape("sphere", shape, vec![]).unwrap();
        let v = s.enclosed_measure(s.points()).unwrap();
        assert!(v > 0.0 && v < exact, "m = {m}: volume {v} vs {exact}");
        errors.push(exact - v);
    }
    for w in errors.windows(2) {
        let ratio = w[0] / w[1];
        assert!(
            ratio > 3.0 && ratio < 5.0,
            "error ratio {ratio}, errors {errors:?}"
        );
    }
    assert!(errors[5] / exact < 2e-3, "errors {errors:?}");
}

#[test]
fn ellipsoid_volume_is_the_scaled_sphere_volume() {
    let radii = [0.3, 0.5, 0.9];
    for m in [0, 2, 4] {
        let unit = builders::sphere([0.0; 3], 1.0, m).unwrap();
        let e = builders::ellipsoid([1.0, 2.0, 3.0], radii, m).unwrap();
        let vu = Structure::from_shape("u", unit, vec![]).unwrap();
        let ve = Structure::from_shape("e", e, vec![]).unwrap();
        let vu = vu.enclosed_measure(vu.points()).unwrap();
        let ve = ve.enclosed_measure(ve.points()).unwrap();
        assert!(rel(ve, vu * radii[0] * radii[1] * radii[2]) < 1e-13);
    }
    let e = builders::ellipsoid([0.0; 3], radii, 5).unwrap();
    let s = Structure::from_shape("e", e, vec![]).unwrap();
    let exact = 4.0 / 3.0 * PI * radii[0] * radii[1] * radii[2];
    assert!(rel(s.enclosed_measure(s.points()).unwrap(), exact) < 2e-3);
}

#[test]
fn tube_is_an_outward_polygonal_prism() {
    let (r, len, na, nl) = (0.4, 1.5, 12, 6);
    let dir = [1.0, 2.0, -0.5];
    let norm = (1.0f64 + 4.0 + 0.25).sqrt();
    let e = dir.map(|v| v / norm);
    let base = [0.1, 0.2, 0.3];
    let shape = builders::tube(base, dir, r, len, na, nl).unwrap();
    assert_eq!(shape.points.len(), na * nl);
    let tris = triangles(&shape.topology);
    assert_eq!(tris.len(), 2 * na * (nl - 1));
    let mut area = 0.0;
    for &t in tris {
        let nrm = triangle_normal(&shape.points, t);
        area += 0.5 * nrm.iter().map(|v| v * v).sum::<f64>().sqrt();
        // Radial direction of the centroid.
        let q: [f64; 3] = std::array::from_fn(|d| {
            (shape.points[t[0]][d] + shape.points[t[1]][d] + shape.points[t[2]][d]) / 3.0 - base[d]
        });
        let along = q.iter().zip(&e).map(|(a, b)| a * b).sum::<f64>();
        let radial: [f64; 3] = std::array::from_fn(|d| q[d] - along * e[d]);
        assert!(nrm.iter().zip(&radial).map(|(a, b)| a * b).sum::<f64>() > 0.0);
    }
    let exact = na as f64 * 2.0 * r * (PI / na as f64).sin() * len;
    assert!(rel(area, exact) < 1e-13, "{area} vs {exact}");
    for p in &shape.points {
        let q: [f64; 3] = std::array::from_fn(|d| p[d] - base[d]);
        let along = q.iter().zip(&e).map(|(a, b)| a * b).sum::<f64>();
        let dist2 = q.iter().map(|v| v * v).sum::<f64>() - along * along;
        assert!(rel(dist2.sqrt(), r) < 1e-13);
        assert!((-1e-14..=len + 1e-14).contains(&along));
    }
    let s = Structure::from_shape("tube", shape, vec![]).unwrap();
    assert_eq!(s.edges().len(), na * nl + na * (nl - 1) + na * (nl - 1));
}

#[test]
fn sheet_area_normals_and_edges() {
    let (e1, e2) = ([0.5, 0.1, 0.0], [0.2, 0.0, 0.7]);
    let (n1, n2) = (5, 4);
    let shape = builders::sheet([1.0, 0.0, -1.0], e1, e2, n1, n2).unwrap();
    let want = [
        e1[1] * e2[2] - e1[2] * e2[1],
        e1[2] * e2[0] - e1[0] * e2[2],
        e1[0] * e2[1] - e1[1] * e2[0],
    ];
    let mut area = 0.0;
    for &t in triangles(&shape.topology) {
        let nrm = triangle_normal(&shape.points, t);
        area += 0.5 * nrm.iter().map(|v| v * v).sum::<f64>().sqrt();
        assert!(nrm.iter().zip(&want).map(|(a, b)| a * b).sum::<f64>() > 0.0);
    }
    let exact = want.iter().map(|v| v * v).sum::<f64>().sqrt();
    assert!(rel(area, exact) < 1e-13);
    let n_edges = n1 * (n2 - 1) + n2 * (n1 - 1) + (n1 - 1) * (n2 - 1);
    assert_eq!(shape.edges().len(), n_edges);
    // In 2D the sheet is counterclockwise for a right-handed pair.
    let flat = builders::sheet([0.0, 0.0], [2.0, 0.0], [0.0, 1.0], 3, 3).unwrap();
    for &t in triangles(&flat.topology) {
        let p = &flat.points;
        let cross = (p[t[1]][0] - p[t[0]][0]) * (p[t[2]][1] - p[t[0]][1])
            - (p[t[1]][1] - p[t[0]][1]) * (p[t[2]][0] - p[t[0]][0]);
        assert!(rel(cross, 2.0 * 0.5 * 0.5) < 1e-14);
    }
}

#[test]
fn lattice_points_and_edges() {
    let shape = builders::lattice([1.0, 2.0, 3.0], [0.1, 0.2, 0.3], [4, 3, 2]).unwrap();
    assert_eq!(shape.points.len(), 24);
    assert_eq!(shape.topology, Topology::Volume { dims: [4, 3, 2] });
    // Point (i, j, k) at index (i 3 + j) 2 + k.
    let p = shape.points[(2 * 3 + 1) * 2 + 1];
    assert!(rel(p[0], 1.2) < 1e-15 && rel(p[1], 2.2) < 1e-15 && rel(p[2], 3.3) < 1e-15);
    assert_eq!(shape.edges().len(), 3 * 3 * 2 + 4 * 2 * 2 + 4 * 3);
    for [a, b] in shape.edges() {
        let d: f64 = (0..3)
            .map(|ax| (shape.points[a][ax] - shape.points[b][ax]).abs())
            .sum();
        assert!([0.1, 0.2, 0.3].iter().any(|h| (d - h).abs() < 1e-12));
    }
    let flat = builders::lattice([0.0; 2], [1.0; 2], [5, 2]).unwrap();
    assert_eq!(flat.topology, Topology::Volume { dims: [5, 2, 1] });
    assert_eq!(flat.edges().len(), 4 * 2 + 5);
    assert!(Structure::from_shape("l", flat, vec![]).is_ok());
}

#[test]
fn segment_points() {
    let s = builders::segment([0.0, 1.0, 2.0], [3.0, 1.0, -1.0], 4).unwrap();
    let want = [
        [0.0, 1.0, 2.0],
        [1.0, 1.0, 1.0],
        [2.0, 1.0, 0.0],
        [3.0, 1.0, -1.0],
    ];
    for (p, q) in s.points.iter().zip(&want) {
        for d in 0..3 {
            assert!((p[d] - q[d]).abs() < 1e-15, "{:?}", s.points);
        }
    }
    // Both ends exact.
    assert_eq!(s.points[0], want[0]);
    assert_eq!(s.points[3], want[3]);
    assert_eq!(s.edges(), vec![[0, 1], [1, 2], [2, 3]]);
    let s2 = builders::segment([0.1, 0.2], [0.7, 0.3], 7).unwrap();
    assert_eq!(s2.points[6], [0.7, 0.3]);
}

/// Largest eigenvalue of the Hessian by power iteration on finite differences of the force.
fn hessian_max_eig<const D: usize>(model: &dyn ForceModel<D>, x: &[[f64; D]]) -> f64 {
    let n = x.len();
    let f0 = force(model, x, 0.0);
    let mut rng = seeded(99);
    let mut v: Vec<[f64; D]> = (0..n).map(|_| point::<D>(&mut rng, -1.0, 1.0)).collect();
    let mut lambda = 0.0;
    let eps = 1e-7;
    for _ in 0..3000 {
        let nv = v.iter().flatten().map(|a| a * a).sum::<f64>().sqrt();
        v.iter_mut().flatten().for_each(|a| *a /= nv);
        let xp: Vec<[f64; D]> = x
            .iter()
            .zip(&v)
            .map(|(p, q)| std::array::from_fn(|d| p[d] + eps * q[d]))
            .collect();
        let fp = force(model, &xp, 0.0);
        let hv: Vec<[f64; D]> = fp
            .iter()
            .zip(&f0)
            .map(|(a, b)| std::array::from_fn(|d| -(a[d] - b[d]) / eps))
            .collect();
        lambda = hv
            .iter()
            .flatten()
            .zip(v.iter().flatten())
            .map(|(a, b)| a * b)
            .sum();
        v = hv;
    }
    lambda
}

/// For even N the Hessian of a ring of zero-rest springs is k times the cycle Laplacian (largest
/// eigenvalue 4k) and that of straight beams kb times its square (16 kb): the bounds are tight.
#[test]
fn stiffness_bounds_are_tight_on_rings() {
    let n = 16;
    let shape = builders::circle([0.0, 0.0], 1.0, n).unwrap();
    let k = 3.0;
    let s = Springs::along_edges(&shape.edges(), &shape.points, k, RestLength::Zero).unwrap();
    assert!(rel(ForceModel::<2>::stiffness_bound(&s, 0.0), 4.0 * k) < 1e-15);
    assert!(rel(hessian_max_eig(&s, &shape.points), 4.0 * k) < 1e-6);
    let b = Beams::along_curve(n, true, k, &[], BeamTarget::Straight).unwrap();
    assert!(rel(ForceModel::<2>::stiffness_bound(&b, 0.0), 16.0 * k) < 1e-15);
    assert!(rel(hessian_max_eig(&b, &shape.points), 16.0 * k) < 1e-6);
    let t = Tethers::at_points(&[0, 3, 3], &shape.points, k, TargetMotion::Fixed).unwrap();
    assert!(rel(t.stiffness_bound(0.0), 2.0 * k) < 1e-15);
    assert!(rel(hessian_max_eig(&t, &shape.points), 2.0 * k) < 1e-6);
}

/// On a stretched random configuration (no spring compressed below half its rest length) the
/// bound holds: the largest Hessian eigenvalue does not exceed it.
#[test]
fn stiffness_bound_bounds_the_hessian() {
    let mut rng = seeded(5);
    let x0 = noisy_loop::<3>(&mut rng, 24, 0.0);
    let edges = Topology::ClosedCurve.edges(24);
    let s = Springs::along_edges(&edges, &x0, 2.0, RestLength::Initial).unwrap();
    let x = noisy_loop::<3>(&mut rng, 24, 0.03);
    let lam = hessian_max_eig(&s, &x);
    let bound = ForceModel::<3>::stiffness_bound(&s, 0.0);
    assert!(
        lam > 0.5 * bound && lam <= bound,
        "lambda {lam}, bound {bound}"
    );
    let b = Beams::along_curve(24, true, 2.0, &x0, BeamTarget::Initial).unwrap();
    let lam = hessian_max_eig(&b, &x);
    assert!(lam <= b.stiffness_bound(0.0) * (1.0 + 1e-9));
}
