//! Shared helpers of the integration tests: a seeded generator, finite differences, momenta.
#![allow(dead_code)]

use ib_structure::ForceModel;
use rand::{RngExt, SeedableRng};

/// The tests' seeded generator: portable, so a fixed seed gives the same data everywhere.
pub type Rng = rand::rngs::Xoshiro256PlusPlus;

/// The generator with the fixed `seed`.
pub fn seeded(seed: u64) -> Rng {
    Rng::seed_from_u64(seed)
}

/// A point uniform in the cube `[lo, hi)^D`.
pub fn point<const D: usize>(rng: &mut Rng, lo: f64, hi: f64) -> [f64; D] {
    std::array::from_fn(|_| rng.random_range(lo..hi))
}

/// `n` points uniformly scattered in the cube `[-1, 1]^D`.
pub fn scattered<const D: usize>(rng: &mut Rng, n: usize) -> Vec<[f64; D]> {
    (0..n)
        .map(|_| point::<D>(rng, -1.0, 1.0))
        .collect::<Vec<_>>()
}

/// A closed curve: a noisy ellipse (in the first two axes, with noise in all axes).
pub fn noisy_loop<const D: usize>(rng: &mut Rng, n: usize, noise: f64) -> Vec<[f64; D]> {
    (0..n)
        .map(|k| {
            let th = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
            std::array::from_fn(|d| {
                let base = match d {
                    0 => 0.7 * th.cos(),
                    1 => 0.4 * th.sin(),
                    _ => 0.2 * (2.0 * th).sin(),
                };
                base + noise * rng.random_range(-1.0..1.0)
            })
        })
        .collect()
}

/// Central-difference gradient of the model's energy at `(x, t)`, with step `h`.
pub fn fd_gradient<const D: usize>(
    model: &dyn ForceModel<D>,
    x: &[[f64; D]],
    t: f64,
    h: f64,
) -> Vec<[f64; D]> {
    let mut y = x.to_vec();
    let mut g = vec![[0.0; D]; x.len()];
    for i in 0..x.len() {
        for d in 0..D {
            let x0 = y[i][d];
            y[i][d] = x0 + h;
            let ep = model.energy(&y, t);
            y[i][d] = x0 - h;
            let em = model.energy(&y, t);
            y[i][d] = x0;
            g[i][d] = (ep - em) / (2.0 * h);
        }
    }
    g
}

/// The model's force at `(x, t)` (into a zeroed buffer).
pub fn force<const D: usize>(model: &dyn ForceModel<D>, x: &[[f64; D]], t: f64) -> Vec<[f64; D]> {
    let mut f = vec![[0.0; D]; x.len()];
    model.accumulate_force(x, t, &mut f);
    f
}

/// `max |F + grad_fd E| / max |F|`, with step `1e-6` times the size of the configuration.
pub fn gradient_error<const D: usize>(model: &dyn ForceModel<D>, x: &[[f64; D]], t: f64) -> f64 {
    let scale = x
        .iter()
        .flat_map(|p| p.iter())
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(1e-3);
    let h = 1e-6 * scale;
    let f = force(model, x, t);
    let g = fd_gradient(model, x, t, h);
    let fmax = f
        .iter()
        .flat_map(|p| p.iter())
        .fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(
        fmax > 0.0,
        "{}: zero force, the test would prove nothing",
        model.name()
    );
    let err = f
        .iter()
        .zip(&g)
        .flat_map(|(fi, gi)| (0..D).map(move |d| (fi[d] + gi[d]).abs()))
        .fold(0.0f64, f64::max);
    err / fmax
}

/// `sum_k F_k`.
pub fn net_force<const D: usize>(f: &[[f64; D]]) -> [f64; D] {
    let mut s = [0.0; D];
    for fk in f {
        for d in 0..D {
            s[d] += fk[d];
        }
    }
    s
}

pub fn to3<const D: usize>(a: &[f64; D]) -> [f64; 3] {
    std::array::from_fn(|d| if d < D { a[d] } else { 0.0 })
}

/// `sum_k X_k x F_k` as a 3-vector (in 2D only the third component, the scalar torque, can be
/// nonzero), and the scale `sum_k |X_k| |F_k|` to judge round-off against.
pub fn net_torque<const D: usize>(x: &[[f64; D]], f: &[[f64; D]]) -> ([f64; 3], f64) {
    let mut tq = [0.0; 3];
    let mut scale = 0.0;
    for (p, fk) in x.iter().zip(f) {
        let (p, q) = (to3(p), to3(fk));
        tq[0] += p[1] * q[2] - p[2] * q[1];
        tq[1] += p[2] * q[0] - p[0] * q[2];
        tq[2] += p[0] * q[1] - p[1] * q[0];
        scale += (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt()
            * (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt();
    }
    (tq, scale)
}

/// `sum_k |F_k|`.
pub fn total_magnitude<const D: usize>(f: &[[f64; D]]) -> f64 {
    f.iter()
        .map(|p| p.iter().map(|v| v * v).sum::<f64>().sqrt())
        .sum()
}
