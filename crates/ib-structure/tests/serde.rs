//! Case-file representations of the parameter types (feature `serde`).
#![cfg(feature = "serde")]

use ib_structure::{
    BeamTarget, Bend, Link, RestLength, SpringLaw, TargetMotion, Tether, TimeFunction, Topology,
};

fn ron_roundtrip<T>(value: &T) -> T
where
    T: serde::Serialize + serde::de::DeserializeOwned,
{
    let text = ron::to_string(value).unwrap();
    ron::from_str(&text).unwrap_or_else(|e| panic!("{text}: {e}"))
}

fn json_roundtrip<T>(value: &T) -> T
where
    T: serde::Serialize + serde::de::DeserializeOwned,
{
    let text = serde_json::to_string(value).unwrap();
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{text}: {e}"))
}

#[test]
fn roundtrips() {
    let tfs = [
        TimeFunction::Constant(1.5),
        TimeFunction::Sinusoid {
            mean: 1.0,
            amplitude: 0.1,
            period: 0.8,
            phase: 0.0,
        },
        TimeFunction::Ramp {
            from: 0.0,
            to: 1.0,
            t0: 0.0,
            t1: 0.1,
        },
        TimeFunction::Activation {
            period: 0.8,
            onset: 0.1,
            duration: 0.3,
            rest: 0.0,
            active: 1.0,
        },
    ];
    for tf in tfs {
        assert_eq!(ron_roundtrip(&tf), tf);
        assert_eq!(json_roundtrip(&tf), tf);
    }
    for law in [SpringLaw::Linear, SpringLaw::Exponential { a: 2.0 }] {
        assert_eq!(ron_roundtrip(&law), law);
    }
    for r in [
        RestLength::Zero,
        RestLength::Initial,
        RestLength::Fixed(0.1),
    ] {
        assert_eq!(ron_roundtrip(&r), r);
    }
    assert_eq!(ron_roundtrip(&BeamTarget::Initial), BeamTarget::Initial);
    let m2 = TargetMotion::Oscillate {
        amplitude: [0.1, 0.2],
        period: 1.0,
        phase: 0.5,
    };
    assert_eq!(ron_roundtrip(&m2), m2);
    assert_eq!(json_roundtrip(&m2), m2);
    let m3 = TargetMotion::Translate {
        velocity: [1.0, 2.0, 3.0],
    };
    assert_eq!(ron_roundtrip(&m3), m3);
    assert_eq!(json_roundtrip(&m3), m3);
    assert_eq!(
        ron_roundtrip(&TargetMotion::<3>::Fixed),
        TargetMotion::Fixed
    );
    let link = Link {
        a: 0,
        b: 1,
        stiffness: 2.0,
        rest_length: 0.5,
    };
    assert_eq!(ron_roundtrip(&link), link);
    let bend = Bend {
        a: 0,
        b: 1,
        c: 2,
        stiffness: 1.0,
        target: [0.0, 0.1, 0.2],
    };
    assert_eq!(ron_roundtrip(&bend), bend);
    let tether = Tether {
        index: 3,
        target: [0.5, 0.5],
        stiffness: 1e4,
    };
    assert_eq!(json_roundtrip(&tether), tether);
    let topo = Topology::Surface {
        triangles: vec![[0, 1, 2]],
        closed: false,
    };
    assert_eq!(ron_roundtrip(&topo), topo);
}

#[test]
fn case_file_text() {
    let tf: TimeFunction =
        ron::from_str("Activation(period: 0.8, onset: 0.0, duration: 0.3, rest: 0.0, active: 1.0)")
            .unwrap();
    assert_eq!(tf.eval(0.15), 1.0);
    let m: TargetMotion<3> = ron::from_str("Translate(velocity: (0.0, 0.0, 1.0))").unwrap();
    assert_eq!(m.displacement(2.0), [0.0, 0.0, 2.0]);
    // Wrong array length and unknown fields are rejected.
    assert!(ron::from_str::<TargetMotion<3>>("Translate(velocity: (0.0, 1.0))").is_err());
    assert!(ron::from_str::<TargetMotion<2>>("Translate(velocity: (0.0, 1.0, 2.0))").is_err());
    assert!(
        serde_json::from_str::<TargetMotion<2>>(r#"{"Translate":{"velocity":[1.0]}}"#).is_err()
    );
    assert!(
        ron::from_str::<TimeFunction>("Ramp(from: 0.0, to: 1.0, t0: 0.0, t1: 1.0, t2: 3.0)")
            .is_err()
    );
    assert!(
        ron::from_str::<Link>("(a: 0, b: 1, stiffness: 1.0, rest_length: 0.0, law: 1)").is_err()
    );
}
