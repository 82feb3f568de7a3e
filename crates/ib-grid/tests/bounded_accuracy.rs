//! Accuracy of the operators next to bounded sides, D = 2 and 3: measured orders over three
//! grids refined by 2 (max norm over all points, over the points off the first row at a
//! boundary, and the volume-weighted L2 norm).
//!
//! The linear ghost closures are exact for fields whose mirror extension is smooth (an even
//! pressure at a Neumann wall, an odd velocity at a no-slip wall); otherwise the wall row keeps a
//! local truncation error of `h p''' / 24` (pressure, first order) or `-u''_wall / 4`
//! (tangential velocity at a no-slip wall, order zero: the familiar boundary truncation error
//! of the linear ghost, which a solver still turns into a second-order solution).

mod common;

use common::orders;
use ib_grid::ops::{AdvectionForm, advection, gradient, laplacian_cell, laplacian_vector};
use ib_grid::{Boundary, CellField, FaceVector, Grid, Location, Side, multi_index};
use std::f64::consts::PI;

/// `[all points, off the boundary rows, L2]` errors of `values` at `loc` against `exact`,
/// skipping the boundary faces of prescribed sides (they hold data, not operator values).
fn errors<const D: usize>(
    g: &Grid<D>,
    loc: Location,
    values: &[f64],
    exact: impl Fn([f64; D]) -> f64,
) -> [f64; 3] {
    errors_off::<D>(g, loc, values, exact, 1)
}

/// [`errors`] with the middle entry over the points `rows` or more indices away from each end
/// of a bounded axis.
fn errors_off<const D: usize>(
    g: &Grid<D>,
    loc: Location,
    values: &[f64],
    exact: impl Fn([f64; D]) -> f64,
    rows: usize,
) -> [f64; 3] {
    let shape = g.shape(loc);
    let (mut all, mut inner, mut l2) = (0.0f64, 0.0f64, 0.0);
    for (k, v) in values.iter().enumerate() {
        let i = multi_index(shape, k);
        if let Location::Face(a) = loc
            && g.prescribed_face(a, i[a])
        {
            continue;
        }
        let e = (v - exact(g.position(loc, i))).abs();
        all = all.max(e);
        l2 += e * e * g.cell_volume();
        let boundary_row = (0..D)
            .any(|d| !g.boundary(d).is_periodic() && (i[d] < rows || i[d] + rows >= shape[d]));
        if !boundary_row {
            inner = inner.max(e);
        }
    }
    [all, inner, l2.sqrt()]
}

fn max3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|q| {
        if q == 2 {
            a[q].hypot(b[q])
        } else {
            a[q].max(b[q])
        }
    })
}

/// The three orders `[all, off the boundary rows, L2]` between consecutive grids.
fn study<const D: usize>(
    name: &str,
    ns: &[usize],
    err: impl Fn(usize) -> [f64; 3],
) -> Vec<[f64; 3]> {
    let e: Vec<[f64; 3]> = ns.iter().map(|&n| err(n)).collect();
    let o: Vec<[f64; 3]> = (0..2)
        .map(|i| std::array::from_fn(|q| orders(&[e[i][q], e[i + 1][q]])[0]))
        .collect();
    println!("{name} D={D}: errors [all, inner, L2] {e:?}, orders {o:?}");
    o
}

fn unit_grid<const D: usize>(n: usize, b: [Boundary; D]) -> Grid<D> {
    Grid::new([n; D], 1.0 / n as f64, [0.0; D], b).unwrap()
}

/// The channel: periodic along every axis but 1, no-slip walls at `y = 0, 1`.
fn channel<const D: usize>(n: usize) -> Grid<D> {
    unit_grid(
        n,
        std::array::from_fn(|d| {
            if d == 1 {
                Boundary::walls(Side::NoSlip)
            } else {
                Boundary::Periodic
            }
        }),
    )
}

