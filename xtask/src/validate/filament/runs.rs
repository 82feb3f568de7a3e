//! One filament run: the case variant, and what is recorded while it runs (the tip
//! trajectory, the largest strain, a snapshot at a flapping phase).

use crate::validate::util::{polyline_length, positive};
use anyhow::Context;
use ib::grid::ops::vorticity;
use ib::run::case::{Case, ForceSpec, MassAmount, MassMethod, ShapeSpec, TetherMotion};
use ib::run::{RunOptions, Silent, Simulation, build, run_built_with};
use std::path::Path;
use std::time::Instant;

/// How the filament's mass enters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MassModel {
    /// Massless: no excess mass at all.
    None,
    /// Penalty ghost points (the shipped case's method).
    Penalty,
    /// Spread onto the grid as density (variable-density multigrid).
    Spread,
}

/// Period of the anchor shake (about the flapping period of the shipped filament).
pub const SHAKE_PERIOD: f64 = 0.022;
/// Number of periods the anchor shakes.
pub const SHAKE_CYCLES: f64 = 3.0;

/// A variant of the shipped case.
#[derive(Clone, Debug)]
pub struct Variant {
    /// Label for outputs and metrics.
    pub label: String,
    /// Mass model.
    pub mass: MassModel,
    /// Multiplies the case's filament mass.
    pub mass_factor: f64,
    /// Lateral offset of the tip from the anchor at the start (the filament starts straight).
    pub tip_offset: f64,
    /// A finite perturbation: the anchor's tether target shakes sideways with this amplitude
    /// at [`SHAKE_PERIOD`] for [`SHAKE_CYCLES`] periods, then stays put.
    pub shake: Option<f64>,
    /// Grid cells.
    pub cells: [usize; 2],
    /// Final time.
    pub end_time: f64,
    /// Snapshots are taken at tip up-crossings of the anchor line after this time.
    pub snapshot_from: f64,
    /// Write the run's ParaView series into this subdirectory of the validation output.
    pub paraview: bool,
}

/// The filament at a flapping phase and the flow around it.
#[derive(Clone, Debug)]
pub struct Snapshot {
    /// Time of the snapshot.
    pub t: f64,
    /// Cells along x and y.
    pub cells: [usize; 2],
    /// Vorticity at cell centres, x fastest.
    pub vorticity: Vec<f64>,
    /// Marker positions.
    pub markers: Vec<[f64; 2]>,
    /// Filament points.
    pub filament: Vec<[f64; 2]>,
}

/// What a run recorded.
#[derive(Clone, Debug)]
pub struct Record {
    /// The variant.
    pub variant: Variant,
    /// Times after each step.
    pub t: Vec<f64>,
    /// Tip position minus the anchor's initial position, along x.
    pub tip_x: Vec<f64>,
    /// Anchor minus tip along y (the filament's streamwise extent).
    pub drop_y: Vec<f64>,
    /// Largest relative change of the filament's length during the run.
    pub max_strain: f64,
    /// Largest `|u|` on the grid during the run.
    pub max_velocity: f64,
    /// Wall seconds.
    pub wall_s: f64,
    /// Time step.
    pub dt: f64,
    /// Fluid solver name.
    pub solver: &'static str,
    /// Markers dropped at the outflow by the end.
    pub markers_dropped: usize,
    /// The last snapshot taken.
    pub snapshot: Option<Snapshot>,
}

