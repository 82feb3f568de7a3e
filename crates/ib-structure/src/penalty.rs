//! Kim and Peskin's penalty mass: massive ghost points tied to IB points by stiff springs.

use crate::error::{at_least, finite, in_range, positive};
use crate::{ForceModel, StructureError};

/// One ghost point: the IB point it is tied to, its mass and the stiffness of the tie.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Ghost {
    /// The IB point the ghost is tied to (each point carries at most one ghost).
    pub index: usize,
    /// Mass `M` of the ghost (in 2D, mass per unit depth), finite and > 0.
    pub mass: f64,
    /// Stiffness `K` of the tie (force per length), finite and > 0.
    pub stiffness: f64,
}

/// How [`PenaltyMass::from_line_density`] weights the two end points of a curve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum CurveEnds {
    /// Every point carries `rho ds`. Right for a closed curve of `N` points (total
    /// `rho N ds = rho L`); for an open curve it is IBAMR's `ex3` convention, whose total is
    /// `rho N ds = rho (L + ds)`.
    Full,
    /// Trapezoidal rule for an open curve: the two end points carry `rho ds / 2`, the others
    /// `rho ds`, so the total is exactly `rho (N - 1) ds = rho L`.
    Half,
}

/// Kim and Peskin's penalty mass (Phys. Fluids 19, 053103, 2007): each tied IB point `X_k`
/// (massless, moving with the fluid) is pulled by a spring of stiffness `K_k` towards a ghost
/// point `Y_k` of mass `M_k` that carries the structure's excess mass.
///
/// - force on the fluid at `X_k`: `F_k = K_k (Y_k - X_k)`, added to the elastic forces;
/// - ghost dynamics: `M_k Y_k'' = -K_k (Y_k - X_k) + M_k g` (gravity acts on the excess mass
///   only; the fluid's own weight is balanced by the hydrostatic pressure).
///
/// No mass is spread to the grid, so a uniform-density (FFT) fluid solver stays usable. The
/// springs must be stiff enough that `|Y - X| << h` and soft enough for the explicit update
/// (`sqrt(K/M) dt <~ 1` is Kim and Peskin's guidance; the hard limit is `2`, see below).
///
/// # One step
///
/// The object holds the ghost state `(Y^n, V^n)` and fits a midpoint IB step:
///
/// ```text
/// predict(dt)            Y^{n+1/2} = Y^n + dt/2 V^n
/// accumulate_force(x, f) f_k += K (Y^{n+1/2} - X^{n+1/2})        (x = X^{n+1/2})
/// finish(x, g, dt)       V^{n+1} = V^n + dt (-K (Y^{n+1/2} - X^{n+1/2}) / M + g)
///                        Y^{n+1} = Y^n + dt (V^n + V^{n+1}) / 2
/// ```
///
/// Outside a step (before [`predict`](Self::predict), after [`finish`](Self::finish)) the
/// force and [`spring_energy`](Self::spring_energy) use `Y^n`; between them, `Y^{n+1/2}`
/// ([`force_positions`](Self::force_positions)).
///
/// Since `Y^n + dt/2 (V^n + V^{n+1}) = Y^{n+1/2} + dt/2 V^{n+1}`, this is the position
/// Stormer-Verlet (drift-kick-drift) scheme for the ghost: second order, symplectic and
/// time-reversible when `X` is prescribed. It is the update written in IBAMR's
/// `PenaltyIBMethod::midpointStep`, `Y^{n+1} = Y^n + dt V^{n+1/2}`,
/// `V^{n+1} = V^n + dt (-K (Y^{n+1/2} - X^{n+1/2}) / M + g)`, when
/// `V^{n+1/2} = (V^n + V^{n+1}) / 2` uses the new velocity just computed. (IBAMR's code forms
/// `V^{n+1/2}` from the forward-Euler predictor `V^n + dt (-K (Y^n - X^n)/M + g)` left in
/// its `V_new` by the predictor stage; that variant is also second order, but its one-step
/// map has determinant `1 + (omega dt)^4 / 4 > 1` and slowly pumps energy into the ghost.)
///
/// # Stability with `X` held fixed
///
/// With `u = Y - X`, `w = dt V`, `a = omega dt` and `omega^2 = K / M`, one step maps
///
/// ```text
/// [u]^{n+1}   [ 1 - a^2/2   1 - a^2/4 ] [u]^n
/// [w]       = [ -a^2        1 - a^2/2 ] [w]
/// ```
///
/// with trace `2 - a^2` and determinant exactly `1`. The eigenvalues `exp(+-i theta)`,
/// `cos theta = 1 - a^2/2`, lie on the unit circle iff `a < 2`:
/// **the update is stable iff `dt < 2 / omega = 2 sqrt(M / K)`**
/// ([`max_stable_dt`](Self::max_stable_dt), the minimum over the ghosts). At `a = 2` the
/// double eigenvalue `-1` makes the amplitude grow linearly; above, one real eigenvalue has
/// modulus `(a^2 - 2 + a sqrt(a^2 - 4)) / 2 > 1` and the energy grows geometrically.
///
/// Below the limit the ghost oscillates at the discrete frequency
/// `omega_h = (2 / dt) arcsin(omega dt / 2) = omega (1 + (omega dt)^2 / 24 + O(dt^4))` and
/// exactly conserves the modified energy `K/2 |Y - X|^2 + M/2 (1 - a^2/4) |V|^2`; hence the
/// true energy `K/2 |Y - X|^2 + M/2 |V|^2` never exceeds `1 / (1 - a^2/4)` times its initial
/// value.
///
/// The limit is for the ghost alone. The spring also acts on the fluid at `X` like a tether
/// of stiffness `K`, so the fluid side's explicit stiffness restriction must include `K`
/// ([`ForceModel::stiffness_bound`] returns `max K`).
///
/// # Example
///
/// ```
/// use ib_structure::PenaltyMass;
///
/// // A ghost of mass 2 on a point held at the origin, displaced by 0.1 and released.
/// let x = [[0.0, 0.0]];
/// let mut pen = PenaltyMass::new(&x, vec![2.0], 50.0).unwrap();
/// pen.set_ghost_state(&[[0.1, 0.0]], &[[0.0, 0.0]]).unwrap();
/// let dt = 0.5 * pen.max_stable_dt(); // omega dt = 1, Kim and Peskin's guidance
/// let mut f = [[0.0; 2]];
/// pen.predict(dt);
/// pen.accumulate_force(&x, &mut f); // the ghost pulls the fluid towards +x
/// pen.finish(&x, [0.0, 0.0], dt);
/// assert!(f[0][0] > 0.0);
/// assert!(pen.velocities()[0][0] < 0.0); // and is pulled back
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PenaltyMass<const D: usize> {
    indices: Vec<usize>,
    mass: Vec<f64>,
    stiffness: Vec<f64>,
    /// `Y^n`.
    y: Vec<[f64; D]>,
    /// `V^n`.
    v: Vec<[f64; D]>,
    /// The positions the force uses: `Y^{n+1/2}` between `predict` and `finish`, else `Y^n`.
    y_force: Vec<[f64; D]>,
    /// The `dt` of the pending `predict`, if any.
    pending_dt: Option<f64>,
    max_index: usize,
    /// `max_k sqrt(K_k / M_k)`.
    omega_max: f64,
    /// `max_k K_k`.
    k_max: f64,
}

