//! The uniform-density solver for fully periodic grids (see [`PeriodicFftSolver`]).

use crate::error::FluidError;
use crate::params::FluidParams;
use crate::solver::FluidSolver;
use crate::spectral::RealFftNd;
use crate::state::{FluidState, Forcing, StepInfo};
use crate::symbols::Symbols;
use ib_grid::ops::{advection, divergence_rows, laplacian_face_rows};
use ib_grid::{Boundary, CellField, FaceVector, Grid, Location};
use rustfft::num_complex::Complex;

/// Relative tolerance of the zero-sum check of a volume source: `|sum s| <= tol * sum |s|`.
pub const SOURCE_BALANCE_TOLERANCE: f64 = 1e-10;

/// Fourier-space workspace: plans, symbols, one real row of scratch and the half spectra.
struct Spectral<const D: usize> {
    fft: RealFftNd<D>,
    symbols: Symbols<D>,
    row: Vec<f64>,
    spec_u: [Vec<Complex<f64>>; D],
    spec_p: Vec<Complex<f64>>,
    scale: f64,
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
            row: vec![0.0; grid.n()[D - 1]],
            spec_u: std::array::from_fn(|_| vec![Complex::default(); len]),
            spec_p: vec![Complex::default(); len],
            scale: 1.0 / grid.cell_count() as f64,
        }
    }

    /// Builds the right-hand side from `u` and transforms it (and the source) forward.
    fn forward_rhs(
        &mut self,
        grid: &Grid<D>,
        params: &FluidParams,
        u: &FaceVector<D>,
        adv: [Option<AdvTerm<'_, D>>; 2],
        forcing: &Forcing<'_, D>,
        dt: f64,
    ) {
        // Crank–Nicolson on viscosity and drag: the implicit side is (a0 + drag/2 - b L) u, the
        // explicit side (a0 - drag/2 + b L) u^n.
        let (a0, b) = (params.rho / dt, 0.5 * params.mu);
        let (a_impl, a_expl) = (a0 + 0.5 * params.drag, a0 - 0.5 * params.drag);
        let nl = self.fft.row_len();
        for d in 0..D {
            let ud = u.component(d).as_slice();
            let body = forcing.body[d];
            let f = forcing.force.map(|f| f.component(d).as_slice());
            let n = adv.map(|t| t.map(|(c, n)| (-params.rho * c, n.component(d).as_slice())));
            let (fft, spec) = (&mut self.fft, &mut self.spec_u[d]);
            // Each row of the right-hand side is assembled while its Laplacian is in cache and
            // transformed at once: one pass over memory per component.
            let mut finish_row = |start: usize, r: &mut [f64], lap: bool| {
                let span = start..start + nl;
                let ub = &ud[span.clone()];
                if lap {
                    for (r, &u) in r.iter_mut().zip(ub) {
                        *r = b * *r + a_expl * u + body;
                    }
                } else {
                    for (r, &u) in r.iter_mut().zip(ub) {
                        *r = a_expl * u + body;
                    }
                }
                if let Some(f) = f {
                    for (r, &f) in r.iter_mut().zip(&f[span.clone()]) {
                        *r += f;
                    }
                }
                for (c, n) in n.iter().flatten() {
                    for (r, &n) in r.iter_mut().zip(&n[span.clone()]) {
                        *r += c * n;
                    }
                }
                fft.forward_row(start / nl, r, spec);
            };
            if b != 0.0 {
                laplacian_face_rows(grid, u.component(d), &mut self.row, |start, r| {
                    finish_row(start, r, true)
                });
            } else {
                for start in (0..ud.len()).step_by(nl) {
                    finish_row(start, &mut self.row, false);
                }
            }
            self.fft.forward_axes(&mut self.spec_u[d]);
        }
        if let Some(s) = forcing.source {
            for (r, chunk) in s.as_slice().chunks_exact(nl).enumerate() {
                self.row.copy_from_slice(chunk);
                self.fft.forward_row(r, &mut self.row, &mut self.spec_p);
            }
            self.fft.forward_axes(&mut self.spec_p);
        }
        self.symbols.solve(
            &mut self.spec_u,
            &mut self.spec_p,
            forcing.source.is_some(),
            a_impl,
            b,
            self.scale,
        );
    }

    /// Transforms the solved spectra back into `u` (and `p`).
    fn inverse(&mut self, u: &mut FaceVector<D>, p: Option<&mut CellField<D>>) {
        for d in 0..D {
            self.fft
                .inverse(&mut self.spec_u[d], u.component_mut(d).as_mut_slice());
        }
        if let Some(p) = p {
            self.fft.inverse(&mut self.spec_p, p.as_mut_slice());
        }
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
/// 2. The Helmholtz solve and the projection are done mode by mode in Fourier space. With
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
/// Plans, symbol tables and every buffer (one real row-major scratch array, `D + 1` half spectra,
/// the advection and predictor fields, one cell field for the divergence check) are allocated in
/// [`new`](Self::new); `step` allocates nothing.
pub struct PeriodicFftSolver<const D: usize> {
    grid: Grid<D>,
    params: FluidParams,
    spectral: Spectral<D>,
    adv: FaceVector<D>,
    pred: FaceVector<D>,
    pressure: bool,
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
                        sp.forward_rhs(g, params, &state.u, terms, forcing, 0.5 * dt);
                        sp.inverse(&mut self.pred, None);
                        advection(g, &self.pred, form, &mut state.n_prev);
                        [None, Some((1.0, &state.n_prev))]
                    }
                }
            }
        };
        self.spectral
            .forward_rhs(g, params, &state.u, adv_terms, forcing, dt);
        let p = if self.pressure {
            Some(&mut state.p)
        } else {
            None
        };
        self.spectral.inverse(&mut state.u, p);
        if form.is_some() {
            std::mem::swap(&mut self.adv, &mut state.n_prev);
            state.dt_prev = Some(dt);
        }

        let (max_velocity, finite) = max_abs_finite(&state.u);
        if !finite {
            return Err(FluidError::NonFinite { what: "velocity" });
        }
        let mut max_div = 0.0f64;
        let source = forcing.source.map(|s| s.as_slice());
        divergence_rows(g, &state.u, &mut self.spectral.row, |start, div| {
            if let Some(s) = source {
                for (d, s) in div.iter_mut().zip(&s[start..]) {
                    *d -= s;
                }
            }
            max_div = max_div.max(abs_max_sum(div).0);
        });
        Ok(StepInfo {
            max_div,
            max_velocity,
            cfl: max_velocity * dt / g.h(),
            advection_evaluations,
            linear_iterations: 0,
        })
    }
}

