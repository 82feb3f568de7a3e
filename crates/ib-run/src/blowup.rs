//! Blow-up diagnosis: a cheap per-step watch of the advective CFL number and the elastic
//! energy that stops a run which has become unstable, says why and suggests a time step.
//!
//! The watch ([`Watch::observe`], after every step) flags:
//!
//! - **CFL above [`CFL_LIMIT`] = 1**: the fluid crosses more than a cell per step. That is
//!   past the stability limit of the explicit advection (AB2 with centred or upwind stencils
//!   needs CFL below 1) and a structure point then moves more than a cell per step, further
//!   than the midpoint rule's interpolation at `X^n` represents.
//! - **geometric growth**: the CFL number or the elastic energy rose at every one of the last
//!   [`WINDOW`] steps, by at least [`GROWTH`] over the window (1.12 per step), and did not
//!   slow down (the growth over the second half of the window is at least that over the first
//!   half); for the CFL number only once it is at least [`CFL_FLOOR`]. Growth from rest (a flow or a
//!   deformation starting at t = 0 grows like a power of t) always slows down, so it never
//!   counts; a physical exponential growth this fast (an e-folding every ~9 steps) is not
//!   resolved in time anyway.
//!
//! Non-finite values ([`StepError::NonFinitePoint`], [`StepError::NonFiniteVelocity`]) and
//! points leaving the domain ([`StepError::Boundary`]) are diagnosed the same way, with the
//! quantities of the last good step.
//!
//! The likely cause is the elastic (stiff springs) one when `dt` exceeds the explicit elastic
//! estimate `dt_el = sqrt(rho h^D / K)` ([`crate::stability::elastic_dt`]), `K` the largest
//! structure's [`stiffness_bound`](ib_structure::Structure::stiffness_bound) (force per
//! displacement of a point): a point's force moves about a cell of fluid, mass `rho h^D`, so
//! the fastest elastic mode has `omega^2 ~ K / (rho h^D)` and an explicit step needs
//! `dt omega` of order one. This is an order-of-magnitude estimate of the inertial scaling,
//! not a bound (Stockie & Wetton, 1999, analyse the stiffness of the IB method in full); it
//! is pessimistic: the measured largest stable time step of the membrane and the filament is
//! 10 to 23 times `dt_el`, and scales like `K^(-1/2)` (`cargo xtask stability`,
//! docs/stability.md). Otherwise the cause is the advective CFL one. The suggested time step is half
//! the current one, or less: `dt_el / 2` for stiff springs, `0.5 h / max|u|` (with `max|u|`
//! from the start of the window) for the CFL.

use crate::simulation::{Simulation, StepError};
use std::fmt;

/// The hard limit of the advective CFL number `max|u| dt / h`.
pub const CFL_LIMIT: f64 = 1.0;
/// Steps over which growth is measured.
pub const WINDOW: usize = 20;
/// Least growth factor over [`WINDOW`] steps that counts as a blow-up.
pub const GROWTH: f64 = 10.0;
/// The CFL number below which growth does not count (round-off and start-up flows).
pub const CFL_FLOOR: f64 = 0.05;

/// What was seen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Trigger {
    /// The CFL number is above [`CFL_LIMIT`].
    CflLimit,
    /// The CFL number grew geometrically.
    CflGrowth,
    /// The elastic energy grew geometrically.
    EnergyGrowth,
    /// A velocity or a position became NaN or infinite.
    NonFinite,
    /// A structure point came closer to a bounded side than the kernel allows.
    LeftDomain,
}

/// The likely cause of an instability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cause {
    /// The advective CFL limit: the flow is too fast for the time step.
    Cfl,
    /// The explicit elastic limit: the springs are too stiff for the time step.
    StiffSprings,
    /// Structure points are leaving the domain.
    LeavingDomain,
}

impl fmt::Display for Cause {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Cause::Cfl => "CFL too large (advective limit)",
            Cause::StiffSprings => "springs too stiff for dt (explicit elastic limit)",
            Cause::LeavingDomain => "structure points leaving the domain",
        })
    }
}

