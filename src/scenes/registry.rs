//! The open list of scenes: a scene is a name registered with the app, and one Bevy state,
//! [`Scene`], says which is shown. Built-in and outside scenes register the same way, through
//! [`SceneAppExt`], and every registered scene gets `Tab`, `--scene NAME`, the help overlay,
//! `--state` and the lighting lab.

use bevy::prelude::*;
use serde_json::Value;

use crate::{
    AppSet,
    input::{
        GLOBAL_KEYS, GlobalAction,
        keymap::{Binding, HelpLine, Triggered, dispatch, help_lines},
        keys::KeyName,
    },
    text::{Lang, Texts},
};

/// Which scene is shown: the Bevy state every scene's systems run in and every scene's
/// entities are scoped to (`DespawnOnExit(MY_SCENE)`). A scene is known by its name, the one
/// `--scene NAME` takes.
///
/// ```
/// use phong_lab::scenes::Scene;
/// const MY_SCENE: Scene = Scene::new("my_scene");
/// assert_eq!(MY_SCENE.name(), "my_scene");
/// ```
#[derive(States, Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Scene(&'static str);

impl Scene {
    /// The scene called `name` (lower case, no spaces: it is typed after `--scene`).
    pub const fn new(name: &'static str) -> Self {
        Self(name)
    }

    /// The name used on the command line (`--scene NAME`).
    pub fn name(self) -> &'static str {
        self.0
    }
}

/// A scene's own part of `render --state FILE.json`: fields added beside the common ones
/// (`scene`, `frame`, `light`, `camera`).
pub type SceneReport = fn(&mut World) -> serde_json::Map<String, Value>;

/// What the app knows of a registered scene.
#[derive(Clone, Debug)]
pub struct SceneInfo {
    /// The state that shows it.
    pub scene: Scene,
    /// Its title, for people (the help overlay's heading): a text id, or plain text.
    pub title: &'static str,
    /// Its keys as the help overlay lists them, in the order they were added.
    pub help: Vec<HelpLine>,
    /// The keys its keymaps use, to catch a key bound twice.
    keys: Vec<(KeyName, &'static str)>,
    /// Its part of `--state`, if it has one.
    pub report: Option<SceneReport>,
}

/// Every registered scene, in `Tab` order (the order they were registered in).
#[derive(Resource, Default, Debug, Clone)]
pub struct SceneRegistry {
    scenes: Vec<SceneInfo>,
}

/// An unknown scene name, as `--scene NAME` reports it.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown scene '{name}'; the scenes are {known}")]
pub struct UnknownScene {
    /// The name asked for.
    pub name: String,
    /// The registered names, comma-separated.
    pub known: String,
}

impl SceneRegistry {
    /// Every scene, in `Tab` order.
    pub fn scenes(&self) -> &[SceneInfo] {
        &self.scenes
    }

    /// A scene's entry.
    pub fn get(&self, scene: Scene) -> Option<&SceneInfo> {
        self.scenes.iter().find(|info| info.scene == scene)
    }

    /// The scene called `name`, or an error listing the names there are.
    pub fn find(&self, name: &str) -> Result<Scene, UnknownScene> {
        self.scenes
            .iter()
            .find(|info| info.scene.name() == name)
            .map(|info| info.scene)
            .ok_or_else(|| UnknownScene {
                name: name.to_string(),
                known: self.names().join(", "),
            })
    }

    /// The registered names, in `Tab` order.
    pub fn names(&self) -> Vec<&'static str> {
        self.scenes.iter().map(|info| info.scene.name()).collect()
    }

    /// The scene `Tab` switches to from `scene`.
    pub fn next(&self, scene: Scene) -> Scene {
        let index = self.scenes.iter().position(|info| info.scene == scene);
        match index {
            Some(index) => self.scenes[(index + 1) % self.scenes.len()].scene,
            None => self.scenes.first().map_or(scene, |info| info.scene),
        }
    }

