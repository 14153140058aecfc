//! Shared by the integration tests: a ray-cast reference of the probe built on the library's
//! CPU formula, and pixel comparisons.
#![allow(dead_code)]

use bevy::math::Vec3;
use phong_lab::{
    lighting::{LightingOptions, shade_with, to_8bit},
    scenes::probe::ProbeSettings,
};

/// The reference colour of each pixel whose ray hits the probe's perfect unit sphere, with that
/// point's N·V; `None` where the ray misses (background).
pub struct Reference {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<Option<([u8; 3], f32)>>,
}

/// Ray-casts the probe as `phong-lab render --scene probe` sets it up: a perspective camera
/// with a vertical field of view, aspect = width / height, sampling at pixel centres.
pub fn probe_reference(settings: &ProbeSettings, width: u32, height: u32) -> Reference {
    probe_reference_with(&LightingOptions::default(), settings, width, height)
}

/// [`probe_reference`] with the lighting lab's switches.
pub fn probe_reference_with(
    options: &LightingOptions,
    settings: &ProbeSettings,
    width: u32,
    height: u32,
) -> Reference {
    let lights = [settings.light.sample(settings.light_position)];
    let mut pixels = Vec::with_capacity((width * height) as usize);
    for y in 0..height {
        for x in 0..width {
            let (origin, direction) = pixel_ray(settings, width, height, x, y);
            pixels.push(hit_unit_sphere(origin, direction).map(|point| {
                let normal = point;
                let view = (origin - point).normalize();
                let color = shade_with(options, &settings.surface, &lights, point, normal, view);
                (to_8bit(color), normal.dot(view))
            }));
        }
    }
    Reference {
        width,
        height,
        pixels,
    }
}

/// The ray through the centre of pixel (x, y) of the probe's perspective camera.
pub fn pixel_ray(
    settings: &ProbeSettings,
    width: u32,
    height: u32,
    x: u32,
    y: u32,
) -> (Vec3, Vec3) {
    camera_ray(
        &settings.camera_transform(),
        settings.fov_degrees,
        width,
        height,
        x,
        y,
    )
}

/// The ray through the centre of pixel (x, y) of a perspective camera.
pub fn camera_ray(
    camera: &bevy::transform::components::Transform,
    fov_degrees: f32,
    width: u32,
    height: u32,
    x: u32,
    y: u32,
) -> (Vec3, Vec3) {
    let tan_half = (fov_degrees.to_radians() / 2.0).tan();
    let aspect = width as f32 / height as f32;
    let ndc_x = (x as f32 + 0.5) / width as f32 * 2.0 - 1.0;
    let ndc_y = 1.0 - (y as f32 + 0.5) / height as f32 * 2.0;
    let local = Vec3::new(ndc_x * tan_half * aspect, ndc_y * tan_half, -1.0);
    (camera.translation, (camera.rotation * local).normalize())
}

/// The pixel a world point falls on, for the probe's camera.
pub fn project(settings: &ProbeSettings, width: u32, height: u32, point: Vec3) -> (u32, u32) {
    project_with(
        &settings.camera_transform(),
        settings.fov_degrees,
        width,
        height,
        point,
    )
}

/// The pixel a world point falls on, for a perspective camera.
pub fn project_with(
    camera: &bevy::transform::components::Transform,
    fov_degrees: f32,
    width: u32,
    height: u32,
    point: Vec3,
) -> (u32, u32) {
    let local = camera.rotation.inverse() * (point - camera.translation);
    let tan_half = (fov_degrees.to_radians() / 2.0).tan();
    let aspect = width as f32 / height as f32;
    let ndc_x = local.x / (-local.z * tan_half * aspect);
    let ndc_y = local.y / (-local.z * tan_half);
    let x = (ndc_x + 1.0) / 2.0 * width as f32;
    let y = (1.0 - ndc_y) / 2.0 * height as f32;
    (x as u32, y as u32)
}

