//! The app without a window: build it, step it one fixed frame at a time, press keys as a
//! keyboard would, and read back what it rendered.
//!
//! One render app per process: lavapipe (Mesa's CPU Vulkan) is not safe with several.

mod readback;
mod readiness;

use std::time::Duration;

use bevy::{
    asset::AssetPlugin,
    asset::RenderAssetUsages,
    camera::RenderTarget,
    input::{
        ButtonState,
        keyboard::{Key, KeyboardInput},
    },
    log::LogPlugin,
    prelude::*,
    render::{
        RenderPlugin,
        pipelined_rendering::PipelinedRenderingPlugin,
        render_resource::{TextureFormat, TextureUsages},
    },
    time::TimeUpdateStrategy,
    window::ExitCondition,
    winit::WinitPlugin,
};

pub use readiness::RenderStatus;

/// Every frame of a headless app advances time by 1/60 s (to the nanosecond).
pub const FRAME_TIME: Duration = Duration::from_nanos(16_666_667);

/// How many frames a scene may take to load its shaders and pipelines before rendering is
/// declared stuck.
pub const MAX_WARMUP_FRAMES: u32 = 600;

/// The headless target's format: 8-bit RGBA holding the bytes as the person sees them.
pub const TARGET_FORMAT: TextureFormat = TextureFormat::Rgba8Unorm;

/// The image every camera of a headless app renders into.
#[derive(Resource, Clone)]
pub struct HeadlessTarget(pub Handle<Image>);

#[derive(Debug, thiserror::Error)]
pub enum HeadlessError {
    #[error("a shader or pipeline failed: {0}")]
    Pipeline(String),
    #[error("the scene was not ready to render after {frames} frames ({waiting})")]
    NotReady { frames: u32, waiting: String },
    #[error("reading back the rendered image failed: {0}")]
    Readback(String),
}

/// A key as a keyboard reports it: the physical key, the character it types, and whether
/// Shift is held for it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct KeyStroke {
    pub key_code: KeyCode,
    pub logical_key: Key,
    pub shift: bool,
}

impl KeyStroke {
    /// A letter key: `'c'` is c, `'C'` is Shift+c.
    pub fn letter(c: char) -> Self {
        let lower = c.to_ascii_lowercase();
        let key_code = match lower {
            'a'..='z' => LETTER_CODES[(lower as u8 - b'a') as usize],
            _ => panic!("KeyStroke::letter takes a letter, got {c:?}"),
        };
        Self {
            key_code,
            logical_key: Key::Character(c.to_string().into()),
            shift: c.is_ascii_uppercase(),
        }
    }

    /// A key that types no character (`Escape`, `ArrowUp`, `Space`...).
    pub fn named(key_code: KeyCode, logical_key: Key) -> Self {
        Self {
            key_code,
            logical_key,
            shift: false,
        }
    }
}

const LETTER_CODES: [KeyCode; 26] = [
    KeyCode::KeyA,
    KeyCode::KeyB,
    KeyCode::KeyC,
    KeyCode::KeyD,
    KeyCode::KeyE,
    KeyCode::KeyF,
    KeyCode::KeyG,
    KeyCode::KeyH,
    KeyCode::KeyI,
    KeyCode::KeyJ,
    KeyCode::KeyK,
    KeyCode::KeyL,
    KeyCode::KeyM,
    KeyCode::KeyN,
    KeyCode::KeyO,
    KeyCode::KeyP,
    KeyCode::KeyQ,
    KeyCode::KeyR,
    KeyCode::KeyS,
    KeyCode::KeyT,
    KeyCode::KeyU,
    KeyCode::KeyV,
    KeyCode::KeyW,
    KeyCode::KeyX,
    KeyCode::KeyY,
    KeyCode::KeyZ,
];

/// Writes the keyboard messages a real keyboard would send for `stroke` (Shift first on the
/// way down, last on the way up), into the same input path winit feeds.
pub fn send_key(world: &mut World, stroke: &KeyStroke, state: ButtonState) {
    let shift = KeyboardInput {
        key_code: KeyCode::ShiftLeft,
        logical_key: Key::Shift,
        state,
        text: None,
        repeat: false,
        window: Entity::PLACEHOLDER,
    };
    let key = KeyboardInput {
        key_code: stroke.key_code,
        logical_key: stroke.logical_key.clone(),
        state,
        text: match (&stroke.logical_key, state) {
            (Key::Character(c), ButtonState::Pressed) => Some(c.clone()),
            _ => None,
        },
        repeat: false,
        window: Entity::PLACEHOLDER,
    };
    let mut messages = world.resource_mut::<Messages<KeyboardInput>>();
    match (stroke.shift, state) {
        (false, _) => {
            messages.write(key);
        }
        (true, ButtonState::Pressed) => {
            messages.write(shift);
            messages.write(key);
        }
        (true, ButtonState::Released) => {
            messages.write(key);
            messages.write(shift);
        }
    }
}

