//! `cargo xtask heart-report DIR`: the full heart validation's measures of a finished (or
//! still running) `ib run` of a heart case, read back from `DIR/case.ron` and
//! `DIR/diagnostics.csv`, so that a probe on another grid or build is judged by the same
//! code as the validation.
//!
//! What differs from the validation's own record: the validation integrates each valve's
//! forward and backward volumes every time step, the report integrates the diagnostics rows
//! (every output interval) as a piecewise-linear flow, split exactly where it changes sign
//! and at the beats' ends; the largest velocity and the Reynolds number are over the rows
//! rather than every step. Nothing is timed.

use super::metrics::complete_beats;
use super::record::{Record, landmarks};
use super::{beat_metrics, period_of};
use crate::validate::Metric;
use crate::validate::metric::Check;
use anyhow::Context;
use ib::run::case;
use ib::run::output::read_csv;
use std::path::Path;

/// The report's entry: reads `dir`, prints the beats and the metrics, writes the P–V loop,
/// volume, flow and pressure plots into `dir`.
pub fn main(dir: &Path) -> anyhow::Result<Vec<Metric>> {
    let case_path = dir.join("case.ron");
    let case =
        case::load(&case_path).with_context(|| format!("loading {}", case_path.display()))?;
    let period = period_of(&case)?;
    let csv_path = dir.join("diagnostics.csv");
    let (header, rows) =
        read_csv(&csv_path).with_context(|| format!("reading {}", csv_path.display()))?;
    let mut rec = record_from_rows(&header, &rows, period)
        .with_context(|| format!("in {}", csv_path.display()))?;
    let m = landmarks(&case)?;
    let mitral_area = std::f64::consts::PI * m.mitral_ring.radius.powi(2);
    rec.max_mitral_velocity =
        rec.q_mitral.iter().fold(0.0, |a: f64, v| a.max(v.abs())) / mitral_area;
    rec.max_velocity = column(&header, &rows, "max_velocity")?
        .iter()
        .fold(0.0, |a: f64, &v| a.max(v));
    let end = rec.t.last().copied().unwrap_or(0.0);
    let full = complete_beats(&rec, period);
    println!(
        "   {}: {} rows to t = {end:.4} s, {full} complete beats of {period:.4} s",
        case.name,
        rec.t.len(),
    );
    if let (Some(m), Some(a)) = (rec.mitral_beats.get(full), rec.aortic_beats.get(full)) {
        println!(
            "   beat {} so far ({:.4} s of it): mitral forward {:.1} / backward {:.1} mL, aortic forward {:.1} / backward {:.1} mL",
            full + 1,
            end - full as f64 * period,
            m[0],
            m[1],
            a[0],
            a[1]
        );
    }
    super::pictures::write(dir, &rec, period, [[0.0; 2]; 2])?;
    let rho = case.fluid.density.get();
    let mu = case.fluid.viscosity.get();
    let mut metrics = vec![
        Metric::new(
            "max_velocity",
            rec.max_velocity,
            Check::AbsAtMost(1000.0),
            "cm/s, largest |u| over the diagnostics rows",
        ),
        Metric::new(
            "reynolds_number",
            rho * rec.max_mitral_velocity * 2.0 * m.mitral_ring.radius / mu,
            Check::Report,
            format!(
                "rho U D / mu, U = {:.1} cm/s the largest mean velocity through the mitral ring over the rows",
                rec.max_mitral_velocity
            ),
        ),
    ];
    metrics.extend(beat_metrics(&rec, period, 2)?);
    Ok(metrics)
}

/// The values of column `name`.
fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> anyhow::Result<Vec<f64>> {
    let i = header.iter().position(|h| h == name).with_context(|| {
        format!(
            "no column `{name}` (a heart run writes it; columns: {})",
            header.join(", ")
        )
    })?;
    Ok(rows.iter().map(|r| r[i]).collect())
}

/// The record of a heart run from its diagnostics rows (`header`, `rows`), for beats of
/// `period` s.
pub fn record_from_rows(
    header: &[String],
    rows: &[Vec<f64>],
    period: f64,
) -> anyhow::Result<Record> {
    anyhow::ensure!(
        rows.len() >= 2,
        "{} rows: a report needs at least two",
        rows.len()
    );
    let col = |name: &str| column(header, rows, name);
    let t = col("t")?;
    let (q_mitral, q_aortic) = (col("q_mitral")?, col("q_aortic")?);
    Ok(Record {
        mitral_beats: beat_volumes(&t, &q_mitral, period),
        aortic_beats: beat_volumes(&t, &q_aortic, period),
        v_lv: col("v_lv")?,
        v_la: col("v_la")?,
        p_lv: col("p_lv")?,
        p_la: col("p_la")?,
        p_aorta: col("p_aorta")?,
        pc_aorta: col("pc_aorta")?,
        vq_mitral: col("vq_mitral")?,
        vq_aortic: col("vq_aortic")?,
        vs_lv: col("vs_lv")?,
        goa_mitral: col("goa_mitral").unwrap_or_default(),
        goa_aortic: col("goa_aortic").unwrap_or_default(),
        q_mitral,
        q_aortic,
        t,
        ..Record::default()
    })
}

