//! Images as the formula reads them (`labs.md` §8): a texel's bytes are the formula's `C` as
//! they are (byte / 255, never sRGB-decoded), addressing repeats, and a filter reads between
//! texels the way the GPU's sampler does. The mip chain is built here once, and the GPU's image
//! ([`Texture::to_image`]) and the CPU's reads ([`Texture::sample`]) both use it, so the tests
//! and the inspector compare the GPU with the same texels it was given.

use bevy::{
    asset::RenderAssetUsages,
    image::{Image, ImageAddressMode, ImageFilterMode, ImageSampler, ImageSamplerDescriptor},
    math::{Vec2, Vec4},
    render::render_resource::{Extent3d, TextureDimension, TextureFormat},
};

/// How a texture is read between its texels.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, serde::Serialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum TextureFilter {
    /// The texel whose square holds the point.
    Nearest,
    /// The four texels around the point, weighted by distance (bilinear), from the full image.
    #[default]
    Linear,
    /// Bilinear in the two mip levels around the level of detail, blended (trilinear).
    Mipmap,
}

impl TextureFilter {
    /// Every filter, in the order `f` steps through them.
    pub const ALL: [TextureFilter; 3] = [
        TextureFilter::Nearest,
        TextureFilter::Linear,
        TextureFilter::Mipmap,
    ];

    /// Its place in [`TextureFilter::ALL`].
    pub fn index(self) -> usize {
        match self {
            TextureFilter::Nearest => 0,
            TextureFilter::Linear => 1,
            TextureFilter::Mipmap => 2,
        }
    }

    /// The filter after this one in [`TextureFilter::ALL`] (`f`), or before it (`F`), going
    /// round.
    pub fn cycled(self, forward: bool) -> Self {
        let n = Self::ALL.len();
        let step = if forward { 1 } else { n - 1 };
        Self::ALL[(self.index() + step) % n]
    }

    /// The text id of its name for people.
    pub fn label(self) -> &'static str {
        match self {
            TextureFilter::Nearest => crate::text_id!("value.nearest"),
            TextureFilter::Linear => crate::text_id!("value.linear"),
            TextureFilter::Mipmap => crate::text_id!("value.mipmap"),
        }
    }
}

/// One level of the mip chain: RGBA bytes, row by row from the top.
#[derive(Clone, Debug, PartialEq)]
pub struct MipLevel {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// `width × height` texels, each RGBA.
    pub texels: Vec<[u8; 4]>,
}

impl MipLevel {
    /// The texel at (x, y), the coordinates wrapped round (repeat addressing).
    pub fn texel(&self, x: i64, y: i64) -> [u8; 4] {
        let x = x.rem_euclid(self.width as i64) as usize;
        let y = y.rem_euclid(self.height as i64) as usize;
        self.texels[y * self.width as usize + x]
    }

    /// The next level down: half the size (rounded down, at least 1), each texel the 2 × 2 box
    /// average of the four above it (rounded to the nearest byte).
    fn halved(&self) -> MipLevel {
        let (width, height) = ((self.width / 2).max(1), (self.height / 2).max(1));
        let mut texels = Vec::with_capacity((width * height) as usize);
        for y in 0..height as i64 {
            for x in 0..width as i64 {
                let mut sum = [0u32; 4];
                for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                    let texel = self.texel(
                        (2 * x + dx).min(self.width as i64 - 1),
                        (2 * y + dy).min(self.height as i64 - 1),
                    );
                    for c in 0..4 {
                        sum[c] += texel[c] as u32;
                    }
                }
                texels.push(sum.map(|s| ((s + 2) / 4) as u8));
            }
        }
        MipLevel {
            width,
            height,
            texels,
        }
    }
}

/// What a read of a texture found: the value and the texels it weighed.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureRead {
    /// The filtered value, 0..1 per channel (RGBA).
    pub value: Vec4,
    /// Each texel read: mip level, (x, y) already wrapped, its bytes and its weight.
    pub texels: Vec<(u32, [u32; 2], [u8; 4], f32)>,
}

