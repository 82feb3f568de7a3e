//! `cargo xtask validate heart`: Peskin's left heart beating in a periodic box, loaded by
//! venous reservoirs and an aortic Windkessel.
//!
//! Full: three beats on the 64^3 grid of `cases/heart_left_sinus.ron`, the best build probed
//! so far (aortic cusps built open in sinuses of Valsalva; see `docs/heart_probes.md`). Measured on the ventricle's cavity volume,
//! the gauges and the valve meters (see `ib_run::heart`):
//!
//! - `ejection_fraction` of the last beat, `(EDV - ESV) / EDV`, in the physiological
//!   [0.45, 0.70];
//! - `aortic_regurgitant_fraction`, `mitral_regurgitant_fraction`: backward over forward
//!   volume through each valve, the largest over the beats after the first, < 0.10 (the
//!   valves really close);
//! - `volume_bookkeeping_error`: the largest gap over the run between the cavity's volume
//!   change and the volume through the valves plus the uniform external sink's share inside
//!   the cavity (`vs_lv`; the sink acts in every cell), relative to the last beat's stroke
//!   volume, < 2%;
//! - `pv_loop_closure`: how far the last beat's pressure–volume loop is from closing
//!   (relative to its volume and pressure ranges), < 5%; `stroke_work`, its area, > 0.
//!
//! Quick (CI, in `--all --quick`): `cases/heart_left.ron` (valves built closed) at 48^3 (h = 0.333 cm, spacing 0.167 cm) over the first
//! 0.2 s: the atrial kick and the start of the ventricular contraction. It checks that the run
//! is stable, that the valves move the right way (the kick carries blood forward through the
//! mitral ring, the closed aortic valve holds the aortic pressure) and the volume bookkeeping.
//! The ejection is not in it: the full form measures it, and does not pass yet (Status).
//!
//! Pictures: streaklines on the plane through both valve axes (markers released in bursts
//! across the mitral ring, with the tails of their last 32 ms, and the heart's points near
//! the plane), during filling and during ejection; the P–V loop, volumes, flows and pressures.
//!
//! # Status
//!
//! The full form does not pass yet. Every probe of the heart so far, with its command and its
//! numbers, and what each says, is in `docs/heart_probes.md`.

mod metrics;
mod pictures;
mod record;
pub mod report;

use super::Metric;
use super::metric::Check;
use super::util::load_case;
use anyhow::Context;
use ib::run::case::Case;
use ib::structure::TimeFunction;
use metrics::{
    MMHG, beat_range, bookkeeping_gap, complete_beats, edv_esv, loop_closure, regurgitant_fraction,
    stroke_work,
};
use record::{Record, Variant};
use std::path::Path;

/// The quick form's end: the atrial kick and the start of the ventricular contraction.
const QUICK_END: f64 = 0.2;

/// The quick form's case: valves built closed, so that the closed aortic valve's hold on the
/// aorta can be checked from the first step (cusps built open first have to close).
const QUICK_CASE: &str = "heart_left";

/// The full form's case: the best whole beat probed so far.
const FULL_CASE: &str = "heart_left_sinus";

