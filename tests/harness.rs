//! The headless harness in-process: fixed time steps, keys through the keyboard's message
//! path, and a non-uniformly sheared box checked against the CPU formula. One render app per
//! process (lavapipe): each test runs in a process of its own (see [`isolated`]), so one
//! failure does not hide the others.

mod common;

use std::process::Command;

use bevy::{
    camera::RenderTarget,
    input::keyboard::Key,
    prelude::*,
    render::{
        render_resource::{TextureFormat, TextureUsages},
        storage::ShaderBuffer,
    },
};
use common::{pixel_ray, project};
use phong_lab::{
    PhongLabPlugin,
    headless::{FRAME_TIME, HeadlessApp, KeyStroke},
    lab::{
        edits::{Edit, EditTarget, LightField, LightTarget, MaterialField},
        inspector::{InspectRay, Inspection},
    },
    lighting::{
        LightingOptions, SpecularModel, SurfaceCoefficients, blend_over, shade, shade_with, to_8bit,
    },
    material::{
        LightingSettings, PhongLight, PhongMaterial, PhongShaders, shader_guard::ShaderStatus,
    },
    scenes::{kit::Backdrop, kit::formula_camera, probe, probe::ProbeSettings},
    texture::{Texture, TextureFilter},
};

const SIZE: u32 = 128;

#[derive(Resource, Default)]
struct Seen {
    lower_c: u32,
    upper_c: u32,
    shift_held_with_upper: bool,
    deltas: Vec<std::time::Duration>,
}

fn record_input(
    keys: Res<ButtonInput<KeyCode>>,
    logical: Res<ButtonInput<Key>>,
    time: Res<Time>,
    mut seen: ResMut<Seen>,
) {
    if logical.just_pressed(Key::Character("c".into())) {
        seen.lower_c += 1;
    }
    if logical.just_pressed(Key::Character("C".into())) {
        seen.upper_c += 1;
        seen.shift_held_with_upper = keys.pressed(KeyCode::ShiftLeft);
    }
    seen.deltas.push(time.delta());
}

fn settings() -> ProbeSettings {
    ProbeSettings {
        light_position: Vec3::new(2.0, 3.0, 4.0),
        light: PhongLight {
            intensity: 4.0,
            ..default()
        },
        surface: SurfaceCoefficients {
            color: Vec3::new(0.9, 0.7, 0.4),
            ks: 0.5,
            shininess: 16.0,
            ..default()
        },
        ..default()
    }
}

/// The probe scene set up as `probe` says, rendering `width × height`.
fn probe_app(probe: &ProbeSettings, width: u32, height: u32) -> HeadlessApp {
    HeadlessApp::new(width, height, |app| {
        app.add_plugins(PhongLabPlugin)
            .insert_resource(probe.clone())
            .insert_state(probe::SCENE);
    })
}

/// Runs `body` in a process of its own: the test binary runs again with only this test
/// (lavapipe takes one render app per process), and the test fails with that run's output.
fn isolated(name: &str, body: impl FnOnce()) {
    const VARIABLE: &str = "PHONG_LAB_ISOLATED_TEST";
    if std::env::var(VARIABLE).as_deref() == Ok(name) {
        body();
        return;
    }
    let output = Command::new(std::env::current_exe().expect("the test binary's path"))
        .args([name, "--exact", "--nocapture", "--test-threads=1"])
        .env(VARIABLE, name)
        .output()
        .expect("the test binary runs again");
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "{name} failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    // A name that matches no test runs nothing and succeeds: that is no pass.
    assert!(
        stdout.contains("test result: ok. 1 passed"),
        "{name} ran no test (is the name right?):\n{stdout}"
    );
}

/// The probe scene with [`settings`], and a system that records the keys and time steps.
fn harness() -> HeadlessApp {
    HeadlessApp::new(SIZE, SIZE, |app| {
        app.add_plugins(PhongLabPlugin)
            .insert_resource(settings())
            .insert_state(probe::SCENE)
            .init_resource::<Seen>()
            .add_systems(Update, record_input);
    })
}

/// [`harness`] with the probe's sphere replaced by a unit box under a non-uniformly scaled
/// parent, itself rotated: its world matrix shears, so only the inverse-transpose normal
/// matrix gives the faces their true normals.
fn sheared_box() -> HeadlessApp {
    let mut harness = harness();
    harness.step();
    let world = harness.world_mut();
    let cube = world
        .resource_mut::<Assets<Mesh>>()
        .add(Cuboid::new(1.0, 1.0, 1.0));
    let sphere = world
        .query::<(Entity, &Name)>()
        .iter(world)
        .find(|(_, name)| name.as_str() == "probe sphere")
        .map(|(entity, _)| entity)
        .expect("the probe has its sphere");
    let parent = world
        .spawn((
            Transform::from_scale(Vec3::new(1.6, 0.8, 1.0)),
            DespawnOnExit(probe::SCENE),
        ))
        .id();
    let child_transform = Transform::from_rotation(
        Quat::from_rotation_z(0.5) * Quat::from_rotation_y(0.6) * Quat::from_rotation_x(0.3),
    );
    world
        .entity_mut(sphere)
        .insert((Mesh3d(cube), child_transform, ChildOf(parent)));
    harness.run_until_ready().expect("the box renders");
    harness
}

/// What the formula is given in the box tests unless an edit changes it.
fn start_inputs() -> (SurfaceCoefficients, PhongLight, LightingOptions) {
    let settings = settings();
    (settings.surface, settings.light, LightingOptions::default())
}

