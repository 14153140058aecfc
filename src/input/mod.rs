//! Keyboard input: the key table, keymaps as data, the keys every scene shares, scripted key
//! presses. Input knows nothing of scenes or of the window's interface: it turns keys into
//! [`keymap::Triggered`] actions, and the modules above act on them.

pub mod keymap;
pub mod keys;
pub mod script;

use bevy::prelude::*;

use crate::{AppSet, text_id};
use keymap::{Binding, KeyboardTaken, Triggered};
use keys::KeyName;

/// Keys that work in every scene; a scene's keymap may not use them (checked when the scene is
/// registered).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GlobalAction {
    /// Close the app.
    Quit,
    /// `Tab`: the next scene.
    NextScene,
    /// Show or hide the help overlay.
    ToggleHelp,
    /// Flat → Gouraud → Phong.
    NextShadingMode,
    /// The lecture's `(V·R)^n` ↔ Blinn-Phong's `(N·H)^n`.
    ToggleSpecularModel,
    /// The three shading modes side by side ↔ one view.
    ToggleCompare,
    /// The student's formula (`--formula FILE`) ↔ the course's.
    ToggleFormula,
    /// The control panel (window only).
    TogglePanel,
    /// Save the window as a PNG (window only).
    Screenshot,
    /// The 3D views' render scale: the next step (window only).
    NextRenderScale,
    /// Start recording a play (the scene starts again), or stop and save it (window only).
    Record,
}

/// The keys every scene shares.
pub const GLOBAL_KEYS: &[Binding<GlobalAction>] = &[
    Binding::once(KeyName::Char('q'), GlobalAction::Quit, text_id!("key.quit")),
    Binding::once(KeyName::Escape, GlobalAction::Quit, text_id!("key.quit")),
    Binding::once(
        KeyName::Tab,
        GlobalAction::NextScene,
        text_id!("key.next_scene"),
    ),
    Binding::once(
        KeyName::F(1),
        GlobalAction::ToggleHelp,
        text_id!("key.help"),
    ),
    Binding::once(
        KeyName::F(2),
        GlobalAction::TogglePanel,
        text_id!("key.panel"),
    ),
    Binding::once(
        KeyName::F(3),
        GlobalAction::NextShadingMode,
        text_id!("key.shading"),
    ),
    Binding::once(
        KeyName::F(4),
        GlobalAction::ToggleSpecularModel,
        text_id!("key.specular_model"),
    ),
    Binding::once(
        KeyName::F(5),
        GlobalAction::ToggleCompare,
        text_id!("key.compare"),
    ),
    Binding::once(
        KeyName::F(6),
        GlobalAction::ToggleFormula,
        text_id!("key.formula"),
    ),
    Binding::once(
        KeyName::F(7),
        GlobalAction::NextRenderScale,
        text_id!("key.render_scale"),
    ),
    Binding::once(KeyName::F(8), GlobalAction::Record, text_id!("key.record")),
    Binding::once(
        KeyName::F(12),
        GlobalAction::Screenshot,
        text_id!("key.screenshot"),
    ),
];

/// Whether the help overlay is shown.
#[derive(Resource, Debug, Clone, Copy, PartialEq, Eq)]
pub struct HelpVisible(pub bool);

pub(super) fn plugin(app: &mut App) {
    app.insert_resource(HelpVisible(true))
        .init_resource::<KeyboardTaken>()
        .add_message::<Triggered<GlobalAction>>()
        .add_systems(
            Update,
            (
                keymap::dispatch(GLOBAL_KEYS).in_set(AppSet::Input),
                global_actions.in_set(AppSet::Control),
            ),
        );
}

/// The global keys input handles itself; the scenes, the lab and the window's interface read
/// the others.
fn global_actions(
    mut triggered: MessageReader<Triggered<GlobalAction>>,
    mut help: ResMut<HelpVisible>,
    mut exit: MessageWriter<AppExit>,
) {
    for Triggered(action) in triggered.read() {
        match action {
            GlobalAction::Quit => {
                exit.write(AppExit::Success);
            }
            GlobalAction::ToggleHelp => help.0 = !help.0,
            _ => {}
        }
    }
}
