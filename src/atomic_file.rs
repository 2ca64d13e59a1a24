//! Output files that appear whole or not at all: written to a temporary sibling and renamed on
//! success, removed on drop otherwise (an error leaves no partial file behind).

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

pub struct AtomicFile {
    target: PathBuf,
    temp: PathBuf,
    writer: Option<BufWriter<File>>,
}

impl AtomicFile {
    pub fn create(target: &Path) -> Result<AtomicFile, String> {
        let name = target
            .file_name()
            .ok_or_else(|| format!("{}: not a file path", target.display()))?;
        let temp = target.with_file_name(format!(
            ".{}.partial-{}",
            name.to_string_lossy(),
            std::process::id()
        ));
        let file =
            File::create(&temp).map_err(|e| format!("{}: cannot create: {e}", target.display()))?;
        Ok(AtomicFile {
            target: target.to_path_buf(),
            temp,
            writer: Some(BufWriter::with_capacity(1 << 20, file)),
        })
    }

    pub fn writer(&mut self) -> &mut BufWriter<File> {
        self.writer.as_mut().expect("writer present until commit")
    }

    /// Flushes and moves the file into place.
    pub fn commit(mut self) -> Result<(), String> {
        let w = self.writer.take().expect("writer present until commit");
        let file = w
            .into_inner()
            .map_err(|e| format!("{}: write failed: {}", self.target.display(), e.error()))?;
        file.sync_all().ok();
        drop(file);
        std::fs::rename(&self.temp, &self.target)
            .map_err(|e| format!("{}: cannot write: {e}", self.target.display()))
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.writer.take().is_some() {
            let _ = std::fs::remove_file(&self.temp);
        }
    }
}

/// Writes an f64 at round-trip precision (shortest representation that parses back exactly).
#[inline]
pub fn write_f64(w: &mut impl Write, x: f64, buf: &mut ryu::Buffer) -> std::io::Result<()> {
    if x.is_finite() {
        w.write_all(buf.format_finite(x).as_bytes())
    } else {
        write!(w, "{x}")
    }
}
