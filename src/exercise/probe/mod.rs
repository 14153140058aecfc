//! Probing the student's function (labs.md §11): the grader calls `shade` (or `vertex_color`)
//! on inputs written out to isolate one thing at a time — one term alone, one input halved, the
//! light moved along its ray, the normal made longer, the camera moved back — and holds each
//! answer to the course's formula ([`crate::lighting`]) on the same inputs. Each comparison is
//! a [`Property`]; [`super::diagnosis`] turns the failing ones into the sentences a student
//! reads.
//!
//! This module is the CPU side: the inputs ([`ProbeInput`]), the table of probes of an
//! exercise ([`probe_table`], each a [`Probe`]) and the properties measured from the answers
//! ([`properties`], each a [`PropertyId`]), one file per family of the formula. Every probe is
//! read by a property ([`Probe::read_by`]). The GPU side, which runs the student's own function
//! on the table, is [`super::gpu_probe`].

mod cone;
mod diffuse;
mod input;
mod property;
mod specular;
mod table;
mod terms;

use bevy::math::{Vec2, Vec3};
use serde::{Deserialize, Serialize};

pub use input::{FragmentInput, GPU_FLOATS, LightInput, MaterialInput, ProbeInput};
pub use property::{Answers, ConePlace, Property, PropertyId, agrees, close};
pub use table::{
    CONE_STEPS, Change, FALLOFF_DEG, Input, Probe, ProbeTable, SCAN_DEG, SHININESS, base_input,
    only, probe_table,
};

use super::{EXERCISES, Exercise};
use crate::lighting::{
    LightKind, LightSample, LightingOptions, PhongTerms, SpecularModel, SurfaceCoefficients,
    phong_terms_with,
};
use property::{arr, close3};

/// The texture the probes' `texel` reads: a smooth picture that no flip of u or v, and no swap
/// of the two, leaves as it is. The probe shader's `texel` is the same expression.
pub fn probe_texel(uv: Vec2) -> Vec3 {
    Vec3::new(
        0.3 + 0.6 * uv.x,
        0.35 + 0.55 * uv.y,
        0.9 - 0.35 * uv.x - 0.25 * uv.y,
    )
}

/// [`probe_texel`] in WGSL.
pub const PROBE_TEXEL_WGSL: &str =
    "vec3(0.3 + 0.6 * uv.x, 0.35 + 0.55 * uv.y, 0.9 - 0.35 * uv.x - 0.25 * uv.y)";

/// One of the formula's terms.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Term {
    /// `Ka·Ia`.
    Ambient,
    /// `Kd·max(N·L, 0)·Ip`.
    Diffuse,
    /// `Ks·max(V·R, 0)^n·Ip`.
    Specular,
}

impl Term {
    /// The three, in the formula's order.
    pub const ALL: [Term; 3] = [Term::Ambient, Term::Diffuse, Term::Specular];

    /// Its name in ids and `--json`.
    pub fn name(self) -> &'static str {
        match self {
            Term::Ambient => "ambient",
            Term::Diffuse => "diffuse",
            Term::Specular => "specular",
        }
    }

    /// Whether `exercise` asks for it.
    pub fn asked(self, exercise: &Exercise) -> bool {
        match self {
            Term::Ambient => exercise.terms.ambient,
            Term::Diffuse => exercise.terms.diffuse,
            Term::Specular => exercise.terms.specular,
        }
    }
}

/// The course's formula for `exercise` on `input`: `I ⊙ C` before the clamp, with the
/// exercise's terms, distance factor and light kind (`C = texel(uv) ⊙ colour` when textured).
pub fn expected(exercise: &Exercise, input: &ProbeInput) -> Vec3 {
    expected_with(exercise, input, SpecularModel::Phong, exercise.textured)
}

/// [`expected`] with another specular model, and with or without the texel (for naming what
/// a student wrote instead).
pub fn expected_with(
    exercise: &Exercise,
    input: &ProbeInput,
    specular_model: SpecularModel,
    textured: bool,
) -> Vec3 {
    let options = LightingOptions {
        specular_model,
        ..exercise.terms
    };
    let (terms, color) = formula_terms(exercise, input, specular_model, textured);
    terms.intensity_with(&options) * color
}

/// The course's formula's parts for `exercise` on `input` (N, L, V, R, d, each term, …) and
/// the colour C they are multiplied by.
pub fn formula_terms(
    exercise: &Exercise,
    input: &ProbeInput,
    specular_model: SpecularModel,
    textured: bool,
) -> (PhongTerms, Vec3) {
    let (f, l, m) = (&input.fragment, &input.light, &input.material);
    let color = if textured {
        probe_texel(f.uv) * m.color
    } else {
        m.color
    };
    let surface = SurfaceCoefficients {
        color,
        ka: m.ka,
        kd: m.kd,
        ks: m.ks,
        shininess: m.shininess,
    };
    let kind = if exercise.spot {
        LightKind::Spot {
            direction: l.direction,
            inner_deg: l.cos_inner.clamp(-1.0, 1.0).acos().to_degrees(),
            outer_deg: l.cos_outer.clamp(-1.0, 1.0).acos().to_degrees(),
        }
    } else {
        LightKind::Point
    };
    let light = LightSample {
        position: l.position,
        radiance: l.color,
        ambient: l.ambient,
        attenuation: exercise.attenuation,
        kind,
    };
    let options = LightingOptions {
        specular_model,
        ..exercise.terms
    };
    let terms = phong_terms_with(
        &options,
        &surface,
        &light,
        f.position,
        f.normal,
        f.view_position - f.position,
    );
    (terms, color)
}

