//! The `ib` command-line program: `ib run CASE.ron [--out DIR]`.

use anyhow::Context;
use clap::{Parser, Subcommand};
use ib::run::{Observer, Plan, RunOptions, case, run_case};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::{Duration, Instant};

/// Immersed boundary simulations of fluid-structure interaction.
#[derive(Parser)]
#[command(version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a case file to its end.
    Run {
        /// The RON case file.
        case: PathBuf,
        /// Output directory [default: out/<case name>].
        #[arg(long)]
        out: Option<PathBuf>,
        /// No progress bar and no plan printout.
        #[arg(long)]
        quiet: bool,
    },
    /// Check a case file and print its plan without running it.
    Check {
        /// The RON case file.
        case: PathBuf,
    },
}

/// A progress bar that appears only once a run has lasted a second.
struct Progress {
    bar: ProgressBar,
    start: Instant,
    shown: bool,
    quiet: bool,
}

impl Observer for Progress {
    fn started(&mut self, plan: &Plan) {
        if !self.quiet {
            eprintln!("{plan}");
        }
        self.bar.set_length(plan.steps as u64);
        self.start = Instant::now();
    }

    fn stepped(&mut self, step: usize, t: f64) {
        self.bar.set_position(step as u64);
        if !self.shown && !self.quiet && self.start.elapsed() > Duration::from_secs(1) {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            self.shown = true;
        }
        if self.shown && step % 16 == 0 {
            self.bar.set_message(format!("t = {t:.4e}"));
        }
    }
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", error_message(&e));
            ExitCode::FAILURE
        }
    }
}

/// The error and its causes, `: `-separated, leaving out a cause whose text the message
/// already quotes (the library errors embed their source in their own message).
fn error_message(e: &anyhow::Error) -> String {
    let mut message = String::new();
    for cause in e.chain() {
        let text = cause.to_string();
        if !message.contains(&text) {
            if !message.is_empty() {
                message.push_str(": ");
            }
            message.push_str(&text);
        }
    }
    message
}

fn run() -> anyhow::Result<()> {
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env()
                .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("warn")),
        )
        .with_writer(std::io::stderr)
        .init();
    match Cli::parse().command {
        Command::Check { case: path } => {
            let case = case::load(&path)?;
            println!("{}", Plan::new(&case));
            Ok(())
        }
        Command::Run {
            case: path,
            out,
            quiet,
        } => {
            let case = case::load(&path)?;
            let out_dir = out.unwrap_or_else(|| PathBuf::from("out").join(&case.name));
            let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
            bar.set_style(
                ProgressStyle::with_template(
                    "{elapsed_precise} [{bar:40}] {pos}/{len} steps, ETA {eta} {msg}",
                )
                .expect("valid progress template")
                .progress_chars("=> "),
            );
            let mut progress = Progress {
                bar,
                start: Instant::now(),
                shown: false,
                quiet,
            };
            let summary = run_case(&case, &RunOptions { out_dir }, &mut progress)
                .with_context(|| format!("running {}", path.display()))?;
            progress.bar.finish_and_clear();
            if !quiet {
                eprintln!(
                    "{} steps to t = {:.6e} in {:.2} s; output in {}",
                    summary.steps,
                    summary.t,
                    summary.wall_s,
                    summary.out_dir.display()
                );
                for (k, v) in &summary.last {
                    eprintln!("  {k:<24} {v:.6e}");
                }
            }
            Ok(())
        }
    }
}
