//! Keymaps as data: one table per scene (key → action, with its label). The input systems and
//! the on-screen help are both driven from the table, so they can never disagree.

use bevy::{
    input::{
        ButtonState,
        keyboard::{Key, KeyboardInput},
    },
    prelude::*,
};
use bevy_egui::input::EguiWantsInput;

use crate::scenes::Scene;
use serde::Serialize;

/// A key as a keymap names it: the character it types (so `c` and `C` differ, as Shift makes
/// them), or a named key.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
pub enum KeyName {
    Char(char),
    Space,
    Backspace,
    Tab,
    Escape,
    Up,
    Down,
    Left,
    Right,
    F(u8),
}

impl KeyName {
    /// Whether a key event with this logical key is this key.
    pub fn matches(self, key: &Key) -> bool {
        match (self, key) {
            (KeyName::Char(c), Key::Character(s)) => {
                let mut chars = s.chars();
                chars.next() == Some(c) && chars.next().is_none()
            }
            (KeyName::Space, Key::Space) => true,
            (KeyName::Space, Key::Character(s)) => s.as_str() == " ",
            (KeyName::Backspace, Key::Backspace)
            | (KeyName::Tab, Key::Tab)
            | (KeyName::Escape, Key::Escape)
            | (KeyName::Up, Key::ArrowUp)
            | (KeyName::Down, Key::ArrowDown)
            | (KeyName::Left, Key::ArrowLeft)
            | (KeyName::Right, Key::ArrowRight) => true,
            (KeyName::F(n), key) => function_key(n).as_ref() == Some(key),
            _ => false,
        }
    }

    /// How the help overlay writes the key.
    pub fn label(self) -> String {
        match self {
            KeyName::Char(c) => c.to_string(),
            KeyName::Space => "Space".into(),
            KeyName::Backspace => "Backspace".into(),
            KeyName::Tab => "Tab".into(),
            KeyName::Escape => "Esc".into(),
            KeyName::Up => "↑".into(),
            KeyName::Down => "↓".into(),
            KeyName::Left => "←".into(),
            KeyName::Right => "→".into(),
            KeyName::F(n) => format!("F{n}"),
        }
    }
}

pub(crate) fn function_key(n: u8) -> Option<Key> {
    Some(match n {
        1 => Key::F1,
        2 => Key::F2,
        3 => Key::F3,
        4 => Key::F4,
        5 => Key::F5,
        6 => Key::F6,
        7 => Key::F7,
        8 => Key::F8,
        9 => Key::F9,
        10 => Key::F10,
        11 => Key::F11,
        12 => Key::F12,
        _ => return None,
    })
}

/// What holding a key down does.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Held {
    /// A step for the press and one for every auto-repeat, as the labs' glut programs do.
    Repeats,
    /// The press only: for toggles, which would flicker on repeat.
    Once,
}

/// One row of a keymap.
#[derive(Clone, Copy, Debug)]
pub struct Binding<A: 'static> {
    pub key: KeyName,
    pub action: A,
    pub label: &'static str,
    pub held: Held,
}

impl<A> Binding<A> {
    pub const fn repeats(key: KeyName, action: A, label: &'static str) -> Self {
        Self {
            key,
            action,
            label,
            held: Held::Repeats,
        }
    }

    pub const fn once(key: KeyName, action: A, label: &'static str) -> Self {
        Self {
            key,
            action,
            label,
            held: Held::Once,
        }
    }
}

/// Sent when a key of a keymap is pressed (or auto-repeats, for [`Held::Repeats`]).
#[derive(Message, Clone, Copy, Debug, PartialEq)]
pub struct Triggered<A: Send + Sync + 'static>(pub A);

/// One line of the help overlay.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct HelpLine {
    pub key: String,
    pub label: &'static str,
    pub held: Held,
}

/// The help lines of a keymap: consecutive rows with the same label share a line (`c` / `C`).
pub fn help_lines<A>(keymap: &[Binding<A>]) -> Vec<HelpLine> {
    let mut lines: Vec<HelpLine> = Vec::new();
    for binding in keymap {
        match lines.last_mut() {
            Some(last) if last.label == binding.label => {
                last.key = format!("{} / {}", last.key, binding.key.label());
            }
            _ => lines.push(HelpLine {
                key: binding.key.label(),
                label: binding.label,
                held: binding.held,
            }),
        }
    }
    lines
}

