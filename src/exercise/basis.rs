//! The images the grader fits a difference to when every probe agrees and a case still fails:
//! each term of the exercise's formula alone, and the object's coverage (which pixels are the
//! object's). Each is the exercise's formula in WGSL against the contract, drawn through the
//! same pipeline as the student's file.

use super::Exercise;
use crate::{lighting::Attenuation, material::student::StudentStage};

/// One basis image.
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

/// The source of `basis` for `exercise`, written as the contract's function (`vertex_color`
/// for exercise 5).
pub fn basis_source(exercise: &Exercise, basis: Basis) -> String {
    let falloff = if exercise.attenuation == Attenuation::None {
        "1.0"
    } else {
        "1.0 / d"
    };
    let cone = if exercise.spot {
        "clamp((dot(-l, light.direction) - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0)"
    } else {
        "1.0"
    };
    let color = if exercise.textured {
        "texel(fragment.uv) * material.color"
    } else {
        "material.color"
    };
    let (terms, color) = match basis {
        Basis::Ambient => ("ambient", color),
        Basis::Diffuse => ("diffuse", color),
        Basis::Specular => ("specular", color),
        Basis::Coverage => ("vec3(1.0)", "vec3(1.0)"),
    };
    let function = match exercise.stage {
        StudentStage::Vertex => "vertex_color",
        StudentStage::Fragment => "shade",
    };
    format!(
        "#import phong_lab::exercise::{{Fragment, Light, Material, texel}}\n\
         \n\
         fn {function}(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {{\n\
         \x20   let n = normalize(fragment.normal);\n\
         \x20   let to_light = light.position - fragment.position;\n\
         \x20   let d = length(to_light);\n\
         \x20   let l = to_light / d;\n\
         \x20   let v = normalize(fragment.view_position - fragment.position);\n\
         \x20   let r = reflect(-l, n);\n\
         \x20   let falloff = {falloff};\n\
         \x20   let cone = {cone};\n\
         \x20   let ambient = material.ka * light.ambient;\n\
         \x20   let diffuse = material.kd * max(dot(n, l), 0.0) * light.color * falloff * cone;\n\
         \x20   let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color * falloff * cone;\n\
         \x20   return ({terms}) * {color};\n\
         }}\n"
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercise::{EXERCISES, student_file::check_source};

    #[test]
    fn every_basis_image_compiles_against_the_contract() {
        for exercise in &EXERCISES {
            for basis in [
                Basis::Ambient,
                Basis::Diffuse,
                Basis::Specular,
                Basis::Coverage,
            ] {
                check_source(&basis_source(exercise, basis), exercise.stage).unwrap();
            }
        }
    }
}
