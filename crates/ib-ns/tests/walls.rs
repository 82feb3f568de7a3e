//! The multigrid projection solver against exact solutions: plane Poiseuille flow between
//! no-slip walls, inflow/outflow channels, free-slip walls, terminal speed under drag, and
//! agreement with the FFT solver on periodic problems.

use ib_grid::{Boundary, FaceVector, Grid, Location, Side};
use ib_ns::exact::TaylorGreen2d;
use ib_ns::{
    Advection, BoundaryVelocity, FluidParams, FluidSolver, FluidState, Forcing, MultigridSolver,
    PeriodicFftSolver,
};

fn params(rho: f64, mu: f64, advection: Advection, drag: f64) -> FluidParams {
    FluidParams {
        rho,
        mu,
        advection,
        drag,
    }
}

/// Largest difference between component `d` of `u` and `f` at the faces.
fn max_err<const D: usize>(
    g: &Grid<D>,
    u: &FaceVector<D>,
    d: usize,
    f: impl Fn([f64; D]) -> f64,
) -> f64 {
    let c = u.component(d);
    let shape = c.shape();
    let mut e = 0.0f64;
    for (k, v) in c.as_slice().iter().enumerate() {
        let idx = ib_grid::multi_index(shape, k);
        e = e.max((v - f(g.position(Location::Face(d), idx))).abs());
    }
    e
}

macro_rules! both_dimensions {
    ($name:ident, $body:item) => {
        mod $name {
            use super::*;
            mod d2 {
                use super::*;
                const D: usize = 2;
                $body
            }
            mod d3 {
                use super::*;
                const D: usize = 3;
                $body
            }
        }
    };
}

both_dimensions!(
    poiseuille,
    #[test]
    fn plane_poiseuille_flow_is_reproduced_to_round_off() {
        // Walls normal to y, periodic elsewhere; a body force G along x drives
        // u = G / (2 mu) y (H - y) at steady state. The quadratic wall closure makes the
        // discrete steady state exact.
        let n = 16;
        let h = 1.0 / n as f64;
        let boundary: [Boundary; D] = std::array::from_fn(|a| {
            if a == 1 {
                Boundary::walls(Side::NoSlip)
            } else {
                Boundary::Periodic
            }
        });
        let g = Grid::new([n; D], h, [0.0; D], boundary).unwrap();
        let (mu, gx) = (0.5, 2.0);
        for advection in [Advection::None, Advection::SkewSymmetric] {
            let mut solver = MultigridSolver::new(&g, params(1.0, mu, advection, 0.0)).unwrap();
            solver.set_tolerance(1e-13);
            let mut state = FluidState::new(&g);
            let mut body = [0.0; D];
            body[0] = gx;
            let forcing = Forcing {
                body,
                ..Forcing::none()
            };
            let dt = 0.05;
            for _ in 0..400 {
                let info = solver.step(&mut state, &forcing, dt).unwrap();
                assert!(
                    info.max_div.unwrap() < 1e-9,
                    "div {}",
                    info.max_div.unwrap()
                );
            }
            let exact = |x: [f64; D]| gx / (2.0 * mu) * x[1] * (1.0 - x[1]);
            let e = max_err(&g, &state.u, 0, exact);
            let umax = gx / (8.0 * mu);
            assert!(e < 1e-11 * umax, "{advection:?}: max error {e:e}");
            for d in 1..D {
                assert!(state.u.component(d).max_abs() < 1e-11 * umax);
            }
        }
    }
);

#[test]
fn channel_with_parabolic_inflow_and_outflow_is_exact_at_steady_state() {
    // Inflow at x = 0 with the Poiseuille profile, outflow at x = L, no-slip walls in y: the
    // steady state is the same parabola everywhere with a linear pressure vanishing at x = L.
    let (nx, ny) = (32, 16);
    let h = 1.0 / ny as f64;
    let g = Grid::new(
        [nx, ny],
        h,
        [0.0, 0.0],
        [
            Boundary::Bounded {
                lower: Side::Inflow,
                upper: Side::Outflow,
            },
            Boundary::walls(Side::NoSlip),
        ],
    )
    .unwrap();
    let (mu, umax) = (0.2, 1.0);
    let profile = |y: f64| 4.0 * umax * y * (1.0 - y);
    let mut inflow = BoundaryVelocity::zeros(&g);
    inflow.set_fn(&g, 0, false, |x| profile(x[1]));
    let mut solver =
        MultigridSolver::new(&g, params(1.0, mu, Advection::SkewSymmetric, 0.0)).unwrap();
    solver.set_tolerance(1e-13);
    let mut state = FluidState::new(&g);
    let forcing = Forcing {
        inflow: Some(&inflow),
        ..Forcing::none()
    };
    for _ in 0..600 {
        solver.step(&mut state, &forcing, 0.02).unwrap();
    }
    let e = max_err(&g, &state.u, 0, |x| profile(x[1]));
    assert!(e < 1e-9, "u error {e:e}");
    assert!(state.u.component(1).max_abs() < 1e-9);
    // dp/dx = -8 mu umax (the Poiseuille gradient), p = 0 on the outflow face.
    let dpdx = -8.0 * mu * umax;
    let lx = nx as f64 * h;
    let mut pe = 0.0f64;
    for (k, p) in state.p.as_slice().iter().enumerate() {
        let x = g.position(Location::Cell, ib_grid::multi_index(g.n(), k));
        pe = pe.max((p - dpdx * (x[0] - lx)).abs());
    }
    assert!(pe < 1e-8, "p error {pe:e}");
}

