//! One heart run: the case variant, and what is recorded while it runs (volumes, pressures,
//! valve flows every sample, forward and backward valve volumes every step, tracer tails and
//! streakline snapshots).

use crate::validate::util::positive;
use anyhow::Context;
use ib::run::case::{Case, NonNegative, TracerSpec};
use ib::run::{RunOptions, Silent, Simulation, build, run_built_with};
use ib::structure::builders::heart::{Landmarks, left_heart};
use std::collections::VecDeque;
use std::path::Path;
use std::time::Instant;

/// Tracer bursts: markers per burst and time between bursts, s.
const BURST_POINTS: usize = 24;
const BURST_EVERY: f64 = 0.02;
/// Tails: positions kept every `TAIL_EVERY` s, the last `TAIL_LEN` of them.
const TAIL_EVERY: f64 = 0.004;
const TAIL_LEN: usize = 8;

/// A variant of the shipped case.
#[derive(Clone, Debug)]
pub struct Variant {
    /// Label for outputs.
    pub label: String,
    /// Cells per axis.
    pub cells: usize,
    /// Final time, s.
    pub end_time: f64,
    /// Seconds between recorded samples.
    pub sample_every: f64,
    /// Streakline snapshots are taken at these times (the last sample at or after each).
    pub snapshots: Vec<(String, f64)>,
    /// Seconds between ParaView outputs (`None`: no VTK files).
    pub paraview_every: Option<f64>,
}

/// The flow on the cutaway plane at one moment.
#[derive(Clone, Debug)]
pub struct Snapshot {
    /// Label (`filling`, `ejection`).
    pub label: String,
    /// Time, s.
    pub t: f64,
    /// Heart points near the plane, as (x, z).
    pub section: Vec<[f64; 2]>,
    /// Tails of the markers near the plane, oldest first, as (x, z).
    pub tails: Vec<Vec<[f64; 2]>>,
}

/// What a run recorded.
#[derive(Clone, Debug, Default)]
pub struct Record {
    /// Sample times, s.
    pub t: Vec<f64>,
    /// Ventricular and atrial cavity volumes, mL.
    pub v_lv: Vec<f64>,
    /// Atrial cavity volume, mL.
    pub v_la: Vec<f64>,
    /// Gauge pressures, dyn/cm^2: ventricle, atrium, aorta.
    pub p_lv: Vec<f64>,
    /// Atrial pressure.
    pub p_la: Vec<f64>,
    /// Aortic pressure.
    pub p_aorta: Vec<f64>,
    /// Windkessel pressure `P_c`.
    pub pc_aorta: Vec<f64>,
    /// Valve flows (forward positive), mL/s.
    pub q_mitral: Vec<f64>,
    /// Aortic valve flow.
    pub q_aortic: Vec<f64>,
    /// Volumes through the valves since t = 0 (integrated every step), mL.
    pub vq_mitral: Vec<f64>,
    /// Volume through the aortic valve.
    pub vq_aortic: Vec<f64>,
    /// Volume the uniform external sink added inside the ventricle since t = 0, mL.
    pub vs_lv: Vec<f64>,
    /// Geometric orifices of the valves ([`ib::run::loads::Meter::orifice_area`]), cm^2;
    /// empty if not recorded (a report of a run written before the columns existed).
    pub goa_mitral: Vec<f64>,
    /// Geometric orifice of the aortic valve.
    pub goa_aortic: Vec<f64>,
    /// Per beat: forward and backward volumes through the mitral valve, mL.
    pub mitral_beats: Vec<[f64; 2]>,
    /// Per beat: forward and backward volumes through the aortic valve, mL.
    pub aortic_beats: Vec<[f64; 2]>,
    /// Largest `|u|` on the grid, cm/s.
    pub max_velocity: f64,
    /// Largest flux-averaged velocity through the mitral ring, cm/s.
    pub max_mitral_velocity: f64,
    /// Streakline snapshots.
    pub snapshots: Vec<Snapshot>,
    /// Wall seconds of the time loop.
    pub wall_s: f64,
    /// Steps taken.
    pub steps: usize,
    /// Time step, s.
    pub dt: f64,
    /// Lagrangian points.
    pub points: usize,
    /// The heart's landmarks (ring centres, gauges).
    pub landmarks: Option<Landmarks>,
}

