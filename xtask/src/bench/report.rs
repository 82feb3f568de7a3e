//! The benchmark's tables: CSV files, `summary.json`, the cost-to-reach-E table and the
//! generated section of docs/BENCHMARKS.md.

use super::goals::{Goal, Speedup};
use super::pareto::{cost_to_reach, target_errors};
use super::scaling::{Fit, ScalingRow};
use super::sweep::{Plan, Problem, Record, cost_and_error};
use ib::run::output::write_atomic;
use serde::Serialize;
use std::fmt::Write as _;
use std::path::Path;

/// The cheapest run reaching one target error.
#[derive(Clone, Debug, Serialize)]
pub struct CostRow {
    /// The case.
    pub case: &'static str,
    /// The target error E.
    pub target: f64,
    /// Index of the cheapest run with error <= E in the records, if one reached it.
    pub run: Option<usize>,
}

/// Three round target errors per problem and the cheapest run reaching each.
pub fn cost_table(records: &[Record]) -> Vec<CostRow> {
    let mut rows = Vec::new();
    for p in Problem::ALL {
        let (idx, pts) = cost_and_error(records, p);
        let errors: Vec<f64> = pts.iter().map(|p| p.1).collect();
        for target in target_errors(&errors, 3) {
            let run = cost_to_reach(&pts, target).map(|j| idx[j]);
            rows.push(CostRow {
                case: p.name(),
                target,
                run,
            });
        }
    }
    rows
}

/// Everything the bench measured, as written to `summary.json`.
#[derive(Serialize)]
pub struct Summary<'a> {
    /// The quick form?
    pub quick: bool,
    /// The machine, as far as the process can tell.
    pub machine: &'a Machine,
    /// Wall seconds of the whole bench.
    pub bench_wall_s: f64,
    /// The sweep plan.
    pub plan: &'a Plan,
    /// The membrane reference run.
    pub membrane_reference: &'a Record,
    /// Every run of the sweep.
    pub runs: &'a [Record],
    /// Cost to reach E.
    pub cost_to_reach: &'a [CostRow],
    /// Step-time scaling.
    pub scaling: &'a [ScalingRow],
    /// Fitted exponents.
    pub fits: &'a [Fit],
    /// The per-core goals.
    pub goals: &'a [Goal],
    /// The goal steps on one and two threads.
    pub speedups: &'a [Speedup],
}

/// The machine the bench ran on.
#[derive(Clone, Debug, Serialize)]
pub struct Machine {
    /// CPU model name, family and model numbers from /proc/cpuinfo.
    pub cpu: String,
    /// Logical CPUs the process may use.
    pub cpus: usize,
    /// The 1-minute load average at the start and at the end of the bench.
    pub load: [f64; 2],
    /// `rustc --version`.
    pub rustc: String,
    /// `git rev-parse --short HEAD` (plus `-dirty`).
    pub commit: String,
}

fn command(cmd: &str, args: &[&str]) -> String {
    std::process::Command::new(cmd)
        .args(args)
        .current_dir(crate::validate::root())
        .output()
        .ok()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_owned())
        .unwrap_or_default()
}

/// The 1-minute load average, NaN if unknown.
pub fn load_average() -> f64 {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|s| s.split_whitespace().next().and_then(|v| v.parse().ok()))
        .unwrap_or(f64::NAN)
}

impl Machine {
    /// Reads what it can; `load_start` is the load average when the bench began.
    pub fn probe(load_start: f64) -> Self {
        let info = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
        let field = |key: &str| {
            info.lines()
                .find(|l| l.split(':').next().is_some_and(|k| k.trim() == key))
                .and_then(|l| l.split_once(':'))
                .map_or(String::new(), |(_, v)| v.trim().to_owned())
        };
        let flags = field("flags");
        let simd = ["avx2", "avx512f"]
            .into_iter()
            .filter(|f| flags.split(' ').any(|x| x == *f));
        let cpu = format!(
            "{} (family {}, model {}; {})",
            field("model name"),
            field("cpu family"),
            field("model"),
            simd.collect::<Vec<_>>().join(", ")
        );
        let dirty = !command("git", &["status", "--porcelain", "--untracked-files=no"]).is_empty();
        Self {
            cpu,
            cpus: std::thread::available_parallelism().map_or(1, |n| n.get()),
            load: [load_start, load_average()],
            rustc: command("rustc", &["--version"]),
            commit: command("git", &["rev-parse", "--short", "HEAD"])
                + if dirty { "-dirty" } else { "" },
        }
    }
}

