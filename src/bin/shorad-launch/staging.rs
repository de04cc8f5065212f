//! Files written all or nothing: each goes to a temporary name next to its destination and is
//! renamed only when every file of the job is written; on failure (or an early return) the
//! temporary files are removed.

use std::path::{Path, PathBuf};

#[derive(Default)]
pub struct Staging {
    files: Vec<(PathBuf, PathBuf)>,
}

impl Staging {
    /// The temporary name to write `dest` to: `name.part.ext` beside it (the extension kept,
    /// for writers that choose the format by it).
    pub fn path(&mut self, dest: &Path) -> PathBuf {
        let stem = dest.file_stem().unwrap_or_default().to_string_lossy();
        let name = match dest.extension() {
            Some(ext) => format!("{stem}.part.{}", ext.to_string_lossy()),
            None => format!("{stem}.part"),
        };
        let tmp = dest.with_file_name(name);
        self.files.push((tmp.clone(), dest.to_path_buf()));
        tmp
    }

    /// Renames every file to its destination; the destinations, in order.
    pub fn commit(mut self) -> Result<Vec<PathBuf>, String> {
        let files = std::mem::take(&mut self.files);
        for (tmp, dest) in &files {
            std::fs::rename(tmp, dest).map_err(|e| {
                format!("cannot rename {} to {}: {e}", tmp.display(), dest.display())
            })?;
        }
        Ok(files.into_iter().map(|(_, dest)| dest).collect())
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        for (tmp, _) in &self.files {
            let _ = std::fs::remove_file(tmp);
        }
    }
}
