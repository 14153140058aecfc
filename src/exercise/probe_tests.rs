//! The probes and the diagnosis on the CPU: a student's formula written out in Rust (apart from
//! `lighting.rs`), right, and then with one slip at a time. The right one has every property;
//! each slip breaks the property it is about, and the diagnosis's first finding is about it.

use bevy::math::{Vec2, Vec3};

use super::{
    Exercise,
    diagnosis::{Status, diagnose, term_status},
    probe::{
        Answers, Change, ConePlace, Input, ProbeInput, Property, PropertyId as Id, Term,
        probe_table, probe_texel, properties,
    },
};
use crate::text::Texts;

/// One slip a student makes.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Slip {
    None,
    RawNormal,
    LightReversed,
    LightNotNormalized,
    NoMaxDiffuse,
    NoMaxSpecular,
    ReflectL,
    ViewNotNormalized,
    ViewFromOrigin,
    Blinn,
    SquareDistance,
    NoDistance,
    AmbientUsesIp,
    NoKa,
    NoIp,
    NoColor,
    HalfExponent,
    FixedExponent,
    DiffuseTwice,
    SpecularInExercise2,
    NoCone,
    UnclampedCone,
    ConeOnAmbient,
    ConeOnPointLight,
    TexelFlippedU,
    TexelOnDiffuseOnly,
    Black,
    NotANumber,
}

/// The student's formula, as a student writes it (not `lighting.rs`), with `slip` made.
fn student(exercise: &Exercise, slip: Slip, input: &ProbeInput) -> Vec3 {
    let (f, l, m) = (&input.fragment, &input.light, &input.material);
    let n = if slip == Slip::RawNormal {
        f.normal
    } else {
        f.normal.normalize()
    };
    let to_light = l.position - f.position;
    let d = to_light.length();
    let lv = match slip {
        Slip::LightNotNormalized => to_light,
        Slip::LightReversed => -to_light / d,
        _ => to_light / d,
    };
    let v = match slip {
        Slip::ViewNotNormalized => f.view_position - f.position,
        Slip::ViewFromOrigin => f.view_position.normalize(),
        _ => (f.view_position - f.position).normalize(),
    };
    let r = if slip == Slip::ReflectL {
        lv - 2.0 * n.dot(lv) * n
    } else {
        2.0 * n.dot(lv) * n - lv
    };
    let falloff = match (
        exercise.attenuation != crate::lighting::Attenuation::None,
        slip,
    ) {
        (true, Slip::SquareDistance) => 1.0 / (d * d),
        (true, Slip::NoDistance) | (false, _) => 1.0,
        (true, _) => 1.0 / d,
    };
    let cos_theta = (-lv).dot(l.direction);
    let step = (cos_theta - l.cos_outer) / (l.cos_inner - l.cos_outer);
    let cone = match slip {
        Slip::NoCone => 1.0,
        Slip::UnclampedCone => step,
        _ if exercise.spot || slip == Slip::ConeOnPointLight => step.clamp(0.0, 1.0),
        _ => 1.0,
    };
    let ip = if slip == Slip::NoIp {
        Vec3::ONE
    } else {
        l.color
    };
    let ka = if slip == Slip::NoKa { 1.0 } else { m.ka };
    let ia = if slip == Slip::AmbientUsesIp {
        l.color
    } else {
        l.ambient
    };
    let ambient_cone = if slip == Slip::ConeOnAmbient {
        cone
    } else {
        1.0
    };
    let ambient = ka * ia * ambient_cone;
    let n_dot_l = if slip == Slip::NoMaxDiffuse {
        n.dot(lv)
    } else {
        n.dot(lv).max(0.0)
    };
    let kd = if slip == Slip::DiffuseTwice {
        2.0 * m.kd
    } else {
        m.kd
    };
    let diffuse = kd * n_dot_l * ip * falloff * cone;
    let highlight = match slip {
        Slip::Blinn => n.dot((lv + v).normalize()).max(0.0),
        Slip::NoMaxSpecular => v.dot(r),
        _ => v.dot(r).max(0.0),
    };
    let exponent = match slip {
        Slip::HalfExponent => m.shininess * 0.5,
        Slip::FixedExponent => 32.0,
        _ => m.shininess,
    };
    let specular = m.ks * highlight.powf(exponent) * ip * falloff * cone;
    let texel = |uv: Vec2| {
        if !exercise.textured {
            Vec3::ONE
        } else if slip == Slip::TexelFlippedU {
            probe_texel(Vec2::new(1.0 - uv.x, uv.y))
        } else {
            probe_texel(uv)
        }
    };
    let c = if slip == Slip::NoColor {
        Vec3::ONE
    } else {
        m.color
    };
    let t = texel(f.uv);
    let mut total = Vec3::ZERO;
    if exercise.terms.ambient {
        let t = if slip == Slip::TexelOnDiffuseOnly {
            Vec3::ONE
        } else {
            t
        };
        total += ambient * c * t;
    }
    if exercise.terms.diffuse {
        total += diffuse * c * t;
    }
    if exercise.terms.specular || slip == Slip::SpecularInExercise2 {
        let t = if slip == Slip::TexelOnDiffuseOnly {
            Vec3::ONE
        } else {
            t
        };
        total += specular * c * t;
    }
    match slip {
        Slip::Black => Vec3::ZERO,
        // 0 / 0, as a student's normalize() of a zero vector gives on the GPU.
        Slip::NotANumber => total * f32::NAN,
        _ => total,
    }
}

