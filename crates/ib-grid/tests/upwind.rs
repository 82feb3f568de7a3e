//! The upwind-biased advection forms (`Upwind3`, `Upwind3Limited`): the row and general paths
//! against a plain control implementation, consistency (a uniform flow advects nothing, a shear
//! flow along its streamlines neither), momentum conservation, the energy they remove, and the
//! boundedness of the limited form; D = 2 and 3, periodic and bounded axes. The energy of
//! smooth fields is in `upwind_energy.rs`.

mod common;

use common::{box_grid, discrete_curl_field, energy_rate, random_vector, seeded};
use ib_grid::ops::{AdvectionForm, advection, general};
use ib_grid::{Boundary, FaceVector, Grid, Side, multi_index};

const EPS: f64 = f64::EPSILON;
const UPWIND: [AdvectionForm; 2] = [AdvectionForm::Upwind3, AdvectionForm::Upwind3Limited];

fn bounded(lower: Side, upper: Side) -> Boundary {
    Boundary::Bounded { lower, upper }
}

/// A grid of `n` cells of side `1 / n[0]` with boundary `b[d]` on axis `d`.
fn grid<const D: usize>(n: [usize; D], b: [Boundary; D]) -> Grid<D> {
    Grid::new(n, 1.0 / n[0] as f64, [0.0; D], b).unwrap()
}

/// Boundary mixes: walls of both kinds, a periodic axis, inflow and outflow.
fn mixes<const D: usize>() -> Vec<[Boundary; D]> {
    let (ns, fs, p) = (
        Boundary::walls(Side::NoSlip),
        Boundary::walls(Side::FreeSlip),
        Boundary::Periodic,
    );
    let io = bounded(Side::Inflow, Side::Outflow);
    let oi = bounded(Side::Outflow, Side::Inflow);
    [
        [ns, fs, ns],
        [p, ns, fs],
        [io, p, ns],
        [ns, oi, p],
        [io, oi, fs],
    ]
    .into_iter()
    .map(|m| std::array::from_fn(|d| m[d]))
    .collect()
}

fn max_diff<const D: usize>(a: &FaceVector<D>, b: &FaceVector<D>) -> f64 {
    let mut d = a.clone();
    d.axpy(-1.0, b);
    d.max_abs()
}

/// The control implementation: explicit QUICK weights (or the limiter with its division), the
/// ghost rules written out per axis, and the stated fallback (centred flux where a sample of the
/// four-point stencil is not available).
mod control {
    use super::*;

    /// `u_a` at index `i` (any integers), or `None` beyond what the ghost rules provide.
    fn sample<const D: usize>(
        g: &Grid<D>,
        u: &FaceVector<D>,
        a: usize,
        i: [isize; D],
    ) -> Option<f64> {
        let f = u.component(a);
        let shape = f.shape();
        let mut j = [0usize; D];
        let mut sign = 1.0;
        for d in 0..D {
            let n = shape[d] as isize;
            let k = i[d];
            j[d] = match g.boundary(d) {
                Boundary::Periodic => k.rem_euclid(n) as usize,
                b => {
                    let (lo, hi) = (b.side(false).unwrap(), b.side(true).unwrap());
                    if (0..n).contains(&k) {
                        k as usize
                    } else if d == a {
                        // the normal component: only the outflow mirror
                        match (k, lo, hi) {
                            (-1, Side::Outflow, _) => 1,
                            (k, _, Side::Outflow) if k == n => (n - 2) as usize,
                            _ => return None,
                        }
                    } else if k == -1 {
                        sign *= if matches!(lo, Side::NoSlip | Side::Inflow) {
                            -1.0
                        } else {
                            1.0
                        };
                        0
                    } else if k == n {
                        sign *= if matches!(hi, Side::NoSlip | Side::Inflow) {
                            -1.0
                        } else {
                            1.0
                        };
                        (n - 1) as usize
                    } else {
                        return None;
                    }
                }
            };
        }
        Some(sign * f.get(j))
    }

