//! Spreading and interpolation against a brute-force control, adjointness, conservation of
//! force and of its first moment (torque), and periodic images, for D = 2 and D = 3 and every
//! kernel.

mod common;

use common::*;
use ib_delta::{
    KernelKind, interpolate_cell, interpolate_face, interpolate_vector, spread_cell, spread_face,
    spread_vector,
};
use ib_grid::{CellField, FaceField, FaceVector, Grid, Location};
use proptest::prelude::*;

/// `F = S v` spread from the points `x`, a random face vector `u` and `J u` at the points.
struct VectorRoundTrip<const D: usize> {
    f: FaceVector<D>,
    u: FaceVector<D>,
    ju: Vec<[f64; D]>,
}

fn vector_round_trip<const D: usize>(
    kind: KernelKind,
    grid: &Grid<D>,
    x: &[[f64; D]],
    v: &[[f64; D]],
    seed: u64,
) -> VectorRoundTrip<D> {
    let mut f = FaceVector::zeros(grid);
    spread_vector(kind, grid, x, v, &mut f);
    let u = random_face_vector(grid, seed);
    let mut ju = vec![[0.0; D]; x.len()];
    interpolate_vector(kind, grid, &u, x, &mut ju);
    VectorRoundTrip { f, u, ju }
}

/// Spreading and interpolation agree with `delta_h` evaluated from its definition.
fn matches_control<const D: usize>(kind: KernelKind, x: &[[f64; D]], v: &[[f64; D]], seed: u64) {
    let grid = grid::<D>();
    let dv = grid.cell_volume();
    let VectorRoundTrip { f, u, ju } = vector_round_trip(kind, &grid, x, v, seed);
    let mut want_ju = vec![[0.0; D]; x.len()];
    for d in 0..D {
        for (i, y) in points_of(&grid, Location::Face(d)) {
            let mut want = 0.0;
            for (k, xk) in x.iter().enumerate() {
                let w = delta_weight(kind, &grid, y, *xk);
                want += v[k][d] * w / dv;
                want_ju[k][d] += u.component(d).as_slice()[i] * w;
            }
            let got = f.component(d).as_slice()[i];
            assert!(
                (got - want).abs() < 1e-12 * (1.0 + want.abs()),
                "{kind} D={D}: (S F)_{d}[{i}] = {got}, control {want}"
            );
        }
    }
    for (k, (a, b)) in ju.iter().zip(&want_ju).enumerate() {
        for d in 0..D {
            assert!(
                (a[d] - b[d]).abs() < 1e-13,
                "{kind} D={D}: (J u)_{k}[{d}] = {}, control {}",
                a[d],
                b[d]
            );
        }
    }
}

