//! Every key of the texture lab's table through the real input path, checked against what
//! `labs.md` §8 says, in a headless app that renders nothing, with exact 1/60 s frames.

use bevy::{mesh::VertexAttributeValues, prelude::*};

use super::*;
use crate::headless::{FRAME_TIME, HeadlessApp};
use crate::scenes::tests::{keys, materials_of, scene_app, snapshot};

fn lab() -> HeadlessApp {
    scene_app(SCENE)
}

fn state(app: &HeadlessApp) -> TextureLab {
    app.world().resource::<TextureLab>().clone()
}

/// The faces of `shape` that are shown.
fn shown_faces(app: &mut HeadlessApp, shape: Shape) -> usize {
    let world = app.world_mut();
    world
        .query::<(&Face, &InheritedVisibility)>()
        .iter(world)
        .filter(|(face, visible)| face.shape == shape && visible.get())
        .count()
}

/// Every face's material: its texture's mip level count (none: no texture) and whether unlit.
fn face_materials(app: &mut HeadlessApp) -> Vec<(Option<u32>, bool)> {
    let faces = materials_of::<Face>(app);
    let images = app.world().resource::<Assets<Image>>();
    faces
        .iter()
        .map(|material| {
            let levels = material
                .texture
                .as_ref()
                .map(|t| images.get(t).unwrap().texture_descriptor.mip_level_count);
            (levels, material.unlit)
        })
        .collect()
}

fn camera_z(app: &mut HeadlessApp) -> f32 {
    let world = app.world_mut();
    world
        .query_filtered::<&Transform, With<TextureLabCamera>>()
        .single(world)
        .unwrap()
        .translation
        .z
}

#[test]
fn starts_as_the_spec_says() {
    let mut app = lab();
    let s = state(&app);
    assert_eq!(s.shape, Shape::Cube);
    assert_eq!(s.turning, Some((TurnAxis::Y, Sign::Plus)));
    assert!(s.texture && s.lighting && !s.background);
    assert_eq!(s.filter, TextureFilter::Linear);
    assert_eq!(
        (
            shown_faces(&mut app, Shape::Cube),
            shown_faces(&mut app, Shape::Pyramid)
        ),
        (6, 0)
    );
    assert_eq!(camera_z(&mut app), 6.0);
    let report = snapshot(&mut app);
    assert_eq!(
        report["light"]["position"],
        serde_json::json!([3.0, 3.0, 5.0])
    );
    assert_eq!(report["light"]["intensity"], 7.0);
    // Linear: the image alone, lit.
    assert!(
        face_materials(&mut app)
            .iter()
            .all(|m| *m == (Some(1), false))
    );
}

#[test]
fn the_shape_turns_about_y_at_30_degrees_a_second() {
    let mut app = lab();
    let before = state(&app).rotation_deg.y;
    app.step_frames(60);
    let turned = state(&app).rotation_deg.y - before;
    let expected = 30.0 * 60.0 * FRAME_TIME.as_secs_f32();
    assert!((turned - expected).abs() < 1e-3, "{turned}");
    let world = app.world_mut();
    let rotation = world
        .query_filtered::<&Transform, With<ShapeRoot>>()
        .single(world)
        .unwrap()
        .rotation;
    let y = state(&app).rotation_deg.y.to_radians();
    assert!(rotation.angle_between(Quat::from_rotation_y(y)) < 1e-4);
}

#[test]
fn c_switches_cube_and_pyramid() {
    let mut app = lab();
    keys(&mut app, "c");
    assert_eq!(state(&app).shape, Shape::Pyramid);
    assert_eq!(
        (
            shown_faces(&mut app, Shape::Cube),
            shown_faces(&mut app, Shape::Pyramid)
        ),
        (0, 5)
    );
    keys(&mut app, "C");
    assert_eq!(
        (
            shown_faces(&mut app, Shape::Cube),
            shown_faces(&mut app, Shape::Pyramid)
        ),
        (6, 0)
    );
}

