//! The structures of the stability map, as case variants on an `N x N` periodic grid with
//! their stiffness times a multiplier; the number of points per cell stays that of the
//! shipped case.

use crate::validate::util::{load_case, positive, refine_curve_case};
use ib::run::case::{Case, ForceSpec, ShapeSpec};

/// A structure of the map: its name and how its case is made.
pub struct Family {
    /// Name (CSV column `structure`, metric prefix).
    pub name: &'static str,
    /// What it is, for the table and the docs.
    pub about: &'static str,
    /// The case on `cells x cells` with every stiffness times `multiplier`.
    pub make: fn(cells: usize, multiplier: f64) -> anyhow::Result<Case>,
    /// Allowed distance of the fitted exponent `d log dt_stable / d log K` from the
    /// estimate's `-1/2`.
    pub exponent_band: f64,
}

/// The structures of the map.
pub const FAMILIES: [Family; 3] = [
    Family {
        name: "membrane",
        about: "membrane_2d: ellipse relaxing in a unit periodic box, zero-rest-length springs",
        make: membrane,
        // At high stiffness its limit is the CFL number of the fast relaxation, whose speed
        // grows faster than sqrt(K) (relatively less viscous): measured -0.55 to -0.58.
        exponent_band: 0.1,
    },
    Family {
        name: "membrane_5pct",
        about: "membrane_2d deformed by 5% only (semi-axes R / 1.05, 1.05 R): a slow flow, so \
                the limit is the elastic one, not the CFL number of the relaxation",
        make: membrane_5pct,
        exponent_band: 0.05,
    },
    Family {
        name: "filament",
        about: "massless flag_uniform_flow filament (stretching + bending, tethered end) in a \
                uniform stream, periodic box",
        make: filament,
        exponent_band: 0.05,
    },
];

/// `cases/membrane_2d.ron` on `cells^2` (points and link stiffness kappa / ds scaled with the
/// grid, so ~3 points per cell and the same kappa), kappa times `multiplier`.
pub fn membrane(cells: usize, multiplier: f64) -> anyhow::Result<Case> {
    let mut case = load_case("membrane_2d")?;
    let base = case.grid.cells[0];
    refine_curve_case(&mut case, cells as f64 / base as f64);
    anyhow::ensure!(
        case.grid.cells[0] == cells,
        "membrane_2d: {cells} cells is not a refinement of its {base}"
    );
    scale_forces(&mut case, multiplier, 1.0);
    case.output.vtk = false;
    Ok(case)
}

/// [`membrane`] started as the ellipse of semi-axes `R / 1.05` and `1.05 R` (the same area
/// as the circle of radius `R` it relaxes to).
pub fn membrane_5pct(cells: usize, multiplier: f64) -> anyhow::Result<Case> {
    let mut case = membrane(cells, multiplier)?;
    let ShapeSpec::Ellipse { semi_axes, .. } = &mut case.structures[0].shape else {
        anyhow::bail!("membrane_2d must be an Ellipse");
    };
    let r = (semi_axes[0] * semi_axes[1]).sqrt();
    *semi_axes = vec![r / 1.05, r * 1.05];
    Ok(case)
}

/// The filament of `cases/flag_uniform_flow.ron` (length 1 in an 8 x 8 box, Re = 200) on
/// `cells^2`, without its mass and with every axis periodic: the stream starts uniform at
/// U = 1 and the tethered filament bends and stretches in it. Points keep `ds = h / 2`; the
/// link stiffness (tension / ds) and the beam stiffness (EI / ds^3) follow `ds`; every
/// stiffness (links, beams, tether) times `multiplier`.
pub fn filament(cells: usize, multiplier: f64) -> anyhow::Result<Case> {
    let mut case = load_case("flag_uniform_flow")?;
    let base = case.grid.cells[0];
    let factor = cells as f64 / base as f64;
    case.grid.cells = vec![cells; 2];
    case.grid.boundary.clear();
    case.inflow.clear();
    case.output.vtk = false;
    let s = case
        .structures
        .first_mut()
        .ok_or_else(|| anyhow::anyhow!("flag_uniform_flow has a structure"))?;
    s.mass = None;
    let ShapeSpec::Segment { points, .. } = &mut s.shape else {
        anyhow::bail!("the flag must be a Segment");
    };
    let links = (*points - 1) as f64 * factor;
    anyhow::ensure!(
        links.fract() == 0.0 && links >= 2.0,
        "flag_uniform_flow: {cells} cells gives {links} links"
    );
    *points = links as usize + 1;
    scale_forces(&mut case, multiplier, factor);
    Ok(case)
}

/// Multiplies every stiffness by `multiplier`, links by `refine` (`1 / ds`) and beams by
/// `refine^3` (`1 / ds^3`) besides; tethers are point anchors and keep theirs.
fn scale_forces(case: &mut Case, multiplier: f64, refine: f64) {
    for s in &mut case.structures {
        for f in &mut s.forces {
            let (k, by) = match f {
                ForceSpec::Springs { stiffness, .. } => (stiffness, refine),
                ForceSpec::Beams { stiffness, .. } => (stiffness, refine.powi(3)),
                ForceSpec::Tethers { stiffness, .. } => (stiffness, 1.0),
            };
            *k = positive(k.get() * multiplier * by);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variants_keep_points_per_cell_and_scale_stiffness() {
        let m = membrane(32, 10.0).unwrap();
        let ShapeSpec::Ellipse { points, .. } = &m.structures[0].shape else {
            panic!("ellipse")
        };
        assert_eq!((m.grid.cells[0], points.get()), (32, 152));
        let ForceSpec::Springs { stiffness, .. } = &m.structures[0].forces[0] else {
            panic!("springs")
        };
        assert!((stiffness.get() - 3870.6482159948945 / 4.0).abs() < 1e-9);
        let f = filament(64, 1.0).unwrap();
        let ShapeSpec::Segment { points, .. } = &f.structures[0].shape else {
            panic!("segment")
        };
        assert_eq!(*points, 17);
        assert!(f.grid.boundary.is_empty() && f.inflow.is_empty());
        let k: Vec<f64> = f.structures[0]
            .forces
            .iter()
            .map(|f| match f {
                ForceSpec::Springs { stiffness, .. }
                | ForceSpec::Beams { stiffness, .. }
                | ForceSpec::Tethers { stiffness, .. } => stiffness.get(),
            })
            .collect();
        assert!((k[0] - 8000.0).abs() < 1e-9 && (k[1] - 6.144).abs() < 1e-12);
        assert_eq!(k[2], 1000.0);
        assert!(filament(30, 1.0).is_err());
    }
}
