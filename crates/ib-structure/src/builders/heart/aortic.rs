//! The aortic valve: three cusps in the aortic ring, in the closed position.
//!
//! In the ring's plane (centre `O`), cusp `k` spans the ring between the commissures `A` and
//! `B`, ring points at `120 k` and `120 (k + 1)` degrees. Its free edge runs from `A` straight
//! to the cusp's apex and on to `B`; the apex lies on the sector's bisector,
//! `g / (2 sin 60)` from the centre (`g` the coaptation gap), so the three apexes form a
//! triangle of side `g` around the centre and neighbouring free edges open from 0 at their
//! commissure to `g` there.
//!
//! The fibers run **from commissure to commissure**, as the collagen of real cusps: row
//! `sigma` in `(0, 1]` is, in the plane, the blend `(1 - sigma) arc(lambda) + sigma
//! edge(lambda)` of the ring arc and the free edge (`lambda` in `[0, 1]` from `A` to `B`),
//! sagging towards the ventricle as
//!
//! ```text
//! z(sigma, lambda) = -D sin(pi sigma) sin(pi lambda)
//! ```
//!
//! Every row is about as long as the ring arc between the commissures (the arc is
//! `2 pi r_a / 3 = 2.09 r_a`, the free edge about `2 r_a`), so the cusps can open against the
//! aortic wall without stretching their fibers. (Arcs of constant radius about the centre, an
//! earlier layout, lock the valve shut: opening moves them outwards and stretches them.)
//! Rows share the commissure points and are joined by zippers (radial links).
//!
//! # Built open (`open_radius > 0`)
//!
//! Valves built closed stay glued at coarse grids (two sheets much closer than the kernel's
//! support move with one interpolated velocity, and the force that would pull them apart is
//! nearly a gradient normal to the slit, which the projection takes up as pressure). The open
//! build starts from the other end: the cusps stand in the aorta, above the ring, and leave a
//! central orifice of radius `r_e = open_radius r_a`, with a pocket between each cusp and the
//! aortic wall for the backflow to fill. Cusp `k` still spans the ring arc from commissure
//! `A` to `B`; its commissure posts stand on the wall at the height `H` (the cusp height,
//! rounded to an even row of the aorta's tube), and its row `sigma` in `(0, 1]` runs, in
//! cylindrical coordinates about the axis,
//!
//! ```text
//! r = r_a - sigma (r_a - r_e) sin(pi lambda),   psi = psi_A + lambda 120 deg,
//! z = sigma (H - d sin(pi lambda))
//! ```
//!
//! from the commissure line above `A` (on the wall, `r = r_a`) to the one above `B`: the free
//! edge (`sigma = 1`) hangs between the posts, its middle `d` below them and `r_e` from the
//! axis. The dip `d` makes the free edge `free_edge_slack` longer than `2 r_a`, the length
//! from post to centre and back that closing takes; and the cusp's middle, from the ring to
//! the free edge, must be at least `r_a` long to reach the centre (else the build fails,
//! naming `cusp_height`). So the cusps can fold in to close without stretching (the links are
//! cables). Neighbouring cusps share the commissure lines, whose top points (the commissure
//! posts) are copies of the aorta's tube points there ([`AorticBuild::posts`]). With sinuses
//! (`aorta.sinus_bulge > 0`) the posts stand at the sinotubular junction, `cusp_height` ring
//! radii up exactly, and the pocket behind each cusp reaches out into its sinus.
//!
//! # Built closed on posts (`coaptation_drop > 0`)
//!
//! The open build cannot close: to meet at the centre at a height `z_c`, a cusp's middle must
//! be at least `hypot(r_a, z_c)` long from the ring to the free edge, and each half of the
//! free edge at least `hypot(r_a, H - z_c)` from its post; the open build gets its free-edge
//! length by dipping the edge, which shortens the middle by as much, and with an orifice of at
//! least 0.2 ring radii, any `free_edge_slack` and posts up to 3 ring radii high (the free edge
//! above the ring) the two never hold together: the highest centre the middle reaches stays
//! more than 0.1 ring radii below the lowest the free edge reaches
//! (`tests::cusps_built_open_cannot_reach_the_centre`). The cusps then stop short of the axis
//! in diastole, and the hole between them is sealed only by the kernel's width.
//!
//! This build starts from the closed state, with the posts of the open build: cusp `k`'s
//! commissure lines stand on the wall from `A` and `B` up to the posts at height `H`, and its
//! row `sigma` blends, in the ring's plane, the ring arc and the free edge of the flat closed
//! build (straight from `A` to the apex `g / (2 sin 60)` out on the cusp's bisector and on to
//! `B`), at the height
//!
//! ```text
//! z(sigma, lambda) = sigma (H - (H - z_c) t(lambda)) - D sin(pi sigma) sin(pi lambda)
//! ```
//!
//! where `t` runs from 0 at the commissures to 1 at the apex (`2 lambda`, then `2 - 2 lambda`)
//! and `z_c = H - coaptation_drop r_a`. So each free edge falls in a straight line from its
//! posts to the apex, face to face with its neighbours' across the commissures' radial planes
//! (`g / 2` from each at the apex, less nearer the posts), and the belly sags by `D`. Each
//! half of the free edge is `hypot(run, coaptation_drop r_a)` long (`run` about `r_a`, post to
//! apex), longer than the ring arc's `pi r_a / 3` once the drop is above about a third of
//! `r_a`: the cusps can open against the wall without stretching their free edges.

