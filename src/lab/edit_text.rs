//! Edits as a key script writes them (`edit=kd:0.35`, `edit=mode:gouraud`,
//! `edit=light.on:off@headlamp`): what a recorded play holds of the panel, and what a person
//! types to script one. The text names an object by its name (spaces as `_`), never by its
//! entity, so a play recorded in the window replays in any app that shows the same scene.

use bevy::prelude::*;
use clap::ValueEnum;

use super::{
    edits::{Edit, EditTarget, LightField, LightTarget, MaterialField},
    textures::TextureSource,
};
use crate::{
    lighting::{Attenuation, LightKind, LightingOptions, SpecularModel},
    material::{PhongLight, PhongMaterial, SceneObject, ShadingMode},
    texture::{self, TextureFilter},
};

/// An [`Edit`] as a script names it: the edit (its targets `All`) and the name of the object
/// or light it is for, if one.
#[derive(Clone, Debug, PartialEq)]
pub struct ScriptEdit {
    /// The edit, for every object or light.
    pub edit: Edit,
    /// The one object or light it is for instead, by its [`Name`] with spaces written `_`.
    pub target: Option<String>,
}

/// The words of `edit=`, for errors and `render --help`.
pub const EDIT_FIELDS: &str = "mode:flat|gouraud|phong, next-mode, options:ambient+diffuse+specular:phong|blinn-phong, \
toggle-specular-model, compare:on|off, toggle-compare, formula:student|course, toggle-formula, reset, \
color:R,G,B, ka:V, kd:V, ks:V, n:V, texture:off|own|checker|earth/nearest|linear|mipmap, \
light.on:on|off, light.color:R,G,B, light.intensity:V, light.attenuation:none|inverse-distance|quadratic:KC,KL,KQ, \
light.kind:point|directional:X,Y,Z|spot:X,Y,Z:INNER:OUTER, each with @NAME for one object or light";

/// An object's name as a script writes it: spaces as `_`.
pub fn script_name(name: &str) -> String {
    name.replace(' ', "_")
}

fn enum_name(value: impl ValueEnum) -> String {
    let value = value.to_possible_value().expect("every value is named");
    value.get_name().to_string()
}

fn enum_value<T: ValueEnum>(text: &str, what: &str) -> Result<T, String> {
    T::from_str(text, true).map_err(|_| {
        let names: Vec<String> = T::value_variants()
            .iter()
            .map(|v| enum_name(v.clone()))
            .collect();
        format!("{what} is one of {}, not '{text}'", names.join(", "))
    })
}

fn number(text: &str) -> Result<f32, String> {
    text.parse::<f32>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| format!("'{text}' is not a number"))
}

fn triple(text: &str) -> Result<Vec3, String> {
    let parts: Vec<&str> = text.split(',').collect();
    let [x, y, z] = parts[..] else {
        return Err(format!("'{text}' is not three numbers X,Y,Z"));
    };
    Ok(Vec3::new(number(x)?, number(y)?, number(z)?))
}

fn on_off(text: &str) -> Result<bool, String> {
    match text {
        "on" => Ok(true),
        "off" => Ok(false),
        _ => Err(format!("'{text}' is on or off")),
    }
}

fn write_triple(v: Vec3) -> String {
    format!("{},{},{}", v.x, v.y, v.z)
}

impl ScriptEdit {
    /// Parses the text after `edit=`.
    pub fn parse(text: &str) -> Result<ScriptEdit, String> {
        let (body, target) = match text.rsplit_once('@') {
            Some((body, name)) if !name.is_empty() => (body, Some(name.to_string())),
            Some(_) => return Err(format!("'{text}': @ names an object or light")),
            None => (text, None),
        };
        let (field, value) = body.split_once(':').unwrap_or((body, ""));
        let edit = parse_edit(field, value).map_err(|e| format!("edit={text}: {e}"))?;
        if target.is_some() && !matches!(edit, Edit::Material(..) | Edit::Light(..)) {
            return Err(format!(
                "edit={text}: only a material or light edit is for one @NAME"
            ));
        }
        Ok(ScriptEdit { edit, target })
    }

    /// The edit as `edit=` writes it, `names` giving an object's or a light's name. `None` when
    /// it is for one entity that has no name (nothing a replay could find again).
    pub fn write(edit: &Edit, name_of: impl Fn(Entity) -> Option<String>) -> Option<String> {
        let (body, target) = write_edit(edit);
        let at = match target {
            Some(entity) => format!("@{}", script_name(&name_of(entity)?)),
            None => String::new(),
        };
        Some(format!("{body}{at}"))
    }

