//! Multigrid for the variable-density pressure equation: one V-cycle and one full PCG solve
//! (density ratio 1000 inside a disk/ball of radius 0.2, Neumann walls, tolerance 1e-10) on
//! 2D 512^2 and 3D 64^3, 128^3 cell-centred grids, single thread.
#![allow(missing_docs)]
use criterion::{Criterion, criterion_group, criterion_main};
use ib_ns::multigrid::{
    AxisBc, AxisSpec, Centering, Coefficient, Coefficients, Multigrid, MultigridParams, SideBc,
    SolveParams, solve_cg,
};

/// Face coefficients `1 / rho_face` (harmonic average of cell densities) along axis `b`.
fn beta<const D: usize>(n: usize, b: usize, rho: &[f64]) -> Vec<f64> {
    let mut bs = [n; D];
    bs[b] = n + 1;
    let stride = |d: usize| n.pow((D - 1 - d) as u32);
    let m: usize = bs.iter().product();
    (0..m)
        .map(|q| {
            let mut rem = q;
            let mut idx = [0; D];
            for d in (0..D).rev() {
                idx[d] = rem % bs[d];
                rem /= bs[d];
            }
            let e = idx[b];
            idx[b] = 0;
            let base: usize = (0..D).map(|d| idx[d] * stride(d)).sum();
            let (r1, r2) = (
                rho[base + e.saturating_sub(1) * stride(b)],
                rho[base + e.min(n - 1) * stride(b)],
            );
            (r1 + r2) / (2.0 * r1 * r2)
        })
        .collect()
}

fn bench_dim<const D: usize>(c: &mut Criterion, n: usize) {
    let cells = n.pow(D as u32);
    let rho: Vec<f64> = (0..cells)
        .map(|p| {
            let mut rem = p;
            let mut r2 = 0.0;
            for _ in 0..D {
                let x = ((rem % n) as f64 + 0.5) / n as f64 - 0.5;
                r2 += x * x;
                rem /= n;
            }
            if r2 < 0.04 { 1000.0 } else { 1.0 }
        })
        .collect();
    let betas: Vec<Vec<f64>> = (0..D).map(|b| beta::<D>(n, b, &rho)).collect();
    let axis = AxisSpec {
        cells: n,
        centering: Centering::Cell,
        bc: AxisBc::Bounded {
            lower: SideBc::Neumann,
            upper: SideBc::Neumann,
        },
    };
    let coefs = Coefficients {
        diag: Coefficient::Uniform(0.0),
        beta: std::array::from_fn(|b| Coefficient::Field(&betas[b])),
    };
    let mg = Multigrid::new(
        [axis; D],
        1.0 / n as f64,
        &coefs,
        &MultigridParams::default(),
    )
    .unwrap();
    let mut b: Vec<f64> = (0..cells)
        .map(|i| ((i * 7919) % 1000) as f64 / 1000.0)
        .collect();
    let mean = b.iter().sum::<f64>() / cells as f64;
    b.iter_mut().for_each(|v| *v -= mean);
    let mut x = vec![0.0; cells];
    let name = format!("{D}d_{n}");
    c.bench_function(&format!("vcycle_{name}"), |bch| {
        bch.iter(|| mg.vcycle(&b, &mut x))
    });
    let params = SolveParams {
        rel_tolerance: 1e-10,
        max_iterations: 200,
    };
    let mut iters = 0;
    c.bench_function(&format!("pcg_ratio1000_{name}"), |bch| {
        bch.iter(|| {
            x.iter_mut().for_each(|v| *v = 0.0);
            iters = solve_cg(&mg, &b, &mut x, &params).unwrap().iterations;
        })
    });
    eprintln!("pcg_ratio1000_{name}: {iters} iterations");
}

fn benches(c: &mut Criterion) {
    bench_dim::<2>(c, 512);
    bench_dim::<3>(c, 64);
    bench_dim::<3>(c, 128);
}

criterion_group! {
    name = group;
    config = Criterion::default().sample_size(10);
    targets = benches
}
criterion_main!(group);
