//! The grader's cases: the probe sphere fine and coarse, a light near the surface and one far
//! away, a light behind the object, shininess 1 and 128, a non-white light on a coloured
//! object, several camera positions; for the texture exercise each case alternately nearest
//! and linear, for the spot a cone whose edge crosses the sphere at three distances; one case
//! whose ambient light is not the light's colour. The same for every student, so a class is
//! graded alike.

use bevy::math::{UVec2, Vec3};

use super::{Exercise, probe::probe_texel};
use crate::{
    lighting::SurfaceCoefficients,
    texture::{Texture, TextureFilter},
};

/// One view the student's formula is checked in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Case {
    /// Its name in the table.
    pub name: &'static str,
    /// The camera's position, looking at the sphere's centre (the origin).
    pub camera: Vec3,
    /// The light's position.
    pub light_position: Vec3,
    /// The light's colour.
    pub light_color: Vec3,
    /// `Ia`; `None`: the light's colour, as the lecture has it.
    pub ambient: Option<Vec3>,
    /// The light's intensity (`Ip = colour × intensity`).
    pub intensity: f32,
    /// The sphere's material.
    pub surface: SurfaceCoefficients,
    /// The UV sphere's sectors and stacks.
    pub sphere: UVec2,
    /// A flat floor (a subdivided square in the plane y = 0) instead of the sphere.
    pub floor: bool,
    /// The object's scale: above 1, its normals in world space are not unit length before
    /// they are normalized (at the vertices too).
    pub scale: f32,
    /// How the texture is read (the texture exercise).
    pub filter: TextureFilter,
}

/// The fine sphere and the coarse one.
const FINE: UVec2 = UVec2::new(64, 32);
const COARSE: UVec2 = UVec2::new(16, 8);

const SURFACE: SurfaceCoefficients = SurfaceCoefficients {
    color: Vec3::new(1.0, 0.5, 0.3),
    ka: 0.3,
    kd: 0.8,
    ks: 0.6,
    shininess: 32.0,
};

/// The cases of `exercise`, at least six.
pub fn cases(exercise: &Exercise) -> Vec<Case> {
    // With 1/d the light is brighter, so that Ip/d near the sphere is about what Ip is without.
    let distance = exercise.attenuation != crate::lighting::Attenuation::None;
    let bright = |i: f32| if distance { i * 3.5 } else { i };
    let base = Case {
        name: "front, fine sphere",
        camera: Vec3::new(0.0, 0.0, 3.2),
        light_position: Vec3::new(2.0, 2.0, 2.5),
        light_color: Vec3::ONE,
        ambient: None,
        intensity: bright(1.0),
        surface: SURFACE,
        sphere: FINE,
        floor: false,
        scale: 1.0,
        filter: TextureFilter::Linear,
    };
    let mut all = vec![
        base,
        Case {
            name: "coarse sphere (16 × 8)",
            sphere: COARSE,
            filter: TextureFilter::Nearest,
            ..base
        },
        Case {
            name: "light near the surface",
            light_position: Vec3::new(0.7, 0.5, 1.3),
            intensity: if distance { 0.9 } else { 1.0 },
            ..base
        },
        Case {
            name: "light far away",
            light_position: Vec3::new(-8.0, 10.0, 14.0),
            intensity: if distance { 19.0 } else { 1.0 },
            filter: TextureFilter::Nearest,
            ..base
        },
        Case {
            name: "light behind the sphere",
            light_position: Vec3::new(1.5, 1.0, -2.5),
            camera: Vec3::new(0.8, 0.6, 3.0),
            ..base
        },
        Case {
            name: "shininess 1, coarse",
            surface: SurfaceCoefficients {
                shininess: 1.0,
                ks: 0.4,
                ..SURFACE
            },
            sphere: COARSE,
            filter: TextureFilter::Nearest,
            ..base
        },
        Case {
            name: "shininess 128, from above",
            camera: Vec3::new(-1.6, 2.2, 1.8),
            surface: SurfaceCoefficients {
                shininess: 128.0,
                ks: 1.0,
                kd: 0.7,
                ..SURFACE
            },
            ..base
        },
        Case {
            name: "coloured light on a coloured object",
            light_color: Vec3::new(1.0, 0.8, 0.4),
            intensity: bright(1.3),
            surface: SurfaceCoefficients {
                color: Vec3::new(0.3, 0.7, 1.0),
                ka: 0.25,
                kd: 0.9,
                ks: 0.5,
                shininess: 16.0,
            },
            camera: Vec3::new(2.0, -0.8, 2.4),
            filter: TextureFilter::Nearest,
            ..base
        },
        Case {
            name: "a sphere scaled 1.5",
            scale: 1.5,
            camera: Vec3::new(0.6, 0.9, 4.3),
            light_position: Vec3::new(2.4, 2.2, 3.0),
            sphere: COARSE,
            ..base
        },
        Case {
            name: "an ambient light unlike the light",
            light_color: Vec3::new(1.0, 0.9, 0.75),
            ambient: Some(Vec3::new(0.25, 0.5, 1.0)),
            surface: SurfaceCoefficients { ka: 0.5, ..SURFACE },
            camera: Vec3::new(-1.2, 0.4, 2.9),
            sphere: COARSE,
            ..base
        },
        Case {
            name: "a floor seen at a slant",
            floor: true,
            camera: Vec3::new(0.0, 1.1, 2.6),
            light_position: Vec3::new(0.4, 1.0, -0.6),
            intensity: bright(1.2),
            ..base
        },
    ];
    if exercise.spot {
        // The spot stands in front, aimed at the centre, at three distances in turn; its
        // cone's edge crosses the sphere.
        for (i, case) in all.iter_mut().enumerate() {
            let distance = [3.0, 2.2, 4.5][i % 3];
            case.light_position = case.light_position.normalize() * distance;
            case.intensity = 3.5 * distance / 3.0;
        }
    }
    all
}

