//! Force evaluation throughput: springs and beams on a closed curve of 1e5 points.
#![allow(missing_docs)]
use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use ib_structure::{BeamTarget, Beams, RestLength, Springs, Structure, builders};

const N: usize = 100_000;

fn perturbed_circle() -> (Structure<2>, Vec<[f64; 2]>) {
    let shape = builders::ellipse([0.5, 0.5], 0.25, 0.2, N).unwrap();
    let springs =
        Springs::along_edges(&shape.edges(), &shape.points, 1.0e3, RestLength::Initial).unwrap();
    let beams = Beams::along_curve(N, true, 1.0e-2, &[], BeamTarget::Straight).unwrap();
    let x: Vec<[f64; 2]> = shape
        .points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let s = 1.0 + 0.01 * (i as f64 * 0.37).sin();
            [0.5 + s * (p[0] - 0.5), 0.5 + s * (p[1] - 0.5)]
        })
        .collect();
    let structure =
        Structure::from_shape("curve", shape, vec![Box::new(springs), Box::new(beams)]).unwrap();
    (structure, x)
}

fn forces(c: &mut Criterion) {
    let (structure, x) = perturbed_circle();
    let mut f = vec![[0.0; 2]; N];
    let mut group = c.benchmark_group("closed_curve_1e5");
    group.throughput(Throughput::Elements(N as u64));
    for model in structure.models() {
        group.bench_function(format!("{}_force", model.name()), |b| {
            b.iter(|| {
                model.accumulate_force(black_box(&x), 0.1, &mut f);
                black_box(&f);
            })
        });
    }
    group.bench_function("springs+beams_force", |b| {
        b.iter(|| {
            structure.accumulate_force(black_box(&x), 0.1, &mut f);
            black_box(&f);
        })
    });
    group.bench_function("springs+beams_energy", |b| {
        b.iter(|| black_box(structure.energy(black_box(&x), 0.1)))
    });
    group.finish();
}

criterion_group!(benches, forces);
criterion_main!(benches);
