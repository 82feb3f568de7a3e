//! One multigrid projection step of the soap-film channel: a 128 x 256 grid (h = 0.066) with
//! no-slip walls in x, inflow at the top and outflow at the bottom of y, rho = 3e-4,
//! mu = 1.2e-3, dt = 4e-6 (cgs units), skew-symmetric advection, single thread. Uniform density
//! (the penalty-mass case) and with a thin vertical line of heavy fluid (density up to 50 rho
//! over a Gaussian of width 1.5 h, the spread-mass case).
#![allow(missing_docs)]
use criterion::{Criterion, criterion_group, criterion_main};
use ib_grid::{Boundary, FaceVector, Grid, Side};
use ib_ns::{
    Advection, BoundaryVelocity, FluidParams, FluidSolver, FluidState, Forcing, MultigridSolver,
};

fn bench(c: &mut Criterion) {
    let (nx, ny, h) = (128, 256, 0.066);
    let g = Grid::new(
        [nx, ny],
        h,
        [0.0, 0.0],
        [
            Boundary::walls(Side::NoSlip),
            Boundary::Bounded {
                lower: Side::Outflow,
                upper: Side::Inflow,
            },
        ],
    )
    .unwrap();
    let params = FluidParams {
        rho: 3e-4,
        mu: 1.2e-3,
        advection: Advection::SkewSymmetric,
        drag: 0.0,
    };
    let speed = 150.0;
    let mut inflow = BoundaryVelocity::zeros(&g);
    inflow.set_fn(&g, 1, true, |_| -speed);
    let (lx, ly) = (nx as f64 * h, ny as f64 * h);
    let rho = FaceVector::from_fn(&g, |x| {
        let dx = (x[0] - 0.5 * lx) / (1.5 * h);
        let on = x[1] > 0.4 * ly && x[1] < 0.7 * ly;
        [params.rho * (1.0 + if on { 49.0 * (-dx * dx).exp() } else { 0.0 }); 2]
    });
    let u0 = FaceVector::from_fn(&g, |x| {
        [
            0.0,
            -speed * (1.0 - ((x[0] - 0.5 * lx) / (0.5 * lx)).powi(8)),
        ]
    });
    let dt = 4e-6;
    for (name, density) in [("uniform", None), ("heavy line", Some(&rho))] {
        let forcing = Forcing {
            inflow: Some(&inflow),
            density,
            ..Forcing::none()
        };
        let mut solver = MultigridSolver::new(&g, params).unwrap();
        let mut state = FluidState::from_velocity(&g, u0.clone());
        solver.step(&mut state, &forcing, dt).unwrap();
        c.bench_function(&format!("channel step {name} {nx}x{ny}"), |b| {
            b.iter(|| solver.step(&mut state, &forcing, dt).unwrap())
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = bench
}
criterion_main!(benches);
