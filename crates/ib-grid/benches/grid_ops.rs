//! Benchmarks of the grid operators: divergence and skew-symmetric advection at 512^2 and 128^3,
//! and the advection forms side by side (skew-symmetric, Upwind3, Upwind3Limited) at 512^2 and
//! 64^3, single thread.
#![allow(missing_docs)]
use criterion::{Criterion, criterion_group, criterion_main};
use ib_grid::ops::{AdvectionForm, advection, divergence};
use ib_grid::{CellField, FaceVector, Grid};
use std::hint::black_box;

fn field<const D: usize>(g: &Grid<D>) -> FaceVector<D> {
    FaceVector::from_fn(g, |x| {
        std::array::from_fn(|d| (x[d] + 0.3 * d as f64).sin())
    })
}

fn bench_dim<const D: usize>(c: &mut Criterion, n: usize) {
    let g = Grid::<D>::periodic([n; D], 1.0 / n as f64, [0.0; D]).unwrap();
    let u = field(&g);
    let mut du = CellField::zeros(&g);
    let mut nu = FaceVector::zeros(&g);
    let size = format!("{n}^{D}");
    c.bench_function(&format!("divergence {size}"), |b| {
        b.iter(|| divergence(&g, black_box(&u), &mut du))
    });
    c.bench_function(&format!("advection skew {size}"), |b| {
        b.iter(|| advection(&g, black_box(&u), AdvectionForm::SkewSymmetric, &mut nu))
    });
}

fn bench_forms<const D: usize>(c: &mut Criterion, n: usize) {
    let g = Grid::<D>::periodic([n; D], 1.0 / n as f64, [0.0; D]).unwrap();
    let u = field(&g);
    let mut nu = FaceVector::zeros(&g);
    let forms = [
        ("skew", AdvectionForm::SkewSymmetric),
        ("upwind3", AdvectionForm::Upwind3),
        ("upwind3 limited", AdvectionForm::Upwind3Limited),
    ];
    for (name, form) in forms {
        c.bench_function(&format!("advection form {name} {n}^{D}"), |b| {
            b.iter(|| advection(&g, black_box(&u), form, &mut nu))
        });
    }
}

fn bench(c: &mut Criterion) {
    bench_dim::<2>(c, 512);
    bench_dim::<3>(c, 128);
    bench_forms::<2>(c, 512);
    bench_forms::<3>(c, 64);
}

criterion_group!(benches, bench);
criterion_main!(benches);
