//! The left-heart builder's mechanics and parameters: no force at rest, internal forces,
//! activation that squeezes the cavities with physiological pressure, parameter checks.

mod common;
mod heart_util;

use common::{net_force, net_torque, seeded, total_magnitude};
use heart_util::*;
use ib_structure::TimeFunction;
use ib_structure::builders::heart::{
    HeartError, LeftHeartParams, PartId, VentricleParams, cavity_volume_gradient, left_heart,
};
use rand::RngExt;

#[test]
fn forces_vanish_in_the_reference_state_and_are_internal() {
    let p = LeftHeartParams::default();
    let h = heart();
    let t_active = peak(&p.ventricle_activation);
    let mut rng = seeded(7);
    for part in h.parts() {
        let x0 = part.structure.points();
        // Reference state, relaxed (t = 0 and in diastole): exactly no force.
        for t in [0.0, 0.7] {
            let f = force(part, x0, t, false);
            let fmax = f.iter().map(|fk| norm(*fk)).fold(0.0, f64::max);
            assert_eq!(fmax, 0.0, "{} at t = {t}", part.id.name());
        }
        // Any configuration: the springs exert no net force or torque.
        let x: Vec<[f64; 3]> = x0
            .iter()
            .map(|q| q.map(|v| v + 0.02 * rng.random_range(-1.0..1.0)))
            .collect();
        let f = force(part, &x, t_active, true);
        let scale = total_magnitude(&f);
        assert!(scale > 0.0);
        let net = net_force(&f);
        let (tq, tscale) = net_torque(&x, &f);
        for d in 0..3 {
            assert!(
                net[d].abs() < 1e-11 * scale,
                "{}: net force {net:?}",
                part.id.name()
            );
            assert!(
                tq[d].abs() < 1e-11 * tscale,
                "{}: net torque {tq:?}",
                part.id.name()
            );
        }
        let external = part
            .structure
            .models()
            .iter()
            .filter(|m| !m.is_internal())
            .count();
        let expected = usize::from(matches!(
            part.id,
            PartId::Aorta | PartId::PulmonaryVeins | PartId::Ventricle
        ));
        assert_eq!(
            external,
            expected,
            "{}: only the anchors (vessel caps, pericardial support) are external",
            part.id.name()
        );
    }
}

#[test]
fn activation_squeezes_the_cavities_with_physiological_pressure() {
    let p = LeftHeartParams::default();
    let h = heart();
    let (tv, ta) = (peak(&p.ventricle_activation), peak(&p.atrium_activation));
    assert!(ta < tv, "atrial pulse first");
    let lv = &h.ventricle;
    let x = lv.structure.points();
    let f = force(lv, x, tv, false);
    let g = cavity_volume_gradient(x, &h.ventricle_cavity);
    let dv: f64 = f.iter().zip(&g).map(|(fk, gk)| dot(*fk, *gk)).sum();
    assert!(dv < 0.0, "LV forces would shrink the cavity: dV/dt = {dv}");
    // Virtual work: the pressure the active wall holds, -sum_k F_k . n_k / A_endocardium,
    // with n_k the outward unit normal of each layer.
    let mut work = 0.0;
    for sheet in lv.sheets.iter().filter(|sh| sh.helix_angle.is_some()) {
        let n = vertex_normals(x, &sheet.triangles);
        let mut layer = 0.0;
        for (k, nk) in n.iter().enumerate() {
            if norm(*nk) > 0.0 {
                layer += dot(f[k], unit(*nk));
            }
        }
        assert!(layer < 0.0, "{} pulls inward", sheet.name);
        work += layer;
    }
    let area: f64 = lv.sheets[0]
        .triangles
        .iter()
        .chain(&lv.sheets[1].triangles)
        .map(|&[a, b, c]| 0.5 * norm(cross(sub(x[b], x[a]), sub(x[c], x[a]))))
        .sum();
    let pressure = -work / area;
    eprintln!(
        "isometric active pressure at t = {tv}: {pressure:.4e} dyn/cm^2 = {:.1} mmHg",
        pressure / 1333.22
    );
    assert!(
        (1.3e5..=1.7e5).contains(&pressure),
        "active pressure {pressure}"
    );
    // The atrium squeezes its cavity at its own peak; each chamber is relaxed at the other's.
    let la = &h.atrium;
    let xa = la.structure.points();
    let fa = force(la, xa, ta, false);
    let ga = cavity_volume_gradient(xa, &h.atrium_cavity);
    let dva: f64 = fa.iter().zip(&ga).map(|(fk, gk)| dot(*fk, *gk)).sum();
    assert!(dva < 0.0, "LA dV/dt = {dva}");
    let mut work_a = 0.0;
    for sheet in la.sheets.iter().filter(|sh| sh.muscle) {
        let n = vertex_normals(xa, &sheet.triangles);
        for (k, nk) in n.iter().enumerate() {
            if norm(*nk) > 0.0 {
                work_a += dot(fa[k], unit(*nk));
            }
        }
    }
    let area_a: f64 = la.sheets[0]
        .triangles
        .iter()
        .map(|&[a, b, c]| 0.5 * norm(cross(sub(xa[b], xa[a]), sub(xa[c], xa[a]))))
        .sum();
    let pa = -work_a / area_a;
    eprintln!(
        "atrium at t = {ta}: {pa:.4e} dyn/cm^2 = {:.1} mmHg",
        pa / 1333.22
    );
    assert!((1.0e4..=6.0e4).contains(&pa), "atrial active pressure {pa}");
    assert_eq!(total_magnitude(&force(la, xa, tv, false)), 0.0);
    assert_eq!(total_magnitude(&force(lv, x, ta, false)), 0.0);
}

