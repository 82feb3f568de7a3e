//! One fluid step of the same scene three ways: the periodic FFT solver (uniform density), the
//! multigrid projection solver at uniform density, and the multigrid solver with a density
//! ratio of 1000 (a heavy disk or ball of radius L/5 in the middle of the box; with the
//! default (rediscretized) coarse operators, and with Galerkin and rediscretized ones set
//! explicitly), single
//! thread.
//! Skew-symmetric advection with history and an Eulerian force, 2D 512^2 and 3D 64^3.
#![allow(missing_docs)]
use criterion::{Criterion, criterion_group, criterion_main};
use ib_grid::{FaceVector, Grid};
use ib_ns::multigrid::Coarsening;
use ib_ns::{
    Advection, FluidParams, FluidSolver, FluidState, Forcing, MultigridSolver, PeriodicFftSolver,
};
use std::f64::consts::PI;

fn bench_dim<const D: usize>(c: &mut Criterion, n: usize) {
    let len = 2.0 * PI;
    let g = Grid::<D>::periodic([n; D], len / n as f64, [0.0; D]).unwrap();
    let params = FluidParams {
        rho: 1.0,
        mu: 0.01,
        advection: Advection::SkewSymmetric,
        drag: 0.0,
    };
    let u0 = FaceVector::from_fn(&g, |x| {
        std::array::from_fn(|d| (x[(d + 1) % D]).sin() * 0.5)
    });
    let f = FaceVector::from_fn(&g, |x| {
        std::array::from_fn(|d| (x[d] + x[(d + 1) % D]).cos())
    });
    let rho = FaceVector::from_fn(&g, |x| {
        let r2: f64 = x.iter().map(|v| (v - 0.5 * len).powi(2)).sum();
        [if r2.sqrt() < 0.2 * len { 1000.0 } else { 1.0 }; D]
    });
    let dt = 0.1 * g.h();
    let mut galerkin = MultigridSolver::new(&g, params).unwrap();
    galerkin
        .set_pressure_coarsening(Coarsening::Galerkin)
        .unwrap();
    let mut solvers: Vec<(&str, Box<dyn FluidSolver<D>>, bool)> = vec![
        (
            "fft",
            Box::new(PeriodicFftSolver::new(&g, params).unwrap()),
            false,
        ),
        (
            "multigrid uniform",
            Box::new(MultigridSolver::new(&g, params).unwrap()),
            false,
        ),
        (
            "multigrid ratio 1000",
            Box::new(MultigridSolver::new(&g, params).unwrap()),
            true,
        ),
        ("multigrid ratio 1000 galerkin", Box::new(galerkin), true),
    ];
    for (name, solver, variable) in &mut solvers {
        let forcing = Forcing {
            force: Some(&f),
            density: variable.then_some(&rho),
            ..Forcing::none()
        };
        let mut state = FluidState::from_velocity(&g, u0.clone());
        solver.step(&mut state, &forcing, dt).unwrap();
        c.bench_function(&format!("step {name} {n}^{D}"), |b| {
            b.iter(|| solver.step(&mut state, &forcing, dt).unwrap())
        });
    }
}

fn bench(c: &mut Criterion) {
    bench_dim::<2>(c, 512);
    bench_dim::<3>(c, 64);
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(benches);
