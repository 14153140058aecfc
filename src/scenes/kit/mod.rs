//! The parts every lit scene is built from, shared by the built-in scenes and outside ones: a
//! camera that shows the formula's value and may orbit ([`camera`]), a backdrop, a floor and
//! round bodies, a light with its marker and keys that remembers where it started ([`light`]),
//! the motions' signs ([`motion`]), the help overlay's state lines ([`status`]) and the
//! `--state` JSON ([`report`]). A scene file keeps its own lab's logic and takes these from here.

mod backdrop;
pub mod camera;
pub mod images;
pub mod light;
pub mod motion;
pub mod report;
pub mod reset;
pub mod snowfall;
pub mod status;

use bevy::prelude::*;

pub use backdrop::Backdrop;
pub use camera::{CameraOrbit, camera_orbit_json, formula_camera, scene_camera};
pub use images::ImageStore;
pub use light::{LightKeys, LightRig, LightStart, light_keys};
pub use report::{ReportedBody, bodies_json};
pub use reset::{ResetScene, Start};
pub use snowfall::{Flake, Snowfall, snowfall_json};

use super::{Scene, SceneAppExt, SceneReport};
use crate::{
    AppSet, input::keymap::Binding, lighting::SurfaceCoefficients, material::PhongMaterial,
};

/// What a scene file uses, in one `use`: the scene API, the kit, the light keys, keymaps, the
/// formula's types, texts and the `--state` JSON.
pub mod prelude {
    pub use super::{
        Backdrop, CameraOrbit, Flake, Floor, ImageStore, LightKeys, LightRig, LightStart,
        ReportedBody, ResetScene, Snowfall, Start, add_lit_scene, bodies_json, camera_orbit_json,
        formula_camera, globe, light_keys, round_sphere, scene_camera, snowfall_json,
    };
    pub use crate::{
        AppSet,
        input::{
            keymap::{Binding, Triggered},
            keys::KeyName,
        },
        lighting::SurfaceCoefficients,
        material::{PhongLight, PhongMaterial},
        scenes::{
            Scene, SceneAppExt,
            kit::{
                light::{LightAction, RevolutionCentre, light_status},
                motion::{Sign, motion_json, motion_text},
                status::StatusLines,
            },
        },
        text::{Lang, Texts, TextsAppExt},
        text_id,
    };
    pub use serde_json::{Map, Value, json};
}

/// Registers a scene lit by one light: its title, the shared light keys as `light` names them,
/// its own `keys` after them, and its part of `--state`.
pub fn add_lit_scene<'a, A: Copy + Send + Sync + 'static>(
    app: &'a mut App,
    scene: Scene,
    title: &'static str,
    light: LightKeys,
    keys: &[Binding<A>],
    report: SceneReport,
) -> &'a mut App {
    app.add_scene(scene, title)
        .add_scene_keys(scene, &light_keys(light))
        .add_scene_keys(scene, keys)
        .add_scene_report(scene, report)
}

pub(super) fn plugin(app: &mut App) {
    app.init_resource::<status::StatusLines>()
        .init_resource::<ImageStore>();
    light::plugin(app);
    reset::plugin(app);
    snowfall::plugin(app);
    app.add_systems(Update, camera::orbit_cameras.in_set(AppSet::Simulation))
        .add_systems(Update, backdrop::fit_backdrops.in_set(AppSet::Presentation));
}

/// A floor: a square slab, `2 × half_size` each way, whose top face is the plane `y = top`.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct Floor {
    /// Half the slab's width and depth.
    pub half_size: f32,
    /// The slab's thickness, below its top face.
    pub thickness: f32,
    /// The height of its top face.
    pub top: f32,
}

impl Floor {
    /// The floor as an entity: named "floor", lit by the formula with `surface`.
    pub fn spawn(
        self,
        surface: SurfaceCoefficients,
        meshes: &mut Assets<Mesh>,
        materials: &mut Assets<PhongMaterial>,
    ) -> impl Bundle {
        let size = Vec3::new(2.0 * self.half_size, self.thickness, 2.0 * self.half_size);
        (
            Name::new("floor"),
            self,
            Mesh3d(meshes.add(Cuboid::from_size(size))),
            MeshMaterial3d(materials.add(PhongMaterial::from(surface))),
            Transform::from_xyz(0.0, self.top - self.thickness / 2.0, 0.0),
        )
    }
}

/// A UV sphere fine enough that its outline looks round (48 × 24).
pub fn round_sphere(radius: f32) -> Mesh {
    Sphere::new(radius).mesh().uv(48, 24)
}

/// Turns Bevy's UV sphere (its poles on ±z) so that the poles are on ±y: a map's top edge
/// (`v = 0`) at the north pole (+y), upright and not mirrored seen from outside, `u = 0.75`
/// facing +z.
pub const POLES_ON_Y: Quat = Quat::from_xyzw(
    -std::f32::consts::FRAC_1_SQRT_2,
    0.0,
    0.0,
    std::f32::consts::FRAC_1_SQRT_2,
);

/// A [`round_sphere`] to wrap an equirectangular map round: its poles on ±y ([`POLES_ON_Y`]).
pub fn globe(radius: f32) -> Mesh {
    round_sphere(radius).rotated_by(POLES_ON_Y)
}
