//! The payload's field encoding: a sequence of named, typed, counted fields.
//!
//! ```text
//! field = name_len: u16, name: [u8; name_len] (UTF-8), kind: u8, count: u64, data
//! kind  = 1 (u64: count x 8 bytes) | 2 (f64 bits: count x 8 bytes)
//! ```
//!
//! All integers little endian; an `f64` is its IEEE bits (`to_le_bytes`), so a value reads
//! back bit for bit (NaN payloads and the sign of zero included). The decoder is told which
//! field comes next and refuses any other name, kind or count, so a payload that does not fit
//! the simulation it is restored into is refused with the field's name.

use super::CheckpointError;

const U64: u8 = 1;
const F64: u8 = 2;

fn kind_name(kind: u8) -> &'static str {
    match kind {
        U64 => "u64",
        F64 => "f64",
        _ => "unknown",
    }
}

/// Writes fields into a payload.
#[derive(Debug, Default)]
pub(crate) struct Encoder {
    buf: Vec<u8>,
}

impl Encoder {
    /// The payload so far.
    pub(crate) fn into_bytes(self) -> Vec<u8> {
        self.buf
    }

    fn head(&mut self, name: &str, kind: u8, count: usize) {
        let len = u16::try_from(name.len()).expect("checkpoint field names are short");
        self.buf.extend_from_slice(&len.to_le_bytes());
        self.buf.extend_from_slice(name.as_bytes());
        self.buf.push(kind);
        self.buf.extend_from_slice(&(count as u64).to_le_bytes());
    }

    pub(crate) fn u64s(&mut self, name: &str, v: &[u64]) {
        self.head(name, U64, v.len());
        for x in v {
            self.buf.extend_from_slice(&x.to_le_bytes());
        }
    }

    pub(crate) fn u64(&mut self, name: &str, v: u64) {
        self.u64s(name, &[v]);
    }

    pub(crate) fn f64s(&mut self, name: &str, v: &[f64]) {
        self.head(name, F64, v.len());
        for x in v {
            self.buf.extend_from_slice(&x.to_le_bytes());
        }
    }

    pub(crate) fn f64(&mut self, name: &str, v: f64) {
        self.f64s(name, &[v]);
    }

    /// Points as `D` values each, flattened.
    pub(crate) fn points<const D: usize>(&mut self, name: &str, p: &[[f64; D]]) {
        self.f64s(name, p.as_flattened());
    }
}

