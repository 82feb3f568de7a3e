//! What the caller describes: axes, boundary closures, coefficients, cycle parameters, errors.

use thiserror::Error;

/// Where the unknowns of one axis sit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Centering {
    /// At cell centres: `cells` unknowns, the first half a cell from the lower side.
    Cell,
    /// On grid nodes (cell faces): `cells + 1` unknowns on a bounded axis (both boundary nodes
    /// included), `cells` on a periodic axis (node `i` at the lower face of cell `i`).
    Node,
}

/// Homogeneous closure at one side of a bounded axis (see the module doc for the exact rows).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum SideBc {
    /// Value 0 on the boundary. Cell axis: linear ghost `x_g = -x_0`. Node axis: the boundary
    /// node is not an unknown (the operator treats it as 0 and writes 0 there).
    Dirichlet,
    /// Zero normal derivative. Cell axis: zero flux through the wall face. Node axis: the
    /// boundary node is an unknown with the mirror ghost `x_{-1} = x_1`.
    Neumann,
    /// Value 0 on the wall with the quadratic ghost `x_g = -2 x_0 + x_1 / 3` (cell axes only;
    /// finest level only, coarse levels use [`SideBc::Dirichlet`]). Makes the operator
    /// nonsymmetric.
    DirichletQuadratic,
}

impl SideBc {
    /// Whether the closure fixes the value (so the operator has no constant null space).
    pub fn is_dirichlet(self) -> bool {
        !matches!(self, SideBc::Neumann)
    }
}

/// Boundary treatment of one axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum AxisBc {
    /// Periodic wrap.
    Periodic,
    /// Bounded, with one closure per side.
    Bounded {
        /// Closure at the lower side (index 0).
        lower: SideBc,
        /// Closure at the upper side (last index).
        upper: SideBc,
    },
}

/// One axis of the tensor grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct AxisSpec {
    /// Number of grid cells along the axis (at least 2).
    pub cells: usize,
    /// Where the unknowns sit along the axis.
    pub centering: Centering,
    /// Periodic or bounded with closures.
    pub bc: AxisBc,
}

impl AxisSpec {
    /// Number of unknown slots along the axis (the array extent).
    pub fn extent(&self) -> usize {
        match (self.centering, self.bc) {
            (Centering::Node, AxisBc::Bounded { .. }) => self.cells + 1,
            _ => self.cells,
        }
    }

    /// Number of edges (coefficient slots of `beta` along this axis).
    pub fn edges(&self) -> usize {
        match (self.centering, self.bc) {
            (Centering::Cell, AxisBc::Bounded { .. }) => self.cells + 1,
            _ => self.cells,
        }
    }
}

/// A coefficient given by the caller: one number everywhere, or one value per slot (C order).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Coefficient<'a> {
    /// The same value everywhere (no field is stored).
    Uniform(f64),
    /// One value per slot, C order (last axis contiguous).
    Field(&'a [f64]),
}

/// All coefficients of the operator `a x - div(beta grad x)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients<'a, const D: usize> {
    /// The zeroth-order coefficient `a` on the unknowns' shape.
    pub diag: Coefficient<'a>,
    /// The face coefficient per axis `b`, on that axis' edge shape
    /// ([`Multigrid::beta_shape`](super::Multigrid::beta_shape)).
    pub beta: [Coefficient<'a>; D],
}

/// How the coarse-level operators are formed.
///
/// Measured (PCG to 1e-10 with one V-cycle as preconditioner, a ball of density ratio 1000,
/// `cargo test -p ib-ns --release --test multigrid -- --nocapture`): Galerkin keeps the counts
/// bounded (2D N = 32..256: 7, 9, 10, 10) where rediscretization lets them grow (9, 10, 12,
/// 17); in 3D (N = 16..64) both are nearly flat (5, 7, 9 against 7, 8, 10). In time Galerkin
/// loses: one variable-density fluid step at ratio 1000 costs 1.8x more with it on 512^2
/// (16 against 27 Krylov iterations in all, `examples/vd_probe.rs`) and 5x more on 64^3
/// (`cargo bench -p ib-ns --bench variable_density`), because its coarse operators are
/// rebuilt every step and its `5^D`-point coarse stencils make a V-cycle dearer. So the
/// default is rediscretization; Galerkin is for problems where robustness matters more.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Coarsening {
    /// Rediscretize on each level with coarsened coefficients (harmonic along, arithmetic
    /// across): 5/7-point operators, red–black smoothing.
    #[default]
    Rediscretize,
    /// Galerkin `R A P`: `5^D`-point coarse stencils (25 in 2D, 125 in 3D), `2^D`-colour
    /// smoothing. PCG counts stay bounded for large coefficient jumps; costlier to set up
    /// (every coefficient change) and to smooth on the coarse levels.
    Galerkin,
}

/// Cycle parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct MultigridParams {
    /// Red–black Gauss–Seidel sweeps (one red plus one black half-sweep each) before and after
    /// the coarse-grid correction. The same number on both sides keeps the V-cycle symmetric.
    pub smoothing_steps: usize,
    /// Upper bound on the number of levels (at least 1).
    pub max_levels: usize,
    /// Over-relaxation factor of each red–black half-sweep (1 = Gauss–Seidel; in `(0, 2)`).
    pub relaxation: f64,
    /// Coarse `beta` along a cell axis: `true` = weighted harmonic mean of the three fine
    /// faces under the coarse link, `false` = the coincident fine face (see the module doc).
    pub series_coarsening: bool,
    /// Coarse operators: rediscretized or Galerkin.
    pub coarsening: Coarsening,
}

impl Default for MultigridParams {
    fn default() -> Self {
        Self {
            smoothing_steps: 3,
            max_levels: 32,
            relaxation: 1.15,
            series_coarsening: false,
            coarsening: Coarsening::Rediscretize,
        }
    }
}

/// Largest coarsest level (number of unknowns) solved by the dense direct factorization.
pub const MAX_COARSEST_UNKNOWNS: usize = 2048;

/// Why a multigrid hierarchy could not be built or its coefficients changed.
#[derive(Clone, Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum MultigridError {
    /// An axis specification is invalid.
    #[error("axis {axis}: {reason}")]
    BadAxis {
        /// The axis.
        axis: usize,
        /// What is wrong.
        reason: &'static str,
    },
    /// A coefficient field has the wrong length.
    #[error("{what} has {got} values, expected {expected}")]
    WrongLength {
        /// Which coefficient.
        what: &'static str,
        /// Length given.
        got: usize,
        /// Length expected.
        expected: usize,
    },
    /// A coefficient is non-finite or has the wrong sign (`diag >= 0`, `beta > 0`).
    #[error("{what} must be finite and {requirement}")]
    BadCoefficient {
        /// Which coefficient.
        what: &'static str,
        /// What it must be.
        requirement: &'static str,
    },
    /// The grid spacing is not positive and finite, or a parameter is out of range.
    #[error("{name} must be {requirement}")]
    BadParameter {
        /// Which parameter.
        name: &'static str,
        /// What it must be.
        requirement: &'static str,
    },
    /// The coarsest level is too large for the dense direct solve.
    #[error(
        "the coarsest level has {unknowns} unknowns (more than {max}); use cell counts with more factors of 2"
    )]
    CoarsestTooLarge {
        /// Unknowns on the coarsest level.
        unknowns: usize,
        /// The limit.
        max: usize,
    },
    /// The coarsest-level matrix is singular beyond the handled constant null space.
    #[error("the coarsest-level matrix is singular")]
    SingularCoarse,
}
