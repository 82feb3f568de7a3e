//! The uniform-density solver for fully periodic grids (see [`PeriodicFftSolver`]).

use crate::error::FluidError;
use crate::params::FluidParams;
use crate::solver::FluidSolver;
use crate::spectral::{RealFftNd, abs_max_sum};
use crate::state::{FluidState, Forcing, StepInfo};
use crate::symbols::{Coefficients, Symbols};
use ib_grid::ops::{advection, divergence, laplacian_face_row};
use ib_grid::par::BLOCK;
use ib_grid::{Boundary, CellField, FaceVector, Grid, Location};
use rayon::prelude::*;
use rustfft::num_complex::Complex;

/// Relative tolerance of the zero-sum check of a volume source: `|sum s| <= tol * sum |s|`.
pub const SOURCE_BALANCE_TOLERANCE: f64 = 1e-10;

/// Fourier-space workspace: plans, symbols, the half spectra and the divergence of the check.
struct Spectral<const D: usize> {
    fft: RealFftNd<D>,
    symbols: Symbols<D>,
    spec_u: [Vec<Complex<f64>>; D],
    spec_p: Vec<Complex<f64>>,
    scale: f64,
    /// The divergence of the new velocity, for the check.
    div: CellField<D>,
}

/// One explicit advection contribution `-rho * coef * N` to the right-hand side.
type AdvTerm<'a, const D: usize> = (f64, &'a FaceVector<D>);

impl<const D: usize> Spectral<D> {
    fn new(grid: &Grid<D>) -> Self {
        let n = grid.n();
        let fft = RealFftNd::new(n);
        let hs = fft.half_shape();
        let len = fft.half_len();
        Self {
            symbols: Symbols::new(n, grid.h(), hs),
            fft,
            spec_u: std::array::from_fn(|_| vec![Complex::default(); len]),
            spec_p: vec![Complex::default(); len],
            scale: 1.0 / grid.cell_count() as f64,
            div: CellField::zeros(grid),
        }
    }

