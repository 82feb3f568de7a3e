//! The coarsest-level direct solve: a dense LU (partial pivoting) of the assembled matrix,
//! bordered by the constant vector when the operator is singular.
//!
//! Nonsingular: `[[A, 0], [0, 1]]`. Singular (constant null space):
//! `[[A, 1], [1^T, 0]] [x; l] = [b; 0]`, whose `x` has zero sum and solves `A x = b - l 1`;
//! for a symmetric `A` this is the pseudo-inverse, so the V-cycle stays symmetric.
//! Inactive slots (Node + Dirichlet boundary nodes) get identity rows. All storage is
//! allocated once; refactoring after a coefficient change allocates nothing.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::perm::PermRef;
use faer::{Mat, MatMut, Par};

use super::level::{Level, for_each_index};
use super::spec::MultigridError;

pub(crate) struct CoarseSolver {
    n: usize,
    lu: Mat<f64>,
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
    rhs: Vec<f64>,
    stack: MemBuffer,
}

impl std::fmt::Debug for CoarseSolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CoarseSolver").field("n", &self.n).finish()
    }
}

impl CoarseSolver {
    pub fn new(level: &Level, singular: bool) -> Result<Self, MultigridError> {
        let n = level.len + 1;
        let req = factor::lu_in_place_scratch::<usize, f64>(n, n, Par::Seq, Default::default())
            .or(solve::solve_in_place_scratch::<usize, f64>(n, 1, Par::Seq));
        let mut s = Self {
            n,
            lu: Mat::zeros(n, n),
            perm: vec![0; n],
            perm_inv: vec![0; n],
            rhs: vec![0.0; n],
            stack: MemBuffer::new(req),
        };
        s.factor(level, singular)?;
        Ok(s)
    }

    /// Assembles and factors the coarsest matrix (no allocation).
    pub fn factor(&mut self, level: &Level, singular: bool) -> Result<(), MultigridError> {
        let n = self.n;
        let nc = n - 1;
        let mut a = self.lu.as_mut();
        a.fill(0.0);
        for_each_index(&level.shape, level.nd, |idx, p| {
            if level.active(idx) {
                a[(p, p)] += level.dtot[p];
                level.offdiag_at(idx, |q, w| a[(p, q)] -= w);
            } else {
                a[(p, p)] = 1.0;
            }
        });
        if singular {
            for p in 0..nc {
                a[(p, nc)] = 1.0;
                a[(nc, p)] = 1.0;
            }
        } else {
            a[(nc, nc)] = 1.0;
        }
        let scale = (0..n).map(|i| a[(i, i)].abs()).fold(0.0, f64::max);
        let (_, _) = factor::lu_in_place(
            a,
            &mut self.perm,
            &mut self.perm_inv,
            Par::Seq,
            MemStack::new(&mut self.stack),
            Default::default(),
        );
        let tiny = scale * f64::EPSILON * n as f64;
        if (0..n).any(|i| self.lu[(i, i)].abs() <= tiny || self.lu[(i, i)].is_nan()) {
            return Err(MultigridError::SingularCoarse);
        }
        Ok(())
    }

    /// `x = A^{-1} b` (in the sense above) on the coarsest level.
    pub fn solve(&mut self, b: &[f64], x: &mut [f64]) {
        let nc = self.n - 1;
        self.rhs[..nc].copy_from_slice(b);
        self.rhs[nc] = 0.0;
        let rhs = MatMut::from_column_major_slice_mut(&mut self.rhs, self.n, 1);
        let perm = PermRef::new_checked(&self.perm, &self.perm_inv, self.n);
        solve::solve_in_place(
            self.lu.as_ref(),
            self.lu.as_ref(),
            perm,
            rhs,
            Par::Seq,
            MemStack::new(&mut self.stack),
        );
        x.copy_from_slice(&self.rhs[..nc]);
    }
}