/// `max |u_d|` over all faces, and whether every value is finite.
fn max_abs_finite<const D: usize>(u: &FaceVector<D>) -> (f64, bool) {
    let (mut m, mut sum) = (0.0f64, 0.0);
    for c in u.components() {
        let (cm, cs) = abs_max_sum(c.as_slice());
        m = m.max(cm);
        sum += cs;
    }
    (m, sum.is_finite())
}

/// `(max |x|, sum |x|)`, in independent lanes so that the loop vectorizes (`f64::max` would
/// make it a serial chain). The sum is non-finite exactly when some value is (barring
/// overflow), which `max` alone would not show for a NaN.
fn abs_max_sum(x: &[f64]) -> (f64, f64) {
    const L: usize = 8;
    let (mut m, mut s) = ([0.0f64; L], [0.0f64; L]);
    let chunks = x.chunks_exact(L);
    let rest = chunks.remainder();
    for c in chunks {
        for i in 0..L {
            let a = c[i].abs();
            m[i] = if a > m[i] { a } else { m[i] };
            s[i] += a;
        }
    }
    for (i, v) in rest.iter().enumerate() {
        let a = v.abs();
        m[i] = if a > m[i] { a } else { m[i] };
        s[i] += a;
    }
    (m.iter().fold(0.0, |a, &b| a.max(b)), s.iter().sum())
}
