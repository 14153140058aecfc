//! The formula inspector's numbers: at a point of a lit object, the vectors N, L, V, R, the
//! dot products, the distance and each term, computed by the library's one CPU formula.

use bevy::{
    picking::mesh_picking::ray_cast::{MeshRayCast, MeshRayCastSettings},
    prelude::*,
};

use crate::{
    AppSet,
    lighting::{
        LightingOptions, PhongTerms, SurfaceCoefficients, displayed, phong_terms_with, to_8bit,
    },
    material::{LightingSettings, PhongLight, PhongMaterial, warmup::PipelineWarmup},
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
    /// The formula's terms for each light (one light in the course's scenes).
    pub terms: Vec<PhongTerms>,
    /// `clamp(I ⊙ C, 0, 1)` with the switched-on terms.
    pub formula: Vec3,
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

    /// The rendered pixel minus the formula's, per channel, in 1/255 steps.
    pub fn difference(&self) -> Option<[i16; 3]> {
        let formula = self.formula_8bit();
        self.rendered
            .map(|r| [0, 1, 2].map(|c| r[c] as i16 - formula[c] as i16))
    }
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
    objects: Query<&MeshMaterial3d<PhongMaterial>, Without<PipelineWarmup>>,
    materials: Res<Assets<PhongMaterial>>,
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
    let Some(surface) = objects
        .get(entity)
        .ok()
        .and_then(|handle| materials.get(handle))
        .map(PhongMaterial::coefficients)
    else {
        return;
    };
    let Some((camera, projection)) = cameras.iter().next() else {
        return;
    };
    // Bevy's ray cast turns the interpolated normal with the model matrix itself, which is
    // wrong under non-uniform scale (the crane's arms): undo it and use the inverse transpose,
    // as the shader does.
    let Ok(transform) = transforms.get(entity) else {
        return;
    };
    let model = transform.affine().matrix3;
    let local_normal = model.inverse() * Vec3A::from(hit.normal);
    let normal = Vec3::from(model.inverse().transpose() * local_normal).normalize_or_zero();
    let view = match projection {
        Projection::Orthographic(_) => camera.back().as_vec3(),
        _ => camera.translation() - hit.point,
    };
    let options = lighting.options;
    let terms: Vec<PhongTerms> = lights
        .iter()
        .map(|(light, transform)| {
            let sample = light.sample(transform.translation());
            phong_terms_with(&options, &surface, &sample, hit.point, normal, view)
        })
        .collect();
    let mut point = InspectedPoint {
        entity,
        pixel: request.pixel,
        position: hit.point,
        surface,
        options,
        terms,
        formula: Vec3::ZERO,
        rendered: None,
    };
    point.formula = displayed(point.intensity(), surface.color);
    inspection.0 = Some(point);
}
