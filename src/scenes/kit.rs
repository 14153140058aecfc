//! The parts every lit scene is built from, shared by the built-in scenes and outside ones: a
//! camera that shows the formula's value and may orbit, a floor, a light with its marker that
//! remembers where it started, and the bodies `--state` lists. A scene file keeps its own
//! lab's logic and takes these from here.

use bevy::prelude::*;
use serde_json::{Value, json};

use super::{
    Scene, SceneAppExt, SceneReport, formula_camera,
    light_controls::{LightKeys, LightRig, Sign, light_keys},
    report::{motion_json, vec3_json},
};
use crate::{
    AppSet,
    input::keymap::Binding,
    lighting::SurfaceCoefficients,
    material::{LightMarker, PhongLight, PhongMaterial},
};

/// What a scene file uses, in one `use`: the scene API, the kit, the light keys, keymaps, the
/// formula's types, texts and the `--state` JSON.
pub mod prelude {
    pub use super::{
        Backdrop, CameraOrbit, Floor, LightStart, ReportedBody, add_lit_scene, bodies_json,
        camera_orbit_json, globe, round_sphere, scene_camera,
    };
    pub use crate::{
        AppSet,
        input::{
            keymap::{Binding, Triggered},
            keys::KeyName,
        },
        lighting::SurfaceCoefficients,
        material::{PhongLight, PhongMaterial},
        scenes::{
            Scene, SceneAppExt,
            light_controls::{
                LightAction, LightKeys, LightRig, RevolutionCentre, Sign, light_keys, light_status,
                motion_text,
            },
            report::motion_json,
            status::StatusLines,
        },
        text::Texts,
        text_id,
    };
    pub use serde_json::{Map, Value, json};
}

/// Registers a scene lit by one light: its title, the shared light keys as `light` names them,
/// its own `keys` after them, and its part of `--state`.
pub fn add_lit_scene<'a, A: Copy + Send + Sync + 'static>(
    app: &'a mut App,
    scene: Scene,
    title: &'static str,
    light: LightKeys,
    keys: &[Binding<A>],
    report: SceneReport,
) -> &'a mut App {
    app.add_scene(scene, title)
        .add_scene_keys(scene, &light_keys(light))
        .add_scene_keys(scene, keys)
        .add_scene_report(scene, report)
}

pub(super) fn plugin(app: &mut App) {
    app.add_systems(Update, orbit_cameras.in_set(AppSet::Simulation))
        .add_systems(Update, fit_backdrops.in_set(AppSet::Presentation));
}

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
fn fit_backdrops(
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

/// A perspective [`formula_camera`] named `name` at `transform`; add the scene's own marker
/// and, for `a` / `A`, a [`CameraOrbit`].
pub fn scene_camera(name: &'static str, transform: Transform) -> impl Bundle {
    (
        Name::new(name),
        formula_camera(),
        Projection::Perspective(PerspectiveProjection::default()),
        transform,
    )
}

/// A camera's continuous orbit about the vertical axis through `centre` (the labs' `a` / `A`):
/// [`CameraOrbit::toggle`] starts and stops it, and the kit turns the camera every frame while
/// `turning` is `Some`.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct CameraOrbit {
    /// The vertical axis goes through this point.
    pub centre: Vec3,
    /// How fast, degrees per second.
    pub deg_per_s: f32,
    /// `Some(direction)` while it orbits.
    pub turning: Option<Sign>,
}

impl CameraOrbit {
    /// A still orbit about the vertical axis through `centre`.
    pub fn about(centre: Vec3, deg_per_s: f32) -> Self {
        Self {
            centre,
            deg_per_s,
            turning: None,
        }
    }

    /// The key for `sign` was pressed: the same key again stops the orbit, the other reverses it.
    pub fn toggle(&mut self, sign: Sign) {
        Sign::toggle(&mut self.turning, sign);
    }
}

fn orbit_cameras(time: Res<Time>, mut cameras: Query<(&CameraOrbit, &mut Transform)>) {
    for (orbit, mut transform) in &mut cameras {
        if let Some(sign) = orbit.turning {
            let angle = sign.value() * orbit.deg_per_s.to_radians() * time.delta_secs();
            transform.rotate_around(orbit.centre, Quat::from_rotation_y(angle));
        }
    }
}

