//! Checkpoints: the complete evolving state of a run, in a versioned, checksummed binary file
//! from which a run continues bit-identically.
//!
//! # File format (version 2)
//!
//! ```text
//! offset  size  field
//!      0     8  magic  b"ib-ckpt\0"
//!      8     4  format version, u32            (FORMAT_VERSION)
//!     12     4  dimension D, u32               (2 or 3)
//!     16     8  case hash, u64                 (case_hash of the case that was run)
//!     24     8  payload length in bytes, u64
//!     32     4  CRC-32 (IEEE) of the payload
//!     36     4  CRC-32 (IEEE) of bytes 0..36   (the header itself)
//!     40     .  payload: named, typed, counted fields (see `codec`)
//! ```
//!
//! All integers are little endian and every `f64` is stored as its IEEE bits, so a restored
//! value is the saved value bit for bit. Reading checks, in order: the magic (is this a
//! checkpoint at all), the header's checksum (a damaged header is reported as damage, not as
//! a different case), the version, the payload's length and checksum; restoring checks the
//! dimension, the case hash and then every field by name, kind and count.
//!
//! # What a checkpoint holds, and why a restart is exact
//!
//! A restart rebuilds the simulation from the same case (deterministically: the same grid,
//! solver plans, structures, force models, source self-responses) and overwrites every piece
//! of state that a step reads or that the outputs report (see `Simulation::save_state`):
//! the step count and time; the fluid's `u^n`, `p^{n-1/2}` and Adams–Bashforth history
//! (`N(u^{n-1})`, `dt_prev`); every body's `X^n` and last half-step positions, with their
//! penalty ghosts `(Y^n, V^n)`; the tracer markers, the next burst of each release and the
//! dropped count; every source's last two strengths and Windkessel pressure; every meter's
//! current flux and integrated volume; every cavity's external-sink volume; the last step
//! report and stage counts; and, for the driver, the diagnostics rows written so far and the
//! checkpoint interval. Nothing else evolves: force models and time functions are pure
//! functions of `(X, t)` (their clock is `t = step dt`), the solvers keep no state between
//! steps that changes their results, and the per-step workspaces are overwritten before they
//! are read. The time loop after a
//! restart therefore executes the same floating-point operations on the same bits as the
//! uninterrupted run.

mod codec;

pub(crate) use codec::{Decoder, Encoder};

use crate::case::Case;
use crate::output::write_atomic;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// The checkpoint file of an output directory: `DIR/checkpoint.ibck`.
pub const CHECKPOINT_FILE: &str = "checkpoint.ibck";

/// The case file `ib run` keeps beside its outputs, which `ib resume` reads: `DIR/case.ron`.
pub const CASE_FILE: &str = "case.ron";

/// The format version this build writes and reads.
pub const FORMAT_VERSION: u32 = 2;

const MAGIC: [u8; 8] = *b"ib-ckpt\0";
const HEADER_LEN: usize = 40;

/// Why a checkpoint cannot be read or restored.
#[derive(Debug, Error)]
pub enum CheckpointError {
    /// The file could not be read.
    #[error("reading {path}: {source}")]
    Read {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// The file does not start with the checkpoint magic.
    #[error("not an ib checkpoint: the file does not start with the magic bytes \"ib-ckpt\\0\"")]
    NotACheckpoint,
    /// The file is shorter than its header says.
    #[error("truncated checkpoint: {found} bytes, the header says {expected}")]
    Truncated {
        /// Bytes the header and payload length call for.
        expected: u64,
        /// Bytes in the file.
        found: u64,
    },
    /// The header's checksum does not match.
    #[error(
        "corrupted checkpoint header: CRC-32 {computed:#010x} of bytes 0..36, the header stores {stored:#010x}"
    )]
    CorruptHeader {
        /// Stored checksum.
        stored: u32,
        /// Checksum of the bytes read.
        computed: u32,
    },
    /// The payload's checksum does not match.
    #[error(
        "corrupted checkpoint: the payload's CRC-32 is {computed:#010x}, the header stores {stored:#010x}"
    )]
    CorruptPayload {
        /// Stored checksum.
        stored: u32,
        /// Checksum of the bytes read.
        computed: u32,
    },
    /// The file was written in another format version.
    #[error(
        "checkpoint format version {found}, this build reads version {supported} only: resume it with the build that wrote it"
    )]
    Version {
        /// The file's version.
        found: u32,
        /// The version this build reads.
        supported: u32,
    },
    /// The checkpoint is of another dimension than the simulation.
    #[error("the checkpoint is of a {found}D run, the case is {expected}D")]
    Dimension {
        /// The checkpoint's dimension.
        found: usize,
        /// The simulation's.
        expected: usize,
    },
    /// The checkpoint was written by a run of another case.
    #[error(
        "the checkpoint was written for another case (case hash {found:#018x}, this case hashes to {expected:#018x}): a checkpoint only continues the exact case it was written by"
    )]
    OtherCase {
        /// The checkpoint's case hash.
        found: u64,
        /// This case's hash.
        expected: u64,
    },
    /// A field of the payload does not fit the simulation.
    #[error("checkpoint field `{field}` {problem}")]
    Field {
        /// The field's name.
        field: String,
        /// What is wrong, with the values found and expected.
        problem: String,
    },
}