/// Forward and backward volumes of the flow `q` sampled at times `t`, per beat of `period`:
/// the integrals of the positive and negative parts of the piecewise-linear interpolant,
/// each piece cut where `q` changes sign and where a beat ends. One entry per beat the
/// samples reach (the last may be partial).
pub fn beat_volumes(t: &[f64], q: &[f64], period: f64) -> Vec<[f64; 2]> {
    let end = t.last().copied().unwrap_or(0.0);
    let beats = ((end / period) - 1e-9).ceil().max(1.0) as usize;
    let mut out = vec![[0.0; 2]; beats];
    for i in 1..t.len() {
        let (ta, tb, qa, qb) = (t[i - 1], t[i], q[i - 1], q[i]);
        if tb <= ta {
            continue;
        }
        let at = |s: f64| qa + (qb - qa) * (s - ta) / (tb - ta);
        let mut cuts = vec![ta, tb];
        if qa * qb < 0.0 {
            cuts.push(ta + (tb - ta) * qa / (qa - qb));
        }
        let first_beat = (ta / period).floor() as usize + 1;
        let mut k = first_beat;
        while (k as f64) * period < tb {
            cuts.push(k as f64 * period);
            k += 1;
        }
        cuts.sort_by(f64::total_cmp);
        for w in cuts.windows(2) {
            let (s0, s1) = (w[0], w[1]);
            if s1 <= s0 {
                continue;
            }
            let v = 0.5 * (at(s0) + at(s1)) * (s1 - s0);
            let beat = ((0.5 * (s0 + s1) / period).floor() as usize).min(beats - 1);
            if v > 0.0 {
                out[beat][0] += v;
            } else {
                out[beat][1] -= v;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn beat_volumes_integrate_the_signed_parts_of_a_sampled_sine() {
        // q = sin(2 pi t / T) over two beats: forward T / pi and backward T / pi per beat.
        let period = 0.8;
        let n = 2000;
        let t: Vec<f64> = (0..=2 * n).map(|i| i as f64 * period / n as f64).collect();
        let q: Vec<f64> = t
            .iter()
            .map(|s| (2.0 * std::f64::consts::PI * s / period).sin())
            .collect();
        let v = beat_volumes(&t, &q, period);
        assert_eq!(v.len(), 2);
        let exact = period / std::f64::consts::PI;
        for b in &v {
            assert!((b[0] / exact - 1.0).abs() < 1e-5, "{b:?} vs {exact}");
            assert!((b[1] / exact - 1.0).abs() < 1e-5, "{b:?} vs {exact}");
        }
    }

    #[test]
    fn a_row_interval_across_a_beat_end_is_split_at_it() {
        // Constant forward flow 2 on rows at 0, 0.5, 1.1, 1.6 with beats of 1: the interval
        // [0.5, 1.1] gives 1.0 to beat 1 and 0.2 to beat 2.
        let v = beat_volumes(&[0.0, 0.5, 1.1, 1.6], &[2.0; 4], 1.0);
        assert_eq!(v.len(), 2);
        assert!((v[0][0] - 2.0).abs() < 1e-12 && v[0][1] == 0.0, "{v:?}");
        assert!((v[1][0] - 1.2).abs() < 1e-12 && v[1][1] == 0.0, "{v:?}");
    }

    #[test]
    fn a_sign_change_inside_an_interval_splits_forward_from_backward() {
        // q from 1 to -3 over [0, 1]: the zero at 0.25, forward 0.125, backward 1.125.
        let v = beat_volumes(&[0.0, 1.0], &[1.0, -3.0], 10.0);
        assert!((v[0][0] - 0.125).abs() < 1e-12, "{v:?}");
        assert!((v[0][1] - 1.125).abs() < 1e-12, "{v:?}");
    }

    #[test]
    fn a_missing_column_is_named() {
        let header: Vec<String> = ["t", "q_mitral"].iter().map(|s| s.to_string()).collect();
        let rows = vec![vec![0.0, 1.0], vec![1.0, 1.0]];
        let e = record_from_rows(&header, &rows, 1.0).unwrap_err();
        assert!(format!("{e:#}").contains("no column `q_aortic`"), "{e:#}");
    }
}
