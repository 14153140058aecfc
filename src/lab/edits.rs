//! Edits of the materials, the light and the lighting switches, as messages: the control
//! panel, the lab's keys (`F3`, `F4`) and tests write them, the lab carries them out in
//! [`AppSet::Control`](crate::AppSet), in the order they were sent.
//! It is the one writer of [`LightingSettings`].

use bevy::{platform::collections::HashMap, prelude::*};

use crate::{
    AppSet,
    input::{GlobalAction, keymap::Triggered},
    lighting::{
        Attenuation, LightKind, LightingOptions, SpecularModel,
        limits::{self, clamp_to},
    },
    material::{
        LightingSettings, PhongLight, PhongMaterial, SceneObject, ShadingMode,
        student::LoadedSceneFormula,
    },
    scenes::Scene,
    texture::TextureFilter,
};

use super::textures::{TextureLibrary, TextureSource};
use crate::scenes::kit::ImageStore;

/// Which objects a material edit applies to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EditTarget {
    /// Every object lit by the formula.
    All,
    /// One object; if it shares its material, it gets a copy of its own first.
    Object(Entity),
}

/// A material's symbol of the formula, with its new value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MaterialField {
    /// `C`, the object's colour.
    Color(Vec3),
    /// `Ka`.
    Ka(f32),
    /// `Kd`.
    Kd(f32),
    /// `Ks`.
    Ks(f32),
    /// `n`.
    Shininess(f32),
    /// The texture: which image and how it is read, or `None` for off (`C` is the colour).
    Texture(Option<(TextureSource, TextureFilter)>),
}

/// A light's property, with its new value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightField {
    /// The light's colour.
    Color(Vec3),
    /// Its intensity (`Ip = colour × intensity`).
    Intensity(f32),
    /// On or off (off leaves the ambient term).
    On(bool),
    /// How it falls off with distance.
    Attenuation(Attenuation),
    /// Point, directional or spot, with its direction and cone: a zero direction keeps the
    /// one it had, and a spot's angles are kept within 0…90° with inner ≤ outer.
    Kind(LightKind),
}

/// Which lights a [`LightField`] edit changes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightTarget {
    /// Every light.
    All,
    /// One light (the crane's headlamp, say, and not its main light).
    One(Entity),
}

/// One change to the formula's inputs.
#[derive(Message, Clone, Copy, Debug, PartialEq)]
pub enum Edit {
    /// A material field of all objects or of one.
    Material(EditTarget, MaterialField),
    /// A field of every light or of one.
    Light(LightTarget, LightField),
    /// The shading mode.
    Shading(ShadingMode),
    /// The next shading mode (`F3`).
    NextShadingMode,
    /// The term switches and the specular model.
    Options(LightingOptions),
    /// `(V·R)^n` ↔ `(N·H)^n` (`F4`).
    ToggleSpecularModel,
    /// The three shading modes side by side ↔ one view (`F5`).
    ToggleCompare,
    /// The three shading modes side by side (`true`) or one view.
    Compare(bool),
    /// The student's formula (`true`, where one is loaded) or the course's.
    StudentFormula(bool),
    /// The student's formula ↔ the course's (`F6`), where a student's formula is loaded.
    ToggleFormula,
    /// Back to how the scene started: materials and light, and the settings the app started
    /// with (a `--shading` given on the command line included).
    Reset,
}

/// The [`LightingSettings`] the app started with, which [`Edit::Reset`] returns to.
#[derive(Resource, Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct StartupSettings(pub LightingSettings);

/// What the objects and the light were before the first edit, for [`Edit::Reset`].
#[derive(Resource, Default)]
pub(crate) struct Originals {
    materials: HashMap<Entity, Handle<PhongMaterial>>,
    assets: HashMap<AssetId<PhongMaterial>, PhongMaterial>,
    lights: HashMap<Entity, PhongLight>,
}

