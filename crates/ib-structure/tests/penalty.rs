//! Kim and Peskin's penalty mass: the ghost update against its exact discrete solution, its
//! continuum limit, its stability limit, free fall, momentum bookkeeping and validation.
//!
//! With the IB point `X` held fixed, `u = Y - X`, `a = omega dt`, `omega^2 = K / M` and
//! `cos theta = 1 - a^2/2`, the scheme's exact solution is
//! `u_n = u_0 cos(n theta) + (v_0 / omega) s sin(n theta)`,
//! `v_n = v_0 cos(n theta) - u_0 omega sin(n theta) / s`, with `s = sqrt(1 - a^2/4)`
//! (the one-step matrix has determinant 1; see `PenaltyMass`'s documentation).

mod common;

use common::{gradient_error, point, seeded};
use ib_structure::{CurveEnds, ForceModel, Ghost, PenaltyMass, StructureError};
use rand::RngExt;

/// The points `X` (one per IB point) with the tied ones moved onto the ghosts' force
/// positions: the springs then exert no force.
fn following<const D: usize>(pen: &PenaltyMass<D>, x: &mut [[f64; D]]) {
    for (&k, y) in pen.indices().iter().zip(pen.force_positions()) {
        x[k] = *y;
    }
}

/// One full ghost step with the IB points at `x`.
fn step<const D: usize>(pen: &mut PenaltyMass<D>, x: &[[f64; D]], g: [f64; D], dt: f64) {
    pen.predict(dt);
    pen.finish(x, g, dt);
}

/// Per ghost: `(E, H)` with `E = K/2 |Y - X|^2 + M/2 |V|^2` and the scheme's invariant
/// `H = K/2 |Y - X|^2 + M/2 (1 - a^2/4) |V|^2`, `a = sqrt(K/M) dt`.
fn energies<const D: usize>(pen: &PenaltyMass<D>, x: &[[f64; D]], dt: f64) -> Vec<(f64, f64)> {
    (0..pen.ghost_count())
        .map(|i| {
            let (k, m) = (pen.stiffnesses()[i], pen.masses()[i]);
            let (y, v, p) = (pen.positions()[i], pen.velocities()[i], x[pen.indices()[i]]);
            let u2: f64 = (0..D).map(|d| (y[d] - p[d]).powi(2)).sum();
            let v2: f64 = v.iter().map(|c| c * c).sum();
            let a2 = k / m * dt * dt;
            (
                0.5 * k * u2 + 0.5 * m * v2,
                0.5 * k * u2 + 0.5 * m * (1.0 - 0.25 * a2) * v2,
            )
        })
        .collect()
}