/// A system that turns the keyboard's press messages into `Triggered` actions of `keymap`.
/// Keys go to a text field instead while one has focus.
pub fn dispatch<A: Copy + Send + Sync + 'static>(
    keymap: &'static [Binding<A>],
) -> impl FnMut(MessageReader<KeyboardInput>, MessageWriter<Triggered<A>>, Option<Res<EguiWantsInput>>)
{
    move |mut keys, mut triggered, egui| {
        if egui.is_some_and(|egui| egui.wants_keyboard_input()) {
            keys.clear();
            return;
        }
        for key in keys.read() {
            if key.state != ButtonState::Pressed {
                continue;
            }
            for binding in keymap {
                if binding.key.matches(&key.logical_key)
                    && (!key.repeat || binding.held == Held::Repeats)
                {
                    triggered.write(Triggered(binding.action));
                }
            }
        }
    }
}

/// Every scene's help lines, for the overlay.
#[derive(Resource, Default)]
pub struct SceneKeymaps(pub bevy::platform::collections::HashMap<Scene, Vec<HelpLine>>);

/// Adds a scene's keymap: its action messages, its dispatch system while the scene is active,
/// and its lines in the help overlay.
pub fn add_keymap<A: Copy + Send + Sync + 'static>(
    app: &mut App,
    scene: Scene,
    keymap: &'static [Binding<A>],
) {
    app.add_message::<Triggered<A>>().add_systems(
        Update,
        dispatch(keymap)
            .in_set(crate::AppSet::Input)
            .run_if(in_state(scene)),
    );
    app.world_mut()
        .get_resource_or_init::<SceneKeymaps>()
        .0
        .insert(scene, help_lines(keymap));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Clone, Copy, Debug, PartialEq)]
    enum Test {
        Next,
        Previous,
        Toggle,
    }

    const KEYS: &[Binding<Test>] = &[
        Binding::repeats(KeyName::Char('c'), Test::Next, "colour"),
        Binding::repeats(KeyName::Char('C'), Test::Previous, "colour"),
        Binding::once(KeyName::Space, Test::Toggle, "toggle"),
    ];

    #[test]
    fn case_tells_lower_from_upper() {
        assert!(KeyName::Char('c').matches(&Key::Character("c".into())));
        assert!(!KeyName::Char('c').matches(&Key::Character("C".into())));
        assert!(KeyName::Char('+').matches(&Key::Character("+".into())));
        assert!(KeyName::F(1).matches(&Key::F1));
        assert!(KeyName::Space.matches(&Key::Space));
    }

    #[test]
    fn help_lines_pair_lower_and_upper_case() {
        let lines = help_lines(KEYS);
        assert_eq!(lines.len(), 2);
        assert_eq!(lines[0].key, "c / C");
        assert_eq!(lines[1].key, "Space");
    }

    #[test]
    fn repeats_step_and_toggles_ignore_repeats() {
        let mut app = App::new();
        app.add_message::<KeyboardInput>()
            .add_message::<Triggered<Test>>()
            .add_systems(Update, dispatch(KEYS));
        let press = |key: Key, repeat: bool| KeyboardInput {
            key_code: KeyCode::KeyC,
            logical_key: key,
            state: ButtonState::Pressed,
            text: None,
            repeat,
            window: Entity::PLACEHOLDER,
        };
        let world = app.world_mut();
        world.write_message(press(Key::Character("c".into()), false));
        world.write_message(press(Key::Character("c".into()), true));
        world.write_message(press(Key::Space, false));
        world.write_message(press(Key::Space, true));
        app.update();
        let messages = app.world().resource::<Messages<Triggered<Test>>>();
        let got: Vec<Test> = messages
            .iter_current_update_messages()
            .map(|t| t.0)
            .collect();
        assert_eq!(got, vec![Test::Next, Test::Next, Test::Toggle]);
    }
}
