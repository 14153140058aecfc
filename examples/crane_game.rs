//! A game on the crane scene, written only against phong-lab's public API: five targets stand
//! on the floor; drive the crane (`b`/`B`, `n`, `t`…) into them to knock them over before the
//! round's time runs out. `Backspace` restarts the round (and the crane).
//!
//!     cargo run --release --example crane_game

use bevy::{asset::AssetEventSystems, prelude::*, transform::TransformSystems};
use bevy_egui::{EguiContexts, EguiPrimaryContextPass, egui};
use phong_lab::{
    AppSet,
    app::window_app,
    input::keymap::Triggered,
    lighting::SurfaceCoefficients,
    material::{LightingSettings, PhongMaterial},
    scenes::crane::{self, CraneAction, CranePart},
    seeded::SeededRandom,
};

/// How many targets a round has.
const TARGETS: usize = 5;
/// A target is a cube this wide.
const TARGET_SIZE: f32 = 0.5;
/// How long a round lasts.
const ROUND_SECONDS: f32 = 60.0;
/// How long a knocked target takes to tip over.
const TIP_SECONDS: f32 = 0.4;
/// Where the targets stand: seeded, so every round (and the test) has the same ones.
const SEED: u64 = 17;
const STANDING: Vec3 = Vec3::new(0.95, 0.55, 0.1);
const KNOCKED: Vec3 = Vec3::new(0.35, 0.3, 0.3);

fn main() {
    let mut app = window_app(LightingSettings::default());
    app.add_plugins((crane_game, scoreboard))
        .insert_state(crane::SCENE)
        .run();
}

/// The round: the score and the time left, which runs from the player's first move.
#[derive(Resource, Debug, Clone, PartialEq)]
struct Round {
    score: u32,
    seconds_left: f32,
    started: bool,
}

impl Default for Round {
    fn default() -> Self {
        Self {
            score: 0,
            seconds_left: ROUND_SECONDS,
            started: false,
        }
    }
}

impl Round {
    fn over(&self) -> bool {
        self.seconds_left <= 0.0 || self.score as usize == TARGETS
    }
}

/// A target; `tipping` is set when the crane knocks it: the edge it tips over, the axis it
/// turns about and how far it has gone (0 → 1).
#[derive(Component, Debug, Clone, Default)]
struct Target {
    tipping: Option<(Vec3, Vec3, f32)>,
    start: Vec3,
}

/// The game's rules: targets, hits, the timer, and `Backspace`.
fn crane_game(app: &mut App) {
    app.init_resource::<Round>()
        .add_systems(OnEnter(crane::SCENE), (spawn_targets, reset_round))
        .add_systems(
            Update,
            (
                restart.in_set(AppSet::Control),
                (tip_over, tick).in_set(AppSet::Simulation),
            )
                .run_if(in_state(crane::SCENE)),
        )
        // Hits are judged where the crane is this frame: after its world transforms are
        // propagated (and before the asset events, so a knocked target greys this frame).
        .add_systems(
            PostUpdate,
            knock_over
                .after(TransformSystems::Propagate)
                .before(AssetEventSystems)
                .run_if(in_state(crane::SCENE)),
        );
}

/// The score and the timer in an egui window (the window only: tests play without it).
fn scoreboard(app: &mut App) {
    app.add_systems(
        EguiPrimaryContextPass,
        show_scoreboard.run_if(in_state(crane::SCENE)),
    );
}

/// The targets' places: on the floor in the strip the crane drives along, clear of the crane's
/// start and of each other.
fn target_places() -> Vec<Vec3> {
    let mut random = SeededRandom::new(SEED);
    let mut places: Vec<Vec3> = Vec::new();
    while places.len() < TARGETS {
        let x = random.range(-6.5, 6.5);
        let z = random.range(-0.8, 0.8);
        let place = Vec3::new(x, TARGET_SIZE / 2.0, z);
        if x.abs() > 2.2 && places.iter().all(|p| p.distance(place) > 1.0) {
            places.push(place);
        }
    }
    places
}

fn spawn_targets(
    mut commands: Commands,
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<PhongMaterial>>,
) {
    let cube = meshes.add(Cuboid::from_length(TARGET_SIZE));
    for (index, place) in target_places().into_iter().enumerate() {
        // Each target has its material: a knocked one turns grey.
        let material = materials.add(PhongMaterial::from(SurfaceCoefficients {
            color: STANDING,
            ks: 0.6,
            shininess: 32.0,
            ..default()
        }));
        commands.spawn((
            Name::new(format!("target {index}")),
            Target {
                tipping: None,
                start: place,
            },
            Mesh3d(cube.clone()),
            MeshMaterial3d(material),
            Transform::from_translation(place),
            DespawnOnExit(crane::SCENE),
        ));
    }
}

fn reset_round(mut round: ResMut<Round>) {
    *round = Round::default();
}

