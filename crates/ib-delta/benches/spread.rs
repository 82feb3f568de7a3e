//! Spreading and interpolation throughput (points per second) for IB4 and IB6:
//! 2D, 512^2 unit box, 1e5 points on a circle of radius 1/4 in natural order;
//! 3D, 128^3 unit box, 5e4 points on a Fibonacci sphere of radius 1/4.
//! Each on the face vector (the force and the velocity: `D` stencils a point, one per
//! component) and on a cell-centred scalar (one stencil a point: the work per point of a
//! scalar spreader, against which per-point goals are usually quoted).
#![allow(missing_docs)]

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use ib_delta::{KernelKind, interpolate_cell, interpolate_vector, spread_cell, spread_vector};
use ib_grid::{CellField, FaceVector, Grid};
use std::f64::consts::PI;
use std::hint::black_box;

const KERNELS: [KernelKind; 2] = [KernelKind::Ib4, KernelKind::Ib6];

fn circle(n: usize) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
    (0..n)
        .map(|k| {
            let t = 2.0 * PI * k as f64 / n as f64;
            let (s, c) = t.sin_cos();
            ([0.5 + 0.25 * c, 0.5 + 0.25 * s], [c, s])
        })
        .unzip()
}

fn fibonacci_sphere(n: usize) -> (Vec<[f64; 3]>, Vec<[f64; 3]>) {
    let golden = PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|k| {
            let z = 1.0 - 2.0 * (k as f64 + 0.5) / n as f64;
            let r = (1.0 - z * z).sqrt();
            let (s, c) = (golden * k as f64).sin_cos();
            let nrm = [r * c, r * s, z];
            (std::array::from_fn(|d| 0.5 + 0.25 * nrm[d]), nrm)
        })
        .unzip()
}

fn bench_dim<const D: usize>(
    c: &mut Criterion,
    label: &str,
    grid: &Grid<D>,
    x: &[[f64; D]],
    v: &[[f64; D]],
) {
    let mut group = c.benchmark_group(format!("delta_{label}"));
    group.throughput(Throughput::Elements(x.len() as u64));
    group.sample_size(20);
    let mut f = FaceVector::zeros(grid);
    let u = FaceVector::from_fn(grid, |p| std::array::from_fn(|d| (2.0 * PI * p[d]).sin()));
    let mut out = vec![[0.0; D]; x.len()];
    let mut fc = CellField::zeros(grid);
    let uc = CellField::from_fn(grid, |p| (2.0 * PI * p[0]).sin());
    let vc: Vec<f64> = v.iter().map(|v| v[0]).collect();
    let mut outc = vec![0.0; x.len()];
    for kind in KERNELS {
        group.bench_function(BenchmarkId::new("spread_vector", kind.name()), |b| {
            b.iter(|| spread_vector(kind, grid, black_box(x), black_box(v), &mut f))
        });
        group.bench_function(BenchmarkId::new("interpolate_vector", kind.name()), |b| {
            b.iter(|| interpolate_vector(kind, grid, black_box(&u), black_box(x), &mut out))
        });
        group.bench_function(BenchmarkId::new("spread_cell", kind.name()), |b| {
            b.iter(|| spread_cell(kind, grid, black_box(x), black_box(&vc), &mut fc))
        });
        group.bench_function(BenchmarkId::new("interpolate_cell", kind.name()), |b| {
            b.iter(|| interpolate_cell(kind, grid, black_box(&uc), black_box(x), &mut outc))
        });
    }
    group.finish();
    black_box((&f, &fc));
}

fn bench(c: &mut Criterion) {
    let grid2 = Grid::<2>::periodic([512, 512], 1.0 / 512.0, [0.0; 2]).unwrap();
    let (x2, v2) = circle(100_000);
    bench_dim(c, "2d_512", &grid2, &x2, &v2);
    let grid3 = Grid::<3>::periodic([128; 3], 1.0 / 128.0, [0.0; 3]).unwrap();
    let (x3, v3) = fibonacci_sphere(50_000);
    bench_dim(c, "3d_128", &grid3, &x3, &v3);
}

criterion_group!(benches, bench);
criterion_main!(benches);
