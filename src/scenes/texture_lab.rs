//! Labs 23 + 25, the texture lab (`labs.md` §8): a cube with a lettered image on each face
//! (A…F) that `c` turns into a pyramid, turning about x or y, lit by the formula with
//! `C = texel ⊙ colour`; the texture, the lighting and lab 25's background switch on and off,
//! and `f` steps through the filters.

use bevy::prelude::*;

use super::kit::prelude::*;
use crate::texture::TextureFilter;

/// The texture lab's state (`--scene texture`).
pub const SCENE: Scene = Scene::new("texture");
/// Its title in the help overlay.
pub const TITLE: &str = text_id!("texture.title");

/// How fast `x` / `y` turn the shape, degrees per second.
const TURN_DEG_PER_S: f32 = 30.0;
/// The camera's distance from the origin at the start.
const CAMERA_START_DISTANCE: f32 = 6.0;
/// How far `+` / `-` move the camera per press.
pub const CAMERA_STEP: f32 = 0.5;
/// The camera's distance stays within this.
const CAMERA_DISTANCE_RANGE: (f32, f32) = (2.5, 30.0);
/// Where the light is.
const LIGHT_POSITION: Vec3 = Vec3::new(3.0, 3.0, 5.0);
/// The light's intensity (1/d).
pub const LIGHT_INTENSITY: f32 = 7.0;
/// The shapes' surface: white, so that `C` is the texel.
const SURFACE: SurfaceCoefficients = SurfaceCoefficients {
    color: Vec3::ONE,
    ka: 0.3,
    kd: 1.0,
    ks: 0.5,
    shininess: 32.0,
};

/// The face images A…F, pictures of the [`ImageStore`].
const FACES: [&str; 6] = ["face-a", "face-b", "face-c", "face-d", "face-e", "face-f"];

/// The two shapes `c` switches between.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Shape {
    /// Side 2 at the origin, a face image on each face.
    #[default]
    Cube,
    /// A 2 × 2 base at y = −1, apex (0, 1, 0).
    Pyramid,
}

/// An axis the shape turns about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TurnAxis {
    /// The x axis.
    X,
    /// The y axis.
    Y,
}

/// What the texture lab's keys do.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TextureLabAction {
    /// `c` / `C`: cube ↔ pyramid.
    ToggleShape,
    /// `x` / `X`, `y` / `Y`: turn about an axis (again: stop).
    Turn(TurnAxis, Sign),
    /// `s` / `S`: stop turning.
    Stop,
    /// `t` / `T`: the texture on ↔ off.
    ToggleTexture,
    /// `l` / `L`: the lighting on ↔ off.
    ToggleLighting,
    /// `f` / `F`: the next / previous filter.
    Filter(Sign),
    /// `b` / `B`: the background on ↔ off.
    ToggleBackground,
    /// `+` / `-`: the camera nearer / farther.
    Camera(Sign),
    /// `Backspace`: everything back to the start.
    Reset,
}

use KeyName::Char;
use Sign::{Minus, Plus};
use TextureLabAction as A;

/// The texture lab's keys, as `labs.md` §8 gives them.
pub const TEXTURE_LAB_KEYS: &[Binding<TextureLabAction>] = &[
    Binding::once(Char('c'), A::ToggleShape, text_id!("texture.shape")),
    Binding::once(Char('C'), A::ToggleShape, text_id!("texture.shape")),
    Binding::once(
        Char('x'),
        A::Turn(TurnAxis::X, Plus),
        text_id!("texture.turn_x"),
    ),
    Binding::once(
        Char('X'),
        A::Turn(TurnAxis::X, Minus),
        text_id!("texture.turn_x"),
    ),
    Binding::once(
        Char('y'),
        A::Turn(TurnAxis::Y, Plus),
        text_id!("texture.turn_y"),
    ),
    Binding::once(
        Char('Y'),
        A::Turn(TurnAxis::Y, Minus),
        text_id!("texture.turn_y"),
    ),
    Binding::once(Char('s'), A::Stop, text_id!("texture.stop")),
    Binding::once(Char('S'), A::Stop, text_id!("texture.stop")),
    Binding::once(Char('t'), A::ToggleTexture, text_id!("texture.texture")),
    Binding::once(Char('T'), A::ToggleTexture, text_id!("texture.texture")),
    Binding::once(Char('l'), A::ToggleLighting, text_id!("texture.lighting")),
    Binding::once(Char('L'), A::ToggleLighting, text_id!("texture.lighting")),
    Binding::once(Char('f'), A::Filter(Plus), text_id!("texture.filter")),
    Binding::once(Char('F'), A::Filter(Minus), text_id!("texture.filter")),
    Binding::once(
        Char('b'),
        A::ToggleBackground,
        text_id!("texture.background"),
    ),
    Binding::once(
        Char('B'),
        A::ToggleBackground,
        text_id!("texture.background"),
    ),
    Binding::repeats(Char('+'), A::Camera(Plus), text_id!("texture.camera")),
    Binding::repeats(Char('-'), A::Camera(Minus), text_id!("texture.camera")),
    Binding::once(KeyName::Backspace, A::Reset, text_id!("texture.reset")),
];

