//! Construction-time validation: every error names the field, the value and what is allowed.

use ib_structure::{
    BeamTarget, Beams, Bend, Link, RestLength, SpringLaw, Springs, Structure, StructureError,
    TargetMotion, Tether, Tethers, TimeFunction, Topology, builders,
};

fn link(a: usize, b: usize, stiffness: f64, rest_length: f64) -> Link {
    Link {
        a,
        b,
        stiffness,
        rest_length,
    }
}

#[test]
fn closed_curve_needs_three_points() {
    let err = Structure::<2>::new(
        "two",
        vec![[0.0, 0.0], [1.0, 0.0]],
        Topology::ClosedCurve,
        vec![],
    )
    .unwrap_err();
    assert!(
        matches!(err, StructureError::InvalidCount { value: 2, .. }),
        "{err}"
    );
    let msg = err.to_string();
    assert!(
        msg.contains("points.len() = 2") && msg.contains("at least 3"),
        "{msg}"
    );
    assert!(builders::ellipse([0.0; 2], 1.0, 1.0, 2).is_err());
    assert!(builders::circle([0.0; 2], 1.0, 3).is_ok());
    let open = Structure::<3>::new("one", vec![[0.0; 3]], Topology::OpenCurve, vec![]);
    assert!(open.is_err());
}

#[test]
fn model_index_out_of_range() {
    let springs = Springs::new(
        vec![link(0, 1, 1.0, 0.0), link(1, 3, 1.0, 0.0)],
        SpringLaw::Linear,
    )
    .unwrap();
    let err = Structure::<2>::new(
        "tri",
        vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]],
        Topology::ClosedCurve,
        vec![Box::new(springs)],
    )
    .unwrap_err();
    assert_eq!(
        err,
        StructureError::IndexOutOfRange {
            field: "models[0] (springs) max_index".into(),
            index: 3,
            len: 3
        }
    );
    let err = Springs::along_edges(&[[0, 5]], &[[0.0; 2]; 3], 1.0, RestLength::Zero).unwrap_err();
    assert!(err.to_string().contains("edges[0][1] = 5"), "{err}");
    let err = Tethers::at_points(&[0, 4], &[[0.0; 3]; 4], 1.0, TargetMotion::Fixed).unwrap_err();
    assert!(err.to_string().contains("indices[1] = 4"), "{err}");
}

#[test]
fn nan_and_bad_stiffness() {
    for bad in [f64::NAN, f64::INFINITY, -1.0, 0.0] {
        let err = Springs::new(
            vec![link(0, 1, 1.0, 0.0), link(1, 2, bad, 0.0)],
            SpringLaw::Linear,
        )
        .unwrap_err();
        match &err {
            StructureError::InvalidValue {
                field,
                value,
                allowed,
            } => {
                assert_eq!(field, "links[1].stiffness");
                assert!(value.is_nan() && bad.is_nan() || *value == bad);
                assert!(allowed.contains("> 0"));
            }
            other => panic!("unexpected {other:?}"),
        }
        assert!(err.to_string().contains("links[1].stiffness"));
        let bend = Bend {
            a: 0,
            b: 1,
            c: 2,
            stiffness: bad,
            target: [0.0; 2],
        };
        assert!(Beams::new(vec![bend]).is_err());
        let tether = Tether {
            index: 0,
            target: [0.0; 3],
            stiffness: bad,
        };
        assert!(Tethers::new(vec![tether], TargetMotion::Fixed).is_err());
        assert!(Springs::along_edges(&[[0, 1]], &[[0.0; 2]; 2], bad, RestLength::Zero).is_err());
    }
}

