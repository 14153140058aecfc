//! Scripted input: `"c c r wait=60 s"` — key tokens pressed for one frame each, `wait=N`
//! running N frames, `hold=Up:30` a key held down for 30 frames (auto-repeating as a
//! keyboard does), `down=K` / `up=K` / `repeat=K` one key message each. A file of them, with
//! the panel's edits and a header, is a play ([`crate::play`]).

use super::keys::{KeyName, KeyStroke, script_key_names};

/// A held key's first auto-repeat comes this many frames after the press (0.5 s at 60 frames
/// a second, a desktop's usual delay)…
pub const HOLD_REPEAT_DELAY_FRAMES: u32 = 30;
/// …and the next ones every this many frames (30 a second, a desktop's usual rate).
pub const HOLD_REPEAT_EVERY_FRAMES: u32 = 2;

/// One step of a key script. The message steps (`Down`, `Up`, `Repeat`) take no frame of their
/// own: they are read by the next frame that runs, with any others sent before it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ScriptStep {
    /// Pressed for one frame, released at the start of the next.
    Key(KeyStroke),
    /// Run this many frames.
    Wait(u32),
    /// Held down for this many frames, auto-repeating after [`HOLD_REPEAT_DELAY_FRAMES`] every
    /// [`HOLD_REPEAT_EVERY_FRAMES`], released at the start of the next frame.
    Hold(KeyStroke, u32),
    /// The key goes down (`down=Up`).
    Down(KeyStroke),
    /// The key comes up (`up=Up`).
    Up(KeyStroke),
    /// The key, held down, auto-repeats once (`repeat=Up`).
    Repeat(KeyStroke),
}

impl ScriptStep {
    /// How many frames the step runs.
    pub fn frames(&self) -> u64 {
        match self {
            ScriptStep::Key(_) => 1,
            ScriptStep::Wait(frames) | ScriptStep::Hold(_, frames) => u64::from(*frames),
            ScriptStep::Down(_) | ScriptStep::Up(_) | ScriptStep::Repeat(_) => 0,
        }
    }

    /// Whether a held key auto-repeats before frame `frame` of its hold (0 is the press).
    pub fn hold_repeats_at(frame: u32) -> bool {
        frame >= HOLD_REPEAT_DELAY_FRAMES
            && (frame - HOLD_REPEAT_DELAY_FRAMES).is_multiple_of(HOLD_REPEAT_EVERY_FRAMES)
    }

    /// The step as a script writes it (`c`, `wait=60`, `hold=Up:30`, `down=C`); `None` for a
    /// stroke of no key the table names.
    pub fn token(&self) -> Option<String> {
        let name =
            |stroke: &KeyStroke| KeyName::of_logical(&stroke.logical_key).map(KeyName::token);
        Some(match self {
            ScriptStep::Key(stroke) => name(stroke)?,
            ScriptStep::Wait(frames) => format!("wait={frames}"),
            ScriptStep::Hold(stroke, frames) => format!("hold={}:{frames}", name(stroke)?),
            ScriptStep::Down(stroke) => format!("down={}", name(stroke)?),
            ScriptStep::Up(stroke) => format!("up={}", name(stroke)?),
            ScriptStep::Repeat(stroke) => format!("repeat={}", name(stroke)?),
        })
    }
}

/// A parsed key script.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct KeyScript(pub Vec<ScriptStep>);

/// The most frames a script may run: an hour at 60 frames per second.
pub const MAX_SCRIPT_FRAMES: u64 = 216_000;
/// The most tokens a script may have.
pub const MAX_SCRIPT_TOKENS: usize = 100_000;

/// Parses a script; an unknown token is an error naming it, and so is a script longer than
/// [`MAX_SCRIPT_TOKENS`] tokens or [`MAX_SCRIPT_FRAMES`] frames.
pub fn parse_script(script: &str) -> Result<Vec<ScriptStep>, String> {
    let steps = parse_tokens(script, parse_step)?;
    check_frames(steps.iter().map(ScriptStep::frames).sum())?;
    Ok(steps)
}

/// The script's space-separated tokens, each read by `parse`: an error names the first
/// token `parse` refuses, and a script of more than [`MAX_SCRIPT_TOKENS`] is refused whole.
pub fn parse_tokens<T>(
    script: &str,
    parse: impl Fn(&str) -> Result<T, String>,
) -> Result<Vec<T>, String> {
    let tokens = script.split_whitespace().count();
    if tokens > MAX_SCRIPT_TOKENS {
        return Err(format!(
            "the script has {tokens} tokens; at most {MAX_SCRIPT_TOKENS}"
        ));
    }
    script.split_whitespace().map(parse).collect()
}

