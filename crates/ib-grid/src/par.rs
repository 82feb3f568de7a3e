//! Block-parallel loops over the values of a field, on the current rayon pool.
//!
//! Work is split into blocks of [`BLOCK`] values (whole rows for the stencil sweeps of
//! [`crate::ops`]); every value is computed by the same code whatever the split, so results do
//! not depend on the number of threads. Arrays under two blocks run on the calling thread,
//! where a task would cost more than it saves.

use rayon::prelude::*;

/// Runs `f` in a new rayon pool of `threads` threads (0: rayon's default) and returns its
/// result: how the determinism tests compare one thread with several.
///
/// # Errors
/// If rayon cannot build the pool.
pub fn in_pool<R: Send>(
    threads: usize,
    f: impl FnOnce() -> R + Send,
) -> Result<R, rayon::ThreadPoolBuildError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()?;
    Ok(pool.install(f))
}

/// Values per block: 128 KiB of `f64`, enough work to pay for a task and small enough to
/// balance two to a few dozen threads on the grids of interest.
pub const BLOCK: usize = 1 << 14;

/// Calls `f(x_block, y_block)` on matching blocks of `x` and `y` (equal lengths), in parallel.
///
/// # Panics
/// If the lengths differ.
#[track_caller]
pub fn zip_blocks_mut(x: &mut [f64], y: &[f64], f: impl Fn(&mut [f64], &[f64]) + Sync) {
    assert_eq!(x.len(), y.len(), "zip_blocks_mut: lengths differ");
    if x.len() < 2 * BLOCK {
        return f(x, y);
    }
    x.par_chunks_mut(BLOCK)
        .zip(y.par_chunks(BLOCK))
        .for_each(|(x, y)| f(x, y));
}

/// Calls `f(x_block)` on the blocks of `x`, in parallel.
pub fn blocks_mut(x: &mut [f64], f: impl Fn(&mut [f64]) + Sync) {
    if x.len() < 2 * BLOCK {
        return f(x);
    }
    x.par_chunks_mut(BLOCK).for_each(&f);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_value_is_visited_once_small_and_large() {
        for n in [0, 5, BLOCK, 2 * BLOCK + 3, 5 * BLOCK] {
            let mut x = vec![1.0; n];
            let y: Vec<f64> = (0..n).map(|i| i as f64).collect();
            zip_blocks_mut(&mut x, &y, |x, y| {
                for (a, b) in x.iter_mut().zip(y) {
                    *a += b;
                }
            });
            assert!(x.iter().enumerate().all(|(i, v)| *v == i as f64 + 1.0));
            blocks_mut(&mut x, |x| x.iter_mut().for_each(|v| *v *= 2.0));
            assert!(
                x.iter()
                    .enumerate()
                    .all(|(i, v)| *v == 2.0 * (i as f64 + 1.0))
            );
        }
    }
}
