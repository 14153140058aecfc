//! `render --animation FILE.png|FILE.gif`: frames of a play written as they are rendered, an
//! APNG (every pixel the formula's value) or a GIF (a palette per frame, no dithering).

use std::{
    fs::File,
    io::{BufWriter, IsTerminal, Write},
    path::Path,
};

use image::{RgbaImage, codecs::gif::GifEncoder};

/// Which file an animation is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AnimationFormat {
    /// Animated PNG: lossless.
    Apng,
    /// GIF: 256 colours a frame.
    Gif,
}

impl AnimationFormat {
    /// The format a file name asks for (`.png` or `.gif`).
    pub fn of(path: &Path) -> Option<Self> {
        let ext = path.extension()?.to_string_lossy().to_ascii_lowercase();
        match ext.as_str() {
            "png" | "apng" => Some(AnimationFormat::Apng),
            "gif" => Some(AnimationFormat::Gif),
            _ => None,
        }
    }
}

enum Encoder {
    Apng(png::Writer<BufWriter<File>>),
    Gif(Box<GifEncoder<BufWriter<File>>>),
}

/// An animation being written, a frame at a time, with a progress bar on a terminal's stderr.
pub struct AnimationWriter {
    encoder: Encoder,
    fps: u32,
    frames: u32,
    written: u32,
    progress: bool,
}

impl AnimationWriter {
    /// Starts the file: `frames` frames of `width × height`, played at `fps` frames a second.
    pub fn create(
        path: &Path,
        format: AnimationFormat,
        (width, height): (u32, u32),
        frames: u32,
        fps: u32,
    ) -> Result<Self, String> {
        let file = File::create(path).map_err(|e| e.to_string())?;
        let file = BufWriter::new(file);
        let encoder = match format {
            AnimationFormat::Apng => {
                let mut encoder = png::Encoder::new(file, width, height);
                encoder.set_color(png::ColorType::Rgb);
                encoder.set_depth(png::BitDepth::Eight);
                // Fast deflate: the frames are big and many; the pixels stay exact.
                encoder.set_compression(png::Compression::Fast);
                let error = |e: png::EncodingError| e.to_string();
                encoder.set_animated(frames, 0).map_err(error)?;
                encoder.set_frame_delay(1, fps as u16).map_err(error)?;
                Encoder::Apng(encoder.write_header().map_err(error)?)
            }
            AnimationFormat::Gif => {
                // NeuQuant learning from every third pixel: at every pixel (1) the colours are
                // a little closer and a 640 × 360 frame takes 0.2 s (BENCHMARKS.md).
                let mut encoder = GifEncoder::new_with_speed(file, 3);
                encoder
                    .set_repeat(image::codecs::gif::Repeat::Infinite)
                    .map_err(|e| e.to_string())?;
                Encoder::Gif(Box::new(encoder))
            }
        };
        Ok(Self {
            encoder,
            fps,
            frames,
            written: 0,
            progress: std::io::stderr().is_terminal(),
        })
    }

    /// Adds the next frame (taken, not copied: every frame of a long play passes here).
    pub fn add(&mut self, frame: RgbaImage) -> Result<(), String> {
        match &mut self.encoder {
            Encoder::Apng(writer) => {
                let rgb = image::DynamicImage::ImageRgba8(frame).into_rgb8();
                writer.write_image_data(&rgb).map_err(|e| e.to_string())?;
            }
            Encoder::Gif(encoder) => {
                let delay = image::Delay::from_numer_denom_ms(1000, self.fps);
                let frame = image::Frame::from_parts(frame, 0, 0, delay);
                encoder.encode_frame(frame).map_err(|e| e.to_string())?;
            }
        }
        self.written += 1;
        if self.progress {
            let filled = (self.written * 30 / self.frames.max(1)) as usize;
            let bar = format!("{}{}", "#".repeat(filled), "-".repeat(30 - filled));
            let mut stderr = std::io::stderr();
            let _ = write!(stderr, "\r[{bar}] {}/{} frames", self.written, self.frames);
            let _ = stderr.flush();
        }
        Ok(())
    }

    /// Finishes the file.
    pub fn finish(self) -> Result<(), String> {
        if self.progress {
            eprintln!();
        }
        match self.encoder {
            Encoder::Apng(writer) => writer.finish().map_err(|e| e.to_string()),
            // The GIF's trailer is written when the encoder is dropped.
            Encoder::Gif(encoder) => {
                drop(encoder);
                Ok(())
            }
        }
    }
}
