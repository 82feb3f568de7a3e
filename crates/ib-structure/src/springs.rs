//! Springs (fibers): links between pairs of points with a stiffness and a rest length.

use crate::error::{distinct, in_range, non_negative, positive};
use crate::vector::{add_scaled, norm, sub};
use crate::{ForceModel, StructureError, TimeFunction};

/// One spring between points `a` and `b`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Link {
    /// First point.
    pub a: usize,
    /// Second point (distinct from `a`).
    pub b: usize,
    /// Stiffness `k` (force per length), finite and > 0.
    pub stiffness: f64,
    /// Rest length `r`, finite and >= 0 (> 0 for the exponential law).
    pub rest_length: f64,
}

/// The energy of one spring as a function of its length `l`.
///
/// With `k = k0 s_k(t)` and `r = r0 s_r(t)` the stiffness and rest length at time `t`:
///
/// - `Linear`: `E = k/2 (l - r)^2`, tension `T = dE/dl = k (l - r)`. With `r = 0` this is the
///   zero-rest-length spring `E = k/2 |X_b - X_a|^2`, smooth everywhere, whose force
///   `k (X_b - X_a)` is linear in the positions. With `r > 0` the force direction is undefined
///   at `l = 0`; there the force of the link is taken as zero (a subgradient).
/// - `Exponential { a }`: the stiffening law
///   `E = k r^2 / (2a) (exp(a e^2) - 1)` with strain `e = l/r - 1`, tension
///   `T = k (l - r) exp(a e^2)`. For small strain `E = k/2 (l - r)^2 + O(e^4)`: it reduces to
///   the linear law; `a > 0` sets how fast it stiffens (the tangent stiffness at strain `e` is
///   `k (1 + 2 a e^2) exp(a e^2)`). It needs `r > 0` at all times. The energy grows like
///   `exp(a e^2)`: it overflows to infinity (an honest answer, not a bug) once `a e^2 > ~709`.
/// - `Cable`: `E = k/2 max(l - r, 0)^2`, tension `T = k max(l - r, 0)`: a fiber that resists
///   stretching like the linear law and goes slack, without any force, when shorter than its
///   rest length (collagen and chordae buckle instead of pushing). The energy is C1. A cable
///   with `r = 0` is the zero-rest-length linear spring.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub enum SpringLaw {
    /// `E = k/2 (l - r)^2`.
    #[default]
    Linear,
    /// `E = k r^2/(2a) (exp(a (l/r - 1)^2) - 1)`, `a > 0`.
    Exponential {
        /// Stiffening exponent, finite and > 0.
        a: f64,
    },
    /// `E = k/2 max(l - r, 0)^2`: tension only.
    Cable,
}

/// How [`Springs::along_edges`] sets rest lengths.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum RestLength {
    /// Zero-rest-length springs (`r = 0`).
    Zero,
    /// The edge's length in the given points (the initial configuration is stress-free).
    Initial,
    /// The same rest length for every edge, finite and >= 0.
    Fixed(f64),
}

/// A set of springs: `E = sum_links E_law(l; k0 s_k(t), r0 s_r(t))`, see [`SpringLaw`].
///
/// The stiffness of every link is multiplied by `stiffness_scale(t)` and its rest length by
/// `rest_scale(t)`, both [`TimeFunction`]s that stay >= 0 (`rest_scale` > 0 for the
/// exponential law). This is how a contracting muscle is modelled.
///
/// Springs are internal forces: they sum to zero and exert no net torque.
/// The [`stiffness_bound`](ForceModel::stiffness_bound) is `2 s_k(t) max_i sum |k|` over the
/// links touching point `i`; it bounds the Hessian's spectrum for linear springs that are not
/// compressed below half their rest length, and for the exponential law at small strain.
#[derive(Debug, Clone, PartialEq)]
pub struct Springs {
    links: Vec<Link>,
    law: SpringLaw,
    stiffness_scale: TimeFunction,
    rest_scale: TimeFunction,
    max_index: Option<usize>,
    /// `max_i sum |k|` over the links touching point `i`.
    max_point_stiffness: f64,
}

