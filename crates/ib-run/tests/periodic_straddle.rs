//! Structures across a periodic boundary: coordinates are never wrapped, so a membrane that
//! straddles the periodic ends keeps its shape, its enclosed area and its forces, and moves
//! exactly as the same membrane in the middle of the box (spreading and interpolation take
//! grid indices modulo the cell count).

use ib_run::build;
use ib_run::case::parse;
use std::path::Path;

/// A stretched elliptic membrane in the periodic box `[0, 1]^D` centred at `center`.
fn membrane_2d(center: [f64; 2]) -> ib_run::case::Case {
    let text = format!(
        r#"Case(
        name: "straddle",
        grid: (cells: [32, 32], lower: [0.0, 0.0], upper: [1.0, 1.0]),
        fluid: (density: 1.0, viscosity: 0.05, advection: SkewSymmetric),
        time: (dt: 0.001, end_time: 0.04),
        structures: [(name: "m", shape: Ellipse(center: {center:?}, semi_axes: [0.15, 0.25], points: 96),
                      forces: [Springs(stiffness: 20.0, rest_length: Zero)])],
    )"#
    );
    parse(&text, Path::new("straddle.ron")).unwrap()
}

fn sphere_3d(center: [f64; 3]) -> ib_run::case::Case {
    let text = format!(
        r#"Case(
        name: "straddle3",
        grid: (cells: [16, 16, 16], lower: [0.0, 0.0, 0.0], upper: [1.0, 1.0, 1.0]),
        fluid: (density: 1.0, viscosity: 0.1, advection: SkewSymmetric),
        time: (dt: 0.002, end_time: 0.02),
        structures: [(name: "s", shape: Ellipsoid(center: {center:?}, radii: [0.2, 0.25, 0.3], refinement: 2),
                      forces: [Springs(stiffness: 5.0, rest_length: Zero)])],
    )"#
    );
    parse(&text, Path::new("straddle3.ron")).unwrap()
}

/// Runs both cases and compares positions (shifted back), enclosed measure, energy and
/// forces step by step.
fn compare<const D: usize>(
    middle: &ib_run::case::Case,
    across: &ib_run::case::Case,
    shift: [f64; D],
) {
    let mut a = build::<D>(middle).unwrap();
    let mut b = build::<D>(across).unwrap();
    let area0 = a.bodies()[0]
        .structure
        .enclosed_measure(&a.bodies()[0].x)
        .unwrap();
    let mut moved = 0.0f64;
    for _ in 0..middle.steps() {
        a.step().unwrap();
        b.step().unwrap();
        let (ba, bb) = (&a.bodies()[0], &b.bodies()[0]);
        for (k, (xa, xb)) in ba.x.iter().zip(&bb.x).enumerate() {
            for d in 0..D {
                let err = (xb[d] - shift[d] - xa[d]).abs();
                assert!(
                    err < 1e-12,
                    "step {}: point {k} axis {d}: off by {err:e}",
                    a.step_index()
                );
            }
        }
        let (ma, mb) = (
            ba.structure.enclosed_measure(&ba.x).unwrap(),
            bb.structure.enclosed_measure(&bb.x).unwrap(),
        );
        assert!((ma - mb).abs() < 1e-12 * ma, "enclosed {ma} vs {mb}");
        let (ea, eb) = (a.elastic_energy(), b.elastic_energy());
        assert!((ea - eb).abs() < 1e-10 * ea, "energy {ea} vs {eb}");
        let t = a.time();
        let (mut fa, mut fb) = (vec![[0.0; D]; ba.x.len()], vec![[0.0; D]; bb.x.len()]);
        ba.structure.accumulate_force(&ba.x, t, &mut fa);
        bb.structure.accumulate_force(&bb.x, t, &mut fb);
        let scale = fa.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
        for (f, g) in fa.iter().flatten().zip(fb.iter().flatten()) {
            assert!((f - g).abs() < 1e-10 * scale, "force {f} vs {g}");
        }
        moved =
            ba.x.iter()
                .zip(ba.structure.points())
                .fold(moved, |m, (x, x0)| {
                    (0..D).fold(m, |m, d| m.max((x[d] - x0[d]).abs()))
                });
        assert!(
            (ma - area0).abs() < 1e-3 * area0,
            "the area drifts: {ma} vs {area0}"
        );
    }
    // The membrane did move (the comparison is not of two resting states).
    assert!(moved > 1e-4, "largest displacement {moved:e}");
}

#[test]
fn a_membrane_straddling_the_periodic_corner_moves_as_the_one_in_the_middle() {
    // Shifted by 16 cells to the corner: its points have coordinates below 0 and above 1 on
    // both axes.
    let across = membrane_2d([1.0, 0.0]);
    let x = ib_run::build::<2>(&across).unwrap().bodies()[0].x.clone();
    for d in 0..2 {
        assert!(x.iter().any(|p| p[d] < 0.0 || p[d] > 1.0));
        assert!(x.iter().any(|p| (0.0..=1.0).contains(&p[d])));
    }
    compare::<2>(&membrane_2d([0.5, 0.5]), &across, [0.5, -0.5]);
}

#[test]
fn a_3d_membrane_straddling_a_periodic_face_moves_as_the_one_in_the_middle() {
    compare::<3>(
        &sphere_3d([0.5, 0.5, 0.5]),
        &sphere_3d([0.0, 0.5, 1.0]),
        [-0.5, 0.0, 0.5],
    );
}