#[test]
fn time_steps_are_exact() {
    isolated("time_steps_are_exact", || {
        let mut harness = harness();
        harness.step_frames(10);
        let seen = harness.world().resource::<Seen>();
        assert_eq!(seen.deltas.len(), 10);
        assert!(
            seen.deltas.iter().all(|d| *d == FRAME_TIME),
            "{:?}",
            seen.deltas
        );
        let elapsed = harness.world().resource::<Time>().elapsed();
        assert_eq!(elapsed, FRAME_TIME * 10);
    });
}

#[test]
fn keys_reach_systems_as_a_keyboard_sends_them() {
    isolated("keys_reach_systems_as_a_keyboard_sends_them", || {
        let mut harness = harness();
        harness.tap(&KeyStroke::letter('c'));
        harness.tap(&KeyStroke::letter('C'));
        harness.tap(&KeyStroke::letter('c'));
        let seen = harness.world().resource::<Seen>();
        assert_eq!((seen.lower_c, seen.upper_c), (2, 1));
        assert!(seen.shift_held_with_upper);
        let keys = harness.world().resource::<ButtonInput<KeyCode>>();
        assert!(!keys.pressed(KeyCode::KeyC) && !keys.pressed(KeyCode::ShiftLeft));
    });
}

#[test]
fn an_srgb_target_shows_the_same_bytes() {
    isolated("an_srgb_target_shows_the_same_bytes", || {
        an_srgb_target_shows_the_same_bytes_in(&mut harness())
    });
}

#[test]
fn a_sheared_box_matches_the_formula() {
    isolated("a_sheared_box_matches_the_formula", || {
        let mut harness = sheared_box();
        let image = harness.capture().unwrap();
        let (surface, light, options) = start_inputs();
        let inputs = (&surface, &light, &options);
        check_box_faces(
            &mut harness,
            &image,
            inputs,
            &settings().light_position,
            None,
        );
    });
}

#[test]
fn moving_the_light_creates_no_assets_and_reaches_the_shader() {
    isolated(
        "moving_the_light_creates_no_assets_and_reaches_the_shader",
        || moving_the_light_creates_no_assets_and_reaches_the_shader_in(&mut sheared_box()),
    );
}

#[test]
fn a_light_touching_a_face_stays_finite() {
    isolated("a_light_touching_a_face_stays_finite", || {
        a_light_touching_a_face_stays_finite_in(&mut sheared_box())
    });
}

#[test]
fn panel_edits_change_the_render_as_the_formula_predicts() {
    isolated(
        "panel_edits_change_the_render_as_the_formula_predicts",
        || panel_edits_change_the_render_as_the_formula_predicts_in(&mut sheared_box()),
    );
}

#[test]
fn the_inspector_agrees_with_the_formula_and_the_pixel() {
    isolated(
        "the_inspector_agrees_with_the_formula_and_the_pixel",
        || the_inspector_agrees_with_the_formula_and_the_pixel_in(&mut sheared_box()),
    );
}

#[test]
fn translucent_cubes_blend_back_to_front_from_either_side() {
    isolated(
        "translucent_cubes_blend_back_to_front_from_either_side",
        translucent_cubes_blend_back_to_front_from_either_side_in,
    );
}

/// The two translucent cubes' centres and half side; the nearer one changes with the camera.
const CUBES: [Vec3; 2] = [Vec3::new(-0.3, 0.0, 0.0), Vec3::new(0.3, 0.15, 1.2)];
const CUBE_HALF: f32 = 0.5;
/// The backdrop's colour, the cubes' texel (its alpha 153 = 0.6) and their colour's alpha.
const BEHIND: [u8; 4] = [40, 160, 70, 255];
const ICE_TEXEL: [u8; 4] = [200, 230, 255, 153];
const CUBE_ALPHAS: [f32; 2] = [0.75, 0.5];

/// Where a ray enters an axis-aligned cube, and the face's outward normal there.
fn enters_cube(origin: Vec3, direction: Vec3, centre: Vec3) -> Option<(f32, Vec3)> {
    let (low, high) = (centre - CUBE_HALF, centre + CUBE_HALF);
    let (mut near, mut far, mut normal) = (f32::MIN, f32::MAX, Vec3::ZERO);
    for axis in 0..3 {
        let (o, d) = (origin[axis], direction[axis]);
        let (a, b) = ((low[axis] - o) / d, (high[axis] - o) / d);
        let (t0, t1) = (a.min(b), a.max(b));
        if t0 > near {
            near = t0;
            normal = Vec3::ZERO;
            normal[axis] = -d.signum();
        }
        far = far.min(t1);
    }
    (near <= far && near > 0.0).then_some((near, normal))
}