/// A diagnosed instability.
#[derive(Clone, Debug)]
pub struct Instability {
    /// The step at which it was seen (1-based count of the step taken).
    pub step: usize,
    /// The time after that step.
    pub t: f64,
    /// What was seen.
    pub trigger: Trigger,
    /// The likely cause.
    pub cause: Cause,
    /// The CFL number (of the last good step for a non-finite value).
    pub cfl: f64,
    /// The CFL number [`WINDOW`] steps earlier (or the earliest one watched).
    pub cfl_before: f64,
    /// The elastic energy.
    pub energy: f64,
    /// The elastic energy [`WINDOW`] steps earlier.
    pub energy_before: f64,
    /// The time step.
    pub dt: f64,
    /// The explicit elastic estimate `sqrt(rho h^D / K)` (infinite without springs).
    pub dt_elastic: f64,
    /// The suggested time step.
    pub suggested_dt: f64,
    /// The step error, for a non-finite value or a point leaving the domain.
    pub detail: Option<String>,
}

impl fmt::Display for Instability {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let what = match self.trigger {
            Trigger::CflLimit => format!("CFL {:.3e} above the limit {CFL_LIMIT}", self.cfl),
            Trigger::CflGrowth => format!(
                "CFL grew from {:.3e} to {:.3e} in {WINDOW} steps",
                self.cfl_before, self.cfl
            ),
            Trigger::EnergyGrowth => format!(
                "elastic energy grew from {:.3e} to {:.3e} in {WINDOW} steps",
                self.energy_before, self.energy
            ),
            Trigger::NonFinite | Trigger::LeftDomain => self.detail.clone().unwrap_or_default(),
        };
        write!(
            f,
            "unstable at step {} (t = {:.6e}): {what}; likely cause: {}; measured: CFL = {:.3e} \
             ({:.3e} at the start of the window of up to {WINDOW} steps), elastic energy = {:.3e} ({:.3e} then), dt = {:.3e}, \
             elastic estimate sqrt(rho h^D / K) = {:.3e}; suggested dt = {:.3e}",
            self.step,
            self.t,
            self.cause,
            self.cfl,
            self.cfl_before,
            self.energy,
            self.energy_before,
            self.dt,
            self.dt_elastic,
            self.suggested_dt
        )
    }
}

/// The per-step watch: the last [`WINDOW`]` + 1` values of the CFL number and the energy.
#[derive(Debug)]
pub struct Watch {
    cfl: [f64; WINDOW + 1],
    energy: [f64; WINDOW + 1],
    seen: usize,
    dt: f64,
    dt_elastic: f64,
}

impl Watch {
    /// A watch for `sim` (its time step and the elastic estimate at its current time).
    pub fn new<const D: usize>(sim: &Simulation<D>) -> Self {
        let grid = sim.grid();
        let rho = sim.solver().params().rho;
        let k = sim
            .bodies()
            .iter()
            .map(|b| b.structure.stiffness_bound(sim.time()))
            .fold(0.0, f64::max);
        let dt_elastic = crate::stability::elastic_dt(rho, grid.h(), D, k);
        Self {
            cfl: [0.0; WINDOW + 1],
            energy: [0.0; WINDOW + 1],
            seen: 0,
            dt: sim.dt(),
            dt_elastic,
        }
    }

    /// The explicit elastic estimate `sqrt(rho h^D / K)`.
    pub fn dt_elastic(&self) -> f64 {
        self.dt_elastic
    }

    /// Records the state after a step; an instability if it is one.
    pub fn observe<const D: usize>(&mut self, sim: &Simulation<D>) -> Option<Instability> {
        // The solver's own largest velocity of the step (the same maximum, so the same
        // number), instead of another pass over the velocity.
        let cfl = match sim.last_step_info() {
            Some(info) => info.cfl,
            None => sim.fluid().u.max_abs() * sim.dt() / sim.grid().h(),
        };
        let energy = if sim.bodies().is_empty() {
            0.0
        } else {
            sim.elastic_energy()
        };
        self.cfl.rotate_left(1);
        self.energy.rotate_left(1);
        self.cfl[WINDOW] = cfl;
        self.energy[WINDOW] = energy;
        self.seen += 1;
        let trigger = if !cfl.is_finite() || !energy.is_finite() {
            Some(Trigger::NonFinite)
        } else if cfl > CFL_LIMIT {
            Some(Trigger::CflLimit)
        } else if self.seen > WINDOW && cfl >= CFL_FLOOR && growing(&self.cfl) {
            Some(Trigger::CflGrowth)
        } else if self.seen > WINDOW && growing(&self.energy) {
            Some(Trigger::EnergyGrowth)
        } else {
            None
        };
        trigger.map(|t| self.diagnose(sim.step_index(), sim.time(), t, None))
    }

