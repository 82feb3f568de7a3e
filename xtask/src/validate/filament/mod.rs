//! `filament`: the flapping filament in a flowing soap film (Zhu & Peskin 2002), from
//! `cases/filament_soap_film.ron`.
//!
//! Full version, all on the case's grid unless said:
//! - `massive`: the case (penalty mass) started inclined (tip 0.1 L to the side): it must flap
//!   with a tip amplitude above 0.1 L in each of the last five periods, at 40–60 Hz;
//! - `massless`: the same start without mass: the tip must come back within 0.02 L of the
//!   anchor line and stay there;
//! - `bistable_small` and `bistable_shaken`: a lighter filament ([`BISTABLE_MASS`] times the
//!   case's mass) started with a tip offset of 0.01 L, and the same filament whose anchor is
//!   shaken sideways by 0.1 L for three periods: bistability holds if the first stays straight
//!   (within 0.02 L) while the second keeps flapping (amplitude above 0.1 L);
//! - `spread`: the massive filament with its mass spread onto the grid (variable density): its
//!   frequency must agree with `massive`'s within 10%;
//! - `massive_coarse`: `massive` on a 1.5x coarser grid (64 x 128), same dt: the frequency's
//!   grid convergence (reported). A 1.5x finer grid at the same dt is unstable (the explicit
//!   limit shrinks with h: 144 x 288 at dt = 2e-5 left the domain within 48 steps), and at a
//!   smaller dt it would cost more than the rest of the validation together.
//!
//! Pictures (PNG) of the `massive` run at its last tip up-crossing of the anchor line, and the
//! tip trajectories; the `massive` run also writes its ParaView series.
//!
//! Quick version (CI): a coarse grid (32 x 64) over 0.05 s for the massive, massless and spread
//! filaments: the runs stay stable, the inclined filament swings towards the flow direction,
//! keeps its length and is carried downstream.

mod pictures;
mod runs;

use super::oscillation::{analyse, max_excursion};
use super::util::load_case;
use super::{Check, Metric};
use ib::run::case::{Case, ShapeSpec};
use runs::{MassModel, Record, SHAKE_CYCLES, SHAKE_PERIOD, Variant};

/// Filament mass (a multiple of the case's) at which the validation looks for bistability:
/// at 0.4x a nearly straight start (0.01 L) stays straight on 96 x 192, at 0.5x it slowly
/// starts to flap (measured with `ib run` on case variants).
const BISTABLE_MASS: f64 = 0.4;
use std::path::Path;

/// Filament length and inflow speed of the shipped case.
fn length_and_speed(case: &Case) -> anyhow::Result<(f64, f64)> {
    let ShapeSpec::Segment { start, end, .. } = &case.structures[0].shape else {
        anyhow::bail!("the filament must be a Segment");
    };
    let l = ((end[0] - start[0]).powi(2) + (end[1] - start[1]).powi(2)).sqrt();
    let v0 = case
        .inflow
        .first()
        .map(|i| i.velocity.get().abs())
        .ok_or_else(|| anyhow::anyhow!("the filament case has an inflow"))?;
    Ok((l, v0))
}

fn variant(label: &str, mass: MassModel, offset: f64, cells: [usize; 2], end: f64) -> Variant {
    Variant {
        label: label.into(),
        mass,
        mass_factor: 1.0,
        tip_offset: offset,
        shake: None,
        cells,
        end_time: end,
        snapshot_from: 0.75 * end,
        paraview: false,
    }
}

