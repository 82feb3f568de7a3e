//! What the heart validation measures from a [`Record`]: per-beat volumes, ejection
//! fraction, regurgitant fractions, volume bookkeeping, the pressure–volume loop.

use super::record::Record;

/// 1 mmHg in dyn/cm^2.
pub const MMHG: f64 = 1333.22;

/// The samples of beat `k` (times in `[k T, (k + 1) T]`, both ends included).
pub fn beat_range(rec: &Record, period: f64, k: usize) -> std::ops::Range<usize> {
    let (t0, t1) = (k as f64 * period, (k + 1) as f64 * period);
    let eps = 1e-9 * period;
    let a = rec
        .t
        .iter()
        .position(|&t| t >= t0 - eps)
        .unwrap_or(rec.t.len());
    let b = rec
        .t
        .iter()
        .rposition(|&t| t <= t1 + eps)
        .map_or(a, |i| i + 1);
    a..b.max(a)
}

/// The number of complete beats in the record.
pub fn complete_beats(rec: &Record, period: f64) -> usize {
    let end = rec.t.last().copied().unwrap_or(0.0);
    ((end + 1e-9 * period) / period).floor() as usize
}

/// End-diastolic (largest) and end-systolic (smallest) ventricular volume of beat `k`.
pub fn edv_esv(rec: &Record, period: f64, k: usize) -> (f64, f64) {
    let v = &rec.v_lv[beat_range(rec, period, k)];
    let max = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = v.iter().copied().fold(f64::INFINITY, f64::min);
    (max, min)
}

/// Backward over forward volume through a valve in one beat.
pub fn regurgitant_fraction(beat: [f64; 2]) -> f64 {
    if beat[0] > 0.0 {
        beat[1] / beat[0]
    } else {
        f64::INFINITY
    }
}

/// The largest `|(V(t) - V(0)) - (vq_mitral(t) - vq_aortic(t) + vs_lv(t))|` over the run:
/// what the cavity gained that came neither through the valves nor from the uniform external
/// sink inside it (leak through the wall, meter error).
pub fn bookkeeping_gap(rec: &Record) -> f64 {
    let v0 = rec.v_lv[0];
    (0..rec.t.len())
        .map(|i| {
            let budget = rec.vq_mitral[i] - rec.vq_aortic[i] + rec.vs_lv[i];
            ((rec.v_lv[i] - v0) - budget).abs()
        })
        .fold(0.0, f64::max)
}

/// The work the ventricle does on the blood in beat `k`: `-loop integral p dV` over the
/// samples (trapezoidal), erg. Positive for a loop run counterclockwise in the (V, p) plane.
pub fn stroke_work(rec: &Record, period: f64, k: usize) -> f64 {
    let r = beat_range(rec, period, k);
    let (v, p) = (&rec.v_lv[r.clone()], &rec.p_lv[r]);
    -(1..v.len())
        .map(|i| 0.5 * (p[i] + p[i - 1]) * (v[i] - v[i - 1]))
        .sum::<f64>()
}

/// How far the loop of beat `k` is from closing: the larger of the volume change over the
/// beat relative to the stroke volume and the pressure change relative to the beat's
/// pressure range.
pub fn loop_closure(rec: &Record, period: f64, k: usize) -> f64 {
    let r = beat_range(rec, period, k);
    let (v, p) = (&rec.v_lv[r.clone()], &rec.p_lv[r]);
    let (Some(v0), Some(v1), Some(p0), Some(p1)) = (v.first(), v.last(), p.first(), p.last())
    else {
        return f64::NAN;
    };
    let range = |x: &[f64]| {
        x.iter().copied().fold(f64::NEG_INFINITY, f64::max)
            - x.iter().copied().fold(f64::INFINITY, f64::min)
    };
    ((v1 - v0).abs() / range(v)).max((p1 - p0).abs() / range(p))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A loop V = 100 + 30 cos(w t), p = 50 + 40 sin(w t) mmHg: counterclockwise in (V, p)
    /// for increasing t, with work pi 30 * 40 mmHg mL.
    fn ellipse(period: f64, n: usize, beats: usize) -> Record {
        let mut r = Record::default();
        for i in 0..=n * beats {
            let t = i as f64 * period / n as f64;
            let w = 2.0 * std::f64::consts::PI * t / period;
            r.t.push(t);
            r.v_lv.push(100.0 + 30.0 * w.cos());
            r.p_lv.push((50.0 + 40.0 * w.sin()) * MMHG);
            r.vq_mitral.push(0.0);
            r.vq_aortic.push(-30.0 * w.cos() + 30.0);
            r.vs_lv.push(0.0);
        }
        r
    }

    #[test]
    fn work_of_an_elliptic_loop() {
        let r = ellipse(0.8, 400, 2);
        let exact = std::f64::consts::PI * 30.0 * 40.0 * MMHG;
        let w = stroke_work(&r, 0.8, 1);
        assert!((w / exact - 1.0).abs() < 1e-3, "{w} vs {exact}");
        assert!(loop_closure(&r, 0.8, 1) < 1e-9);
        assert_eq!(complete_beats(&r, 0.8), 2);
        let (edv, esv) = edv_esv(&r, 0.8, 0);
        assert!((edv - 130.0).abs() < 1e-9 && (esv - 70.0).abs() < 1e-6);
    }

    #[test]
    fn bookkeeping_sees_a_leak() {
        let mut r = ellipse(0.8, 100, 1);
        assert!(bookkeeping_gap(&r) < 1e-9);
        let n = r.v_lv.len();
        r.v_lv[n - 1] += 2.0;
        assert!((bookkeeping_gap(&r) - 2.0).abs() < 1e-9);
    }

    #[test]
    fn bookkeeping_counts_the_external_sink_inside_the_cavity() {
        let mut r = ellipse(0.8, 100, 1);
        let n = r.v_lv.len();
        // The sink drew 1.5 mL from the cavity by the end: a cavity 1.5 mL smaller is no gap,
        // one that kept its volume is.
        r.vs_lv[n - 1] = -1.5;
        assert!((bookkeeping_gap(&r) - 1.5).abs() < 1e-9);
        r.v_lv[n - 1] -= 1.5;
        assert!(bookkeeping_gap(&r) < 1e-9);
    }

    #[test]
    fn regurgitation() {
        assert_eq!(regurgitant_fraction([80.0, 4.0]), 0.05);
        assert!(regurgitant_fraction([0.0, 1.0]).is_infinite());
    }
}
