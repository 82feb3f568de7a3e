//! Fluid parameters: the advection schemes map to the grid's forms, and (feature `serde`) case
//! files name the parameters and the scheme.

use ib_ns::{Advection, AdvectionForm, FluidParams};

#[test]
fn advection_schemes_map_to_grid_forms() {
    assert_eq!(Advection::None.form(), None);
    assert_eq!(Advection::Advective.form(), Some(AdvectionForm::Advective));
    assert_eq!(
        Advection::Conservative.form(),
        Some(AdvectionForm::Conservative)
    );
    assert_eq!(
        Advection::SkewSymmetric.form(),
        Some(AdvectionForm::SkewSymmetric)
    );
    assert_eq!(Advection::Upwind3.form(), Some(AdvectionForm::Upwind3));
    assert_eq!(
        Advection::Upwind3Limited.form(),
        Some(AdvectionForm::Upwind3Limited)
    );
    assert_eq!(Advection::default(), Advection::SkewSymmetric);
    let p = FluidParams {
        rho: 2.0,
        mu: 0.5,
        advection: Advection::None,
        drag: 0.0,
    };
    assert_eq!(p.nu(), 0.25);
    assert!(p.validate().is_ok());
    for drag in [-1.0, f64::NAN, f64::INFINITY] {
        let q = FluidParams { drag, ..p };
        assert!(q.validate().is_err(), "drag {drag}");
    }
}

#[cfg(feature = "serde")]
#[test]
fn fluid_params_round_trip_and_reject_unknown_fields() {
    let p = FluidParams {
        rho: 1.5,
        mu: 0.01,
        advection: Advection::Conservative,
        drag: 0.25,
    };
    let text = serde_json::to_string(&p).unwrap();
    assert_eq!(
        text,
        r#"{"rho":1.5,"mu":0.01,"advection":"Conservative","drag":0.25}"#
    );
    assert_eq!(serde_json::from_str::<FluidParams>(&text).unwrap(), p);
    // The drag may be left out (no drag).
    let no_drag = r#"{"rho":1.5,"mu":0.01,"advection":"Conservative"}"#;
    let q = serde_json::from_str::<FluidParams>(no_drag).unwrap();
    assert_eq!(q.drag, 0.0);
    let names = [
        "None",
        "Advective",
        "Conservative",
        "SkewSymmetric",
        "Upwind3",
        "Upwind3Limited",
    ];
    for name in names {
        let a: Advection = serde_json::from_str(&format!("\"{name}\"")).unwrap();
        assert_eq!(format!("{a:?}"), name);
    }
    let bad = r#"{"rho":1.0,"mu":0.0,"advection":"None","nu":2}"#;
    assert!(serde_json::from_str::<FluidParams>(bad).is_err());
}
