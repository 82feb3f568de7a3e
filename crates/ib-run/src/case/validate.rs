//! Checks across fields of a parsed case: dimensions, domain, kernel support, names, indices.

use super::schema::{
    Case, ForceSpec, InitialVelocity, ShapeSpec, SideSpec, TetherMotion, TracerSpec,
};
use super::validate_flow::{in_domain, sides};

/// One problem found in a case: the field path, a text to find it by in the source, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// Field path, e.g. `grid.cells[1]`.
    pub field: String,
    /// The key to look for in the source text (its first occurrence after `anchor`).
    pub key: &'static str,
    /// Index of the enclosing list entry whose occurrence to search from, as (key, n).
    pub anchor: Option<(&'static str, usize)>,
    /// The list the entry belongs to: the anchor is counted from the first occurrence of this
    /// key (`None`: from the start of the file).
    pub section: Option<&'static str>,
    /// The bad value and what is allowed.
    pub message: String,
}

pub(crate) fn problem(field: String, key: &'static str, message: String) -> Problem {
    Problem {
        field,
        key,
        anchor: None,
        section: None,
        message,
    }
}

/// Checks the case; returns the first problem found.
/// The problem builder of `structures[i]`: `at(field, key, message)` names
/// `structures[i].field` and anchors the message at the entry's name.
pub(super) fn structure_problem(i: usize) -> impl Fn(&str, &'static str, String) -> Problem {
    move |field, key, message| Problem {
        field: format!("structures[{i}].{field}"),
        key,
        anchor: Some(("name", i)),
        section: Some("structures"),
        message,
    }
}

