//! Checks of the flow setup of a case: boundaries, inflow sides, gravity, mass, solver choice.

use super::schema::{AxisBoundary, Case, End, MassMethod, SideSpec, SolverChoice};
use super::validate::{Problem, problem};

/// The sides `(lower, upper)` of axis `a` of the case (`None`: periodic).
pub fn sides(case: &Case, a: usize) -> Option<(SideSpec, SideSpec)> {
    match case
        .grid
        .boundary
        .get(a)
        .copied()
        .unwrap_or(AxisBoundary::Periodic)
    {
        AxisBoundary::Periodic => None,
        AxisBoundary::Walls(s) => Some((s, s)),
        AxisBoundary::Sides { lower, upper } => Some((lower, upper)),
    }
}

/// Whether the point `x` (one finite entry per axis) lies in the domain: within
/// `grid.lower..=grid.upper` along every bounded axis. Along a periodic axis every coordinate
/// is in the domain: a point and its periodic images spread and interpolate identically, so a
/// structure may straddle the periodic boundary with unwrapped, continuous coordinates.
pub fn in_domain(case: &Case, x: &[f64]) -> bool {
    (0..x.len()).all(|a| {
        sides(case, a).is_none() || (x[a] >= case.grid.lower[a] && x[a] <= case.grid.upper[a])
    })
}

/// True if some structure spreads its mass onto the grid.
pub fn spreads_mass(case: &Case) -> bool {
    case.structures
        .iter()
        .any(|s| matches!(s.mass.as_ref().map(|m| m.method), Some(MassMethod::Spread)))
}

/// Checks boundaries, inflow, gravity, mass and the solver choice; `d` is the dimension.
pub fn validate_flow(case: &Case, d: usize) -> Result<(), Problem> {
    let b = &case.grid.boundary;
    if !b.is_empty() && b.len() != d {
        return Err(problem(
            "grid.boundary".into(),
            "boundary",
            format!("has {} entries, the case is {d}-dimensional", b.len()),
        ));
    }
    if !case.gravity.is_empty() {
        if case.gravity.len() != d {
            return Err(problem(
                "gravity".into(),
                "gravity",
                format!(
                    "has {} entries, the case is {d}-dimensional",
                    case.gravity.len()
                ),
            ));
        }
        if let Some(g) = case.gravity.iter().find(|g| !g.is_finite()) {
            return Err(problem(
                "gravity".into(),
                "gravity",
                format!("value {g} must be finite"),
            ));
        }
    }
    let mut given = vec![[false; 2]; d];
    for (i, f) in case.inflow.iter().enumerate() {
        let field = |name: &str| format!("inflow[{i}].{name}");
        if f.axis >= d {
            return Err(problem(
                field("axis"),
                "axis",
                format!(
                    "value {} is not an axis of this {d}-dimensional case",
                    f.axis
                ),
            ));
        }
        let upper = f.side == End::Upper;
        let side = sides(case, f.axis).map(|(l, u)| if upper { u } else { l });
        if side != Some(SideSpec::Inflow) {
            return Err(problem(
                field("side"),
                "side",
                format!(
                    "value {:?} of axis {} is {}, not an Inflow side of grid.boundary",
                    f.side,
                    f.axis,
                    side.map_or("periodic".to_string(), |s| format!("{s:?}"))
                ),
            ));
        }
        if std::mem::replace(&mut given[f.axis][upper as usize], true) {
            return Err(problem(
                field("side"),
                "side",
                format!("side {:?} of axis {} is given twice", f.side, f.axis),
            ));
        }
    }
    for (a, g) in given.iter().enumerate() {
        if let Some((l, u)) = sides(case, a) {
            for (upper, s) in [(false, l), (true, u)] {
                if s == SideSpec::Inflow && !g[upper as usize] {
                    return Err(problem(
                        format!("grid.boundary[{a}]"),
                        "boundary",
                        format!(
                            "the {} side of axis {a} is Inflow but no `inflow` entry gives its velocity",
                            if upper { "upper" } else { "lower" }
                        ),
                    ));
                }
            }
        }
    }
    let bounded = (0..d).any(|a| sides(case, a).is_some());
    if case.fluid.solver == SolverChoice::PeriodicFft && (bounded || spreads_mass(case)) {
        return Err(problem(
            "fluid.solver".into(),
            "solver",
            format!(
                "value PeriodicFft cannot run this case: it needs every axis periodic and a uniform density, but {}; use Multigrid or Auto",
                if bounded {
                    "grid.boundary has a bounded axis"
                } else {
                    "a structure spreads its mass"
                }
            ),
        ));
    }
    Ok(())
}
