//! The `heart` section of a case: what it expands into, and the errors it gives.

use ib_run::case::{CaseError, parse};
use ib_run::{Plan, build};
use std::path::Path;

/// A coarse heart case (32^3, h = 0.5, spacing 0.25) with `extra` fields appended.
fn text(heart: &str, extra: &str) -> String {
    format!(
        r#"Case(
    name: "heart_test",
    grid: (cells: [32, 32, 32], lower: [0.0, 0.0, 0.0], upper: [16.0, 16.0, 16.0]),
    fluid: (density: 1.05, viscosity: 0.035, advection: Upwind3),
    time: (dt: 1.0e-4, end_time: 2.0e-4),
    heart: (
        veins: Reservoir(pressure: Constant(1.0e4), resistance: 40.0),
        aorta: Windkessel(proximal_resistance: 66.7, distal_resistance: 1333.2,
                          compliance: 1.125e-3, initial_pressure: 1.0e5),
        {heart}
    ),
    {extra}
)"#
    )
}

fn invalid(t: &str) -> (String, String) {
    match parse(t, Path::new("heart.ron")) {
        Err(CaseError::Invalid { field, message, .. }) => (field, message),
        other => panic!("expected an invalid case, got {other:?}"),
    }
}

#[test]
fn a_heart_expands_into_parts_loads_meters_and_cavities() {
    let case = parse(&text("", ""), Path::new("heart.ron")).unwrap();
    let plan = Plan::new(&case);
    let names: Vec<&str> = plan.structures.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(
        names,
        ["lv", "la", "mitral_valve", "aortic_valve", "aorta", "veins"]
    );
    assert_eq!(plan.sources, 5);
    assert_eq!(plan.gauges, ["lv", "la", "aorta"]);
    let mut sim = build::<3>(&case).unwrap();
    assert_eq!(sim.bodies().len(), 6);
    assert_eq!(sim.sources().len(), 5);
    assert_eq!(sim.meters().len(), 2);
    let cavity: Vec<&str> = sim.cavities().iter().map(|c| c.name.as_str()).collect();
    assert_eq!(cavity, ["lv", "la"]);
    // The builder's polyhedral cavities at spacing 0.25: 112.7 mL inscribed (relative error
    // -1.6e-3) and the 34.5 mL atrium.
    let v = sim.cavity_volume(0);
    assert!(v < 112.7 && v > 112.0, "LV cavity {v} mL");
    let a = sim.cavity_volume(1);
    assert!((a - 34.5).abs() < 1.0, "LA cavity {a} mL");
    // The columns of the heart's loads and cavities.
    let cols = ib_run::diagnostics::columns(&sim);
    for c in [
        "p_lv",
        "p_la",
        "p_aorta",
        "q_mitral",
        "q_aortic",
        "vq_mitral",
        "vq_aortic",
        "goa_mitral",
        "goa_aortic",
        "v_lv",
        "v_la",
        "s_aorta",
        "pc_aorta",
        "s_vein_0",
        "s_vein_3",
    ] {
        assert!(cols.iter().any(|x| x == c), "no column {c}: {cols:?}");
    }
    // The valves' geometric orifices as built (h = 0.5: each point covers 0.25 around it).
    // The default mitral funnel's free edge is a circle of 0.75 ring radii (0.975 cm): open
    // within it, pi (0.975 - 0.25)^2 = 1.65 cm^2. The default aortic cusps are built closed.
    let goa = |name: &str| {
        let m = sim.meters().iter().find(|m| m.name == name).unwrap();
        m.orifice_area(0.5, sim.bodies()).unwrap()
    };
    let (mitral, aortic) = (goa("mitral"), goa("aortic"));
    assert!((mitral - 1.65).abs() < 0.08, "mitral orifice {mitral} cm^2");
    assert_eq!(aortic, 0.0, "aortic orifice");
    // Two steps. The Windkessel starts at 1e5 dyn/cm^2 above the blood at rest, so the aorta's
    // "sink" first pushes blood in (Q = (P_c - p) / R_p > 0).
    sim.step().unwrap();
    sim.step().unwrap();
    assert!(sim.meter_volume(0).is_finite() && sim.meter_volume(1).is_finite());
    let aorta = sim.source("aorta").unwrap().strength();
    assert!(aorta > 0.0, "aortic strength {aorta}");
    assert!(sim.source("vein_3").unwrap().strength().is_finite());
}

#[test]
fn a_heart_needs_three_dimensions() {
    let t = text("", "").replace(
        "grid: (cells: [32, 32, 32], lower: [0.0, 0.0, 0.0], upper: [16.0, 16.0, 16.0]),",
        "grid: (cells: [32, 32], lower: [0.0, 0.0], upper: [16.0, 16.0]),",
    );
    let (field, message) = invalid(&t);
    assert_eq!(field, "heart");
    assert!(message.contains("3D"), "{message}");
}

#[test]
fn bad_heart_parameters_name_their_field() {
    let (field, message) = invalid(&text("params: (ventricle: (radius: -1.0)),", ""));
    assert_eq!(field, "heart.params.ventricle.radius");
    assert!(message.contains("-1"), "{message}");
    let (field, message) = invalid(&text("spacing: 0.8,", ""));
    assert_eq!(field, "heart.spacing");
    assert!(message.contains("leak"), "{message}");
    let (field, _) = invalid(&text("center: [8.0, 8.0],", ""));
    assert_eq!(field, "heart.center");
}

#[test]
fn the_heart_reserves_its_names() {
    let structure = r#"structures: [(name: "lv", shape: Sphere(center: [1.0, 1.0, 1.0], radius: 0.5, refinement: 1))],"#;
    let (field, message) = invalid(&text("", structure));
    assert_eq!(field, "structures[0].name");
    assert!(message.contains("heart"), "{message}");
    let gauge = r#"gauges: [(name: "aorta", position: [1.0, 1.0, 1.0])],"#;
    let (field, _) = invalid(&text("", gauge));
    assert_eq!(field, "gauges[0].name");
}

#[test]
fn a_heart_outside_the_domain_is_refused_at_build() {
    let case = parse(
        &text("center: [3.0, 8.0, 8.0],", ""),
        Path::new("heart.ron"),
    )
    .unwrap();
    let e = build::<3>(&case)
        .err()
        .expect("the heart sticks out")
        .to_string();
    assert!(e.contains("outside the domain"), "{e}");
}

#[test]
fn the_sink_and_the_vein_sources_take_their_own_ball_radius() {
    // h = 0.5: a ball of radius 0.5 holds the centre and its 6 lattice neighbours.
    let count = |heart: &str| {
        let case = parse(&text(heart, ""), Path::new("heart.ron")).unwrap();
        let sim = build::<3>(&case).unwrap();
        let n = |name: &str| sim.source(name).unwrap().points().len();
        (n("aorta"), n("vein_0"), n("vein_3"))
    };
    assert_eq!(count(""), (1, 1, 1));
    assert_eq!(count("sink_radius: 0.5,"), (7, 1, 1));
    assert_eq!(count("vein_source_radius: 0.5,"), (1, 7, 7));
    // The one radius of before is refused with the names of the two.
    match parse(&text("source_radius: 0.5,", ""), Path::new("heart.ron")) {
        Err(CaseError::Parse { field, message, .. }) => {
            assert_eq!(field, "heart");
            assert!(
                message.contains("sink_radius") && message.contains("vein_source_radius"),
                "{message}"
            );
        }
        other => panic!("expected a parse error, got {other:?}"),
    }
}