/// What the keys change.
#[derive(Resource, Clone, Debug, PartialEq)]
struct TextureLab {
    /// The shape shown.
    pub shape: Shape,
    /// The axis and direction it turns, while it turns.
    pub turning: Option<(TurnAxis, Sign)>,
    /// The turns so far about x and y, degrees: the shape's rotation is `Rx(x) · Ry(y)`.
    pub rotation_deg: Vec2,
    /// The texture on: `C = texel ⊙ colour` (off: the colour alone).
    pub texture: bool,
    /// The lighting on (off: pixel = C).
    pub lighting: bool,
    /// How the faces' images are read.
    pub filter: TextureFilter,
    /// Lab 25's background shown.
    pub background: bool,
    /// The camera's distance from the origin.
    pub camera_distance: f32,
}

impl Default for TextureLab {
    /// The start: the cube turning + about y, texture and lighting on, `linear`, no background.
    fn default() -> Self {
        Self {
            shape: Shape::Cube,
            turning: Some((TurnAxis::Y, Plus)),
            rotation_deg: Vec2::ZERO,
            texture: true,
            lighting: true,
            filter: TextureFilter::Linear,
            background: false,
            camera_distance: CAMERA_START_DISTANCE,
        }
    }
}

/// The turning shape's root; its faces are its children.
#[derive(Component)]
struct ShapeRoot;

/// One face of a shape: which shape, and which image (0 = A … 5 = F).
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct Face {
    /// The shape it belongs to.
    pub shape: Shape,
    /// Its image: 0 = A … 5 = F.
    pub image: usize,
}

/// The scene's camera.
#[derive(Component)]
struct TextureLabCamera;

/// Registers the scene: its keys, its systems and its part of `--state`.
pub fn plugin(app: &mut App) {
    app.add_scene(SCENE, TITLE)
        .add_scene_keys(SCENE, TEXTURE_LAB_KEYS)
        .add_scene_report(SCENE, report);
    app.add_systems(OnEnter(SCENE), spawn_texture_lab)
        .add_systems(
            Update,
            (
                apply_actions.in_set(AppSet::Control),
                turn.in_set(AppSet::Simulation),
                (show_state, status.after(light_status)).in_set(AppSet::Presentation),
            )
                .run_if(in_state(SCENE)),
        );
}

/// The camera on +z at `distance`, looking at the origin.
fn camera_at(distance: f32) -> Transform {
    Transform::from_xyz(0.0, 0.0, distance).looking_at(Vec3::ZERO, Vec3::Y)
}

