//! Gauges and meters against exact answers: a hydrostatic pressure in a closed box, the Stokes
//! pressure `p = mu s` of a source-sink pair, and the flux of a point source through discs and
//! rings in a long periodic box, where the flow is a plug flow across the section.

use ib_run::case::parse;
use ib_run::output::read_csv;
use ib_run::{RunOptions, Silent, build, run_case};
use std::f64::consts::PI;
use std::path::Path;

fn case(text: &str) -> ib_run::case::Case {
    parse(text, Path::new("loads.ron")).unwrap_or_else(|e| panic!("{e}"))
}

fn ron<const D: usize>(x: [f64; D]) -> String {
    let parts: Vec<String> = x.iter().map(|v| format!("{v:?}")).collect();
    format!("[{}]", parts.join(", "))
}

macro_rules! both_dimensions {
    ($($name:ident => $f:ident;)*) => {
        $(mod $name {
            #[test]
            fn d2() {
                super::$f::<2>()
            }
            #[test]
            fn d3() {
                super::$f::<3>()
            }
        })*
    };
}

both_dimensions! {
    gauges_read_a_hydrostatic_pressure_exactly => hydrostatic;
    gauges_read_the_stokes_pressure_of_a_source_sink_pair => source_sink_pair;
    disc_meters_measure_the_plug_flow_fraction_of_a_point_source => discs;
    a_ring_carried_by_the_flow_sees_no_flux_through_it => rings;
}

/// A closed box with a uniform body force `b` and no viscosity: after the first step the
/// fluid is at rest and `p = b . x` exactly (up to the projection tolerance), a linear field
/// that the IB4 interpolation reproduces. Read back from the diagnostics CSV.
fn hydrostatic<const D: usize>() {
    let b: [f64; D] = std::array::from_fn(|d| [0.3, -0.7, 0.2][d]);
    let gauges: [[f64; D]; 3] = [
        std::array::from_fn(|d| [0.3, 0.6, 0.45][d]),
        std::array::from_fn(|d| [0.8, 0.2, 0.5][d]),
        [0.5; D],
    ];
    let list: Vec<String> = gauges
        .iter()
        .enumerate()
        .map(|(k, x)| format!("(name: \"g{k}\", position: {})", ron(*x)))
        .collect();
    let walls = vec!["Walls(NoSlip)"; D].join(", ");
    let c = case(&format!(
        r#"Case(
        name: "hydrostatic",
        grid: (cells: {cells:?}, lower: {lo}, upper: {hi}, boundary: [{walls}]),
        fluid: (density: 1.0, viscosity: 0.0, advection: None),
        time: (dt: 0.01, end_time: 0.03),
        body_force: {b},
        gauges: [{list}],
        output: (interval: 1, vtk: false),
    )"#,
        cells = [16usize; D],
        lo = ron([0.0; D]),
        hi = ron([1.0; D]),
        b = ron(b),
        list = list.join(", "),
    ));
    let dir = tempfile::tempdir().unwrap();
    let opts = RunOptions::new(dir.path().to_path_buf());
    run_case(&c, &opts, &mut Silent).unwrap();
    let (cols, rows) = read_csv(&dir.path().join("diagnostics.csv")).unwrap();
    for (k, x) in gauges.iter().enumerate() {
        let col = cols.iter().position(|c| *c == format!("p_g{k}")).unwrap();
        // p = b . x with the mean (b . centre) removed.
        let exact: f64 = (0..D).map(|d| b[d] * (x[d] - 0.5)).sum();
        for row in &rows[1..] {
            assert!(
                (row[col] - exact).abs() < 1e-9,
                "{D}D gauge {k} at step {}: {} vs {exact}",
                row[0],
                row[col]
            );
        }
    }
}

