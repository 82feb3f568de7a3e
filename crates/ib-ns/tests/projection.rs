//! The FFT step solves its linear system exactly: divergence at round-off, agreement with a
//! dense direct solve, the mean flow, the advection history and the error paths.

mod common;

use common::{balanced_source, random_vector, seeded};
use ib_grid::ops::{advection, divergence, gradient, laplacian_vector};
use ib_grid::{CellField, FaceVector, Grid};
use ib_ns::{
    Advection, AdvectionForm, FluidError, FluidParams, FluidSolver, FluidState, Forcing,
    PeriodicFftSolver,
};

fn params(advection: Advection) -> FluidParams {
    FluidParams {
        rho: 1.3,
        mu: 0.07,
        advection,
        drag: 0.0,
    }
}

/// Dense Gaussian elimination with partial pivoting; `a` is row-major `n x n`.
fn dense_solve(mut a: Vec<f64>, mut b: Vec<f64>) -> Vec<f64> {
    let n = b.len();
    for c in 0..n {
        let piv = (c..n)
            .max_by(|&i, &j| a[i * n + c].abs().total_cmp(&a[j * n + c].abs()))
            .unwrap();
        assert!(a[piv * n + c].abs() > 1e-12, "singular control matrix");
        if piv != c {
            for j in 0..n {
                a.swap(c * n + j, piv * n + j);
            }
            b.swap(c, piv);
        }
        for i in c + 1..n {
            let f = a[i * n + c] / a[c * n + c];
            if f != 0.0 {
                for j in c..n {
                    a[i * n + j] -= f * a[c * n + j];
                }
                b[i] -= f * b[c];
            }
        }
    }
    for c in (0..n).rev() {
        let s: f64 = (c + 1..n).map(|j| a[c * n + j] * b[j]).sum();
        b[c] = (b[c] - s) / a[c * n + c];
    }
    b
}

/// Solves the Stokes Crank–Nicolson system of one step by assembling it densely from the
/// `ib_grid` stencils (unknowns: every face velocity, then every pressure; the last divergence
/// equation, implied by the others, is replaced by `sum p = 0`).
fn dense_step<const D: usize>(
    g: &Grid<D>,
    p: &FluidParams,
    u0: &FaceVector<D>,
    f: &FaceVector<D>,
    body: [f64; D],
    s: &CellField<D>,
    dt: f64,
) -> (FaceVector<D>, CellField<D>) {
    let nc = g.cell_count();
    let nu = D * nc;
    let n = nu + nc;
    let mut a = vec![0.0; n * n];
    let (a0, b) = (p.rho / dt, 0.5 * p.mu);
    let mut lu = FaceVector::zeros(g);
    let mut du = CellField::zeros(g);
    let mut gp = FaceVector::zeros(g);
    for col in 0..n {
        if col < nu {
            let (d, k) = (col / nc, col % nc);
            let mut e = FaceVector::zeros(g);
            e.component_mut(d).as_mut_slice()[k] = 1.0;
            laplacian_vector(g, &e, &mut lu);
            divergence(g, &e, &mut du);
            for dd in 0..D {
                for kk in 0..nc {
                    let v =
                        a0 * e.component(dd).as_slice()[kk] - b * lu.component(dd).as_slice()[kk];
                    a[(dd * nc + kk) * n + col] = v;
                }
            }
            for kk in 0..nc {
                a[(nu + kk) * n + col] = du.as_slice()[kk];
            }
        } else {
            let mut e = CellField::zeros(g);
            e.as_mut_slice()[col - nu] = 1.0;
            gradient(g, &e, &mut gp);
            for dd in 0..D {
                for kk in 0..nc {
                    a[(dd * nc + kk) * n + col] = gp.component(dd).as_slice()[kk];
                }
            }
        }
    }
    let mut rhs = vec![0.0; n];
    laplacian_vector(g, u0, &mut lu);
    for d in 0..D {
        for k in 0..nc {
            rhs[d * nc + k] = a0 * u0.component(d).as_slice()[k]
                + b * lu.component(d).as_slice()[k]
                + f.component(d).as_slice()[k]
                + body[d];
        }
    }
    rhs[nu..].copy_from_slice(s.as_slice());
    // replace the last divergence row by sum p = 0
    let last = n - 1;
    for j in 0..n {
        a[last * n + j] = if j >= nu { 1.0 } else { 0.0 };
    }
    rhs[last] = 0.0;
    let x = dense_solve(a, rhs);
    let mut u = FaceVector::zeros(g);
    for d in 0..D {
        u.component_mut(d)
            .as_mut_slice()
            .copy_from_slice(&x[d * nc..(d + 1) * nc]);
    }
    let mut pr = CellField::zeros(g);
    pr.as_mut_slice().copy_from_slice(&x[nu..]);
    (u, pr)
}

