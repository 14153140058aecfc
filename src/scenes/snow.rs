//! Lab 22, the snow scene (`labs.md` §6): a centre sphere with three smaller spheres revolving
//! about it, a floor, 100 snowflakes falling and re-entering at the top, and a light that
//! circles the scene about the z axis, over and under it like a sun through a day.
//!
//! It is registered through the same public API a scene of one's own uses
//! ([`SceneAppExt`]), with the shared light keys and a keymap of its own.

use super::kit::prelude::*;
use bevy::prelude::*;

/// The snow scene's state (`--scene snow`).
pub const SCENE: Scene = Scene::new("snow");
/// Its title in the help overlay.
pub const TITLE: &str = text_id!("snow.title");
/// Its light keys: `c`, `r`, `s` and `m`.
pub const LIGHT_KEYS: LightKeys = LightKeys {
    revolve: text_id!("snow.light_revolve"),
    stop: text_id!("light.stop"),
    on_off: true,
};

/// The centre sphere's radius (at the origin).
pub const CENTRE_RADIUS: f32 = 1.0;

/// One of the spheres that revolve about the centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbiterSpec {
    /// Its name in `--state`.
    pub name: &'static str,
    /// Its radius.
    pub radius: f32,
    /// The radius of its circle about the y axis, in the plane y = 0.
    pub orbit_radius: f32,
    /// Degrees per second, + by the right-hand rule.
    pub deg_per_s: f32,
    /// Where on its circle it starts, degrees from +x.
    pub start_deg: f32,
    /// Its colour.
    pub color: Vec3,
}

/// The three spheres: red, green and blue, a third of a turn apart at the start.
pub const ORBITERS: [OrbiterSpec; 3] = [
    OrbiterSpec {
        name: "red",
        radius: 0.5,
        orbit_radius: 2.5,
        deg_per_s: 50.0,
        start_deg: 0.0,
        color: Vec3::new(1.0, 0.15, 0.1),
    },
    OrbiterSpec {
        name: "green",
        radius: 0.35,
        orbit_radius: 3.5,
        deg_per_s: 40.0,
        start_deg: 120.0,
        color: Vec3::new(0.15, 0.9, 0.2),
    },
    OrbiterSpec {
        name: "blue",
        radius: 0.25,
        orbit_radius: 4.5,
        deg_per_s: 30.0,
        start_deg: 240.0,
        color: Vec3::new(0.2, 0.35, 1.0),
    },
];

/// The floor's top face is the plane y = `FLOOR_Y`, `FLOOR_HALF_SIZE` each way.
pub const FLOOR_Y: f32 = -2.0;
/// Half the floor's width (it is 12 × 12).
pub const FLOOR_HALF_SIZE: f32 = 6.0;
/// The floor slab's thickness, below its top face.
pub const FLOOR_THICKNESS: f32 = 0.2;
/// The floor's surface: light grey.
pub const FLOOR: SurfaceCoefficients = SurfaceCoefficients {
    color: Vec3::new(0.8, 0.8, 0.8),
    ka: 0.3,
    kd: 1.0,
    ks: 0.2,
    shininess: 16.0,
};

/// The snow: 100 flakes from seed 22, 0.06 … 0.1 in radius, falling at 0.5 … 3 units a second
/// straight down, placed with x and z in ±5, between the floor and y = 5, where they re-enter.
pub const SNOWFALL: Snowfall = Snowfall {
    count: 100,
    seed: 22,
    half_width: 5.0,
    bottom: FLOOR_Y,
    top: 5.0,
    radius: (0.06, 0.1),
    speed: (0.5, 3.0),
    drift: 0.0,
    falling: true,
};
/// The flakes' shared mesh: a unit UV sphere of this many sectors and stacks.
pub const FLAKE_MESH: (u32, u32) = (16, 8);
/// Every flake's surface: 0.9 grey.
pub const FLAKE: SurfaceCoefficients = SurfaceCoefficients {
    color: Vec3::new(0.9, 0.9, 0.9),
    ka: 0.3,
    kd: 1.0,
    ks: 0.3,
    shininess: 16.0,
};

/// The light's circle about the z axis through the origin: its radius at the start...
const LIGHT_ORBIT_RADIUS: f32 = 7.0;
/// ...kept within this range by `n` / `f`...
pub const LIGHT_ORBIT_RADIUS_RANGE: (f32, f32) = (2.0, 15.0);
/// ...which change it by this much.
const LIGHT_RADIUS_STEP: f32 = 0.5;
/// Where on its circle the light starts, degrees from +x: the upper left.
const LIGHT_START_DEG: f32 = 150.0;
/// The light's intensity at the start...
pub const LIGHT_INTENSITY: f32 = 7.0;
/// ...kept within this range by `+` / `-`, which change it by 1.
const LIGHT_INTENSITY_RANGE: (f32, f32) = (0.0, 20.0);

/// The camera looks at the origin from here.
pub const CAMERA_START: Vec3 = Vec3::new(0.0, 3.0, 14.0);
/// The camera's orbit about the y axis, degrees per second.
pub const CAMERA_ORBIT_DEG_PER_S: f32 = 30.0;

