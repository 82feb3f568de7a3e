//! Runtime CPU-feature dispatch for the point loops.
//!
//! The loops are plain Rust written so that they vectorize (rows of `W` contiguous values,
//! the `W` weights of a stencil); [`Isa::run`] runs them inside a function compiled for the
//! best instruction set the CPU has (on x86-64 AVX2 with FMA, pulp's `V3`, detected once and
//! cached; elsewhere the baseline), so a row of IB4 is one 256-bit operation. A loop is an
//! [`Op`] whose `run` and everything it calls in the hot path are `#[inline(always)]`, so they
//! are compiled for that instruction set too (a closure would not be inlined reliably).
//!
//! The arithmetic is the same on every path: no `mul_add` and no reassociation (Rust never
//! contracts `a * b + c` into an FMA by itself), so the results are bit-identical whichever
//! instruction set runs them, and identical to the plain loops compiled for the baseline.
//! [`on_baseline`] forces the baseline path on one thread, so tests can check that; parallel
//! loops carry that choice into their rayon tasks as an [`Isa`].

use std::cell::Cell;

/// A point loop to run under [`Isa::run`]. Implementors mark `run` `#[inline(always)]`.
pub(crate) trait Op {
    /// What the loop returns.
    type Output;
    /// The loop.
    fn run(self) -> Self::Output;
}

/// Adapts an [`Op`] to pulp's dispatch.
struct Dispatch<O>(O);

impl<O: Op> pulp::WithSimd for Dispatch<O> {
    type Output = O::Output;

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) -> Self::Output {
        self.0.run()
    }
}

thread_local! {
    /// Set inside [`on_baseline`]: this thread's loops run on the baseline instruction set.
    static BASELINE: Cell<bool> = const { Cell::new(false) };
}

/// The instruction set choice of the calling thread, to carry into rayon tasks.
///
/// [`on_baseline`] sets a thread-local flag (read by [`Isa::current`]), which a worker thread of the pool does not see:
/// a parallel loop reads the choice once on the calling thread ([`Isa::current`]) and runs
/// every task's loop with it ([`Isa::run`]), so the tasks take the same path as the caller.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Isa {
    /// True inside [`on_baseline`].
    baseline: bool,
}

impl Isa {
    /// The choice of this thread: the baseline inside [`on_baseline`], the best otherwise.
    #[inline(always)]
    pub fn current() -> Self {
        Self {
            baseline: BASELINE.get(),
        }
    }

    /// Runs `op` compiled for this instruction set choice, on any thread.
    #[inline(always)]
    pub fn run<O: Op>(self, op: O) -> O::Output {
        let arch = if self.baseline {
            pulp::Arch::Scalar
        } else {
            pulp::Arch::new()
        };
        arch.dispatch(Dispatch(op))
    }
}

/// Runs `f` with the spreading and interpolation loops of this thread compiled for the
/// baseline instruction set instead of the best one the CPU has, for tests that compare the
/// two paths bit for bit and for benchmarks. Not part of the stable API.
#[doc(hidden)]
pub fn on_baseline<R>(f: impl FnOnce() -> R) -> R {
    /// Restores the previous setting, also on unwinding.
    struct Restore(bool);
    impl Drop for Restore {
        fn drop(&mut self) {
            BASELINE.set(self.0);
        }
    }
    let _restore = Restore(BASELINE.replace(true));
    f()
}

/// The instruction set that [`Isa::run`] picks (with [`Isa::current`]) on this thread: `"x86-64-v3"` (AVX2 and
/// FMA) or `"baseline"`. Not part of the stable API.
#[doc(hidden)]
pub fn instruction_set() -> &'static str {
    #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
    if !BASELINE.get() && matches!(pulp::Arch::new(), pulp::Arch::V3(_)) {
        return "x86-64-v3";
    }
    "baseline"
}
