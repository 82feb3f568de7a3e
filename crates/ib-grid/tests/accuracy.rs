//! Second-order accuracy of every operator on a smooth periodic field, D = 2 and 3.
//!
//! Errors are max norms against the exact derivatives of `common::Trig`, on `[0, 2 pi]^D`
//! with 3 grids refined by 2, fine enough for the field (|k| h <= 0.6) to be in the asymptotic
//! range; every observed order must be at least 1.9. The limited upwind form is the exception
//! (first order where its limiter clips smooth extrema), and the leading error of `Upwind3` is
//! checked term by term on a field where it is known in closed form.

mod common;

use common::{Trig, box_grid, orders};
use ib_grid::norms::{cell_error, face_error, vector_error};
use ib_grid::ops::{
    AdvectionForm, advection, divergence, gradient, laplacian_cell, laplacian_vector, vorticity,
};
use ib_grid::{CellField, FaceVector, Grid};

/// The field sampled on the faces, one component at a time.
fn face_vector<const D: usize>(g: &Grid<D>, t: &Trig<D>) -> FaceVector<D> {
    let mut u = FaceVector::zeros(g);
    for d in 0..D {
        *u.component_mut(d) = ib_grid::FaceField::from_fn(g, d, |x| t.value_d(d, x));
    }
    u
}

/// Errors of one operator on the grids of `ns`.
fn study<const D: usize>(ns: &[usize], err: impl Fn(&Grid<D>, &Trig<D>) -> f64) -> Vec<f64> {
    let t = Trig::<D>::new();
    ns.iter().map(|&n| err(&box_grid([n; D]), &t)).collect()
}

#[track_caller]
fn assert_second_order(name: &str, errors: &[f64]) {
    let o = orders(errors);
    println!("{name}: errors {errors:?}, orders {o:?}");
    assert!(
        o.iter().all(|&p| p >= 1.9),
        "{name}: errors {errors:?}, orders {o:?}"
    );
}

