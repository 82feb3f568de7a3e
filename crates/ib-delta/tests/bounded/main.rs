//! Spreading and interpolation on grids with bounded axes (the clearance rule), for D = 2 and
//! D = 3: a brute-force control without wrap, adjointness, conservation of force and first
//! moment, points exactly at the clearance limit and just inside it, mixed periodic/bounded
//! grids, and `check_clearance` on arbitrary (also non-finite) points.

mod clearance;
#[path = "../common/mod.rs"]
mod common;

use clearance::*;
use common::{Rng, l1, nearest_image, points_of, random_cell, random_face, random_face_vector};
use ib_delta::{
    DeltaError, KernelKind, check_clearance, check_support, interpolate_cell, interpolate_face,
    interpolate_vector, spread_cell, spread_face, spread_vector,
};
use ib_grid::{Boundary, CellField, FaceField, FaceVector, Grid, Location, Side};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use rand::{RngExt, SeedableRng};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Which axes of a test grid are bounded (the others are periodic).
#[derive(Clone, Copy, Debug)]
enum Walls {
    /// Every axis.
    All,
    /// Only axis 0.
    First,
    /// Only the last axis (the contiguous one).
    Last,
}

const WALLS: [Walls; 3] = [Walls::All, Walls::First, Walls::Last];

/// The test grids: uneven cell counts, a dyadic spacing and origin (so the clearance limits are
/// exact floating-point numbers), every kernel fits.
fn grid<const D: usize>(walls: Walls) -> Grid<D> {
    let bounded = |d: usize| match walls {
        Walls::All => true,
        Walls::First => d == 0,
        Walls::Last => d == D - 1,
    };
    let boundary = std::array::from_fn(|d| match (bounded(d), d) {
        (false, _) => Boundary::Periodic,
        (true, 0) => Boundary::Bounded {
            lower: Side::NoSlip,
            upper: Side::Outflow,
        },
        (true, _) => Boundary::walls(Side::FreeSlip),
    });
    let (n, h, origin) = match D {
        2 => ([12, 14, 0], 1.0 / 16.0, [0.25, -0.5, 0.0]),
        _ => ([8, 9, 10], 1.0 / 8.0, [0.375, -0.25, 0.5]),
    };
    let grid = Grid::new(
        std::array::from_fn(|d| n[d]),
        h,
        std::array::from_fn(|d| origin[d]),
        boundary,
    )
    .unwrap();
    // The field constructors give the bounded layout: n + 1 normal faces on a bounded axis.
    let u = FaceVector::zeros(&grid);
    for d in 0..D {
        let mut want = grid.n();
        want[d] += usize::from(bounded(d));
        assert_eq!(grid.face_shape(d), want);
        assert_eq!(u.component(d).shape(), want);
    }
    grid
}

fn bounded<const D: usize>(grid: &Grid<D>, e: usize) -> bool {
    !grid.boundary(e).is_periodic()
}

/// The position with grid coordinate `g` (from the origin) along every axis.
fn at<const D: usize>(grid: &Grid<D>, g: [f64; D]) -> [f64; D] {
    std::array::from_fn(|e| grid.origin()[e] + g[e] * grid.h())
}

/// Maps fractions in `[0, 1]` to positions keeping the clearance of `kind` on bounded axes
/// (`0` and `1` exactly at the limits) and to `[-1/2, 3/2]` of the domain on periodic ones.
fn allowed<const D: usize>(grid: &Grid<D>, kind: KernelKind, t: &[[f64; D]]) -> Vec<[f64; D]> {
    let (n, c) = (grid.n(), kind.clearance());
    t.iter()
        .map(|f| {
            let g = std::array::from_fn(|e| match bounded(grid, e) {
                true => c + f[e] * (n[e] as f64 - 2.0 * c),
                false => (2.0 * f[e] - 0.5) * n[e] as f64,
            });
            at(grid, g)
        })
        .collect()
}

/// Fractions for [`allowed`]: mostly uniform, often exactly at a limit or the middle.
fn fraction() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => 0.0..=1.0f64,
        1 => prop::sample::select(vec![0.0, 1.0, 0.5]),
    ]
}

