//! The fast point loops (lane-wise weights, contiguous rows, runtime SIMD dispatch) against a
//! straightforward reference: per point, component and grid index, `phi` of the distance from
//! its definition ([`KernelKind::phi`]), the indices wrapped one by one. Random points,
//! many of them within a stencil of a periodic end (or outside the box) and at or near the
//! clearance limit of walls; every kernel, 2D and 3D, vector, cell and face variants.
#![allow(missing_docs)]

mod common;

use common::{Rng, fill, random_face_vector};
use ib_delta::{
    KernelKind, check_clearance, interpolate_cell, interpolate_face, interpolate_vector,
    spread_cell, spread_face, spread_vector,
};
use ib_grid::{Boundary, CellField, FaceField, FaceVector, Grid, Location, Side};
use rand::{RngExt, SeedableRng};

/// Relative tolerance: the reference and the fast path differ only in how `phi` is rounded.
const TOL: f64 = 1e-14;

/// The support of a point along one axis: `(index, weight)` pairs, wrapped on a periodic axis.
fn axis_support(kind: KernelKind, c: f64, n: usize, periodic: bool) -> Vec<(usize, f64)> {
    let w = kind.width() as i64;
    let i0 = (c - 0.5 * w as f64).floor() as i64 + 1;
    (i0 - 1..i0 + w + 1)
        .filter_map(|i| {
            let phi = kind.phi(c - i as f64);
            let idx = if periodic {
                i.rem_euclid(n as i64) as usize
            } else {
                usize::try_from(i).ok().filter(|&i| i < n)?
            };
            (phi != 0.0).then_some((idx, phi))
        })
        .collect()
}

/// `(linear index, weight h^D delta_h)` of every grid point of `loc` that `x` touches.
fn reference_weights<const D: usize>(
    kind: KernelKind,
    grid: &Grid<D>,
    loc: Location,
    x: &[f64; D],
) -> Vec<(usize, f64)> {
    let (shape, stagger, origin) = (grid.shape(loc), grid.stagger(loc), grid.origin());
    let inv_h = 1.0 / grid.h();
    let mut out = vec![(0usize, 1.0)];
    for e in 0..D {
        let c = (x[e] - origin[e]) * inv_h - stagger[e];
        let periodic = grid.boundary(e) == Boundary::Periodic;
        let support = axis_support(kind, c, shape[e], periodic);
        out = out
            .iter()
            .flat_map(|&(i, w)| support.iter().map(move |&(j, p)| (i * shape[e] + j, w * p)))
            .collect();
    }
    out
}

fn reference_spread<const D: usize>(
    kind: KernelKind,
    grid: &Grid<D>,
    loc: Location,
    x: &[[f64; D]],
    v: &[f64],
) -> Vec<f64> {
    let mut f = vec![0.0; grid.shape(loc).iter().product()];
    for (xk, vk) in x.iter().zip(v) {
        for (i, w) in reference_weights(kind, grid, loc, xk) {
            f[i] += vk * w / grid.cell_volume();
        }
    }
    f
}

fn reference_interpolate<const D: usize>(
    kind: KernelKind,
    grid: &Grid<D>,
    loc: Location,
    u: &[f64],
    x: &[[f64; D]],
) -> Vec<f64> {
    x.iter()
        .map(|xk| {
            let w = reference_weights(kind, grid, loc, xk);
            w.iter().map(|&(i, w)| u[i] * w).sum()
        })
        .collect()
}

fn assert_close(what: &str, got: &[f64], want: &[f64], scale: f64) {
    assert_eq!(got.len(), want.len());
    for (i, (a, b)) in got.iter().zip(want).enumerate() {
        assert!(
            (a - b).abs() <= TOL * scale,
            "{what}: entry {i} is {a}, reference {b} (scale {scale})"
        );
    }
}

/// A random coordinate along axis `e`: anywhere (and a little beyond) on a periodic axis,
/// half of them within two stencils of an end; on a bounded axis within the clearance
/// limits, a quarter of them at or within a few ulps of a limit.
fn coordinate<const D: usize>(grid: &Grid<D>, kind: KernelKind, e: usize, rng: &mut Rng) -> f64 {
    let (h, n, o) = (grid.h(), grid.n()[e] as f64, grid.origin()[e]);
    let half = kind.clearance();
    let g = if grid.boundary(e) == Boundary::Periodic {
        match rng.random_range(0..4) {
            0 => rng.random_range(-2.0 * half..2.0 * half),
            1 => n + rng.random_range(-2.0 * half..2.0 * half),
            2 => rng.random_range(-n..2.0 * n),
            _ => rng.random_range(0.0..n),
        }
    } else {
        let g: f64 = match rng.random_range(0..8) {
            0 => half,
            1 => n - half,
            2 => half + rng.random_range(0.0..1e-12),
            3 => n - half - rng.random_range(0.0..1e-12),
            _ => rng.random_range(half..n - half),
        };
        let mut x = o + g.clamp(half, n - half) * h;
        // Step inward one float at a time until the library's own test (in grid units)
        // accepts it (a fixed step such as `1e-15 h` can be below half an ulp of `x`).
        let inv_h = 1.0 / h;
        while (x - o) * inv_h < half {
            x = next_float(x, true);
        }
        while (x - o) * inv_h > n - half {
            x = next_float(x, false);
        }
        return x;
    };
    o + g * h
}

