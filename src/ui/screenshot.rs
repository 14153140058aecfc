//! F12 saves what the window shows as a PNG in the working folder.

use std::path::PathBuf;

use bevy::{
    prelude::*,
    render::view::screenshot::{Screenshot, save_to_disk},
};

/// Where the last screenshot went, for the panel.
#[derive(Resource, Default, Debug, Clone)]
pub struct LastScreenshot(pub Option<PathBuf>);

/// A numbered file name that does not exist yet.
fn next_path() -> PathBuf {
    (1..)
        .map(|n| PathBuf::from(format!("phong-lab-{n:03}.png")))
        .find(|path| !path.exists())
        .expect("some number is free")
}

pub(super) fn take_screenshot(commands: &mut Commands, last: &mut LastScreenshot) {
    let path = next_path();
    let absolute = std::env::current_dir()
        .map(|dir| dir.join(&path))
        .unwrap_or(path.clone());
    println!("screenshot: {}", absolute.display());
    commands
        .spawn(Screenshot::primary_window())
        .observe(save_to_disk(path));
    last.0 = Some(absolute);
}