use std::f64::consts::PI;

use super::layout::{Layout, RingGeom};
use super::mesh::{Kind, PartBuilder, SheetBuilder, Stiffness};
use super::rows::{ZIP_GAP, ZIP_ROW, resample, zip, zip_gap};
use super::{HeartError, LeftHeartParams, PartId};

/// A valve point that is a copy of a point of the aorta's tube.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Post {
    /// The point in the valve.
    pub point: usize,
    /// Its row in the tube (row 0 the ring).
    pub row: usize,
    /// Its index in that row.
    pub column: usize,
}

/// The built aortic valve before the final translation.
#[derive(Debug)]
pub(crate) struct AorticBuild {
    pub part: PartBuilder,
    /// The ring copy (`RingGeom::points` order).
    pub ring: Vec<usize>,
    /// The commissure posts of a valve built open (none for the closed build).
    pub posts: Vec<Post>,
}

/// What both builds share: the meshing steps and the cusps' stiffness.
struct Frame {
    /// In-row spacing of the cusps' rows.
    step: f64,
    /// Ring points per cusp.
    third: usize,
    /// The cusps' membrane stiffness.
    st: Stiffness,
    /// The largest gap between rows (the zipper's limit, and the first row's next to the
    /// ring's chords).
    limit: f64,
}

impl Frame {
    fn new(p: &LeftHeartParams, lay: &Layout) -> Self {
        let (g, s, av) = (&lay.aortic, lay.s, &p.aortic_valve);
        let step = ZIP_ROW * s;
        let ring_chord = 2.0 * g.radius * (PI / g.count as f64).sin();
        Self {
            step,
            third: g.count / 3,
            st: Stiffness {
                fiber: av.fiber_stiffness,
                cross: av.cross_stiffness,
            },
            limit: (ZIP_GAP * s).min(zip_gap(ring_chord, step, s)),
        }
    }
}

/// The point at radius `r`, angle `psi` and height `z` about the ring's centre.
fn at(g: &RingGeom, r: f64, psi: f64, z: f64) -> [f64; 3] {
    let c = g.center;
    [c[0] + r * psi.cos(), c[1] + r * psi.sin(), c[2] + z]
}