macro_rules! penalty_tests {
    ($m:ident, $d:literal) => {
        mod $m {
            use super::*;
            const D: usize = $d;

            /// Eight IB points; ghosts on five of them (in scrambled order) with different
            /// masses and stiffnesses, displaced from their points and moving.
            fn setup(seed: u64) -> (Vec<[f64; D]>, PenaltyMass<D>) {
                let mut rng = seeded(seed);
                let x: Vec<[f64; D]> = (0..8).map(|_| point(&mut rng, -1.0, 1.0)).collect();
                let ghosts = [6, 1, 4, 7, 3]
                    .iter()
                    .map(|&index| Ghost {
                        index,
                        mass: rng.random_range(0.5..2.0),
                        stiffness: rng.random_range(50.0..200.0),
                    })
                    .collect();
                let mut pen = PenaltyMass::from_ghosts(&x, ghosts).unwrap();
                let y: Vec<[f64; D]> = pen
                    .positions()
                    .iter()
                    .map(|p| {
                        let r: [f64; D] = point(&mut rng, -0.01, 0.01);
                        std::array::from_fn(|d| p[d] + r[d])
                    })
                    .collect();
                let v: Vec<[f64; D]> = (0..5).map(|_| point(&mut rng, -0.1, 0.1)).collect();
                pen.set_ghost_state(&y, &v).unwrap();
                (x, pen)
            }

            /// The exact discrete solution of the scheme with `X` fixed, per ghost.
            fn discrete_solution(
                pen: &PenaltyMass<D>,
                x: &[[f64; D]],
                u0: &[[f64; D]],
                v0: &[[f64; D]],
                dt: f64,
                n: usize,
            ) -> Vec<([f64; D], [f64; D])> {
                (0..pen.ghost_count())
                    .map(|i| {
                        let w = (pen.stiffnesses()[i] / pen.masses()[i]).sqrt();
                        let a = w * dt;
                        let theta = 2.0 * (0.5 * a).asin();
                        let s = (1.0 - 0.25 * a * a).sqrt();
                        let (c, sn) = ((n as f64 * theta).cos(), (n as f64 * theta).sin());
                        let p = x[pen.indices()[i]];
                        let y = std::array::from_fn(|d| {
                            p[d] + u0[i][d] * c + v0[i][d] / w * s * sn
                        });
                        let v = std::array::from_fn(|d| v0[i][d] * c - u0[i][d] * w * sn / s);
                        (y, v)
                    })
                    .collect()
            }

            fn offsets(pen: &PenaltyMass<D>, x: &[[f64; D]]) -> Vec<[f64; D]> {
                pen.indices()
                    .iter()
                    .zip(pen.positions())
                    .map(|(&k, y)| std::array::from_fn(|d| y[d] - x[k][d]))
                    .collect()
            }

            /// With `X` fixed the ghosts follow the scheme's exact solution (frequency
            /// `(2/dt) asin(omega dt / 2)` and the amplitude factor `sqrt(1 - a^2/4)`) to
            /// round-off, for `omega dt` from 0.3 to 1.9.
            #[test]
            fn fixed_point_matches_exact_discrete_solution() {
                let (x, mut pen) = setup(1 + D as u64);
                let u0 = offsets(&pen, &x);
                let v0 = pen.velocities().to_vec();
                // omega ranges over a factor 2 at most, so omega dt in [~0.3, 1.9].
                let dt = 0.95 * pen.max_stable_dt();
                let n = 2000;
                let (mut worst_y, mut worst_v, mut worst_continuum) = (0.0f64, 0.0f64, 0.0f64);
                for k in 1..=n {
                    step(&mut pen, &x, [0.0; D], dt);
                    if k % 100 == 0 {
                        let exact = discrete_solution(&pen, &x, &u0, &v0, dt, k);
                        let t = k as f64 * dt;
                        for (i, (ye, ve)) in exact.iter().enumerate() {
                            let w = (pen.stiffnesses()[i] / pen.masses()[i]).sqrt();
                            let p = x[pen.indices()[i]];
                            for d in 0..D {
                                let y = pen.positions()[i][d];
                                worst_y = worst_y.max((y - ye[d]).abs());
                                worst_v = worst_v.max((pen.velocities()[i][d] - ve[d]).abs() / w);
                                let yc = p[d] + u0[i][d] * (w * t).cos() + v0[i][d] / w * (w * t).sin();
                                worst_continuum = worst_continuum.max((y - yc).abs());
                            }
                        }
                    }
                }
                // Round-off: each step rounds Y (|Y| <= ~1) by ~eps, so after n steps the
                // positions are off by at most ~n eps; V / omega sees the same absolute error.
                let tol = n as f64 * f64::EPSILON;
                assert!(worst_y < tol && worst_v < tol, "deviation: Y {worst_y:e}, V/omega {worst_v:e}");
                // Control: at this dt the continuum solution is off by the amplitude (~0.01).
                assert!(worst_continuum > 1e-3, "{worst_continuum:e}");
                eprintln!("{D}D: discrete {worst_y:e} {worst_v:e}, continuum {worst_continuum:e}");
            }

            /// For small dt the ghost approaches the continuum oscillator
            /// `u(t) = u0 cos(omega t) + v0/omega sin(omega t)` at second order.
            #[test]
            fn converges_to_continuum_at_second_order() {
                let (x, pen0) = setup(11 + D as u64);
                let u0 = offsets(&pen0, &x);
                let v0 = pen0.velocities().to_vec();
                let period = 2.0 * std::f64::consts::PI / pen0.natural_frequency();
                let t_end = 3.0 * period;
                let mut errors = Vec::new();
                for n in [200usize, 400, 800, 1600] {
                    let mut pen = pen0.clone();
                    let dt = t_end / n as f64;
                    for _ in 0..n {
                        step(&mut pen, &x, [0.0; D], dt);
                    }
                    let mut err = 0.0f64;
                    for i in 0..pen.ghost_count() {
                        let w = (pen.stiffnesses()[i] / pen.masses()[i]).sqrt();
                        let p = x[pen.indices()[i]];
                        for d in 0..D {
                            let ue = u0[i][d] * (w * t_end).cos() + v0[i][d] / w * (w * t_end).sin();
                            err = err.max((pen.positions()[i][d] - p[d] - ue).abs());
                        }
                    }
                    errors.push(err);
                }
                eprintln!("{D}D: errors at n = 200..1600: {errors:?}");
                for e in errors.windows(2) {
                    let order = (e[0] / e[1]).log2();
                    assert!((order - 2.0).abs() < 0.05, "errors {errors:?}, order {order}");
                }
            }

            /// Slightly below `max_stable_dt` the energy stays below `E0 / (1 - a^2/4)` and the
            /// invariant `H` is conserved to round-off; slightly above, the fastest ghost's
            /// energy grows by `lambda^2` per step with
            /// `lambda = (a^2 - 2 + a sqrt(a^2 - 4)) / 2`, the slower ones stay bounded.
            #[test]
            fn stable_below_limit_unstable_above() {
                let (x, pen0) = setup(21 + D as u64);
                let fastest = (0..pen0.ghost_count())
                    .max_by(|&i, &j| {
                        let wi = pen0.stiffnesses()[i] / pen0.masses()[i];
                        let wj = pen0.stiffnesses()[j] / pen0.masses()[j];
                        wi.total_cmp(&wj)
                    })
                    .unwrap();

                // Below: 0.99 of the limit, a = 1.98 for the fastest ghost.
                let mut pen = pen0.clone();
                let dt = 0.99 * pen.max_stable_dt();
                let e0 = energies(&pen, &x, dt);
                let mut max_ratio = 0.0f64;
                for _ in 0..5000 {
                    step(&mut pen, &x, [0.0; D], dt);
                    for (i, (e, h)) in energies(&pen, &x, dt).into_iter().enumerate() {
                        let a2 = pen.stiffnesses()[i] / pen.masses()[i] * dt * dt;
                        assert!((h - e0[i].1).abs() < 1e-12 * e0[i].0, "H drifts: {h} vs {}", e0[i].1);
                        assert!(e <= e0[i].0 / (1.0 - 0.25 * a2) * (1.0 + 1e-12));
                        max_ratio = max_ratio.max(e / e0[i].0);
                    }
                }
                // The bound is approached: the fastest ghost's energy swings by far more
                // than at small dt (1 / (1 - a^2/4) = 50 here).
                assert!(max_ratio > 10.0, "max E/E0 = {max_ratio}");

                // Above: 1.01 of the limit, a = 2.02 for the fastest ghost.
                let mut pen = pen0.clone();
                let dt = 1.01 * pen.max_stable_dt();
                let a = pen.natural_frequency() * dt;
                let lambda = (a * a - 2.0 + a * (a * a - 4.0).sqrt()) / 2.0;
                let e0 = energies(&pen, &x, dt);
                let mut e_prev = 0.0;
                for k in 1..=80 {
                    step(&mut pen, &x, [0.0; D], dt);
                    if k == 60 {
                        e_prev = energies(&pen, &x, dt)[fastest].0;
                    }
                }
                let es = energies(&pen, &x, dt);
                assert!(es[fastest].0 > 1e10 * e0[fastest].0, "no blow-up: {es:?}");
                let rate = (es[fastest].0 / e_prev).ln() / 20.0;
                let expected = 2.0 * lambda.ln();
                eprintln!("{D}D: max E/E0 below the limit {max_ratio}; growth rate above {rate} vs {expected}");
                assert!((rate - expected).abs() < 1e-6 * expected, "rate {rate} vs {expected}");
                for (i, (e, _)) in es.iter().enumerate() {
                    let a2 = pen.stiffnesses()[i] / pen.masses()[i] * dt * dt;
                    if a2 < 3.9 {
                        assert!(*e <= e0[i].0 / (1.0 - 0.25 * a2) * (1.0 + 1e-12));
                    }
                }
            }

            /// With `X` following the ghosts the spring force vanishes and the midpoint rule
            /// integrates the constant acceleration exactly: `Y = Y0 + V0 t + g t^2/2`, at any
            /// dt (even above the spring's stability limit).
            #[test]
            fn free_fall_is_exact() {
                let (mut x, mut pen) = setup(31 + D as u64);
                let y0 = pen.positions().to_vec();
                let v0 = pen.velocities().to_vec();
                let g: [f64; D] = std::array::from_fn(|d| if d == D - 1 { -9.81 } else { 0.5 });
                let dt = 3.0 * pen.max_stable_dt();
                let n = 400;
                let mut f = vec![[0.0; D]; x.len()];
                for k in 1..=n {
                    pen.predict(dt);
                    following(&pen, &mut x);
                    pen.accumulate_force(&x, &mut f);
                    pen.finish(&x, g, dt);
                    let t = k as f64 * dt;
                    for i in 0..pen.ghost_count() {
                        for d in 0..D {
                            let ye = y0[i][d] + v0[i][d] * t + 0.5 * g[d] * t * t;
                            let ve = v0[i][d] + g[d] * t;
                            let scale = 1.0 + 0.5 * g[d].abs() * t * t;
                            assert!((pen.positions()[i][d] - ye).abs() < 1e-14 * k as f64 * scale);
                            assert!((pen.velocities()[i][d] - ve).abs() < 1e-14 * k as f64 * (1.0 + g[d].abs() * t));
                        }
                    }
                }
                assert!(f.iter().flatten().all(|&c| c == 0.0), "spring force should vanish");
            }

            /// Per step, `sum M V^{n+1} - sum M V^n = dt (-sum F_fluid + M_total g)` with
            /// `F_fluid` the force `accumulate_force` gives at the same `X^{n+1/2}`: what the
            /// springs push into the fluid, the ghosts lose.
            #[test]
            fn momentum_bookkeeping() {
                let (x0, mut pen) = setup(41 + D as u64);
                let mut rng = seeded(42 + D as u64);
                let g: [f64; D] = std::array::from_fn(|d| if d == 0 { -9.81 } else { 1.0 });
                let dt = 0.5 * pen.max_stable_dt();
                let mut f = vec![[0.0; D]; x0.len()];
                for _ in 0..200 {
                    // The IB points wander, as they would with the fluid.
                    let x: Vec<[f64; D]> = x0
                        .iter()
                        .map(|p| {
                            let r: [f64; D] = point(&mut rng, -0.02, 0.02);
                            std::array::from_fn(|d| p[d] + r[d])
                        })
                        .collect();
                    let p0 = pen.momentum();
                    pen.predict(dt);
                    f.iter_mut().for_each(|fk| *fk = [0.0; D]);
                    pen.accumulate_force(&x, &mut f);
                    pen.finish(&x, g, dt);
                    let p1 = pen.momentum();
                    let m = pen.total_mass();
                    for d in 0..D {
                        let sum_f: f64 = f.iter().map(|fk| fk[d]).sum();
                        let scale: f64 = f.iter().map(|fk| fk[d].abs()).sum::<f64>()
                            + m * g[d].abs()
                            + pen.momentum()[d].abs() / dt;
                        let lhs = p1[d] - p0[d];
                        let rhs = dt * (-sum_f + m * g[d]);
                        assert!((lhs - rhs).abs() < 1e-14 * dt * scale, "{lhs} vs {rhs}");
                    }
                }
            }

            /// The force is `-dE/dX` of the spring energy, before and after `predict`, and
            /// touches only the tied points.
            #[test]
            fn force_is_negative_energy_gradient() {
                let (x, mut pen) = setup(51 + D as u64);
                assert!(gradient_error(&pen, &x, 0.0) < 1e-7);
                pen.predict(0.1 * pen.max_stable_dt());
                assert!(gradient_error(&pen, &x, 0.0) < 1e-7);
                assert_eq!(pen.stiffness_bound(0.0), pen.stiffnesses().iter().copied().fold(0.0, f64::max));
                let mut f = vec![[1.0; D]; x.len()];
                pen.accumulate_force(&x, &mut f);
                for (k, fk) in f.iter().enumerate() {
                    let tied = pen.indices().contains(&k);
                    assert_eq!(fk.iter().all(|&c| c == 1.0), !tied, "point {k}");
                }
            }

            /// Restoring a checkpoint and stepping on reproduces the uninterrupted run
            /// bit for bit.
            #[test]
            fn checkpoint_restart_is_exact() {
                let (x, mut pen) = setup(61 + D as u64);
                let g: [f64; D] = std::array::from_fn(|d| d as f64 - 1.0);
                let dt = 0.3 * pen.max_stable_dt();
                for _ in 0..50 {
                    step(&mut pen, &x, g, dt);
                }
                let (y, v) = pen.ghost_state();
                let (y, v) = (y.to_vec(), v.to_vec());
                let (_, mut restarted) = setup(61 + D as u64);
                restarted.predict(dt); // a pending predict is cancelled by the restore
                restarted.set_ghost_state(&y, &v).unwrap();
                assert!(!restarted.is_predicted());
                for _ in 0..50 {
                    step(&mut pen, &x, g, dt);
                    step(&mut restarted, &x, g, dt);
                }
                assert_eq!(pen, restarted);
            }
        }
    };
}

