//! Loads in case files: the old `strength` form still loads, the new forms parse and build,
//! bad values are refused with the field, the value and the line, and the pressure is
//! computed every step only when a pressure law needs it.

use ib_run::case::{Case, SourceLawSpec, parse};
use ib_run::loads::SourceLaw;
use ib_run::output::read_csv;
use ib_run::plan::PressureSchedule;
use ib_run::{BuildError, RunOptions, Silent, build, run_built_with};
use ib_structure::TimeFunction;
use std::path::Path;

const BASE: &str = r#"Case(
    name: "loads",
    grid: (cells: [16, 16, 16], lower: [0.0, 0.0, 0.0], upper: [1.0, 1.0, 1.0]),
    fluid: (density: 1.0, viscosity: 0.1, advection: None),
    time: (dt: 0.01, end_time: 0.2),
    structures: [
        (name: "heart", shape: Sphere(center: [0.5, 0.5, 0.5], radius: 0.2, refinement: 1)),
    ],
    LOADS
    output: (interval: 5, vtk: false),
)"#;

/// The example of `ib_run::case::schema_loads`, in a whole case.
const EXAMPLE: &str = r#"
    sources: [
        // The old form: a prescribed strength Q(t).
        (name: "jet", position: [0.5, 0.5, 0.5], strength: Constant(0.1)),
        // A vein fed by a reservoir at venous pressure: Q = (P(t) - p) / R.
        (name: "vein", position: [0.3, 0.5, 0.5],
         law: Reservoir(pressure: Constant(10.0), resistance: 50.0)),
        // An aorta loaded by a three-element Windkessel.
        (name: "aorta", position: [0.7, 0.5, 0.5],
         law: Windkessel(proximal_resistance: 5.0, distal_resistance: 100.0,
                         compliance: 0.01, initial_pressure: 80.0)),
    ],
    gauges: [(name: "lv", position: [0.5, 0.4, 0.5])],
    meters: [
        Disc(name: "mitral", center: [0.4, 0.5, 0.5], normal: [1.0, 0.0, 0.0], radius: 0.1),
        Ring(name: "valve", structure: "heart", points: [3, 4, 5, 6, 7, 8]),
    ],
"#;

fn with(loads: &str) -> Result<Case, String> {
    parse(&BASE.replace("LOADS", loads), Path::new("loads.ron")).map_err(|e| e.to_string())
}

