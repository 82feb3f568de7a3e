//! The hierarchy: levels, transfers, the coarsest solve, the V-cycle and coefficient updates.

use std::sync::Mutex;

use faer::sparse::{SparseColMat, Triplet};

use super::coarse::CoarseSolver;
use super::level::{Coef, Level, for_each_index};
use super::spec::{
    AxisBc, AxisSpec, Centering, Coarsening, Coefficient, Coefficients, MAX_COARSEST_UNKNOWNS,
    MultigridError, MultigridParams, SideBc,
};
use super::tables::Axis;
use super::transfer::Transfer;

/// Per-level vectors of the V-cycle (level 0's `x` and `b` are the caller's).
#[derive(Debug)]
pub(crate) struct CycleWork {
    pub x: Vec<Vec<f64>>,
    pub b: Vec<Vec<f64>>,
    pub r: Vec<Vec<f64>>,
    /// The coarsest-level correction.
    pub e: Vec<f64>,
    pub coarse: CoarseSolver,
}

/// Geometric multigrid for `a x - div(beta grad x)` on a `D`-dimensional tensor grid.
///
/// See the [module documentation](super) for the operator, layouts, closures and rules.
/// All storage is allocated by [`Multigrid::new`]; [`Multigrid::apply`],
/// [`Multigrid::residual`], [`Multigrid::vcycle`] and the coefficient updates (when a field
/// stays a field) allocate nothing.
pub struct Multigrid<const D: usize> {
    pub(crate) levels: Vec<Level>,
    pub(crate) transfers: Vec<Transfer>,
    pub(crate) work: Mutex<CycleWork>,
    pub(crate) krylov: Mutex<super::krylov::KrylovWork>,
    pub(crate) specs: [AxisSpec; D],
    pub(crate) params: MultigridParams,
    pub(crate) singular: bool,
    pub(crate) symmetric: bool,
    /// Flat indices of the inactive slots (Node + Dirichlet boundary nodes).
    pub(crate) inactive: Vec<usize>,
    /// True after [`Multigrid::update_diag_finest`]: the coarse levels and the coarsest
    /// factorization do not match the fine coefficients, so the V-cycle must not run.
    pub(crate) coarse_stale: bool,
    /// Whether the coarse levels are Galerkin stencils (see [`Coarsening`]).
    pub(crate) galerkin: bool,
}

impl<const D: usize> std::fmt::Debug for Multigrid<D> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Multigrid")
            .field("specs", &self.specs)
            .field(
                "levels",
                &self
                    .levels
                    .iter()
                    .map(|l| &l.shape[..D])
                    .collect::<Vec<_>>(),
            )
            .field("singular", &self.singular)
            .field("symmetric", &self.symmetric)
            .finish()
    }
}

fn check_coef(
    c: &Coefficient<'_>,
    len: usize,
    what: &'static str,
    positive: bool,
) -> Result<Coef, MultigridError> {
    let ok = |v: f64| v.is_finite() && if positive { v > 0.0 } else { v >= 0.0 };
    let requirement = if positive { "> 0" } else { ">= 0" };
    match c {
        Coefficient::Uniform(v) => {
            if !ok(*v) {
                return Err(MultigridError::BadCoefficient { what, requirement });
            }
            Ok(Coef::Uniform(*v))
        }
        Coefficient::Field(f) => {
            if f.len() != len {
                return Err(MultigridError::WrongLength {
                    what,
                    got: f.len(),
                    expected: len,
                });
            }
            if !f.iter().all(|&v| ok(v)) {
                return Err(MultigridError::BadCoefficient { what, requirement });
            }
            Ok(Coef::Field(f.to_vec()))
        }
    }
}

/// Copies `src` into `dst`, reusing a stored field when both are fields.
fn store(dst: &mut Coef, src: Coef) {
    match (dst, src) {
        (Coef::Field(d), Coef::Field(s)) if d.len() == s.len() => d.copy_from_slice(&s),
        (d, s) => *d = s,
    }
}

const BETA_NAMES: [&str; 3] = ["beta[0]", "beta[1]", "beta[2]"];

