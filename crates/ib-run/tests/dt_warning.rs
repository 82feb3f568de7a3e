//! The time-step check against the explicit elastic estimate (issue 7, item 1): a case whose
//! dt is past `WARN_MARGIN` times `sqrt(rho h^D / K)` is warned about, in its plan too; no
//! shipped case is.

use ib_run::Plan;
use ib_run::case::{self, parse};
use ib_run::stability::{WARN_MARGIN, check, elastic_dt};
use std::path::{Path, PathBuf};

fn cases_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases")
}

fn membrane_with_dt(dt: &str) -> ib_run::case::Case {
    let text = std::fs::read_to_string(cases_dir().join("membrane_2d.ron")).unwrap();
    let shipped = "dt: 1.25e-4, end_time: 0.55";
    assert!(text.contains(shipped));
    // One step: the end time must be a whole number of steps.
    parse(
        &text.replace(shipped, &format!("dt: {dt}, end_time: {dt}")),
        Path::new("membrane.ron"),
    )
    .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn no_shipped_case_is_warned_about() {
    let mut checked = 0;
    for e in std::fs::read_dir(cases_dir()).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_none_or(|x| x != "ron") {
            continue;
        }
        let c = case::load(&p).unwrap_or_else(|e| panic!("{e}"));
        let plan = Plan::new(&c).to_string();
        assert!(!plan.contains("WARNING"), "{}: {plan}", p.display());
        if let Some(dt) = check(&c) {
            eprintln!("{}: {dt}", p.display());
            assert!(!dt.exceeds_margin() && dt.warning().is_none(), "{dt}");
            assert!(plan.contains("elastic estimate"), "{plan}");
            checked += 1;
        }
    }
    // membrane_2d, pressurized_circle_2d, falling_disk_2d, sphere_membrane_3d, the filament,
    // the flag and the heart have springs.
    assert!(checked >= 6, "{checked}");
}

#[test]
fn a_time_step_far_past_the_estimate_is_warned_about() {
    // The shipped membrane: K = 4 * 387.06 (two links of stiffness kappa / ds per point),
    // h = 1/128: dt_el = sqrt(h^2 / K) = 1.985e-4.
    let c = membrane_with_dt("1.25e-4");
    let ok = check(&c).unwrap();
    let k = 4.0 * 387.06482159948945;
    assert!((ok.stiffness - k).abs() < 1e-9 * k, "{ok}");
    assert!((ok.dt_elastic - elastic_dt(1.0, 1.0 / 128.0, 2, k)).abs() < 1e-18);
    assert!((ok.ratio() - 1.25e-4 / ok.dt_elastic).abs() < 1e-12);
    assert_eq!(ok.structure, "membrane");
    // Just within the margin, then past it.
    let within = format!("{:e}", 0.99 * WARN_MARGIN * ok.dt_elastic);
    assert!(
        check(&membrane_with_dt(&within))
            .unwrap()
            .warning()
            .is_none()
    );
    let past = membrane_with_dt(&format!("{:e}", 1.01 * WARN_MARGIN * ok.dt_elastic));
    let w = check(&past).unwrap().warning().expect("a warning");
    for needle in ["time.dt", "elastic estimate", "margin", "`membrane`"] {
        assert!(w.contains(needle), "`{needle}` not in: {w}");
    }
    let plan = Plan::new(&past).to_string();
    assert!(plan.contains("WARNING") && plan.contains(&w), "{plan}");
}

#[test]
fn a_case_without_springs_has_no_elastic_limit() {
    let c = case::load(&cases_dir().join("taylor_green_2d.ron")).unwrap();
    assert!(check(&c).is_none());
    assert!(Plan::new(&c).to_string().contains("no elastic limit"));
}
