//! Playing a [`Play`] in a headless app: its key steps as a keyboard sends them, its edits as
//! the panel does, one fixed frame at a time.

use std::path::Path;

use bevy::{input::ButtonState, prelude::*};

use super::{HeadlessApp, HeadlessError};
use crate::{
    input::{
        keys::{send_key, send_key_repeat},
        script::ScriptStep,
    },
    play::{Play, PlayStep},
    scenes::Scene,
};

/// What can go wrong in a replay.
#[derive(Debug, thiserror::Error)]
pub enum PlayError {
    /// The play could not be read or parsed (the message names the file, line and column).
    #[error("{0}")]
    Read(String),
    /// The play was recorded in another scene than the app shows.
    #[error("the play was recorded in the scene '{recorded}'; the app shows '{shown}'")]
    Scene {
        /// The header's scene.
        recorded: String,
        /// The scene the app shows.
        shown: String,
    },
    /// The app has run frames already: a play starts at its scene's first frame.
    #[error("a play starts at the scene's first frame; the app has run {0} frames")]
    NotAtStart(u32),
    /// A step cannot be carried out in this scene (an edit for an object it does not have).
    #[error("line {line}: {message}")]
    Step {
        /// The step's line.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// A frame failed (only from a callback that reads frames back).
    #[error(transparent)]
    Frame(#[from] HeadlessError),
}

impl HeadlessApp {
    /// Replays the play file at `path` (recorded in the window with `F8`, or written by hand)
    /// from the scene's first frame: the app must show the scene the play's header names and
    /// not have run a frame yet. Afterwards the app is as the window was when the recording
    /// stopped. The header's formula and render scale are the app builder's to set (as
    /// `render --keys @FILE` does).
    ///
    /// ```no_run
    /// # use phong_lab::{PhongLabPlugin, headless::HeadlessApp, scenes::crane};
    /// let mut app = HeadlessApp::simulation(|app| {
    ///     app.add_plugins(PhongLabPlugin).insert_state(crane::SCENE);
    /// });
    /// app.replay("plays/crane.keys").unwrap();
    /// ```
    pub fn replay(&mut self, path: impl AsRef<Path>) -> Result<(), PlayError> {
        let play = Play::read(path.as_ref()).map_err(PlayError::Read)?;
        if self.frames > 0 {
            return Err(PlayError::NotAtStart(self.frames));
        }
        let shown = self
            .world()
            .get_resource::<State<Scene>>()
            .map(|s| s.get().name());
        if let Some(recorded) = &play.header.scene
            && shown != Some(recorded.as_str())
        {
            return Err(PlayError::Scene {
                recorded: recorded.clone(),
                shown: shown.unwrap_or("none").to_string(),
            });
        }
        self.run_play(&play, |_| Ok(()))
    }

    /// Plays `play`'s steps from the app's next frame, calling `after_frame` after each frame
    /// it runs (to read frames back, say). A tap takes one frame, `wait=N` and `hold=K:N` N; key
    /// messages and edits are read by the next frame; a key still down from a tap, or a message
    /// no frame has read yet, gets one more frame at the end.
    pub fn run_play(
        &mut self,
        play: &Play,
        mut after_frame: impl FnMut(&mut HeadlessApp) -> Result<(), HeadlessError>,
    ) -> Result<(), PlayError> {
        let mut unread = false;
        for (step, &line) in play.steps.iter().zip(&play.lines) {
            let frames_before = self.frames;
            match step {
                PlayStep::Key(ScriptStep::Key(stroke)) => {
                    self.press_for_one_frame(stroke);
                    after_frame(self)?;
                }
                PlayStep::Key(ScriptStep::Wait(frames)) => {
                    for _ in 0..*frames {
                        self.step();
                        after_frame(self)?;
                    }
                }
                PlayStep::Key(ScriptStep::Hold(stroke, frames)) => {
                    self.release_pending();
                    send_key(self.world_mut(), stroke, ButtonState::Pressed);
                    for frame in 0..*frames {
                        if ScriptStep::hold_repeats_at(frame) {
                            send_key_repeat(self.world_mut(), stroke);
                        }
                        self.step();
                        after_frame(self)?;
                    }
                    self.pending_release = Some(stroke.clone());
                }
                PlayStep::Key(message) => {
                    self.release_pending();
                    let world = self.world_mut();
                    match message {
                        ScriptStep::Down(stroke) => send_key(world, stroke, ButtonState::Pressed),
                        ScriptStep::Up(stroke) => send_key(world, stroke, ButtonState::Released),
                        ScriptStep::Repeat(stroke) => send_key_repeat(world, stroke),
                        _ => unreachable!("the frame steps are matched above"),
                    }
                    unread = true;
                }
                PlayStep::Edit(edit) => {
                    self.release_pending();
                    let world = self.world_mut();
                    let edit = edit
                        .resolve(world)
                        .map_err(|message| PlayError::Step { line, message })?;
                    world.write_message(edit);
                    unread = true;
                }
            }
            unread &= self.frames == frames_before;
        }
        if unread || self.pending_release.is_some() {
            self.step();
            after_frame(self)?;
        }
        Ok(())
    }

    /// Sends the release of a key a tap pressed in the last frame, before any other message.
    fn release_pending(&mut self) {
        if let Some(stroke) = self.pending_release.take() {
            send_key(self.world_mut(), &stroke, ButtonState::Released);
        }
    }
}