impl<const D: usize> Multigrid<D> {
    /// Builds the hierarchy, coarsening every axis by 2 while all cell counts are even and
    /// the halved counts stay `>= 4`, and factors the coarsest level.
    ///
    /// # Errors
    /// [`MultigridError`] for an invalid axis (fewer than 2 cells; `DirichletQuadratic` on a
    /// node axis), a bad `h`, a coefficient of the wrong length, sign or finiteness, or a
    /// coarsest level larger than [`MAX_COARSEST_UNKNOWNS`].
    ///
    /// # Panics
    /// If `D` is not 2 or 3.
    #[track_caller]
    pub fn new(
        axes: [AxisSpec; D],
        h: f64,
        coefficients: &Coefficients<'_, D>,
        params: &MultigridParams,
    ) -> Result<Self, MultigridError> {
        assert!(D == 2 || D == 3, "Multigrid supports D = 2 and D = 3");
        if !(h.is_finite() && h > 0.0) {
            return Err(MultigridError::BadParameter {
                name: "h",
                requirement: "finite and > 0",
            });
        }
        if params.max_levels == 0 {
            return Err(MultigridError::BadParameter {
                name: "max_levels",
                requirement: ">= 1",
            });
        }
        let mut symmetric = true;
        let mut has_dirichlet = false;
        for (d, s) in axes.iter().enumerate() {
            if s.cells < 2 {
                return Err(MultigridError::BadAxis {
                    axis: d,
                    reason: "needs at least 2 cells",
                });
            }
            if let AxisBc::Bounded { lower, upper } = s.bc {
                for side in [lower, upper] {
                    has_dirichlet |= side.is_dirichlet();
                    match (s.centering, side) {
                        (Centering::Node, SideBc::DirichletQuadratic) => {
                            return Err(MultigridError::BadAxis {
                                axis: d,
                                reason: "DirichletQuadratic applies to cell-centred axes only",
                            });
                        }
                        (_, SideBc::DirichletQuadratic) | (Centering::Node, SideBc::Neumann) => {
                            symmetric = false
                        }
                        _ => {}
                    }
                }
            }
        }
        // Level specs.
        let mut level_specs = vec![axes];
        loop {
            let cur = level_specs.last().unwrap();
            let can = cur.iter().all(|s| s.cells % 2 == 0 && s.cells / 2 >= 4);
            if !can || level_specs.len() >= params.max_levels {
                break;
            }
            let next = cur.map(|s| AxisSpec {
                cells: s.cells / 2,
                ..s
            });
            level_specs.push(next);
        }
        let coarse_len: usize = level_specs
            .last()
            .unwrap()
            .iter()
            .map(|s| s.extent())
            .product();
        if coarse_len > MAX_COARSEST_UNKNOWNS {
            return Err(MultigridError::CoarsestTooLarge {
                unknowns: coarse_len,
                max: MAX_COARSEST_UNKNOWNS,
            });
        }
        // Fine coefficients.
        let fine_axes: Vec<Axis> = axes.iter().map(|s| Axis::new(s, true)).collect();
        let len: usize = axes.iter().map(|s| s.extent()).product();
        let diag = check_coef(&coefficients.diag, len, "diag", false)?;
        let mut beta = Vec::with_capacity(D);
        for b in 0..D {
            let bl: usize = (0..D)
                .map(|d| {
                    if d == b {
                        axes[d].edges()
                    } else {
                        axes[d].extent()
                    }
                })
                .product();
            beta.push(check_coef(&coefficients.beta[b], bl, BETA_NAMES[b], true)?);
        }
        let galerkin = Self::wants_galerkin(params.coarsening);
        let mut levels = vec![Level::new(fine_axes, h, diag, beta)];
        let mut transfers = Vec::new();
        for (l, specs) in level_specs.iter().enumerate().skip(1) {
            let axes_l: Vec<Axis> = specs.iter().map(|s| Axis::new(s, false)).collect();
            let hl = h * f64::from(1u32 << l);
            let fine = &levels[l - 1];
            let tr = Transfer::new(&fine.axes, &axes_l, params.series_coarsening);
            let mut lev = Level::new(axes_l, hl, Coef::Uniform(0.0), vec![Coef::Uniform(1.0); D]);
            if galerkin {
                tr.galerkin(fine, &mut lev);
            } else {
                tr.coarsen_diag(fine, &mut lev);
                for b in 0..D {
                    tr.coarsen_beta(fine, &mut lev, b);
                }
                lev.update_dtot();
            }
            levels.push(lev);
            transfers.push(tr);
        }
        let singular = !has_dirichlet && Self::diag_is_zero(&levels[0].diag);
        let coarse = CoarseSolver::new(levels.last().unwrap(), singular)?;
        let work = CycleWork {
            x: levels.iter().map(|l| vec![0.0; l.len]).collect(),
            b: levels.iter().map(|l| vec![0.0; l.len]).collect(),
            r: levels.iter().map(|l| vec![0.0; l.len]).collect(),
            e: vec![0.0; levels.last().unwrap().len],
            coarse,
        };
        let mut inactive = Vec::new();
        for_each_index(&levels[0].shape, D, |idx, p| {
            if !levels[0].active(idx) {
                inactive.push(p);
            }
        });
        let mut mg = Self {
            inactive,
            levels,
            transfers,
            work: Mutex::new(work),
            krylov: Mutex::new(super::krylov::KrylovWork::empty()),
            specs: axes,
            params: *params,
            singular,
            symmetric,
            coarse_stale: false,
            galerkin,
        };
        let kw = super::krylov::KrylovWork::new(&mg);
        mg.krylov = Mutex::new(kw);
        Ok(mg)
    }

