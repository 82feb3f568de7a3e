//! Hostile case files: every shipped case, mutated at random (bytes, number tokens, structure)
//! and fed to the loader and the scene plan; every number of every shipped case replaced by
//! NaN, infinities, -1 and 0; and cases of absurd size. Only errors may come back, with a
//! message that names the field, never a panic or a hang.
//!
//! The mutation test runs `MUTATIONS` proptest cases (or `PROPTEST_CASES`) with a fixed seed (failures are saved to
//! `proptest-regressions/hostile_cases.txt`); each load + plan must finish within
//! `WATCHDOG` seconds.

use ib_run::case::{CaseError, parse};
use ib_run::{Plan, build};
use proptest::prelude::*;

#[path = "../../../tests/support/proptest_config.rs"]
mod proptest_config;
use proptest::sample::Index;
use proptest::test_runner::{FileFailurePersistence, RngSeed};
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::Duration;

/// Mutated files tried by the proptest.
const MUTATIONS: u32 = 1000;
/// `MUTATIONS`, or `PROPTEST_CASES` from the environment for a longer run.
fn cases() -> u32 {
    proptest_config::cases_or_env(MUTATIONS)
}

/// Accepted cases with at most this many cells are also built and take one step.
const BUILD_CELLS: usize = 1 << 15;
/// Longest a load + plan may take before it counts as a hang.
const WATCHDOG: u64 = 20;

/// The shipped cases: (file name, text).
fn shipped() -> Vec<(String, String)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases");
    let mut cases: Vec<(String, String)> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read_to_string(&p).unwrap())
        })
        .collect();
    cases.sort();
    assert!(cases.len() >= 10, "found {} cases in {dir:?}", cases.len());
    cases
}

/// What loading and planning a text gave: `Ok(())`, or the error message. A small case that
/// loads is also built and takes one step (its errors are not reported).
fn load_and_plan(text: String, file: &str) -> Result<(), String> {
    let file = PathBuf::from(file);
    let (tx, rx) = mpsc::channel();
    let worker = std::thread::spawn(move || {
        let out = match parse(&text, &file) {
            Ok(case) => {
                let plan = Plan::new(&case);
                assert!(!format!("{plan}").is_empty());
                if case.grid.cells.iter().product::<usize>() <= BUILD_CELLS {
                    // Errors of the build or the step are answers too; panics are not.
                    match case.dimension() {
                        2 => drop(build::<2>(&case).map(|mut sim| sim.step().map(drop))),
                        _ => drop(build::<3>(&case).map(|mut sim| sim.step().map(drop))),
                    }
                }
                Ok(())
            }
            Err(e) => Err(e.to_string()),
        };
        let _ = tx.send(out);
    });
    match rx.recv_timeout(Duration::from_secs(WATCHDOG)) {
        Ok(out) => {
            worker.join().unwrap();
            out
        }
        Err(mpsc::RecvTimeoutError::Disconnected) => {
            // The worker panicked: re-raise its panic here, with its message.
            std::panic::resume_unwind(worker.join().unwrap_err())
        }
        Err(mpsc::RecvTimeoutError::Timeout) => {
            panic!("loading and planning took more than {WATCHDOG} s (a hang)")
        }
    }
}

/// An error message says more than its `file:line:col:` prefix.
fn assert_explains(message: &str) {
    let rest = message.splitn(4, ':').nth(3).unwrap_or("").trim();
    assert!(
        rest.len() > 5,
        "error message without an explanation: {message:?}"
    );
}

/// Values put in place of numbers.
const HOSTILE: [&str; 16] = [
    "NaN",
    "inf",
    "-inf",
    "-1",
    "-1.0",
    "0",
    "0.0",
    "-0.0",
    "1e308",
    "1e999",
    "1e-320",
    "99999999999999999999999",
    "18446744073709551615",
    "4294967297",
    "1000000000000",
    "3.5",
];