/// A script of `frames` frames is within [`MAX_SCRIPT_FRAMES`], or the error says by how much.
pub fn check_frames(frames: u64) -> Result<(), String> {
    if frames > MAX_SCRIPT_FRAMES {
        return Err(format!(
            "the script runs {frames} frames; at most {MAX_SCRIPT_FRAMES} (an hour at 60 frames per second)"
        ));
    }
    Ok(())
}

/// The most bytes a script file may have.
pub const MAX_SCRIPT_FILE_BYTES: usize = 1 << 20;

/// Parses one step (`c`, `wait=60`, `hold=Up:30`, `down=Up`, `up=Up`, `repeat=Up`).
pub fn parse_step(token: &str) -> Result<ScriptStep, String> {
    if let Some(frames) = token.strip_prefix("wait=") {
        return frames
            .parse::<u32>()
            .map(ScriptStep::Wait)
            .map_err(|_| format!("'{token}': wait=N takes a whole number of frames"));
    }
    if let Some(hold) = token.strip_prefix("hold=") {
        let malformed = || {
            format!(
                "'{token}': hold=KEY:FRAMES holds a key for a whole number of frames (hold=Up:30)"
            )
        };
        let (key, frames) = hold.rsplit_once(':').ok_or_else(malformed)?;
        let frames = frames
            .parse::<u32>()
            .ok()
            .filter(|f| *f > 0)
            .ok_or_else(malformed)?;
        return Ok(ScriptStep::Hold(stroke(key, token)?, frames));
    }
    if let Some(key) = token.strip_prefix("down=") {
        return stroke(key, token).map(ScriptStep::Down);
    }
    if let Some(key) = token.strip_prefix("up=") {
        return stroke(key, token).map(ScriptStep::Up);
    }
    if let Some(key) = token.strip_prefix("repeat=") {
        return stroke(key, token).map(ScriptStep::Repeat);
    }
    stroke(token, token).map(ScriptStep::Key)
}

/// The stroke of a key's script name; the error quotes the whole `token` it came in.
fn stroke(key: &str, token: &str) -> Result<KeyStroke, String> {
    KeyName::from_token(key).and_then(KeyName::stroke).ok_or_else(|| {
        let within = if key == token { String::new() } else { format!(" in '{token}'") };
        format!(
            "unknown key '{key}'{within}: use a letter (C is Shift+c), wait=N, hold=KEY:N, or one of {}",
            script_key_names()
        )
    })
}

#[cfg(test)]
mod tests {
    use bevy::prelude::KeyCode;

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
        let steps =
            parse_script("Space Backspace Up Down Left Right Plus Minus + - Esc Tab F1 F12");
        assert_eq!(steps.unwrap().len(), 14);
    }

    #[test]
    fn scripts_longer_than_an_hour_or_100000_tokens_are_refused() {
        assert!(parse_script("wait=215999 c").is_ok());
        let error = parse_script("wait=4000000000").unwrap_err();
        assert!(
            error.contains("4000000000 frames; at most 216000"),
            "{error}"
        );
        assert!(parse_script("wait=216000 c").is_err());
        let many = "c ".repeat(MAX_SCRIPT_TOKENS + 1);
        let error = parse_script(&many).unwrap_err();
        assert!(error.contains("100001 tokens"), "{error}");
    }

    #[test]
    fn held_keys_and_key_messages_parse_and_write_back() {
        for token in [
            "hold=Up:30",
            "down=C",
            "up=C",
            "repeat=Plus",
            "wait=7",
            "F3",
            "y",
        ] {
            let step = parse_step(token).unwrap();
            assert_eq!(step.token().as_deref(), Some(token));
        }
        let steps = parse_script("hold=y:45 down=Up wait=3 up=Up").unwrap();
        assert_eq!(steps.iter().map(ScriptStep::frames).sum::<u64>(), 48);
        for bad in [
            "hold=Up",
            "hold=Up:x",
            "hold=Up:0",
            "hold=Ctrl:3",
            "down=",
            "up=7",
        ] {
            let error = parse_step(bad).unwrap_err();
            assert!(error.contains(bad), "{error}");
        }
        // A desktop's repeat: first after half a second, then 30 a second.
        let repeats: Vec<u32> = (0..40)
            .filter(|f| ScriptStep::hold_repeats_at(*f))
            .collect();
        assert_eq!(repeats, [30, 32, 34, 36, 38]);
    }

    #[test]
    fn unknown_tokens_are_named() {
        for bad in ["F13", "wait=x", "Ctrl", "cc", "7"] {
            let error = parse_script(&format!("c {bad}")).unwrap_err();
            assert!(error.contains(bad), "{error}");
        }
    }
}
