//! The images the lab's texture edits put on a material: the object's own image (the one it
//! started with) or a built-in one, each read with a chosen filter. Each (image, filter) is
//! made once and kept, so switching back and forth makes no new images.

use bevy::{platform::collections::HashMap, prelude::*};

use crate::{
    scenes::Scene,
    texture::{self, Texture, TextureFilter, filter_of},
};

/// Which image a material's texture shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TextureSource {
    /// The image the object started its scene with; the checker when it had none.
    Own,
    /// A built-in image by name (see [`texture::builtin`]): `checker` or `earth`.
    Builtin(&'static str),
}

impl TextureSource {
    /// The choices the control panel offers.
    pub const ALL: [TextureSource; 3] = [
        TextureSource::Own,
        TextureSource::Builtin(texture::BUILTIN[0]),
        TextureSource::Builtin(texture::BUILTIN[1]),
    ];
}

/// What the image cache is keyed by: the image read, and the filter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Key {
    Own(AssetId<Image>),
    Builtin(&'static str),
}

/// The images made for texture edits, by source and filter.
#[derive(Resource, Default)]
pub struct TextureLibrary {
    made: HashMap<(Key, TextureFilter), Handle<Image>>,
    /// Which source and filter each image made here shows (for the panel).
    shows: HashMap<AssetId<Image>, (TextureSource, TextureFilter)>,
}

impl TextureLibrary {
    /// The image that shows `source` read with `filter`; `own` is the object's own image (the
    /// one it started with; without one, `Own` is the checker).
    pub fn image(
        &mut self,
        source: TextureSource,
        filter: TextureFilter,
        own: Option<&Handle<Image>>,
        images: &mut Assets<Image>,
    ) -> Option<Handle<Image>> {
        let source = match (source, own) {
            (TextureSource::Own, None) => TextureSource::Builtin("checker"),
            _ => source,
        };
        let key = match source {
            TextureSource::Own => Key::Own(own?.id()),
            TextureSource::Builtin(name) => Key::Builtin(name),
        };
        if let Some(made) = self.made.get(&(key, filter)) {
            return Some(made.clone());
        }
        // The own image as it is, when it is already read with that filter.
        if let Some(own) = own.filter(|own| {
            source == TextureSource::Own && images.get(*own).map(filter_of) == Some(filter)
        }) {
            return Some(own.clone());
        }
        let texture = match source {
            TextureSource::Own => Texture::from_image(images.get(own?)?)?.0,
            TextureSource::Builtin(name) => texture::builtin(name)?,
        };
        let made = images.add(texture.to_image(filter));
        self.made.insert((key, filter), made.clone());
        self.shows.insert(made.id(), (source, filter));
        Some(made)
    }

    /// What an image shows: one made here, or else the object's own image and its filter.
    pub fn describe(
        &self,
        image: &Handle<Image>,
        images: &Assets<Image>,
    ) -> Option<(TextureSource, TextureFilter)> {
        self.shows
            .get(&image.id())
            .copied()
            .or_else(|| Some((TextureSource::Own, filter_of(images.get(image)?))))
    }
}

pub(super) fn plugin(app: &mut App) {
    app.init_resource::<TextureLibrary>().add_systems(
        StateTransition,
        forget_own_images.run_if(state_changed::<Scene>),
    );
}

/// A scene's own images go with it; the built-in ones are kept.
fn forget_own_images(mut library: ResMut<TextureLibrary>) {
    library
        .made
        .retain(|(key, _), _| matches!(key, Key::Builtin(_)));
    let kept: Vec<AssetId<Image>> = library.made.values().map(Handle::id).collect();
    library.shows.retain(|id, _| kept.contains(id));
}