fn spawn_texture_lab(
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<PhongMaterial>>,
    mut images: ResMut<Assets<Image>>,
    mut store: ResMut<ImageStore>,
    mut commands: Commands,
) {
    let state = TextureLab::default();
    commands.insert_resource(state.clone());
    let scope = DespawnOnExit(SCENE);
    let camera = commands
        .spawn((
            TextureLabCamera,
            scene_camera("texture camera", camera_at(state.camera_distance)),
            scope.clone(),
        ))
        .id();
    commands.queue(move |world: &mut World| spawn_background(world, camera));
    let root = commands
        .spawn((
            Name::new("shape"),
            ShapeRoot,
            Transform::IDENTITY,
            Visibility::default(),
            scope.clone(),
        ))
        .id();
    for (shape, faces) in [
        (Shape::Cube, cube_faces()),
        (Shape::Pyramid, pyramid_faces()),
    ] {
        for (image, mesh) in faces {
            let texture = store.image(FACES[image], state.filter, &mut images);
            let material = PhongMaterial::from(SURFACE).with_texture(texture);
            let name = match shape {
                Shape::Cube => "cube face",
                Shape::Pyramid => "pyramid face",
            };
            commands.spawn((
                Name::new(format!("{name} {}", (b'A' + image as u8) as char)),
                Face { shape, image },
                Mesh3d(meshes.add(mesh)),
                MeshMaterial3d(materials.add(material)),
                visibility(shape == state.shape),
                ChildOf(root),
            ));
        }
    }
    let light = PhongLight::default().with_intensity(LIGHT_INTENSITY);
    commands.spawn((LightStart::new(light, LIGHT_POSITION).spawn(), scope));
}

/// Lab 25's background, a [`Backdrop`] of the camera, hidden at the start.
fn spawn_background(world: &mut World, camera: Entity) {
    let image = world.resource_scope(|world, mut store: Mut<ImageStore>| {
        let mut images = world.resource_mut::<Assets<Image>>();
        store.image("background", TextureFilter::Linear, &mut images)
    });
    let backdrop = world.resource_scope(|world, mut meshes: Mut<Assets<Mesh>>| {
        let mut materials = world.resource_mut::<Assets<PhongMaterial>>();
        Backdrop::spawn(image, &mut meshes, &mut materials)
    });
    world.spawn((backdrop, Visibility::Hidden, ChildOf(camera)));
}

fn visibility(shown: bool) -> Visibility {
    if shown {
        Visibility::Inherited
    } else {
        Visibility::Hidden
    }
}

/// A quad seen from outside: corners top-left, top-right, bottom-right, bottom-left as the
/// viewer sees them, the image whole and upright on it.
fn quad(corners: [Vec3; 4]) -> Mesh {
    let [top_left, top_right, _, bottom_left] = corners;
    let normal = (top_right - top_left)
        .cross(bottom_left - top_left)
        .normalize()
        * -1.0;
    face_mesh(
        corners.to_vec(),
        vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
        normal,
        vec![0, 3, 2, 0, 2, 1],
    )
}

/// A pyramid's side seen from outside: its base corners left and right, its apex on top; the
/// image's top edge at the apex.
fn triangle(bottom_left: Vec3, bottom_right: Vec3, apex: Vec3) -> Mesh {
    let normal = (bottom_right - bottom_left)
        .cross(apex - bottom_left)
        .normalize();
    face_mesh(
        vec![bottom_left, bottom_right, apex],
        vec![[0.0, 1.0], [1.0, 1.0], [0.5, 0.0]],
        normal,
        vec![0, 1, 2],
    )
}

fn face_mesh(positions: Vec<Vec3>, uvs: Vec<[f32; 2]>, normal: Vec3, indices: Vec<u32>) -> Mesh {
    use bevy::{
        asset::RenderAssetUsages, mesh::Indices, render::render_resource::PrimitiveTopology,
    };
    let normals = vec![normal; positions.len()];
    Mesh::new(
        PrimitiveTopology::TriangleList,
        RenderAssetUsages::default(),
    )
    .with_inserted_attribute(Mesh::ATTRIBUTE_POSITION, positions)
    .with_inserted_attribute(Mesh::ATTRIBUTE_NORMAL, normals)
    .with_inserted_attribute(Mesh::ATTRIBUTE_UV_0, uvs)
    .with_inserted_indices(Indices::U32(indices))
}