#[test]
fn other_parameter_errors() {
    // Repeated endpoints.
    let err = Springs::new(vec![link(2, 2, 1.0, 0.0)], SpringLaw::Linear).unwrap_err();
    assert_eq!(
        err,
        StructureError::RepeatedIndex {
            field: "links[0]".into(),
            index: 2
        }
    );
    let bend = Bend {
        a: 0,
        b: 1,
        c: 0,
        stiffness: 1.0,
        target: [0.0; 3],
    };
    assert!(matches!(
        Beams::new(vec![bend]),
        Err(StructureError::RepeatedIndex { .. })
    ));
    // Negative or NaN rest length, NaN target.
    assert!(Springs::new(vec![link(0, 1, 1.0, -0.1)], SpringLaw::Linear).is_err());
    assert!(
        Springs::along_edges(&[[0, 1]], &[[0.0; 2]; 2], 1.0, RestLength::Fixed(f64::NAN)).is_err()
    );
    let bend = Bend {
        a: 0,
        b: 1,
        c: 2,
        stiffness: 1.0,
        target: [0.0, f64::NAN],
    };
    let err = Beams::new(vec![bend]).unwrap_err();
    assert!(
        err.to_string().contains("bends[0].target[1] = NaN"),
        "{err}"
    );
    // The exponential law needs r > 0, a > 0 and a positive rest scale.
    let err = Springs::new(
        vec![link(0, 1, 1.0, 0.0)],
        SpringLaw::Exponential { a: 1.0 },
    )
    .unwrap_err();
    assert!(
        err.to_string().contains("links[0].rest_length = 0"),
        "{err}"
    );
    assert!(
        Springs::new(
            vec![link(0, 1, 1.0, 1.0)],
            SpringLaw::Exponential { a: 0.0 }
        )
        .is_err()
    );
    let s = Springs::new(
        vec![link(0, 1, 1.0, 1.0)],
        SpringLaw::Exponential { a: 1.0 },
    )
    .unwrap();
    let to_zero = TimeFunction::Ramp {
        from: 1.0,
        to: 0.0,
        t0: 0.0,
        t1: 1.0,
    };
    let err = s.clone().with_rest_scale(to_zero).unwrap_err();
    assert!(
        err.to_string()
            .contains("rest_scale (minimum over time) = 0"),
        "{err}"
    );
    // ... while a linear law accepts a rest length scaled to zero.
    let lin = Springs::new(vec![link(0, 1, 1.0, 1.0)], SpringLaw::Linear).unwrap();
    assert!(lin.with_rest_scale(to_zero).is_ok());
    // Stiffness scales must stay >= 0.
    let neg = TimeFunction::Sinusoid {
        mean: 0.5,
        amplitude: 1.0,
        period: 1.0,
        phase: 0.0,
    };
    assert!(s.with_stiffness_scale(neg).is_err());
    // Beams along a curve.
    assert!(Beams::<2>::along_curve(2, false, 1.0, &[], BeamTarget::Straight).is_err());
    let err =
        Beams::<2>::along_curve(4, false, 1.0, &[[0.0; 2]; 3], BeamTarget::Initial).unwrap_err();
    assert!(err.to_string().contains("points.len() = 3"), "{err}");
    // Tether motion.
    let bad = TargetMotion::Oscillate {
        amplitude: [1.0; 2],
        period: 0.0,
        phase: 0.0,
    };
    let err = Tethers::<2>::new(vec![], bad).unwrap_err();
    assert!(err.to_string().contains("Oscillate.period = 0"), "{err}");
    let bad = TargetMotion::Shake {
        amplitude: [1.0; 2],
        period: 0.1,
        cycles: -1.0,
    };
    let err = Tethers::<2>::new(vec![], bad).unwrap_err();
    assert!(err.to_string().contains("Shake.cycles = -1"), "{err}");
}