fn translucent_cubes_blend_back_to_front_from_either_side_in() {
    let mut harness = harness();
    harness.step();
    let world = harness.world_mut();
    let sphere = world
        .query::<(Entity, &Name)>()
        .iter(world)
        .find(|(_, name)| name.as_str() == "probe sphere")
        .map(|(entity, _)| entity)
        .unwrap();
    world.entity_mut(sphere).despawn();
    let ice = Texture::from_rgba8(1, 1, &ICE_TEXEL).to_image(TextureFilter::Nearest);
    let behind = Texture::from_rgba8(1, 1, &BEHIND).to_image(TextureFilter::Nearest);
    let (ice, behind) = {
        let mut images = world.resource_mut::<Assets<Image>>();
        (images.add(ice), images.add(behind))
    };
    let cube = world
        .resource_mut::<Assets<Mesh>>()
        .add(Cuboid::from_length(2.0 * CUBE_HALF));
    for (centre, alpha) in CUBES.into_iter().zip(CUBE_ALPHAS) {
        let material = PhongMaterial::from(settings().surface)
            .with_texture(ice.clone())
            .with_alpha(alpha);
        let material = world.resource_mut::<Assets<PhongMaterial>>().add(material);
        world.spawn((
            Mesh3d(cube.clone()),
            MeshMaterial3d(material),
            Transform::from_translation(centre),
            DespawnOnExit(probe::SCENE),
        ));
    }
    let camera = world
        .query_filtered::<Entity, With<Camera3d>>()
        .single(world)
        .unwrap();
    let backdrop = world.resource_scope(|world, mut meshes: Mut<Assets<Mesh>>| {
        let mut materials = world.resource_mut::<Assets<PhongMaterial>>();
        Backdrop::spawn(behind, &mut meshes, &mut materials)
    });
    world.spawn((backdrop, ChildOf(camera)));
    for camera_position in [Vec3::new(1.5, 1.0, 5.0), Vec3::new(-1.0, 1.2, -5.0)] {
        let view = ProbeSettings {
            camera_position,
            ..settings()
        };
        let world = harness.world_mut();
        *world.get_mut::<Transform>(camera).unwrap() = view.camera_transform();
        harness.run_until_ready().unwrap();
        let image = harness.capture().unwrap();
        let rendered = image::DynamicImage::ImageRgba8(image).into_rgb8();
        let (reference, overlapping) = blended_cubes_reference(&view);
        let result = common::compare(&reference, &rendered, 0.5, 2);
        assert!(result.compared > 1000, "{camera_position}: {result:?}");
        assert!(
            overlapping > 200,
            "{camera_position}: {overlapping} pixels see both cubes"
        );
        assert!(
            result.fraction_within() >= 0.995 && result.max_difference <= TRANSLUCENT_WORST,
            "from {camera_position}: {:.4} within 2/255, worst {} at {:?}",
            result.fraction_within(),
            result.max_difference,
            result.worst_pixel
        );
    }
}

/// The largest difference the blend test allows, in 1/255: measured 2 and 1 (from in front,
/// from behind), with a margin; compositing the cubes in the wrong order is off by 12.
const TRANSLUCENT_WORST: u8 = 4;

/// Each pixel: the backdrop, then the cubes the ray passes through from the far one to the near
/// one, each `α·clamp(I ⊙ C) + (1 − α)·behind` with C = texel ⊙ colour and α = texel alpha ×
/// colour alpha. Pixels on a cube's outline (a neighbour sees other faces) are left out. With
/// how many pixels see both cubes.
fn blended_cubes_reference(view: &ProbeSettings) -> (common::Reference, usize) {
    let light = view.light.sample(view.light_position);
    let texel = Vec4::from_array(ICE_TEXEL.map(|b| f32::from(b) / 255.0));
    let faces = |x: u32, y: u32| {
        let (origin, direction) = pixel_ray(view, SIZE, SIZE, x, y);
        CUBES
            .map(|c| enters_cube(origin, direction, c).map(|(t, n)| (t, n, origin + t * direction)))
    };
    let (mut pixels, mut overlapping) = (Vec::new(), 0);
    for y in 0..SIZE {
        for x in 0..SIZE {
            let hits = faces(x, y);
            overlapping += usize::from(hits.iter().all(Option::is_some));
            let key = |h: [Option<(f32, Vec3, Vec3)>; 2]| h.map(|h| h.map(|(_, n, _)| n));
            let inside = [(1, 0), (-1, 0), (0, 1), (0, -1)].iter().all(|(dx, dy)| {
                let (nx, ny) = (x as i32 + dx, y as i32 + dy);
                (0..SIZE as i32).contains(&nx)
                    && (0..SIZE as i32).contains(&ny)
                    && key(faces(nx as u32, ny as u32)) == key(hits)
            });
            let mut order: Vec<(usize, (f32, Vec3, Vec3))> = hits
                .iter()
                .enumerate()
                .filter_map(|(i, h)| h.map(|h| (i, h)))
                .collect();
            order.sort_by(|a, b| b.1.0.total_cmp(&a.1.0));
            let mut color = Vec3::from_slice(&BEHIND.map(|b| f32::from(b) / 255.0)[..3]);
            for (index, (_, normal, point)) in &order {
                let surface = SurfaceCoefficients {
                    color: texel.truncate() * view.surface.color,
                    ..view.surface
                };
                let value = shade(
                    &surface,
                    &[light],
                    *point,
                    *normal,
                    view.camera_position - *point,
                );
                color = blend_over(value, texel.w * CUBE_ALPHAS[*index], color);
            }
            // The backdrop alone is checked too: a cube drawn where none is seen shows there.
            let counted = if inside { 1.0 } else { 0.0 };
            pixels.push(Some((to_8bit(color), counted)));
        }
    }
    let reference = common::Reference {
        width: SIZE,
        height: SIZE,
        pixels,
    };
    (reference, overlapping)
}

#[test]
fn a_simulation_logs_no_warning_or_error() {
    isolated(
        "a_simulation_logs_no_warning_or_error",
        a_simulation_logs_no_warning_or_error_in,
    );
}

/// What an outside crate's test sees: with a logger installed (as a rendering app's
/// `LogPlugin` installs one for the whole process), building and running an app that renders
/// nothing logs no WARN or ERROR. In a process of its own, because Bevy says some of what it
/// would say only once per process.
fn a_simulation_logs_no_warning_or_error_in() {
    use bevy::log::{
        tracing::{self, Event, Level, Subscriber},
        tracing_subscriber::{Layer, layer::Context, prelude::*, registry},
    };
    use std::sync::{Arc, Mutex};
    struct Loud(Arc<Mutex<Vec<String>>>);
    impl<S: Subscriber> Layer<S> for Loud {
        fn on_event(&self, event: &Event<'_>, _: Context<'_, S>) {
            let meta = event.metadata();
            if *meta.level() <= Level::WARN {
                let line = format!("{} {} ({})", meta.level(), meta.target(), meta.name());
                self.0.lock().unwrap().push(line);
            }
        }
    }
    let loud = Arc::new(Mutex::new(Vec::new()));
    tracing::subscriber::set_global_default(registry().with(Loud(loud.clone())))
        .expect("the first logger of this process");
    let mut app = HeadlessApp::simulation(|app| {
        app.add_plugins(PhongLabPlugin).insert_state(probe::SCENE);
    });
    app.step_frames(30);
    app.tap(&KeyStroke::key(phong_lab::input::keys::KeyName::Tab));
    app.step_frames(30);
    tracing::warn!("the logger hears warnings");
    let lines = loud.lock().unwrap().clone();
    assert_eq!(lines.len(), 1, "{lines:#?}");
}