    fn wants_galerkin(c: Coarsening) -> bool {
        c == Coarsening::Galerkin
    }

    /// True when the coarse operators are Galerkin products (see [`Coarsening`]).
    pub fn is_galerkin(&self) -> bool {
        self.galerkin
    }

    fn diag_is_zero(c: &Coef) -> bool {
        match c {
            Coef::Uniform(v) => *v == 0.0,
            Coef::Field(f) => f.iter().all(|&v| v == 0.0),
        }
    }

    /// Shape of the unknown arrays (C order).
    pub fn shape(&self) -> [usize; D] {
        std::array::from_fn(|d| self.levels[0].shape[d])
    }

    /// Shape of the `beta` field of axis `b`: the unknown shape with axis `b` replaced by its
    /// edge count.
    ///
    /// # Panics
    /// If `b >= D`.
    #[track_caller]
    pub fn beta_shape(&self, b: usize) -> [usize; D] {
        assert!(b < D, "axis {b} out of range");
        std::array::from_fn(|d| self.levels[0].bshape[b][d])
    }

    /// Number of unknown slots (including inactive Node + Dirichlet boundary slots).
    pub fn len(&self) -> usize {
        self.levels[0].len
    }

    /// Always false (a hierarchy has at least 2 cells per axis).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The axis specifications of the finest level.
    pub fn axes(&self) -> &[AxisSpec; D] {
        &self.specs
    }

    /// Number of levels (1 = the direct solve only).
    pub fn levels(&self) -> usize {
        self.levels.len()
    }

    /// Shapes of all levels, finest first.
    pub fn level_shapes(&self) -> Vec<[usize; D]> {
        self.levels
            .iter()
            .map(|l| std::array::from_fn(|d| l.shape[d]))
            .collect()
    }

    /// True when the operator has the constant null space (no Dirichlet side, `diag = 0`).
    pub fn is_singular(&self) -> bool {
        self.singular
    }

    /// True when the fine operator is symmetric (no `DirichletQuadratic`, no Node + Neumann
    /// side), so that [`solve_cg`](super::solve_cg) applies.
    pub fn is_symmetric(&self) -> bool {
        self.symmetric
    }

    /// Whether flat slot `p` is an unknown (false for Node + Dirichlet boundary nodes).
    ///
    /// # Panics
    /// If `p >= self.len()`.
    #[track_caller]
    pub fn is_unknown(&self, p: usize) -> bool {
        assert!(p < self.len(), "index {p} out of range");
        let l = &self.levels[0];
        let mut idx = [0; 3];
        let mut rem = p;
        for d in 0..D {
            idx[d] = rem / l.strides[d];
            rem %= l.strides[d];
        }
        l.active(&idx)
    }

    #[track_caller]
    fn check_len(&self, v: &[f64], what: &str) {
        assert!(
            v.len() == self.len(),
            "{what} has length {}, expected {}",
            v.len(),
            self.len()
        );
    }

    /// `y = A x` with the fine operator (0 on inactive slots).
    ///
    /// # Panics
    /// If a slice length differs from [`Multigrid::len`].
    #[track_caller]
    pub fn apply(&self, x: &[f64], y: &mut [f64]) {
        self.check_len(x, "x");
        self.check_len(y, "y");
        self.levels[0].apply(x, y);
    }

    /// `r = b - A x` (0 on inactive slots).
    ///
    /// # Panics
    /// If a slice length differs from [`Multigrid::len`].
    #[track_caller]
    pub fn residual(&self, b: &[f64], x: &[f64], r: &mut [f64]) {
        self.check_len(b, "b");
        self.check_len(x, "x");
        self.check_len(r, "r");
        self.levels[0].residual(b, x, r);
    }