pub(super) fn plugin(app: &mut App) {
    app.add_message::<Edit>()
        .init_resource::<Originals>()
        .add_systems(PreStartup, remember_startup_settings)
        .add_systems(
            Update,
            (lab_keys, apply_edits).chain().in_set(AppSet::Control),
        )
        .add_systems(
            StateTransition,
            forget_originals.run_if(state_changed::<Scene>),
        );
}

/// The settings inserted before the app ran (from the command line) are the start-up ones.
fn remember_startup_settings(settings: Res<LightingSettings>, mut commands: Commands) {
    commands.insert_resource(StartupSettings(*settings));
}

/// `F3`, `F4` and `F5` are edits like the panel's: one path writes the settings.
fn lab_keys(mut triggered: MessageReader<Triggered<GlobalAction>>, mut edits: MessageWriter<Edit>) {
    for Triggered(action) in triggered.read() {
        match action {
            GlobalAction::NextShadingMode => {
                edits.write(Edit::NextShadingMode);
            }
            GlobalAction::ToggleSpecularModel => {
                edits.write(Edit::ToggleSpecularModel);
            }
            GlobalAction::ToggleCompare => {
                edits.write(Edit::ToggleCompare);
            }
            GlobalAction::ToggleFormula => {
                edits.write(Edit::ToggleFormula);
            }
            _ => {}
        }
    }
}

fn forget_originals(mut originals: ResMut<Originals>) {
    *originals = Originals::default();
}

/// A colour's channels kept within 0…1, as the command line and the colour pickers keep them.
fn unit_color(color: Vec3) -> Vec3 {
    Vec3::from_array(color.to_array().map(|c| clamp_to(c, &(0.0..=1.0))))
}

impl MaterialField {
    /// Sets the field, kept within [`limits`] (the ranges the command line accepts).
    fn apply(self, material: &mut PhongMaterial) {
        match self {
            MaterialField::Color(color) => material.color = unit_color(color).extend(1.0),
            MaterialField::Ka(v) => material.ka = clamp_to(v, &limits::COEFFICIENT),
            MaterialField::Kd(v) => material.kd = clamp_to(v, &limits::COEFFICIENT),
            MaterialField::Ks(v) => material.ks = clamp_to(v, &limits::COEFFICIENT),
            MaterialField::Shininess(v) => material.shininess = clamp_to(v, &limits::SHININESS),
            // Resolved to an image by `edit_materials`, which knows the images.
            MaterialField::Texture(_) => {}
        }
    }
}

impl LightField {
    /// Sets the field, kept within [`limits`]; quadratic constants that are all 0 (no falloff
    /// defined) leave the attenuation as it was.
    fn apply(self, light: &mut PhongLight) {
        match self {
            LightField::Color(color) => light.color = unit_color(color),
            LightField::Intensity(v) => light.intensity = clamp_to(v, &limits::INTENSITY),
            LightField::On(on) => light.on = on,
            LightField::Attenuation(Attenuation::Quadratic {
                constant,
                linear,
                quadratic,
            }) => {
                let k = [constant, linear, quadratic]
                    .map(|k| clamp_to(k, &limits::ATTENUATION_CONSTANT));
                if k != [0.0; 3] {
                    light.attenuation = Attenuation::Quadratic {
                        constant: k[0],
                        linear: k[1],
                        quadratic: k[2],
                    };
                }
            }
            LightField::Attenuation(attenuation) => light.attenuation = attenuation,
            LightField::Kind(kind) => light.kind = bounded_kind(kind, light.kind),
        }
    }
}

/// `kind` with a usable direction (a zero or non-finite one keeps `before`'s, or points down)
/// and a spot's angles within [`limits::SPOT_ANGLE`], inner ≤ outer.
fn bounded_kind(kind: LightKind, before: LightKind) -> LightKind {
    let fallback = before.direction().unwrap_or(Vec3::NEG_Y);
    let usable = |d: Vec3| {
        if d.is_finite() && d.length() > 0.0 {
            d
        } else {
            fallback
        }
    };
    match kind {
        LightKind::Point => kind,
        LightKind::Directional { direction } => LightKind::Directional {
            direction: usable(direction),
        },
        LightKind::Spot {
            direction,
            inner_deg,
            outer_deg,
        } => {
            let outer = clamp_to(outer_deg, &limits::SPOT_ANGLE);
            LightKind::Spot {
                direction: usable(direction),
                inner_deg: clamp_to(inner_deg, &limits::SPOT_ANGLE).min(outer),
                outer_deg: outer,
            }
        }
    }
}

