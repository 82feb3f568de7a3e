//! Ghost values: how a field is read one index beyond its stored range, for the index-based
//! operators of [`super::general`].
//!
//! Along a periodic axis an index one past either end wraps around. Along a bounded axis the
//! rule depends on where the quantity sits and on the [`Side`] (linear, second-order closure,
//! homogeneous):
//!
//! | quantity along the axis | index `-1` | index one past the end |
//! |---|---|---|
//! | cell quantity (pressure-like) | `pressure_ghost_sign(lower) * x[0]` | `pressure_ghost_sign(upper) * x[n - 1]` |
//! | tangential velocity component | `tangential_ghost_sign(lower) * x[0]` | `tangential_ghost_sign(upper) * x[n - 1]` |
//! | normal velocity component (`n + 1` faces) | `x[1]` (outflow only) | `x[n - 1]` (outflow only) |
//!
//! The normal component is only ever read beyond an outflow side (zero normal derivative,
//! mirrored about the boundary face): the operators write 0 at the boundary faces of prescribed
//! sides instead of evaluating a stencil there. Reaching beyond several axes at once (a corner)
//! applies the rules axis by axis, multiplying the signs.

use crate::field::{CellField, FaceField};
use crate::grid::{Boundary, Grid, Side, strides};

/// How one axis of a field extends beyond its stored indices.
#[derive(Clone, Copy, Debug)]
enum Extension {
    /// Wrap around.
    Periodic,
    /// Cell-centred along the axis: indices `-1` and `n` mirror `0` and `n - 1` with the
    /// signs `[lower, upper]`.
    Mirror([f64; 2]),
    /// The normal component along its own bounded axis: indices `-1` and `n + 1` mirror `1`
    /// and `n - 1` on outflow sides (`[lower, upper]` true); never read on prescribed sides.
    Normal([bool; 2]),
}

/// A read-only field with its ghost rules: [`Ghosted::get`] takes indices up to one beyond the
/// stored range on every bounded axis ([`Ghosted::reach`]) and up to `n` beyond on a periodic
/// one.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Ghosted<'a, const D: usize> {
    data: &'a [f64],
    shape: [usize; D],
    strides: [usize; D],
    axes: [Extension; D],
}

fn mirror(b: Boundary, sign: impl Fn(Side) -> f64) -> Extension {
    match b {
        Boundary::Periodic => Extension::Periodic,
        Boundary::Bounded { lower, upper } => Extension::Mirror([sign(lower), sign(upper)]),
    }
}

impl<'a, const D: usize> Ghosted<'a, D> {
    fn new(data: &'a [f64], shape: [usize; D], axes: [Extension; D]) -> Self {
        Self {
            data,
            shape,
            strides: strides(shape),
            axes,
        }
    }

    /// A cell field obeying the pressure ghost rule ([`Side::pressure_ghost_sign`]).
    pub(crate) fn cell(grid: &Grid<D>, x: &'a CellField<D>) -> Self {
        let axes = std::array::from_fn(|d| mirror(grid.boundary(d), Side::pressure_ghost_sign));
        Self::new(x.as_slice(), x.shape(), axes)
    }

    /// A velocity component: tangential ghosts ([`Side::tangential_ghost_sign`]) across the
    /// other axes, the outflow mirror along its own axis.
    pub(crate) fn face(grid: &Grid<D>, x: &'a FaceField<D>) -> Self {
        let a = x.axis();
        let axes = std::array::from_fn(|d| match grid.boundary(d) {
            Boundary::Bounded { lower, upper } if d == a => Extension::Normal([
                !lower.normal_velocity_prescribed(),
                !upper.normal_velocity_prescribed(),
            ]),
            b => mirror(b, Side::tangential_ghost_sign),
        });
        Self::new(x.as_slice(), x.shape(), axes)
    }

    /// The smallest and largest index [`get`](Self::get) accepts along a bounded axis `d`:
    /// one ghost beyond each end, except no index beyond a boundary face of the normal component
    /// on a side with a prescribed normal velocity. `None` on a periodic axis (any shift up to
    /// the axis length wraps).
    #[inline]
    pub(crate) fn reach(&self, d: usize) -> Option<[isize; 2]> {
        let n = self.shape[d] as isize;
        match self.axes[d] {
            Extension::Periodic => None,
            Extension::Mirror(_) => Some([-1, n]),
            Extension::Normal([lower, upper]) => Some([-(lower as isize), n - 1 + upper as isize]),
        }
    }

