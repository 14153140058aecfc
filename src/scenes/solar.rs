//! Labs 15 + 20: the sun, three planets on circular orbits (the xz plane and that plane tilted
//! ±45° about z), a moon about each planet, every orbit drawn, lit by one light in front.
//!
//! The hierarchy is lab 15's lesson: a moon is a child of its planet's pivot, a planet of its
//! orbit's pivot, the orbits of one group that `z` turns, and all of it of one root that the
//! arrows, `+`/`-` and `y` move; moving or turning a parent carries its children.

use std::f32::consts::{FRAC_PI_2, FRAC_PI_4, TAU};

use super::kit::prelude::*;
use crate::{material::SceneObject, texture::TextureFilter};
use bevy::{camera::ScalingMode, prelude::*, transform::TransformSystems};

/// The solar scene's state (`--scene solar`).
pub const SCENE: Scene = Scene::new("solar");
/// Its title in the help overlay.
pub const TITLE: &str = text_id!("solar.title");
/// Its light keys: `c`, `r`, `s` (its `m` is lab 15's wireframe).
pub const LIGHT_KEYS: LightKeys = LightKeys {
    revolve: text_id!("solar.light_revolve"),
    stop: text_id!("light.stop"),
    on_off: false,
};

/// Lab 15's step for one key press (or auto-repeat): degrees for rotations, units for moves.
const ROTATION_STEP_DEG: f32 = 5.0;
/// How far a move key moves everything per press.
const MOVE_STEP: f32 = 0.5;

/// The sun's radius (at the root's origin).
pub const SUN_RADIUS: f32 = 1.2;
/// The planets' orbit radius.
const PLANET_ORBIT_RADIUS: f32 = 5.0;
/// A planet's radius.
const PLANET_RADIUS: f32 = 0.45;
/// A moon's orbit radius about its planet.
const MOON_ORBIT_RADIUS: f32 = 1.1;
/// A moon's radius.
const MOON_RADIUS: f32 = 0.2;
/// Revolutions while animating, degrees per second.
const PLANET_DEG_PER_S: f32 = 30.0;
/// A moon's revolution, degrees per second.
const MOON_DEG_PER_S: f32 = 120.0;

/// Where the camera starts, looking at the sun.
pub const CAMERA_START: Vec3 = Vec3::new(0.0, 4.0, 16.0);
/// In front of the scene, between it and the camera.
pub const LIGHT_START: Vec3 = Vec3::new(2.0, 2.5, 8.0);
/// The light's intensity.
pub const LIGHT_INTENSITY: f32 = 8.0;
/// The orthographic view's height, in world units: the whole system fits.
const ORTHOGRAPHIC_HEIGHT: f32 = 14.0;

/// What the solar scene's own keys do (the light keys are [`LIGHT_KEYS`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolarAction {
    /// `p`: orthographic projection.
    Orthographic,
    /// `P`: perspective projection.
    Perspective,
    /// `m`: solid models.
    Solid,
    /// `M`: wireframe models.
    Wireframe,
    /// `y` / `Y`: everything about the sun's y axis.
    RotateAll(Sign),
    /// `z` / `Z`: planets, moons and orbits about z.
    RotateOrbits(Sign),
    /// `+` / `-`: everything along z.
    MoveZ(Sign),
    /// Up / down arrows: everything along y.
    MoveY(Sign),
    /// Left / right arrows: everything along x.
    MoveX(Sign),
    /// `Space`: the planets and moons revolve / stand still.
    ToggleAnimation,
    /// `t` / `T`: the bodies' textures on / off.
    ToggleTextures,
}

use KeyName::Char;
use Sign::{Minus, Plus};
use SolarAction as A;

