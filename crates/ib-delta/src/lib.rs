//! Regularized delta kernels, spreading and interpolation between Lagrangian points and the staggered grid.
