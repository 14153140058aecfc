//! The students of a folder of submissions, one folder a student, in the three layouts an
//! instructor has: Gradescope's "Export Submissions" (`submission_<id>/`, the submitters'
//! names in `submission_metadata.yml`), a GitHub Classroom clone (`<assignment>-<login>/`,
//! the files anywhere inside), or plain `alice/`, `bob/`.

use std::path::{Path, PathBuf};

use crate::{exercise::Exercise, text::Texts, text_id};

/// What is wrong with a student's folder itself.
#[derive(Clone, Debug, PartialEq)]
pub enum SubmissionNote {
    /// No exercise file in it.
    Empty,
    /// It cannot be read: why.
    Unreadable(String),
}

impl SubmissionNote {
    /// The note in the interface language.
    pub fn text(&self, texts: &Texts) -> String {
        match self {
            SubmissionNote::Empty => texts.get(text_id!("report.note.empty")).to_string(),
            SubmissionNote::Unreadable(why) => {
                texts.fill(text_id!("report.note.unreadable"), &[why])
            }
        }
    }
}

/// One student's submission.
#[derive(Clone, Debug, PartialEq)]
pub struct Submission {
    /// The student's name: the submitters' names from Gradescope's metadata, the login of a
    /// Classroom clone, or the folder's name.
    pub name: String,
    /// The student's folder.
    pub folder: PathBuf,
    /// The exercise files found in it (`NN-name.wgsl`, at any depth up to four), by path.
    pub files: Vec<PathBuf>,
    /// A problem with the folder: nothing in it, or it cannot be read.
    pub note: Option<SubmissionNote>,
}

impl Submission {
    /// The file for exercise `number` (the first by path, if there are several).
    pub fn file(&self, number: u32) -> Option<&PathBuf> {
        let of = |path: &&PathBuf| Exercise::of_file(path).is_some_and(|e| e.number == number);
        self.files.iter().find(of)
    }
}

/// The students of `root`, by name; or the one line that says why there are none.
pub fn submissions(root: &Path) -> Result<Vec<Submission>, String> {
    let shown = root.display();
    let entries = std::fs::read_dir(root).map_err(|e| format!("error: {shown}: {e}"))?;
    let mut folders: Vec<PathBuf> = entries
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|p| p.is_dir() && !hidden(p))
        .collect();
    folders.sort();
    if folders.is_empty() {
        return Err(format!(
            "error: {shown}: no student folders in it (one folder a student: alice/04-distance.wgsl)"
        ));
    }
    let names = gradescope_names(root);
    let prefix = classroom_prefix(&folders);
    let mut out: Vec<Submission> = folders
        .into_iter()
        .map(|folder| {
            let own = folder.file_name().unwrap_or_default().to_string_lossy();
            let name = match names.iter().find(|(id, _)| *id == own) {
                Some((_, name)) => name.clone(),
                None => own.strip_prefix(&prefix).unwrap_or(&own).to_string(),
            };
            let mut files = Vec::new();
            let note = match exercise_files(&folder, 4, &mut files) {
                Err(e) => Some(SubmissionNote::Unreadable(e.to_string())),
                Ok(()) if files.is_empty() => Some(SubmissionNote::Empty),
                Ok(()) => None,
            };
            files.sort();
            Submission {
                name,
                folder,
                files,
                note,
            }
        })
        .collect();
    if out.iter().all(|s| s.files.is_empty()) {
        return Err(format!(
            "error: {shown}: no exercise files in any student's folder (NN-name.wgsl, like 04-distance.wgsl)"
        ));
    }
    out.sort_by(|a, b| a.name.cmp(&b.name).then(a.folder.cmp(&b.folder)));
    Ok(out)
}

fn hidden(path: &Path) -> bool {
    path.file_name()
        .is_some_and(|n| n.to_string_lossy().starts_with('.'))
}

/// The exercise files under `folder`, `depth` folders down at most.
fn exercise_files(folder: &Path, depth: u32, out: &mut Vec<PathBuf>) -> std::io::Result<()> {
    for entry in std::fs::read_dir(folder)? {
        let path = entry?.path();
        if hidden(&path) {
            continue;
        }
        if path.is_dir() && depth > 1 {
            // A folder inside that cannot be read is skipped, not the student.
            let _ = exercise_files(&path, depth - 1, out);
        } else if path.is_file() && Exercise::of_file(&path).is_some() {
            out.push(path);
        }
    }
    Ok(())
}

