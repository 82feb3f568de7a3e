//! Limits on the size of a case, checked on load before anything is allocated: the number of
//! cells, of time steps and of Lagrangian points (structure points and tracer markers). A case
//! beyond them (a typo such as `cells: [1024, 1024, 1024]` or `dt: 1e-12`) is refused with its
//! size and the limit, instead of exhausting the memory or running for years.

use super::schema::{Case, ShapeSpec, TracerSpec};
use super::validate::{Problem, problem, shape_point_count, structure_problem};
use ib_structure::builders::MAX_REFINEMENT;

/// Most cells a grid may have: `2^27 = 512^3`.
pub const MAX_CELLS: usize = 1 << 27;
/// Most time steps a run may take.
pub const MAX_STEPS: f64 = 1e9;
/// Most Lagrangian points a case may have, structures and tracer markers together (tracer
/// bursts counted over the whole run): `2^24`, the limit of one shape builder.
pub const MAX_POINTS: usize = ib_structure::builders::MAX_POINTS;

/// Checks the cell count (`grid.cells` already has 2 or 3 entries).
pub fn validate_cells(case: &Case) -> Result<(), Problem> {
    let cells = &case.grid.cells;
    let total = cells.iter().try_fold(1usize, |acc, &n| acc.checked_mul(n));
    match total {
        Some(n) if n <= MAX_CELLS => Ok(()),
        _ => Err(problem(
            "grid.cells".into(),
            "cells",
            format!(
                "value {cells:?} gives {} cells; at most {MAX_CELLS} (512^3) are allowed",
                total.map_or("more than 2^64".to_string(), |n| n.to_string())
            ),
        )),
    }
}

/// Checks the number of time steps, `end_time / dt`.
pub fn validate_steps(case: &Case) -> Result<(), Problem> {
    let (dt, end) = (case.time.dt.get(), case.time.end_time.get());
    let steps = (end / dt).round();
    if steps <= MAX_STEPS {
        return Ok(());
    }
    Err(problem(
        "time.end_time".into(),
        "end_time",
        format!(
            "value {end} is {steps:e} time steps of dt = {dt}; at most {MAX_STEPS:e} steps are allowed"
        ),
    ))
}

/// Checks the refinement of icosphere shapes and the total number of Lagrangian points.
pub fn validate_points(case: &Case) -> Result<(), Problem> {
    let mut total = 0usize;
    for (i, s) in case.structures.iter().enumerate() {
        let at = structure_problem(i);
        if let ShapeSpec::Ellipsoid { refinement, .. } | ShapeSpec::Sphere { refinement, .. } =
            &s.shape
            && *refinement > MAX_REFINEMENT
        {
            return Err(at(
                "shape.refinement",
                "refinement",
                format!(
                    "value {refinement} is not allowed: at most {MAX_REFINEMENT} (10 4^m + 2 points at level m)"
                ),
            ));
        }
        total = total.saturating_add(shape_point_count(&s.shape));
        if total > MAX_POINTS {
            return Err(at(
                "shape",
                "shape",
                format!(
                    "places {} points, which makes {total} Lagrangian points in all; at most {MAX_POINTS} are allowed",
                    shape_point_count(&s.shape)
                ),
            ));
        }
    }
    if let Some(n) = heart_points(case) {
        total = total.saturating_add(n);
        if total > MAX_POINTS {
            return Err(problem(
                "heart.spacing".into(),
                "heart",
                format!(
                    "the heart at spacing {} would have about {n} points, which makes more Lagrangian points in all than the {MAX_POINTS} allowed: at most {MAX_POINTS} (its size is fixed by `heart.params`, in the case's length unit: enlarge the spacing, or the grid spacing h = {})",
                    crate::heart::params(case.heart.as_ref().unwrap(), case).spacing,
                    case.h()
                ),
            ));
        }
    }
    let end = case.time.end_time.get();
    for (i, t) in case.tracers.iter().enumerate() {
        let markers = match t {
            TracerSpec::Line { points, .. } => *points,
            TracerSpec::Bursts {
                points,
                first,
                every,
                ..
            } => {
                let bursts = if first.get() > end {
                    0.0
                } else {
                    ((end - first.get()) / every.get()).floor() + 1.0
                };
                let markers = bursts * *points as f64;
                if markers > MAX_POINTS as f64 {
                    usize::MAX
                } else {
                    markers as usize
                }
            }
            TracerSpec::Lattice { counts, .. } => counts
                .iter()
                .try_fold(1usize, |acc, &n| acc.checked_mul(n))
                .unwrap_or(usize::MAX),
        };
        total = total.saturating_add(markers);
        if total > MAX_POINTS {
            return Err(problem(
                format!("tracers[{i}]"),
                "tracers",
                format!(
                    "releases {} markers over the run, which makes more Lagrangian points in all than the {MAX_POINTS} allowed: at most {MAX_POINTS}",
                    if markers == usize::MAX {
                        "too many".to_string()
                    } else {
                        markers.to_string()
                    }
                ),
            ));
        }
    }
    Ok(())
}

/// About how many points the case's heart has, estimated before it is built (a heart whose
/// spacing is tiny against its size, in a domain far too small for it, would otherwise fill
/// the memory while it is built): the heart built at the coarsest spacing `spacing 2^m` its
/// features allow, its point count scaled by `4^m` (its parts are surfaces). `None` without
/// a heart or when its parameters are refused (the heart checks report that).
fn heart_points(case: &Case) -> Option<usize> {
    if case.dimension() != 3 {
        return None;
    }
    let mut coarse = crate::heart::params(case.heart.as_ref()?, case);
    coarse.validate().ok()?;
    let mut factor = 1.0f64;
    for _ in 0..64 {
        let mut q = coarse;
        q.spacing *= 2.0;
        if q.validate().is_err() {
            break;
        }
        coarse = q;
        factor *= 2.0;
    }
    let heart = ib_structure::builders::left_heart(&coarse).ok()?;
    let n0: usize = heart.parts().iter().map(|p| p.structure.len()).sum();
    let n = n0 as f64 * factor * factor;
    Some(if n >= usize::MAX as f64 {
        usize::MAX
    } else {
        n as usize
    })
}
