//! Excess mass of a structure, and the two ways of giving it to the simulation.
//!
//! - [`Mass::Spread`] (Zhu & Peskin 2002): the point masses are spread onto the grid as a
//!   density, `rho(x) = rho0 + sum_k M_k delta_h(x - X_k)`, on every face component; the fluid
//!   solver is then the variable-density multigrid one. Gravity acts on the excess mass as the
//!   Lagrangian force `M_k g`, spread with the elastic forces.
//! - [`Mass::Penalty`] (Kim & Peskin 2007): the points stay massless and are tied by stiff
//!   springs to massive ghost points that carry the mass (and feel gravity); the fluid keeps its
//!   uniform density, so the FFT solver still applies on a periodic domain.
//!
//! A negative excess mass (a structure lighter than the fluid) is allowed with either method;
//! the spread density must stay positive, which the fluid solver checks every step.

use ib_structure::PenaltyMass;

/// How a structure's excess mass enters the simulation.
#[derive(Debug)]
pub enum Mass<const D: usize> {
    /// Point masses spread onto the grid as density.
    Spread {
        /// Excess mass `M_k` of each point.
        masses: Vec<f64>,
    },
    /// Massless points tied to massive ghost points.
    Penalty(PenaltyMass<D>),
}

impl<const D: usize> Mass<D> {
    /// Total excess mass.
    pub fn total(&self) -> f64 {
        match self {
            Mass::Spread { masses } => masses.iter().sum(),
            Mass::Penalty(p) => p.total_mass(),
        }
    }

    /// Short name for plans and logs.
    pub fn method(&self) -> &'static str {
        match self {
            Mass::Spread { .. } => "spread onto the grid",
            Mass::Penalty(_) => "penalty ghost points",
        }
    }
}
