//! Hostile points for spreading and interpolation: random grids (periodic and bounded axes,
//! random sizes, spacings and origins) and points anywhere, including NaN, infinities, huge
//! coordinates and points exactly at or beyond the clearance limit. `check_clearance` is the
//! gate: when it accepts a point set, spreading and interpolation run without panicking and
//! give finite values; when it refuses, the error names the point, the axis and the
//! coordinate. Far outside a periodic box a point spreads like its periodic image.
//!
//! `CASES` proptest cases with a fixed seed (or `PROPTEST_CASES`).

use ib_delta::{
    DeltaError, KernelKind, check_clearance, check_support, interpolate_cell, interpolate_vector,
    spread_cell, spread_vector,
};
use ib_grid::{Boundary, CellField, FaceVector, Grid, Side};
use proptest::prelude::*;

#[path = "../../../tests/support/proptest_config.rs"]
mod proptest_config;

/// Cases per proptest.
const CASES: u32 = 3000;

fn config() -> ProptestConfig {
    proptest_config::config(CASES, 0xde_17a)
}

/// A grid coordinate (in cells from the origin) that is often hostile.
fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(1e300),
        1 => Just(-1e300),
        1 => Just(1e17),
        1 => -1e6..1e6f64,
        2 => -3.0..3.0f64,
        2 => -3.0..3.0f64,
        8 => -2.0..20.0f64,
        // Exactly at the clearance limits of the kernels (1.5, 2, 2.5, 3 cells), from both ends.
        2 => prop::sample::select(vec![1.5, 2.0, 2.5, 3.0]),
    ]
}

fn boundary() -> impl Strategy<Value = Boundary> {
    prop_oneof![
        Just(Boundary::Periodic),
        Just(Boundary::Bounded {
            lower: Side::NoSlip,
            upper: Side::NoSlip
        }),
        Just(Boundary::Bounded {
            lower: Side::Inflow,
            upper: Side::Outflow
        }),
        Just(Boundary::Bounded {
            lower: Side::FreeSlip,
            upper: Side::Outflow
        }),
    ]
}

fn run<const D: usize>(
    kernel: KernelKind,
    n: [usize; D],
    h: f64,
    origin: [f64; D],
    boundary: [Boundary; D],
    g: Vec<[f64; D]>,
    from_upper: Vec<[bool; D]>,
) {
    let Ok(grid) = Grid::new(n, h, origin, boundary) else {
        return;
    };
    if check_support(kernel, &grid).is_err() {
        return;
    }
    // Grid coordinates -> positions; a coordinate may count from the upper end.
    let x: Vec<[f64; D]> = g
        .iter()
        .zip(&from_upper)
        .map(|(g, up)| {
            std::array::from_fn(|d| {
                let c = if up[d] { n[d] as f64 - g[d] } else { g[d] };
                origin[d] + c * h
            })
        })
        .collect();
    let values: Vec<[f64; D]> = (0..x.len()).map(|k| [1.0 + k as f64; D]).collect();
    match check_clearance(kernel, &grid, &x) {
        Ok(()) => {
            let mut f = FaceVector::zeros(&grid);
            spread_vector(kernel, &grid, &x, &values, &mut f);
            let mut u = vec![[0.0; D]; x.len()];
            interpolate_vector(kernel, &grid, &f, &x, &mut u);
            let mut c = CellField::zeros(&grid);
            let s: Vec<f64> = values.iter().map(|v| v[0]).collect();
            spread_cell(kernel, &grid, &x, &s, &mut c);
            let mut out = vec![0.0; x.len()];
            interpolate_cell(kernel, &grid, &c, &x, &mut out);
            assert!(u.iter().flatten().chain(&out).all(|v| v.is_finite()));
            // Spreading conserves the total (sum of density h^D = sum of values).
            let total: f64 = c.as_slice().iter().sum::<f64>() * grid.cell_volume();
            let want: f64 = s.iter().sum();
            assert!(
                (total - want).abs() <= 1e-9 * want.abs().max(1.0),
                "{total} vs {want}"
            );
        }
        Err(e) => {
            let text = e.to_string();
            match e {
                DeltaError::NonFinitePosition { point, .. }
                | DeltaError::TooCloseToBoundary { point, .. }
                | DeltaError::FarOutsidePeriodicBox { point, .. } => {
                    assert!(point < x.len());
                    assert!(text.contains(&format!("point {point}")), "{text}");
                }
                other => panic!("unexpected error {other}"),
            }
        }
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn any_points_on_any_2d_grid_give_errors_or_finite_values(
        kernel in prop::sample::select(KernelKind::ALL.to_vec()),
        n in prop::array::uniform2(1..24usize),
        h in prop_oneof![Just(1.0), Just(0.1), Just(1e-3), 1e-6..10.0f64],
        origin in prop::array::uniform2(-100.0..100.0f64),
        boundary in prop::array::uniform2(boundary()),
        g in prop::collection::vec(prop::array::uniform2(coordinate()), 1..6),
        up in prop::collection::vec(prop::array::uniform2(any::<bool>()), 6),
    ) {
        run(kernel, n, h, origin, boundary, g, up);
    }

    #[test]
    fn any_points_on_any_3d_grid_give_errors_or_finite_values(
        kernel in prop::sample::select(KernelKind::ALL.to_vec()),
        n in prop::array::uniform3(1..12usize),
        h in prop_oneof![Just(1.0), 1e-6..10.0f64],
        origin in prop::array::uniform3(-100.0..100.0f64),
        boundary in prop::array::uniform3(boundary()),
        g in prop::collection::vec(prop::array::uniform3(coordinate()), 1..4),
        up in prop::collection::vec(prop::array::uniform3(any::<bool>()), 4),
    ) {
        run(kernel, n, h, origin, boundary, g, up);
    }
}

#[test]
fn a_point_far_outside_a_periodic_box_spreads_like_its_image() {
    let grid = Grid::new([16, 16], 0.0625, [0.0, 0.0], [Boundary::Periodic; 2]).unwrap();
    for kernel in KernelKind::ALL {
        let mut near = FaceVector::zeros(&grid);
        let mut far = FaceVector::zeros(&grid);
        spread_vector(kernel, &grid, &[[0.3, 0.7]], &[[1.0, 2.0]], &mut near);
        spread_vector(
            kernel,
            &grid,
            &[[0.3 - 64.0, 0.7 + 128.0]],
            &[[1.0, 2.0]],
            &mut far,
        );
        for d in 0..2 {
            for (a, b) in near
                .component(d)
                .as_slice()
                .iter()
                .zip(far.component(d).as_slice())
            {
                assert!((a - b).abs() < 1e-9, "{kernel:?}: {a} vs {b}");
            }
        }
    }
}
