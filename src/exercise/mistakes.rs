//! The catalogue of the usual mistakes (labs.md §10's list, as the product documents it): each
//! is a way of getting the formula wrong, written as the reference formula with that one
//! change. The grader draws every mistake that applies to an exercise beside the student's
//! file and names the one the student's image matches; a [`Basis`] image of each term alone
//! lets it say which term is off where none does.

use super::Exercise;
use crate::text_id;

/// A known mistake.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Mistake {
    /// `L = FragPos − lightPos`.
    LightReversed,
    /// `dot(N, L)` without `max(·, 0)`.
    NoMaxDiffuse,
    /// `dot(V, R)` without `max(·, 0)`.
    NoMaxSpecular,
    /// `V·R` negated: `reflect(L, N)`, or `V = FragPos − viewPos` — one image, as
    /// `V·reflect(L, N) = −V·R = (−V)·R`.
    ReflectionReversed,
    /// The interpolated normal used as it is.
    NotNormalized,
    /// `1/d²`.
    InverseSquare,
    /// No `1/d` where it is due.
    NoDistance,
    /// `1/d` where exercises 2 and 3 have none.
    UnwantedDistance,
    /// Blinn's `N·H` for the lecture's `V·R`.
    Blinn,
    /// `Ka` left out.
    NoKa,
    /// `Kd` left out.
    NoKd,
    /// `Ks` left out.
    NoKs,
    /// `Ia` left out.
    NoIa,
    /// `Ip` left out.
    NoIp,
    /// The object's colour not multiplied in.
    NoColor,
    /// The ambient term left out.
    NoAmbient,
    /// The diffuse term left out.
    NoDiffuse,
    /// The specular term left out.
    NoSpecular,
    /// Exercise 5 per pixel.
    PerPixel,
    /// Exercise 6 without the texel.
    NoTexel,
    /// Exercise 7 without the cone factor.
    NoCone,
    /// Exercise 7 with the cone on the ambient term too.
    ConeOnAmbient,
}

use Mistake::*;

/// Every mistake, in the order the grader tries them.
pub const MISTAKES: [Mistake; 22] = [
    LightReversed,
    NoMaxDiffuse,
    NoMaxSpecular,
    ReflectionReversed,
    NotNormalized,
    InverseSquare,
    NoDistance,
    UnwantedDistance,
    Blinn,
    NoKa,
    NoKd,
    NoKs,
    NoIa,
    NoIp,
    NoColor,
    NoAmbient,
    NoDiffuse,
    NoSpecular,
    PerPixel,
    NoTexel,
    NoCone,
    ConeOnAmbient,
];

impl Mistake {
    /// Its name in `--json` (`light_reversed`, …).
    pub fn id(self) -> &'static str {
        self.message().trim_start_matches("mistake.")
    }

    /// The text id of what the grader says: the mistake and where to look.
    pub fn message(self) -> &'static str {
        match self {
            LightReversed => text_id!("mistake.light_reversed"),
            NoMaxDiffuse => text_id!("mistake.no_max_diffuse"),
            NoMaxSpecular => text_id!("mistake.no_max_specular"),
            ReflectionReversed => text_id!("mistake.reflection_reversed"),
            NotNormalized => text_id!("mistake.not_normalized"),
            InverseSquare => text_id!("mistake.inverse_square"),
            NoDistance => text_id!("mistake.no_distance"),
            UnwantedDistance => text_id!("mistake.unwanted_distance"),
            Blinn => text_id!("mistake.blinn"),
            NoKa => text_id!("mistake.no_ka"),
            NoKd => text_id!("mistake.no_kd"),
            NoKs => text_id!("mistake.no_ks"),
            NoIa => text_id!("mistake.no_ia"),
            NoIp => text_id!("mistake.no_ip"),
            NoColor => text_id!("mistake.no_color"),
            NoAmbient => text_id!("mistake.no_ambient"),
            NoDiffuse => text_id!("mistake.no_diffuse"),
            NoSpecular => text_id!("mistake.no_specular"),
            PerPixel => text_id!("mistake.per_pixel"),
            NoTexel => text_id!("mistake.no_texel"),
            NoCone => text_id!("mistake.no_cone"),
            ConeOnAmbient => text_id!("mistake.cone_on_ambient"),
        }
    }

    /// Whether the mistake can be made in `exercise` (and looks different from its answer).
    pub fn applies_to(self, exercise: &Exercise) -> bool {
        let n = exercise.number;
        let distance = exercise.attenuation != crate::lighting::Attenuation::None;
        match self {
            NoKa | NoIa | NoColor => true,
            // At a vertex the normal is the mesh's own, unit length.
            NotNormalized => {
                n >= 2 && exercise.stage == crate::material::student::StudentStage::Fragment
            }
            LightReversed | NoMaxDiffuse | NoKd | NoIp | NoAmbient | NoDiffuse => n >= 2,
            NoMaxSpecular | ReflectionReversed | Blinn | NoKs | NoSpecular => n >= 3,
            InverseSquare | NoDistance => distance,
            UnwantedDistance => (2..=3).contains(&n),
            PerPixel => n == 5,
            NoTexel => exercise.textured,
            NoCone | ConeOnAmbient => exercise.spot,
        }
    }
}

