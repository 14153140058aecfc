//! The formula inspector's numbers: at a point of a lit object, the vectors N, L, V, R, the
//! dot products, the distance and each term, computed by the library's one CPU formula; and
//! what the current shading mode computes for that pixel, which is what the GPU drew there:
//! flat shading evaluates the formula once per triangle (at its first, provoking vertex, with
//! the face's normal), Gouraud shading at the triangle's vertices and blends the colours.

mod geometry;
mod shading_model;
mod texture_read;

use bevy::{
    picking::mesh_picking::ray_cast::{MeshRayCast, MeshRayCastSettings, RayMeshHit},
    prelude::*,
};

use geometry::{hit_normal, quad_rays, vertex_normals};
use shading_model::ShadingModel;
pub use texture_read::TexturePoint;
use texture_read::surface_at_hit;

use crate::{
    AppSet,
    lighting::{
        LightSample, LightingOptions, PhongTerms, SurfaceCoefficients, displayed, phong_terms_with,
        to_8bit,
    },
    material::{LightingSettings, PhongLight, PhongMaterial, SceneObject, ShadingMode},
    scenes::Scene,
    scenes::kit::light::{LightRig, main_light_first},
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

/// The view a pixel is in: the active camera whose viewport holds it (while comparing, each
/// third is a camera of its own), the frontmost where several do.
type Cameras<'w, 's> = Query<
    'w,
    's,
    (
        &'static Camera,
        &'static GlobalTransform,
        &'static Projection,
    ),
    With<Camera3d>,
>;

/// The scene's objects, lights and the lighting lab's settings, as the inspector reads them.
#[derive(bevy::ecs::system::SystemParam)]
struct Scene3d<'w, 's> {
    objects: Query<'w, 's, (&'static MeshMaterial3d<PhongMaterial>, &'static Mesh3d), SceneObject>,
    transforms: Query<'w, 's, &'static GlobalTransform>,
    lights: Query<'w, 's, (&'static PhongLight, &'static GlobalTransform, Has<LightRig>)>,
    cameras: Cameras<'w, 's>,
    materials: Res<'w, Assets<PhongMaterial>>,
    meshes: Res<'w, Assets<Mesh>>,
    images: Res<'w, Assets<Image>>,
    lighting: Res<'w, LightingSettings>,
}

fn inspect(
    mut requests: MessageReader<InspectRay>,
    mut ray_cast: MeshRayCast,
    scene: Scene3d,
    mut inspection: ResMut<Inspection>,
) {
    let Some(request) = requests.read().last().copied() else {
        return;
    };
    let lit = |entity| scene.objects.contains(entity);
    let settings = MeshRayCastSettings::default().with_filter(&lit);
    let Some((entity, hit)) = ray_cast.cast_ray(request.ray, &settings).first().cloned() else {
        inspection.0 = None;
        return;
    };
    if let Some(point) = inspect_hit(&scene, request, entity, &hit) {
        inspection.0 = Some(point);
    }
}

/// What the formula and the shading mode give at `hit` on `entity`, seen through the pixel of
/// `request`; `None` while the object's material or camera is missing.
fn inspect_hit(
    scene: &Scene3d,
    request: InspectRay,
    entity: Entity,
    hit: &RayMeshHit,
) -> Option<InspectedPoint> {
    let holds = |camera: &Camera| {
        camera
            .physical_viewport_rect()
            .is_none_or(|rect| rect.contains(request.pixel))
    };
    let (camera, eye, projection) = scene
        .cameras
        .iter()
        .filter(|(camera, ..)| camera.is_active && holds(camera))
        .max_by_key(|(camera, ..)| camera.order)?;
    let (material, mesh) = scene.objects.get(entity).ok()?;
    let transform = scene.transforms.get(entity).ok()?;
    let lighting = *scene.lighting;
    let shading = match (lighting.compare, camera.physical_target_size()) {
        (true, Some(size)) => super::compare::mode_at(request.pixel.x, size.x),
        _ => lighting.shading,
    };
    let (material, mesh) = (scene.materials.get(material)?, scene.meshes.get(mesh));
    let (normal, normal_matrix) = hit_normal(transform, hit.normal);
    let triangle = hit.triangle_index.zip(mesh);
    let quad = quad_rays(camera, eye, request.pixel);
    let (surface, texture) = surface_at_hit(material, &scene.images, hit, triangle, quad);
    let samples: Vec<LightSample> = main_light_first(
        scene
            .lights
            .iter()
            .map(|(light, transform, keyed)| (light.world_sample(transform), keyed)),
    );
    let model = ShadingModel {
        options: lighting.options,
        surface,
        lights: &samples,
        eye: (!matches!(projection, Projection::Orthographic(_))).then(|| eye.translation()),
        back: eye.back().as_vec3(),
        textured: texture.is_some(),
        unlit: material.unlit,
    };
    let view = model.view(hit.point);
    let terms: Vec<PhongTerms> = samples
        .iter()
        .map(|sample| phong_terms_with(&model.options, &surface, sample, hit.point, normal, view))
        .collect();
    let corners = hit.triangle.unwrap_or([hit.point; 3]);
    let normals = triangle.and_then(|(t, mesh)| vertex_normals(mesh, t, normal_matrix));
    let weights = hit.barycentric_coords;
    let shaded = model.mode_value(shading, hit.point, normal, corners, normals, weights);
    let mut point = InspectedPoint {
        entity,
        pixel: request.pixel,
        position: hit.point,
        surface,
        texture,
        unlit: material.unlit,
        options: model.options,
        shading,
        terms,
        formula: Vec3::ZERO,
        shaded,
        rendered: None,
    };
    point.formula = displayed(point.intensity(), surface.color);
    Some(point)
}