/// A source `+Q` and a sink `-Q` in a periodic box (no external sink flow): the steady Stokes
/// pressure is `p = mu s` exactly for the FFT step, so a gauge at the source reads
/// `mu Q (3/8)^D / h^D` (IB4: `sum_j phi(r - j)^2 = 3/8` for every offset), at the sink the
/// opposite, and away from both zero.
fn source_sink_pair<const D: usize>() {
    let (q, mu, n) = (0.7, 0.05, 16usize);
    let at = |x: f64, y: f64| -> [f64; D] { std::array::from_fn(|d| [x, y, 0.43][d]) };
    let (a, b, far) = (at(0.27, 0.5), at(0.71, 0.62), at(0.5, 0.06));
    let c = case(&format!(
        r#"Case(
        name: "pair",
        grid: (cells: {cells:?}, lower: {lo}, upper: {hi}),
        fluid: (density: 1.0, viscosity: {mu:?}, advection: None),
        time: (dt: 0.01, end_time: 0.05),
        sources: [(name: "in", position: {a}, strength: Constant({q:?})),
                  (name: "out", position: {b}, strength: Constant({mq:?}))],
        gauges: [(name: "a", position: {a}), (name: "b", position: {b}), (name: "far", position: {far})],
    )"#,
        cells = [n; D],
        lo = ron([0.0; D]),
        hi = ron([1.0; D]),
        a = ron(a),
        b = ron(b),
        far = ron(far),
        mq = -q,
    ));
    let mut sim = build::<D>(&c).unwrap();
    for _ in 0..c.steps() {
        sim.step().unwrap();
    }
    let h = 1.0 / n as f64;
    let self_p = mu * q * 0.375f64.powi(D as i32) / h.powi(D as i32);
    let p = sim.gauge_pressures();
    println!("{D}D pair: gauges {p:?}, expected +-{self_p}");
    assert!(
        (p[0] - self_p).abs() < 1e-10 * self_p,
        "{} vs {self_p}",
        p[0]
    );
    assert!(
        (p[1] + self_p).abs() < 1e-10 * self_p,
        "{} vs {}",
        p[1],
        -self_p
    );
    assert!(p[2].abs() < 1e-10 * self_p, "{}", p[2]);
}

/// A long periodic box `10 x 1 (x 1)`, `h = 1/12`, with a point source `Q = 1` at `x_s = 2`
/// balanced by the uniform sink. The flow is potential and set in the first step. Along x the
/// flux through a whole section is `F(x) = Q (1/2 - (x - x_s)/10)` (symmetry and the sink);
/// across the section the flow is a plug flow but for the transverse modes of the source,
/// whose `u_x` is `(Q/2) exp(-kappa d)` per mode at the distance `d` from it: `2 (D - 1)` modes
/// with `|k| = 2 pi` and the discrete decay rate `kappa` of `2 (cosh(kappa h) - 1) =
/// 4 sin^2(pi h)` (the rest decay at least `exp(-0.4 kappa d)` faster). The disc quadrature and
/// the IB4 interpolation are exact for the linear plug flow, so a disc measures
/// `n_x area F(x_c)` to within `2 (2 (D - 1)) (Q/2) exp(-kappa d) area` (factor 2 for the
/// faster modes).
const LONG: usize = 120;
const LENGTH: f64 = 10.0;

fn long_box<const D: usize>(extra: &str) -> String {
    let mut cells = vec![LONG, LONG / 10, LONG / 10];
    cells.truncate(D);
    let mut upper = vec![LENGTH, 1.0, 1.0];
    upper.truncate(D);
    format!(
        r#"Case(
        name: "long",
        grid: (cells: {cells:?}, lower: {lo}, upper: {upper:?}),
        fluid: (density: 1.0, viscosity: 0.1, advection: None),
        time: (dt: 0.01, end_time: 0.02),
        sources: [(name: "q", position: {xs}, strength: Constant(1.0))],
        {extra}
        output: (interval: 1, vtk: false),
    )"#,
        lo = ron([0.0; D]),
        xs = ron::<D>(std::array::from_fn(|d| if d == 0 { 2.0 } else { 0.5 })),
    )
}

/// `F(x)` for `Q = 1`.
fn plug_flux(x: f64) -> f64 {
    0.5 - (x - 2.0).rem_euclid(LENGTH) / LENGTH
}

/// The bound on the transverse-mode flux through an area `area` at distance `d` (see
/// [`long_box`]).
fn mode_bound<const D: usize>(d: f64, area: f64) -> f64 {
    let h = 1.0 / (LONG / 10) as f64;
    let s = (PI * h).sin();
    let kappa = (1.0 + 2.0 * s * s).acosh() / h;
    2.0 * (2 * (D - 1)) as f64 * 0.5 * (-kappa * d).exp() * area
}

fn disc_area<const D: usize>(r: f64) -> f64 {
    if D == 2 { 2.0 * r } else { PI * r * r }
}

