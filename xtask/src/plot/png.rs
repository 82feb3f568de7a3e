//! Atomic PNG files from RGB buffers.

use anyhow::{Context, anyhow};
use plotters::prelude::{BitMapBackend, DrawingBackend};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Calls of [`save_png`] so far in this process: makes temporary names unique.
static COUNTER: AtomicU64 = AtomicU64::new(0);

/// Writes the `w x h` RGB buffer `rgb` (row-major, top row first) as the PNG file `path`.
///
/// The image goes to `.NAME.tmp.PID.N.png` beside `path`, is synced, then renamed over
/// `path`: a reader sees the old file or the new one, never half of one. On failure the
/// temporary file is removed and `path` is untouched.
pub(super) fn save_png(path: &Path, w: u32, h: u32, rgb: &[u8]) -> anyhow::Result<()> {
    anyhow::ensure!(
        rgb.len() == 3 * w as usize * h as usize,
        "buffer is not {w}x{h} RGB"
    );
    let name = path
        .file_name()
        .with_context(|| format!("{} has no file name", path.display()))?;
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let k = COUNTER.fetch_add(1, Ordering::Relaxed);
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(name);
    tmp_name.push(format!(".tmp.{}.{k}.png", std::process::id()));
    let tmp = dir.join(tmp_name);
    let result = write_then_rename(&tmp, path, w, h, rgb);
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.with_context(|| format!("writing {}", path.display()))
}

fn write_then_rename(tmp: &PathBuf, path: &Path, w: u32, h: u32, rgb: &[u8]) -> anyhow::Result<()> {
    {
        let mut backend = BitMapBackend::new(tmp, (w, h));
        let err = |e| anyhow!("{e:?}");
        backend.blit_bitmap((0, 0), (w, h), rgb).map_err(err)?;
        backend.present().map_err(err)?;
    }
    std::fs::File::open(tmp)?.sync_all()?;
    std::fs::rename(tmp, path)?;
    Ok(())
}

/// Checks that `path` is a well-formed PNG (signature, chunk CRCs, IHDR first, IEND last)
/// of 8-bit RGB and returns its `(width, height)`.
#[cfg(test)]
pub(super) fn png_size(path: &Path) -> (u32, u32) {
    fn crc32(bytes: &[u8]) -> u32 {
        let mut c = !0u32;
        for &b in bytes {
            c ^= u32::from(b);
            for _ in 0..8 {
                c = if c & 1 == 1 {
                    0xEDB8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
            }
        }
        !c
    }
    let be = |b: &[u8]| u32::from_be_bytes(b.try_into().unwrap());
    let data = std::fs::read(path).unwrap();
    assert_eq!(&data[..8], b"\x89PNG\r\n\x1a\n");
    let (mut at, mut kinds) = (8, Vec::new());
    while at < data.len() {
        let len = be(&data[at..at + 4]) as usize;
        let body = &data[at + 4..at + 8 + len];
        assert_eq!(crc32(body), be(&data[at + 8 + len..at + 12 + len]));
        kinds.push(body[..4].to_vec());
        at += 12 + len;
    }
    assert_eq!(at, data.len());
    assert_eq!(kinds.first().unwrap(), b"IHDR");
    assert_eq!(kinds.last().unwrap(), b"IEND");
    assert!(kinds.iter().any(|k| k == b"IDAT"));
    assert_eq!(&data[24..26], &[8, 2], "8-bit RGB");
    (be(&data[16..20]), be(&data[20..24]))
}

/// A fresh empty directory for one test, under the system temporary directory.
#[cfg(test)]
pub(super) fn test_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ib-plot-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_a_valid_png_and_replaces_the_old_one() {
        let dir = test_dir("replace");
        let path = dir.join("a.png");
        std::fs::write(&path, b"old").unwrap();
        save_png(&path, 7, 3, &[200; 3 * 7 * 3]).unwrap();
        assert_eq!(png_size(&path), (7, 3));
        let names: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
        assert_eq!(names.len(), 1, "temporary file left behind");
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn failure_leaves_no_file() {
        let dir = test_dir("failure");
        let path = dir.join("missing").join("a.png");
        assert!(save_png(&path, 2, 2, &[0; 12]).is_err());
        assert!(save_png(&dir.join("b.png"), 2, 2, &[0; 11]).is_err());
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
        std::fs::remove_dir_all(dir).unwrap();
    }
}