/// Byte ranges of the number literals of `text` outside `//` comments (the shipped cases
/// have no strings with digits in them except names, which are skipped too).
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let (mut i, mut in_comment, mut in_str) = (0, false, false);
    while i < b.len() {
        let c = b[i];
        if in_comment {
            in_comment = c != b'\n';
        } else if in_str {
            in_str = c != b'"';
        } else if c == b'"' {
            in_str = true;
        } else if c == b'/' && b.get(i + 1) == Some(&b'/') {
            in_comment = true;
        } else if (c.is_ascii_digit()
            || (c == b'-' && b.get(i + 1).is_some_and(u8::is_ascii_digit)))
            && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_'))
        {
            let start = i;
            i += 1;
            while i < b.len()
                && (b[i].is_ascii_alphanumeric()
                    || b[i] == b'.'
                    || (matches!(b[i], b'-' | b'+') && matches!(b[i - 1], b'e' | b'E')))
            {
                i += 1;
            }
            out.push((start, i));
            continue;
        }
        i += 1;
    }
    out
}

/// The key of the field a byte offset belongs to: the last `key:` before it.
fn key_before(text: &str, at: usize) -> &str {
    let before = &text[..at];
    let colon = before.rfind(':').expect("a key before every number");
    let head = before[..colon].trim_end();
    let start = head
        .rfind(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .map_or(0, |i| i + 1);
    &head[start..]
}

#[derive(Clone, Debug)]
enum Mutation {
    /// Delete the byte at a position.
    DeleteByte(Index),
    /// Replace the byte at a position by another byte.
    SetByte(Index, u8),
    /// Duplicate a range of bytes (start, length up to 64).
    Duplicate(Index, usize),
    /// Swap two neighbouring digits of a number.
    SwapDigits(Index),
    /// Replace a number literal by a hostile value.
    Number(Index, usize),
    /// Cut the file at a position.
    Truncate(Index),
    /// Delete a whole line.
    DeleteLine(Index),
    /// Duplicate a whole line.
    DuplicateLine(Index),
    /// Insert a structural character (bracket, comma, colon, quote).
    Insert(Index, usize),
    /// Delete the bracketed group that starts at a `(` or `[`.
    DeleteGroup(Index),
    /// Swap two lines.
    SwapLines(Index, Index),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        1 => any::<Index>().prop_map(Mutation::DeleteByte),
        1 => (any::<Index>(), any::<u8>()).prop_map(|(i, b)| Mutation::SetByte(i, b)),
        1 => (any::<Index>(), 1..64usize).prop_map(|(i, n)| Mutation::Duplicate(i, n)),
        1 => any::<Index>().prop_map(Mutation::SwapDigits),
        4 => (any::<Index>(), 0..HOSTILE.len()).prop_map(|(i, v)| Mutation::Number(i, v)),
        1 => any::<Index>().prop_map(Mutation::Truncate),
        1 => any::<Index>().prop_map(Mutation::DeleteLine),
        1 => any::<Index>().prop_map(Mutation::DuplicateLine),
        1 => (any::<Index>(), 0..STRUCTURAL.len()).prop_map(|(i, k)| Mutation::Insert(i, k)),
        1 => any::<Index>().prop_map(Mutation::DeleteGroup),
        1 => (any::<Index>(), any::<Index>()).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
    ]
}

const STRUCTURAL: [&str; 10] = ["(", ")", "[", "]", ",", ":", "\"", "//", "Some(", "x: "];

/// Byte offsets of the line starts of `b`, and its length.
fn line_starts(b: &[u8]) -> Vec<usize> {
    let mut s = vec![0];
    s.extend(
        b.iter()
            .enumerate()
            .filter(|(_, c)| **c == b'\n')
            .map(|(i, _)| i + 1),
    );
    s.push(b.len());
    s
}

