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
    /// # use bevy::prelude::*;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{PhongLabPlugin, material::PhongMaterial, scenes::crane};

    fn crane_app() -> HeadlessApp {
        HeadlessApp::simulation(|app| {
            app.add_plugins(PhongLabPlugin).insert_state(crane::SCENE);
        })
    }

    fn camera_x(app: &mut HeadlessApp) -> f32 {
        let world = app.world_mut();
        let mut cameras = world.query_filtered::<&Transform, With<Camera3d>>();
        cameras.single(world).unwrap().translation.x
    }

    /// A held key steps once for the press and once for every auto-repeat: after half a second,
    /// 30 a second; the frames run are the ones `Play::frames_run` counts.
    #[test]
    fn a_held_key_repeats_as_a_keyboard_does_and_edits_reach_the_named_object() {
        let mut app = crane_app();
        app.step();
        let start = camera_x(&mut app);
        let play = Play::parse("hold=x:45\nedit=kd:0.25@lower_body edit=mode:flat\n").unwrap();
        app.run_play(&play, |_| Ok(())).unwrap();
        // The press and the repeats at frames 30, 32, … 44: 9 steps of the camera.
        let moved = camera_x(&mut app) - start;
        assert!((moved - 9.0 * crane::CAMERA_STEP).abs() < 1e-4, "{moved}");
        assert_eq!(u64::from(app.frames()), 1 + play.frames_run());
        let world = app.world_mut();
        let settings = *world.resource::<crate::material::LightingSettings>();
        assert_eq!(settings.shading, crate::material::ShadingMode::Flat);
        let mut objects = world.query::<(&Name, &MeshMaterial3d<PhongMaterial>)>();
        let named: Vec<(String, AssetId<PhongMaterial>)> = objects
            .iter(world)
            .map(|(name, material)| (name.to_string(), material.0.id()))
            .collect();
        let materials = world.resource::<Assets<PhongMaterial>>();
        let kd = named
            .into_iter()
            .map(|(name, id)| (name, materials.get(id).unwrap().kd));
        for (name, kd) in kd {
            assert_eq!(kd == 0.25, name == "lower body", "{name}: {kd}");
        }
    }

    #[test]
    fn frames_run_counts_the_release_and_the_messages_no_frame_read() {
        for (script, frames) in [
            ("wait=3", 3),
            ("c", 2),
            ("c wait=2", 3),
            ("hold=y:4", 5),
            ("down=b", 1),
            ("down=b wait=2 up=b", 3),
            ("edit=reset wait=1", 1),
            ("wait=2 edit=reset wait=0", 3),
        ] {
            let play = Play::parse_inline(script).unwrap();
            let mut app = crane_app();
            app.run_play(&play, |_| Ok(())).unwrap();
            assert_eq!(u64::from(app.frames()), frames, "{script}");
            assert_eq!(play.frames_run(), frames, "{script}");
        }
    }

    #[test]
    fn a_play_of_another_scene_or_an_unknown_object_is_refused() {
        let folder = std::env::temp_dir().join(format!("phong-lab-replay-{}", std::process::id()));
        std::fs::create_dir_all(&folder).unwrap();
        let file = |name: &str, text: &str| {
            let path = folder.join(name);
            std::fs::write(&path, text).unwrap();
            path
        };
        let solar = file("solar.keys", "scene=solar\nwait=3\n");
        let error = crane_app().replay(&solar).unwrap_err().to_string();
        assert_eq!(
            error,
            "the play was recorded in the scene 'solar'; the app shows 'crane'"
        );
        let unknown = file("unknown.keys", "scene=crane\nwait=1\nedit=kd:0.3@moon\n");
        let error = crane_app().replay(&unknown).unwrap_err().to_string();
        assert_eq!(
            error,
            "line 3: no object or light of the scene is named 'moon'"
        );
        let mut started = crane_app();
        started.step();
        let error = started.replay(&solar).unwrap_err();
        assert!(matches!(error, PlayError::NotAtStart(1)), "{error}");
        let bad = file("bad.keys", "wait=1\nhold=Up\n");
        let error = crane_app().replay(&bad).unwrap_err().to_string();
        assert!(error.ends_with("bad.keys:2:1: 'hold=Up': hold=KEY:FRAMES holds a key for a whole number of frames (hold=Up:30)"), "{error}");
        let _ = std::fs::remove_dir_all(folder);
    }
}
