//! One-dimensional tables of one axis on one level: the stencil rows with their boundary
//! closures, the prolongation weights and the coefficient-averaging weights.
//!
//! The operator, the transfers and the coefficient coarsening are tensor products of these.

use super::spec::{AxisBc, AxisSpec, Centering, SideBc};

/// An `(index, factor)` list of at most two entries.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Terms {
    pub len: usize,
    pub t: [(usize, f64); 2],
}

impl Terms {
    fn push(&mut self, i: usize, f: f64) {
        for k in 0..self.len {
            if self.t[k].0 == i {
                self.t[k].1 += f;
                return;
            }
        }
        self.t[self.len] = (i, f);
        self.len += 1;
    }

    /// The single term `(0, 1)`.
    pub fn one() -> Self {
        let mut t = Self::default();
        t.push(0, 1.0);
        t
    }

    pub fn as_slice(&self) -> &[(usize, f64)] {
        &self.t[..self.len]
    }
}

/// A neighbour of a stencil row: its index along the axis and its coefficient as a sum of
/// `factor * beta[edge]` terms (the matrix entry is minus that, over `h^2`).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Neighbour {
    pub j: usize,
    pub terms: Terms,
}

/// The 1D stencil row of unknown `i` along one axis.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Entry {
    /// False for a Node + Dirichlet boundary node (not an unknown).
    pub active: bool,
    /// Plain interior row: neighbours `i - 1`, `i + 1` through edges `i - eo`, `i - eo + 1`.
    pub standard: bool,
    /// Diagonal contribution: sum of `factor * beta[edge]`.
    pub diag: Terms,
    /// Off-diagonal neighbours (at most two).
    pub nlen: usize,
    pub nb: [Neighbour; 2],
}

impl Entry {
    fn add_nb(&mut self, j: usize, e: usize, f: f64) {
        for k in 0..self.nlen {
            if self.nb[k].j == j {
                self.nb[k].terms.push(e, f);
                return;
            }
        }
        let mut terms = Terms::default();
        terms.push(e, f);
        self.nb[self.nlen] = Neighbour { j, terms };
        self.nlen += 1;
    }

    pub fn neighbours(&self) -> &[Neighbour] {
        &self.nb[..self.nlen]
    }
}

/// One axis on one level.
#[derive(Clone, Debug)]
pub(crate) struct Axis {
    pub centering: Centering,
    pub bc: AxisBc,
    /// Unknown slots along the axis.
    pub n: usize,
    /// Edge slots along the axis.
    pub m: usize,
    /// Edge offset of a standard row: its lower edge is `i - eo`.
    pub eo: usize,
    pub tab: Vec<Entry>,
    /// The standard rows `lo..hi` (contiguous by construction; empty when there are none).
    pub standard: (usize, usize),
    /// The active slots `lo..hi` (only boundary nodes can be inactive).
    pub active: (usize, usize),
}

impl Axis {
    /// Builds the stencil rows. `DirichletQuadratic` is kept only when `finest`.
    pub fn new(spec: &AxisSpec, finest: bool) -> Self {
        let bc = match spec.bc {
            AxisBc::Bounded { lower, upper } if !finest => {
                let lin = |s: SideBc| match s {
                    SideBc::DirichletQuadratic => SideBc::Dirichlet,
                    s => s,
                };
                AxisBc::Bounded {
                    lower: lin(lower),
                    upper: lin(upper),
                }
            }
            bc => bc,
        };
        let spec = AxisSpec { bc, ..*spec };
        let n = spec.extent();
        let m = spec.edges();
        let eo = usize::from(spec.centering == Centering::Node);
        let mut tab = vec![Entry::default(); n];
        for (i, e) in tab.iter_mut().enumerate() {
            *e = row(&spec, i);
            e.standard = e.active
                && i >= 1
                && i + 1 < n
                && e.nlen == 2
                && e.nb[0].j == i - 1
                && e.nb[1].j == i + 1
                && e.nb[0].terms.as_slice() == [(i - eo, 1.0)]
                && e.nb[1].terms.as_slice() == [(i - eo + 1, 1.0)]
                && e.diag.len == 2;
        }
        let standard = contiguous(&tab, |e| e.standard);
        let active = contiguous(&tab, |e| e.active);
        Self {
            centering: spec.centering,
            bc,
            n,
            m,
            eo,
            tab,
            standard,
            active,
        }
    }