    /// The face value of the reconstruction, `s` the samples k - 1 ..= k + 2.
    fn face_value(form: AdvectionForm, v: f64, s: [f64; 4]) -> f64 {
        let [a, b, c, d] = s;
        match form {
            AdvectionForm::Upwind3 if v > 0.0 => (-a + 6.0 * b + 3.0 * c) / 8.0,
            AdvectionForm::Upwind3 => (3.0 * b + 6.0 * c - d) / 8.0,
            _ => {
                let (uu, uc, ud) = if v > 0.0 { (a, b, c) } else { (d, c, b) };
                if uc == uu {
                    return uc;
                }
                let r = (ud - uc) / (uc - uu);
                let psi = (2.0 * r).min((1.0 + 3.0 * r) / 4.0).clamp(0.0, 2.0);
                uc + 0.5 * psi * (uc - uu)
            }
        }
    }

    pub fn advection<const D: usize>(
        g: &Grid<D>,
        u: &FaceVector<D>,
        form: AdvectionForm,
    ) -> FaceVector<D> {
        let mut out = FaceVector::zeros(g);
        for a in 0..D {
            let shape = out.component(a).shape();
            for k in 0..shape.iter().product() {
                let i = multi_index(shape, k);
                if g.prescribed_face(a, i[a]) {
                    continue;
                }
                let ii: [isize; D] = std::array::from_fn(|d| i[d] as isize);
                let mut n = 0.0;
                for b in 0..D {
                    let at = |c: usize, s: isize, t: isize| {
                        let mut j = ii;
                        j[b] += s;
                        j[a] -= t;
                        sample(g, u, c, j)
                    };
                    // the advecting velocity on the lower (s = 0) and upper (s = 1) b-face
                    let vel = |s: isize| {
                        let (p, q) = if b == a {
                            (at(a, s - 1, 0), at(a, s, 0))
                        } else {
                            (at(b, s, 0), at(b, s, 1))
                        };
                        0.5 * (p.unwrap() + q.unwrap())
                    };
                    let flux = |s: isize| {
                        let v = vel(s);
                        let st: [Option<f64>; 4] =
                            std::array::from_fn(|q| at(a, s - 2 + q as isize, 0));
                        match st {
                            _ if v == 0.0 => 0.0,
                            [Some(w), Some(x), Some(y), Some(z)] => {
                                v * face_value(form, v, [w, x, y, z])
                            }
                            [_, Some(x), Some(y), _] => v * 0.5 * (x + y),
                            _ => panic!("the two samples beside a face are always available"),
                        }
                    };
                    n += (flux(1) - flux(0)) / g.h();
                }
                *out.component_mut(a).get_mut(i) = n;
            }
        }
        out
    }
}

