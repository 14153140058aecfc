use bevy::{
    mesh::MeshVertexBufferLayoutRef,
    pbr::{MaterialPipeline, MaterialPipelineKey},
    prelude::*,
    render::{
        render_resource::{
            AsBindGroup, PolygonMode, RenderPipelineDescriptor, SpecializedMeshPipelineError,
        },
        storage::ShaderBuffer,
    },
    shader::{ShaderDefVal, ShaderRef},
};

use super::student::{LoadedSceneFormula, SceneFormula, StudentFormula};
use super::{
    LightSlot, LightingSettings, MAX_PHONG_LIGHTS, PHONG_LIGHTS_BUFFER, ShadingMode,
    shaders::{PHONG, add_shader_defs, no_prepass_and_no_shadows},
};
use crate::lighting::SurfaceCoefficients;

/// A surface lit by the course's formula: object colour `C`, `Ka`, `Kd`, `Ks`, shininess `n`.
///
/// Colours are the formula's values, 0..1 per channel; a channel of 0.5 shows as 128 on screen.
/// Lights come from [`PhongLight`](super::PhongLight) entities, shared by every material through
/// one GPU buffer, so moving or recolouring a light never touches the materials.
#[derive(Asset, TypePath, AsBindGroup, Debug, Clone)]
#[bind_group_data(PhongMaterialKey)]
pub struct PhongMaterial {
    /// `C`, the object's colour; its alpha is used by a [`translucent`](Self::translucent)
    /// material only.
    #[uniform(0)]
    pub color: Vec4,
    /// `Ka`.
    #[uniform(0)]
    pub ka: f32,
    /// `Kd`.
    #[uniform(0)]
    pub kd: f32,
    /// `Ks`.
    #[uniform(0)]
    pub ks: f32,
    /// `n`; 0 is allowed (the specular term is then `Ks` everywhere, as `x^0 = 1`).
    #[uniform(0)]
    pub shininess: f32,
    /// The shared light buffer (every material binds the same one).
    #[storage(1, read_only)]
    pub(crate) lights: Handle<ShaderBuffer>,
    /// An image whose texel multiplies `C` at each point: `C = texel(u, v) ⊙ color` (the
    /// texel's bytes as they are, no gamma; see [`Texture`](crate::texture::Texture)). Its
    /// sampler is the filter. `None`: `C` is `color` alone.
    #[texture(2)]
    #[sampler(3)]
    pub texture: Option<Handle<Image>>,
    /// Draw the triangles' edges only (lab 15's wire models), still lit by the formula.
    pub wireframe: bool,
    /// Lighting off: the pixel is `C` itself (lab 23's unlit look), whatever the lights.
    pub unlit: bool,
    /// Blend over what is behind: `pixel = α·clamp(I ⊙ C) + (1 − α)·behind`, with α the texel's
    /// alpha times `color`'s. Bevy draws such materials after the opaque ones, each mesh back to
    /// front from the camera (by its centre's depth), without writing depth. An opaque
    /// material covers what is behind whatever its alpha.
    pub translucent: bool,
    /// Where the formula is evaluated; the app keeps it at [`LightingSettings`]'s mode.
    pub(crate) shading: ShadingMode,
    /// The three modes side by side, one per view; the app keeps it at [`LightingSettings`]'s.
    pub(crate) compare: bool,
    /// A student's formula in place of the course's (exercise mode; see
    /// [`install_student_formula`](super::student::install_student_formula)); `None`: the
    /// course's.
    pub student: Option<StudentFormula>,
    /// The scenes' student formula (`--formula`) this material draws with; the app keeps it at
    /// [`LoadedSceneFormula`] while [`LightingSettings::student_formula`] is on, `None` otherwise.
    pub(crate) scene_formula: Option<SceneFormula>,
    /// How many light slots the pipeline's light loop runs over; the app keeps it at the lights'
    /// count, so a one-light scene's loop is one unrolled step (on a CPU renderer every pixel
    /// pays for the loop). More than the lights in use is exact too: the loop stops at the
    /// buffer's count.
    pub(crate) light_count: u32,
}

