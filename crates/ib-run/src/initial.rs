//! Initial fluid velocities named by case files, and the exact solutions they come from.

use crate::case::InitialVelocity;
use ib_ns::exact::{AbcFlow, TaylorGreen2d};

/// The exact velocity of the named flow at `x` and time `t` (`nu = mu / rho`), or `None` for a
/// fluid at rest. `TaylorGreen` is two-dimensional and `Abc` three-dimensional (checked when the
/// case is loaded); both live on the periodic box `[0, 2 pi]^D`. `Uniform` is the same at every
/// point and time (exact on a periodic box).
///
/// # Panics
/// If the flow does not exist in dimension `D` (or a uniform velocity has the wrong length).
#[track_caller]
pub fn exact_velocity<const D: usize>(
    init: &InitialVelocity,
    nu: f64,
    rho: f64,
    x: [f64; D],
    t: f64,
) -> Option<[f64; D]> {
    let v: Vec<f64> = match init {
        InitialVelocity::Rest => return None,
        InitialVelocity::TaylorGreen => {
            assert_eq!(D, 2, "TaylorGreen is a 2D flow");
            TaylorGreen2d { nu, rho }.velocity([x[0], x[1]], t).to_vec()
        }
        InitialVelocity::Uniform(v) => v.clone(),
        InitialVelocity::Abc => {
            assert_eq!(D, 3, "Abc is a 3D flow");
            AbcFlow {
                a: 1.0,
                b: 1.0,
                c: 1.0,
                nu,
                rho,
            }
            .velocity([x[0], x[1], x[2]], t)
            .to_vec()
        }
    };
    Some(std::array::from_fn(|d| v[d]))
}
