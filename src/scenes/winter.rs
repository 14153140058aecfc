//! Lab 24, the winter scene (`labs.md` §9): a snowman on snowy ground under a directional
//! light, six translucent ice cubes round it blended over what is behind them, 200 flakes
//! falling, and a winter picture behind everything. `f` switches the filter of every texture.

use super::kit::prelude::*;
use crate::{
    lighting::LightKind,
    texture::{Texture, TextureFilter},
};
use bevy::{mesh::VertexAttributeValues, prelude::*};

/// The winter scene's state (`--scene winter`).
pub const SCENE: Scene = Scene::new("winter");
/// Its title in the help overlay.
pub const TITLE: &str = text_id!("winter.title");

/// The pictures of the [`ImageStore`] the scene wears: snow that tiles both ways (the ground
/// and the snowman), ice whose alpha lies between 0.3 and 0.8, and the winter picture behind
/// everything.
const PICTURES: [&str; 3] = ["snow", "ice", "background"];

/// The ground: `2 × GROUND_HALF_SIZE` each way at y = 0.
pub const GROUND_HALF_SIZE: f32 = 10.0;
/// How many times the snow texture repeats along each side of the ground.
const GROUND_REPEATS: f32 = 10.0;
/// The snowman's three spheres: (radius, centre height).
const SNOWMAN: [(f32, f32); 3] = [(1.0, 1.0), (0.7, 2.5), (0.45, 3.55)];
/// The ice cubes' side.
const CUBE_SIDE: f32 = 0.8;
/// The circle the cubes stand on (about the y axis, at y = `CUBE_SIDE / 2`).
const CUBE_CIRCLE_RADIUS: f32 = 3.5;
/// How many ice cubes, 360° / `CUBE_COUNT` apart from +x.
const CUBE_COUNT: usize = 6;
/// `Ka` of every material.
const KA: f32 = 0.2;

/// The snow: 200 flakes from seed 24, 0.05 … 0.08 in radius, falling at 0.5 … 2 units a second
/// and drifting along x at up to 0.2 either way round the ground's edge, from the ground up to
/// y = 8, where they re-enter.
pub const SNOWFALL: Snowfall = Snowfall {
    count: 200,
    seed: 24,
    half_width: GROUND_HALF_SIZE,
    bottom: 0.0,
    top: 8.0,
    radius: (0.05, 0.08),
    speed: (0.5, 2.0),
    drift: 0.2,
    falling: true,
};

/// The light's start: lab 24's direction.
const LIGHT_DIRECTION: Vec3 = Vec3::new(-12.0, -8.0, -0.1);
/// `d` / `D` turn the light's direction by this about the y axis.
const LIGHT_TURN_DEG: f32 = 15.0;

/// The camera's start and the point it looks at.
pub const CAMERA_START: Vec3 = Vec3::new(0.0, 3.0, 12.0);
/// What the camera looks at.
const CAMERA_TARGET: Vec3 = Vec3::new(0.0, 1.5, 0.0);
/// `z` / `x` move the camera down / up by this.
pub const CAMERA_STEP: f32 = 0.1;
/// The camera's height stays within this.
pub const CAMERA_HEIGHT_RANGE: (f32, f32) = (0.5, 10.0);
/// `y` / `Y` turn the camera about the y axis by this.
const CAMERA_TURN_DEG: f32 = 10.0;

/// What the winter scene's keys do.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WinterAction {
    /// `z` / `x`: the camera down / up.
    CameraHeight(Sign),
    /// `y` / `Y`: the camera turns about the y axis.
    CameraTurn(Sign),
    /// `s` / `S`: the snow falls ↔ stops.
    ToggleSnow,
    /// `d` / `D`: the light's direction turns about the y axis.
    LightTurn(Sign),
    /// `f` / `F`: every texture's filter, next / previous.
    Filter(Sign),
    /// `Backspace`: everything back to the start.
    Reset,
}

use KeyName::Char;
use Sign::{Minus, Plus};
use WinterAction as A;