fn apply(b: &mut Vec<u8>, m: &Mutation) {
    if b.is_empty() {
        return;
    }
    let n = b.len();
    match m {
        Mutation::DeleteByte(i) => {
            b.remove(i.index(n));
        }
        Mutation::SetByte(i, v) => b[i.index(n)] = *v,
        Mutation::Duplicate(i, len) => {
            let s = i.index(n);
            let part = b[s..(s + len).min(n)].to_vec();
            b.splice(s..s, part);
        }
        Mutation::SwapDigits(i) => {
            let digits: Vec<usize> = (0..n - 1)
                .filter(|&k| b[k].is_ascii_digit() && b[k + 1].is_ascii_digit())
                .collect();
            if !digits.is_empty() {
                let k = digits[i.index(digits.len())];
                b.swap(k, k + 1);
            }
        }
        Mutation::Number(i, v) => {
            let text = String::from_utf8_lossy(b).into_owned();
            let nums = numbers(&text);
            if !nums.is_empty() {
                let (s, e) = nums[i.index(nums.len())];
                b.splice(s..e, HOSTILE[*v].bytes());
            }
        }
        Mutation::Truncate(i) => b.truncate(i.index(n)),
        Mutation::DeleteLine(i) | Mutation::DuplicateLine(i) => {
            let starts = line_starts(b);
            let k = i.index(starts.len() - 1);
            let (s, e) = (starts[k], starts[k + 1]);
            if matches!(m, Mutation::DeleteLine(_)) {
                b.drain(s..e);
            } else {
                let line = b[s..e].to_vec();
                b.splice(e..e, line);
            }
        }
        Mutation::Insert(i, k) => {
            let s = i.index(n + 1);
            b.splice(s..s, STRUCTURAL[*k].bytes());
        }
        Mutation::DeleteGroup(i) => {
            let opens: Vec<usize> = (0..n).filter(|&k| matches!(b[k], b'(' | b'[')).collect();
            if opens.is_empty() {
                return;
            }
            let s = opens[i.index(opens.len())];
            let mut depth = 0i32;
            for e in s..n {
                match b[e] {
                    b'(' | b'[' => depth += 1,
                    b')' | b']' => depth -= 1,
                    _ => {}
                }
                if depth == 0 {
                    b.drain(s..=e);
                    return;
                }
            }
        }
        Mutation::SwapLines(x, y) => {
            let text = String::from_utf8_lossy(b).into_owned();
            let mut lines: Vec<&str> = text.split_inclusive('\n').collect();
            let (p, q) = (x.index(lines.len()), y.index(lines.len()));
            lines.swap(p, q);
            *b = lines.concat().into_bytes();
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: cases(),
        rng_seed: RngSeed::Fixed(0x1b_7e57),
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "proptest-regressions/hostile_cases.txt",
        ))),
        max_shrink_iters: 2000,
        ..ProptestConfig::default()
    })]

    /// A shipped case with one to four random mutations loads and plans, or is refused with an
    /// error that explains itself; never a panic or a hang.
    #[test]
    fn mutated_cases_give_errors_not_panics(
        which in any::<Index>(),
        mutations in prop::collection::vec(mutation(), 1..=4),
    ) {
        let cases = shipped();
        let (name, text) = &cases[which.index(cases.len())];
        let mut bytes = text.clone().into_bytes();
        for m in &mutations {
            apply(&mut bytes, m);
        }
        // The loader takes text; a file that is not UTF-8 is refused when read (tested below).
        let text = String::from_utf8_lossy(&bytes).into_owned();
        if let Err(message) = load_and_plan(text, name) {
            assert_explains(&message);
        }
    }
}

#[test]
fn every_number_of_every_shipped_case_refuses_non_finite_values_naming_the_field() {
    let mut tried = 0;
    for (name, text) in shipped() {
        for (s, e) in numbers(&text) {
            let key = key_before(&text, s);
            for bad in ["NaN", "inf", "-inf", "1e999"] {
                let mutated = format!("{}{bad}{}", &text[..s], &text[e..]);
                let message = load_and_plan(mutated, &name).expect_err(&format!(
                    "{name}: `{key}: {bad}` (was {}) was accepted",
                    &text[s..e]
                ));
                tried += 1;
                assert!(
                    message.contains(&format!("{key}`"))
                        || message.contains(&format!("{key}["))
                        || message.contains(&format!(".{key}")),
                    "{name}: `{key}: {bad}`: the error does not name the field: {message}"
                );
                assert_explains(&message);
            }
        }
    }
    assert!(tried > 400, "only {tried} substitutions");
}

/// The field path of the number at `s..e`, as the error for a NaN there names it.
fn field_of(text: &str, s: usize, e: usize, name: &str) -> String {
    let message = load_and_plan(format!("{}NaN{}", &text[..s], &text[e..]), name).unwrap_err();
    let start = message.find("field `").expect("a field in the message") + "field `".len();
    let len = message[start..].find('`').unwrap();
    message[start..start + len].to_string()
}