/// [`expected`] with Blinn's specular term `max(N·H, 0)^n` (to recognise it in an answer).
pub fn expected_blinn(exercise: &Exercise, input: &ProbeInput) -> Vec3 {
    expected_with(
        exercise,
        input,
        SpecularModel::BlinnPhong,
        exercise.textured,
    )
}

/// A term's value too small to measure a ratio or an exponent on.
const TINY: f32 = 1e-4;

/// Every property of `exercise` measured from `answers`, the most basic first. A property that
/// cannot be measured (the term is black or not a number there) is left out: the property that
/// says so explains it.
pub fn properties(exercise: &Exercise, answers: &Answers) -> Vec<Property> {
    let mut out = Vec::new();
    let same = |probe: Probe, id: PropertyId, out: &mut Vec<Property>| {
        if let Some((y, e)) = answers.get(probe) {
            out.push(Property::new(id, close3(y, e), arr(y), arr(e)));
        }
    };
    for term in Term::ALL {
        terms::term_properties(exercise, answers, term, &mut out);
    }
    if exercise.terms.diffuse {
        diffuse::diffuse_properties(answers, &mut out);
    }
    if exercise.terms.specular {
        specular::specular_properties(answers, &mut out);
    }
    if exercise.spot {
        cone::cone_properties(answers, &mut out);
    }
    same(Probe::Base, PropertyId::FormulaValue, &mut out);
    if let Some((y, e)) = answers.get(Probe::Bright) {
        // As the pixel has them: compared after the clamp.
        let shown = |v: Vec3| arr(v.clamp(Vec3::ZERO, Vec3::ONE));
        out.push(Property::new(
            PropertyId::FormulaBright,
            agrees(y, e),
            shown(y),
            shown(e),
        ));
    }
    // A probe that disagrees where every property holds is said as it is.
    if out.iter().all(|p| p.pass) {
        for (probe, y, e) in answers.all().filter(|(_, y, e)| !agrees(*y, *e)) {
            let id = PropertyId::Disagrees(probe);
            out.push(Property::new(id, false, arr(y), arr(e)));
        }
    }
    out.insert(0, coefficients_zero(answers));
    out
}

/// Every coefficient 0 leaves black, wherever the light is.
fn coefficients_zero(answers: &Answers) -> Property {
    let probes = [Probe::NoCoefficients, Probe::NoCoefficientsAngle60];
    let answered = probes.into_iter().filter_map(|probe| answers.get(probe));
    let mut worst = (Vec3::ZERO, Vec3::ZERO);
    let mut black = true;
    for (y, e) in answered {
        if !(y.is_finite() && close3(y, e)) {
            (black, worst) = (false, (y, e));
            break;
        }
    }
    Property::new(
        PropertyId::CoefficientsZero,
        black,
        arr(worst.0),
        arr(worst.1),
    )
}

impl Probe {
    /// The property that reads this probe in `exercise` (a test holds that a wrong answer to
    /// the probe alone fails it): each new probe must say what measures it.
    pub fn read_by(self, exercise: &Exercise) -> PropertyId {
        use {PropertyId as Id, Term::*};
        if let Some(term) = self.term()
            && !term.asked(exercise)
        {
            return Id::Absent(term);
        }
        match self {
            Probe::Base => Id::FormulaValue,
            Probe::Alone(term) => Id::Value(term),
            Probe::Half(term, input) => Id::Follows(term, input),
            Probe::Far(term) => Id::Distance(term),
            Probe::Changed(term, change) => Id::Changed(term, change),
            Probe::Uv2(term) => Id::Texture(term, true),
            Probe::DiffuseAngle60 => Id::DiffuseCosine,
            Probe::DiffuseBehind => Id::DiffuseBehind,
            Probe::SpecularPeak => Id::SpecularPeak,
            Probe::SpecularOff | Probe::SpecularPeakHalfN | Probe::SpecularOffHalfN => {
                Id::SpecularExponent
            }
            Probe::SpecularBehind => Id::SpecularBehind,
            Probe::SpecularLightBehind => Id::SpecularLightBehind,
            Probe::SpecularLowShininess => Id::SpecularLowShininess,
            Probe::SpecularScan(_) => Id::SpecularDirection,
            Probe::Bright => Id::FormulaBright,
            Probe::NoCoefficients | Probe::NoCoefficientsAngle60 => Id::CoefficientsZero,
            Probe::ConeInside(Diffuse) => Id::Cone(ConePlace::Inside),
            Probe::ConeOutside(Diffuse) => Id::Cone(ConePlace::Outside),
            Probe::ConeAway(Diffuse) => Id::Cone(ConePlace::Away),
            Probe::ConeStep(Diffuse, _) => Id::Cone(ConePlace::Between),
            Probe::ConeInside(Ambient)
            | Probe::ConeOutside(Ambient)
            | Probe::ConeAway(Ambient)
            | Probe::ConeStep(Ambient, _) => Id::AmbientCone,
            Probe::ConeInside(Specular)
            | Probe::ConeOutside(Specular)
            | Probe::ConeAway(Specular)
            | Probe::ConeStep(Specular, _) => Id::ConeSpecular,
        }
    }
}
