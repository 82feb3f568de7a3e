//! faer's matrix-free traits for the operator and the preconditioners (V-cycle, Jacobi), and
//! the preconditioned Krylov solves (a fused conjugate gradient; faer's BiCGStab).

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::matrix_free::bicgstab::{BicgError, BicgParams, bicgstab, bicgstab_scratch};
use faer::matrix_free::{IdentityPrecond, InitialGuessStatus, LinOp, Precond};
use faer::{MatMut, MatRef, Par};
use thiserror::Error;

use super::hierarchy::Multigrid;

/// Krylov storage owned by the hierarchy: faer's scratch and a copy of the right-hand side.
pub(crate) struct KrylovWork {
    stack: MemBuffer,
    rhs: Vec<f64>,
    /// Conjugate-gradient vectors: residual, preconditioned residual, direction, `A p`.
    cg: [Vec<f64>; 4],
}

impl std::fmt::Debug for KrylovWork {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("KrylovWork").finish_non_exhaustive()
    }
}

impl KrylovWork {
    pub fn empty() -> Self {
        Self {
            stack: MemBuffer::new(StackReq::EMPTY),
            rhs: Vec::new(),
            cg: Default::default(),
        }
    }

    pub fn new<const D: usize>(mg: &Multigrid<D>) -> Self {
        let pc = mg.preconditioner();
        let req = bicgstab_scratch(IdentityPrecond { dim: mg.len() }, pc, mg, 1, Par::Seq);
        Self {
            stack: MemBuffer::new(req),
            rhs: vec![0.0; mg.len()],
            cg: std::array::from_fn(|_| vec![0.0; mg.len()]),
        }
    }
}

pub(crate) fn remove_mean(v: &mut [f64]) -> f64 {
    let m = v.iter().sum::<f64>() / v.len() as f64;
    for x in v.iter_mut() {
        *x -= m;
    }
    m
}

/// Calls `f(in, out)` on contiguous slices of each column of `rhs`/`out`. faer's Krylov
/// methods hand over contiguous columns; other (strided) operands are copied, which allocates.
fn for_columns(mut out: MatMut<'_, f64>, rhs: MatRef<'_, f64>, f: impl Fn(&[f64], &mut [f64])) {
    for j in 0..rhs.ncols() {
        let r = rhs.col(j);
        let o = out.rb_mut().col_mut(j);
        match (r.try_as_col_major(), o.try_as_col_major_mut()) {
            (Some(r), Some(o)) => f(r.as_slice(), o.as_slice_mut()),
            _ => {
                let tmp_in: Vec<f64> = r.iter().copied().collect();
                let mut tmp_out = vec![0.0; out.nrows()];
                f(&tmp_in, &mut tmp_out);
                let mut o = out.rb_mut().col_mut(j);
                for i in 0..o.nrows() {
                    o[i] = tmp_out[i];
                }
            }
        }
    }
}

use faer::reborrow::ReborrowMut;

impl<const D: usize> LinOp<f64> for Multigrid<D> {
    fn apply_scratch(&self, _rhs_ncols: usize, _par: Par) -> StackReq {
        StackReq::EMPTY
    }
    fn nrows(&self) -> usize {
        self.len()
    }
    fn ncols(&self) -> usize {
        self.len()
    }
    fn apply(&self, out: MatMut<'_, f64>, rhs: MatRef<'_, f64>, _par: Par, _: &mut MemStack) {
        for_columns(out, rhs, |x, y| self.levels[0].apply(x, y));
    }
    fn conj_apply(&self, out: MatMut<'_, f64>, rhs: MatRef<'_, f64>, par: Par, s: &mut MemStack) {
        LinOp::apply(self, out, rhs, par, s);
    }
}

/// The V-cycle as a faer preconditioner: `M r` is one V-cycle from a zero initial guess
/// (projected to zero mean in the singular case). Symmetric when the operator is.
#[derive(Clone, Copy, Debug)]
pub struct VCycle<'a, const D: usize>(pub &'a Multigrid<D>);

impl<const D: usize> Multigrid<D> {
    /// The V-cycle preconditioner (for faer's Krylov solvers).
    pub fn preconditioner(&self) -> VCycle<'_, D> {
        VCycle(self)
    }
}

impl<const D: usize> LinOp<f64> for VCycle<'_, D> {
    fn apply_scratch(&self, _rhs_ncols: usize, _par: Par) -> StackReq {
        StackReq::EMPTY
    }
    fn nrows(&self) -> usize {
        self.0.len()
    }
    fn ncols(&self) -> usize {
        self.0.len()
    }
    fn apply(&self, out: MatMut<'_, f64>, rhs: MatRef<'_, f64>, _par: Par, _: &mut MemStack) {
        for_columns(out, rhs, |r, z| self.0.precondition(r, z));
    }
    fn conj_apply(&self, out: MatMut<'_, f64>, rhs: MatRef<'_, f64>, par: Par, s: &mut MemStack) {
        LinOp::apply(self, out, rhs, par, s);
    }
}

