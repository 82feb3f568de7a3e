//! The checks of [`LeftHeartParams`]: every parameter on its own (ranges, signs); the fit of
//! the parts together is checked when the geometry is laid out.

use super::params::{HeartError, LeftHeartParams, MIN_HELIX, MuscleParams, layer_helix};
use crate::{SpringLaw, TimeFunction};

/// `Err(InvalidParameter)` unless `ok`.
pub(crate) fn require(ok: bool, field: &str, value: f64, allowed: &str) -> Result<(), HeartError> {
    if ok {
        Ok(())
    } else {
        Err(HeartError::InvalidParameter {
            field: field.into(),
            value,
            allowed: allowed.into(),
        })
    }
}

fn positive(field: &str, v: f64) -> Result<(), HeartError> {
    require(v.is_finite() && v > 0.0, field, v, "a finite number > 0")
}

fn non_negative(field: &str, v: f64) -> Result<(), HeartError> {
    require(v.is_finite() && v >= 0.0, field, v, "a finite number >= 0")
}

fn within(field: &str, v: f64, lo: f64, hi: f64) -> Result<(), HeartError> {
    require(
        v.is_finite() && v >= lo && v <= hi,
        field,
        v,
        &format!("a number in [{lo}, {hi}]"),
    )
}

fn muscle(prefix: &str, m: &MuscleParams) -> Result<(), HeartError> {
    positive(&format!("{prefix}.fiber_stiffness"), m.fiber_stiffness)?;
    positive(&format!("{prefix}.cross_stiffness"), m.cross_stiffness)?;
    positive(&format!("{prefix}.radial_modulus"), m.radial_modulus)?;
    let f = m.active_stiffness_factor;
    require(
        f.is_finite() && f >= 1.0,
        &format!("{prefix}.active_stiffness_factor"),
        f,
        "a finite number >= 1",
    )?;
    let e = m.active_shortening;
    require(
        e.is_finite() && (0.0..1.0).contains(&e),
        &format!("{prefix}.active_shortening"),
        e,
        "a number in [0, 1)",
    )
}

fn activation(field: &str, tf: &TimeFunction) -> Result<(), HeartError> {
    tf.validate()?;
    let [lo, hi] = tf.range();
    require(
        lo >= 0.0,
        &format!("{field} (minimum)"),
        lo,
        "an activation level >= 0",
    )?;
    require(
        hi <= 1.0,
        &format!("{field} (maximum)"),
        hi,
        "an activation level <= 1",
    )
}

