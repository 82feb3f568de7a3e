//! Source laws: how a source's strength follows from time and from the pressure at the source.

use ib_structure::TimeFunction;

/// The pressure a law is to assume at its source as a function of the strength `Q` it picks
/// for this step: `p(Q) = offset + slope Q` (relative to the reference pressure).
///
/// A prescribed pressure has `slope = 0`; the self-corrected coupling puts the source's own
/// measured response into `slope` (see [`crate::loads`], "Coupling").
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PredictedPressure {
    /// The pressure for `Q = 0`.
    pub offset: f64,
    /// `dp/dQ`, >= 0.
    pub slope: f64,
}

impl PredictedPressure {
    /// A pressure that does not depend on the strength.
    pub fn fixed(p: f64) -> Self {
        Self {
            offset: p,
            slope: 0.0,
        }
    }
}

/// A reservoir at pressure `P(t)` behind a resistance `R`: `Q = (P(t) - p) / R`.
#[derive(Clone, Debug, PartialEq)]
pub struct Reservoir {
    /// Reservoir pressure `P(t)`.
    pub pressure: TimeFunction,
    /// Resistance `R` > 0.
    pub resistance: f64,
}

impl Reservoir {
    /// The strength at time `t` when the source pressure is `p`: solves
    /// `R Q = P(t) - p(Q)`, that is `Q = (P(t) - offset) / (R + slope)`.
    pub fn strength(&self, p: PredictedPressure, t: f64) -> f64 {
        (self.pressure.eval(t) - p.offset) / (self.resistance + p.slope)
    }
}

/// A three-element Windkessel that draws fluid out of the source:
///
/// ```text
///   Q = -(p - P_c) / R_p                                  (Q < 0 when p > P_c: a sink)
///   C dP_c/dt = (p - P_c) / R_p - (P_c - P_venous(t)) / R_d
/// ```
///
/// One step of length `dt` (from `t` to `t + dt`) is the trapezoidal rule in `P_c` with the
/// source pressure at the midpoint, solved together with `Q`:
///
/// ```text
///   Pbar = (P_c^n + P_c^{n+1}) / 2
///   Q    = (Pbar - p(Q)) / R_p
///   C (P_c^{n+1} - P_c^n) / dt = -Q - (Pbar - P_venous(t + dt/2)) / R_d
/// ```
///
/// two linear equations, solved exactly. For a prescribed `p(t)` this is second order in `dt`
/// and A-stable.
#[derive(Clone, Debug, PartialEq)]
pub struct Windkessel {
    /// Proximal resistance `R_p` > 0.
    pub proximal_resistance: f64,
    /// Distal resistance `R_d` > 0.
    pub distal_resistance: f64,
    /// Compliance `C` > 0.
    pub compliance: f64,
    /// The pressure `R_d` drains into.
    pub venous_pressure: TimeFunction,
    pressure: f64,
}

impl Windkessel {
    /// A Windkessel with the compliance pressure `P_c = initial_pressure`.
    ///
    /// # Panics
    /// If a resistance or the compliance is not positive and finite, or the initial pressure
    /// is not finite (the case loader checks these).
    #[track_caller]
    pub fn new(
        proximal_resistance: f64,
        distal_resistance: f64,
        compliance: f64,
        initial_pressure: f64,
        venous_pressure: TimeFunction,
    ) -> Self {
        let ok = |v: f64| v.is_finite() && v > 0.0;
        assert!(
            ok(proximal_resistance) && ok(distal_resistance) && ok(compliance),
            "Windkessel: resistances and compliance must be positive and finite"
        );
        assert!(
            initial_pressure.is_finite(),
            "Windkessel: the initial pressure must be finite"
        );
        Self {
            proximal_resistance,
            distal_resistance,
            compliance,
            venous_pressure,
            pressure: initial_pressure,
        }
    }

    /// The compliance pressure `P_c` now.
    pub fn pressure(&self) -> f64 {
        self.pressure
    }

    /// Sets `P_c` (restoring a checkpoint).
    pub(crate) fn restore_pressure(&mut self, pressure: f64) {
        self.pressure = pressure;
    }

    /// Advances `P_c` from `t_half - dt/2` to `t_half + dt/2` and returns the strength `Q` of
    /// the step (negative when fluid is drawn out), with the source pressure `p(Q)`.
    pub fn step(&mut self, p: PredictedPressure, t_half: f64, dt: f64) -> f64 {
        let rp = self.proximal_resistance + p.slope;
        let (gp, gd) = (0.5 / rp, 0.5 / self.distal_resistance);
        let c = self.compliance / dt;
        let pv = self.venous_pressure.eval(t_half);
        let old = self.pressure;
        let new =
            (old * (c - gp - gd) + p.offset / rp + pv / self.distal_resistance) / (c + gp + gd);
        self.pressure = new;
        (0.5 * (old + new) - p.offset) / rp
    }
}

/// How a source's strength is decided each step.
#[derive(Clone, Debug, PartialEq)]
pub enum SourceLaw {
    /// A prescribed strength `Q(t)`, evaluated at the half step.
    Prescribed(TimeFunction),
    /// A reservoir behind a resistance.
    Reservoir(Reservoir),
    /// A three-element Windkessel.
    Windkessel(Windkessel),
}

impl SourceLaw {
    /// True if the strength depends on the fluid pressure.
    pub fn reads_pressure(&self) -> bool {
        !matches!(self, SourceLaw::Prescribed(_))
    }

    /// The strength of the step from `t_half - dt/2` to `t_half + dt/2` given the source
    /// pressure `p(Q)` (ignored by a prescribed law); advances the law's own state.
    pub fn advance(&mut self, p: PredictedPressure, t_half: f64, dt: f64) -> f64 {
        match self {
            SourceLaw::Prescribed(f) => f.eval(t_half),
            SourceLaw::Reservoir(r) => r.strength(p, t_half),
            SourceLaw::Windkessel(w) => w.step(p, t_half, dt),
        }
    }

    /// The resistance between the source and its pressure (`R` of a reservoir, `R_p` of a
    /// Windkessel); `None` for a prescribed strength.
    pub fn resistance(&self) -> Option<f64> {
        match self {
            SourceLaw::Prescribed(_) => None,
            SourceLaw::Reservoir(r) => Some(r.resistance),
            SourceLaw::Windkessel(w) => Some(w.proximal_resistance),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_reservoir_solves_its_law_with_the_predicted_pressure() {
        let r = Reservoir {
            pressure: TimeFunction::Constant(3.0),
            resistance: 2.0,
        };
        let p = PredictedPressure {
            offset: 1.0,
            slope: 0.5,
        };
        let q = r.strength(p, 0.0);
        // R Q = P - (offset + slope Q)
        assert!((2.0 * q - (3.0 - 1.0 - 0.5 * q)).abs() < 1e-15);
    }

    #[test]
    fn a_windkessel_step_satisfies_its_two_equations() {
        let mut w = Windkessel::new(2.0, 7.0, 0.3, 1.5, TimeFunction::Constant(0.25));
        let p = PredictedPressure {
            offset: 4.0,
            slope: 0.7,
        };
        let dt = 0.1;
        let old = w.pressure();
        let q = w.step(p, 0.05, dt);
        let new = w.pressure();
        let pbar = 0.5 * (old + new);
        let psrc = p.offset + p.slope * q;
        assert!((q - (pbar - psrc) / 2.0).abs() < 1e-14);
        let lhs = 0.3 * (new - old) / dt;
        let rhs = -q - (pbar - 0.25) / 7.0;
        assert!((lhs - rhs).abs() < 1e-13, "{lhs} vs {rhs}");
    }
}
