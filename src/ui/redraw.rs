//! The window draws a frame only when something changed: it waits for input while the scene
//! stands still, and keeps drawing while anything moves, a material or light changes, a scene
//! or setting switches, or a pipeline is still compiling.

use std::time::Duration;

use bevy::{
    ecs::system::SystemParam,
    prelude::*,
    render::storage::ShaderBuffer,
    window::RequestRedraw,
    winit::{UpdateMode, WinitSettings},
};

use crate::{
    material::{
        LightingSettings, PhongLight, PhongMaterial,
        shader_guard::{ShaderStatus, SharedPipelineReport},
    },
    scenes::Scene,
};

/// Waiting for input, the window still wakes (and draws one frame) this often.
const IDLE_WAKE: Duration = Duration::from_secs(10);

/// The longest step a frame takes after an idle spell: a motion started by a key does not jump
/// by the time the window waited.
const MAX_FRAME_STEP: Duration = Duration::from_millis(100);

pub(super) fn plugin(app: &mut App) {
    app.insert_resource(WinitSettings {
        focused_mode: UpdateMode::reactive(IDLE_WAKE),
        unfocused_mode: UpdateMode::reactive_low_power(IDLE_WAKE),
    })
    .add_systems(Startup, limit_frame_step)
    .add_systems(Last, request_redraw_on_change);
}

fn limit_frame_step(mut time: ResMut<Time<Virtual>>) {
    time.set_max_delta(MAX_FRAME_STEP);
}

/// Objects that moved: a mesh, a light or a camera.
type Moved = (
    Changed<GlobalTransform>,
    Or<(With<Mesh3d>, With<PhongLight>, With<Camera>)>,
);

/// Everything whose change is drawn.
#[derive(SystemParam)]
pub(crate) struct DrawnChanges<'w, 's> {
    moved: Query<'w, 's, (), Moved>,
    lights: Query<'w, 's, (), Changed<PhongLight>>,
    projections: Query<'w, 's, (), Changed<Projection>>,
    materials: MessageReader<'w, 's, AssetEvent<PhongMaterial>>,
    buffers: MessageReader<'w, 's, AssetEvent<ShaderBuffer>>,
    scene: Res<'w, State<Scene>>,
    settings: Res<'w, LightingSettings>,
    pipelines: Option<Res<'w, SharedPipelineReport>>,
    shaders: Option<Res<'w, ShaderStatus>>,
}

impl DrawnChanges<'_, '_> {
    /// Whether this frame changed anything that is drawn (reading the frame's asset events).
    fn any(&mut self) -> bool {
        !self.moved.is_empty()
            || !self.lights.is_empty()
            || !self.projections.is_empty()
            || self.materials.read().count() > 0
            || self.buffers.read().count() > 0
            || self.scene.is_changed()
            || self.settings.is_changed()
            || self
                .shaders
                .as_ref()
                .is_some_and(|status| status.is_changed())
            || (self.pipelines.as_ref()).is_some_and(|report| report.get().waiting > 0)
    }
}

/// Asks for a frame when this frame changed anything that is drawn.
pub(crate) fn request_redraw_on_change(
    mut changes: DrawnChanges,
    mut redraw: MessageWriter<RequestRedraw>,
) {
    if changes.any() {
        redraw.write(RequestRedraw);
    }
}

#[cfg(test)]
mod tests {
    use bevy::{prelude::*, window::RequestRedraw};

    use super::request_redraw_on_change;
    use crate::{
        PhongLabPlugin,
        headless::{HeadlessApp, KeyStroke},
        scenes::open_scene,
    };

    fn redraws_over(app: &mut HeadlessApp, frames: u32) -> usize {
        let mut count = 0;
        for _ in 0..frames {
            app.step();
            let messages = app.world().resource::<Messages<RequestRedraw>>();
            count += messages.iter_current_update_messages().count();
        }
        count
    }

    #[test]
    fn a_still_scene_asks_for_no_frame_and_a_moving_one_for_every_frame() {
        let scene = |name: &str| {
            let mut app = HeadlessApp::simulation(|app| {
                app.add_plugins(PhongLabPlugin)
                    .add_systems(Last, request_redraw_on_change);
                open_scene(app, name).unwrap();
            });
            app.step_frames(5);
            app
        };
        for name in ["solar", "crane", "probe"] {
            let mut app = scene(name);
            assert_eq!(redraws_over(&mut app, 20), 0, "{name} stands still");
        }
        let mut snow = scene("snow");
        assert_eq!(redraws_over(&mut snow, 20), 20, "the snow falls");
        let mut crane = scene("crane");
        crane.press_for_one_frame(&KeyStroke::letter('b'));
        assert_eq!(redraws_over(&mut crane, 20), 20, "the crane drives");
    }
}
