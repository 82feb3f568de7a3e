//! The force-model trait: an elastic energy and its negative gradient.

/// An elastic energy `E(X, t)` of a set of Lagrangian points and its nodal force
/// `F = -dE/dX`.
///
/// # Contract
///
/// - `energy` and `accumulate_force` describe the same function: `accumulate_force` adds
///   exactly `-dE/dX` (every model of this crate has a finite-difference test of that).
/// - `accumulate_force` *adds* into `f` and never overwrites it, so several models can share
///   one force buffer. It does not allocate (it runs once or twice per time step).
/// - `x` and `f` are indexed by point; `f.len() == x.len()`, and both hold at least
///   `max_index() + 1` points. A model does not check this beyond Rust's bounds checks:
///   [`Structure`](crate::Structure) validates models against its point count once, at
///   construction.
/// - Forces are nodal forces (units of force), not force densities: the force a point exerts
///   on the fluid is `F_k`, spread as `f(x) = sum_k F_k delta_h(x - X_k)`.
/// - `is_internal` promises that `sum_k F_k = 0` and `sum_k X_k x F_k = 0` for every `X`
///   (momentum and angular momentum conservation). Models that tie points to the outside
///   world (tethers) or that carry a preferred orientation (beams with a nonzero target
///   curvature) are not internal.
pub trait ForceModel<const D: usize>: Send + Sync + std::fmt::Debug {
    /// Elastic energy `E(X, t)`.
    fn energy(&self, x: &[[f64; D]], t: f64) -> f64;

    /// Adds `-dE/dX` at `(X, t)` into `f` (`f.len() == x.len()`).
    ///
    /// # Panics
    ///
    /// If `x` or `f` hold fewer than `max_index() + 1` points.
    fn accumulate_force(&self, x: &[[f64; D]], t: f64, f: &mut [[f64; D]]);

    /// Short name for plans and logs (`"springs"`, `"beams"`, `"tethers"`...).
    fn name(&self) -> &'static str;

    /// True if the forces sum to zero and exert no net torque for every configuration.
    fn is_internal(&self) -> bool;

    /// Largest point index the model refers to (`None` for a model without points).
    fn max_index(&self) -> Option<usize>;

    /// An upper bound of the model's stiffness at time `t`, in units of force per length.
    ///
    /// The models of this crate return the Gershgorin bound of the largest eigenvalue of the
    /// Hessian `d^2E/dX^2` in their linear regime: `max_i sum_j |H_ij|` over the point blocks.
    /// For springs that is `2 max_i sum |k|` over the links touching point `i`, for tethers
    /// `max_i sum k`, for beams `max_i sum 4 |w| kb` with `w` the point's weight
    /// (1, -2, 1) in the second difference. Bounds of several models add.
    fn stiffness_bound(&self, t: f64) -> f64;
}