/// What a material edit needs besides the materials: the images and the texture library.
struct Textures<'a> {
    images: &'a mut Assets<Image>,
    library: &'a mut TextureLibrary,
    store: &'a mut ImageStore,
}

impl Textures<'_> {
    /// Applies `field` to `material`; a texture edit gets its image here. `before` is the
    /// material as it was before the first edit (its texture is the object's own image).
    fn apply(
        &mut self,
        field: MaterialField,
        material: &mut PhongMaterial,
        before: Option<&PhongMaterial>,
    ) {
        let MaterialField::Texture(choice) = field else {
            field.apply(material);
            return;
        };
        let own = before.and_then(|m| m.texture.as_ref());
        material.texture = choice.and_then(|(source, filter)| {
            self.library
                .image(source, filter, own, self.images, self.store)
        });
    }
}

/// The objects the formula lights, without the pipeline warm-up's.
type LitObjects<'w, 's> =
    Query<'w, 's, (Entity, &'static mut MeshMaterial3d<PhongMaterial>), SceneObject>;

/// Carries out the frame's edits, in the order they were sent.
fn apply_edits(
    mut edits: MessageReader<Edit>,
    mut objects: LitObjects,
    mut lights: Query<(Entity, &mut PhongLight)>,
    mut materials: ResMut<Assets<PhongMaterial>>,
    (mut settings, startup, loaded): (
        ResMut<LightingSettings>,
        Option<Res<StartupSettings>>,
        Res<LoadedSceneFormula>,
    ),
    mut originals: ResMut<Originals>,
    (mut images, mut library, mut store): (
        ResMut<Assets<Image>>,
        ResMut<TextureLibrary>,
        ResMut<ImageStore>,
    ),
) {
    for edit in edits.read() {
        match *edit {
            Edit::Material(target, field) => {
                let mut textures = Textures {
                    images: &mut images,
                    library: &mut library,
                    store: &mut store,
                };
                let edit = (target, field);
                edit_materials(
                    edit,
                    &mut objects,
                    &mut materials,
                    &mut originals,
                    &mut textures,
                );
            }
            Edit::Light(target, field) => {
                for (entity, mut light) in &mut lights {
                    if target != LightTarget::All && target != LightTarget::One(entity) {
                        continue;
                    }
                    originals
                        .lights
                        .entry(entity)
                        .or_insert_with(|| light.clone());
                    field.apply(&mut light);
                }
            }
            Edit::Shading(mode) => settings.shading = mode,
            Edit::NextShadingMode => settings.shading = settings.shading.next(),
            Edit::Options(options) => settings.options = options,
            Edit::ToggleCompare => settings.compare = !settings.compare,
            Edit::Compare(on) => settings.compare = on,
            Edit::StudentFormula(on) => settings.student_formula = on && loaded.formula.is_some(),
            Edit::ToggleFormula if loaded.formula.is_some() => {
                settings.student_formula = !settings.student_formula;
            }
            Edit::ToggleFormula => {}
            Edit::ToggleSpecularModel => {
                settings.options.specular_model = match settings.options.specular_model {
                    SpecularModel::Phong => SpecularModel::BlinnPhong,
                    SpecularModel::BlinnPhong => SpecularModel::Phong,
                }
            }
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
                *settings = startup
                    .as_deref()
                    .map_or_else(LightingSettings::default, |s| s.0);
            }
        }
    }
}