    /// The edit for this world: a named target found among the objects the formula lights, or
    /// the lights. An error when no object or light has the name.
    pub fn resolve(&self, world: &mut World) -> Result<Edit, String> {
        let Some(name) = &self.target else {
            return Ok(self.edit);
        };
        let first = |mut found: Vec<(Entity, String)>| {
            found.retain(|(_, n)| script_name(n) == *name);
            found.sort();
            found.first().map(|(e, _)| *e)
        };
        let missing = || format!("no object or light of the scene is named '{name}'");
        match self.edit {
            Edit::Material(_, field) => {
                let mut objects = world.query_filtered::<(Entity, &Name), (With<MeshMaterial3d<PhongMaterial>>, SceneObject)>();
                let found = objects
                    .iter(world)
                    .map(|(e, n)| (e, n.to_string()))
                    .collect();
                let entity = first(found).ok_or_else(missing)?;
                Ok(Edit::Material(EditTarget::Object(entity), field))
            }
            Edit::Light(_, field) => {
                let mut lights = world.query_filtered::<(Entity, &Name), With<PhongLight>>();
                let found = lights
                    .iter(world)
                    .map(|(e, n)| (e, n.to_string()))
                    .collect();
                let entity = first(found).ok_or_else(missing)?;
                Ok(Edit::Light(LightTarget::One(entity), field))
            }
            other => Ok(other),
        }
    }
}

fn parse_edit(field: &str, value: &str) -> Result<Edit, String> {
    let no_value = |edit: Edit| {
        if value.is_empty() {
            Ok(edit)
        } else {
            Err(format!("{field} takes no value"))
        }
    };
    let material = |f: MaterialField| Ok(Edit::Material(EditTarget::All, f));
    let light = |f: LightField| Ok(Edit::Light(LightTarget::All, f));
    match field {
        "mode" => Ok(Edit::Shading(enum_value::<ShadingMode>(value, "mode")?)),
        "next-mode" => no_value(Edit::NextShadingMode),
        "options" => parse_options(value).map(Edit::Options),
        "toggle-specular-model" => no_value(Edit::ToggleSpecularModel),
        "compare" => on_off(value).map(Edit::Compare),
        "toggle-compare" => no_value(Edit::ToggleCompare),
        "formula" => match value {
            "student" => Ok(Edit::StudentFormula(true)),
            "course" => Ok(Edit::StudentFormula(false)),
            _ => Err(format!("formula is student or course, not '{value}'")),
        },
        "toggle-formula" => no_value(Edit::ToggleFormula),
        "reset" => no_value(Edit::Reset),
        "color" => material(MaterialField::Color(triple(value)?)),
        "ka" => material(MaterialField::Ka(number(value)?)),
        "kd" => material(MaterialField::Kd(number(value)?)),
        "ks" => material(MaterialField::Ks(number(value)?)),
        "n" => material(MaterialField::Shininess(number(value)?)),
        "texture" => material(MaterialField::Texture(parse_texture(value)?)),
        "light.on" => light(LightField::On(on_off(value)?)),
        "light.color" => light(LightField::Color(triple(value)?)),
        "light.intensity" => light(LightField::Intensity(number(value)?)),
        "light.attenuation" => light(LightField::Attenuation(parse_attenuation(value)?)),
        "light.kind" => light(LightField::Kind(parse_kind(value)?)),
        _ => Err(format!(
            "unknown edit '{field}': the edits are {EDIT_FIELDS}"
        )),
    }
}

fn parse_options(value: &str) -> Result<LightingOptions, String> {
    let (terms, model) = value.split_once(':').ok_or_else(|| {
        "options is TERMS:MODEL (options:ambient+diffuse+specular:phong)".to_string()
    })?;
    let mut options = LightingOptions {
        ambient: false,
        diffuse: false,
        specular: false,
        specular_model: enum_value::<SpecularModel>(model, "the specular model")?,
    };
    for term in terms.split('+').filter(|t| *t != "none") {
        match term {
            "ambient" => options.ambient = true,
            "diffuse" => options.diffuse = true,
            "specular" => options.specular = true,
            _ => {
                return Err(format!(
                    "'{term}' is not ambient, diffuse, specular or none"
                ));
            }
        }
    }
    Ok(options)
}

