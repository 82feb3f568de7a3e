//! Exact discrete identities of the MAC operators on random periodic fields (round-off level).

mod common;

use common::{
    box_grid, discrete_curl_field, div_grad_and_laplacian, random_cell, random_vector, seeded,
};
use ib_grid::ops::{
    AdvectionForm, advection, divergence, gradient, kinetic_energy, laplacian_cell, laplacian_face,
    laplacian_vector, vorticity,
};
use ib_grid::{CellField, FaceVector};

const EPS: f64 = f64::EPSILON;

macro_rules! identity_tests {
    ($m:ident, $d:literal, $n:expr) => {
        mod $m {
            use super::*;

            #[test]
            fn div_grad_is_the_cell_laplacian() {
                let g = box_grid::<$d>($n);
                let mut rng = seeded(1);
                let p = random_cell(&g, &mut rng);
                let (dgp, lp) = div_grad_and_laplacian(&g, &p);
                let scale = p.max_abs() / (g.h() * g.h());
                let mut diff = dgp.clone();
                diff.axpy(-1.0, &lp);
                assert!(
                    diff.max_abs() <= 32.0 * EPS * scale,
                    "{}",
                    diff.max_abs() / scale
                );
                assert!(lp.max_abs() > 0.1 * scale);
            }

            #[test]
            fn gradient_is_minus_the_adjoint_of_divergence() {
                let g = box_grid::<$d>($n);
                let mut rng = seeded(2);
                let p = random_cell(&g, &mut rng);
                let u = random_vector(&g, &mut rng);
                let mut gp = FaceVector::zeros(&g);
                let mut du = CellField::zeros(&g);
                gradient(&g, &p, &mut gp);
                divergence(&g, &u, &mut du);
                let dv = g.cell_volume();
                let lhs = gp.dot(&u, dv);
                let rhs: f64 = p
                    .as_slice()
                    .iter()
                    .zip(du.as_slice())
                    .map(|(a, b)| a * b)
                    .sum::<f64>()
                    * dv;
                let scale = (g.cell_count() * $d) as f64 * dv / g.h();
                assert!((lhs + rhs).abs() <= 1e3 * EPS * scale, "{lhs} {rhs}");
                assert!(lhs.abs() > 1e-3 * scale / (g.cell_count() as f64).sqrt());
            }

            #[test]
            fn curl_of_a_gradient_vanishes_and_curl_fields_are_divergence_free() {
                let g = box_grid::<$d>($n);
                let mut rng = seeded(3);
                let p = random_cell(&g, &mut rng);
                let mut gp = FaceVector::zeros(&g);
                gradient(&g, &p, &mut gp);
                let w = vorticity(&g, &gp);
                assert_eq!(w.len(), if $d == 2 { 1 } else { 3 });
                let scale = p.max_abs() / (g.h() * g.h());
                for c in &w {
                    assert!(c.max_abs() <= 32.0 * EPS * scale, "{}", c.max_abs() / scale);
                }
                let u = discrete_curl_field(&g, &mut rng);
                let mut du = CellField::zeros(&g);
                divergence(&g, &u, &mut du);
                assert!(du.max_abs() <= 32.0 * EPS * u.max_abs() / g.h());
                // but the curl of a curl field is not zero
                assert!(
                    vorticity(&g, &u)
                        .iter()
                        .any(|c| c.max_abs() > 0.1 * u.max_abs() / g.h())
                );
            }

            #[test]
            fn face_and_vector_laplacians_agree_with_the_cell_laplacian() {
                let g = box_grid::<$d>($n);
                let mut rng = seeded(4);
                let u = random_vector(&g, &mut rng);
                let mut lu = FaceVector::zeros(&g);
                laplacian_vector(&g, &u, &mut lu);
                for d in 0..$d {
                    let mut c = CellField::zeros(&g);
                    c.as_mut_slice().copy_from_slice(u.component(d).as_slice());
                    let mut lc = CellField::zeros(&g);
                    laplacian_cell(&g, &c, &mut lc);
                    assert_eq!(lc.as_slice(), lu.component(d).as_slice());
                    let mut lf = u.component(d).clone();
                    laplacian_face(&g, u.component(d), &mut lf);
                    assert_eq!(lf.as_slice(), lu.component(d).as_slice());
                }
                // <L u, u> <= 0: the Laplacian is negative semi-definite
                assert!(lu.dot(&u, g.cell_volume()) < 0.0);
            }

            #[test]
            fn skew_symmetric_advection_conserves_energy_for_any_field() {
                let g = box_grid::<$d>($n);
                let mut rng = seeded(5);
                let u = random_vector(&g, &mut rng);
                let mut nu = FaceVector::zeros(&g);
                let dv = g.cell_volume();
                let scale = u.dot(&u, dv) * u.max_abs() / g.h();
                advection(&g, &u, AdvectionForm::SkewSymmetric, &mut nu);
                let work = u.dot(&nu, dv);
                assert!(work.abs() <= 1e3 * EPS * scale, "{}", work / scale);
                // the other two forms do not conserve energy for a field with divergence
                for form in [AdvectionForm::Advective, AdvectionForm::Conservative] {
                    advection(&g, &u, form, &mut nu);
                    assert!(u.dot(&nu, dv).abs() > 1e-6 * scale, "{form:?}");
                }
            }

            #[test]
            fn all_forms_agree_and_conserve_energy_for_a_divergence_free_field() {
                let g = box_grid::<$d>($n);
                let mut rng = seeded(6);
                let u = discrete_curl_field(&g, &mut rng);
                let dv = g.cell_volume();
                let scale = u.dot(&u, dv) * u.max_abs() / g.h();
                let mut skew = FaceVector::zeros(&g);
                advection(&g, &u, AdvectionForm::SkewSymmetric, &mut skew);
                for form in [AdvectionForm::Advective, AdvectionForm::Conservative] {
                    let mut nu = FaceVector::zeros(&g);
                    advection(&g, &u, form, &mut nu);
                    assert!(u.dot(&nu, dv).abs() <= 1e3 * EPS * scale, "{form:?}");
                    nu.axpy(-1.0, &skew);
                    let s = u.max_abs() * u.max_abs() / g.h();
                    assert!(
                        nu.max_abs() <= 1e3 * EPS * s,
                        "{form:?} {}",
                        nu.max_abs() / s
                    );
                }
                assert!(skew.max_abs() > 1e-2 * u.max_abs() * u.max_abs() / g.h());
            }

            #[test]
            fn conservative_advection_conserves_momentum() {
                let g = box_grid::<$d>($n);
                let mut rng = seeded(7);
                let u = random_vector(&g, &mut rng);
                let mut nu = FaceVector::zeros(&g);
                advection(&g, &u, AdvectionForm::Conservative, &mut nu);
                let scale = g.cell_count() as f64 * u.max_abs() * u.max_abs() / g.h();
                for d in 0..$d {
                    assert!(nu.component(d).sum().abs() <= 1e2 * EPS * scale);
                }
            }

            #[test]
            fn kinetic_energy_is_half_rho_u_squared() {
                let g = box_grid::<$d>($n);
                let mut u = FaceVector::zeros(&g);
                u.component_mut(0).fill(2.0);
                let volume: f64 = g.lengths().iter().product();
                let ke = kinetic_energy(&g, &u, 3.0);
                assert!((ke - 0.5 * 3.0 * 4.0 * volume).abs() < 1e-12 * ke);
            }
        }
    };
}

identity_tests!(d2, 2, [12, 10]);
identity_tests!(d3, 3, [6, 8, 5]);
identity_tests!(d2_tiny, 2, [2, 3]);
identity_tests!(d3_tiny, 3, [2, 2, 3]);