/// A shake follows its sine for `cycles` periods and then rests at the initial target.
#[test]
fn shake_stops_after_its_cycles() {
    let m = TargetMotion::<2>::Shake {
        amplitude: [0.3, 0.0],
        period: 0.02,
        cycles: 2.0,
    };
    let d = |t: f64| m.displacement(t)[0];
    assert!((d(0.005) - 0.3).abs() < 1e-12);
    assert!((d(0.035) + 0.3).abs() < 1e-12);
    assert!(d(0.0399).abs() < 0.3 * 2.0 * std::f64::consts::PI * 0.0001 / 0.02 + 1e-12);
    assert_eq!(d(0.04), 0.0);
    assert_eq!(d(1.0), 0.0);
    assert_eq!(m.displacement(0.005)[1], 0.0);
}

#[test]
fn structure_and_topology_errors() {
    let err =
        Structure::<2>::new("p", vec![[0.0, f64::INFINITY]], Topology::Points, vec![]).unwrap_err();
    assert!(err.to_string().contains("points[0][1] = inf"), "{err}");
    // Triangle index out of range, repeated vertex.
    let tri = |t: Vec<[usize; 3]>, closed| Topology::Surface {
        triangles: t,
        closed,
    };
    let p = vec![[0.0; 3]; 4];
    let err = Structure::new("s", p.clone(), tri(vec![[0, 1, 4]], false), vec![]).unwrap_err();
    assert!(err.to_string().contains("triangles[0][2] = 4"), "{err}");
    assert!(Structure::new("s", p.clone(), tri(vec![[0, 1, 1]], false), vec![]).is_err());
    // A tetrahedron is closed only if consistently oriented.
    let tet = vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]];
    assert!(Structure::new("s", p.clone(), tri(tet.clone(), true), vec![]).is_ok());
    let mut flipped = tet.clone();
    flipped[2] = [1, 3, 2];
    assert!(matches!(
        Structure::new("s", p.clone(), tri(flipped, true), vec![]),
        Err(StructureError::InvalidTopology { .. })
    ));
    let open = tet[..3].to_vec();
    assert!(Structure::new("s", p.clone(), tri(open.clone(), true), vec![]).is_err());
    assert!(Structure::new("s", p.clone(), tri(open, false), vec![]).is_ok());
    // Lattice sizes.
    let v = |dims| Topology::Volume { dims };
    assert!(Structure::new("v", p.clone(), v([2, 2, 1]), vec![]).is_ok());
    assert!(Structure::new("v", p.clone(), v([2, 1, 1]), vec![]).is_err());
    assert!(Structure::<2>::new("v", vec![[0.0; 2]; 4], v([1, 2, 2]), vec![]).is_err());
}

#[test]
fn builder_errors() {
    assert!(builders::ellipse([0.0; 2], -1.0, 1.0, 8).is_err());
    assert!(builders::ellipse([f64::NAN, 0.0], 1.0, 1.0, 8).is_err());
    assert!(builders::segment([0.0; 3], [0.0; 3], 4).is_err());
    assert!(builders::segment([0.0; 3], [1.0; 3], 1).is_err());
    assert!(builders::sphere([0.0; 3], 0.0, 1).is_err());
    assert!(builders::sphere([0.0; 3], 1.0, 11).is_err());
    assert!(builders::ellipsoid([0.0; 3], [1.0, f64::NAN, 1.0], 1).is_err());
    assert!(builders::tube([0.0; 3], [0.0; 3], 1.0, 1.0, 8, 2).is_err());
    assert!(builders::tube([0.0; 3], [0.0, 0.0, 1.0], 1.0, 1.0, 2, 2).is_err());
    assert!(builders::tube([0.0; 3], [0.0, 0.0, 1.0], 1.0, 1.0, 3, 1).is_err());
    assert!(builders::sheet([0.0; 3], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0], 3, 3).is_err());
    assert!(builders::sheet([0.0; 2], [1.0, 0.0], [0.0, 1.0], 1, 3).is_err());
    assert!(builders::lattice([0.0; 2], [1.0, 0.0], [2, 2]).is_err());
    assert!(builders::lattice([0.0; 3], [1.0; 3], [2, 0, 2]).is_err());
}
