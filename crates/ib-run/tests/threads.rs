//! Determinism across thread counts (issue 6, item 4): every shipped case, run for a few
//! steps in a rayon pool of one thread and in one of two, writes the same files byte for
//! byte: the diagnostics and the checkpoint, which holds the whole state (fluid, structures,
//! loads, tracers).

use ib_run::case::{self, Positive};
use ib_run::checkpoint::CHECKPOINT_FILE;
use ib_run::{RunOptions, Silent, run_case};
use std::num::NonZeroUsize;
use std::path::{Path, PathBuf};

/// Steps each case runs: enough for the AB2 history, the half steps and an output.
const STEPS: usize = 3;

/// The checkpoint and the diagnostics of `case` run in a pool of `threads`.
fn run(case: &case::Case, threads: usize) -> (Vec<u8>, Vec<u8>) {
    let dir = tempfile::tempdir().unwrap();
    let mut opts = RunOptions::new(dir.path().to_path_buf());
    opts.checkpoint_every = NonZeroUsize::new(STEPS);
    ib_grid::par::in_pool(threads, || run_case(case, &opts, &mut Silent))
        .expect("a rayon pool")
        .unwrap_or_else(|e| panic!("{}: {e}", case.name));
    let read = |f: &str| std::fs::read(dir.path().join(f)).unwrap();
    (read(CHECKPOINT_FILE), read("diagnostics.csv"))
}

#[test]
fn every_shipped_case_is_bit_identical_on_one_and_two_threads() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "ron"))
        .collect();
    files.sort();
    assert!(files.len() >= 10, "{files:?}");
    for p in &files {
        let mut c = case::load(p).unwrap_or_else(|e| panic!("{e}"));
        c.time.end_time = Positive::new(STEPS as f64 * *c.time.dt).unwrap();
        c.output.interval = 1;
        c.output.vtk = false;
        let (one, two) = (run(&c, 1), run(&c, 2));
        assert!(one.0 == two.0, "{}: checkpoints differ", p.display());
        assert!(one.1 == two.1, "{}: diagnostics differ", p.display());
        eprintln!(
            "{}: identical ({} checkpoint bytes)",
            p.display(),
            one.0.len()
        );
    }
}
