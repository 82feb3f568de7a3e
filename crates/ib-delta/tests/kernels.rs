//! One-dimensional kernel properties (REFERENCES 6.1 and the table 6.2), for every kernel and
//! arbitrary shifts, plus explicit edge shifts.

use ib_delta::{
    BAO6_K, BSpline3, BSpline4, BSpline5, BSpline6, Bao6, Cosine4, Kernel, KernelKind, Peskin4,
    Roma3,
};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

const TOL: f64 = 1e-13;

/// What table 6.2 says of a kernel.
struct Expected {
    even_odd: bool,
    m1_zero: bool,
    m2: Option<f64>,
    m3_zero: bool,
    sum_sq: Option<f64>,
    phi0: f64,
}

fn ib6_sum_sq() -> f64 {
    5431.0 / 19200.0 + 51.0 * 29f64.sqrt() / 6400.0
}

fn expected(kind: KernelKind) -> Expected {
    let e = |even_odd, m1_zero, m2, m3_zero, sum_sq, phi0| Expected {
        even_odd,
        m1_zero,
        m2,
        m3_zero,
        sum_sq,
        phi0,
    };
    match kind {
        KernelKind::Ib3 => e(false, true, None, false, Some(0.5), 2.0 / 3.0),
        KernelKind::Ib4 => e(true, true, None, false, Some(3.0 / 8.0), 0.5),
        KernelKind::Ib6 => e(
            true,
            true,
            Some(59.0 / 60.0 - 29f64.sqrt() / 20.0),
            true,
            Some(ib6_sum_sq()),
            0.446_481_226_755_848,
        ),
        KernelKind::Cosine4 => e(true, false, None, false, Some(3.0 / 8.0), 0.5),
        KernelKind::BSpline3 => e(false, true, Some(3.0 / 12.0), false, None, 0.75),
        KernelKind::BSpline4 => e(false, true, Some(4.0 / 12.0), true, None, 2.0 / 3.0),
        KernelKind::BSpline5 => e(false, true, Some(5.0 / 12.0), true, None, 115.0 / 192.0),
        KernelKind::BSpline6 => e(false, true, Some(6.0 / 12.0), true, None, 11.0 / 20.0),
        other => panic!("no expectations for {other}"),
    }
}

/// `sum_j g(x - j, j) phi(x - j)` over every integer j that can carry weight.
fn sum_over(kind: KernelKind, x: f64, g: impl Fn(f64, i64) -> f64) -> f64 {
    let c = x.floor() as i64;
    (c - 4..=c + 4)
        .map(|j| {
            let r = x - j as f64;
            g(r, j) * kind.phi(r)
        })
        .sum()
}

fn moment(kind: KernelKind, x: f64, k: i32) -> f64 {
    sum_over(kind, x, |r, _| r.powi(k))
}

fn even_sum(kind: KernelKind, x: f64) -> f64 {
    sum_over(kind, x, |_, j| if j.rem_euclid(2) == 0 { 1.0 } else { 0.0 })
}

fn sum_sq(kind: KernelKind, x: f64) -> f64 {
    let c = x.floor() as i64;
    (c - 4..=c + 4)
        .map(|j| kind.phi(x - j as f64).powi(2))
        .sum()
}

/// Max minus min of `g` over shifts sampled in [0, 1].
fn spread_of(g: impl Fn(f64) -> f64) -> f64 {
    let v: Vec<f64> = (0..=400).map(|i| g(i as f64 / 400.0)).collect();
    v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min)
}

/// The cosine kernel's first moment in closed form, `r` the fractional shift.
fn cosine_m1(x: f64) -> f64 {
    let r = x - x.floor();
    let t = std::f64::consts::FRAC_PI_2 * r;
    r - 0.5 + 0.5 * (t.cos() - t.sin())
}

fn check_properties(kind: KernelKind, x: f64) {
    let e = expected(kind);
    let m0 = moment(kind, x, 0);
    assert!((m0 - 1.0).abs() < TOL, "{kind} x={x}: sum phi = {m0}");
    if e.even_odd {
        let ev = even_sum(kind, x);
        assert!((ev - 0.5).abs() < TOL, "{kind} x={x}: even sum = {ev}");
    }
    let m1 = moment(kind, x, 1);
    if e.m1_zero {
        assert!(m1.abs() < TOL, "{kind} x={x}: M1 = {m1}");
    } else {
        assert!(m1.abs() <= 0.0211, "{kind} x={x}: |M1| = {m1}");
        assert!((m1 - cosine_m1(x)).abs() < TOL, "{kind} x={x}: M1 = {m1}");
    }
    if let Some(m2) = e.m2 {
        let got = moment(kind, x, 2);
        assert!(
            (got - m2).abs() < TOL,
            "{kind} x={x}: M2 = {got}, want {m2}"
        );
    }
    if e.m3_zero {
        let m3 = moment(kind, x, 3);
        assert!(m3.abs() < TOL, "{kind} x={x}: M3 = {m3}");
    }
    if let Some(s) = e.sum_sq {
        let got = sum_sq(kind, x);
        assert!(
            (got - s).abs() < TOL,
            "{kind} x={x}: sum phi^2 = {got}, want {s}"
        );
    }
}

