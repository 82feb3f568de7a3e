//! Running a case to its end: the time loop, outputs at each interval, checkpoints, the
//! run summary, and continuing a run from its checkpoint.
//!
//! Output directory layout:
//!
//! ```text
//! DIR/diagnostics.csv        one row per output interval (see `diagnostics::columns`)
//! DIR/plan.txt               the scene plan
//! DIR/fluid.pvd              ParaView index of the fluid snapshots
//! DIR/fluid_000100.vti       pressure, velocity (at cell centres), vorticity
//! DIR/NAME.pvd, NAME_000100.vtp   points and links of structure NAME
//! DIR/tracers.pvd, tracers_000100.vtp
//! DIR/checkpoint.ibck        the last checkpoint (see `crate::checkpoint`)
//! ```
//!
//! Every file is written atomically. A step that fails (a non-finite value, a solver error)
//! stops the run with the error; what was written before it stays as it was. After every
//! step the blow-up watch ([`crate::blowup`]) checks the CFL number and the elastic energy;
//! an instability (or a non-finite value, or a point leaving the domain) stops the run with
//! [`RunError::Unstable`] before the bad step's outputs, and `DIR/checkpoint.ibck` then
//! holds the state of the last good output (kept in memory at each output; a later periodic
//! checkpoint on disk is kept instead).
//!
//! With [`RunOptions::checkpoint_every`] the driver writes `DIR/checkpoint.ibck` after every
//! `N`-th step (after that step's outputs) and after the last one. [`RunOptions::stop`] is
//! checked before every step and after the last: once it is non-zero (a signal handler sets
//! it) the driver, having finished the step and the writes under way, writes a checkpoint and
//! returns [`RunError::Interrupted`]. [`resume_case`] continues from `DIR/checkpoint.ibck`: the
//! diagnostics table is rewritten with the rows the checkpoint holds, each `.pvd` index keeps
//! its entries up to the checkpoint's time, and the time loop goes on from the checkpoint's
//! step, so the outputs and the final state are those of an uninterrupted run, bit for bit.

use crate::blowup::{Instability, Watch};
use crate::build::{BuildError, build};
use crate::case::Case;
use crate::checkpoint::{CHECKPOINT_FILE, Checkpoint, CheckpointError};
use crate::diagnostics;
use crate::output::{
    CellDataRef, DiagnosticsCsv, PvdCollection, write_atomic, write_image_data, write_poly_data,
};
use crate::plan::Plan;
use crate::simulation::{Simulation, StepError};
use ib_grid::{CellField, Grid};
use ib_structure::Topology;
use std::num::NonZeroUsize;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;
use thiserror::Error;

mod restart;

use restart::{capture, restore, write_checkpoint};

/// Options of a run that are not part of the case.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// Output directory (created if missing).
    pub out_dir: PathBuf,
    /// Write `DIR/checkpoint.ibck` after every `N`-th step and after the last one. On
    /// [`resume_case`], `None` keeps the interval of the run that wrote the checkpoint.
    pub checkpoint_every: Option<NonZeroUsize>,
    /// Stop between steps once this is non-zero (a signal handler stores the signal number):
    /// write a checkpoint and return [`RunError::Interrupted`] with the value.
    pub stop: Option<Arc<AtomicUsize>>,
}

impl RunOptions {
    /// Outputs in `out_dir`, no periodic checkpoints, no stop flag.
    pub fn new(out_dir: impl Into<PathBuf>) -> Self {
        Self {
            out_dir: out_dir.into(),
            checkpoint_every: None,
            stop: None,
        }
    }

    /// The stop request, if one is pending.
    fn stop_requested(&self) -> Option<usize> {
        let v = self.stop.as_ref()?.load(Ordering::SeqCst);
        (v != 0).then_some(v)
    }
}

/// Hooks for progress reporting; every method has an empty default.
pub trait Observer {
    /// Called once the plan is made, before the first step.
    fn started(&mut self, _plan: &Plan) {}
    /// Called after each step.
    fn stepped(&mut self, _step: usize, _t: f64) {}
}

/// An observer that does nothing.
pub struct Silent;
impl Observer for Silent {}

/// What a finished run reports.
#[derive(Clone, Debug)]
pub struct RunSummary {
    /// Steps taken (in all, counting those before a restart).
    pub steps: usize,
    /// The step the run started from (0, or the checkpoint's step on a resume).
    pub first_step: usize,
    /// Final time.
    pub t: f64,
    /// Wall time of the time loop, seconds.
    pub wall_s: f64,
    /// Output directory.
    pub out_dir: PathBuf,
    /// The last diagnostics row, by column name.
    pub last: Vec<(String, f64)>,
}

