//! Scripted input: `"c c r wait=60 s"` — key tokens pressed for one frame each, `wait=N`
//! running N frames — or the same in a file ([`parse_script_file`]): steps on as many lines
//! as you like, `#` starting a comment.

use super::keys::{KeyName, KeyStroke, script_key_names};

/// One step of a key script.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ScriptStep {
    /// Pressed for one frame, released at the start of the next.
    Key(KeyStroke),
    /// Run this many frames.
    Wait(u32),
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
    let tokens = script.split_whitespace().count();
    if tokens > MAX_SCRIPT_TOKENS {
        return Err(format!(
            "the script has {tokens} tokens; at most {MAX_SCRIPT_TOKENS}"
        ));
    }
    let steps = script
        .split_whitespace()
        .map(parse_token)
        .collect::<Result<Vec<_>, _>>()?;
    let frames: u64 = steps
        .iter()
        .map(|step| match step {
            ScriptStep::Key(_) => 1,
            ScriptStep::Wait(frames) => u64::from(*frames),
        })
        .sum();
    if frames > MAX_SCRIPT_FRAMES {
        return Err(format!(
            "the script runs {frames} frames; at most {MAX_SCRIPT_FRAMES} (an hour at 60 frames per second)"
        ));
    }
    Ok(steps)
}

/// The most bytes a script file may have.
pub const MAX_SCRIPT_FILE_BYTES: usize = 1 << 20;

/// Parses the text of a script file: the same steps as [`parse_script`], any number a line,
/// `#` to the line's end a comment. An error names the line and column (`3:7: unknown key
/// 'Ctrl'…`), and the file's bounds are the script's.
pub fn parse_script_file(text: &str) -> Result<Vec<ScriptStep>, String> {
    if text.len() > MAX_SCRIPT_FILE_BYTES {
        return Err(format!(
            "the file has {} bytes; at most {MAX_SCRIPT_FILE_BYTES}",
            text.len()
        ));
    }
    let mut script = String::new();
    for (number, line) in text.lines().enumerate() {
        let code = line.split('#').next().unwrap_or_default();
        // Each word with its byte offset in the line (a word is a slice of it).
        let words = code.split_whitespace();
        for (at, token) in words.map(|w| (w.as_ptr() as usize - code.as_ptr() as usize, w)) {
            let column = code[..at].chars().count() + 1;
            parse_token(token).map_err(|e| format!("{}:{column}: {e}", number + 1))?;
            script.push_str(token);
            script.push(' ');
        }
    }
    parse_script(&script)
}

fn parse_token(token: &str) -> Result<ScriptStep, String> {
    if let Some(frames) = token.strip_prefix("wait=") {
        return frames
            .parse::<u32>()
            .map(ScriptStep::Wait)
            .map_err(|_| format!("'{token}': wait=N takes a whole number of frames"));
    }
    KeyName::from_token(token)
        .and_then(KeyName::stroke)
        .map(ScriptStep::Key)
        .ok_or_else(|| {
            format!(
                "unknown key '{token}': use a letter (C is Shift+c), wait=N, or one of {}",
                script_key_names()
            )
        })
}

#[cfg(test)]
mod tests {
    use bevy::prelude::KeyCode;

    use super::*;

    #[test]
    fn a_file_has_lines_and_comments_and_says_where_it_is_wrong() {
        let file = "# a play\nc c   # twice\n\nwait=60 s\n";
        assert_eq!(
            parse_script_file(file).unwrap(),
            parse_script("c c wait=60 s").unwrap()
        );
        let error = parse_script_file("c\nwait=2  Ctrl\n").unwrap_err();
        assert!(error.starts_with("2:9: unknown key 'Ctrl'"), "{error}");
        let error = parse_script_file("c\n  wait=x").unwrap_err();
        assert!(error.starts_with("2:3: 'wait=x'"), "{error}");
        let long = "wait=216000 c\n";
        assert!(parse_script_file(long).unwrap_err().contains("at most"));
    }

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
    fn unknown_tokens_are_named() {
        for bad in ["F13", "wait=x", "Ctrl", "cc", "7"] {
            let error = parse_script(&format!("c {bad}")).unwrap_err();
            assert!(error.contains(bad), "{error}");
        }
    }
}