#[test]
fn the_old_strength_form_loads_unchanged() {
    let c = with(r#"sources: [(name: "q", position: [0.5, 0.5, 0.5], strength: Constant(0.1))],"#)
        .unwrap();
    assert_eq!(c.sources[0].strength, Some(TimeFunction::Constant(0.1)));
    assert!(c.sources[0].law.is_none());
    let sim = build::<3>(&c).unwrap();
    assert_eq!(
        sim.sources()[0].law,
        SourceLaw::Prescribed(TimeFunction::Constant(0.1))
    );
    assert!(!sim.pressure_every_step());
}

#[test]
fn the_documented_example_parses_builds_and_names_its_columns() {
    let c = with(EXAMPLE).unwrap();
    assert!(matches!(
        c.sources[2].law,
        Some(SourceLawSpec::Windkessel {
            venous_pressure: TimeFunction::Constant(0.0),
            ..
        })
    ));
    let sim = build::<3>(&c).unwrap();
    assert!(sim.pressure_every_step());
    assert_eq!(
        sim.source("aorta").unwrap().windkessel_pressure(),
        Some(80.0)
    );
    let cols = ib_run::diagnostics::columns(&sim);
    let tail: Vec<&str> = cols
        .iter()
        .rev()
        .take(10)
        .rev()
        .map(|s| s.as_str())
        .collect();
    assert_eq!(
        tail,
        [
            "p_lv",
            "q_mitral",
            "q_valve",
            "vq_mitral",
            "vq_valve",
            "goa_valve",
            "s_jet",
            "s_vein",
            "s_aorta",
            "pc_aorta"
        ]
    );
    let plan = sim.plan().to_string();
    for want in [
        "vein: Reservoir (R = 50), SelfCorrected coupling",
        "aorta: Windkessel (R_p = 5, R_d = 100, C = 0.01), SelfCorrected coupling",
        "jet: prescribed Q(t)",
        "pressure       every step (pressure-law sources read the lagged pressure",
        "gauges         lv (read at outputs)",
        "meters         mitral: Disc (radius 0.1); valve: Ring on `heart` (6 points",
    ] {
        assert!(plan.contains(want), "missing {want:?} in\n{plan}");
    }
}

#[test]
fn bad_loads_are_refused_with_the_field_the_value_and_the_line() {
    let cases: &[(&str, &str, &str)] = &[
        (
            r#"gauges: [(name: "a", position: [0.5, 0.5, 0.5]),
               (name: "a", position: [0.2, 0.5, 0.5])],"#,
            "gauges[1].name",
            "\"a\" is used twice",
        ),
        (
            r#"gauges: [(name: "lv", position: [0.5, 0.5, 0.5]),
               (name: "rv", position: [0.2, 1.5, 0.5])],"#,
            // Accepted: on the periodic axis y = 1.5 is the periodic image of y = 0.5.
            "",
            "",
        ),
        (
            r#"gauges: [(name: "left ventricle", position: [0.5, 0.5, 0.5])],"#,
            "gauges[0].name",
            "\"left ventricle\" is not allowed: use letters, digits and '_'",
        ),
        (
            r#"sources: [(name: "q", position: [0.5, 0.5, 0.5], strength: Constant(1.0),
                 law: Reservoir(pressure: Constant(1.0), resistance: 1.0))],"#,
            "sources[0].law",
            "give one of them",
        ),
        (
            r#"sources: [(name: "q", position: [0.5, 0.5, 0.5])],"#,
            "sources[0].strength",
            "is missing",
        ),
        (
            r#"sources: [(name: "q", position: [0.5, 0.5, 0.5], strength: Constant(1.0), coupling: Lagged)],"#,
            "sources[0].coupling",
            "value Lagged is only allowed with a pressure `law`",
        ),
        (
            r#"sources: [(name: "q", position: [0.5, 0.5, 0.5],
                 law: Reservoir(pressure: Sinusoid(mean: 1.0, amplitude: 1.0, period: 0.0, phase: 0.0), resistance: 1.0))],"#,
            "sources[0].law.pressure",
            "Sinusoid.period = 0 is not allowed",
        ),
        (
            r#"meters: [Ring(name: "v", structure: "hart", points: [0, 1, 2])],"#,
            "meters[0].structure",
            "value \"hart\" is not a structure of the case (structures: [\"heart\"])",
        ),
        (
            r#"meters: [Ring(name: "v", structure: "heart", points: [0, 1, 42])],"#,
            "meters[0].points",
            "index 42 is out of range: structure \"heart\" has 42 points",
        ),
        (
            r#"meters: [Ring(name: "v", structure: "heart", points: [0, 1, 0])],"#,
            "meters[0].points",
            "index 0 is given twice",
        ),
        (
            r#"meters: [Ring(name: "v", structure: "heart", points: [0, 1])],"#,
            "meters[0].points",
            "a ring needs at least 3 points in 3D",
        ),
        (
            r#"meters: [Disc(name: "d", center: [0.5, 0.5, 0.5], normal: [0.0, 0.0, 0.0], radius: 0.1)],"#,
            "meters[0].normal",
            "the normal must be nonzero",
        ),
        (
            r#"meters: [Disc(name: "d", center: [0.5, 0.5, 0.5], normal: [1.0, 0.0], radius: 0.1)],"#,
            "meters[0].normal",
            "has 2 entries, the case is 3-dimensional",
        ),
        (
            r#"gauges: [(name: "heart", position: [0.5, 0.5, 0.5])],
               meters: [Disc(name: "heart", center: [0.5, 0.5, 0.5], normal: [1.0, 0.0, 0.0], radius: 0.1)],"#,
            "",
            "",
        ),
    ];
    for (loads, field, message) in cases {
        match with(loads) {
            Ok(_) if field.is_empty() => {} // distinct columns p_heart and q_heart
            Ok(_) => panic!("accepted: {loads}"),
            Err(e) => {
                assert!(
                    e.contains(&format!("field `{field}`")) && e.contains(message),
                    "{loads}\n  gave: {e}"
                );
            }
        }
    }
    // The line of the second gauge's position (refused with a wall along y): the base has
    // LOADS on line 9.
    let walls = BASE.replace(
        "upper: [1.0, 1.0, 1.0])",
        "upper: [1.0, 1.0, 1.0], boundary: [Periodic, Walls(NoSlip), Periodic])",
    );
    let e = parse(&walls.replace("LOADS", cases[1].0), Path::new("loads.ron"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("gauges[1].position") && e.contains("outside the domain"),
        "{e}"
    );
    assert!(e.starts_with("loads.ron:10:29:"), "{e}");
}

