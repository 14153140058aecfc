//! The scenes' key tables as Markdown, in either language: what `phong-lab keys` prints and
//! README.md shows, built from the same keymaps the app dispatches on and the help overlay
//! lists.

use super::{Scene, SceneRegistry};
use crate::{
    input::{GLOBAL_KEYS, keymap::HelpLine, keymap::help_lines},
    text::Texts,
    text_id,
};

/// One Markdown table (key, action) of `lines`.
fn table(lines: &[HelpLine], texts: &Texts) -> String {
    let mut out = format!(
        "| {} | {} |\n| --- | --- |\n",
        texts.get(text_id!("help.key")),
        texts.get(text_id!("help.action"))
    );
    for line in lines {
        let keys: Vec<String> = line
            .keys
            .iter()
            .map(|key| format!("`{}`", key.label()))
            .collect();
        // A `|` in an action (an outside scene's text) would end its table cell.
        let action = line.action_text(texts).replace('|', "\\|");
        out += &format!("| {} | {action} |\n", keys.join(" / "));
    }
    out
}

/// Every scene's keys (or only `scene`'s), each under a heading with its title and name, then
/// the keys every scene shares.
pub fn key_tables_markdown(
    registry: &SceneRegistry,
    texts: &Texts,
    scene: Option<Scene>,
) -> String {
    let mut out = String::new();
    for info in registry
        .scenes()
        .iter()
        .filter(|info| scene.is_none_or(|scene| info.scene == scene))
    {
        out += &format!(
            "### {} — `--scene {}`\n\n",
            texts.get(info.title),
            info.scene.name()
        );
        if info.help.is_empty() {
            out += &format!("{}\n\n", texts.get(text_id!("help.no_keys")));
        } else {
            out += &table(&info.help, texts);
            out += "\n";
        }
    }
    out += &format!("### {}\n\n", texts.get(text_id!("help.every_scene")));
    out += &table(&help_lines(GLOBAL_KEYS), texts);
    out
}

#[cfg(test)]
mod tests {
    use crate::{
        cli::{KeysArgs, LangArg},
        input::keys::KeyName::{self, *},
        keys_command,
        text::is_hangul,
    };

    fn keys(scene: Option<&str>, lang: LangArg) -> String {
        keys_command::run(
            &KeysArgs {
                scene: scene.map(str::to_string),
                lang: Some(lang),
            },
            &|_| {},
        )
        .unwrap()
    }

    /// The keys of each scene's table in `labs.md` (§7 for solar and crane, §6 for snow).
    fn spec_keys(scene: &str) -> Vec<KeyName> {
        let chars = |keys: &str| keys.chars().map(Char).collect::<Vec<_>>();
        match scene {
            "solar" => [
                chars("cCrRsSpPmMyYzZ+-"),
                vec![Up, Down, Left, Right, Space],
            ]
            .concat(),
            "crane" => [chars("mMcCrRsSbBnNtTzZxXyYaA"), vec![Backspace]].concat(),
            "snow" => [chars("cCrRsSnf+-mMaA"), vec![Space, Backspace]].concat(),
            _ => Vec::new(),
        }
    }

    #[test]
    fn keys_in_korean_has_hangul_and_every_key_of_the_labs_tables() {
        for scene in ["solar", "crane", "snow", "texture", "winter", "probe"] {
            let tables = keys(Some(scene), LangArg::Ko);
            assert!(tables.chars().any(is_hangul), "{scene}:\n{tables}");
            for key in spec_keys(scene)
                .into_iter()
                .chain([Char('q'), Escape, Tab, F(1)])
            {
                let cell = format!("`{}`", key.label());
                assert!(tables.contains(&cell), "{scene} lacks {cell}:\n{tables}");
            }
            assert!(tables.contains(&format!("`--scene {scene}`")), "{scene}");
        }
    }

    #[test]
    fn keys_in_english_has_no_hangul_and_lists_every_scene() {
        let tables = keys(None, LangArg::En);
        assert!(!tables.chars().any(is_hangul), "{tables}");
        for scene in ["solar", "crane", "snow", "texture", "winter", "probe"] {
            assert!(tables.contains(&format!("`--scene {scene}`")), "{scene}");
        }
        assert!(tables.contains("| `c` / `C` | light colour: next / previous (held: repeats) |"));
        assert!(
            tables.ends_with("| `F12` | save a screenshot (window) |\n"),
            "{tables}"
        );
    }

    #[test]
    fn an_unknown_scene_is_one_line_naming_the_scenes() {
        let error = keys_command::run(
            &KeysArgs {
                scene: Some("moon".into()),
                lang: Some(LangArg::En),
            },
            &|_| {},
        )
        .unwrap_err();
        assert_eq!(
            error,
            "error: invalid value for '--scene': unknown scene 'moon'; the scenes are solar, crane, snow, texture, winter, probe"
        );
    }

    /// README.md's key tables are `phong-lab keys --lang en`, between its two markers.
    #[test]
    fn readme_key_tables_are_the_keymaps() {
        let readme = include_str!("../../README.md");
        let begin = "<!-- keys: phong-lab keys --lang en -->\n";
        let end = "<!-- end of keys -->";
        let start = readme.find(begin).expect("README has the keys marker") + begin.len();
        let stop = start
            + readme[start..]
                .find(end)
                .expect("README has the end marker");
        let expected = keys(None, LangArg::En);
        assert!(
            readme[start..stop] == expected,
            "README.md's key tables differ from the keymaps; paste in the output of \
             `cargo run --release -- keys --lang en`:\n{expected}"
        );
    }
}