/// The images the grader fits a difference to where no mistake matches: each term alone, and
/// the object's coverage (which pixels are the object's).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Basis {
    /// `Ka·Ia ⊙ C`.
    Ambient,
    /// The diffuse term ⊙ C.
    Diffuse,
    /// The specular term ⊙ C.
    Specular,
    /// White wherever the object is.
    Coverage,
}

/// The formula's pieces, each as the reference writes it or as a mistake does.
struct Pieces {
    n: &'static str,
    l: &'static str,
    v: &'static str,
    r: &'static str,
    falloff: &'static str,
    cone: &'static str,
    ambient: &'static str,
    kd: &'static str,
    ks: &'static str,
    ip: &'static str,
    n_dot_l: &'static str,
    v_dot_r: &'static str,
    color: &'static str,
    terms: String,
}

/// The exercise's formula in WGSL against the contract, with `mistake` made (none: the
/// reference), or one basis image of it; the function is the exercise's (a per-pixel
/// `shade` for [`Mistake::PerPixel`]).
pub fn formula_source(
    exercise: &Exercise,
    mistake: Option<Mistake>,
    basis: Option<Basis>,
) -> String {
    let distance = exercise.attenuation != crate::lighting::Attenuation::None;
    let t = exercise.terms;
    let on: Vec<&str> = [
        (t.ambient, "ambient"),
        (t.diffuse, "diffuse"),
        (t.specular, "specular"),
    ]
    .into_iter()
    .filter(|(on, _)| *on)
    .map(|(_, name)| name)
    .collect();
    let mut p = Pieces {
        n: "normalize(fragment.normal)",
        l: "to_light / d",
        v: "normalize(fragment.view_position - fragment.position)",
        r: "reflect(-l, n)",
        falloff: if distance { "1.0 / d" } else { "1.0" },
        cone: if exercise.spot {
            "clamp((dot(-l, light.direction) - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0)"
        } else {
            "1.0"
        },
        ambient: "material.ka * light.ambient",
        kd: "material.kd",
        ks: "material.ks",
        ip: "light.color",
        n_dot_l: "max(dot(n, l), 0.0)",
        v_dot_r: "max(dot(v, r), 0.0)",
        color: if exercise.textured {
            "texel(fragment.uv) * material.color"
        } else {
            "material.color"
        },
        terms: on.join(" + "),
    };
    let without = |p: &Pieces, term: &str| {
        let kept: Vec<&str> = p.terms.split(" + ").filter(|t| *t != term).collect();
        if kept.is_empty() {
            "vec3(0.0)".to_string()
        } else {
            kept.join(" + ")
        }
    };
    match mistake {
        None | Some(PerPixel) => {}
        Some(LightReversed) => p.l = "-to_light / d",
        Some(NoMaxDiffuse) => p.n_dot_l = "dot(n, l)",
        Some(NoMaxSpecular) => p.v_dot_r = "dot(v, r)",
        Some(ReflectionReversed) => p.r = "reflect(l, n)",
        Some(NotNormalized) => p.n = "fragment.normal",
        Some(InverseSquare) => p.falloff = "1.0 / (d * d)",
        Some(NoDistance) => p.falloff = "1.0",
        Some(UnwantedDistance) => p.falloff = "1.0 / d",
        Some(Blinn) => p.v_dot_r = "max(dot(n, normalize(l + v)), 0.0)",
        Some(NoKa) => p.ambient = "light.ambient",
        Some(NoKd) => p.kd = "1.0",
        Some(NoKs) => p.ks = "1.0",
        Some(NoIa) => p.ambient = "vec3(material.ka)",
        Some(NoIp) => p.ip = "vec3(1.0)",
        Some(NoColor) => {
            p.color = if exercise.textured {
                "texel(fragment.uv)"
            } else {
                "vec3(1.0)"
            }
        }
        Some(NoAmbient) => p.terms = without(&p, "ambient"),
        Some(NoDiffuse) => p.terms = without(&p, "diffuse"),
        Some(NoSpecular) => p.terms = without(&p, "specular"),
        Some(NoTexel) => p.color = "material.color",
        Some(NoCone) => p.cone = "1.0",
        Some(ConeOnAmbient) => p.ambient = "material.ka * light.ambient * cone",
    }
    match basis {
        None => {}
        Some(Basis::Ambient) => p.terms = "ambient".into(),
        Some(Basis::Diffuse) => p.terms = "diffuse".into(),
        Some(Basis::Specular) => p.terms = "specular".into(),
        Some(Basis::Coverage) => {
            p.terms = "vec3(1.0)".into();
            p.color = "vec3(1.0)";
        }
    }
    let (function, input) = match (exercise.stage, mistake) {
        (crate::material::student::StudentStage::Vertex, m) if m != Some(PerPixel) => {
            ("vertex_color", "fragment")
        }
        _ => ("shade", "fragment"),
    };
    format!(
        "#import phong_lab::exercise::{{Fragment, Light, Material, texel}}\n\
         \n\
         fn {function}({input}: Fragment, light: Light, material: Material) -> vec3<f32> {{\n\
         \x20   let n = {n};\n\
         \x20   let to_light = light.position - fragment.position;\n\
         \x20   let d = length(to_light);\n\
         \x20   let l = {l};\n\
         \x20   let v = {v};\n\
         \x20   let r = {r};\n\
         \x20   let falloff = {falloff};\n\
         \x20   let cone = {cone};\n\
         \x20   let ambient = {ambient};\n\
         \x20   let diffuse = {kd} * {n_dot_l} * {ip} * falloff * cone;\n\
         \x20   let specular = {ks} * pow({v_dot_r}, material.shininess) * {ip} * falloff * cone;\n\
         \x20   return ({terms}) * {color};\n\
         }}\n",
        n = p.n,
        l = p.l,
        v = p.v,
        r = p.r,
        falloff = p.falloff,
        cone = p.cone,
        ambient = p.ambient,
        kd = p.kd,
        ks = p.ks,
        ip = p.ip,
        n_dot_l = p.n_dot_l,
        v_dot_r = p.v_dot_r,
        color = p.color,
        terms = p.terms,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercise::{EXERCISES, student_file::check_source};
    use crate::material::student::StudentStage;

    /// Every variant the grader draws compiles against the contract, and each mistake changes
    /// the reference's text.
    #[test]
    fn every_variant_compiles_and_differs_from_the_reference() {
        for exercise in &EXERCISES {
            let reference = formula_source(exercise, None, None);
            check_source(&reference, exercise.stage).unwrap();
            for mistake in MISTAKES.iter().filter(|m| m.applies_to(exercise)) {
                let source = formula_source(exercise, Some(*mistake), None);
                let stage = if *mistake == PerPixel {
                    StudentStage::Fragment
                } else {
                    exercise.stage
                };
                check_source(&source, stage).unwrap_or_else(|e| panic!("{mistake:?}: {e:?}"));
                assert_ne!(source, reference, "{} {mistake:?}", exercise.number);
            }
            for basis in [
                Basis::Ambient,
                Basis::Diffuse,
                Basis::Specular,
                Basis::Coverage,
            ] {
                check_source(&formula_source(exercise, None, Some(basis)), exercise.stage).unwrap();
            }
        }
    }
}
