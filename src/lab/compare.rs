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
    material::{LightingSettings, ShadingMode, warmup::PipelineWarmup},
    scenes::formula_camera,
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
    app.add_systems(Update, arrange_views.in_set(AppSet::Presentation));
}

/// The third `index` (0, 1, 2 from the left) of a target `size` pixels.
pub fn third(size: UVec2, index: u32) -> Viewport {
    let width = size.x / 3;
    Viewport {
        physical_position: UVec2::new(index * width, 0),
        physical_size: UVec2::new(width.max(1), size.y.max(1)),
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
    (
        With<Camera3d>,
        Without<CompareView>,
        Without<PipelineWarmup>,
    ),
>;

/// Splits every scene camera into three views while comparing, and puts it back after.
fn arrange_views(
    settings: Res<LightingSettings>,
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
                set_viewport(&mut camera, third(size, 2));
                if !compared {
                    commands.entity(entity).insert(Compared);
                    for (index, mode) in COMPARED_MODES[..2].iter().enumerate() {
                        commands.spawn((
                            Name::new(format!("{} view", mode.name())),
                            CompareView(*mode),
                            formula_camera(),
                            Camera {
                                order: camera.order - 2 + index as isize,
                                viewport: Some(third(size, index as u32)),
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
            set_viewport(&mut camera, third(size, index));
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
