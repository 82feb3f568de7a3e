//! F = -dE/dX by central differences, for every force model, in 2D and 3D.

mod common;

use common::{Rng, gradient_error, noisy_loop, point, scattered, seeded};
use ib_structure::{
    BeamTarget, Beams, Bend, ForceModel, Link, RestLength, SpringLaw, Springs, Structure,
    TargetMotion, Tether, Tethers, TimeFunction, Topology,
};
use rand::RngExt;

/// Relative tolerance of the central-difference check (step 1e-6 times the configuration size:
/// truncation ~1e-12, round-off ~1e-10 relative).
const TOL: f64 = 1e-6;

/// A time inside the activation pulse and the ramps used below.
const T: f64 = 0.37;

/// `m` random links between `n` points, rest lengths `(0.5..1.5)` times the current length
/// (or zero), stiffness in `[0.5, 2)`.
fn random_links<const D: usize>(
    rng: &mut Rng,
    x: &[[f64; D]],
    m: usize,
    zero_rest: bool,
) -> Vec<Link> {
    (0..m)
        .map(|_| {
            let a = rng.random_range(0..x.len());
            let mut b = rng.random_range(0..x.len());
            while b == a {
                b = rng.random_range(0..x.len());
            }
            let l = (0..D)
                .map(|d| (x[b][d] - x[a][d]).powi(2))
                .sum::<f64>()
                .sqrt();
            Link {
                a,
                b,
                stiffness: rng.random_range(0.5..2.0),
                rest_length: if zero_rest {
                    0.0
                } else {
                    l * rng.random_range(0.5..1.5)
                },
            }
        })
        .collect()
}

fn activation() -> TimeFunction {
    TimeFunction::Activation {
        period: 1.0,
        onset: 0.2,
        duration: 0.5,
        rest: 0.3,
        active: 1.7,
    }
}

fn sinusoid() -> TimeFunction {
    TimeFunction::Sinusoid {
        mean: 1.0,
        amplitude: 0.25,
        period: 0.8,
        phase: 1.0,
    }
}

/// Adapter so the whole structure goes through the same check.
#[derive(Debug)]
struct Whole<'a, const D: usize>(&'a Structure<D>);

impl<const D: usize> ForceModel<D> for Whole<'_, D> {
    fn energy(&self, x: &[[f64; D]], t: f64) -> f64 {
        self.0.energy(x, t)
    }
    fn accumulate_force(&self, x: &[[f64; D]], t: f64, f: &mut [[f64; D]]) {
        self.0.accumulate_force(x, t, f)
    }
    fn name(&self) -> &'static str {
        "structure"
    }
    fn is_internal(&self) -> bool {
        self.0.is_internal()
    }
    fn max_index(&self) -> Option<usize> {
        self.0.len().checked_sub(1)
    }
    fn stiffness_bound(&self, t: f64) -> f64 {
        self.0.stiffness_bound(t)
    }
}

/// A deliberately wrong model: force scaled by `1 + rel`, evaluated at `t + dt`.
#[derive(Debug)]
struct Off<'a>(&'a Springs, f64, f64);

impl<const D: usize> ForceModel<D> for Off<'_> {
    fn energy(&self, x: &[[f64; D]], t: f64) -> f64 {
        ForceModel::<D>::energy(self.0, x, t)
    }
    fn accumulate_force(&self, x: &[[f64; D]], t: f64, f: &mut [[f64; D]]) {
        self.0.accumulate_force(x, t + self.2, f);
        f.iter_mut().flatten().for_each(|v| *v *= 1.0 + self.1);
    }
    fn name(&self) -> &'static str {
        "wrong"
    }
    fn is_internal(&self) -> bool {
        true
    }
    fn max_index(&self) -> Option<usize> {
        ForceModel::<D>::max_index(self.0)
    }
    fn stiffness_bound(&self, t: f64) -> f64 {
        ForceModel::<D>::stiffness_bound(self.0, t)
    }
}

