//! What every scene shares: `Tab` order, nothing left behind, both languages.

use bevy::prelude::*;

use super::counts;
use crate::scenes::{Scene, SceneRegistry, crane, probe, snow, solar, texture_lab, winter};
use crate::{
    PhongLabPlugin,
    headless::{HeadlessApp, KeyStroke},
    input::keys::KeyName,
};

#[test]
fn tab_cycles_the_scenes_and_leaves_nothing_behind() {
    let mut app = HeadlessApp::simulation(|app| {
        app.add_plugins(PhongLabPlugin).insert_state(solar::SCENE);
    });
    app.step_frames(5);
    let start = counts(&mut app);
    let tab = KeyStroke::key(KeyName::Tab);
    let mut seen = Vec::new();
    for _ in 0..12 {
        app.tap(&tab);
        app.step_frames(3);
        seen.push(*app.world().resource::<State<Scene>>().get());
    }
    assert_eq!(
        &seen[..6],
        &[
            crane::SCENE,
            snow::SCENE,
            texture_lab::SCENE,
            winter::SCENE,
            probe::SCENE,
            solar::SCENE
        ]
    );
    // Twelve switches through six scenes end at the start; six more come back again.
    assert_eq!(*seen.last().unwrap(), solar::SCENE);
    for _ in 0..6 {
        app.tap(&tab);
        app.step_frames(3);
    }
    assert_eq!(*app.world().resource::<State<Scene>>().get(), solar::SCENE);
    assert_eq!(
        counts(&mut app),
        start,
        "(entities, meshes, Phong materials, marker materials)"
    );
}

#[test]
fn the_built_in_scenes_are_registered_in_tab_order() {
    let app = HeadlessApp::simulation(|app| {
        app.add_plugins(PhongLabPlugin);
    });
    let registry = app.world().resource::<SceneRegistry>();
    assert_eq!(
        registry.names(),
        ["solar", "crane", "snow", "texture", "winter", "probe"]
    );
    assert_eq!(registry.find("snow").unwrap(), snow::SCENE);
    let error = registry.find("moon").unwrap_err().to_string();
    assert_eq!(
        error,
        "unknown scene 'moon'; the scenes are solar, crane, snow, texture, winter, probe"
    );
    for info in registry.scenes() {
        assert!(!info.title.is_empty());
    }
}

/// Every scene's state lines, after some keys changed them, are wholly in the language
/// shown: Korean has Hangul in every label and no English word, English has no Hangul.
#[test]
fn state_lines_speak_the_language_shown() {
    use crate::text::{Lang, Texts, is_hangul};
    for lang in Lang::ALL {
        let mut app = HeadlessApp::simulation(|app| {
            app.insert_resource(Texts::new(lang))
                .add_plugins(PhongLabPlugin)
                .insert_state(solar::SCENE);
        });
        for _ in 0..5 {
            // Motions on and a colour changed, so the lines show more than the start.
            for token in ["r", "c", "Space", "t", "b"] {
                app.tap(&KeyName::from_token(token).unwrap().stroke().unwrap());
            }
            app.step_frames(2);
            let scene = app.world().resource::<State<Scene>>().get().name();
            let lines = app
                .world()
                .resource::<crate::scenes::kit::status::StatusLines>()
                .0
                .clone();
            assert!(lines.len() >= 2, "{scene}: {lines:?}");
            for (label, value) in &lines {
                // Two Latin letters in a row make a word; one alone (x, y, z, n) is notation.
                let english_word = |text: &str| {
                    text.as_bytes()
                        .windows(2)
                        .any(|w| w[0].is_ascii_alphabetic() && w[1].is_ascii_alphabetic())
                };
                match lang {
                    Lang::Ko => assert!(
                        label.chars().any(is_hangul)
                            && !english_word(label)
                            && !english_word(value),
                        "{scene}: {label} = {value}"
                    ),
                    Lang::En => assert!(
                        !label.chars().chain(value.chars()).any(is_hangul),
                        "{scene}: {label} = {value}"
                    ),
                }
            }
            app.tap(&KeyStroke::key(KeyName::Tab));
            app.step_frames(2);
        }
    }
}

/// Every object a click can select has its name in both languages.
#[test]
fn every_selectable_object_has_a_korean_name() {
    use crate::{
        material::PhongMaterial,
        text::{Lang, Texts, is_hangul},
    };
    let mut app = HeadlessApp::simulation(|app| {
        app.add_plugins(PhongLabPlugin).insert_state(solar::SCENE);
    });
    let korean = Texts::new(Lang::Ko);
    for _ in 0..5 {
        app.step_frames(2);
        let world = app.world_mut();
        let names: Vec<String> = world
            .query_filtered::<&Name, With<MeshMaterial3d<PhongMaterial>>>()
            .iter(world)
            .map(|name| name.to_string())
            .collect();
        assert!(!names.is_empty());
        for name in names {
            assert!(korean.object_name(&name).chars().any(is_hangul), "{name}");
        }
        app.tap(&KeyStroke::key(KeyName::Tab));
    }
}
