//! Diagnostics rows: one per output interval, the columns of `DIR/diagnostics.csv`.

use crate::simulation::Simulation;

const AXES: [&str; 3] = ["x", "y", "z"];

/// Column names for a simulation: `step,t,dt,kinetic_energy,elastic_energy,max_div,
/// max_velocity,cfl`, then for each structure `NAME_area` (2D) or `NAME_volume` (3D) if it is
/// closed, and `NAME_extent_x`, `NAME_extent_y` (and `_z`).
pub fn columns<const D: usize>(sim: &Simulation<D>) -> Vec<String> {
    let mut c: Vec<String> = [
        "step",
        "t",
        "dt",
        "kinetic_energy",
        "elastic_energy",
        "max_div",
        "max_velocity",
        "cfl",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for b in sim.bodies() {
        let name = b.structure.name();
        if b.structure.enclosed_measure(&b.x).is_some() {
            c.push(format!("{name}_{}", if D == 2 { "area" } else { "volume" }));
        }
        for axis in AXES.iter().take(D) {
            c.push(format!("{name}_extent_{axis}"));
        }
    }
    c
}

/// The current row, matching [`columns`].
pub fn row<const D: usize>(sim: &Simulation<D>) -> Vec<f64> {
    let info = sim.last_step_info();
    let grid = sim.grid();
    let rho = sim.solver().params().rho;
    let mut r = vec![
        sim.step_index() as f64,
        sim.time(),
        sim.dt(),
        ib_grid::ops::kinetic_energy(grid, &sim.fluid().u, rho),
        sim.elastic_energy(),
        info.map_or(0.0, |i| i.max_div),
        sim.fluid().u.max_abs(),
        sim.fluid().u.max_abs() * sim.dt() / grid.h(),
    ];
    for b in sim.bodies() {
        if let Some(m) = b.structure.enclosed_measure(&b.x) {
            r.push(m);
        }
        r.extend(b.structure.extents(&b.x));
    }
    r
}
