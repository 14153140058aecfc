//! Key presses as a keyboard sends them, for scripts and tests.

use bevy::{
    input::{
        ButtonState,
        keyboard::{Key, KeyboardInput},
    },
    prelude::*,
};

/// A key as a keyboard reports it: the physical key, the character it types, and whether
/// Shift is held for it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct KeyStroke {
    pub key_code: KeyCode,
    pub logical_key: Key,
    pub shift: bool,
}

impl KeyStroke {
    /// A letter key: `'c'` is c, `'C'` is Shift+c.
    pub fn letter(c: char) -> Self {
        let lower = c.to_ascii_lowercase();
        let key_code = match lower {
            'a'..='z' => LETTER_CODES[(lower as u8 - b'a') as usize],
            _ => panic!("KeyStroke::letter takes a letter, got {c:?}"),
        };
        Self {
            key_code,
            logical_key: Key::Character(c.to_string().into()),
            shift: c.is_ascii_uppercase(),
        }
    }

    /// A key that types no character (`Escape`, `ArrowUp`, `Space`...).
    pub fn named(key_code: KeyCode, logical_key: Key) -> Self {
        Self {
            key_code,
            logical_key,
            shift: false,
        }
    }
}

const LETTER_CODES: [KeyCode; 26] = [
    KeyCode::KeyA,
    KeyCode::KeyB,
    KeyCode::KeyC,
    KeyCode::KeyD,
    KeyCode::KeyE,
    KeyCode::KeyF,
    KeyCode::KeyG,
    KeyCode::KeyH,
    KeyCode::KeyI,
    KeyCode::KeyJ,
    KeyCode::KeyK,
    KeyCode::KeyL,
    KeyCode::KeyM,
    KeyCode::KeyN,
    KeyCode::KeyO,
    KeyCode::KeyP,
    KeyCode::KeyQ,
    KeyCode::KeyR,
    KeyCode::KeyS,
    KeyCode::KeyT,
    KeyCode::KeyU,
    KeyCode::KeyV,
    KeyCode::KeyW,
    KeyCode::KeyX,
    KeyCode::KeyY,
    KeyCode::KeyZ,
];

/// Writes the keyboard messages a real keyboard would send for `stroke` (Shift first on the
/// way down, last on the way up), into the same input path winit feeds.
pub fn send_key(world: &mut World, stroke: &KeyStroke, state: ButtonState) {
    let shift = KeyboardInput {
        key_code: KeyCode::ShiftLeft,
        logical_key: Key::Shift,
        state,
        text: None,
        repeat: false,
        window: Entity::PLACEHOLDER,
    };
    let key = KeyboardInput {
        key_code: stroke.key_code,
        logical_key: stroke.logical_key.clone(),
        state,
        text: match (&stroke.logical_key, state) {
            (Key::Character(c), ButtonState::Pressed) => Some(c.clone()),
            _ => None,
        },
        repeat: false,
        window: Entity::PLACEHOLDER,
    };
    let mut messages = world.resource_mut::<Messages<KeyboardInput>>();
    match (stroke.shift, state) {
        (false, _) => {
            messages.write(key);
        }
        (true, ButtonState::Pressed) => {
            messages.write(shift);
            messages.write(key);
        }
        (true, ButtonState::Released) => {
            messages.write(key);
            messages.write(shift);
        }
    }
}
