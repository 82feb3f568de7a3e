//! Verification against exact solutions: exact Crank–Nicolson decay of Stokes Taylor–Green
//! modes, and second-order convergence of Navier–Stokes Taylor–Green (2D) and ABC (3D) flows.

mod common;

use common::{box_grid, orders};
use ib_grid::norms::{cell_error_modulo_constant, vector_error};
use ib_grid::{FaceVector, Grid};
use ib_ns::exact::{
    AbcFlow, TaylorGreen2d, TaylorGreen3dStokes, TranslatingTaylorGreen2d,
    crank_nicolson_amplification, mac_laplacian_eigenvalue,
};
use ib_ns::{Advection, FluidParams, FluidSolver, FluidState, Forcing, PeriodicFftSolver};

/// Runs Stokes flow from `u0` and checks `u^n = g^n u0` with the exact discrete factor `g`.
fn stokes_decay<const D: usize>(n: usize, u0: impl Fn([f64; D]) -> [f64; D], modes: [f64; D]) {
    let g = box_grid::<D>(n);
    let (rho, mu) = (1.7, 0.2);
    let nu = mu / rho;
    let params = FluidParams {
        rho,
        mu,
        advection: Advection::None,
        drag: 0.0,
    };
    let mut solver = PeriodicFftSolver::new(&g, params).unwrap();
    let init = FaceVector::from_fn(&g, &u0);
    let mut state = FluidState::from_velocity(&g, init.clone());
    let dt = 0.3;
    let lam = mac_laplacian_eigenvalue(modes, g.h());
    let amp = crank_nicolson_amplification(nu, dt, lam);
    let mut factor = 1.0;
    for step in 1..=10 {
        let info = solver.step(&mut state, &Forcing::none(), dt).unwrap();
        factor *= amp;
        let mut diff = state.u.clone();
        diff.axpy(-factor, &init);
        let rel = diff.max_abs() / (factor * init.max_abs());
        assert!(
            rel < 1e-13,
            "D = {D}, step {step}: relative deviation {rel:e}"
        );
        assert!(info.max_div.unwrap() < 1e-13 * init.max_abs() / g.h());
        assert!(state.p.max_abs() < 1e-13 * init.max_abs());
    }
    // and the semi-discrete rate is not the continuum one: the test can tell them apart
    let continuum = crank_nicolson_amplification(nu, dt, modes.iter().map(|k| k * k).sum());
    assert!(((continuum - amp) / amp).abs() > 1e-4);
}

#[test]
fn stokes_taylor_green_2d_decays_by_the_exact_discrete_factor() {
    let tg = TaylorGreen2d { nu: 0.0, rho: 1.0 };
    stokes_decay::<2>(16, |x| tg.velocity(x, 0.0), [1.0, 1.0]);
}

#[test]
fn stokes_taylor_green_3d_decays_by_the_exact_discrete_factor() {
    let tg = TaylorGreen3dStokes { nu: 0.0 };
    stokes_decay::<3>(12, |x| tg.velocity(x, 0.0), [1.0, 1.0, 1.0]);
}

/// Runs to `t_end` with `steps` steps and returns (velocity L2 error, velocity Linf error,
/// pressure Linf error modulo a constant).
fn ns_errors<const D: usize>(
    g: &Grid<D>,
    params: FluidParams,
    steps: usize,
    t_end: f64,
    jitter: f64,
    u: impl Fn([f64; D], f64) -> [f64; D],
    p: impl Fn([f64; D], f64) -> f64,
) -> (f64, f64, f64) {
    let mut solver = PeriodicFftSolver::new(g, params).unwrap();
    let mut state = FluidState::from_velocity(g, FaceVector::from_fn(g, |x| u(x, 0.0)));
    // steps alternate between (1 + jitter) and (1 - jitter) times the mean step
    assert!(steps % 2 == 0);
    let mean_dt = t_end / steps as f64;
    let mut dt = mean_dt;
    for k in 0..steps {
        dt = mean_dt
            * if k % 2 == 0 {
                1.0 + jitter
            } else {
                1.0 - jitter
            };
        let info = solver.step(&mut state, &Forcing::none(), dt).unwrap();
        assert!(info.max_div.unwrap() < 1e-12 * info.max_velocity / g.h());
    }
    let eu = vector_error(g, &state.u, |x| u(x, t_end));
    let ep = cell_error_modulo_constant(g, &state.p, |x| p(x, t_end - 0.5 * dt));
    (eu.l2, eu.linf, ep.linf)
}

