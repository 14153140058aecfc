//! Labs 17 + 21: a crane on a floor — a lower body that drives along x, a middle body that
//! turns on it, two arms that swing in opposite directions — lit by one light at the top
//! right, with a camera that moves, turns and orbits.
//!
//! The hierarchy is lab 17's: the lower body carries the middle body, the middle body carries
//! the arms' pivots, and each arm (a non-uniformly scaled unit box) hangs from its pivot at
//! its base.

use super::kit::prelude::*;
use super::kit::report::vec3_json;
use crate::{lighting::LightKind, material::LightMarker};
use bevy::prelude::*;

/// The crane scene's state (`--scene crane`).
pub const SCENE: Scene = Scene::new("crane");
/// Its title in the help overlay.
pub const TITLE: &str = text_id!("crane.title");
/// Its light keys: `m`, `c`, `r`, and `s`, which stops every motion, not just the light's.
pub const LIGHT_KEYS: LightKeys = LightKeys {
    revolve: text_id!("crane.light_revolve"),
    stop: text_id!("crane.stop"),
    on_off: true,
};

/// The floor: a slab whose top is the plane y = 0, `FLOOR_HALF_SIZE` each way from the centre.
pub const FLOOR_HALF_SIZE: f32 = 8.0;
/// The floor slab's thickness, below its top face.
pub const FLOOR_THICKNESS: f32 = 0.2;
/// The floor's surface.
pub const FLOOR: SurfaceCoefficients = SurfaceCoefficients {
    color: Vec3::new(0.55, 0.6, 0.55),
    ka: 0.3,
    kd: 1.0,
    ks: 0.3,
    shininess: 16.0,
};

/// The lower body's size (a box standing on the floor).
pub const LOWER_BODY_SIZE: Vec3 = Vec3::new(2.4, 1.0, 1.6);
/// The lower body's surface.
pub const LOWER_BODY: SurfaceCoefficients = SurfaceCoefficients {
    color: Vec3::new(0.9, 0.3, 0.2),
    ka: 0.3,
    kd: 1.0,
    ks: 0.5,
    shininess: 32.0,
};
/// The middle body's size (a box on the lower body).
pub const MIDDLE_BODY_SIZE: Vec3 = Vec3::new(1.2, 0.8, 1.0);
/// An arm's size (a unit box scaled to this).
pub const ARM_SIZE: Vec3 = Vec3::new(0.18, 1.6, 0.18);
/// The arms' pivots sit on the middle body's top, this far left and right of its centre.
const ARM_OFFSET_X: f32 = 0.3;

/// How fast `b` drives the lower body, units per second.
const LOWER_BODY_SPEED: f32 = 2.0;
/// How fast `n` turns the middle body, degrees per second.
const MIDDLE_DEG_PER_S: f32 = 60.0;
/// How fast `t` swings the arms, degrees per second.
const ARM_DEG_PER_S: f32 = 60.0;
/// The arms swing between −`ARM_LIMIT_DEG` and +`ARM_LIMIT_DEG`.
pub const ARM_LIMIT_DEG: f32 = 90.0;
/// How fast `a` orbits the camera, degrees per second.
pub const CAMERA_ORBIT_DEG_PER_S: f32 = 30.0;
/// How far `z` / `x` move the camera per press.
pub const CAMERA_STEP: f32 = 0.5;
/// How far `y` turns the camera per press, degrees.
const CAMERA_TURN_STEP_DEG: f32 = 5.0;

/// Where the camera starts, looking at the screen centre (0, 1, 0).
pub const CAMERA_START: Vec3 = Vec3::new(0.0, 5.0, 13.0);
/// The screen's centre at the start; its vertical line is the axis the camera and the light
/// orbit.
const SCREEN_CENTRE: Vec3 = Vec3::new(0.0, 1.0, 0.0);
/// Top right of the screen as the start camera sees it.
pub const LIGHT_START: Vec3 = Vec3::new(4.0, 4.5, 4.0);
/// The light's intensity at the start.
pub const LIGHT_INTENSITY: f32 = 7.0;