/// The identity of a case in a checkpoint: the 64-bit FNV-1a hash of its canonical text (the
/// `Debug` form of the parsed [`Case`], in which every number is printed in its shortest
/// round-trip form). Comments and layout of the file do not change it; any value does.
pub fn case_hash(case: &Case) -> u64 {
    fnv1a(format!("{case:?}").as_bytes())
}

/// FNV-1a, 64 bits (Fowler, Noll and Vo): a fixed, documented hash, the same in every build.
fn fnv1a(bytes: &[u8]) -> u64 {
    const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
    const PRIME: u64 = 0x0000_0100_0000_01b3;
    bytes
        .iter()
        .fold(OFFSET, |h, &b| (h ^ u64::from(b)).wrapping_mul(PRIME))
}

/// A checkpoint in memory: the header's identity fields and the encoded payload.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Checkpoint {
    dimension: usize,
    case_hash: u64,
    payload: Vec<u8>,
}

impl Checkpoint {
    pub(crate) fn new(dimension: usize, case_hash: u64, payload: Vec<u8>) -> Self {
        Self {
            dimension,
            case_hash,
            payload,
        }
    }

    /// The dimension of the run.
    pub fn dimension(&self) -> usize {
        self.dimension
    }

    /// The hash of the case that was run ([`case_hash`]).
    pub fn case_hash(&self) -> u64 {
        self.case_hash
    }

    /// The encoded state (the bytes after the header).
    pub fn payload(&self) -> &[u8] {
        &self.payload
    }

    /// The step the checkpoint was taken after (the payload's first field).
    ///
    /// # Errors
    /// [`CheckpointError::Field`] if the payload does not start with it.
    pub fn step(&self) -> Result<usize, CheckpointError> {
        let step = Decoder::new(&self.payload).u64("step")?;
        Ok(step as usize)
    }

    /// Refuses the checkpoint unless it is of dimension `dimension` and of the case with hash
    /// `case_hash`.
    ///
    /// # Errors
    /// [`CheckpointError::Dimension`], [`CheckpointError::OtherCase`].
    pub fn check_identity(&self, dimension: usize, case_hash: u64) -> Result<(), CheckpointError> {
        if self.dimension != dimension {
            return Err(CheckpointError::Dimension {
                found: self.dimension,
                expected: dimension,
            });
        }
        if self.case_hash != case_hash {
            return Err(CheckpointError::OtherCase {
                found: self.case_hash,
                expected: case_hash,
            });
        }
        Ok(())
    }

