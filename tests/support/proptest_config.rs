//! The proptest set-up of the hostile-input tests, shared by the crates' tests through
//! `#[path]` (a test file of one crate cannot import another crate's tests).

#![allow(dead_code)] // each test file uses what it needs

use proptest::prelude::ProptestConfig;
use proptest::test_runner::RngSeed;

/// `cases`, or `PROPTEST_CASES` from the environment for a longer run.
pub fn cases_or_env(cases: u32) -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(cases)
}

/// [`cases_or_env`]`(cases)` cases from the fixed `seed`, no failure files.
pub fn config(cases: u32, seed: u64) -> ProptestConfig {
    ProptestConfig {
        cases: cases_or_env(cases),
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}