#[test]
fn bounded_sides_keep_gauges_sources_and_discs_clear_of_the_walls() {
    let walls = BASE.replace(
        "upper: [1.0, 1.0, 1.0])",
        "upper: [1.0, 1.0, 1.0], boundary: [Periodic, Walls(NoSlip), Periodic])",
    );
    let try_loads = |loads: &str| {
        parse(&walls.replace("LOADS", loads), Path::new("w.ron")).map_err(|e| e.to_string())
    };
    // IB4 needs 2 h = 0.125 from the walls at y = 0 and y = 1.
    let e = try_loads(r#"gauges: [(name: "g", position: [0.5, 0.1, 0.5])],"#).unwrap_err();
    assert!(
        e.contains("gauges[0].position") && e.contains("closer than 0.125"),
        "{e}"
    );
    let e =
        try_loads(r#"sources: [(name: "s", position: [0.5, 0.9, 0.5], strength: Constant(1.0))],"#)
            .unwrap_err();
    assert!(
        e.contains("sources[0].position") && e.contains("keep it within 0.125..0.875"),
        "{e}"
    );
    // A source spread over a ball: the ball keeps the clearance too (0.3 - 0.125 of room).
    let ball = |r: f64| {
        try_loads(&format!(
            r#"sources: [(name: "s", position: [0.5, 0.3, 0.5], radius: {r:?}, strength: Constant(1.0))],"#
        ))
    };
    assert!(ball(0.17).is_ok());
    let e = ball(0.2).unwrap_err();
    assert!(
        e.contains("sources[0].radius") && e.contains("value 0.2 reaches closer than 0.125"),
        "{e}"
    );
    let e = try_loads(
        r#"meters: [Disc(name: "d", center: [0.5, 0.5, 0.5], normal: [1.0, 0.0, 0.0], radius: 0.4)],"#,
    )
    .unwrap_err();
    assert!(
        e.contains("meters[0].radius") && e.contains("makes the disc reach"),
        "{e}"
    );
    // Along the disc's normal it may come as close as its centre allows.
    try_loads(
        r#"meters: [Disc(name: "d", center: [0.5, 0.5, 0.5], normal: [0.0, 1.0, 0.0], radius: 0.45)],"#,
    )
    .unwrap();
}

#[test]
fn a_lagged_source_below_the_stability_limit_is_refused_by_the_build() {
    let c = with(
        r#"sources: [(name: "vein", position: [0.3, 0.5, 0.5],
             law: Reservoir(pressure: Constant(1.0), resistance: 10.0), coupling: Lagged)],"#,
    )
    .unwrap();
    match build::<3>(&c) {
        Err(e @ BuildError::UnstableSource { .. }) => {
            let text = e.to_string();
            assert!(
                text.contains("source `vein`: the Lagged coupling is unstable"),
                "{text}"
            );
            assert!(text.contains("coupling: SelfCorrected"), "{text}");
        }
        Err(e) => panic!("unexpected error {e}"),
        Ok(_) => panic!("accepted an unstable lagged source"),
    }
}

/// What [`schedule`] saw: per step, the pressure requests so far and whether the pressure
/// field changed in that step; the CSV columns and rows; the plan.
type Schedule = (Vec<(u64, bool)>, Vec<String>, Vec<Vec<f64>>, String);