/// A divergence-free no-slip channel field from `psi = sin(k x) f(y)`, `f = y^2 (1 - y)^2`
/// (`u_0 = psi_y`, `u_1 = -psi_x`), with `u_2 = cos(k x) y (1 - y)` in 3D; `k = 2 pi`.
/// Returns the value of component `a` and `[u_a, d_x u_a, d_y u_a, lap u_a]`.
fn channel_field(a: usize, x: &[f64]) -> [f64; 4] {
    let (k, y) = (2.0 * PI, x[1]);
    let (s, c) = ((k * x[0]).sin(), (k * x[0]).cos());
    let f = y * y * (1.0 - y) * (1.0 - y);
    let f1 = 2.0 * y * (1.0 - y) * (1.0 - 2.0 * y);
    let f2 = 2.0 * (1.0 - 6.0 * y + 6.0 * y * y);
    let f3 = 24.0 * y - 12.0;
    let (q, q1) = (y * (1.0 - y), 1.0 - 2.0 * y);
    match a {
        0 => [s * f1, k * c * f1, s * f2, s * (f3 - k * k * f1)],
        1 => [
            -k * c * f,
            k * k * s * f,
            -k * c * f1,
            -k * c * (f2 - k * k * f),
        ],
        _ => [c * q, -k * s * q, c * q1, c * (-2.0 - k * k * q)],
    }
}

fn sample_channel<const D: usize>(g: &Grid<D>) -> FaceVector<D> {
    FaceVector::from_fn(g, |x| std::array::from_fn(|a| channel_field(a, &x)[0]))
}

/// Inflow at `x = 0`, outflow at `x = 1`, periodic elsewhere.
fn inflow_outflow<const D: usize>(n: usize) -> Grid<D> {
    let io = Boundary::Bounded {
        lower: Side::Inflow,
        upper: Side::Outflow,
    };
    unit_grid(
        n,
        std::array::from_fn(|d| if d == 0 { io } else { Boundary::Periodic }),
    )
}

/// A divergence-free field for [`inflow_outflow`] that obeys its ghost rules: `psi = F(x) G(y)`,
/// `u_0 = F G'`, `u_1 = -F' G`, with `F = 1 + 4 (x^2/2 - 2 x^3/3 + x^4/4)` (`F' = 4 x (1 - x)^2`:
/// no tangential velocity at the inflow, zero normal derivatives at the outflow) and
/// `G = sin(k y) / k`, `k = 2 pi`; `u_2 = 0` in 3D. Returns `[u_a, d_x u_a, d_y u_a]`.
fn io_field(a: usize, x: &[f64]) -> [f64; 3] {
    let (k, t) = (2.0 * PI, x[0]);
    let (s, c) = ((k * x[1]).sin(), (k * x[1]).cos());
    let f = 1.0 + 4.0 * (t * t / 2.0 - 2.0 * t.powi(3) / 3.0 + t.powi(4) / 4.0);
    let f1 = 4.0 * t * (1.0 - t) * (1.0 - t);
    let f2 = 4.0 * (1.0 - t) * (1.0 - 3.0 * t);
    match a {
        0 => [f * c, f1 * c, -f * k * s],
        1 => [-f1 * s / k, -f2 * s / k, -f1 * c],
        _ => [0.0; 3],
    }
}

