//! `membrane_2d`: an elastic membrane relaxing from an ellipse to a circle (IBAMR ex1).
//!
//! Checked: the final shape is a circle of the conserved area (radius 0.25 within 1%), the
//! pressure jump across it tends to the Laplace value kappa / R = 4 (within 5%), and the area
//! drift is reported.

use super::util::{centroid, load_case, radii, run_to_end};
use super::{Check, Metric};
use crate::validate::util::circle_pressure_jump;
use std::path::Path;

/// End time of the validation run: about 11 half periods of the shape oscillation.
const RELAXED_TIME: f64 = 3.0;

/// Runs the validation; quick: N = 64 instead of 128.
pub fn run(quick: bool, _out: &Path) -> anyhow::Result<Vec<Metric>> {
    let mut case = load_case("membrane_2d")?;
    if quick {
        super::util::refine_curve_case(&mut case, 0.5);
    }
    // IBAMR stops at t = 0.55, mid-way through the second oscillation (period about 0.55,
    // amplitude falling by about a third per half period); run until it has relaxed.
    case.time.end_time = super::util::positive(RELAXED_TIME);
    case.output.vtk = false;
    let n = case.grid.cells[0];
    let r_eq = 0.25;
    let sim = run_to_end::<2>(&case, |_| {})?;
    let body = &sim.bodies()[0];
    let a0 = body
        .structure
        .enclosed_measure(body.structure.points())
        .expect("closed curve");
    let a1 = body
        .structure
        .enclosed_measure(&body.x)
        .expect("closed curve");
    let c = centroid(&body.x);
    let r = radii(&body.x, c);
    let mean_r = r.iter().sum::<f64>() / r.len() as f64;
    let spread =
        r.iter().cloned().fold(f64::MIN, f64::max) - r.iter().cloned().fold(f64::MAX, f64::min);
    let jump = circle_pressure_jump(sim.grid(), &sim.fluid().p, c, mean_r);
    Ok(vec![
        Metric::new(
            "final_radius",
            mean_r,
            Check::Relative {
                reference: r_eq,
                rel: 0.01,
            },
            format!(
                "mean distance of the {} points from their centroid, N = {n}, t = {}",
                body.x.len(),
                sim.time()
            ),
        ),
        Metric::new(
            "final_roundness",
            spread / mean_r,
            Check::AbsAtMost(0.02),
            "(max - min radius) / mean radius at the end: every point within 1% of a circle",
        ),
        Metric::new(
            "pressure_jump",
            jump,
            Check::Relative {
                reference: 4.0,
                rel: 0.05,
            },
            "mean p at r < R - 3h minus mean p at r > R + 3h; Laplace law kappa / R = 4",
        ),
        Metric::new(
            "area_drift",
            (a1 - a0) / a0,
            Check::Report,
            format!("relative change of the enclosed area, A0 = {a0:.6}"),
        ),
    ])
}
