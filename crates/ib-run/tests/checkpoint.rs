//! Checkpoint and restart: a run stopped at a checkpoint and resumed writes the same files,
//! byte for byte, as the uninterrupted run (2D and 3D, with structures, excess mass, sources,
//! meters and tracers released in bursts); a damaged checkpoint or one of another case is
//! refused with a clear error and changes nothing.

use ib_run::case::{Case, parse};
use ib_run::checkpoint::{CHECKPOINT_FILE, CheckpointError};
use ib_run::{Observer, RunError, RunOptions, Silent, resume_case, run_case};
use std::collections::BTreeMap;
use std::num::NonZeroUsize;
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

/// A channel (walls in y, so the multigrid solver) with a heavy disk on penalty ghosts under
/// gravity, a Windkessel sink, a gauge, two meters and tracers (a line and bursts).
const CASE_2D: &str = r#"Case(
    name: "ckpt_2d",
    grid: (cells: [32, 32], lower: [0.0, 0.0], upper: [1.0, 1.0],
           boundary: [Periodic, Walls(NoSlip)]),
    fluid: (density: 1.0, viscosity: 0.02, advection: SkewSymmetric),
    time: (dt: 0.002, end_time: 0.048),
    gravity: [0.0, -1.0],
    structures: [
        (
            name: "disk",
            shape: Circle(center: [0.5, 0.55], radius: 0.15, points: 48),
            forces: [Springs(stiffness: 20.0, rest_length: Initial)],
            mass: Some((amount: Total(0.01), method: Penalty(stiffness: 100.0))),
        ),
    ],
    sources: [
        (name: "out", position: [0.2, 0.3],
         law: Windkessel(proximal_resistance: 5.0, distal_resistance: 100.0,
                         compliance: 0.01, initial_pressure: 1.0)),
    ],
    gauges: [(name: "g", position: [0.8, 0.5])],
    meters: [
        Disc(name: "d", center: [0.5, 0.3], normal: [1.0, 0.0], radius: 0.1),
        Ring(name: "r", structure: "disk", points: [0, 6, 12, 18, 24, 30, 36, 42]),
    ],
    tracers: [
        Line(start: [0.1, 0.2], end: [0.9, 0.2], points: 9),
        Bursts(start: [0.1, 0.8], end: [0.9, 0.8], points: 5, every: 0.006),
    ],
    output: (interval: 4, vtk_interval: 8),
)"#;

/// A periodic box (FFT solver) with an elliptic membrane relaxing, a prescribed source, a
/// ring meter and tracers.
const CASE_3D: &str = r#"Case(
    name: "ckpt_3d",
    grid: (cells: [16, 16, 16], lower: [0.0, 0.0, 0.0], upper: [1.0, 1.0, 1.0]),
    fluid: (density: 1.0, viscosity: 0.05, advection: SkewSymmetric),
    time: (dt: 0.004, end_time: 0.096),
    structures: [
        (
            name: "membrane",
            shape: Ellipsoid(center: [0.5, 0.5, 0.5], radii: [0.3, 0.25, 0.2], refinement: 2),
            forces: [Springs(stiffness: 1.0, rest_length: Zero)],
        ),
    ],
    sources: [(name: "jet", position: [0.2, 0.5, 0.5], strength: Constant(0.01))],
    meters: [Ring(name: "r", structure: "membrane", points: [0, 1, 2, 3, 4, 5])],
    tracers: [
        Lattice(lower: [0.1, 0.1, 0.1], upper: [0.9, 0.9, 0.9], counts: [3, 3, 3]),
        Bursts(start: [0.1, 0.2, 0.5], end: [0.9, 0.2, 0.5], points: 4, every: 0.012),
    ],
    output: (interval: 4, vtk_interval: 8),
)"#;

fn case(text: &str) -> Case {
    parse(text, Path::new("ckpt.ron")).unwrap_or_else(|e| panic!("{e}"))
}

/// Sets the stop flag once the run reaches `at` (as a signal handler would).
struct StopAt {
    at: usize,
    flag: Arc<AtomicUsize>,
}

impl Observer for StopAt {
    fn stepped(&mut self, step: usize, _t: f64) {
        if step == self.at {
            self.flag.store(15, Ordering::SeqCst);
        }
    }
}

fn options(dir: &Path, every: usize) -> RunOptions {
    RunOptions {
        checkpoint_every: NonZeroUsize::new(every),
        ..RunOptions::new(dir)
    }
}

/// Every file of `dir` by name, with its bytes.
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            let name = e.file_name().into_string().unwrap();
            (name, std::fs::read(e.path()).unwrap())
        })
        .collect()
}

fn assert_same_files(a: &Path, b: &Path) {
    let (fa, fb) = (files(a), files(b));
    let names = |f: &BTreeMap<String, Vec<u8>>| f.keys().cloned().collect::<Vec<_>>();
    assert_eq!(names(&fa), names(&fb));
    for (name, bytes) in &fa {
        assert!(bytes == &fb[name], "{name} differs after the restart");
    }
}