#[test]
fn mipmap_calms_a_far_floor_at_a_grazing_angle() {
    isolated(
        "mipmap_calms_a_far_floor_at_a_grazing_angle",
        mipmap_calms_a_far_floor_at_a_grazing_angle_in,
    );
}

/// A checkered floor seen at a grazing angle, unlit (pixel = C = texel): far away many texels
/// fall in one pixel, and `linear` (which reads the full image) aliases into noise where
/// `mipmap` reads a level whose texels are pixel-sized averages. The band of rows below the
/// horizon has markedly less pixel-to-pixel variance with `mipmap`.
fn mipmap_calms_a_far_floor_at_a_grazing_angle_in() {
    use bevy::mesh::VertexAttributeValues;
    use phong_lab::texture::builtin;
    const WIDTH: u32 = 192;
    const HEIGHT: u32 = 128;
    let probe = ProbeSettings {
        camera_position: Vec3::new(0.0, 0.6, 12.0),
        light: PhongLight {
            on: false,
            ..default()
        },
        surface: SurfaceCoefficients {
            color: Vec3::ONE,
            ka: 1.0,
            ..default()
        },
        ..default()
    };
    let mut harness = probe_app(&probe, WIDTH, HEIGHT);
    harness.step();
    let checker = builtin("checker").unwrap();
    let world = harness.world_mut();
    let images: Vec<Handle<Image>> = [TextureFilter::Linear, TextureFilter::Mipmap]
        .map(|filter| {
            world
                .resource_mut::<Assets<Image>>()
                .add(checker.to_image(filter))
        })
        .into();
    // A 400 × 400 floor with the checker repeated 50 times each way.
    let mut floor = Plane3d::default().mesh().size(400.0, 400.0).build();
    if let Some(VertexAttributeValues::Float32x2(uvs)) = floor.attribute_mut(Mesh::ATTRIBUTE_UV_0) {
        uvs.iter_mut()
            .for_each(|uv| *uv = [uv[0] * 50.0, uv[1] * 50.0]);
    }
    let floor = world.resource_mut::<Assets<Mesh>>().add(floor);
    let sphere = world
        .query::<(Entity, &Name)>()
        .iter(world)
        .find(|(_, name)| name.as_str() == "probe sphere")
        .map(|(entity, _)| entity)
        .unwrap();
    let material = world
        .get::<MeshMaterial3d<PhongMaterial>>(sphere)
        .unwrap()
        .0
        .clone();
    world
        .entity_mut(sphere)
        .insert((Mesh3d(floor), Transform::from_xyz(0.0, -0.5, 0.0)));
    let mut roughness = Vec::new();
    for image in images {
        let world = harness.world_mut();
        let mut materials = world.resource_mut::<Assets<PhongMaterial>>();
        materials.get_mut(&material).unwrap().texture = Some(image);
        harness.run_until_ready().unwrap();
        let shot = harness.capture().unwrap();
        // The horizon is where the floor's pixels start; the band is the 12 rows below it.
        let horizon = (0..HEIGHT)
            .find(|&y| shot.get_pixel(WIDTH / 2, y).0[..3] != [0, 0, 0])
            .expect("the floor is seen");
        let luma = |x: u32, y: u32| {
            let p = shot.get_pixel(x, y).0;
            (p[0] as f64 + p[1] as f64 + p[2] as f64) / 3.0
        };
        let mut sum = 0.0;
        let mut count = 0.0;
        for y in horizon + 2..horizon + 14 {
            for x in 0..WIDTH - 1 {
                sum += (luma(x + 1, y) - luma(x, y)).powi(2);
                count += 1.0;
            }
        }
        roughness.push(sum / count);
    }
    let (linear, mipmap) = (roughness[0], roughness[1]);
    assert!(
        mipmap < 0.25 * linear,
        "pixel-to-pixel variance far away: linear {linear:.1}, mipmap {mipmap:.1}"
    );
}

#[test]
fn the_inspector_reads_the_texture_where_the_gpu_does() {
    isolated(
        "the_inspector_reads_the_texture_where_the_gpu_does",
        the_inspector_reads_the_texture_where_the_gpu_does_in,
    );
}