    /// Whether the axis wraps around.
    pub fn periodic(&self) -> bool {
        matches!(self.bc, AxisBc::Periodic)
    }

    /// The side closures (`None` when periodic).
    fn sides(&self) -> Option<(SideBc, SideBc)> {
        match self.bc {
            AxisBc::Periodic => None,
            AxisBc::Bounded { lower, upper } => Some((lower, upper)),
        }
    }

    /// Prolongation weights from `coarse` (this axis halved) to this axis: for each fine slot,
    /// the coarse slots and weights (linear interpolation; the coarse closure for the ghost).
    pub fn prolongation(&self, coarse: &Axis) -> Vec<Terms> {
        let mut p = vec![Terms::default(); self.n];
        let nc = coarse.n;
        match self.centering {
            Centering::Cell => {
                for (i, t) in p.iter_mut().enumerate() {
                    let ci = i / 2;
                    let other = if i % 2 == 0 {
                        ci.checked_sub(1)
                    } else {
                        Some(ci + 1).filter(|&o| o < nc)
                    };
                    let mut w_main = 0.75;
                    match (other, coarse.sides()) {
                        (Some(o), _) => t.push(o, 0.25),
                        (None, None) => t.push(if i % 2 == 0 { nc - 1 } else { 0 }, 0.25),
                        (None, Some((lo, hi))) => {
                            let side = if i % 2 == 0 { lo } else { hi };
                            w_main += if side.is_dirichlet() { -0.25 } else { 0.25 };
                        }
                    }
                    t.push(ci, w_main);
                }
            }
            Centering::Node => {
                for (i, t) in p.iter_mut().enumerate() {
                    if !self.tab[i].active {
                        continue;
                    }
                    let cand: [(usize, f64); 2] = if i % 2 == 0 {
                        [(i / 2, 1.0), (usize::MAX, 0.0)]
                    } else {
                        [((i - 1) / 2, 0.5), (i.div_ceil(2) % nc, 0.5)]
                    };
                    for (ci, w) in cand {
                        if ci != usize::MAX && coarse.tab[ci].active {
                            t.push(ci, w);
                        }
                    }
                }
            }
        }
        p
    }

    /// Averaging weights (summing to one) from this axis' slots onto the slots of `coarse`:
    /// cell axis: the two children; node axis: `(1/4, 1/2, 1/4)`, mirrored at a bounded end.
    pub fn averaging(&self, coarse: &Axis) -> Vec<[(usize, f64); 3]> {
        let nf = self.n;
        (0..coarse.n)
            .map(|ci| match (self.centering, self.bc) {
                (Centering::Cell, _) => [(2 * ci, 0.5), (2 * ci + 1, 0.5), (0, 0.0)],
                (Centering::Node, AxisBc::Periodic) => [
                    ((2 * ci + nf - 1) % nf, 0.25),
                    (2 * ci, 0.5),
                    (2 * ci + 1, 0.25),
                ],
                (Centering::Node, AxisBc::Bounded { .. }) => {
                    if ci == 0 {
                        [(0, 0.5), (1, 0.5), (0, 0.0)]
                    } else if ci + 1 == coarse.n {
                        [(nf - 1, 0.5), (nf - 2, 0.5), (0, 0.0)]
                    } else {
                        [(2 * ci - 1, 0.25), (2 * ci, 0.5), (2 * ci + 1, 0.25)]
                    }
                }
            })
            .collect()
    }

    /// Fine edges in series under each coarse edge along this axis, with the weights of the
    /// weighted harmonic mean `1 / sum(w / beta)` (weights sum to one). Node axis: the two
    /// edges `2E`, `2E + 1` (1/2 each). Cell axis: `series` false: the coincident face `2E`;
    /// `series` true: faces `2E - 1, 2E, 2E + 1` with `(1/4, 1/2, 1/4)` (the coarse link
    /// from centre to centre crosses half of each outer fine link), renormalized at a wall.
    pub fn series_edges(&self, coarse: &Axis, series: bool) -> Vec<[(usize, f64); 3]> {
        let m = self.m;
        (0..coarse.m)
            .map(|ce| match self.centering {
                Centering::Node => [(2 * ce, 0.5), (2 * ce + 1, 0.5), (0, 0.0)],
                Centering::Cell if !series => [(2 * ce, 1.0), (0, 0.0), (0, 0.0)],
                Centering::Cell => {
                    let f = 2 * ce;
                    match self.bc {
                        AxisBc::Periodic => {
                            [((f + m - 1) % m, 0.25), (f, 0.5), ((f + 1) % m, 0.25)]
                        }
                        AxisBc::Bounded { .. } => {
                            if f == 0 {
                                [(0, 2.0 / 3.0), (1, 1.0 / 3.0), (0, 0.0)]
                            } else if f + 1 == m {
                                [(f, 2.0 / 3.0), (f - 1, 1.0 / 3.0), (0, 0.0)]
                            } else {
                                [(f - 1, 0.25), (f, 0.5), (f + 1, 0.25)]
                            }
                        }
                    }
                }
            })
            .collect()
    }
}

