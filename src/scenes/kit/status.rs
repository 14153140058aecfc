//! What the help overlay shows under the keys: the state the keys change, as label / value.
//! [`light_status`](super::light::light_status) starts each frame's lines; scenes add
//! theirs after it.

use bevy::prelude::*;

/// The status lines of this frame, label and value: a scene adds its own with
/// [`StatusLines::push`] from a system in [`AppSet::Presentation`](crate::AppSet) after
/// `light_status`, and the help overlay shows them under its keys.
#[derive(Resource, Default, Debug, Clone, PartialEq)]
pub struct StatusLines(pub(crate) Vec<(String, String)>);

impl StatusLines {
    /// Adds a line.
    pub fn push(&mut self, label: &str, value: impl Into<String>) {
        self.0.push((label.to_string(), value.into()));
    }
}