    /// Builds the right-hand side from `u`, transforms it (and the source) forward and solves
    /// every mode, in the fused pass that also starts the inverse transforms; the pressure is
    /// solved for only when `pressure` (or with a source). [`inverse`](Self::inverse) follows.
    #[allow(clippy::too_many_arguments)]
    fn forward_rhs(
        &mut self,
        grid: &Grid<D>,
        params: &FluidParams,
        u: &FaceVector<D>,
        adv: [Option<AdvTerm<'_, D>>; 2],
        forcing: &Forcing<'_, D>,
        dt: f64,
        pressure: bool,
    ) {
        // Crank–Nicolson on viscosity and drag: the implicit side is (a0 + drag/2 - b L) u, the
        // explicit side (a0 - drag/2 + b L) u^n.
        let (a0, b) = (params.rho / dt, 0.5 * params.mu);
        let (a_impl, a_expl) = (a0 + 0.5 * params.drag, a0 - 0.5 * params.drag);
        let nl = self.fft.row_len();
        for d in 0..D {
            let ud = u.component(d);
            let us = ud.as_slice();
            let body = forcing.body[d];
            let f = forcing.force.map(|f| f.component(d).as_slice());
            let n = adv.map(|t| t.map(|(c, n)| (-params.rho * c, n.component(d).as_slice())));
            // Each row of the right-hand side is assembled while its Laplacian is in cache and
            // transformed at once: one pass over memory per component.
            self.fft.forward_rows(&mut self.spec_u[d], |r, row| {
                let span = r * nl..(r + 1) * nl;
                let ub = &us[span.clone()];
                if b != 0.0 {
                    laplacian_face_row(grid, ud, r, row);
                    for (x, &u) in row.iter_mut().zip(ub) {
                        *x = b * *x + a_expl * u + body;
                    }
                } else {
                    for (x, &u) in row.iter_mut().zip(ub) {
                        *x = a_expl * u + body;
                    }
                }
                if let Some(f) = f {
                    for (x, &f) in row.iter_mut().zip(&f[span.clone()]) {
                        *x += f;
                    }
                }
                for (c, n) in n.iter().flatten() {
                    for (x, &n) in row.iter_mut().zip(&n[span.clone()]) {
                        *x += c * n;
                    }
                }
            });
            self.fft.forward_lead(&mut self.spec_u[d]);
        }
        if let Some(s) = forcing.source {
            let s = s.as_slice();
            self.fft.forward_rows(&mut self.spec_p, |r, row| {
                row.copy_from_slice(&s[r * nl..(r + 1) * nl])
            });
            self.fft.forward_lead(&mut self.spec_p);
        }
        let c = Coefficients {
            with_source: forcing.source.is_some(),
            a0: a_impl,
            b,
            scale: self.scale,
        };
        self.solve(c, pressure || forcing.source.is_some());
    }

    /// The fused pass of every velocity spectrum (and the pressure's, when `with_p`) with the
    /// per-mode solve.
    fn solve(&mut self, c: Coefficients, with_p: bool) {
        let mut specs: Vec<&mut [Complex<f64>]> =
            self.spec_u.iter_mut().map(|s| s.as_mut_slice()).collect();
        if with_p {
            specs.push(&mut self.spec_p);
        }
        let symbols = &self.symbols;
        self.fft.fused(specs, |block| symbols.solve_lines(block, c));
    }

    /// `max |D u - s|` over the cells (`s = 0` without a source), through `self.div`.
    fn max_div(&mut self, grid: &Grid<D>, u: &FaceVector<D>, source: Option<&CellField<D>>) -> f64 {
        divergence(grid, u, &mut self.div);
        let div = self.div.as_slice();
        match source {
            Some(s) => div
                .par_chunks(BLOCK)
                .zip(s.as_slice().par_chunks(BLOCK))
                .map(|(d, s)| {
                    d.iter()
                        .zip(s)
                        .fold(0.0f64, |m, (d, s)| m.max((d - s).abs()))
                })
                .reduce(|| 0.0, f64::max),
            None => div
                .par_chunks(BLOCK)
                .map(|d| abs_max_sum(d).0)
                .reduce(|| 0.0, f64::max),
        }
    }

    /// Finishes the inverse transforms of the solved spectra into `u` (and `p`, which
    /// [`forward_rhs`](Self::forward_rhs) must have solved for). Returns `max |u_d|` over all
    /// faces and whether every value of `u` is finite, found row by row as the rows are
    /// written ([`RealFftNd::inverse_rest_scan`]).
    fn inverse(&mut self, u: &mut FaceVector<D>, p: Option<&mut CellField<D>>) -> (f64, bool) {
        let mut found = (0.0f64, true);
        for d in 0..D {
            let (max, finite) = self
                .fft
                .inverse_rest_scan(&mut self.spec_u[d], u.component_mut(d).as_mut_slice());
            found = (found.0.max(max), found.1 && finite);
        }
        if let Some(p) = p {
            self.fft.inverse_rest(&mut self.spec_p, p.as_mut_slice());
        }
        found
    }
}

/// Exact Crank–Nicolson/projection solver for uniform density on a fully periodic grid.
///
/// # The step
///
/// For `u^n` given, [`step`](FluidSolver::step) solves exactly (to round-off) the coupled
/// Crank–Nicolson system
///
/// ```text
///   rho ((u^{n+1} - u^n)/dt + N^{n+1/2}) + G p^{n+1/2}
///       = (mu L - drag) (u^{n+1} + u^n)/2 + f + body
///   D u^{n+1} = s
/// ```
///
/// 1. The right-hand side `r = (rho/dt - drag/2) u^n + mu/2 L u^n - rho N^{n+1/2} + f + body`
///    is built in
///    real space with the stencils of [`ib_grid::ops`], one component and one row at a time,
///    each row going straight into its real FFT while in cache; each component (and `s`, if
///    present) is transformed forward once.
/// 2. The Helmholtz solve and the projection are done mode by mode in Fourier space, inside
///    the pass that does the last strided axis of the forward transforms and the first of
///    the inverse ones (`D` velocity spectra and the pressure's gathered together, a block of
///    lines at a time, see `spectral`). With
///    `w_d = exp(2 pi i k_d / n_d)`, the MAC operators have the exact symbols
///    `D_d = (w_d - 1)/h` (divergence), `G_d = (1 - conj(w_d))/h` (gradient) and
///    `-lambda = -sum_d 4 sin^2(pi k_d / n_d)/h^2` (Laplacian, at every location), so with
///    `A = rho/dt + drag/2 + mu lambda/2`:
///    `u* = r / A`, `phi = (sum_d D_d u*_d - s) / (-lambda)` (`phi = 0` for `k = 0`),
///    `u_d = u*_d - G_d phi`, `p = A phi`.
/// 3. The `D` velocity components and the pressure are transformed back.
///
/// That is `D` forward and `D + 1` inverse transforms (plus one forward with a source), and
/// `max |D u^{n+1} - s|` sits at round-off.
///
/// # Advection in time
///
/// `N^{n+1/2}` is explicit and second order:
/// - with history (`state.dt_prev = Some(dt_prev)`): variable-step Adams–Bashforth 2,
///   `N^{n+1/2} = (1 + r/2) N(u^n) - (r/2) N(u^{n-1})`, `r = dt / dt_prev`;
/// - on the first step (no history): a midpoint predictor. The same system is solved over
///   `dt/2` with `N(u^n)`, giving a divergence-free `u~^{n+1/2}`, and `N^{n+1/2} = N(u~^{n+1/2})`.
///
/// Either way the step leaves `N(u^n)` in `state.n_prev` and `dt` in `state.dt_prev`.
/// With [`Advection::None`](crate::Advection::None) the term is never computed and the history
/// is left untouched.
///
/// # Normalization
///
/// The transforms are unnormalized in both directions; the factor `1 / (n_0 ... n_{D-1})` is
/// folded into the per-mode solve, so no separate scaling pass is made.
///
/// # Memory
///
/// Plans, symbol tables and every buffer (`D + 1` half spectra, per-thread rows and FFT
/// scratch, the advection and predictor fields, one cell field for the divergence check) are
/// allocated in [`new`](Self::new) (the per-thread ones on the first step in a larger pool);
/// `step` allocates only small bookkeeping: the lists of row slices of the parallel strided FFT
/// passes (one pointer per row, per spectrum, per pass).
///
/// # Threads
///
/// Every pass of the step (advection, the right-hand side with its row transforms, the strided
/// transforms, the per-mode solve, the inverse, the checks) runs on the current rayon pool, split
/// into blocks of whole rows or lines. No value is computed differently for a different split,
/// and the reductions of the checks are maxima (exact in any order) over fixed blocks, so the
/// step is bit-identical for any number of threads.
pub struct PeriodicFftSolver<const D: usize> {
    grid: Grid<D>,
    params: FluidParams,
    spectral: Spectral<D>,
    adv: FaceVector<D>,
    pred: FaceVector<D>,
    pressure: bool,
    check_div: bool,
}

impl<const D: usize> PeriodicFftSolver<D> {
    /// Plans the transforms and allocates every buffer for `grid`.
    ///
    /// # Errors
    /// [`FluidError::BadParameter`] for invalid `params`, [`FluidError::UnsupportedBoundary`]
    /// if an axis is not periodic.
    pub fn new(grid: &Grid<D>, params: FluidParams) -> Result<Self, FluidError> {
        params.validate()?;
        for axis in 0..D {
            match grid.boundary(axis) {
                Boundary::Periodic => {}
                boundary => {
                    return Err(FluidError::UnsupportedBoundary {
                        solver: "periodic FFT",
                        axis,
                        boundary,
                    });
                }
            }
        }
        Ok(Self {
            grid: grid.clone(),
            params,
            spectral: Spectral::new(grid),
            adv: FaceVector::zeros(grid),
            pred: FaceVector::zeros(grid),
            pressure: true,
            check_div: true,
        })
    }