/// What the crane scene's own keys do (the light keys are [`LIGHT_KEYS`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CraneAction {
    /// `b` / `B`: the lower body drives along x (again: stop).
    MoveLowerBody(Sign),
    /// `n` / `N`: the middle body turns about y (again: stop).
    TurnMiddleBody(Sign),
    /// `t` / `T`: the arms swing about z, opposite ways (again: stop).
    SwingArms(Sign),
    /// `z` / `Z`: the camera moves along z.
    CameraZ(Sign),
    /// `x` / `X`: the camera moves along x.
    CameraX(Sign),
    /// `y` / `Y`: the camera turns about its own y axis.
    CameraTurn(Sign),
    /// `a` / `A`: the camera orbits the centre's y axis (again: stop).
    CameraOrbit(Sign),
    /// `h` / `H`: the headlamp on ↔ off.
    ToggleHeadlamp,
    /// `Backspace`: everything back to the start.
    Reset,
}

use CraneAction as A;
use KeyName::Char;
use Sign::{Minus, Plus};

/// The crane scene's own keys (labs 17 + 21), as `labs.md` §7 gives them; the light keys come
/// before them.
pub const CRANE_KEYS: &[Binding<CraneAction>] = &[
    Binding::once(
        Char('b'),
        A::MoveLowerBody(Plus),
        text_id!("crane.lower_body"),
    ),
    Binding::once(
        Char('B'),
        A::MoveLowerBody(Minus),
        text_id!("crane.lower_body"),
    ),
    Binding::once(
        Char('n'),
        A::TurnMiddleBody(Plus),
        text_id!("crane.middle_body"),
    ),
    Binding::once(
        Char('N'),
        A::TurnMiddleBody(Minus),
        text_id!("crane.middle_body"),
    ),
    Binding::once(Char('t'), A::SwingArms(Plus), text_id!("crane.arms")),
    Binding::once(Char('T'), A::SwingArms(Minus), text_id!("crane.arms")),
    Binding::repeats(Char('z'), A::CameraZ(Plus), text_id!("crane.camera_z")),
    Binding::repeats(Char('Z'), A::CameraZ(Minus), text_id!("crane.camera_z")),
    Binding::repeats(Char('x'), A::CameraX(Plus), text_id!("crane.camera_x")),
    Binding::repeats(Char('X'), A::CameraX(Minus), text_id!("crane.camera_x")),
    Binding::repeats(
        Char('y'),
        A::CameraTurn(Plus),
        text_id!("crane.camera_turn"),
    ),
    Binding::repeats(
        Char('Y'),
        A::CameraTurn(Minus),
        text_id!("crane.camera_turn"),
    ),
    Binding::once(
        Char('a'),
        A::CameraOrbit(Plus),
        text_id!("crane.camera_orbit"),
    ),
    Binding::once(
        Char('A'),
        A::CameraOrbit(Minus),
        text_id!("crane.camera_orbit"),
    ),
    Binding::once(Char('h'), A::ToggleHeadlamp, text_id!("crane.headlamp")),
    Binding::once(Char('H'), A::ToggleHeadlamp, text_id!("crane.headlamp")),
    Binding::once(KeyName::Backspace, A::Reset, text_id!("crane.reset")),
];

/// The motions the keys start; each is `Some(direction)` while it runs.
#[derive(Resource, Debug, Clone, Default, PartialEq)]
struct CraneMotion {
    /// `b` / `B`: the lower body drives along x.
    pub lower_body: Option<Sign>,
    /// `n` / `N`: the middle body turns.
    pub middle_body: Option<Sign>,
    /// `t` / `T`: the key that set the arms swinging, while they swing.
    pub arms: Option<Sign>,
    /// Which way the left arm's angle is changing (the right arm's goes the other way); it
    /// turns back at ±[`ARM_LIMIT_DEG`] while the swing goes on.
    pub arm_direction: Sign,
}

