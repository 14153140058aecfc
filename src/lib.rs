//! phong-lab: the lighting labs of a computer-graphics course as interactive Bevy scenes, lit
//! by the course's own Phong formula.
//!
//! - [`lighting`]: the formula on the CPU, shared by tests, references and tools.
//! - [`material`]: [`material::PhongMaterial`], [`material::PhongLight`] and the light markers.
//! - [`scenes`]: one Bevy state per scene, every entity scoped to it.
//! - [`headless`]: build the app without a window, step it frame by frame, read its pixels.
//! - [`app`]: the plugins composed into the windowed app.

pub mod app;
pub mod cli;
pub mod headless;
pub mod input;
pub mod lab;
pub mod lighting;
pub mod material;
pub mod render_command;
pub mod scenes;
pub mod ui;

pub use app::{AppSet, PhongLabPlugin};