/// The orbit of the scene's camera as `--state` writes it: `"+"`, `"-"` or `null`.
pub fn camera_orbit_json(world: &mut World) -> Value {
    let turning = world
        .query::<&CameraOrbit>()
        .iter(world)
        .next()
        .and_then(|orbit| orbit.turning);
    motion_json(turning)
}

/// A floor: a square slab, `2 × half_size` each way, whose top face is the plane `y = top`.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct Floor {
    /// Half the slab's width and depth.
    pub half_size: f32,
    /// The slab's thickness, below its top face.
    pub thickness: f32,
    /// The height of its top face.
    pub top: f32,
}

impl Floor {
    /// The floor as an entity: named "floor", lit by the formula with `surface`.
    pub fn spawn(
        self,
        surface: SurfaceCoefficients,
        meshes: &mut Assets<Mesh>,
        materials: &mut Assets<PhongMaterial>,
    ) -> impl Bundle {
        let size = Vec3::new(2.0 * self.half_size, self.thickness, 2.0 * self.half_size);
        (
            Name::new("floor"),
            self,
            Mesh3d(meshes.add(Cuboid::from_size(size))),
            MeshMaterial3d(materials.add(PhongMaterial::from(surface))),
            Transform::from_xyz(0.0, self.top - self.thickness / 2.0, 0.0),
        )
    }
}

/// A light's start, which [`LightStart::restore`] returns it to (a scene's `Backspace`).
#[derive(Component, Clone, Debug, PartialEq)]
pub struct LightStart {
    /// The light as it starts.
    pub light: PhongLight,
    /// How it starts revolving (still).
    pub rig: LightRig,
    /// Where it starts.
    pub position: Vec3,
}

impl LightStart {
    /// `light` at `position`, still, with the default rig (`r` revolves it about the vertical
    /// axis through the origin).
    pub fn new(light: PhongLight, position: Vec3) -> Self {
        Self {
            light,
            rig: LightRig::default(),
            position,
        }
    }

    /// The light as an entity, named "light", with its marker, the shared light keys' rig and
    /// this start.
    pub fn spawn(self) -> impl Bundle {
        (
            Name::new("light"),
            self.light.clone(),
            self.rig.clone(),
            LightMarker::default(),
            Transform::from_translation(self.position),
            self,
        )
    }

    /// Puts the light, its rig and its place back to this start.
    pub fn restore(&self, light: &mut PhongLight, rig: &mut LightRig, transform: &mut Transform) {
        *light = self.light.clone();
        *rig = self.rig.clone();
        *transform = Transform::from_translation(self.position);
    }
}

/// A UV sphere fine enough that its outline looks round (48 × 24).
pub fn round_sphere(radius: f32) -> Mesh {
    Sphere::new(radius).mesh().uv(48, 24)
}

/// Turns Bevy's UV sphere (its poles on ±z) so that the poles are on ±y: a map's top edge
/// (`v = 0`) at the north pole (+y), upright and not mirrored seen from outside, `u = 0.75`
/// facing +z.
pub const POLES_ON_Y: Quat = Quat::from_xyzw(
    -std::f32::consts::FRAC_1_SQRT_2,
    0.0,
    0.0,
    std::f32::consts::FRAC_1_SQRT_2,
);

/// A [`round_sphere`] to wrap an equirectangular map round: its poles on ±y ([`POLES_ON_Y`]).
pub fn globe(radius: f32) -> Mesh {
    round_sphere(radius).rotated_by(POLES_ON_Y)
}

/// A body `--state` lists as `{ name, position }` under `bodies` (see [`bodies_json`]).
#[derive(Component, Clone, Copy, Debug, Default)]
pub struct ReportedBody;

/// The [`ReportedBody`]s as a JSON array of `{ name, position }` (world positions), in the
/// order of `key` applied to their names.
pub fn bodies_json<K: Ord>(world: &mut World, key: impl Fn(&str) -> K) -> Value {
    let mut bodies: Vec<(String, Vec3)> = world
        .query_filtered::<(&Name, &GlobalTransform), With<ReportedBody>>()
        .iter(world)
        .map(|(name, transform)| (name.to_string(), transform.translation()))
        .collect();
    bodies.sort_by_key(|(name, _)| key(name));
    Value::Array(
        bodies
            .into_iter()
            .map(|(name, position)| json!({ "name": name, "position": vec3_json(position) }))
            .collect(),
    )
}
