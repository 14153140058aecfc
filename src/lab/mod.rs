//! The lighting lab: live edits of every symbol of the formula (what the control panel
//! sends), and the formula inspector's numbers at a point. Both work without a window, so
//! tests drive them exactly as the panel and a click do.

pub mod compare;
pub mod edit_text;
pub mod edits;
pub mod inspector;
pub mod textures;

use bevy::prelude::*;

pub(super) fn plugin(app: &mut App) {
    compare::plugin(app);
    edits::plugin(app);
    inspector::plugin(app);
    textures::plugin(app);
}
