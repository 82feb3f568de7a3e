//! The mitral valve built closed (`mitral_valve.coaptation_arc > 0`): the leaflets cover the
//! ring, their lips face each other a spacing apart, and the valve carries no force as built;
//! with `chordae_slack` the chordae hold only once stretched past it.

mod heart_util;

use heart_util::*;
use ib_structure::builders::heart::{HeartPart, LeftHeart, LeftHeartParams, left_heart};

/// The points of the sheet named `name`.
fn sheet_points(part: &HeartPart, name: &str) -> Vec<[f64; 3]> {
    let x = part.structure.points();
    let sheet = part.sheets.iter().find(|s| s.name == name).unwrap();
    let mut idx: Vec<usize> = sheet.triangles.iter().flatten().copied().collect();
    idx.sort_unstable();
    idx.dedup();
    idx.into_iter().map(|i| x[i]).collect()
}

/// The free edge of the sheet named `name`: the points where its chordae start, in their
/// order (along the free edge).
fn free_edge(part: &HeartPart, name: &str) -> Vec<[f64; 3]> {
    let x = part.structure.points();
    let pts = sheet_points(part, name);
    part.chordae
        .iter()
        .map(|c| x[c[0]])
        .filter(|p| pts.contains(p))
        .collect()
}

/// The coaptation arc's circle (centre, radius) recomputed from the built ring: the arc joins
/// the ring's first point and its point at `anterior_span` (the commissures), `ratio` times
/// as long as their chord, bowed away from the anterior leaflet (towards `-x`).
fn arc_circle(h: &LeftHeart, ratio: f64) -> ([f64; 2], f64) {
    let ring = &h.landmarks.mitral_ring;
    let x = h.mitral_valve.structure.points();
    let n = ring.valve.len();
    let span = LeftHeartParams::default().mitral_valve.anterior_span;
    let c = (span / 360.0 * n as f64).round() as usize;
    let (a, b) = (x[ring.valve[0]], x[ring.valve[c]]);
    let d = (b[0] - a[0]).hypot(b[1] - a[1]);
    // theta / sin(theta) = ratio by bisection on (0, pi/2].
    let (mut lo, mut hi) = (1e-6, std::f64::consts::FRAC_PI_2);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid / mid.sin() < ratio {
            lo = mid
        } else {
            hi = mid
        }
    }
    let theta = 0.5 * (lo + hi);
    let rho = 0.5 * d / theta.sin();
    let m = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
    // The centre is on the anterior (+x) side of the chord.
    let normal = [(b[1] - a[1]) / d, -(b[0] - a[0]) / d];
    let sign = if normal[0] > 0.0 { 1.0 } else { -1.0 };
    let back = rho * theta.cos();
    (
        [
            m[0] + sign * back * normal[0],
            m[1] + sign * back * normal[1],
        ],
        rho,
    )
}

fn closed() -> LeftHeartParams {
    let mut p = LeftHeartParams::default();
    p.mitral_valve.coaptation_arc = 1.3;
    p.mitral_valve.skirt = 0.4;
    p
}