penalty_tests!(d2, 2);
penalty_tests!(d3, 3);

#[test]
fn line_density_masses() {
    let pts: Vec<[f64; 2]> = (0..5).map(|k| [0.1 * k as f64, 0.0]).collect();
    let (rho, ds) = (4e-4, 0.1);
    let full = PenaltyMass::from_line_density(&pts, rho, ds, CurveEnds::Full, 1e4).unwrap();
    assert!(full.masses().iter().all(|&m| m == rho * ds));
    assert!((full.total_mass() - 5.0 * rho * ds).abs() < 1e-18);
    let half = PenaltyMass::from_line_density(&pts, rho, ds, CurveEnds::Half, 1e4).unwrap();
    assert_eq!(half.masses()[0], 0.5 * rho * ds);
    assert_eq!(half.masses()[4], 0.5 * rho * ds);
    assert_eq!(half.masses()[2], rho * ds);
    assert!((half.total_mass() - 4.0 * rho * ds).abs() < 1e-18);
    assert_eq!(half.indices(), &[0, 1, 2, 3, 4]);
    // IBAMR ex3: M = 4e-4 * 0.015 = 6e-6, K = 1e4, omega = sqrt(K / M) = 4.08e4 rad/s.
    let ex3 = PenaltyMass::<2>::from_line_density(&pts, 4e-4, 0.015, CurveEnds::Full, 1e4).unwrap();
    assert!((ex3.natural_frequency() - (1e4f64 / 6e-6).sqrt()).abs() < 1e-9);
    assert!((ex3.natural_frequency() - 4.08e4).abs() < 0.01e4);
    assert!((ex3.max_stable_dt() - 2.0 / ex3.natural_frequency()).abs() < 1e-20);
}

