//! Light entities and the one GPU buffer that carries them to every Phong material.

use bevy::{
    asset::{AssetEventSystems, uuid_handle},
    prelude::*,
    render::{render_resource::ShaderType, storage::ShaderBuffer},
    transform::TransformSystems,
};
use serde::Serialize;

use super::{LightingSettings, MAX_PHONG_LIGHTS};
use crate::lighting::{
    Attenuation, LightKind, LightSample, LightingOptions, SpecularModel, spot_cosines,
};

/// A light of the course's formula: point, directional or spot ([`LightKind`]). Put it on an
/// entity with a [`Transform`]; its world position, its direction turned by the entity's world
/// rotation, its colour and state reach the shader on the frame they change.
#[derive(Component, Clone, Debug, PartialEq, Serialize)]
#[require(Transform, Visibility)]
pub struct PhongLight {
    /// The light's colour, 0..1 per channel.
    pub color: Vec3,
    /// `Ip = color × intensity`.
    pub intensity: f32,
    /// When off, only the ambient term remains.
    pub on: bool,
    /// `Ia`; `None` means the light's colour (not times the intensity), as in the lecture.
    pub ambient: Option<Vec3>,
    /// How `Ip` falls off with the distance `d` (a directional light has none).
    pub attenuation: Attenuation,
    /// Point, directional or spot; a direction here is in the entity's own frame, so a spot on
    /// a moving body turns with it.
    pub kind: LightKind,
}

impl Default for PhongLight {
    fn default() -> Self {
        Self {
            color: Vec3::ONE,
            intensity: 1.0,
            on: true,
            ambient: None,
            attenuation: Attenuation::default(),
            kind: LightKind::Point,
        }
    }
}

impl PhongLight {
    /// The same light with another intensity.
    pub fn with_intensity(self, intensity: f32) -> Self {
        Self { intensity, ..self }
    }

    /// `Ia`: the ambient colour this light gives.
    pub fn ambient_color(&self) -> Vec3 {
        self.ambient.unwrap_or(self.color)
    }

    /// `Ip`: zero when the light is off.
    pub fn radiance(&self) -> Vec3 {
        if self.on {
            self.color * self.intensity
        } else {
            Vec3::ZERO
        }
    }

    /// The light as the CPU formula takes it, at a world position, its direction as it is
    /// (an unrotated light's).
    pub fn sample(&self, position: Vec3) -> LightSample {
        LightSample {
            position,
            radiance: self.radiance(),
            ambient: self.ambient_color(),
            attenuation: self.attenuation,
            kind: self.kind,
        }
    }

    /// The light as the CPU formula takes it on an entity placed at `transform`, as the shader
    /// gets it.
    pub fn world_sample(&self, transform: &GlobalTransform) -> LightSample {
        let (_, rotation, translation) = transform.to_scale_rotation_translation();
        LightSample {
            kind: self.kind.rotated(rotation),
            ..self.sample(translation)
        }
    }
}

/// Where a light sits in the GPU light array; assigned when the light appears, freed when it
/// goes, so a light's marker can keep reading its slot.
#[derive(Component, Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct LightSlot(pub u32);

/// One light as the shader reads it (see `PhongLight` in `shaders/phong_lighting.wgsl`).
#[derive(ShaderType, Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct GpuPhongLight {
    /// xyz: world position; w: 1 when on.
    pub position: Vec4,
    /// rgb: colour; w: intensity.
    pub color: Vec4,
    /// rgb: `Ia`.
    pub ambient: Vec4,
    /// xyz: `kc, kl, kq`.
    pub attenuation: Vec4,
    /// xyz: `D` in world space, unit length; w: the kind (0 point, 1 directional, 2 spot).
    pub direction: Vec4,
    /// x, y: a spot's cos inner, cos outer.
    pub cone: Vec4,
}

impl GpuPhongLight {
    /// The light on an entity placed at `transform`, packed for the shader.
    pub fn new(light: &PhongLight, transform: &GlobalTransform) -> Self {
        let sample = light.world_sample(transform);
        let (kind, cone) = match light.kind {
            LightKind::Point => (0.0, Vec2::ZERO),
            LightKind::Directional { .. } => (1.0, Vec2::ZERO),
            LightKind::Spot {
                inner_deg,
                outer_deg,
                ..
            } => (2.0, Vec2::from(spot_cosines(inner_deg, outer_deg))),
        };
        Self {
            position: sample.position.extend(if light.on { 1.0 } else { 0.0 }),
            color: light.color.extend(light.intensity),
            ambient: light.ambient_color().extend(0.0),
            attenuation: light.attenuation.coefficients().extend(0.0),
            direction: sample.kind.direction().unwrap_or(Vec3::ZERO).extend(kind),
            cone: cone.extend(0.0).extend(0.0),
        }
    }
}