/// The left arm's angle about z, degrees; the right arm's is its negative.
#[derive(Resource, Debug, Clone, Copy, Default, PartialEq)]
pub struct ArmAngle(pub f32);

/// The lower body, which `b` drives along x.
#[derive(Component)]
pub struct LowerBody;

/// The middle body, which `n` turns.
#[derive(Component)]
struct MiddleBody;

/// The headlamp (`labs.md` §9): a spotlight on the middle body's front (+z) face, a child of
/// the middle body so it turns with it, off at the start; `h` / `H` switch it.
#[derive(Component)]
pub struct Headlamp;

/// Where the headlamp sits in the middle body's frame: on its front face.
const HEADLAMP_POSITION: Vec3 = Vec3::new(0.0, 0.0, MIDDLE_BODY_SIZE.z / 2.0 + 0.05);
/// How far below the middle body's front it points, degrees.
const HEADLAMP_DOWN_DEG: f32 = 20.0;
/// Its inner and outer cone, degrees.
pub const HEADLAMP_CONE_DEG: (f32, f32) = (15.0, 25.0);
/// Its intensity.
pub const HEADLAMP_INTENSITY: f32 = 4.0;

/// The headlamp as it starts: a white spot along the front, 20° down, off. It gives no ambient
/// light (`Ia` = 0): the scene's ambient term is the main light's, and the crane looks the same
/// with the headlamp off as without one.
pub fn headlamp() -> PhongLight {
    let down = HEADLAMP_DOWN_DEG.to_radians();
    PhongLight {
        intensity: HEADLAMP_INTENSITY,
        on: false,
        ambient: Some(Vec3::ZERO),
        kind: LightKind::Spot {
            direction: Vec3::new(0.0, -down.sin(), down.cos()),
            inner_deg: HEADLAMP_CONE_DEG.0,
            outer_deg: HEADLAMP_CONE_DEG.1,
        },
        ..PhongLight::default()
    }
}

/// A solid part of the crane (the lower and middle bodies and the two arms), for gameplay: a
/// box of `size` in the entity's own units, centred on its origin, so that its world extent is
/// its [`GlobalTransform`] applied to that box.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct CranePart {
    /// The box's size before the entity's scale.
    pub size: Vec3,
}

/// An arm's pivot at its base: `side` is +1 for the left arm, −1 for the right.
#[derive(Component)]
struct ArmPivot {
    /// +1 for the left arm, −1 for the right.
    pub side: f32,
}

/// The scene's camera; `a` / `A` turn its [`CameraOrbit`].
#[derive(Component)]
struct CraneCamera;

/// The floor the crane drives on.
const CRANE_FLOOR: Floor = Floor {
    half_size: FLOOR_HALF_SIZE,
    thickness: FLOOR_THICKNESS,
    top: 0.0,
};

/// The camera's start transform.
pub fn camera_start() -> Transform {
    Transform::from_translation(CAMERA_START).looking_at(SCREEN_CENTRE, Vec3::Y)
}

/// The light at the top right, still, revolving about the screen centre's y axis when `r`
/// starts it.
pub fn light_start() -> LightStart {
    LightStart {
        light: PhongLight::default().with_intensity(LIGHT_INTENSITY),
        rig: LightRig::about_y(RevolutionCentre::Point(SCREEN_CENTRE)),
        position: LIGHT_START,
    }
}

/// Registers the scene: its keys, its systems and its part of `--state`.
pub fn plugin(app: &mut App) {
    add_lit_scene(app, SCENE, TITLE, LIGHT_KEYS, CRANE_KEYS, report);
    app.add_systems(OnEnter(SCENE), spawn_crane).add_systems(
        Update,
        (
            (stop_on_s, apply_actions).in_set(AppSet::Control),
            move_crane.in_set(AppSet::Simulation),
            status.in_set(AppSet::Presentation).after(light_status),
        )
            .run_if(in_state(SCENE)),
    );
}