impl<const D: usize> Precond<f64> for VCycle<'_, D> {}

/// Jacobi (diagonal) preconditioning with the fine operator's diagonal: `z = r / A_ii`.
/// Symmetric positive definite; uses only the finest level.
#[derive(Clone, Copy, Debug)]
pub struct Jacobi<'a, const D: usize>(pub &'a Multigrid<D>);

impl<const D: usize> LinOp<f64> for Jacobi<'_, D> {
    fn apply_scratch(&self, _rhs_ncols: usize, _par: Par) -> StackReq {
        StackReq::EMPTY
    }
    fn nrows(&self) -> usize {
        self.0.len()
    }
    fn ncols(&self) -> usize {
        self.0.len()
    }
    fn apply(&self, out: MatMut<'_, f64>, rhs: MatRef<'_, f64>, _par: Par, _: &mut MemStack) {
        let dinv = &self.0.levels[0].dinv;
        for_columns(out, rhs, |r, z| {
            for ((z, &r), &d) in z.iter_mut().zip(r).zip(dinv) {
                *z = r * d;
            }
            for &p in &self.0.inactive {
                z[p] = 0.0;
            }
            if self.0.singular {
                remove_mean(z);
            }
        });
    }
    fn conj_apply(&self, out: MatMut<'_, f64>, rhs: MatRef<'_, f64>, par: Par, s: &mut MemStack) {
        LinOp::apply(self, out, rhs, par, s);
    }
}

impl<const D: usize> Precond<f64> for Jacobi<'_, D> {}

/// The preconditioner of a Krylov solve.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Preconditioner {
    /// One multigrid V-cycle from zero ([`VCycle`]): iteration counts independent of `h`.
    #[default]
    VCycle,
    /// The fine diagonal ([`Jacobi`]): far cheaper per iteration, and enough when the
    /// operator is strongly diagonally dominant ([`Multigrid::jacobi_bound`] well below 1, as
    /// for a Helmholtz operator with `mu dt / (rho h^2)` small).
    Jacobi,
}

/// Parameters of a Krylov solve.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct SolveParams {
    /// Stop when `||b - A x|| <= rel_tolerance * ||b||` (2-norm; `b` after the mean
    /// projection in the singular case).
    pub rel_tolerance: f64,
    /// Iteration limit.
    pub max_iterations: usize,
}

impl Default for SolveParams {
    fn default() -> Self {
        Self {
            rel_tolerance: 1e-10,
            max_iterations: 200,
        }
    }
}

/// What a converged solve reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolveInfo {
    /// Krylov iterations (one preconditioner application each for CG, two for BiCGStab).
    pub iterations: usize,
    /// Final `||b - A x|| / ||b||` as computed by the Krylov method.
    pub relative_residual: f64,
    /// Singular case only: the mean removed from `b` before solving (0 otherwise).
    pub removed_mean: f64,
}

/// Why a Krylov solve failed.
#[derive(Clone, Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum SolveError {
    /// The iteration limit was reached.
    #[error(
        "not converged after {iterations} iterations: relative residual {relative_residual:e} > tolerance {tolerance:e}"
    )]
    NotConverged {
        /// Iterations done.
        iterations: usize,
        /// Relative residual reached.
        relative_residual: f64,
        /// Tolerance asked for.
        tolerance: f64,
    },
    /// The right-hand side or the initial guess holds NaN or infinity.
    #[error("non-finite {what}")]
    NonFinite {
        /// Which input.
        what: &'static str,
    },
    /// CG found the operator or the preconditioner not positive definite (use BiCGStab for a
    /// nonsymmetric configuration).
    #[error("conjugate gradient breakdown: {what} not positive definite")]
    NotPositiveDefinite {
        /// Operator or preconditioner.
        what: &'static str,
    },
    /// A tolerance or limit is out of range.
    #[error("bad solve parameter: {0}")]
    BadParameter(&'static str),
}

enum Method {
    Cg,
    Bicgstab,
}

/// Dispatches a call generic over the preconditioner on `$pc`, binding it to `$name`.
macro_rules! with_precond {
    ($mg:expr, $pc:expr, $name:ident => $body:expr) => {
        match $pc {
            Preconditioner::VCycle => {
                assert!(
                    !$mg.coarse_stale,
                    "V-cycle on a hierarchy whose coarse levels are stale"
                );
                let $name = $mg.preconditioner();
                $body
            }
            Preconditioner::Jacobi => {
                let $name = Jacobi($mg);
                $body
            }
        }
    };
}

