//! What each shading mode computes for a pixel, on the CPU: the shader's flat, Gouraud and
//! Phong shading over the library's one formula, so the inspector can say what the GPU drew.

use bevy::prelude::*;

use crate::{
    lighting::{LightSample, LightingOptions, SurfaceCoefficients, displayed, total_intensity},
    material::ShadingMode,
};

/// The formula as the shader evaluates it at one place: the surface, the lights and where the
/// viewer is, so that only the position and the normal change between the modes.
pub(super) struct ShadingModel<'a> {
    pub options: LightingOptions,
    /// Its colour is `C` at the pixel.
    pub surface: SurfaceCoefficients,
    pub lights: &'a [LightSample],
    /// The camera's position, or `None` for an orthographic camera looking along `-back`.
    pub eye: Option<Vec3>,
    pub back: Vec3,
    pub textured: bool,
    pub unlit: bool,
}

impl ShadingModel<'_> {
    pub fn view(&self, position: Vec3) -> Vec3 {
        self.eye.map_or(self.back, |eye| eye - position)
    }

    fn intensity(&self, position: Vec3, normal: Vec3) -> Vec3 {
        let view = self.view(position);
        total_intensity(
            &self.options,
            &self.surface,
            self.lights,
            position,
            normal,
            view,
        )
    }

    fn shade(&self, position: Vec3, normal: Vec3) -> Vec3 {
        displayed(self.intensity(position, normal), self.surface.color)
    }

    /// What `mode` computes for the pixel whose surface point is `point`, on the triangle
    /// `corners` (world space) with the vertex normals `normals`, at barycentric `weights`.
    pub fn mode_value(
        &self,
        mode: ShadingMode,
        point: Vec3,
        normal: Vec3,
        corners: [Vec3; 3],
        normals: Option<[Vec3; 3]>,
        weights: Vec3,
    ) -> Vec3 {
        if self.unlit {
            return self.surface.color.clamp(Vec3::ZERO, Vec3::ONE);
        }
        match (mode, normals) {
            (ShadingMode::Flat, _) => {
                // The shader takes the plane from the position's screen-space derivatives and
                // turns it to face the viewer; it evaluates at the provoking (first) vertex.
                let first = corners[0];
                let mut face = (corners[1] - first)
                    .cross(corners[2] - first)
                    .normalize_or_zero();
                if face.dot(self.view(first)) < 0.0 {
                    face = -face;
                }
                self.shade(first, face)
            }
            // Textured, the vertices' I is blended and multiplied by the pixel's C; untextured,
            // the vertices' colours are blended, as the lecture's Gouraud shading does.
            (ShadingMode::Gouraud, Some(normals)) if self.textured => {
                let blended: Vec3 = (0..3)
                    .map(|i| weights[i] * self.intensity(corners[i], normals[i]))
                    .sum();
                displayed(blended, self.surface.color)
            }
            (ShadingMode::Gouraud, Some(normals)) => (0..3)
                .map(|i| weights[i] * self.shade(corners[i], normals[i]))
                .sum(),
            _ => self.shade(point, normal),
        }
    }
}