fn discs<const D: usize>() {
    let centre = |x: f64| ron::<D>(std::array::from_fn(|d| if d == 0 { x } else { 0.47 }));
    let tilted = [2.0, 1.0, -1.0];
    let tilted_n: [f64; D] = std::array::from_fn(|d| tilted[d]);
    let nx = tilted[0] / tilted_n.iter().map(|v| v * v).sum::<f64>().sqrt();
    let x_axis = ron::<D>(std::array::from_fn(|d| if d == 0 { 1.0 } else { 0.0 }));
    let meters = format!(
        r#"meters: [Disc(name: "down", center: {c5}, normal: {x_axis}, radius: 0.3),
                 Disc(name: "up", center: {c9}, normal: {x_axis}, radius: 0.3),
                 Disc(name: "tilted", center: {c6}, normal: {n}, radius: 0.25)],"#,
        c5 = centre(5.0),
        c9 = centre(9.0),
        c6 = centre(6.0),
        n = ron(tilted_n),
    );
    let c = case(&long_box::<D>(&meters));
    let mut sim = build::<D>(&c).unwrap();
    sim.step().unwrap();
    // (expected flux, distance to the source, area)
    let want = [
        (
            disc_area::<D>(0.3) * plug_flux(5.0),
            3.0,
            disc_area::<D>(0.3),
        ),
        (
            disc_area::<D>(0.3) * plug_flux(9.0),
            3.0,
            disc_area::<D>(0.3),
        ),
        (
            nx * disc_area::<D>(0.25) * plug_flux(6.0),
            4.0 - 0.25,
            disc_area::<D>(0.25),
        ),
    ];
    for (k, &(w, d, area)) in want.iter().enumerate() {
        let q = sim.meter_flux(k);
        let tol = mode_bound::<D>(d, area) + 1e-12;
        println!(
            "{D}D disc {}: {q:.12} vs {w:.12}: error {:.2e}, bound {tol:.2e}",
            sim.meters()[k].name,
            (q - w).abs()
        );
        assert!((q - w).abs() < tol, "{D}D disc {k}: {q} vs {w}");
    }
    // A second step changes nothing: the potential flow is steady.
    sim.step().unwrap();
    assert!((sim.meter_flux(0) - want[0].0).abs() < mode_bound::<D>(3.0, want[0].2) + 1e-12);
}

fn rings<const D: usize>() {
    // 3D: a regular 40-gon of radius 0.3 in the plane x = 5; 2D: five points on x = 5.
    let r = 0.3;
    let pts: Vec<[f64; D]> = if D == 3 {
        (0..40)
            .map(|k| {
                let t = 2.0 * PI * k as f64 / 40.0;
                std::array::from_fn(|d| [5.0, 0.5 + r * t.cos(), 0.5 + r * t.sin()][d])
            })
            .collect()
    } else {
        (0..5)
            .map(|k| std::array::from_fn(|d| [5.0, 0.2 + 0.15 * k as f64][d]))
            .collect()
    };
    let list: Vec<String> = pts.iter().map(|x| ron(*x)).collect();
    let forward: Vec<usize> = (0..pts.len()).collect();
    let backward: Vec<usize> = forward.iter().rev().copied().collect();
    let centre = ron::<D>(std::array::from_fn(|d| if d == 0 { 5.0 } else { 0.5 }));
    let x_axis = ron::<D>(std::array::from_fn(|d| if d == 0 { 1.0 } else { 0.0 }));
    let extra = format!(
        r#"structures: [(name: "valve", shape: Points([{list}]))],
        meters: [Ring(name: "ring", structure: "valve", points: {forward:?}),
                 Ring(name: "back", structure: "valve", points: {backward:?}),
                 Disc(name: "disc", center: {centre}, normal: {x_axis}, radius: {r:?})],"#,
        list = list.join(", "),
    );
    let c = case(&long_box::<D>(&extra));
    let mut sim = build::<D>(&c).unwrap();
    sim.step().unwrap();
    // The points moved with the plug flow, all by the same step along x: the ring is the same
    // polygon in the plane x = x_now (up to the transverse modes).
    let x_now = sim.bodies()[0].x[0][0];
    let moved = x_now - 5.0;
    let spread = sim.bodies()[0]
        .x
        .iter()
        .map(|x| (x[0] - x_now).abs())
        .fold(0.0, f64::max);
    assert!(
        moved > 0.0 && spread < 1e-6 * moved,
        "moved {moved}, spread {spread}"
    );
    let ring = sim.meter_flux(0);
    // The ring moves with the fluid, so no fluid crosses it: its flux, relative to its own
    // motion, vanishes up to the transverse modes, while the fixed disc at its first plane
    // sees the plug flux.
    let disc = sim.meter_flux(2);
    let tol = 2.0 * mode_bound::<D>(3.0, disc_area::<D>(r)) + 1e-12;
    println!(
        "{D}D ring carried by the flow: {ring:.3e} (bound {tol:.1e}); fixed disc {disc:.12}, plug {:.12} (points moved {moved:.2e})",
        disc_area::<D>(r) * plug_flux(5.0)
    );
    assert!(ring.abs() < tol, "{ring}");
    assert!(
        (disc - disc_area::<D>(r) * plug_flux(5.0)).abs() < tol,
        "disc {disc}"
    );
    assert!((sim.meter_flux(1) + ring).abs() < 1e-14, "reversed loop");
}
