//! One fluid step of the periodic FFT solver (with an Eulerian force and skew-symmetric
//! advection, Adams–Bashforth history present) at 2D 512^2 and 3D 128^3, single thread.
#![allow(missing_docs)]
use criterion::{Criterion, criterion_group, criterion_main};
use ib_grid::{FaceVector, Grid};
use ib_ns::{Advection, FluidParams, FluidSolver, FluidState, Forcing, PeriodicFftSolver};
use std::f64::consts::PI;

fn bench_dim<const D: usize>(c: &mut Criterion, n: usize) {
    let g = Grid::<D>::periodic([n; D], 2.0 * PI / n as f64, [0.0; D]).unwrap();
    let params = FluidParams {
        rho: 1.0,
        mu: 0.01,
        advection: Advection::SkewSymmetric,
        drag: 0.0,
    };
    let mut solver = PeriodicFftSolver::new(&g, params).unwrap();
    let u0 = FaceVector::from_fn(&g, |x| {
        std::array::from_fn(|d| (x[(d + 1) % D]).sin() * 0.5)
    });
    let f = FaceVector::from_fn(&g, |x| {
        std::array::from_fn(|d| (x[d] + x[(d + 1) % D]).cos())
    });
    let mut state = FluidState::from_velocity(&g, u0);
    let forcing = Forcing {
        force: Some(&f),
        ..Forcing::none()
    };
    let dt = 0.1 * g.h();
    solver.step(&mut state, &forcing, dt).unwrap();
    c.bench_function(&format!("fft step skew+force {n}^{D}"), |b| {
        b.iter(|| solver.step(&mut state, &forcing, dt).unwrap())
    });
}

fn bench(c: &mut Criterion) {
    bench_dim::<2>(c, 512);
    bench_dim::<3>(c, 128);
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(benches);
