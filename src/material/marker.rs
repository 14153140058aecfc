//! The small unlit object drawn at a light's position, in the light's colour.

use bevy::{
    mesh::MeshVertexBufferLayoutRef,
    pbr::{MaterialPipeline, MaterialPipelineKey},
    prelude::*,
    render::{
        render_resource::{AsBindGroup, RenderPipelineDescriptor, SpecializedMeshPipelineError},
        storage::ShaderBuffer,
    },
    shader::ShaderRef,
    transform::TransformSystems,
};

use super::{
    LightSlot, PHONG_LIGHTS_BUFFER, PhongLight,
    shaders::{MARKER, add_shader_defs, no_prepass_and_no_shadows},
};
use crate::lighting::LightKind;

/// What a marker shows while its light is off (mirrors `OFF_COLOR` in `light_marker.wgsl`).
pub const LIGHT_OFF_MARKER_COLOR: Vec3 = Vec3::splat(0.25);

/// Put on a [`PhongLight`] entity to draw a small sphere at the light (a directional light: an
/// arrow along its direction at the top right of the view, as it has no position). The
/// marker reads the light's colour and state from the light buffer, so it follows every change
/// without its material being touched.
#[derive(Component, Clone, Copy, Debug)]
pub struct LightMarker {
    /// The marker sphere's radius.
    pub radius: f32,
}

impl Default for LightMarker {
    fn default() -> Self {
        Self { radius: 0.12 }
    }
}

/// The marker's material: which slot of the light buffer to show.
#[derive(Asset, TypePath, AsBindGroup, Debug, Clone)]
pub struct LightMarkerMaterial {
    /// The light's slot in the light buffer.
    #[uniform(0)]
    pub light_slot: u32,
    /// The shared light buffer.
    #[storage(1, read_only)]
    pub lights: Handle<ShaderBuffer>,
}

impl Material for LightMarkerMaterial {
    fn fragment_shader() -> ShaderRef {
        MARKER.path.into()
    }

    no_prepass_and_no_shadows!();

    fn specialize(
        _pipeline: &MaterialPipeline,
        descriptor: &mut RenderPipelineDescriptor,
        _layout: &MeshVertexBufferLayoutRef,
        key: MaterialPipelineKey<Self>,
    ) -> Result<(), SpecializedMeshPipelineError> {
        add_shader_defs(descriptor, key.mesh_key.target_format(), []);
        Ok(())
    }
}