/// Runs the variants two at a time (the machine has two cores and each run uses one).
fn run_all(base: &Case, variants: &[Variant], out: &Path) -> anyhow::Result<Vec<Record>> {
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results = std::sync::Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| {
                loop {
                    let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let Some(v) = variants.get(k) else { break };
                    let r = runs::run(base, v, out);
                    if let Ok(rec) = &r {
                        println!(
                            "   run {:<14} {} x {}, dt {:.1e}, t = {:.3} s: {:.0} s wall ({})",
                            v.label,
                            v.cells[0],
                            v.cells[1],
                            rec.dt,
                            v.end_time,
                            rec.wall_s,
                            rec.solver
                        );
                    }
                    results.lock().expect("no run panics").push((k, r));
                }
            });
        }
    });
    let mut r = results.into_inner().expect("no run panics");
    r.sort_by_key(|(k, _)| *k);
    r.into_iter().map(|(_, r)| r).collect()
}

/// Frequency (last five periods) and smallest amplitude / L of the last five periods.
fn flapping(r: &Record, l: f64) -> (Option<f64>, Option<f64>) {
    let o = analyse(&r.t, &r.tip_x, 0.4 * r.variant.end_time, 0.0, 0.1);
    (o.frequency(5), o.min_amplitude(5).map(|a| a / l))
}

/// Largest tip excursion / L over the last 0.05 s of a run.
fn final_excursion(r: &Record, l: f64) -> f64 {
    max_excursion(&r.t, &r.tip_x, r.variant.end_time - 0.05, 0.0) / l
}

fn full(base: &Case, out: &Path) -> anyhow::Result<Vec<Metric>> {
    let (l, _) = length_and_speed(base)?;
    let cells = [base.grid.cells[0], base.grid.cells[1]];
    let coarse = [cells[0] * 2 / 3, cells[1] * 2 / 3];
    let end = base.time.end_time.get();
    let large = 0.1 * l;
    let mut massive = variant("massive", MassModel::Penalty, large, cells, end);
    massive.paraview = true;
    let at_bistable = |label: &str, offset: f64, shake: Option<f64>| Variant {
        mass_factor: BISTABLE_MASS,
        shake,
        ..variant(label, MassModel::Penalty, offset, cells, end)
    };
    let variants = vec![
        massive,
        variant("spread", MassModel::Spread, large, cells, end),
        at_bistable("bistable_small", 0.01 * l, None),
        variant("massless", MassModel::None, large, cells, 0.75 * end),
        variant("massive_coarse", MassModel::Penalty, large, coarse, end),
        at_bistable("bistable_shaken", 0.01 * l, Some(0.1 * l)),
    ];
    let records = run_all(base, &variants, out)?;
    let [massive, spread, small, massless, coarse_run, shaken] = &records[..] else {
        unreachable!("six variants")
    };
    pictures::write(out, base, massive, &records)?;
    let mut m = Vec::new();
    let (f, amp) = flapping(massive, l);
    let (f_spread, _) = flapping(spread, l);
    let (f_coarse, _) = flapping(coarse_run, l);
    let nan = f64::NAN;
    m.push(Metric::new(
        "massive_amplitude",
        amp.unwrap_or(0.0),
        Check::AtLeast(0.10),
        format!("smallest half peak-to-peak tip excursion / L over the last five periods; {} x {}, dt {:.0e}", cells[0], cells[1], massive.dt),
    ));
    m.push(Metric::new(
        "frequency_hz",
        f.unwrap_or(nan),
        Check::Relative {
            reference: 50.0,
            rel: 0.2,
        },
        "from the tip's up-crossings of the anchor line, last five periods (seed ~50 Hz)",
    ));
    m.push(Metric::new(
        "massless_final_amplitude",
        final_excursion(massless, l),
        Check::AbsAtMost(0.02),
        format!(
            "largest |tip offset| / L over the last 0.05 s of t = {}, same inclined start",
            massless.variant.end_time
        ),
    ));
    // Bistability: at the same (reduced) mass, straight from a small start, flapping after
    // a finite shake.
    let straight = final_excursion(small, l);
    let (_, a) = flapping(shaken, l);
    let a = a.unwrap_or(0.0);
    let found = straight <= 0.02 && a > 0.10;
    m.push(Metric::new(
        "bistable",
        f64::from(u8::from(found)),
        Check::AtLeast(1.0),
        format!(
            "mass x{BISTABLE_MASS}: started at 0.01 L, final |tip| {straight:.4} L (straight if <= 0.02); anchor shaken by 0.1 L for {SHAKE_CYCLES} periods of {SHAKE_PERIOD} s, amplitude {a:.3} L over the last five periods (flapping if > 0.1)"
        ),
    ));
    let agree = match (f, f_spread) {
        (Some(a), Some(b)) => (a - b).abs() / a,
        _ => nan,
    };
    m.push(Metric::new(
        "mass_methods_agree",
        agree,
        Check::AbsAtMost(0.10),
        format!(
            "|f_spread - f_penalty| / f_penalty; spread-mass frequency {:.2} Hz ({})",
            f_spread.unwrap_or(nan),
            spread.solver
        ),
    ));
    m.push(Metric::new(
        "frequency_hz_coarse",
        f_coarse.unwrap_or(nan),
        Check::Report,
        format!(
            "massive on {} x {}; the {} x {} frequency differs from it by {:.3} (relative)",
            coarse[0],
            coarse[1],
            cells[0],
            cells[1],
            match (f, f_coarse) {
                (Some(a), Some(b)) => (a - b) / b,
                _ => nan,
            }
        ),
    ));
    let strain = records.iter().map(|r| r.max_strain).fold(0.0, f64::max);
    m.push(Metric::new(
        "max_strain",
        strain,
        Check::Report,
        "largest relative length change of the filament over all runs",
    ));
    let periods = f.unwrap_or(nan) * massive.variant.end_time;
    m.push(Metric::new(
        "wall_s_per_period",
        massive.wall_s / periods,
        Check::Report,
        format!(
            "massive run: {:.0} s for {periods:.1} periods; spread {:.0} s, coarse {:.0} s",
            massive.wall_s, spread.wall_s, coarse_run.wall_s
        ),
    ));
    Ok(m)
}