/// The solar scene's own keys (labs 15 + 20), as `labs.md` §7 gives them; the light keys
/// come before them.
pub const SOLAR_KEYS: &[Binding<SolarAction>] = &[
    Binding::once(Char('p'), A::Orthographic, text_id!("solar.projection")),
    Binding::once(Char('P'), A::Perspective, text_id!("solar.projection")),
    Binding::once(Char('m'), A::Solid, text_id!("solar.models")),
    Binding::once(Char('M'), A::Wireframe, text_id!("solar.models")),
    Binding::repeats(Char('y'), A::RotateAll(Plus), text_id!("solar.rotate_all")),
    Binding::repeats(Char('Y'), A::RotateAll(Minus), text_id!("solar.rotate_all")),
    Binding::repeats(
        Char('z'),
        A::RotateOrbits(Plus),
        text_id!("solar.rotate_orbits"),
    ),
    Binding::repeats(
        Char('Z'),
        A::RotateOrbits(Minus),
        text_id!("solar.rotate_orbits"),
    ),
    Binding::repeats(Char('+'), A::MoveZ(Plus), text_id!("solar.move_z")),
    Binding::repeats(Char('-'), A::MoveZ(Minus), text_id!("solar.move_z")),
    Binding::repeats(KeyName::Up, A::MoveY(Plus), text_id!("solar.move_y")),
    Binding::repeats(KeyName::Down, A::MoveY(Minus), text_id!("solar.move_y")),
    Binding::repeats(KeyName::Left, A::MoveX(Minus), text_id!("solar.move_x")),
    Binding::repeats(KeyName::Right, A::MoveX(Plus), text_id!("solar.move_x")),
    Binding::once(
        KeyName::Space,
        A::ToggleAnimation,
        text_id!("solar.animation"),
    ),
    Binding::once(Char('t'), A::ToggleTextures, text_id!("solar.textures")),
    Binding::once(Char('T'), A::ToggleTextures, text_id!("solar.textures")),
];

/// Each body's map, a picture of the [`ImageStore`] (512 × 256 equirectangular, north at the
/// top): the sun, the earth (Natural Earth's), the second and third planets, the moons.
const MAPS: [&str; 5] = ["sun", "earth", "planet-2", "planet-3", "moon"];

/// A body's two looks: its plain colour, and its map (`t`), which then is its whole `C`.
#[derive(Component, Clone, Debug)]
struct BodyLook {
    /// The colour without a texture (lab 20's look).
    pub plain: Vec3,
    /// The map, read with `mipmap` (the bodies are small on screen).
    pub map: Handle<Image>,
}

/// The state the keys change that is not in a transform. All off at the start: lab 20's
/// bodies stand still, solid, in perspective.
#[derive(Resource, Debug, Clone, PartialEq, Default)]
struct SolarState {
    /// The planets and moons revolve (lab 20 starts with them still).
    pub animating: bool,
    /// `m` / `M`: wireframe models.
    pub wireframe: bool,
    /// `p` / `P`: orthographic projection.
    pub orthographic: bool,
    /// `t` / `T`: the bodies wear their maps (off at the start, as lab 20 looks).
    pub textures: bool,
}

/// The root of everything the keys move: the sun and the orbits.
#[derive(Component)]
struct SolarRoot;

/// Turned about z by `z` / `Z`: all three orbits with their planets and moons.
#[derive(Component)]
struct OrbitGroup;

/// An orbit's plane; its pivot child turns about the plane's y axis.
#[derive(Component)]
struct OrbitPlane {
    /// The orbit's radius.
    pub radius: f32,
}

/// Turns about its local y axis while animating, carrying the body at `radius` on its x axis.
#[derive(Component)]
struct Revolution {
    /// Degrees per second.
    pub deg_per_s: f32,
}

/// The scene's camera.
#[derive(Component)]
struct SolarCamera;

/// Registers the scene: its keys, its systems and its part of `--state`.
pub fn plugin(app: &mut App) {
    add_lit_scene(app, SCENE, TITLE, LIGHT_KEYS, SOLAR_KEYS, report);
    app.add_systems(OnEnter(SCENE), spawn_solar_system)
        .add_systems(
            Update,
            (
                (apply_actions, dress_bodies).in_set(AppSet::Control),
                revolve_bodies.in_set(AppSet::Simulation),
                status.in_set(AppSet::Presentation).after(light_status),
            )
                .chain()
                .run_if(in_state(SCENE)),
        )
        .add_systems(
            PostUpdate,
            draw_orbits
                .after(TransformSystems::Propagate)
                .run_if(in_state(SCENE)),
        );
}