pub fn validate(case: &Case) -> Result<(), Problem> {
    let d = case.grid.cells.len();
    if d != 2 && d != 3 {
        return Err(problem(
            "grid.cells".into(),
            "cells",
            format!("has {d} entries: the dimension must be 2 or 3"),
        ));
    }
    super::validate_size::validate_cells(case)?;
    let len = |field: String, key: &'static str, v: &[f64]| -> Result<(), Problem> {
        if v.len() != d {
            return Err(problem(
                field,
                key,
                format!("has {} entries, the case is {d}-dimensional", v.len()),
            ));
        }
        if let Some(x) = v.iter().find(|x| !x.is_finite()) {
            return Err(problem(field, key, format!("value {x} must be finite")));
        }
        Ok(())
    };
    len("grid.lower".into(), "lower", &case.grid.lower)?;
    len("grid.upper".into(), "upper", &case.grid.upper)?;
    let width = case.kernel.width();
    let mut h = Vec::with_capacity(d);
    for a in 0..d {
        let n = case.grid.cells[a];
        if n < width.max(2) {
            return Err(problem(
                format!("grid.cells[{a}]"),
                "cells",
                format!(
                    "value {n} is too small: the kernel {:?} spans {width} cells, so at least {} cells are needed",
                    case.kernel,
                    width.max(2)
                ),
            ));
        }
        let l = case.grid.upper[a] - case.grid.lower[a];
        if l <= 0.0 {
            return Err(problem(
                format!("grid.upper[{a}]"),
                "upper",
                format!(
                    "value {} must be greater than grid.lower[{a}] = {}",
                    case.grid.upper[a], case.grid.lower[a]
                ),
            ));
        }
        h.push(l / n as f64);
    }
    for a in 1..d {
        if ((h[a] - h[0]) / h[0]).abs() > 1e-10 {
            return Err(problem(
                format!("grid.cells[{a}]"),
                "cells",
                format!(
                    "gives spacing (upper - lower) / cells = {} on axis {a} but {} on axis 0: the spacing must be the same on every axis",
                    h[a], h[0]
                ),
            ));
        }
    }
    let flow_dim = match &case.initial_velocity {
        InitialVelocity::Rest => None,
        InitialVelocity::Uniform(v) => {
            len("initial_velocity".into(), "initial_velocity", v)?;
            check_uniform_velocity(case, v)?;
            None
        }
        InitialVelocity::TaylorGreen => Some(2),
        InitialVelocity::Abc => Some(3),
    };
    if let Some(want) = flow_dim {
        let two_pi = 2.0 * std::f64::consts::PI;
        let box_ok = (0..d).all(|a| {
            case.grid.lower[a].abs() < 1e-12 && (case.grid.upper[a] - two_pi).abs() < 1e-9
        });
        if want != d || !box_ok {
            return Err(problem(
                "initial_velocity".into(),
                "initial_velocity",
                format!(
                    "value {:?} is a {want}D flow on the box [0, 2 pi]^{want}; this case is {d}D on {:?}..{:?}",
                    case.initial_velocity, case.grid.lower, case.grid.upper
                ),
            ));
        }
    }
    if !case.body_force.is_empty() {
        len("body_force".into(), "body_force", &case.body_force)?;
    }
    super::validate_flow::validate_flow(case, d)?;
    super::validate_size::validate_steps(case)?;
    super::validate_size::validate_points(case)?;
    let dt = case.time.dt.get();
    let steps = (case.time.end_time.get() / dt).round();
    let end = case.time.end_time.get();
    if steps >= 1.0 && (steps * dt - end).abs() > 1e-9 * end {
        return Err(problem(
            "time.end_time".into(),
            "end_time",
            format!(
                "value {end} is not a whole number of time steps dt = {dt} ({} steps): choose end_time = k dt",
                end / dt
            ),
        ));
    }
    if steps < 1.0 {
        return Err(problem(
            "time.end_time".into(),
            "end_time",
            format!(
                "value {} is shorter than one time step dt = {dt}",
                case.time.end_time.get()
            ),
        ));
    }
    let inside = |x: &[f64]| in_domain(case, x);
    super::validate_heart::validate_heart(case, d)?;
    let mut names = super::validate_heart::reserved(case).0;
    for (i, s) in case.structures.iter().enumerate() {
        let at = structure_problem(i);
        if s.name.is_empty()
            || !s
                .name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_')
        {
            return Err(at(
                "name",
                "name",
                format!(
                    "value {:?} is not allowed: use letters, digits and '_'",
                    s.name
                ),
            ));
        }
        if ["fluid", "tracers", "diagnostics", "plan"].contains(&s.name.as_str()) {
            return Err(at(
                "name",
                "name",
                format!(
                    "value {:?} is reserved for other output files: choose another name",
                    s.name
                ),
            ));
        }
        if !names.insert(s.name.clone()) {
            return Err(at(
                "name",
                "name",
                format!(
                    "value {:?} is used twice (or is the name of a heart part): structure names must be unique",
                    s.name
                ),
            ));
        }
        let need_dim = |want: usize, what: &str| -> Result<(), Problem> {
            if d != want {
                Err(at(
                    "shape",
                    "shape",
                    format!("{what} is a {want}D shape but the case is {d}D"),
                ))
            } else {
                Ok(())
            }
        };
        let check_vec = |field: &str, key: &'static str, v: &[f64]| -> Result<(), Problem> {
            len(String::new(), key, v).map_err(|p| at(field, key, p.message))
        };
        let check_inside = |field: &str, key: &'static str, x: &[f64]| -> Result<(), Problem> {
            if inside(x) {
                Ok(())
            } else {
                Err(at(
                    field,
                    key,
                    format!(
                        "a structure point {x:?} lies outside the domain {:?}..{:?} along a bounded axis",
                        case.grid.lower, case.grid.upper
                    ),
                ))
            }
        };
        // The extreme points of an axis-aligned ellipse or ellipsoid must lie in the domain.
        let check_extremes = |center: &[f64], radii: &[f64]| -> Result<(), Problem> {
            for a in 0..center.len() {
                for sgn in [-1.0, 1.0] {
                    let mut x = center.to_vec();
                    x[a] += sgn * radii[a];
                    check_inside("shape", "shape", &x)?;
                }
            }
            Ok(())
        };
        match &s.shape {
            ShapeSpec::Ellipse {
                center, semi_axes, ..
            } => {
                need_dim(2, "Ellipse")?;
                check_vec("shape.center", "center", center)?;
                check_vec("shape.semi_axes", "semi_axes", semi_axes)?;
                if semi_axes.iter().any(|r| *r <= 0.0) {
                    return Err(at(
                        "shape.semi_axes",
                        "semi_axes",
                        format!("value {semi_axes:?} is not allowed: semi-axes must be positive"),
                    ));
                }
                check_extremes(center, semi_axes)?;
            }
            ShapeSpec::Circle { center, radius, .. } => {
                need_dim(2, "Circle")?;
                check_vec("shape.center", "center", center)?;
                check_extremes(center, &[radius.get(); 2])?;
            }
            ShapeSpec::Segment { start, end, points } => {
                check_vec("shape.start", "start", start)?;
                check_vec("shape.end", "end", end)?;
                if *points < 2 {
                    return Err(at(
                        "shape.points",
                        "points",
                        format!("value {points} is not allowed: a segment needs at least 2 points"),
                    ));
                }
                check_inside("shape.start", "start", start)?;
                check_inside("shape.end", "end", end)?;
            }
            ShapeSpec::Ellipsoid { center, radii, .. } => {
                need_dim(3, "Ellipsoid")?;
                check_vec("shape.center", "center", center)?;
                check_vec("shape.radii", "radii", radii)?;
                if radii.iter().any(|r| *r <= 0.0) {
                    return Err(at(
                        "shape.radii",
                        "radii",
                        format!("value {radii:?} is not allowed: radii must be positive"),
                    ));
                }
                check_extremes(center, radii)?;
            }
            ShapeSpec::Sphere { center, radius, .. } => {
                need_dim(3, "Sphere")?;
                check_vec("shape.center", "center", center)?;
                check_extremes(center, &[radius.get(); 3])?;
            }
            ShapeSpec::Points(points) => {
                for (k, x) in points.iter().enumerate() {
                    check_vec(&format!("shape.Points[{k}]"), "Points", x)?;
                    check_inside(&format!("shape.Points[{k}]"), "Points", x)?;
                }
            }
        }
        for (m, f) in s.forces.iter().enumerate() {
            if let ForceSpec::Tethers {
                motion: TetherMotion::Shake { amplitude, .. },
                ..
            } = f
            {
                check_vec(
                    &format!("forces[{m}].motion.amplitude"),
                    "amplitude",
                    amplitude,
                )?;
            }
            if let ForceSpec::Tethers { points, .. } = f {
                let n = shape_point_count(&s.shape);
                if let Some(&bad) = points.iter().find(|&&p| p >= n) {
                    return Err(at(
                        &format!("forces[{m}].points"),
                        "points",
                        format!(
                            "index {bad} is out of range: the structure has {n} points (indices 0..{n})"
                        ),
                    ));
                }
            }
        }
    }
    super::validate_loads::validate_loads(case, d)?;
    for (i, t) in case.tracers.iter().enumerate() {
        let (a, b) = match t {
            TracerSpec::Line { start, end, .. } | TracerSpec::Bursts { start, end, .. } => {
                (start, end)
            }
            TracerSpec::Lattice { lower, upper, .. } => (lower, upper),
        };
        len(format!("tracers[{i}]"), "tracers", a)?;
        len(format!("tracers[{i}]"), "tracers", b)?;
        if !inside(a) || !inside(b) {
            return Err(problem(
                format!("tracers[{i}]"),
                "tracers",
                format!("markers {a:?}..{b:?} reach outside the domain"),
            ));
        }
        if let TracerSpec::Lattice { counts, .. } = t
            && (counts.len() != d || counts.contains(&0))
        {
            return Err(problem(
                format!("tracers[{i}].counts"),
                "counts",
                format!("value {counts:?} must have {d} positive entries"),
            ));
        }
    }
    let out = &case.output;
    for (field, key, v) in [
        ("output.interval", "interval", Some(out.interval)),
        ("output.vtk_interval", "vtk_interval", out.vtk_interval),
    ] {
        if v == Some(0) {
            return Err(problem(
                field.into(),
                key,
                "value 0 is not allowed: give the number of steps between two outputs, at least 1"
                    .into(),
            ));
        }
    }
    Ok(())
}