/// The earth's map on the probe, minified (about two texels a pixel), lit: with each filter,
/// the inspector's value for a pixel — the formula with C = the texel it read — is what the GPU
/// drew there, and it says what it read: one texel for `nearest`, four weighing 1 for
/// `linear`, levels above the image for `mipmap`.
fn the_inspector_reads_the_texture_where_the_gpu_does_in() {
    use phong_lab::{
        scenes::probe::ProbeTexture,
        texture::{TextureFilter, builtin},
    };
    let earth = std::sync::Arc::new(builtin("earth").unwrap());
    let probe = ProbeSettings {
        texture: Some(ProbeTexture {
            texture: earth.clone(),
            filter: TextureFilter::Nearest,
        }),
        surface: SurfaceCoefficients {
            color: Vec3::ONE,
            ..settings().surface
        },
        ..settings()
    };
    let mut harness = probe_app(&probe, SIZE, SIZE);
    harness.run_until_ready().unwrap();
    let material = harness
        .world_mut()
        .query::<&MeshMaterial3d<PhongMaterial>>()
        .iter(harness.world())
        .next()
        .unwrap()
        .0
        .clone();
    for filter in TextureFilter::ALL {
        let world = harness.world_mut();
        let image = world
            .resource_mut::<Assets<Image>>()
            .add(earth.to_image(filter));
        let mut materials = world.resource_mut::<Assets<PhongMaterial>>();
        materials.get_mut(&material).unwrap().texture = Some(image);
        harness.step();
        harness.run_until_ready().unwrap();
        let shot = harness.capture().unwrap();
        let (mut compared, mut close) = (0, 0);
        let mut worst = 0;
        for y in (24..SIZE - 24).step_by(7) {
            for x in (24..SIZE - 24).step_by(7) {
                let Some(point) = inspect_pixel(&mut harness, &probe, x, y) else {
                    continue;
                };
                let texture = point.texture.clone().expect("the sphere is textured");
                assert_eq!(texture.filter, filter);
                let texels = &texture.read.texels;
                let weight: f32 = texels.iter().map(|t| t.3).sum();
                assert!((weight - 1.0).abs() < 1e-4, "{filter:?}: weights {weight}");
                match filter {
                    TextureFilter::Nearest => assert_eq!(texels.len(), 1),
                    TextureFilter::Linear => {
                        assert!(texels.len() == 4 && texels.iter().all(|t| t.0 == 0))
                    }
                    TextureFilter::Mipmap => assert!(
                        texture.lod > 0.5 && texels.iter().any(|t| t.0 >= 1),
                        "minified: lod {}",
                        texture.lod
                    ),
                }
                let got = shot.get_pixel(x, y).0;
                let shaded = point.shaded_8bit();
                let difference = (0..3).map(|c| got[c].abs_diff(shaded[c])).max().unwrap();
                worst = worst.max(difference);
                compared += 1;
                if difference <= 2 {
                    close += 1;
                }
            }
        }
        // Measured: every point within 1/255 with each filter (the level of detail from the
        // pixel's 2 × 2 quad, as the GPU takes it).
        let fraction = close as f32 / compared as f32;
        assert!(compared >= 60, "{filter:?}: {compared} points");
        assert!(
            fraction >= 0.98 && worst <= 8,
            "{filter:?}: {close} of {compared} within 2/255, worst {worst}"
        );
    }
}

/// A click on pixel (x, y) of the probe's camera, as the window sends one: what the inspector
/// found there, if the ray hit a lit object.
fn inspect_pixel(
    harness: &mut HeadlessApp,
    probe: &ProbeSettings,
    x: u32,
    y: u32,
) -> Option<phong_lab::lab::inspector::InspectedPoint> {
    let (origin, direction) = pixel_ray(probe, SIZE, SIZE, x, y);
    harness.world_mut().write_message(InspectRay {
        ray: Ray3d::new(origin, Dir3::new(direction).unwrap()),
        pixel: UVec2::new(x, y),
    });
    harness.step();
    harness.world().resource::<Inspection>().0.clone()
}

#[test]
fn the_inspector_shows_each_light_kinds_factors_beside_the_gpus_pixel() {
    isolated(
        "the_inspector_shows_each_light_kinds_factors_beside_the_gpus_pixel",
        the_inspector_shows_each_light_kinds_factors_beside_the_gpus_pixel_in,
    );
}

fn the_inspector_shows_each_light_kinds_factors_beside_the_gpus_pixel_in() {
    use phong_lab::lighting::LightKind;
    let spot = LightKind::Spot {
        direction: Vec3::new(-0.3, -0.45, -0.8),
        inner_deg: 6.0,
        outer_deg: 16.0,
    };
    let directional = LightKind::Directional {
        direction: Vec3::new(-1.0, -0.5, -1.0),
    };
    for kind in [spot, directional] {
        let probe = ProbeSettings {
            light: PhongLight {
                kind,
                ..settings().light
            },
            ..settings()
        };
        let mut harness = probe_app(&probe, SIZE, SIZE);
        harness.run_until_ready().unwrap();
        let shot = harness.capture().unwrap();
        let (mut compared, mut soft) = (0, 0);
        for y in (20..SIZE - 20).step_by(6) {
            for x in (20..SIZE - 20).step_by(6) {
                let Some(point) = inspect_pixel(&mut harness, &probe, x, y) else {
                    continue;
                };
                let terms = &point.terms[0];
                match kind {
                    LightKind::Directional { direction } => {
                        assert_eq!((terms.distance, terms.cone), (None, None));
                        assert!(terms.l.distance(-direction.normalize()) < 1e-5);
                        assert_eq!(terms.attenuation, 1.0);
                    }
                    _ => {
                        let cone = terms.cone.expect("a spot's factor");
                        soft += usize::from(cone > 0.01 && cone < 0.99);
                        assert!(terms.distance.is_some());
                    }
                }
                let gpu = shot.get_pixel(x, y).0;
                let formula = point.formula_8bit();
                let difference = (0..3).map(|c| gpu[c].abs_diff(formula[c])).max().unwrap();
                assert!(
                    difference <= 2,
                    "{kind:?} at ({x}, {y}): {gpu:?} against {formula:?}"
                );
                compared += 1;
            }
        }
        assert!(compared > 60, "{compared}");
        if matches!(kind, LightKind::Spot { .. }) {
            assert!(soft > 5, "{soft} points in the spot's soft edge");
        }
    }
}

