//! The upwind-biased advection (`Upwind3`, `Upwind3Limited`) in the fluid solvers: the double
//! shear layer at a very high Reynolds number on coarse grids (FFT solver), where the centred
//! form grows energy and grid-scale wiggles and `Upwind3` does not, and the multigrid solver
//! with walls, inflow and outflow keeping the exact Poiseuille steady states.

use ib_grid::ops::kinetic_energy;
use ib_grid::{Boundary, FaceVector, Grid, Location, Side};
use ib_ns::{
    Advection, BoundaryVelocity, FluidParams, FluidSolver, FluidState, Forcing, MultigridSolver,
    PeriodicFftSolver,
};
use std::f64::consts::PI;

fn params(mu: f64, advection: Advection) -> FluidParams {
    FluidParams {
        rho: 1.0,
        mu,
        advection,
        drag: 0.0,
    }
}

/// What a run of the double shear layer shows.
#[derive(Debug)]
struct ShearLayerRun {
    /// Kinetic energy at the end over the initial one.
    energy_ratio: f64,
    /// Largest one-step energy increase over the initial energy (negative: never increased).
    max_energy_increase: f64,
    /// Steps in which the energy increased.
    increasing_steps: usize,
    /// Largest `max |u|` over the run.
    max_velocity: f64,
    /// Grid-scale content at the end: `max |u[i+1] - 2 u[i] + u[i-1]|` over both components
    /// and both axes, over `max |u|`.
    wiggle: f64,
}

/// The double shear layer of Bell, Colella and Glaz (J. Comput. Phys. 85 (1989) 257) on the
/// unit square: `u = tanh((y - 1/4) / delta)` for `y <= 1/2`, `tanh((3/4 - y) / delta)` above,
/// `v = 0.05 sin(2 pi (x + 1/4))`, discretely divergence free as sampled (u depends on y
/// only, v on x only). `delta = 1/80` is the thin layer, a fraction of a cell on these grids;
/// `mu = 1e-6` makes the cell Reynolds number `h / mu` about 1.6e4 at 64^2.
fn shear_layer(n: usize, advection: Advection, t_end: f64) -> ShearLayerRun {
    let g = Grid::<2>::periodic([n, n], 1.0 / n as f64, [0.0; 2]).unwrap();
    let delta = 1.0 / 80.0;
    let u0 = FaceVector::from_fn(&g, |x| {
        let y = x[1];
        let u = if y <= 0.5 {
            ((y - 0.25) / delta).tanh()
        } else {
            ((0.75 - y) / delta).tanh()
        };
        [u, 0.05 * (2.0 * PI * (x[0] + 0.25)).sin()]
    });
    let mut solver = PeriodicFftSolver::new(&g, params(1e-6, advection)).unwrap();
    solver.set_pressure_output(false);
    let mut state = FluidState::from_velocity(&g, u0);
    // Courant number 0.2 for the initial |u| = 1: the explicit Adams–Bashforth step stays
    // stable as the roll-up accelerates the flow to |u| ~ 1.6 (at 0.3 the centred run blows up).
    let dt = 0.2 * g.h();
    let steps = (t_end / dt).round() as usize;
    let e0 = kinetic_energy(&g, &state.u, 1.0);
    let mut run = ShearLayerRun {
        energy_ratio: 1.0,
        max_energy_increase: f64::MIN,
        increasing_steps: 0,
        max_velocity: state.u.max_abs(),
        wiggle: 0.0,
    };
    let mut e = e0;
    for _ in 0..steps {
        let info = solver.step(&mut state, &Forcing::none(), dt).unwrap();
        assert!(info.max_div.unwrap() < 1e-10, "{}", info.max_div.unwrap());
        let next = kinetic_energy(&g, &state.u, 1.0);
        run.max_energy_increase = run.max_energy_increase.max((next - e) / e0);
        run.increasing_steps += (next > e) as usize;
        run.max_velocity = run.max_velocity.max(info.max_velocity);
        e = next;
    }
    run.energy_ratio = e / e0;
    for c in state.u.components() {
        for i in 0..n {
            for j in 0..n {
                let at = |di: usize, dj: usize| c.get([(i + di) % n, (j + dj) % n]);
                let (xx, yy) = (
                    at(1, 0) - 2.0 * at(0, 0) + at(n - 1, 0),
                    at(0, 1) - 2.0 * at(0, 0) + at(0, n - 1),
                );
                run.wiggle = run.wiggle.max(xx.abs()).max(yy.abs());
            }
        }
    }
    run.wiggle /= state.u.max_abs();
    println!("{n}^2 {advection:?} to t = {t_end} ({steps} steps): {run:?}");
    run
}

