//! `check_clearance` on arbitrary points (finite, non-finite, at and around the limits), and
//! the panics of every spread and interpolate call on the points it refuses.

use super::*;

/// The intended grid coordinate of one axis of an arbitrary test point.
#[derive(Clone, Copy, Debug)]
pub(super) enum Spec {
    /// `g = t n`, `t` anywhere in `[-0.2, 1.2]`.
    Fraction(f64),
    /// `offset` cells from the lower (`false`) or upper clearance limit, inwards positive.
    Limit(bool, f64),
    /// A non-finite coordinate.
    Raw(f64),
}

pub(super) fn spec() -> impl Strategy<Value = Spec> {
    prop_oneof![
        6 => (-0.2..1.2f64).prop_map(Spec::Fraction),
        3 => (any::<bool>(), prop::sample::select(vec![-1e-9, 0.0, 1e-9, -0.5, 0.5, -1.0]))
            .prop_map(|(upper, off)| Spec::Limit(upper, off)),
        1 => prop::sample::select(vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY])
            .prop_map(Spec::Raw),
    ]
}

/// The position of a spec'd point, and whether its coordinate along `e` is allowed.
pub(super) fn realize<const D: usize>(
    grid: &Grid<D>,
    kind: KernelKind,
    s: &[Spec; D],
) -> ([f64; D], [bool; D]) {
    let (n, c) = (grid.n(), kind.clearance());
    let mut ok = [true; D];
    let g = std::array::from_fn(|e| {
        let g = match s[e] {
            Spec::Fraction(t) => t * n[e] as f64,
            Spec::Limit(false, off) => c + off,
            Spec::Limit(true, off) => n[e] as f64 - c - off,
            Spec::Raw(v) => v,
        };
        ok[e] = g.is_finite() && (!bounded(grid, e) || (c <= g && g <= n[e] as f64 - c));
        g
    });
    (at(grid, g), ok)
}

/// `check_clearance` on arbitrary points: the first point and axis at fault with the right
/// fields, or `Ok`; then spreading and interpolation run and stay adjoint.
pub(super) fn clearance_agrees<const D: usize>(
    kind: KernelKind,
    grid: &Grid<D>,
    specs: &[([Spec; D], [f64; D])],
    seed: u64,
) {
    let (x, ok): (Vec<_>, Vec<_>) = specs.iter().map(|(s, _)| realize(grid, kind, s)).unzip();
    let v: Vec<[f64; D]> = specs.iter().map(|(_, v)| *v).collect();
    let first_bad = ok
        .iter()
        .enumerate()
        .find_map(|(k, o)| o.iter().position(|a| !a).map(|e| (k, e)));
    match (check_clearance(kind, grid, &x), first_bad) {
        (Ok(()), None) => adjoint(kind, grid, &x, &v, seed),
        (Err(err), Some((k, e))) => check_error(kind, grid, &err, k, e, x[k][e]),
        (got, want) => panic!("{kind} D={D}: check_clearance gave {got:?}, expected {want:?}"),
    }
}

pub(super) fn check_error<const D: usize>(
    kind: KernelKind,
    grid: &Grid<D>,
    err: &DeltaError,
    k: usize,
    e: usize,
    xe: f64,
) {
    let (h, o, n) = (grid.h(), grid.origin()[e], grid.n()[e] as f64);
    match *err {
        DeltaError::NonFinitePosition {
            point,
            axis,
            coordinate,
        } => {
            assert_eq!((point, axis), (k, e), "{err}");
            assert!(
                !xe.is_finite() && coordinate.to_bits() == xe.to_bits(),
                "{err}"
            );
        }
        DeltaError::TooCloseToBoundary {
            point,
            axis,
            coordinate,
            distance,
            required,
        } => {
            assert_eq!((point, axis, coordinate), (k, e, xe), "{err}");
            assert!(bounded(grid, e));
            assert_eq!(required, kind.clearance() * h, "{err}");
            let want = (xe - o).min(o + n * h - xe);
            assert!((distance - want).abs() < 1e-13, "{err}: distance {want}");
            assert!(distance < required, "{err}");
            let msg = err.to_string();
            assert!(msg.contains(&format!("point {k} ")) && msg.contains(&format!("axis {e}")));
        }
        _ => panic!("unexpected error {err}"),
    }
}

/// The panic message of `f`, which must panic.
pub(super) fn panic_message(f: impl FnOnce()) -> String {
    let payload = catch_unwind(AssertUnwindSafe(f)).expect_err("expected a panic");
    match payload.downcast::<String>() {
        Ok(s) => *s,
        Err(p) => p
            .downcast::<&str>()
            .map(|s| s.to_string())
            .unwrap_or_default(),
    }
}

/// Every spread and interpolate call panics exactly on the points `check_clearance` refuses.
pub(super) fn every_call_panics_iff_refused<const D: usize>() {
    let grid = grid::<D>(Walls::All);
    let mut rng = Rng::seed_from_u64(3);
    for kind in KernelKind::ALL {
        for _ in 0..40 {
            // Near a random limit: within 1e-9 cells of it either way, or exactly on it.
            let (s, _) = realize(
                &grid,
                kind,
                &std::array::from_fn(|_| {
                    let off = [-1e-9, 0.0, 1e-9, 0.25][rng.random_range(0..4)];
                    Spec::Limit(rng.random_range(0..2) == 1, off)
                }),
            );
            let x = [s];
            let refused = check_clearance(kind, &grid, &x).is_err();
            let calls: [&dyn Fn(); 4] = [
                &|| spread_vector(kind, &grid, &x, &[[1.0; D]], &mut FaceVector::zeros(&grid)),
                &|| interpolate_vector(kind, &grid, &FaceVector::zeros(&grid), &x, &mut [[0.0; D]]),
                &|| spread_cell(kind, &grid, &x, &[1.0], &mut CellField::zeros(&grid)),
                &|| {
                    for axis in 0..D {
                        let w = FaceField::zeros(&grid, axis);
                        interpolate_face(kind, &grid, &w, &x, &mut [0.0]);
                    }
                },
            ];
            for call in calls {
                let panicked = catch_unwind(AssertUnwindSafe(call)).is_err();
                assert_eq!(panicked, refused, "{kind} D={D} at {x:?}");
            }
        }
    }
}

/// NaN and infinite coordinates are refused along bounded and periodic axes alike.
pub(super) fn non_finite_points_are_reported<const D: usize>() {
    for walls in WALLS {
        let grid = grid::<D>(walls);
        let good = at(&grid, std::array::from_fn(|d| 0.5 * grid.n()[d] as f64));
        for e in 0..D {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut p = good;
                p[e] = bad;
                let err = check_clearance(KernelKind::Ib4, &grid, &[good, good, p]).unwrap_err();
                check_error(KernelKind::Ib4, &grid, &err, 2, e, bad);
                assert!(err.to_string().contains("non-finite"), "{err}");
            }
        }
    }
    let periodic = Grid::<D>::periodic([8; D], 0.1, [0.0; D]).unwrap();
    let err = check_clearance(KernelKind::Ib3, &periodic, &[[f64::NAN; D]]).unwrap_err();
    assert!(matches!(
        err,
        DeltaError::NonFinitePosition {
            point: 0,
            axis: 0,
            ..
        }
    ));
    assert_eq!(
        check_clearance(KernelKind::Ib3, &periodic, &[[-7.5; D]]),
        Ok(())
    );
}