impl<const D: usize> PenaltyMass<D> {
    /// A ghost of mass `masses[k]` on every point `k` of `points` (the current IB positions),
    /// all tied with the same `stiffness`, starting on the points, at rest.
    ///
    /// Checks: `masses.len() == points.len()`, plus those of [`from_ghosts`](Self::from_ghosts).
    pub fn new(
        points: &[[f64; D]],
        masses: Vec<f64>,
        stiffness: f64,
    ) -> Result<Self, StructureError> {
        if masses.len() != points.len() {
            return Err(StructureError::InvalidCount {
                field: "masses.len()".into(),
                value: masses.len(),
                allowed: format!("exactly {} (one per point)", points.len()),
            });
        }
        for (k, &m) in masses.iter().enumerate() {
            positive(|| format!("masses[{k}]"), m)?;
        }
        positive(|| "stiffness".into(), stiffness)?;
        let ghosts = masses
            .into_iter()
            .enumerate()
            .map(|(index, mass)| Ghost {
                index,
                mass,
                stiffness,
            })
            .collect();
        PenaltyMass::from_ghosts(points, ghosts)
    }

    /// Ghosts tied to the points `ghosts[i].index` of `points` (the current IB positions),
    /// starting on them, at rest. Points without a ghost stay massless.
    ///
    /// Checks: at least one ghost, indices in range and pairwise distinct, the tied points
    /// finite, masses and stiffnesses finite and > 0.
    pub fn from_ghosts(points: &[[f64; D]], ghosts: Vec<Ghost>) -> Result<Self, StructureError> {
        at_least(|| "ghosts.len()".into(), ghosts.len(), 1, "ghost")?;
        let mut seen = vec![false; points.len()];
        for (i, g) in ghosts.iter().enumerate() {
            in_range(|| format!("ghosts[{i}].index"), g.index, points.len())?;
            if std::mem::replace(&mut seen[g.index], true) {
                return Err(StructureError::RepeatedIndex {
                    field: format!("ghosts[{i}].index (point {} already has a ghost)", g.index),
                    index: g.index,
                });
            }
            positive(|| format!("ghosts[{i}].mass"), g.mass)?;
            positive(|| format!("ghosts[{i}].stiffness"), g.stiffness)?;
            for d in 0..D {
                finite(|| format!("points[{}][{d}]", g.index), points[g.index][d])?;
            }
        }
        let indices: Vec<usize> = ghosts.iter().map(|g| g.index).collect();
        let mass: Vec<f64> = ghosts.iter().map(|g| g.mass).collect();
        let stiffness: Vec<f64> = ghosts.iter().map(|g| g.stiffness).collect();
        let y: Vec<[f64; D]> = indices.iter().map(|&k| points[k]).collect();
        let omega_max = ghosts
            .iter()
            .map(|g| (g.stiffness / g.mass).sqrt())
            .fold(0.0, f64::max);
        Ok(PenaltyMass {
            max_index: indices.iter().copied().max().unwrap_or(0),
            k_max: stiffness.iter().copied().fold(0.0, f64::max),
            omega_max,
            v: vec![[0.0; D]; y.len()],
            y_force: y.clone(),
            y,
            indices,
            mass,
            stiffness,
            pending_dt: None,
        })
    }

