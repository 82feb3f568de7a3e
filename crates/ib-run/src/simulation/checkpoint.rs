//! The evolving state of a simulation, written to and read from a checkpoint payload (see
//! [`crate::checkpoint`] for the format and why a restart from it is exact).

use super::Simulation;
use crate::checkpoint::{CheckpointError, Decoder, Encoder};
use crate::mass::Mass;
use ib_ns::StepInfo;

impl<const D: usize> Simulation<D> {
    /// The hash of the case the simulation was built from ([`crate::checkpoint::case_hash`]);
    /// 0 for a simulation built from a [`Setup`](super::Setup) by hand.
    pub fn case_hash(&self) -> u64 {
        self.case_hash
    }

    /// Records the hash of the case the simulation is built from.
    pub(crate) fn set_case_hash(&mut self, hash: u64) {
        self.case_hash = hash;
    }

    /// Writes every piece of evolving state, `step` first.
    pub(crate) fn save_state(&self, e: &mut Encoder) {
        e.u64("step", self.step as u64);
        e.f64("t", self.t);
        let f = &self.fluid;
        for d in 0..D {
            e.f64s(&format!("fluid.u[{d}]"), f.u.component(d).as_slice());
        }
        e.f64s("fluid.p", f.p.as_slice());
        for d in 0..D {
            e.f64s(
                &format!("fluid.n_prev[{d}]"),
                f.n_prev.component(d).as_slice(),
            );
        }
        e.f64s("fluid.dt_prev", f.dt_prev.as_slice());
        e.u64("pressure_on", u64::from(self.pressure_on));
        e.u64("pressure_requests", self.pressure_requests);
        let c = self.counts;
        let counts = [
            c.interpolate,
            c.spread,
            c.sources,
            c.density,
            c.advection,
            c.fluid,
        ];
        e.u64s("stage_counts", &counts);
        let info = self.last_info.map(|i| {
            (
                // A step that did not measure its divergence stores NaN.
                [i.max_div.unwrap_or(f64::NAN), i.max_velocity, i.cfl],
                [
                    u64::from(i.advection_evaluations),
                    u64::from(i.linear_iterations),
                ],
            )
        });
        e.f64s("last_info", info.as_ref().map_or(&[][..], |i| &i.0[..]));
        e.u64s(
            "last_info.counts",
            info.as_ref().map_or(&[][..], |i| &i.1[..]),
        );
        for b in &self.bodies {
            let name = b.structure.name();
            e.points(&format!("bodies.{name}.x"), &b.x);
            e.points(&format!("bodies.{name}.half"), &b.half);
            if let Some(Mass::Penalty(p)) = &b.mass {
                let (y, v) = p.ghost_state();
                e.points(&format!("bodies.{name}.ghosts.y"), y);
                e.points(&format!("bodies.{name}.ghosts.v"), v);
            }
        }
        e.points("tracers.x", self.tracers.positions());
        e.u64s("tracers.next_burst", self.tracers.next_bursts());
        e.u64("tracers.dropped", self.tracers.dropped() as u64);
        for s in &self.sources {
            let (q, q_prev) = s.history();
            let pc = s.windkessel_pressure().unwrap_or(0.0);
            e.f64s(&format!("sources.{}", s.name), &[q, q_prev, pc]);
        }
        e.f64s("meters.flux", &self.meter_fluxes);
        e.f64s("meters.volume", &self.meter_volumes);
        e.f64s("cavities.sink_volume", &self.cavity_sink_volumes);
    }

    /// Reads back what [`save_state`](Self::save_state) wrote into a simulation built from
    /// the same case, overwriting its evolving state.
    ///
    /// On an error the simulation may be partly overwritten and must not be stepped.
    pub(crate) fn restore_state(&mut self, r: &mut Decoder<'_>) -> Result<(), CheckpointError> {
        self.step = r.u64("step")? as usize;
        self.t = r.f64("t")?;
        let f = &mut self.fluid;
        for d in 0..D {
            r.f64s_into(
                &format!("fluid.u[{d}]"),
                f.u.component_mut(d).as_mut_slice(),
            )?;
        }
        r.f64s_into("fluid.p", f.p.as_mut_slice())?;
        for d in 0..D {
            r.f64s_into(
                &format!("fluid.n_prev[{d}]"),
                f.n_prev.component_mut(d).as_mut_slice(),
            )?;
        }
        let dt_prev = r.f64s("fluid.dt_prev")?;
        f.dt_prev = match dt_prev[..] {
            [] => None,
            [v] => Some(v),
            _ => return Err(count_error("fluid.dt_prev", dt_prev.len(), "0 or 1")),
        };
        let pressure_on = r.u64("pressure_on")? != 0;
        self.set_pressure_output(pressure_on);
        self.pressure_requests = r.u64("pressure_requests")?;
        let c = r.u64s("stage_counts", Some(6))?;
        self.counts = super::StageCounts {
            interpolate: c[0],
            spread: c[1],
            sources: c[2],
            density: c[3],
            advection: c[4],
            fluid: c[5],
        };
        let info = r.f64s("last_info")?;
        let counts = r.u64s(
            "last_info.counts",
            Some(if info.is_empty() { 0 } else { 2 }),
        )?;
        self.last_info = match info[..] {
            [] => None,
            [max_div, max_velocity, cfl] => Some(StepInfo {
                max_div: (!max_div.is_nan()).then_some(max_div),
                max_velocity,
                cfl,
                advection_evaluations: counts[0] as u32,
                linear_iterations: counts[1] as u32,
            }),
            _ => return Err(count_error("last_info", info.len(), "0 or 3")),
        };
        for b in &mut self.bodies {
            let name = b.structure.name().to_owned();
            r.points_into(&format!("bodies.{name}.x"), &mut b.x)?;
            r.points_into(&format!("bodies.{name}.half"), &mut b.half)?;
            if let Some(Mass::Penalty(p)) = &mut b.mass {
                let (y_name, v_name) = (
                    format!("bodies.{name}.ghosts.y"),
                    format!("bodies.{name}.ghosts.v"),
                );
                let y = r.points::<D>(&y_name)?;
                let v = r.points::<D>(&v_name)?;
                p.set_ghost_state(&y, &v)
                    .map_err(|e| CheckpointError::Field {
                        field: y_name,
                        problem: e.to_string(),
                    })?;
            }
        }
        let x = r.points::<D>("tracers.x")?;
        let releases = self.tracers.next_bursts().len();
        let next = r.u64s("tracers.next_burst", Some(releases))?;
        let dropped = r.u64("tracers.dropped")? as usize;
        self.tracers.restore(x, next, dropped);
        for s in &mut self.sources {
            let mut v = [0.0; 3];
            r.f64s_into(&format!("sources.{}", s.name), &mut v)?;
            s.restore(v[0], v[1], v[2]);
        }
        r.f64s_into("meters.flux", &mut self.meter_fluxes)?;
        r.f64s_into("meters.volume", &mut self.meter_volumes)?;
        r.f64s_into("cavities.sink_volume", &mut self.cavity_sink_volumes)?;
        Ok(())
    }
}

fn count_error(field: &str, found: usize, allowed: &str) -> CheckpointError {
    CheckpointError::Field {
        field: field.to_owned(),
        problem: format!("holds {found} values, allowed: {allowed}"),
    }
}
