//! Watching a student's file as editors save it: in place, through a temporary file and a
//! rename (vim, VS Code: a new inode), or in several writes. A change is read once the file
//! has stood still for one poll, so a file caught half-written or briefly empty is not read; a
//! file that is gone is said once, and the caller keeps drawing its last good version.

use std::{
    path::Path,
    time::{Duration, SystemTime},
};

/// How often the file is looked at.
pub const POLL: Duration = Duration::from_millis(250);

/// What tells one version of a file from another without reading it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Stamp {
    modified: Option<SystemTime>,
    len: u64,
    inode: u64,
}

fn stamp(path: &Path) -> Option<Stamp> {
    let metadata = std::fs::metadata(path).ok()?;
    #[cfg(unix)]
    let inode = std::os::unix::fs::MetadataExt::ino(&metadata);
    #[cfg(not(unix))]
    let inode = 0;
    Some(Stamp {
        modified: metadata.modified().ok(),
        len: metadata.len(),
        inode,
    })
}

/// What a poll found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileChange {
    /// A new version, settled: read it.
    Saved,
    /// The file is not there (deleted, or between an editor's delete and rename for longer than
    /// a poll).
    Gone,
}

/// One file's watch: [`FileWatch::poll`] each frame.
#[derive(Debug, Default)]
pub struct FileWatch {
    /// The version last reported (`None` before the first, or while gone).
    reported: Option<Option<Stamp>>,
    /// The version seen at the last poll, not yet reported.
    pending: Option<Option<Stamp>>,
    since_poll: Duration,
}

impl FileWatch {
    /// Looks at `path` when a poll is due (`elapsed` since the last call). The first poll
    /// reports the file at once; later versions once they are the same two polls running.
    pub fn poll(&mut self, elapsed: Duration, path: &Path) -> Option<FileChange> {
        self.since_poll += elapsed;
        if self.reported.is_some() && self.since_poll < POLL {
            return None;
        }
        self.since_poll = Duration::ZERO;
        let now = stamp(path);
        let first = self.reported.is_none();
        if self.reported == Some(now) {
            self.pending = None;
            return None;
        }
        if !first && self.pending != Some(now) {
            self.pending = Some(now);
            return None;
        }
        self.reported = Some(now);
        self.pending = None;
        Some(if now.is_some() {
            FileChange::Saved
        } else {
            FileChange::Gone
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn polls(watch: &mut FileWatch, path: &Path, count: usize) -> Vec<FileChange> {
        (0..count).filter_map(|_| watch.poll(POLL, path)).collect()
    }

    #[test]
    fn a_save_is_read_once_it_stands_still_and_a_rename_counts() {
        let dir = std::env::temp_dir().join(format!("phong-lab-watch-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("04-distance.wgsl");
        std::fs::write(&path, "one").unwrap();
        let mut watch = FileWatch::default();
        assert_eq!(polls(&mut watch, &path, 1), [FileChange::Saved]);
        assert_eq!(polls(&mut watch, &path, 3), []);
        // Half-written at one poll, whole at the next: only the whole one is reported.
        std::fs::write(&path, "").unwrap();
        assert_eq!(polls(&mut watch, &path, 1), []);
        std::fs::write(&path, "two, longer").unwrap();
        assert_eq!(polls(&mut watch, &path, 1), []);
        assert_eq!(polls(&mut watch, &path, 3), [FileChange::Saved]);
        // An editor's save through a temporary file and a rename.
        let temporary = dir.join(".04-distance.wgsl.swp");
        std::fs::write(&temporary, "two, longer").unwrap();
        std::fs::rename(&temporary, &path).unwrap();
        assert_eq!(polls(&mut watch, &path, 3), [FileChange::Saved]);
        std::fs::remove_file(&path).unwrap();
        assert_eq!(polls(&mut watch, &path, 3), [FileChange::Gone]);
        std::fs::write(&path, "three").unwrap();
        assert_eq!(polls(&mut watch, &path, 3), [FileChange::Saved]);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
