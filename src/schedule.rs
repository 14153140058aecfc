//! The one app-wide order of each frame's work, which every module's systems join.

use bevy::prelude::*;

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