/// `weights` agrees with `phi`, starts at `floor(x - W/2) + 1` (up to a zero end weight) and
/// misses no nonzero weight.
fn check_weights<K: Kernel<W>, const W: usize>(x: f64) {
    let (i0, w) = K::weights(x);
    for (j, wj) in w.iter().enumerate() {
        let p = K::phi(x - (i0 + j as i64) as f64);
        assert!(
            (wj - p).abs() < 2e-15,
            "{} x={x}: w[{j}] = {wj}, phi = {p}",
            K::NAME
        );
    }
    let exact = (x - 0.5 * W as f64).floor() as i64 + 1;
    assert!((i0 - exact).abs() <= 1, "{} x={x}: i0 = {i0}", K::NAME);
    for outside in [i0 - 2, i0 - 1, i0 + W as i64, i0 + W as i64 + 1] {
        let p = K::phi(x - outside as f64);
        assert!(
            p.abs() < 1e-15,
            "{} x={x}: phi at {outside} is {p}",
            K::NAME
        );
    }
}

fn check_all_weights(x: f64) {
    check_weights::<Roma3, 3>(x);
    check_weights::<Peskin4, 4>(x);
    check_weights::<Bao6, 6>(x);
    check_weights::<Cosine4, 4>(x);
    check_weights::<BSpline3, 3>(x);
    check_weights::<BSpline4, 4>(x);
    check_weights::<BSpline5, 5>(x);
    check_weights::<BSpline6, 6>(x);
}

/// Edge shifts: integers, half-integers and their neighbours in floating point.
const EDGES: [f64; 14] = [
    0.0,
    -0.0,
    0.5,
    -0.5,
    1.0 - 1e-15,
    1e-15,
    -1e-15,
    1.0,
    2.0,
    -3.0,
    1.5,
    2.5 - 2.0 * f64::EPSILON,
    1.0 - f64::EPSILON / 2.0,
    7.0 + 1e-14,
];

/// Shifts: mostly uniform, often an edge value, sometimes an integer or half-integer nudged by
/// an ulp-sized amount.
fn shift() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => -8.0..8.0f64,
        2 => prop::sample::select(EDGES.to_vec()),
        2 => (-6i32..6, prop::sample::select(vec![0.0, 0.5, -1e-15, 1e-15, 0.5 - 1e-15]))
            .prop_map(|(i, d)| i as f64 + d),
    ]
}

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 256,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "proptest-regressions/kernels.txt",
        ))),
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn moment_and_sum_conditions_hold(x in shift()) {
        for kind in KernelKind::ALL {
            check_properties(kind, x);
        }
    }

    #[test]
    fn weights_agree_with_phi(x in shift()) {
        check_all_weights(x);
    }

    #[test]
    fn phi_is_even_and_vanishes_outside_the_support(x in shift()) {
        for kind in KernelKind::ALL {
            prop_assert_eq!(kind.phi(x), kind.phi(-x));
            if x.abs() >= 0.5 * kind.width() as f64 {
                prop_assert_eq!(kind.phi(x), 0.0);
            } else {
                prop_assert!(kind.phi(x) >= -1e-15, "{} is negative at {}", kind, x);
            }
        }
    }
}

#[test]
fn properties_at_edge_shifts() {
    for x in EDGES.into_iter().chain((-4..=4).map(f64::from)) {
        for kind in KernelKind::ALL {
            check_properties(kind, x);
        }
        check_all_weights(x);
    }
}

#[test]
fn phi_at_zero_and_integers() {
    for kind in KernelKind::ALL {
        let want = expected(kind).phi0;
        let got = kind.phi(0.0);
        assert!(
            (got - want).abs() < 1e-14,
            "{kind}: phi(0) = {got}, want {want}"
        );
    }
    assert_eq!(KernelKind::Ib4.phi(1.0), 0.25);
    assert_eq!(KernelKind::Ib4.phi(-1.0), 0.25);
    assert_eq!(KernelKind::Cosine4.phi(1.0), 0.25);
    assert!((KernelKind::Ib6.phi(1.0) - 0.25).abs() < 1e-15);
    assert!((KernelKind::BSpline4.phi(1.0) - 1.0 / 6.0).abs() < 1e-15);
}

