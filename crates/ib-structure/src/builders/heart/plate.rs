//! Flat membranes bounded by circles: a disc with circular holes (the ventricle's base around
//! the valve rings, the atrial roof around the veins), triangulated by Delaunay.
//!
//! The boundary loops are first refined so that no chord exceeds `0.55 h_s` (`h_s` the target
//! spacing), by new points on the circles; a hexagonal lattice of spacing `0.62 h_s` fills the
//! inside, without the points closer than `0.3 h_s` to a boundary circle. No point then lies
//! in the diametral circle of a boundary chord, so the boundary chords are Delaunay edges (the
//! Gabriel property) and the triangulation conforms to the boundary; a point at the centre of
//! every hole removes the ambiguity of co-circular hole points. Where two circles come so
//! close that the lattice leaves a gap (a triangle with an edge longer than `0.97 h_s`), the
//! triangle's centroid is added, if it keeps the clearance, and the plate is triangulated
//! again (a few passes at most). The plate lies in the plane
//! `z = const`; its triangles are counterclockwise seen from `+z`.

use std::f64::consts::PI;

/// A boundary circle: existing point indices (counterclockwise about `center`), its centre
/// and radius; `hole` if the plate lies outside it.
#[derive(Debug, Clone)]
pub(crate) struct PlateLoop {
    pub indices: Vec<usize>,
    pub center: [f64; 2],
    pub radius: f64,
    pub hole: bool,
}

/// A triangulated plate.
#[derive(Debug)]
pub(crate) struct Plate {
    /// Triangles, counterclockwise seen from `+z`.
    pub triangles: Vec<[usize; 3]>,
    /// The refined loops, in the order given.
    pub loops: Vec<Vec<usize>>,
    /// Refined chords: `(p, q, points inserted from p to q)`.
    pub splits: Vec<(usize, usize, Vec<usize>)>,
}

/// Largest boundary chord, hexagonal lattice spacing and boundary clearance, in spacings.
const CHORD: f64 = 0.55;
const LATTICE: f64 = 0.62;
const CLEARANCE: f64 = 0.3;
/// Triangles with a longer edge get their centroid inserted (if clear of the boundary).
const LONGEST: f64 = 0.97;

