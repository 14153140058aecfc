//! The measurements in words: what a failing property measured, the change the probe made,
//! the student's value and the formula's. A measurement names no cause.

use crate::{
    exercise::{
        Exercise,
        probe::{
            Change, ConePlace, FALLOFF_DEG, Input, Property, PropertyId as Id, SHININESS, Term,
        },
    },
    lighting::Attenuation,
    text::Texts,
    text_id,
};

/// The name of a part of the formula (`Property::term`) in the interface language.
pub(super) fn part_name(texts: &Texts, part: &str) -> String {
    let id = match part {
        "ambient" => text_id!("part.ambient"),
        "diffuse" => text_id!("part.diffuse"),
        "specular" => text_id!("part.specular"),
        "distance" => text_id!("part.distance"),
        "cone" => text_id!("part.cone"),
        "texture" => text_id!("part.texture"),
        _ => text_id!("part.formula"),
    };
    texts.get(id).to_string()
}

fn term_name(texts: &Texts, term: Term) -> String {
    let id = match term {
        Term::Ambient => text_id!("term.name.ambient"),
        Term::Diffuse => text_id!("term.name.diffuse"),
        Term::Specular => text_id!("term.name.specular"),
    };
    texts.get(id).to_string()
}

/// The formula of a term, in the contract's names, for `exercise`.
fn term_formula(texts: &Texts, exercise: &Exercise, term: Term) -> String {
    let over_d = if exercise.attenuation == Attenuation::None {
        ""
    } else {
        " / d"
    };
    let cone = if exercise.spot { " · cone" } else { "" };
    match term {
        Term::Ambient => texts.get(text_id!("probe.formula.ambient")).to_string(),
        Term::Diffuse => texts.fill(text_id!("probe.formula.diffuse"), &[&over_d, &cone]),
        Term::Specular => texts.fill(text_id!("probe.formula.specular"), &[&over_d, &cone]),
    }
}

fn input_name(texts: &Texts, input: Input) -> String {
    let id = match input {
        Input::Ka => text_id!("probe.input.ka"),
        Input::Kd => text_id!("probe.input.kd"),
        Input::Ks => text_id!("probe.input.ks"),
        Input::Ia => text_id!("probe.input.ia"),
        Input::Ip => text_id!("probe.input.ip"),
        Input::ColorRed => text_id!("probe.input.color"),
    };
    texts.get(id).to_string()
}

/// What the probes measured for `property`, as a measurement: the change made, the student's
/// value and the formula's. It names no cause.
pub fn measurement(texts: &Texts, exercise: &Exercise, property: &Property) -> String {
    let (y, e) = (&property.yours, &property.expected);
    let pair = |id: &str| texts.fill(id, &[&show(y), &show(e)]);
    let ratio =
        |id: &str, term: Term| texts.fill(id, &[&term_name(texts, term), &show(y), &show(e)]);
    match property.id {
        Id::CoefficientsZero => pair(text_id!("measure.zero")),
        Id::FormulaValue => pair(text_id!("measure.formula_value")),
        Id::FormulaBright => pair(text_id!("measure.bright")),
        Id::SpecularLightBehind => pair(text_id!("measure.light_behind")),
        Id::SpecularLowShininess => pair(text_id!("measure.low_shininess")),
        Id::Texture(term, elsewhere) => {
            let uv = if elsewhere {
                "(0.75, 0.3)"
            } else {
                "(0.2, 0.7)"
            };
            let term = term_name(texts, term);
            texts.fill(
                text_id!("measure.texture"),
                &[&term, &uv, &show(y), &show(e)],
            )
        }
        Id::ConeSpecular => pair(text_id!("measure.cone_specular")),
        Id::Cone(place) => {
            let at = texts.get(match place {
                ConePlace::Inside => text_id!("measure.cone.inside"),
                ConePlace::Outside => text_id!("measure.cone.outside"),
                ConePlace::Away => text_id!("measure.cone.away"),
                ConePlace::Between => text_id!("measure.cone.between"),
            });
            texts.fill(text_id!("measure.cone"), &[&at, &show(y), &show(e)])
        }
        Id::Present(term) => texts.fill(
            text_id!("measure.present"),
            &[
                &term_name(texts, term),
                &show(e),
                &term_formula(texts, exercise, term),
            ],
        ),
        Id::Absent(term) => texts.fill(
            text_id!("measure.absent"),
            &[&term_name(texts, term), &show(y), &exercise.number],
        ),
        Id::Value(term) => texts.fill(
            text_id!("measure.value"),
            &[
                &term_name(texts, term),
                &show(y),
                &show(e),
                &term_formula(texts, exercise, term),
            ],
        ),
        Id::Follows(term, input) => texts.fill(
            text_id!("measure.follows"),
            &[
                &term_name(texts, term),
                &input_name(texts, input),
                &show(y),
                &show(e),
            ],
        ),
        Id::Distance(term) => texts.fill(
            text_id!("measure.distance"),
            &[
                &term_name(texts, term),
                &format!("{:.2}", y[0]),
                &format!("{:.0}", e[0]),
            ],
        ),
        Id::Changed(term, change) => ratio(
            match change {
                Change::LongNormal => text_id!("measure.normal_length"),
                Change::CameraBack => text_id!("measure.camera_distance"),
                Change::Moved => text_id!("measure.moved"),
                Change::CameraAtOrigin => text_id!("measure.camera_at_origin"),
                Change::Near => text_id!("measure.nearer"),
                Change::Close => text_id!("measure.near_light"),
                Change::SpotInputs => text_id!("measure.spot_inputs"),
            },
            term,
        ),
        Id::AmbientCone => pair(text_id!("measure.ambient_cone")),
        Id::DiffuseCosine => pair(text_id!("measure.cosine")),
        Id::DiffuseBehind => pair(text_id!("measure.diffuse_behind")),
        Id::SpecularPeak => pair(text_id!("measure.specular_peak")),
        Id::SpecularBehind => pair(text_id!("measure.specular_behind")),
        Id::SpecularCameraBlind => texts.fill(
            text_id!("measure.camera_blind"),
            &[&show(y), &format!("{:.0}", e[0])],
        ),
        Id::SpecularDirection => texts.fill(
            text_id!("measure.specular_direction"),
            &[&format!("{:.0}", y[0]), &format!("{:.0}", e[0])],
        ),
        Id::SpecularExponent => texts.fill(
            text_id!("measure.specular_exponent"),
            &[
                &FALLOFF_DEG,
                &SHININESS,
                &format!("{:.1}", y[0]),
                &format!("{:.0}", e[0]),
                &(SHININESS * 0.5),
                &format!("{:.1}", y[1]),
                &format!("{:.0}", e[1]),
            ],
        ),
        Id::Disagrees(probe) => texts.fill(
            text_id!("measure.other"),
            &[&probe.name(), &show(y), &show(e)],
        ),
    }
}

/// `v` as the student reads it: `(0.123, 0.456, 0.789)`.
pub(super) fn show(v: &[f32]) -> String {
    let parts: Vec<String> = v.iter().map(|x| format!("{x:.3}")).collect();
    if parts.len() == 1 {
        parts[0].clone()
    } else {
        format!("({})", parts.join(", "))
    }
}
