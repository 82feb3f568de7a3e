//! The driver's side of a checkpoint: what it adds to the simulation's state (the
//! checkpoint interval and the diagnostics rows written so far), and the outputs of a
//! resumed run.

use super::{Outputs, RunError, io_err};
use crate::checkpoint::{Checkpoint, CheckpointError, Decoder, Encoder};
use crate::diagnostics;
use crate::output::DiagnosticsCsv;
use crate::simulation::Simulation;
use std::num::NonZeroUsize;
use std::path::Path;

/// The checkpoint of a run: the simulation's state, then the driver's (the checkpoint
/// interval and the diagnostics rows written so far).
pub(super) fn capture<const D: usize>(
    sim: &Simulation<D>,
    csv: &DiagnosticsCsv,
    every: Option<NonZeroUsize>,
) -> Checkpoint {
    let mut e = Encoder::default();
    sim.save_state(&mut e);
    e.u64("run.checkpoint_every", every.map_or(0, |n| n.get() as u64));
    e.u64("run.diagnostics.columns", csv.header().len() as u64);
    let rows: Vec<f64> = csv.rows().flatten().copied().collect();
    e.f64s("run.diagnostics.rows", &rows);
    Checkpoint::new(D, sim.case_hash(), e.into_bytes())
}

/// Writes the checkpoint of the run to `path`, atomically.
pub(super) fn write_checkpoint<const D: usize>(
    sim: &Simulation<D>,
    csv: &DiagnosticsCsv,
    every: Option<NonZeroUsize>,
    path: &Path,
) -> Result<(), RunError> {
    let _s = tracing::debug_span!("checkpoint", step = sim.step_index()).entered();
    capture(sim, csv, every).write(path).map_err(io_err(path))
}

/// What a checkpoint gives the driver besides the simulation's state.
pub(super) struct Restored {
    /// The checkpoint interval of the run that wrote it.
    pub(super) every: Option<NonZeroUsize>,
    /// The diagnostics rows, flattened.
    pub(super) rows: Vec<f64>,
}

/// Restores `c` into `sim` (freshly built from the checkpoint's case) and returns the
/// driver's part.
pub(super) fn restore<const D: usize>(
    sim: &mut Simulation<D>,
    c: &Checkpoint,
) -> Result<Restored, CheckpointError> {
    c.check_identity(D, sim.case_hash())?;
    let mut r = Decoder::new(c.payload());
    sim.restore_state(&mut r)?;
    let every = NonZeroUsize::new(r.u64("run.checkpoint_every")? as usize);
    let columns = diagnostics::columns(sim).len();
    let found = r.u64("run.diagnostics.columns")? as usize;
    if found != columns {
        return Err(CheckpointError::Field {
            field: "run.diagnostics.columns".into(),
            problem: format!("is {found}, this simulation's diagnostics have {columns} columns"),
        });
    }
    let rows = r.f64s("run.diagnostics.rows")?;
    if rows.len() % columns != 0 {
        return Err(CheckpointError::Field {
            field: "run.diagnostics.rows".into(),
            problem: format!(
                "holds {} values, not a whole number of rows of {columns}",
                rows.len()
            ),
        });
    }
    r.finish()?;
    Ok(Restored { every, rows })
}

impl Outputs {
    /// The writers of a run continued from a checkpoint: the diagnostics table with the
    /// checkpoint's rows (`rows`, flattened), and every `.pvd` index cut to the checkpoint's
    /// time. Rewrites those files at once.
    pub(super) fn resume<const D: usize>(
        sim: &Simulation<D>,
        dir: &Path,
        vtk: bool,
        rows: &[f64],
    ) -> Result<Self, RunError> {
        let mut out = Self::new(sim, dir, vtk);
        let columns = out.csv.header().len();
        for row in rows.chunks_exact(columns) {
            out.csv.push_row(row);
        }
        let csv_path = dir.join("diagnostics.csv");
        out.csv.flush().map_err(io_err(&csv_path))?;
        out.last_step = rows
            .chunks_exact(columns)
            .last()
            .map_or(0, |r| r[0] as usize);
        if vtk {
            let t = sim.time();
            let series = std::iter::once("fluid")
                .chain(sim.bodies().iter().map(|b| b.structure.name()))
                .chain(std::iter::once("tracers"));
            for name in series {
                let path = out.pvd.pvd_path(name);
                out.pvd.resume(name, t).map_err(io_err(&path))?;
            }
        }
        Ok(out)
    }
}
