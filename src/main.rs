//! The `ib` command-line program: `ib run CASE.ron [--out DIR] [--checkpoint-every N]`,
//! `ib resume DIR`, `ib check CASE.ron`.
//!
//! `ib run` keeps a copy of the case in `DIR/case.ron`, which `ib resume` reads. SIGINT and
//! SIGTERM set a flag that the time loop checks between steps: the run finishes the step and
//! the files it is writing, leaves `DIR/checkpoint.ibck` and exits with `128 + signal`. A
//! second signal ends the process at once (every file is written atomically, so none is left
//! half-written, but no new checkpoint is taken).

use anyhow::Context;
use clap::{Parser, Subcommand};
use ib::run::checkpoint::CASE_FILE;
use ib::run::output::write_atomic;
use ib::run::{Observer, Plan, RunError, RunOptions, case, resume_case, run_case};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::num::NonZeroUsize;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize};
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
        /// Write DIR/checkpoint.ibck after every N-th step (and after the last one).
        #[arg(long, value_name = "N")]
        checkpoint_every: Option<NonZeroUsize>,
        /// No progress bar and no plan printout.
        #[arg(long)]
        quiet: bool,
    },
    /// Continue an interrupted run in DIR from DIR/checkpoint.ibck, bit-identically.
    Resume {
        /// The output directory of the run (holds case.ron and checkpoint.ibck).
        dir: PathBuf,
        /// Checkpoint interval [default: the interrupted run's].
        #[arg(long, value_name = "N")]
        checkpoint_every: Option<NonZeroUsize>,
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
            match e.downcast_ref::<Stopped>() {
                Some(s) => ExitCode::from(128u8.saturating_add(s.signal as u8)),
                None => ExitCode::FAILURE,
            }
        }
    }
}

/// A run stopped by a signal after writing its checkpoint: the report and how to continue.
#[derive(Debug)]
struct Stopped {
    signal: usize,
    message: String,
}

impl std::fmt::Display for Stopped {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Stopped {}

/// The stop flag of the time loop, set to the signal's number by SIGINT or SIGTERM; a second
/// signal exits at once.
fn stop_on_signals() -> anyhow::Result<Arc<AtomicUsize>> {
    use signal_hook::consts::{SIGINT, SIGTERM};
    use signal_hook::flag;
    let stop = Arc::new(AtomicUsize::new(0));
    let seen = Arc::new(AtomicBool::new(false));
    for sig in [SIGINT, SIGTERM] {
        // Runs before the next two: exits only if an earlier signal has set `seen`.
        flag::register_conditional_shutdown(sig, 1, Arc::clone(&seen))?;
        flag::register(sig, Arc::clone(&seen))?;
        flag::register_usize(sig, Arc::clone(&stop), sig as usize)?;
    }
    Ok(stop)
}

fn progress(quiet: bool) -> Progress {
    let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
    bar.set_style(
        ProgressStyle::with_template(
            "{elapsed_precise} [{bar:40}] {pos}/{len} steps, ETA {eta} {msg}",
        )
        .expect("valid progress template")
        .progress_chars("=> "),
    );
    Progress {
        bar,
        start: Instant::now(),
        shown: false,
        quiet,
    }
}

/// Runs (or resumes) with the progress bar and prints the summary.
fn drive(
    opts: &RunOptions,
    quiet: bool,
    go: impl FnOnce(&RunOptions, &mut Progress) -> Result<ib::run::RunSummary, RunError>,
) -> anyhow::Result<()> {
    let mut progress = progress(quiet);
    let result = go(opts, &mut progress);
    progress.bar.finish_and_clear();
    let summary = match result {
        Err(e @ RunError::Interrupted { signal, .. }) => {
            let message = format!("{e}; continue with `ib resume {}`", opts.out_dir.display());
            return Err(Stopped { signal, message }.into());
        }
        r => r?,
    };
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

/// Keeps the case text in the output directory for `ib resume`.
fn keep_case(path: &Path, out_dir: &Path) -> anyhow::Result<()> {
    let text = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    std::fs::create_dir_all(out_dir).with_context(|| format!("creating {}", out_dir.display()))?;
    let kept = out_dir.join(CASE_FILE);
    write_atomic(&kept, &text).with_context(|| format!("writing {}", kept.display()))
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
            // The plan lists a heart only if it builds; say why it does not.
            if let Some(spec) = &case.heart {
                ib::structure::builders::heart::left_heart(&ib::run::heart::params(spec, &case))
                    .with_context(|| format!("{}: heart", path.display()))?;
            }
            println!("{}", Plan::new(&case));
            Ok(())
        }
        Command::Run {
            case: path,
            out,
            checkpoint_every,
            quiet,
        } => {
            let stop = stop_on_signals()?;
            let case = case::load(&path)?;
            let out_dir = out.unwrap_or_else(|| PathBuf::from("out").join(&case.name));
            keep_case(&path, &out_dir)?;
            let opts = RunOptions {
                out_dir,
                checkpoint_every,
                stop: Some(stop),
            };
            drive(&opts, quiet, |opts, progress| {
                run_case(&case, opts, progress)
            })
            .with_context(|| format!("running {}", path.display()))
        }
        Command::Resume {
            dir,
            checkpoint_every,
            quiet,
        } => {
            let stop = stop_on_signals()?;
            let path = dir.join(CASE_FILE);
            if !path.is_file() {
                anyhow::bail!(
                    "{} is missing: `ib resume` continues an output directory written by `ib run`",
                    path.display()
                );
            }
            let case = case::load(&path)?;
            let opts = RunOptions {
                out_dir: dir.clone(),
                checkpoint_every,
                stop: Some(stop),
            };
            drive(&opts, quiet, |opts, progress| {
                resume_case(&case, opts, progress)
            })
            .with_context(|| format!("resuming {}", dir.display()))
        }
    }
}