impl Springs {
    /// Springs from explicit links, with constant stiffness and rest length.
    pub fn new(links: Vec<Link>, law: SpringLaw) -> Result<Self, StructureError> {
        for (i, l) in links.iter().enumerate() {
            distinct(|| format!("links[{i}]"), &[l.a, l.b])?;
            positive(|| format!("links[{i}].stiffness"), l.stiffness)?;
            non_negative(|| format!("links[{i}].rest_length"), l.rest_length)?;
        }
        let max_index = links.iter().map(|l| l.a.max(l.b)).max();
        let mut per_point = vec![0.0; max_index.map_or(0, |m| m + 1)];
        for l in &links {
            per_point[l.a] += l.stiffness.abs();
            per_point[l.b] += l.stiffness.abs();
        }
        let max_point_stiffness = per_point.iter().copied().fold(0.0, f64::max);
        let springs = Springs {
            links,
            law: SpringLaw::Linear,
            stiffness_scale: TimeFunction::ONE,
            rest_scale: TimeFunction::ONE,
            max_index,
            max_point_stiffness,
        };
        springs.with_law(law)
    }

    /// Linear springs of stiffness `stiffness` along `edges` (pairs of point indices, for
    /// example [`Topology::edges`](crate::Topology::edges)), with rest lengths set by `rest`
    /// from `points`.
    pub fn along_edges<const D: usize>(
        edges: &[[usize; 2]],
        points: &[[f64; D]],
        stiffness: f64,
        rest: RestLength,
    ) -> Result<Self, StructureError> {
        if let RestLength::Fixed(r) = rest {
            non_negative(|| "RestLength::Fixed".into(), r)?;
        }
        let mut links = Vec::with_capacity(edges.len());
        for (i, &[a, b]) in edges.iter().enumerate() {
            in_range(|| format!("edges[{i}][0]"), a, points.len())?;
            in_range(|| format!("edges[{i}][1]"), b, points.len())?;
            let rest_length = match rest {
                RestLength::Zero => 0.0,
                RestLength::Initial => norm(&sub(&points[b], &points[a])),
                RestLength::Fixed(r) => r,
            };
            links.push(Link {
                a,
                b,
                stiffness,
                rest_length,
            });
        }
        Springs::new(links, SpringLaw::Linear)
    }

    /// Replaces the spring law (checked against the rest lengths and `rest_scale`).
    pub fn with_law(mut self, law: SpringLaw) -> Result<Self, StructureError> {
        if let SpringLaw::Exponential { a } = law {
            positive(|| "SpringLaw::Exponential.a".into(), a)?;
            for (i, l) in self.links.iter().enumerate() {
                if l.rest_length <= 0.0 {
                    return Err(StructureError::InvalidValue {
                        field: format!("links[{i}].rest_length"),
                        value: l.rest_length,
                        allowed: "a rest length > 0 (the exponential law divides by it)".into(),
                    });
                }
            }
        }
        self.law = law;
        self.check_rest_scale()?;
        Ok(self)
    }

    /// Multiplies every stiffness by `scale(t)`, which must stay >= 0.
    pub fn with_stiffness_scale(mut self, scale: TimeFunction) -> Result<Self, StructureError> {
        scale.validate_sign("stiffness_scale", false)?;
        self.stiffness_scale = scale;
        Ok(self)
    }

    /// Multiplies every rest length by `scale(t)`, which must stay >= 0 (> 0 for the
    /// exponential law).
    pub fn with_rest_scale(mut self, scale: TimeFunction) -> Result<Self, StructureError> {
        self.rest_scale = scale;
        self.check_rest_scale()?;
        Ok(self)
    }

    fn check_rest_scale(&self) -> Result<(), StructureError> {
        let strict = matches!(self.law, SpringLaw::Exponential { .. });
        self.rest_scale.validate_sign("rest_scale", strict)
    }