#[test]
fn x_y_and_s_turn_and_stop() {
    let mut app = lab();
    keys(&mut app, "x");
    assert_eq!(state(&app).turning, Some((TurnAxis::X, Sign::Plus)));
    let x = state(&app).rotation_deg.x;
    app.step_frames(10);
    assert!(state(&app).rotation_deg.x > x);
    keys(&mut app, "x");
    assert_eq!(state(&app).turning, None, "the same key again stops");
    keys(&mut app, "X");
    assert_eq!(state(&app).turning, Some((TurnAxis::X, Sign::Minus)));
    keys(&mut app, "Y");
    assert_eq!(state(&app).turning, Some((TurnAxis::Y, Sign::Minus)));
    keys(&mut app, "S");
    assert_eq!(state(&app).turning, None);
    let still = state(&app).rotation_deg;
    app.step_frames(10);
    assert_eq!(state(&app).rotation_deg, still);
}

#[test]
fn t_l_and_f_change_the_faces_materials() {
    let mut app = lab();
    keys(&mut app, "t");
    assert!(
        face_materials(&mut app).iter().all(|m| m.0.is_none()),
        "no texture"
    );
    keys(&mut app, "T l");
    assert!(
        face_materials(&mut app)
            .iter()
            .all(|m| m.0.is_some() && m.1),
        "unlit"
    );
    keys(&mut app, "L");
    // nearest → linear → mipmap: from linear, `f` is mipmap (the whole chain, 256 → 1: 9
    // levels), again nearest, `F` back to mipmap.
    keys(&mut app, "f");
    assert_eq!(state(&app).filter, TextureFilter::Mipmap);
    assert!(
        face_materials(&mut app)
            .iter()
            .all(|m| *m == (Some(9), false))
    );
    keys(&mut app, "f");
    assert_eq!(state(&app).filter, TextureFilter::Nearest);
    keys(&mut app, "F");
    assert_eq!(state(&app).filter, TextureFilter::Mipmap);
}

#[test]
fn b_shows_the_background_and_plus_minus_move_the_camera_within_bounds() {
    let mut app = lab();
    keys(&mut app, "b");
    let world = app.world_mut();
    let visible = world
        .query_filtered::<&InheritedVisibility, With<Backdrop>>()
        .single(world)
        .unwrap()
        .get();
    assert!(visible && state(&app).background);
    keys(&mut app, "+");
    assert_eq!(camera_z(&mut app), 5.5);
    keys(&mut app, &"+ ".repeat(20));
    assert_eq!(camera_z(&mut app), 2.5, "no nearer than 2.5");
    keys(&mut app, &"- ".repeat(80));
    assert_eq!(camera_z(&mut app), 30.0, "no farther than 30");
    keys(&mut app, "Backspace");
    assert_eq!(
        TextureLab {
            rotation_deg: Vec2::ZERO,
            ..state(&app)
        },
        TextureLab::default()
    );
    // The reset comes in the key's frame, before that frame's turn: two frames of 30°/s since.
    let turned = 2.0 * 30.0 * FRAME_TIME.as_secs_f32();
    assert!(
        (state(&app).rotation_deg.y - turned).abs() < 1e-4,
        "turning from 0 again"
    );
}

#[test]
fn state_reports_the_fields_the_spec_names() {
    let mut app = lab();
    keys(&mut app, "c X f b -");
    let lab = snapshot(&mut app)["texture_lab"].clone();
    assert_eq!(lab["shape"], "pyramid");
    assert_eq!(
        lab["turning"],
        serde_json::json!({"axis": "x", "sign": "-"})
    );
    assert_eq!(lab["filter"], "mipmap");
    assert_eq!(
        (lab["texture"].as_bool(), lab["lighting"].as_bool()),
        (Some(true), Some(true))
    );
    assert_eq!(lab["background"], true);
    assert_eq!(lab["camera_distance"], 6.5);
    assert!(lab["rotation_deg"]["x"].as_f64().unwrap() < 0.0);
    assert!(lab["rotation_deg"]["y"].as_f64().unwrap() > 0.0);
}

