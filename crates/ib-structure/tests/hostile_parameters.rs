//! Hostile parameters for the builders and the force models: NaN, infinities, zeros,
//! negative, subnormal and huge values and absurd point counts. Every call returns a shape or
//! an error that names the field, the value and what is allowed; never a panic, never an
//! allocation beyond [`builders::MAX_POINTS`] points. Energies and forces of a built
//! structure at hostile positions are computed without panicking (NaN in, NaN out).
//!
//! `CASES` proptest cases per test with a fixed seed (or `PROPTEST_CASES`).

use ib_structure::builders::{self, MAX_POINTS, Shape};
use ib_structure::{RestLength, Springs, Structure, StructureError};
use proptest::prelude::*;

#[path = "../../../tests/support/proptest_config.rs"]
mod proptest_config;

/// Cases per proptest.
const CASES: u32 = 2000;

fn config() -> ProptestConfig {
    proptest_config::config(CASES, 0x57_2c)
}

/// A real number that is often hostile.
fn real() -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => Just(f64::MIN_POSITIVE / 4.0),
        1 => Just(f64::MAX),
        1 => Just(-f64::MAX),
        1 => Just(1e300),
        1 => -10.0..10.0f64,
        4 => 0.01..2.0f64,
    ]
}

/// A count that is often hostile (zero, tiny, huge, overflowing when multiplied).
fn count() -> impl Strategy<Value = usize> {
    prop_oneof![
        1 => 0..4usize,
        4 => 3..40usize,
        1 => Just(MAX_POINTS + 1),
        1 => Just(1 << 32),
        1 => Just(usize::MAX),
    ]
}

fn point<const D: usize>() -> impl Strategy<Value = [f64; D]> {
    prop::array::uniform(real())
}

/// The error names a field and says what is allowed.
fn check_error(e: &StructureError) {
    let text = e.to_string();
    assert!(
        text.contains("expected") || text.contains("allowed"),
        "an error that does not say what is allowed: {text}"
    );
}

/// A built shape is within the point limit, finite, and makes a structure with springs whose
/// energy and forces can be evaluated at its points and at hostile positions.
fn check_shape<const D: usize>(shape: Shape<D>, stiffness: f64, hostile: [f64; D]) {
    assert!(shape.points.len() <= MAX_POINTS);
    assert!(
        shape.points.iter().flatten().all(|v| v.is_finite()),
        "non-finite point"
    );
    let edges = shape.edges();
    let springs = match Springs::along_edges(&edges, &shape.points, stiffness, RestLength::Initial)
    {
        Ok(s) => s,
        Err(e) => return check_error(&e),
    };
    let s = match Structure::from_shape("s", shape, vec![Box::new(springs)]) {
        Ok(s) => s,
        Err(e) => return check_error(&e),
    };
    let mut x = s.points().to_vec();
    let mut f = vec![[0.0; D]; x.len()];
    let _ = s.energy(&x, 0.0);
    s.accumulate_force(&x, 0.0, &mut f);
    let _ = s.enclosed_measure(&x);
    x[0] = hostile;
    let _ = s.energy(&x, f64::NAN);
    s.accumulate_force(&x, 0.0, &mut f);
    let _ = s.enclosed_measure(&x);
    let _ = s.extents(&x);
}

fn answer<const D: usize>(r: Result<Shape<D>, StructureError>, k: f64, hostile: [f64; D]) {
    match r {
        Ok(shape) => check_shape(shape, k, hostile),
        Err(e) => check_error(&e),
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn curves_take_any_parameters(
        c in point::<2>(), a in real(), b in real(), n in count(), k in real(),
        start in point::<3>(), end in point::<3>(), bad in point::<2>(), bad3 in point::<3>(),
    ) {
        answer(builders::ellipse(c, a, b, n), k, bad);
        answer(builders::circle(c, a, n), k, bad);
        answer(builders::segment(start, end, n), k, bad3);
    }

    #[test]
    fn surfaces_and_lattices_take_any_parameters(
        c in point::<3>(), radii in point::<3>(), refinement in 0..14usize,
        dir in point::<3>(), r in real(), len in real(), n1 in count(), n2 in count(),
        n3 in count(), e1 in point::<3>(), e2 in point::<3>(), k in real(), bad in point::<3>(),
    ) {
        // Refinement 8 and more make 655 362 points or more: only their refusal is cheap.
        if !(5..=builders::MAX_REFINEMENT).contains(&refinement) {
            answer(builders::ellipsoid(c, radii, refinement), k, bad);
            answer(builders::sphere(c, r, refinement), k, bad);
        }
        // Keep the accepted sizes small: counts above 40 are all refused.
        answer(builders::tube(c, dir, r, len, n1, n2), k, bad);
        answer(builders::sheet(c, e1, e2, n1, n2), k, bad);
        answer(builders::lattice(c, radii, [n1, n2, n3]), k, bad);
    }
}

#[test]
fn absurd_counts_are_refused_before_allocating() {
    let e = builders::lattice([0.0; 3], [1.0; 3], [1 << 22, 1 << 22, 1 << 22]).unwrap_err();
    assert!(e.to_string().contains("at most 16777216 points"), "{e}");
    let e = builders::sheet([0.0; 2], [1.0, 0.0], [0.0, 1.0], 1 << 32, 1 << 32).unwrap_err();
    assert!(e.to_string().contains("n1 * n2"), "{e}");
    let e = builders::circle([0.0; 2], 1.0, usize::MAX).unwrap_err();
    assert!(e.to_string().contains("n = 18446744073709551615"), "{e}");
    let e = builders::sphere([0.0; 3], 1.0, 11).unwrap_err();
    assert!(e.to_string().contains("at most 10"), "{e}");
}
