//! The role every fluid solver plays for the time stepper.

use crate::error::FluidError;
use crate::params::FluidParams;
use crate::state::{FluidState, Forcing, StepInfo};
use ib_grid::Grid;

/// Advances the incompressible Navier–Stokes equations by one time step.
///
/// The contract of [`step`](FluidSolver::step): given `u^n` (and the history in `state`),
/// the forcing at `t^{n+1/2}` and `dt`, overwrite `state` with `u^{n+1}`, `p^{n+1/2}` and the
/// updated history. Implementations own all their scratch memory and do not allocate in `step`.
pub trait FluidSolver<const D: usize>: Send {
    /// Short name for logs and plans.
    fn name(&self) -> &'static str;

    /// The grid the solver was built for.
    fn grid(&self) -> &Grid<D>;

    /// The fluid parameters.
    fn params(&self) -> &FluidParams;

    /// Whether `step` computes the pressure `p^{n+1/2}` (on by default). The velocity does not
    /// depend on it; turning it off between outputs saves the pressure solve or transform, and
    /// `state.p` then keeps its last computed value.
    fn set_pressure_output(&mut self, on: bool);

    /// Whether `step` measures `max |D u^{n+1} - s|` into [`StepInfo::max_div`] (on by
    /// default). The check is a diagnostic: it reads the whole velocity once more and changes
    /// nothing in the state, so a driver that reports it only at output steps turns it off
    /// between them (`max_div` is then `None`).
    fn set_divergence_check(&mut self, on: bool);

    /// Advances `state` by `dt` under `forcing`.
    ///
    /// # Errors
    /// A bad `dt` or an unbalanced or non-finite source leave `state` untouched. A non-finite
    /// result ([`FluidError::NonFinite`] for the velocity) is reported after the fact: `state`
    /// then holds the non-finite values, and the caller should stop or restore a checkpoint.
    fn step(
        &mut self,
        state: &mut FluidState<D>,
        forcing: &Forcing<'_, D>,
        dt: f64,
    ) -> Result<StepInfo, FluidError>;
}
