//! Internal models conserve momentum and angular momentum; tethers and targeted beams do not.

mod common;

use common::{
    force, net_force, net_torque, noisy_loop, point, scattered, seeded, to3, total_magnitude,
};
use ib_structure::{
    BeamTarget, Beams, ForceModel, Link, RestLength, SpringLaw, Springs, TargetMotion, Tether,
    Tethers, TimeFunction, Topology, builders,
};
use rand::RngExt;

/// Round-off tolerance relative to the sum of force (or torque) magnitudes.
const EPS: f64 = 1e-13;

macro_rules! conservation_tests {
    ($m:ident, $d:literal) => {
        mod $m {
            use super::*;
            const D: usize = $d;

            fn assert_conserves(model: &dyn ForceModel<D>, x: &[[f64; D]], t: f64) {
                assert!(model.is_internal(), "{} should be internal", model.name());
                let f = force(model, x, t);
                let scale = total_magnitude(&f);
                assert!(scale > 0.0);
                let s = net_force(&f);
                for d in 0..D {
                    assert!(
                        s[d].abs() < EPS * scale,
                        "{}: net force {s:?}",
                        model.name()
                    );
                }
                let (tq, tscale) = net_torque(x, &f);
                for c in 0..3 {
                    assert!(
                        tq[c].abs() < EPS * tscale,
                        "{}: net torque {tq:?}",
                        model.name()
                    );
                }
            }

            #[test]
            fn springs_are_internal() {
                let mut rng = seeded(100 + D as u64);
                let x = scattered::<D>(&mut rng, 15);
                // Rest lengths 0.5 to 1.5 times the current lengths (moderate strain).
                let links: Vec<Link> = (0..40)
                    .map(|i| (i % 15, (i * 7 + 1 + i / 15) % 15))
                    .filter(|(a, b)| a != b)
                    .map(|(a, b)| {
                        let l = (0..D)
                            .map(|d| (x[b][d] - x[a][d]).powi(2))
                            .sum::<f64>()
                            .sqrt();
                        Link {
                            a,
                            b,
                            stiffness: rng.random_range(0.5..3.0),
                            rest_length: l * rng.random_range(0.5..1.5),
                        }
                    })
                    .collect();
                for law in [
                    SpringLaw::Linear,
                    SpringLaw::Exponential { a: 2.0 },
                    SpringLaw::Cable,
                ] {
                    let s = Springs::new(links.clone(), law)
                        .unwrap()
                        .with_stiffness_scale(TimeFunction::Sinusoid {
                            mean: 2.0,
                            amplitude: 1.0,
                            period: 1.0,
                            phase: 0.0,
                        })
                        .unwrap();
                    assert_conserves(&s, &x, 0.3);
                }
            }

            #[test]
            fn straight_beams_are_internal() {
                let mut rng = seeded(200 + D as u64);
                let x = noisy_loop::<D>(&mut rng, 25, 0.1);
                for closed in [true, false] {
                    let b = Beams::along_curve(25, closed, 2.0, &[], BeamTarget::Straight).unwrap();
                    assert_conserves(&b, &x, 0.0);
                }
            }

            /// With targets C_b the torque is `-sum kb C_b x v_b`, `v_b = X_a - 2 X_b + X_c - C_b`:
            /// rotating the rest shape makes it nonzero.
            #[test]
            fn targeted_beams_sum_to_zero_but_exert_torque() {
                let mut rng = seeded(300 + D as u64);
                let x0 = noisy_loop::<D>(&mut rng, 25, 0.02);
                let kb = 2.0;
                let b = Beams::along_curve(25, true, kb, &x0, BeamTarget::Initial).unwrap();
                assert!(!b.is_internal());
                let (c, s) = (0.3f64.cos(), 0.3f64.sin());
                let x: Vec<[f64; D]> = x0
                    .iter()
                    .map(|p| {
                        let mut q = *p;
                        q[0] = c * p[0] - s * p[1];
                        q[1] = s * p[0] + c * p[1];
                        q
                    })
                    .collect();
                let f = force(&b, &x, 0.0);
                let scale = total_magnitude(&f);
                let sum = net_force(&f);
                for d in 0..D {
                    assert!(sum[d].abs() < EPS * scale, "net force {sum:?}");
                }
                let (tq, tscale) = net_torque(&x, &f);
                let mut expected = [0.0; 3];
                for bend in b.bends() {
                    let v: [f64; D] = std::array::from_fn(|d| {
                        x[bend.a][d] - 2.0 * x[bend.b][d] + x[bend.c][d] - bend.target[d]
                    });
                    let (cv, vv) = (to3(&bend.target), to3(&v));
                    expected[0] -= kb * (cv[1] * vv[2] - cv[2] * vv[1]);
                    expected[1] -= kb * (cv[2] * vv[0] - cv[0] * vv[2]);
                    expected[2] -= kb * (cv[0] * vv[1] - cv[1] * vv[0]);
                }
                let emax = expected.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                assert!(
                    emax > 1e-2 * tscale,
                    "expected torque {expected:?} vs scale {tscale}"
                );
                for k in 0..3 {
                    assert!(
                        (tq[k] - expected[k]).abs() < EPS * tscale,
                        "{tq:?} vs {expected:?}"
                    );
                }
            }

            #[test]
            fn springs_on_builder_shapes_are_internal() {
                let mut rng = seeded(400 + D as u64);
                let shape = builders::lattice::<D>([0.0; D], [0.3; D], [3; D]).unwrap();
                let s = Springs::along_edges(
                    &shape.edges(),
                    &shape.points,
                    1.5,
                    RestLength::Fixed(0.2),
                )
                .unwrap();
                let x: Vec<[f64; D]> = shape
                    .points
                    .iter()
                    .map(|p| std::array::from_fn(|d| p[d] + 0.05 * rng.random_range(-1.0..1.0)))
                    .collect();
                assert_conserves(&s, &x, 0.0);
            }

            #[test]
            fn tether_force_is_minus_k_times_offset() {
                let mut rng = seeded(500 + D as u64);
                let x = scattered::<D>(&mut rng, 6);
                let tethers: Vec<Tether<D>> = (0..6)
                    .map(|i| Tether {
                        index: i,
                        target: point::<D>(&mut rng, -1.0, 1.0),
                        stiffness: 0.5 + i as f64,
                    })
                    .collect();
                let v = point::<D>(&mut rng, -1.0, 1.0);
                let amp = point::<D>(&mut rng, -1.0, 1.0);
                let (period, phase, t) = (0.7, 0.2, 1.3);
                let cases: [(TargetMotion<D>, [f64; D]); 3] = [
                    (TargetMotion::Fixed, [0.0; D]),
                    (TargetMotion::Translate { velocity: v }, v.map(|vd| vd * t)),
                    (
                        TargetMotion::Oscillate {
                            amplitude: amp,
                            period,
                            phase,
                        },
                        amp.map(|a| a * (2.0 * std::f64::consts::PI * t / period + phase).sin()),
                    ),
                ];
                for (motion, shift) in cases {
                    let th = Tethers::new(tethers.clone(), motion).unwrap();
                    assert!(!th.is_internal());
                    let f = force(&th, &x, t);
                    for (i, tether) in tethers.iter().enumerate() {
                        let z = th.target(i, t);
                        for d in 0..D {
                            assert!((z[d] - (tether.target[d] + shift[d])).abs() < 1e-15);
                            let expected = -tether.stiffness * (x[i][d] - z[d]);
                            assert!(
                                (f[i][d] - expected).abs() < 1e-14,
                                "{motion:?}: {} vs {expected}",
                                f[i][d]
                            );
                        }
                    }
                }
            }

            #[test]
            fn forces_accumulate() {
                let mut rng = seeded(600 + D as u64);
                let x = noisy_loop::<D>(&mut rng, 12, 0.1);
                let s = Springs::along_edges(
                    &Topology::ClosedCurve.edges(12),
                    &x,
                    1.0,
                    RestLength::Zero,
                )
                .unwrap();
                let once = force(&s, &x, 0.0);
                let mut f = vec![[1.0; D]; 12];
                s.accumulate_force(&x, 0.0, &mut f);
                for i in 0..12 {
                    for d in 0..D {
                        assert!((f[i][d] - 1.0 - once[i][d]).abs() < 1e-15);
                    }
                }
            }
        }
    };
}

