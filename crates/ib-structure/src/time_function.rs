//! Scalar functions of time that modulate stiffness, rest length and similar parameters.

use std::f64::consts::PI;

use crate::StructureError;
use crate::error::{finite, positive};

/// A scalar function of time `s(t)`, used as a multiplier of a model parameter (the stiffness
/// or rest length of springs in a contracting muscle, for example).
///
/// | variant | `s(t)` |
/// |---|---|
/// | `Constant(c)` | `c` |
/// | `Sinusoid` | `mean + amplitude sin(2 pi t / period + phase)` |
/// | `Ramp` | `from` for `t <= t0`, `to` for `t >= t1`, linear in between |
/// | `Activation` | `rest`, with a raised-cosine pulse up to `active` and back once per period |
///
/// The activation pulse: with `tau = (t - onset) mod period` in `[0, period)`,
///
/// ```text
/// s(t) = rest + (active - rest) (1 - cos(2 pi tau / duration)) / 2    for tau < duration
/// s(t) = rest                                                         otherwise
///
///   active ┤      .-'''-.                .-'''-.
///          │    .'       '.            .'       '.
///   rest   ┼--''           ''---------'           ''----
///          0   onset   onset+duration  onset+period
/// ```
///
/// The pulse and its first derivative are continuous everywhere (C1): the derivative of the
/// raised cosine vanishes at both ends of the pulse. A `duration` equal to the `period` gives
/// a pulse that fills the period and is still C1 at the period boundary.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub enum TimeFunction {
    /// `s(t) = c`.
    Constant(f64),
    /// `s(t) = mean + amplitude sin(2 pi t / period + phase)`.
    Sinusoid {
        /// Mean value.
        mean: f64,
        /// Amplitude (any sign).
        amplitude: f64,
        /// Period, > 0.
        period: f64,
        /// Phase in radians.
        phase: f64,
    },
    /// Linear ramp from `from` (at and before `t0`) to `to` (at and after `t1`), clamped.
    Ramp {
        /// Value for `t <= t0`.
        from: f64,
        /// Value for `t >= t1`.
        to: f64,
        /// Start of the ramp.
        t0: f64,
        /// End of the ramp, > `t0`.
        t1: f64,
    },
    /// Periodic C1 raised-cosine pulse from `rest` up to `active` and back.
    Activation {
        /// Period of the pulse train, > 0.
        period: f64,
        /// Start of the pulse within each period (any real, taken modulo the period).
        onset: f64,
        /// Length of the pulse, in `(0, period]`.
        duration: f64,
        /// Value outside the pulse.
        rest: f64,
        /// Peak value, reached at the middle of the pulse.
        active: f64,
    },
}

impl TimeFunction {
    /// The function that is 1 at all times (the neutral multiplier).
    pub const ONE: TimeFunction = TimeFunction::Constant(1.0);

    /// Evaluates `s(t)`.
    #[inline]
    pub fn eval(&self, t: f64) -> f64 {
        match *self {
            TimeFunction::Constant(c) => c,
            TimeFunction::Sinusoid {
                mean,
                amplitude,
                period,
                phase,
            } => mean + amplitude * (2.0 * PI * t / period + phase).sin(),
            TimeFunction::Ramp { from, to, t0, t1 } => {
                if t <= t0 {
                    from
                } else if t >= t1 {
                    to
                } else {
                    from + (to - from) * (t - t0) / (t1 - t0)
                }
            }
            TimeFunction::Activation {
                period,
                onset,
                duration,
                rest,
                active,
            } => {
                let tau = (t - onset).rem_euclid(period);
                if tau < duration {
                    rest + (active - rest) * 0.5 * (1.0 - (2.0 * PI * tau / duration).cos())
                } else {
                    rest
                }
            }
        }
    }