/// `isolated` with a name that matches no test fails instead of passing with nothing run.
#[test]
#[should_panic(expected = "ran no test")]
fn isolated_fails_for_a_name_that_matches_no_test() {
    isolated("no_test_has_this_name", || {});
}

#[test]
fn the_inspector_computes_what_each_shading_mode_draws() {
    isolated(
        "the_inspector_computes_what_each_shading_mode_draws",
        the_inspector_computes_what_each_shading_mode_draws_in,
    );
}

/// On a coarse sphere (8 × 4: large facets), in each shading mode, the inspector's value for a
/// pixel is what the GPU drew there (the GPU is the reference: the inspector's CPU code
/// computes it independently), while per-pixel Phong, which the inspector also shows, is not
/// (the mode's loss). In flat mode only pixels inside a facet count (a 3 × 3 block of one
/// colour): on an edge the pixel may belong to the neighbouring facet.
fn the_inspector_computes_what_each_shading_mode_draws_in() {
    use phong_lab::{lab::edits::Edit, material::ShadingMode};
    let probe = ProbeSettings {
        sphere: UVec2::new(8, 4),
        ..settings()
    };
    let mut harness = probe_app(&probe, SIZE, SIZE);
    for mode in [ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong] {
        harness.world_mut().write_message(Edit::Shading(mode));
        harness.step();
        harness.run_until_ready().expect("the mode renders");
        let image = harness.capture().unwrap();
        let (mut compared, mut lossy) = (0, 0);
        for y in (8..SIZE - 8).step_by(9) {
            for x in (8..SIZE - 8).step_by(9) {
                let got = image.get_pixel(x, y).0;
                let inside_facet =
                    (0..9).all(|i| image.get_pixel(x + i % 3 - 1, y + i / 3 - 1).0 == got);
                if mode == ShadingMode::Flat && !inside_facet {
                    continue;
                }
                let Some(point) = inspect_pixel(&mut harness, &probe, x, y) else {
                    continue;
                };
                assert_eq!(point.shading, mode);
                let shaded = point.shaded_8bit();
                for c in 0..3 {
                    assert!(
                        got[c].abs_diff(shaded[c]) <= 2,
                        "{mode:?} ({x},{y}): GPU {got:?}, inspector {shaded:?}"
                    );
                }
                let phong = point.formula_8bit();
                if (0..3).any(|c| got[c].abs_diff(phong[c]) > 8) {
                    lossy += 1;
                }
                compared += 1;
            }
        }
        assert!(compared >= 20, "{mode:?}: {compared} points");
        match mode {
            ShadingMode::Phong => assert_eq!(lossy, 0, "Phong loses nothing"),
            _ => assert!(
                lossy >= 3,
                "{mode:?}: the mode differs from Phong ({lossy})"
            ),
        }
    }
}

#[test]
fn a_broken_shader_edit_is_reported_and_the_last_good_one_stays() {
    isolated(
        "a_broken_shader_edit_is_reported_and_the_last_good_one_stays",
        || a_broken_shader_edit_is_reported_and_the_last_good_one_stays_in(&mut sheared_box()),
    );
}

/// What the embedded watcher does when `shaders/phong.wgsl` is saved, done directly: the app
/// keeps running and drawing with the last good shader, reports the error, and takes up the
/// fixed file.
fn a_broken_shader_edit_is_reported_and_the_last_good_one_stays_in(harness: &mut HeadlessApp) {
    let source = include_str!("../shaders/phong.wgsl");
    let broken = source.replace(
        "return for_target(color, coverage(base.a));",
        "return for_target(colour_typo, coverage(base.a));",
    );
    assert_ne!(broken, source);
    let handle = harness
        .world()
        .resource::<PhongShaders>()
        .get(phong_lab::material::shaders::PHONG);
    let path = "phong_lab/shaders/phong.wgsl";
    let before = harness.capture().unwrap();
    assert!(harness.world().resource::<ShaderStatus>().is_ok());

    let _ = harness
        .world_mut()
        .resource_mut::<Assets<Shader>>()
        .insert(handle.id(), Shader::from_wgsl(broken, path));
    harness.step_frames(8);
    let status = harness.world().resource::<ShaderStatus>().clone();
    assert!(
        status.rejected.iter().any(|e| e.contains("colour_typo")),
        "the error is reported: {status:?}"
    );
    harness
        .finish_frame()
        .expect("the last good shader renders");
    let during = harness.capture().unwrap();
    assert_eq!(
        during.as_raw(),
        before.as_raw(),
        "the objects stay as they were"
    );

    // A fixed edit (a comment more) is taken up, and the report clears.
    let fixed = format!("{source}\n// fixed\n");
    let _ = harness
        .world_mut()
        .resource_mut::<Assets<Shader>>()
        .insert(handle.id(), Shader::from_wgsl(fixed.clone(), path));
    harness.step_frames(12);
    assert!(harness.world().resource::<ShaderStatus>().is_ok());
    let shaders = harness.world().resource::<Assets<Shader>>();
    assert!(
        matches!(&shaders.get(&handle).unwrap().source, bevy::shader::Source::Wgsl(s) if *s == fixed)
    );
    harness.finish_frame().unwrap();
    assert_eq!(harness.capture().unwrap().as_raw(), before.as_raw());
}

fn light_position(harness: &mut HeadlessApp) -> Vec3 {
    let world = harness.world_mut();
    world
        .query_filtered::<&GlobalTransform, With<PhongLight>>()
        .single(world)
        .unwrap()
        .translation()
}