/// The crane's first move starts the clock; `Backspace` resets the crane (the scene does
/// that) and starts a new round.
fn restart(
    mut keys: MessageReader<Triggered<CraneAction>>,
    mut round: ResMut<Round>,
    mut targets: Query<(&mut Target, &mut Transform, &MeshMaterial3d<PhongMaterial>)>,
    mut materials: ResMut<Assets<PhongMaterial>>,
) {
    let actions: Vec<CraneAction> = keys.read().map(|Triggered(action)| *action).collect();
    if actions.iter().any(|action| *action != CraneAction::Reset) {
        round.started = true;
    }
    if !actions.contains(&CraneAction::Reset) {
        return;
    }
    *round = Round::default();
    for (mut target, mut transform, material) in &mut targets {
        target.tipping = None;
        *transform = Transform::from_translation(target.start);
        if let Some(mut material) = materials.get_mut(material) {
            material.color = STANDING.extend(1.0);
        }
    }
}

/// A standing target that a crane part touches is knocked: it tips away from the part.
fn knock_over(
    mut round: ResMut<Round>,
    parts: Query<(&CranePart, &GlobalTransform)>,
    mut targets: Query<(&mut Target, &Transform, &MeshMaterial3d<PhongMaterial>)>,
    mut materials: ResMut<Assets<PhongMaterial>>,
) {
    if round.over() {
        return;
    }
    for (mut target, transform, material) in &mut targets {
        if target.tipping.is_some() {
            continue;
        }
        let centre = transform.translation;
        let Some(part_centre) = parts
            .iter()
            .find(|(part, part_transform)| touches(part, part_transform, centre))
            .map(|(_, t)| t.translation())
        else {
            continue;
        };
        let away = (centre - part_centre).with_y(0.0).normalize_or(Vec3::X);
        let edge = centre + away * TARGET_SIZE / 2.0 - Vec3::Y * TARGET_SIZE / 2.0;
        target.tipping = Some((edge, Vec3::Y.cross(away), 0.0));
        round.score += 1;
        if let Some(mut material) = materials.get_mut(material) {
            material.color = KNOCKED.extend(1.0);
        }
    }
}

/// Whether a target (as the sphere inside its cube) at `centre` touches a part's box.
fn touches(part: &CranePart, transform: &GlobalTransform, centre: Vec3) -> bool {
    let (scale, rotation, translation) = transform.to_scale_rotation_translation();
    let local = rotation.inverse() * (centre - translation);
    let half = part.size * scale / 2.0;
    let closest = local.clamp(-half, half);
    closest.distance(local) < TARGET_SIZE / 2.0
}

/// Knocked targets turn 90° about their far bottom edge.
fn tip_over(time: Res<Time>, mut targets: Query<(&mut Target, &mut Transform)>) {
    for (mut target, mut transform) in &mut targets {
        let start = target.start;
        let Some((edge, axis, progress)) = target.tipping.as_mut() else {
            continue;
        };
        *progress = (*progress + time.delta_secs() / TIP_SECONDS).min(1.0);
        let rotation = Quat::from_axis_angle(*axis, *progress * std::f32::consts::FRAC_PI_2);
        transform.translation = *edge + rotation * (start - *edge);
        transform.rotation = rotation;
    }
}

fn tick(time: Res<Time>, mut round: ResMut<Round>) {
    if round.started && !round.over() {
        round.seconds_left = (round.seconds_left - time.delta_secs()).max(0.0);
    }
}

fn show_scoreboard(mut contexts: EguiContexts, round: Res<Round>) -> Result {
    egui::Window::new("Crane game")
        .anchor(egui::Align2::CENTER_TOP, [0.0, 8.0])
        .resizable(false)
        .show(contexts.ctx_mut()?, |ui| {
            ui.heading(format!("score {} / {TARGETS}", round.score));
            ui.label(format!("time left {:.1} s", round.seconds_left));
            if round.score as usize == TARGETS {
                ui.label("all knocked over! Backspace plays again");
            } else if round.over() {
                ui.label("time's up: Backspace plays again");
            } else if !round.started {
                ui.label("b / B drive the crane into the targets: the clock starts with it");
            } else {
                ui.label("b / B drive the crane into the targets");
            }
        });
    Ok(())
}

#[cfg(test)]
mod tests {
    use phong_lab::{PhongLabPlugin, headless::HeadlessApp, input::script::parse_script};

    use super::*;

    /// The same JSON, numbers to f32's precision (the file's were f32s written as decimals).
    fn same(a: &serde_json::Value, b: &serde_json::Value) -> bool {
        use serde_json::Value::{Array, Number, Object};
        match (a, b) {
            (Number(a), Number(b)) => (a.as_f64().unwrap() - b.as_f64().unwrap()).abs() < 1e-6,
            (Array(a), Array(b)) => a.len() == b.len() && a.iter().zip(b).all(|(a, b)| same(a, b)),
            (Object(a), Object(b)) => {
                a.len() == b.len() && a.iter().all(|(k, v)| b.get(k).is_some_and(|w| same(v, w)))
            }
            (a, b) => a == b,
        }
    }