#[test]
fn a_mitral_valve_built_closed_covers_its_ring() {
    let (open, shut) = (heart(), left_heart(&closed()).unwrap());
    let c = shut.landmarks.mitral_ring.center;
    let r = shut.landmarks.mitral_ring.radius;
    let s = LeftHeartParams::default().spacing;
    // Seen from the atrium, every point of the ring's disc within 0.9 r of its centre has a
    // leaflet point within 0.75 s (horizontally): no passage a kernel could see. The funnel
    // built open leaves its orifice.
    let uncovered = |part: &HeartPart| {
        let x = part.structure.points();
        let mut holes = 0;
        let n = 40;
        for i in -n..=n {
            for j in -n..=n {
                let q = [0.9 * r * i as f64 / n as f64, 0.9 * r * j as f64 / n as f64];
                if q[0].hypot(q[1]) > 0.9 * r {
                    continue;
                }
                let near = x.iter().any(|p| {
                    (p[0] - c[0] - q[0]).hypot(p[1] - c[1] - q[1]) <= 0.75 * s
                        && p[2] <= c[2] + 1e-9
                });
                holes += usize::from(!near);
            }
        }
        holes
    };
    assert_eq!(uncovered(&shut.mitral_valve), 0);
    assert!(uncovered(&open.mitral_valve) > 1000, "the funnel's orifice");
    // The lips: every free-edge point (where a chorda starts) of the shorter, posterior
    // leaflet has a point of the anterior leaflet's skirt within 1.5 s and none closer than
    // 0.5 s: face to face, not touching. (The anterior leaflet hangs lower, 2.0 cm against
    // 1.6 at the middle.)
    let ant = sheet_points(&shut.mitral_valve, "anterior leaflet");
    let free = free_edge(&shut.mitral_valve, "posterior leaflet");
    assert!(free.len() > 20, "{} free-edge points", free.len());
    for p in &free {
        let g = ant
            .iter()
            .map(|q| dist(*p, *q))
            .fold(f64::INFINITY, f64::min);
        assert!(
            (0.5 * s..=1.5 * s).contains(&g),
            "a free-edge point {g} cm from the other leaflet (spacing {s})"
        );
    }
    // Each free edge lies on its offset circle about the arc's centre: the anterior half a
    // spacing inside, the posterior half a spacing outside; each runs from its first
    // commissure to its second (the anterior from the ring's first point towards +y, the
    // posterior back).
    let (centre, rho) = arc_circle(&shut, 1.3);
    let ring = &shut.landmarks.mitral_ring;
    for (name, offset, first_y) in [
        ("anterior leaflet", -0.5 * s, -1.0),
        ("posterior leaflet", 0.5 * s, 1.0),
    ] {
        let edge = free_edge(&shut.mitral_valve, name);
        for p in &edge {
            let d = (p[0] - centre[0]).hypot(p[1] - centre[1]);
            assert!(
                (d - (rho + offset)).abs() < 1e-9,
                "{name}: {d} from the centre, not {}",
                rho + offset
            );
        }
        let (y0, y1) = (
            edge[0][1] - ring.center[1],
            edge[edge.len() - 1][1] - ring.center[1],
        );
        assert!(
            y0 * first_y > 0.5 * r && y1 * first_y < -0.5 * r,
            "{name}: from {y0} to {y1}"
        );
    }
    // Links within the spacing; no force as built (cables at rest, chordae without slack).
    assert_links_within(&shut.mitral_valve, 1.05 * s);
    let st = &shut.mitral_valve.structure;
    assert_eq!(st.energy(st.points(), 0.0), 0.0);
}

#[test]
fn a_coaptation_arc_out_of_range_is_refused_by_name() {
    for bad in [0.5, 1.0, 1.6, f64::NAN, -1.0] {
        let mut p = closed();
        p.mitral_valve.coaptation_arc = bad;
        let err = left_heart(&p).unwrap_err().to_string();
        assert!(err.contains("mitral_valve.coaptation_arc"), "{bad}: {err}");
    }
    // A half circle on an anterior span of 180 degrees is the ring itself: the posterior
    // leaflet would have no width. Refused by the arc's angle with the ring.
    let mut p = closed();
    p.mitral_valve.anterior_span = 180.0;
    p.mitral_valve.coaptation_arc = std::f64::consts::FRAC_PI_2;
    let err = left_heart(&p).unwrap_err().to_string();
    assert!(
        err.contains("mitral_valve.coaptation_arc") && err.contains("meets the ring"),
        "{err}"
    );
    p.mitral_valve.coaptation_arc = 1.2;
    assert!(left_heart(&p).is_ok());
    for good in [0.0, 1.1, std::f64::consts::FRAC_PI_2] {
        let mut p = closed();
        p.mitral_valve.coaptation_arc = good;
        assert!(left_heart(&p).is_ok(), "{good}");
    }
}

/// The mitral valve's energy once its papillary tips have moved `dz` down, less the same
/// with chordae 1000 times softer: the chordae's own share.
fn chordae_energy(p: &LeftHeartParams, dz: f64) -> f64 {
    let energy = |p: &LeftHeartParams| {
        let h = left_heart(p).unwrap();
        let mv = &h.mitral_valve;
        let mut x = mv.structure.points().to_vec();
        let mut tips: Vec<usize> = mv.chordae.iter().map(|c| c[1]).collect();
        tips.sort_unstable();
        tips.dedup();
        assert_eq!(tips.len(), 2);
        for t in tips {
            x[t][2] -= dz;
        }
        mv.structure.energy(&x, 0.0)
    };
    let mut soft = *p;
    soft.mitral_valve.chordae_stiffness *= 1e-3;
    energy(p) - energy(&soft)
}

