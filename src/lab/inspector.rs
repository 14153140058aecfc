//! The formula inspector's numbers: at a point of a lit object, the vectors N, L, V, R, the
//! dot products, the distance and each term, computed by the library's one CPU formula; and
//! what the current shading mode computes for that pixel, which is what the GPU drew there:
//! flat shading evaluates the formula once per triangle (at its first, provoking vertex, with
//! the face's normal), Gouraud shading at the triangle's vertices and blends the colours.

use bevy::{
    mesh::{Indices, VertexAttributeValues},
    picking::mesh_picking::ray_cast::{MeshRayCast, MeshRayCastSettings, RayMeshHit},
    prelude::*,
};

use crate::{
    AppSet,
    lighting::{
        LightSample, LightingOptions, PhongTerms, SurfaceCoefficients, displayed, phong_terms_with,
        to_8bit, total_intensity,
    },
    material::{LightingSettings, PhongLight, PhongMaterial, SceneObject, ShadingMode},
    scenes::Scene,
    scenes::kit::light::LightRig,
    texture::{Texture, TextureFilter, TextureRead},
};

/// Asks the inspector to look at the first lit object along a ray (a click sends one through
/// the pixel under the cursor).
#[derive(Message, Clone, Copy, Debug, PartialEq)]
pub struct InspectRay {
    /// The ray, in world space.
    pub ray: Ray3d,
    /// The pixel the ray goes through, to compare with what the GPU drew there.
    pub pixel: UVec2,
}

/// What the inspector found at a point.
#[derive(Clone, Debug, PartialEq)]
pub struct InspectedPoint {
    /// The object hit.
    pub entity: Entity,
    /// The pixel the ray went through.
    pub pixel: UVec2,
    /// Where the ray hit, in world space.
    pub position: Vec3,
    /// The object's material there; its colour is the formula's `C` at the point (the texel
    /// times the material colour when the object is textured).
    pub surface: SurfaceCoefficients,
    /// What the texture gave there, when the object is textured.
    pub texture: Option<TexturePoint>,
    /// The material is drawn unlit: the pixel is `C`.
    pub unlit: bool,
    /// The lighting lab's switches the formula was evaluated with.
    pub options: LightingOptions,
    /// The shading mode the pixel was drawn in (while comparing, its view's).
    pub shading: ShadingMode,
    /// The formula's terms at the point, per pixel (Phong shading), for each light (one light
    /// in the course's scenes).
    pub terms: Vec<PhongTerms>,
    /// `clamp(I ⊙ C, 0, 1)` at the point with the switched-on terms: what Phong shading draws.
    pub formula: Vec3,
    /// What [`InspectedPoint::shading`] computes for this pixel, which the GPU's pixel is
    /// compared with: [`InspectedPoint::formula`] in Phong shading.
    pub shaded: Vec3,
    /// What the GPU drew at `pixel`, once it has been read back.
    pub rendered: Option<[u8; 3]>,
}

impl InspectedPoint {
    /// `I`, summed over the lights, with the switched-on terms.
    pub fn intensity(&self) -> Vec3 {
        self.terms
            .iter()
            .map(|terms| terms.intensity_with(&self.options))
            .sum()
    }

    /// [`InspectedPoint::formula`] as 8-bit bytes, as the screen shows it.
    pub fn formula_8bit(&self) -> [u8; 3] {
        to_8bit(self.formula)
    }

    /// [`InspectedPoint::shaded`] as 8-bit bytes.
    pub fn shaded_8bit(&self) -> [u8; 3] {
        to_8bit(self.shaded)
    }

    /// What the shading mode loses here: its bytes minus per-pixel Phong's, per channel.
    pub fn mode_loss(&self) -> [i16; 3] {
        byte_difference(self.shaded_8bit(), self.formula_8bit())
    }

    /// The rendered pixel minus what the shading mode computes, per channel, in 1/255 steps.
    pub fn difference(&self) -> Option<[i16; 3]> {
        let shaded = self.shaded_8bit();
        self.rendered.map(|r| byte_difference(r, shaded))
    }
}