/// Runs `loads` through the driver (20 steps, output every 5).
fn schedule(loads: &str) -> Schedule {
    let c = with(loads).unwrap();
    let sim = build::<3>(&c).unwrap();
    let plan = sim.plan().to_string();
    let dir = tempfile::tempdir().unwrap();
    let opts = RunOptions::new(dir.path().to_path_buf());
    let mut last = sim.fluid().p.clone();
    let mut log = Vec::new();
    run_built_with(sim, &opts, &mut Silent, |s| {
        log.push((s.pressure_requests(), s.fluid().p != last));
        last = s.fluid().p.clone();
    })
    .unwrap();
    let (cols, rows) = read_csv(&dir.path().join("diagnostics.csv")).unwrap();
    (log, cols, rows, plan)
}

#[test]
fn the_pressure_is_computed_every_step_only_for_pressure_laws() {
    let pulsing = r#"(name: "jet", position: [0.5, 0.5, 0.5],
        strength: Sinusoid(mean: 0.0, amplitude: 0.2, period: 0.13, phase: 0.0))"#;
    // A prescribed source and a gauge: the pressure at outputs only, and the gauge rows are
    // the pressure of their own step (it changes at each output step and only then).
    let (log, cols, rows, plan) = schedule(&format!(
        r#"sources: [{pulsing}], gauges: [(name: "g", position: [0.5, 0.5, 0.5])],"#
    ));
    assert!(plan.contains("pressure       at outputs only"), "{plan}");
    for (k, &(requests, changed)) in log.iter().enumerate() {
        let step = k as u64 + 1;
        assert_eq!(requests, step / 5, "step {step}");
        assert_eq!(changed, step % 5 == 0, "step {step}");
    }
    let g = cols.iter().position(|c| c == "p_g").unwrap();
    let values: Vec<f64> = rows.iter().map(|r| r[g]).collect();
    assert_eq!(values[0], 0.0);
    assert!(values[1..].windows(2).all(|w| w[0] != w[1]), "{values:?}");
    // No loads at all: the same schedule.
    let (log, ..) = schedule(&format!("sources: [{pulsing}],"));
    assert_eq!(log.last().unwrap().0, 4);
    // A pressure law: every step.
    let (log, cols, rows, plan) = schedule(
        r#"sources: [(name: "vein", position: [0.3, 0.5, 0.5],
            law: Reservoir(pressure: Constant(1.0), resistance: 1.0))],"#,
    );
    assert!(
        plan.contains("pressure       every step (pressure-law sources"),
        "{plan}"
    );
    assert!(
        log.iter()
            .enumerate()
            .all(|(k, &(r, changed))| r == k as u64 + 1 && changed)
    );
    let s = cols.iter().position(|c| c == "s_vein").unwrap();
    assert!(rows.last().unwrap()[s] > 0.0);
}

#[test]
fn the_multigrid_plan_says_why_it_computes_the_pressure_every_step() {
    let c = parse(
        &BASE.replace("LOADS", "").replace(
            "upper: [1.0, 1.0, 1.0])",
            "upper: [1.0, 1.0, 1.0], boundary: [Periodic, Walls(NoSlip), Periodic])",
        ),
        Path::new("mg.ron"),
    )
    .unwrap();
    let plan = ib_run::Plan::new(&c);
    assert_eq!(
        plan.pressure,
        PressureSchedule::EveryStep("the multigrid projection is incremental in the pressure")
    );
}

#[test]
fn a_ring_on_a_structure_too_close_to_a_wall_reads_nan_instead_of_panicking() {
    let text = BASE
        .replace(
            "upper: [1.0, 1.0, 1.0])",
            "upper: [1.0, 1.0, 1.0], boundary: [Periodic, Walls(NoSlip), Periodic])",
        )
        .replace(
            "Sphere(center: [0.5, 0.5, 0.5], radius: 0.2, refinement: 1)",
            "Points([[0.4, 0.5, 0.5], [0.6, 0.5, 0.5], [0.5, 0.05, 0.6]])",
        )
        .replace(
            "LOADS",
            r#"meters: [Ring(name: "v", structure: "heart", points: [0, 1, 2])],"#,
        );
    let c = parse(&text, Path::new("w.ron")).unwrap();
    let mut sim = build::<3>(&c).unwrap();
    assert!(sim.meter_flux(0).is_nan());
    // The step itself reports the point (structure `heart`, point 2).
    let e = sim.step().unwrap_err().to_string();
    assert!(e.contains("heart") && e.contains("point 2"), "{e}");
}
