//! Geometric multigrid: control solutions against faer's sparse LU, symmetry of the operator
//! and of the V-cycle, h-independent V-cycle convergence and PCG iteration counts for density
//! ratios up to 1000, manufactured solutions for node-centred components.

use faer::Mat;
use faer::prelude::Solve;
use faer::sparse::{SparseColMat, Triplet};
use ib_ns::multigrid::{
    AxisBc, AxisSpec, Centering, Coarsening, Coefficient, Coefficients, Multigrid, MultigridParams,
    SideBc, SolveParams, solve_bicgstab, solve_cg,
};

/// SplitMix64: reproducible uniform numbers in [0, 1).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn vec(&mut self, n: usize) -> Vec<f64> {
        (0..n).map(|_| self.next() - 0.5).collect()
    }
}

use Centering::{Cell, Node};
use SideBc::{Dirichlet as Dir, DirichletQuadratic as Quad, Neumann as Neu};

fn bounded(cells: usize, c: Centering, lower: SideBc, upper: SideBc) -> AxisSpec {
    AxisSpec {
        cells,
        centering: c,
        bc: AxisBc::Bounded { lower, upper },
    }
}
fn periodic(cells: usize, c: Centering) -> AxisSpec {
    AxisSpec {
        cells,
        centering: c,
        bc: AxisBc::Periodic,
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

/// Coordinates (in units of the domain length along each axis) of slot `idx`.
fn position<const D: usize>(
    axes: &[AxisSpec; D],
    idx: [usize; D],
    edge_axis: Option<usize>,
) -> [f64; D] {
    std::array::from_fn(|d| {
        let s = &axes[d];
        let n = s.cells as f64;
        let i = idx[d] as f64;
        // Cell unknowns at (i + 1/2) h, node unknowns at i h; an edge along a cell axis sits
        // on a face (i h), along a node axis at a cell centre ((i + 1/2) h).
        let at_centre = match (s.centering, edge_axis == Some(d)) {
            (Cell, false) | (Node, true) => true,
            (Cell, true) | (Node, false) => false,
        };
        (if at_centre { i + 0.5 } else { i }) / n
    })
}

fn unravel<const D: usize>(shape: [usize; D], mut p: usize) -> [usize; D] {
    let mut idx = [0; D];
    for d in (0..D).rev() {
        idx[d] = p % shape[d];
        p /= shape[d];
    }
    idx
}

/// `beta[b]` = 1 outside a ball of radius 0.2 around the centre, 1/ratio inside (sampled at
/// the edge positions).
fn ball_beta<const D: usize>(
    axes: &[AxisSpec; D],
    shape: [usize; D],
    b: usize,
    ratio: f64,
) -> Vec<f64> {
    let n: usize = shape.iter().product();
    (0..n)
        .map(|p| {
            let x = position(axes, unravel(shape, p), Some(b));
            let r2: f64 = x.iter().map(|c| (c - 0.5) * (c - 0.5)).sum();
            if r2 < 0.04 { 1.0 / ratio } else { 1.0 }
        })
        .collect()
}

struct Problem<const D: usize> {
    axes: [AxisSpec; D],
    diag: Vec<f64>,
    beta: [Vec<f64>; D],
}

impl<const D: usize> Problem<D> {
    fn random(axes: [AxisSpec; D], diag_scale: f64, seed: u64) -> Self {
        let mut rng = Rng(seed);
        let shape: [usize; D] = std::array::from_fn(|d| axes[d].extent());
        let n: usize = shape.iter().product();
        let diag = (0..n).map(|_| diag_scale * (0.5 + rng.next())).collect();
        let beta = std::array::from_fn(|b| {
            let mut s = shape;
            s[b] = axes[b].edges();
            ball_beta(&axes, s, b, 1000.0)
                .into_iter()
                .map(|v| v * (0.8 + 0.4 * rng.next()))
                .collect()
        });
        Self { axes, diag, beta }
    }
    fn build(&self, h: f64) -> Multigrid<D> {
        self.build_with(h, Coarsening::Rediscretize)
    }
    fn build_with(&self, h: f64, coarsening: Coarsening) -> Multigrid<D> {
        let c = Coefficients {
            diag: Coefficient::Field(&self.diag),
            beta: std::array::from_fn(|b| Coefficient::Field(&self.beta[b])),
        };
        let params = MultigridParams {
            coarsening,
            ..MultigridParams::default()
        };
        let mg = Multigrid::new(self.axes, h, &c, &params).unwrap();
        let galerkin = coarsening == Coarsening::Galerkin;
        if mg.levels() > 1 {
            assert_eq!(mg.is_galerkin(), galerkin);
        }
        mg
    }
}

/// The sparse matrix with identity rows on inactive slots, bordered by the constant vector
/// when singular.
fn control_matrix<const D: usize>(mg: &Multigrid<D>) -> SparseColMat<usize, f64> {
    let a = mg.to_sparse();
    let n = mg.len();
    let mut t: Vec<Triplet<usize, usize, f64>> = a
        .triplet_iter()
        .map(|e| Triplet::new(e.row, e.col, *e.val))
        .collect();
    for p in 0..n {
        if !mg.is_unknown(p) {
            t.push(Triplet::new(p, p, 1.0));
        }
    }
    let m = if mg.is_singular() {
        for p in 0..n {
            t.push(Triplet::new(p, n, 1.0));
            t.push(Triplet::new(n, p, 1.0));
        }
        n + 1
    } else {
        n
    };
    SparseColMat::try_new_from_triplets(m, m, &t).unwrap()
}

fn zero_inactive<const D: usize>(mg: &Multigrid<D>, v: &mut [f64]) {
    for (p, x) in v.iter_mut().enumerate() {
        if !mg.is_unknown(p) {
            *x = 0.0;
        }
    }
}

fn control_case<const D: usize>(name: &str, axes: [AxisSpec; D], diag_scale: f64) {
    for c in [Coarsening::Rediscretize, Coarsening::Galerkin] {
        control_case_with(&format!("{name} ({c:?})"), axes, diag_scale, c);
    }
}

fn control_case_with<const D: usize>(
    name: &str,
    axes: [AxisSpec; D],
    diag_scale: f64,
    coarsening: Coarsening,
) {
    let prob = Problem::random(axes, diag_scale, 7);
    let h = 1.0 / axes[0].cells as f64;
    let mg = prob.build_with(h, coarsening);
    let n = mg.len();
    let mut rng = Rng(11);

    // apply == sparse product.
    let mut x = rng.vec(n);
    let mut y = vec![0.0; n];
    mg.apply(&x, &mut y);
    let ad = mg.to_sparse().to_dense();
    let xm = Mat::from_fn(n, 1, |i, _| x[i]);
    let ym = &ad * &xm;
    let scale = y.iter().map(|v| v.abs()).fold(0.0, f64::max);
    for i in 0..n {
        assert!(
            (y[i] - ym[(i, 0)]).abs() <= 1e-14 * scale,
            "{name}: apply differs from to_sparse at {i}"
        );
    }

    // Solve against sparse LU.
    let mut b = rng.vec(n);
    zero_inactive(&mg, &mut b);
    if mg.is_singular() {
        let m = b.iter().sum::<f64>() / n as f64;
        b.iter_mut().for_each(|v| *v -= m);
    }
    let lu = control_matrix(&mg).sp_lu().unwrap();
    let mut rhs = Mat::zeros(if mg.is_singular() { n + 1 } else { n }, 1);
    for i in 0..n {
        rhs[(i, 0)] = b[i];
    }
    let xs = lu.solve(&rhs);
    let params = SolveParams {
        rel_tolerance: 1e-13,
        max_iterations: 200,
    };
    x.iter_mut().for_each(|v| *v = 0.0);
    let info = if mg.is_symmetric() {
        solve_cg(&mg, &b, &mut x, &params).unwrap()
    } else {
        solve_bicgstab(&mg, &b, &mut x, &params).unwrap()
    };
    let err: f64 = (0..n)
        .map(|i| (x[i] - xs[(i, 0)]).powi(2))
        .sum::<f64>()
        .sqrt();
    let xn: f64 = (0..n).map(|i| xs[(i, 0)].powi(2)).sum::<f64>().sqrt();
    println!(
        "{name}: levels {:?}, {} iterations, |x - x_lu| / |x_lu| = {:.2e}",
        mg.level_shapes(),
        info.iterations,
        err / xn
    );
    assert!(err <= 1e-9 * xn, "{name}: relative error {:e}", err / xn);
}

#[test]
fn matches_sparse_lu_2d() {
    control_case(
        "2D cell N/D x periodic",
        [bounded(16, Cell, Neu, Dir), periodic(12, Cell)],
        1.0,
    );
    control_case(
        "2D node D/D x cell N/N",
        [bounded(16, Node, Dir, Dir), bounded(12, Cell, Neu, Neu)],
        1.0,
    );
    control_case(
        "2D cell quad x node periodic",
        [bounded(16, Cell, Quad, Quad), periodic(12, Node)],
        1.0,
    );
    control_case(
        "2D node N/D x cell D/N",
        [bounded(16, Node, Neu, Dir), bounded(12, Cell, Dir, Neu)],
        1.0,
    );
    control_case(
        "2D singular cell N/N x periodic",
        [bounded(16, Cell, Neu, Neu), periodic(12, Cell)],
        0.0,
    );
}

#[test]
fn matches_sparse_lu_3d() {
    // 8 x 8 x 6 has a single level (6 cells cannot be halved to >= 4): this one has two.
    control_case(
        "3D two levels: cell N/D x node D/N x periodic",
        [
            bounded(16, Cell, Neu, Dir),
            bounded(8, Node, Dir, Neu),
            periodic(8, Cell),
        ],
        1.0,
    );
    control_case(
        "3D periodic x cell N/N x node D/D",
        [
            periodic(8, Cell),
            bounded(8, Cell, Neu, Neu),
            bounded(6, Node, Dir, Dir),
        ],
        1.0,
    );
    control_case(
        "3D cell quad/N x node N/D x periodic",
        [
            bounded(8, Cell, Quad, Neu),
            bounded(8, Node, Neu, Dir),
            periodic(6, Cell),
        ],
        1.0,
    );
    control_case(
        "3D singular N/N x periodic node x N/N",
        [
            bounded(8, Cell, Neu, Neu),
            periodic(8, Node),
            bounded(6, Cell, Neu, Neu),
        ],
        0.0,
    );
}

fn symmetry_case<const D: usize>(name: &str, axes: [AxisSpec; D], diag_scale: f64) {
    for c in [Coarsening::Rediscretize, Coarsening::Galerkin] {
        symmetry_case_with(&format!("{name} ({c:?})"), axes, diag_scale, c);
    }
}

fn symmetry_case_with<const D: usize>(
    name: &str,
    axes: [AxisSpec; D],
    diag_scale: f64,
    coarsening: Coarsening,
) {
    let prob = Problem::random(axes, diag_scale, 3);
    let mg = prob.build_with(1.0 / axes[0].cells as f64, coarsening);
    assert!(mg.is_symmetric());
    let n = mg.len();
    let mut rng = Rng(5);
    let (mut x, mut y) = (rng.vec(n), rng.vec(n));
    zero_inactive(&mg, &mut x);
    zero_inactive(&mg, &mut y);
    if mg.is_singular() {
        // The preconditioner acts on zero-mean residuals (it returns zero-mean corrections).
        for v in [&mut x, &mut y] {
            let m = v.iter().sum::<f64>() / n as f64;
            v.iter_mut().for_each(|e| *e -= m);
        }
    }
    let (mut ax, mut ay) = (vec![0.0; n], vec![0.0; n]);
    mg.apply(&x, &mut ax);
    mg.apply(&y, &mut ay);
    let (l, r) = (dot(&ax, &y), dot(&x, &ay));
    assert!(
        (l - r).abs() <= 1e-13 * norm(&ax) * norm(&y),
        "{name}: A not symmetric: {l} vs {r}"
    );
    mg.precondition(&x, &mut ax);
    mg.precondition(&y, &mut ay);
    let (l, r) = (dot(&ax, &y), dot(&x, &ay));
    println!("{name}: <Mx,y> = {l:.15e}, <x,My> = {r:.15e}");
    assert!(
        (l - r).abs() <= 1e-12 * norm(&ax) * norm(&y),
        "{name}: V-cycle not symmetric: {l} vs {r}"
    );
    assert!(dot(&ax, &x) > 0.0, "{name}: V-cycle not positive");
}

#[test]
fn operator_and_vcycle_are_symmetric() {
    symmetry_case(
        "2D N/D x periodic",
        [bounded(32, Cell, Neu, Dir), periodic(16, Cell)],
        1.0,
    );
    symmetry_case(
        "2D node D/D x N/N",
        [bounded(32, Node, Dir, Dir), bounded(32, Cell, Neu, Neu)],
        0.5,
    );
    symmetry_case(
        "2D singular",
        [bounded(32, Cell, Neu, Neu), bounded(16, Cell, Neu, Neu)],
        0.0,
    );
    symmetry_case(
        "3D periodic x node D/D x N/D",
        [
            periodic(16, Cell),
            bounded(16, Node, Dir, Dir),
            bounded(8, Cell, Neu, Dir),
        ],
        1.0,
    );
    symmetry_case(
        "3D singular periodic node",
        [
            periodic(16, Node),
            periodic(8, Cell),
            bounded(8, Cell, Neu, Neu),
        ],
        0.0,
    );
}

/// Geometric mean of the residual reduction over V-cycles 5..15 from a random start (b = 0).
fn factor<const D: usize>(axes: [AxisSpec; D], a: f64, beta: f64) -> f64 {
    let h = 1.0 / axes[0].cells as f64;
    let c = Coefficients {
        diag: Coefficient::Uniform(a),
        beta: [Coefficient::Uniform(beta); D],
    };
    let mg = Multigrid::new(axes, h, &c, &MultigridParams::default()).unwrap();
    let n = mg.len();
    let mut x = Rng(1).vec(n);
    let b = vec![0.0; n];
    let mut r = vec![0.0; n];
    let mut norms = Vec::new();
    for _ in 0..=15 {
        mg.residual(&b, &x, &mut r);
        norms.push(norm(&r));
        mg.vcycle(&b, &mut x);
    }
    (norms[15] / norms[5]).powf(0.1)
}

fn factor_table<const D: usize>(sizes: &[usize]) {
    // The last flag: whether h-independence is asserted. With a = 1 and a fixed small beta
    // the operator itself changes with h (from diagonal-dominated to Laplacian-like as
    // beta / h^2 grows), so only the bound 0.15 applies there.
    let cases: [(&str, f64, f64, bool, bool); 4] = [
        ("Poisson, Neumann", 0.0, 1.0, false, true),
        ("Poisson, periodic", 0.0, 1.0, true, true),
        ("a = 1, beta = 1e-4", 1.0, 1e-4, false, false),
        ("a = 1, beta = 1", 1.0, 1.0, false, true),
    ];
    let mut rows = Vec::new();
    for (name, a, beta, per, h_indep) in cases {
        let mut row = Vec::new();
        for &n in sizes {
            let ax = if per {
                periodic(n, Cell)
            } else {
                bounded(n, Cell, Neu, Neu)
            };
            row.push(factor([ax; D], a, beta));
        }
        println!("{D}D {name:<20} N = {sizes:?}: factors {row:.3?}");
        rows.push((name, row, h_indep));
    }
    for (name, row, h_indep) in rows {
        for &f in &row {
            assert!(f <= 0.15, "{D}D {name}: factor {f} > 0.15");
        }
        // h-independent: the finest factor is not noticeably worse than the coarsest.
        if h_indep {
            assert!(
                row[row.len() - 1] <= row[0] + 0.03,
                "{D}D {name}: factors grow with N: {row:?}"
            );
        }
    }
    // Node-centred Dirichlet axes (velocity component) at a = 1, beta = 1.
    let mut row = Vec::new();
    for &n in sizes {
        let mut axes = [bounded(n, Cell, Dir, Dir); D];
        axes[0] = bounded(n, Node, Dir, Dir);
        row.push(factor(axes, 1.0, 1.0));
    }
    println!(
        "{D}D {:<20} N = {sizes:?}: factors {row:.3?}",
        "node D x cell D"
    );
    for &f in &row {
        assert!(f <= 0.15, "{D}D node Dirichlet: factor {f} > 0.15");
    }
}

#[test]
fn vcycle_convergence_factor_2d() {
    factor_table::<2>(&[32, 64, 128, 256]);
}

#[test]
fn vcycle_convergence_factor_3d() {
    factor_table::<3>(&[16, 32, 64]);
}

/// PCG iterations to 1e-10 for beta = 1/rho with rho = ratio inside a ball of radius 0.2
/// (face values by harmonic averaging of cell densities), Neumann walls, a = 0.
fn pcg_count<const D: usize>(n: usize, ratio: f64, coarsening: Coarsening) -> usize {
    let axes = [bounded(n, Cell, Neu, Neu); D];
    let shape = [n; D];
    let h = 1.0 / n as f64;
    let cells = n.pow(D as u32);
    let rho: Vec<f64> = (0..cells)
        .map(|p| {
            let x = position(&axes, unravel(shape, p), None);
            let r2: f64 = x.iter().map(|c| (c - 0.5) * (c - 0.5)).sum();
            if r2 < 0.04 { ratio } else { 1.0 }
        })
        .collect();
    let stride = |d: usize| shape[d + 1..].iter().product::<usize>();
    let beta: [Vec<f64>; D] = std::array::from_fn(|b| {
        let mut bs = shape;
        bs[b] = n + 1;
        let m: usize = bs.iter().product();
        (0..m)
            .map(|q| {
                let mut idx = unravel(bs, q);
                let e = idx[b];
                let hi = e.min(n - 1);
                let lo = e.saturating_sub(1);
                idx[b] = 0;
                let base: usize = (0..D).map(|d| idx[d] * stride(d)).sum();
                let (r1, r2) = (rho[base + lo * stride(b)], rho[base + hi * stride(b)]);
                (r1 + r2) / (2.0 * r1 * r2)
            })
            .collect()
    });
    let c = Coefficients {
        diag: Coefficient::Uniform(0.0),
        beta: std::array::from_fn(|b| Coefficient::Field(&beta[b])),
    };
    let params = MultigridParams {
        coarsening,
        ..MultigridParams::default()
    };
    let mg = Multigrid::new(axes, h, &c, &params).unwrap();
    let mut b = Rng(9).vec(cells);
    let m = b.iter().sum::<f64>() / cells as f64;
    b.iter_mut().for_each(|v| *v -= m);
    let mut x = vec![0.0; cells];
    let info = solve_cg(
        &mg,
        &b,
        &mut x,
        &SolveParams {
            rel_tolerance: 1e-10,
            max_iterations: 200,
        },
    )
    .unwrap();
    // The reported residual is the true one.
    let mut r = vec![0.0; cells];
    mg.residual(&b, &x, &mut r);
    assert!(norm(&r) <= 1.1e-10 * norm(&b));
    assert!(x.iter().sum::<f64>().abs() <= 1e-10 * cells as f64 * norm(&x));
    info.iterations
}

/// Bounds from the measured behaviour (see the multigrid module doc and [`Coarsening`]).
/// Measured, rediscretized (the default): 2D ratio 1/10/100 flat at 7-10, ratio 1000 9, 10,
/// 12, 17 for N = 32..256; 3D ratio 1000 7, 8, 10 for N = 16..64. Galerkin at ratio 1000: 2D
/// 7, 9, 10, 10; 3D 5, 7, 9. Gates: every rediscretized count at most 12 and growing by at
/// most 3 over the refinement at ratios up to 100; at ratio 1000 rediscretized at most 20 (2D)
/// and 12 (3D), and Galerkin bounded: at most 12 and, over the last doubling, at most 1 more
/// iteration in 2D (where the counts have levelled off) and 2 in 3D (where the sizes
/// affordable in a test do not show the plateau yet).
fn count_table<const D: usize>(sizes: &[usize]) {
    let counts = |ratio: f64, c: Coarsening| -> Vec<usize> {
        let row: Vec<usize> = sizes.iter().map(|&n| pcg_count::<D>(n, ratio, c)).collect();
        println!("{D}D density ratio {ratio:>6}, {c:?}: N = {sizes:?}, PCG iterations {row:?}");
        row
    };
    for ratio in [1.0, 10.0, 100.0] {
        let row = counts(ratio, Coarsening::Rediscretize);
        assert!(
            row.iter().all(|&c| c <= 12),
            "{D}D ratio {ratio}: counts {row:?} above 12"
        );
        assert!(
            row[row.len() - 1] <= row[0] + 3,
            "{D}D ratio {ratio}: counts grow: {row:?}"
        );
    }
    let row = counts(1000.0, Coarsening::Rediscretize);
    let cap = if D == 2 { 20 } else { 12 };
    assert!(
        row.iter().all(|&c| c <= cap),
        "{D}D ratio 1000, rediscretized: counts {row:?} above {cap}"
    );
    let row = counts(1000.0, Coarsening::Galerkin);
    let growth = if D == 2 { 1 } else { 2 };
    assert!(
        row.iter().all(|&c| c <= 12),
        "{D}D ratio 1000, Galerkin: counts {row:?} above 12"
    );
    assert!(
        row[row.len() - 1] <= row[row.len() - 2] + growth,
        "{D}D ratio 1000, Galerkin: counts still growing over the last doubling: {row:?}"
    );
}

#[test]
fn pcg_iterations_bounded_2d() {
    count_table::<2>(&[32, 64, 128, 256]);
}

#[test]
fn pcg_iterations_bounded_3d() {
    count_table::<3>(&[16, 32, 64]);
}

/// Pick x (zero on inactive slots), b = A x, solve, recover x.
fn manufactured<const D: usize>(name: &str, axes: [AxisSpec; D], diag_scale: f64) {
    let prob = Problem::random(axes, diag_scale, 21);
    let mg = prob.build(1.0 / axes[0].cells as f64);
    let n = mg.len();
    let mut xe = Rng(23).vec(n);
    zero_inactive(&mg, &mut xe);
    let mut b = vec![0.0; n];
    mg.apply(&xe, &mut b);
    let mut x = vec![0.0; n];
    let params = SolveParams {
        rel_tolerance: 1e-13,
        max_iterations: 200,
    };
    let info = if mg.is_symmetric() {
        solve_cg(&mg, &b, &mut x, &params).unwrap()
    } else {
        solve_bicgstab(&mg, &b, &mut x, &params).unwrap()
    };
    let err: Vec<f64> = x.iter().zip(&xe).map(|(a, b)| a - b).collect();
    println!(
        "{name}: {} iterations, relative error {:.2e}",
        info.iterations,
        norm(&err) / norm(&xe)
    );
    assert!(norm(&err) <= 1e-9 * norm(&xe), "{name}");
    for p in 0..n {
        if !mg.is_unknown(p) {
            assert_eq!(x[p], 0.0, "{name}: inactive slot {p} changed");
        }
    }
}

#[test]
fn node_components_manufactured() {
    // Velocity-like Helmholtz (a = rho/dt-like field, jump 1000 in beta).
    manufactured(
        "2D u: node D/D x cell quad",
        [bounded(32, Node, Dir, Dir), bounded(32, Cell, Quad, Quad)],
        10.0,
    );
    manufactured(
        "2D outflow u: node D/N x periodic",
        [bounded(32, Node, Dir, Neu), periodic(32, Cell)],
        10.0,
    );
    manufactured(
        "3D w: cell N/N x periodic x node D/D",
        [
            bounded(16, Cell, Neu, Neu),
            periodic(16, Cell),
            bounded(16, Node, Dir, Dir),
        ],
        10.0,
    );
    manufactured(
        "3D outflow: node N/D x cell quad x periodic node",
        [
            bounded(16, Node, Neu, Dir),
            bounded(16, Cell, Quad, Dir),
            periodic(16, Node),
        ],
        10.0,
    );
}

#[test]
fn coefficient_updates_match_a_fresh_build() {
    let axes = [bounded(32, Cell, Neu, Dir), periodic(16, Cell)];
    let p1 = Problem::random(axes, 1.0, 1);
    let p2 = Problem::random(axes, 2.0, 2);
    let mut mg = p1.build(1.0 / 32.0);
    let fresh = p2.build(1.0 / 32.0);
    mg.update_diag(Coefficient::Field(&p2.diag)).unwrap();
    for b in 0..2 {
        mg.update_beta(b, Coefficient::Field(&p2.beta[b])).unwrap();
    }
    let n = mg.len();
    let r = Rng(4).vec(n);
    let (mut z1, mut z2) = (vec![0.0; n], vec![0.0; n]);
    mg.precondition(&r, &mut z1);
    fresh.precondition(&r, &mut z2);
    assert_eq!(z1, z2);
    assert!(mg.update_diag(Coefficient::Field(&p2.diag[1..])).is_err());
    assert!(mg.update_beta(0, Coefficient::Uniform(-1.0)).is_err());
}
