//! Taylor–Green validations: the velocity error of the exact periodic Navier–Stokes solution
//! over three grids, with dt proportional to h, must fall at second order.

use super::util::{face_l2_error, fitted_order, load_case, positive, run_to_end};
use super::{Check, Metric};
use ib::run::Simulation;
use ib::run::case::Case;
use std::path::Path;

/// The shipped case `base` on `n^D` cells with the time step `dt_scale` times the shipped one
/// scaled by h (dt ~ h: the CFL number of the shipped case), run to `end`, without output.
pub(crate) fn case_at<const D: usize>(base: &Case, n: usize, dt_scale: f64, end: f64) -> Case {
    let n0 = base.grid.cells[0] as f64;
    let mut case = base.clone();
    case.grid.cells = vec![n; D];
    case.time.dt = positive(dt_scale * base.time.dt.get() * n0 / n as f64);
    case.time.end_time = positive(end);
    case.output.vtk = false;
    case
}

/// Discrete L2 velocity error of `sim` against the exact solution of `case` at its time.
pub(crate) fn velocity_error<const D: usize>(case: &Case, sim: &Simulation<D>) -> f64 {
    let nu = case.fluid.viscosity.get() / case.fluid.density.get();
    let (rho, t) = (case.fluid.density.get(), sim.time());
    let init = &case.initial_velocity;
    face_l2_error(sim.grid(), &sim.fluid().u, |x| {
        ib::run::exact_velocity(init, nu, rho, x, t).expect("a flow with an exact solution")
    })
}

fn run<const D: usize>(name: &str, grids: &[usize], quick: bool) -> anyhow::Result<Vec<Metric>> {
    let base = load_case(name)?;
    let end = if quick { 0.5 } else { base.time.end_time.get() };
    let (mut hs, mut errs) = (Vec::new(), Vec::new());
    let mut metrics = Vec::new();
    for &n in grids {
        let case = case_at::<D>(&base, n, 1.0, end);
        let sim = run_to_end::<D>(&case, |_| {})?;
        let err = velocity_error(&case, &sim);
        metrics.push(Metric::new(
            &format!("velocity_l2_error_n{n}"),
            err,
            Check::Report,
            format!("t = {}, dt = {:.4e}", sim.time(), case.time.dt.get()),
        ));
        hs.push(sim.grid().h());
        errs.push(err);
    }
    let order = fitted_order(&hs, &errs);
    metrics.insert(
        0,
        Metric::new(
            "order_velocity",
            order,
            Check::AtLeast(1.9),
            format!("least-squares slope over N = {grids:?}, dt ~ h"),
        ),
    );
    Ok(metrics)
}

/// 2D: N = 32, 64, 128 (quick: 16, 32, 64).
pub fn run_2d(quick: bool, _out: &Path) -> anyhow::Result<Vec<Metric>> {
    let grids: &[usize] = if quick { &[16, 32, 64] } else { &[32, 64, 128] };
    run::<2>("taylor_green_2d", grids, quick)
}

/// 3D: N = 16, 32, 64 (quick: 8, 16, 32).
pub fn run_3d(quick: bool, _out: &Path) -> anyhow::Result<Vec<Metric>> {
    let grids: &[usize] = if quick { &[8, 16, 32] } else { &[16, 32, 64] };
    run::<3>("taylor_green_3d", grids, quick)
}
