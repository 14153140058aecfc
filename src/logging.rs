//! What the log of every app (the window, renders, tests) keeps.

/// What the log keeps: warnings and errors that are about the app, not those about the machine
/// or what it lacks on purpose: Bevy's warning that the adapter renders in software (the
/// window says that in one plain line), Bevy's note that there is no `assets/` folder to watch
/// (every asset is embedded), egui's that lavapipe lacks binding arrays, winit's about a virtual
/// X server's settings and size, and wgpu's and naga's chatter below an error.
pub(crate) const LOG_FILTER: &str = "warn,wgpu=error,naga=warn,bevy_render::renderer=error,\
     bevy_asset::io::source=error,bevy_egui::render=error,winit::platform_impl=error";
