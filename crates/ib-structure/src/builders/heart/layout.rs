//! The derived geometry of the heart in local coordinates: where every part sits, how many
//! points each ring has, and the checks that the parts fit together.
//!
//! Local frame: the base plane of the ventricle is `z = 0`, the ventricle's axis is the `z`
//! axis with the apex at negative `z`; the mitral ring lies on the negative `x` side of the
//! base, the aortic ring on the positive side. [`left_heart`](super::left_heart) translates
//! everything at the end so that the bounding box is centred on `params.center`.

use std::f64::consts::PI;

use super::params::{HeartError, LeftHeartParams, layer_helix};
use super::vessels::{Sinus, TubeRows};

/// The smallest number of points (>= 3) on a circle of radius `r` with chords `<= target`.
pub(crate) fn count_for(r: f64, target: f64) -> usize {
    let x = (target / (2.0 * r)).min(1.0);
    ((PI / x.asin()).ceil() as usize).max(3)
}

/// A horizontal ring of `count` points, counterclockwise seen from `+z`:
/// `center + radius (cos phi_m, sin phi_m, 0)`, `phi_m = phase + 2 pi m / count`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct RingGeom {
    pub center: [f64; 3],
    pub radius: f64,
    pub count: usize,
    pub phase: f64,
}

impl RingGeom {
    pub fn angle(&self, m: usize) -> f64 {
        self.phase + 2.0 * PI * m as f64 / self.count as f64
    }

    /// The ring's points. Every part computes its copy with this function, so the copies are
    /// bitwise identical.
    pub fn points(&self) -> Vec<[f64; 3]> {
        (0..self.count)
            .map(|m| {
                let (sn, cs) = self.angle(m).sin_cos();
                [
                    self.center[0] + self.radius * cs,
                    self.center[1] + self.radius * sn,
                    self.center[2],
                ]
            })
            .collect()
    }
}

/// One ventricular layer: the prolate spheroid `(a sin t cos p, a sin t sin p, z0 - c cos t)`,
/// `t` the parametric angle from the apex, kept for `t` in `[theta_cut, theta_base]`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SpheroidLayer {
    pub a: f64,
    pub c: f64,
    pub z0: f64,
    /// Helix angle, degrees.
    pub alpha: f64,
    pub theta_cut: f64,
    pub theta_base: f64,
}

impl SpheroidLayer {
    pub fn point(&self, theta: f64, phi: f64) -> [f64; 3] {
        let (st, ct) = theta.sin_cos();
        let (sp, cp) = phi.sin_cos();
        [self.a * st * cp, self.a * st * sp, self.z0 - self.c * ct]
    }

    pub fn rho(&self, theta: f64) -> f64 {
        self.a * theta.sin()
    }

    /// `|dX/dtheta|`, the meridian's speed.
    pub fn speed(&self, theta: f64) -> f64 {
        let (st, ct) = theta.sin_cos();
        (self.a * self.a * ct * ct + self.c * self.c * st * st).sqrt()
    }
}

/// The inner surface of the atrium: a neck from the mitral ring (`u = 0`, `z = 0`) to the
/// spherical body (`u = 1`, `z = neck_height`), then the sphere up to the roof plane.
#[derive(Debug, Clone, Copy)]
pub(crate) struct AtriumShape {
    pub x_m: f64,
    pub r_m: f64,
    pub h_n: f64,
    pub r_n: f64,
    pub r_s: f64,
    pub x_s: f64,
    pub z_s: f64,
    pub z_top: f64,
    pub r_roof: f64,
    /// Polar angles (from the bottom pole) of the neck junction and of the roof.
    pub beta_n: f64,
    pub beta_top: f64,
}

fn hermite(u: f64, p0: f64, m0: f64, p1: f64, m1: f64) -> (f64, f64) {
    let (u2, u3) = (u * u, u * u * u);
    let v = (2.0 * u3 - 3.0 * u2 + 1.0) * p0
        + (u3 - 2.0 * u2 + u) * m0
        + (-2.0 * u3 + 3.0 * u2) * p1
        + (u3 - u2) * m1;
    let d = (6.0 * u2 - 6.0 * u) * p0
        + (3.0 * u2 - 4.0 * u + 1.0) * m0
        + (-6.0 * u2 + 6.0 * u) * p1
        + (3.0 * u2 - 2.0 * u) * m1;
    (v, d)
}

impl AtriumShape {
    /// Neck section at `u` in `[0, 1]`: `(centre x, radius, z)` and their `u`-derivatives.
    /// C1 cubic Hermite from the mitral ring to the sphere's section (matching its slope).
    pub fn neck(&self, u: f64) -> ([f64; 3], [f64; 3]) {
        let slope = self.h_n * (self.z_s - self.h_n) / self.r_n;
        let (x, dx) = hermite(u, self.x_m, self.x_s - self.x_m, self.x_s, 0.0);
        let (r, dr) = hermite(u, self.r_m, self.r_n - self.r_m, self.r_n, slope);
        ([x, r, u * self.h_n], [dx, dr, self.h_n])
    }

