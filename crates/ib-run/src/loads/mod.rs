//! Loads: pressure-dependent sources, pressure gauges and flow meters.
//!
//! A heart's great vessels end blind in the fluid box: a source feeds the veins, a sink drains
//! the aorta, and a uniform external sink keeps the total source strength zero. The laws here
//! let those strengths follow the pressure, as a reservoir behind a resistance ([`Reservoir`])
//! or a three-element Windkessel ([`Windkessel`]); gauges ([`Gauge`]) read the pressure at
//! fixed points and meters ([`Meter`]) the volume flux through a disc or a loop of structure
//! points (a valve ring), whose uncovered area is the valve's geometric orifice
//! ([`orifice_area`]).
//!
//! # The reference pressure
//!
//! Every source `Q_k` is balanced by the uniform sink `-sum_k Q_k / V` in every cell, and
//! the pressure that sink sees is the cell mean
//!
//! ```text
//!   p_ref = (1/N) sum_cells p          (all cells have the same volume)
//! ```
//!
//! Every load pressure is relative to it: a gauge reports `J p - p_ref` and a law reads
//! `p = J p - p_ref` at its source (`J` the kernel interpolation, the adjoint of spreading the
//! source). What `p_ref` is for each solver:
//!
//! - **Periodic FFT**: the `k = 0` mode of the pressure is set to zero, so `p` has zero mean
//!   and `p_ref = 0` up to round-off.
//! - **Multigrid, no outflow side**: the pressure is defined up to a constant and kept at zero
//!   mean, so again `p_ref = 0`.
//! - **Multigrid with an outflow side**: `p = 0` on the outflow side, so the mean is not zero;
//!   the loads still measure from the mean (the external sink), not from the outflow.
//!
//! # Time levels
//!
//! A fluid step from `t^n` to `t^{n+1}` leaves `p^{n+1/2}` in the state. The source strength
//! of that step, `Q^{n+1/2}`, is needed before the solve, so a law reads the lagged
//! `p^{n-1/2}`. A gauge reads the last pressure computed: in a diagnostics row after step `n`
//! that is `p^{n+1/2}`, half a step before the row's time. A meter reads `u^n` at the row's
//! time. The FFT solver computes the pressure only when asked: the driver asks at outputs
//! (enough for gauges), and any pressure law makes the simulation ask every step (the plan
//! says so). The multigrid solver computes it every step anyway (its projection is
//! incremental in the pressure).
//!
//! # Coupling
//!
//! - [`Coupling::Lagged`]: `Q^{n+1/2} = law(p^{n-1/2})`, fully explicit.
//! - [`Coupling::SelfCorrected`] (the default): the law sees the lagged pressure updated by the
//!   source's own contribution,
//!
//!   ```text
//!     p(Q) = p^{n-1/2} + a (Q - Q^{n-1/2}) + b (Q^{n-1/2} - Q^{n-3/2}),
//!   ```
//!
//!   and solves for `Q` (a linear equation). `(a, b)` is the [`SelfResponse`] of the source,
//!   measured before the first step by two probe steps of the fluid solver
//!   ([`measure_self_response`]). Everything else (other sources, structures, advection)
//!   stays lagged by one step. At a steady state both couplings satisfy the law exactly.
//!
//! # Stability
//!
//! For the periodic FFT solver the step is exact in Fourier space, and taking the divergence of
//! the momentum equation gives the discrete pressure of a source field `s`:
//!
//! ```text
//!   p^{n+1/2} = mu (s^{n+1/2} + s^{n-1/2}) / 2 - (rho/dt) Lap^{-1} (s^{n+1/2} - s^{n-1/2}) + ...
//! ```
//!
//! so at its own position a source sees `a = Z/2 + L/dt`, `b = Z/2 - L/dt`, with the viscous
//! self-resistance `Z = mu J S 1` (for IB4 `mu ((3/8)^D / h^D - 1/V)`, exactly) and the
//! inertance `L = rho J (-Lap)^{-1} S 1` (measured `L h / rho = 0.049` for IB4 in 3D). With the
//! law `R Q = P - p` ([`SelfResponse::amplification`]):
//!
//! - **Lagged** is stable iff `2 L / dt < R` and `|Z/2 - L/dt| < R`. The lag is stable when the
//!   time step is *long* against the inertial time `L/R` the source sees, not short: at IB time
//!   steps the inertance term `L/dt` usually dominates (rho = 1, h = 1/16, dt = 0.01 give
//!   `L/dt = 78`, so R < 157 diverges).
//! - **Self-corrected**: `(R + a) Q^{k+1} = P - b Q^k`, amplification `|b| / (R + a) < 1` for
//!   every `R > 0`.
//!
//! The build refuses a source whose amplification is >= 1 (naming the source, the numbers and
//! the way out) and logs a warning above 0.9. For a Windkessel `R` is `R_p`; its compliance
//! mode is integrated implicitly (trapezoidal rule) and is stable for any `dt`. What stays
//! lagged is the response through the structures: a source that fills a closed elastic
//! chamber of compliance `C_ch` (volume per pressure) sees its pressure rise by
//! `Q dt / C_ch` one step late, which is stable for `dt < 2 (R + a) C_ch` (derived, not
//! checked: the chamber compliance is not known before the run).
//!
//! # In a case file
//!
//! See [`crate::case::SourceLawSpec`], [`crate::case::GaugeSpec`] and
//! [`crate::case::MeterSpec`]. Diagnostics columns: `p_NAME` per gauge, `q_NAME` per meter,
//! `s_NAME` per source (the strength of the last step, `Q^{n-1/2}`) and `pc_NAME` per
//! Windkessel (`P_c` at the row's time).
//!
//! # Example
//!
//! A Windkessel driven by a prescribed source pressure relaxes to its steady state
//! `P_c = p R_d / (R_p + R_d)`:
//!
//! ```
//! use ib_run::loads::{PredictedPressure, Windkessel};
//! use ib_structure::TimeFunction;
//! let mut w = Windkessel::new(1.0, 3.0, 0.5, 0.0, TimeFunction::Constant(0.0));
//! let dt = 0.01;
//! let mut q = 0.0;
//! for n in 0..2000 {
//!     q = w.step(PredictedPressure::fixed(4.0), (n as f64 + 0.5) * dt, dt);
//! }
//! assert!((w.pressure() - 3.0).abs() < 1e-9);
//! assert!((q + 1.0).abs() < 1e-9); // 1 volume per unit time drawn out through R_p
//! ```

mod gauge;
mod law;
mod meter;
mod orifice;
mod response;
mod source;

pub use gauge::{Gauge, pressure_at, reference_pressure};
pub use law::{PredictedPressure, Reservoir, SourceLaw, Windkessel};
pub use meter::{Meter, MeterSurface};
pub use orifice::orifice_area;
pub use response::{SelfResponse, measure_self_response};
pub use source::{Coupling, PointSource, ball_points};
