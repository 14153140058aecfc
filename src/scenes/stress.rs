//! The bench's stress scene: N UV spheres (16×8) sharing one mesh and one material in a square
//! grid, lit by K lights, with [`PhongMaterial`], Bevy's `StandardMaterial` and lights, or a
//! material that does no work, the same camera for all. Only `phong-lab bench` registers it
//! ([`plugin`]).

use bevy::prelude::*;

use super::{Scene, SceneAppExt, kit::formula_camera};
use crate::{
    lighting::LightKindName,
    material::{PhongLight, PhongMaterial, UnlitMaterial},
    texture::{self, TextureFilter},
};

/// Which material lights the stress scene's spheres (`bench --material`).
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum StressMaterial {
    /// The course's formula (PhongMaterial, PhongLight).
    Phong,
    /// Bevy's PBR (StandardMaterial, PointLight without shadows).
    Standard,
    /// The floor: the same mesh path with a material that does no work (the position only,
    /// one constant colour).
    Unlit,
}

/// Registers the stress scene made of `stress` and opens it.
pub(crate) fn plugin(stress: StressScene) -> impl Fn(&mut App) {
    move |app: &mut App| {
        app.add_plugins(MaterialPlugin::<UnlitMaterial>::default())
            .insert_resource(stress.clone())
            .add_scene(SCENE, "Stress: spheres in a grid")
            .add_systems(OnEnter(SCENE), spawn_stress)
            .insert_state(SCENE);
    }
}

/// The stress scene's state; it is registered only in the bench's app.
pub const SCENE: Scene = Scene::new("stress");

/// Centre to centre, in sphere radii.
const SPACING: f32 = 2.5;

/// What the stress scene is made of.
#[derive(Resource, Clone, Debug)]
pub(crate) struct StressScene {
    /// How many spheres.
    pub bodies: u32,
    /// How many lights.
    pub lights: u32,
    /// Which material lights them.
    pub material: StressMaterial,
    /// A built-in texture on PhongMaterial's spheres, read with a filter.
    pub texture: Option<(String, TextureFilter)>,
    /// The lights' kind.
    pub light_kind: LightKindName,
    /// PhongMaterial draws its colour unlit.
    pub no_lighting: bool,
}

/// Where the directional lights and the spots shine: at the grid, a little from above left.
const LIGHT_AIM: Vec3 = Vec3::new(0.2, -0.2, -1.0);
/// The spots' cone, degrees.
const SPOT_CONE_DEG: (f32, f32) = (25.0, 35.0);

/// The grid: `columns × rows` places, centred on the origin in the plane z = 0.
fn grid(bodies: u32) -> (Vec<Vec3>, f32) {
    let columns = (bodies as f32).sqrt().ceil().max(1.0) as u32;
    let rows = bodies.div_ceil(columns);
    let places = (0..bodies)
        .map(|i| {
            let (column, row) = (i % columns, i / columns);
            Vec3::new(
                (column as f32 - (columns - 1) as f32 / 2.0) * SPACING,
                (row as f32 - (rows - 1) as f32 / 2.0) * SPACING,
                0.0,
            )
        })
        .collect();
    let extent = columns.max(rows) as f32 * SPACING;
    (places, extent)
}

