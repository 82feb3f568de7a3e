//! Bounded domains in the time stepper: structures that come too close to a wall stop the run
//! with an error naming the structure, the point and the step; inflow profiles reach the
//! boundary faces; and the case checks of boundaries, inflow and solver choice.

use ib_run::case::parse;
use ib_run::{StepError, build};
use std::path::Path;

const CHANNEL: &str = r#"Case(
    name: "channel",
    grid: (cells: [32, 16], lower: [0.0, 0.0], upper: [2.0, 1.0],
           boundary: [Sides(lower: Inflow, upper: Outflow), Walls(NoSlip)]),
    fluid: (density: 1.0, viscosity: 0.05, advection: SkewSymmetric),
    time: (dt: 0.005, end_time: 0.05),
    inflow: [(axis: 0, side: Lower, velocity: 1.0, profile: Parabolic)],
    STRUCTURES
)"#;

fn channel(structures: &str) -> Result<ib_run::case::Case, String> {
    parse(
        &CHANNEL.replace("STRUCTURES", structures),
        Path::new("test.ron"),
    )
    .map_err(|e| e.to_string())
}

#[test]
fn a_point_that_reaches_the_wall_clearance_stops_the_run_with_its_name_point_and_step() {
    // A marker-like structure right next to the lower wall (IB4 needs 2 h = 0.125 of clearance)
    // carried by the flow; it starts outside the allowed band and is refused at step 0.
    let c = channel(
        r#"structures: [(name: "flag", shape: Points([[1.0, 0.5], [1.0, 0.1]]), forces: [])],"#,
    )
    .unwrap();
    let mut sim = build::<2>(&c).unwrap();
    match sim.step() {
        Err(StepError::Boundary {
            structure,
            step,
            source,
        }) => {
            assert_eq!(structure, "flag");
            assert_eq!(step, 0);
            let text = source.to_string();
            assert!(text.contains("point 1"), "{text}");
        }
        other => panic!("expected a boundary error, got {other:?}"),
    }
}

#[test]
fn a_point_carried_to_the_outflow_side_stops_the_run_when_it_reaches_the_clearance() {
    // A free point on the centre line, 0.275 upstream of the clearance limit x = 2 - 2 h =
    // 1.875, carried by the channel flow (centre speed 1.5 once developed, from rest) reaches
    // it after some tens of steps.
    let c = channel(r#"structures: [(name: "drifter", shape: Points([[1.6, 0.5]]), forces: [])],"#)
        .unwrap();
    let mut sim = build::<2>(&c).unwrap();
    let mut last_x = 0.0;
    for _ in 0..400 {
        match sim.step() {
            Ok(_) => last_x = sim.bodies()[0].x[0][0],
            Err(e) => {
                let text = e.to_string();
                let StepError::Boundary {
                    structure, step, ..
                } = &e
                else {
                    panic!("expected a boundary error, got {e}");
                };
                assert_eq!(structure, "drifter");
                assert!((20..200).contains(step), "stopped at step {step}");
                for want in ["`drifter`", "point 0", "axis 0", "clearance", "0.125"] {
                    assert!(text.contains(want), "{text:?} lacks {want:?}");
                }
                // The step checks X^n and X^{n+1/2} before spreading: it stops as soon as
                // the point (at X^n, or half a step on) is past the limit, not later.
                assert!(
                    last_x > 1.85 && last_x < 1.875 + 0.01,
                    "last position {last_x}"
                );
                return;
            }
        }
    }
    panic!("the point never reached the outflow side (last x = {last_x})");
}

#[test]
fn the_inflow_profile_is_written_into_the_boundary_faces() {
    let c = channel("").unwrap();
    let mut sim = build::<2>(&c).unwrap();
    assert_eq!(sim.solver().name(), "multigrid projection");
    for _ in 0..c.steps() {
        let info = sim.step().unwrap();
        assert!(
            info.max_div.unwrap() < 1e-8,
            "div {}",
            info.max_div.unwrap()
        );
    }
    let g = sim.grid().clone();
    let u = sim.fluid().u.component(0);
    let h = g.h();
    for j in 0..16 {
        let y = (j as f64 + 0.5) * h;
        let want = 4.0 * y * (1.0 - y);
        let got = u.get([0, j]);
        assert!((got - want).abs() < 1e-14, "face (0, {j}): {got} vs {want}");
    }
    // No-slip walls: the y-velocity on the wall faces is zero.
    let v = sim.fluid().u.component(1);
    for i in 0..32 {
        assert_eq!(v.get([i, 0]), 0.0);
        assert_eq!(v.get([i, 16]), 0.0);
    }
}

#[test]
fn bad_flow_setups_are_refused_with_the_field_value_and_what_is_allowed() {
    let missing = CHANNEL.replace("STRUCTURES", "").replace(
        "inflow: [(axis: 0, side: Lower, velocity: 1.0, profile: Parabolic)],",
        "",
    );
    let e = parse(&missing, Path::new("t.ron")).unwrap_err().to_string();
    assert!(
        e.contains("grid.boundary[0]") && e.contains("no `inflow` entry"),
        "{e}"
    );

    let wrong_side = CHANNEL
        .replace("STRUCTURES", "")
        .replace("side: Lower", "side: Upper");
    let e = parse(&wrong_side, Path::new("t.ron"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("inflow[0].side") && e.contains("Outflow"), "{e}");

    let fft = CHANNEL.replace("STRUCTURES", "").replace(
        "advection: SkewSymmetric)",
        "advection: SkewSymmetric, solver: PeriodicFft)",
    );
    let e = parse(&fft, Path::new("t.ron")).unwrap_err().to_string();
    assert!(
        e.contains("fluid.solver") && e.contains("bounded axis"),
        "{e}"
    );

    let bad_drag = CHANNEL.replace("STRUCTURES", "").replace(
        "advection: SkewSymmetric)",
        "advection: SkewSymmetric, drag: -1.0)",
    );
    let e = parse(&bad_drag, Path::new("t.ron"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("-1") && e.contains(">= 0"), "{e}");

    let bad_mass = CHANNEL.replace(
        "STRUCTURES",
        r#"structures: [(name: "s", shape: Points([[1.0, 0.5]]), forces: [],
                         mass: Some((amount: Total(inf), method: Spread)))],"#,
    );
    assert!(parse(&bad_mass, Path::new("t.ron")).is_err());
}