/// The winter scene's keys (`labs.md` §9), after `c`/`C` and `m`/`M`.
pub const WINTER_KEYS: &[Binding<WinterAction>] = &[
    Binding::repeats(
        Char('z'),
        A::CameraHeight(Minus),
        text_id!("winter.camera_height"),
    ),
    Binding::repeats(
        Char('x'),
        A::CameraHeight(Plus),
        text_id!("winter.camera_height"),
    ),
    Binding::once(
        Char('y'),
        A::CameraTurn(Plus),
        text_id!("winter.camera_turn"),
    ),
    Binding::once(
        Char('Y'),
        A::CameraTurn(Minus),
        text_id!("winter.camera_turn"),
    ),
    Binding::once(Char('s'), A::ToggleSnow, text_id!("snow.toggle_snow")),
    Binding::once(Char('S'), A::ToggleSnow, text_id!("snow.toggle_snow")),
    Binding::once(Char('d'), A::LightTurn(Plus), text_id!("winter.light_turn")),
    Binding::once(
        Char('D'),
        A::LightTurn(Minus),
        text_id!("winter.light_turn"),
    ),
    Binding::once(Char('f'), A::Filter(Plus), text_id!("texture.filter")),
    Binding::once(Char('F'), A::Filter(Minus), text_id!("texture.filter")),
    Binding::once(KeyName::Backspace, A::Reset, text_id!("texture.reset")),
];

/// The winter scene's light keys: `c`/`C` (colour) and `m`/`M` (on ↔ off) of the shared ones;
/// its light does not revolve, and its `s` and `d` are its own.
pub const WINTER_LIGHT_KEYS: &[Binding<LightAction>] = &[
    Binding::repeats(
        Char('c'),
        LightAction::CycleColor(Plus),
        text_id!("light.colour"),
    ),
    Binding::repeats(
        Char('C'),
        LightAction::CycleColor(Minus),
        text_id!("light.colour"),
    ),
    Binding::once(Char('m'), LightAction::ToggleOn, text_id!("light.on_off")),
    Binding::once(Char('M'), LightAction::ToggleOn, text_id!("light.on_off")),
];

/// What the keys change besides the light and the snow.
#[derive(Resource, Clone, Debug, PartialEq)]
pub struct WinterState {
    /// Every texture's filter.
    pub filter: TextureFilter,
    /// The camera's height.
    pub camera_height: f32,
    /// How far the camera has turned about the y axis, degrees.
    pub camera_turn_deg: f32,
}

impl Default for WinterState {
    fn default() -> Self {
        Self {
            filter: TextureFilter::Linear,
            camera_height: CAMERA_START.y,
            camera_turn_deg: 0.0,
        }
    }
}

/// An ice cube.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
struct IceCube;

/// The scene's camera.
#[derive(Component)]
struct WinterCamera;

/// The images `f` swaps, by filter: those of the textured materials (by id: the scene's
/// entities hold the materials, and leaving the scene frees them), and the backdrop's.
#[derive(Resource, Default)]
struct TexturedMaterials {
    materials: Vec<(AssetId<PhongMaterial>, [Handle<Image>; 3])>,
    backdrop: [Handle<Image>; 3],
}

/// Where cube `index` stands: on its circle, `index × 60°` from +x.
fn cube_position(index: usize) -> Vec3 {
    let angle = (index as f32 * 360.0 / CUBE_COUNT as f32).to_radians();
    Vec3::new(
        CUBE_CIRCLE_RADIUS * angle.cos(),
        CUBE_SIDE / 2.0,
        -CUBE_CIRCLE_RADIUS * angle.sin(),
    )
}

/// The camera for a height and a turn about the y axis, looking at (0, 1.5, 0).
pub fn camera_transform(height: f32, turn_deg: f32) -> Transform {
    let turn = Quat::from_rotation_y(turn_deg.to_radians());
    let position = turn * Vec3::new(CAMERA_START.x, height, CAMERA_START.z);
    Transform::from_translation(position).looking_at(CAMERA_TARGET, Vec3::Y)
}

/// The light at the start: directional along (−12, −8, −0.1), white, intensity 1 (its
/// entity stands where the light comes from, which the formula does not use).
pub fn light_start() -> LightStart {
    let light = PhongLight {
        kind: LightKind::Directional {
            direction: LIGHT_DIRECTION,
        },
        ..PhongLight::default()
    };
    LightStart::new(light, -LIGHT_DIRECTION)
}

/// The light's direction turned by `deg` about the y axis.
pub fn turned(kind: LightKind, deg: f32) -> LightKind {
    kind.rotated(Quat::from_rotation_y(deg.to_radians()))
}

/// A surface of the scene: `color`, Ka 0.2.
fn surface(color: Vec3, ks: f32, shininess: f32) -> PhongMaterial {
    PhongMaterial::from(SurfaceCoefficients {
        color,
        ka: KA,
        kd: 1.0,
        ks,
        shininess,
    })
}