/// Why a run stopped.
#[derive(Debug, Error)]
pub enum RunError {
    /// The case could not be built.
    #[error(transparent)]
    Build(#[from] BuildError),
    /// A step failed.
    #[error(
        "step {step} (t = {t:.6e}) failed: {source}; the last good output is from step {last_output}"
    )]
    Step {
        /// The failing step (1-based count of the step being taken).
        step: usize,
        /// Time before the step.
        t: f64,
        /// The error.
        source: StepError,
        /// Step of the last output written.
        last_output: usize,
    },
    /// The run became unstable (see [`crate::blowup`]): the outputs up to the last good one
    /// stay, and the checkpoint holds the state of the last good output (or a later periodic
    /// checkpoint).
    #[error("{instability}; the last good output is from step {last_output}, its state is in {}", checkpoint.display())]
    Unstable {
        /// What was seen, the likely cause, the measured values and the suggested dt.
        instability: Box<Instability>,
        /// Step of the last output written.
        last_output: usize,
        /// The checkpoint of the last good state.
        checkpoint: PathBuf,
    },
    /// Writing output failed.
    #[error("writing {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// A checkpoint could not be read or does not fit the case.
    #[error("checkpoint {path}: {source}")]
    Checkpoint {
        /// The checkpoint file.
        path: PathBuf,
        /// Why.
        source: CheckpointError,
    },
    /// The run was asked to stop ([`RunOptions::stop`]) and left a checkpoint.
    #[error(
        "interrupted (signal {signal}) after step {step} (t = {t:.6e}): checkpoint written to {checkpoint}"
    )]
    Interrupted {
        /// The value of the stop flag (the signal number).
        signal: usize,
        /// The last step completed.
        step: usize,
        /// Its time.
        t: f64,
        /// The checkpoint file.
        checkpoint: PathBuf,
    },
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> RunError + '_ {
    move |source| RunError::Io {
        path: path.to_path_buf(),
        source,
    }
}

fn checkpoint_err(path: &Path) -> impl FnOnce(CheckpointError) -> RunError + '_ {
    move |source| RunError::Checkpoint {
        path: path.to_path_buf(),
        source,
    }
}

/// Runs a checked case to its end, writing outputs into `opts.out_dir`.
pub fn run_case(
    case: &Case,
    opts: &RunOptions,
    obs: &mut dyn Observer,
) -> Result<RunSummary, RunError> {
    match case.dimension() {
        2 => run_built(build::<2>(case)?, opts, obs),
        3 => run_built(build::<3>(case)?, opts, obs),
        d => unreachable!("dimension {d} is refused when the case is loaded"),
    }
}

/// Continues the run of `case` in `opts.out_dir` from its checkpoint `DIR/checkpoint.ibck`
/// to the end of the case.
///
/// # Errors
/// [`RunError::Checkpoint`] if the checkpoint is missing, damaged, of another format version,
/// or of another case (or dimension); then nothing in the directory is changed. Otherwise as
/// [`run_case`].
pub fn resume_case(
    case: &Case,
    opts: &RunOptions,
    obs: &mut dyn Observer,
) -> Result<RunSummary, RunError> {
    let path = opts.out_dir.join(CHECKPOINT_FILE);
    let checkpoint = Checkpoint::read(&path).map_err(checkpoint_err(&path))?;
    // Refuse a checkpoint of another case before the (possibly long) build.
    checkpoint
        .check_identity(case.dimension(), crate::checkpoint::case_hash(case))
        .map_err(checkpoint_err(&path))?;
    match case.dimension() {
        2 => drive(build::<2>(case)?, opts, obs, |_| {}, Some(checkpoint)),
        3 => drive(build::<3>(case)?, opts, obs, |_| {}, Some(checkpoint)),
        d => unreachable!("dimension {d} is refused when the case is loaded"),
    }
}

/// Runs a built simulation to the end of its plan.
pub fn run_built<const D: usize>(
    sim: Simulation<D>,
    opts: &RunOptions,
    obs: &mut dyn Observer,
) -> Result<RunSummary, RunError> {
    run_built_with(sim, opts, obs, |_| {})
}

/// [`run_built`], calling `each` with the simulation after every step (before that step's
/// output is written): for measurements a validation takes during the run.
pub fn run_built_with<const D: usize>(
    sim: Simulation<D>,
    opts: &RunOptions,
    obs: &mut dyn Observer,
    each: impl FnMut(&Simulation<D>),
) -> Result<RunSummary, RunError> {
    drive(sim, opts, obs, each, None)
}