/// A uniform initial velocity may not flow through a wall.
fn check_uniform_velocity(case: &Case, v: &[f64]) -> Result<(), Problem> {
    let wall = |s: SideSpec| matches!(s, SideSpec::NoSlip | SideSpec::FreeSlip);
    for (a, &c) in v.iter().enumerate() {
        if c != 0.0 && sides(case, a).is_some_and(|(l, u)| wall(l) || wall(u)) {
            return Err(problem(
                format!("initial_velocity[{a}]"),
                "initial_velocity",
                format!("value {c} flows through a wall of axis {a}; it must be 0"),
            ));
        }
    }
    Ok(())
}

/// Number of points a shape places (`usize::MAX` if it does not fit).
pub fn shape_point_count(shape: &ShapeSpec) -> usize {
    match shape {
        ShapeSpec::Ellipse { points, .. } | ShapeSpec::Circle { points, .. } => points.get(),
        ShapeSpec::Segment { points, .. } => *points,
        ShapeSpec::Ellipsoid { refinement, .. } | ShapeSpec::Sphere { refinement, .. } => {
            // Saturating: a refinement beyond the builder's limit is refused on load.
            4usize
                .saturating_pow(u32::try_from(*refinement).unwrap_or(u32::MAX))
                .saturating_mul(10)
                .saturating_add(2)
        }
        ShapeSpec::Points(p) => p.len(),
    }
}
