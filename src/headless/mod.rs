//! The app without a window: build it, step it one fixed frame at a time, press keys as a
//! keyboard would, and read back what it rendered.
//!
//! One render app per process: lavapipe (Mesa's CPU Vulkan) is not safe with several.

mod readback;
mod readiness;
mod replay;

use bevy::{
    asset::AssetPlugin,
    asset::RenderAssetUsages,
    camera::RenderTarget,
    ecs::resource::IsResource,
    image::{CompressedImageFormatSupport, CompressedImageFormats},
    input::ButtonState,
    log::LogPlugin,
    prelude::*,
    render::{
        RenderApp, RenderPlugin,
        extract_plugin::ExtractPlugin,
        pipelined_rendering::PipelinedRenderingPlugin,
        render_resource::{TextureFormat, TextureUsages},
        settings::WgpuSettings,
    },
    time::TimeUpdateStrategy,
    window::ExitCondition,
    winit::WinitPlugin,
};

pub use crate::input::keys::{KeyStroke, send_key};
use crate::{
    input::script::ScriptStep,
    play::{Play, PlayStep},
};
pub use readiness::RenderStatus;
pub use replay::PlayError;

/// Every frame of a headless app advances time by 1/60 s (to the nanosecond).
pub use crate::schedule::FRAME_TIME;

/// How many frames a scene may take to load its shaders and pipelines before rendering is
/// declared stuck.
pub const MAX_WARMUP_FRAMES: u32 = 600;

/// The headless target's format: 8-bit RGBA holding the bytes as the person sees them.
pub const TARGET_FORMAT: TextureFormat = TextureFormat::Rgba8Unorm;

/// The image every camera of a headless app renders into.
#[derive(Resource, Clone)]
pub struct HeadlessTarget(pub Handle<Image>);

/// What can go wrong in a headless run.
#[derive(Debug, thiserror::Error)]
pub enum HeadlessError {
    #[error("a shader or pipeline failed: {0}")]
    /// A shader or pipeline failed to compile.
    Pipeline(String),
    #[error("the scene was not ready to render after {frames} frames ({waiting})")]
    /// The scene was still loading after [`MAX_WARMUP_FRAMES`].
    NotReady {
        /// How many frames were run.
        frames: u32,
        /// What was still loading, in words.
        waiting: String,
    },
    #[error("reading back the rendered image failed: {0}")]
    /// The rendered image could not be read back.
    Readback(String),
}

/// Bevy's defaults without a window, winit or watched assets (a headless run renders what
/// it was built with), the render world in step with the main world.
fn windowless_default_plugins() -> bevy::app::PluginGroupBuilder {
    DefaultPlugins
        .set(WindowPlugin {
            primary_window: None,
            exit_condition: ExitCondition::DontExit,
            close_when_requested: false,
            ..default()
        })
        .set(AssetPlugin {
            watch_for_changes_override: Some(false),
            ..default()
        })
        .disable::<WinitPlugin>()
        .disable::<PipelinedRenderingPlugin>()
}

/// The plugins of a headless render app: pipelines are compiled before the frame that needs
/// them, and the log keeps to warnings.
pub fn headless_default_plugins() -> bevy::app::PluginGroupBuilder {
    windowless_default_plugins()
        .set(RenderPlugin {
            synchronous_pipeline_compilation: true,
            ..default()
        })
        .set(LogPlugin {
            level: bevy::log::Level::WARN,
            filter: crate::logging::LOG_FILTER.into(),
            ..default()
        })
}

/// The plugins of a headless app that renders nothing (no GPU needed): for tests of the
/// simulation and input, many of which may run in one process (so no global logger).
pub fn simulation_default_plugins() -> bevy::app::PluginGroupBuilder {
    windowless_default_plugins()
        .set(RenderPlugin {
            render_creation: WgpuSettings {
                backends: None,
                ..default()
            }
            .into(),
            ..default()
        })
        .disable::<LogPlugin>()
        .disable::<bevy::gizmos_render::GizmoRenderPlugin>()
}

/// Switches Mesa's device-select layer off for this process (see [`HeadlessApp::new`]), once,
/// before the first Vulkan instance.
pub(crate) fn no_display_to_select() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        if std::env::var_os("NODEVICE_SELECT").is_none() {
            // SAFETY: the environment is written once, before this process's one render app
            // (lavapipe allows one) creates a Vulkan instance, so the Vulkan loader, the only C
            // code that reads this variable, is not reading concurrently; Rust's own readers
            // take the same lock as `set_var`.
            unsafe { std::env::set_var("NODEVICE_SELECT", "1") };
        }
    });
}