/// [`run_built_with`] for a simulation freshly built from the case of the checkpoint in
/// `opts.out_dir`: restores the checkpoint into `sim` and continues (see [`resume_case`]).
///
/// # Errors
/// As [`resume_case`].
pub fn resume_built_with<const D: usize>(
    sim: Simulation<D>,
    opts: &RunOptions,
    obs: &mut dyn Observer,
    each: impl FnMut(&Simulation<D>),
) -> Result<RunSummary, RunError> {
    let path = opts.out_dir.join(CHECKPOINT_FILE);
    let checkpoint = Checkpoint::read(&path).map_err(checkpoint_err(&path))?;
    drive(sim, opts, obs, each, Some(checkpoint))
}

/// The time loop, from step 0 or from `resume`.
fn drive<const D: usize>(
    mut sim: Simulation<D>,
    opts: &RunOptions,
    obs: &mut dyn Observer,
    mut each: impl FnMut(&Simulation<D>),
    resume: Option<Checkpoint>,
) -> Result<RunSummary, RunError> {
    let dir = &opts.out_dir;
    std::fs::create_dir_all(dir).map_err(io_err(dir))?;
    let ckpt_path = dir.join(CHECKPOINT_FILE);
    let plan = sim.plan().clone();
    let resume_from = resume.is_some();
    let (mut out, every) = match resume {
        None => {
            // A fresh run overwrites the outputs, so an older checkpoint no longer fits them.
            match std::fs::remove_file(&ckpt_path) {
                Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
                    return Err(io_err(&ckpt_path)(e));
                }
                _ => {}
            }
            let mut out = Outputs::new(&sim, dir, plan.vtk);
            out.write(&sim, true)?;
            (out, opts.checkpoint_every)
        }
        Some(c) => {
            let restored = restore(&mut sim, &c).map_err(checkpoint_err(&ckpt_path))?;
            let out = Outputs::resume(&sim, dir, plan.vtk, &restored.rows)?;
            (out, opts.checkpoint_every.or(restored.every))
        }
    };
    tracing::info!("{plan}");
    obs.started(&plan);
    let plan_path = dir.join("plan.txt");
    write_atomic(&plan_path, format!("{plan}\n").as_bytes()).map_err(io_err(&plan_path))?;
    let first_step = sim.step_index();
    // The checkpoint on disk is of this step when resuming.
    let mut checkpointed = resume_from.then_some(first_step);
    let vtk_due = |k: usize| k % plan.vtk_interval == 0 || k == plan.steps;
    let row_due = |k: usize| k % plan.output_interval == 0 || vtk_due(k);
    let mut watch = Watch::new(&sim);
    // The state of the last good output, written as the checkpoint if the run blows up.
    let mut last_good = (out.last_step, capture(&sim, &out.csv, every));
    let start = Instant::now();
    loop {
        // Checked after the last step too: a stop request always leaves a checkpoint.
        if let Some(signal) = opts.stop_requested() {
            let step = sim.step_index();
            if checkpointed != Some(step) {
                write_checkpoint(&sim, &out.csv, every, &ckpt_path)?;
            }
            return Err(RunError::Interrupted {
                signal,
                step,
                t: sim.time(),
                checkpoint: ckpt_path,
            });
        }
        if sim.step_index() >= plan.steps {
            break;
        }
        let t = sim.time();
        let next = sim.step_index() + 1;
        sim.set_output_step(row_due(next));
        if let Err(source) = sim.step() {
            let step = sim.step_index() + 1;
            return Err(match watch.diagnose_error(step, t + sim.dt(), &source) {
                Some(i) => unstable(i, &out, &last_good, checkpointed, &ckpt_path)?,
                None => RunError::Step {
                    step,
                    t,
                    source,
                    last_output: out.last_step,
                },
            });
        }
        if let Some(i) = watch.observe(&sim) {
            return Err(unstable(i, &out, &last_good, checkpointed, &ckpt_path)?);
        }
        obs.stepped(sim.step_index(), sim.time());
        each(&sim);
        let k = sim.step_index();
        if row_due(k) {
            out.write(&sim, vtk_due(k))?;
            last_good = (k, capture(&sim, &out.csv, every));
        }
        if every.is_some_and(|n| k % n.get() == 0 || k == plan.steps) {
            write_checkpoint(&sim, &out.csv, every, &ckpt_path)?;
            checkpointed = Some(k);
        }
    }
    let wall_s = start.elapsed().as_secs_f64();
    let last = diagnostics::columns(&sim)
        .into_iter()
        .zip(diagnostics::row(&sim))
        .collect();
    Ok(RunSummary {
        steps: sim.step_index(),
        first_step,
        t: sim.time(),
        wall_s,
        out_dir: dir.clone(),
        last,
    })
}

