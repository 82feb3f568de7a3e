//! One full IB time step (interpolate, forces, spread, fluid, interpolate, move) of the shipped
//! membrane cases at benchmark resolutions: membrane_2d at 512^2 and sphere_membrane_3d at 128^3.
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use ib_run::case::{self, AtLeast3, Case, Positive, ShapeSpec};
use ib_run::{Simulation, build};
use std::path::Path;

fn load(name: &str) -> Case {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../cases")
        .join(format!("{name}.ron"));
    case::load(&path).expect("shipped case loads")
}

/// membrane_2d at N = 512: cells, points and link stiffness times 4, dt / 4.
fn membrane_512() -> Simulation<2> {
    let mut c = load("membrane_2d");
    c.grid.cells = vec![512, 512];
    c.time.dt = Positive::new(c.time.dt.get() / 4.0).unwrap();
    if let ShapeSpec::Ellipse { points, .. } = &mut c.structures[0].shape {
        *points = AtLeast3::new(points.get() * 4).unwrap();
    }
    if let case::ForceSpec::Springs { stiffness, .. } = &mut c.structures[0].forces[0] {
        *stiffness = Positive::new(stiffness.get() * 4.0).unwrap();
    }
    build::<2>(&c).unwrap()
}

/// sphere_membrane_3d at N = 128 with icosphere refinement 6 (40962 points).
fn sphere_128() -> Simulation<3> {
    let mut c = load("sphere_membrane_3d");
    c.grid.cells = vec![128, 128, 128];
    c.time.dt = Positive::new(c.time.dt.get() / 2.0).unwrap();
    if let ShapeSpec::Ellipsoid { refinement, .. } = &mut c.structures[0].shape {
        *refinement = 6;
    }
    build::<3>(&c).unwrap()
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("ib_step");
    g.sample_size(10);
    let mut sim = membrane_512();
    sim.set_output_step(false);
    g.bench_function("membrane_2d_512", |b| b.iter(|| sim.step().unwrap()));
    let mut sim = sphere_128();
    sim.set_output_step(false);
    g.bench_function("sphere_membrane_3d_128", |b| b.iter(|| sim.step().unwrap()));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