/// Bevy's plugins for a simulation, added without a word in the log. Built without a renderer,
/// Bevy's render plugin says once per process that `ClearColor` has no render app to be
/// extracted to (an ERROR): a simulation renders nothing by design, so that build is kept out
/// of the log (the caller's plugins and every frame log as usual). The rest is avoided at its
/// cause: no gizmo renderer to look for a render app, and the image loader told that no
/// compressed formats are supported instead of finding that out with a WARN.
fn add_simulation_plugins(app: &mut App) {
    use bevy::log::tracing::{Dispatch, dispatcher, subscriber::NoSubscriber};
    dispatcher::with_default(&Dispatch::new(NoSubscriber::default()), || {
        app.add_plugins(simulation_default_plugins());
    });
    app.insert_resource(CompressedImageFormatSupport(CompressedImageFormats::NONE));
}

/// The render world that draws on a GPU: none in a simulation, whose bare render world only
/// keeps the entity sync going.
fn gpu_render_world(app: &App) -> Option<&World> {
    app.get_sub_app(RenderApp)
        .map(|render| render.world())
        .filter(|world| world.contains_resource::<bevy::render::renderer::RenderDevice>())
}

/// What draws a headless app's frames.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Renderer {
    /// The GPU (lavapipe will do), into the target image.
    Gpu,
    /// Nothing: a bare render world only keeps the entity sync going.
    Simulated,
}

/// A headless app, rendering into a `width × height` image (or rendering nothing, see
/// [`HeadlessApp::simulation`]).
pub struct HeadlessApp {
    app: App,
    target: Handle<Image>,
    size: UVec2,
    frames: u32,
    pending_release: Option<KeyStroke>,
}

impl HeadlessApp {
    /// Builds a rendering app: `configure` adds the plugins, resources and state of the scene
    /// to show. One per process (lavapipe).
    ///
    /// It renders into an image, never onto a display, so it switches Mesa's device-select
    /// Vulkan layer off (`NODEVICE_SELECT=1`, unless that is set already): the layer looks
    /// for the desktop's GPU through the Wayland display, and without `XDG_RUNTIME_DIR` (a
    /// server, CI, ssh) libwayland prints an `error:` line for each Vulkan instance.
    pub fn new(width: u32, height: u32, configure: impl FnOnce(&mut App)) -> Self {
        no_display_to_select();
        Self::build(Renderer::Gpu, width, height, configure)
    }

    /// Builds an app that simulates and takes input but renders nothing: no GPU, and any
    /// number of them per process. [`HeadlessApp::capture`] has nothing to read in it.
    pub fn simulation(configure: impl FnOnce(&mut App)) -> Self {
        Self::build(Renderer::Simulated, 1, 1, configure)
    }

    /// The entities of the render world: in a simulation, one per main-world entity that is
    /// synced to it, which shows that the sync records are taken every frame.
    pub fn render_world_entities(&mut self) -> usize {
        self.app.get_sub_app_mut(RenderApp).map_or(0, |render| {
            let world = render.world_mut();
            world
                .query_filtered::<(), Without<IsResource>>()
                .iter(world)
                .count()
        })
    }