both_dimensions!(
    free_slip,
    #[test]
    fn uniform_flow_between_free_slip_walls_is_steady() {
        let n = 8;
        let boundary: [Boundary; D] = std::array::from_fn(|a| {
            if a == D - 1 {
                Boundary::walls(Side::FreeSlip)
            } else {
                Boundary::Periodic
            }
        });
        let g = Grid::new([n; D], 1.0 / n as f64, [0.0; D], boundary).unwrap();
        let u0 = FaceVector::from_fn(&g, |_| {
            std::array::from_fn(|d| if d == 0 { 1.5 } else { 0.0 })
        });
        let mut state = FluidState::from_velocity(&g, u0.clone());
        let mut solver =
            MultigridSolver::new(&g, params(1.0, 0.1, Advection::SkewSymmetric, 0.0)).unwrap();
        for _ in 0..20 {
            solver.step(&mut state, &Forcing::none(), 0.01).unwrap();
        }
        let mut diff = state.u.clone();
        diff.axpy(-1.0, &u0);
        assert!(diff.max_abs() < 1e-10, "drift {:e}", diff.max_abs());
    }
);

both_dimensions!(
    terminal_speed,
    #[test]
    fn a_film_driven_by_gravity_against_drag_reaches_rho_g_over_lambda() {
        // A periodic film: rho du/dt = rho g - lambda u, so u -> rho g / lambda. Crank–Nicolson
        // on the drag converges geometrically to exactly that value.
        let n = 8;
        let g = Grid::<D>::periodic([n; D], 1.0 / n as f64, [0.0; D]).unwrap();
        let (rho, grav, lambda) = (3e-4, -980.0, 1.05e-3);
        // Stokes: the uniform flow has no advection, and at 280 cm/s with dt = 0.1 an explicit
        // advection term would run at a Courant number of 224 and amplify round-off.
        let p = params(rho, 1.2e-3, Advection::None, lambda);
        let mut body = [0.0; D];
        body[D - 1] = rho * grav;
        let forcing = Forcing {
            body,
            ..Forcing::none()
        };
        let terminal = rho * grav / lambda;
        let solvers: Vec<Box<dyn FluidSolver<D>>> = vec![
            Box::new(PeriodicFftSolver::new(&g, p).unwrap()),
            Box::new(MultigridSolver::new(&g, p).unwrap()),
        ];
        for mut solver in solvers {
            let mut state = FluidState::new(&g);
            // Crank–Nicolson damps the start-up by (1 - c)/(1 + c), c = lambda dt / (2 rho),
            // per step: 0.70 at dt = 0.1, so 200 steps leave 1e-31.
            for _ in 0..200 {
                solver.step(&mut state, &forcing, 0.1).unwrap();
            }
            let e = max_err(&g, &state.u, D - 1, |_| terminal);
            assert!(e < 1e-9 * terminal.abs(), "{}: {e:e}", solver.name());
        }
    }
);

#[test]
fn multigrid_and_fft_agree_on_a_periodic_problem() {
    // On a periodic grid with uniform density the Helmholtz solve and the projection commute,
    // so the incremental projection and the exact coupled FFT solve give the same velocity.
    let n = 32;
    let h = 2.0 * std::f64::consts::PI / n as f64;
    let g = Grid::<2>::periodic([n, n], h, [0.0, 0.0]).unwrap();
    let tg = TaylorGreen2d { nu: 0.1, rho: 1.0 };
    for advection in [Advection::None, Advection::SkewSymmetric] {
        let p = params(1.0, 0.1, advection, 0.0);
        let u0 = FaceVector::from_fn(&g, |x| tg.velocity(x, 0.0));
        let mut a = FluidState::from_velocity(&g, u0.clone());
        let mut b = FluidState::from_velocity(&g, u0);
        let mut fft = PeriodicFftSolver::new(&g, p).unwrap();
        let mut mg = MultigridSolver::new(&g, p).unwrap();
        mg.set_tolerance(1e-12);
        let f = FaceVector::from_fn(&g, |x| [x[1].sin(), (2.0 * x[0]).cos()]);
        let forcing = Forcing {
            force: Some(&f),
            ..Forcing::none()
        };
        // Start both from the same AB2 history so that only the solve differs.
        a.dt_prev = Some(0.05);
        b.dt_prev = Some(0.05);
        for _ in 0..10 {
            fft.step(&mut a, &forcing, 0.05).unwrap();
            mg.step(&mut b, &forcing, 0.05).unwrap();
        }
        let mut diff = a.u.clone();
        diff.axpy(-1.0, &b.u);
        assert!(
            diff.max_abs() < 1e-9 * a.u.max_abs(),
            "{advection:?}: {:e}",
            diff.max_abs()
        );
    }
}