/// Builds the aortic valve in local coordinates.
pub(crate) fn aortic_valve(p: &LeftHeartParams, lay: &Layout) -> Result<AorticBuild, HeartError> {
    if p.aortic_valve.open_radius > 0.0 {
        return open_valve(p, lay);
    }
    if p.aortic_valve.coaptation_drop > 0.0 {
        return closed_on_posts(p, lay);
    }
    let av = &p.aortic_valve;
    let g = &lay.aortic;
    let s = lay.s;
    let mut pb = PartBuilder::new(PartId::AorticValve);
    let ring = pb.extend(g.points());
    let gap = av.coaptation_gap * s;
    let r_a = g.radius;
    let r_apex = 0.5 * gap / (PI / 3.0).sin();
    let depth = av.belly_depth * r_a;
    let fr = Frame::new(p, lay);
    let (step, third, st, limit) = (fr.step, fr.third, fr.st, fr.limit);
    let at = |r: f64, psi: f64, z: f64| at(g, r, psi, z);
    // Rows: as many as keep the gap between neighbouring rows at mid-span below the zipper's
    // limit (the first one below the limit next to the ring's chords).
    let mid = |sigma: f64| {
        let r = r_a + sigma * (r_apex - r_a);
        [r, -depth * (PI * sigma).sin()]
    };
    let rows = (1..)
        .find(|&n: &usize| {
            (1..=n).all(|j| {
                let (a, b) = (mid((j - 1) as f64 / n as f64), mid(j as f64 / n as f64));
                (a[0] - b[0]).hypot(a[1] - b[1]) <= limit
            })
        })
        .expect("a finite row count reaches any positive gap");
    for k in 0..3 {
        let (ia, ib) = (k * third, ((k + 1) * third) % g.count);
        let (psi_a, span) = (g.angle(k * third), 2.0 * PI / 3.0);
        let (pa, pbb) = (g.points()[ia], g.points()[ib]);
        let apex = at(r_apex, psi_a + 0.5 * span, 0.0);
        let lerp = |u: [f64; 3], v: [f64; 3], t: f64| -> [f64; 3] {
            std::array::from_fn(|d| u[d] + t * (v[d] - u[d]))
        };
        let point = |sigma: f64, lam: f64| {
            let arc = at(r_a, psi_a + lam * span, 0.0);
            let edge = if lam <= 0.5 {
                lerp(pa, apex, 2.0 * lam)
            } else {
                lerp(apex, pbb, 2.0 * lam - 1.0)
            };
            let mut q = lerp(arc, edge, sigma);
            q[2] = g.center[2] - depth * (PI * sigma).sin() * (PI * lam).sin();
            q
        };
        let (a, b) = (ring[ia], ring[ib]);
        let mut sheet = SheetBuilder::new(format!("cusp {k}"), false, st);
        let mut top: Vec<usize> = (1..third)
            .map(|m| ring[(k * third + m) % g.count])
            .collect();
        let with_ends = |row: &[usize]| {
            let mut v = vec![a];
            v.extend_from_slice(row);
            v.push(b);
            v
        };
        sheet.mark_row(&with_ends(&top), false, Kind::Fiber(1.0));
        for j in 1..=rows {
            let sigma = j as f64 / rows as f64;
            let pts = resample(|lam| point(sigma, lam), step);
            let row = pb.extend(pts[1..pts.len() - 1].iter().copied());
            sheet.mark_row(&with_ends(&row), false, Kind::Fiber(1.0));
            sheet.triangles.push([a, top[0], row[0]]);
            sheet.triangles.extend(zip(&top, &row, &pb.points, false));
            sheet
                .triangles
                .push([top[top.len() - 1], b, row[row.len() - 1]]);
            top = row;
        }
        pb.sheets.push(sheet);
    }
    Ok(AorticBuild {
        part: pb,
        ring,
        posts: Vec::new(),
    })
}

/// The length of a polyline through `f(i / M)`, `i = 0..=M`.
fn curve_length(f: impl Fn(f64) -> [f64; 3]) -> f64 {
    const M: usize = 4096;
    (0..M)
        .map(|i| {
            let (a, b) = (f(i as f64 / M as f64), f((i + 1) as f64 / M as f64));
            ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
        })
        .sum()
}