macro_rules! projection_tests {
    ($m:ident, $d:literal, $n:expr, $tiny:expr) => {
        mod $m {
            use super::*;
            const D: usize = $d;

            fn grid() -> Grid<D> {
                Grid::periodic($n, 0.37, [0.0; D]).unwrap()
            }

            #[test]
            fn divergence_matches_the_source_to_round_off() {
                let g = grid();
                let mut rng = seeded(11);
                for adv in [
                    Advection::None,
                    Advection::SkewSymmetric,
                    Advection::Advective,
                ] {
                    let mut solver = PeriodicFftSolver::new(&g, params(adv)).unwrap();
                    let mut state = FluidState::from_velocity(&g, random_vector(&g, &mut rng));
                    let f = random_vector(&g, &mut rng);
                    let s = balanced_source(&g, &mut rng);
                    let forcing = Forcing {
                        force: Some(&f),
                        body: std::array::from_fn(|d| 0.3 * d as f64 - 0.2),
                        source: Some(&s),
                        ..Forcing::none()
                    };
                    for _ in 0..2 {
                        let info = solver.step(&mut state, &forcing, 0.01).unwrap();
                        let mut du = CellField::zeros(&g);
                        divergence(&g, &state.u, &mut du);
                        du.axpy(-1.0, &s);
                        let tol = 1e-11 * state.u.max_abs() / g.h();
                        assert!(du.max_abs() < tol, "{adv:?}: {} vs {tol}", du.max_abs());
                        assert_eq!(info.max_div, Some(du.max_abs()));
                        assert_eq!(info.max_velocity, state.u.max_abs());
                        assert!((info.cfl - info.max_velocity * 0.01 / g.h()).abs() < 1e-15);
                    }
                }
            }

            #[test]
            fn stokes_step_matches_a_dense_direct_solve() {
                let g = Grid::<D>::periodic($tiny, 0.5, [0.0; D]).unwrap();
                let mut rng = seeded(12);
                let p = params(Advection::None);
                let u0 = random_vector(&g, &mut rng);
                let f = random_vector(&g, &mut rng);
                let s = balanced_source(&g, &mut rng);
                let body = std::array::from_fn(|d| 0.5 - 0.4 * d as f64);
                let dt = 0.2;
                let (u_ref, p_ref) = dense_step(&g, &p, &u0, &f, body, &s, dt);
                let mut solver = PeriodicFftSolver::new(&g, p).unwrap();
                let mut state = FluidState::from_velocity(&g, u0);
                let forcing = Forcing {
                    force: Some(&f),
                    body,
                    source: Some(&s),
                    ..Forcing::none()
                };
                solver.step(&mut state, &forcing, dt).unwrap();
                let mut du = state.u.clone();
                du.axpy(-1.0, &u_ref);
                let mut dp = state.p.clone();
                dp.axpy(-1.0, &p_ref);
                assert!(
                    du.max_abs() < 1e-12 * u_ref.max_abs(),
                    "u: {}",
                    du.max_abs()
                );
                assert!(
                    dp.max_abs() < 1e-12 * p_ref.max_abs(),
                    "p: {}",
                    dp.max_abs()
                );
                assert!(p_ref.max_abs() > 0.1);
            }

            #[test]
            fn body_force_accelerates_the_mean_flow_exactly() {
                let g = grid();
                for adv in [Advection::None, Advection::SkewSymmetric] {
                    let p = params(adv);
                    let mut solver = PeriodicFftSolver::new(&g, p).unwrap();
                    let mut state = FluidState::new(&g);
                    let b = 0.9;
                    let mut body = [0.0; D];
                    body[0] = b;
                    let forcing = Forcing {
                        body,
                        ..Forcing::none()
                    };
                    let (dt, steps) = (0.05, 20);
                    for _ in 0..steps {
                        solver.step(&mut state, &forcing, dt).unwrap();
                    }
                    let t = dt * steps as f64;
                    let nc = g.cell_count() as f64;
                    let mean0 = state.u.component(0).sum() / nc;
                    assert!((mean0 - b * t / p.rho).abs() < 1e-13, "{adv:?}: {mean0}");
                    // uniform: no shear, so nothing else moves
                    let dev = state
                        .u
                        .component(0)
                        .as_slice()
                        .iter()
                        .fold(0.0f64, |m, v| m.max((v - mean0).abs()));
                    assert!(dev < 1e-13);
                    for d in 1..D {
                        assert!(state.u.component(d).max_abs() < 1e-14);
                    }
                }
            }

            #[test]
            fn mean_velocity_follows_the_mean_force() {
                let g = grid();
                let mut rng = seeded(13);
                let p = params(Advection::Conservative);
                let mut solver = PeriodicFftSolver::new(&g, p).unwrap();
                let mut state = FluidState::from_velocity(&g, random_vector(&g, &mut rng));
                let f = random_vector(&g, &mut rng);
                let nc = g.cell_count() as f64;
                let before: Vec<f64> = (0..D).map(|d| state.u.component(d).sum() / nc).collect();
                let dt = 0.02;
                let forcing = Forcing {
                    force: Some(&f),
                    ..Forcing::none()
                };
                solver.step(&mut state, &forcing, dt).unwrap();
                for d in 0..D {
                    let after = state.u.component(d).sum() / nc;
                    let expected = before[d] + dt * f.component(d).sum() / nc / p.rho;
                    assert!(
                        (after - expected).abs() < 1e-13,
                        "{d}: {after} vs {expected}"
                    );
                }
            }

            #[test]
            fn history_holds_the_advection_of_the_previous_velocity() {
                let g = grid();
                let mut rng = seeded(14);
                let mut solver =
                    PeriodicFftSolver::new(&g, params(Advection::SkewSymmetric)).unwrap();
                let mut state = FluidState::from_velocity(&g, random_vector(&g, &mut rng));
                assert_eq!(state.dt_prev, None);
                for dt in [0.01, 0.015] {
                    let mut expected = FaceVector::zeros(&g);
                    advection(&g, &state.u, AdvectionForm::SkewSymmetric, &mut expected);
                    solver.step(&mut state, &Forcing::none(), dt).unwrap();
                    assert_eq!(state.dt_prev, Some(dt));
                    assert_eq!(state.n_prev, expected);
                }
                // Stokes leaves the history alone
                let mut stokes = PeriodicFftSolver::new(&g, params(Advection::None)).unwrap();
                let before = state.n_prev.clone();
                stokes.step(&mut state, &Forcing::none(), 0.01).unwrap();
                assert_eq!(state.n_prev, before);
                assert_eq!(state.dt_prev, Some(0.015));
            }

            #[test]
            fn pressure_output_can_be_skipped_without_changing_the_velocity() {
                let g = grid();
                let mut rng = seeded(16);
                let u0 = random_vector(&g, &mut rng);
                let f = random_vector(&g, &mut rng);
                let forcing = Forcing {
                    force: Some(&f),
                    ..Forcing::none()
                };
                let p = params(Advection::SkewSymmetric);
                let mut on = PeriodicFftSolver::new(&g, p).unwrap();
                let mut off = PeriodicFftSolver::new(&g, p).unwrap();
                off.set_pressure_output(false);
                assert!(on.pressure_output() && !off.pressure_output());
                let mut a = FluidState::from_velocity(&g, u0.clone());
                let mut b = FluidState::from_velocity(&g, u0);
                for _ in 0..3 {
                    on.step(&mut a, &forcing, 0.01).unwrap();
                    off.step(&mut b, &forcing, 0.01).unwrap();
                }
                assert_eq!(a.u, b.u);
                assert_eq!(a.n_prev, b.n_prev);
                assert!(a.p.max_abs() > 0.0);
                assert_eq!(b.p.max_abs(), 0.0);
            }

            #[test]
            fn the_divergence_check_can_be_skipped_without_changing_the_step() {
                let g = grid();
                let mut rng = seeded(18);
                let u0 = random_vector(&g, &mut rng);
                let f = random_vector(&g, &mut rng);
                let s = balanced_source(&g, &mut rng);
                let forcing = Forcing {
                    force: Some(&f),
                    source: Some(&s),
                    ..Forcing::none()
                };
                let p = params(Advection::SkewSymmetric);
                let mut on = PeriodicFftSolver::new(&g, p).unwrap();
                let mut off = PeriodicFftSolver::new(&g, p).unwrap();
                off.set_divergence_check(false);
                let mut a = FluidState::from_velocity(&g, u0.clone());
                let mut b = FluidState::from_velocity(&g, u0);
                for _ in 0..3 {
                    let ia = on.step(&mut a, &forcing, 0.01).unwrap();
                    let ib = off.step(&mut b, &forcing, 0.01).unwrap();
                    assert!(ia.max_div.is_some_and(|d| d < 1e-9), "{ia:?}");
                    assert_eq!(ib.max_div, None);
                    assert_eq!((ia.max_velocity, ia.cfl), (ib.max_velocity, ib.cfl));
                }
                assert_eq!(a.u, b.u);
                assert_eq!(a.p, b.p);
                assert_eq!(a.n_prev, b.n_prev);
                off.set_divergence_check(true);
                let ia = on.step(&mut a, &forcing, 0.01).unwrap();
                let ib = off.step(&mut b, &forcing, 0.01).unwrap();
                assert_eq!(ia.max_div, ib.max_div);
            }

            #[test]
            fn bad_input_is_reported() {
                let g = grid();
                let mut rng = seeded(15);
                let mut solver = PeriodicFftSolver::new(&g, params(Advection::None)).unwrap();
                let mut state = FluidState::new(&g);
                let mut s = balanced_source(&g, &mut rng);
                *s.get_mut([0; D]) += 1e-3;
                let forcing = Forcing {
                    source: Some(&s),
                    ..Forcing::none()
                };
                assert!(matches!(
                    solver.step(&mut state, &forcing, 0.1),
                    Err(FluidError::UnbalancedSource { .. })
                ));
                for dt in [0.0, -1.0, f64::NAN, f64::INFINITY] {
                    assert!(matches!(
                        solver.step(&mut state, &Forcing::none(), dt),
                        Err(FluidError::BadParameter { name: "dt", .. })
                    ));
                }
                let mut f = FaceVector::zeros(&g);
                *f.component_mut(0).get_mut([1; D]) = f64::NAN;
                let forcing = Forcing {
                    force: Some(&f),
                    ..Forcing::none()
                };
                assert_eq!(
                    solver.step(&mut state, &forcing, 0.1),
                    Err(FluidError::NonFinite { what: "velocity" })
                );
                let mut body = [0.0; D];
                body[D - 1] = f64::INFINITY;
                let forcing = Forcing {
                    body,
                    ..Forcing::none()
                };
                assert!(matches!(
                    solver.step(&mut state, &forcing, 0.1),
                    Err(FluidError::NonFinite { .. })
                ));
                for (rho, mu) in [
                    (0.0, 1.0),
                    (-1.0, 1.0),
                    (1.0, -0.1),
                    (f64::NAN, 1.0),
                    (1.0, f64::INFINITY),
                ] {
                    let p = FluidParams {
                        rho,
                        mu,
                        advection: Advection::None,
                        drag: 0.0,
                    };
                    assert!(matches!(
                        PeriodicFftSolver::new(&g, p),
                        Err(FluidError::BadParameter { .. })
                    ));
                }
                // inviscid flow is allowed
                let p = FluidParams {
                    rho: 1.0,
                    mu: 0.0,
                    advection: Advection::SkewSymmetric,
                    drag: 0.0,
                };
                assert!(PeriodicFftSolver::new(&g, p).is_ok());
            }
        }
    };
}

projection_tests!(d2, 2, [12, 10], [4, 6]);
projection_tests!(d3, 3, [6, 8, 5], [3, 4, 5]);
