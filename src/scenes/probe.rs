//! The probe: one smooth unit sphere at the origin and one light, as in the lecture's listings;
//! optionally textured (`render --texture`).

use std::sync::Arc;

use bevy::prelude::*;

use super::{Scene, SceneAppExt, kit::formula_camera};
use crate::{
    lighting::SurfaceCoefficients,
    material::{LightMarker, PhongLight, PhongMaterial},
    text_id,
    texture::{Texture, TextureFilter},
};

/// The probe scene's state (`--scene probe`).
pub const SCENE: Scene = Scene::new("probe");
/// Its title in the help overlay.
pub const TITLE: &str = text_id!("probe.title");

/// A UV sphere this fine has interpolated normals within a fraction of a degree of the true
/// sphere's, which the render-parity tests rely on.
const PROBE_SPHERE_SECTORS: u32 = 128;
/// The probe sphere's stacks (see [`PROBE_SPHERE_SECTORS`]).
const PROBE_SPHERE_STACKS: u32 = 64;

/// Everything the probe scene is made of; `phong-lab render --scene probe` fills it from its
/// arguments.
#[derive(Resource, Clone, Debug, PartialEq)]
pub struct ProbeSettings {
    /// The camera looks at the origin from here, up +Y.
    pub camera_position: Vec3,
    /// Vertical field of view, degrees.
    pub fov_degrees: f32,
    /// Where the light is.
    pub light_position: Vec3,
    /// The light.
    pub light: PhongLight,
    /// The sphere's material.
    pub surface: SurfaceCoefficients,
    /// Whether a marker shows the light (off for renders compared with the formula).
    pub show_marker: bool,
    /// The UV sphere's sectors and stacks.
    pub sphere: UVec2,
    /// A texture on the sphere, if any.
    pub texture: Option<ProbeTexture>,
}

/// A texture on the probe's sphere and how it is read. A textured sphere is turned so that its
/// poles lie on the y axis (Bevy's UV sphere has them on z): `v = 0` at the top, the image
/// upright and not mirrored seen from outside, `u = 0.75` facing +z.
#[derive(Clone, Debug, PartialEq)]
pub struct ProbeTexture {
    /// The image.
    pub texture: Arc<Texture>,
    /// How it is read.
    pub filter: TextureFilter,
}

impl ProbeTexture {
    /// How the textured sphere is turned: its +z pole to +y.
    pub const SPHERE_ROTATION: Quat = super::kit::POLES_ON_Y;
}

impl Default for ProbeSettings {
    /// The lecture's listing: light and camera at (0, 0, 5), white light, colour (1, 0.5, 0.3).
    fn default() -> Self {
        Self {
            camera_position: Vec3::new(0.0, 0.0, 5.0),
            fov_degrees: 45.0,
            light_position: Vec3::new(0.0, 0.0, 5.0),
            light: PhongLight::default(),
            surface: SurfaceCoefficients::default(),
            show_marker: false,
            sphere: UVec2::new(PROBE_SPHERE_SECTORS, PROBE_SPHERE_STACKS),
            texture: None,
        }
    }
}

impl ProbeSettings {
    /// In a window the light is moved off the camera so its marker can be seen, and the sphere
    /// is coarse enough that flat and Gouraud shading (F3) show what they do.
    pub fn windowed() -> Self {
        Self {
            sphere: UVec2::new(32, 16),
            light_position: Vec3::new(1.0, 0.7, 3.0),
            light: PhongLight {
                intensity: 3.0,
                ..default()
            },
            show_marker: true,
            ..default()
        }
    }

    /// The camera's transform: at `camera_position`, looking at the origin, up +Y (or −Z when
    /// looking straight down or up, where +Y gives no direction).
    pub fn camera_transform(&self) -> Transform {
        let forward = -self.camera_position.normalize_or_zero();
        let up = if forward.cross(Vec3::Y).length_squared() < 1e-8 {
            Vec3::NEG_Z
        } else {
            Vec3::Y
        };
        Transform::from_translation(self.camera_position).looking_at(Vec3::ZERO, up)
    }
}

/// Registers the scene; it has no keys of its own and no `--state` fields beyond the common
/// ones.
pub fn plugin(app: &mut App) {
    app.add_scene(SCENE, TITLE)
        .init_resource::<ProbeSettings>()
        .add_systems(OnEnter(SCENE), spawn_probe);
}

fn spawn_probe(
    settings: Res<ProbeSettings>,
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<PhongMaterial>>,
    mut images: ResMut<Assets<Image>>,
    mut commands: Commands,
) {
    let scope = DespawnOnExit(SCENE);
    commands.spawn((
        Name::new("probe camera"),
        formula_camera(),
        Projection::Perspective(PerspectiveProjection {
            fov: settings.fov_degrees.to_radians(),
            ..default()
        }),
        settings.camera_transform(),
        scope.clone(),
    ));
    let sphere = Sphere::new(1.0)
        .mesh()
        .uv(settings.sphere.x, settings.sphere.y);
    let mut material = PhongMaterial::from(settings.surface);
    let mut transform = Transform::IDENTITY;
    if let Some(textured) = &settings.texture {
        let image = images.add(textured.texture.to_image(textured.filter));
        material = material.with_texture(image);
        transform.rotation = ProbeTexture::SPHERE_ROTATION;
    }
    commands.spawn((
        Name::new("probe sphere"),
        Mesh3d(meshes.add(sphere)),
        MeshMaterial3d(materials.add(material)),
        transform,
        scope.clone(),
    ));
    let mut light = commands.spawn((
        Name::new("light"),
        settings.light.clone(),
        Transform::from_translation(settings.light_position),
        scope,
    ));
    if settings.show_marker {
        light.insert(LightMarker { radius: 0.04 });
    }
}