/// Runs the validation.
pub fn run(quick: bool, out: &Path) -> anyhow::Result<Vec<Metric>> {
    let base = load_case(if quick { QUICK_CASE } else { FULL_CASE })?;
    let period = period_of(&base)?;
    let v = if quick {
        Variant {
            label: "quick".into(),
            cells: base.grid.cells[0] * 3 / 4,
            end_time: QUICK_END,
            sample_every: 0.002,
            snapshots: vec![("filling".into(), 0.1)],
            paraview_every: None,
        }
    } else {
        let last = 2.0 * period;
        Variant {
            label: "full".into(),
            cells: base.grid.cells[0],
            end_time: 3.0 * period,
            sample_every: 0.001,
            snapshots: vec![
                ("ejection".into(), last + 0.36),
                ("filling".into(), last + 0.68),
            ],
            paraview_every: Some(0.05),
        }
    };
    let rec = record::run(&base, &v, period, out)?;
    let m = rec.landmarks.as_ref().expect("the run keeps the landmarks");
    let h = (base.grid.upper[0] - base.grid.lower[0]) / v.cells as f64;
    let beats = rec.t.last().copied().unwrap_or(0.0) / period;
    let wall_per_beat = rec.wall_s / beats;
    println!(
        "   {} cells^3 (h = {h} cm), {} points, dt {:.1e} s, {} steps, {:.0} s wall: {:.0} s per beat ({:.3} s per step)",
        v.cells,
        rec.points,
        rec.dt,
        rec.steps,
        rec.wall_s,
        wall_per_beat,
        rec.wall_s / rec.steps as f64
    );
    let window = {
        let (lo, hi) = (base.grid.lower[0], base.grid.upper[0]);
        let c = m.mitral_ring.center;
        let half = 0.5 * (hi - lo) * 0.45;
        [
            [c[0] + 1.0 - half, c[2] - 1.2 * half],
            [c[0] + 1.0 + half, c[2] + 0.8 * half],
        ]
    };
    pictures::write(out, &rec, period, window)?;
    let rho = base.fluid.density.get();
    let mu = base.fluid.viscosity.get();
    let reynolds = rho * rec.max_mitral_velocity * 2.0 * m.mitral_ring.radius / mu;
    let mut out_metrics = vec![
        Metric::new(
            "max_velocity",
            rec.max_velocity,
            Check::AbsAtMost(1000.0),
            format!(
                "cm/s, largest |u| on the grid (stable run; CFL {:.3})",
                rec.max_velocity * rec.dt / h
            ),
        ),
        Metric::new(
            "reynolds_number",
            reynolds,
            Check::Report,
            format!(
                "rho U D / mu, U = {:.1} cm/s the peak mean velocity through the mitral ring, D = {:.1} cm",
                rec.max_mitral_velocity,
                2.0 * m.mitral_ring.radius
            ),
        ),
        Metric::new(
            "wall_s_per_beat",
            wall_per_beat,
            Check::Report,
            format!(
                "s of wall time per {period:.4} s beat ({} steps per beat; goal 1800 s on 64^3)",
                (period / rec.dt).round()
            ),
        ),
    ];
    out_metrics.extend(if quick {
        quick_metrics(&rec)
    } else {
        beat_metrics(&rec, period, 3)?
    });
    Ok(out_metrics)
}

/// The beat period of a heart case: that of its ventricle's activation.
fn period_of(case: &Case) -> anyhow::Result<f64> {
    let spec = case
        .heart
        .as_ref()
        .context("the case has no `heart` section")?;
    match spec.params.ventricle_activation {
        TimeFunction::Activation { period, .. } => Ok(period),
        _ => anyhow::bail!("the heart's ventricle activation is not periodic: no beats to measure"),
    }
}

/// The value of `x` at the last sample at or before `t`.
fn at(rec: &Record, x: &[f64], t: f64) -> f64 {
    let i = rec.t.iter().rposition(|&s| s <= t + 1e-12).unwrap_or(0);
    x[i]
}

fn quick_metrics(rec: &Record) -> Vec<Metric> {
    let systole = 0.16;
    let end = rec.t.last().copied().unwrap_or(0.0);
    let kick = at(rec, &rec.vq_mitral, systole);
    let aortic = at(rec, &rec.vq_aortic, end);
    let edv = rec.v_lv[0];
    vec![
        Metric::new(
            "mitral_volume_atrial_kick",
            kick,
            Check::AtLeast(1.0),
            format!(
                "mL through the mitral ring (forward > 0) over t = 0..{systole} s, the atrial contraction"
            ),
        ),
        Metric::new(
            "aortic_volume_diastole",
            aortic,
            Check::AtLeast(-1.0),
            format!(
                "mL through the aortic ring (forward > 0) over t = 0..{end:.2} s: the closed valve holds the aortic pressure"
            ),
        ),
        Metric::new(
            "volume_bookkeeping_error",
            bookkeeping_gap(rec) / edv,
            Check::AbsAtMost(0.01),
            format!(
                "largest |dV_lv - (V_mitral - V_aortic + V_sink)| (V_sink: the uniform external sink inside the cavity) relative to the cavity's {edv:.1} mL (1% of it is 2% of a stroke at EF 0.5)"
            ),
        ),
    ]
}