    /// The diagnosis of a failed step taken after the last observed one (`None` for a
    /// solver failure, which is not an instability).
    pub fn diagnose_error(&self, step: usize, t: f64, e: &StepError) -> Option<Instability> {
        let trigger = match e {
            StepError::NonFinitePoint { .. } | StepError::NonFiniteVelocity { .. } => {
                Trigger::NonFinite
            }
            StepError::Boundary { .. } => Trigger::LeftDomain,
            StepError::Fluid(_) => return None,
        };
        Some(self.diagnose(step, t, trigger, Some(e.to_string())))
    }

    fn diagnose(
        &self,
        step: usize,
        t: f64,
        trigger: Trigger,
        detail: Option<String>,
    ) -> Instability {
        // With a non-finite value the last entries may be the bad step's: read the last finite.
        let (cfl, energy, cfl_before, energy_before) = self.measured();
        let cause = match trigger {
            Trigger::LeftDomain => Cause::LeavingDomain,
            _ if self.dt > self.dt_elastic || trigger == Trigger::EnergyGrowth => {
                Cause::StiffSprings
            }
            _ => Cause::Cfl,
        };
        let half = 0.5 * self.dt;
        let suggested_dt = match cause {
            Cause::StiffSprings => half.min(0.5 * self.dt_elastic),
            Cause::Cfl if cfl_before > 0.0 => half.min(0.5 * self.dt / cfl_before),
            _ => half,
        };
        Instability {
            step,
            t,
            trigger,
            cause,
            cfl,
            cfl_before,
            energy,
            energy_before,
            dt: self.dt,
            dt_elastic: self.dt_elastic,
            suggested_dt,
            detail,
        }
    }

    /// The last finite CFL number and energy, and the earliest ones in the window.
    fn measured(&self) -> (f64, f64, f64, f64) {
        let n = self.seen.min(WINDOW + 1);
        let first = WINDOW + 1 - n;
        let last = (first..=WINDOW)
            .rev()
            .find(|&i| self.cfl[i].is_finite() && self.energy[i].is_finite());
        match last {
            Some(i) => (
                self.cfl[i],
                self.energy[i],
                self.cfl[first],
                self.energy[first],
            ),
            None => (f64::NAN, f64::NAN, f64::NAN, f64::NAN),
        }
    }
}

/// Whether `q` (oldest first) rose at every step, by at least [`GROWTH`] in all, without
/// slowing down.
fn growing(q: &[f64; WINDOW + 1]) -> bool {
    let (a, m, b) = (q[0], q[WINDOW / 2], q[WINDOW]);
    a > 0.0 && q.windows(2).all(|w| w[1] > w[0]) && b >= GROWTH * a && b / m >= m / a
}

#[cfg(test)]
mod tests {
    use super::*;

    fn window(f: impl Fn(f64) -> f64) -> [f64; WINDOW + 1] {
        std::array::from_fn(|i| f(i as f64))
    }

    #[test]
    fn geometric_growth_counts_and_growth_from_rest_does_not() {
        assert!(growing(&window(|i| 1.13f64.powf(i))));
        assert!(!growing(&window(|i| 1.1f64.powf(i))));
        // A power of t from rest: fast at first, but slowing down.
        assert!(!growing(&window(|i| (i + 1.0).powi(4))));
        assert!(!growing(&window(|i| i * i)));
        // Not monotone: an oscillation.
        assert!(!growing(&window(
            |i| 1.2f64.powf(i) * (2.0 + (3.0 * i).cos())
        )));
    }
}
