//! The light controls the labs share, defined once: `c`/`C` cycle the light's colour through a
//! palette, `r`/`R` make it revolve about an axis (the same key again stops it), `s`/`S` stop
//! it, and `m`/`M` switch it on and off. A scene puts a [`LightRig`] on its light and adds
//! [`light_keys`] to its keymaps; the rest happens here.

use bevy::prelude::*;

use super::{
    motion::{Sign, motion_text},
    status::StatusLines,
};
use crate::{
    AppSet,
    input::{
        keymap::{Binding, Triggered},
        keys::KeyName,
    },
    material::{LightMarker, PhongLight},
    text::Texts,
    text_id,
};

/// One colour of [`LIGHT_PALETTE`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaletteColour {
    /// Its English name, for programs ([`palette_name`]).
    pub name: &'static str,
    /// Its name in the help overlay: a text id.
    pub label: &'static str,
    /// The light colour.
    pub color: Vec3,
}

impl PaletteColour {
    const fn new(name: &'static str, label: &'static str, color: Vec3) -> Self {
        Self { name, label, color }
    }
}

/// The light colours `c` / `C` cycle through (lab 20 asks for at least three besides white).
pub const LIGHT_PALETTE: [PaletteColour; 4] = [
    PaletteColour::new("white", text_id!("colour.white"), Vec3::new(1.0, 1.0, 1.0)),
    PaletteColour::new(
        "yellow",
        text_id!("colour.yellow"),
        Vec3::new(1.0, 1.0, 0.0),
    ),
    PaletteColour::new("cyan", text_id!("colour.cyan"), Vec3::new(0.0, 1.0, 1.0)),
    PaletteColour::new(
        "magenta",
        text_id!("colour.magenta"),
        Vec3::new(1.0, 0.0, 1.0),
    ),
];

/// How fast a revolving light goes round, degrees per second.
pub const LIGHT_REVOLUTION_DEG_PER_S: f32 = 45.0;

/// The point a revolving light's axis goes through: a fixed point, or an entity's current
/// world position (the sun, which the keys move).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RevolutionCentre {
    /// A fixed world position.
    Point(Vec3),
    /// Wherever this entity is.
    Entity(Entity),
}

/// Put on a [`PhongLight`] entity that the light keys control.
#[derive(Component, Clone, Debug, PartialEq)]
pub struct LightRig {
    /// `Some` while the light revolves.
    pub revolving: Option<Sign>,
    /// The axis goes through this point...
    pub centre: RevolutionCentre,
    /// ...in this direction (unit length): `Vec3::Y` for an orbit about a vertical axis.
    pub axis: Vec3,
}

impl Default for LightRig {
    /// A still light that `r` revolves about the vertical axis through the origin.
    fn default() -> Self {
        Self::about_y(RevolutionCentre::Point(Vec3::ZERO))
    }
}

impl LightRig {
    /// A still light that revolves about the vertical axis through `centre`.
    pub fn about_y(centre: RevolutionCentre) -> Self {
        Self::about(centre, Vec3::Y)
    }

    /// A still light that revolves about `axis` through `centre`.
    pub fn about(centre: RevolutionCentre, axis: Vec3) -> Self {
        Self {
            revolving: None,
            centre,
            axis: axis.normalize(),
        }
    }
}

/// The palette colour's name, or `"custom"` for a colour not in the palette (one the control
/// panel set).
pub fn palette_name(color: Vec3) -> &'static str {
    palette_colour(color).map_or("custom", |entry| entry.name)
}

/// [`palette_name`] as the help overlay shows it: a text id.
pub fn palette_label(color: Vec3) -> &'static str {
    palette_colour(color).map_or(text_id!("colour.custom"), |entry| entry.label)
}

fn palette_colour(color: Vec3) -> Option<&'static PaletteColour> {
    LIGHT_PALETTE
        .iter()
        .find(|entry| entry.color.distance(color) < 1e-4)
}

/// `c` / `C`: the palette colour after (or before) the palette colour nearest to `color`. For
/// a palette colour that is simply the next one; for a custom colour the nearest palette
/// colour is where the cycle goes on from.
pub fn next_palette_color(color: Vec3, sign: Sign) -> Vec3 {
    let n = LIGHT_PALETTE.len();
    let nearest = (0..n)
        .min_by(|&a, &b| {
            let da = LIGHT_PALETTE[a].color.distance_squared(color);
            let db = LIGHT_PALETTE[b].color.distance_squared(color);
            da.total_cmp(&db)
        })
        .unwrap_or(0);
    let index = match sign {
        Sign::Plus => (nearest + 1) % n,
        Sign::Minus => (nearest + n - 1) % n,
    };
    LIGHT_PALETTE[index].color
}

/// What the shared light keys do.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightAction {
    /// The next / previous palette colour.
    CycleColor(Sign),
    /// Start revolving that way; the same key again stops.
    Revolve(Sign),
    /// Stop revolving.
    StopRevolution,
    /// On ↔ off (off leaves the ambient term).
    ToggleOn,
}

