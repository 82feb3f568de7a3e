//! The mitral valve: two leaflets hanging from the mitral ring as an open funnel (or built
//! closed, meeting along a coaptation arc), chordae from their free edges to two papillary
//! tips, each carried on the ventricular wall by a papillary muscle: links from the tip to
//! copies of its nearest endocardial points.

use std::f64::consts::PI;

use super::layout::Layout;
use super::mesh::{Kind, PartBuilder, SheetBuilder, Stiffness};
use super::rows::{ZIP_GAP, ZIP_ROW, resample, zip, zip_gap};
use super::{LeftHeartParams, PartId};
use crate::SpringLaw;
use crate::vector::{norm, sub};

/// The built mitral valve before the final translation.
#[derive(Debug)]
pub(crate) struct MitralBuild {
    pub part: PartBuilder,
    /// The ring copy (`RingGeom::points` order).
    pub ring: Vec<usize>,
    /// The papillary tips.
    pub tips: [usize; 2],
    /// The copies of ventricular wall points the papillary links end on:
    /// `[index in the ventricle, index in the valve]`.
    pub wall: Vec<[usize; 2]>,
}

/// How many endocardial points carry each papillary tip.
const PAPILLARY_ROOTS: usize = 8;

/// The coaptation line of a valve built closed (`coaptation_arc > 0`): a circular arc in the
/// ring plane from the first commissure `a` to the second `b`, of length `ratio |b - a|`,
/// bowed away from the anterior leaflet (towards `-n_a`, `n_a` the unit vector from the ring's
/// centre to the anterior leaflet's middle).
#[derive(Debug, Clone, Copy)]
struct CoaptationArc {
    /// Centre of the arc's circle (on the anterior side of the chord).
    center: [f64; 2],
    radius: f64,
    /// Half the angle the arc subtends at `center`.
    half_angle: f64,
    /// Unit vectors: from `center` towards the arc's middle, and along the chord from `a` to `b`.
    n: [f64; 2],
    e: [f64; 2],
}

impl CoaptationArc {
    fn new(a: [f64; 2], b: [f64; 2], ratio: f64) -> CoaptationArc {
        let d = (b[0] - a[0]).hypot(b[1] - a[1]);
        let e = [(b[0] - a[0]) / d, (b[1] - a[1]) / d];
        // The chord's normal away from the anterior leaflet: with the commissures in
        // counterclockwise order round the anterior leaflet, `e` turned counterclockwise.
        let n = [-e[1], e[0]];
        let t = arc_half_angle(ratio);
        let radius = 0.5 * d / t.sin();
        let m = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
        let back = radius * t.cos();
        CoaptationArc {
            center: [m[0] - back * n[0], m[1] - back * n[1]],
            radius,
            half_angle: t,
            n,
            e,
        }
    }

    /// The arc's length.
    fn length(&self) -> f64 {
        2.0 * self.half_angle * self.radius
    }

    /// The point at fraction `u` of the arc from `a`, `offset` outwards (away from `center`).
    fn point(&self, u: f64, offset: f64) -> [f64; 2] {
        let psi = self.half_angle * (2.0 * u - 1.0);
        let r = self.radius + offset;
        let (sn, cs) = psi.sin_cos();
        [
            self.center[0] + r * (cs * self.n[0] + sn * self.e[0]),
            self.center[1] + r * (cs * self.n[1] + sn * self.e[1]),
        ]
    }
}

/// The half angle `theta` of a circular arc `ratio` times as long as its chord:
/// `theta / sin(theta) = ratio`, for `ratio` in `[1, pi/2]` (`theta` in `[0, pi/2]`). Newton
/// from the half circle: `theta / sin(theta)` is increasing and convex on `(0, pi)`, so the
/// iterates fall monotonically onto the root.
pub(crate) fn arc_half_angle(ratio: f64) -> f64 {
    let mut t = std::f64::consts::FRAC_PI_2;
    for _ in 0..50 {
        let f = t / t.sin() - ratio;
        if f.abs() < 1e-15 {
            break;
        }
        let df = (t.sin() - t * t.cos()) / (t.sin() * t.sin());
        t -= f / df;
    }
    t
}

/// Which leaflet [`leaflet`] builds: the anterior one runs from the first commissure to the
/// second, the posterior one back.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    Anterior,
    Posterior,
}

