//! Tracer bursts: released on schedule, carried exactly by a uniform flow, dropped at the
//! outflow side and nowhere else; and the case checks of a uniform initial velocity.

use ib_run::build;
use ib_run::case::parse;
use std::path::Path;

/// A channel with free-slip walls in y and a uniform inflow u = 1 in x: the uniform flow
/// u = (1, 0) (the initial velocity) is an exact steady solution, so a marker released at
/// `x0` at time `t0` is at `x0 + (t - t0)` to round-off.
const CHANNEL: &str = r#"Case(
    name: "tracer_channel",
    grid: (cells: [32, 16], lower: [0.0, 0.0], upper: [2.0, 1.0],
           boundary: [Sides(lower: Inflow, upper: Outflow), Walls(FreeSlip)]),
    fluid: (density: 1.0, viscosity: 0.05, advection: SkewSymmetric),
    time: (dt: 0.01, end_time: 2.0),
    initial_velocity: Uniform([1.0, 0.0]),
    inflow: [(axis: 0, side: Lower, velocity: 1.0)],
    tracers: [Bursts(start: [0.25, 0.2], end: [0.25, 0.8], points: 5, every: 0.1)],
)"#;

fn channel(text: &str) -> Result<ib_run::case::Case, String> {
    parse(text, Path::new("test.ron")).map_err(|e| e.to_string())
}

#[test]
fn bursts_are_released_on_schedule_carried_by_the_flow_and_dropped_at_the_outflow() {
    let case = channel(CHANNEL).unwrap();
    let mut sim = build::<2>(&case).unwrap();
    // The burst due at t = 0 is there before the first step.
    assert_eq!(sim.tracers().len(), 5);
    for _ in 0..100 {
        sim.step().unwrap();
    }
    // t = 1: bursts at 0, 0.1, ..., 1.0, none has travelled the 1.625 to the outflow band
    // (IB4 clearance 2 h = 0.125 before x = 2).
    assert_eq!(sim.tracers().len(), 11 * 5);
    assert_eq!(sim.tracers_dropped(), 0);
    let t = sim.time();
    for (k, x) in sim.tracers().iter().enumerate() {
        let released = (k / 5) as f64 * 0.1;
        let expected = 0.25 + (t - released);
        assert!(
            (x[0] - expected).abs() < 1e-10,
            "marker {k}: {x:?} vs {expected}"
        );
        let y = 0.2 + (k % 5) as f64 * 0.15;
        assert!((x[1] - y).abs() < 1e-10, "marker {k}: {x:?}");
    }
    for _ in 100..200 {
        sim.step().unwrap();
    }
    // t = 2: markers reach x = 1.875 at t0 + 1.625, so the bursts of t0 = 0 .. 0.3 are gone
    // and the one of 0.4 (at x = 1.85) is still there.
    assert_eq!(sim.tracers_dropped(), 4 * 5);
    assert_eq!(sim.tracers().len(), 21 * 5 - 4 * 5);
    let last = sim.tracers().iter().map(|x| x[0]).fold(0.0, f64::max);
    assert!((last - 1.85).abs() < 1e-10, "{last}");
}

#[test]
fn markers_stay_at_a_wall_instead_of_being_dropped() {
    // The same flow turned towards a free-slip wall at y = 1 would leave through it if walls
    // dropped markers: here the flow runs along the walls, so with the outflow closed to a
    // free-slip wall nothing may ever be dropped.
    let closed = CHANNEL
        .replace("Sides(lower: Inflow, upper: Outflow)", "Walls(FreeSlip)")
        .replace("initial_velocity: Uniform([1.0, 0.0]),", "")
        .replace("inflow: [(axis: 0, side: Lower, velocity: 1.0)],", "")
        .replace("end_time: 2.0", "end_time: 0.05");
    let case = channel(&closed).unwrap();
    let mut sim = build::<2>(&case).unwrap();
    for _ in 0..case.steps() {
        sim.step().unwrap();
    }
    assert_eq!(sim.tracers_dropped(), 0);
    assert_eq!(sim.tracers().len(), 5);
}

#[test]
fn a_uniform_initial_velocity_through_a_wall_or_of_the_wrong_length_is_refused() {
    let through = CHANNEL.replace("Uniform([1.0, 0.0])", "Uniform([1.0, 0.5])");
    let err = channel(&through).unwrap_err();
    assert!(
        err.contains("initial_velocity[1]") && err.contains("wall"),
        "{err}"
    );
    let short = CHANNEL.replace("Uniform([1.0, 0.0])", "Uniform([1.0])");
    let err = channel(&short).unwrap_err();
    assert!(
        err.contains("initial_velocity") && err.contains("1 entries"),
        "{err}"
    );
    let bad = CHANNEL.replace("every: 0.1", "every: 0.0");
    // Parse-time number checks report the line and column of the value (line 9 holds it).
    let err = channel(&bad).unwrap_err();
    assert!(
        err.starts_with("test.ron:9:") && err.contains("positive"),
        "{err}"
    );
}
