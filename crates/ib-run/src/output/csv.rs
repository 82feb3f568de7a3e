//! `DIR/diagnostics.csv`: one row of numbers per output interval, under a header.

use std::io;
use std::path::{Path, PathBuf};

use super::atomic::write_atomic;
use super::format_f64;

/// A CSV table of diagnostics, kept in memory and rewritten atomically on each
/// [`flush`](Self::flush).
///
/// Values are written in their shortest form that parses back to the same `f64` (integers
/// such as the step number as plain integers, `12`; very small or large magnitudes in
/// exponent form, `1.5e-7`; `NaN`, `inf`, `-inf` as such), so [`read_csv`] recovers every
/// value bit for bit. Column names containing `,` or `"` are quoted as in RFC 4180.
#[derive(Clone, Debug)]
pub struct DiagnosticsCsv {
    path: PathBuf,
    header: Vec<String>,
    values: Vec<f64>,
    text: String,
}

impl DiagnosticsCsv {
    /// A table with the given column names and no rows, to be written to `path`. Nothing is
    /// written until [`flush`](Self::flush); see [`create`](Self::create) to write the header
    /// at once.
    ///
    /// # Panics
    ///
    /// If there are no columns, two columns share a name, or a name contains a control
    /// character (such as a line break).
    #[track_caller]
    pub fn new<S: Into<String>>(
        path: impl Into<PathBuf>,
        header: impl IntoIterator<Item = S>,
    ) -> Self {
        Self::empty(path.into(), header.into_iter().map(Into::into).collect())
    }

    /// A table with the given column names, written to `path` at once (header only).
    ///
    /// # Errors
    ///
    /// Any I/O error of the atomic write.
    ///
    /// # Panics
    ///
    /// If there are no columns, two columns share a name, or a name contains a control
    /// character (such as a line break).
    #[track_caller]
    pub fn create<S: Into<String>>(
        path: impl Into<PathBuf>,
        header: impl IntoIterator<Item = S>,
    ) -> io::Result<Self> {
        let csv = Self::new(path, header);
        csv.flush()?;
        Ok(csv)
    }

    /// Continues the table of an earlier run after a restart: reads `path` if it exists and
    /// keeps the rows for which `keep` is true (typically those up to the restart time), or
    /// starts an empty table if there is no file. The file is rewritten at once.
    ///
    /// # Errors
    ///
    /// [`io::ErrorKind::InvalidData`] if the file's header is not `header` or the file does
    /// not parse (see [`read_csv`]); any other I/O error of reading or writing.
    ///
    /// # Panics
    ///
    /// As [`create`](Self::create), for a bad `header`.
    #[track_caller]
    pub fn resume<S: Into<String>>(
        path: impl Into<PathBuf>,
        header: impl IntoIterator<Item = S>,
        mut keep: impl FnMut(&[f64]) -> bool,
    ) -> io::Result<Self> {
        let mut csv = Self::new(path, header);
        match read_csv(&csv.path) {
            Ok((old_header, rows)) => {
                if old_header != csv.header {
                    return Err(io::Error::new(
                        io::ErrorKind::InvalidData,
                        format!(
                            "{}: columns {old_header:?} differ from the expected {:?}",
                            csv.path.display(),
                            csv.header
                        ),
                    ));
                }
                for row in rows.iter().filter(|r| keep(r)) {
                    csv.push_row(row);
                }
            }
            Err(e) if e.kind() == io::ErrorKind::NotFound => {}
            Err(e) => return Err(e),
        }
        csv.flush()?;
        Ok(csv)
    }

    /// A table with the header line formatted and no rows; nothing written.
    #[track_caller]
    fn empty(path: PathBuf, header: Vec<String>) -> Self {
        assert!(!header.is_empty(), "a diagnostics table needs columns");
        for (i, name) in header.iter().enumerate() {
            assert!(
                !name.chars().any(char::is_control),
                "column name {name:?} contains a control character"
            );
            assert!(
                !header[..i].contains(name),
                "two columns are named `{name}`"
            );
        }
        let mut text = String::new();
        for (i, name) in header.iter().enumerate() {
            if i > 0 {
                text.push(',');
            }
            if name.contains([',', '"']) {
                text.push('"');
                text.push_str(&name.replace('"', "\"\""));
                text.push('"');
            } else {
                text.push_str(name);
            }
        }
        text.push('\n');
        Self {
            path,
            header,
            values: Vec::new(),
            text,
        }
    }