/// One leaflet over the ring points `top` (counterclockwise, from one commissure to the
/// other), as rows of constant `eta` in `[0, 1]` across `xi` in `[0, 1]`:
///
/// ```text
/// angle  = phi0 + gamma eta + xi (span - 2 gamma eta)     (commissural slits open downwards)
/// radius = r (1 - (1 - free_edge_fraction) min(eta / (1 - skirt), 1))   (the funnel narrows)
/// z      = -eta H(xi),  H(xi) = Hc + (Hmid - Hc) sin(pi xi)
/// ```
///
/// so with a `skirt` the last `skirt` of the drop hangs straight down at the free-edge radius.
/// Built closed (`coaptation_arc > 0`), the horizontal position at `(xi, eta)` is instead
/// `P + (F(xi) - P) min(eta / (1 - skirt), 1)`, `P` the point at the angle above on the ring's
/// circle (so the commissural slits open downwards as for the funnel) and `F(xi)` the free
/// edge's point: `F` runs along the coaptation arc, inset from each commissure by half the
/// `commissure_gap`, half a spacing inside it for the anterior leaflet and outside it for
/// the posterior one.
///
/// Rows are resampled at equal arclength (`0.7 s`) and zipped together; returns the sheet
/// and its rows with their `eta`, from the ring (`top`, `eta = 0`) to the free edge (the last,
/// `eta = 1`).
fn leaflet(
    pb: &mut PartBuilder,
    top: &[usize],
    lay: &Layout,
    p: &LeftHeartParams,
    side: Side,
) -> (SheetBuilder, Vec<(f64, Vec<usize>)>) {
    let (mid_length, name) = match side {
        Side::Anterior => (p.mitral_valve.anterior_length, "anterior leaflet"),
        Side::Posterior => (p.mitral_valve.posterior_length, "posterior leaflet"),
    };
    let mv = &p.mitral_valve;
    let g = &lay.mitral;
    let s = lay.s;
    // The ring copy is the part's first `count` points: `top[0]` is a ring index.
    let phi0 = g.angle(top[0]);
    let span = 2.0 * PI * (top.len() - 1) as f64 / g.count as f64;
    let r_free = mv.free_edge_fraction * g.radius;
    let gamma = 0.5 * mv.commissure_gap * s / r_free;
    let h = |xi: f64| mv.commissure_length + (mid_length - mv.commissure_length) * (PI * xi).sin();
    let arc = (mv.coaptation_arc > 0.0).then(|| {
        let c = lay.commissure;
        let at = |m: usize| {
            let t = g.angle(m);
            [
                g.center[0] + g.radius * t.cos(),
                g.center[1] + g.radius * t.sin(),
            ]
        };
        CoaptationArc::new(at(0), at(c), mv.coaptation_arc)
    });
    let point = |xi: f64, eta: f64| {
        let t = phi0 + gamma * eta + xi * (span - 2.0 * gamma * eta);
        let w = (eta / (1.0 - mv.skirt)).min(1.0);
        let z = g.center[2] - eta * h(xi);
        match &arc {
            None => {
                let r = g.radius + (r_free - g.radius) * w;
                [g.center[0] + r * t.cos(), g.center[1] + r * t.sin(), z]
            }
            Some(arc) => {
                let inset = 0.5 * mv.commissure_gap * s / arc.length();
                let along = inset + xi * (1.0 - 2.0 * inset);
                let (u, offset) = match side {
                    Side::Anterior => (along, -0.5 * s),
                    Side::Posterior => (1.0 - along, 0.5 * s),
                };
                let f = arc.point(u, offset);
                let ring = [
                    g.center[0] + g.radius * t.cos(),
                    g.center[1] + g.radius * t.sin(),
                ];
                [
                    ring[0] + (f[0] - ring[0]) * w,
                    ring[1] + (f[1] - ring[1]) * w,
                    z,
                ]
            }
        }
    };
    // Rows: the largest step `|dX/d eta| / K` below the zipper gap (`X` is piecewise linear
    // in `eta`, with a kink where a skirt starts).
    let ring_chord = 2.0 * g.radius * (PI / g.count as f64).sin();
    let gap = (ZIP_GAP * s).min(zip_gap(ring_chord, ZIP_ROW * s, s));
    let kink = 1.0 - mv.skirt;
    let speed = (0..=64)
        .map(|i| {
            let xi = i as f64 / 64.0;
            let cone = norm(&sub(&point(xi, kink), &point(xi, 0.0))) / kink;
            let skirt = match mv.skirt > 0.0 {
                true => norm(&sub(&point(xi, 1.0), &point(xi, kink))) / mv.skirt,
                false => 0.0,
            };
            cone.max(skirt)
        })
        .fold(0.0, f64::max);
    let rows_k = ((speed / gap).ceil() as usize).max(1);
    let st = Stiffness {
        fiber: mv.fiber_stiffness,
        cross: mv.cross_stiffness,
    };
    let mut sheet = SheetBuilder::new(name, false, st);
    sheet.mark_row(top, false, Kind::Fiber(1.0));
    let mut rows = vec![(0.0, top.to_vec())];
    for k in 1..=rows_k {
        let eta = k as f64 / rows_k as f64;
        let row = pb.extend(resample(|xi| point(xi, eta), ZIP_ROW * s));
        sheet.mark_row(&row, false, Kind::Fiber(1.0));
        // Rows go down: the lower row first, as for every other zipped sheet.
        let prev = &rows[rows.len() - 1].1;
        sheet.triangles.extend(zip(&row, prev, &pb.points, false));
        rows.push((eta, row));
    }
    (sheet, rows)
}