/// A texture: an image and its mip chain.
#[derive(Clone, Debug, PartialEq)]
pub struct Texture {
    levels: Vec<MipLevel>,
}

/// Why an image could not be used as a texture.
#[derive(Debug, thiserror::Error)]
pub enum TextureError {
    /// The bytes are not a PNG image.
    #[error("not a PNG image ({0})")]
    NotPng(String),
}

impl Texture {
    /// A texture from RGBA bytes, row by row from the top; the mip chain is built down to 1 × 1.
    pub fn from_rgba8(width: u32, height: u32, bytes: &[u8]) -> Self {
        assert!(width > 0 && height > 0, "a texture has at least one texel");
        assert_eq!(bytes.len(), (width * height * 4) as usize, "RGBA bytes");
        let texels = bytes
            .chunks_exact(4)
            .map(|c| [c[0], c[1], c[2], c[3]])
            .collect();
        let mut levels = vec![MipLevel {
            width,
            height,
            texels,
        }];
        while let Some(last) = levels.last().filter(|l| l.width > 1 || l.height > 1) {
            let next = last.halved();
            levels.push(next);
        }
        Self { levels }
    }

    /// A texture from a PNG file's bytes (any PNG colour type, taken as RGBA bytes).
    pub fn from_png(bytes: &[u8]) -> Result<Self, TextureError> {
        let image = image::load_from_memory_with_format(bytes, image::ImageFormat::Png)
            .map_err(|e| TextureError::NotPng(e.to_string()))?
            .into_rgba8();
        Ok(Self::from_rgba8(
            image.width(),
            image.height(),
            image.as_raw(),
        ))
    }

    /// A checkerboard of `squares × squares` squares, each `texels` wide, alternating `a` and
    /// `b` (the top-left square is `a`).
    pub fn checker(squares: u32, texels: u32, a: [u8; 4], b: [u8; 4]) -> Self {
        let size = squares * texels;
        let bytes: Vec<u8> = (0..size * size)
            .flat_map(|i| {
                let (x, y) = (i % size / texels, i / size / texels);
                if (x + y) % 2 == 0 { a } else { b }
            })
            .collect();
        Self::from_rgba8(size, size, &bytes)
    }

    /// The mip chain, the image itself first.
    pub fn levels(&self) -> &[MipLevel] {
        &self.levels
    }

    /// The image's size in texels.
    pub fn size(&self) -> Vec2 {
        Vec2::new(self.levels[0].width as f32, self.levels[0].height as f32)
    }

    /// Reads the texture at `uv` ((0, 0) the image's top-left corner, repeating) with
    /// `filter`; `lod` is the level of detail (`log2` of texels per pixel) that `mipmap` uses,
    /// as the GPU derives it from the screen-space derivatives of `uv`.
    pub fn sample(&self, uv: Vec2, filter: TextureFilter, lod: f32) -> TextureRead {
        match filter {
            TextureFilter::Nearest => {
                let level = &self.levels[0];
                let x = (uv.x * level.width as f32).floor() as i64;
                let y = (uv.y * level.height as f32).floor() as i64;
                let bytes = level.texel(x, y);
                let wrapped = [
                    x.rem_euclid(level.width as i64) as u32,
                    y.rem_euclid(level.height as i64) as u32,
                ];
                TextureRead {
                    value: unit(bytes),
                    texels: vec![(0, wrapped, bytes, 1.0)],
                }
            }
            TextureFilter::Linear => self.bilinear(0, uv),
            TextureFilter::Mipmap => {
                let top = (self.levels.len() - 1) as f32;
                let lod = lod.clamp(0.0, top);
                let (low, fraction) = (lod.floor(), lod.fract());
                let near = self.bilinear(low as u32, uv);
                if fraction == 0.0 {
                    return near;
                }
                let far = self.bilinear(low as u32 + 1, uv);
                let scale = |read: TextureRead, w: f32| {
                    read.texels
                        .into_iter()
                        .map(move |(l, xy, b, weight)| (l, xy, b, weight * w))
                };
                TextureRead {
                    value: near.value * (1.0 - fraction) + far.value * fraction,
                    texels: scale(near, 1.0 - fraction)
                        .chain(scale(far, fraction))
                        .collect(),
                }
            }
        }
    }