/// Triangulates the plate bounded by `loops` in the plane `z`, appending the new points to
/// `points`. Errors with a description if the triangulation does not conform to the loops.
pub(crate) fn plate(
    points: &mut Vec<[f64; 3]>,
    z: f64,
    loops: &[PlateLoop],
    spacing: f64,
) -> Result<Plate, String> {
    let mut refined = Vec::with_capacity(loops.len());
    let mut splits = Vec::new();
    for lp in loops {
        let n = lp.indices.len();
        let angle = |p: &[f64; 3]| (p[1] - lp.center[1]).atan2(p[0] - lp.center[0]);
        let mut out = Vec::new();
        for i in 0..n {
            let (p, q) = (lp.indices[i], lp.indices[(i + 1) % n]);
            out.push(p);
            let (xp, xq) = (points[p], points[q]);
            let chord = ((xq[0] - xp[0]).powi(2) + (xq[1] - xp[1]).powi(2)).sqrt();
            let k = (chord / (CHORD * spacing)).ceil() as usize;
            if k > 1 {
                let (tp, mut tq) = (angle(&xp), angle(&xq));
                while tq < tp {
                    tq += 2.0 * PI;
                }
                let mids: Vec<usize> = (1..k)
                    .map(|j| {
                        let t = tp + (tq - tp) * j as f64 / k as f64;
                        points.push([
                            lp.center[0] + lp.radius * t.cos(),
                            lp.center[1] + lp.radius * t.sin(),
                            z,
                        ]);
                        points.len() - 1
                    })
                    .collect();
                out.extend_from_slice(&mids);
                splits.push((p, q, mids));
            }
        }
        refined.push(out);
    }

    // Interior lattice, clear of every boundary circle.
    let outer = loops
        .iter()
        .find(|l| !l.hole)
        .ok_or("a plate needs an outer loop")?;
    let (lat, clear) = (LATTICE * spacing, CLEARANCE * spacing);
    let inside = |x: f64, y: f64| {
        loops.iter().all(|l| {
            let d = ((x - l.center[0]).powi(2) + (y - l.center[1]).powi(2)).sqrt() - l.radius;
            if l.hole { d >= clear } else { d <= -clear }
        })
    };
    let dy = lat * 3f64.sqrt() / 2.0;
    let rows = (outer.radius / dy).ceil() as i64 + 1;
    let cols = (outer.radius / lat).ceil() as i64 + 1;
    let first_lattice = points.len();
    for j in -rows..=rows {
        for i in -cols..=cols {
            let x = outer.center[0] + (i as f64 + 0.5 * (j.rem_euclid(2)) as f64) * lat;
            let y = outer.center[1] + j as f64 * dy;
            if inside(x, y) {
                points.push([x, y, z]);
            }
        }
    }

    // Delaunay of: interior points, then boundary points; hole centres as helpers. Where a
    // band between two circles is too narrow for the lattice but too wide to bridge (an edge
    // longer than `LONGEST`), the centroids of the long triangles are added and the plate is
    // triangulated again.
    let clearance = |x: f64, y: f64| {
        loops
            .iter()
            .map(|l| {
                (((x - l.center[0]).powi(2) + (y - l.center[1]).powi(2)).sqrt() - l.radius).abs()
            })
            .fold(f64::INFINITY, f64::min)
    };
    let mut triangles = Vec::new();
    for _pass in 0..6 {
        triangles = triangulate(points, loops, &refined, first_lattice);
        let mut added = false;
        for &[a, b, c] in &triangles {
            let long = [(a, b), (b, c), (c, a)].iter().any(|&(u, v)| {
                ((points[u][0] - points[v][0]).powi(2) + (points[u][1] - points[v][1]).powi(2))
                    .sqrt()
                    > LONGEST * spacing
            });
            if !long {
                continue;
            }
            let cx = (points[a][0] + points[b][0] + points[c][0]) / 3.0;
            let cy = (points[a][1] + points[b][1] + points[c][1]) / 3.0;
            let near = points[first_lattice..]
                .iter()
                .any(|q| (q[0] - cx).powi(2) + (q[1] - cy).powi(2) < (0.3 * spacing).powi(2));
            if clearance(cx, cy) >= clear && !near {
                points.push([cx, cy, z]);
                added = true;
            }
        }
        if !added {
            break;
        }
    }

    // Conformity: every refined boundary chord is used, in the plate's direction, once.
    let mut directed: Vec<[usize; 2]> = triangles
        .iter()
        .flat_map(|&[a, b, c]| [[a, b], [b, c], [c, a]])
        .collect();
    directed.sort_unstable();
    for (lp, r) in loops.iter().zip(&refined) {
        for i in 0..r.len() {
            let (p, q) = (r[i], r[(i + 1) % r.len()]);
            let e = if lp.hole { [q, p] } else { [p, q] };
            if directed.binary_search(&e).is_err() {
                return Err(format!(
                    "boundary chord ({p}, {q}) of a loop of radius {} is missing from the triangulation",
                    lp.radius
                ));
            }
        }
    }
    Ok(Plate {
        triangles,
        loops: refined,
        splits,
    })
}