    fn build(
        renderer: Renderer,
        width: u32,
        height: u32,
        configure: impl FnOnce(&mut App),
    ) -> Self {
        let mut app = App::new();
        match renderer {
            Renderer::Gpu => {
                app.add_plugins(headless_default_plugins());
            }
            Renderer::Simulated => add_simulation_plugins(&mut app),
        }
        app.insert_resource(TimeUpdateStrategy::ManualDuration(FRAME_TIME));
        // A plain unorm target stores the shader's values byte for byte; the materials see the
        // format in their pipeline key and write for it (see `for_target` in the WGSL).
        let mut image = Image::new_target_texture(width, height, TARGET_FORMAT, None);
        image.texture_descriptor.usage |= TextureUsages::COPY_SRC;
        image.asset_usage = RenderAssetUsages::RENDER_WORLD;
        let target = app.world_mut().resource_mut::<Assets<Image>>().add(image);
        app.insert_resource(HeadlessTarget(target.clone()))
            .add_observer(render_cameras_to_target);
        configure(&mut app);
        // Without a renderer Bevy leaves out the render world, yet its render components'
        // hooks still record every spawn and despawn for it (and panic without the list). A
        // bare render world, added after every plugin's `build` looked for one and kept out of
        // their `finish` (so none puts GPU work in it), takes those records each frame and
        // keeps the list from growing.
        let bare_render_world = (renderer == Renderer::Simulated).then(|| {
            app.add_plugins(ExtractPlugin::default());
            app.remove_sub_app(RenderApp)
        });
        // We drive the updates ourselves instead of calling `app.run()`.
        app.finish();
        app.cleanup();
        if let Some(Some(render)) = bare_render_world {
            app.insert_sub_app(RenderApp, render);
        }
        // Bevy's clock gives its first update a zero delta; spending that "first update" here
        // makes every frame we run, the first included, advance by FRAME_TIME.
        let mut real_time = app.world_mut().resource_mut::<Time<Real>>();
        let startup = real_time.startup();
        real_time.update_with_instant(startup);
        Self {
            app,
            target,
            size: UVec2::new(width, height),
            frames: 0,
            pending_release: None,
        }
    }

    /// The Bevy app inside.
    pub fn app(&self) -> &App {
        &self.app
    }

    /// The Bevy app inside, to change.
    pub fn app_mut(&mut self) -> &mut App {
        &mut self.app
    }

    /// The app's main world.
    pub fn world(&self) -> &World {
        self.app.world()
    }

    /// The app's main world, to change.
    pub fn world_mut(&mut self) -> &mut World {
        self.app.world_mut()
    }

    /// The target's size in pixels.
    pub fn size(&self) -> UVec2 {
        self.size
    }

    /// Frames run so far.
    pub fn frames(&self) -> u32 {
        self.frames
    }

    /// Runs one frame (main world, then its render), advancing time by [`FRAME_TIME`]. A key
    /// a script pressed in the previous frame is released first.
    pub fn step(&mut self) {
        if let Some(stroke) = self.pending_release.take() {
            send_key(self.app.world_mut(), &stroke, ButtonState::Released);
        }
        self.app.update();
        self.frames += 1;
    }

    /// Presses `stroke` and runs one frame; the key is released at the start of the next.
    pub fn press_for_one_frame(&mut self, stroke: &KeyStroke) {
        if let Some(previous) = self.pending_release.take() {
            send_key(self.app.world_mut(), &previous, ButtonState::Released);
        }
        send_key(self.app.world_mut(), stroke, ButtonState::Pressed);
        self.app.update();
        self.frames += 1;
        self.pending_release = Some(stroke.clone());
    }

    /// Plays a key script: each key token takes one frame, `wait=N` and `hold=K:N` N frames;
    /// a key still down at the end is released in one more frame (see
    /// [`HeadlessApp::run_play`]).
    pub fn run_script(&mut self, steps: &[ScriptStep]) {
        let play = Play::from_steps(steps.iter().cloned().map(PlayStep::Key).collect());
        self.run_play(&play, |_| Ok(()))
            .expect("key steps and no callback cannot fail");
    }

    /// Runs `frames` frames.
    pub fn step_frames(&mut self, frames: u32) {
        for _ in 0..frames {
            self.step();
        }
    }

    /// Presses `stroke` for one frame and releases it in the next, as a quick tap would.
    pub fn tap(&mut self, stroke: &KeyStroke) {
        self.press_for_one_frame(stroke);
        self.step();
    }

    /// Whether the last frame drew every visible mesh.
    pub fn render_status(&mut self) -> RenderStatus {
        readiness::render_status(&mut self.app)
    }

    /// Makes sure the last frame drew the whole scene, stepping on until one does: returns at
    /// once when the last frame was complete. Errors as [`HeadlessApp::run_until_ready`].
    pub fn finish_frame(&mut self) -> Result<u32, HeadlessError> {
        if self.frames > 0 && self.render_status() == RenderStatus::Ready {
            return Ok(0);
        }
        self.run_until_ready()
    }

