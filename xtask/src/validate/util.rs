//! Shared helpers of the validations: loading shipped cases, running them, fitting orders.

use anyhow::Context;
use ib::grid::{FaceVector, Grid, Location, multi_index};
use ib::run::case::{self, Case, Positive};
use ib::run::{Simulation, build};

/// Loads `cases/NAME.ron` from the workspace.
pub fn load_case(name: &str) -> anyhow::Result<Case> {
    let path = super::root().join("cases").join(format!("{name}.ron"));
    case::load(&path).with_context(|| format!("loading {}", path.display()))
}

/// A positive number for a case field.
pub fn positive(v: f64) -> Positive {
    Positive::new(v).expect("validation parameters are positive")
}

/// Builds the case and runs it to its end, calling `each` after every step.
pub fn run_to_end<const D: usize>(
    case: &Case,
    mut each: impl FnMut(&Simulation<D>),
) -> anyhow::Result<Simulation<D>> {
    let mut sim = build::<D>(case)?;
    for _ in 0..case.steps() {
        sim.step()
            .with_context(|| format!("{} at step {}", case.name, sim.step_index() + 1))?;
        each(&sim);
    }
    Ok(sim)
}

/// Discrete L2 norm `sqrt(sum_faces |u - u_exact|^2 h^D)` of a face vector field against an
/// exact field sampled at the face centres.
pub fn face_l2_error<const D: usize>(
    grid: &Grid<D>,
    u: &FaceVector<D>,
    exact: impl Fn([f64; D]) -> [f64; D],
) -> f64 {
    let mut sum = 0.0;
    for d in 0..D {
        let c = u.component(d);
        let shape = c.shape();
        for (k, v) in c.as_slice().iter().enumerate() {
            let x = grid.position(Location::Face(d), multi_index(shape, k));
            let e = v - exact(x)[d];
            sum += e * e;
        }
    }
    (sum * grid.cell_volume()).sqrt()
}

/// Least-squares slope of `log(err)` against `log(h)`: the observed order of convergence.
pub fn fitted_order(h: &[f64], err: &[f64]) -> f64 {
    let n = h.len() as f64;
    let xs: Vec<f64> = h.iter().map(|v| v.ln()).collect();
    let ys: Vec<f64> = err.iter().map(|v| v.ln()).collect();
    let mx = xs.iter().sum::<f64>() / n;
    let my = ys.iter().sum::<f64>() / n;
    let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
    sxy / sxx
}

/// Centroid of a set of points.
pub fn centroid<const D: usize>(x: &[[f64; D]]) -> [f64; D] {
    let mut c = [0.0; D];
    for p in x {
        for d in 0..D {
            c[d] += p[d];
        }
    }
    c.map(|v| v / x.len() as f64)
}

/// Distances of the points from `c`.
pub fn radii<const D: usize>(x: &[[f64; D]], c: [f64; D]) -> Vec<f64> {
    x.iter()
        .map(|p| (0..D).map(|d| (p[d] - c[d]).powi(2)).sum::<f64>().sqrt())
        .collect()
}

/// Scales a 2D case with one closed curve under tension by `factor`: cells, curve points and
/// link stiffness (kappa / ds) times `factor`, time step divided by it.
pub fn refine_curve_case(case: &mut Case, factor: f64) {
    use ib::run::case::{AtLeast3, ForceSpec, ShapeSpec};
    let scale = |n: usize| ((n as f64) * factor).round() as usize;
    case.grid.cells = case.grid.cells.iter().map(|&n| scale(n)).collect();
    case.time.dt = positive(case.time.dt.get() / factor);
    for s in &mut case.structures {
        match &mut s.shape {
            ShapeSpec::Ellipse { points, .. } | ShapeSpec::Circle { points, .. } => {
                *points =
                    AtLeast3::new(scale(points.get())).expect("refined curves keep >= 3 points");
            }
            _ => {}
        }
        for f in &mut s.forces {
            if let ForceSpec::Springs { stiffness, .. } = f {
                *stiffness = positive(stiffness.get() * factor);
            }
        }
    }
}

/// A 2D case with one closed curve under tension refined to `n^2` cells (points, stiffness
/// and time step with it, see [`refine_curve_case`]), without VTK output.
pub fn curve_case_at(base: &Case, n: usize) -> Case {
    let mut case = base.clone();
    refine_curve_case(&mut case, n as f64 / base.grid.cells[0] as f64);
    case.output.vtk = false;
    case
}

/// Half-widths `[(max x - min x) / 2, (max y - min y) / 2]` of a 2D point set.
pub fn half_widths(x: &[[f64; 2]]) -> [f64; 2] {
    std::array::from_fn(|d| {
        let (lo, hi) = x
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| {
                (l.min(p[d]), h.max(p[d]))
            });
        0.5 * (hi - lo)
    })
}

/// Mean pressure inside `r < R - 3h` minus mean pressure outside `r > R + 3h` of a circle of
/// centre `c` and radius `r` (the kernel smears the jump over about 4h).
pub fn circle_pressure_jump(
    grid: &Grid<2>,
    p: &ib::grid::CellField<2>,
    c: [f64; 2],
    r: f64,
) -> f64 {
    let h = grid.h();
    let (mut si, mut ni, mut so, mut no) = (0.0, 0usize, 0.0, 0usize);
    for (k, v) in p.as_slice().iter().enumerate() {
        let x = grid.position(Location::Cell, multi_index(p.shape(), k));
        let d = ((x[0] - c[0]).powi(2) + (x[1] - c[1]).powi(2)).sqrt();
        if d < r - 3.0 * h {
            si += v;
            ni += 1;
        } else if d > r + 3.0 * h {
            so += v;
            no += 1;
        }
    }
    si / ni as f64 - so / no as f64
}

/// Length of the polyline through `x` (2D).
pub fn polyline_length(x: &[[f64; 2]]) -> f64 {
    x.windows(2)
        .map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt())
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fitted_order_recovers_a_power_law() {
        let h = [0.1, 0.05, 0.025];
        let e: Vec<f64> = h.iter().map(|v: &f64| 3.0 * v.powf(1.7)).collect();
        assert!((fitted_order(&h, &e) - 1.7).abs() < 1e-12);
    }
}
