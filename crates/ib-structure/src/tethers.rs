//! Tethers: points tied by springs to target positions, fixed or moving in time.

use std::f64::consts::PI;

use crate::error::{finite, in_range, positive};
use crate::{ForceModel, StructureError};

/// One tether: point `index` tied to `target` (its position at `t = 0`).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Tether<const D: usize> {
    /// The tethered point.
    pub index: usize,
    /// Target position at `t = 0`, finite.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_array"))]
    pub target: [f64; D],
    /// Stiffness `k` (force per length), finite and > 0.
    pub stiffness: f64,
}

/// How all targets of a [`Tethers`] model move: `Z_i(t) = Z_i(0) + displacement(t)`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub enum TargetMotion<const D: usize> {
    /// Targets stay put: `displacement(t) = 0`.
    Fixed,
    /// Uniform translation: `displacement(t) = velocity t`.
    Translate {
        /// Target velocity.
        #[cfg_attr(feature = "serde", serde(with = "crate::serde_array"))]
        velocity: [f64; D],
    },
    /// Harmonic oscillation: `displacement(t) = amplitude sin(2 pi t / period + phase)`.
    Oscillate {
        /// Amplitude vector.
        #[cfg_attr(feature = "serde", serde(with = "crate::serde_array"))]
        amplitude: [f64; D],
        /// Period, > 0.
        period: f64,
        /// Phase in radians.
        phase: f64,
    },
    /// A shake that stops: `displacement(t) = amplitude sin(2 pi t / period)` for
    /// `0 <= t < cycles period`, then 0 (the targets come back to rest; with whole `cycles`
    /// the displacement is continuous). A strong, finite perturbation of a structure.
    Shake {
        /// Amplitude vector.
        #[cfg_attr(feature = "serde", serde(with = "crate::serde_array"))]
        amplitude: [f64; D],
        /// Period, > 0.
        period: f64,
        /// Number of periods the shake lasts, > 0.
        cycles: f64,
    },
}

impl<const D: usize> TargetMotion<D> {
    /// The displacement of every target at time `t`.
    #[inline]
    pub fn displacement(&self, t: f64) -> [f64; D] {
        match *self {
            TargetMotion::Fixed => [0.0; D],
            TargetMotion::Translate { velocity } => velocity.map(|v| v * t),
            TargetMotion::Oscillate {
                amplitude,
                period,
                phase,
            } => {
                let s = (2.0 * PI * t / period + phase).sin();
                amplitude.map(|a| a * s)
            }
            TargetMotion::Shake {
                amplitude,
                period,
                cycles,
            } => {
                if (0.0..cycles * period).contains(&t) {
                    let s = (2.0 * PI * t / period).sin();
                    amplitude.map(|a| a * s)
                } else {
                    [0.0; D]
                }
            }
        }
    }

    /// Checks the parameters: all finite, period > 0.
    pub fn validate(&self) -> Result<(), StructureError> {
        match *self {
            TargetMotion::Fixed => Ok(()),
            TargetMotion::Translate { velocity } => {
                for (d, &v) in velocity.iter().enumerate() {
                    finite(|| format!("Translate.velocity[{d}]"), v)?;
                }
                Ok(())
            }
            TargetMotion::Oscillate {
                amplitude,
                period,
                phase,
            } => {
                for (d, &v) in amplitude.iter().enumerate() {
                    finite(|| format!("Oscillate.amplitude[{d}]"), v)?;
                }
                positive(|| "Oscillate.period".into(), period)?;
                finite(|| "Oscillate.phase".into(), phase)
            }
            TargetMotion::Shake {
                amplitude,
                period,
                cycles,
            } => {
                for (d, &v) in amplitude.iter().enumerate() {
                    finite(|| format!("Shake.amplitude[{d}]"), v)?;
                }
                positive(|| "Shake.period".into(), period)?;
                positive(|| "Shake.cycles".into(), cycles)
            }
        }
    }
}

