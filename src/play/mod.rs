//! Plays: everything a person does in a scene, as a script a headless app replays frame for
//! frame. A play is key steps ([`crate::input::script`]) and the panel's edits
//! ([`crate::lab::edit_text`]), one frame of 1/60 s at a time, after a header that says where
//! it was recorded:
//!
//! ```text
//! # phong-lab play, recorded in the window (F8)
//! scene=crane
//! lang=ko
//! render-scale=0.5
//! edit=mode:phong        # the settings when the recording began
//! wait=12
//! down=Up wait=40 repeat=Up wait=2 up=Up
//! edit=kd:0.35@lower_body
//! hold=y:30
//! ```
//!
//! `render --keys @play.keys` and [`crate::headless::HeadlessApp::replay`] play it; the window
//! writes one when `F8` stops a recording.

pub mod record;

use std::path::{Path, PathBuf};

use crate::{
    input::script::{
        MAX_SCRIPT_FILE_BYTES, MAX_SCRIPT_TOKENS, ScriptStep, check_frames, parse_step,
        parse_tokens,
    },
    lab::edit_text::ScriptEdit,
    text::Lang,
};

/// Where a play was recorded: what a replay needs to show the same thing.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PlayHeader {
    /// The scene (`scene=crane`).
    pub scene: Option<String>,
    /// The window's language (`lang=ko`).
    pub lang: Option<Lang>,
    /// The student's formula the scenes were lit with (`formula=PATH`), relative to the play's
    /// folder unless absolute.
    pub formula: Option<PathBuf>,
    /// The render scale of the 3D views (`render-scale=0.5`).
    pub render_scale: Option<f32>,
}

/// One step of a play.
#[derive(Clone, Debug, PartialEq)]
pub enum PlayStep {
    /// A key step: a tap, a hold, a key message or a wait.
    Key(ScriptStep),
    /// An edit of the panel (`edit=kd:0.35`), sent before the next frame like a key message.
    Edit(ScriptEdit),
}

impl PlayStep {
    /// How many frames the step runs.
    pub fn frames(&self) -> u64 {
        match self {
            PlayStep::Key(step) => step.frames(),
            PlayStep::Edit(_) => 0,
        }
    }
}

/// A parsed play: its header and its steps, each with the line it is on.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Play {
    /// Where it was recorded.
    pub header: PlayHeader,
    /// The steps, in order.
    pub steps: Vec<PlayStep>,
    /// The line (from 1) of each step.
    pub lines: Vec<usize>,
    /// The file it was read from, and the line of each header entry, for errors.
    source: Option<PathBuf>,
    header_lines: Vec<(&'static str, usize)>,
}

impl Play {
    /// Parses a play's text: steps separated by spaces or lines, `#` to a line's end a
    /// comment, the header's `name=value` lines before the first step. An error names the
    /// line and column (`3:7: unknown key 'Ctrl'…`); a play over the script's bounds (bytes,
    /// steps, frames) is an error too.
    pub fn parse(text: &str) -> Result<Play, String> {
        if text.len() > MAX_SCRIPT_FILE_BYTES {
            let bytes = text.len();
            return Err(format!(
                "the file has {bytes} bytes; at most {MAX_SCRIPT_FILE_BYTES}"
            ));
        }
        let mut play = Play::default();
        for (index, line) in text.lines().enumerate() {
            let number = index + 1;
            let code = line.split('#').next().unwrap_or_default();
            if let Some((name, value)) = header_line(code) {
                if !play.steps.is_empty() {
                    return Err(format!(
                        "{number}:1: {name}= belongs in the header, before the first step"
                    ));
                }
                play.header
                    .set(name, value)
                    .map_err(|e| format!("{number}:1: {e}"))?;
                play.header_lines.push((name, number));
                continue;
            }
            // Each word with its column (a word is a slice of the line).
            for word in code.split_whitespace() {
                let at = word.as_ptr() as usize - code.as_ptr() as usize;
                let column = code[..at].chars().count() + 1;
                let step = parse_play_step(word).map_err(|e| format!("{number}:{column}: {e}"))?;
                play.steps.push(step);
                play.lines.push(number);
                if play.steps.len() > MAX_SCRIPT_TOKENS {
                    return Err(format!(
                        "{number}:{column}: the play has over {MAX_SCRIPT_TOKENS} steps"
                    ));
                }
            }
        }
        check_frames(play.frames())?;
        Ok(play)
    }

