//! `phong-lab bench`: a stress scene — N UV spheres (16×8) sharing one mesh and one material
//! in a square grid, lit by K point lights — rendered headless with [`PhongMaterial`] or with
//! Bevy's `StandardMaterial` and `PointLight`s, the same camera for both; prints one JSON line
//! with the frame times. Each timed frame includes the GPU's work for it (the device is waited
//! for after every frame); the frames that compile pipelines and a few more are not timed.

use std::time::{Duration, Instant};

use bevy::prelude::*;
use serde_json::json;

use bevy::{
    mesh::MeshVertexBufferLayoutRef,
    pbr::{MaterialPipeline, MaterialPipelineKey},
    render::render_resource::{
        AsBindGroup, RenderPipelineDescriptor, SpecializedMeshPipelineError,
    },
    shader::ShaderRef,
};

use super::CliError;
use crate::{
    PhongLabPlugin,
    cli::args::{BenchArgs, BenchMaterial},
    headless::HeadlessApp,
    lighting::LightKindName,
    material::embed_shader,
    material::{LightingSettings, PhongLight, PhongMaterial},
    scenes::{Scene, SceneAppExt, kit::formula_camera},
    text::value_name,
    texture::{self, TextureFilter},
};

/// The stress scene's state; it is registered only in the bench's app.
pub const SCENE: Scene = Scene::new("stress");

/// Frames run after the first complete one and before the timed ones.
pub const WARMUP_FRAMES: u32 = 5;

/// Centre to centre, in sphere radii.
const SPACING: f32 = 2.5;

/// What the stress scene is made of.
#[derive(Resource, Clone, Debug)]
struct StressScene {
    bodies: u32,
    lights: u32,
    material: BenchMaterial,
    /// A texture on PhongMaterial's spheres, read with a filter.
    texture: Option<(String, TextureFilter)>,
    /// The lights' kind.
    light_kind: LightKindName,
    /// PhongMaterial draws its colour unlit.
    no_lighting: bool,
}

/// Where the directional lights and the spots shine: at the grid, a little from above left.
const LIGHT_AIM: Vec3 = Vec3::new(0.2, -0.2, -1.0);
/// The spots' cone, degrees.
const SPOT_CONE_DEG: (f32, f32) = (25.0, 35.0);

/// The bench's floor: the mesh path every material takes, and nothing else (see
/// `shaders/unlit.wgsl`).
#[derive(Asset, TypePath, AsBindGroup, Clone, Debug, Default)]
struct UnlitMaterial {}

const UNLIT_SHADER_PATH: &str = "embedded://phong_lab/shaders/unlit.wgsl";

impl Material for UnlitMaterial {
    fn vertex_shader() -> ShaderRef {
        UNLIT_SHADER_PATH.into()
    }

    fn fragment_shader() -> ShaderRef {
        UNLIT_SHADER_PATH.into()
    }

    fn enable_prepass() -> bool {
        false
    }

    fn enable_shadows() -> bool {
        false
    }

    fn specialize(
        _pipeline: &MaterialPipeline,
        descriptor: &mut RenderPipelineDescriptor,
        layout: &MeshVertexBufferLayoutRef,
        _key: MaterialPipelineKey<Self>,
    ) -> Result<(), SpecializedMeshPipelineError> {
        descriptor.vertex.buffers = vec![
            layout
                .0
                .get_layout(&[Mesh::ATTRIBUTE_POSITION.at_shader_location(0)])?,
        ];
        Ok(())
    }
}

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

#[allow(clippy::too_many_arguments)]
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
        BenchMaterial::Phong => {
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
        BenchMaterial::Unlit => {
            let material = unlit.add(UnlitMaterial::default());
            spawn_grid(&mut commands, mesh, material, places);
        }
        BenchMaterial::Standard => {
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
            BenchMaterial::Phong | BenchMaterial::Unlit => {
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
            BenchMaterial::Standard => {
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

/// `phong-lab bench`: builds the stress scene, times its frames and returns the JSON line
/// (`{"material", "shading", "bodies", …}`); `extend` adds an outside crate's plugins, so
/// the app timed is the one it runs.
pub fn run(args: &BenchArgs, extend: &dyn Fn(&mut App)) -> Result<serde_json::Value, CliError> {
    let stress = StressScene {
        bodies: args.bodies,
        lights: args.lights,
        material: args.material,
        texture: args.texture.clone().map(|name| (name, args.filter)),
        light_kind: args.light_kind,
        no_lighting: args.no_lighting,
    };
    let stress_texture = stress.texture.clone();
    let settings = LightingSettings {
        shading: args.shading,
        compare: args.compare,
        ..default()
    };
    let start = Instant::now();
    let mut harness = HeadlessApp::new(args.width, args.height, |app| {
        app.add_plugins((PhongLabPlugin, MaterialPlugin::<UnlitMaterial>::default()));
        embed_shader(
            app,
            "unlit.wgsl",
            include_bytes!("../../shaders/unlit.wgsl"),
        );
        extend(app);
        app.insert_resource(settings)
            .insert_resource(stress)
            .add_scene(SCENE, "Stress: spheres in a grid")
            .add_systems(OnEnter(SCENE), spawn_stress)
            .insert_state(SCENE);
    });
    let failed = |e: crate::headless::HeadlessError| CliError::failed(format!("error: {e}"));
    harness.run_until_ready().map_err(failed)?;
    harness.wait_for_gpu().map_err(failed)?;
    let first_frame = start.elapsed();
    for _ in 0..WARMUP_FRAMES {
        harness.step();
        harness.wait_for_gpu().map_err(failed)?;
    }
    let mut times: Vec<Duration> = Vec::with_capacity(args.frames as usize);
    for _ in 0..args.frames {
        let frame = Instant::now();
        harness.step();
        harness.wait_for_gpu().map_err(failed)?;
        times.push(frame.elapsed());
    }
    times.sort();
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    // Nearest rank: the smallest time at or above that fraction of the frames.
    let rank = |fraction: f64| {
        let index = ((fraction * times.len() as f64).ceil() as usize).clamp(1, times.len()) - 1;
        ms(times[index])
    };
    Ok(json!({
        "material": value_name(args.material),
        "texture": stress_texture.as_ref().map(|(name, filter)| format!("{name} ({})", value_name(*filter))),
        "shading": value_name(settings.shading),
        "compare": args.compare,
        "bodies": args.bodies,
        "lights": args.lights,
        "light_kind": value_name(args.light_kind),
        "lighting": !(args.no_lighting && args.material == BenchMaterial::Phong),
        "width": args.width,
        "height": args.height,
        "frames": args.frames,
        "adapter": harness.adapter_name(),
        "first_frame_ms": ms(first_frame),
        "median_frame_ms": rank(0.5),
        "p95_frame_ms": rank(0.95),
    }))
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
