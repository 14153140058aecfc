//! The error a GIF animation makes (256 colours a frame, its own palette, no dithering): for
//! each pair of an APNG and a GIF of the same play, the largest and the mean difference of a
//! channel over every pixel of every frame, in 1/255 steps. `benches/gif_error.sh` renders the
//! pairs.
//!
//!     cargo bench --bench gif_error -- A.png A.gif [B.png B.gif …]

use std::{fs::File, io::BufReader};

use image::{AnimationDecoder, RgbImage, codecs::gif::GifDecoder};

fn apng(path: &str) -> Vec<RgbImage> {
    let mut reader = png::Decoder::new(BufReader::new(File::open(path).unwrap()))
        .read_info()
        .unwrap();
    let frames = reader.info().animation_control.expect("an APNG").num_frames;
    let mut buffer = vec![0; reader.output_buffer_size().unwrap()];
    (0..frames)
        .map(|_| {
            let info = reader.next_frame(&mut buffer).unwrap();
            let bytes = buffer[..info.buffer_size()].to_vec();
            RgbImage::from_raw(info.width, info.height, bytes).unwrap()
        })
        .collect()
}

fn gif(path: &str) -> Vec<RgbImage> {
    let decoder = GifDecoder::new(BufReader::new(File::open(path).unwrap())).unwrap();
    let frames = decoder.into_frames().collect_frames().unwrap();
    frames
        .into_iter()
        .map(|frame| image::DynamicImage::ImageRgba8(frame.into_buffer()).into_rgb8())
        .collect()
}

fn main() {
    let files: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    println!(
        "| animation | frames | largest error (/255) | mean error (/255) | pixels off by more than 8 |"
    );
    println!("| --- | --- | --- | --- | --- |");
    for pair in files.chunks(2) {
        let (exact, gif_frames) = (apng(&pair[0]), gif(&pair[1]));
        assert_eq!(exact.len(), gif_frames.len(), "{pair:?}: frame counts");
        let (mut largest, mut sum, mut count, mut far, mut pixels) = (0u8, 0u64, 0u64, 0u64, 0u64);
        for (a, b) in exact.iter().zip(&gif_frames) {
            for (p, q) in a.pixels().zip(b.pixels()) {
                let off = (0..3).map(|c| p[c].abs_diff(q[c])).max().unwrap();
                largest = largest.max(off);
                sum += (0..3).map(|c| u64::from(p[c].abs_diff(q[c]))).sum::<u64>();
                count += 3;
                far += u64::from(off > 8);
                pixels += 1;
            }
        }
        let share = 100.0 * far as f64 / pixels as f64;
        println!(
            "| {} | {} | {largest} | {:.2} | {share:.2} % |",
            std::path::Path::new(&pair[1])
                .file_name()
                .unwrap()
                .to_string_lossy(),
            exact.len(),
            sum as f64 / count as f64
        );
    }
}
