//! Momentum balance on a periodic grid: the fluid's momentum changes by exactly `dt` times the
//! net Lagrangian force of the step (the tethers' pull; internal elastic forces cancel), with the
//! conservative upwind advection and a source–sink pair in the flow, so neither advection nor
//! the sources create momentum.

use ib_grid::ops::momentum;
use ib_run::build;
use ib_run::case::parse;
use std::path::Path;

const CASE: &str = r#"Case(
    name: "momentum",
    grid: (cells: [32, 32], lower: [0.0, 0.0], upper: [1.0, 1.0]),
    fluid: (density: 1.3, viscosity: 0.02, advection: Upwind3),
    time: (dt: 2.0e-4, end_time: 0.02),
    structures: [(
        name: "ring",
        shape: Ellipse(center: [0.5, 0.5], semi_axes: [0.15, 0.25], points: 120),
        forces: [
            Springs(stiffness: 200.0, rest_length: Zero),
            Tethers(points: [0, 30], stiffness: 500.0,
                    motion: Shake(amplitude: [0.02, 0.01], period: 0.01, cycles: 2.0)),
        ],
    )],
    sources: [(name: "in", position: [0.3, 0.7], strength: Constant(0.4)),
              (name: "out", position: [0.7, 0.3], strength: Constant(-0.4))],
)"#;

#[test]
fn the_fluid_momentum_changes_by_the_net_lagrangian_force_only() {
    let case = parse(CASE, Path::new("momentum.ron")).unwrap_or_else(|e| panic!("{e}"));
    let mut sim = build::<2>(&case).unwrap();
    let rho = 1.3;
    let dt = sim.dt();
    let mut before = momentum(sim.grid(), &sim.fluid().u, rho);
    let mut largest_force = 0.0_f64;
    for _ in 0..100 {
        sim.step().unwrap();
        let after = momentum(sim.grid(), &sim.fluid().u, rho);
        let f = sim.net_lagrangian_force();
        for d in 0..2 {
            let change = after[d] - before[d];
            assert!(
                (change - dt * f[d]).abs() <= 1e-12 * (1.0 + (dt * f[d]).abs()),
                "axis {d} at step {}: momentum change {change:e}, dt * net force {:e}",
                sim.step_index(),
                dt * f[d]
            );
            largest_force = largest_force.max(f[d].abs());
        }
        before = after;
    }
    // The shaken tethers pull: the balance is not the trivial 0 = 0.
    assert!(largest_force > 1.0, "net force {largest_force}");
}
