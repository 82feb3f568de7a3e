//! Averages between locations, for output: face values to cell centres.

use crate::field::{CellField, FaceField};
use crate::grid::{Grid, strides};

/// Writes into `out` the average of the two faces of each cell normal to the field's axis:
/// `out[i] = (f[i] + f[i + e_d]) / 2` (a velocity component at cell centres, for output). On a
/// bounded axis `d` both are stored faces (no ghost value is needed).
///
/// # Panics
/// If the fields are not shaped for `grid`.
#[track_caller]
pub fn face_to_cell<const D: usize>(grid: &Grid<D>, f: &FaceField<D>, out: &mut CellField<D>) {
    let d = f.axis();
    // Only the field's own axis makes the face and cell arrays differ in shape.
    if !grid.boundary(d).is_periodic() {
        return super::general::face_to_cell(grid, f, out);
    }
    super::check_face(grid, f);
    super::check_cell(grid, out);
    let n = grid.n();
    let stride = strides(n)[d];
    let wrap = (n[d] - 1) * stride;
    let src = f.as_slice();
    for (k, v) in out.as_mut_slice().iter_mut().enumerate() {
        let i_d = (k / stride) % n[d];
        let up = if i_d + 1 == n[d] {
            k - wrap
        } else {
            k + stride
        };
        *v = 0.5 * (src[k] + src[up]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::FaceVector;

    #[test]
    fn a_linear_field_averages_to_its_cell_centre_values() {
        let g = Grid::<3>::periodic([4, 5, 6], 0.5, [0.0; 3]).unwrap();
        let u = FaceVector::from_fn(&g, |x| [x[0], 2.0 * x[1], 3.0 * x[2]]);
        for d in 0..3 {
            let mut c = CellField::zeros(&g);
            face_to_cell(&g, u.component(d), &mut c);
            let n = g.n()[d];
            let c_exact = CellField::from_fn(&g, |x| (d + 1) as f64 * x[d]);
            for (k, (a, b)) in c.as_slice().iter().zip(c_exact.as_slice()).enumerate() {
                let i_d = (k / strides(g.n())[d]) % n;
                if i_d + 1 < n {
                    assert!((a - b).abs() < 1e-14);
                } else {
                    // The last cell averages with the periodic image of face 0 (x = 0).
                    let lower = (d + 1) as f64 * (b / (d + 1) as f64 - 0.5 * g.h());
                    assert!((a - 0.5 * lower).abs() < 1e-14);
                }
            }
        }
    }
}