/// The range `lo..hi` of the entries satisfying `pred`, which must be contiguous.
fn contiguous(tab: &[Entry], pred: impl Fn(&Entry) -> bool) -> (usize, usize) {
    let lo = tab.iter().position(&pred).unwrap_or(0);
    let hi = tab.iter().rposition(&pred).map_or(0, |i| i + 1);
    assert!(
        tab[lo..hi].iter().all(pred),
        "multigrid axis table: non-contiguous run"
    );
    (lo, hi)
}

/// The stencil row of slot `i` (see the module doc of `multigrid` for the closures).
fn row(spec: &AxisSpec, i: usize) -> Entry {
    let n = spec.extent();
    let mut e = Entry {
        active: true,
        ..Entry::default()
    };
    match (spec.centering, spec.bc) {
        (Centering::Cell, AxisBc::Periodic) => {
            let (lo, hi) = ((i + n - 1) % n, (i + 1) % n);
            let (elo, ehi) = (i, (i + 1) % n);
            e.diag.push(elo, 1.0);
            e.diag.push(ehi, 1.0);
            e.add_nb(lo, elo, 1.0);
            e.add_nb(hi, ehi, 1.0);
        }
        (Centering::Node, AxisBc::Periodic) => {
            let (lo, hi) = ((i + n - 1) % n, (i + 1) % n);
            let (elo, ehi) = ((i + n - 1) % n, i);
            e.diag.push(elo, 1.0);
            e.diag.push(ehi, 1.0);
            e.add_nb(lo, elo, 1.0);
            e.add_nb(hi, ehi, 1.0);
        }
        (Centering::Cell, AxisBc::Bounded { lower, upper }) => {
            // Lower side of cell i: edge i; upper side: edge i + 1.
            let sides = [
                (i == 0, lower, i, i.wrapping_sub(1), i + 1),
                (i + 1 == n, upper, i + 1, i + 1, i.wrapping_sub(1)),
            ];
            for (at_wall, bc, edge, nb, inner) in sides {
                if !at_wall {
                    e.diag.push(edge, 1.0);
                    e.add_nb(nb, edge, 1.0);
                    continue;
                }
                match bc {
                    SideBc::Neumann => {}
                    SideBc::Dirichlet => e.diag.push(edge, 2.0),
                    SideBc::DirichletQuadratic => {
                        e.diag.push(edge, 3.0);
                        e.add_nb(inner, edge, 1.0 / 3.0);
                    }
                }
            }
        }
        (Centering::Node, AxisBc::Bounded { lower, upper }) => {
            // Node i sits between edge i - 1 (below) and edge i (above).
            let last = n - 1;
            if (i == 0 && lower == SideBc::Dirichlet) || (i == last && upper == SideBc::Dirichlet) {
                e.active = false;
                return e;
            }
            if i == 0 {
                // Mirror ghost x_{-1} = x_1 through the mirrored edge 0.
                e.diag.push(0, 2.0);
                e.add_nb(1, 0, 2.0);
                return e;
            }
            if i == last {
                e.diag.push(last - 1, 2.0);
                e.add_nb(last - 1, last - 1, 2.0);
                return e;
            }
            e.diag.push(i - 1, 1.0);
            e.diag.push(i, 1.0);
            if !(i == 1 && lower == SideBc::Dirichlet) {
                e.add_nb(i - 1, i - 1, 1.0);
            }
            if !(i + 1 == last && upper == SideBc::Dirichlet) {
                e.add_nb(i + 1, i, 1.0);
            }
        }
    }
    e
}