    /// The function `offset + gain s(t)`, of the same kind as `self`.
    ///
    /// Every variant is affine in its value parameters, so the result is exact: a constant
    /// maps to a constant, a sinusoid's `mean` and `amplitude`, a ramp's `from` and `to` and an
    /// activation's `rest` and `active` are mapped; the timing parameters are unchanged. This
    /// is how one activation level `a(t)` in `[0, 1]` drives both the stiffness multiplier
    /// `1 + (kappa - 1) a(t)` and the rest-length multiplier `1 - epsilon a(t)` of a muscle.
    pub fn affine(&self, offset: f64, gain: f64) -> TimeFunction {
        let map = |v: f64| offset + gain * v;
        match *self {
            TimeFunction::Constant(c) => TimeFunction::Constant(map(c)),
            TimeFunction::Sinusoid {
                mean,
                amplitude,
                period,
                phase,
            } => TimeFunction::Sinusoid {
                mean: map(mean),
                amplitude: gain * amplitude,
                period,
                phase,
            },
            TimeFunction::Ramp { from, to, t0, t1 } => TimeFunction::Ramp {
                from: map(from),
                to: map(to),
                t0,
                t1,
            },
            TimeFunction::Activation {
                period,
                onset,
                duration,
                rest,
                active,
            } => TimeFunction::Activation {
                period,
                onset,
                duration,
                rest: map(rest),
                active: map(active),
            },
        }
    }

    /// The smallest and largest values `s(t)` takes over all `t`, as `[min, max]`.
    pub fn range(&self) -> [f64; 2] {
        let sorted = |a: f64, b: f64| if a <= b { [a, b] } else { [b, a] };
        match *self {
            TimeFunction::Constant(c) => [c, c],
            TimeFunction::Sinusoid {
                mean, amplitude, ..
            } => [mean - amplitude.abs(), mean + amplitude.abs()],
            TimeFunction::Ramp { from, to, .. } => sorted(from, to),
            TimeFunction::Activation { rest, active, .. } => sorted(rest, active),
        }
    }

    /// Checks the parameters: all finite, periods > 0, `t1 > t0`, `0 < duration <= period`.
    pub fn validate(&self) -> Result<(), StructureError> {
        match *self {
            TimeFunction::Constant(c) => finite(|| "TimeFunction::Constant".into(), c),
            TimeFunction::Sinusoid {
                mean,
                amplitude,
                period,
                phase,
            } => {
                finite(|| "Sinusoid.mean".into(), mean)?;
                finite(|| "Sinusoid.amplitude".into(), amplitude)?;
                positive(|| "Sinusoid.period".into(), period)?;
                finite(|| "Sinusoid.phase".into(), phase)
            }
            TimeFunction::Ramp { from, to, t0, t1 } => {
                finite(|| "Ramp.from".into(), from)?;
                finite(|| "Ramp.to".into(), to)?;
                finite(|| "Ramp.t0".into(), t0)?;
                finite(|| "Ramp.t1".into(), t1)?;
                require(t1 > t0, "Ramp.t1", t1, || format!("a time > t0 = {t0}"))
            }
            TimeFunction::Activation {
                period,
                onset,
                duration,
                rest,
                active,
            } => {
                positive(|| "Activation.period".into(), period)?;
                finite(|| "Activation.onset".into(), onset)?;
                positive(|| "Activation.duration".into(), duration)?;
                finite(|| "Activation.rest".into(), rest)?;
                finite(|| "Activation.active".into(), active)?;
                require(duration <= period, "Activation.duration", duration, || {
                    format!("a duration in (0, period = {period}]")
                })
            }
        }
    }

    /// Checks the parameters and that `s(t) >= 0` for all `t` (or `> 0` if `strict`).
    /// `field` names the multiplier in the error.
    pub(crate) fn validate_sign(&self, field: &str, strict: bool) -> Result<(), StructureError> {
        self.validate()?;
        let min = self.range()[0];
        let ok = min > 0.0 || (!strict && min == 0.0);
        require(ok, &format!("{field} (minimum over time)"), min, || {
            let bound = if strict { "> 0" } else { ">= 0" };
            format!("a multiplier that stays {bound} at all times")
        })
    }
}

/// `Ok` if `ok`, else the error that `field = value` is outside what `allowed` describes.
fn require(
    ok: bool,
    field: &str,
    value: f64,
    allowed: impl FnOnce() -> String,
) -> Result<(), StructureError> {
    if ok {
        Ok(())
    } else {
        Err(StructureError::InvalidValue {
            field: field.into(),
            value,
            allowed: allowed(),
        })
    }
}

impl Default for TimeFunction {
    /// [`TimeFunction::ONE`].
    fn default() -> Self {
        TimeFunction::ONE
    }
}
