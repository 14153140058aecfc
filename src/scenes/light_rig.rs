//! The light controls the labs share: colour cycling through a palette, on/off, and the light
//! revolving about a vertical axis.

use bevy::prelude::*;
use serde::Serialize;

use crate::{AppSet, material::PhongLight};

/// The light colours `c` / `C` cycle through (lab 20 asks for at least three besides white).
pub const LIGHT_PALETTE: [(&str, Vec3); 4] = [
    ("white", Vec3::new(1.0, 1.0, 1.0)),
    ("yellow", Vec3::new(1.0, 1.0, 0.0)),
    ("cyan", Vec3::new(0.0, 1.0, 1.0)),
    ("magenta", Vec3::new(1.0, 0.0, 1.0)),
];

/// How fast a revolving light goes round, degrees per second.
pub const LIGHT_REVOLUTION_DEG_PER_S: f32 = 45.0;

/// Which way something turns or moves: `+` (lower-case key) or `−` (Shift).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Sign {
    Plus,
    Minus,
}

impl Sign {
    pub fn value(self) -> f32 {
        match self {
            Sign::Plus => 1.0,
            Sign::Minus => -1.0,
        }
    }
}

/// Where a revolving light turns: about the vertical line through a point, or through an
/// entity's current world position (the sun).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RevolutionAxis {
    Point(Vec3),
    Entity(Entity),
}

/// Put on a [`PhongLight`] entity that the keys control.
#[derive(Component, Clone, Debug, PartialEq)]
pub struct LightRig {
    /// Index into [`LIGHT_PALETTE`].
    pub palette_index: usize,
    /// `Some` while the light revolves.
    pub revolving: Option<Sign>,
    pub axis: RevolutionAxis,
}

impl LightRig {
    pub fn new(axis: RevolutionAxis) -> Self {
        Self {
            palette_index: 0,
            revolving: None,
            axis,
        }
    }

    pub fn color_name(&self) -> &'static str {
        LIGHT_PALETTE[self.palette_index].0
    }

    /// `c` / `C`: the next or previous palette colour.
    pub fn cycle_color(&mut self, light: &mut PhongLight, sign: Sign) {
        let n = LIGHT_PALETTE.len();
        self.palette_index = match sign {
            Sign::Plus => (self.palette_index + 1) % n,
            Sign::Minus => (self.palette_index + n - 1) % n,
        };
        light.color = LIGHT_PALETTE[self.palette_index].1;
    }

    /// `r` / `R`: start revolving that way; the same key again stops.
    pub fn toggle_revolution(&mut self, sign: Sign) {
        self.revolving = if self.revolving == Some(sign) {
            None
        } else {
            Some(sign)
        };
    }
}

pub(super) fn plugin(app: &mut App) {
    app.add_systems(Update, revolve_lights.in_set(AppSet::Simulation));
}

/// Turns revolving lights about their vertical axis: the distance to the axis and the height
/// stay as they are.
fn revolve_lights(
    time: Res<Time>,
    mut lights: Query<(&LightRig, &mut Transform), With<PhongLight>>,
    anchors: Query<&GlobalTransform>,
) {
    for (rig, mut transform) in &mut lights {
        let Some(sign) = rig.revolving else {
            continue;
        };
        let centre = match rig.axis {
            RevolutionAxis::Point(point) => point,
            RevolutionAxis::Entity(entity) => match anchors.get(entity) {
                Ok(anchor) => anchor.translation(),
                Err(_) => continue,
            },
        };
        let angle = sign.value() * LIGHT_REVOLUTION_DEG_PER_S.to_radians() * time.delta_secs();
        transform.rotate_around(centre, Quat::from_rotation_y(angle));
    }
}
