//! The operators that run on the rayon pool give the same bits in pools of 1, 2 and 3 threads,
//! on grids large enough to be split (more than two blocks of rows) and on odd shapes.

use ib_grid::ops::{AdvectionForm, advection, divergence, laplacian_face, laplacian_face_row};
use ib_grid::{CellField, FaceVector, Grid};

fn bits(xs: &[f64]) -> Vec<u64> {
    xs.iter().map(|x| x.to_bits()).collect()
}

/// Every output of the parallel operators on `grid`, as bits.
fn outputs<const D: usize>(grid: &Grid<D>) -> Vec<Vec<u64>> {
    let u = FaceVector::from_fn(grid, |x| {
        std::array::from_fn(|d| (3.0 * x[d] + 1.7 * x[(d + 1) % D]).sin() + 0.1 * d as f64)
    });
    let mut out = Vec::new();
    let forms = [
        AdvectionForm::SkewSymmetric,
        AdvectionForm::Conservative,
        AdvectionForm::Advective,
        AdvectionForm::Upwind3,
        AdvectionForm::Upwind3Limited,
    ];
    for form in forms {
        let mut n = FaceVector::zeros(grid);
        advection(grid, &u, form, &mut n);
        out.extend(n.components().iter().map(|c| bits(c.as_slice())));
    }
    let mut div = CellField::zeros(grid);
    divergence(grid, &u, &mut div);
    out.push(bits(div.as_slice()));
    let mut lap = FaceVector::zeros(grid);
    for d in 0..D {
        laplacian_face(grid, u.component(d), lap.component_mut(d));
    }
    out.extend(lap.components().iter().map(|c| bits(c.as_slice())));
    // The row-by-row Laplacian is the same as the whole-field one.
    let c = u.component(0);
    let n = grid.n()[D - 1];
    let mut row = vec![0.0; n];
    for (r, whole) in lap.component(0).as_slice().chunks_exact(n).enumerate() {
        laplacian_face_row(grid, c, r, &mut row);
        assert_eq!(bits(&row), bits(whole), "row {r}");
    }
    out
}

fn in_pool<R: Send>(threads: usize, f: impl FnOnce() -> R + Send) -> R {
    ib_grid::par::in_pool(threads, f).expect("a rayon pool")
}

#[test]
fn operators_do_not_depend_on_the_thread_count() {
    let g2 = Grid::<2>::periodic([300, 257], 0.01, [0.0; 2]).unwrap();
    let g3 = Grid::<3>::periodic([34, 33, 31], 0.02, [0.0; 3]).unwrap();
    let one = (in_pool(1, || outputs(&g2)), in_pool(1, || outputs(&g3)));
    for t in [2, 3] {
        assert!(one.0 == in_pool(t, || outputs(&g2)), "2D, {t} threads");
        assert!(one.1 == in_pool(t, || outputs(&g3)), "3D, {t} threads");
    }
}
