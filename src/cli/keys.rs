//! `phong-lab keys`: every scene's key table as Markdown, read from the app's own keymaps
//! (an app that renders nothing is built for it, so no GPU is needed) — the keymaps the app
//! dispatches on and the help overlay lists, and the tables README.md shows.

use bevy::app::App;

use super::{
    CliError,
    args::{KeysArgs, lang_or_locale},
    scene_error,
};
use crate::{
    PhongLabPlugin,
    headless::HeadlessApp,
    input::{GLOBAL_KEYS, keymap::HelpLine, keymap::help_lines},
    scenes::{Scene, SceneRegistry},
    text::Texts,
    text_id,
};

/// The tables `args` asks for, or the one-line error for an unknown scene; `extend` adds an
/// outside crate's plugins (its scenes) to the app the tables are read from.
pub fn run(args: &KeysArgs, extend: &dyn Fn(&mut App)) -> Result<String, CliError> {
    let app = HeadlessApp::simulation(|app| {
        app.add_plugins(PhongLabPlugin);
        extend(app);
    });
    let registry = app.world().resource::<SceneRegistry>();
    let scene = match &args.scene {
        Some(name) => Some(registry.find(name).map_err(scene_error)?),
        None => None,
    };
    // The app's own texts, with the tables its plugins added (an outside scene's Korean).
    let mut texts = app.world().resource::<Texts>().clone();
    texts.set_lang(lang_or_locale(args.lang));
    Ok(key_tables_markdown(registry, &texts, scene))
}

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
    if scene.is_none() {
        out += &format!("### {}\n\n", texts.get(text_id!("exercise.scene_title")));
        out += &table(&crate::exercise::window::help_lines(), texts);
        out += "\n";
    }
    out += &format!("### {}\n\n", texts.get(text_id!("help.every_scene")));
    out += &table(&help_lines(GLOBAL_KEYS), texts);
    out
}

#[cfg(test)]
mod tests {
    use super::{KeysArgs, run};
    use crate::{
        input::keys::KeyName::{self, *},
        text::{Lang, is_hangul},
    };

    fn keys(scene: Option<&str>, lang: Lang) -> String {
        run(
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
            let tables = keys(Some(scene), Lang::Ko);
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
        let tables = keys(None, Lang::En);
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
        let error = run(
            &KeysArgs {
                scene: Some("moon".into()),
                lang: Some(Lang::En),
            },
            &|_| {},
        )
        .unwrap_err();
        assert_eq!(error.code, 2);
        assert_eq!(
            error.line,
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
        let expected = keys(None, Lang::En);
        assert!(
            readme[start..stop] == expected,
            "README.md's key tables differ from the keymaps; paste in the output of \
             `cargo run --release -- keys --lang en`:\n{expected}"
        );
    }
}
