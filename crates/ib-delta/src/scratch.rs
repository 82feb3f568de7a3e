//! Reusable per-thread scratch vectors of any element type, for the sorted copies of
//! [`crate::bins`].
//!
//! A thread keeps the vectors it has handed back, boxed behind `dyn Any` so that one pool
//! holds `Vec<[f64; 2]>`, `Vec<[f64; 3]>` and `Vec<f64>` alike. [`with_scratch`] takes a vector
//! of the wanted type out of the pool (or a new, empty one if there is none: the first call,
//! or a call nested in another that holds it) and puts it back afterwards, keeping its
//! capacity; the box travels with the vector, so after the first call of a given size no
//! call allocates.

use std::any::Any;
use std::cell::RefCell;

thread_local! {
    /// The vectors handed back on this thread, at most one per element type in practice.
    static POOL: RefCell<Vec<Box<dyn Any>>> = const { RefCell::new(Vec::new()) };
}

/// Runs `f` with an empty vector of `T` from this thread's pool (its capacity kept from the
/// last use), and returns the vector to the pool afterwards.
pub(crate) fn with_scratch<T: 'static, R>(f: impl FnOnce(&mut Vec<T>) -> R) -> R {
    let mut buf = take::<T>();
    buf.clear();
    let out = f(&mut buf);
    POOL.with_borrow_mut(|pool| pool.push(buf));
    out
}

/// The first vector of `T` in the pool, removed from it, or a new one. Boxed: the pool keeps
/// it as `Box<dyn Any>`, and the box comes and goes with the vector instead of being
/// allocated at every return.
#[allow(clippy::box_collection)]
fn take<T: 'static>() -> Box<Vec<T>> {
    POOL.with_borrow_mut(|pool| {
        let at = pool.iter().position(|b| b.is::<Vec<T>>());
        at.and_then(|at| pool.swap_remove(at).downcast().ok())
    })
    .unwrap_or_default()
}
