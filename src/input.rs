//! Keys that work in every scene.

use bevy::{input::keyboard::Key, prelude::*};

use crate::AppSet;

pub(super) fn plugin(app: &mut App) {
    app.add_systems(Update, quit_on_esc_or_q.in_set(AppSet::Input));
}

/// `q` or `Esc` closes the app, in every scene.
fn quit_on_esc_or_q(
    keys: Res<ButtonInput<KeyCode>>,
    logical: Res<ButtonInput<Key>>,
    mut exit: MessageWriter<AppExit>,
) {
    let q = Key::Character("q".into());
    if keys.just_pressed(KeyCode::Escape) || logical.just_pressed(q) {
        exit.write(AppExit::Success);
    }
}