macro_rules! upwind_tests {
    ($m:ident, $d:literal, $n:expr) => {
        mod $m {
            use super::*;
            const D: usize = $d;

            #[test]
            fn row_path_general_path_and_control_agree_on_periodic_grids() {
                let g = box_grid::<D>($n);
                let u = random_vector(&g, &mut seeded(21));
                for form in UPWIND {
                    let (mut x, mut y) = (FaceVector::zeros(&g), FaceVector::zeros(&g));
                    advection(&g, &u, form, &mut x);
                    general::advection(&g, &u, form, &mut y);
                    let c = control::advection(&g, &u, form);
                    let s = 64.0 * EPS / g.h();
                    assert!(max_diff(&x, &y) <= s, "{form:?} {}", max_diff(&x, &y));
                    assert!(max_diff(&x, &c) <= s, "{form:?} {}", max_diff(&x, &c));
                    assert!(x.max_abs() > 0.1 / g.h());
                }
            }

            #[test]
            fn the_general_path_matches_the_control_on_every_boundary_mix() {
                let mut rng = seeded(22);
                for b in mixes::<D>() {
                    let g = grid::<D>($n, b);
                    let u = random_vector(&g, &mut rng);
                    for form in UPWIND {
                        let mut x = FaceVector::zeros(&g);
                        advection(&g, &u, form, &mut x);
                        let c = control::advection(&g, &u, form);
                        let e = max_diff(&x, &c);
                        assert!(e <= 64.0 * EPS / g.h(), "{b:?} {form:?} {e}");
                        // prescribed boundary faces hold 0
                        for a in 0..D {
                            let f = x.component(a);
                            for (k, v) in f.as_slice().iter().enumerate() {
                                if g.prescribed_face(a, multi_index(f.shape(), k)[a]) {
                                    assert_eq!(*v, 0.0);
                                }
                            }
                        }
                    }
                }
            }

            #[test]
            fn a_uniform_flow_advects_nothing() {
                let w: [f64; 3] = [1.3, -0.7, 0.4];
                let g = box_grid::<D>($n);
                let u = FaceVector::from_fn(&g, |_| std::array::from_fn(|d| w[d]));
                // along the bounded axis 0 of an inflow/outflow channel, and between free-slip
                // walls with the velocity tangential to them
                let io = grid::<D>(
                    $n,
                    std::array::from_fn(|d| {
                        if d == 0 {
                            bounded(Side::Inflow, Side::Outflow)
                        } else {
                            Boundary::Periodic
                        }
                    }),
                );
                let fs = grid::<D>(
                    $n,
                    std::array::from_fn(|d| {
                        if d == 0 {
                            Boundary::Periodic
                        } else {
                            Boundary::walls(Side::FreeSlip)
                        }
                    }),
                );
                let along0 = |g: &Grid<D>| {
                    FaceVector::from_fn(g, |_| {
                        std::array::from_fn(|d| if d == 0 { w[0] } else { 0.0 })
                    })
                };
                for form in UPWIND {
                    let mut nu = FaceVector::zeros(&g);
                    advection(&g, &u, form, &mut nu);
                    assert!(
                        nu.max_abs() <= 64.0 * EPS / g.h(),
                        "{form:?} {}",
                        nu.max_abs()
                    );
                    for g in [&io, &fs] {
                        let u = along0(g);
                        let mut nu = FaceVector::zeros(g);
                        advection(g, &u, form, &mut nu);
                        assert!(
                            nu.max_abs() <= 64.0 * EPS / g.h(),
                            "{form:?} {}",
                            nu.max_abs()
                        );
                    }
                }
            }

            #[test]
            fn a_shear_flow_along_its_streamlines_advects_nothing() {
                // u_0 = f(x_1), the other components 0: (u . grad) u = 0. Poiseuille between
                // no-slip walls in x_1, and a periodic (Kolmogorov) shear flow.
                let walls = grid::<D>(
                    $n,
                    std::array::from_fn(|d| {
                        if d == 1 {
                            Boundary::walls(Side::NoSlip)
                        } else {
                            Boundary::Periodic
                        }
                    }),
                );
                let y1 = walls.lengths()[1];
                let poiseuille = |x: f64| x * (y1 - x);
                let kolmogorov = |x: f64| x.sin() + 0.3 * (2.0 * x).cos();
                let periodic = box_grid::<D>($n);
                let cases: [(&Grid<D>, &dyn Fn(f64) -> f64); 2] =
                    [(&walls, &poiseuille), (&periodic, &kolmogorov)];
                for (g, f) in cases {
                    let u = FaceVector::from_fn(g, |x| {
                        std::array::from_fn(|d| if d == 0 { f(x[1]) } else { 0.0 })
                    });
                    for form in UPWIND {
                        let mut nu = FaceVector::zeros(g);
                        advection(g, &u, form, &mut nu);
                        assert!(
                            nu.max_abs() <= 64.0 * EPS * u.max_abs() / g.h(),
                            "{form:?} {}",
                            nu.max_abs()
                        );
                    }
                }
            }

            #[test]
            fn the_upwind_forms_conserve_momentum_for_any_field() {
                let g = box_grid::<D>($n);
                let mut rng = seeded(23);
                let fields = [
                    random_vector(&g, &mut rng),
                    discrete_curl_field(&g, &mut rng),
                ];
                for u in &fields {
                    let scale = g.cell_count() as f64 * u.max_abs() * u.max_abs() / g.h();
                    for form in UPWIND {
                        let mut nu = FaceVector::zeros(&g);
                        advection(&g, u, form, &mut nu);
                        for d in 0..D {
                            let s = nu.component(d).sum();
                            assert!(s.abs() <= 1e2 * EPS * scale, "{form:?} {d} {}", s / scale);
                        }
                        assert!(nu.max_abs() > 1e-2 * u.max_abs() * u.max_abs() / g.h());
                    }
                }
            }

            #[test]
            fn the_upwind_forms_remove_energy_from_grid_scale_divergence_free_fields() {
                // Random discrete curl fields, periodic and with no-slip/free-slip walls (zero
                // normal velocity, so the centred forms conserve energy there too).
                let (ns, fs, p) = (
                    Boundary::walls(Side::NoSlip),
                    Boundary::walls(Side::FreeSlip),
                    Boundary::Periodic,
                );
                let mut rng = seeded(24);
                for b in [[p; 3], [ns, p, fs], [fs, ns, ns]] {
                    let g = grid::<D>($n, std::array::from_fn(|d| b[d]));
                    for _ in 0..4 {
                        let u = discrete_curl_field(&g, &mut rng);
                        let skew = energy_rate(&g, &u, AdvectionForm::SkewSymmetric);
                        assert!(skew.abs() <= 1e3 * EPS, "{skew}");
                        let up = energy_rate(&g, &u, AdvectionForm::Upwind3);
                        let lim = energy_rate(&g, &u, AdvectionForm::Upwind3Limited);
                        println!("{b:?}: rate skew {skew:.2e} upwind3 {up:.3e} limited {lim:.3e}");
                        assert!(up < -1e-2 && lim < up, "{b:?} {up} {lim}");
                    }
                }
            }
        }
    };
}