/// The nearest intersection of a ray with the unit sphere at the origin.
fn hit_unit_sphere(origin: Vec3, direction: Vec3) -> Option<Vec3> {
    let b = origin.dot(direction);
    let c = origin.length_squared() - 1.0;
    let discriminant = b * b - c;
    if discriminant < 0.0 {
        return None;
    }
    let t = -b - discriminant.sqrt();
    (t > 0.0).then(|| origin + t * direction)
}

/// How a render compares with a reference on the pixels whose N·V is above a threshold.
#[derive(Debug)]
pub struct Comparison {
    pub compared: usize,
    pub within_tolerance: usize,
    pub max_difference: u8,
    pub worst_pixel: (u32, u32),
}

impl Comparison {
    pub fn fraction_within(&self) -> f64 {
        self.within_tolerance as f64 / self.compared.max(1) as f64
    }
}

pub fn compare(
    reference: &Reference,
    rendered: &image::RgbImage,
    min_n_dot_v: f32,
    tolerance: u8,
) -> Comparison {
    assert_eq!(rendered.dimensions(), (reference.width, reference.height));
    let mut result = Comparison {
        compared: 0,
        within_tolerance: 0,
        max_difference: 0,
        worst_pixel: (0, 0),
    };
    for (index, pixel) in reference.pixels.iter().enumerate() {
        let Some((expected, n_dot_v)) = pixel else {
            continue;
        };
        if *n_dot_v <= min_n_dot_v {
            continue;
        }
        let x = index as u32 % reference.width;
        let y = index as u32 / reference.width;
        let got = rendered.get_pixel(x, y).0;
        let difference = (0..3).map(|c| got[c].abs_diff(expected[c])).max().unwrap();
        result.compared += 1;
        if difference <= tolerance {
            result.within_tolerance += 1;
        }
        if difference > result.max_difference {
            result.max_difference = difference;
            result.worst_pixel = (x, y);
        }
    }
    result
}

/// The probe's textured sphere as Bevy builds it (its triangles, vertex normals and UVs),
/// turned as the probe turns it, for a reference that reads the texture where the GPU does.
pub struct TexturedSphere {
    positions: Vec<Vec3>,
    normals: Vec<Vec3>,
    uvs: Vec<bevy::math::Vec2>,
    triangles: Vec<[usize; 3]>,
}

impl TexturedSphere {
    pub fn new(sectors: u32, stacks: u32) -> Self {
        use bevy::math::primitives::Sphere;
        use bevy::mesh::{Indices, Mesh, Meshable, VertexAttributeValues};
        use phong_lab::scenes::probe::ProbeTexture;
        let mesh = Sphere::new(1.0).mesh().uv(sectors, stacks);
        let rotation = ProbeTexture::SPHERE_ROTATION;
        let vec3s = |attribute| match mesh.attribute(attribute) {
            Some(VertexAttributeValues::Float32x3(values)) => values
                .iter()
                .map(|v| rotation * Vec3::from_array(*v))
                .collect::<Vec<_>>(),
            _ => panic!("the sphere has float3 positions and normals"),
        };
        let uvs = match mesh.attribute(Mesh::ATTRIBUTE_UV_0) {
            Some(VertexAttributeValues::Float32x2(values)) => values
                .iter()
                .map(|v| bevy::math::Vec2::from_array(*v))
                .collect(),
            _ => panic!("the sphere has UVs"),
        };
        let indices: Vec<usize> = match mesh.indices() {
            Some(Indices::U16(i)) => i.iter().map(|&i| i as usize).collect(),
            Some(Indices::U32(i)) => i.iter().map(|&i| i as usize).collect(),
            None => panic!("the sphere is indexed"),
        };
        Self {
            positions: vec3s(Mesh::ATTRIBUTE_POSITION),
            normals: vec3s(Mesh::ATTRIBUTE_NORMAL),
            uvs,
            triangles: indices.chunks(3).map(|t| [t[0], t[1], t[2]]).collect(),
        }
    }