/// `s` stops every motion: the light's (the shared light keys do that), the crane's and the
/// camera's.
fn stop_on_s(
    mut triggered: MessageReader<Triggered<LightAction>>,
    mut motion: ResMut<CraneMotion>,
    mut orbits: Query<&mut CameraOrbit>,
) {
    for Triggered(action) in triggered.read() {
        if *action == LightAction::StopRevolution {
            *motion = CraneMotion::default();
            for mut orbit in &mut orbits {
                orbit.turning = None;
            }
        }
    }
}

fn spawn_crane(
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<PhongMaterial>>,
    mut commands: Commands,
) {
    commands.insert_resource(CraneMotion::default());
    commands.insert_resource(ArmAngle::default());
    let scope = DespawnOnExit(SCENE);
    let unit_box = meshes.add(Cuboid::new(1.0, 1.0, 1.0));

    commands.spawn((
        CraneCamera,
        scene_camera("crane camera", camera_start()),
        Start(camera_start()),
        CameraOrbit::about(SCREEN_CENTRE, CAMERA_ORBIT_DEG_PER_S),
        scope.clone(),
    ));
    let floor = CRANE_FLOOR.spawn(FLOOR, &mut meshes, &mut materials);
    commands.spawn((floor, scope.clone()));
    let lower = commands
        .spawn((
            Name::new("lower body"),
            LowerBody,
            CranePart {
                size: LOWER_BODY_SIZE,
            },
            Mesh3d(meshes.add(Cuboid::from_size(LOWER_BODY_SIZE))),
            MeshMaterial3d(materials.add(PhongMaterial::from(LOWER_BODY))),
            Start::at(Transform::from_xyz(0.0, LOWER_BODY_SIZE.y / 2.0, 0.0)),
            scope.clone(),
        ))
        .id();
    let middle = commands
        .spawn((
            Name::new("middle body"),
            MiddleBody,
            CranePart {
                size: MIDDLE_BODY_SIZE,
            },
            Mesh3d(meshes.add(Cuboid::from_size(MIDDLE_BODY_SIZE))),
            MeshMaterial3d(materials.add(PhongMaterial::with_color(Vec3::new(0.95, 0.8, 0.2)))),
            Start::at(Transform::from_xyz(
                0.0,
                (LOWER_BODY_SIZE.y + MIDDLE_BODY_SIZE.y) / 2.0,
                0.0,
            )),
            ChildOf(lower),
        ))
        .id();
    commands.spawn((
        Name::new("headlamp"),
        Headlamp,
        headlamp(),
        LightMarker { radius: 0.08 },
        Transform::from_translation(HEADLAMP_POSITION),
        ChildOf(middle),
    ));
    let arm_material = materials.add(PhongMaterial::with_color(Vec3::new(0.3, 0.5, 0.95)));
    for (name, side) in [("left arm", 1.0), ("right arm", -1.0)] {
        let pivot = commands
            .spawn((
                Name::new(format!("{name} pivot")),
                ArmPivot { side },
                Transform::from_xyz(-side * ARM_OFFSET_X, MIDDLE_BODY_SIZE.y / 2.0, 0.0),
                Visibility::default(),
                ChildOf(middle),
            ))
            .id();
        // A unit box scaled into a thin arm, its base at the pivot.
        commands.spawn((
            Name::new(name),
            CranePart { size: Vec3::ONE },
            Mesh3d(unit_box.clone()),
            MeshMaterial3d(arm_material.clone()),
            Transform::from_xyz(0.0, ARM_SIZE.y / 2.0, 0.0).with_scale(ARM_SIZE),
            ChildOf(pivot),
        ));
    }
    commands.spawn((light_start().spawn(), scope));
}

