//! Checks of a case's `heart` section: dimension, centre, spacing, the builder's parameters,
//! the laws' time functions, and names the heart reserves.

use super::schema::{Case, SourceLawSpec};
use super::validate::Problem;
use crate::heart::{CAVITIES, GAUGES, METERS, PART_NAMES, SINK, params, vein_source};
use ib_structure::builders::heart::HeartError;
use std::collections::HashSet;

fn at(field: String, key: &'static str, message: String) -> Problem {
    Problem {
        field,
        key,
        anchor: None,
        section: Some("heart"),
        message,
    }
}

/// Checks the heart section of a case of dimension `d`, if it has one.
pub fn validate_heart(case: &Case, d: usize) -> Result<(), Problem> {
    let Some(spec) = &case.heart else {
        return Ok(());
    };
    if d != 3 {
        return Err(Problem {
            section: None,
            ..at(
                "heart".into(),
                "heart",
                format!("is a 3D model but the case is {d}D"),
            )
        });
    }
    if let Some(c) = &spec.center {
        if c.len() != 3 || c.iter().any(|x| !x.is_finite()) {
            return Err(at(
                "heart.center".into(),
                "center",
                format!("value {c:?} is not allowed: give 3 finite coordinates"),
            ));
        }
        let (lo, hi) = (&case.grid.lower, &case.grid.upper);
        if (0..3).any(|a| c[a] <= lo[a] || c[a] >= hi[a]) {
            return Err(at(
                "heart.center".into(),
                "center",
                format!("value {c:?} lies outside the domain {lo:?}..{hi:?}"),
            ));
        }
    }
    let h = case.h();
    let p = params(spec, case);
    if p.spacing > h {
        return Err(at(
            "heart.spacing".into(),
            "spacing",
            format!(
                "value {} is larger than the grid spacing h = {h}: the sheets would leak (use h/2 = {})",
                p.spacing,
                0.5 * h
            ),
        ));
    }
    if p.spacing < 0.125 * h {
        return Err(at(
            "heart.spacing".into(),
            "spacing",
            format!(
                "value {} is smaller than h/8 = {}: allowed is h/8 <= spacing <= h (the default h/2 already keeps the sheets tight; finer would multiply the points by (h/2 / spacing)^2)",
                p.spacing,
                0.125 * h
            ),
        ));
    }
    p.validate().map_err(|e| match &e {
        HeartError::InvalidParameter { field, .. } | HeartError::Geometry { field, .. } => {
            at(format!("heart.params.{field}"), "params", format!("{e}"))
        }
        _ => at("heart.params".into(), "params", format!("{e}")),
    })?;
    for (field, law) in [("heart.veins", &spec.veins), ("heart.aorta", &spec.aorta)] {
        let (name, f) = match law {
            SourceLawSpec::Reservoir { pressure, .. } => ("pressure", pressure),
            SourceLawSpec::Windkessel {
                venous_pressure, ..
            } => ("venous_pressure", venous_pressure),
        };
        f.validate().map_err(|e| {
            at(
                format!("{field}.{name}"),
                if field.ends_with("veins") {
                    "veins"
                } else {
                    "aorta"
                },
                format!("value {f:?}: {e}"),
            )
        })?;
    }
    Ok(())
}

/// The names the heart adds: structures, and the diagnostics columns of its loads and
/// cavities (empty without a heart). The checks of the case's own names start from these.
pub fn reserved(case: &Case) -> (HashSet<String>, HashSet<String>) {
    let (mut structures, mut columns) = (HashSet::new(), HashSet::new());
    let Some(spec) = &case.heart else {
        return (structures, columns);
    };
    for s in PART_NAMES {
        structures.insert(s.to_string());
        for suffix in ["extent_x", "extent_y", "extent_z"] {
            columns.insert(format!("{s}_{suffix}"));
        }
    }
    for g in GAUGES {
        columns.insert(format!("p_{g}"));
    }
    for m in METERS {
        columns.insert(format!("q_{m}"));
        columns.insert(format!("vq_{m}"));
        columns.insert(format!("goa_{m}"));
    }
    for v in CAVITIES {
        columns.insert(format!("v_{v}"));
        columns.insert(format!("vs_{v}"));
    }
    let mut sources = vec![SINK.to_string()];
    sources.extend((0..spec.params.pulmonary_veins.count).map(vein_source));
    for s in sources {
        columns.insert(format!("s_{s}"));
        columns.insert(format!("pc_{s}"));
    }
    (structures, columns)
}
