//! What the probe scene's options set up together: the light's kind, the texture, the
//! attenuation and the whole [`ProbeSettings`], each failure one line to print. (The options'
//! values alone are parsed in `parse`.)

use std::sync::Arc;

use bevy::math::Vec3;

use super::args::ProbeArgs;
use crate::{
    lighting::{Attenuation, DEFAULT_SPOT_DEG, LightKind, LightKindName, SurfaceCoefficients},
    material::PhongLight,
    scenes::probe::{ProbeSettings, ProbeTexture},
    texture::{self, Texture},
};

impl ProbeArgs {
    /// The light's kind as `--light-kind`, `--light-dir` and `--spot` set it, for a light at
    /// `light_position`; an option that the kind does not use is an error.
    pub fn light_kind(&self, light_position: Vec3) -> Result<LightKind, String> {
        let kind = self.light_kind.unwrap_or(LightKindName::Point);
        if self.spot.is_some() && kind != LightKindName::Spot {
            return Err("error: --spot shapes a spotlight: give --light-kind spot too".into());
        }
        if self.light_dir.is_some() && kind == LightKindName::Point {
            return Err(
                "error: --light-dir aims a directional light or a spot: give --light-kind too"
                    .into(),
            );
        }
        let direction = self
            .light_dir
            .unwrap_or_else(|| (-light_position).try_normalize().unwrap_or(Vec3::NEG_Z));
        let spot = self.spot.map_or(DEFAULT_SPOT_DEG, |spot| (spot.x, spot.y));
        Ok(kind.with(direction, spot))
    }
}

impl ProbeArgs {
    /// The texture `--texture` names, read with `--filter` (`linear` unless given), or the
    /// one-line error for a file that cannot be read or is not a PNG image.
    pub fn texture(&self) -> Result<Option<ProbeTexture>, String> {
        let filter = self.filter.unwrap_or_default();
        let Some(name) = &self.texture else {
            return match self.filter {
                Some(_) => Err("error: --filter reads a texture: give --texture too".into()),
                None => Ok(None),
            };
        };
        let texture = match texture::builtin(name) {
            Some(texture) => texture,
            None => {
                let bad =
                    |why: String| format!("error: invalid value for '--texture': {name}: {why}");
                let bytes = std::fs::read(name).map_err(|e| bad(e.to_string()))?;
                Texture::from_png(&bytes).map_err(|e| bad(e.to_string()))?
            }
        };
        Ok(Some(ProbeTexture {
            texture: Arc::new(texture),
            filter,
        }))
    }
}

impl TryFrom<&ProbeArgs> for ProbeSettings {
    type Error = String;

    /// The probe as the arguments set it up: every option not given keeps
    /// [`ProbeSettings::default`]'s value. Fails with the one line to print for options that do
    /// not go together or a texture file that cannot be read.
    fn try_from(args: &ProbeArgs) -> Result<Self, String> {
        let defaults = ProbeSettings::default();
        let surface = defaults.surface;
        let light_position = args.light_pos.unwrap_or(defaults.light_position);
        Ok(ProbeSettings {
            camera_position: args.camera.unwrap_or(defaults.camera_position),
            fov_degrees: args.fov.unwrap_or(defaults.fov_degrees),
            light_position,
            light: PhongLight {
                color: args.light_color.unwrap_or(defaults.light.color),
                intensity: args.light_intensity.unwrap_or(defaults.light.intensity),
                on: !args.light_off,
                ambient: defaults.light.ambient,
                attenuation: args.attenuation(defaults.light.attenuation),
                kind: args.light_kind(light_position)?,
            },
            surface: SurfaceCoefficients {
                color: args.object_color.unwrap_or(surface.color),
                ka: args.ka.unwrap_or(surface.ka),
                kd: args.kd.unwrap_or(surface.kd),
                ks: args.ks.unwrap_or(surface.ks),
                shininess: args.shininess.unwrap_or(surface.shininess),
            },
            show_marker: false,
            sphere: args.sphere.unwrap_or(defaults.sphere),
            texture: args.texture()?,
        })
    }
}

impl ProbeArgs {
    /// Whether any of the probe's options was given.
    pub fn any_given(&self) -> bool {
        *self != ProbeArgs::default()
    }
}

impl ProbeArgs {
    /// The attenuation asked for, or `default` when `--attenuation` is not given.
    pub fn attenuation(&self, default: Attenuation) -> Attenuation {
        let k = self
            .quadratic
            .unwrap_or(Attenuation::DEFAULT_QUADRATIC.coefficients());
        self.attenuation.unwrap_or(default.mode()).with(k)
    }
}