impl Case {
    /// The exercise window's view as a case (its camera, light and sphere), from its JSON:
    /// `{"camera": [x, y, z], "light": [x, y, z], "color": [r, g, b], "intensity": f,
    /// "sphere": [sectors, stacks]}`; the material is the window's.
    pub fn from_view(exercise: &Exercise, json: &serde_json::Value) -> Option<Case> {
        let vec3 = |key: &str| {
            let v = json[key].as_array()?;
            let f = |i: usize| v.get(i)?.as_f64().map(|x| x as f32);
            Some(Vec3::new(f(0)?, f(1)?, f(2)?))
        };
        let sphere = json["sphere"].as_array()?;
        let count = |i: usize| sphere.get(i)?.as_u64().map(|n| n as u32);
        Some(Case {
            name: "this view",
            camera: vec3("camera")?,
            light_position: vec3("light")?,
            light_color: vec3("color")?,
            intensity: json["intensity"].as_f64()? as f32,
            sphere: UVec2::new(count(0)?, count(1)?),
            floor: false,
            scale: 1.0,
            ..cases(exercise)[0]
        })
    }
}

/// The texture of the texture exercise: the probes' picture ([`probe_texel`]: no flip of u or v
/// and no swap of the two leaves it as it is) in 64 × 64 texels, every other 8 × 8 square a
/// little darker, so that nearest and linear reads differ at the squares' edges.
pub fn grading_texture() -> Texture {
    const SIZE: u32 = 64;
    let mut bytes = Vec::with_capacity((SIZE * SIZE * 4) as usize);
    for y in 0..SIZE {
        for x in 0..SIZE {
            let uv = bevy::math::Vec2::new(x as f32 + 0.5, y as f32 + 0.5) / SIZE as f32;
            let shade = if (x / 8 + y / 8) % 2 == 0 { 1.0 } else { 0.8 };
            let c = probe_texel(uv) * shade;
            let byte = |v: f32| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
            bytes.extend([byte(c.x), byte(c.y), byte(c.z), 255]);
        }
    }
    Texture::from_rgba8(SIZE, SIZE, &bytes)
}

/// The spot's cone in the spot exercise, degrees: inner, outer.
pub const SPOT_CONE_DEG: (f32, f32) = (9.0, 16.0);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercise::EXERCISES;

    /// A texture read flipped or with u and v swapped is another picture.
    #[test]
    fn the_grading_texture_changes_under_a_flip_or_a_swap() {
        let texture = grading_texture();
        let at = |u: f32, v: f32| {
            texture
                .sample(bevy::math::Vec2::new(u, v), TextureFilter::Nearest, 0.0)
                .value
                .truncate()
        };
        for (u, v) in [(0.2, 0.7), (0.6, 0.3), (0.9, 0.55)] {
            let here = at(u, v);
            for other in [
                at(1.0 - u, v),
                at(u, 1.0 - v),
                at(v, u),
                at(1.0 - u, 1.0 - v),
            ] {
                assert!((here - other).abs().max_element() > 0.05, "{u} {v}");
            }
        }
    }

    #[test]
    fn the_spot_cases_stand_at_more_than_one_distance() {
        let spot = crate::exercise::Exercise::get(7).unwrap();
        let mut distances: Vec<f32> = cases(spot)
            .iter()
            .map(|c| c.light_position.length())
            .collect();
        distances.sort_by(f32::total_cmp);
        distances.dedup_by(|a, b| (*a - *b).abs() < 0.01);
        assert_eq!(distances.len(), 3, "{distances:?}");
    }

    #[test]
    fn every_exercise_has_at_least_six_different_cases() {
        for exercise in &EXERCISES {
            let all = cases(exercise);
            assert!(all.len() >= 6);
            for (i, a) in all.iter().enumerate() {
                assert!(all[i + 1..].iter().all(|b| a != b), "{}", a.name);
            }
            assert!(all.iter().any(|c| c.sphere == COARSE));
            assert!(all.iter().any(|c| c.floor));
            assert!(
                all.iter()
                    .any(|c| c.ambient.is_some_and(|a| a != c.light_color))
            );
            assert!(
                all.iter()
                    .any(|c| c.light_position.z < 0.0 || exercise.spot)
            );
        }
    }
}
