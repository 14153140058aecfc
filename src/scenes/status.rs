//! What the help overlay shows under the keys: the state the keys change, as label / value.

use bevy::prelude::*;

use super::light_rig::LightRig;
use crate::{AppSet, material::PhongLight};

#[derive(Resource, Default, Debug, Clone, PartialEq)]
pub struct StatusLines(pub Vec<(String, String)>);

impl StatusLines {
    pub fn push(&mut self, label: &str, value: impl Into<String>) {
        self.0.push((label.to_string(), value.into()));
    }
}

pub(super) fn plugin(app: &mut App) {
    app.init_resource::<StatusLines>()
        .add_systems(Update, light_status.in_set(AppSet::Presentation));
}

/// Starts each frame's lines with the light's; scenes add theirs after it
/// (`.after(light_status)`).
pub(crate) fn light_status(
    mut status: ResMut<StatusLines>,
    lights: Query<(&PhongLight, Option<&LightRig>)>,
) {
    status.0.clear();
    for (light, rig) in &lights {
        let c = light.color;
        let name = rig.map_or(String::new(), |rig| format!("{} ", rig.color_name()));
        status.push(
            "light colour",
            format!("{name}({:.2}, {:.2}, {:.2})", c.x, c.y, c.z),
        );
        status.push("light", if light.on { "on" } else { "off (ambient only)" });
        if let Some(rig) = rig {
            let revolving = match rig.revolving {
                Some(sign) if sign.value() > 0.0 => "revolving +",
                Some(_) => "revolving −",
                None => "still",
            };
            status.push("light motion", revolving);
        }
    }
}