fn parse_texture(value: &str) -> Result<Option<(TextureSource, TextureFilter)>, String> {
    if value == "off" {
        return Ok(None);
    }
    let (source, filter) = value.split_once('/').unwrap_or((value, "linear"));
    let source = match source {
        "own" => TextureSource::Own,
        name => TextureSource::Builtin(
            texture::BUILTIN
                .into_iter()
                .find(|b| *b == name)
                .ok_or_else(|| format!("texture is off, own, checker or earth, not '{name}'"))?,
        ),
    };
    Ok(Some((
        source,
        enum_value::<TextureFilter>(filter, "the filter")?,
    )))
}

fn parse_attenuation(value: &str) -> Result<Attenuation, String> {
    match value.split_once(':') {
        Some(("quadratic", k)) => {
            let k = triple(k)?;
            Ok(Attenuation::Quadratic {
                constant: k.x,
                linear: k.y,
                quadratic: k.z,
            })
        }
        None if value == "none" => Ok(Attenuation::None),
        None if value == "inverse-distance" => Ok(Attenuation::InverseDistance),
        _ => Err(format!(
            "light.attenuation is none, inverse-distance or quadratic:KC,KL,KQ, not '{value}'"
        )),
    }
}

fn parse_kind(value: &str) -> Result<LightKind, String> {
    let parts: Vec<&str> = value.split(':').collect();
    match parts[..] {
        ["point"] => Ok(LightKind::Point),
        ["directional", d] => Ok(LightKind::Directional {
            direction: triple(d)?,
        }),
        ["spot", d, inner, outer] => Ok(LightKind::Spot {
            direction: triple(d)?,
            inner_deg: number(inner)?,
            outer_deg: number(outer)?,
        }),
        _ => Err(format!(
            "light.kind is point, directional:X,Y,Z or spot:X,Y,Z:INNER:OUTER, not '{value}'"
        )),
    }
}

/// The edit's text without its target, and the entity it is for, if one.
fn write_edit(edit: &Edit) -> (String, Option<Entity>) {
    match *edit {
        Edit::Material(target, field) => {
            let entity = match target {
                EditTarget::All => None,
                EditTarget::Object(entity) => Some(entity),
            };
            (write_material(field), entity)
        }
        Edit::Light(target, field) => {
            let entity = match target {
                LightTarget::All => None,
                LightTarget::One(entity) => Some(entity),
            };
            (write_light(field), entity)
        }
        Edit::Shading(mode) => (format!("mode:{}", enum_name(mode)), None),
        Edit::NextShadingMode => ("next-mode".into(), None),
        Edit::Options(options) => (write_options(options), None),
        Edit::ToggleSpecularModel => ("toggle-specular-model".into(), None),
        Edit::Compare(on) => (format!("compare:{}", if on { "on" } else { "off" }), None),
        Edit::ToggleCompare => ("toggle-compare".into(), None),
        Edit::StudentFormula(on) => {
            let formula = if on { "student" } else { "course" };
            (format!("formula:{formula}"), None)
        }
        Edit::ToggleFormula => ("toggle-formula".into(), None),
        Edit::Reset => ("reset".into(), None),
    }
}

fn write_options(options: LightingOptions) -> String {
    let terms: Vec<&str> = [
        (options.ambient, "ambient"),
        (options.diffuse, "diffuse"),
        (options.specular, "specular"),
    ]
    .into_iter()
    .filter_map(|(on, name)| on.then_some(name))
    .collect();
    let terms = if terms.is_empty() {
        "none".to_string()
    } else {
        terms.join("+")
    };
    format!("options:{terms}:{}", enum_name(options.specular_model))
}

fn write_material(field: MaterialField) -> String {
    match field {
        MaterialField::Color(c) => format!("color:{}", write_triple(c)),
        MaterialField::Ka(v) => format!("ka:{v}"),
        MaterialField::Kd(v) => format!("kd:{v}"),
        MaterialField::Ks(v) => format!("ks:{v}"),
        MaterialField::Shininess(v) => format!("n:{v}"),
        MaterialField::Texture(None) => "texture:off".into(),
        MaterialField::Texture(Some((source, filter))) => {
            let source = match source {
                TextureSource::Own => "own",
                TextureSource::Builtin(name) => name,
            };
            format!("texture:{source}/{}", enum_name(filter))
        }
    }
}