    /// Where a ray meets the mesh first: the point, the interpolated normal and UV
    /// (perspective-correct interpolation is the barycentric one on the triangle itself).
    pub fn hit(&self, origin: Vec3, direction: Vec3) -> Option<(Vec3, Vec3, bevy::math::Vec2)> {
        // Only rays that come near the sphere can meet its triangles.
        hit_unit_sphere(origin, direction)?;
        let (t, index, w) = nearest_triangle(&self.positions, &self.triangles, origin, direction)?;
        let [a, b, c] = self.triangles[index];
        let normal = self.normals[a] * w.x + self.normals[b] * w.y + self.normals[c] * w.z;
        let uv = self.uvs[a] * w.x + self.uvs[b] * w.y + self.uvs[c] * w.z;
        Some((origin + t * direction, normal, uv))
    }
}

/// The nearest triangle a ray meets (Möller–Trumbore): its distance along the ray, its index
/// and the barycentric coordinates of the hit.
pub fn nearest_triangle(
    positions: &[Vec3],
    triangles: &[[usize; 3]],
    origin: Vec3,
    direction: Vec3,
) -> Option<(f32, usize, Vec3)> {
    let mut best: Option<(f32, usize, Vec3)> = None;
    for (index, [a, b, c]) in triangles.iter().enumerate() {
        let p0 = positions[*a];
        let (e1, e2) = (positions[*b] - p0, positions[*c] - p0);
        let p = direction.cross(e2);
        let det = e1.dot(p);
        if det.abs() < 1e-9 {
            continue;
        }
        let s = origin - p0;
        let u = s.dot(p) / det;
        let q = s.cross(e1);
        let v = direction.dot(q) / det;
        let t = e2.dot(q) / det;
        if u < 0.0 || v < 0.0 || u + v > 1.0 || t <= 0.0 {
            continue;
        }
        if best.is_none_or(|(best_t, _, _)| t < best_t) {
            best = Some((t, index, Vec3::new(1.0 - u - v, u, v)));
        }
    }
    best
}

/// The textured probe's reference: each pixel's ray meets the mesh, the texture is read at
/// the interpolated UV with `filter` (level 0), `C = texel ⊙ object colour`, and the library's
/// CPU formula lights it. Pixels whose `nearest` texel is a float's width from a texel edge
/// are left out (`None`): there either texel is right.
pub fn textured_probe_reference(
    settings: &ProbeSettings,
    texture: &phong_lab::texture::Texture,
    filter: phong_lab::texture::TextureFilter,
    width: u32,
    height: u32,
) -> Reference {
    use phong_lab::{lighting::SurfaceCoefficients, texture::TextureFilter};
    let sphere = TexturedSphere::new(settings.sphere.x, settings.sphere.y);
    let lights = [settings.light.sample(settings.light_position)];
    let size = texture.size();
    let mut pixels = Vec::with_capacity((width * height) as usize);
    for y in 0..height {
        for x in 0..width {
            let (origin, direction) = pixel_ray(settings, width, height, x, y);
            pixels.push(
                sphere
                    .hit(origin, direction)
                    .and_then(|(point, normal, uv)| {
                        let texel = uv * size;
                        let edge = (texel - texel.round()).abs().min_element();
                        if filter == TextureFilter::Nearest && edge < 1e-3 {
                            return None;
                        }
                        let read = texture.sample(uv, filter, 0.0).value.truncate();
                        let surface = SurfaceCoefficients {
                            color: read * settings.surface.color,
                            ..settings.surface
                        };
                        let view = (origin - point).normalize();
                        let color = shade_with(
                            &LightingOptions::default(),
                            &surface,
                            &lights,
                            point,
                            normal,
                            view,
                        );
                        Some((to_8bit(color), normal.normalize().dot(view)))
                    }),
            );
        }
    }
    Reference {
        width,
        height,
        pixels,
    }
}