    /// Whether `step` transforms the pressure back into `state.p` (the default). Turning it off
    /// saves one inverse transform per step when the pressure is not looked at (between
    /// outputs, say); `state.p` then keeps its old value. The velocity is unaffected: the
    /// scheme is not incremental in the pressure. Same as [`FluidSolver::set_pressure_output`].
    pub fn set_pressure_output(&mut self, on: bool) {
        self.pressure = on;
    }

    /// See [`set_pressure_output`](Self::set_pressure_output).
    pub fn pressure_output(&self) -> bool {
        self.pressure
    }

    #[track_caller]
    fn check_shapes(&self, state: &FluidState<D>, forcing: &Forcing<'_, D>) {
        let g = &self.grid;
        let cell = g.shape(Location::Cell);
        let faces_ok =
            |u: &FaceVector<D>| (0..D).all(|d| u.component(d).shape() == g.face_shape(d));
        assert!(faces_ok(&state.u), "state.u does not match the solver grid");
        assert!(
            faces_ok(&state.n_prev),
            "state.n_prev does not match the solver grid"
        );
        assert_eq!(
            state.p.shape(),
            cell,
            "state.p does not match the solver grid"
        );
        if let Some(f) = forcing.force {
            assert!(faces_ok(f), "forcing.force does not match the solver grid");
        }
        if let Some(s) = forcing.source {
            assert_eq!(
                s.shape(),
                cell,
                "forcing.source does not match the solver grid"
            );
        }
    }
}

impl<const D: usize> FluidSolver<D> for PeriodicFftSolver<D> {
    fn name(&self) -> &'static str {
        "periodic FFT"
    }