#[test]
fn every_number_of_every_shipped_case_takes_minus_one_and_zero_or_names_the_field() {
    let (mut tried, mut refused) = (0, 0);
    for (name, text) in shipped() {
        for (s, e) in numbers(&text) {
            let key = key_before(&text, s);
            let path = field_of(&text, s, e, &name);
            for bad in ["-1", "-1.0", "0", "0.0"] {
                let mutated = format!("{}{bad}{}", &text[..s], &text[e..]);
                tried += 1;
                if let Err(message) = load_and_plan(mutated, &name) {
                    refused += 1;
                    assert_explains(&message);
                    // A check across fields may name the other field, of the same section
                    // (`lower` against `grid.cells`, a `center` against the structure's shape).
                    let section = path.split(['.', '[']).next().unwrap();
                    assert!(
                        message.contains(key) || message.contains(&format!("field `{section}")),
                        "{name}: `{path}: {bad}`: the error names neither the field nor its section: {message}"
                    );
                }
            }
        }
    }
    assert!(
        tried > 400 && refused > tried / 4,
        "{refused} of {tried} refused"
    );
}

#[test]
fn parse_errors_name_the_full_field_path_and_value() {
    let cases = shipped();
    let text = &cases
        .iter()
        .find(|(n, _)| n == "membrane_2d.ron")
        .unwrap()
        .1;
    let check = |from: &str, to: &str, want: &[&str]| {
        let mutated = text.replacen(from, to, 1);
        assert_ne!(&mutated, text, "{from} not in the case");
        let e = load_and_plan(mutated, "membrane_2d.ron").unwrap_err();
        for w in want {
            assert!(e.contains(w), "`{to}`: {e:?} lacks {w:?}");
        }
    };
    check(
        "dt: 1.25e-4",
        "dt: -1.25e-4",
        &["field `time.dt`", "-0.000125", "positive"],
    );
    check("dt: 1.25e-4", "dt: 0", &["field `time.dt`", "positive"]);
    check(
        "cells: [128, 128]",
        "cells: [128, 1e3]",
        &["field `grid.cells[1]`"],
    );
    check(
        "cells: [128, 128]",
        "cells: [-128, 128]",
        &["field `grid.cells[0]`"],
    );
    check(
        "semi_axes: [0.17857142857142858, 0.35]",
        "semi_axes: [0.17857142857142858, NaN]",
        &["field `structures[0].shape.semi_axes[1]`", "NaN", "finite"],
    );
    check(
        "stiffness: 387.06482159948945",
        "stiffness: -inf",
        &[
            "field `structures[0].forces[0].stiffness`",
            "-inf",
            "finite",
        ],
    );
    check(
        "points: 608",
        "points: 2",
        &["structures[0].shape.points", "2", ">= 3"],
    );
    check(
        "interval: 220",
        "interval: 0",
        &["output.interval", "at least 1"],
    );
    // The line and column of the bad value.
    let e = load_and_plan(text.replacen("dt: 1.25e-4", "dt: -1.0", 1), "m.ron").unwrap_err();
    let line = text
        .lines()
        .position(|l| l.contains("dt: 1.25e-4"))
        .unwrap()
        + 1;
    assert!(e.starts_with(&format!("m.ron:{line}:")), "{e}");
}

/// `membrane_2d` with its grid, time and shape lines replaced.
fn membrane_with(from: &str, to: &str) -> String {
    let cases = shipped();
    let text = &cases
        .iter()
        .find(|(n, _)| n == "membrane_2d.ron")
        .unwrap()
        .1;
    let out = text.replacen(from, to, 1);
    assert_ne!(&out, text, "{from} not in the case");
    out
}

