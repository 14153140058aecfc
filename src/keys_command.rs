//! `phong-lab keys`: every scene's key table as Markdown, read from the app's own keymaps
//! (an app that renders nothing is built for it, so no GPU is needed).

use crate::{
    PhongLabPlugin,
    cli::{KeysArgs, lang_or_locale},
    headless::HeadlessApp,
    scenes::{SceneRegistry, key_tables::key_tables_markdown},
    text::Texts,
};

/// The tables `args` asks for, or the one-line error for an unknown scene.
pub fn run(args: &KeysArgs) -> Result<String, String> {
    let app = HeadlessApp::simulation(|app| {
        app.add_plugins(PhongLabPlugin);
    });
    let registry = app.world().resource::<SceneRegistry>();
    let scene = match &args.scene {
        Some(name) => Some(
            registry
                .find(name)
                .map_err(|error| format!("error: invalid value for '--scene': {error}"))?,
        ),
        None => None,
    };
    let texts = Texts::new(lang_or_locale(args.lang));
    Ok(key_tables_markdown(registry, &texts, scene))
}