    /// Bilinear in one level: the four texels whose centres surround the point.
    fn bilinear(&self, level_index: u32, uv: Vec2) -> TextureRead {
        let level = &self.levels[level_index as usize];
        let size = Vec2::new(level.width as f32, level.height as f32);
        let p = uv * size - Vec2::splat(0.5);
        let base = p.floor();
        let t = p - base;
        let mut value = Vec4::ZERO;
        let mut texels = Vec::with_capacity(4);
        for (dx, dy, weight) in [
            (0, 0, (1.0 - t.x) * (1.0 - t.y)),
            (1, 0, t.x * (1.0 - t.y)),
            (0, 1, (1.0 - t.x) * t.y),
            (1, 1, t.x * t.y),
        ] {
            let (x, y) = (base.x as i64 + dx, base.y as i64 + dy);
            let bytes = level.texel(x, y);
            value += unit(bytes) * weight;
            let wrapped = [
                x.rem_euclid(level.width as i64) as u32,
                y.rem_euclid(level.height as i64) as u32,
            ];
            texels.push((level_index, wrapped, bytes, weight));
        }
        TextureRead { value, texels }
    }

    /// The texture a GPU image made by [`Texture::to_image`] holds, and the filter its sampler
    /// reads it with; `None` for an image of another format or without its bytes.
    pub fn from_image(image: &Image) -> Option<(Texture, TextureFilter)> {
        if image.texture_descriptor.format != TextureFormat::Rgba8Unorm {
            return None;
        }
        let (width, height) = (image.width(), image.height());
        let top = image.data.as_ref()?.get(..(width * height * 4) as usize)?;
        Some((Texture::from_rgba8(width, height, top), filter_of(image)))
    }

    /// The GPU image of this texture read with `filter`: 8-bit RGBA stored as it is (unorm,
    /// not sRGB), repeating; `mipmap` carries the whole chain, the others the image alone.
    pub fn to_image(&self, filter: TextureFilter) -> Image {
        let levels = match filter {
            TextureFilter::Mipmap => &self.levels[..],
            _ => &self.levels[..1],
        };
        let top = &levels[0];
        let size = Extent3d {
            width: top.width,
            height: top.height,
            depth_or_array_layers: 1,
        };
        let mut image = Image::new_uninit(
            size,
            TextureDimension::D2,
            TextureFormat::Rgba8Unorm,
            // Kept in the main world too: the inspector reads the texels the GPU was given.
            RenderAssetUsages::default(),
        );
        image.texture_descriptor.mip_level_count = levels.len() as u32;
        image.data = Some(
            levels
                .iter()
                .flat_map(|level| level.texels.iter().flatten().copied())
                .collect(),
        );
        let (mag, mipmap) = match filter {
            TextureFilter::Nearest => (ImageFilterMode::Nearest, ImageFilterMode::Nearest),
            TextureFilter::Linear => (ImageFilterMode::Linear, ImageFilterMode::Nearest),
            TextureFilter::Mipmap => (ImageFilterMode::Linear, ImageFilterMode::Linear),
        };
        image.sampler = ImageSampler::Descriptor(ImageSamplerDescriptor {
            address_mode_u: ImageAddressMode::Repeat,
            address_mode_v: ImageAddressMode::Repeat,
            address_mode_w: ImageAddressMode::Repeat,
            mag_filter: mag,
            min_filter: mag,
            mipmap_filter: mipmap,
            ..ImageSamplerDescriptor::default()
        });
        image
    }
}