    fn grid(&self) -> &Grid<D> {
        &self.grid
    }

    fn params(&self) -> &FluidParams {
        &self.params
    }

    fn set_pressure_output(&mut self, on: bool) {
        self.pressure = on;
    }

    fn set_divergence_check(&mut self, on: bool) {
        self.check_div = on;
    }

    /// # Panics
    /// If a field of `state` or `forcing` does not match the solver grid.
    #[track_caller]
    fn step(
        &mut self,
        state: &mut FluidState<D>,
        forcing: &Forcing<'_, D>,
        dt: f64,
    ) -> Result<StepInfo, FluidError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(FluidError::BadParameter {
                name: "dt",
                value: dt,
                requirement: "positive and finite",
            });
        }
        if forcing.body.iter().any(|b| !b.is_finite()) {
            return Err(FluidError::NonFinite { what: "body force" });
        }
        self.check_shapes(state, forcing);
        if forcing.density.is_some() {
            return Err(FluidError::Unsupported {
                solver: "periodic FFT",
                what: "a variable density (use the multigrid solver)",
            });
        }
        if let Some(s) = forcing.source {
            let total = s.sum();
            let scale: f64 = s.as_slice().iter().map(|v| v.abs()).sum();
            if !(total.is_finite() && scale.is_finite()) {
                return Err(FluidError::NonFinite { what: "source" });
            }
            if total.abs() > SOURCE_BALANCE_TOLERANCE * scale {
                return Err(FluidError::UnbalancedSource { total, scale });
            }
        }
        let (g, params) = (&self.grid, &self.params);
        let form = params.advection.form();
        let advection_evaluations = match (form, state.dt_prev) {
            (None, _) => 0,
            (Some(_), Some(_)) => 1,
            (Some(_), None) => 2,
        };
        let adv_terms = match form {
            None => [None, None],
            Some(form) => {
                advection(g, &state.u, form, &mut self.adv);
                match state.dt_prev {
                    Some(dt_prev) => {
                        let r = dt / dt_prev;
                        [
                            Some((1.0 + 0.5 * r, &self.adv)),
                            Some((-0.5 * r, &state.n_prev)),
                        ]
                    }
                    None => {
                        // Midpoint predictor: u~ over dt/2 with N(u^n), then N(u~) in n_prev.
                        let sp = &mut self.spectral;
                        let terms = [Some((1.0, &self.adv)), None];
                        sp.forward_rhs(g, params, &state.u, terms, forcing, 0.5 * dt, false);
                        sp.inverse(&mut self.pred, None);
                        advection(g, &self.pred, form, &mut state.n_prev);
                        [None, Some((1.0, &state.n_prev))]
                    }
                }
            }
        };
        let pressure = self.pressure;
        self.spectral
            .forward_rhs(g, params, &state.u, adv_terms, forcing, dt, pressure);
        let p = if pressure { Some(&mut state.p) } else { None };
        let (max_velocity, finite) = self.spectral.inverse(&mut state.u, p);
        if form.is_some() {
            std::mem::swap(&mut self.adv, &mut state.n_prev);
            state.dt_prev = Some(dt);
        }

        if !finite {
            return Err(FluidError::NonFinite { what: "velocity" });
        }
        let max_div = self
            .check_div
            .then(|| self.spectral.max_div(g, &state.u, forcing.source));
        Ok(StepInfo {
            max_div,
            max_velocity,
            cfl: max_velocity * dt / g.h(),
            advection_evaluations,
            linear_iterations: 0,
        })
    }
}

/// The phases of one step, timed (see [`phase_profile::profile`]). Not part of the stable API.
#[doc(hidden)]
pub mod phase_profile;