macro_rules! gradient_tests {
    ($m:ident, $d:literal) => {
        mod $m {
            use super::*;
            const D: usize = $d;

            fn check(model: &dyn ForceModel<D>, x: &[[f64; D]], t: f64) {
                let err = gradient_error(model, x, t);
                assert!(err < TOL, "{} in {}D: relative error {err:e}", model.name(), D);
            }

            /// Control: the check notices a force off by a relative 1e-4 and one whose
            /// stiffness scale is evaluated at the wrong time.
            #[test]
            fn check_detects_wrong_forces() {
                let mut rng = seeded(10 + D as u64);
                let x = scattered::<D>(&mut rng, 12);
                let s = Springs::new(random_links(&mut rng, &x, 30, false), SpringLaw::Linear)
                    .unwrap();
                let err = gradient_error(&Off(&s, 1e-4, 0.0), &x, T);
                assert!(err > 1e-5, "scaled force not detected: {err:e}");
                let s = s.with_stiffness_scale(activation()).unwrap();
                let err = gradient_error(&Off(&s, 0.0, 0.01), &x, T);
                assert!(err > 1e-5, "time shift not detected: {err:e}");
            }

            #[test]
            fn linear_springs_zero_rest() {
                let mut rng = seeded(11 + D as u64);
                let x = scattered::<D>(&mut rng, 12);
                let s = Springs::new(random_links(&mut rng, &x, 30, true), SpringLaw::Linear)
                    .unwrap();
                check(&s, &x, 0.0);
            }

            #[test]
            fn linear_springs_with_rest_length() {
                let mut rng = seeded(12 + D as u64);
                let x = scattered::<D>(&mut rng, 12);
                let s = Springs::new(random_links(&mut rng, &x, 30, false), SpringLaw::Linear)
                    .unwrap();
                check(&s, &x, 0.0);
            }

            #[test]
            fn exponential_springs() {
                let mut rng = seeded(13 + D as u64);
                let x = scattered::<D>(&mut rng, 12);
                let s = Springs::new(
                    random_links(&mut rng, &x, 30, false),
                    SpringLaw::Exponential { a: 3.0 },
                )
                .unwrap();
                check(&s, &x, 0.0);
            }

            #[test]
            fn time_dependent_springs_both_laws() {
                let mut rng = seeded(14 + D as u64);
                let x = scattered::<D>(&mut rng, 12);
                let links = random_links(&mut rng, &x, 30, false);
                for law in [
                    SpringLaw::Linear,
                    SpringLaw::Exponential { a: 2.0 },
                    SpringLaw::Cable,
                ] {
                    let s = Springs::new(links.clone(), law)
                        .unwrap()
                        .with_stiffness_scale(activation())
                        .unwrap()
                        .with_rest_scale(sinusoid())
                        .unwrap();
                    // Inside the pulse both multipliers differ from 1: the check sees them.
                    assert!((activation().eval(T) - 1.0).abs() > 0.1);
                    assert!((sinusoid().eval(T) - 1.0).abs() > 0.05);
                    check(&s, &x, T);
                }
            }

            #[test]
            fn ramped_springs_along_closed_curve() {
                let mut rng = seeded(15 + D as u64);
                let x0 = noisy_loop::<D>(&mut rng, 16, 0.0);
                let edges = Topology::ClosedCurve.edges(x0.len());
                let s = Springs::along_edges(&edges, &x0, 3.0, RestLength::Initial)
                    .unwrap()
                    .with_rest_scale(TimeFunction::Ramp {
                        from: 1.0,
                        to: 0.6,
                        t0: 0.0,
                        t1: 1.0,
                    })
                    .unwrap();
                let x = noisy_loop::<D>(&mut rng, 16, 0.05);
                check(&s, &x, T);
            }

            #[test]
            fn beams_straight_closed_and_open() {
                let mut rng = seeded(16 + D as u64);
                let x = noisy_loop::<D>(&mut rng, 10, 0.1);
                for closed in [true, false] {
                    let b = Beams::along_curve(x.len(), closed, 0.7, &[], BeamTarget::Straight)
                        .unwrap();
                    check(&b, &x, 0.0);
                }
            }

            #[test]
            fn beams_with_targets() {
                let mut rng = seeded(17 + D as u64);
                let x0 = noisy_loop::<D>(&mut rng, 10, 0.1);
                let b = Beams::along_curve(x0.len(), false, 0.7, &x0, BeamTarget::Initial)
                    .unwrap();
                let x = noisy_loop::<D>(&mut rng, 10, 0.1);
                check(&b, &x, 0.0);
                // Explicit bends with random triples and targets.
                let x = scattered::<D>(&mut rng, 9);
                let bends = (0..15)
                    .map(|_| {
                        let mut idx = [0; 3];
                        idx[0] = rng.random_range(0..9);
                        loop {
                            idx[1] = rng.random_range(0..9);
                            idx[2] = rng.random_range(0..9);
                            if idx[1] != idx[0] && idx[2] != idx[0] && idx[2] != idx[1] {
                                break;
                            }
                        }
                        Bend {
                            a: idx[0],
                            b: idx[1],
                            c: idx[2],
                            stiffness: rng.random_range(0.5..2.0),
                            target: point::<D>(&mut rng, -0.3, 0.3),
                        }
                    })
                    .collect();
                check(&Beams::new(bends).unwrap(), &x, 0.0);
            }

            #[test]
            fn tethers_all_motions() {
                let mut rng = seeded(18 + D as u64);
                let x = scattered::<D>(&mut rng, 8);
                let tethers: Vec<Tether<D>> = (0..6)
                    .map(|i| Tether {
                        index: (3 * i) % 8,
                        target: point::<D>(&mut rng, -1.0, 1.0),
                        stiffness: rng.random_range(0.5..2.0),
                    })
                    .collect();
                let motions = [
                    TargetMotion::Fixed,
                    TargetMotion::Translate {
                        velocity: point::<D>(&mut rng, -1.0, 1.0),
                    },
                    TargetMotion::Oscillate {
                        amplitude: point::<D>(&mut rng, -0.5, 0.5),
                        period: 0.9,
                        phase: 0.4,
                    },
                ];
                for motion in motions {
                    check(&Tethers::new(tethers.clone(), motion).unwrap(), &x, T);
                }
            }

            #[test]
            fn whole_structure() {
                let mut rng = seeded(19 + D as u64);
                let x0 = noisy_loop::<D>(&mut rng, 20, 0.0);
                let edges = Topology::ClosedCurve.edges(x0.len());
                let springs = Springs::along_edges(&edges, &x0, 2.0, RestLength::Initial)
                    .unwrap()
                    .with_law(SpringLaw::Exponential { a: 1.5 })
                    .unwrap()
                    .with_stiffness_scale(activation())
                    .unwrap();
                let beams = Beams::along_curve(20, true, 0.3, &x0, BeamTarget::Initial).unwrap();
                let tethers = Tethers::at_points(
                    &[0, 10],
                    &x0,
                    5.0,
                    TargetMotion::Translate { velocity: [0.1; D] },
                )
                .unwrap();
                let s = Structure::new(
                    "loop",
                    x0,
                    Topology::ClosedCurve,
                    vec![Box::new(springs), Box::new(beams), Box::new(tethers)],
                )
                .unwrap();
                let x = noisy_loop::<D>(&mut rng, 20, 0.05);
                check(&Whole(&s), &x, T);
            }

            mod property {
                use super::*;
                use proptest::prelude::*;

                proptest! {
                    #![proptest_config(ProptestConfig::with_cases(48))]

                    #[test]
                    fn springs_and_beams(seed in any::<u64>(), a in 0.1f64..5.0, t in 0.0f64..3.0) {
                        let mut rng = seeded(seed);
                        let x = scattered::<D>(&mut rng, 7);
                        let links = random_links(&mut rng, &x, 12, false);
                        let s = Springs::new(links, SpringLaw::Exponential { a })
                            .unwrap()
                            .with_stiffness_scale(activation())
                            .unwrap()
                            .with_rest_scale(sinusoid())
                            .unwrap();
                        let err = gradient_error(&s, &x, t);
                        prop_assert!(err < TOL, "springs: {err:e}");
                        let b = Beams::along_curve(7, true, 1.3, &[], BeamTarget::Straight).unwrap();
                        let err = gradient_error(&b, &x, t);
                        prop_assert!(err < TOL, "beams: {err:e}");
                    }
                }
            }
        }
    };
}

gradient_tests!(d2, 2);
gradient_tests!(d3, 3);