/// Runs `text` uninterrupted, and again stopped after each of `stops` and resumed, and
/// compares every output file (the final checkpoint holds the whole final state).
fn restart_is_bit_identical(text: &str, stops: &[usize]) {
    let c = case(text);
    let every = 6;
    let whole = tempfile::tempdir().unwrap();
    let s = run_case(&c, &options(whole.path(), every), &mut Silent).unwrap();
    assert!(s.steps > *stops.last().unwrap());
    let parts = tempfile::tempdir().unwrap();
    let flag = Arc::new(AtomicUsize::new(0));
    let opts = RunOptions {
        stop: Some(Arc::clone(&flag)),
        ..options(parts.path(), every)
    };
    for (i, &at) in stops.iter().enumerate() {
        flag.store(0, Ordering::SeqCst);
        let mut obs = StopAt {
            at,
            flag: Arc::clone(&flag),
        };
        let r = if i == 0 {
            run_case(&c, &opts, &mut obs)
        } else {
            resume_case(&c, &opts, &mut obs)
        };
        match r {
            Err(RunError::Interrupted {
                signal: 15,
                step,
                checkpoint,
                ..
            }) => {
                assert_eq!(step, at);
                assert_eq!(checkpoint, parts.path().join(CHECKPOINT_FILE));
            }
            other => panic!("expected an interruption at step {at}: {other:?}"),
        }
    }
    flag.store(0, Ordering::SeqCst);
    let s2 = resume_case(&c, &opts, &mut Silent).unwrap();
    assert_eq!((s2.first_step, s2.steps), (*stops.last().unwrap(), s.steps));
    assert_same_files(whole.path(), parts.path());
}

#[test]
fn a_2d_run_stopped_and_resumed_is_bit_identical() {
    // Between outputs, on a checkpoint step, on an output step, just before a burst.
    restart_is_bit_identical(CASE_2D, &[3, 6, 8, 17]);
}

#[test]
fn a_3d_run_stopped_and_resumed_is_bit_identical() {
    restart_is_bit_identical(CASE_3D, &[5, 16]);
}

/// A run of the 2D case stopped at step 5; returns its directory.
fn stopped_2d(c: &Case) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let flag = Arc::new(AtomicUsize::new(0));
    let opts = RunOptions {
        stop: Some(Arc::clone(&flag)),
        ..RunOptions::new(dir.path())
    };
    let mut obs = StopAt { at: 5, flag };
    let e = run_case(c, &opts, &mut obs).unwrap_err();
    assert!(matches!(e, RunError::Interrupted { step: 5, .. }), "{e}");
    dir
}

#[test]
fn a_damaged_checkpoint_is_refused_and_changes_nothing() {
    let c = case(CASE_2D);
    let dir = stopped_2d(&c);
    let path = dir.path().join(CHECKPOINT_FILE);
    let good = std::fs::read(&path).unwrap();
    // A flipped bit deep in the payload (in the fluid velocity), in the header, a cut file.
    for (what, bytes) in [
        ("payload", {
            let mut b = good.clone();
            let i = b.len() / 3;
            b[i] ^= 0x01;
            b
        }),
        ("header", {
            let mut b = good.clone();
            b[20] ^= 0x80;
            b
        }),
        ("length", good[..good.len() - 8].to_vec()),
    ] {
        std::fs::write(&path, &bytes).unwrap();
        let before = files(dir.path());
        let e = resume_case(&c, &RunOptions::new(dir.path()), &mut Silent).unwrap_err();
        let RunError::Checkpoint { source, .. } = &e else {
            panic!("{what}: {e}");
        };
        let ok = match what {
            "payload" => matches!(source, CheckpointError::CorruptPayload { .. }),
            "header" => matches!(source, CheckpointError::CorruptHeader { .. }),
            _ => matches!(source, CheckpointError::Truncated { .. }),
        };
        assert!(ok, "{what}: {e}");
        let msg = e.to_string();
        assert!(msg.contains(CHECKPOINT_FILE), "{msg}");
        assert!(
            msg.contains("corrupted") || msg.contains("truncated"),
            "{msg}"
        );
        assert_eq!(before, files(dir.path()), "{what}: the directory changed");
    }
    // The intact checkpoint still resumes.
    std::fs::write(&path, &good).unwrap();
    resume_case(&c, &RunOptions::new(dir.path()), &mut Silent).unwrap();
}

#[test]
fn a_checkpoint_of_another_case_or_dimension_is_refused() {
    let c = case(CASE_2D);
    let dir = stopped_2d(&c);
    let before = files(dir.path());
    let other = case(&CASE_2D.replace("viscosity: 0.02", "viscosity: 0.021"));
    let e = resume_case(&other, &RunOptions::new(dir.path()), &mut Silent).unwrap_err();
    assert!(
        matches!(
            e,
            RunError::Checkpoint {
                source: CheckpointError::OtherCase { .. },
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("another case"), "{e}");
    let e = resume_case(&case(CASE_3D), &RunOptions::new(dir.path()), &mut Silent).unwrap_err();
    assert!(e.to_string().contains("2D run, the case is 3D"), "{e}");
    assert_eq!(before, files(dir.path()));
    // No checkpoint at all.
    let empty = tempfile::tempdir().unwrap();
    let e = resume_case(&c, &RunOptions::new(empty.path()), &mut Silent).unwrap_err();
    assert!(
        matches!(
            e,
            RunError::Checkpoint {
                source: CheckpointError::Read { .. },
                ..
            }
        ),
        "{e}"
    );
}