fn apply_actions(
    mut triggered: MessageReader<Triggered<CraneAction>>,
    mut motion: ResMut<CraneMotion>,
    mut arm_angle: ResMut<ArmAngle>,
    mut resets: MessageWriter<ResetScene>,
    mut headlamps: Query<&mut PhongLight, With<Headlamp>>,
    mut camera: Query<(&mut Transform, &mut CameraOrbit), With<CraneCamera>>,
) {
    for Triggered(action) in triggered.read() {
        match *action {
            A::MoveLowerBody(sign) => Sign::toggle(&mut motion.lower_body, sign),
            A::TurnMiddleBody(sign) => Sign::toggle(&mut motion.middle_body, sign),
            A::SwingArms(sign) => {
                // The same key again stops the swing, whichever way it is going by now; the
                // other key swings them its own way.
                Sign::toggle(&mut motion.arms, sign);
                motion.arm_direction = sign;
            }
            A::CameraOrbit(sign) => {
                for (_, mut orbit) in &mut camera {
                    orbit.toggle(sign);
                }
            }
            A::CameraZ(sign) => {
                for (mut transform, _) in &mut camera {
                    transform.translation.z += sign.value() * CAMERA_STEP;
                }
            }
            A::CameraX(sign) => {
                for (mut transform, _) in &mut camera {
                    transform.translation.x += sign.value() * CAMERA_STEP;
                }
            }
            A::CameraTurn(sign) => {
                for (mut transform, _) in &mut camera {
                    transform.rotate_y(sign.value() * CAMERA_TURN_STEP_DEG.to_radians());
                }
            }
            A::ToggleHeadlamp => {
                for mut lamp in &mut headlamps {
                    lamp.on = !lamp.on;
                }
            }
            A::Reset => {
                // The camera, the bodies and the light go back with the kit's reset.
                resets.write(ResetScene);
                *motion = CraneMotion::default();
                *arm_angle = ArmAngle::default();
                for mut lamp in &mut headlamps {
                    *lamp = headlamp();
                }
            }
        }
    }
}

/// How far the lower body's centre may go along x and stay on the floor.
pub fn lower_body_limit() -> f32 {
    FLOOR_HALF_SIZE - LOWER_BODY_SIZE.x / 2.0
}

/// The arm's pivots, kept apart from the two bodies they ride on.
type NeitherBody = (Without<LowerBody>, Without<MiddleBody>);

fn move_crane(
    time: Res<Time>,
    mut motion: ResMut<CraneMotion>,
    mut arm_angle: ResMut<ArmAngle>,
    mut lower: Query<&mut Transform, (With<LowerBody>, Without<MiddleBody>)>,
    mut middle: Query<&mut Transform, (With<MiddleBody>, Without<LowerBody>)>,
    mut pivots: Query<(&ArmPivot, &mut Transform), NeitherBody>,
) {
    let dt = time.delta_secs();
    if let Some(sign) = motion.lower_body {
        let limit = lower_body_limit();
        for mut transform in &mut lower {
            let x = transform.translation.x + sign.value() * LOWER_BODY_SPEED * dt;
            transform.translation.x = x.clamp(-limit, limit);
            // At the floor's edge the drive stops: the crane never leaves the floor.
            if x.abs() >= limit {
                motion.lower_body = None;
            }
        }
    }
    if let Some(sign) = motion.middle_body {
        for mut transform in &mut middle {
            transform.rotate_local_y(sign.value() * MIDDLE_DEG_PER_S.to_radians() * dt);
        }
    }
    if motion.arms.is_some() {
        // The swing turns back at ±90°, like a pendulum.
        let direction = motion.arm_direction;
        let mut angle = arm_angle.0 + direction.value() * ARM_DEG_PER_S * dt;
        if angle.abs() >= ARM_LIMIT_DEG {
            angle = angle.clamp(-ARM_LIMIT_DEG, ARM_LIMIT_DEG);
            motion.arm_direction = direction.opposite();
        }
        arm_angle.0 = angle;
    }
    for (pivot, mut transform) in &mut pivots {
        // Only a real change counts as one: a still crane changes nothing (and the window
        // draws no new frame).
        let rotation = Quat::from_rotation_z((pivot.side * arm_angle.0).to_radians());
        if transform.rotation != rotation {
            transform.rotation = rotation;
        }
    }
}