fn spawn_solar_system(
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<PhongMaterial>>,
    mut images: ResMut<Assets<Image>>,
    mut store: ResMut<ImageStore>,
    mut commands: Commands,
) {
    let maps = MAPS.map(|name| store.image(name, TextureFilter::Mipmap, &mut images));
    commands.insert_resource(SolarState::default());
    let scope = DespawnOnExit(SCENE);
    let camera = Transform::from_translation(CAMERA_START).looking_at(Vec3::ZERO, Vec3::Y);
    commands.spawn((
        SolarCamera,
        scene_camera("solar camera", camera),
        scope.clone(),
    ));
    let root = commands
        .spawn((
            Name::new("solar system"),
            SolarRoot,
            Transform::IDENTITY,
            Visibility::default(),
            scope.clone(),
        ))
        .id();
    let sun_color = Vec3::new(1.0, 0.75, 0.2);
    let sun = commands
        .spawn((
            Name::new("sun"),
            ReportedBody,
            BodyLook::new(sun_color, &maps[0]),
            Mesh3d(meshes.add(globe(SUN_RADIUS))),
            MeshMaterial3d(body_material(&mut materials, sun_color, 32.0)),
            ChildOf(root),
        ))
        .id();
    let orbits = commands
        .spawn((
            Name::new("orbits"),
            OrbitGroup,
            Transform::IDENTITY,
            Visibility::default(),
            ChildOf(root),
        ))
        .id();
    spawn_planets(&mut commands, orbits, &mut meshes, &mut materials, &maps);
    let light = LightStart {
        light: PhongLight::default().with_intensity(LIGHT_INTENSITY),
        rig: LightRig::about_y(RevolutionCentre::Entity(sun)),
        position: LIGHT_START,
    };
    commands.spawn((light.spawn(), scope));
}

/// A body's material: its colour and shininess, the scene's specular coefficient.
fn body_material(
    materials: &mut Assets<PhongMaterial>,
    color: Vec3,
    shininess: f32,
) -> Handle<PhongMaterial> {
    materials.add(PhongMaterial::from(SurfaceCoefficients {
        color,
        shininess,
        ks: 0.6,
        ..default()
    }))
}

impl BodyLook {
    fn new(plain: Vec3, map: &Handle<Image>) -> Self {
        Self {
            plain,
            map: map.clone(),
        }
    }
}

/// The three planets on their orbits in the group `orbits`, each with its moon; `maps` are the
/// sun's, the planets' and the moons' maps, in that order.
fn spawn_planets(
    commands: &mut Commands,
    orbits: Entity,
    meshes: &mut Assets<Mesh>,
    materials: &mut Assets<PhongMaterial>,
    maps: &[Handle<Image>; 5],
) {
    let planet_mesh = meshes.add(globe(PLANET_RADIUS));
    let moon_mesh = meshes.add(globe(MOON_RADIUS));
    let moon_color = Vec3::new(0.8, 0.8, 0.85);
    let moon_material = body_material(materials, moon_color, 16.0);
    for (index, (planet_name, moon_name, tilt, color)) in PLANETS.into_iter().enumerate() {
        // A third of a turn apart, so no two planets meet where the planes cross.
        let phase = index as f32 * TAU / 3.0;
        let planet_orbit = Orbit {
            plane: Quat::from_rotation_z(tilt),
            radius: PLANET_ORBIT_RADIUS,
            deg_per_s: PLANET_DEG_PER_S,
            phase,
        };
        let material = body_material(materials, color, 64.0);
        let planet_body = (planet_name, planet_mesh.clone(), material);
        let planet = spawn_orbiting(commands, orbits, planet_orbit, planet_body);
        commands
            .entity(planet)
            .insert(BodyLook::new(color, &maps[1 + index]));
        // A moon's orbit lies in its planet's own plane.
        let moon_orbit = Orbit {
            plane: Quat::IDENTITY,
            radius: MOON_ORBIT_RADIUS,
            deg_per_s: MOON_DEG_PER_S,
            phase: 0.0,
        };
        let moon_body = (moon_name, moon_mesh.clone(), moon_material.clone());
        let moon = spawn_orbiting(commands, planet, moon_orbit, moon_body);
        commands
            .entity(moon)
            .insert(BodyLook::new(moon_color, &maps[4]));
    }
}

