//! Diagnostics rows: one per output interval, the columns of `DIR/diagnostics.csv`.

use crate::simulation::Simulation;

const AXES: [&str; 3] = ["x", "y", "z"];

/// Column names for a simulation: `step,t,dt,kinetic_energy,elastic_energy,max_div,
/// max_velocity,cfl`, the fluid's momentum `momentum_x`, `momentum_y` (and `_z`) and the net
/// Lagrangian force of the last step `net_force_x`, ... (see [`Simulation::net_lagrangian_force`]:
/// on a periodic grid the momentum changes only by it and the body force), then for each structure `NAME_area` (2D) or `NAME_volume` (3D) if it is
/// closed, and `NAME_extent_x`, `NAME_extent_y` (and `_z`); then the loads
/// ([`crate::loads`]): `p_NAME` per gauge (pressure relative to the reference, the last one
/// computed: `p^{n+1/2}` after step `n`), `q_NAME` per meter (flux of `u^n`), `vq_NAME` per
/// meter (the volume through it since t = 0, trapezoidal over every step), `goa_NAME` per
/// ring meter in 3D (its geometric orifice, [`crate::loads::Meter::orifice_area`]), `v_NAME` per
/// cavity ([`crate::cavity`]), `vs_NAME` per cavity (the volume the uniform external sink
/// added inside it since t = 0, [`Simulation::cavity_sink_volume`]), `s_NAME` per source
/// (the strength of the last step) and `pc_NAME` per Windkessel (`P_c`).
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
    for name in ["momentum", "net_force"] {
        c.extend(AXES.iter().take(D).map(|a| format!("{name}_{a}")));
    }
    for b in sim.bodies() {
        let name = b.structure.name();
        if b.structure.enclosed_measure(&b.x).is_some() {
            c.push(format!("{name}_{}", if D == 2 { "area" } else { "volume" }));
        }
        for axis in AXES.iter().take(D) {
            c.push(format!("{name}_extent_{axis}"));
        }
    }
    c.extend(sim.gauges().iter().map(|g| format!("p_{}", g.name)));
    c.extend(sim.meters().iter().map(|m| format!("q_{}", m.name)));
    c.extend(sim.meters().iter().map(|m| format!("vq_{}", m.name)));
    c.extend(
        sim.meters()
            .iter()
            .filter(|m| m.has_orifice())
            .map(|m| format!("goa_{}", m.name)),
    );
    c.extend(sim.cavities().iter().map(|v| format!("v_{}", v.name)));
    c.extend(sim.cavities().iter().map(|v| format!("vs_{}", v.name)));
    for s in sim.sources() {
        c.push(format!("s_{}", s.name));
        if s.windkessel_pressure().is_some() {
            c.push(format!("pc_{}", s.name));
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
        // No step yet: 0; a step that did not measure (never one a row is written for): NaN.
        info.map_or(0.0, |i| i.max_div.unwrap_or(f64::NAN)),
        sim.fluid().u.max_abs(),
        sim.fluid().u.max_abs() * sim.dt() / grid.h(),
    ];
    r.extend(ib_grid::ops::momentum(grid, &sim.fluid().u, rho));
    r.extend(sim.net_lagrangian_force());
    for b in sim.bodies() {
        if let Some(m) = b.structure.enclosed_measure(&b.x) {
            r.push(m);
        }
        r.extend(b.structure.extents(&b.x));
    }
    r.extend(sim.gauge_pressures());
    r.extend((0..sim.meters().len()).map(|k| sim.meter_flux(k)));
    r.extend((0..sim.meters().len()).map(|k| sim.meter_volume(k)));
    r.extend(
        sim.meters()
            .iter()
            .filter_map(|m| m.orifice_area(grid.h(), sim.bodies())),
    );
    r.extend((0..sim.cavities().len()).map(|k| sim.cavity_volume(k)));
    r.extend((0..sim.cavities().len()).map(|k| sim.cavity_sink_volume(k)));
    for s in sim.sources() {
        r.push(s.strength());
        r.extend(s.windkessel_pressure());
    }
    r
}
