//! What a textured material gives at the inspected point: the texel read with the material's
//! filter at the GPU's level of detail, and the material's `C` there.

use bevy::{picking::mesh_picking::ray_cast::RayMeshHit, prelude::*};

use super::geometry::{uv_on_plane, vertex_uvs};
use crate::{
    lighting::SurfaceCoefficients,
    material::PhongMaterial,
    texture::{Texture, TextureFilter, TextureRead},
};

/// The material's coefficients at a hit, its colour the formula's `C` there (the texel times
/// the material colour when textured), and what the texture gave.
pub(super) fn surface_at_hit(
    material: &PhongMaterial,
    images: &Assets<Image>,
    hit: &RayMeshHit,
    triangle: Option<(usize, &Mesh)>,
    quad: [Option<Ray3d>; 3],
) -> (SurfaceCoefficients, Option<TexturePoint>) {
    let corners = hit.triangle.unwrap_or([hit.point; 3]);
    let texture = material
        .texture
        .as_ref()
        .and_then(|image| images.get(image))
        .zip(hit.uv)
        .and_then(|(image, uv)| {
            let uvs = triangle.and_then(|(t, mesh)| vertex_uvs(mesh, t));
            texture_point(image, material.color.truncate(), uv, (corners, uvs), quad)
        });
    let mut surface = material.coefficients();
    if let Some(texture) = &texture {
        surface.color = texture.read.value.truncate() * texture.material_color;
    }
    (surface, texture)
}

/// What the material's texture gives at the hit: the UV, the level of detail and the read.
/// The level of detail is the GPU's: from the UVs where the rays through the pixel's quad
/// (`quad`: its top-left pixel, the one right of it, the one below) meet the triangle's plane,
/// the larger of the two steps in texels, as `log2`.
pub(super) fn texture_point(
    image: &Image,
    material_color: Vec3,
    uv: Vec2,
    triangle: ([Vec3; 3], Option<[Vec2; 3]>),
    quad: [Option<Ray3d>; 3],
) -> Option<TexturePoint> {
    let (texture, filter) = Texture::from_image(image)?;
    let size = texture.size();
    let (corners, uvs) = triangle;
    let uv_at = |ray: Option<Ray3d>| uv_on_plane(ray?, corners, uvs?);
    let [origin, right, down] = quad.map(uv_at);
    let step = |next: Option<Vec2>| Some(((next? - origin?) * size).length());
    let texels_per_pixel = step(right).unwrap_or(0.0).max(step(down).unwrap_or(0.0));
    let lod = if texels_per_pixel > 1.0 {
        texels_per_pixel.log2()
    } else {
        0.0
    };
    Some(TexturePoint {
        uv,
        filter,
        lod,
        read: texture.sample(uv, filter, lod),
        material_color,
    })
}

/// What a texture gave at the inspected point: where it was read, how, and the texels it
/// weighed (`nearest`: one; `linear`: four with their weights; `mipmap`: four in each of the two
/// levels around the level of detail).
#[derive(Clone, Debug, PartialEq)]
pub struct TexturePoint {
    /// The interpolated texture coordinates.
    pub uv: Vec2,
    /// The filter the material's image is read with.
    pub filter: TextureFilter,
    /// The level of detail, `log2` of texels per pixel, from the UV's change to the next
    /// pixel right and down (what `mipmap` reads by; 0 when magnified).
    pub lod: f32,
    /// The value read and the texels it weighed.
    pub read: TextureRead,
    /// The material's own colour, which the texel multiplies.
    pub material_color: Vec3,
}
