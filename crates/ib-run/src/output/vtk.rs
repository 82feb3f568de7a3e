//! The shared core of the VTK XML writers: XML escaping, and binary arrays in an appended
//! section (`format="appended"`, `encoding="raw"`, little endian, `header_type="UInt64"`).
//!
//! A file is an XML head that names each `DataArray` with the byte offset of its block, then
//! `<AppendedData encoding="raw">_` followed by the blocks. A block is the byte count of the
//! array as a little-endian `u64`, then the values. Offsets count from the byte after `_`.
//! All sizes are known before any data is written, so the head is written first and the data
//! are streamed straight into the file, with no copy of the arrays in memory.

use std::fmt::Write as _;
use std::io::{self, Write};
use std::path::Path;

use super::atomic::write_atomic_with;

/// The first line of every VTK XML file written here.
pub(super) const XML_DECLARATION: &str = "<?xml version=\"1.0\"?>\n";

/// Escapes `s` for use inside a double-quoted XML attribute.
pub(super) fn escape_attr(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            '\t' => out.push_str("&#9;"),
            c => out.push(c),
        }
    }
    out
}

/// The values of one appended array, in the order VTK expects them.
pub(super) enum Data<'a> {
    /// `Float64` cell data of a structured grid of `n` cells (`n[2] = 1` in 2D), stored in
    /// C order (last axis fastest) and written in VTK order (x fastest). One tuple per cell,
    /// one entry per component; `None` components are written as 0.
    Cells {
        /// Cells per axis.
        n: [usize; 3],
        /// The components, each a field in C order.
        components: Vec<Option<&'a [f64]>>,
    },
    /// `Float64` tuples of `dim` values each, padded with zeros to `width` values.
    Padded {
        /// The tuples, concatenated.
        values: &'a [f64],
        /// Values per tuple in `values`.
        dim: usize,
        /// Values per tuple in the file (at least `dim`).
        width: usize,
    },
    /// `Int64` values.
    Indices(&'a [usize]),
    /// `Int64` values `stride, 2 stride, ..., count stride`: the end offsets of `count` cells
    /// of `stride` points each.
    Offsets {
        /// Number of cells.
        count: usize,
        /// Points per cell.
        stride: usize,
    },
}

impl Data<'_> {
    /// The VTK type name of the values.
    fn type_name(&self) -> &'static str {
        match self {
            Data::Cells { .. } | Data::Padded { .. } => "Float64",
            Data::Indices(_) | Data::Offsets { .. } => "Int64",
        }
    }

    /// Values per tuple.
    fn components(&self) -> usize {
        match self {
            Data::Cells { components, .. } => components.len(),
            Data::Padded { width, .. } => *width,
            Data::Indices(_) | Data::Offsets { .. } => 1,
        }
    }

    /// Number of values (tuples times components); every value takes 8 bytes.
    fn len(&self) -> usize {
        match self {
            Data::Cells { n, components } => n.iter().product::<usize>() * components.len(),
            Data::Padded { values, dim, width } => values.len() / dim * width,
            Data::Indices(v) => v.len(),
            Data::Offsets { count, .. } => *count,
        }
    }

    /// Streams the values into `sink`.
    fn write(&self, sink: &mut Sink<'_>) -> io::Result<()> {
        match self {
            Data::Cells { n, components } => {
                let [nx, ny, nz] = *n;
                for k in 0..nz {
                    for j in 0..ny {
                        for i in 0..nx {
                            let src = (i * ny + j) * nz + k;
                            for c in components {
                                sink.put(c.map_or(0.0, |c| c[src]).to_le_bytes())?;
                            }
                        }
                    }
                }
            }
            Data::Padded { values, dim, width } => {
                for tuple in values.chunks_exact(*dim) {
                    for &v in tuple {
                        sink.put(v.to_le_bytes())?;
                    }
                    for _ in *dim..*width {
                        sink.put(0.0f64.to_le_bytes())?;
                    }
                }
            }
            Data::Indices(v) => {
                for &i in *v {
                    sink.put(to_i64(i).to_le_bytes())?;
                }
            }
            Data::Offsets { count, stride } => {
                for c in 1..=*count {
                    sink.put(to_i64(c * stride).to_le_bytes())?;
                }
            }
        }
        Ok(())
    }
}

/// An index as a VTK `Int64`.
fn to_i64(i: usize) -> i64 {
    i64::try_from(i).expect("index does not fit in a VTK Int64")
}

