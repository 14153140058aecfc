//! The scenes' pictures in one store: every built-in image by name, each read with each
//! filter made the first time a scene asks for it and kept for the app's life, so a scene
//! switch, a filter key or a texture edit makes no new image (and decodes no PNG) twice.
//! The PNGs are embedded in the binary (`assets/textures/`, made by `make_textures.py`; the
//! earth's is Natural Earth's).

use bevy::{platform::collections::HashMap, prelude::*};

use crate::texture::{self, Texture, TextureFilter};

/// The built-in pictures by name, beside `checker` and `earth` ([`texture::builtin`]).
const PICTURES: &[(&str, &[u8])] = &[
    ("sun", include_bytes!("../../../assets/textures/sun.png")),
    (
        "planet-2",
        include_bytes!("../../../assets/textures/planet-2.png"),
    ),
    (
        "planet-3",
        include_bytes!("../../../assets/textures/planet-3.png"),
    ),
    ("moon", include_bytes!("../../../assets/textures/moon.png")),
    (
        "face-a",
        include_bytes!("../../../assets/textures/face-a.png"),
    ),
    (
        "face-b",
        include_bytes!("../../../assets/textures/face-b.png"),
    ),
    (
        "face-c",
        include_bytes!("../../../assets/textures/face-c.png"),
    ),
    (
        "face-d",
        include_bytes!("../../../assets/textures/face-d.png"),
    ),
    (
        "face-e",
        include_bytes!("../../../assets/textures/face-e.png"),
    ),
    (
        "face-f",
        include_bytes!("../../../assets/textures/face-f.png"),
    ),
    (
        "background",
        include_bytes!("../../../assets/textures/background.png"),
    ),
    ("snow", include_bytes!("../../../assets/textures/snow.png")),
    ("ice", include_bytes!("../../../assets/textures/ice.png")),
];

/// The built-in picture `name` as the formula reads it (its texels and mip chain), or `None`
/// for a name that is not built in.
pub fn picture(name: &str) -> Option<Texture> {
    let png = PICTURES
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, png)| png);
    match png {
        Some(png) => Texture::from_png(png).ok(),
        None => texture::builtin(name),
    }
}

/// Every image made from the built-in pictures, by name and filter, and each picture decoded.
#[derive(Resource, Default)]
pub struct ImageStore {
    decoded: HashMap<&'static str, Texture>,
    made: HashMap<(&'static str, TextureFilter), Handle<Image>>,
}

impl ImageStore {
    /// The built-in picture `name` read with `filter`: made the first time, the same handle
    /// after. Panics on a name that is not built in (a scene's own typing mistake).
    pub fn image(
        &mut self,
        name: &'static str,
        filter: TextureFilter,
        images: &mut Assets<Image>,
    ) -> Handle<Image> {
        if let Some(made) = self.made.get(&(name, filter)) {
            return made.clone();
        }
        // The PNG is decoded and its mip chain built once, whichever filters are asked for.
        let texture = self.decoded.entry(name).or_insert_with(|| {
            picture(name).unwrap_or_else(|| panic!("no built-in picture '{name}'"))
        });
        let made = images.add(texture.to_image(filter));
        self.made.insert((name, filter), made.clone());
        made
    }

    /// The picture `name` read with each filter, in [`TextureFilter::ALL`]'s order.
    pub fn every_filter(
        &mut self,
        name: &'static str,
        images: &mut Assets<Image>,
    ) -> [Handle<Image>; 3] {
        TextureFilter::ALL.map(|filter| self.image(name, filter, images))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_picture_and_filter_is_made_once() {
        let mut images = Assets::<Image>::default();
        let mut store = ImageStore::default();
        let first = store.image("snow", TextureFilter::Mipmap, &mut images);
        assert_eq!(
            store.image("snow", TextureFilter::Mipmap, &mut images),
            first
        );
        assert_eq!(images.len(), 1);
        let linear = store.image("snow", TextureFilter::Linear, &mut images);
        assert_ne!(linear, first);
        assert_eq!(images.len(), 2);
        assert_eq!(store.decoded.len(), 1, "decoded once for both filters");
        store.every_filter("checker", &mut images);
        store.every_filter("checker", &mut images);
        assert_eq!(images.len(), 5);
        let made = images.get(&linear).unwrap();
        assert_eq!(crate::texture::filter_of(made), TextureFilter::Linear);
        for (name, _) in PICTURES {
            assert!(picture(name).is_some(), "{name} decodes");
        }
    }
}