    /// The file's bytes: header, then payload.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut b = Vec::with_capacity(HEADER_LEN + self.payload.len());
        b.extend_from_slice(&MAGIC);
        b.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        b.extend_from_slice(&(self.dimension as u32).to_le_bytes());
        b.extend_from_slice(&self.case_hash.to_le_bytes());
        b.extend_from_slice(&(self.payload.len() as u64).to_le_bytes());
        b.extend_from_slice(&crc32fast::hash(&self.payload).to_le_bytes());
        let header_crc = crc32fast::hash(&b);
        b.extend_from_slice(&header_crc.to_le_bytes());
        b.extend_from_slice(&self.payload);
        b
    }

    /// Parses and verifies a checkpoint file's bytes (magic, header checksum, version, length,
    /// payload checksum).
    ///
    /// # Errors
    /// [`CheckpointError::NotACheckpoint`], [`CheckpointError::CorruptHeader`],
    /// [`CheckpointError::Version`], [`CheckpointError::Truncated`],
    /// [`CheckpointError::CorruptPayload`].
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, CheckpointError> {
        if bytes.len() < MAGIC.len() || bytes[..MAGIC.len()] != MAGIC {
            return Err(CheckpointError::NotACheckpoint);
        }
        if bytes.len() < HEADER_LEN {
            return Err(CheckpointError::Truncated {
                expected: HEADER_LEN as u64,
                found: bytes.len() as u64,
            });
        }
        let u32_at = |i: usize| u32::from_le_bytes(bytes[i..i + 4].try_into().expect("4 bytes"));
        let u64_at = |i: usize| u64::from_le_bytes(bytes[i..i + 8].try_into().expect("8 bytes"));
        let (stored, computed) = (u32_at(36), crc32fast::hash(&bytes[..36]));
        if stored != computed {
            return Err(CheckpointError::CorruptHeader { stored, computed });
        }
        let version = u32_at(8);
        if version != FORMAT_VERSION {
            return Err(CheckpointError::Version {
                found: version,
                supported: FORMAT_VERSION,
            });
        }
        let len = u64_at(24);
        let found = bytes.len() as u64;
        let expected = (HEADER_LEN as u64).saturating_add(len);
        if found != expected {
            return Err(CheckpointError::Truncated { expected, found });
        }
        let payload = &bytes[HEADER_LEN..];
        let (stored, computed) = (u32_at(32), crc32fast::hash(payload));
        if stored != computed {
            return Err(CheckpointError::CorruptPayload { stored, computed });
        }
        Ok(Self {
            dimension: u32_at(12) as usize,
            case_hash: u64_at(16),
            payload: payload.to_vec(),
        })
    }

    /// Reads and verifies the checkpoint file at `path` (see [`from_bytes`](Self::from_bytes)).
    ///
    /// # Errors
    /// [`CheckpointError::Read`], or those of [`from_bytes`](Self::from_bytes).
    pub fn read(path: &Path) -> Result<Self, CheckpointError> {
        let bytes = std::fs::read(path).map_err(|source| CheckpointError::Read {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_bytes(&bytes)
    }

    /// Writes the checkpoint to `path` atomically (temporary file, sync, rename).
    ///
    /// # Errors
    /// Any I/O error of the write; `path` is then left as it was.
    pub fn write(&self, path: &Path) -> std::io::Result<()> {
        write_atomic(path, &self.to_bytes())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Checkpoint {
        let mut e = Encoder::default();
        e.u64("step", 12);
        e.f64s("u", &[1.0, -2.5, 1e-300]);
        Checkpoint::new(2, 0xfeed, e.into_bytes())
    }

    #[test]
    fn bytes_round_trip_and_every_flipped_byte_is_refused() {
        let c = sample();
        let bytes = c.to_bytes();
        assert_eq!(Checkpoint::from_bytes(&bytes).unwrap(), c);
        assert_eq!(c.step().unwrap(), 12);
        for i in 0..bytes.len() {
            let mut bad = bytes.clone();
            bad[i] ^= 0x10;
            let e = Checkpoint::from_bytes(&bad).expect_err("a flipped byte was accepted");
            let expected = match i {
                0..8 => matches!(e, CheckpointError::NotACheckpoint),
                8..40 => matches!(e, CheckpointError::CorruptHeader { .. }),
                _ => matches!(e, CheckpointError::CorruptPayload { .. }),
            };
            assert!(expected, "byte {i}: {e}");
        }
        let e = Checkpoint::from_bytes(&bytes[..bytes.len() - 1]).unwrap_err();
        assert!(matches!(e, CheckpointError::Truncated { .. }), "{e}");
    }

    #[test]
    fn another_version_dimension_or_case_is_refused_by_name() {
        let c = sample();
        let mut bytes = c.to_bytes();
        bytes[8] = 3;
        let crc = crc32fast::hash(&bytes[..36]);
        bytes[36..40].copy_from_slice(&crc.to_le_bytes());
        let e = Checkpoint::from_bytes(&bytes).unwrap_err().to_string();
        assert!(e.contains("version 3") && e.contains("version 2"), "{e}");
        let e = c.check_identity(3, 0xfeed).unwrap_err().to_string();
        assert!(e.contains("2D run, the case is 3D"), "{e}");
        let e = c.check_identity(2, 0xbeef).unwrap_err().to_string();
        assert!(e.contains("another case"), "{e}");
        c.check_identity(2, 0xfeed).unwrap();
    }

    #[test]
    fn fnv1a_matches_its_reference_values() {
        assert_eq!(fnv1a(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a(b"foobar"), 0x8594_4171_f739_67e8);
    }
}
