//! The scene's state as JSON (`phong-lab render --state FILE.json`): what the keys changed,
//! for scripts and tests to check.

use bevy::prelude::*;
use serde_json::{Value, json};

use super::light::{LightRig, main_light_first};
use crate::material::{LightingSettings, PhongLight, student::LoadedSceneFormula};
use crate::scenes::{Scene, SceneRegistry};

/// A vector as a JSON array `[x, y, z]`.
pub(crate) fn vec3_json(v: Vec3) -> Value {
    json!([v.x, v.y, v.z])
}

/// The report after `frame` frames: `scene`, `frame`, `light`, `camera` and the scene's own
/// fields.
pub fn scene_report(world: &mut World, frame: u32) -> Value {
    let scene = *world.resource::<State<Scene>>().get();
    let mut report = serde_json::Map::new();
    report.insert("scene".into(), json!(scene.name()));
    report.insert("frame".into(), json!(frame));

    // The scene's main light: the one the light keys control, when there is one (the crane
    // has its headlamp too).
    let lights = main_light_first(
        world
            .query::<(&PhongLight, &GlobalTransform, Has<LightRig>)>()
            .iter(world)
            .map(|(light, transform, keyed)| ((light, transform), keyed)),
    );
    let light = lights.first().map(|(light, transform)| {
        let sample = light.world_sample(transform);
        json!({
            "position": vec3_json(transform.translation()),
            "color": vec3_json(light.color),
            "on": light.on,
            "intensity": light.intensity,
            "kind": light.kind.name(),
            "direction": sample.kind.direction().map(vec3_json),
        })
    });
    report.insert("light".into(), light.unwrap_or(Value::Null));

    let camera = world
        .query_filtered::<(&GlobalTransform, &Projection), With<Camera3d>>()
        .iter(world)
        .next()
        .map(|(transform, projection)| {
            json!({
                "position": vec3_json(transform.translation()),
                "forward": vec3_json(transform.forward().as_vec3()),
                "projection": match projection {
                    Projection::Orthographic(_) => "orthographic",
                    _ => "perspective",
                },
            })
        });
    report.insert("camera".into(), camera.unwrap_or(Value::Null));
    report.insert("formula".into(), formula_json(world));
    report.insert("lighting".into(), lighting_json(world));

    let scene_report = world
        .get_resource::<SceneRegistry>()
        .and_then(|registry| registry.get(scene))
        .and_then(|info| info.report);
    if let Some(scene_report) = scene_report {
        report.extend(scene_report(world));
    }
    Value::Object(report)
}

/// The lighting switches: the shading mode, the terms, the specular model and compare.
fn lighting_json(world: &World) -> Value {
    let Some(settings) = world.get_resource::<LightingSettings>() else {
        return Value::Null;
    };
    json!({
        "shading": settings.shading,
        "terms": {
            "ambient": settings.options.ambient,
            "diffuse": settings.options.diffuse,
            "specular": settings.options.specular,
        },
        "specular_model": settings.options.specular_model,
        "compare": settings.compare,
    })
}

/// The formula the scene is drawn with: `course`, or `student` with the file and the kinds of
/// light its exercise does not cover (lit by the course's formula).
fn formula_json(world: &mut World) -> Value {
    let loaded = world.get_resource::<LoadedSceneFormula>().cloned();
    let loaded = loaded.unwrap_or_default();
    let on = world
        .get_resource::<LightingSettings>()
        .is_some_and(|settings| settings.student_formula);
    let Some(formula) = loaded.formula.filter(|_| on) else {
        return json!({ "in_use": "course", "file": loaded.formula.map(|_| loaded.file) });
    };
    let lights: Vec<PhongLight> = world.query::<&PhongLight>().iter(world).cloned().collect();
    json!({
        "in_use": "student",
        "file": loaded.file,
        "course_lit": formula.course_lit(&lights),
    })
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