/// `submission_<id>` → the submitters' names, from Gradescope's `submission_metadata.yml`
/// (read line by line: a top-level `submission_<id>:` key, then its `:name:` entries).
fn gradescope_names(root: &Path) -> Vec<(String, String)> {
    let Ok(text) = std::fs::read_to_string(root.join("submission_metadata.yml")) else {
        return Vec::new();
    };
    let mut out: Vec<(String, Vec<String>)> = Vec::new();
    for line in text.lines() {
        let at_top = !line.starts_with([' ', '\t', '-']);
        if at_top && let Some(key) = line.trim_end().strip_suffix(':') {
            out.push((key.trim_matches(['"', '\'']).to_string(), Vec::new()));
        } else if let Some(name) = line.trim_start_matches([' ', '-']).strip_prefix(":name:")
            && let Some((_, names)) = out.last_mut()
        {
            names.push(name.trim().trim_matches(['"', '\'']).to_string());
        }
    }
    (out.into_iter())
        .filter(|(_, names)| !names.is_empty())
        .map(|(id, names)| (id, names.join(", ")))
        .collect()
}

/// The `<assignment>-` every folder's name starts with in a Classroom clone (empty when
/// there is no such shared prefix, or only one folder).
fn classroom_prefix(folders: &[PathBuf]) -> String {
    let names: Vec<String> = (folders.iter())
        .map(|f| {
            f.file_name()
                .unwrap_or_default()
                .to_string_lossy()
                .to_string()
        })
        .collect();
    let [first, rest @ ..] = names.as_slice() else {
        return String::new();
    };
    if rest.is_empty() {
        return String::new();
    }
    let mut shared = first.len();
    for name in rest {
        let common = first
            .bytes()
            .zip(name.bytes())
            .take_while(|(a, b)| a == b)
            .count();
        shared = shared.min(common);
    }
    // Up to the last `-` inside the shared part, so that a login is never cut.
    match first[..shared].rfind('-') {
        Some(dash) if names.iter().all(|n| n.len() > dash + 1) => first[..=dash].to_string(),
        _ => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A folder of its own for a test, taken away after it.
    struct Scratch(PathBuf);

    impl std::ops::Deref for Scratch {
        type Target = Path;
        fn deref(&self) -> &Path {
            &self.0
        }
    }

    impl Drop for Scratch {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    fn folder(name: &str) -> Scratch {
        let id = std::process::id();
        let dir = std::env::temp_dir().join(format!("phong-lab-class-{name}-{id}"));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Scratch(dir)
    }

    fn touch(path: PathBuf) {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, "").unwrap();
    }

    #[test]
    fn gradescope_exports_name_their_submitters() {
        let root = folder("gradescope");
        touch(root.join("submission_111/04-distance.wgsl"));
        touch(root.join("submission_222/src/01-ambient.wgsl"));
        std::fs::write(
            root.join("submission_metadata.yml"),
            "submission_111:\n  :submitters:\n  - :name: Kim Minji\n    :sid: '1'\n\
             submission_222:\n  :submitters:\n  - :name: \"Lee Junho\"\n",
        )
        .unwrap();
        let found = submissions(&root).unwrap();
        let names: Vec<&str> = found.iter().map(|s| s.name.as_str()).collect();
        assert_eq!(names, ["Kim Minji", "Lee Junho"]);
        assert!(found[1].file(1).is_some() && found[1].file(4).is_none());
    }

    #[test]
    fn classroom_clones_are_named_by_login_and_plain_folders_by_name() {
        let root = folder("classroom");
        touch(root.join("lab-20-alice/exercises/02-diffuse.wgsl"));
        touch(root.join("lab-20-bob-k/exercises/03-specular.wgsl"));
        let names: Vec<String> = submissions(&root)
            .unwrap()
            .into_iter()
            .map(|s| s.name)
            .collect();
        assert_eq!(names, ["alice", "bob-k"]);
        let root = folder("plain");
        touch(root.join("alice/02-diffuse.wgsl"));
        std::fs::create_dir_all(root.join("bob")).unwrap();
        let found = submissions(&root).unwrap();
        assert_eq!(found[1].name, "bob");
        assert_eq!(found[1].note, Some(SubmissionNote::Empty));
    }

    #[test]
    fn a_folder_with_no_exercise_files_is_one_line() {
        let root = folder("none");
        std::fs::create_dir_all(root.join("alice")).unwrap();
        let error = submissions(&root).unwrap_err();
        assert!(
            error.starts_with("error: ") && error.contains("no exercise files"),
            "{error}"
        );
        assert!(submissions(&root.join("missing")).is_err());
        let root = folder("flat");
        assert!(
            submissions(&root)
                .unwrap_err()
                .contains("no student folders")
        );
    }
}