upwind_tests!(d2, 2, [12, 10]);
upwind_tests!(d3, 3, [6, 8, 5]);
upwind_tests!(d2_tiny, 2, [2, 3]);
upwind_tests!(d3_tiny, 3, [2, 2, 3]);

/// One passive profile `v(x_0)` carried by the uniform `u_0 = 1`: `N_1 = d_0 (v)` upwinded.
/// Heun's method (strong-stability preserving) at Courant number 0.4 for 200 steps: the limited
/// form keeps `v` in `[0, 1]` (TVD below Courant number 1/2), QUICK over- and undershoots the
/// step.
#[test]
fn the_limited_form_does_not_overshoot_a_step() {
    let n = 64;
    let g = Grid::<2>::periodic([n, 4], 1.0 / n as f64, [0.0; 2]).unwrap();
    let step = |x: f64| if (0.25..0.5).contains(&x) { 1.0 } else { 0.0 };
    let dt = 0.4 * g.h();
    for (form, bounded) in [
        (AdvectionForm::Upwind3Limited, true),
        (AdvectionForm::Upwind3, false),
    ] {
        let mut u = FaceVector::from_fn(&g, |x| [1.0, step(x[0])]);
        let mut nu = FaceVector::zeros(&g);
        for _ in 0..200 {
            let mut u1 = u.clone();
            advection(&g, &u, form, &mut nu);
            u1.axpy(-dt, &nu);
            advection(&g, &u1, form, &mut nu);
            u1.axpy(-dt, &nu);
            u.axpy(1.0, &u1);
            for c in u.components_mut() {
                c.as_mut_slice().iter_mut().for_each(|x| *x *= 0.5);
            }
        }
        let v = u.component(1).as_slice();
        let (lo, hi) = v
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        println!("{form:?}: v in [{lo:.3e}, {hi:.6}]");
        // the profile moved by 200 * 0.4 h = 80 h and is still there
        let mass: f64 = v.iter().sum::<f64>() / 4.0;
        assert!((mass - 16.0).abs() < 1e-9, "{mass}");
        assert!(
            u.component(0)
                .as_slice()
                .iter()
                .all(|&x| (x - 1.0).abs() < 1e-14)
        );
        if bounded {
            assert!(lo >= -1e-14 && hi <= 1.0 + 1e-14, "{lo} {hi}");
        } else {
            assert!(lo < -1e-3 && hi > 1.0 + 1e-3, "{lo} {hi}");
        }
    }
}