/// `<S F, u>_h = <F, J u>` for the vector, cell and face operators.
fn adjoint<const D: usize>(kind: KernelKind, x: &[[f64; D]], v: &[[f64; D]], seed: u64) {
    let grid = grid::<D>();
    let dv = grid.cell_volume();
    let VectorRoundTrip { f, u, ju } = vector_round_trip(kind, &grid, x, v, seed);
    let lhs = f.dot(&u, dv);
    let rhs: f64 = v
        .iter()
        .zip(&ju)
        .flat_map(|(a, b)| (0..D).map(|d| a[d] * b[d]))
        .sum();
    // Round-off scale: |F|_1 max|u| with max|u| <= 1.
    let scale = l1(v);
    assert!(
        (lhs - rhs).abs() <= 1e-13 * scale,
        "{kind} D={D}: <SF,u> = {lhs}, <F,Ju> = {rhs}"
    );

    let m: Vec<f64> = v.iter().map(|a| a[0]).collect();
    let mut out = vec![0.0; x.len()];
    let mut rho = CellField::zeros(&grid);
    spread_cell(kind, &grid, x, &m, &mut rho);
    let c = random_cell(&grid, seed ^ 1);
    interpolate_cell(kind, &grid, &c, x, &mut out);
    let lhs: f64 = dot(rho.as_slice(), c.as_slice()) * dv;
    let rhs = dot(&m, &out);
    assert!(
        (lhs - rhs).abs() <= 1e-13 * scale,
        "{kind} D={D} cell: {lhs} vs {rhs}"
    );

    for axis in 0..D {
        let mut g = FaceField::zeros(&grid, axis);
        spread_face(kind, &grid, x, &m, &mut g);
        let w = random_face(&grid, axis, seed ^ (2 + axis as u64));
        interpolate_face(kind, &grid, &w, x, &mut out);
        let lhs: f64 = dot(g.as_slice(), w.as_slice()) * dv;
        let rhs = dot(&m, &out);
        assert!(
            (lhs - rhs).abs() <= 1e-13 * scale,
            "{kind} D={D} face {axis}: {lhs} vs {rhs}"
        );
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// `sum_faces (S F)_d h^D = sum_k F_k[d]`, and the same for scalar densities.
fn conserves_force<const D: usize>(kind: KernelKind, x: &[[f64; D]], v: &[[f64; D]]) {
    let grid = grid::<D>();
    let dv = grid.cell_volume();
    let mut f = FaceVector::zeros(&grid);
    spread_vector(kind, &grid, x, v, &mut f);
    let tol = 1e-13 * (1.0 + l1(v));
    for d in 0..D {
        let total = f.component(d).sum() * dv;
        let want: f64 = v.iter().map(|a| a[d]).sum();
        assert!(
            (total - want).abs() < tol,
            "{kind} D={D}: force {d}: {total} vs {want}"
        );
    }
    let m: Vec<f64> = v.iter().map(|a| a[0].abs()).collect();
    let mut rho = CellField::zeros(&grid);
    spread_cell(kind, &grid, x, &m, &mut rho);
    let want: f64 = m.iter().sum();
    assert!((rho.sum() * dv - want).abs() < tol, "{kind} D={D}: mass");
}

/// `sum_faces x_e (S F)_d h^D = sum_k X_k[e] F_k[d]` for kernels with `M1 = 0` (faces taken
/// in the periodic image nearest each point), hence conservation of torque.
fn conserves_first_moment<const D: usize>(kind: KernelKind, x: &[[f64; D]], v: &[[f64; D]]) {
    let grid = grid::<D>();
    let dv = grid.cell_volume();
    let mut got = [[0.0; D]; D];
    let mut want = [[0.0; D]; D];
    let mut f = FaceVector::zeros(&grid);
    for (xk, vk) in x.iter().zip(v) {
        f.fill(0.0);
        spread_vector(kind, &grid, &[*xk], &[*vk], &mut f);
        for d in 0..D {
            for (i, y) in points_of(&grid, Location::Face(d)) {
                let fd = f.component(d).as_slice()[i] * dv;
                for e in 0..D {
                    got[e][d] += nearest_image(&grid, e, y[e], xk[e]) * fd;
                }
            }
            for e in 0..D {
                want[e][d] += xk[e] * vk[d];
            }
        }
    }
    let scale = 1e-12 * (1.0 + l1(v)) * (1.0 + grid.lengths().iter().sum::<f64>());
    for e in 0..D {
        for d in 0..D {
            assert!(
                (got[e][d] - want[e][d]).abs() < scale,
                "{kind} D={D}: first moment [{e}][{d}] = {}, want {}",
                got[e][d],
                want[e][d]
            );
        }
    }
    // Torque: the antisymmetric part (a scalar in 2D, a vector in 3D).
    let torque = |m: &[[f64; D]; D], a: usize, b: usize| m[a][b] - m[b][a];
    let pairs: &[(usize, usize)] = if D == 2 {
        &[(0, 1)]
    } else {
        &[(1, 2), (2, 0), (0, 1)]
    };
    for &(a, b) in pairs {
        assert!((torque(&got, a, b) - torque(&want, a, b)).abs() < 2.0 * scale);
    }
}

/// A point and its periodic images spread and interpolate the same.
fn images_agree<const D: usize>(kind: KernelKind, x: &[[f64; D]], v: &[[f64; D]], seed: u64) {
    let grid = grid::<D>();
    let l = grid.lengths();
    let shifted: Vec<[f64; D]> = x
        .iter()
        .enumerate()
        .map(|(k, p)| std::array::from_fn(|e| p[e] + [-1.0, 1.0, 2.0][(k + e) % 3] * l[e]))
        .collect();
    let (mut a, mut b) = (FaceVector::zeros(&grid), FaceVector::zeros(&grid));
    spread_vector(kind, &grid, x, v, &mut a);
    spread_vector(kind, &grid, &shifted, v, &mut b);
    b.axpy(-1.0, &a);
    let scale = l1(v) / grid.cell_volume();
    assert!(
        b.max_abs() < 1e-13 * scale,
        "{kind} D={D}: images differ by {}",
        b.max_abs()
    );
    let u = random_face_vector(&grid, seed);
    let (mut ja, mut jb) = (vec![[0.0; D]; x.len()], vec![[0.0; D]; x.len()]);
    interpolate_vector(kind, &grid, &u, x, &mut ja);
    interpolate_vector(kind, &grid, &u, &shifted, &mut jb);
    for (p, q) in ja.iter().zip(&jb) {
        for d in 0..D {
            assert!(
                (p[d] - q[d]).abs() < 1e-13,
                "{kind} D={D}: {} vs {}",
                p[d],
                q[d]
            );
        }
    }
}

/// Runs `check` on the points and values of `t` for every kernel `kinds` keeps.
fn for_kernels<const D: usize>(
    t: &[([f64; D], [f64; D])],
    kinds: impl Fn(KernelKind) -> bool,
    check: impl Fn(KernelKind, &[[f64; D]], &[[f64; D]]),
) {
    let grid = grid::<D>();
    let (x, v) = (positions(&grid, t), values(t));
    for kind in KernelKind::ALL.into_iter().filter(|&k| kinds(k)) {
        check(kind, &x, &v);
    }
}

macro_rules! spread_properties {
    ($name:ident, $D:literal) => {
        mod $name {
            use super::*;

            proptest! {
                #![proptest_config(config(24))]

                #[test]
                fn spread_and_interpolate_match_the_control(
                    t in points_and_values::<$D>(4), seed in any::<u64>()
                ) {
                    for_kernels(&t, |_| true, |kind, x, v| matches_control(kind, x, v, seed));
                }

                #[test]
                fn spread_is_the_adjoint_of_interpolate(
                    t in points_and_values::<$D>(12), seed in any::<u64>()
                ) {
                    for_kernels(&t, |_| true, |kind, x, v| adjoint(kind, x, v, seed));
                }

                #[test]
                fn spreading_conserves_force_and_mass(t in points_and_values::<$D>(12)) {
                    for_kernels(&t, |_| true, conserves_force);
                }

                #[test]
                fn spreading_conserves_the_first_moment(t in points_and_values::<$D>(4)) {
                    for_kernels(&t, KernelKind::first_moment_vanishes, conserves_first_moment);
                }

                #[test]
                fn periodic_images_are_equivalent(
                    t in points_and_values::<$D>(8), seed in any::<u64>()
                ) {
                    for_kernels(&t, |_| true, |kind, x, v| images_agree(kind, x, v, seed));
                }
            }
        }
    };
}

spread_properties!(d2, 2);
spread_properties!(d3, 3);

/// The cosine kernel does not conserve the first moment: the error is `-h M1 F` exactly.
#[test]
fn cosine_kernel_breaks_the_first_moment_by_its_m1() {
    let grid = Grid::<2>::periodic([12, 12], 0.1, [0.0, 0.0]).unwrap();
    let r = 0.212_9; // near the extremum of M1
    let c = 5.0 + r; // face coordinate along x (stagger 0)
    let xk = [c * grid.h(), 0.55];
    let fk = [1.0, 0.0];
    let mut f = FaceVector::zeros(&grid);
    spread_vector(KernelKind::Cosine4, &grid, &[xk], &[fk], &mut f);
    let moment: f64 = points_of(&grid, Location::Face(0))
        .into_iter()
        .map(|(i, y)| y[0] * f.component(0).as_slice()[i] * grid.cell_volume())
        .sum();
    let t = std::f64::consts::FRAC_PI_2 * r;
    let m1 = r - 0.5 + 0.5 * (t.cos() - t.sin());
    assert!(m1 > 0.02);
    assert!((moment - (xk[0] - grid.h() * m1)).abs() < 1e-14, "{moment}");
}

/// A unit point value spreads to a delta whose grid sum times h^D is one, at every location.
#[test]
fn tensor_product_delta_sums_to_one() {
    fn check<const D: usize>() {
        let grid = grid::<D>();
        let dv = grid.cell_volume();
        let x = [std::array::from_fn(|e| {
            grid.origin()[e] + 0.37 * (e + 1) as f64
        })];
        for kind in KernelKind::ALL {
            let mut c = CellField::zeros(&grid);
            spread_cell(kind, &grid, &x, &[1.0], &mut c);
            assert!((c.sum() * dv - 1.0).abs() < 1e-14, "{kind} D={D} cell");
            for axis in 0..D {
                let mut g = FaceField::zeros(&grid, axis);
                spread_face(kind, &grid, &x, &[1.0], &mut g);
                assert!(
                    (g.sum() * dv - 1.0).abs() < 1e-14,
                    "{kind} D={D} face {axis}"
                );
            }
        }
    }
    check::<2>();
    check::<3>();
}
