//! `flag_uniform_flow`: a flag in a uniform stream, the Huang, Shin & Sung 2007 setup
//! (`cases/flag_uniform_flow.ron`): the Strouhal number `f L / U` and the peak-to-peak
//! trailing-edge amplitude `A / L` it settles to, on two grids (no pass band yet: reported).
//!
//! Quick version (CI): the coarse grid over 2 time units; the flag must stay stable, keep its
//! length and swing towards the stream.

use super::oscillation::analyse;
use super::util::{load_case, polyline_length, positive};
use super::{Check, Metric};
use anyhow::Context;
use ib::run::build;
use ib::run::case::Case;
use std::path::Path;
use std::time::Instant;

/// What one run measured.
struct Flag {
    t: Vec<f64>,
    /// Trailing-edge y minus the leading edge's initial y.
    tail_y: Vec<f64>,
    /// Largest relative length change.
    max_strain: f64,
    /// Largest |u| / U.
    max_speed: f64,
    wall_s: f64,
}

fn fly(case: &Case) -> anyhow::Result<Flag> {
    let mut sim = build::<2>(case)?;
    let lead = sim.bodies()[0].x[0];
    let rest = polyline_length(&sim.bodies()[0].x);
    let mut f = Flag {
        t: Vec::new(),
        tail_y: Vec::new(),
        max_strain: 0.0,
        max_speed: 0.0,
        wall_s: 0.0,
    };
    let start = Instant::now();
    for _ in 0..case.steps() {
        sim.step()
            .with_context(|| format!("{} at step {}", case.name, sim.step_index() + 1))?;
        let x = &sim.bodies()[0].x;
        f.t.push(sim.time());
        f.tail_y.push(x[x.len() - 1][1] - lead[1]);
        f.max_strain = f.max_strain.max((polyline_length(x) / rest - 1.0).abs());
        f.max_speed = f.max_speed.max(sim.fluid().u.max_abs());
    }
    f.wall_s = start.elapsed().as_secs_f64();
    Ok(f)
}

/// The case on `cells` x `cells` with time step `dt`, run to `end`.
fn at(base: &Case, cells: usize, dt: f64, end: f64) -> Case {
    let mut c = base.clone();
    c.name = format!("{}_{cells}", base.name);
    c.grid.cells = vec![cells, cells];
    c.time.dt = positive(dt);
    c.time.end_time = positive(end);
    c
}

/// Strouhal number (last five periods) and mean peak-to-peak amplitude of the last five
/// periods, both per unit length and speed (L = U = 1 in the case).
fn measure(f: &Flag, t0: f64) -> (f64, f64) {
    let o = analyse(&f.t, &f.tail_y, t0, mean_after(f, t0), 0.1);
    let st = o.frequency(5).unwrap_or(f64::NAN);
    let a = &o.amplitudes;
    let n = a.len().min(5);
    let pp = if n == 0 {
        f64::NAN
    } else {
        2.0 * a[a.len() - n..].iter().sum::<f64>() / n as f64
    };
    (st, pp)
}

fn mean_after(f: &Flag, t0: f64) -> f64 {
    let v: Vec<f64> =
        f.t.iter()
            .zip(&f.tail_y)
            .filter(|(t, _)| **t >= t0)
            .map(|(_, y)| *y)
            .collect();
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

/// Runs the validation.
pub fn run(quick: bool, _out: &Path) -> anyhow::Result<Vec<Metric>> {
    let base = load_case("flag_uniform_flow")?;
    let n = base.grid.cells[0];
    let dt = base.time.dt.get();
    let mut m = Vec::new();
    if quick {
        let f = fly(&at(&base, n / 2, 2.0 * dt, 2.0))?;
        let k = f.t.len() - 1;
        let start_y = (0.1 * std::f64::consts::PI).sin();
        m.push(Metric::new(
            "quick_max_speed",
            f.max_speed,
            Check::AbsAtMost(2.0),
            format!("stable: largest |u| / U over {} steps", k + 1),
        ));
        m.push(Metric::new(
            "quick_max_strain",
            f.max_strain,
            Check::AbsAtMost(0.02),
            "largest relative length change",
        ));
        m.push(Metric::new(
            "quick_tail_lift_ratio",
            f.tail_y[k].abs() / start_y,
            Check::AbsAtMost(0.9),
            "|trailing-edge offset| at t = 2 / at the start: the stream turns the inclined flag",
        ));
        return Ok(m);
    }
    let end = base.time.end_time.get();
    let cases = [at(&base, n / 2, 2.0 * dt, end), at(&base, n, dt, end)];
    let runs: Vec<anyhow::Result<Flag>> = std::thread::scope(|s| {
        let h: Vec<_> = cases.iter().map(|c| s.spawn(|| fly(c))).collect();
        h.into_iter()
            .map(|h| h.join().expect("flag runs do not panic"))
            .collect()
    });
    let t0 = 0.5 * end;
    let mut st = Vec::new();
    for (c, r) in cases.iter().zip(runs) {
        let f = r?;
        let (s, a) = measure(&f, t0);
        let cells = c.grid.cells[0];
        m.push(Metric::new(
            &format!("strouhal_{cells}"),
            s,
            Check::Report,
            format!(
                "f L / U from the trailing edge's up-crossings, last five periods, t >= {t0}; {cells}^2, dt {:.0e}, wall {:.0} s",
                c.time.dt.get(),
                f.wall_s
            ),
        ));
        m.push(Metric::new(
            &format!("amplitude_{cells}"),
            a,
            Check::Report,
            "peak-to-peak trailing-edge excursion A / L, mean of the last five periods",
        ));
        m.push(Metric::new(
            &format!("max_strain_{cells}"),
            f.max_strain,
            Check::Report,
            "largest relative length change",
        ));
        st.push(s);
    }
    m.push(Metric::new(
        "strouhal_relative_change",
        (st[1] - st[0]) / st[1],
        Check::Report,
        "grid convergence: (St_fine - St_coarse) / St_fine",
    ));
    Ok(m)
}