/// The properties that fail, the diagnosis's findings (what each explains) and its message, for
/// `slip` in exercise `number`.
fn probed(number: u32, slip: Slip) -> (Vec<Property>, Vec<Vec<Id>>, String) {
    let exercise = Exercise::get(number).unwrap();
    let table = probe_table(exercise);
    let yours: Vec<Vec3> = table
        .entries
        .iter()
        .map(|(_, input)| student(exercise, slip, input))
        .collect();
    let answers = Answers::new(exercise, &table, &yours);
    let mut measured = properties(exercise, &answers);
    let diagnosis = diagnose(exercise, &answers, &mut measured, &Texts::default());
    let failing = measured.into_iter().filter(|p| !p.pass).collect();
    let (explains, message) = diagnosis.map_or((Vec::new(), String::new()), |d| {
        (
            d.findings.into_iter().map(|f| f.explains).collect(),
            d.message,
        )
    });
    (failing, explains, message)
}

/// Every probe is read: a wrong answer to it alone (brighter, or black) fails the property its
/// [`Probe::read_by`](super::probe::Probe::read_by) names, in every exercise.
#[test]
fn every_probe_is_read_by_the_property_it_names() {
    let mut unread = Vec::new();
    for exercise in &super::EXERCISES {
        let table = probe_table(exercise);
        let right: Vec<Vec3> = (table.entries.iter())
            .map(|(_, input)| super::probe::expected(exercise, input))
            .collect();
        for (i, (probe, _)) in table.entries.iter().enumerate() {
            let id = probe.read_by(exercise);
            let fails = [|v: Vec3| v + 0.5, |_| Vec3::ZERO].iter().any(|wrong| {
                let mut yours = right.clone();
                yours[i] = wrong(yours[i]);
                let answers = Answers::new(exercise, &table, &yours);
                let measured = properties(exercise, &answers);
                measured.iter().any(|p| p.id == id && !p.pass)
            });
            if !fails {
                unread.push(format!("{}: {} ({id})", exercise.number, probe.name()));
            }
        }
    }
    assert!(
        unread.is_empty(),
        "probes their property does not read: {unread:#?}"
    );
}

/// Every property id reads back from its name (`--json`, `--from`).
#[test]
fn property_ids_read_back_from_their_names() {
    for exercise in &super::EXERCISES {
        let table = probe_table(exercise);
        for (probe, _) in &table.entries {
            for id in [probe.read_by(exercise), Id::Disagrees(*probe)] {
                assert_eq!(id.to_string().parse::<Id>(), Ok(id));
            }
        }
    }
    assert!("diffuse.nonsense".parse::<Id>().is_err());
}

#[test]
fn a_right_formula_has_every_property_in_every_exercise() {
    for exercise in &super::EXERCISES {
        let (failing, explains, message) = probed(exercise.number, Slip::None);
        assert!(failing.is_empty(), "{}: {failing:?}", exercise.number);
        assert!(explains.is_empty() && message.is_empty(), "{message}");
    }
}

