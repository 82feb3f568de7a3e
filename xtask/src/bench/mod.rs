//! `cargo xtask bench`: the work–precision report and the step-time scaling.
//!
//! Runs the sweep of [`sweep::Plan`] single-threaded, marks each problem's Pareto front
//! (thread CPU time against error), times fluid and IB steps against grid size and points,
//! measures the per-core goals and the same steps on two threads, and writes `target/bench/{work_precision.csv,
//! work_precision.png, scaling.csv, scaling_grid.png, scaling_points.png, summary.json}`.
//! The full form also regenerates the marked section of docs/BENCHMARKS.md and copies the
//! figures to docs/bench/. `--quick` runs a tiny sweep into `target/bench/quick/` and leaves
//! docs/ alone. Criterion keeps the hot-path micro benchmarks (crates/*/benches).

mod clock;
mod figures;
mod goals;
mod pareto;
mod report;
mod scaling;
mod sweep;

use report::{Machine, Summary};
use std::path::Path;
use std::process::ExitCode;
use std::time::Instant;
use sweep::{Plan, Problem, Record, cost_and_error};

/// Marks the Pareto front of each problem (CPU seconds against error).
fn mark_fronts(records: &mut [Record]) {
    for p in Problem::ALL {
        let (idx, pts) = cost_and_error(records, p);
        for j in pareto::pareto_front(&pts) {
            records[idx[j]].pareto = true;
        }
    }
}

/// The whole bench, on the calling thread.
fn run(quick: bool, out: &Path) -> anyhow::Result<()> {
    let start = Instant::now();
    let load_start = report::load_average();
    let plan = Plan::new(quick);
    println!(
        "== membrane_2d reference run (N = {})",
        plan.membrane_reference_n
    );
    let (widths, reference) = sweep::membrane_reference(&plan)?;
    println!("   half-widths {widths:?}, cpu {:.1} s", reference.cpu_s);
    let mut records = Vec::new();
    for p in Problem::ALL {
        println!("== work–precision: {}", p.name());
        records.extend(sweep::sweep(&plan, p, Some(widths))?);
    }
    mark_fronts(&mut records);
    println!("== scaling");
    let (g2, g3, pn, pf): (&[usize], &[usize], usize, &[f64]) = if quick {
        (&[16, 32], &[8, 16], 32, &[1.0, 4.0])
    } else {
        (
            &[64, 128, 256, 512],
            &[32, 64, 128],
            64,
            &[1.0, 4.0, 16.0, 64.0, 256.0, 1024.0],
        )
    };
    let grid2 = scaling::grid_scaling::<2>(g2)?;
    let grid3 = scaling::grid_scaling::<3>(g3)?;
    let points = scaling::points_scaling(pn, pf)?;
    let fits = vec![
        scaling::fit_grid("grid_2d", &grid2),
        scaling::fit_grid("grid_3d", &grid3),
        scaling::fit_points(&points),
    ];
    let grid: Vec<_> = grid2.into_iter().chain(grid3).collect();
    println!("== per-core goals");
    let goals = goals::measure(quick)?;
    println!("== two threads");
    let speedups = goals::speedups(quick)?;
    let costs = report::cost_table(&records);
    let machine = Machine::probe(load_start);
    let all_scaling: Vec<_> = grid.iter().chain(&points).cloned().collect();
    let summary = Summary {
        quick,
        machine: &machine,
        bench_wall_s: start.elapsed().as_secs_f64(),
        plan: &plan,
        membrane_reference: &reference,
        runs: &records,
        cost_to_reach: &costs,
        scaling: &all_scaling,
        fits: &fits,
        goals: &goals,
        speedups: &speedups,
    };
    report::write_files(out, &summary)?;
    figures::work_precision(&out.join("work_precision.png"), &records)?;
    figures::scaling(out, &grid, &points)?;
    let section = report::markdown(&summary)?;
    std::fs::write(out.join("section.md"), &section)?;
    for f in &fits {
        println!(
            "   fit {}: exponent {:.3}, in N log N {:.3}",
            f.series, f.exponent, f.exponent_n_log_n
        );
    }
    if !quick {
        let docs = crate::validate::root().join("docs");
        let figs = docs.join("bench");
        std::fs::create_dir_all(&figs)?;
        for name in [
            "work_precision.png",
            "scaling_grid.png",
            "scaling_points.png",
        ] {
            std::fs::copy(out.join(name), figs.join(name))?;
        }
        let path = docs.join("BENCHMARKS.md");
        let doc = std::fs::read_to_string(&path).unwrap_or_else(|_| "# Benchmarks\n".to_owned());
        ib::run::output::write_atomic(&path, report::splice(&doc, &section).as_bytes())?;
        println!("   wrote {}", path.display());
    }
    println!(
        "   bench wall time {:.1} s; files in {}",
        start.elapsed().as_secs_f64(),
        out.display()
    );
    Ok(())
}

/// Entry point of `cargo xtask bench [--quick]`.
pub fn main(quick: bool) -> ExitCode {
    let mut out = crate::validate::root().join("target").join("bench");
    if quick {
        out.push("quick");
    }
    if let Err(e) = std::fs::create_dir_all(&out) {
        eprintln!("cannot create {}: {e}", out.display());
        return ExitCode::FAILURE;
    }
    // One thread, so that the numbers are per core and comparable between runs.
    let pool = match rayon::ThreadPoolBuilder::new().num_threads(1).build() {
        Ok(p) => p,
        Err(e) => {
            eprintln!("cannot build a one-thread pool: {e}");
            return ExitCode::FAILURE;
        }
    };
    match pool.install(|| run(quick, &out)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bench failed: {e:#}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quick_bench_writes_every_file() {
        let dir = std::env::temp_dir().join(format!("ib-bench-quick-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        run(true, &dir).unwrap();
        for f in [
            "work_precision.csv",
            "work_precision.png",
            "scaling.csv",
            "scaling_grid.png",
            "scaling_points.png",
            "summary.json",
        ] {
            assert!(dir.join(f).is_file(), "{f}");
        }
        let csv = std::fs::read_to_string(dir.join("work_precision.csv")).unwrap();
        assert!(
            csv.lines().count() > 20 && csv.contains(",true,"),
            "runs and a front"
        );
        std::fs::remove_dir_all(dir).unwrap();
    }
}