fn spawn_stress(
    stress: Res<StressScene>,
    mut meshes: ResMut<Assets<Mesh>>,
    mut phong: ResMut<Assets<PhongMaterial>>,
    mut standard: ResMut<Assets<StandardMaterial>>,
    mut unlit: ResMut<Assets<UnlitMaterial>>,
    mut images: ResMut<Assets<Image>>,
    mut commands: Commands,
) {
    let scope = DespawnOnExit(SCENE);
    let (places, extent) = grid(stress.bodies);
    // The whole grid in the 45° view, with a margin.
    let distance = 1.05 * (extent / 2.0) / 22.5f32.to_radians().tan() + 1.0;
    commands.spawn((
        formula_camera(),
        Transform::from_xyz(0.0, 0.0, distance).looking_at(Vec3::ZERO, Vec3::Y),
        // Bevy's point and spot lights want a place to measure shadow detail from (it warns
        // without one, though no shadows are drawn).
        bevy::camera::ShadowLodOrigin,
        scope.clone(),
    ));
    let mesh = meshes.add(Sphere::new(1.0).mesh().uv(16, 8));
    let color = Vec3::new(1.0, 0.5, 0.3);
    match stress.material {
        StressMaterial::Phong => {
            let mut material = PhongMaterial {
                unlit: stress.no_lighting,
                ..PhongMaterial::with_color(color)
            };
            if let Some((name, filter)) = &stress.texture {
                let texture = texture::builtin(name).expect("the bench's textures are built in");
                material = material.with_texture(images.add(texture.to_image(*filter)));
            }
            spawn_grid(&mut commands, mesh, phong.add(material), places);
        }
        StressMaterial::Unlit => {
            let material = unlit.add(UnlitMaterial::default());
            spawn_grid(&mut commands, mesh, material, places);
        }
        StressMaterial::Standard => {
            let material = standard.add(StandardMaterial {
                base_color: Color::srgb(color.x, color.y, color.z),
                perceptual_roughness: 0.4,
                ..default()
            });
            spawn_grid(&mut commands, mesh, material, places);
        }
    }
    // The lights in front of the grid, on a circle (one light: in the middle).
    for index in 0..stress.lights {
        let angle = index as f32 / stress.lights as f32 * std::f32::consts::TAU;
        let radius = if stress.lights == 1 {
            0.0
        } else {
            extent / 4.0
        };
        let place = Vec3::new(radius * angle.cos(), radius * angle.sin(), 4.0);
        let transform = Transform::from_translation(place);
        let share = 1.0 / stress.lights as f32;
        match stress.material {
            // The floor has no lights to read; a Phong light costs it nothing.
            StressMaterial::Phong | StressMaterial::Unlit => {
                // No 1/d for a directional light: the intensity the point light has at the grid.
                let intensity = match stress.light_kind {
                    LightKindName::Directional => share,
                    LightKindName::Point | LightKindName::Spot => distance * share,
                };
                let light = PhongLight {
                    kind: stress.light_kind.with(LIGHT_AIM, SPOT_CONE_DEG),
                    ..PhongLight::default().with_intensity(intensity)
                };
                commands.spawn((light, transform, scope.clone()));
            }
            StressMaterial::Standard => {
                let aimed = transform.looking_to(LIGHT_AIM, Vec3::Y);
                match stress.light_kind {
                    LightKindName::Point => commands.spawn((
                        PointLight {
                            intensity: 1e5 * distance * distance * share,
                            range: 2.0 * (distance + extent),
                            shadow_maps_enabled: false,
                            ..default()
                        },
                        transform,
                        scope.clone(),
                    )),
                    LightKindName::Directional => commands.spawn((
                        DirectionalLight {
                            illuminance: 1e4 * share,
                            shadow_maps_enabled: false,
                            ..default()
                        },
                        aimed,
                        scope.clone(),
                    )),
                    LightKindName::Spot => commands.spawn((
                        SpotLight {
                            intensity: 1e5 * distance * distance * share,
                            range: 2.0 * (distance + extent),
                            inner_angle: SPOT_CONE_DEG.0.to_radians(),
                            outer_angle: SPOT_CONE_DEG.1.to_radians(),
                            shadow_maps_enabled: false,
                            ..default()
                        },
                        aimed,
                        scope.clone(),
                    )),
                };
            }
        }
    }
}

/// One sphere at each place, all sharing `mesh` and `material`.
fn spawn_grid<M: Material>(
    commands: &mut Commands,
    mesh: Handle<Mesh>,
    material: Handle<M>,
    places: Vec<Vec3>,
) {
    commands.spawn_batch(places.into_iter().map(move |place| {
        (
            Mesh3d(mesh.clone()),
            MeshMaterial3d(material.clone()),
            Transform::from_translation(place),
            DespawnOnExit(SCENE),
        )
    }));
}

#[cfg(test)]
mod tests {
    use super::grid;

    #[test]
    fn the_grid_is_square_centred_and_holds_every_body() {
        let (places, extent) = grid(10);
        assert_eq!(places.len(), 10);
        assert_eq!(extent, 4.0 * 2.5, "four columns of 2.5");
        let (one, _) = grid(1);
        assert_eq!(one, vec![bevy::math::Vec3::ZERO]);
        let (hundred, extent) = grid(100);
        assert_eq!(hundred.len(), 100);
        assert_eq!(extent, 25.0);
        assert!(
            hundred
                .iter()
                .all(|p| p.x.abs() <= 11.25 && p.y.abs() <= 11.25)
        );
        let centre: bevy::math::Vec3 = hundred.iter().copied().sum();
        assert!(centre.length() < 1e-3, "centred: {centre}");
    }
}
