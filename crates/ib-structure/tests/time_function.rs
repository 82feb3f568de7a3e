//! Time functions: values, smoothness of the activation pulse, validation.

use std::f64::consts::PI;

use ib_structure::{StructureError, TimeFunction};

#[test]
fn values() {
    assert_eq!(TimeFunction::Constant(2.5).eval(7.0), 2.5);
    assert_eq!(TimeFunction::default(), TimeFunction::ONE);
    let s = TimeFunction::Sinusoid {
        mean: 1.0,
        amplitude: 0.5,
        period: 2.0,
        phase: 0.25,
    };
    for t in [0.0, 0.3, 1.7, -4.1] {
        assert!((s.eval(t) - (1.0 + 0.5 * (PI * t + 0.25).sin())).abs() < 1e-15);
    }
    let r = TimeFunction::Ramp {
        from: 1.0,
        to: 3.0,
        t0: 1.0,
        t1: 2.0,
    };
    assert_eq!(r.eval(0.0), 1.0);
    assert_eq!(r.eval(1.0), 1.0);
    assert_eq!(r.eval(1.25), 1.5);
    assert_eq!(r.eval(2.0), 3.0);
    assert_eq!(r.eval(9.0), 3.0);
    let a = TimeFunction::Activation {
        period: 1.0,
        onset: 0.25,
        duration: 0.5,
        rest: 0.2,
        active: 1.0,
    };
    for k in [-2.0, 0.0, 3.0] {
        assert_eq!(a.eval(k + 0.1), 0.2);
        assert!(
            (a.eval(k + 0.5) - 1.0).abs() < 1e-12,
            "peak at the pulse middle"
        );
        assert!(
            (a.eval(k + 0.375) - 0.6).abs() < 1e-12,
            "half way up at a quarter pulse"
        );
        assert!((a.eval(k + 0.8) - 0.2).abs() < 1e-15);
    }
    assert_eq!(a.range(), [0.2, 1.0]);
    assert_eq!(s.range(), [0.5, 1.5]);
    assert_eq!(
        TimeFunction::Ramp {
            from: 3.0,
            to: -1.0,
            t0: 0.0,
            t1: 1.0
        }
        .range(),
        [-1.0, 3.0]
    );
}

/// Values and one-sided slopes agree across the pulse ends and the period wrap: C1, and the
/// slope inside the pulse is the raised cosine's.
#[test]
fn activation_is_c1() {
    let h = 1e-7;
    for duration in [0.3, 1.0] {
        let a = TimeFunction::Activation {
            period: 1.0,
            onset: 0.4,
            duration,
            rest: -0.5,
            active: 2.0,
        };
        let ends = [0.4, 0.4 + duration, 1.4, 2.4 + duration];
        for t in ends {
            let left = (a.eval(t - h) - a.eval(t - 2.0 * h)) / h;
            let right = (a.eval(t + 2.0 * h) - a.eval(t + h)) / h;
            assert!((a.eval(t - h) - a.eval(t + h)).abs() < 1e-9, "jump at {t}");
            // The slopes vanish at the ends; within 2h of an end they are at most
            // 2h max|s''| = 2h (active - rest)/2 (2 pi / duration)^2 (a slope jump would be O(1)).
            let bound = 2.0 * h * 1.25 * (2.0 * PI / duration).powi(2);
            assert!(
                left.abs() < bound && right.abs() < bound,
                "slope jump at {t}: {left} {right}"
            );
        }
        let t = 0.4 + 0.25 * duration;
        let slope = (a.eval(t + h) - a.eval(t - h)) / (2.0 * h);
        let exact = 2.5 * 0.5 * (2.0 * PI / duration) * (2.0 * PI * 0.25f64).sin();
        assert!((slope - exact).abs() < 1e-6 * exact.abs());
        // Bounded by [rest, active].
        for i in 0..1000 {
            let v = a.eval(i as f64 * 0.00731);
            assert!((-0.5..=2.0).contains(&v));
        }
    }
}

#[test]
fn validation() {
    let bad = [
        (TimeFunction::Constant(f64::NAN), "TimeFunction::Constant"),
        (
            TimeFunction::Sinusoid {
                mean: 0.0,
                amplitude: 1.0,
                period: 0.0,
                phase: 0.0,
            },
            "Sinusoid.period",
        ),
        (
            TimeFunction::Sinusoid {
                mean: 0.0,
                amplitude: f64::INFINITY,
                period: 1.0,
                phase: 0.0,
            },
            "Sinusoid.amplitude",
        ),
        (
            TimeFunction::Ramp {
                from: 0.0,
                to: 1.0,
                t0: 1.0,
                t1: 1.0,
            },
            "Ramp.t1",
        ),
        (
            TimeFunction::Activation {
                period: -1.0,
                onset: 0.0,
                duration: 0.5,
                rest: 0.0,
                active: 1.0,
            },
            "Activation.period",
        ),
        (
            TimeFunction::Activation {
                period: 1.0,
                onset: 0.0,
                duration: 1.5,
                rest: 0.0,
                active: 1.0,
            },
            "Activation.duration",
        ),
        (
            TimeFunction::Activation {
                period: 1.0,
                onset: 0.0,
                duration: 0.0,
                rest: 0.0,
                active: 1.0,
            },
            "Activation.duration",
        ),
        (
            TimeFunction::Activation {
                period: 1.0,
                onset: f64::NAN,
                duration: 0.5,
                rest: 0.0,
                active: 1.0,
            },
            "Activation.onset",
        ),
    ];
    for (f, field) in bad {
        match f.validate() {
            Err(StructureError::InvalidValue { field: got, .. }) => assert_eq!(got, field),
            other => panic!("{f:?}: expected an error on {field}, got {other:?}"),
        }
    }
    let ok = TimeFunction::Activation {
        period: 1.0,
        onset: -3.0,
        duration: 1.0,
        rest: 0.0,
        active: 1.0,
    };
    assert!(ok.validate().is_ok());
    let msg = TimeFunction::Ramp {
        from: 0.0,
        to: 1.0,
        t0: 2.0,
        t1: 1.0,
    }
    .validate()
    .unwrap_err()
    .to_string();
    assert!(
        msg.contains("Ramp.t1 = 1") && msg.contains("t0 = 2"),
        "{msg}"
    );
}
