//! Whether a time step is stable, and the bisection for the largest stable one.
//!
//! A time step is *stable* if the case runs [`STEPS`] steps with it and none of these is
//! seen: the blow-up watch of `ib_run::blowup` stops it (CFL above 1, geometric growth of the
//! CFL number or of the elastic energy, a non-finite value), or the total energy (fluid
//! kinetic plus elastic) exceeds [`ENERGY_BOUND`] times its initial value. None of the
//! structures is forced, so the exact total energy only decreases: a run that gains energy is
//! unstable, not merely inaccurate.

use ib::run::blowup::Watch;
use ib::run::build;
use ib::run::case::Case;

/// Steps each trial time step runs.
pub const STEPS: usize = 400;
/// Total energy over its initial value above which a run counts as unstable.
pub const ENERGY_BOUND: f64 = 2.0;
/// Factor by which the bracket grows (or shrinks) from the estimate until it holds.
const BRACKET_FACTOR: f64 = 2.0;
/// Most bracket steps before giving up.
const MAX_BRACKET: usize = 14;
/// Geometric bisections of the bracket `[lo, 2 lo]`: the limit within `2^(1/64)`, 1.1%.
const BISECTIONS: usize = 6;

/// What one trial run saw.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// All [`STEPS`] steps ran; the largest fluid speed seen.
    Stable {
        /// `max |u|` over the run.
        max_speed: f64,
    },
    /// Stopped at `step` for `why`.
    Unstable {
        /// The step at which it was seen.
        step: usize,
        /// What was seen (the watch's trigger, or the energy bound).
        why: String,
    },
}

/// Runs `case` (2D) with its time step for [`STEPS`] steps.
pub fn probe(case: &Case) -> anyhow::Result<Outcome> {
    let mut sim = build::<2>(case)?;
    let rho = case.fluid.density.get();
    let energy = |sim: &ib::run::Simulation<2>| {
        ib::grid::ops::kinetic_energy(sim.grid(), &sim.fluid().u, rho) + sim.elastic_energy()
    };
    let e0 = energy(&sim);
    let mut watch = Watch::new(&sim);
    let mut max_speed = sim.fluid().u.max_abs();
    for step in 1..=STEPS {
        if let Err(e) = sim.step() {
            let Some(i) = watch.diagnose_error(step, sim.time(), &e) else {
                return Err(anyhow::Error::new(e).context(format!("{} at step {step}", case.name)));
            };
            return Ok(Outcome::Unstable {
                step,
                why: format!("{:?}", i.trigger),
            });
        }
        if let Some(i) = watch.observe(&sim) {
            return Ok(Outcome::Unstable {
                step,
                why: format!("{:?}", i.trigger),
            });
        }
        let e = energy(&sim);
        // A NaN energy fails the bound, too.
        if e.is_nan() || e > ENERGY_BOUND * e0 {
            return Ok(Outcome::Unstable {
                step,
                why: "EnergyBound".into(),
            });
        }
        max_speed = max_speed.max(sim.fluid().u.max_abs());
    }
    Ok(Outcome::Stable { max_speed })
}

/// The bracket of the largest stable time step.
#[derive(Clone, Debug)]
pub struct Limit {
    /// The largest time step found stable.
    pub stable: f64,
    /// The smallest time step found unstable (`stable < unstable <= 2 stable`).
    pub unstable: f64,
    /// What stopped the run at `unstable`, and at which step.
    pub why: String,
    /// `max |u|` of the run at `stable`.
    pub max_speed: f64,
    /// Trial runs made.
    pub probes: usize,
}

/// The largest stable time step of `case_with(dt)`: from `dt0`, doubled while stable (halved
/// while unstable) until a stable and an unstable step bracket the limit, then bisected
/// geometrically [`BISECTIONS`] times.
pub fn largest_stable(
    case_with: impl Fn(f64) -> anyhow::Result<Case>,
    dt0: f64,
) -> anyhow::Result<Limit> {
    let mut probes = 0;
    let mut run = |dt: f64| -> anyhow::Result<Outcome> {
        probes += 1;
        probe(&case_with(dt)?)
    };
    let mut stable: Option<(f64, f64)> = None;
    let mut unstable: Option<(f64, String)> = None;
    let mut dt = dt0;
    for _ in 0..MAX_BRACKET {
        match run(dt)? {
            Outcome::Stable { max_speed } => {
                stable = Some((dt, max_speed));
                if unstable.is_some() {
                    break;
                }
                dt *= BRACKET_FACTOR;
            }
            Outcome::Unstable { step, why } => {
                unstable = Some((dt, format!("{why} at step {step}")));
                if stable.is_some() {
                    break;
                }
                dt /= BRACKET_FACTOR;
            }
        }
    }
    let (Some(mut lo), Some(mut hi)) = (stable, unstable) else {
        anyhow::bail!(
            "no stable/unstable bracket within {BRACKET_FACTOR}^{MAX_BRACKET} of dt = {dt0:.3e}"
        );
    };
    for _ in 0..BISECTIONS {
        let mid = (lo.0 * hi.0).sqrt();
        match run(mid)? {
            Outcome::Stable { max_speed } => lo = (mid, max_speed),
            Outcome::Unstable { step, why } => hi = (mid, format!("{why} at step {step}")),
        }
    }
    Ok(Limit {
        stable: lo.0,
        unstable: hi.0,
        why: hi.1,
        max_speed: lo.1,
        probes,
    })
}