    /// The links, with their unscaled stiffness and rest length.
    pub fn links(&self) -> &[Link] {
        &self.links
    }

    /// The spring law.
    pub fn law(&self) -> SpringLaw {
        self.law
    }

    /// The stiffness multiplier.
    pub fn stiffness_scale(&self) -> TimeFunction {
        self.stiffness_scale
    }

    /// The rest-length multiplier.
    pub fn rest_scale(&self) -> TimeFunction {
        self.rest_scale
    }
}

/// Energy of one link of length `l`, stiffness `k`, rest length `r`.
#[inline]
fn link_energy(law: SpringLaw, l: f64, k: f64, r: f64) -> f64 {
    match law {
        SpringLaw::Linear => 0.5 * k * (l - r) * (l - r),
        SpringLaw::Cable => 0.5 * k * (l - r).max(0.0).powi(2),
        SpringLaw::Exponential { a } => {
            let e = l / r - 1.0;
            // exp_m1 keeps full precision at small strain.
            0.5 * k * r * r / a * (a * e * e).exp_m1()
        }
    }
}

impl<const D: usize> ForceModel<D> for Springs {
    fn energy(&self, x: &[[f64; D]], t: f64) -> f64 {
        let sk = self.stiffness_scale.eval(t);
        let sr = self.rest_scale.eval(t);
        let mut e = 0.0;
        for link in &self.links {
            let l = norm(&sub(&x[link.b], &x[link.a]));
            e += link_energy(self.law, l, link.stiffness * sk, link.rest_length * sr);
        }
        e
    }

    fn accumulate_force(&self, x: &[[f64; D]], t: f64, f: &mut [[f64; D]]) {
        let sk = self.stiffness_scale.eval(t);
        let sr = self.rest_scale.eval(t);
        // `coef` is T / l: the force on `a` is coef (X_b - X_a), the force on `b` its opposite.
        match self.law {
            SpringLaw::Cable => {
                for link in &self.links {
                    let d = sub(&x[link.b], &x[link.a]);
                    let k = link.stiffness * sk;
                    let r = link.rest_length * sr;
                    let l = norm(&d);
                    let coef = if l > r && l > 0.0 {
                        k * (l - r) / l
                    } else {
                        0.0
                    };
                    add_scaled(&mut f[link.a], coef, &d);
                    add_scaled(&mut f[link.b], -coef, &d);
                }
            }
            SpringLaw::Linear => {
                for link in &self.links {
                    let d = sub(&x[link.b], &x[link.a]);
                    let k = link.stiffness * sk;
                    let r = link.rest_length * sr;
                    let coef = if r == 0.0 {
                        k
                    } else {
                        let l = norm(&d);
                        if l > 0.0 { k * (l - r) / l } else { 0.0 }
                    };
                    add_scaled(&mut f[link.a], coef, &d);
                    add_scaled(&mut f[link.b], -coef, &d);
                }
            }
            SpringLaw::Exponential { a } => {
                for link in &self.links {
                    let d = sub(&x[link.b], &x[link.a]);
                    let k = link.stiffness * sk;
                    let r = link.rest_length * sr;
                    let l = norm(&d);
                    let e = l / r - 1.0;
                    let coef = if l > 0.0 {
                        k * (l - r) * (a * e * e).exp() / l
                    } else {
                        0.0
                    };
                    add_scaled(&mut f[link.a], coef, &d);
                    add_scaled(&mut f[link.b], -coef, &d);
                }
            }
        }
    }

    fn name(&self) -> &'static str {
        "springs"
    }

    fn is_internal(&self) -> bool {
        true
    }

    fn max_index(&self) -> Option<usize> {
        self.max_index
    }

    fn stiffness_bound(&self, t: f64) -> f64 {
        2.0 * self.stiffness_scale.eval(t).abs() * self.max_point_stiffness
    }
}
