//! The app's plugins, composed; the window and the headless harness both start from here.

use bevy::{
    diagnostic::FrameTimeDiagnosticsPlugin,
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

/// The windowed app: Bevy's default plugins with a 1280×720 window, [`PhongLabPlugin`] and the
/// window's interface (help overlay, control panel, inspector, screenshots), starting with
/// `settings`, in the locale's language ([`text::Lang::from_locale`]; `Texts::set_lang`
/// changes it). It opens on the solar scene; `app.insert_state(SCENE)` or
/// [`open_scene`](scenes::open_scene) picks another.
pub fn window_app(settings: material::LightingSettings) -> App {
    let mut app = App::new();
    app.insert_resource(text::Texts::new(text::Lang::from_locale()));
    app.add_plugins(DefaultPlugins.set(WindowPlugin {
        primary_window: Some(Window {
            title: "phong-lab".into(),
            resolution: WindowResolution::new(1280, 720),
            ..default()
        }),
        exit_condition: ExitCondition::OnPrimaryClosed,
        ..default()
    }))
    .add_plugins((
        PhongLabPlugin,
        ui::plugin,
        material::warmup::plugin,
        FrameTimeDiagnosticsPlugin::default(),
    ))
    .insert_resource(scenes::probe::ProbeSettings::windowed())
    .insert_resource(settings);
    app
}

/// Looks for a GPU adapter the way Bevy's renderer will (the same backends), before Bevy does:
/// without one, Bevy's render plugin panics. Returns the adapter's name, or the one line to
/// print instead (the `error:` line says what to install).
pub fn check_gpu() -> Result<String, String> {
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
        Ok(adapter) => Ok(adapter.get_info().name),
        Err(_) => Err(
            "error: no GPU adapter found (phong-lab renders through Vulkan): install your GPU's \
             driver, or Mesa's CPU renderer on Debian/Ubuntu: sudo apt-get install mesa-vulkan-drivers"
                .to_string(),
        ),
    }
}
