//! A picture behind everything (labs 24 and 25's backgrounds), fitted to the view every frame.

use bevy::prelude::*;

use crate::material::PhongMaterial;

/// A picture behind everything, filling the view (labs 24 and 25's backgrounds): an unlit
/// quad, a child of the camera at [`Backdrop::DISTANCE`] in front of it, sized to the view's
/// shape every frame.
#[derive(Component, Clone, Copy, Debug, Default)]
pub struct Backdrop;

impl Backdrop {
    /// How far in front of its camera the backdrop stands (inside every scene's far plane,
    /// beyond every object).
    pub const DISTANCE: f32 = 100.0;

    /// The backdrop showing `image` unlit (its bytes as they are), named "background"; spawn
    /// it with `ChildOf(camera)`.
    pub fn spawn(
        image: Handle<Image>,
        meshes: &mut Assets<Mesh>,
        materials: &mut Assets<PhongMaterial>,
    ) -> impl Bundle + use<> {
        let material = PhongMaterial {
            unlit: true,
            ..PhongMaterial::with_color(Vec3::ONE).with_texture(image)
        };
        (
            Name::new("background"),
            Backdrop,
            Mesh3d(meshes.add(Rectangle::new(1.0, 1.0))),
            MeshMaterial3d(materials.add(material)),
            Transform::from_xyz(0.0, 0.0, -Self::DISTANCE),
        )
    }
}

/// Each backdrop fills its camera's view exactly at its distance, whatever the window's shape.
pub(super) fn fit_backdrops(
    cameras: Query<&Projection>,
    mut backdrops: Query<(&ChildOf, &mut Transform), With<Backdrop>>,
) {
    for (parent, mut transform) in &mut backdrops {
        let Ok(Projection::Perspective(perspective)) = cameras.get(parent.parent()) else {
            continue;
        };
        let height = 2.0 * Backdrop::DISTANCE * (perspective.fov / 2.0).tan();
        let scale = Vec3::new(height * perspective.aspect_ratio, height, 1.0);
        if transform.scale != scale {
            transform.scale = scale;
        }
    }
}
