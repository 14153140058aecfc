//! The one app-wide order of each frame's work, which every module's systems join.

use std::time::Duration;

use bevy::prelude::*;

/// One step of the fixed clock headless apps run (1/60 s, to the nanosecond), in which plays are
/// written and replayed.
pub const FRAME_TIME: Duration = Duration::from_nanos(16_666_667);

/// The order of each frame's work: keys become actions, actions change the scene's state,
/// the simulation moves things over time, and what is shown (overlays) is updated last.
#[derive(SystemSet, Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum AppSet {
    /// Devices and scripts → `Triggered` actions.
    Input,
    /// Actions → state (a key press takes effect in the frame it arrives).
    Control,
    /// A scene's reset (`kit::reset::ResetScene`) puts what has a start back, before anything
    /// moves.
    Reset,
    /// Motion over time.
    Simulation,
    /// What is shown about the state: status lines, overlays.
    Presentation,
}
