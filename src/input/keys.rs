//! Every key the app knows by name, in one table: how a keymap names it ([`KeyName`]), how the
//! help overlay writes it, how a key script spells it, and what a keyboard sends for it
//! ([`KeyStroke`]).

use bevy::{
    input::{
        ButtonState,
        keyboard::{Key, KeyboardInput},
    },
    prelude::*,
};
use serde::Serialize;

/// A key as a keymap names it: the character it types (so `c` and `C` differ, as Shift makes
/// them), or a named key.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
pub enum KeyName {
    /// A key that types this character (`'c'`, `'C'` for Shift+c, `'+'`).
    Char(char),
    /// The space bar.
    Space,
    /// Backspace.
    Backspace,
    /// Tab.
    Tab,
    /// Escape.
    Escape,
    /// The up arrow.
    Up,
    /// The down arrow.
    Down,
    /// The left arrow.
    Left,
    /// The right arrow.
    Right,
    /// A function key, `F(1)` … `F(12)`.
    F(u8),
}

/// One row of the key table.
struct KeyRow {
    /// How a key script writes it (`--keys`); the help overlay writes it the same way unless
    /// `label` says otherwise.
    token: &'static str,
    label: &'static str,
    name: KeyName,
    code: KeyCode,
    /// The logical key winit reports; `None` for keys that type their character.
    logical: Option<Key>,
}

const fn row(
    token: &'static str,
    label: &'static str,
    name: KeyName,
    code: KeyCode,
    logical: Key,
) -> KeyRow {
    KeyRow {
        token,
        label,
        name,
        code,
        logical: Some(logical),
    }
}

const fn letter(token: &'static str, c: char, code: KeyCode) -> KeyRow {
    KeyRow {
        token,
        label: token,
        name: KeyName::Char(c),
        code,
        logical: None,
    }
}

/// The one table of key names. Letters are listed lower case; Shift makes the upper case.
static KEY_TABLE: [KeyRow; 48] = [
    letter("a", 'a', KeyCode::KeyA),
    letter("b", 'b', KeyCode::KeyB),
    letter("c", 'c', KeyCode::KeyC),
    letter("d", 'd', KeyCode::KeyD),
    letter("e", 'e', KeyCode::KeyE),
    letter("f", 'f', KeyCode::KeyF),
    letter("g", 'g', KeyCode::KeyG),
    letter("h", 'h', KeyCode::KeyH),
    letter("i", 'i', KeyCode::KeyI),
    letter("j", 'j', KeyCode::KeyJ),
    letter("k", 'k', KeyCode::KeyK),
    letter("l", 'l', KeyCode::KeyL),
    letter("m", 'm', KeyCode::KeyM),
    letter("n", 'n', KeyCode::KeyN),
    letter("o", 'o', KeyCode::KeyO),
    letter("p", 'p', KeyCode::KeyP),
    letter("q", 'q', KeyCode::KeyQ),
    letter("r", 'r', KeyCode::KeyR),
    letter("s", 's', KeyCode::KeyS),
    letter("t", 't', KeyCode::KeyT),
    letter("u", 'u', KeyCode::KeyU),
    letter("v", 'v', KeyCode::KeyV),
    letter("w", 'w', KeyCode::KeyW),
    letter("x", 'x', KeyCode::KeyX),
    letter("y", 'y', KeyCode::KeyY),
    letter("z", 'z', KeyCode::KeyZ),
    letter("Plus", '+', KeyCode::NumpadAdd),
    letter("Minus", '-', KeyCode::Minus),
    row("Space", "Space", KeyName::Space, KeyCode::Space, Key::Space),
    row(
        "Backspace",
        "Backspace",
        KeyName::Backspace,
        KeyCode::Backspace,
        Key::Backspace,
    ),
    row("Tab", "Tab", KeyName::Tab, KeyCode::Tab, Key::Tab),
    row("Esc", "Esc", KeyName::Escape, KeyCode::Escape, Key::Escape),
    row("Up", "↑", KeyName::Up, KeyCode::ArrowUp, Key::ArrowUp),
    row(
        "Down",
        "↓",
        KeyName::Down,
        KeyCode::ArrowDown,
        Key::ArrowDown,
    ),
    row(
        "Left",
        "←",
        KeyName::Left,
        KeyCode::ArrowLeft,
        Key::ArrowLeft,
    ),
    row(
        "Right",
        "→",
        KeyName::Right,
        KeyCode::ArrowRight,
        Key::ArrowRight,
    ),
    row("F1", "F1", KeyName::F(1), KeyCode::F1, Key::F1),
    row("F2", "F2", KeyName::F(2), KeyCode::F2, Key::F2),
    row("F3", "F3", KeyName::F(3), KeyCode::F3, Key::F3),
    row("F4", "F4", KeyName::F(4), KeyCode::F4, Key::F4),
    row("F5", "F5", KeyName::F(5), KeyCode::F5, Key::F5),
    row("F6", "F6", KeyName::F(6), KeyCode::F6, Key::F6),
    row("F7", "F7", KeyName::F(7), KeyCode::F7, Key::F7),
    row("F8", "F8", KeyName::F(8), KeyCode::F8, Key::F8),
    row("F9", "F9", KeyName::F(9), KeyCode::F9, Key::F9),
    row("F10", "F10", KeyName::F(10), KeyCode::F10, Key::F10),
    row("F11", "F11", KeyName::F(11), KeyCode::F11, Key::F11),
    row("F12", "F12", KeyName::F(12), KeyCode::F12, Key::F12),
];