    /// The largest speed `|dX/du|` over the angle around the neck section.
    pub fn neck_speed(&self, u: f64) -> f64 {
        let (_, [dx, dr, dz]) = self.neck(u);
        ((dx.abs() + dr.abs()).powi(2) + dz * dz).sqrt()
    }

    /// Section of the sphere of radius `r` (concentric with the body) at polar angle `beta`:
    /// `(centre x, radius, z)`.
    pub fn sphere(&self, r: f64, beta: f64) -> [f64; 3] {
        let (sb, cb) = beta.sin_cos();
        [self.x_s, r * sb, self.z_s - r * cb]
    }
}

/// Everything [`left_heart`](super::left_heart) needs to place the parts.
#[derive(Debug, Clone)]
pub(crate) struct Layout {
    pub s: f64,
    pub layers: Vec<SpheroidLayer>,
    pub base_radius: f64,
    pub mitral: RingGeom,
    pub aortic: RingGeom,
    /// The aorta's rows (with the sinuses, if any).
    pub aorta: TubeRows,
    pub atrium: AtriumShape,
    pub veins: Vec<RingGeom>,
    /// Ring index of the second mitral commissure (the first is index 0).
    pub commissure: usize,
    pub papillary: [[f64; 3]; 2],
}

fn geometry(field: &str, value: f64, problem: String) -> HeartError {
    HeartError::Geometry {
        field: field.into(),
        value,
        problem,
    }
}

