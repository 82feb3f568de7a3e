//! Interrupting the `ib` binary: SIGINT and SIGTERM at random (seeded) moments leave every
//! output file complete and readable and a checkpoint behind, the process exits with
//! `128 + signal` and says how to resume, and `ib resume` finishes the run with the same
//! files, byte for byte, as an uninterrupted run. SIGKILL (no chance to checkpoint) leaves
//! whole files too, thanks to the atomic writes, and the run resumes from its last periodic
//! checkpoint.

#![cfg(unix)]

use ib::run::checkpoint::{CASE_FILE, CHECKPOINT_FILE, Checkpoint};
use ib::run::output::{read_csv, read_pvd};
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const CASE: &str = r#"Case(
    name: "interrupt",
    grid: (cells: [48, 48], lower: [0.0, 0.0], upper: [1.0, 1.0]),
    fluid: (density: 1.0, viscosity: 0.02, advection: SkewSymmetric),
    time: (dt: 0.0005, end_time: 1.0),
    kernel: Ib4,
    structures: [
        (
            name: "ring",
            shape: Ellipse(center: [0.5, 0.5], semi_axes: [0.2, 0.3], points: 96),
            forces: [Springs(stiffness: 10.0, rest_length: Zero)],
        ),
    ],
    tracers: [
        Line(start: [0.1, 0.1], end: [0.9, 0.1], points: 9),
        Bursts(start: [0.1, 0.9], end: [0.9, 0.9], points: 5, every: 0.05),
    ],
    output: (interval: 50, vtk_interval: 200),
)
"#;

const CHECKPOINT_EVERY: &str = "150";

fn ib() -> Command {
    Command::new(env!("CARGO_BIN_EXE_ib"))
}

/// A small seeded generator (SplitMix64): the same moments on every run of the test.
struct Rng(u64);

