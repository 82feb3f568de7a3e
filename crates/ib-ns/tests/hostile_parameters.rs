//! Hostile parameters for the fluid solvers: densities, viscosities, drags and time steps that
//! are NaN, infinite, zero, negative, subnormal or huge, on small periodic and bounded grids,
//! with a hostile body force and a random uniform density field. Construction and a few steps
//! return results or errors; never a panic.
//!
//! `CASES` proptest cases with a fixed seed (or `PROPTEST_CASES`).

use ib_grid::{Boundary, FaceVector, Grid, Side};
use ib_ns::{
    Advection, FluidParams, FluidSolver, FluidState, Forcing, MultigridSolver, PeriodicFftSolver,
};
use proptest::prelude::*;

#[path = "../../../tests/support/proptest_config.rs"]
mod proptest_config;

/// Cases per proptest.
const CASES: u32 = 400;

fn config() -> ProptestConfig {
    proptest_config::config(CASES, 0xf1_0d)
}

/// A real number that is often hostile.
fn real() -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(-1.0),
        1 => Just(0.0),
        1 => Just(1e-320),
        1 => Just(1e308),
        1 => Just(1e23),
        1 => Just(1e-12),
        6 => 0.001..2.0f64,
    ]
}

fn advection() -> impl Strategy<Value = Advection> {
    prop::sample::select(vec![
        Advection::None,
        Advection::Advective,
        Advection::Conservative,
        Advection::SkewSymmetric,
        Advection::Upwind3,
        Advection::Upwind3Limited,
    ])
}

fn boundary() -> impl Strategy<Value = Boundary> {
    prop_oneof![
        Just(Boundary::Periodic),
        Just(Boundary::Bounded {
            lower: Side::NoSlip,
            upper: Side::NoSlip
        }),
        Just(Boundary::Bounded {
            lower: Side::FreeSlip,
            upper: Side::Outflow
        }),
    ]
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn any_fluid_parameters_give_errors_or_steps(
        rho in real(), mu in real(), drag in real(), dt in real(), body in real(),
        density in real(), advection in advection(),
        boundary in prop::array::uniform2(boundary()), multigrid in any::<bool>(),
    ) {
        let grid = Grid::new([8, 8], 0.125, [0.0, 0.0], boundary).unwrap();
        let params = FluidParams { rho, mu, advection, drag };
        let solver: Result<Box<dyn FluidSolver<2>>, _> = if multigrid || !grid.is_periodic() {
            MultigridSolver::new(&grid, params).map(|s| Box::new(s) as _)
        } else {
            PeriodicFftSolver::new(&grid, params).map(|s| Box::new(s) as _)
        };
        let Ok(mut solver) = solver else { return Ok(()) };
        let mut state = FluidState::new(&grid);
        let mut rho_field = FaceVector::zeros(&grid);
        for d in 0..2 {
            rho_field.component_mut(d).as_mut_slice().fill(density);
        }
        let variable = multigrid && density != 1.0;
        for _ in 0..3 {
            let forcing = Forcing {
                body: [body, 0.0],
                density: variable.then_some(&rho_field),
                ..Forcing::none()
            };
            if solver.step(&mut state, &forcing, dt).is_err() {
                break;
            }
        }
    }
}