/// The whole light buffer: a fixed-size array, so updates rewrite the same GPU buffer in place
/// and no bind group is ever rebuilt. Unused slots are all zero and contribute nothing.
#[derive(ShaderType, Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct GpuPhongLights {
    /// How many slots are in use (the highest used slot + 1).
    pub count: u32,
    /// x: terms on (1 ambient, 2 diffuse, 4 specular); y: 1 for Blinn-Phong.
    pub options: UVec4,
    /// The slots, [`LightSlot`] indexes them.
    pub lights: [GpuPhongLight; MAX_PHONG_LIGHTS as usize],
}

fn gpu_options(options: &LightingOptions) -> UVec4 {
    let terms = u32::from(options.ambient)
        | (u32::from(options.diffuse) << 1)
        | (u32::from(options.specular) << 2);
    let model = match options.specular_model {
        SpecularModel::Phong => 0,
        SpecularModel::BlinnPhong => 1,
    };
    UVec4::new(terms, model, 0, 0)
}

/// The light buffer every [`PhongMaterial`](super::PhongMaterial) binds.
pub(crate) const PHONG_LIGHTS_BUFFER: Handle<ShaderBuffer> =
    uuid_handle!("5d0f8d3e-6c3a-4a55-9a57-0f1f3c2b9e11");

pub(super) fn plugin(app: &mut App) {
    app.world_mut()
        .resource_mut::<Assets<ShaderBuffer>>()
        .insert(
            &PHONG_LIGHTS_BUFFER,
            ShaderBuffer::from(GpuPhongLights::default()),
        )
        .expect("the light buffer's fixed handle is free at start-up");
    app.init_resource::<FreeLightSlots>()
        .add_observer(assign_light_slot)
        .add_observer(free_light_slot)
        // Before the asset events go out, so the render world takes the new buffer this frame
        // rather than the next.
        .add_systems(
            PostUpdate,
            upload_lights
                .after(TransformSystems::Propagate)
                .before(AssetEventSystems),
        );
}

#[derive(Resource)]
struct FreeLightSlots(Vec<u32>);

impl Default for FreeLightSlots {
    fn default() -> Self {
        // Popped from the end: the lowest slot first.
        Self((0..MAX_PHONG_LIGHTS).rev().collect())
    }
}

fn assign_light_slot(
    add: On<Add, PhongLight>,
    mut free: ResMut<FreeLightSlots>,
    mut commands: Commands,
) {
    match free.0.pop() {
        Some(slot) => {
            commands.entity(add.entity).insert(LightSlot(slot));
        }
        None => warn!(
            "more than {MAX_PHONG_LIGHTS} PhongLights: light {} is ignored by the shader",
            add.entity
        ),
    }
}

fn free_light_slot(
    remove: On<Remove, PhongLight>,
    slots: Query<&LightSlot>,
    mut free: ResMut<FreeLightSlots>,
    mut commands: Commands,
) {
    if let Ok(slot) = slots.get(remove.entity) {
        free.0.push(slot.0);
        free.0.sort_unstable_by(|a, b| b.cmp(a));
        if let Ok(mut entity) = commands.get_entity(remove.entity) {
            // The entity may be despawning: then there is nothing left to remove.
            entity.try_remove::<LightSlot>();
        }
    }
}

/// Rewrites the light buffer when (and only when) some light changed.
fn upload_lights(
    lights: Query<(&PhongLight, &GlobalTransform, &LightSlot)>,
    settings: Res<LightingSettings>,
    mut uploaded: Local<Option<GpuPhongLights>>,
    mut buffers: ResMut<Assets<ShaderBuffer>>,
) {
    let mut data = GpuPhongLights {
        options: gpu_options(&settings.options),
        ..default()
    };
    for (light, transform, slot) in &lights {
        data.lights[slot.0 as usize] = GpuPhongLight::new(light, transform);
        data.count = data.count.max(slot.0 + 1);
    }
    if uploaded.as_ref() == Some(&data) {
        return;
    }
    if let Some(mut buffer) = buffers.get_mut(&PHONG_LIGHTS_BUFFER) {
        buffer.set_data(data);
        *uploaded = Some(data);
    }
}