    fn entry(&mut self, scene: Scene) -> &mut SceneInfo {
        self.scenes
            .iter_mut()
            .find(|info| info.scene == scene)
            .unwrap_or_else(|| {
                panic!(
                    "scene '{}' is not registered: call `app.add_scene({:?}, \"title\")` before adding its keys or report",
                    scene.name(),
                    scene
                )
            })
    }
}

/// Registering scenes on a Bevy [`App`] (after [`PhongLabPlugin`](crate::PhongLabPlugin)).
///
/// A scene is a plugin of its own: it registers itself, spawns its entities `OnEnter` with
/// `DespawnOnExit(SCENE)`, and runs its systems `.run_if(in_state(SCENE))`.
pub trait SceneAppExt {
    /// Registers a scene: it joins `Tab`'s cycle (after the scenes registered before it), and
    /// `--scene NAME` finds it. Its `title`, like its keys' labels, is a text id or plain text
    /// (see [`crate::text`]). Panics if the name is taken.
    fn add_scene(&mut self, scene: Scene, title: &'static str) -> &mut Self;

    /// Adds a keymap to a registered scene: its keys send [`Triggered`]`<A>` messages while
    /// the scene is shown, and the help overlay lists them. A scene may have several keymaps
    /// (its own and shared ones such as [`light_keys`](super::kit::light_keys)).
    ///
    /// Panics, naming the key, if a key is one every scene shares (`q`, `Tab`, `F1`…) or one
    /// the scene's keymaps already use: a clash is a mistake to fix, not a silent override.
    fn add_scene_keys<A: Copy + Send + Sync + 'static>(
        &mut self,
        scene: Scene,
        keys: &[Binding<A>],
    ) -> &mut Self;

    /// Sets a registered scene's part of `render --state`.
    fn add_scene_report(&mut self, scene: Scene, report: SceneReport) -> &mut Self;
}

impl SceneAppExt for App {
    fn add_scene(&mut self, scene: Scene, title: &'static str) -> &mut Self {
        let mut registry = self.world_mut().get_resource_or_init::<SceneRegistry>();
        assert!(
            registry.get(scene).is_none(),
            "scene '{}' is registered twice: scene names must be unique",
            scene.name()
        );
        registry.scenes.push(SceneInfo {
            scene,
            title,
            help: Vec::new(),
            keys: Vec::new(),
            report: None,
        });
        self
    }

    fn add_scene_keys<A: Copy + Send + Sync + 'static>(
        &mut self,
        scene: Scene,
        keys: &[Binding<A>],
    ) -> &mut Self {
        {
            let mut registry = self.world_mut().get_resource_or_init::<SceneRegistry>();
            let entry = registry.entry(scene);
            // The panics are for the scene's programmer: in English.
            let english = Texts::new(Lang::En);
            let say = |label| english.get(label);
            for binding in keys {
                if let Some(global) = GLOBAL_KEYS.iter().find(|g| g.key == binding.key) {
                    panic!(
                        "scene '{}': key `{}` (\"{}\") clashes with the key every scene uses for \"{}\"; pick another key",
                        scene.name(),
                        binding.key.label(),
                        say(binding.label),
                        say(global.label)
                    );
                }
                if let Some((_, label)) = entry.keys.iter().find(|(key, _)| *key == binding.key) {
                    panic!(
                        "scene '{}': key `{}` is bound twice, to \"{}\" and to \"{}\"; pick another key",
                        scene.name(),
                        binding.key.label(),
                        say(label),
                        say(binding.label)
                    );
                }
                entry.keys.push((binding.key, binding.label));
            }
            entry.help.extend(help_lines(keys));
        }
        if !self.world().contains_resource::<Messages<Triggered<A>>>() {
            self.add_message::<Triggered<A>>();
        }
        self.add_systems(
            Update,
            dispatch(keys).in_set(AppSet::Input).run_if(in_state(scene)),
        )
    }

    fn add_scene_report(&mut self, scene: Scene, report: SceneReport) -> &mut Self {
        self.world_mut()
            .get_resource_or_init::<SceneRegistry>()
            .entry(scene)
            .report = Some(report);
        self
    }
}