/// What the control panel sends, sent directly: the next frame shows the formula with the new
/// numbers, each the value the edit set; Reset brings the start back.
fn panel_edits_change_the_render_as_the_formula_predicts_in(harness: &mut HeadlessApp) {
    let position = Vec3::new(1.5, 2.5, 3.5);
    world_move_light(harness, position);
    let (start_surface, start_light, _) = start_inputs();
    let surface = SurfaceCoefficients {
        color: Vec3::new(0.3, 0.8, 0.6),
        kd: 0.6,
        ks: 0.9,
        shininess: 40.0,
        ..start_surface
    };
    let light = PhongLight {
        color: Vec3::new(1.0, 0.9, 0.5),
        intensity: 2.5,
        ..start_light.clone()
    };
    let options = LightingOptions {
        specular_model: SpecularModel::BlinnPhong,
        ..LightingOptions::default()
    };
    for edit in [
        Edit::Material(EditTarget::All, MaterialField::Color(surface.color)),
        Edit::Material(EditTarget::All, MaterialField::Kd(surface.kd)),
        Edit::Material(EditTarget::All, MaterialField::Ks(surface.ks)),
        Edit::Material(EditTarget::All, MaterialField::Shininess(surface.shininess)),
        Edit::Light(LightTarget::All, LightField::Color(light.color)),
        Edit::Light(LightTarget::All, LightField::Intensity(light.intensity)),
        Edit::Options(options),
    ] {
        harness.world_mut().write_message(edit);
    }
    harness.step();
    assert_eq!(the_material(harness).coefficients(), surface);
    let world = harness.world_mut();
    let now = world.query::<&PhongLight>().single(world).unwrap().clone();
    assert_eq!(now, light);
    assert_eq!(world.resource::<LightingSettings>().options, options);
    let image = harness.capture().unwrap();
    check_box_faces(
        harness,
        &image,
        (&surface, &light, &options),
        &position,
        None,
    );

    harness.world_mut().write_message(Edit::Reset);
    harness.step();
    assert_eq!(the_material(harness).coefficients(), start_surface);
    assert_eq!(
        *harness.world().resource::<LightingSettings>(),
        LightingSettings::default()
    );
    let image = harness.capture().unwrap();
    let options = LightingOptions::default();
    check_box_faces(
        harness,
        &image,
        (&start_surface, &start_light, &options),
        &position,
        None,
    );
}

/// The one Phong material of the scene (the box's).
fn the_material(harness: &HeadlessApp) -> PhongMaterial {
    let materials = harness.world().resource::<Assets<PhongMaterial>>();
    assert_eq!(materials.len(), 1);
    materials.iter().next().unwrap().1.clone()
}

fn world_move_light(harness: &mut HeadlessApp, to: Vec3) {
    let world = harness.world_mut();
    world
        .query_filtered::<&mut Transform, With<PhongLight>>()
        .single_mut(world)
        .unwrap()
        .translation = to;
    harness.step();
}

/// A "click" through the middle of the box's most visible face: the inspector's numbers are
/// the CPU formula at that point, and the GPU's pixel there is within 2/255 of them.
fn the_inspector_agrees_with_the_formula_and_the_pixel_in(harness: &mut HeadlessApp) {
    let settings = settings();
    let world = harness.world_mut();
    let world_from_local = world
        .query_filtered::<&GlobalTransform, With<MeshMaterial3d<PhongMaterial>>>()
        .single(world)
        .unwrap()
        .to_matrix();
    let normal_matrix = world_from_local.inverse().transpose();
    let (centre, normal) = [
        Vec3::X,
        Vec3::NEG_X,
        Vec3::Y,
        Vec3::NEG_Y,
        Vec3::Z,
        Vec3::NEG_Z,
    ]
    .into_iter()
    .map(|axis| {
        let centre = world_from_local.transform_point3(axis * 0.5);
        (centre, normal_matrix.transform_vector3(axis).normalize())
    })
    .max_by(|a, b| {
        let facing = |(c, n): &(Vec3, Vec3)| n.dot((settings.camera_position - *c).normalize());
        facing(a).total_cmp(&facing(b))
    })
    .unwrap();
    let (x, y) = project(&settings, SIZE, SIZE, centre);
    let (origin, direction) = pixel_ray(&settings, SIZE, SIZE, x, y);
    harness.world_mut().write_message(InspectRay {
        ray: Ray3d::new(origin, Dir3::new(direction).unwrap()),
        pixel: UVec2::new(x, y),
    });
    harness.step();
    let image = harness.capture().unwrap();
    let point = harness
        .world()
        .resource::<Inspection>()
        .0
        .clone()
        .expect("the ray hits the box");
    // The hit is on the face's plane, with the face's normal.
    assert!((point.position - centre).dot(normal).abs() < 1e-3);
    assert!(
        (point.terms[0].n - normal).length() < 1e-3,
        "{} vs {normal}",
        point.terms[0].n
    );
    let view = settings.camera_position - point.position;
    // The formula's inputs as the test set them up, not as the inspector read them.
    let (surface, light, options) = start_inputs();
    let position = settings.light_position;
    assert_eq!(light_position(harness), position);
    let expected = shade_with(
        &options,
        &surface,
        &[light.sample(position)],
        point.position,
        normal,
        view,
    );
    assert!((point.formula - expected).abs().max_element() < 1e-3);
    let t = &point.terms[0];
    assert!(
        (t.n_dot_l - t.n.dot(t.l)).abs() < 1e-5
            && (t.distance.unwrap() - (position - point.position).length()).abs() < 1e-4
    );
    let got = image.get_pixel(x, y).0;
    let formula = point.formula_8bit();
    for c in 0..3 {
        assert!(
            got[c].abs_diff(formula[c]) <= 2,
            "pixel {got:?} vs inspector {formula:?}"
        );
    }
}