/// What the snow scene's own keys do (the light keys are [`LIGHT_KEYS`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SnowAction {
    /// `n` / `f`: the light's circle smaller / larger.
    LightRadius(Sign),
    /// `+` / `-`: the light's intensity up / down.
    LightIntensity(Sign),
    /// `Space`: the snow falls / stops.
    ToggleSnow,
    /// `a` / `A`: the camera orbits the y axis (again: stop).
    CameraOrbit(Sign),
    /// `Backspace`: everything back to the start.
    Reset,
}

use KeyName::Char;
use Sign::{Minus, Plus};
use SnowAction as A;

/// The snow scene's own keys (`labs.md` §6); the light keys come before them.
pub const SNOW_KEYS: &[Binding<SnowAction>] = &[
    Binding::repeats(
        Char('n'),
        A::LightRadius(Minus),
        text_id!("snow.light_distance"),
    ),
    Binding::repeats(
        Char('f'),
        A::LightRadius(Plus),
        text_id!("snow.light_distance"),
    ),
    Binding::repeats(
        Char('+'),
        A::LightIntensity(Plus),
        text_id!("snow.intensity"),
    ),
    Binding::repeats(
        Char('-'),
        A::LightIntensity(Minus),
        text_id!("snow.intensity"),
    ),
    Binding::once(KeyName::Space, A::ToggleSnow, text_id!("snow.toggle_snow")),
    Binding::once(
        Char('a'),
        A::CameraOrbit(Plus),
        text_id!("snow.camera_orbit"),
    ),
    Binding::once(
        Char('A'),
        A::CameraOrbit(Minus),
        text_id!("snow.camera_orbit"),
    ),
    Binding::once(KeyName::Backspace, A::Reset, text_id!("snow.reset")),
];

/// The pivot at the origin that carries one orbiting sphere round the y axis.
#[derive(Component, Clone, Copy)]
struct OrbitPivot(pub OrbiterSpec);

/// The scene's camera; `a` / `A` turn its [`CameraOrbit`].
#[derive(Component)]
struct SnowCamera;

/// The floor under the scene.
const SNOW_FLOOR: Floor = Floor {
    half_size: FLOOR_HALF_SIZE,
    thickness: FLOOR_THICKNESS,
    top: FLOOR_Y,
};

/// The light's start: on its circle about z, at `LIGHT_START_DEG`.
fn light_start_position() -> Vec3 {
    let angle = LIGHT_START_DEG.to_radians();
    Vec3::new(angle.cos(), angle.sin(), 0.0) * LIGHT_ORBIT_RADIUS
}

/// The camera's start transform.
pub fn camera_start() -> Transform {
    Transform::from_translation(CAMERA_START).looking_at(Vec3::ZERO, Vec3::Y)
}

/// The light at the upper left, still, on its circle about the z axis.
pub fn light_start() -> LightStart {
    LightStart {
        light: PhongLight::default().with_intensity(LIGHT_INTENSITY),
        rig: LightRig::about(RevolutionCentre::Point(Vec3::ZERO), Vec3::Z),
        position: light_start_position(),
    }
}

fn orbiter_start(spec: &OrbiterSpec) -> Transform {
    Transform::from_rotation(Quat::from_rotation_y(spec.start_deg.to_radians()))
}

/// The light's circle about the z axis: (radius, angle from +x in degrees, 0…360).
pub fn light_orbit(position: Vec3) -> (f32, f32) {
    let radius = position.truncate().length();
    let angle = position.y.atan2(position.x).to_degrees().rem_euclid(360.0);
    (radius, angle)
}

/// Registers the scene: its keys, its systems and its part of `--state`.
pub fn plugin(app: &mut App) {
    add_lit_scene(app, SCENE, TITLE, LIGHT_KEYS, SNOW_KEYS, report);
    app.add_systems(OnEnter(SCENE), spawn_snow_scene)
        .add_systems(
            Update,
            (
                apply_actions.in_set(AppSet::Control),
                revolve_orbiters.in_set(AppSet::Simulation),
                status.in_set(AppSet::Presentation).after(light_status),
            )
                .run_if(in_state(SCENE)),
        );
}