/// Asks for the scene called `name` as the one to show (the window's and `render`'s
/// `--scene NAME`); the scenes must be registered already.
pub fn open_scene(app: &mut App, name: &str) -> Result<Scene, UnknownScene> {
    let scene = match app.world().get_resource::<SceneRegistry>() {
        Some(registry) => registry.find(name)?,
        None => SceneRegistry::default().find(name)?,
    };
    app.insert_state(scene);
    Ok(scene)
}

pub(super) fn plugin(app: &mut App) {
    app.init_resource::<SceneRegistry>()
        .add_systems(Update, next_scene_on_tab.in_set(AppSet::Control));
}

fn next_scene_on_tab(
    mut triggered: MessageReader<Triggered<GlobalAction>>,
    registry: Res<SceneRegistry>,
    scene: Res<State<Scene>>,
    mut next: ResMut<NextState<Scene>>,
) {
    let mut target = *scene.get();
    let mut switch = false;
    for Triggered(action) in triggered.read() {
        if *action == GlobalAction::NextScene {
            target = registry.next(target);
            switch = true;
        }
    }
    if switch {
        next.set(target);
    }
}

#[cfg(test)]
mod tests {
    use bevy::{ecs::resource::IsResource, prelude::*};

    use super::*;
    use crate::{
        PhongLabPlugin,
        headless::{HeadlessApp, KeyStroke},
        material::{PhongLight, PhongMaterial},
        scenes::{crane, kit::report::scene_report, probe, solar},
    };

    /// A scene as an outside crate would write it, with the public API only.
    const TEST_SCENE: Scene = Scene::new("test_scene");

    #[derive(Clone, Copy, Debug, PartialEq)]
    struct Grow;

    const TEST_KEYS: &[Binding<Grow>] = &[Binding::repeats(KeyName::Char('g'), Grow, "grow")];

    #[derive(Resource, Default)]
    struct Size(f32);

    fn test_scene(app: &mut App) {
        app.add_scene(TEST_SCENE, "A test scene")
            .add_scene_keys(TEST_SCENE, TEST_KEYS)
            .add_scene_report(TEST_SCENE, |world| {
                let mut map = serde_json::Map::new();
                map.insert("size".into(), world.resource::<Size>().0.into());
                map
            })
            .init_resource::<Size>()
            .add_systems(OnEnter(TEST_SCENE), |mut commands: Commands| {
                commands.spawn((PhongLight::default(), DespawnOnExit(TEST_SCENE)));
                commands.spawn((Transform::default(), DespawnOnExit(TEST_SCENE)));
            })
            .add_systems(
                Update,
                (|mut keys: MessageReader<Triggered<Grow>>, mut size: ResMut<Size>| {
                    size.0 += keys.read().count() as f32;
                })
                .in_set(AppSet::Control)
                .run_if(in_state(TEST_SCENE)),
            );
    }

    fn entities(app: &mut HeadlessApp) -> usize {
        let world = app.world_mut();
        world
            .query_filtered::<Entity, Without<IsResource>>()
            .iter(world)
            .count()
    }