#[test]
fn initial_state_and_diagnostics() {
    let pts = vec![[0.0, 0.0, 0.0], [1.0, 2.0, 3.0], [4.0, 5.0, 6.0]];
    let pen = PenaltyMass::at_points(&[2, 0], &pts, 2.0, 8.0)
        .unwrap()
        .with_velocity([1.0, 0.0, -1.0])
        .unwrap();
    assert_eq!(pen.ghost_count(), 2);
    assert_eq!(pen.positions(), &[pts[2], pts[0]]);
    assert_eq!(pen.force_positions(), pen.positions());
    assert_eq!(pen.momentum(), [4.0, 0.0, -4.0]);
    assert_eq!(pen.kinetic_energy(), 4.0);
    assert_eq!(pen.natural_frequency(), 2.0);
    assert_eq!(pen.max_stable_dt(), 1.0);
    assert_eq!(pen.spring_energy(&pts), 0.0);
    let mut x = pts.clone();
    x[2][1] += 0.5;
    assert_eq!(pen.spring_energy(&x), 0.5 * 8.0 * 0.25);
    assert_eq!(pen.max_index(), Some(2));
    assert!(!pen.is_internal());
}

fn ghost(index: usize, mass: f64, stiffness: f64) -> Ghost {
    Ghost {
        index,
        mass,
        stiffness,
    }
}

