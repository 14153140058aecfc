//! Edits of the materials, the light and the lighting switches, as messages: the control panel
//! writes them, [`apply_edits`] carries them out on the next frame.

use bevy::{platform::collections::HashMap, prelude::*};

use crate::{
    AppSet,
    lighting::{Attenuation, LightingOptions},
    material::{Lighting, PhongLight, PhongMaterial, Shading, ShadingMode},
};

/// Which objects a material edit applies to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EditTarget {
    /// Every object lit by the formula.
    All,
    /// One object; if it shares its material, it gets a copy of its own first.
    Object(Entity),
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MaterialField {
    Color(Vec3),
    Ka(f32),
    Kd(f32),
    Ks(f32),
    Shininess(f32),
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightField {
    Color(Vec3),
    Intensity(f32),
    On(bool),
    Attenuation(Attenuation),
}

/// One change to the formula's inputs.
#[derive(Message, Clone, Copy, Debug, PartialEq)]
pub enum Edit {
    Material(EditTarget, MaterialField),
    Light(LightField),
    Shading(ShadingMode),
    Options(LightingOptions),
    /// Back to how the scene started: materials, light, shading and switches.
    Reset,
}

/// What the objects and the light were before the first edit, for [`Edit::Reset`].
#[derive(Resource, Default)]
pub struct Originals {
    materials: HashMap<Entity, Handle<PhongMaterial>>,
    assets: HashMap<AssetId<PhongMaterial>, PhongMaterial>,
    lights: HashMap<Entity, PhongLight>,
}

pub(super) fn plugin(app: &mut App) {
    app.add_message::<Edit>()
        .init_resource::<Originals>()
        .add_systems(Update, apply_edits.in_set(AppSet::Control))
        .add_systems(
            StateTransition,
            forget_originals.run_if(state_changed::<crate::scenes::Scene>),
        );
}

fn forget_originals(mut originals: ResMut<Originals>) {
    *originals = Originals::default();
}

impl MaterialField {
    fn apply(self, material: &mut PhongMaterial) {
        match self {
            MaterialField::Color(color) => material.color = color.extend(1.0),
            MaterialField::Ka(v) => material.ka = v,
            MaterialField::Kd(v) => material.kd = v,
            MaterialField::Ks(v) => material.ks = v,
            MaterialField::Shininess(v) => material.shininess = v,
        }
    }
}

impl LightField {
    fn apply(self, light: &mut PhongLight) {
        match self {
            LightField::Color(color) => light.color = color,
            LightField::Intensity(v) => light.intensity = v,
            LightField::On(on) => light.on = on,
            LightField::Attenuation(attenuation) => light.attenuation = attenuation,
        }
    }
}

#[allow(clippy::too_many_arguments)]
pub fn apply_edits(
    mut edits: MessageReader<Edit>,
    mut objects: Query<(Entity, &mut MeshMaterial3d<PhongMaterial>)>,
    mut lights: Query<(Entity, &mut PhongLight)>,
    mut materials: ResMut<Assets<PhongMaterial>>,
    mut shading: ResMut<Shading>,
    mut lighting: ResMut<Lighting>,
    mut originals: ResMut<Originals>,
) {
    for edit in edits.read() {
        match *edit {
            Edit::Material(target, field) => {
                let targets: Vec<Entity> = match target {
                    EditTarget::All => objects.iter().map(|(e, _)| e).collect(),
                    EditTarget::Object(entity) => vec![entity],
                };
                // Every material once, even when several objects share it.
                let mut edited = Vec::new();
                for entity in targets {
                    let Ok((_, handle)) = objects.get(entity) else {
                        continue;
                    };
                    let id = handle.id();
                    remember(&mut originals, &materials, entity, &handle.0);
                    let shared = objects.iter().filter(|(_, h)| h.id() == id).count() > 1;
                    if matches!(target, EditTarget::Object(_)) && shared {
                        let Some(copy) = materials.get(id).cloned() else {
                            continue;
                        };
                        let mut copy = copy;
                        field.apply(&mut copy);
                        let new = materials.add(copy);
                        if let Ok((_, mut handle)) = objects.get_mut(entity) {
                            handle.0 = new;
                        }
                    } else if !edited.contains(&id) {
                        edited.push(id);
                        if let Some(mut material) = materials.get_mut(id) {
                            field.apply(&mut material);
                        }
                    }
                }
            }
            Edit::Light(field) => {
                for (entity, mut light) in &mut lights {
                    originals
                        .lights
                        .entry(entity)
                        .or_insert_with(|| light.clone());
                    field.apply(&mut light);
                }
            }
            Edit::Shading(mode) => shading.0 = mode,
            Edit::Options(options) => lighting.0 = options,
            Edit::Reset => {
                for (entity, handle) in std::mem::take(&mut originals.materials) {
                    if let Ok((_, mut current)) = objects.get_mut(entity) {
                        current.0 = handle;
                    }
                }
                for (id, material) in std::mem::take(&mut originals.assets) {
                    if let Some(mut current) = materials.get_mut(id) {
                        *current = material;
                    }
                }
                for (entity, original) in std::mem::take(&mut originals.lights) {
                    if let Ok((_, mut light)) = lights.get_mut(entity) {
                        *light = original;
                    }
                }
                shading.0 = ShadingMode::default();
                lighting.0 = LightingOptions::default();
            }
        }
    }
}

fn remember(
    originals: &mut Originals,
    materials: &Assets<PhongMaterial>,
    entity: Entity,
    handle: &Handle<PhongMaterial>,
) {
    originals
        .materials
        .entry(entity)
        .or_insert_with(|| handle.clone());
    if let Some(material) = materials.get(handle) {
        originals
            .assets
            .entry(handle.id())
            .or_insert_with(|| material.clone());
    }
}