/// The plate's triangles over the interior points `points[first_interior..]` and the refined
/// loops: Delaunay, without the triangles outside the plate or touching a hole's centre.
fn triangulate(
    points: &[[f64; 3]],
    loops: &[PlateLoop],
    refined: &[Vec<usize>],
    first_interior: usize,
) -> Vec<[usize; 3]> {
    let mut ids: Vec<usize> = (first_interior..points.len()).collect();
    ids.extend(refined.iter().flatten().copied());
    let mut xy: Vec<[f64; 2]> = loops.iter().filter(|l| l.hole).map(|l| l.center).collect();
    let helpers = xy.len();
    xy.extend(ids.iter().map(|&i| [points[i][0], points[i][1]]));
    let local = |v: usize| {
        if v < helpers {
            None
        } else {
            Some(ids[v - helpers])
        }
    };
    let mut triangles = Vec::new();
    for t in delaunay(&xy) {
        let (Some(a), Some(b), Some(c)) = (local(t[0]), local(t[1]), local(t[2])) else {
            continue;
        };
        let cx = (points[a][0] + points[b][0] + points[c][0]) / 3.0;
        let cy = (points[a][1] + points[b][1] + points[c][1]) / 3.0;
        let in_domain = loops.iter().all(|l| {
            let d = ((cx - l.center[0]).powi(2) + (cy - l.center[1]).powi(2)).sqrt() - l.radius;
            if l.hole { d > 0.0 } else { d < 0.0 }
        });
        if in_domain {
            triangles.push([a, b, c]);
        }
    }
    triangles
}

/// Counterclockwise Delaunay triangles of `p` (Bowyer–Watson, with a super-triangle).
fn delaunay(p: &[[f64; 2]]) -> Vec<[usize; 3]> {
    let n = p.len();
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for q in p {
        for d in 0..2 {
            lo[d] = lo[d].min(q[d]);
            hi[d] = hi[d].max(q[d]);
        }
    }
    let c = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])];
    let r = 20.0 * (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-300);
    let mut v: Vec<[f64; 2]> = p.to_vec();
    v.push([c[0] - r, c[1] - r]);
    v.push([c[0] + r, c[1] - r]);
    v.push([c[0], c[1] + r]);
    struct Tri {
        v: [usize; 3],
        c: [f64; 2],
        r2: f64,
    }
    let make = |v: &[[f64; 2]], t: [usize; 3]| {
        let (a, b, cc) = (v[t[0]], v[t[1]], v[t[2]]);
        let d = 2.0 * (a[0] * (b[1] - cc[1]) + b[0] * (cc[1] - a[1]) + cc[0] * (a[1] - b[1]));
        let (a2, b2, c2) = (
            a[0] * a[0] + a[1] * a[1],
            b[0] * b[0] + b[1] * b[1],
            cc[0] * cc[0] + cc[1] * cc[1],
        );
        let ux = (a2 * (b[1] - cc[1]) + b2 * (cc[1] - a[1]) + c2 * (a[1] - b[1])) / d;
        let uy = (a2 * (cc[0] - b[0]) + b2 * (a[0] - cc[0]) + c2 * (b[0] - a[0])) / d;
        Tri {
            v: t,
            c: [ux, uy],
            r2: (a[0] - ux).powi(2) + (a[1] - uy).powi(2),
        }
    };
    let mut tris = vec![make(&v, [n, n + 1, n + 2])];
    let mut edges: Vec<[usize; 2]> = Vec::new();
    for i in 0..n {
        let q = v[i];
        edges.clear();
        let mut k = 0;
        while k < tris.len() {
            let t = &tris[k];
            if (q[0] - t.c[0]).powi(2) + (q[1] - t.c[1]).powi(2) < t.r2 {
                let [a, b, c] = t.v;
                edges.extend_from_slice(&[[a, b], [b, c], [c, a]]);
                tris.swap_remove(k);
            } else {
                k += 1;
            }
        }
        // The cavity's boundary: directed edges whose reverse is not in the cavity.
        for e in &edges {
            if !edges.contains(&[e[1], e[0]]) {
                tris.push(make(&v, [e[0], e[1], i]));
            }
        }
    }
    tris.into_iter()
        .map(|t| t.v)
        .filter(|t| t.iter().all(|&k| k < n))
        .collect()
}