fn status(
    motion: Res<CraneMotion>,
    arm_angle: Res<ArmAngle>,
    orbits: Query<&CameraOrbit>,
    headlamps: Query<&PhongLight, With<Headlamp>>,
    texts: Res<Texts>,
    mut lines: ResMut<StatusLines>,
) {
    let label = |id| texts.get(id);
    let motion_of = |motion| motion_text(&texts, motion);
    lines.push(
        label(text_id!("status.lower_body")),
        motion_of(motion.lower_body),
    );
    lines.push(
        label(text_id!("status.middle_body")),
        motion_of(motion.middle_body),
    );
    lines.push(
        label(text_id!("status.arms")),
        format!(
            "{} ({:+.0}° / {:+.0}°)",
            motion_of(motion.arms),
            arm_angle.0,
            -arm_angle.0
        ),
    );
    for orbit in &orbits {
        lines.push(
            label(text_id!("status.camera_orbit")),
            motion_of(orbit.turning),
        );
    }
    for lamp in &headlamps {
        let on = if lamp.on {
            text_id!("value.on")
        } else {
            text_id!("value.off")
        };
        lines.push(label(text_id!("status.headlamp")), label(on).to_string());
    }
}

/// The scene's part of `--state`: `crane` { `lower_body`, `middle_yaw_deg`,
/// `arm_angles_deg`: [left, right], `moving` } and `headlamp` { `on`, `position`, `direction` }
/// in world space.
fn report(world: &mut World) -> serde_json::Map<String, Value> {
    let motion = world.resource::<CraneMotion>().clone();
    let arm_angle = world.resource::<ArmAngle>().0;
    let lower_body = world
        .query_filtered::<&GlobalTransform, With<LowerBody>>()
        .iter(world)
        .next()
        .map(|t| t.translation())
        .unwrap_or_default();
    let middle_yaw = world
        .query_filtered::<&Transform, With<MiddleBody>>()
        .iter(world)
        .next()
        .map(|t| t.rotation.to_euler(EulerRot::YXZ).0.to_degrees())
        .unwrap_or_default();
    let light_revolving = world
        .query::<&LightRig>()
        .iter(world)
        .next()
        .and_then(|rig| rig.revolving);
    let camera_orbit = camera_orbit_json(world);
    let headlamp = world
        .query_filtered::<(&PhongLight, &GlobalTransform), With<Headlamp>>()
        .iter(world)
        .next()
        .map(|(lamp, transform)| {
            let sample = lamp.world_sample(transform);
            json!({
                "on": lamp.on,
                "position": vec3_json(sample.position),
                "direction": sample.kind.direction().map(vec3_json),
            })
        });
    let mut map = serde_json::Map::new();
    map.insert("headlamp".into(), headlamp.unwrap_or(Value::Null));
    map.insert(
        "crane".into(),
        json!({
            "lower_body": vec3_json(lower_body),
            "middle_yaw_deg": middle_yaw,
            "arm_angles_deg": [arm_angle, -arm_angle],
            "moving": {
                "lower_body": motion_json(motion.lower_body),
                "middle_body": motion_json(motion.middle_body),
                "arms": motion_json(motion.arms),
                "camera_orbit": camera_orbit,
                "light": motion_json(light_revolving),
            },
        }),
    );
    map
}

#[cfg(test)]
#[path = "tests/crane.rs"]
mod tests;