/// The shipped case turned into `v`, with tracer bursts released across the mitral ring.
pub fn variant_case(base: &Case, v: &Variant, m: &Landmarks) -> anyhow::Result<Case> {
    let mut c = base.clone();
    c.name = format!("{}_{}", base.name, v.label);
    c.grid.cells = vec![v.cells; 3];
    let dt = c.time.dt.get();
    let steps = (v.end_time / dt).round();
    c.time.end_time = positive(steps * dt);
    c.output.interval = ((v.sample_every / dt).round() as usize).max(1);
    c.output.vtk = v.paraview_every.is_some();
    c.output.vtk_interval = v.paraview_every.map(|p| ((p / dt).round() as usize).max(1));
    let spec = c
        .heart
        .as_mut()
        .context("the heart case has a `heart` section")?;
    // The case's spacing default is h/2 of the case's own grid: keep h/2 of the variant's.
    spec.spacing = None;
    let ring = &m.mitral_ring;
    let (r, z) = (0.9 * ring.radius, ring.center[2] + 0.6);
    c.tracers.push(TracerSpec::Bursts {
        start: vec![ring.center[0] - r, ring.center[1], z],
        end: vec![ring.center[0] + r, ring.center[1], z],
        points: BURST_POINTS,
        first: NonNegative::new(0.0).expect("0 is non-negative"),
        every: positive(BURST_EVERY),
    });
    Ok(c)
}

/// The landmarks of a case's heart.
pub fn landmarks(case: &Case) -> anyhow::Result<Landmarks> {
    let spec = case.heart.as_ref().context("the case has no heart")?;
    let heart = left_heart(&ib::run::heart::params(spec, case))?;
    Ok(heart.landmarks)
}