/// The filter an image made by [`Texture::to_image`] is read with, from its sampler and its
/// mip chain.
pub fn filter_of(image: &Image) -> TextureFilter {
    match &image.sampler {
        ImageSampler::Descriptor(d) if d.mag_filter == ImageFilterMode::Nearest => {
            TextureFilter::Nearest
        }
        _ if image.texture_descriptor.mip_level_count > 1 => TextureFilter::Mipmap,
        _ => TextureFilter::Linear,
    }
}

/// `assets/textures/earth.png`: Natural Earth's shaded relief (public domain), 720 × 360,
/// equirectangular, north up (see `assets/textures/NOTICE.md`).
pub const EARTH_PNG: &[u8] = include_bytes!("../assets/textures/earth.png");

/// The names of the built-in images, which [`builtin`] makes.
pub const BUILTIN: [&str; 2] = ["checker", "earth"];

/// The built-in images by name ([`BUILTIN`]): `checker` (8 × 8 squares of 32 texels, light
/// grey and blue) and `earth` ([`EARTH_PNG`]).
pub fn builtin(name: &str) -> Option<Texture> {
    match name {
        "checker" => Some(Texture::checker(
            8,
            32,
            [230, 230, 230, 255],
            [40, 90, 200, 255],
        )),
        "earth" => Texture::from_png(EARTH_PNG).ok(),
        _ => None,
    }
}

/// Bytes as the formula's values: byte / 255, no gamma.
fn unit(bytes: [u8; 4]) -> Vec4 {
    Vec4::from_array(bytes.map(f32::from)) / 255.0
}

#[cfg(test)]
mod tests {
    use super::*;

    const RED: [u8; 4] = [255, 0, 0, 255];
    const BLUE: [u8; 4] = [0, 0, 255, 255];

    #[test]
    fn the_mip_chain_halves_down_to_one_texel_by_box_averages() {
        let checker = Texture::checker(4, 1, RED, BLUE);
        let sizes: Vec<(u32, u32)> = checker
            .levels()
            .iter()
            .map(|l| (l.width, l.height))
            .collect();
        assert_eq!(sizes, [(4, 4), (2, 2), (1, 1)]);
        // Each 2 × 2 block of a one-texel checker is half red, half blue.
        assert!(
            checker.levels()[1]
                .texels
                .iter()
                .all(|t| *t == [128, 0, 128, 255])
        );
        let wide = Texture::from_rgba8(5, 2, &[9; 40]);
        let sizes: Vec<(u32, u32)> = wide.levels().iter().map(|l| (l.width, l.height)).collect();
        assert_eq!(sizes, [(5, 2), (2, 1), (1, 1)]);
    }

    #[test]
    fn nearest_reads_the_texel_under_the_point_and_repeats() {
        let checker = Texture::checker(2, 4, RED, BLUE);
        let read = |u, v| checker.sample(Vec2::new(u, v), TextureFilter::Nearest, 0.0);
        assert_eq!(read(0.1, 0.1).value, unit(RED));
        assert_eq!(read(0.6, 0.1).value, unit(BLUE));
        assert_eq!(read(1.1, -0.9).value, unit(RED), "repeats both ways");
        assert_eq!(read(0.6, 0.1).texels, vec![(0, [4, 0], BLUE, 1.0)]);
    }

    #[test]
    fn linear_weighs_the_four_texel_centres_around_the_point() {
        // Two texels wide: centres at u = 0.25 (red) and 0.75 (blue).
        let strip = Texture::from_rgba8(2, 1, &[RED, BLUE].concat());
        let at = |u: f32| {
            strip
                .sample(Vec2::new(u, 0.5), TextureFilter::Linear, 0.0)
                .value
        };
        assert_eq!(at(0.25), unit(RED), "a texel centre is the texel");
        assert!((at(0.5) - (unit(RED) + unit(BLUE)) / 2.0).length() < 1e-6);
        // Halfway between blue's centre and red's repeated one.
        assert!((at(1.0) - (unit(RED) + unit(BLUE)) / 2.0).length() < 1e-6);
        let weights: f32 = strip
            .sample(Vec2::new(0.4, 0.3), TextureFilter::Linear, 0.0)
            .texels
            .iter()
            .map(|t| t.3)
            .sum();
        assert!((weights - 1.0).abs() < 1e-6);
    }