#[test]
fn parameters_are_checked_by_name() {
    let field = |e: HeartError| match e {
        HeartError::InvalidParameter { field, .. } | HeartError::Geometry { field, .. } => field,
        other => panic!("unexpected {other:?}"),
    };
    let bad = |f: &dyn Fn(&mut LeftHeartParams)| {
        let mut p = LeftHeartParams::default();
        f(&mut p);
        field(left_heart(&p).unwrap_err())
    };
    assert_eq!(bad(&|p| p.spacing = -1.0), "spacing");
    assert_eq!(bad(&|p| p.ventricle.layers = 2), "ventricle.layers");
    assert_eq!(
        bad(&|p| p.ventricle.half_length = 2.0),
        "ventricle.half_length"
    );
    assert!(
        bad(&|p| p.ventricle.helix_epicardium = -57.0)
            .starts_with("helix angle of ventricle layer 1")
    );
    assert_eq!(
        bad(&|p| p.pulmonary_veins.count = 3),
        "pulmonary_veins.count"
    );
    assert_eq!(
        bad(&|p| p.mitral_valve.ring_radius = 1.5),
        "mitral_valve.ring_radius + aortic_valve.ring_radius"
    );
    assert_eq!(
        bad(&|p| p.mitral_valve.papillary_depth = 6.5),
        "mitral_valve.papillary_depth"
    );
    assert_eq!(
        bad(&|p| p.pulmonary_veins.radius = 0.8),
        "pulmonary_veins.radius"
    );
    assert_eq!(
        bad(&|p| p.ventricle.muscle.active_shortening = 1.0),
        "ventricle.muscle.active_shortening"
    );
    let over = TimeFunction::Constant(1.5);
    assert_eq!(
        bad(&|p| p.atrium_activation = over),
        "atrium_activation (maximum)"
    );
    // Other layer counts and angles work, with the law still exact.
    let defaults = LeftHeartParams::default();
    let p = LeftHeartParams {
        spacing: 0.25,
        ventricle: VentricleParams {
            layers: 5,
            helix_endocardium: 70.0,
            helix_epicardium: -50.0,
            ..defaults.ventricle
        },
        ..defaults
    };
    let h = left_heart(&p).unwrap();
    let angles: Vec<f64> = h
        .ventricle
        .sheets
        .iter()
        .filter_map(|s| s.helix_angle)
        .collect();
    assert_eq!(angles, vec![70.0, 40.0, 10.0, -20.0, -50.0]);
}

#[test]
fn time_function_affine_is_exact() {
    let tfs = [
        TimeFunction::Constant(0.3),
        TimeFunction::Sinusoid {
            mean: 0.5,
            amplitude: 0.25,
            period: 0.8,
            phase: 0.3,
        },
        TimeFunction::Ramp {
            from: 0.0,
            to: 1.0,
            t0: 0.1,
            t1: 0.4,
        },
        LeftHeartParams::default().ventricle_activation,
    ];
    for tf in tfs {
        let g = tf.affine(1.0, -0.3);
        for i in 0..100 {
            let t = 0.013 * i as f64;
            assert!((g.eval(t) - (1.0 - 0.3 * tf.eval(t))).abs() < 1e-15);
        }
    }
}

#[cfg(feature = "serde")]
#[test]
fn parameters_round_trip_through_ron() {
    let p = LeftHeartParams::default();
    let text = ron::to_string(&p).unwrap();
    let back: LeftHeartParams = ron::from_str(&text).unwrap();
    assert_eq!(p, back);
    // The spacing and the centre are not serialized (a case gives them beside the rest).
    assert!(!text.contains("spacing") && !text.contains("center"));
    let typo = text.replacen("half_length", "half_lenght", 1);
    assert_ne!(typo, text);
    assert!(ron::from_str::<LeftHeartParams>(&typo).is_err());
}