    /// Ghosts of the same `mass` and `stiffness` on the points `indices` of `points`.
    pub fn at_points(
        indices: &[usize],
        points: &[[f64; D]],
        mass: f64,
        stiffness: f64,
    ) -> Result<Self, StructureError> {
        positive(|| "mass".into(), mass)?;
        positive(|| "stiffness".into(), stiffness)?;
        for (i, &k) in indices.iter().enumerate() {
            in_range(|| format!("indices[{i}]"), k, points.len())?;
        }
        let ghosts = indices
            .iter()
            .map(|&index| Ghost {
                index,
                mass,
                stiffness,
            })
            .collect();
        PenaltyMass::from_ghosts(points, ghosts)
    }

    /// Ghosts on every point of a curve of linear mass density `density` (excess mass per
    /// length) and point spacing `ds`: `M = density ds` per point, with the end points
    /// weighted by `ends` (see [`CurveEnds`]: `Full` for closed curves and IBAMR's
    /// convention, `Half` for the exact total mass `density (N - 1) ds` of an open curve).
    ///
    /// Checks: at least 2 points, `density` and `ds` finite and > 0, plus those of
    /// [`PenaltyMass::from_ghosts`].
    pub fn from_line_density(
        points: &[[f64; D]],
        density: f64,
        ds: f64,
        ends: CurveEnds,
        stiffness: f64,
    ) -> Result<Self, StructureError> {
        at_least(|| "points.len()".into(), points.len(), 2, "points")?;
        positive(|| "density".into(), density)?;
        positive(|| "ds".into(), ds)?;
        let n = points.len();
        let ghosts = (0..n)
            .map(|index| {
                let end = index == 0 || index == n - 1;
                let w = if end && ends == CurveEnds::Half {
                    0.5
                } else {
                    1.0
                };
                Ghost {
                    index,
                    mass: w * density * ds,
                    stiffness,
                }
            })
            .collect();
        PenaltyMass::from_ghosts(points, ghosts)
    }

    /// Sets every ghost's velocity to `velocity` (for example the structure's initial
    /// velocity), keeping the positions.
    pub fn with_velocity(mut self, velocity: [f64; D]) -> Result<Self, StructureError> {
        for (d, &c) in velocity.iter().enumerate() {
            finite(|| format!("velocity[{d}]"), c)?;
        }
        self.v.fill(velocity);
        Ok(self)
    }

    /// Number of ghosts.
    pub fn ghost_count(&self) -> usize {
        self.indices.len()
    }

