//! The energy `Upwind3` removes from smooth divergence-free periodic fields, D = 2 and 3: the
//! upwind dissipation (even in `u`, `O(h^3)`) against the exchange of the centred cubic (odd in
//! `u`, `O(h^2)`), measured on random smooth fields and on a field built on a wavevector triad.

mod common;

use common::{Rng, box_grid, energy_rate, seeded, smooth_curl_field};
use ib_grid::ops::{AdvectionForm, inner_product};
use rand::RngExt;
use std::f64::consts::PI;

const EPS: f64 = f64::EPSILON;

/// A smooth random potential: `A_c = sum_m amp sin(k_m . x + phase) / |k_m|^2`, integer
/// wavevectors with components up to `kmax` on `[0, 2 pi]^D`.
fn random_potential<const D: usize>(
    rng: &mut Rng,
    kmax: i32,
) -> impl Fn(usize, [f64; D]) -> f64 + use<D> {
    let modes: Vec<([f64; D], [f64; 3], [f64; 3])> = (0..12)
        .map(|_| {
            let k = std::array::from_fn(|_| rng.random_range(-kmax..=kmax) as f64);
            let amp = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
            let ph = std::array::from_fn(|_| rng.random_range(0.0..2.0 * PI));
            (k, amp, ph)
        })
        .collect();
    move |c, x| {
        modes
            .iter()
            .map(|(k, amp, ph)| {
                let k2 = k.iter().map(|v| v * v).sum::<f64>().max(1.0);
                let arg: f64 = (0..D).map(|d| k[d] * x[d]).sum();
                amp[c] * (arg + ph[c]).sin() / k2
            })
            .sum()
    }
}

/// The energy rate of `Upwind3` for `u` and `-u` on the grids `ns`: its part even under
/// `u -> -u` (the upwind dissipation, `|V|` times a quadratic form; returned positive when it
/// removes energy) and the size of its odd part (the centred cubic paired with the two-point advecting
/// velocity), with the skew-symmetric rate checked to be round-off.
fn energy_split<const D: usize>(
    ns: &[usize],
    potential: impl Fn(usize, [f64; D]) -> f64 + Copy,
) -> (Vec<f64>, Vec<f64>, Vec<[f64; 2]>) {
    let (mut even, mut odd, mut rates) = (Vec::new(), Vec::new(), Vec::new());
    for &n in ns {
        let g = box_grid::<D>([n; D]);
        let u = smooth_curl_field(&g, potential);
        let mut minus = u.clone();
        minus.axpy(-2.0, &u);
        let (p, m) = (
            energy_rate(&g, &u, AdvectionForm::Upwind3),
            energy_rate(&g, &minus, AdvectionForm::Upwind3),
        );
        let skew = energy_rate(&g, &u, AdvectionForm::SkewSymmetric);
        assert!(skew.abs() <= 1e3 * EPS, "{skew}");
        even.push(-(p + m) / 2.0);
        odd.push((p - m).abs() / 2.0);
        rates.push([p, m]);
    }
    let sci = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:.3e}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let flat: Vec<f64> = rates.iter().flatten().copied().collect();
    println!(
        "D={D} n {ns:?}: rates (u, -u) {}\n  dissipation {} orders {:.2?}\n  exchange {} orders {:.2?}",
        sci(&flat),
        sci(&even),
        common::orders(&even),
        sci(&odd),
        common::orders(&odd)
    );
    (even, odd, rates)
}