/// Writes `work_precision.csv`, `scaling.csv` and `summary.json` into `dir`.
pub fn write_files(dir: &Path, s: &Summary) -> anyhow::Result<()> {
    let mut csv = String::from(
        "case,n,kernel,dt_factor,dt,steps,points,error,wall_s,cpu_s,cpu_ms_per_step,pareto,status\n",
    );
    for r in s.runs {
        let per = r.cpu_s * 1e3 / r.steps.max(1) as f64;
        writeln!(
            csv,
            "{},{},{},{},{:e},{},{},{:e},{:.6},{:.6},{:.4},{},{}",
            r.case,
            r.n,
            r.kernel,
            r.dt_factor,
            r.dt,
            r.steps,
            r.points,
            r.error,
            r.wall_s,
            r.cpu_s,
            per,
            r.pareto,
            r.status
        )?;
    }
    write_atomic(&dir.join("work_precision.csv"), csv.as_bytes())?;
    let mut csv = String::from("series,n,cells,points,cpu_ms,wall_ms,steps_timed\n");
    for r in s.scaling {
        let t = r.time;
        writeln!(
            csv,
            "{},{},{},{},{:.4},{:.4},{}",
            r.series, r.n, r.cells, r.points, t.cpu_ms, t.wall_ms, t.steps
        )?;
    }
    write_atomic(&dir.join("scaling.csv"), csv.as_bytes())?;
    write_atomic(
        &dir.join("summary.json"),
        serde_json::to_string_pretty(s)?.as_bytes(),
    )?;
    Ok(())
}

/// The start and end markers of the generated section of docs/BENCHMARKS.md.
pub const MARKERS: [&str; 2] = [
    "<!-- bench:begin (generated by `cargo xtask bench`) -->",
    "<!-- bench:end -->",
];

/// Replaces the text between the markers of `doc` by `section` (markers kept); appends the
/// marked section if the markers are missing.
pub fn splice(doc: &str, section: &str) -> String {
    let [a, b] = MARKERS;
    match (doc.find(a), doc.find(b)) {
        (Some(i), Some(j)) if j > i => format!("{}{a}\n{section}{}", &doc[..i], &doc[j..]),
        _ => format!("{doc}\n{a}\n{section}{b}\n"),
    }
}

fn config(r: &Record) -> String {
    let kernel = if r.kernel == "-" {
        String::new()
    } else {
        format!(", {}", r.kernel)
    };
    format!("N = {}{kernel}, dt x{} ({:.3e})", r.n, r.dt_factor, r.dt)
}