macro_rules! accuracy_tests {
    ($m:ident, $d:literal, $ns:expr) => {
        mod $m {
            use super::*;
            const D: usize = $d;

            #[test]
            fn divergence_is_second_order() {
                let e = study::<D>(&$ns, |g, t| {
                    let u = face_vector(g, t);
                    let mut du = CellField::zeros(g);
                    divergence(g, &u, &mut du);
                    cell_error(g, &du, |x| t.divergence(x)).linf
                });
                assert_second_order("divergence", &e);
            }

            #[test]
            fn gradient_is_second_order() {
                let e = study::<D>(&$ns, |g, t| {
                    let p = CellField::from_fn(g, |x| t.value_d(0, x));
                    let mut gp = FaceVector::zeros(g);
                    gradient(g, &p, &mut gp);
                    vector_error(g, &gp, |x| t.grad_d(0, x)).linf
                });
                assert_second_order("gradient", &e);
            }

            #[test]
            fn laplacians_are_second_order() {
                let e = study::<D>(&$ns, |g, t| {
                    let p = CellField::from_fn(g, |x| t.value_d(D - 1, x));
                    let mut lp = CellField::zeros(g);
                    laplacian_cell(g, &p, &mut lp);
                    cell_error(g, &lp, |x| t.laplacian_d(D - 1, x)).linf
                });
                assert_second_order("laplacian_cell", &e);
                let e = study::<D>(&$ns, |g, t| {
                    let u = face_vector(g, t);
                    let mut lu = FaceVector::zeros(g);
                    laplacian_vector(g, &u, &mut lu);
                    (0..D)
                        .map(|d| face_error(g, lu.component(d), |x| t.laplacian_d(d, x)).linf)
                        .fold(0.0, f64::max)
                });
                assert_second_order("laplacian_vector", &e);
            }

            #[test]
            fn every_advection_form_is_second_order_for_its_target() {
                type Target = fn(&Trig<D>, usize, [f64; D]) -> f64;
                let cases: [(AdvectionForm, Target); 4] = [
                    (AdvectionForm::Advective, |t, d, x| t.advective_d(d, x)),
                    (AdvectionForm::Conservative, |t, d, x| {
                        t.conservative_d(d, x)
                    }),
                    (AdvectionForm::SkewSymmetric, |t, d, x| {
                        t.advective_d(d, x) + 0.5 * t.value_d(d, x) * t.divergence(x)
                    }),
                    (AdvectionForm::Upwind3, |t, d, x| t.conservative_d(d, x)),
                ];
                for (form, target) in cases {
                    let e = study::<D>(&$ns, |g, t| {
                        let u = face_vector(g, t);
                        let mut nu = FaceVector::zeros(g);
                        advection(g, &u, form, &mut nu);
                        (0..D)
                            .map(|d| face_error(g, nu.component(d), |x| target(t, d, x)).linf)
                            .fold(0.0, f64::max)
                    });
                    assert_second_order(&format!("{form:?}"), &e);
                }
            }

            #[test]
            fn the_limited_upwind_form_is_first_order_at_clipped_extrema() {
                let (mut linf, mut l2) = (Vec::new(), Vec::new());
                for n in $ns {
                    let (g, t) = (box_grid([n; D]), Trig::<D>::new());
                    let u = face_vector(&g, &t);
                    let mut nu = FaceVector::zeros(&g);
                    advection(&g, &u, AdvectionForm::Upwind3Limited, &mut nu);
                    let e =
                        vector_error(&g, &nu, |x| std::array::from_fn(|d| t.conservative_d(d, x)));
                    linf.push(e.linf);
                    l2.push(e.l2);
                }
                let (oi, o2) = (orders(&linf), orders(&l2));
                println!("Upwind3Limited: max {linf:?} orders {oi:?}; L2 {l2:?} orders {o2:?}");
                // first order in max norm (the clipped faces), better in L2 (they are few)
                assert!(
                    oi.iter().all(|&o| o > 0.8) && o2.iter().all(|&o| o > 1.3),
                    "{oi:?} {o2:?}"
                );
            }

            #[test]
            fn the_leading_error_of_upwind3_is_the_centred_one_plus_the_upwind_hyperviscosity() {
                // u = (U, v(x_0), 0): N_1 = U v' exactly, and the scheme gives
                // U (v' + h^2 v''' / 24) + |U| h^3 v'''' / 16 + O(h^4): the midpoint difference of
                // the centred cubic and the upwind term. N_0 (and N_2) vanish.
                let v = |x: f64, k: usize| {
                    let s = x + 0.3;
                    [s.sin(), s.cos(), -s.sin(), -s.cos()][k % 4]
                };
                for big_u in [1.7, -0.6] {
                    let mut rel = Vec::new();
                    for n in [16, 32, 64] {
                        let g = box_grid([n; D]);
                        let h = g.h();
                        let u = FaceVector::from_fn(&g, |x| {
                            std::array::from_fn(|d| match d {
                                0 => big_u,
                                1 => v(x[0], 0),
                                _ => 0.0,
                            })
                        });
                        let mut nu = FaceVector::zeros(&g);
                        advection(&g, &u, AdvectionForm::Upwind3, &mut nu);
                        let model = |x: [f64; D]| {
                            big_u * (v(x[0], 1) + h * h * v(x[0], 3) / 24.0)
                                + big_u.abs() * h.powi(3) * v(x[0], 4) / 16.0
                        };
                        let e = face_error(&g, nu.component(1), model).linf;
                        rel.push(e / (big_u.abs() * h.powi(3) / 16.0));
                        assert!(nu.component(0).max_abs() == 0.0);
                    }
                    println!("U = {big_u}: |N_1 - model| / (|U| h^3 / 16) = {rel:?}");
                    // the remainder is O(h^4): relative to the h^3 term it halves per refinement
                    assert!(
                        rel[0] < 0.2 && rel.windows(2).all(|w| w[1] < 0.55 * w[0]),
                        "{rel:?}"
                    );
                }
            }

            #[test]
            fn vorticity_is_second_order() {
                let ncomp = if D == 2 { 1 } else { 3 };
                for c in 0..ncomp {
                    let e = study::<D>(&$ns, |g, t| {
                        let u = face_vector(g, t);
                        let w = vorticity(g, &u);
                        cell_error(g, &w[c], |x| t.curl_c(c, x)).linf
                    });
                    assert_second_order(&format!("vorticity {c}"), &e);
                }
            }
        }
    };
}

accuracy_tests!(d2, 2, [32, 64, 128]);
accuracy_tests!(d3, 3, [16, 32, 64]);