/// Registers the scene: its keys, its systems and its part of `--state`.
pub fn plugin(app: &mut App) {
    app.add_scene(SCENE, TITLE)
        .add_scene_keys(SCENE, WINTER_LIGHT_KEYS)
        .add_scene_keys(SCENE, WINTER_KEYS)
        .add_scene_report(SCENE, report);
    app.add_systems(OnEnter(SCENE), spawn_winter).add_systems(
        Update,
        (
            apply_actions.in_set(AppSet::Control),
            (show_state, status.after(light_status)).in_set(AppSet::Presentation),
        )
            .run_if(in_state(SCENE)),
    );
}

/// The ground: a 20 × 20 square at y = 0 whose UVs run to [`GROUND_REPEATS`], so the snow
/// repeats that often each way.
fn ground_mesh() -> Mesh {
    let size = Vec2::splat(2.0 * GROUND_HALF_SIZE);
    let mut mesh = Plane3d::new(Vec3::Y, size / 2.0).mesh().build();
    if let Some(VertexAttributeValues::Float32x2(uvs)) = mesh.attribute_mut(Mesh::ATTRIBUTE_UV_0) {
        for uv in uvs {
            *uv = uv.map(|c| c * GROUND_REPEATS);
        }
    }
    mesh
}

/// What the scene's spawn functions share: the commands, the meshes and the scene's scope.
struct Spawner<'a, 'w, 's> {
    commands: Commands<'w, 's>,
    meshes: &'a mut Assets<Mesh>,
    scope: DespawnOnExit<Scene>,
}

fn spawn_winter(
    mut commands: Commands,
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<PhongMaterial>>,
    mut images: ResMut<Assets<Image>>,
    mut store: ResMut<ImageStore>,
) {
    let state = WinterState::default();
    commands.insert_resource(state.clone());
    let [snow, ice, background] = PICTURES.map(|name| store.every_filter(name, &mut images));
    let start = state.filter.index();
    let mut textured = TexturedMaterials::default();
    let mut add = |material: PhongMaterial, set: Option<&[Handle<Image>; 3]>| {
        let material = match set {
            Some(set) => material.with_texture(set[start].clone()),
            None => material,
        };
        let handle = materials.add(material);
        if let Some(set) = set {
            textured.materials.push((handle.id(), set.clone()));
        }
        handle
    };
    let parts = WinterParts {
        ground: add(surface(Vec3::ONE, 0.2, 16.0), Some(&snow)),
        snowman: add(surface(Vec3::ONE, 0.3, 32.0), Some(&snow)),
        black: add(surface(Vec3::splat(0.05), 0.8, 64.0), None),
        orange: add(surface(Vec3::new(1.0, 0.5, 0.1), 0.5, 32.0), None),
        ice: add(surface(Vec3::ONE, 0.8, 64.0).with_alpha(1.0), Some(&ice)),
        flake: add(surface(Vec3::ONE, 0.0, 1.0), None),
    };
    let backdrop = Backdrop::spawn(background[start].clone(), &mut meshes, &mut materials);
    textured.backdrop = background;
    commands.insert_resource(textured);
    let mut spawner = Spawner {
        commands,
        meshes: &mut meshes,
        scope: DespawnOnExit(SCENE),
    };
    let camera = spawn_parts(&mut spawner, &parts, &state);
    spawner.commands.spawn((backdrop, ChildOf(camera)));
}

/// The scene's materials, one per look.
struct WinterParts {
    ground: Handle<PhongMaterial>,
    snowman: Handle<PhongMaterial>,
    black: Handle<PhongMaterial>,
    orange: Handle<PhongMaterial>,
    ice: Handle<PhongMaterial>,
    flake: Handle<PhongMaterial>,
}

/// Everything but the backdrop, the camera where `state` puts it; returns the camera.
fn spawn_parts(spawner: &mut Spawner, parts: &WinterParts, state: &WinterState) -> Entity {
    let scope = spawner.scope.clone();
    let commands = &mut spawner.commands;
    let camera = commands
        .spawn((
            WinterCamera,
            scene_camera(
                "winter camera",
                camera_transform(state.camera_height, state.camera_turn_deg),
            ),
            scope.clone(),
        ))
        .id();
    commands.spawn((
        Name::new("ground"),
        ReportedBody,
        Mesh3d(spawner.meshes.add(ground_mesh())),
        MeshMaterial3d(parts.ground.clone()),
        Transform::IDENTITY,
        scope.clone(),
    ));
    let cube = spawner.meshes.add(Cuboid::from_length(CUBE_SIDE));
    for index in 0..CUBE_COUNT {
        commands.spawn((
            Name::new(format!("ice cube {}", index + 1)),
            IceCube,
            Mesh3d(cube.clone()),
            MeshMaterial3d(parts.ice.clone()),
            Transform::from_translation(cube_position(index)),
            scope.clone(),
        ));
    }
    let flake = spawner.meshes.add(Sphere::new(1.0).mesh().uv(8, 4));
    SNOWFALL.spawn(commands, flake, parts.flake.clone(), scope.clone());
    commands.spawn((light_start().spawn(), scope));
    spawn_snowman(spawner, parts);
    camera
}

