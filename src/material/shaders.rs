//! The project's WGSL files, in one table: each is embedded in the binary under
//! `embedded://phong_lab/shaders/NAME` (so the app finds it from any folder) and watched at
//! `shaders/NAME` (so saving it reloads it when run from the source tree), and kept loaded.
//! Also what every material of the project shares in its pipeline.

use bevy::{
    asset::io::embedded::EmbeddedAssetRegistry,
    prelude::*,
    render::render_resource::{RenderPipelineDescriptor, TextureFormat},
    shader::ShaderDefVal,
};
use std::path::Path;

use super::MAX_PHONG_LIGHTS;

/// One WGSL file of `shaders/`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ShaderFile {
    /// Its name in `shaders/`.
    pub name: &'static str,
    /// Its asset path, `embedded://phong_lab/shaders/NAME`.
    pub path: &'static str,
    source: &'static [u8],
}

impl ShaderFile {
    /// Its text, as embedded.
    pub fn source(&self) -> &'static [u8] {
        self.source
    }
}

macro_rules! shader_file {
    ($name:literal) => {
        ShaderFile {
            name: $name,
            path: concat!("embedded://phong_lab/shaders/", $name),
            source: include_bytes!(concat!("../../shaders/", $name)),
        }
    };
}

/// The formula in WGSL, `#import phong_lab::lighting`.
pub const LIGHTING: ShaderFile = shader_file!("phong_lighting.wgsl");
/// What every pipeline of [`PhongMaterial`](super::PhongMaterial) shares: its uniform and the
/// vertex input, `#import phong_lab::material`.
pub const MATERIAL: ShaderFile = shader_file!("phong_material.wgsl");
/// [`PhongMaterial`](super::PhongMaterial)'s vertex and fragment stages.
pub const PHONG: ShaderFile = shader_file!("phong.wgsl");
/// The light marker's fragment stage.
pub const MARKER: ShaderFile = shader_file!("light_marker.wgsl");
/// Exercise mode's contract, `#import phong_lab::exercise::{Fragment, Light, Material, texel}`.
pub const EXERCISE: ShaderFile = shader_file!("exercise.wgsl");
/// The bench's floor: a material that does no work.
pub const UNLIT: ShaderFile = shader_file!("unlit.wgsl");
/// The render scale's pass: a view's smaller picture spread over its viewport, nearest.
pub const UPSCALE: ShaderFile = shader_file!("upscale.wgsl");

/// Every shader of the project.
pub const ALL: [ShaderFile; 7] = [LIGHTING, MATERIAL, PHONG, MARKER, EXERCISE, UNLIT, UPSCALE];

/// The project's shaders, loaded for the app's lifetime, in [`ALL`]'s order.
#[derive(Resource)]
pub struct PhongShaders(Vec<(ShaderFile, Handle<Shader>)>);

impl PhongShaders {
    /// The handle of `file`.
    pub fn get(&self, file: ShaderFile) -> Handle<Shader> {
        let found = self.0.iter().find(|(f, _)| *f == file);
        found.map(|(_, handle)| handle.clone()).unwrap_or_default()
    }

    /// Every handle.
    pub fn ids(&self) -> Vec<AssetId<Shader>> {
        self.0.iter().map(|(_, handle)| handle.id()).collect()
    }
}

/// Embeds and loads every shader of [`ALL`].
pub(super) fn plugin(app: &mut App) {
    for file in ALL {
        let watched_path = Path::new("shaders").join(file.name);
        let asset_path = Path::new("phong_lab/shaders").join(file.name);
        app.world_mut()
            .resource_mut::<EmbeddedAssetRegistry>()
            .insert_asset(watched_path, &asset_path, file.source);
    }
    let asset_server = app.world().resource::<AssetServer>();
    let loaded = ALL.map(|file| (file, asset_server.load(file.path)));
    app.insert_resource(PhongShaders(loaded.to_vec()));
}

/// The `Material` functions every material of the project has alike: no prepass and no shadow
/// pass, since the course's formula has neither.
macro_rules! no_prepass_and_no_shadows {
    () => {
        fn enable_prepass() -> bool {
            false
        }

        fn enable_shadows() -> bool {
            false
        }
    };
}
pub(crate) use no_prepass_and_no_shadows;

/// Gives both stages of a material's pipeline the defs every material compiles with (the
/// light count, and `SRGB_TARGET` for a main pass writing to an sRGB `target_format`) and
/// `defs`.
pub(crate) fn add_shader_defs(
    descriptor: &mut RenderPipelineDescriptor,
    target_format: TextureFormat,
    defs: impl IntoIterator<Item = ShaderDefVal>,
) {
    let mut all = vec![ShaderDefVal::UInt(
        "MAX_PHONG_LIGHTS".into(),
        MAX_PHONG_LIGHTS,
    )];
    if target_format.is_srgb() {
        all.push("SRGB_TARGET".into());
    }
    all.extend(defs);
    descriptor.vertex.shader_defs.extend(all.clone());
    if let Some(fragment) = descriptor.fragment.as_mut() {
        fragment.shader_defs.extend(all);
    }
}
