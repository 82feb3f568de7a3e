//! Wall time, the CPU time of the calling thread and that of the whole process.
//!
//! The CPU time is `clock_gettime(CLOCK_THREAD_CPUTIME_ID)` (through rustix's safe wrapper):
//! the nanoseconds the thread has run on a CPU, up to date at the call. On a shared machine it
//! leaves out the time the thread waited for a core, so it is the steadier measure of work;
//! wall time includes that wait. (`/proc/thread-self/schedstat` holds the same count but is
//! brought up to date only at scheduler ticks: too coarse for one step.)

use std::time::Instant;

/// Nanoseconds the calling thread has run on a CPU, or `None` off Unix.
pub fn thread_cpu_ns() -> Option<u64> {
    #[cfg(unix)]
    {
        cpu_ns(rustix::time::ClockId::ThreadCPUTime)
    }
    #[cfg(not(unix))]
    {
        None
    }
}

/// Nanoseconds all threads of the process have run on a CPU, or `None` off Unix: with a
/// thread pool, the work of every worker (and their spinning while they wait).
pub fn process_cpu_ns() -> Option<u64> {
    #[cfg(unix)]
    {
        cpu_ns(rustix::time::ClockId::ProcessCPUTime)
    }
    #[cfg(not(unix))]
    {
        None
    }
}

#[cfg(unix)]
fn cpu_ns(id: rustix::time::ClockId) -> Option<u64> {
    let t = rustix::time::clock_gettime(id);
    Some(t.tv_sec as u64 * 1_000_000_000 + t.tv_nsec as u64)
}

/// Wall and thread CPU seconds since a start.
#[derive(Clone, Copy, Debug)]
pub struct Stopwatch {
    wall: Instant,
    cpu_ns: Option<u64>,
    process_ns: Option<u64>,
}

/// Seconds measured by a [`Stopwatch`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Elapsed {
    /// Wall-clock seconds.
    pub wall_s: f64,
    /// CPU seconds of the thread (NaN where not available).
    pub cpu_s: f64,
    /// CPU seconds of the whole process (NaN where not available).
    pub process_cpu_s: f64,
}

impl Stopwatch {
    /// Starts measuring on the calling thread.
    pub fn start() -> Self {
        Self {
            wall: Instant::now(),
            cpu_ns: thread_cpu_ns(),
            process_ns: process_cpu_ns(),
        }
    }

    /// Time since [`Stopwatch::start`]; call it on the same thread.
    pub fn elapsed(&self) -> Elapsed {
        let wall_s = self.wall.elapsed().as_secs_f64();
        let since = |start: Option<u64>, now: Option<u64>| match (start, now) {
            (Some(a), Some(b)) => b.saturating_sub(a) as f64 * 1e-9,
            _ => f64::NAN,
        };
        Elapsed {
            wall_s,
            cpu_s: since(self.cpu_ns, thread_cpu_ns()),
            process_cpu_s: since(self.process_ns, process_cpu_ns()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn busy_thread_cpu_time_tracks_wall_time_and_sleep_does_not_count() {
        let Some(_) = thread_cpu_ns() else {
            return; // not Unix: nothing to compare
        };
        let w = Stopwatch::start();
        std::thread::sleep(std::time::Duration::from_millis(60));
        let slept = w.elapsed();
        assert!(slept.wall_s >= 0.06 && slept.cpu_s < 0.03, "{slept:?}");
        let w = Stopwatch::start();
        let mut x = 0u64;
        while w.elapsed().wall_s < 0.05 {
            x = std::hint::black_box(x.wrapping_mul(6364136223846793005).wrapping_add(1));
        }
        let busy = w.elapsed();
        assert!(
            busy.cpu_s > 0.0 && busy.cpu_s <= busy.wall_s + 0.01,
            "{busy:?}"
        );
    }
}
