//! Incompressible Navier-Stokes solvers on the staggered grid.