fn spawn_snow_scene(
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<PhongMaterial>>,
    mut commands: Commands,
) {
    let scope = DespawnOnExit(SCENE);
    commands.spawn((
        SnowCamera,
        scene_camera("snow camera", camera_start()),
        Start(camera_start()),
        CameraOrbit::about(Vec3::ZERO, CAMERA_ORBIT_DEG_PER_S),
        scope.clone(),
    ));
    commands.spawn((
        Name::new("centre"),
        ReportedBody,
        Mesh3d(meshes.add(round_sphere(CENTRE_RADIUS))),
        MeshMaterial3d(materials.add(PhongMaterial::from(SurfaceCoefficients {
            color: Vec3::new(0.95, 0.85, 0.6),
            ks: 0.6,
            shininess: 32.0,
            ..default()
        }))),
        Transform::IDENTITY,
        scope.clone(),
    ));
    for spec in ORBITERS {
        let pivot = commands
            .spawn((
                OrbitPivot(spec),
                Start::at(orbiter_start(&spec)),
                Visibility::default(),
                scope.clone(),
            ))
            .id();
        commands.spawn((
            Name::new(spec.name),
            ReportedBody,
            Mesh3d(meshes.add(round_sphere(spec.radius))),
            MeshMaterial3d(materials.add(PhongMaterial::from(SurfaceCoefficients {
                color: spec.color,
                ks: 0.6,
                shininess: 64.0,
                ..default()
            }))),
            Transform::from_xyz(spec.orbit_radius, 0.0, 0.0),
            ChildOf(pivot),
        ));
    }
    let floor = SNOW_FLOOR.spawn(FLOOR, &mut meshes, &mut materials);
    commands.spawn((floor, scope.clone()));
    // One unit-sphere mesh and one material for every flake; each flake's scale is its radius.
    let flake_mesh = meshes.add(Sphere::new(1.0).mesh().uv(FLAKE_MESH.0, FLAKE_MESH.1));
    let flake_material = materials.add(PhongMaterial::from(FLAKE));
    SNOWFALL.spawn(&mut commands, flake_mesh, flake_material, scope.clone());
    commands.spawn((light_start().spawn(), scope));
}

fn apply_actions(
    mut triggered: MessageReader<Triggered<SnowAction>>,
    mut snowfall: ResMut<Snowfall>,
    mut resets: MessageWriter<ResetScene>,
    mut lights: Query<&mut PhongLight, With<LightStart>>,
    mut light_places: Query<&mut Transform, With<LightStart>>,
    mut camera: Query<&mut CameraOrbit, With<SnowCamera>>,
) {
    for Triggered(action) in triggered.read() {
        match *action {
            A::LightRadius(sign) => {
                for mut transform in &mut light_places {
                    let (radius, _) = light_orbit(transform.translation);
                    let (low, high) = LIGHT_ORBIT_RADIUS_RANGE;
                    let wanted = (radius + sign.value() * LIGHT_RADIUS_STEP).clamp(low, high);
                    // Along the line from the z axis: the angle and z stay as they are.
                    let direction = transform.translation.truncate().normalize_or(Vec2::X);
                    let z = transform.translation.z;
                    transform.translation = (direction * wanted).extend(z);
                }
            }
            A::LightIntensity(sign) => {
                for mut light in &mut lights {
                    let (low, high) = LIGHT_INTENSITY_RANGE;
                    light.intensity = (light.intensity + sign.value()).clamp(low, high);
                }
            }
            A::ToggleSnow => snowfall.falling = !snowfall.falling,
            A::CameraOrbit(sign) => {
                for mut orbit in &mut camera {
                    orbit.toggle(sign);
                }
            }
            A::Reset => {
                resets.write(ResetScene);
            }
        }
    }
}

fn revolve_orbiters(time: Res<Time>, mut pivots: Query<(&OrbitPivot, &mut Transform)>) {
    for (pivot, mut transform) in &mut pivots {
        transform.rotate_local_y(pivot.0.deg_per_s.to_radians() * time.delta_secs());
    }
}

fn status(
    snowfall: Res<Snowfall>,
    texts: Res<Texts>,
    lights: Query<(&PhongLight, &Transform)>,
    orbits: Query<&CameraOrbit>,
    mut lines: ResMut<StatusLines>,
) {
    for (light, transform) in &lights {
        let (radius, angle) = light_orbit(transform.translation);
        lines.push(
            texts.get(text_id!("status.light_orbit")),
            texts.fill(
                text_id!("value.light_orbit"),
                &[&format_args!("{radius:.1}"), &format_args!("{angle:.0}")],
            ),
        );
        lines.push(
            texts.get(text_id!("status.light_intensity")),
            format!("{:.0}", light.intensity),
        );
    }
    snowfall.push_status(&texts, &mut lines);
    for orbit in &orbits {
        lines.push(
            texts.get(text_id!("status.camera_orbit")),
            motion_text(&texts, orbit.turning),
        );
    }
}

/// The scene's part of `--state`: `bodies`, `snow` { `count`, `falling`, `lowest_y`,
/// `highest_y` } and `light_orbit` { `radius`, `angle_deg`, `revolving` }.
fn report(world: &mut World) -> serde_json::Map<String, Value> {
    // The centre first, then the spheres from the inside out.
    let bodies = bodies_json(world, |name| {
        std::iter::once("centre")
            .chain(ORBITERS.iter().map(|spec| spec.name))
            .position(|n| n == name)
    });
    let light = world
        .query::<(&LightRig, &Transform)>()
        .iter(world)
        .next()
        .map(|(rig, transform)| (rig.revolving, light_orbit(transform.translation)));
    let mut map = serde_json::Map::new();
    map.insert("bodies".into(), bodies);
    map.insert("snow".into(), snowfall_json(world));
    map.insert(
        "light_orbit".into(),
        match light {
            Some((revolving, (radius, angle))) => json!({
                "radius": radius,
                "angle_deg": angle,
                "revolving": motion_json(revolving),
            }),
            None => Value::Null,
        },
    );
    map
}

#[cfg(test)]
#[path = "tests/snow.rs"]
mod tests;