impl Layout {
    /// Lays the heart out (parameters already validated).
    pub fn new(p: &LeftHeartParams) -> Result<Layout, HeartError> {
        let s = p.spacing;
        let v = &p.ventricle;
        let (a, c, xi) = (v.radius, v.half_length, v.base_fraction);
        let z0 = -xi * c;
        let theta_cut = v.apex_cap_fraction.asin();
        let n = v.layers;
        let layers: Vec<SpheroidLayer> = (0..n)
            .map(|j| {
                let d = v.wall_thickness * j as f64 / (n - 1) as f64;
                let (aj, cj) = (a + d, c + d);
                SpheroidLayer {
                    a: aj,
                    c: cj,
                    z0,
                    alpha: layer_helix(v, j),
                    theta_cut,
                    theta_base: (-xi * c / cj).acos(),
                }
            })
            .collect();
        let base_radius = a * (1.0 - xi * xi).sqrt();

        // Valve rings along the x axis of the base disc, each `ring_margin` from the rim.
        let (r_m, r_a) = (p.mitral_valve.ring_radius, p.aortic_valve.ring_radius);
        let x_m = -base_radius + v.ring_margin + r_m;
        let x_a = base_radius - v.ring_margin - r_a;
        let gap = (x_a - r_a) - (x_m + r_m);
        if gap < s {
            return Err(geometry(
                "mitral_valve.ring_radius + aortic_valve.ring_radius",
                r_m + r_a,
                format!(
                    "both rings, their margins ({}) and a gap of one spacing must fit in the \
                     base diameter 2 a sqrt(1 - xi^2) = {}; the gap is {gap}",
                    v.ring_margin,
                    2.0 * base_radius
                ),
            ));
        }

        let count_a = 3 * count_for(r_a, s).div_ceil(3);
        let aortic = RingGeom {
            center: [x_a, 0.0, 0.0],
            radius: r_a,
            count: count_a,
            phase: p.aortic_valve.commissure_angle.to_radians(),
        };
        let sinus = (p.aorta.sinus_bulge > 0.0).then_some(Sinus {
            bulge: p.aorta.sinus_bulge,
            height: p.aortic_valve.cusp_height * r_a,
        });
        // The aorta's wall reaches `r_a` towards the mitral side (`-x`), further with sinuses.
        let reach = sinus.map_or(r_a, |sn| sn.reach(&aortic, [-1.0, 0.0]));
        if let Some(sn) = sinus
            && sn.height + 2.0 * s > p.aorta.length
        {
            return Err(geometry(
                "aortic_valve.cusp_height",
                p.aortic_valve.cusp_height,
                format!(
                    "with sinuses the cusp height is the sinuses' ({} cm), which must end two \
                     spacings below the aorta's cap ({} cm up)",
                    sn.height, p.aorta.length
                ),
            ));
        }
        let clear = (x_a - reach) - (x_m + r_m);
        if clear < s {
            return Err(geometry(
                "aorta.sinus_bulge",
                p.aorta.sinus_bulge,
                format!(
                    "the sinuses reach {reach} cm from the aortic ring's centre towards the mitral \
                     ring, leaving {clear} cm (less than a spacing) to it; bulge less, or turn \
                     aortic_valve.commissure_angle (at 60 a commissure faces the mitral ring)"
                ),
            ));
        }
        let aorta = TubeRows::new(&aortic, p.aorta.length, s, sinus);

        // Atrium: the body's right side keeps `aorta_clearance` from the aorta.
        let at = &p.atrium;
        let r_s = at.radius;
        let x_s = (x_a - reach) - at.aorta_clearance - at.wall_thickness - r_s;
        let z_s = at.neck_height + (r_s * r_s - at.neck_top_radius.powi(2)).sqrt();
        let z_top = z_s + (r_s * r_s - at.roof_radius.powi(2)).sqrt();
        let atrium = AtriumShape {
            x_m,
            r_m,
            h_n: at.neck_height,
            r_n: at.neck_top_radius,
            r_s,
            x_s,
            z_s,
            z_top,
            r_roof: at.roof_radius,
            beta_n: (at.neck_top_radius / r_s).asin(),
            beta_top: PI - (at.roof_radius / r_s).asin(),
        };
        // The neck (one layer) keeps the ring gap from the aorta.
        let mut r_max: f64 = r_s;
        for i in 0..=200 {
            let ([xc, r, _], _) = atrium.neck(i as f64 / 200.0);
            r_max = r_max.max(r);
            if xc + r > x_m + r_m + 1e-12 || r <= 0.0 {
                return Err(geometry(
                    "atrium.neck_top_radius",
                    at.neck_top_radius,
                    format!(
                        "the neck must lean away from the aorta (its right edge {} must stay \
                         <= the mitral ring's {} and its radius > 0); reduce the radius or \
                         raise atrium.neck_height",
                        xc + r,
                        x_m + r_m
                    ),
                ));
            }
        }

        // The atrium's row count is also the mitral ring's point count.
        let count_m = count_for(r_max, s);
        let span = p.mitral_valve.anterior_span.to_radians();
        let mitral = RingGeom {
            center: [x_m, 0.0, 0.0],
            radius: r_m,
            count: count_m,
            phase: -0.5 * span,
        };
        let commissure = ((span / (2.0 * PI)) * count_m as f64).round() as usize;
        // Pulmonary veins on the roof.
        let pv = &p.pulmonary_veins;
        let margin = (0.5 * s).max(0.15);
        let dc = at.roof_radius - pv.radius - margin;
        let (angles, chord): (Vec<f64>, f64) = if pv.count == 4 {
            (
                (0..4).map(|k| PI / 4.0 + k as f64 * PI / 2.0).collect(),
                2.0_f64.sqrt() * dc,
            )
        } else {
            (vec![PI / 2.0, 3.0 * PI / 2.0], 2.0 * dc)
        };
        if dc <= 0.0 || chord - 2.0 * pv.radius < 0.5 * s {
            return Err(geometry(
                "pulmonary_veins.radius",
                pv.radius,
                format!(
                    "{} veins with a clearance of {margin} from the roof rim and of half a spacing \
                     between them must fit in atrium.roof_radius = {}",
                    pv.count, at.roof_radius
                ),
            ));
        }
        let count_v = count_for(pv.radius, s);
        let veins = angles
            .iter()
            .map(|&t| RingGeom {
                center: [x_s + dc * t.cos(), dc * t.sin(), z_top],
                radius: pv.radius,
                count: count_v,
                phase: 0.0,
            })
            .collect();

        // Papillary tips under the commissures, inside the cavity.
        let mv = &p.mitral_valve;
        let mut papillary = [[0.0; 3]; 2];
        for (i, m) in [0, commissure].into_iter().enumerate() {
            let phi = mitral.angle(m);
            let rho = mv.papillary_offset * r_m;
            let tip = [x_m + rho * phi.cos(), rho * phi.sin(), -mv.papillary_depth];
            let endo = &layers[0];
            let f = (tip[0].powi(2) + tip[1].powi(2)) / (a * a) + ((tip[2] - z0) / c).powi(2);
            let inside = f.sqrt() <= 1.0 - 2.0 * s / a && tip[2] - z0 > -endo.c * theta_cut.cos();
            if !inside {
                return Err(geometry(
                    "mitral_valve.papillary_depth",
                    mv.papillary_depth,
                    format!(
                        "papillary tip {i} at {tip:?} must lie inside the ventricular cavity, two \
                         spacings from the wall and above the apical cap"
                    ),
                ));
            }
            papillary[i] = tip;
        }
        Ok(Layout {
            s,
            layers,
            base_radius,
            mitral,
            aortic,
            aorta,
            atrium,
            veins,
            commissure,
            papillary,
        })
    }
}