/// The marker entity spawned for a light (a child of it), and whether it is a directional
/// light's arrow. The app only asks whether a light has one; the tests follow it to the marker.
#[derive(Component)]
pub(crate) struct MarkerEntity(#[cfg_attr(not(test), allow(dead_code))] pub Entity, bool);

/// A directional light's marker: an arrow along `D`, kept at the top right of the view.
#[derive(Component)]
struct DirectionArrow;

/// How far in front of the camera the arrow stands, and its length there.
const ARROW_DEPTH: f32 = 8.0;
const ARROW_LENGTH: f32 = 1.4;

pub(super) fn plugin(app: &mut App) {
    app.add_systems(
        PostUpdate,
        (
            respawn_markers_of_changed_kind,
            spawn_markers,
            place_direction_arrows.after(TransformSystems::Propagate),
        )
            .chain(),
    );
}

fn is_directional(light: &PhongLight) -> bool {
    matches!(light.kind, LightKind::Directional { .. })
}

/// A light that changed between directional and not gets the other marker.
fn respawn_markers_of_changed_kind(
    lights: Query<(Entity, &PhongLight, &MarkerEntity), Changed<PhongLight>>,
    mut commands: Commands,
) {
    for (light, phong, marker) in &lights {
        if is_directional(phong) != marker.1 {
            commands.entity(marker.0).despawn();
            commands.entity(light).remove::<MarkerEntity>();
        }
    }
}

fn spawn_markers(
    lights: Query<(Entity, &PhongLight, &LightMarker, &LightSlot), Without<MarkerEntity>>,
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<LightMarkerMaterial>>,
    mut commands: Commands,
) {
    for (light, phong, marker, slot) in &lights {
        let directional = is_directional(phong);
        let mesh = if directional {
            arrow_mesh()
        } else {
            Sphere::new(marker.radius).mesh().uv(16, 8)
        };
        let material = materials.add(LightMarkerMaterial {
            light_slot: slot.0,
            lights: PHONG_LIGHTS_BUFFER,
        });
        let mut child = commands.spawn((
            Name::new("light marker"),
            Mesh3d(meshes.add(mesh)),
            MeshMaterial3d(material),
            ChildOf(light),
        ));
        if directional {
            child.insert(DirectionArrow);
        }
        let child = child.id();
        commands
            .entity(light)
            .insert(MarkerEntity(child, directional));
    }
}

/// An arrow along +y from the origin: a shaft and a cone for its head.
fn arrow_mesh() -> Mesh {
    let head = 0.3 * ARROW_LENGTH;
    let shaft = ARROW_LENGTH - head;
    let mut arrow = Cylinder::new(0.03 * ARROW_LENGTH, shaft)
        .mesh()
        .build()
        .translated_by(Vec3::Y * shaft / 2.0);
    let cone = Cone::new(0.09 * ARROW_LENGTH, head)
        .mesh()
        .build()
        .translated_by(Vec3::Y * (shaft + head / 2.0));
    arrow
        .merge(&cone)
        .expect("Bevy's cylinder and cone have the same attributes");
    arrow
}

/// The 3D cameras, which the arrows stand in front of.
type ViewCameras<'w, 's> = Query<
    'w,
    's,
    (
        &'static Camera,
        &'static GlobalTransform,
        &'static Projection,
    ),
    (With<Camera3d>, Without<DirectionArrow>),
>;

/// Puts each directional light's arrow at the top right of the view, pointing along its world
/// `D`: a directional light has no position to show.
fn place_direction_arrows(
    cameras: ViewCameras,
    lights: Query<(&PhongLight, &GlobalTransform), Without<DirectionArrow>>,
    mut arrows: Query<(&ChildOf, &mut Transform, &mut GlobalTransform), With<DirectionArrow>>,
) {
    let Some((_, view, projection)) = cameras
        .iter()
        .filter(|(camera, ..)| camera.is_active)
        .max_by_key(|(camera, ..)| camera.order)
    else {
        return;
    };
    let (half_width, half_height) = match projection {
        Projection::Perspective(p) => {
            let half_height = ARROW_DEPTH * (p.fov / 2.0).tan();
            (half_height * p.aspect_ratio, half_height)
        }
        _ => (ARROW_DEPTH, ARROW_DEPTH),
    };
    for (parent, mut local, mut global) in &mut arrows {
        let Ok((light, light_transform)) = lights.get(parent.parent()) else {
            continue;
        };
        let Some(direction) = light.kind.rotated(light_transform.rotation()).direction() else {
            continue;
        };
        // The arrow's middle at 75 % of the way to the view's right and top edges.
        let middle = view.transform_point(Vec3::new(
            0.75 * half_width,
            0.7 * half_height,
            -ARROW_DEPTH,
        ));
        let rotation = Quat::from_rotation_arc(Vec3::Y, direction);
        let placed = Transform::from_translation(middle - rotation * Vec3::Y * ARROW_LENGTH / 2.0)
            .with_rotation(rotation);
        // Written only when they change: a still view draws no new frame.
        global.set_if_neq(GlobalTransform::from(placed));
        local.set_if_neq(
            GlobalTransform::from(light_transform.affine().inverse() * placed.compute_affine())
                .compute_transform(),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{
        PhongLabPlugin,
        headless::HeadlessApp,
        lab::edits::{Edit, LightField, LightTarget},
        scenes::winter,
    };

    /// The arrow's world transform and the camera's, and the light's world `D`.
    /// The arrow's transform, and where its middle and its tip land in the camera's NDC.
    fn arrow(app: &mut HeadlessApp) -> Option<(GlobalTransform, Vec3, Vec3)> {
        let world = app.world_mut();
        let arrow = *world
            .query_filtered::<&GlobalTransform, With<DirectionArrow>>()
            .iter(world)
            .next()?;
        let (camera, transform) = world
            .query_filtered::<(&Camera, &GlobalTransform), With<Camera3d>>()
            .single(world)
            .unwrap();
        let ndc = |point: Vec3| camera.world_to_ndc(transform, point).unwrap();
        let middle = ndc(arrow.transform_point(Vec3::Y * ARROW_LENGTH / 2.0));
        let tip = ndc(arrow.transform_point(Vec3::Y * ARROW_LENGTH));
        Some((arrow, middle, tip))
    }

    #[test]
    fn a_directional_light_shows_an_arrow_along_d_at_the_top_right_of_the_view() {
        let mut app = HeadlessApp::simulation(|app| {
            app.add_plugins(PhongLabPlugin).insert_state(winter::SCENE);
        });
        app.step_frames(3);
        let (arrow, middle, tip) = arrow(&mut app).expect("the winter light has an arrow");
        // Lab 24's light, as the handout gives it: along (−12, −8, −0.1).
        let d = Vec3::new(-12.0, -8.0, -0.1).normalize();
        assert!((arrow.rotation() * Vec3::Y).distance(d) < 1e-5);
        // On screen, in the view's top right quarter, whole: its middle and its tip inside
        // the view (NDC x, y within ±1, depth in front of the camera).
        for (what, at) in [("middle", middle), ("tip", tip)] {
            assert!(
                at.x > 0.3 && at.x < 1.0 && at.y > 0.3 && at.y < 1.0,
                "the arrow's {what} at NDC {at}"
            );
            assert!(
                at.z > 0.0 && at.z < 1.0,
                "the arrow's {what} in front: {at}"
            );
        }
        // Made a point light, it gets a sphere at the light instead.
        let point = Edit::Light(LightTarget::All, LightField::Kind(LightKind::Point));
        app.world_mut().write_message(point);
        app.step_frames(2);
        assert!(arrow_gone(&mut app), "no arrow for a point light");
        let world = app.world_mut();
        let (light, marker) = world
            .query::<(&GlobalTransform, &MarkerEntity)>()
            .single(world)
            .map(|(t, m)| (t.translation(), m.0))
            .unwrap();
        let at = world.get::<GlobalTransform>(marker).unwrap().translation();
        assert!(at.distance(light) < 1e-5, "the sphere sits at the light");
    }

    #[derive(Resource, Default)]
    struct ArrowMoves(usize);

    fn count_arrow_moves(
        moved: Query<(), (With<DirectionArrow>, Changed<GlobalTransform>)>,
        mut moves: ResMut<ArrowMoves>,
    ) {
        moves.0 += moved.iter().count();
    }

    /// While neither the camera nor the light moves, the arrow is not written again: a
    /// changed transform would make the window draw a frame every frame.
    #[test]
    fn a_still_view_leaves_the_arrow_untouched() {
        let mut app = HeadlessApp::simulation(|app| {
            app.add_plugins(PhongLabPlugin)
                .insert_state(winter::SCENE)
                .init_resource::<ArrowMoves>()
                .add_systems(Last, count_arrow_moves);
        });
        app.step_frames(5);
        assert!(
            app.world().resource::<ArrowMoves>().0 > 0,
            "the arrow was placed"
        );
        app.world_mut().resource_mut::<ArrowMoves>().0 = 0;
        app.step_frames(10);
        assert_eq!(app.world().resource::<ArrowMoves>().0, 0);
    }

    fn arrow_gone(app: &mut HeadlessApp) -> bool {
        let world = app.world_mut();
        world
            .query_filtered::<(), With<DirectionArrow>>()
            .iter(world)
            .next()
            .is_none()
    }
}