/// Three snow spheres, two black eyes and three black buttons, and an orange cone nose
/// pointing +z.
fn spawn_snowman(spawner: &mut Spawner, parts: &WinterParts) {
    let (commands, meshes, scope) = (&mut spawner.commands, &mut *spawner.meshes, &spawner.scope);
    let names = ["snowman base", "snowman middle", "snowman head"];
    for ((radius, height), name) in SNOWMAN.into_iter().zip(names) {
        commands.spawn((
            Name::new(name),
            ReportedBody,
            Mesh3d(meshes.add(globe(radius))),
            MeshMaterial3d(parts.snowman.clone()),
            Transform::from_xyz(0.0, height, 0.0),
            scope.clone(),
        ));
    }
    let dot = meshes.add(Sphere::new(1.0).mesh().uv(12, 6));
    // On a sphere's surface, `up` degrees above its equator and `side` degrees round from +z.
    let on = |(radius, height): (f32, f32), up: f32, side: f32| {
        let (up, side) = (up.to_radians(), side.to_radians());
        Vec3::new(up.cos() * side.sin(), up.sin(), up.cos() * side.cos()) * radius
            + Vec3::Y * height
    };
    let dots = [
        ("eye", on(SNOWMAN[2], 20.0, -25.0), 0.06),
        ("eye", on(SNOWMAN[2], 20.0, 25.0), 0.06),
        ("button", on(SNOWMAN[1], 30.0, 0.0), 0.07),
        ("button", on(SNOWMAN[1], 0.0, 0.0), 0.07),
        ("button", on(SNOWMAN[1], -30.0, 0.0), 0.07),
    ];
    for (name, position, radius) in dots {
        commands.spawn((
            Name::new(name),
            Mesh3d(dot.clone()),
            MeshMaterial3d(parts.black.clone()),
            Transform::from_translation(position).with_scale(Vec3::splat(radius)),
            scope.clone(),
        ));
    }
    let (head_radius, head_height) = SNOWMAN[2];
    let nose_length = 0.35;
    commands.spawn((
        Name::new("nose"),
        Mesh3d(meshes.add(Cone::new(0.08, nose_length).mesh())),
        MeshMaterial3d(parts.orange.clone()),
        // Bevy's cone points up +y; turned to point along +z, its base inside the head.
        Transform::from_xyz(0.0, head_height, head_radius + nose_length / 2.0 - 0.05)
            .with_rotation(Quat::from_rotation_x(std::f32::consts::FRAC_PI_2)),
        scope.clone(),
    ));
}

fn apply_actions(
    mut triggered: MessageReader<Triggered<WinterAction>>,
    mut state: ResMut<WinterState>,
    mut snowfall: ResMut<Snowfall>,
    mut resets: MessageWriter<ResetScene>,
    mut lights: Query<&mut PhongLight, With<LightStart>>,
) {
    for Triggered(action) in triggered.read() {
        match *action {
            A::CameraHeight(sign) => {
                let (low, high) = CAMERA_HEIGHT_RANGE;
                let height = state.camera_height + sign.value() * CAMERA_STEP;
                state.camera_height = height.clamp(low, high);
            }
            A::CameraTurn(sign) => {
                let turn = state.camera_turn_deg + sign.value() * CAMERA_TURN_DEG;
                state.camera_turn_deg = turn.rem_euclid(360.0);
            }
            A::ToggleSnow => snowfall.falling = !snowfall.falling,
            A::LightTurn(sign) => {
                for mut light in &mut lights {
                    light.kind = turned(light.kind, sign.value() * LIGHT_TURN_DEG);
                }
            }
            A::Filter(sign) => state.filter = state.filter.cycled(sign == Plus),
            A::Reset => {
                *state = WinterState::default();
                resets.write(ResetScene);
            }
        }
    }
}