#[test]
fn variable_density_keeps_a_uniform_translation_and_projects_at_ratio_1000() {
    // A heavy blob (ratio 1000) carried by a uniform flow in a periodic box with no force:
    // u = U is an exact solution of the variable-density equations.
    let n = 32;
    let g = Grid::<2>::periodic([n, n], 1.0 / n as f64, [0.0, 0.0]).unwrap();
    let rho = FaceVector::from_fn(&g, |x| {
        let r2 = (x[0] - 0.5).powi(2) + (x[1] - 0.5).powi(2);
        let v = if r2 < 0.04 { 1000.0 } else { 1.0 };
        [v, v]
    });
    let u0 = FaceVector::from_fn(&g, |_| [0.3, -0.2]);
    let mut state = FluidState::from_velocity(&g, u0.clone());
    let mut solver =
        MultigridSolver::new(&g, params(1.0, 0.01, Advection::SkewSymmetric, 0.0)).unwrap();
    let forcing = Forcing {
        density: Some(&rho),
        ..Forcing::none()
    };
    for _ in 0..5 {
        let info = solver.step(&mut state, &forcing, 0.01).unwrap();
        assert!(
            info.max_div.unwrap() < 1e-8,
            "div {}",
            info.max_div.unwrap()
        );
    }
    let mut diff = state.u.clone();
    diff.axpy(-1.0, &u0);
    assert!(diff.max_abs() < 1e-9, "drift {:e}", diff.max_abs());

    // A field far from divergence-free is projected across the density jump.
    let tau = 2.0 * std::f64::consts::PI;
    let u1 = FaceVector::from_fn(&g, |x| {
        [(tau * x[0]).sin(), (tau * x[1]).cos() * (tau * x[0]).sin()]
    });
    let mut state = FluidState::from_velocity(&g, u1);
    let mut unchecked = state.clone();
    let info = solver.step(&mut state, &forcing, 0.01).unwrap();
    assert!(
        info.max_div.unwrap() < 1e-8 * n as f64,
        "div {}",
        info.max_div.unwrap()
    );
    assert!(info.linear_iterations > 0);

    // Without the divergence check the step is the same, and says it did not measure.
    let mut solver =
        MultigridSolver::new(&g, params(1.0, 0.01, Advection::SkewSymmetric, 0.0)).unwrap();
    solver.set_divergence_check(false);
    let skipped = solver.step(&mut unchecked, &forcing, 0.01).unwrap();
    assert_eq!(skipped.max_div, None);
    assert_eq!(skipped.max_velocity, info.max_velocity);
    assert_eq!(unchecked.u, state.u);
}

#[test]
fn bad_density_and_unbalanced_inflow_are_refused() {
    let n = 8;
    let g = Grid::new(
        [n, n],
        1.0 / n as f64,
        [0.0, 0.0],
        [
            Boundary::Bounded {
                lower: Side::Inflow,
                upper: Side::NoSlip,
            },
            Boundary::walls(Side::NoSlip),
        ],
    )
    .unwrap();
    let mut solver = MultigridSolver::new(&g, params(1.0, 0.1, Advection::None, 0.0)).unwrap();
    let mut state = FluidState::new(&g);
    let mut inflow = BoundaryVelocity::zeros(&g);
    inflow.set_fn(&g, 0, false, |_| 1.0);
    let forcing = Forcing {
        inflow: Some(&inflow),
        ..Forcing::none()
    };
    assert!(matches!(
        solver.step(&mut state, &forcing, 0.01),
        Err(ib_ns::FluidError::UnbalancedFlux { .. })
    ));
    let mut rho = FaceVector::from_fn(&g, |_| [1.0, 1.0]);
    rho.component_mut(1).as_mut_slice()[5] = -0.5;
    let forcing = Forcing {
        density: Some(&rho),
        ..Forcing::none()
    };
    assert!(matches!(
        solver.step(&mut state, &forcing, 0.01),
        Err(ib_ns::FluidError::BadDensity {
            axis: 1,
            index: 5,
            ..
        })
    ));
}