impl Rng {
    fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Starts `ib` with `args`, sends `signal` after `delay` (unless it has finished), waits.
fn run_and_signal(args: &[&str], delay: Duration, signal: &str) -> (Output, bool) {
    let mut child = ib()
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    let mut sent = false;
    while start.elapsed() < delay {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    if child.try_wait().unwrap().is_none() {
        let pid = child.id().to_string();
        let ok = Command::new("kill")
            .args(["-s", signal, &pid])
            .status()
            .unwrap()
            .success();
        assert!(ok, "kill -s {signal} {pid} failed");
        sent = true;
    }
    (child.wait_with_output().unwrap(), sent)
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

/// A VTK XML file with raw appended data is whole: its closing tags are there and every
/// array's block (a UInt64 byte count, then the bytes) lies inside the appended section.
fn check_vtk(path: &Path) {
    let bytes = std::fs::read(path).unwrap();
    let name = path.display();
    assert!(bytes.ends_with(b"</AppendedData>\n</VTKFile>\n"), "{name}");
    let open = find(&bytes, b"<AppendedData encoding=\"raw\">").expect("no appended data");
    let start = open + find(&bytes[open..], b"_").unwrap() + 1;
    let end = bytes.len() - b"</AppendedData>\n</VTKFile>\n".len();
    let head = String::from_utf8_lossy(&bytes[..open]);
    let mut last = 0;
    for part in head.split("offset=\"").skip(1) {
        let offset: usize = part[..part.find('"').unwrap()].parse().unwrap();
        let at = start + offset;
        assert!(at + 8 <= end, "{name}: block at {offset} outside the data");
        let n = u64::from_le_bytes(bytes[at..at + 8].try_into().unwrap()) as usize;
        last = last.max(at + 8 + n);
    }
    assert!(last > start && last <= end, "{name}: data cut short");
    assert!(
        bytes[last..end].iter().all(u8::is_ascii_whitespace),
        "{name}: stray bytes after the data"
    );
}

/// Every file in `dir` is complete and readable; returns the names of the temporary files
/// (`.NAME.tmp.*`, which only a SIGKILL can leave).
fn check_outputs(dir: &Path) -> BTreeSet<String> {
    let mut temporaries = BTreeSet::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let path = e.unwrap().path();
        let name = path.file_name().unwrap().to_str().unwrap().to_owned();
        if name.starts_with('.') && name.contains(".tmp.") {
            temporaries.insert(name);
            continue;
        }
        match path.extension().and_then(|x| x.to_str()).unwrap_or("") {
            "csv" => {
                let (header, rows) = read_csv(&path).unwrap();
                assert_eq!(header[0], "step");
                assert!(!rows.is_empty());
                assert!(rows.windows(2).all(|w| w[0][0] < w[1][0]), "{name}");
            }
            "pvd" => {
                let entries = read_pvd(&path).unwrap();
                assert!(!entries.is_empty(), "{name}");
                for en in entries {
                    assert!(dir.join(&en.file).is_file(), "{name} lists {}", en.file);
                }
            }
            "vti" | "vtp" => check_vtk(&path),
            "ibck" => {
                Checkpoint::read(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
            }
            "ron" | "txt" => assert!(!std::fs::read(&path).unwrap().is_empty(), "{name}"),
            _ => panic!("unexpected file {name}"),
        }
    }
    temporaries
}

/// Every file of `dir` but temporaries, by name, with its bytes.
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap())
        .filter(|e| !e.file_name().to_str().unwrap().starts_with('.'))
        .map(|e| {
            let name = e.file_name().into_string().unwrap();
            (name, std::fs::read(e.path()).unwrap())
        })
        .collect()
}

#[test]
fn signals_at_random_moments_leave_whole_files_and_the_run_resumes_bit_identically() {
    let tmp = tempfile::tempdir().unwrap();
    let case = tmp.path().join("interrupt.ron");
    std::fs::write(&case, CASE).unwrap();
    let case = case.to_str().unwrap();
    let reference = tmp.path().join("reference");
    let reference = reference.to_str().unwrap();
    let start = Instant::now();
    let out = ib()
        .args(["run", case, "--out", reference, "--quiet"])
        .args(["--checkpoint-every", CHECKPOINT_EVERY])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let whole = start.elapsed();
    assert!(check_outputs(Path::new(reference)).is_empty());

    let dir = tmp.path().join("interrupted");
    let dir_s = dir.to_str().unwrap();
    let mut rng = Rng(0x1b_5eed);
    let signals = [
        ("INT", 2),
        ("TERM", 15),
        ("KILL", 9),
        ("INT", 2),
        ("TERM", 15),
    ];
    let mut started = false;
    let mut interrupted = 0;
    // Temporary files left by a SIGKILL (the only ones allowed).
    let mut stale = BTreeSet::new();
    for (signal, number) in signals {
        let can_resume = dir.join(CHECKPOINT_FILE).is_file();
        let args: Vec<&str> = if started && can_resume {
            vec!["resume", dir_s, "--quiet"]
        } else {
            vec![
                "run",
                case,
                "--out",
                dir_s,
                "--quiet",
                "--checkpoint-every",
                CHECKPOINT_EVERY,
            ]
        };
        started = true;
        // Five rounds of at most 0.16 of the whole run each: the run cannot end before three.
        let delay = whole.mul_f64(0.04 + 0.12 * rng.next_f64());
        let (out, sent) = run_and_signal(&args, delay, signal);
        let stderr = String::from_utf8_lossy(&out.stderr);
        if !sent {
            // It finished first.
            assert!(out.status.success(), "{stderr}");
            break;
        }
        interrupted += 1;
        if signal == "KILL" {
            assert_eq!(out.status.code(), None);
            stale = check_outputs(&dir);
            continue;
        }
        assert_eq!(out.status.code(), Some(128 + number), "{stderr}");
        assert!(
            stderr.contains(&format!("interrupted (signal {number})"))
                && stderr.contains(&format!("ib resume {dir_s}"))
                && stderr.contains(CHECKPOINT_FILE),
            "{stderr}"
        );
        assert!(
            check_outputs(&dir).is_subset(&stale),
            "a handled signal left temporaries"
        );
        Checkpoint::read(&dir.join(CHECKPOINT_FILE)).unwrap();
        assert!(dir.join(CASE_FILE).is_file());
    }
    assert!(interrupted >= 3, "only {interrupted} runs were interrupted");
    // Finish, resuming as often as needed (a SIGKILL before the first checkpoint restarts).
    let out = if dir.join(CHECKPOINT_FILE).is_file() {
        ib().args(["resume", dir_s, "--quiet"]).output().unwrap()
    } else {
        ib().args(["run", case, "--out", dir_s, "--quiet"])
            .args(["--checkpoint-every", CHECKPOINT_EVERY])
            .output()
            .unwrap()
    };
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(check_outputs(&dir).is_subset(&stale));
    let (a, b) = (files(Path::new(reference)), files(&dir));
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    for (name, bytes) in &a {
        assert!(
            bytes == &b[name],
            "{name} differs from the uninterrupted run"
        );
    }
}

#[test]
fn resume_without_a_run_says_what_is_missing() {
    let tmp = tempfile::tempdir().unwrap();
    let out = ib()
        .args(["resume", tmp.path().to_str().unwrap()])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(e.contains(CASE_FILE) && e.contains("ib run"), "{e}");
    // A case but no checkpoint.
    std::fs::write(tmp.path().join(CASE_FILE), CASE).unwrap();
    let out = ib()
        .args(["resume", tmp.path().to_str().unwrap()])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(e.contains(CHECKPOINT_FILE), "{e}");
}