/// The neighbouring float of the finite `x`, above it if `up`, below it otherwise
/// (`f64::next_up` and `next_down` are newer than the workspace's minimum Rust).
fn next_float(x: f64, up: bool) -> f64 {
    if x == 0.0 {
        let tiny = f64::from_bits(1);
        return if up { tiny } else { -tiny };
    }
    let bits = x.to_bits();
    // Away from zero is one step up the magnitude, which is up for positive `x`.
    let away = up == (x > 0.0);
    f64::from_bits(if away { bits + 1 } else { bits - 1 })
}

fn points<const D: usize>(grid: &Grid<D>, kind: KernelKind, seed: u64) -> Vec<[f64; D]> {
    let mut rng = Rng::seed_from_u64(seed);
    let x: Vec<[f64; D]> = (0..60)
        .map(|_| std::array::from_fn(|e| coordinate(grid, kind, e, &mut rng)))
        .collect();
    check_clearance(kind, grid, &x).unwrap();
    x
}

fn check<const D: usize>(grid: &Grid<D>, seed: u64) {
    for kind in KernelKind::ALL {
        let x = points(grid, kind, seed);
        let mut rng = Rng::seed_from_u64(seed + 1);
        let mut v = vec![[0.0; D]; x.len()];
        fill(&mut rng, v.as_flattened_mut());
        let scale = v.as_flattened().iter().map(|a| a.abs()).sum::<f64>() / grid.cell_volume();

        let mut f = FaceVector::zeros(grid);
        spread_vector(kind, grid, &x, &v, &mut f);
        let u = random_face_vector(grid, seed + 2);
        let mut ju = vec![[0.0; D]; x.len()];
        interpolate_vector(kind, grid, &u, &x, &mut ju);
        for d in 0..D {
            let vd: Vec<f64> = v.iter().map(|a| a[d]).collect();
            let want = reference_spread(kind, grid, Location::Face(d), &x, &vd);
            assert_close(
                &format!("{kind} D={D} spread_vector component {d}"),
                f.component(d).as_slice(),
                &want,
                scale,
            );
            let uc = u.component(d).as_slice();
            let want = reference_interpolate(kind, grid, Location::Face(d), uc, &x);
            let got: Vec<f64> = ju.iter().map(|a| a[d]).collect();
            let umax = uc.iter().fold(0.0f64, |m, a| m.max(a.abs()));
            assert_close(
                &format!("{kind} D={D} interpolate_vector component {d}"),
                &got,
                &want,
                umax,
            );
        }

        let vs: Vec<f64> = v.iter().map(|a| a[0]).collect();
        let scale = vs.iter().map(|a| a.abs()).sum::<f64>() / grid.cell_volume();
        let mut c = CellField::zeros(grid);
        spread_cell(kind, grid, &x, &vs, &mut c);
        let want = reference_spread(kind, grid, Location::Cell, &x, &vs);
        assert_close(
            &format!("{kind} D={D} spread_cell"),
            c.as_slice(),
            &want,
            scale,
        );
        let mut out = vec![0.0; x.len()];
        interpolate_cell(kind, grid, &c, &x, &mut out);
        let want = reference_interpolate(kind, grid, Location::Cell, c.as_slice(), &x);
        let cmax = c.as_slice().iter().fold(0.0f64, |m, a| m.max(a.abs()));
        assert_close(&format!("{kind} D={D} interpolate_cell"), &out, &want, cmax);

        let axis = D - 1;
        let mut ff = FaceField::zeros(grid, axis);
        spread_face(kind, grid, &x, &vs, &mut ff);
        let want = reference_spread(kind, grid, Location::Face(axis), &x, &vs);
        assert_close(
            &format!("{kind} D={D} spread_face"),
            ff.as_slice(),
            &want,
            scale,
        );
        interpolate_face(kind, grid, &ff, &x, &mut out);
        let want = reference_interpolate(kind, grid, Location::Face(axis), ff.as_slice(), &x);
        let fmax = ff.as_slice().iter().fold(0.0f64, |m, a| m.max(a.abs()));
        assert_close(&format!("{kind} D={D} interpolate_face"), &out, &want, fmax);
    }
}

#[test]
fn periodic_2d_matches_the_reference() {
    let grid = Grid::<2>::periodic([16, 12], 1.0 / 16.0, [0.25, -0.5]).unwrap();
    check(&grid, 11);
}

#[test]
fn periodic_3d_matches_the_reference() {
    let grid = Grid::<3>::periodic([12, 10, 14], 0.1, [-0.3, 0.0, 0.7]).unwrap();
    check(&grid, 12);
}

#[test]
fn channel_2d_matches_the_reference() {
    let walls = Boundary::walls(Side::NoSlip);
    let grid = Grid::<2>::new(
        [16, 14],
        1.0 / 16.0,
        [0.0, 0.1],
        [Boundary::Periodic, walls],
    )
    .unwrap();
    check(&grid, 13);
}

#[test]
fn boxes_3d_match_the_reference() {
    let walls = Boundary::walls(Side::NoSlip);
    let grid = Grid::<3>::new(
        [12, 13, 12],
        0.1,
        [0.0; 3],
        [walls, Boundary::Periodic, walls],
    )
    .unwrap();
    check(&grid, 14);
    let grid = Grid::<3>::new([12, 12, 13], 0.1, [0.1; 3], [walls; 3]).unwrap();
    check(&grid, 15);
}