/// A window's swapchain is sRGB: a second camera renders into an sRGB image, and its bytes
/// must be the unorm target's (the materials compensate the encoding), not their gamma twins.
fn an_srgb_target_shows_the_same_bytes_in(harness: &mut HeadlessApp) {
    let size = UVec2::splat(SIZE);
    let mut image = Image::new_target_texture(SIZE, SIZE, TextureFormat::Rgba8UnormSrgb, None);
    image.texture_descriptor.usage |= TextureUsages::COPY_SRC;
    let world = harness.world_mut();
    let srgb = world.resource_mut::<Assets<Image>>().add(image);
    let camera = world
        .spawn((
            formula_camera(),
            Camera {
                order: 1,
                ..default()
            },
            settings().camera_transform(),
            RenderTarget::Image(srgb.clone().into()),
        ))
        .id();
    harness.run_until_ready().expect("both cameras render");
    let unorm = harness.capture().unwrap();
    let encoded = harness.capture_image(&srgb, size).unwrap();
    let mut worst = 0;
    for (a, b) in unorm.pixels().zip(encoded.pixels()) {
        for c in 0..3 {
            worst = worst.max(a[c].abs_diff(b[c]));
        }
    }
    assert!(
        worst <= 2,
        "sRGB target differs from the unorm target by {worst}/255"
    );
    assert!(unorm.pixels().any(|p| p[0] > 40), "the probe is lit");
    harness.world_mut().despawn(camera);
}

/// Every visible face's pixels around its centre against the CPU formula, except within a
/// pixel of `skip_near` (where a light touching the face makes the value change fastest).
/// The formula's inputs are given (what the test set up), not read back from the world.
fn check_box_faces(
    harness: &mut HeadlessApp,
    image: &image::RgbaImage,
    (surface, light, options): (&SurfaceCoefficients, &PhongLight, &LightingOptions),
    light_position: &Vec3,
    skip_near: Option<Vec3>,
) {
    let settings = settings();
    let world = harness.world_mut();
    let world_from_local = world
        .query_filtered::<&GlobalTransform, With<MeshMaterial3d<PhongMaterial>>>()
        .single(world)
        .unwrap()
        .to_matrix();
    let light = light.sample(*light_position);
    let normal_matrix = world_from_local.inverse().transpose();
    let camera = settings.camera_position;
    let mut faces_checked = 0;
    for axis in [
        Vec3::X,
        Vec3::NEG_X,
        Vec3::Y,
        Vec3::NEG_Y,
        Vec3::Z,
        Vec3::NEG_Z,
    ] {
        let centre = world_from_local.transform_point3(axis * 0.5);
        let normal = normal_matrix.transform_vector3(axis).normalize();
        if normal.dot((camera - centre).normalize()) < 0.3 {
            continue;
        }
        faces_checked += 1;
        let (cx, cy) = project(&settings, SIZE, SIZE, centre);
        let skip = skip_near.map(|p| project(&settings, SIZE, SIZE, p));
        for y in cy - 2..=cy + 2 {
            for x in cx - 2..=cx + 2 {
                if skip.is_some_and(|(sx, sy)| x.abs_diff(sx) <= 1 && y.abs_diff(sy) <= 1) {
                    continue;
                }
                let (origin, direction) = pixel_ray(&settings, SIZE, SIZE, x, y);
                let t = (centre - origin).dot(normal) / direction.dot(normal);
                let point = origin + t * direction;
                let view = (camera - point).normalize();
                let expected = to_8bit(shade_with(options, surface, &[light], point, normal, view));
                let got = image.get_pixel(x, y).0;
                for c in 0..3 {
                    assert!(
                        got[c].abs_diff(expected[c]) <= 2,
                        "face {axis} pixel ({x},{y}): rendered {got:?}, formula {expected:?}"
                    );
                }
            }
        }
    }
    assert!(faces_checked >= 2, "the camera sees at least two faces");
}

fn asset_counts(world: &World) -> (usize, usize, usize) {
    (
        world.resource::<Assets<Mesh>>().len(),
        world.resource::<Assets<PhongMaterial>>().len(),
        world.resource::<Assets<ShaderBuffer>>().len(),
    )
}

fn moving_the_light_creates_no_assets_and_reaches_the_shader_in(harness: &mut HeadlessApp) {
    let before = asset_counts(harness.world());
    let moved = Vec3::new(-3.0, -1.0, 3.0);
    for step in 0..30 {
        let world = harness.world_mut();
        let mut light = world
            .query_filtered::<&mut Transform, With<PhongLight>>()
            .single_mut(world)
            .unwrap();
        light.translation = settings()
            .light_position
            .lerp(moved, (step + 1) as f32 / 30.0);
        harness.step();
    }
    assert_eq!(asset_counts(harness.world()), before);
    let image = harness.capture().unwrap();
    let (surface, light, options) = start_inputs();
    check_box_faces(harness, &image, (&surface, &light, &options), &moved, None);
}

/// The light on a face of the box (d → 0 there): no NaN-black or white-hot pixel where the
/// formula says otherwise.
fn a_light_touching_a_face_stays_finite_in(harness: &mut HeadlessApp) {
    let world = harness.world_mut();
    let world_from_local = world
        .query_filtered::<&GlobalTransform, With<MeshMaterial3d<PhongMaterial>>>()
        .single(world)
        .unwrap()
        .to_matrix();
    let on_face = world_from_local.transform_point3(Vec3::new(0.1, 0.1, 0.5));
    world
        .query_filtered::<&mut Transform, With<PhongLight>>()
        .single_mut(world)
        .unwrap()
        .translation = on_face;
    harness.step();
    let image = harness.capture().unwrap();
    let (surface, light, options) = start_inputs();
    let inputs = (&surface, &light, &options);
    check_box_faces(harness, &image, inputs, &on_face, Some(on_face));
}