/// The cube's faces and their images: +z A, +x B, −z C, −x D, +y E (its image's top edge
/// towards −z), −y F (seen from below, its top edge towards +z).
fn cube_faces() -> Vec<(usize, Mesh)> {
    let v = |x: f32, y: f32, z: f32| Vec3::new(x, y, z);
    vec![
        (
            0,
            quad([
                v(-1., 1., 1.),
                v(1., 1., 1.),
                v(1., -1., 1.),
                v(-1., -1., 1.),
            ]),
        ),
        (
            1,
            quad([
                v(1., 1., 1.),
                v(1., 1., -1.),
                v(1., -1., -1.),
                v(1., -1., 1.),
            ]),
        ),
        (
            2,
            quad([
                v(1., 1., -1.),
                v(-1., 1., -1.),
                v(-1., -1., -1.),
                v(1., -1., -1.),
            ]),
        ),
        (
            3,
            quad([
                v(-1., 1., -1.),
                v(-1., 1., 1.),
                v(-1., -1., 1.),
                v(-1., -1., -1.),
            ]),
        ),
        (
            4,
            quad([
                v(-1., 1., -1.),
                v(1., 1., -1.),
                v(1., 1., 1.),
                v(-1., 1., 1.),
            ]),
        ),
        (
            5,
            quad([
                v(-1., -1., 1.),
                v(1., -1., 1.),
                v(1., -1., -1.),
                v(-1., -1., -1.),
            ]),
        ),
    ]
}

/// The pyramid's faces: sides +z A, +x B, −z C, −x D, the base F (as the cube's bottom).
fn pyramid_faces() -> Vec<(usize, Mesh)> {
    let v = |x: f32, y: f32, z: f32| Vec3::new(x, y, z);
    let apex = Vec3::Y;
    vec![
        (0, triangle(v(-1., -1., 1.), v(1., -1., 1.), apex)),
        (1, triangle(v(1., -1., 1.), v(1., -1., -1.), apex)),
        (2, triangle(v(1., -1., -1.), v(-1., -1., -1.), apex)),
        (3, triangle(v(-1., -1., -1.), v(-1., -1., 1.), apex)),
        (
            5,
            quad([
                v(-1., -1., 1.),
                v(1., -1., 1.),
                v(1., -1., -1.),
                v(-1., -1., -1.),
            ]),
        ),
    ]
}

fn apply_actions(
    mut triggered: MessageReader<Triggered<TextureLabAction>>,
    mut state: ResMut<TextureLab>,
) {
    for Triggered(action) in triggered.read() {
        match *action {
            A::ToggleShape => {
                state.shape = match state.shape {
                    Shape::Cube => Shape::Pyramid,
                    Shape::Pyramid => Shape::Cube,
                }
            }
            A::Turn(axis, sign) => {
                state.turning = if state.turning == Some((axis, sign)) {
                    None
                } else {
                    Some((axis, sign))
                }
            }
            A::Stop => state.turning = None,
            A::ToggleTexture => state.texture = !state.texture,
            A::ToggleLighting => state.lighting = !state.lighting,
            A::Filter(sign) => state.filter = state.filter.cycled(sign == Plus),
            A::ToggleBackground => state.background = !state.background,
            A::Camera(sign) => {
                // `+` brings the camera nearer.
                let (low, high) = CAMERA_DISTANCE_RANGE;
                let distance = state.camera_distance - sign.value() * CAMERA_STEP;
                state.camera_distance = distance.clamp(low, high);
            }
            A::Reset => *state = TextureLab::default(),
        }
    }
}

fn turn(time: Res<Time>, mut state: ResMut<TextureLab>) {
    if let Some((axis, sign)) = state.turning {
        let step = sign.value() * TURN_DEG_PER_S * time.delta_secs();
        match axis {
            TurnAxis::X => state.rotation_deg.x += step,
            TurnAxis::Y => state.rotation_deg.y += step,
        }
    }
}

