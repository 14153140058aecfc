//! The three shading modes side by side (`F5`, `render --compare`): while
//! [`LightingSettings::compare`] is on, every scene camera draws the right third of its target
//! (Phong shading) and gets two more views beside it, children of it so they move with it:
//! flat shading on the left, Gouraud in the middle. Each view's shader picks its mode from its
//! viewport, so one set of materials draws all three, and an outside scene's camera gets the
//! same without doing anything.

use bevy::{
    camera::{RenderTarget, Viewport},
    prelude::*,
};

use crate::{
    AppSet,
    material::{LightingSettings, ShadingMode},
    scenes::kit::formula_camera,
};

/// One of the two views added beside a scene camera while comparing: flat (0) or Gouraud (1).
#[derive(Component, Clone, Copy, Debug, PartialEq, Eq)]
pub struct CompareView(pub ShadingMode);

/// On a scene camera while it draws the Phong third: its viewport is the comparison's.
#[derive(Component)]
struct Compared;

/// The mode a view shows while comparing, by its third of the target (0, 1, 2 from the left).
pub const COMPARED_MODES: [ShadingMode; 3] =
    [ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong];

pub(super) fn plugin(app: &mut App) {
    app.init_resource::<CompareArea>()
        .add_systems(Update, arrange_views.in_set(AppSet::Presentation));
}

/// How much of the target's height, from its top, the compared views share: all of it in a
/// render; in the window, what the interface leaves them (it moves below the views while the
/// help overlay or the panel is open, so that it covers none of them).
#[derive(Resource, Clone, Copy, Debug, PartialEq)]
pub struct CompareArea {
    /// The share of the height, 0…1.
    pub height: f32,
}

impl Default for CompareArea {
    fn default() -> Self {
        Self { height: 1.0 }
    }
}

/// The third `index` (0, 1, 2 from the left) of a target `size` pixels, `area.height` of its
/// height from the top.
pub fn third(size: UVec2, index: u32, area: CompareArea) -> Viewport {
    let width = size.x / 3;
    let height = (size.y as f32 * area.height.clamp(0.0, 1.0)).round() as u32;
    Viewport {
        physical_position: UVec2::new(index * width, 0),
        physical_size: UVec2::new(width.max(1), height.clamp(1, size.y.max(1))),
        ..default()
    }
}

/// Which mode the pixel column `x` of a `width`-wide target shows while comparing.
pub fn mode_at(x: u32, width: u32) -> ShadingMode {
    let index = (x * 3 / width.max(1)).min(2);
    COMPARED_MODES[index as usize]
}

type SceneCameras<'w, 's> = Query<
    'w,
    's,
    (
        Entity,
        &'static mut Camera,
        &'static RenderTarget,
        &'static Projection,
        Has<Compared>,
    ),
    (With<Camera3d>, Without<CompareView>),
>;

/// Splits every scene camera into three views while comparing, and puts it back after.
fn arrange_views(
    settings: Res<LightingSettings>,
    area: Res<CompareArea>,
    mut cameras: SceneCameras,
    mut views: Query<(Entity, &CompareView, &ChildOf, &mut Camera, &mut Projection)>,
    mut commands: Commands,
) {
    for (entity, mut camera, target, projection, compared) in &mut cameras {
        let size = camera.physical_target_size();
        let mine = views
            .iter()
            .filter(|(_, _, parent, ..)| parent.parent() == entity);
        match (settings.compare, size) {
            (true, Some(size)) => {
                set_viewport(&mut camera, third(size, 2, *area));
                if !compared {
                    commands.entity(entity).insert(Compared);
                    for (index, mode) in COMPARED_MODES[..2].iter().enumerate() {
                        commands.spawn((
                            Name::new(format!("{} view", crate::text::value_name(*mode))),
                            CompareView(*mode),
                            formula_camera(),
                            Camera {
                                order: camera.order - 2 + index as isize,
                                viewport: Some(third(size, index as u32, *area)),
                                ..default()
                            },
                            target.clone(),
                            projection.clone(),
                            Transform::IDENTITY,
                            ChildOf(entity),
                        ));
                    }
                }
            }
            (false, _) if compared => {
                camera.viewport = None;
                commands.entity(entity).remove::<Compared>();
                for (view, ..) in mine {
                    commands.entity(view).despawn();
                }
            }
            _ => {}
        }
    }
    // The views follow their camera's projection and target size.
    for (_, view, parent, mut camera, mut projection) in &mut views {
        let Ok((_, main, _, main_projection, _)) = cameras.get(parent.parent()) else {
            continue;
        };
        let index = COMPARED_MODES
            .iter()
            .position(|m| *m == view.0)
            .unwrap_or(0) as u32;
        if let Some(size) = main.physical_target_size() {
            set_viewport(&mut camera, third(size, index, *area));
        }
        if !same_projection(&projection, main_projection) {
            *projection = main_projection.clone();
        }
    }
}