/// The dip `d` of the open build's free edge that makes it `2 (1 + slack) r_a` long (`0` if
/// it is already longer undipped).
fn free_edge_dip(r_a: f64, r_e: f64, slack: f64) -> f64 {
    let length = |d: f64| {
        curve_length(|lam| {
            let (f, psi) = ((PI * lam).sin(), lam * 2.0 * PI / 3.0);
            let r = r_a - (r_a - r_e) * f;
            [r * psi.cos(), r * psi.sin(), -d * f]
        })
    };
    let target = 2.0 * (1.0 + slack) * r_a;
    // The length grows with d, past any target by d = 2 r_a.
    let (mut lo, mut hi) = (0.0, 2.0 * r_a);
    if length(lo) >= target {
        return 0.0;
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if length(mid) >= target {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// The tube row the commissure posts stand on and its height above the ring: an even straight
/// row (its points lie on the ring's angles), at the sinotubular junction if there are
/// sinuses.
fn post_row(p: &LeftHeartParams, lay: &Layout) -> Result<(usize, f64), HeartError> {
    let av = &p.aortic_valve;
    let tube = &lay.aorta;
    let top = if tube.first_straight() > 0 {
        tube.first_straight()
    } else {
        ((0.5 * av.cusp_height * lay.aortic.radius / tube.dz).round() as usize).max(1) * 2
    };
    if top >= tube.count {
        return Err(HeartError::Geometry {
            field: "aortic_valve.cusp_height".into(),
            value: av.cusp_height,
            problem: format!(
                "the cusps reach {:.3} cm up the aorta, which is {} cm long (its cap is on row {} of {:.3} cm)",
                tube.dz * top as f64,
                p.aorta.length,
                tube.count,
                tube.dz
            ),
        });
    }
    Ok((top, tube.z(top)))
}

/// The open build (see the module documentation).
fn open_valve(p: &LeftHeartParams, lay: &Layout) -> Result<AorticBuild, HeartError> {
    let av = &p.aortic_valve;
    let g = &lay.aortic;
    let r_a = g.radius;
    let r_e = av.open_radius * r_a;
    let (top, height) = post_row(p, lay)?;
    let dip = free_edge_dip(r_a, r_e, av.free_edge_slack);
    let reach = (r_a - r_e).hypot(height - dip);
    if reach < r_a {
        return Err(HeartError::Geometry {
            field: "aortic_valve.cusp_height".into(),
            value: av.cusp_height,
            problem: format!(
                "the cusps' middle, {reach:.3} cm from the ring to the free edge (posts {height:.3} cm \
                 high, free edge dipping {dip:.3} cm), does not reach the centre, {r_a} cm away"
            ),
        });
    }
    let point = |sigma: f64, lam: f64| {
        let f = (PI * lam).sin();
        let r = r_a - sigma * (r_a - r_e) * f;
        (r, lam, sigma * (height - dip * f))
    };
    Ok(cusps_on_posts(p, lay, top, reach, point))
}

/// The closed build on posts (see the module documentation).
fn closed_on_posts(p: &LeftHeartParams, lay: &Layout) -> Result<AorticBuild, HeartError> {
    let av = &p.aortic_valve;
    let g = &lay.aortic;
    let r_a = g.radius;
    let (top, height) = post_row(p, lay)?;
    let z_c = height - av.coaptation_drop * r_a;
    if z_c <= 0.0 {
        return Err(HeartError::Geometry {
            field: "aortic_valve.coaptation_drop".into(),
            value: av.coaptation_drop,
            problem: format!(
                "the cusps would meet {:.3} cm below posts {height:.3} cm high: at or below the ring",
                av.coaptation_drop * r_a
            ),
        });
    }
    let r_apex = 0.5 * av.coaptation_gap * lay.s / (PI / 3.0).sin();
    let depth = av.belly_depth * r_a;
    // In the ring's plane, row `sigma` blends the ring arc and the free edge (commissure,
    // apex, commissure), as the flat closed build; in height it rises from the ring to the
    // free edge, which falls linearly from the posts to the apex, and sags by the belly.
    let point = |sigma: f64, lam: f64| {
        let psi = lam * 2.0 * PI / 3.0;
        let arc = [r_a * psi.cos(), r_a * psi.sin()];
        // From the nearer commissure (fraction `t` of the way to the apex).
        let (end, t) = if lam <= 0.5 {
            (0.0, 2.0 * lam)
        } else {
            (2.0 * PI / 3.0, 2.0 - 2.0 * lam)
        };
        let u = [r_a * end.cos(), r_a * end.sin()];
        let apex = [r_apex * (PI / 3.0).cos(), r_apex * (PI / 3.0).sin()];
        let edge = [u[0] + t * (apex[0] - u[0]), u[1] + t * (apex[1] - u[1])];
        let q = [
            arc[0] + sigma * (edge[0] - arc[0]),
            arc[1] + sigma * (edge[1] - arc[1]),
        ];
        let z_edge = height - (height - z_c) * t;
        let z = sigma * z_edge - depth * (PI * sigma).sin() * (PI * lam).sin();
        (q[0].hypot(q[1]), q[1].atan2(q[0]) / (2.0 * PI / 3.0), z)
    };
    // Rows close enough on the longest of the cusps' meridians.
    let longest = (0..=32)
        .map(|i| {
            let lam = i as f64 / 32.0;
            curve_length(|sigma| {
                let (r, l, z) = point(sigma, lam);
                let psi = l * 2.0 * PI / 3.0;
                [r * psi.cos(), r * psi.sin(), z]
            })
        })
        .fold(height, f64::max);
    Ok(cusps_on_posts(p, lay, top, longest, point))
}

/// Three cusps between commissure lines on the wall, from the ring up to posts on tube row
/// `top`, with rows `reach / limit` (rounded up) apart. `point(sigma, lam)` gives row
/// `sigma`'s point `lam` of every cusp as (radius, fraction of the cusp's 120 degrees from its
/// first commissure, height); rows 0 and the commissure lines (`lam` 0 and 1) lie on the wall.
fn cusps_on_posts(
    p: &LeftHeartParams,
    lay: &Layout,
    top: usize,
    reach: f64,
    point: impl Fn(f64, f64) -> (f64, f64, f64),
) -> AorticBuild {
    let g = &lay.aortic;
    let mut pb = PartBuilder::new(PartId::AorticValve);
    let ring = pb.extend(g.points());
    let r_a = g.radius;
    let tube = &lay.aorta;
    let height = tube.z(top);
    let fr = Frame::new(p, lay);
    let (step, third, st, limit) = (fr.step, fr.third, fr.st, fr.limit);
    let at = |r: f64, psi: f64, z: f64| at(g, r, psi, z);
    let rows = (reach / limit).ceil() as usize;
    // The commissure lines: row j of line k above ring point k * third; the top one a copy of
    // the tube's point.
    let mut posts = Vec::new();
    let lines: Vec<Vec<usize>> = (0..3)
        .map(|k| {
            let m = k * third;
            let mut line = vec![ring[m]];
            for j in 1..rows {
                let z = height * j as f64 / rows as f64;
                line.push(pb.push(at(r_a, g.angle(m), z)));
            }
            let post = pb.push(tube.point(g, top, m));
            posts.push(Post {
                point: post,
                row: top,
                column: m,
            });
            line.push(post);
            line
        })
        .collect();
    for k in 0..3 {
        let (left, right) = (&lines[k], &lines[(k + 1) % 3]);
        let (psi_a, span) = (g.angle(k * third), 2.0 * PI / 3.0);
        let mut sheet = SheetBuilder::new(format!("cusp {k}"), false, st);
        let mut prev: Vec<usize> = (0..=third)
            .map(|m| ring[(k * third + m) % g.count])
            .collect();
        sheet.mark_row(&prev, false, Kind::Fiber(1.0));
        for j in 1..=rows {
            let sigma = j as f64 / rows as f64;
            let pts = resample(
                |lam| {
                    let (r, l, z) = point(sigma, lam);
                    at(r, psi_a + l * span, z)
                },
                step,
            );
            let mut row = vec![left[j]];
            row.extend(pb.extend(pts[1..pts.len() - 1].iter().copied()));
            row.push(right[j]);
            sheet.mark_row(&row, false, Kind::Fiber(1.0));
            sheet.triangles.extend(zip(&prev, &row, &pb.points, false));
            prev = row;
        }
        // The commissure lines carry the cusps' pull to the posts.
        sheet.mark_row(left, false, Kind::Fiber(1.0));
        sheet.mark_row(right, false, Kind::Fiber(1.0));
        pb.sheets.push(sheet);
    }
    AorticBuild {
        part: pb,
        ring,
        posts,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The open build's cusps cannot close without stretching: for every orifice of at least
    /// 0.2 ring radii, every `free_edge_slack` and every post height up to 3 ring radii that
    /// keeps the free edge above the ring, no centre height `z_c` is reached both by the
    /// cusp's middle (`hypot(r_a, z_c) <= reach`) and by the halves of its free edge from the
    /// posts (`hypot(r_a, H - z_c) <= length / 2`).
    #[test]
    fn cusps_built_open_cannot_reach_the_centre() {
        let r_a = 1.0;
        let mut closest = f64::NEG_INFINITY;
        for i in 0..8 {
            let r_e = (0.2 + 0.1 * i as f64) * r_a;
            for j in 0..=4 {
                let slack = 0.25 * j as f64;
                let dip = free_edge_dip(r_a, r_e, slack);
                let half = 0.5
                    * curve_length(|lam| {
                        let (f, psi) = ((PI * lam).sin(), lam * 2.0 * PI / 3.0);
                        let r = r_a - (r_a - r_e) * f;
                        [r * psi.cos(), r * psi.sin(), -dip * f]
                    });
                for k in 1..=15 {
                    let height = 0.2 * k as f64 * r_a;
                    let reach = (r_a - r_e).hypot(height - dip);
                    if dip >= height || reach < r_a || half < r_a {
                        continue;
                    }
                    let highest = (reach * reach - r_a * r_a).sqrt();
                    let lowest = height - (half * half - r_a * r_a).sqrt();
                    closest = closest.max(highest - lowest);
                }
            }
        }
        assert!(closest < -0.1 * r_a, "the closest margin is {closest}");
    }
}
