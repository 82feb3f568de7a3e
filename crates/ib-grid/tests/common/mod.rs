//! Shared test helpers: a seeded generator, random fields, smooth trigonometric fields and a
//! discrete curl that builds exactly divergence-free face fields.
#![allow(dead_code)]

use ib_grid::{CellField, FaceVector, Grid, linear_index, multi_index};
use rand::{RngExt, SeedableRng};
use std::f64::consts::PI;

/// The tests' seeded generator: portable, so a fixed seed gives the same data everywhere.
pub type Rng = rand::rngs::Xoshiro256PlusPlus;

/// The generator with the fixed `seed`.
pub fn seeded(seed: u64) -> Rng {
    Rng::seed_from_u64(seed)
}

/// `(D G p, L p)`: the divergence of the gradient and the cell Laplacian of `p`.
pub fn div_grad_and_laplacian<const D: usize>(
    g: &Grid<D>,
    p: &CellField<D>,
) -> (CellField<D>, CellField<D>) {
    let mut gp = FaceVector::zeros(g);
    let (mut dgp, mut lp) = (CellField::zeros(g), CellField::zeros(g));
    ib_grid::ops::gradient(g, p, &mut gp);
    ib_grid::ops::divergence(g, &gp, &mut dgp);
    ib_grid::ops::laplacian_cell(g, p, &mut lp);
    (dgp, lp)
}

/// Fills `x` with values uniform in `[-1, 1)`.
pub fn fill(rng: &mut Rng, x: &mut [f64]) {
    x.iter_mut().for_each(|v| *v = rng.random_range(-1.0..1.0));
}

pub fn random_cell<const D: usize>(g: &Grid<D>, rng: &mut Rng) -> CellField<D> {
    let mut c = CellField::zeros(g);
    fill(rng, c.as_mut_slice());
    c
}

pub fn random_vector<const D: usize>(g: &Grid<D>, rng: &mut Rng) -> FaceVector<D> {
    let mut u = FaceVector::zeros(g);
    u.components_mut()
        .iter_mut()
        .for_each(|c| fill(rng, c.as_mut_slice()));
    u
}

/// A periodic box `[0, 2 pi]^D` with `n` cells per axis (anisotropic counts allowed).
pub fn box_grid<const D: usize>(n: [usize; D]) -> Grid<D> {
    let h = 2.0 * PI / n[0] as f64;
    Grid::periodic(n, h, [0.0; D]).unwrap()
}

/// `u = curl A` with `A_c` on the edges (lower corner along the two axes other than `c`),
/// random; in 2D only `A_2 = psi` on the nodes. `D u = 0` exactly up to round-off. Along a
/// bounded axis the edges on the two boundaries get `A = 0`, so the normal velocity vanishes on
/// every bounded side.
pub fn discrete_curl_field<const D: usize>(g: &Grid<D>, rng: &mut Rng) -> FaceVector<D> {
    curl_of_edges(g, |_, _| rng.random_range(-1.0..1.0))
}

/// `u = curl A` as [`discrete_curl_field`], with `A_c = potential(c, x)` sampled at the edge
/// positions `x` (in 2D only `c = 2` is asked for).
pub fn smooth_curl_field<const D: usize>(
    g: &Grid<D>,
    potential: impl Fn(usize, [f64; D]) -> f64,
) -> FaceVector<D> {
    let (h, o) = (g.h(), g.origin());
    curl_of_edges(g, |c, i| {
        let x = std::array::from_fn(|d| o[d] + (i[d] as f64 + if d == c { 0.5 } else { 0.0 }) * h);
        potential(c, x)
    })
}

/// `u = curl A` with `A_c[i] = edge(c, i)` (set to 0 on the edges of bounded sides).
fn curl_of_edges<const D: usize>(
    g: &Grid<D>,
    mut edge: impl FnMut(usize, [usize; D]) -> f64,
) -> FaceVector<D> {
    let n = g.n();
    let h = g.h();
    let comps = if D == 2 { vec![2] } else { vec![0, 1, 2] };
    let bounded = |d: usize| !g.boundary(d).is_periodic();
    // Edges parallel to c: cell-like along c, node-like (n + 1 on a bounded axis) elsewhere.
    let shape = |c: usize| -> [usize; D] {
        std::array::from_fn(|d| n[d] + (d != c && bounded(d)) as usize)
    };
    let mut a: Vec<Vec<f64>> = vec![Vec::new(); 3];
    for &c in &comps {
        let s = shape(c);
        a[c] = (0..s.iter().product())
            .map(|k| edge(c, multi_index(s, k)))
            .collect();
        for (k, v) in a[c].iter_mut().enumerate() {
            let i = multi_index(s, k);
            if (0..D).any(|d| d != c && bounded(d) && (i[d] == 0 || i[d] == n[d])) {
                *v = 0.0;
            }
        }
    }
    let at = |c: usize, idx: [usize; D], shift_axis: usize| -> f64 {
        if c >= 3 || (D == 2 && c != 2) {
            return 0.0;
        }
        let s = shape(c);
        let mut j = idx;
        if shift_axis < D {
            j[shift_axis] = (j[shift_axis] + 1) % s[shift_axis];
        }
        a[c][linear_index(s, j)]
    };
    let mut u = FaceVector::zeros(g);
    for d in 0..D {
        let (p, q) = ((d + 1) % 3, (d + 2) % 3);
        let f = u.component_mut(d);
        let fs = f.shape();
        for (k, v) in f.as_mut_slice().iter_mut().enumerate() {
            let i = multi_index(fs, k);
            // u_d = d_p A_q - d_q A_p
            let dp_aq = if p < D {
                at(q, i, p) - at(q, i, D)
            } else {
                0.0
            };
            let dq_ap = if q < D {
                at(p, i, q) - at(p, i, D)
            } else {
                0.0
            };
            *v = (dp_aq - dq_ap) / h;
        }
    }
    u
}