/// A material edit: every material of the targets once, even when several objects share it;
/// one object that shares its material gets a copy of its own first.
fn edit_materials(
    (target, field): (EditTarget, MaterialField),
    objects: &mut LitObjects,
    materials: &mut Assets<PhongMaterial>,
    originals: &mut Originals,
    textures: &mut Textures,
) {
    let targets: Vec<Entity> = match target {
        EditTarget::All => objects.iter().map(|(e, _)| e).collect(),
        EditTarget::Object(entity) => vec![entity],
    };
    let mut edited = Vec::new();
    for entity in targets {
        let Ok((_, handle)) = objects.get(entity) else {
            continue;
        };
        let id = handle.id();
        remember(originals, materials, entity, &handle.0);
        let before = originals.assets.get(&id).cloned();
        let shared = objects.iter().filter(|(_, h)| h.id() == id).count() > 1;
        if matches!(target, EditTarget::Object(_)) && shared {
            let Some(mut copy) = materials.get(id).cloned() else {
                continue;
            };
            textures.apply(field, &mut copy, before.as_ref());
            let new = materials.add(copy);
            if let Ok((_, mut handle)) = objects.get_mut(entity) {
                handle.0 = new;
            }
        } else if !edited.contains(&id) {
            edited.push(id);
            if let Some(mut material) = materials.get_mut(id) {
                textures.apply(field, &mut material, before.as_ref());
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{
        PhongLabPlugin,
        headless::{HeadlessApp, KeyStroke},
        input::keys::KeyName,
        scenes::probe,
    };

    fn settings(app: &HeadlessApp) -> LightingSettings {
        *app.world().resource::<LightingSettings>()
    }

    #[test]
    fn keys_and_edits_share_one_path_and_reset_returns_to_the_start_up_settings() {
        // As `--shading flat --specular blinn-phong` starts the app.
        let start = LightingSettings {
            shading: ShadingMode::Flat,
            options: LightingOptions {
                specular_model: SpecularModel::BlinnPhong,
                ..LightingOptions::default()
            },
            compare: false,
            student_formula: false,
        };
        let mut app = HeadlessApp::simulation(|app| {
            app.add_plugins(PhongLabPlugin)
                .insert_resource(start)
                .insert_state(probe::SCENE);
        });
        app.step_frames(2);
        assert_eq!(settings(&app), start);
        app.tap(&KeyStroke::key(KeyName::F(3)));
        assert_eq!(
            settings(&app).shading,
            ShadingMode::Gouraud,
            "F3: flat → Gouraud"
        );
        app.tap(&KeyStroke::key(KeyName::F(4)));
        assert_eq!(settings(&app).options.specular_model, SpecularModel::Phong);
        app.tap(&KeyStroke::key(KeyName::F(5)));
        assert!(settings(&app).compare, "F5: side by side");
        app.world_mut()
            .write_message(Edit::Options(LightingOptions {
                ambient: false,
                ..LightingOptions::default()
            }));
        app.step();
        assert!(!settings(&app).options.ambient);
        app.world_mut().write_message(Edit::Reset);
        app.step();
        assert_eq!(settings(&app), start, "not the library's defaults");
    }

    /// The panel's texture section as edits, on the texture lab's faces: a built-in image with
    /// a filter, off, each face's own image again with another filter (its own letters, the
    /// whole mip chain), and the reset back to the very images the scene made.
    #[test]
    fn texture_edits_choose_the_image_and_the_filter() {
        use crate::{
            lab::textures::TextureSource,
            scenes::texture_lab::{self, Face},
            texture::{Texture, TextureFilter, filter_of},
        };
        let mut app = HeadlessApp::simulation(|app| {
            app.add_plugins(PhongLabPlugin)
                .insert_state(texture_lab::SCENE);
        });
        app.step_frames(2);
        let faces = |app: &mut HeadlessApp| {
            let faces = crate::scenes::tests::materials_of::<Face>(app);
            faces.into_iter().map(|m| m.texture).collect::<Vec<_>>()
        };
        let start = faces(&mut app);
        // The texture lab's cube and pyramid: 6 + 5 faces, each with an image.
        assert_eq!(start.len(), 11, "{start:?}");
        assert!(start.iter().all(Option::is_some), "{start:?}");
        let texture = |app: &HeadlessApp, handle: &Handle<Image>| {
            let images = app.world().resource::<Assets<Image>>();
            let image = images.get(handle).unwrap();
            (Texture::from_image(image).unwrap().0, filter_of(image))
        };
        let edit = |app: &mut HeadlessApp, choice| {
            let field = MaterialField::Texture(choice);
            app.world_mut()
                .write_message(Edit::Material(EditTarget::All, field));
            app.step();
            faces(app)
        };
        let checker = edit(
            &mut app,
            Some((TextureSource::Builtin("checker"), TextureFilter::Nearest)),
        );
        let expected = crate::texture::builtin("checker").unwrap();
        assert_eq!(checker.len(), start.len());
        for handle in &checker {
            let (read, filter) = texture(&app, handle.as_ref().unwrap());
            assert!(
                read == expected && filter == TextureFilter::Nearest,
                "the checker, nearest"
            );
        }
        let off = edit(&mut app, None);
        assert!(
            off.len() == start.len() && off.iter().all(Option::is_none),
            "off"
        );
        let own = edit(&mut app, Some((TextureSource::Own, TextureFilter::Mipmap)));
        assert_eq!(own.len(), start.len());
        for (now, before) in own.iter().zip(&start) {
            let (now, before) = (now.as_ref().unwrap(), before.as_ref().unwrap());
            let (letters, filter) = texture(&app, now);
            assert_eq!(filter, TextureFilter::Mipmap);
            assert!(letters == texture(&app, before).0, "the face's own letter");
        }
        app.world_mut().write_message(Edit::Reset);
        app.step();
        assert_eq!(faces(&mut app), start, "the scene's own images again");
    }

    fn lights(app: &mut HeadlessApp) -> Vec<(String, PhongLight)> {
        let world = app.world_mut();
        let mut lights: Vec<(String, PhongLight)> = world
            .query::<(&Name, &PhongLight)>()
            .iter(world)
            .map(|(name, light)| (name.to_string(), light.clone()))
            .collect();
        lights.sort_by(|a, b| a.0.cmp(&b.0));
        lights
    }

    #[test]
    fn a_kind_edit_changes_the_one_light_it_names_within_the_bounds() {
        use crate::scenes::crane;
        let mut app = HeadlessApp::simulation(|app| {
            app.add_plugins(PhongLabPlugin).insert_state(crane::SCENE);
        });
        app.step_frames(2);
        let before = lights(&mut app);
        let world = app.world_mut();
        let headlamp = world
            .query_filtered::<Entity, With<crane::Headlamp>>()
            .single(world)
            .unwrap();
        let old_direction = crane::headlamp().kind.direction().unwrap();
        // A zero direction keeps the old one; the angles are brought into 0…90 with inner ≤ outer.
        let kind = LightKind::Spot {
            direction: Vec3::ZERO,
            inner_deg: 120.0,
            outer_deg: 200.0,
        };
        world.write_message(Edit::Light(
            LightTarget::One(headlamp),
            LightField::Kind(kind),
        ));
        app.step();
        let after = lights(&mut app);
        assert_eq!(
            after[1], before[1],
            "the main light ({}) is left alone",
            after[1].0
        );
        assert_eq!(after[0].0, "headlamp");
        let LightKind::Spot {
            direction,
            inner_deg,
            outer_deg,
        } = after[0].1.kind
        else {
            panic!("{:?}", after[0].1.kind);
        };
        assert!(direction.normalize().distance(old_direction) < 1e-6);
        assert_eq!((inner_deg, outer_deg), (90.0, 90.0));
        // Every light at once; Reset brings both back.
        let directional = LightKind::Directional {
            direction: Vec3::new(1.0, -1.0, 0.0),
        };
        let world = app.world_mut();
        world.write_message(Edit::Light(LightTarget::All, LightField::Kind(directional)));
        app.step();
        assert!(lights(&mut app).iter().all(|(_, l)| l.kind == directional));
        app.world_mut().write_message(Edit::Reset);
        app.step();
        assert_eq!(lights(&mut app), before);
    }
}