/// Carries the state to the camera and, when the filter changed, to every texture.
fn show_state(
    state: Res<WinterState>,
    textured: Option<Res<TexturedMaterials>>,
    mut shown_filter: Local<Option<TextureFilter>>,
    mut camera: Query<&mut Transform, With<WinterCamera>>,
    backdrops: Query<&MeshMaterial3d<PhongMaterial>, With<Backdrop>>,
    mut materials: ResMut<Assets<PhongMaterial>>,
) {
    if !state.is_changed() {
        return;
    }
    for mut transform in &mut camera {
        let wanted = camera_transform(state.camera_height, state.camera_turn_deg);
        if *transform != wanted {
            *transform = wanted;
        }
    }
    // A new scene entry starts at the start's filter, which its materials already have.
    if state.is_added() {
        *shown_filter = Some(state.filter);
    }
    if *shown_filter == Some(state.filter) {
        return;
    }
    *shown_filter = Some(state.filter);
    let Some(textured) = textured else {
        return;
    };
    let backdrops = backdrops
        .iter()
        .map(|m| (m.id(), textured.backdrop.clone()));
    for (material, images) in textured.materials.iter().cloned().chain(backdrops) {
        if let Some(mut material) = materials.get_mut(material) {
            material.texture = Some(images[state.filter.index()].clone());
        }
    }
}

fn status(
    state: Res<WinterState>,
    snowfall: Res<Snowfall>,
    texts: Res<Texts>,
    lights: Query<&PhongLight>,
    mut lines: ResMut<StatusLines>,
) {
    for light in &lights {
        if let Some(d) = light.kind.direction() {
            lines.push(
                texts.get(text_id!("status.light_direction")),
                format!("({:.2}, {:.2}, {:.2})", d.x, d.y, d.z),
            );
        }
    }
    snowfall.push_status(&texts, &mut lines);
    lines.push(
        texts.get(text_id!("status.filter")),
        texts.get(state.filter.label()),
    );
    lines.push(
        texts.get(text_id!("status.camera")),
        texts.fill(
            text_id!("value.camera_height_turn"),
            &[
                &format_args!("{:.1}", state.camera_height),
                &format_args!("{:.0}", state.camera_turn_deg),
            ],
        ),
    );
}

/// The scene's part of `--state`: `bodies` and `winter` { `snow` { `count`, `falling`,
/// `lowest_y`, `highest_y` }, `light` { `kind`, `direction`, `on`, `color` }, `cubes` [{
/// `position`, `alpha` [lowest, highest] }], `filter`, `camera_turn_deg`, `camera_height` }.
fn report(world: &mut World) -> Map<String, Value> {
    let state = world.resource::<WinterState>().clone();
    let bodies = bodies_json(world, |name| name.to_string());
    let snow = snowfall_json(world);
    let light = world
        .query_filtered::<&PhongLight, With<LightStart>>()
        .iter(world)
        .next()
        .map(|light| {
            json!({
                "kind": light.kind.name(),
                "direction": light.kind.direction().map(|d| [d.x, d.y, d.z]),
                "on": light.on,
                "color": [light.color.x, light.color.y, light.color.z],
            })
        });
    let cubes: Vec<Value> = cube_alphas(world)
        .into_iter()
        .map(|(position, (low, high))| {
            json!({ "position": [position.x, position.y, position.z], "alpha": [low, high] })
        })
        .collect();
    let mut map = Map::new();
    map.insert("bodies".into(), bodies);
    map.insert(
        "winter".into(),
        json!({
            "snow": snow,
            "light": light,
            "cubes": cubes,
            "filter": state.filter,
            "camera_turn_deg": state.camera_turn_deg,
            "camera_height": state.camera_height,
        }),
    );
    map
}

/// Each ice cube's position and the range of its pixels' alpha: its texels' alpha times its
/// colour's, over the texture's top level.
fn cube_alphas(world: &mut World) -> Vec<(Vec3, (f32, f32))> {
    let cubes: Vec<(Vec3, Handle<PhongMaterial>)> = world
        .query_filtered::<(&Transform, &MeshMaterial3d<PhongMaterial>), With<IceCube>>()
        .iter(world)
        .map(|(transform, material)| (transform.translation, material.0.clone()))
        .collect();
    let materials = world.resource::<Assets<PhongMaterial>>();
    let images = world.resource::<Assets<Image>>();
    cubes
        .into_iter()
        .filter_map(|(position, handle)| {
            let material = materials.get(&handle)?;
            let image = images.get(material.texture.as_ref()?)?;
            let (texture, _) = Texture::from_image(image)?;
            let alphas = texture.levels()[0]
                .texels
                .iter()
                .map(|t| t[3] as f32 / 255.0);
            let (low, high) = alphas.fold((1.0f32, 0.0f32), |(l, h), a| (l.min(a), h.max(a)));
            let scale = material.color.w;
            Some((position, (low * scale, high * scale)))
        })
        .collect()
}

#[cfg(test)]
#[path = "tests/winter.rs"]
mod tests;