/// Each slip, the exercise it is made in and the property it breaks.
const SLIPS: &[(Slip, u32, Id)] = &[
    (
        Slip::RawNormal,
        4,
        Id::Changed(Term::Diffuse, Change::LongNormal),
    ),
    (Slip::LightReversed, 4, Id::DiffuseBehind),
    (Slip::LightNotNormalized, 4, Id::Distance(Term::Diffuse)),
    (Slip::LightNotNormalized, 2, Id::Distance(Term::Diffuse)),
    (Slip::NoMaxDiffuse, 4, Id::DiffuseBehind),
    (Slip::NoMaxSpecular, 3, Id::SpecularBehind),
    (Slip::ReflectL, 3, Id::SpecularBehind),
    (
        Slip::ViewNotNormalized,
        4,
        Id::Changed(Term::Specular, Change::CameraBack),
    ),
    (
        Slip::ViewFromOrigin,
        4,
        Id::Changed(Term::Specular, Change::Moved),
    ),
    (Slip::Blinn, 4, Id::SpecularExponent),
    (Slip::SquareDistance, 4, Id::Distance(Term::Diffuse)),
    (Slip::NoDistance, 4, Id::Distance(Term::Specular)),
    (
        Slip::AmbientUsesIp,
        1,
        Id::Follows(Term::Ambient, Input::Ip),
    ),
    (Slip::NoKa, 4, Id::Follows(Term::Ambient, Input::Ka)),
    (Slip::NoIp, 4, Id::Follows(Term::Diffuse, Input::Ip)),
    (
        Slip::NoColor,
        2,
        Id::Follows(Term::Diffuse, Input::ColorRed),
    ),
    (Slip::HalfExponent, 3, Id::SpecularExponent),
    (Slip::FixedExponent, 7, Id::SpecularExponent),
    (Slip::DiffuseTwice, 4, Id::Value(Term::Diffuse)),
    (Slip::SpecularInExercise2, 2, Id::Absent(Term::Specular)),
    (Slip::NoCone, 7, Id::Cone(ConePlace::Outside)),
    (Slip::UnclampedCone, 7, Id::Cone(ConePlace::Inside)),
    (Slip::ConeOnAmbient, 7, Id::AmbientCone),
    (
        Slip::ConeOnPointLight,
        4,
        Id::Changed(Term::Diffuse, Change::SpotInputs),
    ),
    (Slip::TexelFlippedU, 6, Id::Texture(Term::Diffuse, false)),
    (
        Slip::TexelOnDiffuseOnly,
        6,
        Id::Texture(Term::Ambient, false),
    ),
];

/// Each slip breaks its property, and the diagnosis says what that property measured (its
/// sentence is the measurement, the values in it), naming no cause: no repair was run here.
#[test]
fn each_slip_breaks_its_property_and_is_measured() {
    let mut wrong = Vec::new();
    for (slip, number, id) in SLIPS {
        let (failing, explains, message) = probed(*number, *slip);
        let Some(property) = failing.iter().find(|p| p.id == *id) else {
            let ids: Vec<String> = failing.iter().map(|p| p.id.to_string()).collect();
            wrong.push(format!(
                "{slip:?} in {number}: {id} holds; failing: {ids:?}"
            ));
            continue;
        };
        if !explains.iter().flatten().any(|e| e == id) {
            wrong.push(format!("{slip:?} in {number}: {id} is not said: {message}"));
        }
        let shows_a_value = property.message.chars().any(|c| c.is_ascii_digit());
        if property.message.is_empty() || !shows_a_value {
            wrong.push(format!(
                "{slip:?} in {number}: {id}: '{}'",
                property.message
            ));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn the_starter_is_told_to_write_the_formula() {
    let (_, _, message) = probed(4, Slip::Black);
    assert!(
        message.starts_with("Your function returns black"),
        "{message}"
    );
}

#[test]
fn a_value_that_is_not_a_number_is_said_so() {
    let (failing, _, message) = probed(4, Slip::NotANumber);
    assert!(message.contains("not a number"), "{failing:?} {message}");
}

#[test]
fn the_terms_status_says_what_is_missing_and_what_is_wrong() {
    let exercise = Exercise::get(4).unwrap();
    let status_of = |slip| {
        let table = probe_table(exercise);
        let yours: Vec<Vec3> = table
            .entries
            .iter()
            .map(|(_, input)| student(exercise, slip, input))
            .collect();
        let answers = Answers::new(exercise, &table, &yours);
        term_status(exercise, &properties(exercise, &answers))
    };
    let right = status_of(Slip::None);
    assert_eq!(
        (right.ambient, right.cone, right.texture),
        (Status::Right, Status::NotAsked, Status::NotAsked)
    );
    assert_eq!(status_of(Slip::NoDistance).distance, Status::Missing);
    assert_eq!(status_of(Slip::DiffuseTwice).diffuse, Status::Wrong);
}
