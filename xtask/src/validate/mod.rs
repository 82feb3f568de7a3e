//! The validation harness: a registry of named validations, each measuring metrics from real
//! runs and checking them against references; a table on stdout and
//! `target/validation/NAME/summary.json`.

mod channels;
mod falling_disk;
mod filament;
mod flag;
mod heart;
pub(crate) mod membrane;
mod metric;
mod oscillation;
pub(crate) mod pressurized_circle;
mod sphere;
pub(crate) mod taylor_green;
pub(crate) mod util;

pub use metric::{Check, Metric};

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

/// A validation: its name and the function that runs it (`quick` selects the CI version).
struct Validation {
    name: &'static str,
    about: &'static str,
    run: fn(quick: bool, out: &std::path::Path) -> anyhow::Result<Vec<Metric>>,
    /// Which forms `--all` (and so CI, with `--quick`) runs. A form whose model is known not
    /// to pass yet is left out and run by name; the validation's module doc says why.
    in_all: InAll,
}

/// The forms of a validation that `--all` runs.
#[derive(Clone, Copy, PartialEq)]
enum InAll {
    /// Quick and full.
    Both,
    /// Only the quick form; the full one is run by name.
    QuickOnly,
}

impl InAll {
    fn includes(self, quick: bool) -> bool {
        quick || self == InAll::Both
    }
}

const VALIDATIONS: &[Validation] = &[
    Validation {
        name: "taylor_green_2d",
        about: "2D Taylor–Green vortex: velocity error order over three grids",
        run: taylor_green::run_2d,
        in_all: InAll::Both,
    },
    Validation {
        name: "taylor_green_3d",
        about: "3D exact Navier–Stokes solution: velocity error order over three grids",
        run: taylor_green::run_3d,
        in_all: InAll::Both,
    },
    Validation {
        name: "membrane_2d",
        about: "ellipse relaxing to a circle: final radius, pressure jump, area drift",
        run: membrane::run,
        in_all: InAll::Both,
    },
    Validation {
        name: "pressurized_circle_2d",
        about: "Laplace law: pressure jump K/R and L1 pressure error order",
        run: pressurized_circle::run,
        in_all: InAll::Both,
    },
    Validation {
        name: "sphere_membrane_3d",
        about: "ellipsoidal membrane relaxing to a sphere: volume drift and final shape",
        run: sphere::run,
        in_all: InAll::Both,
    },
    Validation {
        name: "poiseuille_2d",
        about: "plane Poiseuille flow between no-slip walls: steady profile to round-off",
        run: channels::run_poiseuille,
        in_all: InAll::Both,
    },
    Validation {
        name: "channel_3d",
        about: "3D channel, parabolic inflow and outflow: steady profile and pressure",
        run: channels::run_channel_3d,
        in_all: InAll::Both,
    },
    Validation {
        name: "falling_disk_2d",
        about: "heavy disk falling in a box: terminal velocity, spread vs penalty mass",
        run: falling_disk::run,
        in_all: InAll::Both,
    },
    Validation {
        name: "filament",
        about: "flapping filament in a soap film: flapping needs mass, ~50 Hz, bistability",
        run: filament::run,
        in_all: InAll::Both,
    },
    Validation {
        name: "heart",
        about: "Peskin's left heart: ejection fraction, valve regurgitation, volume bookkeeping, P-V loop",
        run: heart::run,
        in_all: InAll::QuickOnly,
    },
    Validation {
        name: "stability",
        about: "stability map: largest stable dt against stiffness and grid, vs sqrt(rho h^D / K)",
        run: crate::stability::run,
        in_all: InAll::Both,
    },
    Validation {
        name: "flag_uniform_flow",
        about: "flag in a uniform stream (Huang, Shin & Sung 2007): Strouhal number and amplitude",
        run: flag::run,
        in_all: InAll::Both,
    },
];

/// Workspace root (xtask lives one level below it).
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask is inside the workspace")
        .to_path_buf()
}

/// Entry point of `cargo xtask validate`.
pub fn main(names: &[String], all: bool, quick: bool, list: bool) -> ExitCode {
    if list || (names.is_empty() && !all) {
        for v in VALIDATIONS {
            let note = match v.in_all {
                InAll::Both => "",
                InAll::QuickOnly => " (full form not in --all: run by name)",
            };
            println!("{:<24} {}{note}", v.name, v.about);
        }
        return if list {
            ExitCode::SUCCESS
        } else {
            eprintln!("name validations to run, or --all");
            ExitCode::from(2)
        };
    }
    let mut chosen = Vec::new();
    if all {
        chosen.extend(VALIDATIONS.iter().filter(|v| v.in_all.includes(quick)));
    }
    for n in names {
        match VALIDATIONS.iter().find(|v| v.name == n) {
            Some(v) => chosen.push(v),
            None => {
                eprintln!("unknown validation `{n}`; known: {}", known());
                return ExitCode::from(2);
            }
        }
    }
    let mut failed = Vec::new();
    for v in chosen {
        let out = root().join("target").join("validation").join(v.name);
        if let Err(e) = std::fs::create_dir_all(&out) {
            eprintln!("{}: cannot create {}: {e}", v.name, out.display());
            return ExitCode::FAILURE;
        }
        println!(
            "== {} ({}){}",
            v.name,
            v.about,
            if quick { " [quick]" } else { "" }
        );
        let start = Instant::now();
        let result = (v.run)(quick, &out);
        let wall_s = start.elapsed().as_secs_f64();
        let metrics = match result {
            Ok(m) => m,
            Err(e) => {
                eprintln!("{}: error: {e:#}", v.name);
                failed.push(v.name);
                continue;
            }
        };
        metric::print_table(&metrics);
        println!("   wall time {wall_s:.1} s");
        if let Err(e) = metric::write_summary(&out, v.name, quick, &metrics, wall_s) {
            eprintln!("{}: cannot write summary: {e}", v.name);
            failed.push(v.name);
            continue;
        }
        if metrics.iter().any(|m| !m.pass()) {
            failed.push(v.name);
        }
    }
    if failed.is_empty() {
        println!("all validations passed");
        ExitCode::SUCCESS
    } else {
        println!("FAILED: {}", failed.join(", "));
        ExitCode::FAILURE
    }
}

fn known() -> String {
    VALIDATIONS
        .iter()
        .map(|v| v.name)
        .collect::<Vec<_>>()
        .join(", ")
}

/// Entry point of `cargo xtask heart-report DIR`: prints the heart validation's measures of
/// the run in `dir` (see [`heart::report`]). The exit code says whether the report could be
/// made, not whether the measures pass (the table's `FAIL` rows say that).
pub fn heart_report(dir: &std::path::Path) -> ExitCode {
    println!("== heart report of {}", dir.display());
    match heart::report::main(dir) {
        Ok(metrics) => {
            metric::print_table(&metrics);
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("heart-report: error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