    fn game() -> HeadlessApp {
        let mut app = HeadlessApp::simulation(|app| {
            app.add_plugins((PhongLabPlugin, crane_game))
                .insert_state(crane::SCENE);
        });
        app.step_frames(2);
        app
    }

    fn play(app: &mut HeadlessApp, script: &str) {
        app.run_script(&parse_script(script).unwrap());
    }

    fn standing(app: &mut HeadlessApp) -> usize {
        let world = app.world_mut();
        let mut targets = world.query::<&Target>();
        targets.iter(world).filter(|t| t.tipping.is_none()).count()
    }

    #[test]
    fn the_targets_stand_clear_of_the_crane_in_its_reach() {
        let places = target_places();
        assert_eq!(places.len(), TARGETS);
        for place in places {
            assert!(place.x.abs() > 2.2 && place.x.abs() < 6.5 && place.z.abs() < 0.8);
        }
        let mut app = game();
        app.step_frames(60);
        assert_eq!(standing(&mut app), TARGETS, "nothing falls by itself");
        assert_eq!(
            *app.world().resource::<Round>(),
            Round::default(),
            "the clock waits"
        );
    }

    #[test]
    fn driving_the_crane_across_the_floor_knocks_all_five_over() {
        let mut app = game();
        // Out to +x until the floor's edge stops it (about 3.4 s), then back to −x (6.8 s).
        play(&mut app, "b wait=240 B wait=480");
        let round = app.world().resource::<Round>().clone();
        assert_eq!(round.score, 5);
        assert!(round.over() && round.seconds_left > 40.0, "{round:?}");
        assert_eq!(standing(&mut app), 0);
        // Each knocked target lies on a side: turned 90° about a horizontal axis.
        let world = app.world_mut();
        for transform in world
            .query_filtered::<&Transform, With<Target>>()
            .iter(world)
        {
            let up = transform.rotation * Vec3::Y;
            assert!(up.y.abs() < 1e-3, "tipped over: {up}");
            assert!((transform.translation.y - TARGET_SIZE / 2.0).abs() < 1e-3);
        }
    }

    /// A play recorded in the game's window (`F8`: out to +x, back across to −x, the camera
    /// stepped with `x` held), committed beside this file with the state the window ended in,
    /// replays headless to the same crane and wins the round.
    #[test]
    fn a_recorded_play_replays_to_the_round_it_won() {
        let folder = concat!(env!("CARGO_MANIFEST_DIR"), "/examples");
        let mut app = HeadlessApp::simulation(|app| {
            app.add_plugins((PhongLabPlugin, crane_game))
                .insert_state(crane::SCENE);
        });
        app.replay(format!("{folder}/crane_game.play.keys"))
            .unwrap();
        let window = std::fs::read_to_string(format!("{folder}/crane_game.play.state.json"));
        let window: serde_json::Value = serde_json::from_str(&window.unwrap()).unwrap();
        assert_eq!(u64::from(app.frames()), window["frame"].as_u64().unwrap());
        // The state `render --state` writes, read the way the window wrote its own.
        let frames = app.frames();
        let replayed = phong_lab::scenes::kit::report::scene_report(app.world_mut(), frames);
        // It drove to the floor's edge and stopped there, and the camera moves in steps: the
        // same, to the float.
        for part in ["crane", "camera", "light", "headlamp"] {
            assert!(
                same(&replayed[part], &window[part]),
                "{part}: {} {}",
                replayed[part],
                window[part]
            );
        }
        assert_eq!(app.world().resource::<Round>().score, TARGETS as u32);
        assert_eq!(standing(&mut app), 0);
    }

    #[test]
    fn the_round_ends_when_time_runs_out_and_backspace_restarts_it() {
        let mut app = game();
        // Out to +x and on to the floor's edge while the round runs out.
        play(&mut app, "b");
        app.step_frames((ROUND_SECONDS * 60.0) as u32);
        let round = app.world().resource::<Round>().clone();
        assert_eq!(round.seconds_left, 0.0);
        assert!(round.over());
        let score = round.score;
        assert!(
            (1..5).contains(&score),
            "the +x side's targets only: {score}"
        );
        // Back across the floor after the time is up: nothing more is knocked.
        play(&mut app, "B wait=480");
        assert_eq!(
            app.world().resource::<Round>().score,
            score,
            "no score after time"
        );
        assert_eq!(standing(&mut app), TARGETS - score as usize);
        play(&mut app, "Backspace");
        assert_eq!(*app.world().resource::<Round>(), Round::default());
        assert_eq!(standing(&mut app), TARGETS);
        let world = app.world_mut();
        for (target, transform) in world.query::<(&Target, &Transform)>().iter(world) {
            assert_eq!(transform.translation, target.start);
        }
    }
}