#[test]
fn rejects_bad_input() {
    let pts = vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]];
    let bad_value = |g: Vec<Ghost>, field: &str, allowed: &str| {
        let err = PenaltyMass::from_ghosts(&pts, g).unwrap_err();
        match &err {
            StructureError::InvalidValue { field: f, .. } => assert_eq!(f, field, "{err}"),
            other => panic!("{other}"),
        }
        assert!(err.to_string().contains(allowed), "{err}");
    };
    for m in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        bad_value(
            vec![ghost(0, 1.0, 1.0), ghost(1, m, 1.0)],
            "ghosts[1].mass",
            "> 0",
        );
    }
    for k in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        bad_value(vec![ghost(2, 1.0, k)], "ghosts[0].stiffness", "> 0");
    }
    let err =
        PenaltyMass::from_ghosts(&pts, vec![ghost(0, 1.0, 1.0), ghost(3, 1.0, 1.0)]).unwrap_err();
    assert_eq!(
        err,
        StructureError::IndexOutOfRange {
            field: "ghosts[1].index".into(),
            index: 3,
            len: 3
        }
    );
    let err =
        PenaltyMass::from_ghosts(&pts, vec![ghost(1, 1.0, 1.0), ghost(1, 2.0, 1.0)]).unwrap_err();
    assert!(
        matches!(err, StructureError::RepeatedIndex { index: 1, ref field } if field.starts_with("ghosts[1].index")),
        "{err}"
    );
    // The all-points constructor names its own arguments.
    let err = PenaltyMass::new(&pts, vec![1.0, 1.0], 1.0).unwrap_err();
    assert_eq!(
        err,
        StructureError::InvalidCount {
            field: "masses.len()".into(),
            value: 2,
            allowed: "exactly 3 (one per point)".into()
        }
    );
    let err = PenaltyMass::new(&pts, vec![1.0, 1.0, -2.0], 1.0).unwrap_err();
    assert!(err.to_string().starts_with("masses[2] = -2"), "{err}");
    let err = PenaltyMass::new(&pts, vec![1.0; 3], f64::NAN).unwrap_err();
    assert!(err.to_string().starts_with("stiffness = NaN"), "{err}");
    let err = PenaltyMass::at_points(&[0, 5], &pts, 1.0, 1.0).unwrap_err();
    assert!(err.to_string().starts_with("indices[1] = 5"), "{err}");
    assert!(PenaltyMass::at_points(&[0], &pts, 0.0, 1.0).is_err());
    let err = PenaltyMass::<2>::from_ghosts(&pts, vec![]).unwrap_err();
    assert!(
        matches!(err, StructureError::InvalidCount { value: 0, .. }),
        "{err}"
    );
    assert!(PenaltyMass::at_points(&[0, 2, 0], &pts, 1.0, 1.0).is_err());
    assert!(PenaltyMass::<2>::new(&[], vec![], 1.0).is_err());
    let nan_pts = vec![[0.0, 0.0], [f64::NAN, 0.0]];
    let err = PenaltyMass::at_points(&[1], &nan_pts, 1.0, 1.0).unwrap_err();
    assert!(err.to_string().contains("points[1][0]"), "{err}");
    // The untied NaN point is not the penalty model's business.
    assert!(PenaltyMass::at_points(&[0], &nan_pts, 1.0, 1.0).is_ok());

    // Line density.
    for (rho, ds, field) in [
        (0.0, 0.1, "density"),
        (1.0, -0.1, "ds"),
        (f64::NAN, 0.1, "density"),
    ] {
        let err = PenaltyMass::from_line_density(&pts, rho, ds, CurveEnds::Half, 1.0).unwrap_err();
        assert!(err.to_string().starts_with(field), "{err}");
    }
    assert!(PenaltyMass::from_line_density(&pts[..1], 1.0, 0.1, CurveEnds::Full, 1.0).is_err());
    assert!(PenaltyMass::from_line_density(&pts, 1.0, 0.1, CurveEnds::Full, 0.0).is_err());

    // Velocities and checkpoint state.
    let pen = PenaltyMass::at_points(&[0, 2], &pts, 1.0, 1.0).unwrap();
    assert!(pen.clone().with_velocity([0.0, f64::NAN]).is_err());
    let mut p = pen.clone();
    let err = p
        .set_ghost_state(&[[0.0; 2]; 3], &[[0.0; 2]; 2])
        .unwrap_err();
    assert_eq!(
        err,
        StructureError::InvalidCount {
            field: "positions.len()".into(),
            value: 3,
            allowed: "exactly 2 (one per ghost)".into()
        }
    );
    assert!(p.set_ghost_state(&[[0.0; 2]; 2], &[[0.0; 2]; 1]).is_err());
    let err = p
        .set_ghost_state(&[[0.0; 2]; 2], &[[0.0, 0.0], [0.0, f64::INFINITY]])
        .unwrap_err();
    assert!(err.to_string().contains("velocities[1][1]"), "{err}");
    assert_eq!(p, pen, "a rejected state leaves the object unchanged");
}

#[test]
#[should_panic(expected = "without a pending predict")]
fn finish_needs_predict() {
    let pts = [[0.0, 0.0]];
    let mut pen = PenaltyMass::new(&pts, vec![1.0], 1.0).unwrap();
    pen.finish(&pts, [0.0, 0.0], 0.1);
}

#[test]
#[should_panic(expected = "differs from the predict's dt")]
fn finish_needs_the_predicted_dt() {
    let pts = [[0.0, 0.0]];
    let mut pen = PenaltyMass::new(&pts, vec![1.0], 1.0).unwrap();
    pen.predict(0.1);
    pen.finish(&pts, [0.0, 0.0], 0.2);
}

#[test]
#[should_panic(expected = "predict called twice")]
fn predict_twice_panics() {
    let pts = [[0.0, 0.0]];
    let mut pen = PenaltyMass::new(&pts, vec![1.0], 1.0).unwrap();
    pen.predict(0.1);
    pen.predict(0.1);
}

#[test]
#[should_panic(expected = "expected > 0")]
fn predict_rejects_bad_dt() {
    let pts = [[0.0, 0.0]];
    let mut pen = PenaltyMass::new(&pts, vec![1.0], 1.0).unwrap();
    pen.predict(-0.1);
}