    /// One V-cycle for `A x = b`, improving `x` in place. Inactive slots of `x` are set to 0.
    ///
    /// # Panics
    /// If a slice length differs from [`Multigrid::len`].
    #[track_caller]
    pub fn vcycle(&self, b: &[f64], x: &mut [f64]) {
        self.check_len(b, "b");
        self.check_len(x, "x");
        assert!(
            !self.coarse_stale,
            "V-cycle on a hierarchy whose coarse levels are stale (update_diag_finest)"
        );
        let mut w = self.work.lock().unwrap_or_else(|e| e.into_inner());
        self.cycle(0, b, x, &mut w);
    }

    /// `z = M r`: one V-cycle from a zero initial guess (the preconditioner). In the singular
    /// case the result is projected to zero mean.
    ///
    /// # Panics
    /// If a slice length differs from [`Multigrid::len`].
    #[track_caller]
    pub fn precondition(&self, r: &[f64], z: &mut [f64]) {
        z.fill(0.0);
        self.vcycle(r, z);
        if self.singular {
            super::krylov::remove_mean(z);
        }
    }

    pub(crate) fn cycle(&self, l: usize, b: &[f64], x: &mut [f64], w: &mut CycleWork) {
        let lev = &self.levels[l];
        if l + 1 == self.levels.len() {
            let mut r = std::mem::take(&mut w.r[l]);
            lev.residual(b, x, &mut r);
            w.coarse.solve(&r, &mut w.e);
            for (xi, ei) in x.iter_mut().zip(&w.e) {
                *xi += ei;
            }
            w.r[l] = r;
            return;
        }
        let nu = self.params.smoothing_steps;
        let omega = self.params.relaxation;
        let colors = lev.colors();
        for _ in 0..nu {
            for c in 0..colors {
                lev.smooth_color(b, x, c, omega, false);
            }
        }
        let mut r = std::mem::take(&mut w.r[l]);
        lev.residual(b, x, &mut r);
        let mut bc = std::mem::take(&mut w.b[l + 1]);
        let mut xc = std::mem::take(&mut w.x[l + 1]);
        let coarse = &self.levels[l + 1];
        self.transfers[l].restrict(lev, coarse, &r, &mut bc);
        xc.fill(0.0);
        self.cycle(l + 1, &bc, &mut xc, w);
        self.transfers[l].prolong_add(lev, coarse, &xc, x);
        w.r[l] = r;
        w.b[l + 1] = bc;
        w.x[l + 1] = xc;
        for _ in 0..nu {
            for c in (0..colors).rev() {
                lev.smooth_color(b, x, c, omega, true);
            }
        }
    }

    /// Chooses how the coarse operators are formed from now on (see [`Coarsening`]) and
    /// recomputes the hierarchy for the current coefficients.
    ///
    /// # Errors
    /// [`MultigridError::SingularCoarse`] if the new coarsest matrix cannot be factored.
    pub fn set_coarsening(&mut self, coarsening: Coarsening) -> Result<(), MultigridError> {
        self.params.coarsening = coarsening;
        self.recoarsen(true, [true; 3])
    }

    /// Replaces all coefficients (see [`Multigrid::update_diag`], [`Multigrid::update_beta`]).
    ///
    /// # Errors
    /// As for those two; on error nothing is changed.
    pub fn set_coefficients(&mut self, c: &Coefficients<'_, D>) -> Result<(), MultigridError> {
        let l0 = &self.levels[0];
        let diag = check_coef(&c.diag, l0.len, "diag", false)?;
        let mut betas = Vec::new();
        for b in 0..D {
            betas.push(check_coef(&c.beta[b], l0.blen(b), BETA_NAMES[b], true)?);
        }
        store(&mut self.levels[0].diag, diag);
        for (b, beta) in betas.into_iter().enumerate() {
            store(&mut self.levels[0].beta[b], beta);
        }
        self.recoarsen(true, [true; 3])
    }

    /// Replaces `diag` and recomputes the hierarchy and the coarsest factorization.
    ///
    /// # Errors
    /// [`MultigridError::WrongLength`] or [`MultigridError::BadCoefficient`] (`diag >= 0`,
    /// finite); nothing is changed then. [`MultigridError::SingularCoarse`] if the new
    /// coarsest matrix cannot be factored.
    pub fn update_diag(&mut self, diag: Coefficient<'_>) -> Result<(), MultigridError> {
        let d = check_coef(&diag, self.len(), "diag", false)?;
        store(&mut self.levels[0].diag, d);
        self.recoarsen(true, [false; 3])
    }

