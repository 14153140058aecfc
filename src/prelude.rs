//! What a scene of one's own needs, in one `use phong_lab::prelude::*;` beside
//! `bevy::prelude::*`: the scene API and its kit (camera, light, floor, keys, `--state`), the
//! material, the light and its marker, the lighting switches and the edits that change them,
//! the texts, and [`main_with`] for `main`. See `examples/my_scene.rs`, which README's "Extend
//! it" walks through and which uses nothing else.

pub use crate::{
    PhongLabPlugin,
    lab::edits::Edit,
    lighting::{Attenuation, LightKind, LightingOptions},
    main_with,
    material::{LightMarker, LightingSettings, ShadingMode},
    scenes::kit::prelude::*,
};

#[cfg(test)]
mod tests {
    /// Whitespace and the trailing commas rustfmt adds do not count.
    fn normalized(text: &str) -> String {
        let packed: String = text.split_whitespace().collect();
        packed
            .replace(",)", ")")
            .replace(",]", "]")
            .replace(",}", "}")
    }

    /// README's "Extend it" is `examples/my_scene.rs` part by part, and the example uses
    /// nothing but the two preludes: so the walk-through compiles from them alone, and a
    /// public item that moves breaks this build before an outside crate's.
    #[test]
    fn the_readme_walk_through_is_the_example_and_uses_the_preludes_alone() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
        let example = std::fs::read_to_string(root.join("examples/my_scene.rs")).unwrap();
        let start = readme
            .find("## Extend it")
            .expect("README has an Extend it section");
        let section = &readme[start..];
        let section = &section[..section[3..]
            .find("\n## ")
            .map_or(section.len(), |end| end + 3)];
        let blocks: Vec<&str> = section
            .split("```rust\n")
            .skip(1)
            .map(|rest| rest.split("```").next().unwrap())
            .collect();
        assert!(blocks.len() >= 5, "{} Rust blocks", blocks.len());
        let whole = normalized(&example);
        for block in blocks {
            assert!(
                whole.contains(&normalized(block)),
                "not in the example:\n{block}"
            );
        }
        let paths: Vec<&str> = example
            .match_indices("phong_lab::")
            .map(|(at, _)| example[at..].split([';', '}', ' ', '\n']).next().unwrap())
            .collect();
        assert!(
            paths.iter().all(|path| *path == "phong_lab::prelude::*"),
            "{paths:?}"
        );
    }
}