/// Each face's image is whole, upright and not mirrored seen from outside: the image's right
/// (u) crossed with its up (−v) points out of the shape, the triangles face outwards, the top
/// face's image has its top edge towards −z, the bottom's towards +z, and a pyramid side's
/// at the apex.
#[test]
fn every_face_shows_its_image_upright_and_unmirrored_from_outside() {
    let corners = |mesh: &Mesh| -> Vec<(Vec3, Vec2)> {
        let Some(VertexAttributeValues::Float32x3(p)) = mesh.attribute(Mesh::ATTRIBUTE_POSITION)
        else {
            panic!("positions")
        };
        let Some(VertexAttributeValues::Float32x2(uv)) = mesh.attribute(Mesh::ATTRIBUTE_UV_0)
        else {
            panic!("uvs")
        };
        p.iter()
            .zip(uv)
            .map(|(p, uv)| (Vec3::from_array(*p), Vec2::from_array(*uv)))
            .collect()
    };
    let at = |c: &[(Vec3, Vec2)], uv: Vec2| {
        c.iter()
            .find(|(_, t)| (*t - uv).length() < 1e-6)
            .map(|(p, _)| *p)
    };
    for (shape, faces) in [("cube", cube_faces()), ("pyramid", pyramid_faces())] {
        assert_eq!(faces.len(), if shape == "cube" { 6 } else { 5 });
        for (image, mesh) in faces {
            let c = corners(&mesh);
            let centre: Vec3 = c.iter().map(|(p, _)| *p).sum::<Vec3>() / c.len() as f32;
            let top_left = at(&c, Vec2::ZERO);
            let (right, up) = match top_left {
                // A quad: u runs along the top edge, −v up the left one.
                Some(top_left) => (
                    at(&c, Vec2::X).unwrap() - top_left,
                    top_left - at(&c, Vec2::Y).unwrap(),
                ),
                // A side: the base runs along u, the apex is up.
                None => {
                    let (left, right) = (at(&c, Vec2::Y).unwrap(), at(&c, Vec2::ONE).unwrap());
                    (right - left, at(&c, Vec2::new(0.5, 0.0)).unwrap() - left)
                }
            };
            assert!(
                right.cross(up).dot(centre) > 0.0,
                "{shape} face {image}: mirrored"
            );
            let Some(bevy::mesh::Indices::U32(indices)) = mesh.indices() else {
                panic!("indices")
            };
            for t in indices.chunks(3) {
                let [a, b, d] = [0, 1, 2].map(|k| c[t[k] as usize].0);
                assert!(
                    (b - a).cross(d - a).dot(centre) > 0.0,
                    "{shape} face {image}: inward"
                );
            }
            let top_edge = c.iter().filter(|(_, uv)| uv.y == 0.0).map(|(p, _)| *p);
            match (shape, image) {
                (_, 4) => assert!(top_edge.clone().all(|p| p.z == -1.0), "E's top towards −z"),
                (_, 5) => assert!(top_edge.clone().all(|p| p.z == 1.0), "F's top towards +z"),
                ("pyramid", _) => assert!(top_edge.clone().all(|p| p == Vec3::Y), "at the apex"),
                _ => assert!(top_edge.clone().all(|p| p.y == 1.0), "upright"),
            }
            let outward = [
                Vec3::Z,
                Vec3::X,
                Vec3::NEG_Z,
                Vec3::NEG_X,
                Vec3::Y,
                Vec3::NEG_Y,
            ];
            assert!(
                centre.dot(outward[image]) > 0.0,
                "{shape}: image {image} on its side"
            );
        }
    }
}

/// The help overlay lists the lab's state under the light's: shape, turning, texture,
/// lighting, filter, background and camera distance, as the keys leave them.
#[test]
fn the_help_overlay_shows_the_labs_state() {
    let mut app = lab();
    keys(&mut app, "c f");
    app.step();
    let lines = app
        .world()
        .resource::<crate::scenes::kit::status::StatusLines>()
        .0
        .clone();
    let value = |label: &str| {
        lines
            .iter()
            .find(|(l, _)| l == label)
            .map(|(_, v)| v.clone())
            .unwrap_or_else(|| panic!("no {label} line in {lines:?}"))
    };
    assert_eq!(value("shape"), "pyramid");
    assert_eq!(value("turning"), "about y +");
    assert_eq!(value("filter"), "mipmap");
    assert_eq!(value("background"), "off");
    assert_eq!(value("camera distance"), "6.0");
    assert!(
        lines.iter().any(|(l, _)| l == "light colour"),
        "the light's lines first"
    );
}