/// The shipped case turned into `v`.
pub fn variant_case(base: &Case, v: &Variant) -> anyhow::Result<Case> {
    let mut c = base.clone();
    c.name = format!("{}_{}", base.name, v.label);
    c.grid.cells = v.cells.to_vec();
    c.time.end_time = positive(v.end_time);
    c.output.vtk = v.paraview;
    let s = c
        .structures
        .first_mut()
        .context("the filament case has one structure")?;
    let ShapeSpec::Segment { start, end, .. } = &mut s.shape else {
        anyhow::bail!("the filament must be a Segment");
    };
    let length = ((end[0] - start[0]).powi(2) + (end[1] - start[1]).powi(2)).sqrt();
    anyhow::ensure!(
        v.tip_offset.abs() < length,
        "tip offset {} >= L",
        v.tip_offset
    );
    *end = vec![
        start[0] + v.tip_offset,
        start[1] - (length * length - v.tip_offset * v.tip_offset).sqrt(),
    ];
    if let Some(a) = v.shake {
        let tether = s
            .forces
            .iter_mut()
            .find_map(|f| match f {
                ForceSpec::Tethers { points, motion, .. } if points.contains(&0) => Some(motion),
                _ => None,
            })
            .context("the filament's anchor (point 0) is tethered")?;
        *tether = TetherMotion::Shake {
            amplitude: vec![a, 0.0],
            period: positive(SHAKE_PERIOD),
            cycles: positive(SHAKE_CYCLES),
        };
    }
    match v.mass {
        MassModel::None => s.mass = None,
        MassModel::Penalty | MassModel::Spread => {
            let m = s.mass.as_mut().context("the shipped filament has mass")?;
            m.amount = match m.amount {
                MassAmount::Total(t) => MassAmount::Total(finite(t.get() * v.mass_factor)),
                MassAmount::PerPoint(p) => MassAmount::PerPoint(finite(p.get() * v.mass_factor)),
            };
            if v.mass == MassModel::Spread {
                m.method = MassMethod::Spread;
            } else {
                anyhow::ensure!(
                    matches!(m.method, MassMethod::Penalty { .. }),
                    "the shipped filament uses penalty mass"
                );
            }
        }
    }
    Ok(c)
}

fn finite(v: f64) -> ib::run::case::Finite {
    ib::run::case::Finite::new(v).expect("scaled masses are finite")
}

fn snapshot(sim: &Simulation<2>) -> Snapshot {
    let g = sim.grid();
    let [nx, ny] = g.n();
    let w = vorticity(g, &sim.fluid().u);
    let c = w[0].as_slice();
    // The field is C order (y contiguous); the picture wants x fastest.
    let mut v = vec![0.0; nx * ny];
    for i in 0..nx {
        for j in 0..ny {
            v[j * nx + i] = c[i * ny + j];
        }
    }
    Snapshot {
        t: sim.time(),
        cells: [nx, ny],
        vorticity: v,
        markers: sim.tracers().to_vec(),
        filament: sim.bodies()[0].x.clone(),
    }
}

/// Runs `v`; ParaView files (if asked for) go to `out/LABEL`.
pub fn run(base: &Case, v: &Variant, out: &Path) -> anyhow::Result<Record> {
    let case = variant_case(base, v)?;
    let sim = build::<2>(&case)?;
    let solver = sim.solver().name();
    let anchor = sim.bodies()[0].x[0];
    let rest = polyline_length(&sim.bodies()[0].x);
    let mut rec = Record {
        variant: v.clone(),
        t: Vec::with_capacity(case.steps()),
        tip_x: Vec::with_capacity(case.steps()),
        drop_y: Vec::with_capacity(case.steps()),
        max_strain: 0.0,
        max_velocity: 0.0,
        wall_s: 0.0,
        dt: case.time.dt.get(),
        solver,
        markers_dropped: 0,
        snapshot: None,
    };
    let start = Instant::now();
    let opts = RunOptions::new(out.join(&v.label));
    let mut dropped = 0;
    run_built_with(sim, &opts, &mut Silent, |sim| {
        let x = &sim.bodies()[0].x;
        let tip = x[x.len() - 1];
        let previous = rec.tip_x.last().copied();
        let dx = tip[0] - anchor[0];
        rec.t.push(sim.time());
        rec.tip_x.push(dx);
        rec.drop_y.push(anchor[1] - tip[1]);
        rec.max_strain = rec.max_strain.max((polyline_length(x) / rest - 1.0).abs());
        rec.max_velocity = rec.max_velocity.max(sim.fluid().u.max_abs());
        dropped = sim.tracers_dropped();
        if sim.time() >= v.snapshot_from && previous.is_some_and(|p| p < 0.0 && dx >= 0.0) {
            rec.snapshot = Some(snapshot(sim));
        }
    })
    .with_context(|| format!("filament run `{}`", v.label))?;
    rec.wall_s = start.elapsed().as_secs_f64();
    rec.markers_dropped = dropped;
    Ok(rec)
}
