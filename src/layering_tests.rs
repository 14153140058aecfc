//! The crate's modules depend one way: each may use only the modules below it in [`LAYERS`].
//! Read off the `crate::` paths of the sources. Tests may also use the headless harness and
//! the scenes they run on ([`TEST_HELPERS`]), and nothing else above them.

use std::{collections::BTreeSet, path::Path};

/// The top-level modules from the bottom up: the words for people, the formula and what it
/// reads, the material, input, the scenes, the lighting lab, plays, exercises, the interface, the headless
/// harness, the window's app, the command line, and the prelude that gathers a scene author's
/// names.
const LAYERS: &[&str] = &[
    "text", "lighting", "texture", "seeded", "schedule", "logging", "material", "input", "scenes",
    "lab", "play", "exercise", "ui", "headless", "app", "cli", "prelude",
];

/// What a module's tests may use from above it: the harness that runs an app, the scenes it
/// opens, and the plugins those scenes come with (input, the lab, exercises).
const TEST_HELPERS: &[&str] = &["headless", "scenes", "input", "lab", "exercise"];

/// The first segment of every `crate::` path in `source` (`crate::a::b`, `crate::{a, b::c}`).
fn crate_paths(source: &str) -> BTreeSet<String> {
    let mut names = BTreeSet::new();
    let ident = |s: &str| -> String {
        s.trim_start()
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect()
    };
    for (at, _) in source.match_indices("crate::") {
        let rest = &source[at + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            // The items of the group at its own depth, each up to its comma.
            let (mut depth, mut item) = (1, String::new());
            for c in group.chars() {
                match c {
                    '{' => depth += 1,
                    '}' => depth -= 1,
                    _ => {}
                }
                if depth == 0 || (depth == 1 && c == ',') {
                    names.insert(ident(&item));
                    item.clear();
                    if depth == 0 {
                        break;
                    }
                } else if depth == 1 {
                    item.push(c);
                }
            }
        } else {
            names.insert(ident(rest));
        }
    }
    names.retain(|n| !n.is_empty());
    names
}

/// The module's code and its tests' code, without comments. A `_tests.rs` file, or a file
/// under `scenes/tests/`, is tests whole.
fn code_of(path: &Path) -> (String, String) {
    let source = std::fs::read_to_string(path).unwrap();
    let name = path.to_string_lossy();
    let whole_test = name.ends_with("_tests.rs") || name.contains("scenes/tests/");
    let (code, tests) = match source.split_once("#[cfg(test)]") {
        _ if whole_test => ("", source.as_str()),
        Some((code, tests)) => (code, tests),
        None => (source.as_str(), ""),
    };
    let strip = |text: &str| {
        text.lines()
            .map(|line| line.split("//").next().unwrap_or_default())
            .collect::<Vec<_>>()
            .join("\n")
    };
    (strip(code), strip(tests))
}

fn sources(dir: &Path, found: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            sources(&path, found);
        } else if path.extension().is_some_and(|e| e == "rs") {
            found.push(path);
        }
    }
}

#[test]
fn modules_depend_only_on_the_layers_below_them() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    sources(&src, &mut files);
    let mut wrong = Vec::new();
    let mut checked = 0;
    for file in files {
        let relative = file.strip_prefix(&src).unwrap();
        let name = relative.to_string_lossy();
        let module = relative
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_string_lossy()
            .trim_end_matches(".rs")
            .to_string();
        let Some(rank) = LAYERS.iter().position(|m| *m == module) else {
            continue;
        };
        checked += 1;
        let above = |used: &String| {
            LAYERS
                .iter()
                .position(|m| m == used)
                .is_some_and(|r| r > rank)
        };
        let (code, tests) = code_of(&file);
        for used in crate_paths(&code).iter().filter(|used| above(used)) {
            wrong.push(format!("{name} uses crate::{used}"));
        }
        let tests = crate_paths(&tests);
        let helper = |used: &&String| TEST_HELPERS.contains(&used.as_str());
        for used in tests
            .iter()
            .filter(|used| above(used))
            .filter(|u| !helper(u))
        {
            wrong.push(format!("{name}'s tests use crate::{used}"));
        }
    }
    assert!(checked > 40, "{checked} files read");
    assert!(wrong.is_empty(), "uses of a higher layer: {wrong:#?}");
}

/// The reader finds both forms of path, and nested groups.
#[test]
fn crate_paths_reads_single_paths_and_groups() {
    let source = "use crate::{a::B, c, d::{e, f}};\nlet x = crate::g::h();";
    let names: Vec<String> = crate_paths(source).into_iter().collect();
    assert_eq!(names, ["a", "c", "d", "g"]);
}