/// Up to `max` fraction tuples with values in `[-1, 1]` per component.
fn points_and_values<const D: usize>(
    max: usize,
) -> impl Strategy<Value = Vec<([f64; D], [f64; D])>> {
    prop::collection::vec(
        (
            prop::array::uniform::<_, D>(fraction()),
            prop::array::uniform::<_, D>(-1.0..1.0f64),
        ),
        1..=max,
    )
}

fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "proptest-regressions/bounded.txt",
        ))),
        ..ProptestConfig::default()
    }
}

/// Brute-force control: `delta_h(y - X) h^D` from the definition, summed over periodic images
/// along periodic axes only (nothing wraps or is mirrored along a bounded axis).
fn control_weight<const D: usize>(
    kind: KernelKind,
    grid: &Grid<D>,
    y: [f64; D],
    x: [f64; D],
) -> f64 {
    let (h, l) = (grid.h(), grid.lengths());
    (0..D)
        .map(|e| match bounded(grid, e) {
            true => kind.phi((y[e] - x[e]) / h),
            false => (-3i32..=3)
                .map(|m| kind.phi((y[e] - x[e] - m as f64 * l[e]) / h))
                .sum::<f64>(),
        })
        .product()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// `S F` and `J u` against the control; the faces on the walls receive nothing.
fn matches_control<const D: usize>(
    kind: KernelKind,
    grid: &Grid<D>,
    x: &[[f64; D]],
    v: &[[f64; D]],
    seed: u64,
) {
    let dv = grid.cell_volume();
    let mut f = FaceVector::zeros(grid);
    spread_vector(kind, grid, x, v, &mut f);
    let u = random_face_vector(grid, seed);
    let mut ju = vec![[0.0; D]; x.len()];
    interpolate_vector(kind, grid, &u, x, &mut ju);
    let mut want_ju = vec![[0.0; D]; x.len()];
    for d in 0..D {
        let shape = grid.face_shape(d);
        for (i, y) in points_of(grid, Location::Face(d)) {
            let mut want = 0.0;
            for (k, xk) in x.iter().enumerate() {
                let w = control_weight(kind, grid, y, *xk);
                want += v[k][d] * w / dv;
                want_ju[k][d] += u.component(d).as_slice()[i] * w;
            }
            let got = f.component(d).as_slice()[i];
            assert!(
                (got - want).abs() < 1e-12 * (1.0 + want.abs()),
                "{kind} D={D}: (S F)_{d}[{i}] = {got}, control {want}"
            );
            let idx = ib_grid::multi_index(shape, i);
            if bounded(grid, d) && (idx[d] == 0 || idx[d] == shape[d] - 1) {
                assert_eq!(got, 0.0, "{kind} D={D}: wall face {idx:?} of component {d}");
            }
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
fn adjoint<const D: usize>(
    kind: KernelKind,
    grid: &Grid<D>,
    x: &[[f64; D]],
    v: &[[f64; D]],
    seed: u64,
) {
    let dv = grid.cell_volume();
    let scale = 1e-13 * l1(v);
    let mut f = FaceVector::zeros(grid);
    spread_vector(kind, grid, x, v, &mut f);
    let u = random_face_vector(grid, seed);
    let mut ju = vec![[0.0; D]; x.len()];
    interpolate_vector(kind, grid, &u, x, &mut ju);
    let lhs = f.dot(&u, dv);
    let rhs: f64 = v.iter().zip(&ju).map(|(a, b)| dot(a, b)).sum();
    assert!(
        (lhs - rhs).abs() <= scale,
        "{kind} D={D}: <SF,u> = {lhs}, <F,Ju> = {rhs}"
    );

    let m: Vec<f64> = v.iter().map(|a| a[0]).collect();
    let mut out = vec![0.0; x.len()];
    let mut rho = CellField::zeros(grid);
    spread_cell(kind, grid, x, &m, &mut rho);
    let c = random_cell(grid, seed ^ 1);
    interpolate_cell(kind, grid, &c, x, &mut out);
    let (lhs, rhs) = (dot(rho.as_slice(), c.as_slice()) * dv, dot(&m, &out));
    assert!(
        (lhs - rhs).abs() <= scale,
        "{kind} D={D} cell: {lhs} vs {rhs}"
    );

    for axis in 0..D {
        let mut g = FaceField::zeros(grid, axis);
        spread_face(kind, grid, x, &m, &mut g);
        let w = random_face(grid, axis, seed ^ (2 + axis as u64));
        interpolate_face(kind, grid, &w, x, &mut out);
        let (lhs, rhs) = (dot(g.as_slice(), w.as_slice()) * dv, dot(&m, &out));
        assert!(
            (lhs - rhs).abs() <= scale,
            "{kind} D={D} face {axis}: {lhs} vs {rhs}"
        );
    }
}

/// Total force and mass, and (kernels with `M1 = 0`) the first moment
/// `sum_faces y_e (S F)_d h^D = sum_k X_k[e] F_k[d]`, with `y_e` the periodic image nearest
/// each point along periodic axes and the plain position along bounded ones.
fn conserves_moments<const D: usize>(
    kind: KernelKind,
    grid: &Grid<D>,
    x: &[[f64; D]],
    v: &[[f64; D]],
) {
    let dv = grid.cell_volume();
    let tol = 1e-13 * (1.0 + l1(v));
    let mut f = FaceVector::zeros(grid);
    spread_vector(kind, grid, x, v, &mut f);
    for d in 0..D {
        let (total, want) = (
            f.component(d).sum() * dv,
            v.iter().map(|a| a[d]).sum::<f64>(),
        );
        assert!(
            (total - want).abs() < tol,
            "{kind} D={D}: force {d}: {total} vs {want}"
        );
    }
    let m: Vec<f64> = v.iter().map(|a| a[0].abs()).collect();
    let mut rho = CellField::zeros(grid);
    spread_cell(kind, grid, x, &m, &mut rho);
    let want: f64 = m.iter().sum();
    assert!((rho.sum() * dv - want).abs() < tol, "{kind} D={D}: mass");
    if !kind.first_moment_vanishes() {
        return;
    }
    let (mut got, mut want) = ([[0.0; D]; D], [[0.0; D]; D]);
    for (xk, vk) in x.iter().zip(v) {
        f.fill(0.0);
        spread_vector(kind, grid, &[*xk], &[*vk], &mut f);
        for d in 0..D {
            for (i, y) in points_of(grid, Location::Face(d)) {
                let fd = f.component(d).as_slice()[i] * dv;
                for e in 0..D {
                    let ye = match bounded(grid, e) {
                        true => y[e],
                        false => nearest_image(grid, e, y[e], xk[e]),
                    };
                    got[e][d] += ye * fd;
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
}

/// Runs `check` for every kernel and every wall layout on the points `t` (as fractions).
fn for_cases<const D: usize>(
    t: &[([f64; D], [f64; D])],
    check: impl Fn(KernelKind, &Grid<D>, &[[f64; D]], &[[f64; D]]),
) {
    let (f, v): (Vec<_>, Vec<_>) = t.iter().copied().unzip();
    for walls in WALLS {
        let grid = grid::<D>(walls);
        for kind in KernelKind::ALL {
            check(kind, &grid, &allowed(&grid, kind, &f), &v);
        }
    }
}

/// A point exactly at each clearance limit works (nothing on the wall faces, force conserved);
/// `1e-9 h` closer it is refused with the right fields, and spreading it panics.
fn limits<const D: usize>() {
    for walls in WALLS {
        let grid = grid::<D>(walls);
        let n = grid.n();
        for kind in KernelKind::ALL {
            let c = kind.clearance();
            for e in (0..D).filter(|&e| bounded(&grid, e)) {
                for (lim, inward) in [(c, 1.0), (n[e] as f64 - c, -1.0)] {
                    let mid: [f64; D] = std::array::from_fn(|d| 0.5 * n[d] as f64);
                    let mut g = mid;
                    g[e] = lim;
                    let x = [at(&grid, mid), at(&grid, g)];
                    let v = [[0.5; D], std::array::from_fn(|d| 1.0 - d as f64)];
                    assert_eq!(check_clearance(kind, &grid, &x), Ok(()), "{kind} {g:?}");
                    matches_control(kind, &grid, &x, &v, 7);
                    conserves_moments(kind, &grid, &x, &v);
                    adjoint(kind, &grid, &x, &v, 11);

                    g[e] = lim - inward * 1e-9;
                    let x = [at(&grid, mid), at(&grid, g)];
                    let err = check_clearance(kind, &grid, &x).unwrap_err();
                    check_error(kind, &grid, &err, 1, e, x[1][e]);
                    let DeltaError::TooCloseToBoundary { distance, .. } = err else {
                        unreachable!()
                    };
                    assert!((distance - (c - 1e-9) * grid.h()).abs() < 1e-14 * grid.h());
                    let msg = panic_message(|| {
                        let mut f = FaceVector::zeros(&grid);
                        spread_vector(kind, &grid, &x, &v, &mut f);
                    });
                    assert!(msg.contains("check_clearance") && msg.contains(&err.to_string()));
                }
            }
        }
    }
}

/// On a mixed grid (periodic x, bounded otherwise) a structure straddling the periodic end
/// spreads the same field, shifted by a whole number of cells, as one in the middle.
fn straddling_the_periodic_end<const D: usize>() {
    let grid = grid::<D>(Walls::Last);
    let boundary: [Boundary; D] = std::array::from_fn(|d| match d {
        0 => Boundary::Periodic,
        _ => grid.boundary(D - 1),
    });
    let grid = Grid::new(grid.n(), grid.h(), grid.origin(), boundary).unwrap();
    let (n, h) = (grid.n(), grid.h());
    let ring = |centre: [f64; D]| -> (Vec<[f64; D]>, Vec<[f64; D]>) {
        (0..24)
            .map(|k| {
                let t = std::f64::consts::TAU * k as f64 / 24.0;
                let dir: [f64; D] = std::array::from_fn(|d| match d {
                    0 => t.cos(),
                    1 => t.sin(),
                    _ => 0.3 * (2.0 * t).sin(),
                });
                let x = std::array::from_fn(|d| centre[d] + 1.25 * h * dir[d]);
                (x, std::array::from_fn(|d| dir[d] + 0.1 * d as f64))
            })
            .unzip()
    };
    let mid: [f64; D] = at(&grid, std::array::from_fn(|d| 0.5 * n[d] as f64));
    let shift = n[0] / 2; // cells from the middle to the periodic end
    let mut end = mid;
    end[0] -= shift as f64 * h;
    for kind in KernelKind::ALL {
        let fields = [mid, end].map(|c| {
            let (x, v) = ring(c);
            check_clearance(kind, &grid, &x).unwrap();
            let mut f = FaceVector::zeros(&grid);
            spread_vector(kind, &grid, &x, &v, &mut f);
            (f, v)
        });
        let dv = grid.cell_volume();
        for d in 0..D {
            let want: f64 = fields[0].1.iter().map(|a| a[d]).sum();
            for (f, _) in &fields {
                assert!(
                    (f.component(d).sum() * dv - want).abs() < 1e-13,
                    "{kind} {d}"
                );
            }
            let (a, b) = (fields[0].0.component(d), fields[1].0.component(d));
            for (i, _) in points_of(&grid, Location::Face(d)) {
                let mut idx = ib_grid::multi_index(a.shape(), i);
                let va = a.as_slice()[i];
                idx[0] = (idx[0] + n[0] - shift) % n[0];
                let vb = b.get(idx);
                assert!(
                    (va - vb).abs() < 1e-12 / dv,
                    "{kind} {d} {idx:?}: {va} vs {vb}"
                );
            }
        }
    }
}

/// A bounded axis of exactly `W` cells admits one coordinate, the middle; one cell fewer is
/// refused by `check_support`.
fn narrowest_bounded_axes<const D: usize>() {
    for kind in KernelKind::ALL {
        let w = kind.width();
        let walls = [Boundary::walls(Side::NoSlip); D];
        let grid = Grid::<D>::new([w; D], 0.25, [0.5; D], walls).unwrap();
        assert_eq!(check_support(kind, &grid), Ok(()));
        let x = [at(&grid, [0.5 * w as f64; D])];
        let v = [std::array::from_fn(|d| 1.0 + d as f64)];
        assert_eq!(check_clearance(kind, &grid, &x), Ok(()));
        matches_control(kind, &grid, &x, &v, 5);
        conserves_moments(kind, &grid, &x, &v);
        adjoint(kind, &grid, &x, &v, 9);
        let mut n = [w; D];
        n[D - 1] = w - 1;
        let narrow = Grid::<D>::new(n, 0.25, [0.5; D], walls).unwrap();
        assert_eq!(
            check_support(kind, &narrow),
            Err(DeltaError::TooFewCells {
                kernel: kind,
                axis: D - 1,
                cells: w - 1,
                width: w
            })
        );
    }
}

macro_rules! bounded_properties {
    ($name:ident, $D:literal) => {
        mod $name {
            use super::*;

            proptest! {
                #![proptest_config(config(12))]

                #[test]
                fn spread_and_interpolate_match_the_control(
                    t in points_and_values::<$D>(3), seed in any::<u64>()
                ) {
                    for_cases(&t, |kind, grid, x, v| matches_control(kind, grid, x, v, seed));
                }

                #[test]
                fn spread_is_the_adjoint_of_interpolate(
                    t in points_and_values::<$D>(10), seed in any::<u64>()
                ) {
                    for_cases(&t, |kind, grid, x, v| adjoint(kind, grid, x, v, seed));
                }

                #[test]
                fn spreading_conserves_force_and_first_moment(t in points_and_values::<$D>(4)) {
                    for_cases(&t, conserves_moments);
                }

                #[test]
                fn check_clearance_classifies_any_point(
                    t in prop::collection::vec(
                        (prop::array::uniform::<_, $D>(spec()),
                         prop::array::uniform::<_, $D>(-1.0..1.0f64)),
                        1..=4,
                    ),
                    seed in any::<u64>(),
                ) {
                    for walls in WALLS {
                        let grid = grid::<$D>(walls);
                        for kind in KernelKind::ALL {
                            clearance_agrees(kind, &grid, &t, seed);
                        }
                    }
                }
            }

            #[test]
            fn points_at_the_clearance_limit() {
                limits::<$D>();
            }

            #[test]
            fn every_call_panics_exactly_on_refused_points() {
                every_call_panics_iff_refused::<$D>();
            }

            #[test]
            fn a_structure_straddling_the_periodic_end() {
                straddling_the_periodic_end::<$D>();
            }

            #[test]
            fn non_finite_points() {
                non_finite_points_are_reported::<$D>();
            }

            #[test]
            fn the_narrowest_bounded_axes() {
                narrowest_bounded_axes::<$D>();
            }
        }
    };
}

bounded_properties!(d2, 2);
bounded_properties!(d3, 3);

#[test]
#[should_panic(expected = "check_clearance")]
fn spreading_a_point_outside_a_bounded_axis_panics() {
    let grid = grid::<2>(Walls::Last);
    let mut f = FaceVector::zeros(&grid);
    spread_vector(
        KernelKind::Ib4,
        &grid,
        &[[0.5, -0.6]],
        &[[1.0, 0.0]],
        &mut f,
    );
}

#[test]
#[should_panic(expected = "non-finite coordinate NaN along grid axis 2")]
fn interpolating_at_nan_on_a_bounded_axis_panics() {
    let grid = grid::<3>(Walls::Last);
    let c = CellField::zeros(&grid);
    interpolate_cell(
        KernelKind::Ib6,
        &grid,
        &c,
        &[[0.9, 0.3, f64::NAN]],
        &mut [0.0],
    );
}