/// Smooth random divergence-free fields (12 Fourier modes up to |k_d| = 3): `u` and `-u` both
/// lose energy on the grids up to `coarse` cells, the loss converging at third order (the
/// order of the upwind term) and the exchange at second order (2D; in 3D the grids are too
/// coarse for its asymptotic order). On finer grids the exchange may win: the 2D seed 2 field
/// `-u` gains energy at 128^2.
fn smooth_random_fields<const D: usize>(ns: &[usize], coarse: usize, seeds: u64) {
    for seed in 0..seeds {
        let pot = random_potential::<D>(&mut seeded(30 + seed), 3);
        let (even, odd, rates) = energy_split::<D>(ns, &pot);
        for (n, r) in ns.iter().zip(&rates) {
            assert!(*n > coarse || r.iter().all(|&r| r < 0.0), "{n}: {r:?}");
        }
        let o = common::orders(&even);
        assert!(o.iter().all(|&o| (o - 3.0).abs() < 0.35), "{o:?}");
        if D == 2 {
            let o = common::orders(&odd);
            assert!((o[o.len() - 1] - 2.0).abs() < 0.15, "{o:?}");
        }
    }
}

#[test]
fn smooth_random_fields_lose_energy_on_coarse_grids_2d() {
    smooth_random_fields::<2>(&[16, 32, 64, 128], 64, 3);
}

#[test]
fn smooth_random_fields_lose_energy_on_coarse_grids_3d() {
    smooth_random_fields::<3>(&[16, 32], 32, 2);
}

/// A field built on a triad: `psi = G(x + 2 y)` with `G'' = cos s + cos 2 s` (a parallel
/// flow, `(u . grad) u = 0`). Its cubic moments do not vanish, so the `O(h^2)` exchange of the
/// centred cubic shows: on a coarse grid the `O(h^3)` dissipation dominates and both `u` and
/// `-u` lose energy, from 64^2 on `-u` gains some. The limit of the scheme's energy statement:
/// dissipative for grid-scale content, not for every resolved field.
fn triad<const D: usize>(c: usize, x: [f64; D]) -> f64 {
    let s = x[0] + 2.0 * x[1];
    if c == 2 {
        -s.cos() - (2.0 * s).cos() / 4.0
    } else {
        0.0
    }
}

#[test]
fn a_resolved_triad_field_can_gain_energy() {
    let ns = [16, 32, 64, 128, 256];
    let (even, odd, rates) = energy_split::<2>(&ns, triad::<2>);
    let (oe, oo) = (common::orders(&even), common::orders(&odd));
    assert!(oe[1..].iter().all(|&o| (o - 3.0).abs() < 0.15), "{oe:?}");
    assert!(oo[2..].iter().all(|&o| (o - 2.0).abs() < 0.1), "{oo:?}");
    assert!(rates[0].iter().all(|&r| r < 0.0), "{rates:?}");
    assert!(rates[2..].iter().all(|r| r[1] > 0.0), "{rates:?}");
    // The exchange is the continuum `(h^2/16) sum_(a,b) int d_b u_b (d_b u_a)^2`: here
    // `u = (2 G', -G')` gives `-30 G''^3`, of mean `-30 * 3/4` over the box `(2 pi)^2`, scaled
    // as the rates by `|u|^2 max |u|`.
    let deviation: Vec<f64> = ns
        .iter()
        .enumerate()
        .map(|(q, &n)| {
            let g = box_grid::<2>([n; 2]);
            let u = smooth_curl_field(&g, triad::<2>);
            let cubic = 30.0 * 0.75 * 4.0 * PI * PI;
            let model = g.h() * g.h() / 16.0 * cubic / (inner_product(&g, &u, &u) * u.max_abs());
            odd[q] / model - 1.0
        })
        .collect();
    println!("exchange / continuum model - 1: {deviation:?}");
    // the relative deviation is O(h^2): a quarter per refinement, 1.4% at 128^2
    assert!(deviation[3].abs() < 0.02, "{deviation:?}");
    assert!(
        deviation[1..]
            .windows(2)
            .all(|w| w[1].abs() < 0.3 * w[0].abs()),
        "{deviation:?}"
    );
    // The same field in 3D (no dependence on z, u_z = 0) gives the same rates.
    let (_, _, rates3) = energy_split::<3>(&ns[..3], triad::<3>);
    for (r2, r3) in rates.iter().zip(&rates3) {
        for q in 0..2 {
            assert!(
                (r2[q] - r3[q]).abs() <= 1e-10 * r2[q].abs(),
                "{r2:?} {r3:?}"
            );
        }
    }
}
