//! The operators on grids with bounded axes: the general path against the row path on periodic
//! grids, and the exact discrete identities with walls, inflow and outflow (round-off level).

mod common;

use common::{
    box_grid, discrete_curl_field, div_grad_and_laplacian, random_cell, random_vector, seeded,
};
use ib_grid::ops::{
    self, AdvectionForm, advection, divergence, face_to_cell, general, gradient, inner_product,
    kinetic_energy, laplacian_cell, laplacian_vector, vorticity,
};
use ib_grid::{Boundary, CellField, FaceField, FaceVector, Grid, Side, multi_index};

const EPS: f64 = f64::EPSILON;
const FORMS: [AdvectionForm; 3] = [
    AdvectionForm::Advective,
    AdvectionForm::Conservative,
    AdvectionForm::SkewSymmetric,
];

fn bounded(lower: Side, upper: Side) -> Boundary {
    Boundary::Bounded { lower, upper }
}

/// A grid of `n` cells of side `1 / n[0]` with boundary `b[d]` on axis `d`.
fn grid<const D: usize>(n: [usize; D], b: [Boundary; D]) -> Grid<D> {
    Grid::new(n, 1.0 / n[0] as f64, [0.0; D], b).unwrap()
}

/// The boundary mixes the identities are checked on: walls only (Neumann pressure), walls with
/// a periodic axis, and an inflow-outflow axis.
fn mixes<const D: usize>() -> Vec<[Boundary; D]> {
    let (ns, fs, p) = (
        Boundary::walls(Side::NoSlip),
        Boundary::walls(Side::FreeSlip),
        Boundary::Periodic,
    );
    let io = bounded(Side::Inflow, Side::Outflow);
    let oo = bounded(Side::Outflow, Side::NoSlip);
    [
        [ns, fs, ns],
        [p, ns, fs],
        [io, p, ns],
        [ns, oo, p],
        [io, oo, fs],
    ]
    .into_iter()
    .map(|m| std::array::from_fn(|d| m[d]))
    .collect()
}

