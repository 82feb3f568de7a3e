//! # ib-run: time stepping, scene plan, case files, output and diagnostics
//!
//! The top layer of the immersed boundary workspace. It reads a RON [`case`] file, decides
//! the [`plan`] of stages the case needs, builds a [`Simulation`] from the lower layers
//! (`ib-grid`, `ib-delta`, `ib-structure`, `ib-ns`), advances it with the formally
//! second-order IB time step, and writes diagnostics and ParaView files through [`output`].
//!
//! Sources can follow the pressure (a reservoir or a Windkessel), and gauges and flow meters
//! read pressures and fluxes for the diagnostics: see [`loads`].
//!
//! Only this crate (and the binaries) know about RON, files, clocks and progress reporting.
//!
//! ```no_run
//! use ib_run::{RunOptions, Silent, case, run_case};
//! let case = case::load("cases/membrane_2d.ron".as_ref()).unwrap();
//! let summary = run_case(&case, &RunOptions::new("out/membrane_2d"), &mut Silent).unwrap();
//! println!("{} steps in {:.1} s", summary.steps, summary.wall_s);
//! ```
#![forbid(unsafe_code)]

pub mod blowup;
mod build;
mod build_loads;
pub mod case;
pub mod cavity;
pub mod checkpoint;
pub mod diagnostics;
mod driver;
pub mod heart;
mod initial;
pub mod loads;
pub mod mass;
pub mod output;
pub mod plan;
mod simulation;
pub mod stability;
pub mod tracers;

pub use build::{BuildError, build};
pub use driver::{
    Observer, RunError, RunOptions, RunSummary, Silent, resume_built_with, resume_case, run_built,
    run_built_with, run_case,
};
pub use initial::exact_velocity;
pub use loads::PointSource;
pub use plan::Plan;
pub use simulation::{Body, Inflow, Setup, Simulation, StageCounts, StepError};