/// Runs `v` of `base` for beats of `period` s; ParaView files (if asked for) go to
/// `out/LABEL`.
pub fn run(base: &Case, v: &Variant, period: f64, out: &Path) -> anyhow::Result<Record> {
    let mut probe = base.clone();
    probe.grid.cells = vec![v.cells; 3];
    if let Some(h) = probe.heart.as_mut() {
        h.spacing = None;
    }
    let m = landmarks(&probe)?;
    let case = variant_case(base, v, &m)?;
    let sim = build::<3>(&case)?;
    let dt = case.time.dt.get();
    let every = case.output.interval;
    let tail_every = ((TAIL_EVERY / dt).round() as usize).max(1);
    let index = |name: &str| -> anyhow::Result<usize> {
        sim.meters()
            .iter()
            .position(|x| x.name == name)
            .with_context(|| format!("no meter `{name}`"))
    };
    let (mi, ai) = (index("mitral")?, index("aortic")?);
    let gauge = |name: &str| sim.gauges().iter().position(|g| g.name == name);
    let (gl, ga, go) = (
        gauge("lv").context("gauge lv")?,
        gauge("la").context("gauge la")?,
        gauge("aorta").context("gauge aorta")?,
    );
    let sink = sim
        .sources()
        .iter()
        .position(|s| s.name == "aorta")
        .context("sink aorta")?;
    let mitral_area = std::f64::consts::PI * m.mitral_ring.radius.powi(2);
    let mut rec = Record {
        dt,
        points: sim.bodies().iter().map(|b| b.x.len()).sum(),
        ..Record::default()
    };
    let mut tails: VecDeque<Vec<[f64; 3]>> = VecDeque::with_capacity(TAIL_LEN + 1);
    let mut next_snapshot = 0;
    let y0 = m.mitral_ring.center[1];
    let slab = 0.75 * case.h();
    let start = Instant::now();
    let opts = RunOptions::new(out.join(&v.label));
    let sample = |sim: &Simulation<3>, rec: &mut Record| {
        let p = sim.gauge_pressures();
        rec.t.push(sim.time());
        rec.v_lv.push(sim.cavity_volume(0));
        rec.v_la.push(sim.cavity_volume(1));
        rec.p_lv.push(p[gl]);
        rec.p_la.push(p[ga]);
        rec.p_aorta.push(p[go]);
        rec.pc_aorta.push(
            sim.sources()[sink]
                .windkessel_pressure()
                .unwrap_or(f64::NAN),
        );
        rec.q_mitral.push(sim.meter_flux(mi));
        rec.q_aortic.push(sim.meter_flux(ai));
        rec.vq_mitral.push(sim.meter_volume(mi));
        rec.vq_aortic.push(sim.meter_volume(ai));
        rec.vs_lv.push(sim.cavity_sink_volume(0));
        let goa = |k: usize| {
            sim.meters()[k]
                .orifice_area(sim.grid().h(), sim.bodies())
                .unwrap_or(f64::NAN)
        };
        rec.goa_mitral.push(goa(mi));
        rec.goa_aortic.push(goa(ai));
    };
    sample(&sim, &mut rec);
    run_built_with(sim, &opts, &mut Silent, |sim| {
        let k = sim.step_index();
        let beat = ((sim.time() - 0.5 * dt) / period).floor().max(0.0) as usize;
        while rec.mitral_beats.len() <= beat {
            rec.mitral_beats.push([0.0; 2]);
            rec.aortic_beats.push([0.0; 2]);
        }
        for (q, acc) in [
            (sim.meter_flux(mi), &mut rec.mitral_beats[beat]),
            (sim.meter_flux(ai), &mut rec.aortic_beats[beat]),
        ] {
            acc[0] += dt * q.max(0.0);
            acc[1] += dt * (-q).max(0.0);
        }
        rec.max_velocity = rec.max_velocity.max(sim.fluid().u.max_abs());
        rec.max_mitral_velocity = rec
            .max_mitral_velocity
            .max(sim.meter_flux(mi).abs() / mitral_area);
        if k % tail_every == 0 {
            tails.push_back(sim.tracers().to_vec());
            if tails.len() > TAIL_LEN {
                tails.pop_front();
            }
        }
        if k % every == 0 {
            sample(sim, &mut rec);
            if let Some((label, at)) = v.snapshots.get(next_snapshot)
                && sim.time() >= *at
            {
                rec.snapshots.push(snapshot(label, sim, &tails, y0, slab));
                next_snapshot += 1;
            }
        }
    })
    .with_context(|| format!("heart run `{}`", v.label))?;
    rec.wall_s = start.elapsed().as_secs_f64();
    rec.steps = case.steps();
    rec.landmarks = Some(m);
    Ok(rec)
}

/// The heart's points and the marker tails within `slab` of the plane `y = y0`.
fn snapshot(
    label: &str,
    sim: &Simulation<3>,
    tails: &VecDeque<Vec<[f64; 3]>>,
    y0: f64,
    slab: f64,
) -> Snapshot {
    let near = |x: &[f64; 3]| (x[1] - y0).abs() < slab;
    let section = sim
        .bodies()
        .iter()
        .flat_map(|b| b.x.iter().filter(|x| near(x)).map(|x| [x[0], x[2]]))
        .collect();
    let now = sim.tracers();
    let tails = (0..now.len())
        .filter(|&i| near(&now[i]))
        .map(|i| {
            let mut t: Vec<[f64; 2]> = tails
                .iter()
                .filter_map(|snap| snap.get(i).map(|x| [x[0], x[2]]))
                .collect();
            t.push([now[i][0], now[i][2]]);
            t
        })
        .collect();
    Snapshot {
        label: label.to_string(),
        t: sim.time(),
        section,
        tails,
    }
}