/// A smooth periodic vector field on `[0, 2 pi]^D`: `u_d = sum_m A[d][m] sin(k_m . x + phi[d][m])`,
/// with exact derivatives.
pub struct Trig<const D: usize> {
    k: Vec<[f64; D]>,
    amp: Vec<[f64; D]>,
    phase: Vec<[f64; D]>,
}

impl<const D: usize> Trig<D> {
    pub fn new() -> Self {
        let k: Vec<[f64; D]> = vec![
            std::array::from_fn(|d| [1.0, 2.0, -1.0][d]),
            std::array::from_fn(|d| [0.0, 1.0, 1.0][d]),
            std::array::from_fn(|d| [2.0, -1.0, 0.0][d]),
        ];
        let amp = vec![
            std::array::from_fn(|d| [0.8, -0.5, 0.3][d]),
            std::array::from_fn(|d| [0.4, 0.7, -0.6][d]),
            std::array::from_fn(|d| [-0.3, 0.2, 0.5][d]),
        ];
        let phase = vec![
            std::array::from_fn(|d| [0.1, 1.3, 2.1][d]),
            std::array::from_fn(|d| [0.7, -0.4, 0.9][d]),
            std::array::from_fn(|d| [2.5, 0.2, -1.1][d]),
        ];
        Self { k, amp, phase }
    }

    fn arg(&self, m: usize, d: usize, x: [f64; D]) -> f64 {
        (0..D).map(|j| self.k[m][j] * x[j]).sum::<f64>() + self.phase[m][d]
    }

    pub fn value(&self, x: [f64; D]) -> [f64; D] {
        std::array::from_fn(|d| self.value_d(d, x))
    }

    /// Component `d` of the field.
    pub fn value_d(&self, d: usize, x: [f64; D]) -> f64 {
        (0..self.k.len())
            .map(|m| self.amp[m][d] * self.arg(m, d, x).sin())
            .sum()
    }

    /// `grad_d(d, x)[j] = d u_d / d x_j`.
    pub fn grad_d(&self, d: usize, x: [f64; D]) -> [f64; D] {
        let mut g = [0.0; D];
        for m in 0..self.k.len() {
            let c = self.amp[m][d] * self.arg(m, d, x).cos();
            for j in 0..D {
                g[j] += c * self.k[m][j];
            }
        }
        g
    }

    /// `grad[d][j] = d u_d / d x_j`.
    pub fn grad(&self, x: [f64; D]) -> [[f64; D]; D] {
        std::array::from_fn(|d| self.grad_d(d, x))
    }

    /// Component `d` of the Laplacian.
    pub fn laplacian_d(&self, d: usize, x: [f64; D]) -> f64 {
        (0..self.k.len())
            .map(|m| {
                let k2: f64 = self.k[m].iter().map(|v| v * v).sum();
                -self.amp[m][d] * k2 * self.arg(m, d, x).sin()
            })
            .sum()
    }

    pub fn divergence(&self, x: [f64; D]) -> f64 {
        (0..D).map(|d| self.grad_d(d, x)[d]).sum()
    }

    /// Component `d` of `(u . grad) u`.
    pub fn advective_d(&self, d: usize, x: [f64; D]) -> f64 {
        let (u, g) = (self.value(x), self.grad_d(d, x));
        (0..D).map(|j| u[j] * g[j]).sum()
    }

    /// Component `d` of `div(u u)`.
    pub fn conservative_d(&self, d: usize, x: [f64; D]) -> f64 {
        self.advective_d(d, x) + self.value_d(d, x) * self.divergence(x)
    }

    /// Component `c` of `curl u`, in the order of `ib_grid::ops::vorticity`.
    pub fn curl_c(&self, c: usize, x: [f64; D]) -> f64 {
        let (a, b) = if D == 2 {
            (0, 1)
        } else {
            ((c + 1) % 3, (c + 2) % 3)
        };
        self.grad_d(b, x)[a] - self.grad_d(a, x)[b]
    }
}

/// Observed orders between consecutive errors on grids refined by 2.
pub fn orders(errors: &[f64]) -> Vec<f64> {
    errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}

/// `-<u, N(u)> / (|u|^2 max|u|)`: the energy change rate of advection, scaled.
pub fn energy_rate<const D: usize>(
    g: &Grid<D>,
    u: &FaceVector<D>,
    form: ib_grid::ops::AdvectionForm,
) -> f64 {
    use ib_grid::ops::{advection, inner_product};
    let mut nu = FaceVector::zeros(g);
    advection(g, u, form, &mut nu);
    -inner_product(g, u, &nu) / (inner_product(g, u, u) * u.max_abs())
}
