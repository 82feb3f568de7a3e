//! The explicit elastic time-step estimate, and the check of a case's time step against it.
//!
//! The IB step (docs/numerics.md, section 5) treats the structure force explicitly, so a
//! stiff structure limits the time step. The estimate ([`elastic_dt`]) is
//!
//! ```text
//! dt_el = sqrt(rho h^D / K)
//! ```
//!
//! with `K` the largest structure's
//! [`stiffness_bound`](ib_structure::Structure::stiffness_bound) (force per displacement of a
//! point, an upper bound of the force Hessian's spectrum): a point's force moves about a cell
//! of fluid, mass `rho h^D`, so the fastest elastic mode has `omega^2 ~ K / (rho h^D)` and an
//! explicit step needs `dt omega` of order one. It is the inviscid (inertial) scaling, an
//! order of magnitude and not a bound. `cargo xtask stability` measures the largest stable
//! time step against it (docs/stability.md): on the membrane and the filament the measured
//! limit is a few to about twenty times `dt_el` and follows its `K^(-1/2)` scaling.
//!
//! A case whose `dt` exceeds [`WARN_MARGIN`] times `dt_el` draws a warning when it is loaded
//! ([`crate::case::load`]) and in its [`Plan`](crate::Plan): such a time step is past every
//! stable one measured. The blow-up watch ([`crate::blowup`]) uses the same estimate for its
//! diagnosis.

use crate::case::Case;
use crate::simulation::Body;
use ib_structure::Structure;
use std::fmt;

/// The factor over the elastic estimate above which a case's time step draws a warning.
///
/// Chosen from the measured stability map (docs/stability.md): the largest stable time step
/// of every measured membrane and filament lies below this many times `dt_el`, so a time
/// step above it is past the measured limits.
pub const WARN_MARGIN: f64 = 25.0;

/// Times at which a time-dependent stiffness is sampled over a run (besides `t = 0`).
const STIFFNESS_SAMPLES: usize = 256;

/// The explicit elastic estimate `sqrt(rho h^D / K)` of the largest stable time step, for
/// density `rho`, grid spacing `h`, dimension `D` and stiffness `K` (force per displacement of
/// a point); infinite if `K` is zero (no springs).
pub fn elastic_dt(rho: f64, h: f64, dimension: usize, k: f64) -> f64 {
    if k > 0.0 {
        (rho * h.powi(dimension as i32) / k).sqrt()
    } else {
        f64::INFINITY
    }
}

/// A case's time step against the elastic estimate.
#[derive(Clone, Debug, PartialEq)]
pub struct DtCheck {
    /// The case's time step.
    pub dt: f64,
    /// The elastic estimate `sqrt(rho h^D / K)`.
    pub dt_elastic: f64,
    /// `K`: the largest stiffness bound of a structure over the run.
    pub stiffness: f64,
    /// The structure with that stiffness.
    pub structure: String,
}

impl DtCheck {
    /// `dt / dt_el`.
    pub fn ratio(&self) -> f64 {
        self.dt / self.dt_elastic
    }

    /// Whether `dt` exceeds [`WARN_MARGIN`] times the estimate.
    pub fn exceeds_margin(&self) -> bool {
        self.ratio() > WARN_MARGIN
    }

    /// The warning for a time step past the margin (`None` within it).
    pub fn warning(&self) -> Option<String> {
        self.exceeds_margin().then(|| {
            format!(
                "time.dt = {:.3e} is {:.1} times the explicit elastic estimate sqrt(rho h^D / K) = {:.3e} \
                 (K = {:.3e} of structure `{}`), above the margin {WARN_MARGIN}: every stable time step \
                 measured lies below it (docs/stability.md); expect the run to blow up, or lower dt",
                self.dt,
                self.ratio(),
                self.dt_elastic,
                self.stiffness,
                self.structure
            )
        })
    }
}

impl fmt::Display for DtCheck {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "dt = {:.3e} = {:.2} x the elastic estimate sqrt(rho h^D / K) = {:.3e} (K = {:.3e}, `{}`; warning above {WARN_MARGIN} x)",
            self.dt,
            self.ratio(),
            self.dt_elastic,
            self.stiffness,
            self.structure
        )
    }
}

/// The time step of a checked case against the elastic estimate; `None` if it has no
/// structure with stiffness, or one that cannot be built (the build then says why).
pub fn check(case: &Case) -> Option<DtCheck> {
    match &case.heart {
        None => check_with_heart(case, &[]),
        Some(spec) => {
            let e = crate::heart::expand(spec, case, 0).ok()?;
            check_with_heart(case, &e.bodies)
        }
    }
}

/// [`check`] with the heart's parts already built.
pub(crate) fn check_with_heart(case: &Case, heart: &[Body<3>]) -> Option<DtCheck> {
    let end = case.time.end_time.get();
    let mut stiffest: Vec<(String, f64)> = match case.dimension() {
        2 => stiffnesses::<2>(case, end)?,
        _ => stiffnesses::<3>(case, end)?,
    };
    stiffest.extend(heart.iter().map(|b| {
        (
            b.structure.name().to_string(),
            max_stiffness(&b.structure, end),
        )
    }));
    let (structure, k) = stiffest
        .into_iter()
        .filter(|(_, k)| *k > 0.0)
        .max_by(|a, b| a.1.total_cmp(&b.1))?;
    Some(DtCheck {
        dt: case.time.dt.get(),
        dt_elastic: elastic_dt(case.fluid.density.get(), case.h(), case.dimension(), k),
        stiffness: k,
        structure,
    })
}

/// Each structure of the case with its largest stiffness bound over `[0, end]`.
fn stiffnesses<const D: usize>(case: &Case, end: f64) -> Option<Vec<(String, f64)>> {
    case.structures
        .iter()
        .map(|s| {
            let built = crate::build::build_structure::<D>(s).ok()?;
            Some((s.name.clone(), max_stiffness(&built, end)))
        })
        .collect()
}

/// The largest stiffness bound of `s` at `t = 0` and at [`STIFFNESS_SAMPLES`] times up to
/// `end` (a contracting muscle stiffens during the run).
fn max_stiffness<const D: usize>(s: &Structure<D>, end: f64) -> f64 {
    (0..=STIFFNESS_SAMPLES)
        .map(|i| s.stiffness_bound(end * i as f64 / STIFFNESS_SAMPLES as f64))
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_estimate_is_the_inertial_time_of_a_cell_of_fluid() {
        // 2D: rho h^2 / K = 4 * 0.01 / 1 -> 0.2; 3D: h^3 / K = 1e-3 / 1e-2 -> sqrt(0.1);
        // no stiffness: no limit.
        assert!((elastic_dt(4.0, 0.1, 2, 1.0) - 0.2).abs() < 1e-15);
        assert!((elastic_dt(1.0, 0.1, 3, 1e-2) - 0.1f64.sqrt()).abs() < 1e-15);
        assert_eq!(elastic_dt(1.0, 0.1, 2, 0.0), f64::INFINITY);
    }
}
