//! Keymaps as data: tables of key → action, each row with its label. The input systems and the
//! on-screen help are both driven from the tables, so they can never disagree.

use bevy::{
    input::{ButtonState, keyboard::KeyboardInput},
    prelude::*,
};
use serde::Serialize;

use super::keys::KeyName;
use crate::{text::Texts, text_id};

/// What holding a key down does.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Held {
    /// A step for the press and one for every auto-repeat, as the labs' glut programs do.
    Repeats,
    /// The press only: for toggles, which would flicker on repeat.
    Once,
}

/// One row of a keymap: pressing `key` triggers `action`.
#[derive(Clone, Copy, Debug)]
pub struct Binding<A: 'static> {
    /// The key.
    pub key: KeyName,
    /// What it does, sent as [`Triggered`]`(action)`.
    pub action: A,
    /// What the help overlay says it does: a text id ([`crate::text_id!`]), or plain text
    /// that is shown as it is.
    pub label: &'static str,
    /// Whether auto-repeat triggers it again.
    pub held: Held,
}

impl<A> Binding<A> {
    /// A key that steps again on every auto-repeat while held.
    pub const fn repeats(key: KeyName, action: A, label: &'static str) -> Self {
        Self {
            key,
            action,
            label,
            held: Held::Repeats,
        }
    }

    /// A key that acts once per press (toggles).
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

/// Whether something else has the keyboard (a text field of the window's interface has
/// focus): keymaps then ignore the keys. The interface keeps it up to date.
#[derive(Resource, Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct KeyboardTaken(pub bool);

/// One line of the help overlay.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HelpLine {
    /// The key or keys (`c`, `C`).
    pub keys: Vec<KeyName>,
    /// What they do: a text id (see [`crate::text`]).
    pub label: &'static str,
    /// Whether holding them repeats.
    pub held: Held,
}

impl HelpLine {
    /// The keys as the overlay shows them: `c / C`.
    pub fn keys_text(&self) -> String {
        let labels: Vec<String> = self.keys.iter().map(|key| key.label()).collect();
        labels.join(" / ")
    }

    /// What the keys do, in `texts`' language, with "(held: repeats)" for keys that step
    /// again while held.
    pub fn action_text(&self, texts: &Texts) -> String {
        let action = texts.get(self.label);
        match self.held {
            Held::Repeats => texts.fill(text_id!("help.held_repeats"), &[&action]),
            Held::Once => action.to_string(),
        }
    }
}

/// The help lines of a keymap: consecutive rows with the same label share a line (`c / C`).
pub fn help_lines<A>(keymap: &[Binding<A>]) -> Vec<HelpLine> {
    let mut lines: Vec<HelpLine> = Vec::new();
    for binding in keymap {
        match lines.last_mut() {
            Some(last) if last.label == binding.label => last.keys.push(binding.key),
            _ => lines.push(HelpLine {
                keys: vec![binding.key],
                label: binding.label,
                held: binding.held,
            }),
        }
    }
    lines
}

/// A system that turns the keyboard's press messages into `Triggered` actions of `keymap`.
/// Keys are ignored while [`KeyboardTaken`] says a text field has them.
pub fn dispatch<A: Copy + Send + Sync + 'static>(
    keymap: &[Binding<A>],
) -> impl FnMut(MessageReader<KeyboardInput>, MessageWriter<Triggered<A>>, Option<Res<KeyboardTaken>>)
+ use<A> {
    let keymap = keymap.to_vec();
    move |mut keys, mut triggered, taken| {
        if taken.is_some_and(|taken| taken.0) {
            keys.clear();
            return;
        }
        for key in keys.read() {
            if key.state != ButtonState::Pressed {
                continue;
            }
            for binding in &keymap {
                if binding.key.matches(&key.logical_key)
                    && (!key.repeat || binding.held == Held::Repeats)
                {
                    triggered.write(Triggered(binding.action));
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use bevy::input::keyboard::Key;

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
    fn help_lines_pair_lower_and_upper_case() {
        let lines = help_lines(KEYS);
        assert_eq!(lines.len(), 2);
        assert_eq!(lines[0].keys_text(), "c / C");
        assert_eq!(lines[1].keys_text(), "Space");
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

    #[test]
    fn a_taken_keyboard_triggers_nothing() {
        let mut app = App::new();
        app.add_message::<KeyboardInput>()
            .add_message::<Triggered<Test>>()
            .insert_resource(KeyboardTaken(true))
            .add_systems(Update, dispatch(KEYS));
        app.world_mut().write_message(KeyboardInput {
            key_code: KeyCode::KeyC,
            logical_key: Key::Character("c".into()),
            state: ButtonState::Pressed,
            text: None,
            repeat: false,
            window: Entity::PLACEHOLDER,
        });
        app.update();
        let messages = app.world().resource::<Messages<Triggered<Test>>>();
        assert_eq!(messages.iter_current_update_messages().count(), 0);
    }
}
