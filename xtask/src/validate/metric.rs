//! Metrics, their checks, the printed table and the summary file.

use serde::Serialize;
use std::path::Path;

/// How a measured value is judged.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Check {
    /// Passes if `|value - reference| <= rel * |reference|`.
    Relative {
        /// Expected value.
        reference: f64,
        /// Relative tolerance.
        rel: f64,
    },
    /// Passes if `value >= min`.
    AtLeast(f64),
    /// Passes if `|value| <= max`.
    AbsAtMost(f64),
    /// Passes if `lo <= value <= hi`.
    Between(f64, f64),
    /// Reported only; always passes.
    Report,
}

/// One measured quantity.
#[derive(Clone, Debug)]
pub struct Metric {
    /// Name (stable: other tools read it).
    pub name: String,
    /// Measured value.
    pub value: f64,
    /// How it is judged.
    pub check: Check,
    /// A note on how it was measured.
    pub note: String,
}

impl Metric {
    /// A metric.
    pub fn new(name: &str, value: f64, check: Check, note: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            value,
            check,
            note: note.into(),
        }
    }

    /// Whether the value passes its check (NaN never passes).
    pub fn pass(&self) -> bool {
        if !self.value.is_finite() {
            return false;
        }
        match self.check {
            Check::Relative { reference, rel } => {
                (self.value - reference).abs() <= rel * reference.abs()
            }
            Check::AtLeast(m) => self.value >= m,
            Check::AbsAtMost(m) => self.value.abs() <= m,
            Check::Between(lo, hi) => self.value >= lo && self.value <= hi,
            Check::Report => true,
        }
    }

    fn reference_tolerance(&self) -> (Option<f64>, Option<f64>, &'static str) {
        match self.check {
            Check::Relative { reference, rel } => (Some(reference), Some(rel), "relative"),
            Check::AtLeast(m) => (Some(m), None, "at_least"),
            Check::AbsAtMost(m) => (Some(0.0), Some(m), "absolute"),
            Check::Between(lo, hi) => (Some(0.5 * (lo + hi)), Some(0.5 * (hi - lo)), "between"),
            Check::Report => (None, None, "report"),
        }
    }

    fn rule(&self) -> String {
        match self.check {
            Check::Relative { reference, rel } => format!("{reference:.6} ± {:.1}%", rel * 100.0),
            Check::AtLeast(m) => format!(">= {m}"),
            Check::AbsAtMost(m) => format!("|.| <= {m:e}"),
            Check::Between(lo, hi) => format!("in [{lo}, {hi}]"),
            Check::Report => "reported".into(),
        }
    }
}

/// Prints the metrics as a table.
pub fn print_table(metrics: &[Metric]) {
    println!(
        "   {:<28} {:>14} {:>20}  {:<6} note",
        "metric", "value", "check", "result"
    );
    for m in metrics {
        println!(
            "   {:<28} {:>14.6e} {:>20}  {:<6} {}",
            m.name,
            m.value,
            m.rule(),
            if m.pass() { "pass" } else { "FAIL" },
            m.note
        );
    }
}

#[derive(Serialize)]
struct MetricJson<'a> {
    name: &'a str,
    value: f64,
    reference: Option<f64>,
    tolerance: Option<f64>,
    check: &'static str,
    pass: bool,
    note: &'a str,
}

#[derive(Serialize)]
struct Summary<'a> {
    case: &'a str,
    quick: bool,
    metrics: Vec<MetricJson<'a>>,
    wall_s: f64,
}

/// Writes `DIR/summary.json` atomically.
pub fn write_summary(
    dir: &Path,
    case: &str,
    quick: bool,
    metrics: &[Metric],
    wall_s: f64,
) -> anyhow::Result<()> {
    let s = Summary {
        case,
        quick,
        metrics: metrics
            .iter()
            .map(|m| {
                let (reference, tolerance, check) = m.reference_tolerance();
                MetricJson {
                    name: &m.name,
                    value: m.value,
                    reference,
                    tolerance,
                    check,
                    pass: m.pass(),
                    note: &m.note,
                }
            })
            .collect(),
        wall_s,
    };
    let text = serde_json::to_string_pretty(&s)?;
    ib::run::output::write_atomic(&dir.join("summary.json"), text.as_bytes())?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checks_judge_values() {
        let m = |v, c| Metric::new("m", v, c, "");
        assert!(
            m(
                0.2524,
                Check::Relative {
                    reference: 0.25,
                    rel: 0.01
                }
            )
            .pass()
        );
        assert!(
            !m(
                0.26,
                Check::Relative {
                    reference: 0.25,
                    rel: 0.01
                }
            )
            .pass()
        );
        assert!(m(1.95, Check::AtLeast(1.9)).pass());
        assert!(!m(1.85, Check::AtLeast(1.9)).pass());
        assert!(!m(f64::NAN, Check::Report).pass());
        assert!(m(-0.001, Check::AbsAtMost(0.01)).pass());
        assert!(m(0.5, Check::Between(0.45, 0.7)).pass());
        assert!(!m(0.44, Check::Between(0.45, 0.7)).pass());
    }
}
