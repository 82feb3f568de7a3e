//! Passive tracer markers: moved by the flow with the IB step's midpoint rule, released in
//! bursts (hydrogen-bubble visualization), removed when they leave through an outflow side.
//!
//! Near a bounded side a marker moves with the velocity interpolated at the nearest point that
//! keeps the kernel's clearance (`W/2` cells from the side), so it never makes the kernel reach
//! outside the grid. A marker that comes within that clearance of an **outflow** side has left
//! the domain and is dropped; walls and inflow sides keep their markers (the flow does not carry
//! them out).
//!
//! A [`Release`] adds a copy of its points at `first`, `first + every`, `first + 2 every`, ...:
//! a burst is released at the start (if due at t = 0) or at the end of the first step whose end
//! time reaches its release time.

use ib_delta::{KernelKind, interpolate_vector};
use ib_grid::{FaceVector, Grid, Side};

/// Markers released periodically at fixed positions.
#[derive(Clone, Debug, PartialEq)]
pub struct Release<const D: usize> {
    /// Where each burst's markers start.
    pub points: Vec<[f64; D]>,
    /// Time of the first burst.
    pub first: f64,
    /// Time between two bursts (positive).
    pub every: f64,
}

/// The tracer markers of a simulation and their per-step workspace.
#[derive(Debug, Default)]
pub struct Tracers<const D: usize> {
    x: Vec<[f64; D]>,
    half: Vec<[f64; D]>,
    clamped: Vec<[f64; D]>,
    vel: Vec<[f64; D]>,
    releases: Vec<Release<D>>,
    /// Index of the next burst of each release.
    next: Vec<u64>,
    dropped: usize,
}

impl<const D: usize> Tracers<D> {
    /// Markers at `x` now, plus the bursts of `releases` to come.
    ///
    /// # Panics
    /// If a release's `every` is not positive and finite.
    #[track_caller]
    pub fn new(x: Vec<[f64; D]>, releases: Vec<Release<D>>) -> Self {
        for r in &releases {
            assert!(
                r.every.is_finite() && r.every > 0.0 && r.first.is_finite(),
                "tracer release every = {} first = {}: need every > 0",
                r.every,
                r.first
            );
        }
        let next = vec![0; releases.len()];
        let mut t = Self {
            x,
            releases,
            next,
            ..Self::default()
        };
        t.release_due(0.0);
        t.fit_workspace();
        t
    }

    /// Current marker positions.
    pub fn positions(&self) -> &[[f64; D]] {
        &self.x
    }

    /// Whether there are no markers now and none to come.
    pub fn is_idle(&self) -> bool {
        self.x.is_empty() && self.releases.is_empty()
    }

    /// Number of markers dropped so far at outflow sides.
    pub fn dropped(&self) -> usize {
        self.dropped
    }

    /// The index of the next burst of each release (for a checkpoint).
    pub(crate) fn next_bursts(&self) -> &[u64] {
        &self.next
    }

    /// Restores the markers, the next burst of each release and the dropped count from a
    /// checkpoint.
    pub(crate) fn restore(&mut self, x: Vec<[f64; D]>, next: Vec<u64>, dropped: usize) {
        debug_assert_eq!(next.len(), self.releases.len());
        self.x = x;
        self.next = next;
        self.dropped = dropped;
        self.fit_workspace();
    }

    fn fit_workspace(&mut self) {
        let n = self.x.len();
        self.half.resize(n, [0.0; D]);
        self.clamped.resize(n, [0.0; D]);
        self.vel.resize(n, [0.0; D]);
    }

    /// First half of the step: `X^{n+1/2} = X^n + dt/2 J(X^n) u^n`.
    pub fn half_step(&mut self, grid: &Grid<D>, kernel: KernelKind, u: &FaceVector<D>, dt: f64) {
        if self.x.is_empty() {
            return;
        }
        clamp_into(grid, kernel, &self.x, &mut self.clamped);
        interpolate_vector(kernel, grid, u, &self.clamped, &mut self.vel);
        for ((h, x), v) in self.half.iter_mut().zip(&self.x).zip(&self.vel) {
            for d in 0..D {
                h[d] = x[d] + 0.5 * dt * v[d];
            }
        }
    }

    /// Second half: `X^{n+1} = X^n + dt J(X^{n+1/2}) u_mid`, then the markers that reached an
    /// outflow side are dropped and the bursts due by `t_end` (the step's end time) released.
    pub fn full_step(
        &mut self,
        grid: &Grid<D>,
        kernel: KernelKind,
        u_mid: &FaceVector<D>,
        dt: f64,
        t_end: f64,
    ) {
        if !self.x.is_empty() {
            clamp_into(grid, kernel, &self.half, &mut self.clamped);
            interpolate_vector(kernel, grid, u_mid, &self.clamped, &mut self.vel);
            for (x, v) in self.x.iter_mut().zip(&self.vel) {
                for d in 0..D {
                    x[d] += dt * v[d];
                }
            }
            self.drop_at_outflow(grid, kernel);
        }
        self.release_due(t_end);
    }

    fn drop_at_outflow(&mut self, grid: &Grid<D>, kernel: KernelKind) {
        let margin = kernel.clearance() * grid.h();
        let (lo, len) = (grid.origin(), grid.lengths());
        let out = |x: &[f64; D]| {
            (0..D).any(|d| {
                let b = grid.boundary(d);
                (b.side(false) == Some(Side::Outflow) && x[d] <= lo[d] + margin)
                    || (b.side(true) == Some(Side::Outflow) && x[d] >= lo[d] + len[d] - margin)
            })
        };
        let before = self.x.len();
        self.x.retain(|x| !out(x));
        self.dropped += before - self.x.len();
        self.fit_workspace();
    }

    fn release_due(&mut self, t_end: f64) {
        // A burst is due when the step end reaches its time, up to round-off in t = n dt.
        let tol = 1e-9 * t_end.abs().max(1.0);
        let mut grew = false;
        for (r, k) in self.releases.iter().zip(&mut self.next) {
            while r.first + *k as f64 * r.every <= t_end + tol {
                self.x.extend_from_slice(&r.points);
                *k += 1;
                grew = true;
            }
        }
        if grew {
            self.fit_workspace();
        }
    }
}

/// Copies `x` into `out`, moving each point along the bounded axes into the region where the
/// kernel keeps its clearance (`W/2` cells from each side); periodic axes are left alone.
fn clamp_into<const D: usize>(
    grid: &Grid<D>,
    kernel: KernelKind,
    x: &[[f64; D]],
    out: &mut [[f64; D]],
) {
    let margin = kernel.clearance() * grid.h();
    let (lo, len) = (grid.origin(), grid.lengths());
    for (o, x) in out.iter_mut().zip(x) {
        *o = *x;
        for d in 0..D {
            if !grid.boundary(d).is_periodic() {
                o[d] = x[d].clamp(lo[d] + margin, lo[d] + len[d] - margin);
            }
        }
    }
}
