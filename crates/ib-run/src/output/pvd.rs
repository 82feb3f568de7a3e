//! ParaView collection files (`.pvd`): the time index of a series of VTK files.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io;
use std::path::{Path, PathBuf};

use super::atomic::write_atomic;
use super::format_f64;
use super::vtk::{XML_DECLARATION, escape_attr};

/// One data set of a time series: the time and the file, relative to the `.pvd` file.
#[derive(Clone, Debug, PartialEq)]
pub struct PvdEntry {
    /// Simulation time of the data set.
    pub time: f64,
    /// Path of the data set relative to the directory of the `.pvd` file, with `/` separators
    /// (for example `fluid/fluid_000010.vti`).
    pub file: String,
}

/// The `.pvd` indices of the time series of one output directory.
///
/// Each series (`fluid`, a structure's name, `tracers`) has its own file `DIR/SERIES.pvd`.
/// [`add`](Self::add) appends an entry and rewrites that file atomically at once, so a run
/// that is interrupted still leaves a valid index of everything written so far.
#[derive(Clone, Debug)]
pub struct PvdCollection {
    dir: PathBuf,
    series: BTreeMap<String, Vec<PvdEntry>>,
}

impl PvdCollection {
    /// An empty collection for the directory `dir`. Nothing is written until an entry is added.
    pub fn new(dir: impl Into<PathBuf>) -> Self {
        Self {
            dir: dir.into(),
            series: BTreeMap::new(),
        }
    }

    /// The output directory.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// The path of the index of `series`: `DIR/SERIES.pvd`.
    pub fn pvd_path(&self, series: &str) -> PathBuf {
        self.dir.join(format!("{series}.pvd"))
    }

    /// The entries of `series` so far, in time order (empty for an unknown series).
    pub fn entries(&self, series: &str) -> &[PvdEntry] {
        self.series.get(series).map_or(&[], Vec::as_slice)
    }

    /// The names of the series that have entries or were resumed, in sorted order.
    pub fn series_names(&self) -> impl Iterator<Item = &str> {
        self.series.keys().map(String::as_str)
    }

    /// Records that `file` (relative to [`dir`](Self::dir)) holds `series` at `time`, and
    /// rewrites `DIR/SERIES.pvd` atomically.
    ///
    /// # Errors
    ///
    /// [`io::ErrorKind::InvalidInput`] if `series` is not a plain file name (empty, `.`, `..`,
    /// or containing a path separator), `file` is empty or absolute, or `time` is not finite or
    /// not later than the series' last entry (ParaView needs distinct, ordered times). Any I/O
    /// error of the write; the entry is then not recorded.
    pub fn add(&mut self, series: &str, time: f64, file: impl Into<String>) -> io::Result<()> {
        check_series_name(series)?;
        let file = file.into();
        if file.is_empty() || Path::new(&file).is_absolute() {
            return Err(invalid(format!(
                "series `{series}`: data set file `{file}` must be a non-empty relative path"
            )));
        }
        if !time.is_finite() {
            return Err(invalid(format!(
                "series `{series}`: time {time} is not finite"
            )));
        }
        let path = self.pvd_path(series);
        let entries = self.series.entry(series.to_owned()).or_default();
        if let Some(last) = entries.last().filter(|last| time <= last.time) {
            return Err(invalid(format!(
                "series `{series}`: time {time} is not after the last entry's time {}",
                last.time
            )));
        }
        entries.push(PvdEntry { time, file });
        let result = write_atomic(&path, pvd_text(entries).as_bytes());
        if result.is_err() {
            entries.pop();
        }
        result
    }

    /// Continues `series` after a restart at time `until`: reads `DIR/SERIES.pvd` if it
    /// exists, keeps its entries with `time <= until` (later ones belong to the abandoned part
    /// of the earlier run), rewrites the file atomically and returns the number of entries
    /// kept. Without a file the series starts empty and nothing is written.
    ///
    /// # Errors
    ///
    /// [`io::ErrorKind::InvalidInput`] for a bad series name as in [`add`](Self::add); any
    /// error of [`read_pvd`] or of the write.
    pub fn resume(&mut self, series: &str, until: f64) -> io::Result<usize> {
        check_series_name(series)?;
        let path = self.pvd_path(series);
        let mut entries = match read_pvd(&path) {
            Ok(e) => e,
            Err(e) if e.kind() == io::ErrorKind::NotFound => Vec::new(),
            Err(e) => return Err(e),
        };
        if path.exists() {
            entries.retain(|e| e.time <= until);
            write_atomic(&path, pvd_text(&entries).as_bytes())?;
        }
        let kept = entries.len();
        self.series.insert(series.to_owned(), entries);
        Ok(kept)
    }
}

