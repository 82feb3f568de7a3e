//! `check_support`, grids narrower than the kernel, and the programmer-error panics.

use ib_delta::{
    DeltaError, KernelKind, check_support, interpolate_cell, interpolate_vector, spread_face,
    spread_vector,
};
use ib_grid::{CellField, FaceField, FaceVector, Grid};

#[test]
fn check_support_names_the_narrow_axis() {
    let grid = Grid::<3>::periodic([8, 5, 3], 0.1, [0.0; 3]).unwrap();
    assert_eq!(
        check_support(KernelKind::Ib4, &grid).unwrap_err(),
        DeltaError::TooFewCells {
            kernel: KernelKind::Ib4,
            axis: 2,
            cells: 3,
            width: 4
        }
    );
    let err = check_support(KernelKind::Ib6, &grid).unwrap_err();
    assert_eq!(
        err,
        DeltaError::TooFewCells {
            kernel: KernelKind::Ib6,
            axis: 1,
            cells: 5,
            width: 6
        }
    );
    let msg = err.to_string();
    assert!(
        msg.contains("axis 1") && msg.contains("5 cells") && msg.contains("6-point"),
        "{msg}"
    );
    assert!(check_support(KernelKind::Ib3, &grid).is_ok());
    assert!(check_support(KernelKind::BSpline3, &grid).is_ok());
    for kind in KernelKind::ALL {
        let ok = Grid::<2>::periodic([kind.width(), kind.width()], 1.0, [0.0; 2]).unwrap();
        assert!(check_support(kind, &ok).is_ok(), "{kind}");
    }
}

/// On an axis narrower than the stencil the periodic sum is still exact: force is conserved
/// and spreading stays the adjoint of interpolation.
#[test]
fn narrow_axes_still_give_the_periodic_sum() {
    let grid = Grid::<2>::periodic([4, 5], 0.25, [0.0, 0.0]).unwrap();
    let kind = KernelKind::Ib6;
    assert!(check_support(kind, &grid).is_err());
    let x = [[0.1, 0.9], [0.77, -0.3]];
    let v = [[1.0, -0.5], [0.25, 2.0]];
    let mut f = FaceVector::zeros(&grid);
    spread_vector(kind, &grid, &x, &v, &mut f);
    let dv = grid.cell_volume();
    assert!((f.component(0).sum() * dv - 1.25).abs() < 1e-14);
    assert!((f.component(1).sum() * dv - 1.5).abs() < 1e-14);
    let u = FaceVector::from_fn(&grid, |y| [y[0].sin() + y[1], (3.0 * y[0]).cos()]);
    let mut ju = [[0.0; 2]; 2];
    interpolate_vector(kind, &grid, &u, &x, &mut ju);
    let rhs: f64 = (0..2)
        .map(|k| v[k][0] * ju[k][0] + v[k][1] * ju[k][1])
        .sum();
    assert!((f.dot(&u, dv) - rhs).abs() < 1e-13);
}

#[test]
#[should_panic(expected = "2 points but 1 values")]
fn spreading_mismatched_lengths_panics() {
    let grid = Grid::<2>::periodic([8, 8], 0.1, [0.0; 2]).unwrap();
    let mut f = FaceVector::zeros(&grid);
    spread_vector(
        KernelKind::Ib4,
        &grid,
        &[[0.1, 0.2], [0.3, 0.4]],
        &[[1.0, 0.0]],
        &mut f,
    );
}

#[test]
#[should_panic(expected = "1 points but 2 outputs")]
fn interpolating_into_a_wrong_length_panics() {
    let grid = Grid::<2>::periodic([8, 8], 0.1, [0.0; 2]).unwrap();
    let c = CellField::zeros(&grid);
    let mut out = [0.0; 2];
    interpolate_cell(KernelKind::Ib4, &grid, &c, &[[0.1, 0.2]], &mut out);
}

#[test]
#[should_panic(expected = "not shaped for this grid")]
fn a_field_of_another_grid_panics() {
    let grid = Grid::<2>::periodic([8, 8], 0.1, [0.0; 2]).unwrap();
    let other = Grid::<2>::periodic([8, 9], 0.1, [0.0; 2]).unwrap();
    let mut g = FaceField::zeros(&other, 1);
    spread_face(KernelKind::Ib4, &grid, &[[0.1, 0.2]], &[1.0], &mut g);
}

#[test]
fn non_finite_positions_give_nan_not_a_panic() {
    let grid = Grid::<2>::periodic([8, 8], 0.1, [0.0; 2]).unwrap();
    let x = [
        [f64::NAN, 0.1],
        [f64::INFINITY, 0.2],
        [0.3, f64::NEG_INFINITY],
    ];
    for kind in KernelKind::ALL {
        let u = FaceVector::from_fn(&grid, |_| [1.0, 1.0]);
        let mut out = [[0.0; 2]; 3];
        interpolate_vector(kind, &grid, &u, &x, &mut out);
        assert!(
            out.iter().all(|o| o.iter().any(|v| v.is_nan())),
            "{kind}: {out:?}"
        );
        let mut f = FaceVector::zeros(&grid);
        spread_vector(kind, &grid, &x, &[[1.0, 1.0]; 3], &mut f);
        assert!(
            f.max_abs().is_nan() || f.component(0).sum().is_nan(),
            "{kind}"
        );
    }
}