/// A small buffer in front of the output, so that values are not written one call each.
pub(super) struct Sink<'w> {
    w: &'w mut dyn Write,
    buf: Vec<u8>,
    bytes: u64,
}

impl Sink<'_> {
    /// Size at which the buffer is handed to the writer.
    const CHUNK: usize = 1 << 15;

    /// Appends the 8 bytes of one value.
    fn put(&mut self, bytes: [u8; 8]) -> io::Result<()> {
        self.buf.extend_from_slice(&bytes);
        if self.buf.len() >= Self::CHUNK {
            self.drain()?;
        }
        Ok(())
    }

    /// Hands the buffered bytes to the writer.
    fn drain(&mut self) -> io::Result<()> {
        self.w.write_all(&self.buf)?;
        self.bytes += self.buf.len() as u64;
        self.buf.clear();
        Ok(())
    }
}

/// A VTK XML document under construction: the head as text, the arrays to append.
pub(super) struct Document<'a> {
    head: String,
    arrays: Vec<Data<'a>>,
    offset: u64,
}

impl<'a> Document<'a> {
    /// Starts a file of the given VTK data set type (`ImageData`, `PolyData`).
    pub(super) fn new(kind: &str) -> Self {
        let mut head = String::from(XML_DECLARATION);
        let _ = writeln!(
            head,
            "<VTKFile type=\"{kind}\" version=\"1.0\" byte_order=\"LittleEndian\" \
             header_type=\"UInt64\">"
        );
        Self {
            head,
            arrays: Vec::new(),
            offset: 0,
        }
    }

    /// Appends a line of XML at the given indentation (two spaces a level).
    pub(super) fn line(&mut self, indent: usize, text: &str) {
        for _ in 0..indent {
            self.head.push_str("  ");
        }
        self.head.push_str(text);
        self.head.push('\n');
    }

    /// Adds a `DataArray` element for `data`, named `name` (unescaped) if given, and queues
    /// its values for the appended section.
    pub(super) fn array(&mut self, indent: usize, name: Option<&str>, data: Data<'a>) {
        let mut tag = format!("<DataArray type=\"{}\"", data.type_name());
        if let Some(name) = name {
            let _ = write!(tag, " Name=\"{}\"", escape_attr(name));
        }
        let _ = write!(
            tag,
            " NumberOfComponents=\"{}\" format=\"appended\" offset=\"{}\"/>",
            data.components(),
            self.offset
        );
        self.line(indent, &tag);
        self.offset += 8 + 8 * data.len() as u64;
        self.arrays.push(data);
    }

    /// Closes the document and writes it to `path` atomically.
    pub(super) fn write(mut self, path: &Path) -> io::Result<()> {
        self.line(1, "<AppendedData encoding=\"raw\">");
        self.head.push_str("    _");
        let total = self.offset;
        write_atomic_with(path, |w| {
            w.write_all(self.head.as_bytes())?;
            let mut sink = Sink {
                w,
                buf: Vec::with_capacity(Sink::CHUNK + 8),
                bytes: 0,
            };
            for data in &self.arrays {
                sink.put((8 * data.len() as u64).to_le_bytes())?;
                data.write(&mut sink)?;
            }
            sink.drain()?;
            assert_eq!(
                sink.bytes, total,
                "appended data size differs from its layout"
            );
            sink.w.write_all(b"\n  </AppendedData>\n</VTKFile>\n")
        })
    }
}

/// The first name that occurs twice in `names`, if any.
pub(super) fn duplicate_name<'n>(names: impl Iterator<Item = &'n str>) -> Option<&'n str> {
    let mut seen = std::collections::HashSet::new();
    names.into_iter().find(|n| !seen.insert(*n))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn attributes_are_escaped() {
        assert_eq!(escape_attr("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&apos;");
        assert_eq!(escape_attr("plain_name"), "plain_name");
    }

    #[test]
    fn offsets_are_end_offsets() {
        let data = Data::Offsets {
            count: 3,
            stride: 2,
        };
        let mut out = Vec::new();
        let mut sink = Sink {
            w: &mut out,
            buf: Vec::new(),
            bytes: 0,
        };
        data.write(&mut sink).unwrap();
        sink.drain().unwrap();
        let v: Vec<i64> = out
            .chunks_exact(8)
            .map(|b| i64::from_le_bytes(b.try_into().unwrap()))
            .collect();
        assert_eq!(v, [2, 4, 6]);
    }
}
