//! Keyboard input: the keys every scene shares, keymaps as data, scripted key presses.

pub mod keyboard;
pub mod keymap;
pub mod script;

use bevy::prelude::*;

use crate::{
    AppSet,
    lighting::SpecularModel,
    material::{Lighting, Shading},
    scenes::Scene,
};
use keymap::{Binding, KeyName, Triggered};

/// Keys that work in every scene (none of them clash with a scene's table).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GlobalAction {
    Quit,
    NextScene,
    ToggleHelp,
    NextShadingMode,
    ToggleSpecularModel,
    /// The control panel (window only).
    TogglePanel,
    /// Save the window as a PNG (window only).
    Screenshot,
}

pub const GLOBAL_KEYS: &[Binding<GlobalAction>] = &[
    Binding::once(KeyName::Char('q'), GlobalAction::Quit, "quit"),
    Binding::once(KeyName::Escape, GlobalAction::Quit, "quit"),
    Binding::once(KeyName::Tab, GlobalAction::NextScene, "next scene"),
    Binding::once(
        KeyName::F(1),
        GlobalAction::ToggleHelp,
        "show / hide this help",
    ),
    Binding::once(
        KeyName::F(2),
        GlobalAction::TogglePanel,
        "control panel (window)",
    ),
    Binding::once(
        KeyName::F(3),
        GlobalAction::NextShadingMode,
        "shading: flat / Gouraud / Phong (cycles)",
    ),
    Binding::once(
        KeyName::F(4),
        GlobalAction::ToggleSpecularModel,
        "specular: Phong (V·R) ↔ Blinn-Phong (N·H)",
    ),
    Binding::once(
        KeyName::F(12),
        GlobalAction::Screenshot,
        "save a screenshot (window)",
    ),
];

/// Whether the help overlay is shown.
#[derive(Resource, Debug, Clone, Copy, PartialEq, Eq)]
pub struct HelpVisible(pub bool);

pub(super) fn plugin(app: &mut App) {
    app.insert_resource(HelpVisible(true))
        .add_message::<Triggered<GlobalAction>>()
        .add_systems(
            Update,
            (
                keymap::dispatch(GLOBAL_KEYS).in_set(AppSet::Input),
                global_actions.in_set(AppSet::Control),
            ),
        );
}

fn global_actions(
    mut triggered: MessageReader<Triggered<GlobalAction>>,
    scene: Res<State<Scene>>,
    mut next_scene: ResMut<NextState<Scene>>,
    mut help: ResMut<HelpVisible>,
    mut shading: ResMut<Shading>,
    mut lighting: ResMut<Lighting>,
    mut exit: MessageWriter<AppExit>,
) {
    for Triggered(action) in triggered.read() {
        match action {
            GlobalAction::Quit => {
                exit.write(AppExit::Success);
            }
            GlobalAction::NextScene => next_scene.set(scene.get().next()),
            GlobalAction::ToggleHelp => help.0 = !help.0,
            GlobalAction::NextShadingMode => shading.0 = shading.0.next(),
            // The window's UI handles these.
            GlobalAction::TogglePanel | GlobalAction::Screenshot => {}
            GlobalAction::ToggleSpecularModel => {
                lighting.specular_model = match lighting.specular_model {
                    SpecularModel::Phong => SpecularModel::BlinnPhong,
                    SpecularModel::BlinnPhong => SpecularModel::Phong,
                }
            }
        }
    }
}