/// The script names of the keys that type no letter, for error messages and `--help`.
pub fn script_key_names() -> String {
    let named: Vec<&str> = KEY_TABLE
        .iter()
        .filter(|row| !matches!(row.name, KeyName::Char(c) if c.is_ascii_alphabetic()))
        .map(|row| row.token)
        .collect();
    named.join(" ")
}

impl KeyName {
    fn row(self) -> Option<&'static KeyRow> {
        let base = match self {
            KeyName::Char(c) => KeyName::Char(c.to_ascii_lowercase()),
            other => other,
        };
        KEY_TABLE.iter().find(|row| row.name == base)
    }

    /// The key a key-script token names: a letter (`C` is Shift+c) or a name of the table
    /// (`Space`, `Plus` or `+`, `F1`…).
    pub fn from_token(token: &str) -> Option<KeyName> {
        let mut chars = token.chars();
        if let (Some(c), None) = (chars.next(), chars.next())
            && (c.is_ascii_alphabetic() || c == '+' || c == '-')
        {
            return Some(KeyName::Char(c));
        }
        KEY_TABLE
            .iter()
            .find(|row| row.token == token)
            .map(|row| row.name)
    }

    /// Whether a key event with this logical key is this key.
    pub fn matches(self, key: &Key) -> bool {
        match (self, key) {
            (KeyName::Char(c), Key::Character(s)) => {
                let mut chars = s.chars();
                chars.next() == Some(c) && chars.next().is_none()
            }
            (KeyName::Space, Key::Character(s)) => s.as_str() == " ",
            (name, key) => name
                .row()
                .and_then(|row| row.logical.as_ref())
                .is_some_and(|logical| logical == key),
        }
    }

    /// The key of the table a key event with this logical key is, if any (`None` for keys
    /// the app has no name for: Shift alone, digits).
    pub fn of_logical(key: &Key) -> Option<KeyName> {
        KEY_TABLE.iter().find_map(|row| {
            let name = match row.name {
                KeyName::Char(c) if c.is_ascii_alphabetic() => [c, c.to_ascii_uppercase()]
                    .into_iter()
                    .map(KeyName::Char)
                    .find(|n| n.matches(key))?,
                other => other.matches(key).then_some(other)?,
            };
            Some(name)
        })
    }

    /// How a key script writes the key (`c`, `C`, `Space`, `Plus`, `F3`…).
    pub fn token(self) -> String {
        match self {
            KeyName::Char(c) if c.is_ascii_alphabetic() => c.to_string(),
            other => other.row().map_or("?", |row| row.token).to_string(),
        }
    }

    /// How the help overlay writes the key.
    pub fn label(self) -> String {
        match self {
            KeyName::Char(c) => c.to_string(),
            other => other.row().map_or("?", |row| row.label).to_string(),
        }
    }

    /// What a keyboard sends for this key: `None` for a character no key of the table types.
    pub fn stroke(self) -> Option<KeyStroke> {
        let row = self.row()?;
        Some(match self {
            KeyName::Char(c) => KeyStroke {
                key_code: row.code,
                logical_key: Key::Character(c.to_string().into()),
                shift: c.is_ascii_uppercase(),
            },
            _ => KeyStroke {
                key_code: row.code,
                logical_key: row.logical.clone()?,
                shift: false,
            },
        })
    }
}