/// The error of an unstable run, after writing the checkpoint of the last good output
/// `last_good` (unless the one on disk, of step `checkpointed`, is as recent).
fn unstable(
    instability: Instability,
    out: &Outputs,
    last_good: &(usize, Checkpoint),
    checkpointed: Option<usize>,
    ckpt_path: &Path,
) -> Result<RunError, RunError> {
    tracing::error!("{instability}");
    if checkpointed.is_none_or(|k| k < last_good.0) {
        last_good.1.write(ckpt_path).map_err(io_err(ckpt_path))?;
    }
    Ok(RunError::Unstable {
        instability: Box::new(instability),
        last_output: out.last_step,
        checkpoint: ckpt_path.to_path_buf(),
    })
}

/// The writers of one run.
struct Outputs {
    dir: PathBuf,
    csv: DiagnosticsCsv,
    pvd: PvdCollection,
    vtk: bool,
    last_step: usize,
}

impl Outputs {
    fn new<const D: usize>(sim: &Simulation<D>, dir: &Path, vtk: bool) -> Self {
        Self {
            dir: dir.to_path_buf(),
            csv: DiagnosticsCsv::new(dir.join("diagnostics.csv"), diagnostics::columns(sim)),
            pvd: PvdCollection::new(dir),
            vtk,
            last_step: 0,
        }
    }

    /// Writes a diagnostics row, and the VTK files if `vtk_now` (and VTK is on).
    fn write<const D: usize>(
        &mut self,
        sim: &Simulation<D>,
        vtk_now: bool,
    ) -> Result<(), RunError> {
        let _s = tracing::debug_span!("output", step = sim.step_index()).entered();
        let step = sim.step_index();
        let t = sim.time();
        if self.vtk && vtk_now {
            let name = format!("fluid_{step:06}.vti");
            let path = self.dir.join(&name);
            let grid = sim.grid();
            let vel = cell_velocity(grid, &sim.fluid().u);
            let vort = ib_grid::ops::vorticity(grid, &sim.fluid().u);
            let mut fields: Vec<(&str, CellDataRef<'_, D>)> = vec![
                ("pressure", CellDataRef::Scalar(sim.fluid().p.as_slice())),
                (
                    "velocity",
                    CellDataRef::Vector(std::array::from_fn(|d| vel[d].as_slice())),
                ),
            ];
            if D == 2 {
                fields.push(("vorticity", CellDataRef::Scalar(vort[0].as_slice())));
            } else {
                fields.push((
                    "vorticity",
                    CellDataRef::Vector(std::array::from_fn(|d| vort[d].as_slice())),
                ));
            }
            write_image_data(&path, grid, &fields).map_err(io_err(&path))?;
            self.pvd.add("fluid", t, name).map_err(io_err(&path))?;
            for b in sim.bodies() {
                let sname = b.structure.name();
                let name = format!("{sname}_{step:06}.vtp");
                let path = self.dir.join(&name);
                let (lines, triangles) = match b.structure.topology() {
                    Topology::Surface { triangles, .. } => (Vec::new(), triangles.as_slice()),
                    _ => (b.structure.edges(), &[][..]),
                };
                write_poly_data(&path, &b.x, &lines, triangles, &[]).map_err(io_err(&path))?;
                self.pvd.add(sname, t, name).map_err(io_err(&path))?;
            }
            if !sim.tracers().is_empty() {
                let name = format!("tracers_{step:06}.vtp");
                let path = self.dir.join(&name);
                write_poly_data(&path, sim.tracers(), &[], &[], &[]).map_err(io_err(&path))?;
                self.pvd.add("tracers", t, name).map_err(io_err(&path))?;
            }
        }
        self.csv.push_row(&diagnostics::row(sim));
        let csv_path = self.dir.join("diagnostics.csv");
        self.csv.flush().map_err(io_err(&csv_path))?;
        self.last_step = step;
        Ok(())
    }
}

/// Face velocity averaged to cell centres, one cell field per component.
fn cell_velocity<const D: usize>(grid: &Grid<D>, u: &ib_grid::FaceVector<D>) -> Vec<CellField<D>> {
    (0..D)
        .map(|d| {
            let mut c = CellField::zeros(grid);
            ib_grid::ops::face_to_cell(grid, u.component(d), &mut c);
            c
        })
        .collect()
}
