//! The grader's cases: the probe sphere fine and coarse, a light near the surface and one far
//! away, a light behind the object, shininess 1 and 128, a non-white light on a coloured
//! object, several camera positions; for the texture exercise each case alternately nearest
//! and linear, for the spot a cone whose edge crosses the sphere. The same for every student,
//! so a class is graded alike.

use bevy::math::{UVec2, Vec3};

use super::Exercise;
use crate::{lighting::SurfaceCoefficients, texture::TextureFilter};

/// One view the student's formula is checked in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Case {
    /// Its name in the table.
    pub name: &'static str,
    /// The camera's position, looking at the sphere's centre (the origin).
    pub camera: Vec3,
    /// The light's position.
    pub light_position: Vec3,
    /// The light's colour (its `Ia` too).
    pub light_color: Vec3,
    /// The light's intensity (`Ip = colour × intensity`).
    pub intensity: f32,
    /// The sphere's material.
    pub surface: SurfaceCoefficients,
    /// The UV sphere's sectors and stacks.
    pub sphere: UVec2,
    /// A flat floor (a subdivided square in the plane y = 0) instead of the sphere.
    pub floor: bool,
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
        intensity: bright(1.0),
        surface: SURFACE,
        sphere: FINE,
        floor: false,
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
            name: "a floor seen at a slant",
            floor: true,
            camera: Vec3::new(0.0, 1.1, 2.6),
            light_position: Vec3::new(0.4, 1.0, -0.6),
            intensity: bright(1.2),
            ..base
        },
    ];
    if exercise.spot {
        // The spot stands in front, aimed at the centre; its cone's edge crosses the sphere.
        for case in &mut all {
            case.light_position = case.light_position.normalize() * 3.0;
            case.intensity = 3.5;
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
            ..cases(exercise)[0]
        })
    }
}

/// The spot's cone in the spot exercise, degrees: inner, outer.
pub const SPOT_CONE_DEG: (f32, f32) = (9.0, 16.0);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercise::EXERCISES;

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
                    .any(|c| c.light_position.z < 0.0 || exercise.spot)
            );
        }
    }
}