/// What selects one of the material's pipelines.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PhongMaterialKey {
    /// The material's [`PhongMaterial::wireframe`].
    pub wireframe: bool,
    /// Whether the material has a [`PhongMaterial::texture`] (the mesh's UVs are then read).
    pub textured: bool,
    /// The material's [`PhongMaterial::unlit`].
    pub unlit: bool,
    /// The material's [`PhongMaterial::translucent`].
    pub translucent: bool,
    /// Where the material evaluates the formula (the app keeps it at [`LightingSettings`]'s mode).
    pub shading: ShadingMode,
    /// Whether each view picks its own mode ([`LightingSettings::compare`]).
    pub compare: bool,
    /// The material's [`PhongMaterial::student`] formula.
    pub student: Option<StudentFormula>,
    /// The scenes' student formula the material draws with (`--formula`).
    pub scene_formula: Option<SceneFormula>,
    /// How many light slots the light loop runs over (the app keeps it at the lights' count,
    /// at most [`MAX_PHONG_LIGHTS`](super::MAX_PHONG_LIGHTS)).
    pub light_count: u32,
}

impl From<&PhongMaterial> for PhongMaterialKey {
    fn from(material: &PhongMaterial) -> Self {
        Self {
            wireframe: material.wireframe,
            textured: material.texture.is_some(),
            unlit: material.unlit,
            translucent: material.translucent,
            shading: material.shading,
            compare: material.compare,
            student: material.student,
            scene_formula: material.scene_formula,
            light_count: material.light_count,
        }
    }
}

/// Keeps every material at the app's shading mode (or the three side by side), formula (the
/// course's or the student's) and light count: switching touches each material once, and the
/// pipeline of each mode is compiled once and cached. Exercise mode's materials keep their own
/// formula; the warm-up's keep their mode and follow the light count, so that the pipelines they
/// compile are the ones the scene will ask for.
pub(super) fn apply_shading_mode(
    settings: Res<LightingSettings>,
    loaded: Res<LoadedSceneFormula>,
    warmup: Option<Res<super::warmup::WarmupMaterials>>,
    slots: Query<&LightSlot>,
    mut materials: ResMut<Assets<PhongMaterial>>,
) {
    let formula = loaded.formula.filter(|_| settings.student_formula);
    let light_count = slots.iter().map(|slot| slot.0 + 1).max().unwrap_or(0);
    let is_warmup = |id: AssetId<PhongMaterial>| warmup.as_ref().is_some_and(|w| w.contains(id));
    let wanted = |id, material: &PhongMaterial| {
        if is_warmup(id) {
            let m = material;
            return (m.shading, m.compare, m.scene_formula, light_count);
        }
        let formula = formula.filter(|_| material.student.is_none());
        (settings.shading, settings.compare, formula, light_count)
    };
    let current = |m: &PhongMaterial| (m.shading, m.compare, m.scene_formula, m.light_count);
    let stale: Vec<AssetId<PhongMaterial>> = materials
        .iter()
        .filter(|(id, m)| current(m) != wanted(*id, m))
        .map(|(id, _)| id)
        .collect();
    for id in stale {
        if let Some(mut m) = materials.get_mut(id) {
            (m.shading, m.compare, m.scene_formula, m.light_count) = wanted(id, &m);
        }
    }
}

impl Default for PhongMaterial {
    fn default() -> Self {
        Self::from(SurfaceCoefficients::default())
    }
}

impl From<SurfaceCoefficients> for PhongMaterial {
    fn from(s: SurfaceCoefficients) -> Self {
        Self {
            color: s.color.extend(1.0),
            ka: s.ka,
            kd: s.kd,
            ks: s.ks,
            shininess: s.shininess,
            lights: PHONG_LIGHTS_BUFFER,
            texture: None,
            wireframe: false,
            unlit: false,
            translucent: false,
            shading: ShadingMode::Phong,
            compare: false,
            student: None,
            scene_formula: None,
            light_count: MAX_PHONG_LIGHTS,
        }
    }
}

impl PhongMaterial {
    /// The lecture's defaults (Ka 0.3, Kd 1, Ks 1, n 128) with the given object colour.
    pub fn with_color(color: Vec3) -> Self {
        Self::from(SurfaceCoefficients { color, ..default() })
    }

