//! `poiseuille_2d` and `channel_3d`: wall-bounded flows whose exact steady state the solver must
//! reproduce to round-off.
//!
//! Both steady states are parabolic profiles, which the second-order scheme with its quadratic
//! no-slip closure represents exactly, so the discrete steady state *is* the exact solution and
//! the error measures only how far the run is from steady and the solver tolerance.

use super::util::{load_case, run_to_end};
use super::{Check, Metric};
use ib::grid::{Grid, Location, multi_index};
use ib::ns::FluidState;
use std::path::Path;

/// Largest |u_0 - exact| over the x-faces and largest |u_d|, d > 0, relative to `scale`.
fn profile_errors<const D: usize>(
    grid: &Grid<D>,
    fluid: &FluidState<D>,
    exact: impl Fn([f64; D]) -> f64,
    scale: f64,
) -> (f64, f64) {
    let c = fluid.u.component(0);
    let mut e = 0.0f64;
    for (k, v) in c.as_slice().iter().enumerate() {
        let x = grid.position(Location::Face(0), multi_index(c.shape(), k));
        e = e.max((v - exact(x)).abs());
    }
    let cross = (1..D)
        .map(|d| fluid.u.component(d).max_abs())
        .fold(0.0, f64::max);
    (e / scale, cross / scale)
}

/// Plane Poiseuille flow between no-slip walls, driven by a body force.
pub fn run_poiseuille(_quick: bool, _out: &Path) -> anyhow::Result<Vec<Metric>> {
    let case = load_case("poiseuille_2d")?;
    let mut metrics = Vec::new();
    let sim = run_to_end::<2>(&case, |_| {})?;
    let (g, mu) = (case.body_force[0], case.fluid.viscosity.get());
    let peak = g / (8.0 * mu);
    let (e, cross) = profile_errors(
        sim.grid(),
        sim.fluid(),
        |x| g / (2.0 * mu) * x[1] * (1.0 - x[1]),
        peak,
    );
    let info = sim.last_step_info().copied();
    metrics.push(Metric::new(
        "max_relative_error",
        e,
        Check::AbsAtMost(1e-10),
        format!(
            "max |u - G y (1 - y) / (2 mu)| / u_max over the x-faces at t = {}, {}x{} cells",
            sim.time(),
            case.grid.cells[0],
            case.grid.cells[1]
        ),
    ));
    metrics.push(Metric::new(
        "max_cross_velocity",
        cross,
        Check::AbsAtMost(1e-10),
        "max |v| / u_max (exact: 0)",
    ));
    if let Some(info) = info {
        metrics.push(Metric::new(
            "max_divergence",
            info.max_div.unwrap_or(f64::NAN),
            Check::Report,
            "max |D u| after the last step (pressure solve tolerance 1e-10 relative)",
        ));
        metrics.push(Metric::new(
            "linear_iterations_last_step",
            info.linear_iterations as f64,
            Check::Report,
            "Krylov iterations of the last step (velocity + pressure solves)",
        ));
    }
    Ok(metrics)
}

/// A 3D channel with parabolic inflow, outflow and no-slip walls.
pub fn run_channel_3d(_quick: bool, _out: &Path) -> anyhow::Result<Vec<Metric>> {
    let case = load_case("channel_3d")?;
    let sim = run_to_end::<3>(&case, |_| {})?;
    let u = case.inflow[0].velocity.get();
    let mu = case.fluid.viscosity.get();
    let lx = case.grid.upper[0] - case.grid.lower[0];
    let (e, cross) = profile_errors(
        sim.grid(),
        sim.fluid(),
        |x| 4.0 * u * x[1] * (1.0 - x[1]),
        u,
    );
    let grid = sim.grid();
    let p = &sim.fluid().p;
    let dpdx = -8.0 * mu * u;
    let mut pe = 0.0f64;
    for (k, v) in p.as_slice().iter().enumerate() {
        let x = grid.position(Location::Cell, multi_index(p.shape(), k));
        pe = pe.max((v - dpdx * (x[0] - lx)).abs());
    }
    Ok(vec![
        Metric::new(
            "max_relative_error",
            e,
            Check::AbsAtMost(1e-8),
            format!(
                "max |u - 4 U y (1 - y)| / U at t = {} ({}x{}x{} cells; inflow x = 0, outflow x = {lx})",
                sim.time(),
                case.grid.cells[0],
                case.grid.cells[1],
                case.grid.cells[2]
            ),
        ),
        Metric::new(
            "max_cross_velocity",
            cross,
            Check::AbsAtMost(1e-8),
            "max |v|, |w| / U (exact: 0)",
        ),
        Metric::new(
            "max_pressure_error",
            pe / (8.0 * mu * u * lx),
            Check::AbsAtMost(1e-8),
            "max |p - 8 mu U (L - x)| relative to the pressure drop 8 mu U L",
        ),
    ])
}
