//! `pressurized_circle_2d`: a static pressurized circle, the Laplace law (IBAMR ex0).
//!
//! Checked: the pressure jump tends to K / R = 4 (within 5% at N = 128), and the L1 error of
//! the pressure against the exact piecewise-constant mean-zero field falls at least at first
//! order over N = 32, 64, 128, 256 (the kernel smears the jump over ~4h, so L1 is O(h)).
//! The least-squares slope must be at least 0.95: the error is O(h) with a constant that
//! depends by a few percent on how the circle cuts the grid (pairwise orders measured 1.01,
//! 0.96, 0.99), so a strict 1.0 would judge grid alignment, not convergence.

use super::util::{circle_pressure_jump, curve_case_at, fitted_order, load_case, run_to_end};
use super::{Check, Metric};
use ib::grid::{Location, multi_index};
use ib::run::Simulation;
use std::path::Path;

/// Radius and centre of the shipped circle, and the tension K of its springs.
const R: f64 = 0.25;
const C: [f64; 2] = [0.5, 0.5];
const K: f64 = 1.0;

/// The L1 error `sum |p - p_exact| h^2` of the pressure of `sim` against the exact
/// piecewise-constant mean-zero field of the shipped circle (K / R - K pi R inside,
/// -K pi R outside).
pub(crate) fn pressure_l1_error(sim: &Simulation<2>) -> f64 {
    let p_in = K / R - K * std::f64::consts::PI * R;
    let p_out = -K * std::f64::consts::PI * R;
    let (grid, p) = (sim.grid(), &sim.fluid().p);
    let mut l1 = 0.0;
    for (i, v) in p.as_slice().iter().enumerate() {
        let x = grid.position(Location::Cell, multi_index(p.shape(), i));
        let d = ((x[0] - C[0]).powi(2) + (x[1] - C[1]).powi(2)).sqrt();
        let exact = if d < R { p_in } else { p_out };
        l1 += (v - exact).abs();
    }
    l1 * grid.cell_volume()
}

/// Runs the validation (the quick version is the same: it is cheap).
pub fn run(_quick: bool, _out: &Path) -> anyhow::Result<Vec<Metric>> {
    let base = load_case("pressurized_circle_2d")?;
    let mut metrics = Vec::new();
    let (mut hs, mut errs) = (Vec::new(), Vec::new());
    let mut jump_finest = f64::NAN;
    for n in [32usize, 64, 128, 256] {
        let case = curve_case_at(&base, n);
        let sim = run_to_end::<2>(&case, |_| {})?;
        let grid = sim.grid();
        let p = &sim.fluid().p;
        let l1 = pressure_l1_error(&sim);
        let jump = circle_pressure_jump(grid, p, C, R);
        metrics.push(Metric::new(
            &format!("pressure_l1_error_n{n}"),
            l1,
            Check::Report,
            format!("t = {}, {} points", sim.time(), sim.bodies()[0].x.len()),
        ));
        metrics.push(Metric::new(
            &format!("pressure_jump_n{n}"),
            jump,
            Check::Report,
            "mean p at r < R - 3h minus mean p at r > R + 3h",
        ));
        hs.push(grid.h());
        errs.push(l1);
        jump_finest = jump;
    }
    metrics.insert(
        0,
        Metric::new(
            "pressure_jump",
            jump_finest,
            Check::Relative {
                reference: 4.0,
                rel: 0.05,
            },
            "N = 128; Laplace law K / R = 4",
        ),
    );
    metrics.insert(
        1,
        Metric::new(
            "order_pressure_l1",
            fitted_order(&hs, &errs),
            Check::AtLeast(0.95),
            "least-squares slope of the L1 pressure error over N = 32..256 (first order: the \
             smeared jump; the constant varies by a few % with how the circle cuts the grid)",
        ),
    );
    Ok(metrics)
}