/// Carries the state to the entities: the shape's rotation and faces, the camera's distance
/// and the background every time it changes; the faces' materials only when `t`, `l` or `f`
/// changed what they show, so the control panel's edits of them stay until then.
fn show_state(
    state: Res<TextureLab>,
    (mut store, mut images, mut materials): (
        ResMut<ImageStore>,
        ResMut<Assets<Image>>,
        ResMut<Assets<PhongMaterial>>,
    ),
    mut shown_looks: Local<Option<(bool, bool, TextureFilter)>>,
    mut root: Query<&mut Transform, With<ShapeRoot>>,
    mut faces: Query<(&Face, &mut Visibility, &MeshMaterial3d<PhongMaterial>)>,
    mut camera: Query<&mut Transform, (With<TextureLabCamera>, Without<ShapeRoot>)>,
    mut background: Query<&mut Visibility, (With<Backdrop>, Without<Face>)>,
) {
    if !state.is_changed() {
        return;
    }
    let r = state.rotation_deg;
    let rotation =
        Quat::from_rotation_x(r.x.to_radians()) * Quat::from_rotation_y(r.y.to_radians());
    for mut transform in &mut root {
        transform.rotation = rotation;
    }
    let looks = (state.texture, state.lighting, state.filter);
    // A scene entered again starts from its own looks.
    let looks_changed = state.is_added() || *shown_looks != Some(looks);
    *shown_looks = Some(looks);
    for (face, mut shown, handle) in &mut faces {
        shown.set_if_neq(visibility(face.shape == state.shape));
        if looks_changed && let Some(mut material) = materials.get_mut(handle) {
            material.texture = state
                .texture
                .then(|| store.image(FACES[face.image], state.filter, &mut images));
            material.unlit = !state.lighting;
        }
    }
    for mut transform in &mut camera {
        transform.set_if_neq(camera_at(state.camera_distance));
    }
    for mut shown in &mut background {
        shown.set_if_neq(visibility(state.background));
    }
}

fn on_off(texts: &Texts, on: bool) -> String {
    texts
        .get(if on {
            text_id!("value.on")
        } else {
            text_id!("value.off")
        })
        .to_string()
}

fn status(state: Res<TextureLab>, texts: Res<Texts>, mut lines: ResMut<StatusLines>) {
    let shape = match state.shape {
        Shape::Cube => text_id!("value.cube"),
        Shape::Pyramid => text_id!("value.pyramid"),
    };
    lines.push(texts.get(text_id!("status.shape")), texts.get(shape));
    let turning = match state.turning {
        Some((axis, sign)) => texts.fill(
            text_id!("value.turning"),
            &[&axis_name(axis), &sign.display_symbol()],
        ),
        None => texts.get(text_id!("value.still")).into(),
    };
    lines.push(texts.get(text_id!("status.turning")), turning);
    lines.push(
        texts.get(text_id!("status.texture")),
        on_off(&texts, state.texture),
    );
    lines.push(
        texts.get(text_id!("status.lighting")),
        on_off(&texts, state.lighting),
    );
    lines.push(
        texts.get(text_id!("status.filter")),
        texts.get(state.filter.label()),
    );
    lines.push(
        texts.get(text_id!("status.background")),
        on_off(&texts, state.background),
    );
    lines.push(
        texts.get(text_id!("status.camera_distance")),
        format!("{:.1}", state.camera_distance),
    );
}

fn axis_name(axis: TurnAxis) -> &'static str {
    match axis {
        TurnAxis::X => "x",
        TurnAxis::Y => "y",
    }
}

/// The scene's part of `--state`: `texture_lab` { `shape`, `turning`, `rotation_deg`,
/// `texture`, `lighting`, `background`, `filter`, `camera_distance` }.
fn report(world: &mut World) -> Map<String, Value> {
    let state = world.resource::<TextureLab>().clone();
    let mut map = Map::new();
    map.insert(
        "texture_lab".into(),
        json!({
            "shape": match state.shape {
                Shape::Cube => "cube",
                Shape::Pyramid => "pyramid",
            },
            "turning": state.turning.map(|(axis, sign)| json!({
                "axis": axis_name(axis),
                "sign": sign.symbol(),
            })),
            "rotation_deg": { "x": state.rotation_deg.x, "y": state.rotation_deg.y },
            "texture": state.texture,
            "lighting": state.lighting,
            "background": state.background,
            "filter": state.filter,
            "camera_distance": state.camera_distance,
        }),
    );
    map
}

#[cfg(test)]
#[path = "tests/texture_lab.rs"]
mod tests;
