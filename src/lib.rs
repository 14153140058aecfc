//! phong-lab: the lighting labs of a computer-graphics course as interactive Bevy scenes, lit
//! by the course's own Phong formula,
//!
//! ```text
//! I = Ka·Ia + (Ip / d) · ( Kd·max(N·L, 0) + Ks·max(V·R, 0)^n ),   pixel = clamp(I ⊙ C, 0, 1)
//! ```
//!
//! with nothing between the formula and the screen: no tone mapping, no dithering, no gamma.
//!
//! Lighting a mesh with the formula takes a [`PhongMaterial`](material::PhongMaterial), a
//! [`PhongLight`](material::PhongLight) and a camera that shows the value unchanged:
//!
//! ```no_run
//! use bevy::prelude::*;
//! use phong_lab::{PhongLabPlugin, material::{PhongLight, PhongMaterial}, scenes::kit::formula_camera};
//!
//! fn setup(mut commands: Commands, mut meshes: ResMut<Assets<Mesh>>, mut materials: ResMut<Assets<PhongMaterial>>) {
//!     commands.spawn((Mesh3d(meshes.add(Sphere::new(1.0))), MeshMaterial3d(materials.add(PhongMaterial::with_color(Vec3::new(1.0, 0.5, 0.3))))));
//!     commands.spawn((PhongLight::default(), Transform::from_xyz(2.0, 2.0, 4.0)));
//!     commands.spawn((formula_camera(), Transform::from_xyz(0.0, 0.0, 5.0).looking_at(Vec3::ZERO, Vec3::Y)));
//! }
//!
//! App::new().add_plugins((DefaultPlugins, PhongLabPlugin)).add_systems(Startup, setup).run();
//! ```
//!
//! (That sphere lives outside any scene, so it stays on screen whichever scene `Tab` shows.)
//!
//! A scene of one's own is a plugin built from [`scenes::kit`] and registered with
//! [`scenes::SceneAppExt`]; [`main_with`] then gives it phong-lab's whole command line (the
//! window, `render --keys --state`, `keys`, `bench`, `exercise`, `check`): see
//! `examples/my_scene.rs` and [`prelude`].
//!
//! The modules, each depending only on those listed before it:
//!
//! - [`lighting`]: the formula on the CPU, shared by the tests, the inspector and the docs;
//!   [`schedule`]: the app-wide [`AppSet`] order every module's systems join; [`text`]: every
//!   word the window shows, in English and Korean; [`texture`]: images as the formula reads
//!   them (texels, filters, the mip chain).
//! - [`material`]: [`PhongMaterial`](material::PhongMaterial), [`PhongLight`](material::PhongLight),
//!   the light markers and the shading settings.
//! - [`input`]: the key table, keymaps as data, the keys every scene shares, key scripts.
//! - [`scenes`]: the open list of scenes ([`scenes::SceneAppExt`]), the kit they are built
//!   from ([`scenes::kit`]), the built-in ones, the shared light keys.
//! - [`lab`]: the lighting lab's edits and the formula inspector's numbers.
//! - [`play`]: plays — key steps and the panel's edits, one frame at a time, with a header
//!   saying where they were recorded — which the window records and a headless app replays.
//! - [`exercise`]: exercise mode — the seven exercises, the student's file, the cases, the
//!   mistake catalogue, the grader and the exercise window.
//! - the window's interface (bevy_egui), which [`app::window_app`] adds.
//! - [`headless`]: build the app without a window, step it frame by frame, read its pixels.
//! - [`app`]: the plugins composed, and the windowed app; [`main_with`]: the command line.
#![deny(missing_docs)]

pub mod app;
mod cli;
pub mod exercise;
pub mod headless;
pub mod input;
pub mod lab;
#[cfg(test)]
mod layering_tests;
pub mod lighting;
mod logging;
pub mod material;
pub mod play;
pub mod prelude;
pub mod scenes;
pub mod schedule;
pub mod seeded;
pub mod text;
pub mod texture;
mod ui;

pub use app::PhongLabPlugin;
pub use cli::main_with;
pub use schedule::AppSet;