    /// The value at `i`: on a bounded axis each index in [`reach`](Self::reach) (ghost rules
    /// outside `0..shape`), on a periodic axis in `-shape..2 shape`.
    #[inline]
    pub(crate) fn get(&self, i: [isize; D]) -> f64 {
        let mut k = 0;
        let mut sign = 1.0;
        for d in 0..D {
            let n = self.shape[d] as isize;
            let mut j = i[d];
            if j < 0 || j >= n {
                let upper = j >= n;
                j = match self.axes[d] {
                    Extension::Periodic => {
                        debug_assert!(j >= -n && j < 2 * n, "index {j} on a periodic axis of {n}");
                        if upper { j - n } else { j + n }
                    }
                    Extension::Mirror(s) => {
                        debug_assert!(j == -1 || j == n, "ghost index {j} on an axis of {n}");
                        sign *= s[upper as usize];
                        if upper { n - 1 } else { 0 }
                    }
                    Extension::Normal(outflow) => {
                        debug_assert!(j == -1 || j == n, "ghost index {j} on an axis of {n}");
                        assert!(
                            outflow[upper as usize],
                            "internal: the normal velocity was read beyond a prescribed side"
                        );
                        if upper { n - 2 } else { 1 }
                    }
                };
            }
            k += j as usize * self.strides[d];
        }
        sign * self.data[k]
    }
}

/// Calls `f(k, i)` for every multi-index `i` of an array of `shape`, `k` its linear offset,
/// in memory order.
#[inline]
pub(crate) fn for_each_index<const D: usize>(
    shape: [usize; D],
    mut f: impl FnMut(usize, [isize; D]),
) {
    let len: usize = shape.iter().product();
    let mut i = [0isize; D];
    for k in 0..len {
        f(k, i);
        for d in (0..D).rev() {
            i[d] += 1;
            if (i[d] as usize) < shape[d] {
                break;
            }
            i[d] = 0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ghosts_follow_the_side_rules() {
        let b = Boundary::Bounded {
            lower: Side::NoSlip,
            upper: Side::Outflow,
        };
        let g = Grid::<2>::new([3, 4], 1.0, [0.0; 2], [b, Boundary::Periodic]).unwrap();
        let p = CellField::from_fn(&g, |x| 10.0 * x[0] + x[1]);
        let gp = Ghosted::cell(&g, &p);
        assert_eq!(gp.get([-1, 0]), p.get([0, 0]));
        assert_eq!(gp.get([3, 1]), -p.get([2, 1]));
        assert_eq!(gp.get([1, -1]), p.get([1, 3]));
        assert_eq!(gp.get([3, 4]), -p.get([2, 0]));
        let u = FaceField::from_fn(&g, 0, |x| 10.0 * x[0] + x[1]);
        let v = FaceField::from_fn(&g, 1, |x| 10.0 * x[0] + x[1]);
        let (gu, gv) = (Ghosted::face(&g, &u), Ghosted::face(&g, &v));
        assert_eq!(gu.get([4, 2]), u.get([2, 2]));
        assert_eq!(gv.get([-1, 2]), -v.get([0, 2]));
        assert_eq!(gv.get([3, 2]), v.get([2, 2]));
        // Two beyond a periodic end wraps; the reach of each bounded axis.
        assert_eq!(gp.get([1, -2]), p.get([1, 2]));
        assert_eq!(gp.get([1, 5]), p.get([1, 1]));
        assert_eq!((gp.reach(0), gp.reach(1)), (Some([-1, 3]), None));
        assert_eq!((gu.reach(0), gv.reach(0)), (Some([0, 4]), Some([-1, 3])));
    }

    #[test]
    #[should_panic(expected = "beyond a prescribed side")]
    fn the_normal_velocity_is_not_read_beyond_a_wall() {
        let g = Grid::<2>::new([3, 4], 1.0, [0.0; 2], [Boundary::walls(Side::NoSlip); 2]).unwrap();
        let u = FaceField::zeros(&g, 0);
        Ghosted::face(&g, &u).get([-1, 0]);
    }

    #[test]
    fn indices_come_in_memory_order() {
        let mut seen = Vec::new();
        for_each_index([2, 3], |k, i| seen.push((k, i)));
        assert_eq!(seen.len(), 6);
        assert_eq!(seen[4], (4, [1, 1]));
    }
}