#[test]
fn the_under_resolved_double_shear_layer_stays_bounded_with_upwind3() {
    for (n, t_end) in [(32, 8.0), (64, 4.0)] {
        // The centred forms coincide on the discretely divergence-free fields of the FFT
        // solver; `Advective` stands for all three.
        let centred = shear_layer(n, Advection::Advective, t_end);
        let upwind = shear_layer(n, Advection::Upwind3, t_end);
        let limited = shear_layer(n, Advection::Upwind3Limited, t_end);
        for run in [&upwind, &limited] {
            // The energy never increases, by more than round-off, in any step ...
            assert!(run.max_energy_increase <= 1e-14, "{run:?}");
            assert!(run.energy_ratio < 1.0, "{run:?}");
            // ... the velocity stays at the roll-up's (a resolved run reaches 1.44 by t = 1)
            // and any grid-scale sawtooth is below 5% of max |u| (measured: 1.5% at 32^2,
            // 3.4% at 64^2).
            assert!(run.max_velocity < 1.65, "{run:?}");
            assert!(run.wiggle < 0.2, "{run:?}");
        }
        // The centred form conserves energy in space, but Adams–Bashforth 2 amplifies its
        // imaginary eigenvalues: the energy grows in most steps, the under-resolved layers
        // break into grid-scale wiggles, and the velocity overshoots.
        assert!(centred.energy_ratio > 1.01, "{centred:?}");
        assert!(centred.max_velocity > 2.0, "{centred:?}");
        assert!(
            centred.wiggle > 5.0 * upwind.wiggle,
            "{centred:?} {upwind:?}"
        );
    }
}

/// No-slip walls normal to axis 1, periodic along the others.
fn channel<const D: usize>(n: usize) -> Grid<D> {
    let b = std::array::from_fn(|a| {
        if a == 1 {
            Boundary::walls(Side::NoSlip)
        } else {
            Boundary::Periodic
        }
    });
    Grid::new([n; D], 1.0 / n as f64, [0.0; D], b).unwrap()
}

fn max_error<const D: usize>(g: &Grid<D>, u: &FaceVector<D>, f: impl Fn([f64; D]) -> f64) -> f64 {
    let c = u.component(0);
    let mut e = 0.0f64;
    for (k, v) in c.as_slice().iter().enumerate() {
        let x = g.position(Location::Face(0), ib_grid::multi_index(c.shape(), k));
        e = e.max((v - f(x)).abs());
    }
    e
}

fn poiseuille_is_kept<const D: usize>() {
    // u = G / (2 mu) y (1 - y) driven by the body force G: u . grad u = 0, and the upwind
    // forms, like the centred ones, give N = 0 for it to round-off; the multigrid solver's
    // quadratic wall closure makes it the discrete steady state.
    let g = channel::<D>(16);
    let (mu, gx) = (0.01, 0.08);
    let exact = |x: [f64; D]| gx / (2.0 * mu) * x[1] * (1.0 - x[1]);
    let umax = gx / (8.0 * mu);
    for advection in [Advection::Upwind3, Advection::Upwind3Limited] {
        let mut solver = MultigridSolver::new(&g, params(mu, advection)).unwrap();
        solver.set_tolerance(1e-13);
        let u0 = FaceVector::from_fn(&g, |x| {
            std::array::from_fn(|d| if d == 0 { exact(x) } else { 0.0 })
        });
        let mut state = FluidState::from_velocity(&g, u0);
        let mut body = [0.0; D];
        body[0] = gx;
        let forcing = Forcing {
            body,
            ..Forcing::none()
        };
        for _ in 0..40 {
            let info = solver.step(&mut state, &forcing, 0.02).unwrap();
            assert_eq!(info.advection_evaluations, 1);
        }
        let e = max_error(&g, &state.u, exact);
        println!("D={D} {advection:?}: Poiseuille drift {:e}", e / umax);
        assert!(e < 1e-12 * umax, "{advection:?}: {e:e}");
        for d in 1..D {
            assert!(state.u.component(d).max_abs() < 1e-12 * umax);
        }
    }
}

#[test]
fn plane_poiseuille_flow_is_kept_to_round_off_2d() {
    poiseuille_is_kept::<2>();
}

#[test]
fn plane_poiseuille_flow_is_kept_to_round_off_3d() {
    poiseuille_is_kept::<3>();
}

#[test]
fn an_inflow_outflow_channel_develops_to_the_exact_parabola_with_upwind3() {
    // From rest, the Poiseuille profile entering at x = 0 and leaving at x = 2: the developing
    // flow runs through the inflow and outflow fallbacks of the upwind stencil, and the steady
    // state is the parabola everywhere (N = 0 for it, the fallback faces included).
    let (nx, ny) = (32, 16);
    let h = 1.0 / ny as f64;
    let io = Boundary::Bounded {
        lower: Side::Inflow,
        upper: Side::Outflow,
    };
    let g = Grid::new([nx, ny], h, [0.0; 2], [io, Boundary::walls(Side::NoSlip)]).unwrap();
    let (mu, umax) = (0.2, 1.0);
    let profile = |y: f64| 4.0 * umax * y * (1.0 - y);
    let mut inflow = BoundaryVelocity::zeros(&g);
    inflow.set_fn(&g, 0, false, |x| profile(x[1]));
    let forcing = Forcing {
        inflow: Some(&inflow),
        ..Forcing::none()
    };
    for advection in [Advection::Upwind3, Advection::Upwind3Limited] {
        let mut solver = MultigridSolver::new(&g, params(mu, advection)).unwrap();
        solver.set_tolerance(1e-13);
        let mut state = FluidState::new(&g);
        for _ in 0..600 {
            solver.step(&mut state, &forcing, 0.02).unwrap();
        }
        let e = max_error(&g, &state.u, |x| profile(x[1]));
        println!("{advection:?}: inflow/outflow steady-state error {e:e}");
        assert!(e < 1e-9, "{advection:?}: u error {e:e}");
        assert!(state.u.component(1).max_abs() < 1e-9);
    }
}