/// Piece boundaries of each kernel's piecewise definition, inside the support and at its end.
fn piece_boundaries(kind: KernelKind) -> Vec<f64> {
    match kind {
        KernelKind::Ib3 => vec![0.5, 1.5],
        KernelKind::Ib4 => vec![1.0, 2.0],
        KernelKind::Ib6 => vec![1.0, 2.0, 3.0],
        KernelKind::Cosine4 => vec![2.0],
        KernelKind::BSpline3 | KernelKind::BSpline5 => vec![0.5, 1.5, 2.5],
        KernelKind::BSpline4 | KernelKind::BSpline6 => vec![1.0, 2.0, 3.0],
        other => panic!("no pieces for {other}"),
    }
}

#[test]
fn phi_and_its_slope_are_continuous_at_piece_boundaries() {
    for kind in KernelKind::ALL {
        for b in piece_boundaries(kind) {
            for b in [b, -b] {
                let eps = 1e-10;
                let jump = (kind.phi(b + eps) - kind.phi(b - eps)).abs();
                assert!(jump < 1e-9, "{kind}: phi jumps by {jump} at {b}");
                let d = 1e-6;
                let right = (kind.phi(b + 2.0 * d) - kind.phi(b + d)) / d;
                let left = (kind.phi(b - d) - kind.phi(b - 2.0 * d)) / d;
                assert!(
                    (right - left).abs() < 1e-4,
                    "{kind}: slope jumps from {left} to {right} at {b}"
                );
            }
        }
        let edge = 0.5 * kind.width() as f64;
        assert_eq!(kind.phi(edge), 0.0);
        assert!(kind.phi(edge - 1e-9) < 1e-8, "{kind}: phi near the edge");
    }
}

#[test]
fn properties_the_table_denies_do_fail() {
    // Even-odd: IB3 and the B-splines.
    for kind in [
        KernelKind::Ib3,
        KernelKind::BSpline3,
        KernelKind::BSpline4,
        KernelKind::BSpline5,
        KernelKind::BSpline6,
    ] {
        let s = spread_of(|x| even_sum(kind, x));
        assert!(s > 1e-3, "{kind}: even sum varies by only {s}");
    }
    assert!((even_sum(KernelKind::Ib3, 0.0) - 2.0 / 3.0).abs() < TOL);
    assert!((even_sum(KernelKind::Ib3, 1.0) - 1.0 / 3.0).abs() < TOL);
    // Second moment not constant: IB3 (0.25 to 1/3), IB4 (0.5 to 0.5429), cosine.
    for kind in [KernelKind::Ib3, KernelKind::Ib4, KernelKind::Cosine4] {
        let s = spread_of(|x| moment(kind, x, 2));
        assert!(s > 1e-3, "{kind}: M2 varies by only {s}");
    }
    let ib3 = spread_of(|x| moment(KernelKind::Ib3, x, 2));
    assert!(
        (ib3 - (1.0 / 3.0 - 0.25)).abs() < 1e-3,
        "IB3 M2 range {ib3}"
    );
    let ib4 = spread_of(|x| moment(KernelKind::Ib4, x, 2));
    assert!((ib4 - 0.0429).abs() < 1e-3, "IB4 M2 range {ib4}");
    // Third moment not zero: IB3, IB4, cosine, BSpline3.
    for kind in [
        KernelKind::Ib3,
        KernelKind::Ib4,
        KernelKind::Cosine4,
        KernelKind::BSpline3,
    ] {
        let s = spread_of(|x| moment(kind, x, 3));
        assert!(s > 1e-3, "{kind}: M3 varies by only {s}");
    }
    // sum phi^2 not constant for the B-splines.
    for kind in [
        KernelKind::BSpline3,
        KernelKind::BSpline4,
        KernelKind::BSpline5,
        KernelKind::BSpline6,
    ] {
        let s = spread_of(|x| sum_sq(kind, x));
        assert!(s > 1e-3, "{kind}: sum phi^2 varies by only {s}");
    }
}

#[test]
fn cosine_first_moment_bound_is_reached() {
    // M1(r) = r - 1/2 + (cos - sin)(pi r/2)/2 is extremal where sin + cos = 4/pi.
    let theta = (4.0 / (std::f64::consts::PI * 2f64.sqrt())).asin();
    let r_star = (theta - std::f64::consts::FRAC_PI_4) / std::f64::consts::FRAC_PI_2;
    let m_star = cosine_m1(r_star);
    assert!(m_star > 0.0210 && m_star <= 0.0211, "max M1 = {m_star}");
    let sampled = (0..=2000)
        .map(|i| moment(KernelKind::Cosine4, i as f64 / 2000.0, 1).abs())
        .fold(0.0, f64::max);
    assert!(
        sampled <= m_star + 1e-15 && sampled > m_star - 1e-6,
        "sampled max {sampled}"
    );
    assert!((moment(KernelKind::Cosine4, r_star, 1) - m_star).abs() < TOL);
    assert!((moment(KernelKind::Cosine4, 1.0 - r_star, 1) + m_star).abs() < TOL);
}