fn write_light(field: LightField) -> String {
    match field {
        LightField::On(on) => format!("light.on:{}", if on { "on" } else { "off" }),
        LightField::Color(c) => format!("light.color:{}", write_triple(c)),
        LightField::Intensity(v) => format!("light.intensity:{v}"),
        LightField::Attenuation(Attenuation::None) => "light.attenuation:none".into(),
        LightField::Attenuation(Attenuation::InverseDistance) => {
            "light.attenuation:inverse-distance".into()
        }
        LightField::Attenuation(Attenuation::Quadratic {
            constant,
            linear,
            quadratic,
        }) => format!(
            "light.attenuation:quadratic:{}",
            write_triple(Vec3::new(constant, linear, quadratic))
        ),
        LightField::Kind(LightKind::Point) => "light.kind:point".into(),
        LightField::Kind(LightKind::Directional { direction }) => {
            format!("light.kind:directional:{}", write_triple(direction))
        }
        LightField::Kind(LightKind::Spot {
            direction,
            inner_deg,
            outer_deg,
        }) => format!(
            "light.kind:spot:{}:{inner_deg}:{outer_deg}",
            write_triple(direction)
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every kind of edit the panel or a key sends is written and read back as it was.
    #[test]
    fn every_edit_round_trips_through_its_text() {
        let entity = Entity::from_raw_u32(7).unwrap();
        let name = |e: Entity| (e == entity).then(|| "lower body".to_string());
        let fields = [
            MaterialField::Color(Vec3::new(0.25, 1.0, 0.1)),
            MaterialField::Ka(0.2),
            MaterialField::Kd(0.35),
            MaterialField::Ks(0.123_456_79),
            MaterialField::Shininess(32.0),
            MaterialField::Texture(None),
            MaterialField::Texture(Some((TextureSource::Own, TextureFilter::Nearest))),
            MaterialField::Texture(Some((
                TextureSource::Builtin("earth"),
                TextureFilter::Mipmap,
            ))),
        ];
        let lights = [
            LightField::On(false),
            LightField::Color(Vec3::ONE),
            LightField::Intensity(2.5),
            LightField::Attenuation(Attenuation::None),
            LightField::Attenuation(Attenuation::InverseDistance),
            LightField::Attenuation(Attenuation::DEFAULT_QUADRATIC),
            LightField::Kind(LightKind::Point),
            LightField::Kind(LightKind::Directional {
                direction: Vec3::NEG_Y,
            }),
            LightField::Kind(LightKind::Spot {
                direction: Vec3::new(0.0, -1.0, 0.5),
                inner_deg: 20.0,
                outer_deg: 30.0,
            }),
        ];
        let mut edits = vec![
            Edit::Shading(ShadingMode::Gouraud),
            Edit::NextShadingMode,
            Edit::Options(LightingOptions {
                ambient: false,
                diffuse: true,
                specular: false,
                specular_model: SpecularModel::BlinnPhong,
            }),
            Edit::ToggleSpecularModel,
            Edit::Compare(true),
            Edit::ToggleCompare,
            Edit::StudentFormula(false),
            Edit::ToggleFormula,
            Edit::Reset,
        ];
        for field in fields {
            edits.push(Edit::Material(EditTarget::All, field));
            edits.push(Edit::Material(EditTarget::Object(entity), field));
        }
        for field in lights {
            edits.push(Edit::Light(LightTarget::All, field));
            edits.push(Edit::Light(LightTarget::One(entity), field));
        }
        for edit in edits {
            let text = ScriptEdit::write(&edit, name).unwrap();
            let read = ScriptEdit::parse(&text).unwrap();
            let all = |edit: Edit| match edit {
                Edit::Material(_, f) => Edit::Material(EditTarget::All, f),
                Edit::Light(_, f) => Edit::Light(LightTarget::All, f),
                other => other,
            };
            assert_eq!(read.edit, all(edit), "{text}");
            let one = matches!(
                edit,
                Edit::Material(EditTarget::Object(_), _) | Edit::Light(LightTarget::One(_), _)
            );
            assert_eq!(
                read.target.as_deref(),
                one.then_some("lower_body"),
                "{text}"
            );
        }
        let unnamed = Edit::Material(
            EditTarget::Object(Entity::from_raw_u32(8).unwrap()),
            fields[1],
        );
        assert_eq!(ScriptEdit::write(&unnamed, name), None);
    }

    #[test]
    fn a_malformed_edit_says_what_it_takes() {
        for (bad, says) in [
            ("kd:x", "'x' is not a number"),
            ("mode:smooth", "mode is one of flat, gouraud, phong"),
            ("glow:1", "unknown edit 'glow'"),
            ("reset:1", "reset takes no value"),
            ("mode:flat@sun", "only a material or light edit"),
            ("light.kind:spot:0,1,0", "light.kind is point"),
            ("color:1,2", "not three numbers"),
            ("kd:0.3@", "@ names an object"),
        ] {
            let error = ScriptEdit::parse(bad).unwrap_err();
            assert!(error.contains(says), "{bad}: {error}");
        }
    }
}