/// Where the point `x` of an open leaflet is once the valve has closed: its column (the
/// straight segment from the ring point at the same angle to `x`, of length `l`) swung about
/// the ring inwards until `x` is `depth` below the ring plane, at horizontal distance
/// `sqrt(l^2 - depth^2)` from the ring (past the axis if that is longer than the radius).
fn closed_column_point(x: [f64; 3], center: [f64; 3], radius: f64, depth: f64) -> [f64; 3] {
    let (dx, dy) = (x[0] - center[0], x[1] - center[1]);
    let r = dx.hypot(dy);
    let drop = center[2] - x[2];
    let l = (radius - r).hypot(drop);
    let reach = (l * l - depth * depth).max(0.0).sqrt();
    let scale = (radius - reach) / r;
    [
        center[0] + scale * dx,
        center[1] + scale * dy,
        center[2] - depth,
    ]
}

/// Builds the mitral valve in local coordinates. `wall` are the ventricle's points and
/// `cavity` its cavity's triangles (whose vertices are the candidate papillary roots).
pub(crate) fn mitral_valve(
    p: &LeftHeartParams,
    lay: &Layout,
    wall: &[[f64; 3]],
    cavity: &[[usize; 3]],
) -> MitralBuild {
    let mv = &p.mitral_valve;
    let g = &lay.mitral;
    let mut pb = PartBuilder::new(PartId::MitralValve);
    let ring = pb.extend(g.points());
    let c = lay.commissure;
    // Anterior: ring points 0..=c (towards the aorta); posterior: c..=count (wrapping to 0).
    let anterior: Vec<usize> = ring[..=c].to_vec();
    let mut posterior: Vec<usize> = ring[c..].to_vec();
    posterior.push(ring[0]);
    let (sa, rows_a) = leaflet(&mut pb, &anterior, lay, p, Side::Anterior);
    let (sp, rows_p) = leaflet(&mut pb, &posterior, lay, p, Side::Posterior);
    pb.sheets.push(sa);
    pb.sheets.push(sp);

    // Chordae: every free-edge point (and, with `belly_chordae`, every point of the row that
    // far down each leaflet) to its nearer papillary tip, slack until the leaflet column
    // reaches its closed position: a point at `eta` of its column then lies `eta` times the
    // coaptation depth below the ring.
    let tips = [pb.push(lay.papillary[0]), pb.push(lay.papillary[1])];
    let last = |rows: &[(f64, Vec<usize>)]| rows.len() - 1;
    // The row nearest `belly_chordae` of the way down, never the ring's or the free edge's.
    let belly = |n: usize| {
        let k = (mv.belly_chordae * n as f64).round() as usize;
        (mv.belly_chordae > 0.0 && n >= 2).then(|| k.clamp(1, n - 1))
    };
    let mut held = vec![&rows_a[last(&rows_a)], &rows_p[last(&rows_p)]];
    held.extend(belly(last(&rows_a)).map(|k| &rows_a[k]));
    held.extend(belly(last(&rows_p)).map(|k| &rows_p[k]));
    let k = mv.chordae_stiffness / (held[0].1.len() + held[1].1.len()) as f64;
    for (eta, row) in held {
        for &f in row {
            let d = |t: usize| norm(&sub(&pb.points[f], &pb.points[t]));
            let tip = if d(tips[0]) <= d(tips[1]) {
                tips[0]
            } else {
                tips[1]
            };
            let slack = if mv.fiber_law == SpringLaw::Cable && mv.coaptation_arc == 0.0 {
                let depth = eta * mv.coaptation_depth;
                let closed = closed_column_point(pb.points[f], g.center, g.radius, depth);
                (norm(&sub(&closed, &pb.points[tip])) - d(tip)).max(0.0)
            } else {
                // A spring that pushes must start at rest; a valve built closed is held
                // where it is built, or `chordae_slack` of each chorda's length further.
                mv.chordae_slack * d(tip)
            };
            pb.chordae.push((f, tip, k, slack));
        }
    }
    // Papillary muscles: each tip linked to copies of its nearest endocardial points below
    // the base (the cavity's vertices off the base plate), so the tips move with the wall.
    let mut roots: Vec<usize> = cavity.iter().flatten().copied().collect();
    roots.sort_unstable();
    roots.dedup();
    roots.retain(|&i| wall[i][2] < -lay.s);
    let mut copies: Vec<[usize; 2]> = Vec::new();
    for &tip in &tips {
        let at = pb.points[tip];
        let dist = |i: usize| norm(&sub(&wall[i], &at));
        roots.sort_by(|&i, &j| dist(i).total_cmp(&dist(j)).then(i.cmp(&j)));
        let k = mv.papillary_stiffness / PAPILLARY_ROOTS as f64;
        for &w in &roots[..PAPILLARY_ROOTS.min(roots.len())] {
            let copy = match copies.iter().find(|c| c[0] == w) {
                Some(c) => c[1],
                None => {
                    let c = pb.push(wall[w]);
                    copies.push([w, c]);
                    c
                }
            };
            pb.radial.push((tip, copy, k));
        }
    }
    MitralBuild {
        part: pb,
        ring,
        tips,
        wall: copies,
    }
}