/// A key as a keyboard reports it: the physical key, the logical key (the character it types,
/// or a named key), and whether Shift is held for it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct KeyStroke {
    /// The physical key.
    pub key_code: KeyCode,
    /// What the key means with the modifiers held (`c`, `C`, `Tab`...).
    pub logical_key: Key,
    /// Shift is pressed before the key and released after it.
    pub shift: bool,
}

impl KeyStroke {
    /// A letter key: `'c'` is c, `'C'` is Shift+c. Panics on anything but a letter (a
    /// programming mistake; scripts go through [`KeyName::from_token`]).
    pub fn letter(c: char) -> Self {
        assert!(
            c.is_ascii_alphabetic(),
            "KeyStroke::letter takes a letter, got {c:?}"
        );
        KeyName::Char(c)
            .stroke()
            .expect("every letter is in the table")
    }

    /// The stroke of a named key (`KeyName::Tab`, `KeyName::F(3)`...). Panics on a name not
    /// in the table (`F(13)`), a programming mistake.
    pub fn key(name: KeyName) -> Self {
        name.stroke()
            .unwrap_or_else(|| panic!("{name:?} is not a key of the table"))
    }
}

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

/// Writes the message a keyboard sends while `stroke` is held down and the system's
/// auto-repeat fires: a press with `repeat` set (Shift stays down, so it is not sent again).
pub fn send_key_repeat(world: &mut World, stroke: &KeyStroke) {
    world.write_message(KeyboardInput {
        key_code: stroke.key_code,
        logical_key: stroke.logical_key.clone(),
        state: ButtonState::Pressed,
        text: match &stroke.logical_key {
            Key::Character(c) => Some(c.clone()),
            _ => None,
        },
        repeat: true,
        window: Entity::PLACEHOLDER,
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_stroke_is_found_again_from_its_logical_key() {
        for row in &KEY_TABLE {
            let stroke = row.name.stroke().unwrap();
            assert_eq!(KeyName::of_logical(&stroke.logical_key), Some(row.name));
        }
        let upper = KeyStroke::letter('C').logical_key;
        assert_eq!(KeyName::of_logical(&upper), Some(KeyName::Char('C')));
        assert_eq!(KeyName::of_logical(&Key::Shift), None);
        assert_eq!(KeyName::of_logical(&Key::Character("7".into())), None);
    }

    #[test]
    fn case_tells_lower_from_upper() {
        assert!(KeyName::Char('c').matches(&Key::Character("c".into())));
        assert!(!KeyName::Char('c').matches(&Key::Character("C".into())));
        assert!(KeyName::Char('+').matches(&Key::Character("+".into())));
        assert!(KeyName::F(1).matches(&Key::F1));
        assert!(!KeyName::F(1).matches(&Key::F2));
        assert!(KeyName::Space.matches(&Key::Space));
        assert!(KeyName::Up.matches(&Key::ArrowUp));
    }

    #[test]
    fn every_row_round_trips_through_its_token_and_stroke() {
        for row in &KEY_TABLE {
            assert_eq!(
                KeyName::from_token(row.token),
                Some(row.name),
                "{}",
                row.token
            );
            let stroke = row.name.stroke().unwrap();
            assert_eq!(stroke.key_code, row.code);
            assert!(row.name.matches(&stroke.logical_key), "{}", row.token);
        }
        let upper = KeyStroke::letter('C');
        assert!(upper.shift && upper.key_code == KeyCode::KeyC);
        assert_eq!(KeyName::Char('C').label(), "C");
        assert_eq!(KeyName::Char('C').token(), "C");
        assert_eq!(KeyName::F(12).label(), "F12");
        assert_eq!(KeyName::from_token("+"), Some(KeyName::Char('+')));
        assert_eq!(KeyName::from_token("F13"), None);
        assert!(KeyName::F(13).stroke().is_none());
    }
}