    /// Replaces `beta` of axis `b` and recomputes the hierarchy and the coarsest factorization.
    ///
    /// # Errors
    /// As [`Multigrid::update_diag`] (`beta > 0`, finite, length of
    /// [`Multigrid::beta_shape`]).
    ///
    /// # Panics
    /// If `b >= D`.
    #[track_caller]
    pub fn update_beta(&mut self, b: usize, beta: Coefficient<'_>) -> Result<(), MultigridError> {
        assert!(b < D, "axis {b} out of range");
        let c = check_coef(&beta, self.levels[0].blen(b), BETA_NAMES[b], true)?;
        store(&mut self.levels[0].beta[b], c);
        let mut which = [false; 3];
        which[b] = true;
        self.recoarsen(false, which)
    }

    /// Replaces `diag` on the finest level only, for a solve that uses the fine operator
    /// alone (Jacobi preconditioning): the coarse levels and the coarsest factorization are
    /// left stale until [`Multigrid::refresh_coarse`] (the V-cycle panics meanwhile).
    /// `diag` must be positive somewhere or a Dirichlet side present (never singular).
    pub(crate) fn update_diag_finest(
        &mut self,
        diag: Coefficient<'_>,
    ) -> Result<(), MultigridError> {
        let d = check_coef(&diag, self.len(), "diag", false)?;
        store(&mut self.levels[0].diag, d);
        self.levels[0].update_dtot();
        self.coarse_stale = true;
        Ok(())
    }

    /// Recomputes the coarse levels after [`Multigrid::update_diag_finest`] (nothing to do
    /// otherwise).
    pub(crate) fn refresh_coarse(&mut self) -> Result<(), MultigridError> {
        if self.coarse_stale {
            self.recoarsen(true, [true; 3])?;
        }
        Ok(())
    }

    /// Gershgorin bound on the Jacobi iteration matrix of the fine operator:
    /// `max_i sum_{j != i} |A_ij| / A_ii` over the unknowns. Below 1 the operator is strictly
    /// diagonally dominant and Jacobi-preconditioned Krylov methods converge at a rate set by
    /// this number alone, independent of `h`.
    pub fn jacobi_bound(&self) -> f64 {
        let l = &self.levels[0];
        let mut q = 0.0f64;
        for_each_index(&l.shape, D, |idx, p| {
            let mut s = 0.0;
            l.offdiag_at(idx, |_, w| s += w.abs());
            q = q.max(s / l.dtot[p]);
        });
        q
    }

    fn recoarsen(&mut self, diag: bool, beta: [bool; 3]) -> Result<(), MultigridError> {
        self.coarse_stale = false;
        self.levels[0].update_dtot();
        let galerkin = Self::wants_galerkin(self.params.coarsening);
        // Leaving Galerkin mode: every coarse coefficient must be recomputed.
        let (diag, beta) = if self.galerkin && !galerkin {
            (true, [true; 3])
        } else {
            (diag, beta)
        };
        self.galerkin = galerkin;
        for l in 1..self.levels.len() {
            let (fine, coarse) = self.levels.split_at_mut(l);
            let (fine, coarse) = (&fine[l - 1], &mut coarse[0]);
            if galerkin {
                self.transfers[l - 1].galerkin(fine, coarse);
                continue;
            }
            coarse.stencil = None;
            if diag {
                self.transfers[l - 1].coarsen_diag(fine, coarse);
            }
            for b in 0..D {
                if beta[b] {
                    self.transfers[l - 1].coarsen_beta(fine, coarse, b);
                }
            }
            coarse.update_dtot();
        }
        let has_dirichlet = self.specs.iter().any(|s| match s.bc {
            AxisBc::Periodic => false,
            AxisBc::Bounded { lower, upper } => lower.is_dirichlet() || upper.is_dirichlet(),
        });
        self.singular = !has_dirichlet && Self::diag_is_zero(&self.levels[0].diag);
        let w = self.work.get_mut().unwrap_or_else(|e| e.into_inner());
        w.coarse.factor(self.levels.last().unwrap(), self.singular)
    }

    /// The fine operator as a sparse matrix (rows and columns of inactive slots are empty, so
    /// `to_sparse() * x == apply(x)` for every `x`).
    pub fn to_sparse(&self) -> SparseColMat<usize, f64> {
        let l = &self.levels[0];
        let mut t = Vec::new();
        for_each_index(&l.shape, D, |idx, p| {
            if l.active(idx) {
                t.push(Triplet::new(p, p, l.dtot[p]));
                l.offdiag_at(idx, |q, w| t.push(Triplet::new(p, q, -w)));
            }
        });
        SparseColMat::try_new_from_triplets(l.len, l.len, &t)
            .expect("valid triplets by construction")
    }
}