macro_rules! bounded_accuracy_tests {
    ($m:ident, $d:literal, $ns:expr) => {
        mod $m {
            use super::*;
            const D: usize = $d;

            #[test]
            fn the_gradient_of_a_linear_pressure_is_exact_at_interior_faces() {
                let b = [
                    Boundary::walls(Side::NoSlip),
                    Boundary::Bounded { lower: Side::Inflow, upper: Side::FreeSlip },
                    Boundary::walls(Side::FreeSlip),
                ];
                let g = unit_grid::<D>(8, std::array::from_fn(|d| b[d]));
                let p = CellField::from_fn(&g, |x| 1.0 + (0..D).map(|d| (d + 1) as f64 * x[d]).sum::<f64>());
                let mut gp = FaceVector::zeros(&g);
                gradient(&g, &p, &mut gp);
                for d in 0..D {
                    let f = gp.component(d);
                    for (k, v) in f.as_slice().iter().enumerate() {
                        let i = multi_index(f.shape(), k);
                        let exact = if g.prescribed_face(d, i[d]) { 0.0 } else { (d + 1) as f64 };
                        assert!((v - exact).abs() < 1e-12, "{d} {i:?} {v}");
                    }
                }
            }

            #[test]
            fn the_cell_laplacian_is_second_order_for_even_extensions() {
                let walls = [Boundary::walls(Side::NoSlip), Boundary::walls(Side::FreeSlip), Boundary::walls(Side::NoSlip)];
                let o = study::<D>("laplacian_cell, cos(pi x) at Neumann walls", &$ns, |n| {
                    let g = unit_grid::<D>(n, std::array::from_fn(|d| walls[d]));
                    let pe = |x: [f64; D]| x.iter().map(|v| (PI * v).cos()).product::<f64>();
                    let (p, mut lp) = (CellField::from_fn(&g, pe), CellField::zeros(&g));
                    laplacian_cell(&g, &p, &mut lp);
                    errors(&g, Location::Cell, lp.as_slice(), |x| -(D as f64) * PI * PI * pe(x))
                });
                assert!(o.iter().all(|o| o[0] >= 1.9), "{o:?}");
                // Neumann at x = 0, p = 0 at the outflow x = 1: cos(pi x / 2) is odd about 1.
                let oo = Boundary::Bounded { lower: Side::NoSlip, upper: Side::Outflow };
                let o = study::<D>("laplacian_cell, outflow side", &$ns, |n| {
                    let g = unit_grid::<D>(n, std::array::from_fn(|d| if d == 0 { oo } else { Boundary::Periodic }));
                    let pe = |x: [f64; D]| {
                        (0.5 * PI * x[0]).cos() * (1..D).map(|d| (2.0 * PI * x[d]).cos()).product::<f64>()
                    };
                    let (p, mut lp) = (CellField::from_fn(&g, pe), CellField::zeros(&g));
                    laplacian_cell(&g, &p, &mut lp);
                    let lambda = 0.25 * PI * PI + (D - 1) as f64 * 4.0 * PI * PI;
                    errors(&g, Location::Cell, lp.as_slice(), |x| -lambda * pe(x))
                });
                assert!(o.iter().all(|o| o[0] >= 1.9), "{o:?}");
            }

            #[test]
            fn the_cell_laplacian_is_first_order_at_a_neumann_wall_when_p_third_derivative_is_not_zero() {
                let q = |t: f64| t * t * (1.0 - t) * (1.0 - t);
                let q2 = |t: f64| 2.0 * (1.0 - 6.0 * t + 6.0 * t * t);
                let o = study::<D>("laplacian_cell, x^2 (1 - x)^2 at Neumann walls", &$ns, |n| {
                    let g = unit_grid::<D>(n, [Boundary::walls(Side::NoSlip); D]);
                    let pe = |x: [f64; D]| x.iter().map(|&v| q(v)).product::<f64>();
                    let le = |x: [f64; D]| {
                        (0..D)
                            .map(|d| (0..D).map(|e| if e == d { q2(x[e]) } else { q(x[e]) }).product::<f64>())
                            .sum::<f64>()
                    };
                    let (p, mut lp) = (CellField::from_fn(&g, pe), CellField::zeros(&g));
                    laplacian_cell(&g, &p, &mut lp);
                    errors(&g, Location::Cell, lp.as_slice(), le)
                });
                // The wall-row error h p'''/24 is small next to the interior one on coarse grids,
                // so the global order approaches 1 only on fine grids.
                let last = o[o.len() - 1];
                assert!(last[0] >= 0.8 && last[0] <= 1.2, "{o:?}");
                assert!(o.iter().all(|o| o[1] >= 1.9 && o[2] >= 1.4), "{o:?}");
            }

            #[test]
            fn the_velocity_laplacian_with_no_slip_ghosts() {

                let o = study::<D>("laplacian_vector, no-slip channel", &$ns, |n| {
                    let g = channel::<D>(n);
                    let u = sample_channel(&g);
                    let mut lu = FaceVector::zeros(&g);
                    laplacian_vector(&g, &u, &mut lu);
                    (0..D).fold([0.0; 3], |m, a| {
                        let e = errors(&g, Location::Face(a), lu.component(a).as_slice(), |x| {
                            channel_field(a, &x)[3]
                        });
                        max3(m, e)
                    })
                });
                // Interior second order; the wall row keeps the error -u''_wall / 4, which for
                // u_0 = sin(k x) f'(y) is 3 |sin(k x)|: order 0 in max norm, 1/2 in L2.
                assert!(o.iter().all(|o| o[1] >= 1.9 && o[0].abs() < 0.2 && (o[2] - 0.5).abs() < 0.1), "{o:?}");
                let n = $ns[2];
                let g = channel::<D>(n);
                let u = sample_channel(&g);
                let mut lu = FaceVector::zeros(&g);
                laplacian_vector(&g, &u, &mut lu);
                let wall = errors(&g, Location::Face(0), lu.component(0).as_slice(), |x| {
                    channel_field(0, &x)[3]
                })[0];
                assert!((wall / 3.0 - 1.0).abs() < 0.01, "{wall}");
            }

            #[test]
            fn advection_of_a_no_slip_channel_field_converges() {
                for form in [AdvectionForm::Advective, AdvectionForm::Conservative, AdvectionForm::SkewSymmetric] {
                    let o = study::<D>(&format!("advection {form:?}, no-slip channel"), &$ns, |n| {
                        let g = channel::<D>(n);
                        let u = sample_channel(&g);
                        let mut nu = FaceVector::zeros(&g);
                        advection(&g, &u, form, &mut nu);
                        (0..D).fold([0.0; 3], |m, a| {
                            let e = errors(&g, Location::Face(a), nu.component(a).as_slice(), |x| {
                                let (v0, v1) = (channel_field(0, &x)[0], channel_field(1, &x)[0]);
                                let d = channel_field(a, &x);
                                v0 * d[1] + v1 * d[2]
                            });
                            max3(m, e)
                        })
                    });
                    assert!(o.iter().all(|o| o[0] >= 1.9), "{o:?}");
                }
            }

            #[test]
            fn upwind_advection_next_to_no_slip_walls_and_through_inflow_and_outflow() {
                let conservative = AdvectionForm::Conservative;
                let forms = [conservative, AdvectionForm::Upwind3, AdvectionForm::Upwind3Limited];
                let mut channel_orders = Vec::new();
                for form in forms {
                    let o = study::<D>(&format!("advection {form:?}, no-slip channel"), &$ns, |n| {
                        let g = channel::<D>(n);
                        let u = sample_channel(&g);
                        let mut nu = FaceVector::zeros(&g);
                        advection(&g, &u, form, &mut nu);
                        (0..D).fold([0.0; 3], |m, a| {
                            let e = errors(&g, Location::Face(a), nu.component(a).as_slice(), |x| {
                                let (v0, v1) = (channel_field(0, &x)[0], channel_field(1, &x)[0]);
                                let d = channel_field(a, &x);
                                v0 * d[1] + v1 * d[2]
                            });
                            max3(m, e)
                        })
                    });
                    channel_orders.push(o);
                }
                // The normal velocity vanishes quadratically at a no-slip wall: the centred
                // fallback there costs nothing, Upwind3 is second order up to the wall.
                assert!(channel_orders[1].iter().all(|o| o.iter().all(|&p| p >= 1.9)), "{channel_orders:?}");
                // The limiter clips the extrema: first order in max norm, 3/2 in L2.
                assert!(channel_orders[2].iter().all(|o| o[0] >= 0.9 && o[2] >= 1.4), "{channel_orders:?}");

                let mut io_orders = Vec::new();
                for form in forms {
                    let o = study::<D>(&format!("advection {form:?}, inflow/outflow"), &$ns, |n| {
                        let g = inflow_outflow::<D>(n);
                        let u = FaceVector::from_fn(&g, |x| std::array::from_fn(|a| io_field(a, &x)[0]));
                        let mut nu = FaceVector::zeros(&g);
                        advection(&g, &u, form, &mut nu);
                        (0..D).fold([0.0; 3], |m, a| {
                            let values = nu.component(a).as_slice();
                            let e = errors_off(&g, Location::Face(a), values, |x| {
                                let (v0, v1) = (io_field(0, &x)[0], io_field(1, &x)[0]);
                                let d = io_field(a, &x);
                                v0 * d[1] + v1 * d[2]
                            }, 2);
                            max3(m, e)
                        })
                    });
                    io_orders.push(o);
                }
                // Two rows away from the inflow and outflow sides (the middle entry here) Upwind3
                // is second order. Next to them, where a centred fallback face (error h^2 u''/8)
                // meets QUICK faces (error h^3), it is first order: at the first interior face
                // of u_0 by the inflow, at the tangential faces by the outflow. The centred form
                // has no such jump of its interpolation error (it is first order at the inflow
                // row of u_1 instead, through the ghost closure).
                for o in &io_orders[1] {
                    assert!(o[1] >= 1.9 && o[0] >= 0.8 && o[2] >= 1.4, "{io_orders:?}");
                }
            }
        }
    };
}

bounded_accuracy_tests!(d2, 2, [16, 32, 64]);
bounded_accuracy_tests!(d3, 3, [16, 32, 64]);
