//! Scripted input: `"c c r wait=60 s"` — key tokens pressed for one frame each, `wait=N`
//! running N frames.

use bevy::{input::keyboard::Key, prelude::*};

use super::{keyboard::KeyStroke, keymap::function_key};

/// One step of a key script.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ScriptStep {
    /// Pressed for one frame, released at the start of the next.
    Key(KeyStroke),
    /// Run this many frames.
    Wait(u32),
}

/// The names a script may use for keys that type no letter.
pub const KEY_NAMES: &str =
    "Space, Backspace, Up, Down, Left, Right, Plus, Minus, Esc, Tab, F1…F12";

/// A parsed key script.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct KeyScript(pub Vec<ScriptStep>);

/// Parses a script; an unknown token is an error naming it.
pub fn parse_script(script: &str) -> Result<Vec<ScriptStep>, String> {
    script.split_whitespace().map(parse_token).collect()
}

fn parse_token(token: &str) -> Result<ScriptStep, String> {
    if let Some(frames) = token.strip_prefix("wait=") {
        return frames
            .parse::<u32>()
            .map(ScriptStep::Wait)
            .map_err(|_| format!("'{token}': wait=N takes a whole number of frames"));
    }
    let mut chars = token.chars();
    if let (Some(c), None) = (chars.next(), chars.next())
        && c.is_ascii_alphabetic()
    {
        return Ok(ScriptStep::Key(KeyStroke::letter(c)));
    }
    let named =
        |key_code, logical_key| Ok(ScriptStep::Key(KeyStroke::named(key_code, logical_key)));
    match token {
        "Space" => named(KeyCode::Space, Key::Space),
        "Backspace" => named(KeyCode::Backspace, Key::Backspace),
        "Up" => named(KeyCode::ArrowUp, Key::ArrowUp),
        "Down" => named(KeyCode::ArrowDown, Key::ArrowDown),
        "Left" => named(KeyCode::ArrowLeft, Key::ArrowLeft),
        "Right" => named(KeyCode::ArrowRight, Key::ArrowRight),
        "Plus" | "+" => named(KeyCode::NumpadAdd, Key::Character("+".into())),
        "Minus" | "-" => named(KeyCode::Minus, Key::Character("-".into())),
        "Esc" => named(KeyCode::Escape, Key::Escape),
        "Tab" => named(KeyCode::Tab, Key::Tab),
        _ => {
            let f = token
                .strip_prefix('F')
                .and_then(|n| n.parse::<u8>().ok())
                .and_then(|n| function_key(n).map(|key| (n, key)));
            match f {
                Some((n, key)) => named(F_CODES[n as usize - 1], key),
                None => Err(format!(
                    "unknown key '{token}': use a letter (C is Shift+c), wait=N, or one of {KEY_NAMES}"
                )),
            }
        }
    }
}

const F_CODES: [KeyCode; 12] = [
    KeyCode::F1,
    KeyCode::F2,
    KeyCode::F3,
    KeyCode::F4,
    KeyCode::F5,
    KeyCode::F6,
    KeyCode::F7,
    KeyCode::F8,
    KeyCode::F9,
    KeyCode::F10,
    KeyCode::F11,
    KeyCode::F12,
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_the_issue_example() {
        let steps = parse_script("c c r wait=60 s").unwrap();
        assert_eq!(steps.len(), 5);
        assert_eq!(steps[3], ScriptStep::Wait(60));
        let ScriptStep::Key(c) = &steps[0] else {
            panic!()
        };
        assert!(!c.shift);
        let ScriptStep::Key(upper) = &parse_script("C").unwrap()[0] else {
            panic!()
        };
        assert!(upper.shift && upper.key_code == KeyCode::KeyC);
    }

    #[test]
    fn names_and_function_keys() {
        let steps = parse_script("Space Backspace Up Down Left Right Plus Minus Esc Tab F1 F12");
        assert_eq!(steps.unwrap().len(), 12);
    }

    #[test]
    fn unknown_tokens_are_named() {
        for bad in ["F13", "wait=x", "Ctrl", "cc", "7"] {
            let error = parse_script(&format!("c {bad}")).unwrap_err();
            assert!(error.contains(bad), "{error}");
        }
    }
}