/// Sets a camera's viewport, only when it changes (a still scene draws no new frame).
fn set_viewport(camera: &mut Mut<Camera>, viewport: Viewport) {
    let same = camera.viewport.as_ref().is_some_and(|v| {
        (v.physical_position, v.physical_size)
            == (viewport.physical_position, viewport.physical_size)
    });
    if !same {
        camera.viewport = Some(viewport);
    }
}

/// Whether two projections differ only by what the camera computes from its viewport.
fn same_projection(a: &Projection, b: &Projection) -> bool {
    match (a, b) {
        (Projection::Perspective(a), Projection::Perspective(b)) => {
            (a.fov, a.near, a.far) == (b.fov, b.near, b.far)
        }
        (Projection::Orthographic(a), Projection::Orthographic(b)) => {
            (a.near, a.far, a.scale) == (b.near, b.far, b.scale)
        }
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{
        PhongLabPlugin,
        headless::{HeadlessApp, KeyStroke},
        input::keys::KeyName,
        scenes::{crane, solar, tests::counts},
    };

    /// A camera: the mode its view shows (`None`: the scene camera), its viewport's x and width.
    type View = (Option<ShadingMode>, Option<(u32, u32)>);

    /// The scene cameras and views, left to right.
    fn views(app: &mut HeadlessApp) -> Vec<View> {
        let world = app.world_mut();
        let mut views: Vec<_> = world
            .query_filtered::<(&Camera, Option<&CompareView>), With<Camera3d>>()
            .iter(world)
            .map(|(camera, view)| {
                let viewport = camera
                    .viewport
                    .as_ref()
                    .map(|v| (v.physical_position.x, v.physical_size.x));
                (view.map(|v| v.0), viewport)
            })
            .collect();
        views.sort_by_key(|(_, viewport)| *viewport);
        views
    }

    #[test]
    fn f5_splits_the_scene_camera_into_three_thirds_and_back_leaving_nothing() {
        let mut app = HeadlessApp::simulation(|app| {
            app.add_plugins(PhongLabPlugin).insert_state(solar::SCENE);
        });
        // A target of 300 × 100 (a simulation's is 1 × 1).
        let world = app.world_mut();
        let target = world
            .resource::<crate::headless::HeadlessTarget>()
            .0
            .clone();
        let mut images = world.resource_mut::<Assets<Image>>();
        images
            .get_mut(&target)
            .unwrap()
            .resize(bevy::render::render_resource::Extent3d {
                width: 300,
                height: 100,
                depth_or_array_layers: 1,
            });
        app.step_frames(3);
        let before = counts(&mut app);
        assert_eq!(views(&mut app), [(None, None)]);
        let f5 = KeyStroke::key(KeyName::F(5));
        app.tap(&f5);
        app.step_frames(2);
        let split = [
            (Some(ShadingMode::Flat), Some((0, 100))),
            (Some(ShadingMode::Gouraud), Some((100, 100))),
            (None, Some((200, 100))),
        ];
        assert_eq!(views(&mut app), split);
        // The next scene's camera is split too, and the last one's views went with it.
        app.tap(&KeyStroke::key(KeyName::Tab));
        app.step_frames(3);
        assert_eq!(
            *app.world().resource::<State<crate::scenes::Scene>>().get(),
            crane::SCENE
        );
        assert_eq!(views(&mut app), split);
        for _ in 0..5 {
            app.tap(&KeyStroke::key(KeyName::Tab));
            app.step_frames(3);
        }
        app.tap(&f5);
        app.step_frames(2);
        assert_eq!(views(&mut app), [(None, None)]);
        assert_eq!(
            counts(&mut app),
            before,
            "(entities, meshes, materials, markers)"
        );
    }

    #[test]
    fn each_third_of_the_target_has_its_mode() {
        assert_eq!(mode_at(0, 300), ShadingMode::Flat);
        assert_eq!(mode_at(99, 300), ShadingMode::Flat);
        assert_eq!(mode_at(100, 300), ShadingMode::Gouraud);
        assert_eq!(mode_at(299, 300), ShadingMode::Phong);
        let viewport = third(UVec2::new(300, 100), 2, CompareArea::default());
        assert_eq!(
            (viewport.physical_position, viewport.physical_size),
            (UVec2::new(200, 0), UVec2::new(100, 100))
        );
        // With the window's interface below them, the views keep to the top.
        let viewport = third(UVec2::new(300, 100), 1, CompareArea { height: 0.6 });
        assert_eq!(
            (viewport.physical_position, viewport.physical_size),
            (UVec2::new(100, 0), UVec2::new(100, 60))
        );
    }
}