/// What a scene's light keys say in its help overlay, and whether it has `m`/`M`.
#[derive(Clone, Copy, Debug)]
pub struct LightKeys {
    /// What `r` / `R` do, as a text id: e.g. `text_id!("solar.light_revolve")`, "light
    /// revolves about the sun's y axis + / − (again: stop)".
    pub revolve: &'static str,
    /// What `s` / `S` do, as a text id: e.g. `text_id!("light.stop")`, "stop the light's
    /// revolution".
    pub stop: &'static str,
    /// Whether `m` / `M` switch the light on and off (the solar scene uses `m` for wireframe).
    pub on_off: bool,
}

/// The shared light keys as a keymap, for [`SceneAppExt::add_scene_keys`](crate::scenes::SceneAppExt::add_scene_keys).
pub fn light_keys(keys: LightKeys) -> Vec<Binding<LightAction>> {
    use KeyName::Char;
    use LightAction as A;
    let color = text_id!("light.colour");
    let mut table = vec![
        Binding::repeats(Char('c'), A::CycleColor(Sign::Plus), color),
        Binding::repeats(Char('C'), A::CycleColor(Sign::Minus), color),
        Binding::once(Char('r'), A::Revolve(Sign::Plus), keys.revolve),
        Binding::once(Char('R'), A::Revolve(Sign::Minus), keys.revolve),
        Binding::once(Char('s'), A::StopRevolution, keys.stop),
        Binding::once(Char('S'), A::StopRevolution, keys.stop),
    ];
    if keys.on_off {
        let on_off = text_id!("light.on_off");
        table.push(Binding::once(Char('m'), A::ToggleOn, on_off));
        table.push(Binding::once(Char('M'), A::ToggleOn, on_off));
    }
    table
}

pub(super) fn plugin(app: &mut App) {
    app.add_message::<Triggered<LightAction>>().add_systems(
        Update,
        (
            apply_light_actions.in_set(AppSet::Control),
            revolve_lights.in_set(AppSet::Simulation),
            light_status.in_set(AppSet::Presentation),
        ),
    );
}

fn apply_light_actions(
    mut triggered: MessageReader<Triggered<LightAction>>,
    mut lights: Query<(&mut PhongLight, &mut LightRig)>,
) {
    for Triggered(action) in triggered.read() {
        for (mut light, mut rig) in &mut lights {
            match *action {
                LightAction::CycleColor(sign) => {
                    light.color = next_palette_color(light.color, sign);
                }
                LightAction::Revolve(sign) => Sign::toggle(&mut rig.revolving, sign),
                LightAction::StopRevolution => rig.revolving = None,
                LightAction::ToggleOn => light.on = !light.on,
            }
        }
    }
}

/// Turns revolving lights about their axis: the distance to the axis and the position along
/// it stay as they are.
fn revolve_lights(
    time: Res<Time>,
    mut lights: Query<(&LightRig, &mut Transform), With<PhongLight>>,
    anchors: Query<&GlobalTransform>,
) {
    for (rig, mut transform) in &mut lights {
        let Some(sign) = rig.revolving else {
            continue;
        };
        let centre = match rig.centre {
            RevolutionCentre::Point(point) => point,
            RevolutionCentre::Entity(entity) => match anchors.get(entity) {
                Ok(anchor) => anchor.translation(),
                Err(_) => continue,
            },
        };
        let angle = sign.value() * LIGHT_REVOLUTION_DEG_PER_S.to_radians() * time.delta_secs();
        transform.rotate_around(centre, Quat::from_axis_angle(rig.axis, angle));
    }
}

/// Starts each frame's status lines with the light's: those the light keys control (with a
/// [`LightRig`]) when there are any, every light otherwise. A scene adds its own lines in
/// [`AppSet::Presentation`], `.after(light_status)`.
pub fn light_status(
    mut status: ResMut<StatusLines>,
    texts: Res<Texts>,
    lights: Query<(&PhongLight, Option<&LightRig>)>,
) {
    status.0.clear();
    let keyed = lights.iter().any(|(_, rig)| rig.is_some());
    for (light, rig) in lights.iter().filter(|(_, rig)| rig.is_some() || !keyed) {
        let c = light.color;
        status.push(
            texts.get(text_id!("status.light_colour")),
            format!(
                "{} ({:.2}, {:.2}, {:.2})",
                texts.get(palette_label(c)),
                c.x,
                c.y,
                c.z
            ),
        );
        let on = if light.on {
            text_id!("value.on")
        } else {
            text_id!("value.off_ambient_only")
        };
        status.push(texts.get(text_id!("status.light")), texts.get(on));
        if let Some(rig) = rig {
            status.push(
                texts.get(text_id!("status.light_motion")),
                match rig.revolving {
                    Some(sign) => {
                        texts.fill(text_id!("value.revolving_sign"), &[&sign.display_symbol()])
                    }
                    None => motion_text(&texts, None).to_string(),
                },
            );
        }
    }
}

