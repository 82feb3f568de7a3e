//! `sphere_membrane_3d`: an ellipsoidal membrane relaxing to a sphere of the same volume.
//!
//! Checked: the enclosed volume drifts by less than 1% over the run (N = 64), and the final
//! shape approaches the sphere of the conserved volume (mean radius within 1% of 0.25).

use super::util::{centroid, load_case, positive, radii, run_to_end};
use super::{Check, Metric};
use ib::run::case::ShapeSpec;
use std::path::Path;

/// Runs the validation; quick: N = 32, icosphere refinement 4, a fifth of the time.
pub fn run(quick: bool, _out: &Path) -> anyhow::Result<Vec<Metric>> {
    let mut case = load_case("sphere_membrane_3d")?;
    if quick {
        case.grid.cells = vec![32; 3];
        case.time.dt = positive(case.time.dt.get() * 2.0);
        case.time.end_time = positive(0.1);
        if let ShapeSpec::Ellipsoid { refinement, .. } = &mut case.structures[0].shape {
            *refinement = 4;
        }
    }
    case.output.vtk = false;
    let n = case.grid.cells[0];
    let sim = run_to_end::<3>(&case, |_| {})?;
    let body = &sim.bodies()[0];
    let v0 = body
        .structure
        .enclosed_measure(body.structure.points())
        .expect("closed surface");
    let v1 = body
        .structure
        .enclosed_measure(&body.x)
        .expect("closed surface");
    let r0 = radii(body.structure.points(), centroid(body.structure.points()));
    let r1 = radii(&body.x, centroid(&body.x));
    let aspher = |r: &[f64]| {
        let mean = r.iter().sum::<f64>() / r.len() as f64;
        (r.iter().cloned().fold(f64::MIN, f64::max) - r.iter().cloned().fold(f64::MAX, f64::min))
            / mean
    };
    let mean_r1 = r1.iter().sum::<f64>() / r1.len() as f64;
    let r_eq = (3.0 * v0 / (4.0 * std::f64::consts::PI)).cbrt();
    Ok(vec![
        Metric::new(
            "volume_drift",
            (v1 - v0) / v0,
            Check::AbsAtMost(0.01),
            format!(
                "relative change of the enclosed volume, N = {n}, V0 = {v0:.6e}, t = {}",
                sim.time()
            ),
        ),
        Metric::new(
            "final_radius",
            mean_r1,
            Check::Relative {
                reference: r_eq,
                rel: 0.01,
            },
            "mean distance of the points from their centroid vs the radius of the initial volume",
        ),
        Metric::new(
            "asphericity_initial",
            aspher(&r0),
            Check::Report,
            "(max - min radius) / mean radius at t = 0",
        ),
        Metric::new(
            "asphericity_final",
            aspher(&r1),
            Check::Report,
            "(max - min radius) / mean radius at the end",
        ),
    ])
}
