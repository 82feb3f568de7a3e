//! Bending of curves: a discrete second difference penalized against a target.

use crate::error::{at_least, distinct, finite, positive};
use crate::vector::add_scaled;
use crate::{ForceModel, StructureError};

/// One bending element: the triple `(a, b, c)` of consecutive points with centre `b`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Bend<const D: usize> {
    /// Point before the centre.
    pub a: usize,
    /// Centre point.
    pub b: usize,
    /// Point after the centre.
    pub c: usize,
    /// Bending stiffness `kb` (force per length), finite and > 0. See
    /// [`bending_stiffness_from_rigidity`].
    pub stiffness: f64,
    /// Target second difference `C_b` (zero for a straight rest shape).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_array"))]
    pub target: [f64; D],
}

/// The rest shape of [`Beams::along_curve`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum BeamTarget {
    /// `C_b = 0`: the curve prefers to be straight (a circle is not a rest state).
    Straight,
    /// `C_b` from the given points: the initial shape is the rest shape.
    Initial,
}

/// Bending energy of curves, IBAMR's and IB2d's beam model:
///
/// ```text
/// E = sum_bends kb/2 |X_a - 2 X_b + X_c - C_b|^2
/// ```
///
/// Forces sum to zero for any target. With all targets `C_b = 0` the energy is invariant
/// under rotations as well as translations, so the net torque is zero too and the model is
/// internal. A nonzero target is a fixed vector in space: rotating the curve changes the
/// energy, the net torque is not zero in general, and [`is_internal`](ForceModel::is_internal)
/// is false.
#[derive(Debug, Clone, PartialEq)]
pub struct Beams<const D: usize> {
    bends: Vec<Bend<D>>,
    max_index: Option<usize>,
    /// `max_i sum 4 |w| kb` over the bends touching point `i`.
    bound: f64,
    internal: bool,
}

/// The discrete beam stiffness `kb = EI / ds^3` of a curve with flexural rigidity `EI`
/// (force times length squared) and point spacing `ds`.
///
/// The continuum bending energy `EI/2 int |X_ss|^2 ds` discretized with
/// `X_ss ~ (X_a - 2 X_b + X_c) / ds^2` and one bend per point is
/// `EI/(2 ds^3) sum |X_a - 2 X_b + X_c|^2`. This is IBAMR's convention (beam coefficient
/// `bend * ds / ds^4`) and IB2d's.
pub fn bending_stiffness_from_rigidity(rigidity: f64, ds: f64) -> f64 {
    rigidity / (ds * ds * ds)
}

impl<const D: usize> Beams<D> {
    /// Beams from explicit bends.
    pub fn new(bends: Vec<Bend<D>>) -> Result<Self, StructureError> {
        for (i, bend) in bends.iter().enumerate() {
            distinct(|| format!("bends[{i}]"), &[bend.a, bend.b, bend.c])?;
            positive(|| format!("bends[{i}].stiffness"), bend.stiffness)?;
            for d in 0..D {
                finite(|| format!("bends[{i}].target[{d}]"), bend.target[d])?;
            }
        }
        let max_index = bends.iter().map(|b| b.a.max(b.b).max(b.c)).max();
        let mut per_point = vec![0.0; max_index.map_or(0, |m| m + 1)];
        for bend in &bends {
            // Row sums of kb w w^T with w = (1, -2, 1): |w_i| * 4 kb.
            per_point[bend.a] += 4.0 * bend.stiffness;
            per_point[bend.b] += 8.0 * bend.stiffness;
            per_point[bend.c] += 4.0 * bend.stiffness;
        }
        let bound = per_point.iter().copied().fold(0.0, f64::max);
        let internal = bends.iter().all(|b| b.target.iter().all(|&v| v == 0.0));
        Ok(Beams {
            bends,
            max_index,
            bound,
            internal,
        })
    }

    /// One bend per interior point of a curve of `n` points (all points if `closed`, wrapping
    /// around), each of stiffness `stiffness`, with the rest shape `target`. The bend centred
    /// at point `i` is `(i - 1, i, i + 1)`.
    ///
    /// `points` is read only for [`BeamTarget::Initial`], where it must hold the `n` points
    /// of the rest shape; for [`BeamTarget::Straight`] it may be empty.
    ///
    /// Errors: `n < 3`, `points.len() != n` for an initial target, an invalid stiffness.
    pub fn along_curve(
        n: usize,
        closed: bool,
        stiffness: f64,
        points: &[[f64; D]],
        target: BeamTarget,
    ) -> Result<Self, StructureError> {
        at_least(|| "n".into(), n, 3, "points for bending")?;
        if target == BeamTarget::Initial && points.len() != n {
            return Err(StructureError::InvalidCount {
                field: "points.len()".into(),
                value: points.len(),
                allowed: format!("n = {n} points for an initial target"),
            });
        }
        let centres = if closed { 0..n } else { 1..n - 1 };
        let bends = centres
            .map(|b| {
                let a = (b + n - 1) % n;
                let c = (b + 1) % n;
                let target = match target {
                    BeamTarget::Straight => [0.0; D],
                    BeamTarget::Initial => second_difference(points, a, b, c),
                };
                Bend {
                    a,
                    b,
                    c,
                    stiffness,
                    target,
                }
            })
            .collect();
        Beams::new(bends)
    }

    /// The bends.
    pub fn bends(&self) -> &[Bend<D>] {
        &self.bends
    }
}

#[inline]
fn second_difference<const D: usize>(x: &[[f64; D]], a: usize, b: usize, c: usize) -> [f64; D] {
    std::array::from_fn(|d| x[a][d] - 2.0 * x[b][d] + x[c][d])
}

impl<const D: usize> ForceModel<D> for Beams<D> {
    fn energy(&self, x: &[[f64; D]], _t: f64) -> f64 {
        let mut e = 0.0;
        for bend in &self.bends {
            let s = second_difference(x, bend.a, bend.b, bend.c);
            let mut v2 = 0.0;
            for d in 0..D {
                let v = s[d] - bend.target[d];
                v2 += v * v;
            }
            e += 0.5 * bend.stiffness * v2;
        }
        e
    }

    fn accumulate_force(&self, x: &[[f64; D]], _t: f64, f: &mut [[f64; D]]) {
        for bend in &self.bends {
            let s = second_difference(x, bend.a, bend.b, bend.c);
            let v: [f64; D] = std::array::from_fn(|d| s[d] - bend.target[d]);
            // dE/dX_a = kb v, dE/dX_b = -2 kb v, dE/dX_c = kb v.
            add_scaled(&mut f[bend.a], -bend.stiffness, &v);
            add_scaled(&mut f[bend.b], 2.0 * bend.stiffness, &v);
            add_scaled(&mut f[bend.c], -bend.stiffness, &v);
        }
    }

    fn name(&self) -> &'static str {
        "beams"
    }

    fn is_internal(&self) -> bool {
        self.internal
    }

    fn max_index(&self) -> Option<usize> {
        self.max_index
    }

    fn stiffness_bound(&self, _t: f64) -> f64 {
        self.bound
    }
}
