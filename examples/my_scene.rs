//! The smallest scene of one's own: a Phong-lit cube, a light, and one key (`g`) that starts
//! and stops the cube spinning. `main_with` gives it phong-lab's whole command line: `Tab`
//! cycles to it, `--scene my_scene` opens it, `F1` lists its key, the lighting lab (`F2`, `F3`,
//! a click) works on it, and `render`, `keys` and `bench` know it.
//!
//!     cargo run --release --example my_scene -- --scene my_scene
//!     cargo run --release --example my_scene -- render --scene my_scene --width 320 \
//!         --height 240 --out my_scene.png --keys "g wait=30" --state s.json

use bevy::prelude::*;
use phong_lab::prelude::*;

const MY_SCENE: Scene = Scene::new("my_scene");

#[derive(Clone, Copy)]
struct Spin;

const MY_KEYS: &[Binding<Spin>] = &[Binding::once(KeyName::Char('g'), Spin, "spin / stop")];

/// What the scene's words are in Korean (`--lang ko`); its English text is its own id.
const KOREAN: &[(&str, &str)] = &[
    (
        "My scene: a cube that spins",
        "나의 장면: 회전하는 정육면체",
    ),
    ("spin / stop", "회전 / 멈춤"),
];

#[derive(Component)]
struct Cube {
    spinning: bool,
}

fn main() -> std::process::ExitCode {
    main_with(my_scene)
}

fn my_scene(app: &mut App) {
    app.add_scene(MY_SCENE, "My scene: a cube that spins")
        .add_scene_keys(MY_SCENE, MY_KEYS)
        .add_scene_report(MY_SCENE, report)
        .add_texts(Lang::Ko, KOREAN)
        .add_systems(OnEnter(MY_SCENE), spawn)
        .add_systems(
            Update,
            spin.in_set(AppSet::Simulation).run_if(in_state(MY_SCENE)),
        );
}

fn spawn(
    mut commands: Commands,
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<PhongMaterial>>,
) {
    let scope = DespawnOnExit(MY_SCENE);
    let camera = Transform::from_xyz(0.0, 2.0, 6.0).looking_at(Vec3::ZERO, Vec3::Y);
    commands.spawn((scene_camera("my camera", camera), scope.clone()));
    commands.spawn((
        Name::new("cube"),
        Cube { spinning: false },
        Mesh3d(meshes.add(Cuboid::new(1.5, 1.5, 1.5))),
        MeshMaterial3d(materials.add(PhongMaterial::with_color(Vec3::new(0.3, 0.6, 1.0)))),
        scope.clone(),
    ));
    let light = PhongLight::default().with_intensity(4.0);
    commands.spawn((
        LightStart::new(light, Vec3::new(1.5, 2.0, 3.0)).spawn(),
        scope,
    ));
}

fn spin(
    time: Res<Time>,
    mut keys: MessageReader<Triggered<Spin>>,
    mut cubes: Query<(&mut Cube, &mut Transform)>,
) {
    let pressed = keys.read().count() % 2 == 1;
    for (mut cube, mut transform) in &mut cubes {
        cube.spinning ^= pressed;
        if cube.spinning {
            transform.rotate_y(time.delta_secs());
        }
    }
}

/// The scene's part of `render --state`: `cube` { `spinning`, `yaw_deg` }.
fn report(world: &mut World) -> Map<String, Value> {
    let (cube, transform) = world.query::<(&Cube, &Transform)>().single(world).unwrap();
    let yaw = transform.rotation.to_euler(EulerRot::YXZ).0.to_degrees();
    let cube = json!({ "spinning": cube.spinning, "yaw_deg": yaw });
    Map::from_iter([("cube".to_string(), cube)])
}
