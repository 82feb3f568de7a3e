//! The pictures of the heart validation: streaklines on the cutaway plane through the mitral
//! and aortic valves (the seed's Figs. 1–3 style), the pressure–volume loop, and the
//! chamber volumes, valve flows and pressures over time.

use super::metrics::MMHG;
use super::record::Record;
use crate::plot::{Overlays, Series, line_plot_png, markers_png};
use std::path::Path;

/// Writes `streaks_LABEL.png` for every snapshot, `pv_loop.png`, `volumes.png`, `flows.png`
/// and `pressures.png` into `out`; `window` is the (x, z) rectangle the streaklines show.
pub fn write(out: &Path, rec: &Record, period: f64, window: [[f64; 2]; 2]) -> anyhow::Result<()> {
    for s in &rec.snapshots {
        let tails: Vec<&[[f64; 2]]> = s.tails.iter().map(|t| t.as_slice()).collect();
        let overlays = Overlays {
            curves: &tails,
            markers: &s.section,
            walls_x: &[],
        };
        let path = out.join(format!("streaks_{}.png", s.label));
        markers_png(&path, window[0], window[1], &overlays)?;
        println!(
            "   streaklines ({}) at t = {:.3} s: {}",
            s.label,
            s.t,
            path.display()
        );
    }
    let mmhg = |p: &[f64]| p.iter().map(|v| v / MMHG).collect::<Vec<f64>>();
    let beats = super::metrics::complete_beats(rec, period).max(1);
    let names: Vec<String> = (0..beats).map(|k| format!("beat {}", k + 1)).collect();
    let loops: Vec<(Vec<f64>, Vec<f64>)> = (0..beats)
        .map(|k| {
            let r = super::metrics::beat_range(rec, period, k);
            (rec.v_lv[r.clone()].to_vec(), mmhg(&rec.p_lv[r]))
        })
        .collect();
    let series: Vec<Series> = loops
        .iter()
        .zip(&names)
        .map(|((v, p), name)| Series { name, x: v, y: p })
        .collect();
    line_plot_png(
        &out.join("pv_loop.png"),
        &series,
        "left-ventricular volume (mL)",
        "left-ventricular pressure (mmHg)",
        "pressure-volume loop",
    )?;
    line_plot_png(
        &out.join("volumes.png"),
        &[
            Series {
                name: "left ventricle",
                x: &rec.t,
                y: &rec.v_lv,
            },
            Series {
                name: "left atrium",
                x: &rec.t,
                y: &rec.v_la,
            },
        ],
        "t (s)",
        "cavity volume (mL)",
        "chamber volumes",
    )?;
    line_plot_png(
        &out.join("flows.png"),
        &[
            Series {
                name: "mitral (forward > 0)",
                x: &rec.t,
                y: &rec.q_mitral,
            },
            Series {
                name: "aortic (forward > 0)",
                x: &rec.t,
                y: &rec.q_aortic,
            },
        ],
        "t (s)",
        "valve flow (mL/s)",
        "valve flows",
    )?;
    let (pl, pa, po, pc) = (
        mmhg(&rec.p_lv),
        mmhg(&rec.p_la),
        mmhg(&rec.p_aorta),
        mmhg(&rec.pc_aorta),
    );
    line_plot_png(
        &out.join("pressures.png"),
        &[
            Series {
                name: "left ventricle",
                x: &rec.t,
                y: &pl,
            },
            Series {
                name: "left atrium",
                x: &rec.t,
                y: &pa,
            },
            Series {
                name: "aorta",
                x: &rec.t,
                y: &po,
            },
            Series {
                name: "Windkessel P_c",
                x: &rec.t,
                y: &pc,
            },
        ],
        "t (s)",
        "pressure (mmHg)",
        "pressures relative to the external sink",
    )?;
    println!(
        "   plots: {}",
        out.join("{pv_loop,volumes,flows,pressures}.png").display()
    );
    Ok(())
}
