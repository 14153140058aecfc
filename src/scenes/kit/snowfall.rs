//! Falling snow (labs 22 and 24), written once: flakes a seed places in a box, each falling at
//! its own speed and, where the snowfall drifts, along x round the box's sides; a flake that
//! reaches the bottom re-enters at the top. A scene describes its snowfall as a [`Snowfall`]
//! and spawns it; the kit makes it fall, stops and starts it, and puts it back on a reset.

use bevy::prelude::*;
use serde_json::{Value, json};

use super::{reset::ResetScene, reset::Start, status::StatusLines};
use crate::{AppSet, seeded::SeededRandom, text::Texts, text_id};

/// A scene's snow: how many flakes, where, how big and how fast, and whether it falls now.
/// [`Snowfall::spawn`] makes it the snowfall shown.
#[derive(Resource, Clone, Copy, Debug, PartialEq)]
pub struct Snowfall {
    /// How many flakes.
    pub count: usize,
    /// The seed that places them (the same flakes every run).
    pub seed: u64,
    /// Flakes start within ±`half_width` in x and z, and drift round ±`half_width` in x.
    pub half_width: f32,
    /// A flake that falls to this height re-enters at `top`.
    pub bottom: f32,
    /// The top of the snow.
    pub top: f32,
    /// Each flake's radius lies in this range.
    pub radius: (f32, f32),
    /// Each flake's speed down, units a second, lies in this range.
    pub speed: (f32, f32),
    /// Each flake drifts along x at up to this many units a second, either way; with 0 the
    /// flakes fall straight down (and no drift is drawn from the seed).
    pub drift: f32,
    /// The snow falls now (a scene's toggle key flips it; a reset starts it again).
    pub falling: bool,
}

/// One flake of the [`Snowfall`] (its place and size are its transform).
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct Flake {
    /// Units a second down.
    pub speed: f32,
    /// Units a second along x.
    pub drift: f32,
}

impl Snowfall {
    /// The flakes as the seed places them: their starting transform (a unit sphere scaled to
    /// the flake's radius) and their motion. Each flake draws x, z, y, radius, speed and, when
    /// the snowfall drifts, its drift.
    pub fn layout(&self) -> Vec<(Transform, Flake)> {
        let mut random = SeededRandom::new(self.seed);
        let w = self.half_width;
        (0..self.count)
            .map(|_| {
                let x = random.range(-w, w);
                let z = random.range(-w, w);
                let y = random.range(self.bottom, self.top);
                let radius = random.range(self.radius.0, self.radius.1);
                let speed = random.range(self.speed.0, self.speed.1);
                let drift = if self.drift == 0.0 {
                    0.0
                } else {
                    random.range(-self.drift, self.drift)
                };
                let place = Transform::from_xyz(x, y, z).with_scale(Vec3::splat(radius));
                (place, Flake { speed, drift })
            })
            .collect()
    }

    /// Makes this the snowfall shown and spawns its flakes, "flake 0", "flake 1", …, each a
    /// `mesh` (a unit sphere) with `material`, in `scope`.
    pub fn spawn<S: Component + Clone>(
        self,
        commands: &mut Commands,
        mesh: Handle<Mesh>,
        material: Handle<crate::material::PhongMaterial>,
        scope: S,
    ) {
        commands.insert_resource(self);
        for (index, (place, flake)) in self.layout().into_iter().enumerate() {
            commands.spawn((
                Name::new(format!("flake {index}")),
                flake,
                Start::at(place),
                Mesh3d(mesh.clone()),
                MeshMaterial3d(material.clone()),
                scope.clone(),
            ));
        }
    }

    /// The help overlay's line: the snow falls or is still.
    pub fn push_status(&self, texts: &Texts, lines: &mut StatusLines) {
        let snow = if self.falling {
            text_id!("value.falling")
        } else {
            text_id!("value.still")
        };
        lines.push(texts.get(text_id!("status.snow")), texts.get(snow));
    }
}

/// The snow in `--state`: { `count`, `falling`, `lowest_y`, `highest_y` }.
pub fn snowfall_json(world: &mut World) -> Value {
    let falling = world.get_resource::<Snowfall>().is_some_and(|s| s.falling);
    let heights: Vec<f32> = world
        .query_filtered::<&Transform, With<Flake>>()
        .iter(world)
        .map(|transform| transform.translation.y)
        .collect();
    json!({
        "count": heights.len(),
        "falling": falling,
        "lowest_y": heights.iter().copied().reduce(f32::min),
        "highest_y": heights.iter().copied().reduce(f32::max),
    })
}

pub(super) fn plugin(app: &mut App) {
    app.add_systems(
        Update,
        (
            fall_again_on_reset.in_set(AppSet::Reset),
            fall.in_set(AppSet::Simulation),
        ),
    );
}

fn fall_again_on_reset(mut resets: MessageReader<ResetScene>, snowfall: Option<ResMut<Snowfall>>) {
    if resets.read().count() > 0
        && let Some(mut snowfall) = snowfall
    {
        snowfall.falling = true;
    }
}

/// Each flake falls at its own speed and drifts along x round the box's sides; one that
/// reaches the bottom re-enters at the top.
fn fall(
    time: Res<Time>,
    snowfall: Option<Res<Snowfall>>,
    mut flakes: Query<(&Flake, &mut Transform)>,
) {
    let Some(snowfall) = snowfall.filter(|s| s.falling) else {
        return;
    };
    let (dt, w) = (time.delta_secs(), snowfall.half_width);
    for (flake, mut transform) in &mut flakes {
        let p = &mut transform.translation;
        p.y -= flake.speed * dt;
        if p.y <= snowfall.bottom {
            p.y = snowfall.top;
        }
        if snowfall.drift != 0.0 {
            p.x = (p.x + flake.drift * dt + w).rem_euclid(2.0 * w) - w;
        }
    }
}
