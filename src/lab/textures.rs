//! The images the lab's texture edits put on a material: the object's own image (the one it
//! started with) or a built-in one, each read with a chosen filter. A built-in one comes from
//! the scenes' [`ImageStore`]; an own image read with another filter is made here once per
//! scene, so switching back and forth makes no new images.

use bevy::{platform::collections::HashMap, prelude::*};

use crate::{
    scenes::{Scene, kit::ImageStore},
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

/// The images made for texture edits from an object's own image, and what each edit's image
/// shows.
#[derive(Resource, Default)]
pub struct TextureLibrary {
    /// By own image and filter.
    made: HashMap<(AssetId<Image>, TextureFilter), Handle<Image>>,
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
        store: &mut ImageStore,
    ) -> Option<Handle<Image>> {
        // Without an own image, `Own` is the checker.
        let builtin = match (source, own) {
            (TextureSource::Builtin(name), _) => Some(name),
            (TextureSource::Own, None) => Some("checker"),
            (TextureSource::Own, Some(_)) => None,
        };
        if let Some(name) = builtin {
            let image = store.image(name, filter, images);
            let shows = (TextureSource::Builtin(name), filter);
            self.shows.insert(image.id(), shows);
            return Some(image);
        }
        let own = own?;
        if let Some(made) = self.made.get(&(own.id(), filter)) {
            return Some(made.clone());
        }
        // The own image as it is, when it is already read with that filter.
        if images.get(own).map(filter_of) == Some(filter) {
            return Some(own.clone());
        }
        let texture = Texture::from_image(images.get(own)?)?.0;
        let made = images.add(texture.to_image(filter));
        self.made.insert((own.id(), filter), made.clone());
        self.shows.insert(made.id(), (TextureSource::Own, filter));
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

/// A scene's own images go with it; the built-in ones stay in the store (and what they show
/// stays known).
fn forget_own_images(mut library: ResMut<TextureLibrary>) {
    let forgotten: Vec<AssetId<Image>> = library.made.drain().map(|(_, made)| made.id()).collect();
    library.shows.retain(|id, _| !forgotten.contains(id));
}