    /// Steps until a frame has drawn every visible mesh, and returns how many frames that took.
    /// A failed shader or pipeline is an error, and so is a scene still loading after
    /// [`MAX_WARMUP_FRAMES`].
    pub fn run_until_ready(&mut self) -> Result<u32, HeadlessError> {
        let start = self.frames;
        loop {
            self.step();
            match self.render_status() {
                RenderStatus::Ready => return Ok(self.frames - start),
                RenderStatus::Failed(message) => return Err(HeadlessError::Pipeline(message)),
                RenderStatus::Waiting(waiting) if self.frames - start >= MAX_WARMUP_FRAMES => {
                    return Err(HeadlessError::NotReady {
                        frames: self.frames - start,
                        waiting,
                    });
                }
                RenderStatus::Waiting(_) => {}
            }
        }
    }

    /// Waits until the GPU has finished every frame submitted so far (for timing a frame's
    /// whole cost, GPU included).
    pub fn wait_for_gpu(&mut self) -> Result<(), HeadlessError> {
        readback::wait_for_gpu(&mut self.app)
    }

    /// The GPU adapter's name (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"), or "none".
    pub fn adapter_name(&self) -> String {
        gpu_render_world(&self.app)
            .and_then(|world| world.get_resource::<bevy::render::renderer::RenderAdapterInfo>())
            .map_or_else(|| "none".to_string(), |info| info.name.clone())
    }

    /// The image the last frame rendered, as 8-bit RGBA (the bytes on screen).
    pub fn capture(&mut self) -> Result<image::RgbaImage, HeadlessError> {
        readback::read_target(&mut self.app, &self.target, self.size)
    }

    /// The bytes of another 8-bit RGBA render-target image of this app.
    pub fn capture_image(
        &mut self,
        image: &Handle<Image>,
        size: UVec2,
    ) -> Result<image::RgbaImage, HeadlessError> {
        readback::read_target(&mut self.app, image, size)
    }
}

impl HeadlessApp {
    /// The last frame's image as 8-bit RGB, the error in words.
    fn capture_rgb(&mut self) -> Result<image::RgbImage, String> {
        let image = self.capture().map_err(|e| e.to_string())?;
        Ok(image::DynamicImage::ImageRgba8(image).into_rgb8())
    }
}

/// The grader draws through a headless app: its views side by side in the target.
impl crate::exercise::grader::GraderApp for HeadlessApp {
    fn world_mut(&mut self) -> &mut World {
        self.app.world_mut()
    }

    fn gpu(
        &self,
    ) -> Option<(
        bevy::render::renderer::RenderDevice,
        bevy::render::renderer::RenderQueue,
    )> {
        let world = gpu_render_world(&self.app)?;
        Some((
            world
                .resource::<bevy::render::renderer::RenderDevice>()
                .clone(),
            world
                .resource::<bevy::render::renderer::RenderQueue>()
                .clone(),
        ))
    }

    fn draw(&mut self) -> Result<image::RgbImage, String> {
        self.step();
        self.run_until_ready().map_err(|e| e.to_string())?;
        self.capture_rgb()
    }

    fn redraw(&mut self) -> Result<image::RgbImage, String> {
        self.step();
        self.finish_frame().map_err(|e| e.to_string())?;
        self.capture_rgb()
    }
}

/// Cameras meant for the (absent) window render into the headless target instead; a camera
/// given an image target of its own keeps it.
fn render_cameras_to_target(
    add: On<Add, Camera>,
    cameras: Query<&RenderTarget>,
    target: Res<HeadlessTarget>,
    mut commands: Commands,
) {
    if crate::material::draws_to_window(cameras.get(add.entity).ok()) {
        commands
            .entity(add.entity)
            .insert(RenderTarget::Image(target.0.clone().into()));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{PhongLabPlugin, scenes::crane};

    /// A simulation has a render world (for the entity sync) but no GPU: reading pixels or
    /// pipelines says so instead of panicking.
    #[test]
    fn a_simulation_says_it_renders_nothing() {
        let mut app = HeadlessApp::simulation(|app| {
            app.add_plugins(PhongLabPlugin).insert_state(crane::SCENE);
        });
        app.step_frames(2);
        assert!(app.app().get_sub_app(RenderApp).is_some());
        assert!(matches!(app.capture(), Err(HeadlessError::Readback(_))));
        assert!(matches!(app.render_status(), RenderStatus::Failed(_)));
        assert!(app.wait_for_gpu().is_ok());
        assert_eq!(app.adapter_name(), "none");
    }
}