#[test]
fn absurd_sizes_are_refused_at_load_with_the_limit() {
    let shape = "Ellipse(center: [0.5, 0.5], semi_axes: [0.17857142857142858, 0.35], points: 608)";
    let sphere3d = |shape: &str| {
        format!(
            r#"Case(name: "s", grid: (cells: [16, 16, 16], lower: [0.0, 0.0, 0.0], upper: [1.0, 1.0, 1.0]),
               fluid: (density: 1.0, viscosity: 0.1, advection: None), time: (dt: 0.01, end_time: 0.1),
               structures: [(name: "b", shape: {shape})])"#
        )
    };
    let tracers =
        |t: &str| membrane_with("    output:", &format!("    tracers: [{t}],\n    output:"));
    let cases = [
        (
            membrane_with("cells: [128, 128]", "cells: [1048576, 1048576]"),
            vec!["grid.cells", "1099511627776 cells", "at most 134217728"],
        ),
        (
            membrane_with("cells: [128, 128]", "cells: [18446744073709551615, 2]"),
            vec!["grid.cells", "more than 2^64"],
        ),
        (
            membrane_with("dt: 1.25e-4", "dt: 5.5e-13"),
            vec!["time.end_time", "1e12 time steps", "at most 1e9"],
        ),
        (
            membrane_with(
                shape,
                "Circle(center: [0.5, 0.5], radius: 0.2, points: 1000000000000)",
            ),
            vec![
                "structures[0].shape",
                "1000000000000 points",
                "at most 16777216",
            ],
        ),
        (
            sphere3d("Sphere(center: [0.5, 0.5, 0.5], radius: 0.2, refinement: 40)"),
            vec!["structures[0].shape.refinement", "40", "at most 10"],
        ),
        (
            tracers(
                "Lattice(lower: [0.1, 0.1], upper: [0.9, 0.9], counts: [4294967296, 4294967296])",
            ),
            vec!["tracers[0]", "at most", "16777216"],
        ),
        (
            tracers("Bursts(start: [0.1, 0.1], end: [0.1, 0.9], points: 10, every: 1e-300)"),
            vec!["tracers[0]", "16777216"],
        ),
        (
            tracers("Line(start: [0.1, 0.1], end: [0.1, 0.9], points: 20000000)"),
            vec!["tracers[0]", "20000000 markers"],
        ),
    ];
    for (text, want) in cases {
        let start = std::time::Instant::now();
        let e = load_and_plan(text, "big.ron").unwrap_err();
        assert!(
            start.elapsed() < Duration::from_secs(2),
            "{e}: took {:?}",
            start.elapsed()
        );
        for w in want {
            assert!(e.contains(w), "{e:?} lacks {w:?}");
        }
    }
}

#[test]
fn a_heart_far_finer_than_the_grid_is_refused_before_it_is_built() {
    let cases = shipped();
    let text = &cases.iter().find(|(n, _)| n == "heart_left.ron").unwrap().1;
    let fine = text.replacen("heart: (", "heart: (\n        spacing: 1e-4,", 1);
    let e = load_and_plan(fine, "heart.ron").unwrap_err();
    // Refused by the point-count estimate (or by the resolution rule h/8 <= spacing).
    assert!(
        e.contains("heart.spacing") && (e.contains("h/8") || e.contains("16777216")),
        "{e}"
    );
    // The resolution rule on its own: a spacing just below h/8 = 0.03125.
    let fine = text.replacen("heart: (", "heart: (\n        spacing: 0.03,", 1);
    let e = load_and_plan(fine, "heart.ron").unwrap_err();
    assert!(e.contains("heart.spacing") && e.contains("h/8"), "{e}");
}

#[test]
fn a_heart_in_a_domain_far_too_small_is_refused_before_it_is_built() {
    let cases = shipped();
    let text = &cases.iter().find(|(n, _)| n == "heart_left.ron").unwrap().1;
    let tiny = text.replacen(
        "upper: [16.0, 16.0, 16.0]",
        "upper: [0.016, 0.016, 0.016]",
        1,
    );
    assert_ne!(&tiny, text);
    let start = std::time::Instant::now();
    let e = load_and_plan(tiny, "heart.ron").unwrap_err();
    assert!(
        start.elapsed() < Duration::from_secs(5),
        "took {:?}",
        start.elapsed()
    );
    assert!(
        e.contains("heart.spacing") && e.contains("points") && e.contains("16777216"),
        "{e}"
    );
}

#[test]
fn a_file_that_is_not_utf8_is_refused_when_read() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.ron");
    std::fs::write(&path, b"Case(name: \"\xff\xfe\")").unwrap();
    let e = ib_run::case::load(&path).unwrap_err();
    assert!(matches!(e, CaseError::Read { .. }), "{e}");
    assert!(e.to_string().contains("bad.ron"), "{e}");
}