/// Asserts order >= 1.9 of the velocity L2 error between all consecutive grids, and of the
/// velocity max-norm and pressure errors between the grids from index `max_norm_from` on.
fn convergence<const D: usize>(
    name: &str,
    ns: &[usize],
    max_norm_from: usize,
    steps_per_cell: f64,
    jitter: f64,
    params: FluidParams,
    u: impl Fn([f64; D], f64) -> [f64; D] + Copy,
    p: impl Fn([f64; D], f64) -> f64 + Copy,
) {
    let t_end = 1.0;
    let errs: Vec<_> = ns
        .iter()
        .map(|&n| {
            let steps = (steps_per_cell * n as f64).round() as usize;
            ns_errors(&box_grid::<D>(n), params, steps, t_end, jitter, u, p)
        })
        .collect();
    let l2: Vec<f64> = errs.iter().map(|e| e.0).collect();
    let linf: Vec<f64> = errs.iter().map(|e| e.1).collect();
    let pinf: Vec<f64> = errs.iter().map(|e| e.2).collect();
    println!("{name}: N = {ns:?}");
    let sci = |e: &[f64]| {
        e.iter()
            .map(|v| format!("{v:.3e}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    println!("  u L2   {}  orders {:.3?}", sci(&l2), orders(&l2));
    println!("  u Linf {}  orders {:.3?}", sci(&linf), orders(&linf));
    println!("  p Linf {}  orders {:.3?}", sci(&pinf), orders(&pinf));
    for (what, e, from) in [
        ("u L2", &l2, 0),
        ("u Linf", &linf, max_norm_from),
        ("p Linf", &pinf, max_norm_from),
    ] {
        let o = orders(e);
        assert!(
            o[from..].iter().all(|&q| q >= 1.9),
            "{name} {what}: {e:?} orders {o:?}"
        );
    }
}

/// Navier–Stokes parameters with kinematic viscosity `nu` and skew-symmetric advection.
fn skew_symmetric(rho: f64, nu: f64) -> FluidParams {
    FluidParams {
        rho,
        mu: nu * rho,
        advection: Advection::SkewSymmetric,
        drag: 0.0,
    }
}

#[test]
fn navier_stokes_taylor_green_2d_converges_at_second_order() {
    let (rho, nu) = (1.0, 0.05);
    let tg = TaylorGreen2d { nu, rho };
    let params = skew_symmetric(rho, nu);
    convergence::<2>(
        "Taylor-Green 2D",
        &[16, 32, 64],
        0,
        1.0,
        0.0,
        params,
        |x, t| tg.velocity(x, t),
        |x, t| tg.pressure(x, t),
    );
}

#[test]
fn navier_stokes_abc_flow_3d_converges_at_second_order() {
    let (rho, nu) = (1.0, 0.1);
    let abc = AbcFlow {
        a: 1.0,
        b: 1.0,
        c: 1.0,
        nu,
        rho,
    };
    let params = skew_symmetric(rho, nu);
    convergence::<3>(
        "ABC flow 3D",
        &[8, 16, 32],
        // h = 2 pi / 8 is pre-asymptotic for the max norms (observed 1.89 velocity, 1.85
        // pressure from 8 to 16); from 16 to 32 they are 1.97.
        1,
        1.0,
        0.0,
        params,
        |x, t| abc.velocity(x, t),
        |x, t| abc.pressure(x, t),
    );
}

/// The translating vortex makes the advection time error visible (the standing vortex's
/// nonlinear term is a gradient): second order with constant steps, and with variable steps
/// (alternating 1.3 and 0.7 times the mean), which exercise the variable-step Adams–Bashforth
/// weights.
#[test]
fn translating_taylor_green_keeps_second_order_with_variable_steps() {
    let (rho, nu) = (1.0, 0.05);
    let tg = TranslatingTaylorGreen2d {
        nu,
        rho,
        carrier: [1.0, 0.5],
    };
    let params = skew_symmetric(rho, nu);
    for jitter in [0.0, 0.3] {
        convergence::<2>(
            &format!("translating Taylor-Green 2D, dt jitter {jitter}"),
            &[16, 32, 64],
            0,
            1.0,
            jitter,
            params,
            |x, t| tg.velocity(x, t),
            |x, t| tg.pressure(x, t),
        );
    }
}