fn byte_difference(a: [u8; 3], b: [u8; 3]) -> [i16; 3] {
    [0, 1, 2].map(|c| a[c] as i16 - b[c] as i16)
}

/// The formula as the shader evaluates it at one place: the surface, the lights and where the
/// viewer is, so that only the position and the normal change between the modes.
struct Shader<'a> {
    options: LightingOptions,
    /// Its colour is `C` at the pixel.
    surface: SurfaceCoefficients,
    lights: &'a [LightSample],
    /// The camera's position, or `None` for an orthographic camera looking along `-back`.
    eye: Option<Vec3>,
    back: Vec3,
    textured: bool,
    unlit: bool,
}

impl Shader<'_> {
    fn view(&self, position: Vec3) -> Vec3 {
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
    fn mode_value(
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

/// The hit triangle's three vertex indices in the mesh.
fn triangle_corners(mesh: &Mesh, triangle: usize) -> Option<[usize; 3]> {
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
fn vertex_normals(mesh: &Mesh, triangle: usize, normal_matrix: Mat3) -> Option<[Vec3; 3]> {
    let normals = mesh.attribute(Mesh::ATTRIBUTE_NORMAL)?.as_float3()?;
    let corners = triangle_corners(mesh, triangle)?;
    let normal = |k: usize| {
        let n = Vec3::from(*normals.get(corners[k])?);
        Some((normal_matrix * n).normalize_or_zero())
    };
    Some([normal(0)?, normal(1)?, normal(2)?])
}

/// The hit triangle's three vertex UVs.
fn vertex_uvs(mesh: &Mesh, triangle: usize) -> Option<[Vec2; 3]> {
    let VertexAttributeValues::Float32x2(uvs) = mesh.attribute(Mesh::ATTRIBUTE_UV_0)? else {
        return None;
    };
    let corners = triangle_corners(mesh, triangle)?;
    let uv = |k: usize| uvs.get(corners[k]).map(|uv| Vec2::from(*uv));
    Some([uv(0)?, uv(1)?, uv(2)?])
}

/// The UV where a ray meets the plane of the triangle `corners` (world space) with vertex UVs
/// `uvs`, from the barycentric coordinates of that point on the plane.
fn uv_on_plane(ray: Ray3d, corners: [Vec3; 3], uvs: [Vec2; 3]) -> Option<Vec2> {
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
fn quad_rays(camera: &Camera, eye: &GlobalTransform, pixel: UVec2) -> [Option<Ray3d>; 3] {
    let quad = pixel & !UVec2::ONE;
    let scale = camera.target_scaling_factor().unwrap_or(1.0);
    [UVec2::ZERO, UVec2::X, UVec2::Y].map(|step| {
        let cursor = ((quad + step).as_vec2() + 0.5) / scale;
        camera.viewport_to_world(eye, cursor).ok()
    })
}

/// The material's coefficients at a hit, its colour the formula's `C` there (the texel times
/// the material colour when textured), and what the texture gave.
fn surface_at_hit(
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

/// The normal at a hit and the normal matrix of the object's transform. Bevy's ray cast turns
/// the interpolated normal with the model matrix itself, which is wrong under non-uniform
/// scale (the crane's arms): this undoes it and uses the inverse transpose, as the shader does.
fn hit_normal(transform: &GlobalTransform, ray_cast_normal: Vec3) -> (Vec3, Mat3) {
    let model = Mat3::from(transform.affine().matrix3);
    let normal_matrix = model.inverse().transpose();
    let normal = (normal_matrix * (model.inverse() * ray_cast_normal)).normalize_or_zero();
    (normal, normal_matrix)
}

/// What the material's texture gives at the hit: the UV, the level of detail and the read.
/// The level of detail is the GPU's: from the UVs where the rays through the pixel's quad
/// (`quad`: its top-left pixel, the one right of it, the one below) meet the triangle's plane,
/// the larger of the two steps in texels, as `log2`.
fn texture_point(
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

/// The inspector's current point, if any.
#[derive(Resource, Default, Debug, Clone)]
pub struct Inspection(pub Option<InspectedPoint>);

pub(super) fn plugin(app: &mut App) {
    app.add_message::<InspectRay>()
        .init_resource::<Inspection>()
        .add_systems(Update, inspect.in_set(AppSet::Presentation))
        .add_systems(StateTransition, forget.run_if(state_changed::<Scene>));
}

fn forget(mut inspection: ResMut<Inspection>) {
    inspection.0 = None;
}

#[allow(clippy::too_many_arguments)]
fn inspect(
    mut requests: MessageReader<InspectRay>,
    mut ray_cast: MeshRayCast,
    objects: Query<(&MeshMaterial3d<PhongMaterial>, &Mesh3d), SceneObject>,
    materials: Res<Assets<PhongMaterial>>,
    meshes: Res<Assets<Mesh>>,
    images: Res<Assets<Image>>,
    lights: Query<(&PhongLight, &GlobalTransform, Has<LightRig>)>,
    cameras: Query<(&Camera, &GlobalTransform, &Projection), With<Camera3d>>,
    transforms: Query<&GlobalTransform>,
    lighting: Res<LightingSettings>,
    mut inspection: ResMut<Inspection>,
) {
    let Some(request) = requests.read().last().copied() else {
        return;
    };
    let lit = |entity| objects.contains(entity);
    let settings = MeshRayCastSettings::default().with_filter(&lit);
    let Some((entity, hit)) = ray_cast.cast_ray(request.ray, &settings).first().cloned() else {
        inspection.0 = None;
        return;
    };
    // The view the pixel is in: while comparing, each third is a camera of its own.
    let holds = |camera: &Camera| {
        camera
            .physical_viewport_rect()
            .is_none_or(|rect| rect.contains(request.pixel))
    };
    let view_camera = cameras
        .iter()
        .filter(|(camera, ..)| camera.is_active && holds(camera))
        .max_by_key(|(camera, ..)| camera.order);
    let (Ok((material, mesh)), Some((camera, eye, projection)), Ok(transform)) =
        (objects.get(entity), view_camera, transforms.get(entity))
    else {
        return;
    };
    let shading = match (lighting.compare, camera.physical_target_size()) {
        (true, Some(size)) => super::compare::mode_at(request.pixel.x, size.x),
        _ => lighting.shading,
    };
    let (Some(material), mesh) = (materials.get(material), meshes.get(mesh)) else {
        return;
    };
    let (normal, normal_matrix) = hit_normal(transform, hit.normal);
    let corners = hit.triangle.unwrap_or([hit.point; 3]);
    let triangle = hit.triangle_index.zip(mesh);
    let quad = quad_rays(camera, eye, request.pixel);
    let (surface, texture) = surface_at_hit(material, &images, &hit, triangle, quad);
    // The light the keys control first (the crane's main light before its headlamp).
    let mut lit_by: Vec<_> = lights.iter().collect();
    lit_by.sort_by_key(|(_, _, keyed)| !keyed);
    let samples: Vec<LightSample> = lit_by
        .iter()
        .map(|(light, transform, _)| light.world_sample(transform))
        .collect();
    let shader = Shader {
        options: lighting.options,
        surface,
        lights: &samples,
        eye: (!matches!(projection, Projection::Orthographic(_))).then(|| eye.translation()),
        back: eye.back().as_vec3(),
        textured: texture.is_some(),
        unlit: material.unlit,
    };
    let view = shader.view(hit.point);
    let terms: Vec<PhongTerms> = samples
        .iter()
        .map(|sample| phong_terms_with(&shader.options, &surface, sample, hit.point, normal, view))
        .collect();
    let normals = triangle.and_then(|(t, mesh)| vertex_normals(mesh, t, normal_matrix));
    let weights = hit.barycentric_coords;
    let shaded = shader.mode_value(shading, hit.point, normal, corners, normals, weights);
    let mut point = InspectedPoint {
        entity,
        pixel: request.pixel,
        position: hit.point,
        surface,
        texture,
        unlit: material.unlit,
        options: shader.options,
        shading,
        terms,
        formula: Vec3::ZERO,
        shaded,
        rendered: None,
    };
    point.formula = displayed(point.intensity(), surface.color);
    inspection.0 = Some(point);
}