#[cfg(test)]
mod tests {
    use super::{CoaptationArc, closed_column_point};

    #[test]
    fn the_coaptation_arc_joins_the_commissures_with_its_length_and_bows_away() {
        // Commissures of a ring of radius 1.3 about the origin, 120 degrees round +x.
        let r = 1.3;
        let t = 60f64.to_radians();
        let (a, b) = ([r * t.cos(), -r * t.sin()], [r * t.cos(), r * t.sin()]);
        let d = 2.0 * r * t.sin();
        for ratio in [1.1, 1.3, std::f64::consts::FRAC_PI_2] {
            let arc = CoaptationArc::new(a, b, ratio);
            assert!((arc.length() - ratio * d).abs() < 1e-12, "{ratio}");
            for (u, end) in [(0.0, a), (1.0, b)] {
                let x = arc.point(u, 0.0);
                assert!((x[0] - end[0]).hypot(x[1] - end[1]) < 1e-12);
            }
            // The polyline through many points has the arc's length; the middle lies on
            // the chord's normal, bowed towards -x (away from the anterior leaflet).
            let pts: Vec<[f64; 2]> = (0..=4000)
                .map(|i| arc.point(i as f64 / 4000.0, 0.0))
                .collect();
            let len: f64 = pts
                .windows(2)
                .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
                .sum();
            assert!(
                (len - ratio * d).abs() < 1e-6,
                "{len} against {}",
                ratio * d
            );
            let mid = arc.point(0.5, 0.0);
            assert!(mid[1].abs() < 1e-12 && mid[0] < r * t.cos());
            // An offset point is that much farther from the arc's centre.
            let (x, y) = (arc.point(0.3, 0.1), arc.point(0.3, 0.0));
            let dc = |p: [f64; 2]| (p[0] - arc.center[0]).hypot(p[1] - arc.center[1]);
            assert!((dc(x) - dc(y) - 0.1).abs() < 1e-12);
        }
        // The half circle: its centre is the chord's middle.
        let half = CoaptationArc::new(a, b, std::f64::consts::FRAC_PI_2);
        assert!((half.center[0] - r * t.cos()).abs() < 1e-12 && half.center[1].abs() < 1e-12);
    }

    #[test]
    fn the_closed_free_edge_is_the_column_swung_about_the_ring() {
        let (c, radius) = ([1.0, -2.0, 3.0], 1.3);
        // A column from the ring point at angle a down to radius 1.1 at depth 2: length l.
        let a: f64 = 0.7;
        let x = [c[0] + 1.1 * a.cos(), c[1] + 1.1 * a.sin(), c[2] - 2.0];
        let l = 0.2f64.hypot(2.0);
        let ring = [c[0] + radius * a.cos(), c[1] + radius * a.sin(), c[2]];
        let y = closed_column_point(x, c, radius, 0.5);
        let d: Vec<f64> = (0..3).map(|k| y[k] - ring[k]).collect();
        assert!(((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() - l).abs() < 1e-12);
        assert!((y[2] - (c[2] - 0.5)).abs() < 1e-15);
        // Past the axis, on the line through the ring point and the axis.
        let past = (radius - (l * l - 0.25).sqrt()) / radius;
        assert!(past < 0.0);
        for k in 0..2 {
            assert!((y[k] - c[k] - past * (ring[k] - c[k])).abs() < 1e-12);
        }
    }
}