impl LeftHeartParams {
    /// Checks every parameter on its own (ranges, signs); the fit of the parts together is
    /// checked when the geometry is laid out.
    pub fn validate(&self) -> Result<(), HeartError> {
        positive("spacing", self.spacing)?;
        for (d, &c) in self.center.iter().enumerate() {
            require(c.is_finite(), &format!("center[{d}]"), c, "a finite number")?;
        }
        let v = &self.ventricle;
        positive("ventricle.radius", v.radius)?;
        require(
            v.half_length.is_finite() && v.half_length > v.radius,
            "ventricle.half_length",
            v.half_length,
            &format!("a prolate spheroid: half_length > radius = {}", v.radius),
        )?;
        require(
            v.base_fraction > -0.5 && v.base_fraction < 0.8,
            "ventricle.base_fraction",
            v.base_fraction,
            "a number in (-0.5, 0.8)",
        )?;
        require(
            v.wall_thickness.is_finite() && v.wall_thickness > 0.0 && v.wall_thickness < v.radius,
            "ventricle.wall_thickness",
            v.wall_thickness,
            &format!("a number in (0, radius = {})", v.radius),
        )?;
        require(
            v.layers >= 3 && v.layers <= 16,
            "ventricle.layers",
            v.layers as f64,
            "an integer in [3, 16]",
        )?;
        within(
            "ventricle.helix_endocardium",
            v.helix_endocardium,
            -80.0,
            80.0,
        )?;
        within(
            "ventricle.helix_epicardium",
            v.helix_epicardium,
            -80.0,
            80.0,
        )?;
        for j in 0..v.layers {
            let alpha = layer_helix(v, j);
            require(
                alpha == 0.0 || alpha.abs() >= MIN_HELIX,
                &format!(
                    "helix angle of ventricle layer {j} (from helix_endocardium, helix_epicardium, layers)"
                ),
                alpha,
                &format!(
                    "0 or |angle| >= {MIN_HELIX} degrees (rows are 1/sin|angle| times denser); \
                     change the number of layers or the end angles"
                ),
            )?;
        }
        within("ventricle.apex_cap_fraction", v.apex_cap_fraction, 0.2, 0.7)?;
        positive("ventricle.ring_margin", v.ring_margin)?;
        muscle("ventricle.muscle", &v.muscle)?;
        positive("ventricle.base_stiffness", v.base_stiffness)?;
        positive("ventricle.annulus_stiffness", v.annulus_stiffness)?;
        non_negative("ventricle.support_stiffness", v.support_stiffness)?;

        let a = &self.atrium;
        positive("atrium.radius", a.radius)?;
        positive("atrium.neck_height", a.neck_height)?;
        positive("atrium.wall_thickness", a.wall_thickness)?;
        positive("atrium.aorta_clearance", a.aorta_clearance)?;
        let r_m = self.mitral_valve.ring_radius;
        require(
            a.neck_top_radius > r_m && a.neck_top_radius < a.radius,
            "atrium.neck_top_radius",
            a.neck_top_radius,
            &format!(
                "a radius in (mitral ring radius = {r_m}, atrium.radius = {})",
                a.radius
            ),
        )?;
        require(
            a.roof_radius > 0.0 && a.roof_radius < a.radius,
            "atrium.roof_radius",
            a.roof_radius,
            &format!("a radius in (0, atrium.radius = {})", a.radius),
        )?;
        muscle("atrium.muscle", &a.muscle)?;
        positive("atrium.roof_stiffness", a.roof_stiffness)?;

        let m = &self.mitral_valve;
        positive("mitral_valve.ring_radius", m.ring_radius)?;
        within("mitral_valve.anterior_span", m.anterior_span, 60.0, 180.0)?;
        positive("mitral_valve.anterior_length", m.anterior_length)?;
        positive("mitral_valve.posterior_length", m.posterior_length)?;
        let shorter = m.anterior_length.min(m.posterior_length);
        require(
            m.commissure_length > 0.0 && m.commissure_length <= shorter,
            "mitral_valve.commissure_length",
            m.commissure_length,
            &format!("a length in (0, shorter leaflet = {shorter}]"),
        )?;
        within(
            "mitral_valve.free_edge_fraction",
            m.free_edge_fraction,
            0.5,
            1.0,
        )?;
        within("mitral_valve.skirt", m.skirt, 0.0, 0.8)?;
        require(
            m.coaptation_arc == 0.0
                || (m.coaptation_arc >= 1.1 && m.coaptation_arc <= std::f64::consts::FRAC_PI_2),
            "mitral_valve.coaptation_arc",
            m.coaptation_arc,
            "0 (built open) or a ratio in [1.1, pi/2] (built closed)",
        )?;
        if m.coaptation_arc > 0.0 {
            // The arc meets the ring at `(180 - span / 2) - theta` degrees; at 0 the posterior
            // leaflet would have no width.
            let theta = super::mitral::arc_half_angle(m.coaptation_arc).to_degrees();
            let meet = 180.0 - 0.5 * m.anterior_span - theta;
            require(
                meet >= 10.0,
                "mitral_valve.coaptation_arc",
                m.coaptation_arc,
                &format!(
                    "a ratio whose arc meets the ring at >= 10 degrees (it meets it at {meet:.1} \
                     with anterior_span = {}; shorten the arc or the anterior span)",
                    m.anterior_span
                ),
            )?;
        }
        within("mitral_valve.chordae_slack", m.chordae_slack, 0.0, 0.5)?;
        require(
            m.chordae_slack == 0.0 || (m.coaptation_arc > 0.0 && m.fiber_law == SpringLaw::Cable),
            "mitral_valve.chordae_slack",
            m.chordae_slack,
            "0 unless the valve is built closed (coaptation_arc > 0) with fiber_law Cable",
        )?;
        within("mitral_valve.commissure_gap", m.commissure_gap, 0.0, 4.0)?;
        let longer = m.anterior_length.max(m.posterior_length);
        require(
            m.papillary_depth.is_finite() && m.papillary_depth > longer,
            "mitral_valve.papillary_depth",
            m.papillary_depth,
            &format!("a depth > the longer leaflet = {longer}"),
        )?;
        within(
            "mitral_valve.papillary_offset",
            m.papillary_offset,
            0.0,
            1.5,
        )?;
        positive("mitral_valve.fiber_stiffness", m.fiber_stiffness)?;
        positive("mitral_valve.cross_stiffness", m.cross_stiffness)?;
        positive("mitral_valve.chordae_stiffness", m.chordae_stiffness)?;
        require(
            m.coaptation_depth > 0.0 && m.coaptation_depth <= m.commissure_length,
            "mitral_valve.coaptation_depth",
            m.coaptation_depth,
            &format!(
                "a depth in (0, commissure_length = {}]",
                m.commissure_length
            ),
        )?;
        within("mitral_valve.belly_chordae", m.belly_chordae, 0.0, 0.9)?;
        positive("mitral_valve.papillary_stiffness", m.papillary_stiffness)?;

        let av = &self.aortic_valve;
        positive("aortic_valve.ring_radius", av.ring_radius)?;
        within("aortic_valve.belly_depth", av.belly_depth, 0.0, 1.0)?;
        require(
            av.coaptation_gap > 0.0 && av.coaptation_gap <= 4.0,
            "aortic_valve.coaptation_gap",
            av.coaptation_gap,
            "a number in (0, 4]",
        )?;
        require(
            av.open_radius == 0.0 || (av.open_radius > 0.0 && av.open_radius <= 0.9),
            "aortic_valve.open_radius",
            av.open_radius,
            "0 (built closed) or a number in (0, 0.9]",
        )?;
        require(
            av.cusp_height > 0.0 && av.cusp_height <= 3.0,
            "aortic_valve.cusp_height",
            av.cusp_height,
            "a number in (0, 3]",
        )?;
        require(
            (0.0..=1.0).contains(&av.free_edge_slack),
            "aortic_valve.free_edge_slack",
            av.free_edge_slack,
            "a number in [0, 1]",
        )?;
        require(
            av.coaptation_drop == 0.0
                || (av.coaptation_drop > 0.0 && av.coaptation_drop < av.cusp_height),
            "aortic_valve.coaptation_drop",
            av.coaptation_drop,
            "0 (unused) or a number in (0, cusp_height)",
        )?;
        require(
            av.coaptation_drop == 0.0 || av.open_radius == 0.0,
            "aortic_valve.coaptation_drop",
            av.coaptation_drop,
            "0 when the cusps are built open (open_radius > 0)",
        )?;
        within(
            "aortic_valve.commissure_angle",
            av.commissure_angle,
            -180.0,
            180.0,
        )?;
        positive("aortic_valve.fiber_stiffness", av.fiber_stiffness)?;
        positive("aortic_valve.cross_stiffness", av.cross_stiffness)?;

        positive("aorta.length", self.aorta.length)?;
        positive("aorta.fiber_stiffness", self.aorta.fiber_stiffness)?;
        positive("aorta.cross_stiffness", self.aorta.cross_stiffness)?;
        non_negative("aorta.anchor_stiffness", self.aorta.anchor_stiffness)?;
        within("aorta.sinus_bulge", self.aorta.sinus_bulge, 0.0, 1.0)?;

        let pv = &self.pulmonary_veins;
        require(
            pv.count == 2 || pv.count == 4,
            "pulmonary_veins.count",
            pv.count as f64,
            "2 or 4",
        )?;
        positive("pulmonary_veins.radius", pv.radius)?;
        positive("pulmonary_veins.length", pv.length)?;
        positive("pulmonary_veins.fiber_stiffness", pv.fiber_stiffness)?;
        positive("pulmonary_veins.cross_stiffness", pv.cross_stiffness)?;
        non_negative("pulmonary_veins.anchor_stiffness", pv.anchor_stiffness)?;
        if let Some(d) = pv.source_depth {
            require(
                d.is_finite() && d > 0.0 && d < pv.length,
                "pulmonary_veins.source_depth",
                d,
                &format!(
                    "a depth in cm below the cap inside the vein, in (0, pulmonary_veins.length = {})",
                    pv.length
                ),
            )?;
        }

        activation("ventricle_activation", &self.ventricle_activation)?;
        activation("atrium_activation", &self.atrium_activation)?;

        // The spacing must resolve the smallest features.
        let smallest = [
            ("pulmonary_veins.radius", pv.radius),
            ("aortic_valve.ring_radius", av.ring_radius),
            ("mitral_valve.commissure_length", m.commissure_length),
            ("ventricle.ring_margin", v.ring_margin),
            ("atrium.neck_height", a.neck_height),
        ];
        for (field, size) in smallest {
            // Radii: at least ~13 points around; the ring margin: room for the base plate's
            // boundary edges (a third of a spacing); lengths: at least one spacing.
            let limit = match field {
                "ventricle.ring_margin" => 0.35,
                f if f.ends_with("radius") => 2.0,
                _ => 1.0,
            };
            require(
                self.spacing * limit <= size,
                "spacing",
                self.spacing,
                &format!("a spacing <= {field} / {limit} = {}", size / limit),
            )?;
        }
        Ok(())
    }
}