/// The generated section: machine, sweep, cost table, front, scaling, goals.
pub fn markdown(s: &Summary) -> anyhow::Result<String> {
    let mut m = String::new();
    let mc = s.machine;
    writeln!(
        m,
        "\nMeasured by `cargo xtask bench` at commit `{}` in {:.0} s of wall time.",
        mc.commit, s.bench_wall_s
    )?;
    writeln!(
        m,
        "Machine: {}, {} logical CPUs, {}; 1-minute load average {:.2} at the start, {:.2} at the end.",
        mc.cpu, mc.cpus, mc.rustc, mc.load[0], mc.load[1]
    )?;
    writeln!(
        m,
        "Every run is single-threaded (a rayon pool of one thread). *CPU* is the thread's CPU time"
    )?;
    writeln!(
        m,
        "(`clock_gettime(CLOCK_THREAD_CPUTIME_ID)`), *wall* the elapsed time: on this shared machine the two differ"
    )?;
    writeln!(
        m,
        "when the thread waits for a core, and CPU time is the one to compare.\n"
    )?;
    writeln!(
        m,
        "### Work–precision\n\n![work-precision](bench/work_precision.png)\n"
    )?;
    writeln!(
        m,
        "| case | error | end time | grids N | kernels | dt factors |\n|---|---|---|---|---|---|"
    )?;
    for p in Problem::ALL {
        let kernels = if p.has_structure() {
            "IB3, IB4, IB6"
        } else {
            "none (no structure)"
        };
        writeln!(
            m,
            "| `{}` | {} | {} | {:?} | {kernels} | {:?} |",
            p.name(),
            p.error_measure(),
            s.plan.end_time_of(p),
            s.plan.grids_of(p),
            s.plan.dt_factors_of(p)
        )?;
    }
    let r = s.membrane_reference;
    writeln!(
        m,
        "\nThe `membrane_2d` reference is the {} run ({} steps, {:.1} s CPU); dt factors multiply the shipped time step, scaled with h.",
        config(r),
        r.steps,
        r.cpu_s
    )?;
    writeln!(
        m,
        "\n#### Cost to reach error E (cheapest run with error <= E, CPU seconds)\n"
    )?;
    writeln!(
        m,
        "| case | E | cheapest run | error | CPU s | wall s |\n|---|---|---|---|---|---|"
    )?;
    for c in s.cost_to_reach {
        match c.run.map(|k| &s.runs[k]) {
            Some(r) => writeln!(
                m,
                "| `{}` | {:.0e} | {} | {:.3e} | {:.3} | {:.3} |",
                c.case,
                c.target,
                config(r),
                r.error,
                r.cpu_s,
                r.wall_s
            )?,
            None => writeln!(m, "| `{}` | {:.0e} | not reached | | | |", c.case, c.target)?,
        }
    }
    writeln!(
        m,
        "\n#### The Pareto fronts\n\n| case | run | error | CPU s | wall s | CPU ms/step |\n|---|---|---|---|---|---|"
    )?;
    let mut front: Vec<&Record> = s.runs.iter().filter(|r| r.pareto).collect();
    front.sort_by(|a, b| a.case.cmp(b.case).then(a.cpu_s.total_cmp(&b.cpu_s)));
    for r in front {
        writeln!(
            m,
            "| `{}` | {} | {:.3e} | {:.3} | {:.3} | {:.3} |",
            r.case,
            config(r),
            r.error,
            r.cpu_s,
            r.wall_s,
            r.cpu_s * 1e3 / r.steps.max(1) as f64
        )?;
    }
    let failed: Vec<&Record> = s.runs.iter().filter(|r| r.status != "ok").collect();
    writeln!(
        m,
        "\n{} runs in all (every one in `target/bench/work_precision.csv`); {} failed:",
        s.runs.len(),
        failed.len()
    )?;
    for r in failed {
        let reason: String = r.status.chars().take(160).collect();
        writeln!(m, "- `{}` {}: {reason}", r.case, config(r))?;
    }
    writeln!(
        m,
        "\n### Scaling\n\n![grid scaling](bench/scaling_grid.png) ![points scaling](bench/scaling_points.png)\n"
    )?;
    writeln!(
        m,
        "| series | N | cells | points | CPU ms/step | wall ms/step |\n|---|---|---|---|---|---|"
    )?;
    for r in s.scaling {
        writeln!(
            m,
            "| {} | {} | {} | {} | {:.3} | {:.3} |",
            r.series, r.n, r.cells, r.points, r.time.cpu_ms, r.time.wall_ms
        )?;
    }
    writeln!(
        m,
        "\n| series | exponent of t in size | exponent in N log N | (t / model) finest over coarsest |\n|---|---|---|---|"
    )?;
    for f in s.fits {
        writeln!(
            m,
            "| {} | {:.3} | {:.3} | {:.3} |",
            f.series, f.exponent, f.exponent_n_log_n, f.model_ratio
        )?;
    }
    writeln!(
        m,
        "\nFor the points series the fluid-only step (first row) is subtracted: the exponent is that of the IB work (spread, interpolate, forces) in the number of points; 1 is linear."
    )?;
    writeln!(
        m,
        "\n### Per-core goals (median step, thread CPU time)\n\n| step | goal ms | CPU ms | wall ms | met |\n|---|---|---|---|---|"
    )?;
    for g in s.goals {
        writeln!(
            m,
            "| {} | {} | {:.2} | {:.2} | {} |",
            g.what,
            g.goal_ms,
            g.time.cpu_ms,
            g.time.wall_ms,
            if g.met { "yes" } else { "no" }
        )?;
    }
    writeln!(
        m,
        "\n### Two threads (median step, wall time; goal: speedup >= 1.7)\n\n| step | 1 thread ms | 2 threads ms | speedup | utilization of 2 cores |\n|---|---|---|---|---|"
    )?;
    for t in s.speedups {
        writeln!(
            m,
            "| {} | {:.2} | {:.2} | {:.2} | {:.2} |",
            t.what, t.one.wall_ms, t.two.wall_ms, t.wall, t.utilization
        )?;
    }
    writeln!(
        m,
        "\nEach pool's fastest of three alternating rounds (median steps each). Utilization is the process CPU time of the two-thread step over twice its wall time: below 1 when the run waited for a core (other jobs) or a worker slept; rayon's spinning counts as busy."
    )?;
    writeln!(m)?;
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splice_replaces_between_the_markers_or_appends() {
        let [a, b] = MARKERS;
        let doc = format!("# T\nhand\n{a}\nold\n{b}\ntail\n");
        assert_eq!(
            splice(&doc, "new\n"),
            format!("# T\nhand\n{a}\nnew\n{b}\ntail\n")
        );
        assert_eq!(splice("# T\n", "x\n"), format!("# T\n\n{a}\nx\n{b}\n"));
    }
}