/// A light's start, which [`LightStart::restore`] returns it to (a scene's `Backspace`).
#[derive(Component, Clone, Debug, PartialEq)]
pub struct LightStart {
    /// The light as it starts.
    pub light: PhongLight,
    /// How it starts revolving (still).
    pub rig: LightRig,
    /// Where it starts.
    pub position: Vec3,
}

impl LightStart {
    /// `light` at `position`, still, with the default rig (`r` revolves it about the vertical
    /// axis through the origin).
    pub fn new(light: PhongLight, position: Vec3) -> Self {
        Self {
            light,
            rig: LightRig::default(),
            position,
        }
    }

    /// The light as an entity, named "light", with its marker, the shared light keys' rig and
    /// this start.
    pub fn spawn(self) -> impl Bundle {
        (
            Name::new("light"),
            self.light.clone(),
            self.rig.clone(),
            LightMarker::default(),
            Transform::from_translation(self.position),
            self,
        )
    }

    /// Puts the light, its rig and its place back to this start.
    pub fn restore(&self, light: &mut PhongLight, rig: &mut LightRig, transform: &mut Transform) {
        *light = self.light.clone();
        *rig = self.rig.clone();
        *transform = Transform::from_translation(self.position);
    }
}

/// The scene's lights with its main light first: the one the light keys control (the crane's
/// main light before its headlamp), then the others as they come. Each light comes with whether
/// it has a [`LightRig`] (`Has<LightRig>` in a query).
pub fn main_light_first<T>(lights: impl IntoIterator<Item = (T, bool)>) -> Vec<T> {
    let mut lights: Vec<(T, bool)> = lights.into_iter().collect();
    lights.sort_by_key(|(_, keyed)| !keyed);
    lights.into_iter().map(|(light, _)| light).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_palette_cycles_both_ways() {
        let mut color = LIGHT_PALETTE[0].color;
        let mut names = Vec::new();
        for _ in 0..4 {
            color = next_palette_color(color, Sign::Plus);
            names.push(palette_name(color));
        }
        assert_eq!(names, ["yellow", "cyan", "magenta", "white"]);
        assert_eq!(
            palette_name(next_palette_color(Vec3::ONE, Sign::Minus)),
            "magenta"
        );
    }

    #[test]
    fn a_custom_colour_is_named_custom_and_goes_on_from_the_nearest() {
        // Nearest to an orange-ish yellow is yellow: next is cyan, previous is white.
        let orange = Vec3::new(1.0, 0.8, 0.1);
        assert_eq!(palette_name(orange), "custom");
        assert_eq!(palette_name(next_palette_color(orange, Sign::Plus)), "cyan");
        assert_eq!(
            palette_name(next_palette_color(orange, Sign::Minus)),
            "white"
        );
    }

    #[test]
    fn after_a_panel_colour_edit_the_status_says_custom_and_c_goes_on_from_the_nearest() {
        use crate::{
            PhongLabPlugin,
            headless::{HeadlessApp, KeyStroke},
            lab::edits::{Edit, LightField, LightTarget},
            scenes::crane,
        };
        let mut app = HeadlessApp::simulation(|app| {
            app.add_plugins(PhongLabPlugin).insert_state(crane::SCENE);
        });
        app.step_frames(2);
        let status = |app: &HeadlessApp| {
            let lines = &app.world().resource::<StatusLines>().0;
            lines
                .iter()
                .find(|(label, _)| label == "light colour")
                .unwrap()
                .1
                .clone()
        };
        assert!(status(&app).starts_with("white "), "{}", status(&app));
        app.world_mut().write_message(Edit::Light(
            LightTarget::All,
            LightField::Color(Vec3::new(1.0, 0.8, 0.1)),
        ));
        app.step();
        assert!(
            status(&app).starts_with("custom (1.00, 0.80, 0.10)"),
            "{}",
            status(&app)
        );
        app.tap(&KeyStroke::letter('c'));
        let world = app.world_mut();
        let color = world
            .query_filtered::<&PhongLight, With<LightRig>>()
            .single(world)
            .unwrap()
            .color;
        assert_eq!(
            color, LIGHT_PALETTE[2].color,
            "yellow is nearest: next is cyan"
        );
        assert!(status(&app).starts_with("cyan "), "{}", status(&app));
    }

    #[test]
    fn toggling_a_motion_starts_reverses_and_stops() {
        let mut motion = None;
        Sign::toggle(&mut motion, Sign::Plus);
        assert_eq!(motion, Some(Sign::Plus));
        Sign::toggle(&mut motion, Sign::Minus);
        assert_eq!(motion, Some(Sign::Minus));
        Sign::toggle(&mut motion, Sign::Minus);
        assert_eq!(motion, None);
    }
}