/// The plugins of a headless render app: Bevy's defaults without a window or winit, with
/// rendering in step with the main world and pipelines compiled before the frame that needs
/// them.
pub fn headless_default_plugins() -> bevy::app::PluginGroupBuilder {
    DefaultPlugins
        .set(WindowPlugin {
            primary_window: None,
            exit_condition: ExitCondition::DontExit,
            close_when_requested: false,
            ..default()
        })
        .set(RenderPlugin {
            synchronous_pipeline_compilation: true,
            ..default()
        })
        // Nothing to watch: a headless run renders what it was built with.
        .set(AssetPlugin {
            watch_for_changes_override: Some(false),
            ..default()
        })
        .set(LogPlugin {
            level: bevy::log::Level::WARN,
            filter: "wgpu=error,naga=warn,bevy_render=warn".into(),
            ..default()
        })
        .disable::<WinitPlugin>()
        .disable::<PipelinedRenderingPlugin>()
}

/// A headless app rendering into a `width × height` image.
pub struct HeadlessApp {
    app: App,
    target: Handle<Image>,
    size: UVec2,
    frames: u32,
}

impl HeadlessApp {
    /// Builds the app: `configure` adds the plugins, resources and state of the scene to show.
    pub fn new(width: u32, height: u32, configure: impl FnOnce(&mut App)) -> Self {
        let mut app = App::new();
        app.add_plugins(headless_default_plugins())
            .insert_resource(TimeUpdateStrategy::ManualDuration(FRAME_TIME));
        // A plain unorm target stores the shader's values byte for byte; the materials see the
        // format in their pipeline key and write for it (see `for_target` in the WGSL).
        let mut image = Image::new_target_texture(width, height, TARGET_FORMAT, None);
        image.texture_descriptor.usage |= TextureUsages::COPY_SRC;
        image.asset_usage = RenderAssetUsages::RENDER_WORLD;
        let target = app.world_mut().resource_mut::<Assets<Image>>().add(image);
        app.insert_resource(HeadlessTarget(target.clone()))
            .add_observer(render_cameras_to_target);
        configure(&mut app);
        // We drive the updates ourselves instead of calling `app.run()`.
        app.finish();
        app.cleanup();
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
        }
    }

    pub fn app(&self) -> &App {
        &self.app
    }

    pub fn app_mut(&mut self) -> &mut App {
        &mut self.app
    }

    pub fn world(&self) -> &World {
        self.app.world()
    }

    pub fn world_mut(&mut self) -> &mut World {
        self.app.world_mut()
    }

    pub fn size(&self) -> UVec2 {
        self.size
    }

    /// Frames run so far.
    pub fn frames(&self) -> u32 {
        self.frames
    }

    /// Runs one frame (main world, then its render), advancing time by [`FRAME_TIME`].
    pub fn step(&mut self) {
        self.app.update();
        self.frames += 1;
    }

    pub fn step_frames(&mut self, frames: u32) {
        for _ in 0..frames {
            self.step();
        }
    }

    /// Presses `stroke` for one frame and releases it the next, as a quick tap would.
    pub fn tap(&mut self, stroke: &KeyStroke) {
        send_key(self.app.world_mut(), stroke, ButtonState::Pressed);
        self.step();
        send_key(self.app.world_mut(), stroke, ButtonState::Released);
        self.step();
    }

    /// Whether the last frame drew every visible mesh.
    pub fn render_status(&mut self) -> RenderStatus {
        readiness::render_status(&mut self.app)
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

/// Cameras meant for the (absent) window render into the headless target instead; a camera
/// given an image target of its own keeps it.
fn render_cameras_to_target(
    add: On<Add, Camera>,
    cameras: Query<&RenderTarget>,
    target: Res<HeadlessTarget>,
    mut commands: Commands,
) {
    if matches!(
        cameras.get(add.entity),
        Ok(RenderTarget::Window(_)) | Err(_)
    ) {
        commands
            .entity(add.entity)
            .insert(RenderTarget::Image(target.0.clone().into()));
    }
}
