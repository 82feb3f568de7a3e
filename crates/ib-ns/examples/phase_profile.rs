//! The phases of one periodic FFT step, timed on 512^2 and 128^3 (the profile table of
//! docs/BENCHMARKS.md): `cargo run --release -p ib-ns --example phase_profile`, under
//! `RAYON_NUM_THREADS=1|2` and, on a shared machine, `chrt -f 1`.
fn main() {
    ib_ns::phase_profile::profile::<2>(512);
    ib_ns::phase_profile::profile::<3>(128);
}