#[test]
fn the_chordae_of_a_valve_built_closed_are_taut_as_built() {
    // Pulling the tips 0.001 cm down stretches every chorda of the closed build by about
    // that much: energy ~ (K / 2) dz^2 cos^2 over them, K = 6e6 dyn/cm in all. Most of the
    // funnel's chordae are slack by much more than 0.001 cm (their rest length is that of
    // the leaflet swung shut, where that is the longer), so they store far less.
    let dz = 1e-3;
    let k = LeftHeartParams::default().mitral_valve.chordae_stiffness;
    let shut = chordae_energy(&closed(), dz);
    assert!(
        shut > 0.05 * 0.5 * k * dz * dz && shut < 0.5 * k * dz * dz * (1.0 + 1e-6),
        "{shut} erg"
    );
    // Measured: 2.64 erg of the 3.0 bound closed, 0.13 erg for the funnel.
    let open = chordae_energy(&LeftHeartParams::default(), dz);
    assert!(open < 0.1 * shut, "funnel {open} erg, closed {shut} erg");
}

#[test]
fn slack_chordae_hold_only_once_stretched_past_their_slack() {
    // Chordae 10% longer than built (~0.2-0.3 cm on chordae ~2-3 cm long): tips 0.05 cm
    // down leave every one slack; tips 1 cm down stretch them. A tip moved by `dz` lengthens
    // a chorda by `e <= dz`, which stores `(K / 2) e^2` at rest as built and `(K / 2) (e - 0.1
    // L)^2` with the slack: less by a factor `(1 - 0.1 L / e)^2 <= (1 - 0.1 L_min / dz)^2`.
    let mut slack = closed();
    slack.mitral_valve.chordae_slack = 0.1;
    let taut = closed();
    let near = chordae_energy(&slack, 0.05);
    let reference = chordae_energy(&taut, 0.05);
    assert!(reference > 0.0, "{reference} erg");
    assert!(
        near.abs() < 1e-9 * reference,
        "{near} erg against {reference}"
    );
    let h = left_heart(&taut).unwrap();
    let x = h.mitral_valve.structure.points();
    let l_min = h
        .mitral_valve
        .chordae
        .iter()
        .map(|c| dist(x[c[0]], x[c[1]]))
        .fold(f64::INFINITY, f64::min);
    // The near case leaves every chorda slack only if its slack exceeds the tips' 0.05 cm.
    assert!(0.1 * l_min > 0.05, "shortest chorda {l_min} cm");
    let dz = 1.0;
    let bound = (1.0 - 0.1 * l_min / dz).powi(2);
    let far = chordae_energy(&slack, dz);
    let far_taut = chordae_energy(&taut, dz);
    assert!(
        far > 0.0 && far <= bound * far_taut * (1.0 + 1e-9),
        "{far} erg, at rest as built {far_taut}, bound {bound} (shortest chorda {l_min} cm)"
    );
}

#[test]
fn chordae_slack_is_refused_out_of_range_or_off_the_closed_cable_build() {
    for bad in [-0.1, 0.6, f64::NAN] {
        let mut p = closed();
        p.mitral_valve.chordae_slack = bad;
        let err = left_heart(&p).unwrap_err().to_string();
        assert!(err.contains("mitral_valve.chordae_slack"), "{bad}: {err}");
    }
    // The funnel's chordae take their slack from `coaptation_depth`; linear chordae would push.
    let mut funnel = LeftHeartParams::default();
    funnel.mitral_valve.chordae_slack = 0.1;
    let err = left_heart(&funnel).unwrap_err().to_string();
    assert!(err.contains("mitral_valve.chordae_slack"), "{err}");
    let mut linear = closed();
    linear.mitral_valve.chordae_slack = 0.1;
    linear.mitral_valve.fiber_law = ib_structure::SpringLaw::Linear;
    let err = left_heart(&linear).unwrap_err().to_string();
    assert!(err.contains("mitral_valve.chordae_slack"), "{err}");
    for good in [0.0, 0.25, 0.5] {
        let mut p = closed();
        p.mitral_valve.chordae_slack = good;
        assert!(left_heart(&p).is_ok(), "{good}");
    }
}