fn quick(base: &Case, out: &Path) -> anyhow::Result<Vec<Metric>> {
    let (l, v0) = length_and_speed(base)?;
    let cells = [base.grid.cells[0] / 3, base.grid.cells[1] / 3];
    let end = 0.05;
    let variants = vec![
        variant("quick_massive", MassModel::Penalty, 0.1 * l, cells, end),
        variant("quick_massless", MassModel::None, 0.1 * l, cells, end),
        variant("quick_spread", MassModel::Spread, 0.1 * l, cells, end),
    ];
    let records = run_all(base, &variants, out)?;
    let mut m = Vec::new();
    for r in &records {
        let label = &r.variant.label;
        let n = r.t.len() - 1;
        m.push(Metric::new(
            &format!("{label}_max_velocity_over_v0"),
            r.max_velocity / v0,
            Check::AbsAtMost(2.0),
            format!(
                "stable: largest |u| / V0 over {} steps ({})",
                n + 1,
                r.solver
            ),
        ));
        m.push(Metric::new(
            &format!("{label}_tip_offset_ratio"),
            r.tip_x[n].abs() / (0.1 * l),
            Check::AbsAtMost(0.9),
            "|tip offset| at the end / at the start: the flow swings the inclined filament towards its direction",
        ));
        m.push(Metric::new(
            &format!("{label}_streamwise_extent"),
            r.drop_y[n] / l,
            Check::AtLeast(0.8),
            "(anchor - tip) along the flow / L: the filament trails downstream (0.8: bent by at most ~37 degrees on average)",
        ));
        m.push(Metric::new(
            &format!("{label}_max_strain"),
            r.max_strain,
            Check::AbsAtMost(0.03),
            "largest relative length change",
        ));
    }
    Ok(m)
}

/// Runs the validation.
pub fn run(quick_version: bool, out: &Path) -> anyhow::Result<Vec<Metric>> {
    let base = load_case("filament_soap_film")?;
    if quick_version {
        quick(&base, out)
    } else {
        full(&base, out)
    }
}