#[test]
fn bao6_constant_matches_its_closed_forms() {
    let k = 59.0 / 60.0 - 29f64.sqrt() / 20.0;
    assert!((BAO6_K - k).abs() < 2e-16, "{BAO6_K} vs {k}");
    let ibamr = (59.0 / 60.0) * (1.0 - (1.0 - 3220.0 / 3481.0f64).sqrt());
    assert!((BAO6_K - ibamr).abs() < 1e-15);
    // K is the root that removes the r^2 term of gamma.
    let q = 5.0 * k * k - 59.0 * k / 6.0 + 161.0 / 36.0;
    assert!(q.abs() < 1e-14, "{q}");
    assert!((ib6_sum_sq() - 0.325_777_615_4).abs() < 1e-10);
}

#[test]
fn bsplines_match_their_explicit_pieces() {
    let b3 = |a: f64| {
        if a <= 0.5 {
            0.75 - a * a
        } else if a < 1.5 {
            0.5 * (1.5 - a).powi(2)
        } else {
            0.0
        }
    };
    let b4 = |a: f64| {
        if a <= 1.0 {
            2.0 / 3.0 - a * a + 0.5 * a.powi(3)
        } else if a < 2.0 {
            (2.0 - a).powi(3) / 6.0
        } else {
            0.0
        }
    };
    let b5 = |a: f64| {
        if a <= 0.5 {
            115.0 / 192.0 - 5.0 * a * a / 8.0 + a.powi(4) / 4.0
        } else if a <= 1.5 {
            (55.0 + 20.0 * a - 120.0 * a * a + 80.0 * a.powi(3) - 16.0 * a.powi(4)) / 96.0
        } else if a < 2.5 {
            (5.0 - 2.0 * a).powi(4) / 384.0
        } else {
            0.0
        }
    };
    let b6 = |a: f64| {
        if a <= 1.0 {
            11.0 / 20.0 - a * a / 2.0 + a.powi(4) / 4.0 - a.powi(5) / 12.0
        } else if a <= 2.0 {
            17.0 / 40.0 + 5.0 * a / 8.0 - 7.0 * a * a / 4.0 + 5.0 * a.powi(3) / 4.0
                - 3.0 * a.powi(4) / 8.0
                + a.powi(5) / 24.0
        } else if a < 3.0 {
            (3.0 - a).powi(5) / 120.0
        } else {
            0.0
        }
    };
    for i in -700..=700 {
        let r = i as f64 / 200.0;
        let a = r.abs();
        assert!((BSpline3::phi(r) - b3(a)).abs() < 1e-15, "B3 at {r}");
        assert!((BSpline4::phi(r) - b4(a)).abs() < 1e-15, "B4 at {r}");
        // The expanded middle pieces of B5 and B6 sum terms of size up to ~10, so they carry
        // rounding errors of a few 1e-15 themselves.
        assert!((BSpline5::phi(r) - b5(a)).abs() < 5e-15, "B5 at {r}");
        assert!((BSpline6::phi(r) - b6(a)).abs() < 5e-15, "B6 at {r}");
    }
}

#[test]
fn kernel_kinds_describe_their_types() {
    let names: Vec<&str> = KernelKind::ALL.iter().map(|k| k.name()).collect();
    for (i, a) in names.iter().enumerate() {
        assert!(!names[i + 1..].contains(a), "duplicate name {a}");
    }
    let widths = [3, 4, 6, 4, 3, 4, 5, 6];
    for (kind, w) in KernelKind::ALL.into_iter().zip(widths) {
        assert_eq!(kind.width(), w, "{kind}");
        assert_eq!(kind.first_moment_vanishes(), expected(kind).m1_zero);
    }
    assert_eq!(KernelKind::default(), KernelKind::Ib4);
    assert_eq!(KernelKind::Ib6.to_string(), "IB6");
    assert_eq!(KernelKind::Ib4.name(), Peskin4::NAME);
    for r in [0.0, 0.3, 1.2, 2.7] {
        assert_eq!(KernelKind::Ib6.phi(r), Bao6::phi(r));
        assert_eq!(KernelKind::BSpline5.phi(r), BSpline5::phi(r));
    }
}
