//! A point source with its law, its coupling to the pressure and its strength history.

use super::law::{PredictedPressure, SourceLaw};
use super::response::SelfResponse;
use serde::Deserialize;

/// How a pressure law reads the pressure (see [`crate::loads`], "Coupling").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
pub enum Coupling {
    /// The lagged pressure `p^{n-1/2}` plus the source's own response to its new strength
    /// (measured once before the first step), taken implicitly.
    #[default]
    SelfCorrected,
    /// The lagged pressure `p^{n-1/2}` alone (explicit).
    Lagged,
}

/// A point source of fluid volume, spread onto the cells with the case kernel and balanced by
/// the uniform external sink.
#[derive(Clone, Debug)]
pub struct PointSource<const D: usize> {
    /// Name (diagnostics columns `s_NAME`, and `pc_NAME` for a Windkessel).
    pub name: String,
    /// Position.
    pub position: [f64; D],
    /// The law that sets the strength (volume per unit time).
    pub law: SourceLaw,
    coupling: Coupling,
    response: SelfResponse,
    strength: f64,
    previous: f64,
}

impl<const D: usize> PointSource<D> {
    /// A source with the lagged coupling and no measured self-response (enough for a
    /// prescribed strength).
    pub fn new(name: impl Into<String>, position: [f64; D], law: SourceLaw) -> Self {
        Self {
            name: name.into(),
            position,
            law,
            coupling: Coupling::Lagged,
            response: SelfResponse::default(),
            strength: 0.0,
            previous: 0.0,
        }
    }

    /// Sets the coupling and the measured self-response (see
    /// [`measure_self_response`](super::measure_self_response)).
    pub fn with_coupling(mut self, coupling: Coupling, response: SelfResponse) -> Self {
        self.coupling = coupling;
        self.response = response;
        self
    }

    /// The coupling.
    pub fn coupling(&self) -> Coupling {
        self.coupling
    }

    /// The measured self-response (zero if none was measured).
    pub fn response(&self) -> SelfResponse {
        self.response
    }

    /// The strength used in the last step, `Q^{n-1/2}` (0 before the first step).
    pub fn strength(&self) -> f64 {
        self.strength
    }

    /// The strengths of the last two steps, `(Q^{n-1/2}, Q^{n-3/2})` (for a checkpoint).
    pub(crate) fn history(&self) -> (f64, f64) {
        (self.strength, self.previous)
    }

    /// Restores the evolving state from a checkpoint: the last two strengths and, for a
    /// Windkessel, `P_c` (ignored by the other laws).
    pub(crate) fn restore(&mut self, strength: f64, previous: f64, windkessel_pressure: f64) {
        self.strength = strength;
        self.previous = previous;
        if let SourceLaw::Windkessel(w) = &mut self.law {
            w.restore_pressure(windkessel_pressure);
        }
    }

    /// The Windkessel pressure `P_c` at the current time, if the law is a Windkessel.
    pub fn windkessel_pressure(&self) -> Option<f64> {
        match &self.law {
            SourceLaw::Windkessel(w) => Some(w.pressure()),
            _ => None,
        }
    }

    /// The strength `Q^{n+1/2}` of the step centred at `t_half`, given the lagged source
    /// pressure `p^{n-1/2}` (relative to the reference; ignored by a prescribed law). Records
    /// it as the current strength and advances the law's state.
    ///
    /// With [`Coupling::SelfCorrected`] and the self-response `(a, b)` the law sees
    /// `p(Q) = p^{n-1/2} + a (Q - Q^{n-1/2}) + b (Q^{n-1/2} - Q^{n-3/2})`, the lagged pressure
    /// updated by the source's own contribution; with [`Coupling::Lagged`], `p^{n-1/2}`.
    pub fn next_strength(&mut self, p_lagged: f64, t_half: f64, dt: f64) -> f64 {
        let p = match self.coupling {
            Coupling::Lagged => PredictedPressure::fixed(p_lagged),
            Coupling::SelfCorrected => {
                let SelfResponse { now, previous } = self.response;
                PredictedPressure {
                    offset: p_lagged - now * self.strength
                        + previous * (self.strength - self.previous),
                    slope: now,
                }
            }
        };
        let q = self.law.advance(p, t_half, dt);
        self.previous = self.strength;
        self.strength = q;
        q
    }
}