    /// Parses a script given on the command line (`--keys "c c wait=60"`): the steps of a
    /// play, no header; an error names the step without a line.
    pub fn parse_inline(text: &str) -> Result<Play, String> {
        let play = Play::from_steps(parse_tokens(text, parse_play_step)?);
        check_frames(play.frames())?;
        Ok(play)
    }

    /// Reads and parses a play file; the error starts with the file's name
    /// (`play.keys:3:7: …`), and a relative `formula=` is made relative to the file's folder.
    pub fn read(path: &Path) -> Result<Play, String> {
        let size = std::fs::metadata(path)
            .map_err(|e| format!("{}: {e}", path.display()))?
            .len();
        if size > MAX_SCRIPT_FILE_BYTES as u64 {
            return Err(format!(
                "{}: {size} bytes; a play file has at most 1 MiB",
                path.display()
            ));
        }
        let text = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let text = String::from_utf8(text)
            .map_err(|_| format!("{}: the file is not UTF-8 text", path.display()))?;
        let mut play = Play::parse(&text).map_err(|e| format!("{}:{e}", path.display()))?;
        play.source = Some(path.to_path_buf());
        if let Some(formula) = &mut play.header.formula
            && formula.is_relative()
        {
            *formula = path.parent().unwrap_or(Path::new("")).join(&*formula);
        }
        Ok(play)
    }

    /// How many frames the play runs.
    pub fn frames(&self) -> u64 {
        self.steps.iter().map(PlayStep::frames).sum()
    }

    /// Where a header entry (`scene`, `lang`, `formula`, `render-scale`) is written, for an
    /// error about its value: `play.keys:2` (the file, where the play was read from one).
    pub fn header_place(&self, name: &str) -> Option<String> {
        let (_, line) = self.header_lines.iter().find(|(n, _)| *n == name)?;
        Some(match &self.source {
            Some(path) => format!("{}:{line}", path.display()),
            None => format!("line {line}"),
        })
    }

    /// A play of these key steps, no header (`--keys` on one line).
    pub fn from_steps(steps: Vec<PlayStep>) -> Play {
        Play {
            lines: vec![1; steps.len()],
            steps,
            ..Play::default()
        }
    }

    /// How many frames a replay runs: [`Play::frames`], and one more where the play ends with
    /// a key still down from a tap or a hold, or a message no frame has read yet (it is
    /// released, or read, in that frame).
    pub fn frames_run(&self) -> u64 {
        let mut pending = false;
        for step in &self.steps {
            pending = match step {
                PlayStep::Key(ScriptStep::Key(_) | ScriptStep::Hold(..)) => true,
                step if step.frames() > 0 => false,
                PlayStep::Key(ScriptStep::Wait(0)) => pending,
                _ => true,
            };
        }
        self.frames() + u64::from(pending)
    }

    /// The key steps alone, when the play has nothing else (no edit).
    pub fn key_steps(&self) -> Option<Vec<ScriptStep>> {
        self.steps
            .iter()
            .map(|step| match step {
                PlayStep::Key(step) => Some(step.clone()),
                PlayStep::Edit(_) => None,
            })
            .collect()
    }
}

/// A header line's name and value (`scene=crane`), if the line is one.
fn header_line(code: &str) -> Option<(&'static str, &str)> {
    let code = code.trim();
    ["scene", "lang", "formula", "render-scale"]
        .into_iter()
        .find_map(|name| Some((name, code.strip_prefix(name)?.strip_prefix('=')?.trim())))
}

