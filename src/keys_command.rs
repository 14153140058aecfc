//! `phong-lab keys`: every scene's key table as Markdown, read from the app's own keymaps
//! (an app that renders nothing is built for it, so no GPU is needed).

use bevy::app::App;

use crate::{
    PhongLabPlugin,
    cli::{KeysArgs, lang_or_locale},
    headless::HeadlessApp,
    scenes::{SceneRegistry, key_tables::key_tables_markdown},
    text::Texts,
};

/// The tables `args` asks for, or the one-line error for an unknown scene; `extend` adds an
/// outside crate's plugins (its scenes) to the app the tables are read from.
pub fn run(args: &KeysArgs, extend: &dyn Fn(&mut App)) -> Result<String, String> {
    let app = HeadlessApp::simulation(|app| {
        app.add_plugins(PhongLabPlugin);
        extend(app);
    });
    let registry = app.world().resource::<SceneRegistry>();
    let scene = match &args.scene {
        Some(name) => Some(registry.find(name).map_err(crate::cli::scene_error)?),
        None => None,
    };
    // The app's own texts, with the tables its plugins added (an outside scene's Korean).
    let mut texts = app.world().resource::<Texts>().clone();
    texts.set_lang(lang_or_locale(args.lang));
    Ok(key_tables_markdown(registry, &texts, scene))
}
