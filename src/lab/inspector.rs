//! The formula inspector's numbers: at a point of a lit object, the vectors N, L, V, R, the
//! dot products, the distance and each term, computed by the library's one CPU formula; and
//! what the current shading mode computes for that pixel, which is what the GPU drew there:
//! flat shading evaluates the formula once per triangle (at its first, provoking vertex, with
//! the face's normal), Gouraud shading at the triangle's vertices and blends the colours.

use bevy::{
    mesh::Indices,
    picking::mesh_picking::ray_cast::{MeshRayCast, MeshRayCastSettings},
    prelude::*,
};

use crate::{
    AppSet,
    lighting::{
        LightSample, LightingOptions, PhongTerms, SurfaceCoefficients, displayed, phong_terms_with,
        shade_with, to_8bit,
    },
    material::{LightingSettings, PhongLight, PhongMaterial, ShadingMode, warmup::PipelineWarmup},
    scenes::Scene,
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
    /// The object's material there.
    pub surface: SurfaceCoefficients,
    /// The lighting lab's switches the formula was evaluated with.
    pub options: LightingOptions,
    /// The shading mode the scene was drawn in.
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
    surface: SurfaceCoefficients,
    lights: &'a [LightSample],
    /// The camera's position, or `None` for an orthographic camera looking along `-back`.
    eye: Option<Vec3>,
    back: Vec3,
}

impl Shader<'_> {
    fn view(&self, position: Vec3) -> Vec3 {
        self.eye.map_or(self.back, |eye| eye - position)
    }

    fn shade(&self, position: Vec3, normal: Vec3) -> Vec3 {
        let view = self.view(position);
        shade_with(
            &self.options,
            &self.surface,
            self.lights,
            position,
            normal,
            view,
        )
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
            (ShadingMode::Gouraud, Some(normals)) => (0..3)
                .map(|i| weights[i] * self.shade(corners[i], normals[i]))
                .sum(),
            _ => self.shade(point, normal),
        }
    }
}

/// The hit triangle's three vertex normals, in world space (the inverse-transpose normal
/// matrix, as the shader's), from the mesh's normals and indices.
fn vertex_normals(mesh: &Mesh, triangle: usize, normal_matrix: Mat3) -> Option<[Vec3; 3]> {
    let normals = mesh.attribute(Mesh::ATTRIBUTE_NORMAL)?.as_float3()?;
    let corner = |k: usize| -> Option<usize> {
        let i = triangle * 3 + k;
        match mesh.indices() {
            Some(Indices::U16(indices)) => indices.get(i).map(|&v| v as usize),
            Some(Indices::U32(indices)) => indices.get(i).map(|&v| v as usize),
            None => Some(i),
        }
    };
    let normal = |k| {
        let n = Vec3::from(*normals.get(corner(k)?)?);
        Some((normal_matrix * n).normalize_or_zero())
    };
    Some([normal(0)?, normal(1)?, normal(2)?])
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
    objects: Query<(&MeshMaterial3d<PhongMaterial>, &Mesh3d), Without<PipelineWarmup>>,
    materials: Res<Assets<PhongMaterial>>,
    meshes: Res<Assets<Mesh>>,
    lights: Query<(&PhongLight, &GlobalTransform)>,
    cameras: Query<(&GlobalTransform, &Projection), With<Camera3d>>,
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
    let Ok((material, mesh)) = objects.get(entity) else {
        return;
    };
    let Some(surface) = materials.get(material).map(PhongMaterial::coefficients) else {
        return;
    };
    let (Some((camera, projection)), Ok(transform)) =
        (cameras.iter().next(), transforms.get(entity))
    else {
        return;
    };
    // Bevy's ray cast turns the interpolated normal with the model matrix itself, which is
    // wrong under non-uniform scale (the crane's arms): undo it and use the inverse transpose,
    // as the shader does.
    let model = Mat3::from(transform.affine().matrix3);
    let normal_matrix = model.inverse().transpose();
    let normal = (normal_matrix * (model.inverse() * hit.normal)).normalize_or_zero();
    let samples: Vec<LightSample> = lights
        .iter()
        .map(|(light, transform)| light.sample(transform.translation()))
        .collect();
    let shader = Shader {
        options: lighting.options,
        surface,
        lights: &samples,
        eye: (!matches!(projection, Projection::Orthographic(_))).then(|| camera.translation()),
        back: camera.back().as_vec3(),
    };
    let view = shader.view(hit.point);
    let terms: Vec<PhongTerms> = samples
        .iter()
        .map(|sample| phong_terms_with(&shader.options, &surface, sample, hit.point, normal, view))
        .collect();
    let normals = hit
        .triangle_index
        .zip(meshes.get(mesh))
        .and_then(|(triangle, mesh)| vertex_normals(mesh, triangle, normal_matrix));
    let corners = hit.triangle.unwrap_or([hit.point; 3]);
    let shaded = shader.mode_value(
        lighting.shading,
        hit.point,
        normal,
        corners,
        normals,
        hit.barycentric_coords,
    );
    let mut point = InspectedPoint {
        entity,
        pixel: request.pixel,
        position: hit.point,
        surface,
        options: shader.options,
        shading: lighting.shading,
        terms,
        formula: Vec3::ZERO,
        shaded,
        rendered: None,
    };
    point.formula = displayed(point.intensity(), surface.color);
    inspection.0 = Some(point);
}
