//! What the loads of a simulation read: sources, gauges, meters (see [`crate::loads`]).

use super::Simulation;
use crate::cavity::Cavity;
use crate::loads::{Gauge, Meter, PointSource, pressure_at, reference_pressure};

impl<const D: usize> Simulation<D> {
    /// The point sources, with their laws, current strengths and Windkessel pressures.
    pub fn sources(&self) -> &[PointSource<D>] {
        &self.sources
    }

    /// The source named `name`.
    pub fn source(&self, name: &str) -> Option<&PointSource<D>> {
        self.sources.iter().find(|s| s.name == name)
    }

    /// The pressure gauges.
    pub fn gauges(&self) -> &[Gauge<D>] {
        &self.gauges
    }

    /// The flow meters.
    pub fn meters(&self) -> &[Meter<D>] {
        &self.meters
    }

    /// The reference pressure: the mean of the last computed cell pressure.
    pub fn reference_pressure(&self) -> f64 {
        reference_pressure(&self.fluid.p)
    }

    /// The last computed pressure interpolated at `x`, relative to the reference.
    ///
    /// # Panics
    /// If `x` breaks the kernel's clearance from a bounded side.
    #[track_caller]
    pub fn pressure_at(&self, x: [f64; D]) -> f64 {
        pressure_at(
            self.kernel,
            &self.grid,
            &self.fluid.p,
            x,
            self.reference_pressure(),
        )
    }

    /// The pressures of all gauges (relative to the reference), in gauge order.
    pub fn gauge_pressures(&self) -> Vec<f64> {
        let p_ref = self.reference_pressure();
        self.gauges
            .iter()
            .map(|g| pressure_at(self.kernel, &self.grid, &self.fluid.p, g.position, p_ref))
            .collect()
    }

    /// The flux of `u^n` through meter `k`.
    ///
    /// # Panics
    /// If there is no meter `k`.
    #[track_caller]
    pub fn meter_flux(&self, k: usize) -> f64 {
        self.meter_fluxes[k]
    }

    /// The volume that has passed meter `k` since t = 0: the flux integrated over every step
    /// by the trapezoidal rule.
    ///
    /// # Panics
    /// If there is no meter `k`.
    #[track_caller]
    pub fn meter_volume(&self, k: usize) -> f64 {
        self.meter_volumes[k]
    }

    /// The cavities whose volumes are diagnostics.
    pub fn cavities(&self) -> &[Cavity] {
        &self.cavities
    }

    /// The current volume of cavity `k`.
    ///
    /// # Panics
    /// If there is no cavity `k`.
    #[track_caller]
    pub fn cavity_volume(&self, k: usize) -> f64 {
        self.cavities[k].volume(&self.bodies)
    }

    /// The volume the uniform external sink has added inside cavity `k` since t = 0 (negative
    /// while the sources' total is positive): `int_0^t s_ext(t') V_k(t') dt'`, with the sink's
    /// density `s_ext = -sum Q / V_domain` of each step and the cavity's volume at its two
    /// ends (trapezoidal). Zero without sources. With it the budget of a cavity closed over
    /// ring meters is `V_k(t) - V_k(0) = (metered volumes in - out) + this` up to the flow
    /// through its walls (see [`crate::heart`]); a point source inside the cavity would add
    /// its own strength, which this does not count.
    ///
    /// # Panics
    /// If there is no cavity `k`.
    #[track_caller]
    pub fn cavity_sink_volume(&self, k: usize) -> f64 {
        self.cavity_sink_volumes[k]
    }

    /// How many steps asked the solver for the pressure: at outputs, or every step when a
    /// source law reads it. (The multigrid solver computes it every step anyway; the periodic
    /// FFT solver skips it when not asked.)
    pub fn pressure_requests(&self) -> u64 {
        self.pressure_requests
    }

    /// True if a source law reads the pressure, so every step computes it.
    pub fn pressure_every_step(&self) -> bool {
        self.pressure_every_step
    }
}