impl PlayHeader {
    fn set(&mut self, name: &str, value: &str) -> Result<(), String> {
        match name {
            "scene" => self.scene = Some(value.to_string()),
            "lang" => {
                let lang = clap::ValueEnum::from_str(value, true);
                self.lang = Some(lang.map_err(|_| format!("lang is en or ko, not '{value}'"))?);
            }
            "formula" => self.formula = Some(PathBuf::from(value)),
            _ => {
                let range = crate::material::RenderScale::RANGE;
                let scale = value.parse::<f32>().ok().filter(|s| range.contains(s));
                let error = || {
                    format!(
                        "render-scale is from {} to {}, not '{value}'",
                        range.start(),
                        range.end()
                    )
                };
                self.render_scale = Some(scale.ok_or_else(error)?);
            }
        }
        Ok(())
    }

    /// The header's lines, as a play file writes them.
    pub fn lines(&self) -> Vec<String> {
        let mut lines = Vec::new();
        if let Some(scene) = &self.scene {
            lines.push(format!("scene={scene}"));
        }
        if let Some(lang) = self.lang {
            lines.push(format!("lang={}", crate::text::value_name(lang)));
        }
        if let Some(formula) = &self.formula {
            lines.push(format!("formula={}", formula.display()));
        }
        if let Some(scale) = self.render_scale {
            lines.push(format!("render-scale={scale}"));
        }
        lines
    }
}

fn parse_play_step(token: &str) -> Result<PlayStep, String> {
    match token.strip_prefix("edit=") {
        Some(edit) => ScriptEdit::parse(edit).map(PlayStep::Edit),
        None => parse_step(token).map(PlayStep::Key),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_play_has_a_header_steps_and_edits() {
        let text = "# recorded\nscene=crane\nlang=ko\nrender-scale=0.5\nformula=my file.wgsl\n\
                    edit=mode:flat wait=3\nhold=Up:30 # held\nedit=kd:0.35@lower_body c\n";
        let play = Play::parse(text).unwrap();
        assert_eq!(play.header.scene.as_deref(), Some("crane"));
        assert_eq!(play.header.lang, Some(Lang::Ko));
        assert_eq!(play.header.render_scale, Some(0.5));
        assert_eq!(play.header.formula, Some(PathBuf::from("my file.wgsl")));
        assert_eq!(play.steps.len(), 5);
        assert_eq!(play.lines, [6, 6, 7, 8, 8]);
        assert_eq!(play.frames(), 34);
        assert!(play.key_steps().is_none());
        let header = play.header.lines().join("\n");
        assert_eq!(Play::parse(&header).unwrap().header, play.header);
    }

    #[test]
    fn mistakes_name_their_line_and_column() {
        for (text, says) in [
            ("c\nwait=2  Ctrl\n", "2:9: unknown key 'Ctrl'"),
            ("hold=Up\n", "1:1: 'hold=Up': hold=KEY:FRAMES"),
            ("c\n  edit=kd:x", "2:3: edit=kd:x: 'x' is not a number"),
            ("c\nscene=crane\n", "2:1: scene= belongs in the header"),
            ("lang=fr\n", "1:1: lang is en or ko"),
            ("render-scale=3\n", "1:1: render-scale is from 0.25 to 1"),
            ("wait=216000 c\n", "at most 216000"),
        ] {
            let error = Play::parse(text).unwrap_err();
            assert!(error.contains(says), "{text:?}: {error}");
        }
        assert!(Play::parse(&"c ".repeat(MAX_SCRIPT_TOKENS + 1)).is_err());
    }

    #[test]
    fn an_inline_script_is_the_same_steps() {
        let file = Play::parse("c c\nwait=60 edit=reset\n").unwrap();
        let inline = Play::parse_inline("c c wait=60 edit=reset").unwrap();
        assert_eq!(file.steps, inline.steps);
        let error = Play::parse_inline("c Ctrl").unwrap_err();
        assert!(error.starts_with("unknown key 'Ctrl'"), "{error}");
    }
}