/// The planets: name, its moon's name, the tilt of its orbit's plane about z, its colour.
const PLANETS: [(&str, &str, f32, Vec3); 3] = [
    ("planet-1", "moon-1", 0.0, Vec3::new(0.2, 0.5, 1.0)),
    ("planet-2", "moon-2", FRAC_PI_4, Vec3::new(0.3, 0.9, 0.35)),
    ("planet-3", "moon-3", -FRAC_PI_4, Vec3::new(0.95, 0.3, 0.3)),
];

/// A body's circular orbit: the plane's rotation, the radius, the speed while animating and
/// where on the circle it starts.
struct Orbit {
    plane: Quat,
    radius: f32,
    deg_per_s: f32,
    phase: f32,
}

/// A body on its orbit about `parent`: the orbit's plane, the pivot that turns in it, and the
/// body on the pivot's x axis; returns the body.
fn spawn_orbiting(
    commands: &mut Commands,
    parent: Entity,
    orbit: Orbit,
    (name, mesh, material): (&'static str, Handle<Mesh>, Handle<PhongMaterial>),
) -> Entity {
    let plane = commands
        .spawn((
            Name::new(format!("{name} orbit")),
            OrbitPlane {
                radius: orbit.radius,
            },
            Transform::from_rotation(orbit.plane),
            Visibility::default(),
            ChildOf(parent),
        ))
        .id();
    let pivot = commands
        .spawn((
            Revolution {
                deg_per_s: orbit.deg_per_s,
            },
            Transform::from_rotation(Quat::from_rotation_y(orbit.phase)),
            Visibility::default(),
            ChildOf(plane),
        ))
        .id();
    commands
        .spawn((
            Name::new(name),
            ReportedBody,
            Mesh3d(mesh),
            MeshMaterial3d(material),
            Transform::from_xyz(orbit.radius, 0.0, 0.0),
            ChildOf(pivot),
        ))
        .id()
}

/// Each body wears its map (`C` = the map's texel: the material colour goes white) while
/// `textures` is on, its plain colour while it is off.
fn dress_bodies(
    state: Res<SolarState>,
    bodies: Query<(&BodyLook, &MeshMaterial3d<PhongMaterial>)>,
    mut materials: ResMut<Assets<PhongMaterial>>,
) {
    if !state.is_changed() {
        return;
    }
    for (look, handle) in &bodies {
        let (color, texture) = match state.textures {
            true => (Vec3::ONE, Some(look.map.clone())),
            false => (look.plain, None),
        };
        if let Some(material) = materials.get(handle)
            && (material.texture != texture || material.color.truncate() != color)
            && let Some(mut material) = materials.get_mut(handle)
        {
            material.texture = texture;
            material.color = color.extend(1.0);
        }
    }
}

fn apply_actions(
    mut triggered: MessageReader<Triggered<SolarAction>>,
    mut state: ResMut<SolarState>,
    mut root: Query<&mut Transform, (With<SolarRoot>, Without<OrbitGroup>)>,
    mut orbits: Query<&mut Transform, (With<OrbitGroup>, Without<SolarRoot>)>,
    mut camera: Query<&mut Projection, With<SolarCamera>>,
    bodies: Query<&MeshMaterial3d<PhongMaterial>, SceneObject>,
    mut materials: ResMut<Assets<PhongMaterial>>,
) {
    let step = ROTATION_STEP_DEG.to_radians();
    for Triggered(action) in triggered.read() {
        match *action {
            A::Orthographic | A::Perspective => {
                state.orthographic = *action == A::Orthographic;
                for mut projection in &mut camera {
                    *projection = if state.orthographic {
                        Projection::Orthographic(OrthographicProjection {
                            scaling_mode: ScalingMode::FixedVertical {
                                viewport_height: ORTHOGRAPHIC_HEIGHT,
                            },
                            ..OrthographicProjection::default_3d()
                        })
                    } else {
                        Projection::Perspective(PerspectiveProjection::default())
                    };
                }
            }
            A::Solid | A::Wireframe => {
                let wireframe = *action == A::Wireframe;
                if state.wireframe != wireframe {
                    state.wireframe = wireframe;
                    set_wireframe(&bodies, &mut materials, wireframe);
                }
            }
            A::RotateAll(sign) => {
                for mut transform in &mut root {
                    // About the sun's own y axis: the sun sits at the root's origin.
                    transform.rotate_local_y(sign.value() * step);
                }
            }
            A::RotateOrbits(sign) => {
                for mut transform in &mut orbits {
                    transform.rotate_local_z(sign.value() * step);
                }
            }
            A::MoveZ(sign) => move_root(&mut root, Vec3::Z * sign.value()),
            A::MoveY(sign) => move_root(&mut root, Vec3::Y * sign.value()),
            A::MoveX(sign) => move_root(&mut root, Vec3::X * sign.value()),
            A::ToggleAnimation => state.animating = !state.animating,
            A::ToggleTextures => state.textures = !state.textures,
        }
    }
}

fn move_root(
    root: &mut Query<&mut Transform, (With<SolarRoot>, Without<OrbitGroup>)>,
    direction: Vec3,
) {
    for mut transform in root.iter_mut() {
        transform.translation += direction * MOVE_STEP;
    }
}

/// Switches every material of the scene's bodies; the pipeline for each mode is compiled once
/// and cached.
fn set_wireframe(
    bodies: &Query<&MeshMaterial3d<PhongMaterial>, SceneObject>,
    materials: &mut Assets<PhongMaterial>,
    wireframe: bool,
) {
    let mut seen = Vec::new();
    for handle in bodies {
        if seen.contains(&handle.id()) {
            continue;
        }
        seen.push(handle.id());
        if let Some(mut material) = materials.get_mut(handle) {
            material.wireframe = wireframe;
        }
    }
}

fn revolve_bodies(
    time: Res<Time>,
    state: Res<SolarState>,
    mut pivots: Query<(&Revolution, &mut Transform)>,
) {
    if !state.animating {
        return;
    }
    for (revolution, mut transform) in &mut pivots {
        transform.rotate_local_y(revolution.deg_per_s.to_radians() * time.delta_secs());
    }
}

/// Every orbit as a circle in its plane (the plane's xz), following the hierarchy.
fn draw_orbits(planes: Query<(&OrbitPlane, &GlobalTransform)>, mut gizmos: Gizmos) {
    for (plane, transform) in &planes {
        let (_, rotation, translation) = transform.to_scale_rotation_translation();
        // A gizmo circle lies in its isometry's xy plane; the orbit lies in the plane's xz.
        let isometry = Isometry3d::new(translation, rotation * Quat::from_rotation_x(FRAC_PI_2));
        gizmos
            .circle(isometry, plane.radius, Color::srgb(0.45, 0.45, 0.5))
            .resolution(96);
    }
}

fn status(state: Res<SolarState>, texts: Res<Texts>, mut lines: ResMut<StatusLines>) {
    let either = |yes: bool, then: &'static str, otherwise: &'static str| {
        texts.get(if yes { then } else { otherwise })
    };
    lines.push(
        texts.get(text_id!("status.planets_and_moons")),
        either(
            state.animating,
            text_id!("value.revolving"),
            text_id!("value.still"),
        ),
    );
    lines.push(
        texts.get(text_id!("status.projection")),
        either(
            state.orthographic,
            text_id!("value.orthographic"),
            text_id!("value.perspective"),
        ),
    );
    lines.push(
        texts.get(text_id!("status.models")),
        either(
            state.wireframe,
            text_id!("value.wireframe"),
            text_id!("value.solid"),
        ),
    );
    lines.push(
        texts.get(text_id!("status.texture")),
        either(state.textures, text_id!("value.on"), text_id!("value.off")),
    );
}

/// The scene's part of `--state`: `wireframe`, `animating`, `textures` and every body's world
/// position.
fn report(world: &mut World) -> serde_json::Map<String, Value> {
    let state = world.resource::<SolarState>().clone();
    let bodies = bodies_json(world, str::to_string);
    let mut map = serde_json::Map::new();
    map.insert("wireframe".into(), json!(state.wireframe));
    map.insert("animating".into(), json!(state.animating));
    map.insert("textures".into(), json!(state.textures));
    map.insert("bodies".into(), bodies);
    map
}

#[cfg(test)]
#[path = "tests/solar.rs"]
mod tests;