    #[test]
    fn mipmap_blends_the_two_levels_around_the_level_of_detail() {
        let checker = Texture::checker(4, 1, RED, BLUE);
        let at = |lod| checker.sample(Vec2::new(0.3, 0.3), TextureFilter::Mipmap, lod);
        assert_eq!(
            at(0.0).value,
            checker
                .sample(Vec2::new(0.3, 0.3), TextureFilter::Linear, 0.0)
                .value
        );
        assert_eq!(at(2.0).value, unit([128, 0, 128, 255]), "the 1 × 1 level");
        assert_eq!(at(9.0).value, at(2.0).value, "no level beyond the last");
        let half = at(1.5);
        assert!(half.texels.iter().all(|t| t.0 == 1 || t.0 == 2));
        assert_eq!(half.texels.len(), 8);

        // Four quadrants of four colours: level 1 is those colours, level 2 their mean, so
        // the blend's weights show. At the centre of level 1's top-left texel, the bilinear
        // read of level 1 is that texel alone.
        let quadrants = [
            [200, 0, 0, 255],
            [0, 160, 0, 255],
            [0, 0, 120, 255],
            [40, 40, 40, 255],
        ];
        let bytes: Vec<u8> = (0..16)
            .flat_map(|i| quadrants[(i / 8) * 2 + (i % 4) / 2])
            .collect();
        let texture = Texture::from_rgba8(4, 4, &bytes);
        assert_eq!(texture.levels()[1].texels, quadrants.to_vec());
        assert_eq!(texture.levels()[2].texels, [[60, 50, 40, 255]]);
        let at = |lod| {
            texture
                .sample(Vec2::new(0.25, 0.25), TextureFilter::Mipmap, lod)
                .value
        };
        let (level1, level2) = (unit(quadrants[0]), unit([60, 50, 40, 255]));
        for (lod, weight) in [
            (1.0, 0.0),
            (1.25, 0.25),
            (1.5, 0.5),
            (1.75, 0.75),
            (2.0, 1.0),
        ] {
            let expected = level1.lerp(level2, weight);
            assert!(
                at(lod).abs_diff_eq(expected, 1e-6),
                "lod {lod}: {} against {expected}",
                at(lod)
            );
        }
    }

    #[test]
    fn the_gpu_image_holds_the_same_bytes_unorm_and_repeating() {
        let checker = Texture::checker(4, 2, RED, BLUE);
        let image = checker.to_image(TextureFilter::Mipmap);
        assert_eq!(image.texture_descriptor.format, TextureFormat::Rgba8Unorm);
        assert_eq!(image.texture_descriptor.mip_level_count, 4);
        let expected: usize = checker.levels().iter().map(|l| l.texels.len() * 4).sum();
        assert_eq!(image.data.as_ref().unwrap().len(), expected);
        let linear = checker.to_image(TextureFilter::Linear);
        assert_eq!(linear.texture_descriptor.mip_level_count, 1);
        assert_eq!(linear.data.unwrap()[..4], RED);
        assert!(Texture::from_png(b"not a png").is_err());
        for filter in TextureFilter::ALL {
            let (back, read_with) = Texture::from_image(&checker.to_image(filter)).unwrap();
            assert_eq!((back, read_with), (checker.clone(), filter));
        }
    }

    #[test]
    fn the_built_in_images_load() {
        let earth = builtin("earth").expect("earth.png is a PNG");
        assert_eq!(earth.size(), Vec2::new(720.0, 360.0));
        assert_eq!(builtin("checker").unwrap().size(), Vec2::splat(256.0));
        assert!(builtin("moon").is_none());
    }
}
