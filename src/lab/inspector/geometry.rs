//! The hit triangle as the mesh holds it: its corners' indices, normals and UVs, the normal
//! matrix, and where a pixel's neighbours' rays meet its plane.

use bevy::{
    mesh::{Indices, VertexAttributeValues},
    prelude::*,
};

/// The hit triangle's three vertex indices in the mesh.
pub(super) fn triangle_corners(mesh: &Mesh, triangle: usize) -> Option<[usize; 3]> {
    let corner = |k: usize| -> Option<usize> {
        let i = triangle * 3 + k;
        match mesh.indices() {
            Some(Indices::U16(indices)) => indices.get(i).map(|&v| v as usize),
            Some(Indices::U32(indices)) => indices.get(i).map(|&v| v as usize),
            None => Some(i),
        }
    };
    Some([corner(0)?, corner(1)?, corner(2)?])
}

/// The hit triangle's three vertex normals, in world space (the inverse-transpose normal
/// matrix, as the shader's), from the mesh's normals and indices.
pub(super) fn vertex_normals(
    mesh: &Mesh,
    triangle: usize,
    normal_matrix: Mat3,
) -> Option<[Vec3; 3]> {
    let normals = mesh.attribute(Mesh::ATTRIBUTE_NORMAL)?.as_float3()?;
    let corners = triangle_corners(mesh, triangle)?;
    let normal = |k: usize| {
        let n = Vec3::from(*normals.get(corners[k])?);
        Some((normal_matrix * n).normalize_or_zero())
    };
    Some([normal(0)?, normal(1)?, normal(2)?])
}

/// The hit triangle's three vertex UVs.
pub(super) fn vertex_uvs(mesh: &Mesh, triangle: usize) -> Option<[Vec2; 3]> {
    let VertexAttributeValues::Float32x2(uvs) = mesh.attribute(Mesh::ATTRIBUTE_UV_0)? else {
        return None;
    };
    let corners = triangle_corners(mesh, triangle)?;
    let uv = |k: usize| uvs.get(corners[k]).map(|uv| Vec2::from(*uv));
    Some([uv(0)?, uv(1)?, uv(2)?])
}

/// The UV where a ray meets the plane of the triangle `corners` (world space) with vertex UVs
/// `uvs`, from the barycentric coordinates of that point on the plane.
pub(super) fn uv_on_plane(ray: Ray3d, corners: [Vec3; 3], uvs: [Vec2; 3]) -> Option<Vec2> {
    let (e1, e2) = (corners[1] - corners[0], corners[2] - corners[0]);
    let plane = InfinitePlane3d::new(e1.cross(e2));
    let distance = ray.intersect_plane(corners[0], plane)?;
    let d = ray.get_point(distance) - corners[0];
    let (d11, d12, d22) = (e1.dot(e1), e1.dot(e2), e2.dot(e2));
    let (d1, d2) = (d.dot(e1), d.dot(e2));
    let det = d11 * d22 - d12 * d12;
    if det.abs() < f32::EPSILON {
        return None;
    }
    let v = (d22 * d1 - d12 * d2) / det;
    let w = (d11 * d2 - d12 * d1) / det;
    Some(uvs[0] * (1.0 - v - w) + uvs[1] * v + uvs[2] * w)
}

/// The rays through the pixel's 2 × 2 quad, whose differences the GPU takes for a texture's
/// level of detail: its top-left pixel, the one right of it and the one below.
pub(super) fn quad_rays(
    camera: &Camera,
    eye: &GlobalTransform,
    pixel: UVec2,
) -> [Option<Ray3d>; 3] {
    let quad = pixel & !UVec2::ONE;
    let scale = camera.target_scaling_factor().unwrap_or(1.0);
    [UVec2::ZERO, UVec2::X, UVec2::Y].map(|step| {
        let cursor = ((quad + step).as_vec2() + 0.5) / scale;
        camera.viewport_to_world(eye, cursor).ok()
    })
}

/// The normal at a hit and the normal matrix of the object's transform. Bevy's ray cast turns
/// the interpolated normal with the model matrix itself, which is wrong under non-uniform
/// scale (the crane's arms): this undoes it and uses the inverse transpose, as the shader does.
pub(super) fn hit_normal(transform: &GlobalTransform, ray_cast_normal: Vec3) -> (Vec3, Mat3) {
    let model = Mat3::from(transform.affine().matrix3);
    let normal_matrix = model.inverse().transpose();
    let normal = (normal_matrix * (model.inverse() * ray_cast_normal)).normalize_or_zero();
    (normal, normal_matrix)
}