    #[test]
    fn an_outside_scene_joins_tab_scene_names_help_and_state() {
        let mut app = HeadlessApp::simulation(|app| {
            app.add_plugins((PhongLabPlugin, test_scene));
            open_scene(app, "probe").unwrap();
        });
        let registry = app.world().resource::<SceneRegistry>();
        assert_eq!(
            registry.names(),
            [
                "solar",
                "crane",
                "snow",
                "texture",
                "winter",
                "probe",
                "test_scene"
            ]
        );
        let info = registry.get(TEST_SCENE).unwrap();
        assert_eq!(info.title, "A test scene");
        assert_eq!(info.help.len(), 1);
        assert_eq!(
            (info.help[0].keys_text().as_str(), info.help[0].label),
            ("g", "grow")
        );

        app.step_frames(3);
        let in_probe = entities(&mut app);
        let probe_materials = app.world().resource::<Assets<PhongMaterial>>().len();
        // Tab goes from the last built-in scene to the outside one...
        app.tap(&KeyStroke::key(KeyName::Tab));
        app.step();
        assert_eq!(*app.world().resource::<State<Scene>>().get(), TEST_SCENE);
        // ...whose keys work, and whose report is part of `--state`.
        app.tap(&KeyStroke::letter('g'));
        app.tap(&KeyStroke::letter('g'));
        let report = scene_report(app.world_mut(), 0);
        assert_eq!(report["scene"], "test_scene");
        assert_eq!(report["size"], 2.0);
        assert!(report["light"].is_object());
        // ...and back round to solar, leaving nothing of it behind.
        app.tap(&KeyStroke::key(KeyName::Tab));
        app.step();
        assert_eq!(*app.world().resource::<State<Scene>>().get(), solar::SCENE);
        for _ in 0..5 {
            app.tap(&KeyStroke::key(KeyName::Tab));
        }
        app.step();
        assert_eq!(*app.world().resource::<State<Scene>>().get(), probe::SCENE);
        assert_eq!(entities(&mut app), in_probe);
        assert_eq!(
            app.world().resource::<Assets<PhongMaterial>>().len(),
            probe_materials
        );
        // The `g` key does nothing outside its scene.
        app.tap(&KeyStroke::letter('g'));
        assert_eq!(app.world().resource::<Size>().0, 2.0);
    }

    #[test]
    fn open_scene_finds_outside_scenes_and_names_the_known_ones() {
        let mut app = App::new();
        app.add_plugins(bevy::state::app::StatesPlugin);
        plugin(&mut app);
        app.add_scene(crane::SCENE, "crane")
            .add_scene(TEST_SCENE, "test");
        assert_eq!(open_scene(&mut app, "test_scene"), Ok(TEST_SCENE));
        assert_eq!(
            open_scene(&mut app, "moon").unwrap_err().to_string(),
            "unknown scene 'moon'; the scenes are crane, test_scene"
        );
    }

    #[test]
    #[should_panic(
        expected = "scene 'test_scene': key `q` (\"mine\") clashes with the key every scene uses for \"quit\""
    )]
    fn a_key_every_scene_uses_is_refused_when_the_scene_is_built() {
        let mut app = App::new();
        app.add_plugins(bevy::state::app::StatesPlugin);
        plugin(&mut app);
        app.add_scene(TEST_SCENE, "test").add_scene_keys(
            TEST_SCENE,
            &[Binding::once(KeyName::Char('q'), Grow, "mine")],
        );
    }

    #[test]
    #[should_panic(
        expected = "scene 'test_scene': key `c` is bound twice, to \"light colour: next / previous\" and to \"mine\""
    )]
    fn a_key_bound_twice_in_one_scene_is_refused() {
        let mut app = App::new();
        app.add_plugins(bevy::state::app::StatesPlugin);
        plugin(&mut app);
        let light = crate::scenes::kit::light::light_keys(crate::scenes::snow::LIGHT_KEYS);
        app.add_scene(TEST_SCENE, "test")
            .add_scene_keys(TEST_SCENE, &light)
            .add_scene_keys(
                TEST_SCENE,
                &[Binding::once(KeyName::Char('c'), Grow, "mine")],
            );
    }

    #[test]
    #[should_panic(expected = "scene 'crane' is registered twice")]
    fn a_scene_name_is_registered_once() {
        let mut app = App::new();
        app.add_plugins(bevy::state::app::StatesPlugin);
        plugin(&mut app);
        app.add_scene(crane::SCENE, "one")
            .add_scene(crane::SCENE, "two");
    }
}
