//! [`KernelKind`]: the runtime choice of kernel, as a case file names it.

use crate::kernel::Kernel;
use crate::kernels::{BSpline3, BSpline4, BSpline5, BSpline6, Bao6, Cosine4, Peskin4, Roma3};

/// The regularized delta kernels, chosen at run time.
///
/// The variant names are what case files write (`kernel: Ib4`). Properties (REFERENCES 6.2;
/// sums over integer `j` of `phi(x - j)` for every shift `x`, `M_k = sum (x - j)^k phi`):
///
/// | variant    | type          | width | smooth | even = odd = 1/2 | M1 = 0 | M2 const | M3 = 0 | `sum phi^2` |
/// |------------|---------------|-------|--------|------------------|--------|----------|--------|-------------|
/// | `Ib3`      | [`Roma3`]     | 3     | C^1    | no               | yes    | no       | no     | 1/2         |
/// | `Ib4`      | [`Peskin4`]   | 4     | C^1    | yes              | yes    | no       | no     | 3/8         |
/// | `Ib6`      | [`Bao6`]      | 6     | C^3    | yes              | yes    | K        | yes    | 0.32578     |
/// | `Cosine4`  | [`Cosine4`]   | 4     | C^1    | yes              | **no** | no       | no     | 3/8         |
/// | `BSpline3` | [`BSpline3`]  | 3     | C^1    | no               | yes    | 1/4      | no     | varies      |
/// | `BSpline4` | [`BSpline4`]  | 4     | C^2    | no               | yes    | 1/3      | yes    | varies      |
/// | `BSpline5` | [`BSpline5`]  | 5     | C^3    | no               | yes    | 5/12     | yes    | varies      |
/// | `BSpline6` | [`BSpline6`]  | 6     | C^4    | no               | yes    | 1/2      | yes    | varies      |
///
/// `K = 59/60 - sqrt(29)/20` ([`crate::BAO6_K`]); IB6's `sum phi^2` is exactly
/// `5431/19200 + 51 sqrt(29)/6400`. Every kernel has `sum phi = 1`. Kernels with `M1 = 0`
/// interpolate linear fields exactly and conserve the first moment (torque) of spread forces.
///
/// The enum is `#[non_exhaustive]`: more kernels (IB5, broadened variants) may be added.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub enum KernelKind {
    /// Roma, Peskin and Berger's three-point kernel, [`Roma3`].
    Ib3,
    /// Peskin's four-point kernel, [`Peskin4`] (the default).
    #[default]
    Ib4,
    /// Bao, Kaye and Peskin's six-point C^3 kernel, [`Bao6`].
    Ib6,
    /// The four-point cosine kernel, [`Cosine4`].
    Cosine4,
    /// Quadratic B-spline, [`BSpline3`].
    BSpline3,
    /// Cubic B-spline, [`BSpline4`].
    BSpline4,
    /// Quartic B-spline, [`BSpline5`].
    BSpline5,
    /// Quintic B-spline, [`BSpline6`].
    BSpline6,
}

impl KernelKind {
    /// Every kernel, in declaration order.
    pub const ALL: [KernelKind; 8] = [
        KernelKind::Ib3,
        KernelKind::Ib4,
        KernelKind::Ib6,
        KernelKind::Cosine4,
        KernelKind::BSpline3,
        KernelKind::BSpline4,
        KernelKind::BSpline5,
        KernelKind::BSpline6,
    ];

    /// Number of grid points per axis that carry weight (the support is `|r| < width/2`).
    pub const fn width(self) -> usize {
        match self {
            KernelKind::Ib3 | KernelKind::BSpline3 => 3,
            KernelKind::Ib4 | KernelKind::Cosine4 | KernelKind::BSpline4 => 4,
            KernelKind::BSpline5 => 5,
            KernelKind::Ib6 | KernelKind::BSpline6 => 6,
        }
    }

    /// The clearance, in grid cells, that a point must keep from each boundary of a bounded
    /// axis: half the width, `W/2` (1.5 for IB3, 2 for IB4, 3 for IB6, `N/2` for the
    /// B-spline of order `N`, 2 for the cosine kernel). See [`crate::check_clearance`].
    pub const fn clearance(self) -> f64 {
        0.5 * self.width() as f64
    }

    /// The one-dimensional kernel `phi(r)`, `r` in grid units.
    pub fn phi(self, r: f64) -> f64 {
        match self {
            KernelKind::Ib3 => Roma3::phi(r),
            KernelKind::Ib4 => Peskin4::phi(r),
            KernelKind::Ib6 => Bao6::phi(r),
            KernelKind::Cosine4 => Cosine4::phi(r),
            KernelKind::BSpline3 => BSpline3::phi(r),
            KernelKind::BSpline4 => BSpline4::phi(r),
            KernelKind::BSpline5 => BSpline5::phi(r),
            KernelKind::BSpline6 => BSpline6::phi(r),
        }
    }

    /// Short human-readable name (`"IB4"`, `"bspline3"`, ...), the kernel's [`Kernel::NAME`].
    pub const fn name(self) -> &'static str {
        match self {
            KernelKind::Ib3 => Roma3::NAME,
            KernelKind::Ib4 => Peskin4::NAME,
            KernelKind::Ib6 => Bao6::NAME,
            KernelKind::Cosine4 => Cosine4::NAME,
            KernelKind::BSpline3 => BSpline3::NAME,
            KernelKind::BSpline4 => BSpline4::NAME,
            KernelKind::BSpline5 => BSpline5::NAME,
            KernelKind::BSpline6 => BSpline6::NAME,
        }
    }

    /// True when the first moment vanishes for every shift (linear fields interpolate
    /// exactly, spreading conserves torque). False only for [`KernelKind::Cosine4`].
    pub const fn first_moment_vanishes(self) -> bool {
        !matches!(self, KernelKind::Cosine4)
    }
}

impl std::fmt::Display for KernelKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Calls `$func::<Kernel, W, $D>($args)` for the kernel type of `$kind`.
macro_rules! dispatch {
    ($kind:expr, $func:ident, $D:ident, ($($arg:expr),* $(,)?)) => {
        match $kind {
            $crate::KernelKind::Ib3 => $func::<$crate::Roma3, 3, $D>($($arg),*),
            $crate::KernelKind::Ib4 => $func::<$crate::Peskin4, 4, $D>($($arg),*),
            $crate::KernelKind::Ib6 => $func::<$crate::Bao6, 6, $D>($($arg),*),
            $crate::KernelKind::Cosine4 => $func::<$crate::Cosine4, 4, $D>($($arg),*),
            $crate::KernelKind::BSpline3 => $func::<$crate::BSpline3, 3, $D>($($arg),*),
            $crate::KernelKind::BSpline4 => $func::<$crate::BSpline4, 4, $D>($($arg),*),
            $crate::KernelKind::BSpline5 => $func::<$crate::BSpline5, 5, $D>($($arg),*),
            $crate::KernelKind::BSpline6 => $func::<$crate::BSpline6, 6, $D>($($arg),*),
        }
    };
}
pub(crate) use dispatch;