/// The valves' geometric orifices over the samples `r` (smallest..largest, cm^2), or nothing
/// if the record has none.
fn orifice_range(rec: &Record, r: std::ops::Range<usize>) -> String {
    let range = |v: &[f64]| {
        let v = v.get(r.clone()).unwrap_or(&[]);
        let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (lo <= hi).then(|| format!("{lo:.2}..{hi:.2}"))
    };
    match (range(&rec.goa_mitral), range(&rec.goa_aortic)) {
        (Some(m), Some(a)) => format!("; geometric orifice mitral {m}, aortic {a} cm^2"),
        _ => String::new(),
    }
}

/// Prints every complete beat of `rec` and returns the full form's measures of its last beat
/// (regurgitation: the worst beat after the first); `min_beats` complete beats (at least two)
/// are required.
fn beat_metrics(rec: &Record, period: f64, min_beats: usize) -> anyhow::Result<Vec<Metric>> {
    let beats = complete_beats(rec, period);
    for k in 0..beats {
        let (a, b) = edv_esv(rec, period, k);
        let r = beat_range(rec, period, k);
        let pmax = rec.p_lv[r.clone()]
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        let pa = &rec.p_aorta[r.clone()];
        println!(
            "   beat {}: EDV {a:.1} mL, ESV {b:.1} mL, EF {:.3}; mitral forward {:.1} / backward {:.1} mL, aortic forward {:.1} / backward {:.1} mL; peak LV {:.0} mmHg, aorta {:.0}..{:.0} mmHg{}",
            k + 1,
            (a - b) / a,
            rec.mitral_beats[k][0],
            rec.mitral_beats[k][1],
            rec.aortic_beats[k][0],
            rec.aortic_beats[k][1],
            pmax / MMHG,
            pa.iter().copied().fold(f64::INFINITY, f64::min) / MMHG,
            pa.iter().copied().fold(f64::NEG_INFINITY, f64::max) / MMHG,
            orifice_range(rec, r),
        );
    }
    anyhow::ensure!(
        beats >= min_beats.max(2),
        "the run covers {beats} complete beats of {period:.4} s, not {}",
        min_beats.max(2)
    );
    let last = beats - 1;
    let (edv, esv) = edv_esv(rec, period, last);
    let sv = edv - esv;
    let worst = |beats_of: &[[f64; 2]]| {
        beats_of[1..beats]
            .iter()
            .map(|&b| regurgitant_fraction(b))
            .fold(0.0, f64::max)
    };
    let work = stroke_work(rec, period, last);
    Ok(vec![
        Metric::new(
            "ejection_fraction",
            sv / edv,
            Check::Between(0.45, 0.70),
            format!("last beat: EDV {edv:.1} mL, ESV {esv:.1} mL, stroke volume {sv:.1} mL"),
        ),
        Metric::new(
            "aortic_forward_volume",
            rec.aortic_beats[last][0],
            Check::Report,
            "mL forward through the aortic ring in the last beat",
        ),
        Metric::new(
            "aortic_regurgitant_fraction",
            worst(&rec.aortic_beats),
            Check::AbsAtMost(0.10),
            "backward / forward volume, worst beat after the first",
        ),
        Metric::new(
            "mitral_regurgitant_fraction",
            worst(&rec.mitral_beats),
            Check::AbsAtMost(0.10),
            "backward / forward volume, worst beat after the first",
        ),
        Metric::new(
            "volume_bookkeeping_error",
            bookkeeping_gap(rec) / sv,
            Check::AbsAtMost(0.02),
            "largest |dV_lv - (V_mitral - V_aortic + V_sink)| over the run (V_sink: the uniform external sink inside the cavity), relative to the last stroke volume",
        ),
        Metric::new(
            "pv_loop_closure",
            loop_closure(rec, period, last),
            Check::AbsAtMost(0.05),
            "last beat: change of V (p) over the beat relative to its V (p) range",
        ),
        Metric::new(
            "stroke_work",
            work,
            Check::AtLeast(0.0),
            format!(
                "erg, -loop integral p dV over the last beat ({:.3} J)",
                work * 1e-7
            ),
        ),
    ])
}
