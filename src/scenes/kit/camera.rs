//! The scenes' cameras: one that shows the formula's value unchanged, placed and named, and
//! the labs' `a` / `A` orbit about a vertical axis.

use bevy::{
    core_pipeline::tonemapping::{DebandDither, Tonemapping},
    prelude::*,
    render::view::Msaa,
};
use serde_json::Value;

use super::motion::{Sign, motion_json};

/// A camera that shows the formula's value unchanged: no tone mapping, no dithering and no
/// MSAA (which would blend edge pixels with the background).
pub fn formula_camera() -> impl Bundle {
    (
        Camera3d::default(),
        Tonemapping::None,
        DebandDither::Disabled,
        Msaa::Off,
    )
}

/// A perspective [`formula_camera`] named `name` at `transform`; add the scene's own marker
/// and, for `a` / `A`, a [`CameraOrbit`].
pub fn scene_camera(name: &'static str, transform: Transform) -> impl Bundle {
    (
        Name::new(name),
        formula_camera(),
        Projection::Perspective(PerspectiveProjection::default()),
        transform,
    )
}

/// A camera's continuous orbit about the vertical axis through `centre` (the labs' `a` / `A`):
/// [`CameraOrbit::toggle`] starts and stops it, and the kit turns the camera every frame while
/// `turning` is `Some`.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct CameraOrbit {
    /// The vertical axis goes through this point.
    pub centre: Vec3,
    /// How fast, degrees per second.
    pub deg_per_s: f32,
    /// `Some(direction)` while it orbits.
    pub turning: Option<Sign>,
}

impl CameraOrbit {
    /// A still orbit about the vertical axis through `centre`.
    pub fn about(centre: Vec3, deg_per_s: f32) -> Self {
        Self {
            centre,
            deg_per_s,
            turning: None,
        }
    }

    /// The key for `sign` was pressed: the same key again stops the orbit, the other reverses it.
    pub fn toggle(&mut self, sign: Sign) {
        Sign::toggle(&mut self.turning, sign);
    }
}

pub(super) fn orbit_cameras(time: Res<Time>, mut cameras: Query<(&CameraOrbit, &mut Transform)>) {
    for (orbit, mut transform) in &mut cameras {
        if let Some(sign) = orbit.turning {
            let angle = sign.value() * orbit.deg_per_s.to_radians() * time.delta_secs();
            transform.rotate_around(orbit.centre, Quat::from_rotation_y(angle));
        }
    }
}

/// The orbit of the scene's camera as `--state` writes it: `"+"`, `"-"` or `null`.
pub fn camera_orbit_json(world: &mut World) -> Value {
    let turning = world
        .query::<&CameraOrbit>()
        .iter(world)
        .next()
        .and_then(|orbit| orbit.turning);
    motion_json(turning)
}