/// Zeroes the boundary faces of prescribed sides (the fields the adjoint identity is about).
fn zero_prescribed<const D: usize>(g: &Grid<D>, u: &mut FaceVector<D>) {
    for d in 0..D {
        let f = u.component_mut(d);
        let s = f.shape();
        for (k, v) in f.as_mut_slice().iter_mut().enumerate() {
            if g.prescribed_face(d, multi_index(s, k)[d]) {
                *v = 0.0;
            }
        }
    }
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

fn vec_diff<const D: usize>(a: &FaceVector<D>, b: &FaceVector<D>) -> f64 {
    (0..D).fold(0.0, |m, d| {
        m.max(max_diff(
            a.component(d).as_slice(),
            b.component(d).as_slice(),
        ))
    })
}

fn cell_dot<const D: usize>(a: &CellField<D>, b: &CellField<D>, dv: f64) -> f64 {
    a.as_slice()
        .iter()
        .zip(b.as_slice())
        .map(|(x, y)| x * y)
        .sum::<f64>()
        * dv
}

/// True when cell (or tangential face) index `i` touches a bounded side of axis `d` for which
/// `pick` holds.
fn touches<const D: usize>(g: &Grid<D>, i: [usize; D], pick: impl Fn(Side) -> bool) -> bool {
    (0..D).any(|d| {
        let b = g.boundary(d);
        (i[d] == 0 && b.side(false).is_some_and(&pick))
            || (i[d] + 1 == g.n()[d] && b.side(true).is_some_and(&pick))
    })
}

macro_rules! bounded_tests {
    ($m:ident, $d:literal, $n:expr) => {
        mod $m {
            use super::*;
            const D: usize = $d;

            #[test]
            fn the_general_path_equals_the_row_path_on_periodic_grids() {
                let g = box_grid::<D>($n);
                let mut rng = seeded(11);
                let (p, u) = (random_cell(&g, &mut rng), random_vector(&g, &mut rng));
                let s = 64.0 * EPS / g.h();
                let (mut a, mut b) = (CellField::zeros(&g), CellField::zeros(&g));
                divergence(&g, &u, &mut a);
                general::divergence(&g, &u, &mut b);
                assert!(max_diff(a.as_slice(), b.as_slice()) <= s);
                laplacian_cell(&g, &p, &mut a);
                general::laplacian_cell(&g, &p, &mut b);
                assert!(max_diff(a.as_slice(), b.as_slice()) <= s / g.h());
                for d in 0..D {
                    face_to_cell(&g, u.component(d), &mut a);
                    general::face_to_cell(&g, u.component(d), &mut b);
                    assert!(max_diff(a.as_slice(), b.as_slice()) <= 4.0 * EPS);
                }
                let (mut x, mut y) = (FaceVector::zeros(&g), FaceVector::zeros(&g));
                gradient(&g, &p, &mut x);
                general::gradient(&g, &p, &mut y);
                assert!(vec_diff(&x, &y) <= s);
                laplacian_vector(&g, &u, &mut x);
                general::laplacian_vector(&g, &u, &mut y);
                assert!(vec_diff(&x, &y) <= s / g.h());
                for form in FORMS {
                    advection(&g, &u, form, &mut x);
                    general::advection(&g, &u, form, &mut y);
                    assert!(vec_diff(&x, &y) <= s, "{form:?}");
                    assert!(x.max_abs() > 0.1 / g.h());
                }
                for (wa, wb) in vorticity(&g, &u).iter().zip(&general::vorticity(&g, &u)) {
                    assert!(max_diff(wa.as_slice(), wb.as_slice()) <= s);
                }
            }

            #[test]
            fn div_grad_is_the_cell_laplacian_on_every_boundary_mix() {
                for b in mixes::<D>() {
                    let g = grid::<D>($n, b);
                    let p = random_cell(&g, &mut seeded(12));
                    let (dgp, lp) = div_grad_and_laplacian(&g, &p);
                    let scale = p.max_abs() / (g.h() * g.h());
                    let e = max_diff(dgp.as_slice(), lp.as_slice());
                    assert!(e <= 32.0 * EPS * scale, "{b:?}: {}", e / scale);
                    assert!(lp.max_abs() > 0.1 * scale);
                }
            }

            #[test]
            fn gradient_is_minus_the_adjoint_of_divergence_with_the_face_weights() {
                for b in mixes::<D>() {
                    let g = grid::<D>($n, b);
                    let mut rng = seeded(13);
                    let p = random_cell(&g, &mut rng);
                    let mut u = random_vector(&g, &mut rng);
                    zero_prescribed(&g, &mut u);
                    let mut gp = FaceVector::zeros(&g);
                    let mut du = CellField::zeros(&g);
                    gradient(&g, &p, &mut gp);
                    divergence(&g, &u, &mut du);
                    let dv = g.cell_volume();
                    let (lhs, rhs) = (inner_product(&g, &gp, &u), -cell_dot(&p, &du, dv));
                    let scale = (g.cell_count() * D) as f64 * dv / g.h();
                    assert!((lhs - rhs).abs() <= 1e3 * EPS * scale, "{b:?}: {lhs} {rhs}");
                    assert!(lhs.abs() > 1e-3 * scale / (g.cell_count() as f64).sqrt());
                    // With an outflow side the plain sum (weight 1 on its faces) is wrong.
                    let outflow = (0..D).any(|d| {
                        [false, true]
                            .iter()
                            .any(|&s| g.boundary(d).side(s) == Some(Side::Outflow))
                    });
                    if outflow {
                        let plain = gp.dot(&u, dv);
                        assert!((plain - rhs).abs() > 1e-3 * lhs.abs(), "{b:?}");
                    }
                }
            }

            #[test]
            fn curl_of_a_gradient_vanishes_away_from_sides_with_tangential_data() {
                for b in mixes::<D>() {
                    let g = grid::<D>($n, b);
                    let p = random_cell(&g, &mut seeded(14));
                    let mut gp = FaceVector::zeros(&g);
                    gradient(&g, &p, &mut gp);
                    let scale = p.max_abs() / (g.h() * g.h());
                    let (mut near, mut far) = (0.0f64, 0.0f64);
                    for w in vorticity(&g, &gp) {
                        for (k, v) in w.as_slice().iter().enumerate() {
                            let i = multi_index(g.n(), k);
                            if touches(&g, i, |s| s != Side::FreeSlip) {
                                near = near.max(v.abs());
                            } else {
                                far = far.max(v.abs());
                            }
                        }
                    }
                    assert!(far <= 32.0 * EPS * scale, "{b:?}: {}", far / scale);
                    // next to no-slip, inflow and outflow sides a gradient is not a valid field
                    // (on 2-cell axes the averaged edges can cancel)
                    assert!(
                        near > 1e-3 * scale || g.n().iter().any(|&n| n <= 2),
                        "{b:?}"
                    );
                }
                // free-slip walls and periodic axes only: zero everywhere
                let fs = Boundary::walls(Side::FreeSlip);
                let g = grid::<D>(
                    $n,
                    std::array::from_fn(|d| if d == 1 { Boundary::Periodic } else { fs }),
                );
                let p = random_cell(&g, &mut seeded(15));
                let mut gp = FaceVector::zeros(&g);
                gradient(&g, &p, &mut gp);
                let scale = p.max_abs() / (g.h() * g.h());
                for w in vorticity(&g, &gp) {
                    assert!(w.max_abs() <= 32.0 * EPS * scale);
                }
            }

            #[test]
            fn skew_symmetric_advection_conserves_energy_with_walls() {
                let (ns, fs, p) = (
                    Boundary::walls(Side::NoSlip),
                    Boundary::walls(Side::FreeSlip),
                    Boundary::Periodic,
                );
                for b in [[ns, p, fs], [p, fs, ns], [ns, ns, ns], [fs, fs, fs]] {
                    let g = grid::<D>($n, std::array::from_fn(|d| b[d]));
                    let mut rng = seeded(16);
                    // any field with zero normal velocity on the walls
                    let mut u = random_vector(&g, &mut rng);
                    zero_prescribed(&g, &mut u);
                    let mut nu = FaceVector::zeros(&g);
                    let scale = inner_product(&g, &u, &u) * u.max_abs() / g.h();
                    advection(&g, &u, AdvectionForm::SkewSymmetric, &mut nu);
                    let work = inner_product(&g, &u, &nu);
                    assert!(work.abs() <= 1e3 * EPS * scale, "{b:?}: {}", work / scale);
                    // a discretely divergence-free field: every form conserves energy
                    let u = discrete_curl_field(&g, &mut rng);
                    let mut du = CellField::zeros(&g);
                    divergence(&g, &u, &mut du);
                    assert!(du.max_abs() <= 64.0 * EPS * u.max_abs() / g.h());
                    let scale = inner_product(&g, &u, &u) * u.max_abs() / g.h();
                    for form in FORMS {
                        advection(&g, &u, form, &mut nu);
                        let work = inner_product(&g, &u, &nu);
                        assert!(
                            work.abs() <= 1e3 * EPS * scale,
                            "{b:?} {form:?}: {}",
                            work / scale
                        );
                        assert!(nu.max_abs() > 1e-2 * u.max_abs() * u.max_abs() / g.h());
                    }
                }
            }

            #[test]
            fn advection_does_not_conserve_energy_through_inflow_and_outflow() {
                let g = grid::<D>(
                    $n,
                    std::array::from_fn(|d| {
                        if d == 0 {
                            bounded(Side::Inflow, Side::Outflow)
                        } else {
                            Boundary::Periodic
                        }
                    }),
                );
                let u = FaceVector::from_fn(&g, |x| {
                    std::array::from_fn(|d| {
                        if d == 0 {
                            1.0 + 0.5 * (3.0 * x[1]).sin()
                        } else {
                            0.3 * (2.0 * x[0]).cos()
                        }
                    })
                });
                let mut nu = FaceVector::zeros(&g);
                advection(&g, &u, AdvectionForm::SkewSymmetric, &mut nu);
                let work = inner_product(&g, &u, &nu);
                let scale = inner_product(&g, &u, &u) * u.max_abs() / g.h();
                println!("outflow energy work / scale = {}", work / scale);
                assert!(work.abs() > 1e-3 * scale);
            }

            #[test]
            fn face_to_cell_averages_linear_fields_exactly_on_bounded_axes() {
                for b in mixes::<D>() {
                    let g = grid::<D>($n, b);
                    for d in 0..D {
                        let f = FaceField::from_fn(&g, d, |x| 1.0 + (d + 2) as f64 * x[d]);
                        let mut c = CellField::zeros(&g);
                        face_to_cell(&g, &f, &mut c);
                        for (k, v) in c.as_slice().iter().enumerate() {
                            let x = g.position(ib_grid::Location::Cell, multi_index(g.n(), k));
                            if !g.boundary(d).is_periodic()
                                || multi_index(g.n(), k)[d] + 1 < g.n()[d]
                            {
                                assert!((v - 1.0 - (d + 2) as f64 * x[d]).abs() < 1e-13);
                            }
                        }
                    }
                }
            }

            #[test]
            fn vorticity_of_a_solid_body_rotation_is_twice_its_rate_inside() {
                for b in mixes::<D>() {
                    let g = grid::<D>($n, b);
                    let omega = 1.7;
                    // rotation about the last axis in 3D, the plane (0, 1) in both
                    let u = FaceVector::from_fn(&g, |x| {
                        std::array::from_fn(|d| match d {
                            0 => -omega * (x[1] - 0.4),
                            1 => omega * (x[0] - 0.3),
                            _ => 0.0,
                        })
                    });
                    let w = vorticity(&g, &u);
                    let mut checked = 0;
                    for (c, wc) in w.iter().enumerate() {
                        let exact = if c + 1 == w.len() { 2.0 * omega } else { 0.0 };
                        for (k, v) in wc.as_slice().iter().enumerate() {
                            let i = multi_index(g.n(), k);
                            // off the walls, and the field does not wrap along a periodic axis
                            if (0..D).all(|d| i[d] > 0 && i[d] + 1 < g.n()[d]) {
                                assert!((v - exact).abs() < 1e-11, "{b:?} {c} {i:?} {v}");
                                checked += 1;
                            }
                        }
                    }
                    assert!(checked > 0 || g.n().iter().any(|&n| n <= 2));
                }
            }

            #[test]
            fn fields_energy_and_norms_on_bounded_grids() {
                for b in mixes::<D>() {
                    let g = grid::<D>($n, b);
                    let volume: f64 = g.lengths().iter().product();
                    for d in 0..D {
                        let f = FaceField::from_fn(&g, d, |x| x[d]);
                        let mut shape = g.n();
                        if !b[d].is_periodic() {
                            shape[d] += 1;
                            // the last face sits on the upper boundary
                            let mut i = [0; D];
                            i[d] = g.n()[d];
                            assert!((f.get(i) - g.lengths()[d]).abs() < 1e-14);
                        }
                        assert_eq!(f.shape(), shape);
                        assert_eq!(FaceVector::zeros(&g).component(d).shape(), shape);
                        // a uniform velocity: energy rho/2 |u|^2 volume, boundary faces halved
                        let mut u = FaceVector::zeros(&g);
                        u.component_mut(d).fill(2.0);
                        let ke = kinetic_energy(&g, &u, 3.0);
                        assert!(
                            (ke - 0.5 * 3.0 * 4.0 * volume).abs() < 1e-12 * ke,
                            "{b:?} {d}"
                        );
                        // a unit error has unit L1 norm per unit volume
                        let e = ib_grid::norms::face_error(&g, u.component(d), |_| 1.0);
                        assert!(
                            (e.l1 - volume).abs() < 1e-12 && (e.l2 - volume.sqrt()).abs() < 1e-12
                        );
                    }
                }
            }

            #[test]
            #[should_panic(expected = "fully periodic grids only")]
            fn row_functions_refuse_bounded_grids() {
                let g = grid::<D>($n, mixes::<D>()[1]);
                let u = FaceVector::zeros(&g);
                let mut row = vec![0.0; g.n()[D - 1]];
                ops::divergence_rows(&g, &u, &mut row, |_, _| {});
            }
        }
    };
}

bounded_tests!(d2, 2, [12, 10]);
bounded_tests!(d3, 3, [6, 8, 5]);
bounded_tests!(d2_tiny, 2, [2, 3]);
bounded_tests!(d3_tiny, 3, [2, 2, 3]);
