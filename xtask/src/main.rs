//! `cargo xtask`: the validations of the ib workspace.
//!
//! ```text
//! cargo xtask validate NAME [NAME...] [--quick]
//! cargo xtask validate --all [--quick]
//! cargo xtask validate --list
//! cargo xtask bench [--quick]
//! cargo xtask stability [--quick]
//! cargo xtask heart-report DIR
//! ```
#![forbid(unsafe_code)]

mod bench;
mod plot;
mod stability;
mod validate;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(about = "Validations and benchmarks of the ib workspace")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run validations, compare with references, write target/validation/NAME/summary.json.
    Validate {
        /// Validations to run.
        names: Vec<String>,
        /// Run every validation.
        #[arg(long)]
        all: bool,
        /// Coarse, short versions (what CI runs).
        #[arg(long)]
        quick: bool,
        /// List the validations and exit.
        #[arg(long)]
        list: bool,
    },
    /// The work–precision report and step-time scaling; writes target/bench/ and docs/BENCHMARKS.md.
    Bench {
        /// A tiny sweep (seconds) into target/bench/quick/; docs/ untouched.
        #[arg(long)]
        quick: bool,
    },
    /// The stability map (the `stability` validation): largest stable dt against stiffness
    /// and grid, compared with the explicit elastic estimate.
    Stability {
        /// Grid 32 and two stiffnesses only (what CI runs).
        #[arg(long)]
        quick: bool,
    },
    /// The heart validation's measures (beats, ejection fraction, regurgitant fractions,
    /// bookkeeping, P-V loop) of an `ib run` of a heart case, from DIR/case.ron and
    /// DIR/diagnostics.csv; writes the P-V loop and the volume, flow and pressure plots into DIR.
    HeartReport {
        /// The run's output directory.
        dir: std::path::PathBuf,
    },
}

fn main() -> ExitCode {
    match Cli::parse().command {
        Command::Validate {
            names,
            all,
            quick,
            list,
        } => validate::main(&names, all, quick, list),
        Command::Bench { quick } => bench::main(quick),
        Command::Stability { quick } => validate::main(&["stability".into()], false, quick, false),
        Command::HeartReport { dir } => validate::heart_report(&dir),
    }
}
