//! Frequency and amplitude of a sampled oscillation (the filament tip's lateral position).
//!
//! A period runs from one upward crossing of the reference level to the next. A crossing only
//! counts once the signal has been below `level - band` since the last one, so jitter around
//! the level of a signal that does not oscillate makes no crossings (`band` is a fraction of
//! the signal's range, see [`analyse`]).

/// What [`analyse`] measured.
#[derive(Clone, Debug, PartialEq)]
pub struct Oscillation {
    /// Times of the upward crossings (linearly interpolated between samples).
    pub crossings: Vec<f64>,
    /// Half the peak-to-peak excursion within each full period, in order.
    pub amplitudes: Vec<f64>,
}

impl Oscillation {
    /// Number of full periods.
    pub fn periods(&self) -> usize {
        self.crossings.len().saturating_sub(1)
    }

    /// Mean frequency over the last `n` full periods (all if fewer), or `None` without a full
    /// period.
    pub fn frequency(&self, n: usize) -> Option<f64> {
        let k = self.periods().min(n);
        (k > 0).then(|| {
            let c = &self.crossings;
            k as f64 / (c[c.len() - 1] - c[c.len() - 1 - k])
        })
    }

    /// Smallest amplitude of the last `n` full periods, or `None` with fewer than `n`.
    pub fn min_amplitude(&self, n: usize) -> Option<f64> {
        let a = &self.amplitudes;
        (a.len() >= n && n > 0).then(|| a[a.len() - n..].iter().copied().fold(f64::MAX, f64::min))
    }
}

/// Periods of `s(t)` about `level`, from the samples with `t >= t0`; crossings need the signal
/// to dip `band_fraction` of its range (max - min over the window) below `level` first.
pub fn analyse(t: &[f64], s: &[f64], t0: f64, level: f64, band_fraction: f64) -> Oscillation {
    let (t, s): (Vec<f64>, Vec<f64>) = t
        .iter()
        .zip(s)
        .filter(|(t, _)| **t >= t0)
        .map(|(t, s)| (*t, *s))
        .unzip();
    let (lo, hi) = s
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
    let band = band_fraction * (hi - lo).max(0.0);
    let mut crossings = Vec::new();
    let mut index = Vec::new();
    let mut armed = false;
    for i in 1..s.len() {
        if s[i - 1] < level - band {
            armed = true;
        }
        if armed && s[i - 1] < level && s[i] >= level {
            let w = (level - s[i - 1]) / (s[i] - s[i - 1]);
            crossings.push(t[i - 1] + w * (t[i] - t[i - 1]));
            index.push(i);
            armed = false;
        }
    }
    let amplitudes = index
        .windows(2)
        .map(|w| {
            let seg = &s[w[0]..w[1]];
            let (a, b) = seg
                .iter()
                .fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
            0.5 * (b - a)
        })
        .collect();
    Oscillation {
        crossings,
        amplitudes,
    }
}

/// Largest `|s - level|` over the samples with `t >= t0`.
pub fn max_excursion(t: &[f64], s: &[f64], t0: f64, level: f64) -> f64 {
    t.iter()
        .zip(s)
        .filter(|(t, _)| **t >= t0)
        .map(|(_, s)| (s - level).abs())
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sampled(f: impl Fn(f64) -> f64, dt: f64, n: usize) -> (Vec<f64>, Vec<f64>) {
        let t: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        let s = t.iter().map(|&t| f(t)).collect();
        (t, s)
    }

    #[test]
    fn a_sine_has_its_frequency_and_amplitude() {
        let (f, a) = (47.3, 0.6);
        let (t, s) = sampled(
            |t| 4.25 + a * (2.0 * std::f64::consts::PI * f * t).sin(),
            2e-5,
            20_000,
        );
        let o = analyse(&t, &s, 0.05, 4.25, 0.1);
        assert!(o.periods() >= 15, "{}", o.periods());
        assert!((o.frequency(5).unwrap() - f).abs() < 1e-3 * f);
        assert!((o.min_amplitude(5).unwrap() - a).abs() < 1e-4 * a);
    }

    #[test]
    fn jitter_about_the_level_is_not_an_oscillation() {
        // A decaying offset plus tiny alternating noise: the band of 10% of the range keeps the
        // noise from counting as crossings once the decay has dominated the range.
        let (t, s) = sampled(
            |t| 0.3 * (-50.0 * t).exp() + 1e-4 * (1e5 * t).sin(),
            2e-5,
            10_000,
        );
        let o = analyse(&t, &s, 0.0, 0.0, 0.1);
        assert_eq!(o.periods(), 0);
        assert_eq!(o.frequency(5), None);
        assert_eq!(o.min_amplitude(5), None);
        // For t >= 0.15 the signal is at most 0.3 e^-7.5 + 1e-4 = 2.66e-4 and reaches at
        // least the decay's 1.66e-4 at t = 0.15.
        let e = max_excursion(&t, &s, 0.15, 0.0);
        assert!(e > 1.6e-4 && e < 2.7e-4, "{e}");
    }

    #[test]
    fn a_growing_oscillation_reports_its_smallest_recent_amplitude() {
        let (t, s) = sampled(
            |t| (1.0 + 10.0 * t) * (2.0 * std::f64::consts::PI * 20.0 * t).sin(),
            1e-4,
            5_000,
        );
        let o = analyse(&t, &s, 0.0, 0.0, 0.1);
        let last5 = o.min_amplitude(5).unwrap();
        // The smallest of the last five periods is the earliest of them.
        let a = &o.amplitudes;
        assert_eq!(last5, a[a.len() - 5]);
        assert!(a[a.len() - 1] > last5);
    }
}