    /// The tied IB points, one per ghost.
    pub fn indices(&self) -> &[usize] {
        &self.indices
    }

    /// The ghosts' masses `M`.
    pub fn masses(&self) -> &[f64] {
        &self.mass
    }

    /// The ties' stiffnesses `K`.
    pub fn stiffnesses(&self) -> &[f64] {
        &self.stiffness
    }

    /// Ghost positions `Y^n`.
    pub fn positions(&self) -> &[[f64; D]] {
        &self.y
    }

    /// Ghost velocities `V^n`.
    pub fn velocities(&self) -> &[[f64; D]] {
        &self.v
    }

    /// The ghost positions the force uses: `Y^{n+1/2}` between [`predict`](Self::predict)
    /// and [`finish`](Self::finish), `Y^n` otherwise.
    pub fn force_positions(&self) -> &[[f64; D]] {
        &self.y_force
    }

    /// True between [`predict`](Self::predict) and [`finish`](Self::finish).
    pub fn is_predicted(&self) -> bool {
        self.pending_dt.is_some()
    }

    /// `sum_k M_k`.
    pub fn total_mass(&self) -> f64 {
        self.mass.iter().sum()
    }

    /// Ghost momentum `sum_k M_k V_k^n`.
    pub fn momentum(&self) -> [f64; D] {
        let mut p = [0.0; D];
        for (m, v) in self.mass.iter().zip(&self.v) {
            for d in 0..D {
                p[d] += m * v[d];
            }
        }
        p
    }

    /// Ghost kinetic energy `sum_k M_k / 2 |V_k^n|^2`.
    pub fn kinetic_energy(&self) -> f64 {
        self.mass
            .iter()
            .zip(&self.v)
            .map(|(m, v)| 0.5 * m * v.iter().map(|c| c * c).sum::<f64>())
            .sum()
    }

    /// Spring energy `sum_k K_k / 2 |Y_k - X_k|^2` with `Y` the
    /// [`force_positions`](Self::force_positions) and `X` taken from `x` (one entry per IB
    /// point).
    ///
    /// # Panics
    ///
    /// If `x` holds no point `max(indices)`.
    #[track_caller]
    pub fn spring_energy(&self, x: &[[f64; D]]) -> f64 {
        let mut e = 0.0;
        for ((&k, &kk), y) in self.indices.iter().zip(&self.stiffness).zip(&self.y_force) {
            let p = &x[k];
            let mut r2 = 0.0;
            for d in 0..D {
                let r = y[d] - p[d];
                r2 += r * r;
            }
            e += 0.5 * kk * r2;
        }
        e
    }

    /// The highest natural angular frequency of a ghost with its IB point held fixed,
    /// `max_k sqrt(K_k / M_k)`.
    pub fn natural_frequency(&self) -> f64 {
        self.omega_max
    }

    /// The stability limit of the ghost update with the IB points held fixed:
    /// `2 / max_k sqrt(K_k / M_k)`. The update is stable for `dt` strictly below it (see the
    /// type's documentation for the derivation); Kim and Peskin recommend half of it.
    pub fn max_stable_dt(&self) -> f64 {
        2.0 / self.omega_max
    }

    /// The ghost state `(Y^n, V^n)` for a checkpoint (unchanged by [`predict`](Self::predict)).
    pub fn ghost_state(&self) -> (&[[f64; D]], &[[f64; D]]) {
        (&self.y, &self.v)
    }

    /// Restores a ghost state `(Y^n, V^n)` from a checkpoint, one entry per ghost, finite.
    /// Cancels a pending [`predict`](Self::predict).
    pub fn set_ghost_state(
        &mut self,
        positions: &[[f64; D]],
        velocities: &[[f64; D]],
    ) -> Result<(), StructureError> {
        let n = self.indices.len();
        for (field, len) in [
            ("positions", positions.len()),
            ("velocities", velocities.len()),
        ] {
            if len != n {
                return Err(StructureError::InvalidCount {
                    field: format!("{field}.len()"),
                    value: len,
                    allowed: format!("exactly {n} (one per ghost)"),
                });
            }
        }
        for (field, a) in [("positions", positions), ("velocities", velocities)] {
            for (i, p) in a.iter().enumerate() {
                for d in 0..D {
                    finite(|| format!("{field}[{i}][{d}]"), p[d])?;
                }
            }
        }
        self.y.copy_from_slice(positions);
        self.v.copy_from_slice(velocities);
        self.y_force.copy_from_slice(positions);
        self.pending_dt = None;
        Ok(())
    }