/// Target springs: `E = sum_i k_i/2 |X_i - Z_i(t)|^2`, force `F_i = -k_i (X_i - Z_i(t))`.
///
/// Used to hold points in place (IBAMR's "target points"), to prescribe a moving boundary,
/// and for Kim and Peskin's penalty mass. Tethers are external forces: they push against
/// the targets, so [`is_internal`](ForceModel::is_internal) is false. A point may carry
/// several tethers.
#[derive(Debug, Clone, PartialEq)]
pub struct Tethers<const D: usize> {
    tethers: Vec<Tether<D>>,
    motion: TargetMotion<D>,
    max_index: Option<usize>,
    /// `max_i sum k` over the tethers of point `i`.
    bound: f64,
}

impl<const D: usize> Tethers<D> {
    /// Tethers from explicit targets, all moving with `motion`.
    pub fn new(tethers: Vec<Tether<D>>, motion: TargetMotion<D>) -> Result<Self, StructureError> {
        motion.validate()?;
        for (i, th) in tethers.iter().enumerate() {
            positive(|| format!("tethers[{i}].stiffness"), th.stiffness)?;
            for d in 0..D {
                finite(|| format!("tethers[{i}].target[{d}]"), th.target[d])?;
            }
        }
        let max_index = tethers.iter().map(|th| th.index).max();
        let mut per_point = vec![0.0; max_index.map_or(0, |m| m + 1)];
        for th in &tethers {
            per_point[th.index] += th.stiffness;
        }
        let bound = per_point.iter().copied().fold(0.0, f64::max);
        Ok(Tethers {
            tethers,
            motion,
            max_index,
            bound,
        })
    }

    /// Tethers of stiffness `stiffness` holding the points `indices` at their positions in
    /// `points` (at `t = 0`), moving with `motion`.
    pub fn at_points(
        indices: &[usize],
        points: &[[f64; D]],
        stiffness: f64,
        motion: TargetMotion<D>,
    ) -> Result<Self, StructureError> {
        let mut tethers = Vec::with_capacity(indices.len());
        for (i, &index) in indices.iter().enumerate() {
            in_range(|| format!("indices[{i}]"), index, points.len())?;
            tethers.push(Tether {
                index,
                target: points[index],
                stiffness,
            });
        }
        Tethers::new(tethers, motion)
    }

    /// The tethers, with their targets at `t = 0`.
    pub fn tethers(&self) -> &[Tether<D>] {
        &self.tethers
    }

    /// The motion of the targets.
    pub fn motion(&self) -> TargetMotion<D> {
        self.motion
    }

    /// Target position `Z_i(t)` of tether `i` (an index into [`tethers`](Self::tethers)).
    ///
    /// # Panics
    ///
    /// If `i >= self.tethers().len()`.
    #[track_caller]
    pub fn target(&self, i: usize, t: f64) -> [f64; D] {
        let z = self.tethers[i].target;
        let s = self.motion.displacement(t);
        std::array::from_fn(|d| z[d] + s[d])
    }
}

impl<const D: usize> ForceModel<D> for Tethers<D> {
    fn energy(&self, x: &[[f64; D]], t: f64) -> f64 {
        let s = self.motion.displacement(t);
        let mut e = 0.0;
        for th in &self.tethers {
            let p = &x[th.index];
            let mut r2 = 0.0;
            for d in 0..D {
                let r = p[d] - th.target[d] - s[d];
                r2 += r * r;
            }
            e += 0.5 * th.stiffness * r2;
        }
        e
    }

    fn accumulate_force(&self, x: &[[f64; D]], t: f64, f: &mut [[f64; D]]) {
        let s = self.motion.displacement(t);
        for th in &self.tethers {
            let p = x[th.index];
            let fi = &mut f[th.index];
            for d in 0..D {
                fi[d] -= th.stiffness * (p[d] - th.target[d] - s[d]);
            }
        }
    }

    fn name(&self) -> &'static str {
        "tethers"
    }

    fn is_internal(&self) -> bool {
        false
    }

    fn max_index(&self) -> Option<usize> {
        self.max_index
    }

    fn stiffness_bound(&self, _t: f64) -> f64 {
        self.bound
    }
}
