//! The app's plugins, composed; the window and the headless harness both start from here.

use bevy::{
    diagnostic::FrameTimeDiagnosticsPlugin,
    log::LogPlugin,
    prelude::*,
    window::{ExitCondition, WindowResolution},
};

use crate::{AppSet, input, lab, material, scenes, text, ui};

/// Everything phong-lab adds to a Bevy app that already has `DefaultPlugins` (with or without
/// a window).
pub struct PhongLabPlugin;

impl Plugin for PhongLabPlugin {
    fn build(&self, app: &mut App) {
        app.configure_sets(
            Update,
            (
                AppSet::Input,
                AppSet::Control,
                AppSet::Reset,
                AppSet::Simulation,
                AppSet::Presentation,
            )
                .chain(),
        );
        // The formula's black is the background's black.
        app.insert_resource(ClearColor(Color::BLACK));
        text::plugin(app);
        material::plugin(app);
        input::plugin(app);
        scenes::plugin(app);
        lab::plugin(app);
    }
}

/// The window's size when it opens, in pixels.
pub const WINDOW_SIZE: UVec2 = UVec2::new(1280, 720);

/// The windowed app: Bevy's default plugins with a 1280×720 window, [`PhongLabPlugin`] and the
/// window's interface (help overlay, control panel, inspector, screenshots), starting with
/// `settings`, in the locale's language ([`text::Lang::from_locale`]; `Texts::set_lang`
/// changes it). It opens on the solar scene; `app.insert_state(SCENE)` or
/// [`open_scene`](scenes::open_scene) picks another.
pub fn window_app(settings: material::LightingSettings) -> App {
    let mut app = App::new();
    app.insert_resource(text::Texts::new(text::Lang::from_locale()));
    app.add_plugins(
        DefaultPlugins
            .set(WindowPlugin {
                primary_window: Some(Window {
                    title: "phong-lab".into(),
                    resolution: WindowResolution::new(WINDOW_SIZE.x, WINDOW_SIZE.y),
                    ..default()
                }),
                exit_condition: ExitCondition::OnPrimaryClosed,
                ..default()
            })
            .set(LogPlugin {
                level: bevy::log::Level::WARN,
                filter: crate::logging::LOG_FILTER.into(),
                ..default()
            }),
    )
    .add_plugins((
        PhongLabPlugin,
        ui::plugin,
        crate::play::record::plugin,
        material::warmup::plugin,
        material::window_plugin,
        FrameTimeDiagnosticsPlugin::default(),
    ))
    .insert_resource(scenes::probe::ProbeSettings::windowed())
    .insert_resource(settings);
    app
}

/// Looks for a GPU adapter the way Bevy's renderer will (the same backends), before Bevy does:
/// without one, Bevy's render plugin panics. Returns the adapter, or the one line to print
/// instead (the `error:` line says what to install).
pub(crate) fn check_gpu() -> Result<wgpu::AdapterInfo, String> {
    let backends = bevy::render::settings::WgpuSettings::default()
        .backends
        .unwrap_or(wgpu::Backends::all());
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends,
        ..wgpu::InstanceDescriptor::new_without_display_handle_from_env()
    });
    let adapter =
        bevy::tasks::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default()));
    match adapter {
        Ok(adapter) => Ok(adapter.get_info()),
        Err(_) => Err(
            "error: no GPU adapter found (phong-lab renders through Vulkan): install your GPU's \
             driver, or Mesa's CPU renderer on Debian/Ubuntu: sudo apt-get install mesa-vulkan-drivers"
                .to_string(),
        ),
    }
}

/// The one line the window prints on a software renderer (Mesa's lavapipe), where a person
/// would wonder why it is slow, with the render `scale` it draws at; `None` on a real GPU.
/// (Bevy's own warning is kept out of the log: this line says it once, plainly.)
pub(crate) fn software_adapter_notice(
    adapter: &wgpu::AdapterInfo,
    scale: material::RenderScale,
) -> Option<String> {
    (adapter.device_type == wgpu::DeviceType::Cpu).then(|| {
        format!(
            "note: rendering on {}, a software renderer on the CPU: the 3D views are drawn at \
             {} of the window's width and height and scaled up (F7, --render-scale 1 for full)",
            adapter.name, scale.0
        )
    })
}