/// Reads the fields of a payload in the order they were written.
#[derive(Debug)]
pub(crate) struct Decoder<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> Decoder<'a> {
    pub(crate) fn new(buf: &'a [u8]) -> Self {
        Self { buf, pos: 0 }
    }

    fn take(&mut self, n: usize, field: &str) -> Result<&'a [u8], CheckpointError> {
        let end = self.pos.checked_add(n).filter(|&e| e <= self.buf.len());
        let Some(end) = end else {
            return Err(CheckpointError::Field {
                field: field.to_owned(),
                problem: format!(
                    "the payload ends at byte {} but the field needs {n} more bytes from byte {}",
                    self.buf.len(),
                    self.pos
                ),
            });
        };
        let s = &self.buf[self.pos..end];
        self.pos = end;
        Ok(s)
    }

    fn word(&mut self, field: &str) -> Result<[u8; 8], CheckpointError> {
        Ok(self.take(8, field)?.try_into().expect("8 bytes"))
    }

    /// Reads the head of the next field, which must be `name` of `kind`; returns its count.
    fn head(&mut self, name: &str, kind: u8) -> Result<usize, CheckpointError> {
        let len = u16::from_le_bytes(self.take(2, name)?.try_into().expect("2 bytes"));
        let found = self.take(len as usize, name)?;
        if found != name.as_bytes() {
            return Err(CheckpointError::Field {
                field: name.to_owned(),
                problem: format!(
                    "expected here, found the field `{}` instead",
                    String::from_utf8_lossy(found)
                ),
            });
        }
        let k = self.take(1, name)?[0];
        if k != kind {
            return Err(CheckpointError::Field {
                field: name.to_owned(),
                problem: format!(
                    "holds {} values, expected {}",
                    kind_name(k),
                    kind_name(kind)
                ),
            });
        }
        let count = u64::from_le_bytes(self.word(name)?);
        usize::try_from(count).map_err(|_| CheckpointError::Field {
            field: name.to_owned(),
            problem: format!("count {count} does not fit in memory"),
        })
    }

    fn count(
        &mut self,
        name: &str,
        kind: u8,
        expected: Option<usize>,
    ) -> Result<usize, CheckpointError> {
        let n = self.head(name, kind)?;
        match expected {
            Some(e) if e != n => Err(CheckpointError::Field {
                field: name.to_owned(),
                problem: format!("holds {n} values, this simulation has {e}"),
            }),
            _ => Ok(n),
        }
    }

    pub(crate) fn u64s(
        &mut self,
        name: &str,
        expected: Option<usize>,
    ) -> Result<Vec<u64>, CheckpointError> {
        let n = self.count(name, U64, expected)?;
        let bytes = self.take(n.saturating_mul(8), name)?;
        Ok(bytes
            .chunks_exact(8)
            .map(|c| u64::from_le_bytes(c.try_into().expect("8 bytes")))
            .collect())
    }

    pub(crate) fn u64(&mut self, name: &str) -> Result<u64, CheckpointError> {
        Ok(self.u64s(name, Some(1))?[0])
    }

    /// Reads `name` into `out`, which must have exactly as many values.
    pub(crate) fn f64s_into(&mut self, name: &str, out: &mut [f64]) -> Result<(), CheckpointError> {
        self.count(name, F64, Some(out.len()))?;
        let bytes = self.take(out.len() * 8, name)?;
        for (o, c) in out.iter_mut().zip(bytes.chunks_exact(8)) {
            *o = f64::from_le_bytes(c.try_into().expect("8 bytes"));
        }
        Ok(())
    }

    /// Reads `name`, of any length.
    pub(crate) fn f64s(&mut self, name: &str) -> Result<Vec<f64>, CheckpointError> {
        let n = self.count(name, F64, None)?;
        let bytes = self.take(n.saturating_mul(8), name)?;
        Ok(bytes
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
            .collect())
    }

    pub(crate) fn f64(&mut self, name: &str) -> Result<f64, CheckpointError> {
        let mut v = [0.0];
        self.f64s_into(name, &mut v)?;
        Ok(v[0])
    }

    /// Reads points into `out`, which must have exactly as many.
    pub(crate) fn points_into<const D: usize>(
        &mut self,
        name: &str,
        out: &mut [[f64; D]],
    ) -> Result<(), CheckpointError> {
        self.f64s_into(name, out.as_flattened_mut())
    }

    /// Reads points, any number of them (the count must be a multiple of `D`).
    pub(crate) fn points<const D: usize>(
        &mut self,
        name: &str,
    ) -> Result<Vec<[f64; D]>, CheckpointError> {
        let flat = self.f64s(name)?;
        if flat.len() % D != 0 {
            return Err(CheckpointError::Field {
                field: name.to_owned(),
                problem: format!(
                    "{} values are not whole points of {D} coordinates",
                    flat.len()
                ),
            });
        }
        Ok(flat
            .chunks_exact(D)
            .map(|c| std::array::from_fn(|d| c[d]))
            .collect())
    }

    /// Refuses bytes left after the last field.
    pub(crate) fn finish(self) -> Result<(), CheckpointError> {
        if self.pos == self.buf.len() {
            Ok(())
        } else {
            Err(CheckpointError::Field {
                field: "(end of payload)".into(),
                problem: format!(
                    "{} bytes follow the last field the simulation reads",
                    self.buf.len() - self.pos
                ),
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_round_trip_bit_for_bit_and_misfits_are_named() {
        let mut e = Encoder::default();
        e.u64("step", 7);
        e.f64s("u", &[-0.0, f64::NAN, 1.0 / 3.0]);
        e.points("x", &[[1.0, 2.0], [3.0, 4.0]]);
        let bytes = e.into_bytes();
        let mut d = Decoder::new(&bytes);
        assert_eq!(d.u64("step").unwrap(), 7);
        let u = d.f64s("u").unwrap();
        assert_eq!(u[0].to_bits(), (-0.0f64).to_bits());
        assert_eq!(u[1].to_bits(), f64::NAN.to_bits());
        assert_eq!(u[2], 1.0 / 3.0);
        let mut x = [[0.0; 2]; 2];
        d.points_into("x", &mut x).unwrap();
        assert_eq!(x, [[1.0, 2.0], [3.0, 4.0]]);
        d.finish().unwrap();

        let mut d = Decoder::new(&bytes);
        let e = d.u64("t").unwrap_err().to_string();
        assert!(e.contains("`t`") && e.contains("`step`"), "{e}");
        let mut d = Decoder::new(&bytes);
        d.u64("step").unwrap();
        let e = d.f64s_into("u", &mut [0.0; 4]).unwrap_err().to_string();
        assert!(e.contains("holds 3 values, this simulation has 4"), "{e}");
        // Cut inside the second field's head (the first field takes 23 bytes).
        let mut d = Decoder::new(&bytes[..30]);
        d.u64("step").unwrap();
        assert!(
            d.f64s("u")
                .unwrap_err()
                .to_string()
                .contains("payload ends")
        );
    }
}