    /// The file the table is written to.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The column names.
    pub fn header(&self) -> &[String] {
        &self.header
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.values.len() / self.header.len()
    }

    /// Whether the table has no rows.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// The rows, oldest first.
    pub fn rows(&self) -> impl Iterator<Item = &[f64]> {
        self.values.chunks_exact(self.header.len())
    }

    /// Appends a row in memory; [`flush`](Self::flush) writes it out.
    ///
    /// # Panics
    ///
    /// If `row` does not have one value per column.
    #[track_caller]
    pub fn push_row(&mut self, row: &[f64]) {
        assert_eq!(
            row.len(),
            self.header.len(),
            "a diagnostics row has {} values; the table has {} columns",
            row.len(),
            self.header.len()
        );
        self.values.extend_from_slice(row);
        for (i, &v) in row.iter().enumerate() {
            if i > 0 {
                self.text.push(',');
            }
            self.text.push_str(&format_f64(v));
        }
        self.text.push('\n');
    }

    /// Rewrites the whole file atomically with the header and every row so far.
    ///
    /// # Errors
    ///
    /// Any I/O error of the atomic write; the rows stay in memory for the next flush.
    pub fn flush(&self) -> io::Result<()> {
        write_atomic(&self.path, self.text.as_bytes())
    }
}

/// Reads a CSV file of a header line and rows of numbers, such as `diagnostics.csv`.
///
/// Header fields may be quoted (RFC 4180, without line breaks inside quotes); values are
/// parsed with [`str::parse::<f64>`] after trimming spaces, so `NaN` and `inf` are accepted.
/// Blank lines are skipped. Returns the column names and the rows.
///
/// # Errors
///
/// The error of reading the file; [`io::ErrorKind::InvalidData`] (with the line number) if the
/// file is empty, a field is not a number, a quote is unterminated, or a row does not have
/// one value per column.
pub fn read_csv(path: &Path) -> io::Result<(Vec<String>, Vec<Vec<f64>>)> {
    let text = std::fs::read_to_string(path)?;
    let bad = |line: usize, msg: String| {
        io::Error::new(
            io::ErrorKind::InvalidData,
            format!("{}:{line}: {msg}", path.display()),
        )
    };
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l))
        .filter(|(_, l)| !l.trim().is_empty());
    let (first, header_line) = lines
        .next()
        .ok_or_else(|| bad(1, "no header line".into()))?;
    let header = split_fields(header_line).map_err(|msg| bad(first, msg))?;
    let mut rows = Vec::new();
    for (no, line) in lines {
        let fields = split_fields(line).map_err(|msg| bad(no, msg))?;
        if fields.len() != header.len() {
            return Err(bad(
                no,
                format!("{} fields, expected {}", fields.len(), header.len()),
            ));
        }
        let row = fields
            .iter()
            .map(|f| {
                f.trim()
                    .parse::<f64>()
                    .map_err(|_| bad(no, format!("`{f}` is not a number")))
            })
            .collect::<io::Result<Vec<f64>>>()?;
        rows.push(row);
    }
    Ok((header, rows))
}

/// Splits one CSV line into fields, undoing RFC 4180 quoting.
fn split_fields(line: &str) -> Result<Vec<String>, String> {
    let mut fields = Vec::new();
    let mut field = String::new();
    let mut chars = line.chars().peekable();
    let mut quoted = false;
    let mut was_quoted = false;
    while let Some(c) = chars.next() {
        match (quoted, c) {
            (true, '"') if chars.peek() == Some(&'"') => {
                chars.next();
                field.push('"');
            }
            (true, '"') => quoted = false,
            (true, c) => field.push(c),
            (false, '"') if field.is_empty() && !was_quoted => {
                quoted = true;
                was_quoted = true;
            }
            (false, ',') => {
                fields.push(std::mem::take(&mut field));
                was_quoted = false;
            }
            (false, c) => field.push(c),
        }
    }
    if quoted {
        return Err("unterminated quote".into());
    }
    fields.push(field);
    Ok(fields)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoted_fields_split_back() {
        assert_eq!(
            split_fields("step,\"a,b\",\"say \"\"hi\"\"\"").unwrap(),
            ["step", "a,b", "say \"hi\""]
        );
        assert!(split_fields("\"open").is_err());
    }
}
