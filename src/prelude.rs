//! What a scene of one's own needs, in one `use phong_lab::prelude::*;` beside
//! `bevy::prelude::*`: the scene API and its kit (camera, light, floor, keys, `--state`), the
//! material and light, the texts, and [`main_with`] for `main`. See
//! `examples/my_scene.rs`.

pub use crate::{PhongLabPlugin, main_with, scenes::kit::prelude::*};
