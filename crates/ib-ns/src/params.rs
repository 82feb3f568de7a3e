//! Physical parameters of the fluid and the choice of advection scheme.

use crate::error::FluidError;
use ib_grid::AdvectionForm;

/// How the nonlinear term `rho (u . grad) u` is treated.
///
/// The spatial forms are those of [`ib_grid::ops::advection()`]; in time the term is explicit and
/// second order (see [`crate::PeriodicFftSolver`]).
///
/// Which to use (details in [`ib_grid::ops::advection`](mod@ib_grid::ops::advection)):
/// `SkewSymmetric` for resolved flows (cell Reynolds number `|u| h / nu` up to about 10), where
/// it conserves energy and adds no numerical dissipation; `Upwind3` for under-resolved flows at
/// high Reynolds number (a heart at Re ~ 1000 on a 64^3 grid, cell Reynolds numbers in the
/// hundreds), where the centred forms grow grid-scale wiggles and the upwind bias damps them;
/// `Upwind3Limited` where sharp fronts must not overshoot. In case files the names are the
/// variant names (`Upwind3`, ...).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Advection {
    /// No advection at all: the unsteady Stokes equations. The term is never computed.
    None,
    /// `u . grad u` (advective form).
    Advective,
    /// `div(u u)` (conservative form).
    Conservative,
    /// The mean of the two; conserves the discrete kinetic energy exactly.
    #[default]
    SkewSymmetric,
    /// `div(u u)` with QUICK (third-order upwind-biased) reconstruction of the advected
    /// velocity at the control-volume faces: momentum conserving, dissipates grid-scale energy.
    /// For under-resolved flows at high Reynolds number.
    Upwind3,
    /// `Upwind3` with a TVD limiter on the reconstruction: no overshoots, more dissipation.
    Upwind3Limited,
}

impl Advection {
    /// The spatial form, or `None` for Stokes flow.
    pub fn form(self) -> Option<AdvectionForm> {
        match self {
            Advection::None => None,
            Advection::Advective => Some(AdvectionForm::Advective),
            Advection::Conservative => Some(AdvectionForm::Conservative),
            Advection::SkewSymmetric => Some(AdvectionForm::SkewSymmetric),
            Advection::Upwind3 => Some(AdvectionForm::Upwind3),
            Advection::Upwind3Limited => Some(AdvectionForm::Upwind3Limited),
        }
    }
}

/// Uniform density, dynamic viscosity, linear drag and advection scheme of the fluid.
///
/// The momentum equation the solvers advance is
/// `rho (du/dt + N(u)) + grad p = mu lap u - drag u + f + body`; `drag` is a linear friction
/// coefficient (force per volume per velocity), the air resistance of a soap film, say.
/// A uniform body force `b` against drag alone drives a uniform flow to the terminal speed
/// `b / drag`. Viscosity and drag are treated by Crank–Nicolson.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct FluidParams {
    /// Mass density `rho > 0`.
    pub rho: f64,
    /// Dynamic viscosity `mu >= 0` (the kinematic viscosity is `nu = mu / rho`).
    pub mu: f64,
    /// Advection scheme (`Advection::None` for Stokes flow).
    pub advection: Advection,
    /// Linear drag coefficient `lambda >= 0` of the term `-lambda u` (0: none).
    #[cfg_attr(feature = "serde", serde(default))]
    pub drag: f64,
}

impl FluidParams {
    /// Checks that `rho` is positive and finite and `mu` and `drag` non-negative and finite.
    pub fn validate(&self) -> Result<(), FluidError> {
        if !(self.rho.is_finite() && self.rho > 0.0) {
            return Err(FluidError::BadParameter {
                name: "rho",
                value: self.rho,
                requirement: "positive and finite",
            });
        }
        if !(self.mu.is_finite() && self.mu >= 0.0) {
            return Err(FluidError::BadParameter {
                name: "mu",
                value: self.mu,
                requirement: "non-negative and finite",
            });
        }
        if !(self.drag.is_finite() && self.drag >= 0.0) {
            return Err(FluidError::BadParameter {
                name: "drag",
                value: self.drag,
                requirement: "non-negative and finite",
            });
        }
        Ok(())
    }

    /// Kinematic viscosity `mu / rho`.
    pub fn nu(&self) -> f64 {
        self.mu / self.rho
    }
}
