//! Case files name the fluid parameters and the advection scheme (feature `serde`).
#![cfg(feature = "serde")]

use ib_ns::{Advection, FluidParams};

#[test]
fn fluid_params_round_trip_and_reject_unknown_fields() {
    let p = FluidParams {
        rho: 1.5,
        mu: 0.01,
        advection: Advection::Conservative,
    };
    let text = serde_json::to_string(&p).unwrap();
    assert_eq!(text, r#"{"rho":1.5,"mu":0.01,"advection":"Conservative"}"#);
    assert_eq!(serde_json::from_str::<FluidParams>(&text).unwrap(), p);
    for name in ["None", "Advective", "Conservative", "SkewSymmetric"] {
        let a: Advection = serde_json::from_str(&format!("\"{name}\"")).unwrap();
        assert_eq!(format!("{a:?}"), name);
    }
    let bad = r#"{"rho":1.0,"mu":0.0,"advection":"None","nu":2}"#;
    assert!(serde_json::from_str::<FluidParams>(bad).is_err());
}