    /// This material with `texture` multiplying its colour.
    pub fn with_texture(self, texture: Handle<Image>) -> Self {
        Self {
            texture: Some(texture),
            ..self
        }
    }

    /// This material [`translucent`](Self::translucent), its colour's alpha `alpha` (which
    /// multiplies its texel's).
    pub fn with_alpha(mut self, alpha: f32) -> Self {
        self.color.w = alpha;
        self.translucent = true;
        self
    }

    /// The material's coefficients as the CPU formula takes them.
    pub fn coefficients(&self) -> SurfaceCoefficients {
        SurfaceCoefficients {
            color: self.color.truncate(),
            ka: self.ka,
            kd: self.kd,
            ks: self.ks,
            shininess: self.shininess,
        }
    }
}

impl Material for PhongMaterial {
    fn vertex_shader() -> ShaderRef {
        PHONG.path.into()
    }

    fn fragment_shader() -> ShaderRef {
        PHONG.path.into()
    }

    fn alpha_mode(&self) -> AlphaMode {
        if self.translucent {
            AlphaMode::Blend
        } else {
            AlphaMode::Opaque
        }
    }

    no_prepass_and_no_shadows!();

    fn specialize(
        _pipeline: &MaterialPipeline,
        descriptor: &mut RenderPipelineDescriptor,
        layout: &MeshVertexBufferLayoutRef,
        key: MaterialPipelineKey<Self>,
    ) -> Result<(), SpecializedMeshPipelineError> {
        let mut defs: Vec<ShaderDefVal> = Vec::new();
        let modes: &[&str] = match (key.bind_group_data.compare, key.bind_group_data.shading) {
            (true, _) => &["COMPARE_VIEWS", "FLAT_OUTPUT", "GOURAUD_OUTPUT"],
            (false, ShadingMode::Flat) => &["SHADING_FLAT", "FLAT_OUTPUT"],
            (false, ShadingMode::Gouraud) => &["SHADING_GOURAUD", "GOURAUD_OUTPUT"],
            (false, ShadingMode::Phong) => &[],
        };
        defs.extend(modes.iter().map(|&def| def.into()));
        let mut attributes = vec![
            Mesh::ATTRIBUTE_POSITION.at_shader_location(0),
            Mesh::ATTRIBUTE_NORMAL.at_shader_location(1),
        ];
        defs.push(ShaderDefVal::UInt(
            "LIGHT_COUNT".into(),
            key.bind_group_data.light_count.min(MAX_PHONG_LIGHTS),
        ));
        if key.bind_group_data.unlit {
            defs.push("UNLIT".into());
        }
        if key.bind_group_data.translucent {
            defs.push("TRANSLUCENT".into());
        }
        if key.bind_group_data.textured {
            defs.push("TEXTURED".into());
            attributes.push(Mesh::ATTRIBUTE_UV_0.at_shader_location(2));
        }
        descriptor.vertex.buffers = vec![layout.0.get_layout(&attributes)?];
        if let Some(formula) = key.bind_group_data.scene_formula {
            let shader = super::student::scene_pipeline_shader();
            descriptor.vertex.shader = shader.clone();
            if let Some(fragment) = descriptor.fragment.as_mut() {
                fragment.shader = shader;
            }
            let flags = [
                (true, "STUDENT_FORMULA"),
                (formula.point, "COVERS_POINT"),
                (formula.spot, "COVERS_SPOT"),
                (formula.reads_texel, "STUDENT_READS_TEXEL"),
            ];
            defs.extend(
                flags
                    .iter()
                    .filter(|(on, _)| *on)
                    .map(|(_, def)| (*def).into()),
            );
            // The contract's `texel` reads the largest image where no mip level can be picked.
            descriptor.vertex.shader_defs.push("VERTEX_STAGE".into());
        }
        if let Some(student) = key.bind_group_data.student {
            let shader = super::student::pipeline_shader(student);
            descriptor.vertex.shader = shader.clone();
            if let Some(fragment) = descriptor.fragment.as_mut() {
                fragment.shader = shader;
            }
        }
        add_shader_defs(descriptor, key.mesh_key.target_format(), defs);
        if key.bind_group_data.wireframe {
            descriptor.primitive.polygon_mode = PolygonMode::Line;
        }
        Ok(())
    }
}