#[track_caller]
fn solve<const D: usize>(
    mg: &Multigrid<D>,
    b: &[f64],
    x: &mut [f64],
    params: &SolveParams,
    method: Method,
    pc: Preconditioner,
) -> Result<SolveInfo, SolveError> {
    assert!(
        b.len() == mg.len() && x.len() == mg.len(),
        "b and x must have length len()"
    );
    if !(params.rel_tolerance.is_finite() && params.rel_tolerance > 0.0) {
        return Err(SolveError::BadParameter(
            "rel_tolerance must be finite and > 0",
        ));
    }
    if !b.iter().all(|v| v.is_finite()) {
        return Err(SolveError::NonFinite {
            what: "right-hand side",
        });
    }
    if !x.iter().all(|v| v.is_finite()) {
        return Err(SolveError::NonFinite {
            what: "initial guess",
        });
    }
    let mut kw = mg.krylov.lock().unwrap_or_else(|e| e.into_inner());
    let kw = &mut *kw;
    kw.rhs.copy_from_slice(b);
    for &p in &mg.inactive {
        kw.rhs[p] = 0.0;
    }
    let removed_mean = if mg.singular {
        remove_mean(x);
        remove_mean(&mut kw.rhs)
    } else {
        0.0
    };
    let n = mg.len();
    let tol = params.rel_tolerance;
    let res = match method {
        Method::Cg => {
            let r = match pc {
                Preconditioner::VCycle => {
                    assert!(
                        !mg.coarse_stale,
                        "V-cycle on a hierarchy whose coarse levels are stale"
                    );
                    pcg(mg, &kw.rhs, x, &mut kw.cg, params, |r, z| {
                        mg.precondition(r, z)
                    })
                }
                Preconditioner::Jacobi => {
                    let dinv = &mg.levels[0].dinv;
                    pcg(mg, &kw.rhs, x, &mut kw.cg, params, |r, z| {
                        for ((z, &r), &d) in z.iter_mut().zip(r).zip(dinv) {
                            *z = r * d;
                        }
                        if mg.singular {
                            remove_mean(z);
                        }
                    })
                }
            };
            r.map_err(|e| match e {
                SolveError::NotConverged {
                    relative_residual, ..
                } => SolveError::NotConverged {
                    iterations: params.max_iterations,
                    relative_residual,
                    tolerance: tol,
                },
                e => e,
            })
        }
        Method::Bicgstab => {
            let rhs = MatRef::from_column_major_slice(&kw.rhs, n, 1);
            let out = MatMut::from_column_major_slice_mut(x, n, 1);
            let stack = MemStack::new(&mut kw.stack);
            let p = BicgParams {
                initial_guess: InitialGuessStatus::MaybeNonZero,
                abs_tolerance: 0.0,
                rel_tolerance: tol,
                max_iters: params.max_iterations,
                ..Default::default()
            };
            let r = with_precond!(mg, pc, m => bicgstab(
                out,
                IdentityPrecond { dim: n },
                m,
                mg,
                rhs,
                p,
                |_| {},
                Par::Seq,
                stack,
            ));
            r.map(|i| (i.iter_count, i.rel_residual))
                .map_err(|e| match e {
                    BicgError::NoConvergence { rel_residual, .. } => SolveError::NotConverged {
                        iterations: params.max_iterations,
                        relative_residual: rel_residual,
                        tolerance: tol,
                    },
                })
        }
    };
    if mg.singular {
        remove_mean(x);
    }
    let (iterations, relative_residual) = res?;
    Ok(SolveInfo {
        iterations,
        relative_residual,
        removed_mean,
    })
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Preconditioned conjugate gradients (Hestenes–Stiefel with the recurrence residual, the
/// same iteration as faer's, with the vector updates fused into single passes): returns
/// `(iterations, ||r|| / ||b||)`. `b` is zero on inactive slots (so is every residual, since
/// `A x` is) and has zero mean in the singular case. The preconditioner `m(r, z)` writes `z`.
fn pcg<const D: usize>(
    mg: &Multigrid<D>,
    b: &[f64],
    x: &mut [f64],
    [r, z, p, q]: &mut [Vec<f64>; 4],
    params: &SolveParams,
    mut m: impl FnMut(&[f64], &mut [f64]),
) -> Result<(usize, f64), SolveError> {
    let lev = &mg.levels[0];
    let bnorm = dot(b, b).sqrt();
    if bnorm == 0.0 {
        x.fill(0.0);
        return Ok((0, 0.0));
    }
    let target = params.rel_tolerance * bnorm;
    lev.residual(b, x, r);
    let mut rnorm = dot(r, r).sqrt();
    if rnorm <= target {
        return Ok((0, rnorm / bnorm));
    }
    m(r, z);
    let mut rz = dot(r, z);
    if rz.is_nan() || rz <= 0.0 {
        return Err(SolveError::NotPositiveDefinite {
            what: "preconditioner",
        });
    }
    p.copy_from_slice(z);
    for it in 1..=params.max_iterations {
        lev.apply(p, q);
        let pq = dot(p, q);
        if pq.is_nan() || pq <= 0.0 {
            return Err(SolveError::NotPositiveDefinite { what: "operator" });
        }
        let alpha = rz / pq;
        let mut rr = 0.0;
        for (((xi, ri), &pi), &qi) in x.iter_mut().zip(r.iter_mut()).zip(&*p).zip(&*q) {
            *xi += alpha * pi;
            *ri -= alpha * qi;
            rr += *ri * *ri;
        }
        rnorm = rr.sqrt();
        if rnorm <= target {
            return Ok((it, rnorm / bnorm));
        }
        m(r, z);
        let rz_new = dot(r, z);
        if rz_new.is_nan() || rz_new <= 0.0 {
            return Err(SolveError::NotPositiveDefinite {
                what: "preconditioner",
            });
        }
        let beta = rz_new / rz;
        rz = rz_new;
        for (pi, &zi) in p.iter_mut().zip(&*z) {
            *pi = zi + beta * *pi;
        }
    }
    Err(SolveError::NotConverged {
        iterations: params.max_iterations,
        relative_residual: rnorm / bnorm,
        tolerance: params.rel_tolerance,
    })
}

/// Solves `A x = b` by conjugate gradients preconditioned with one V-cycle, starting from `x`.
///
/// For symmetric configurations ([`Multigrid::is_symmetric`]). Right-hand-side entries on
/// inactive slots are ignored. Singular case ([`Multigrid::is_singular`]): the mean of `b` is
/// removed (and reported in [`SolveInfo::removed_mean`]), and `x` is returned with zero mean.
///
/// # Errors
/// [`SolveError`] on non-finite input, a non-positive-definite breakdown, or no convergence
/// within `params.max_iterations` (then `x` holds the last iterate).
///
/// # Panics
/// If `b` or `x` does not have length [`Multigrid::len`].
#[track_caller]
pub fn solve_cg<const D: usize>(
    mg: &Multigrid<D>,
    b: &[f64],
    x: &mut [f64],
    params: &SolveParams,
) -> Result<SolveInfo, SolveError> {
    solve(mg, b, x, params, Method::Cg, Preconditioner::VCycle)
}

/// [`solve_cg`] with a chosen preconditioner ([`Preconditioner::Jacobi`] needs only the
/// fine level).
///
/// # Errors
/// As [`solve_cg`].
///
/// # Panics
/// As [`solve_cg`].
#[track_caller]
pub fn solve_cg_with<const D: usize>(
    mg: &Multigrid<D>,
    b: &[f64],
    x: &mut [f64],
    params: &SolveParams,
    preconditioner: Preconditioner,
) -> Result<SolveInfo, SolveError> {
    solve(mg, b, x, params, Method::Cg, preconditioner)
}

/// Solves `A x = b` by BiCGStab right-preconditioned with one V-cycle, starting from `x`
/// (for nonsymmetric configurations; works for symmetric ones too). The residual tested is
/// the true one. Inactive slots and the singular case as [`solve_cg`].
///
/// # Errors
/// As [`solve_cg`] (without the positive-definite breakdown).
///
/// # Panics
/// If `b` or `x` does not have length [`Multigrid::len`].
#[track_caller]
pub fn solve_bicgstab<const D: usize>(
    mg: &Multigrid<D>,
    b: &[f64],
    x: &mut [f64],
    params: &SolveParams,
) -> Result<SolveInfo, SolveError> {
    solve(mg, b, x, params, Method::Bicgstab, Preconditioner::VCycle)
}

/// [`solve_bicgstab`] with a chosen preconditioner (right preconditioning).
///
/// # Errors
/// As [`solve_bicgstab`].
///
/// # Panics
/// As [`solve_bicgstab`].
#[track_caller]
pub fn solve_bicgstab_with<const D: usize>(
    mg: &Multigrid<D>,
    b: &[f64],
    x: &mut [f64],
    params: &SolveParams,
    preconditioner: Preconditioner,
) -> Result<SolveInfo, SolveError> {
    solve(mg, b, x, params, Method::Bicgstab, preconditioner)
}
