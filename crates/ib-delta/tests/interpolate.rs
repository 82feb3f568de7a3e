//! Interpolation reproduces constants (every kernel) and linear fields (kernels with M1 = 0;
//! the cosine kernel misses by exactly `-h M1`), for D = 2 and D = 3.

mod common;

use common::*;
use ib_delta::{KernelKind, interpolate_cell, interpolate_face, interpolate_vector};
use ib_grid::{CellField, FaceField, FaceVector, Grid, Location};
use proptest::prelude::*;

/// A larger grid, so that a window of points far from the wrap fits every kernel.
fn wide_grid<const D: usize>() -> Grid<D> {
    Grid::periodic(
        std::array::from_fn(|d| [16, 18, 14][d]),
        0.05,
        std::array::from_fn(|d| [0.2, -0.1, 0.3][d]),
    )
    .unwrap()
}

/// Points (from domain fractions in [0, 1]) inside the window `[o + 3.5h, o + L - 3.5h]`,
/// where no six-point stencil of any location wraps.
fn window_points<const D: usize>(grid: &Grid<D>, t: &[([f64; D], [f64; D])]) -> Vec<[f64; D]> {
    let (o, l, h) = (grid.origin(), grid.lengths(), grid.h());
    t.iter()
        .map(|(f, _)| {
            std::array::from_fn(|e| {
                let s = f[e].rem_euclid(1.0);
                o[e] + 3.5 * h + s * (l[e] - 7.0 * h)
            })
        })
        .collect()
}

/// `-M1(c)`: the linear-interpolation defect of the kernel at grid coordinate `c`.
fn defect(kind: KernelKind, c: f64) -> f64 {
    let fl = c.floor() as i64;
    -(fl - 4..=fl + 4)
        .map(|j| (c - j as f64) * kind.phi(c - j as f64))
        .sum::<f64>()
}

fn constants_are_exact<const D: usize>(kind: KernelKind, x: &[[f64; D]], a: [f64; D]) {
    let grid = grid::<D>();
    let u = FaceVector::from_fn(&grid, |_| a);
    let mut out = vec![[0.0; D]; x.len()];
    interpolate_vector(kind, &grid, &u, x, &mut out);
    for o in &out {
        for d in 0..D {
            assert!(
                (o[d] - a[d]).abs() < 1e-14,
                "{kind} D={D}: {} vs {}",
                o[d],
                a[d]
            );
        }
    }
    let c = CellField::from_fn(&grid, |_| a[0]);
    let mut s = vec![0.0; x.len()];
    interpolate_cell(kind, &grid, &c, x, &mut s);
    assert!(
        s.iter().all(|v| (v - a[0]).abs() < 1e-14),
        "{kind} D={D} cell"
    );
    for axis in 0..D {
        let g = FaceField::from_fn(&grid, axis, |_| a[axis]);
        interpolate_face(kind, &grid, &g, x, &mut s);
        assert!(
            s.iter().all(|v| (v - a[axis]).abs() < 1e-14),
            "{kind} D={D} face"
        );
    }
}

/// `u_d(y) = a_d + sum_e b[d][e] (y_e - y0_e)`: exact for M1 = 0 kernels; otherwise the error
/// is `sum_e b[d][e] h (-M1(c_e))` with `c` the point's grid coordinate at the faces of `d`.
fn linear_fields<const D: usize>(kind: KernelKind, x: &[[f64; D]], b: [[f64; D]; D]) {
    let grid = wide_grid::<D>();
    let y0 = grid.origin();
    let a: [f64; D] = std::array::from_fn(|d| 0.5 - d as f64);
    let lin = |d: usize, y: [f64; D]| a[d] + (0..D).map(|e| b[d][e] * (y[e] - y0[e])).sum::<f64>();
    let u = FaceVector::from_fn(&grid, |y| std::array::from_fn(|d| lin(d, y)));
    let mut out = vec![[0.0; D]; x.len()];
    interpolate_vector(kind, &grid, &u, x, &mut out);
    for (xk, ok) in x.iter().zip(&out) {
        for d in 0..D {
            let c = grid.grid_coordinate(Location::Face(d), *xk);
            let err: f64 = if kind.first_moment_vanishes() {
                0.0
            } else {
                (0..D)
                    .map(|e| b[d][e] * grid.h() * defect(kind, c[e]))
                    .sum()
            };
            let want = lin(d, *xk) + err;
            assert!(
                (ok[d] - want).abs() < 1e-13,
                "{kind} D={D}: u_{d} = {}, want {want}",
                ok[d]
            );
        }
    }
    // Cell-centred linear fields too.
    let c = CellField::from_fn(&grid, |y| lin(0, y));
    let mut s = vec![0.0; x.len()];
    interpolate_cell(kind, &grid, &c, x, &mut s);
    for (xk, sk) in x.iter().zip(&s) {
        let cc = grid.grid_coordinate(Location::Cell, *xk);
        let err: f64 = if kind.first_moment_vanishes() {
            0.0
        } else {
            (0..D)
                .map(|e| b[0][e] * grid.h() * defect(kind, cc[e]))
                .sum()
        };
        assert!((sk - lin(0, *xk) - err).abs() < 1e-13, "{kind} D={D} cell");
    }
}

macro_rules! interpolation_properties {
    ($name:ident, $D:literal) => {
        mod $name {
            use super::*;

            proptest! {
                #![proptest_config(config(32))]

                #[test]
                fn constants_interpolate_exactly(
                    t in points_and_values::<$D>(8),
                    a in prop::array::uniform::<_, $D>(-2.0..2.0f64),
                ) {
                    let grid = grid::<$D>();
                    let x = positions(&grid, &t);
                    for kind in KernelKind::ALL {
                        constants_are_exact(kind, &x, a);
                    }
                }

                #[test]
                fn linear_fields_interpolate_exactly_when_m1_vanishes(
                    t in points_and_values::<$D>(8),
                    b in prop::array::uniform::<_, $D>(prop::array::uniform::<_, $D>(-2.0..2.0f64)),
                ) {
                    let x = window_points(&wide_grid::<$D>(), &t);
                    for kind in KernelKind::ALL {
                        linear_fields(kind, &x, b);
                    }
                }
            }
        }
    };
}

interpolation_properties!(d2, 2);
interpolation_properties!(d3, 3);

/// The cosine kernel's defect is really there (the property above is not vacuous for it).
#[test]
fn cosine_kernel_misses_linear_fields() {
    let grid = wide_grid::<2>();
    let u = FaceVector::from_fn(&grid, |y| [y[0], 0.0]);
    let x = [[grid.origin()[0] + 8.2129 * grid.h(), 0.4]];
    let mut out = [[0.0; 2]];
    interpolate_vector(KernelKind::Cosine4, &grid, &u, &x, &mut out);
    let err = out[0][0] - x[0][0];
    assert!(err.abs() > 0.02 * grid.h(), "error {err}");
    interpolate_vector(KernelKind::Ib4, &grid, &u, &x, &mut out);
    assert!((out[0][0] - x[0][0]).abs() < 1e-14);
}
