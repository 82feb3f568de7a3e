//! One variable-density fluid step at density ratio 1000 on 512^2, timed step by step with
//! rediscretized and with Galerkin coarse operators, and the FFT step of the same scene (the
//! `variable_density` bench scene): prints wall time and Krylov iterations per step.
//! `cargo run --release -p ib-ns --example vd_probe`
use ib_grid::{FaceVector, Grid};
use ib_ns::multigrid::Coarsening;
use ib_ns::{
    Advection, FluidParams, FluidSolver, FluidState, Forcing, MultigridSolver, PeriodicFftSolver,
};
use std::f64::consts::PI;
use std::time::Instant;
fn main() {
    const D: usize = 2;
    let n = 512;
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
    for (name, c) in [
        ("redisc", Some(Coarsening::Rediscretize)),
        ("galerkin", Some(Coarsening::Galerkin)),
        ("fft", None),
    ] {
        let mut s: Box<dyn FluidSolver<D>> = match c {
            Some(c) => {
                let mut m = MultigridSolver::new(&g, params).unwrap();
                m.set_pressure_coarsening(c).unwrap();
                Box::new(m)
            }
            None => Box::new(PeriodicFftSolver::new(&g, params).unwrap()),
        };
        let forcing = Forcing {
            force: Some(&f),
            density: c.is_some().then_some(&rho),
            ..Forcing::none()
        };
        let mut state = FluidState::from_velocity(&g, u0.clone());
        for k in 0..6 {
            let t = Instant::now();
            let info = s.step(&mut state, &forcing, dt).unwrap();
            println!(
                "{name} step {k}: {:.3} s, linear iterations {}",
                t.elapsed().as_secs_f64(),
                info.linear_iterations
            );
        }
    }
}