/// An [`io::ErrorKind::InvalidInput`] error.
fn invalid(msg: String) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidInput, msg)
}

/// A series name becomes a file name in the output directory: no separators, no `.`/`..`.
fn check_series_name(series: &str) -> io::Result<()> {
    let bad =
        series.is_empty() || series == "." || series == ".." || series.contains(['/', '\\', '\0']);
    if bad {
        return Err(invalid(format!(
            "series name `{series}` is not a plain file name"
        )));
    }
    Ok(())
}

/// The text of a `.pvd` file listing `entries`.
fn pvd_text(entries: &[PvdEntry]) -> String {
    let mut s = String::from(XML_DECLARATION);
    s.push_str("<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
    s.push_str("  <Collection>\n");
    for e in entries {
        let _ = writeln!(
            s,
            "    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>",
            format_f64(e.time),
            escape_attr(&e.file)
        );
    }
    s.push_str("  </Collection>\n</VTKFile>\n");
    s
}

/// Reads the entries of a `.pvd` file: every `DataSet` element's `timestep` and `file`.
///
/// This is a small reader for the files [`PvdCollection`] writes (and others of the same
/// shape), not a general XML parser.
///
/// # Errors
///
/// The error of reading the file; [`io::ErrorKind::InvalidData`] if a `DataSet` element lacks
/// its `timestep` or `file` attribute, or the time is not a number.
pub fn read_pvd(path: &Path) -> io::Result<Vec<PvdEntry>> {
    let text = std::fs::read_to_string(path)?;
    let bad = |msg: String| io::Error::new(io::ErrorKind::InvalidData, msg);
    let mut entries = Vec::new();
    let mut rest = text.as_str();
    while let Some(start) = rest.find("<DataSet") {
        let tail = &rest[start + "<DataSet".len()..];
        let end = tail
            .find('>')
            .ok_or_else(|| bad(format!("{}: unterminated DataSet", path.display())))?;
        let attrs = parse_attributes(&tail[..end]);
        let get = |key: &str| {
            attrs
                .iter()
                .find(|(k, _)| k == key)
                .map(|(_, v)| v.clone())
                .ok_or_else(|| bad(format!("{}: DataSet without `{key}`", path.display())))
        };
        let t = get("timestep")?;
        let time = t
            .trim()
            .parse()
            .map_err(|_| bad(format!("{}: bad timestep `{t}`", path.display())))?;
        entries.push(PvdEntry {
            time,
            file: get("file")?,
        });
        rest = &tail[end..];
    }
    Ok(entries)
}

/// The `key="value"` (or `key='value'`) pairs of the inside of a tag, values unescaped.
fn parse_attributes(mut s: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    while let Some(eq) = s.find('=') {
        let key = s[..eq].trim().to_owned();
        let after = s[eq + 1..].trim_start();
        let Some(quote) = after.chars().next().filter(|c| *c == '"' || *c == '\'') else {
            break;
        };
        let Some(close) = after[1..].find(quote) else {
            break;
        };
        out.push((key, unescape(&after[1..1 + close])));
        s = &after[close + 2..];
    }
    out
}

/// Replaces the XML character references that [`escape_attr`] produces (and numeric ones).
fn unescape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    let mut rest = s;
    while let Some(amp) = rest.find('&') {
        out.push_str(&rest[..amp]);
        let tail = &rest[amp..];
        let Some(semi) = tail.find(';') else {
            out.push_str(tail);
            return out;
        };
        let entity = &tail[1..semi];
        let c = match entity {
            "amp" => Some('&'),
            "lt" => Some('<'),
            "gt" => Some('>'),
            "quot" => Some('"'),
            "apos" => Some('\''),
            _ => entity
                .strip_prefix("#x")
                .map(|h| u32::from_str_radix(h, 16))
                .or_else(|| entity.strip_prefix('#').map(str::parse))
                .and_then(Result::ok)
                .and_then(char::from_u32),
        };
        match c {
            Some(c) => out.push(c),
            None => out.push_str(&tail[..=semi]),
        }
        rest = &tail[semi + 1..];
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escaping_round_trips() {
        let s = "a&b <c> \"d\" 'e'\tf";
        assert_eq!(unescape(&escape_attr(s)), s);
    }

    #[test]
    fn bad_series_names_are_rejected() {
        let mut pvd = PvdCollection::new("/nonexistent-dir-never-written");
        for name in ["", ".", "..", "a/b", "a\\b"] {
            let err = pvd.add(name, 0.0, "x.vti").unwrap_err();
            assert_eq!(err.kind(), io::ErrorKind::InvalidInput, "{name}");
        }
    }
}