conservation_tests!(d2, 2);
conservation_tests!(d3, 3);

/// A cable pulls like the linear law when stretched and is slack, with no force and no
/// energy, when shorter than its rest length.
#[test]
fn cables_are_slack_in_compression() {
    let link = Link {
        a: 0,
        b: 1,
        stiffness: 3.0,
        rest_length: 1.0,
    };
    let cable = Springs::new(vec![link], SpringLaw::Cable).unwrap();
    let linear = Springs::new(vec![link], SpringLaw::Linear).unwrap();
    for (len, slack) in [
        (0.6, true),
        (0.999, true),
        (1.0, true),
        (1.25, false),
        (2.0, false),
    ] {
        let x = [[0.0, 0.0], [len, 0.0]];
        let (mut fc, mut fl) = ([[0.0; 2]; 2], [[0.0; 2]; 2]);
        ForceModel::<2>::accumulate_force(&cable, &x, 0.0, &mut fc);
        ForceModel::<2>::accumulate_force(&linear, &x, 0.0, &mut fl);
        let ec = ForceModel::<2>::energy(&cable, &x, 0.0);
        if slack {
            assert_eq!(fc, [[0.0; 2]; 2], "length {len}");
            assert_eq!(ec, 0.0);
        } else {
            assert_eq!(fc, fl, "length {len}");
            assert_eq!(ec, ForceModel::<2>::energy(&linear, &x, 0.0));
            assert!((fc[0][0] - 3.0 * (len - 1.0)).abs() < 1e-12);
        }
    }
}