    /// First half of a step: `Y^{n+1/2} = Y^n + dt/2 V^n`, kept as the force positions.
    ///
    /// # Panics
    ///
    /// If `dt` is not finite and > 0, or if a `predict` is already pending (call
    /// [`finish`](Self::finish) first).
    #[track_caller]
    pub fn predict(&mut self, dt: f64) {
        assert!(
            dt.is_finite() && dt > 0.0,
            "predict: dt = {dt}, expected > 0"
        );
        assert!(
            self.pending_dt.is_none(),
            "predict called twice without finish"
        );
        for ((yf, y), v) in self.y_force.iter_mut().zip(&self.y).zip(&self.v) {
            for d in 0..D {
                yf[d] = y[d] + 0.5 * dt * v[d];
            }
        }
        self.pending_dt = Some(dt);
    }

    /// Adds `K_k (Y_k - X_k)` into `f` at the tied points, with `Y` the
    /// [`force_positions`](Self::force_positions) (`Y^{n+1/2}` after
    /// [`predict`](Self::predict)) and `x` the IB positions at the same time. Other points
    /// of `f` are left untouched. Does not allocate.
    ///
    /// # Panics
    ///
    /// If `x` or `f` holds no point `max(indices)`.
    #[track_caller]
    pub fn accumulate_force(&self, x: &[[f64; D]], f: &mut [[f64; D]]) {
        for ((&k, &kk), y) in self.indices.iter().zip(&self.stiffness).zip(&self.y_force) {
            let p = x[k];
            let fk = &mut f[k];
            for d in 0..D {
                fk[d] += kk * (y[d] - p[d]);
            }
        }
    }

    /// Second half of a step, with `x_half` the IB positions `X^{n+1/2}` the force was
    /// evaluated at, `gravity` the acceleration `g` and `dt` the step of
    /// [`predict`](Self::predict):
    /// `V^{n+1} = V^n + dt (-K (Y^{n+1/2} - X^{n+1/2}) / M + g)`,
    /// `Y^{n+1} = Y^n + dt (V^n + V^{n+1}) / 2`. Does not allocate.
    ///
    /// # Panics
    ///
    /// If no `predict` is pending, if `dt` differs from the `predict`'s, or if `x_half` holds
    /// no point `max(indices)`.
    #[track_caller]
    pub fn finish(&mut self, x_half: &[[f64; D]], gravity: [f64; D], dt: f64) {
        let predicted = self
            .pending_dt
            .take()
            .expect("finish called without a pending predict");
        assert!(
            dt == predicted,
            "finish: dt = {dt} differs from the predict's dt = {predicted}"
        );
        for i in 0..self.indices.len() {
            let p = x_half[self.indices[i]];
            let w = self.stiffness[i] / self.mass[i];
            let (y, v, yf) = (&mut self.y[i], &mut self.v[i], &mut self.y_force[i]);
            for d in 0..D {
                let v_new = v[d] + dt * (-w * (yf[d] - p[d]) + gravity[d]);
                y[d] += 0.5 * dt * (v[d] + v_new);
                v[d] = v_new;
                yf[d] = y[d];
            }
        }
    }
}

/// The ties as a force model of the IB points: `E = sum_k K_k/2 |Y_k - X_k|^2` with the ghost
/// positions frozen at [`force_positions`](PenaltyMass::force_positions), `F = -dE/dX`. The
/// time argument is ignored (the ghost state carries the time). Keep the object outside a
/// [`Structure`](crate::Structure): the stepper must mutate it every step.
impl<const D: usize> ForceModel<D> for PenaltyMass<D> {
    fn energy(&self, x: &[[f64; D]], _t: f64) -> f64 {
        self.spring_energy(x)
    }

    fn accumulate_force(&self, x: &[[f64; D]], _t: f64, f: &mut [[f64; D]]) {
        PenaltyMass::accumulate_force(self, x, f);
    }

    fn name(&self) -> &'static str {
        "penalty mass"
    }

    fn is_internal(&self) -> bool {
        false
    }

    fn max_index(&self) -> Option<usize> {
        Some(self.max_index)
    }

    fn stiffness_bound(&self, _t: f64) -> f64 {
        self.k_max
    }
}
