//! Copies the render target's texture into memory, synchronously, after a frame.

use bevy::{
    prelude::*,
    render::{
        render_asset::RenderAssets,
        render_resource::{
            BufferDescriptor, BufferUsages, CommandEncoderDescriptor, Extent3d, MapMode, PollType,
            TexelCopyBufferInfo, TexelCopyBufferLayout,
        },
        renderer::{RenderDevice, RenderQueue},
        texture::GpuImage,
    },
};

use super::HeadlessError;

/// Rows of a texture-to-buffer copy are padded to this many bytes (wgpu's rule).
const ROW_ALIGNMENT: u32 = 256;

pub(super) fn read_target(
    app: &mut App,
    target: &Handle<Image>,
    size: UVec2,
) -> Result<image::RgbaImage, HeadlessError> {
    let render_world = super::gpu_render_world(app)
        .ok_or_else(|| HeadlessError::Readback("this app renders nothing".into()))?;
    let gpu_image = render_world
        .resource::<RenderAssets<GpuImage>>()
        .get(target)
        .ok_or_else(|| HeadlessError::Readback("the render target is not on the GPU yet".into()))?;
    let device = render_world.resource::<RenderDevice>();
    let queue = render_world.resource::<RenderQueue>();

    let unpadded_row = size.x * 4;
    let padded_row = unpadded_row.div_ceil(ROW_ALIGNMENT) * ROW_ALIGNMENT;
    let buffer = device.create_buffer(&BufferDescriptor {
        label: Some("phong-lab readback"),
        size: u64::from(padded_row) * u64::from(size.y),
        usage: BufferUsages::MAP_READ | BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&CommandEncoderDescriptor::default());
    encoder.copy_texture_to_buffer(
        gpu_image.texture.as_image_copy(),
        TexelCopyBufferInfo {
            buffer: &buffer,
            layout: TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded_row),
                rows_per_image: None,
            },
        },
        Extent3d {
            width: size.x,
            height: size.y,
            depth_or_array_layers: 1,
        },
    );
    queue.submit([encoder.finish()]);

    let slice = buffer.slice(..);
    let (sender, receiver) = std::sync::mpsc::channel();
    slice.map_async(MapMode::Read, move |result| {
        let _ = sender.send(result);
    });
    device
        .poll(PollType::Wait {
            submission_index: None,
            timeout: None,
        })
        .map_err(|e| HeadlessError::Readback(e.to_string()))?;
    receiver
        .recv()
        .map_err(|e| HeadlessError::Readback(e.to_string()))?
        .map_err(|e| HeadlessError::Readback(e.to_string()))?;

    let mapped = slice.get_mapped_range();
    let mut pixels = Vec::with_capacity((unpadded_row * size.y) as usize);
    for row in mapped.chunks(padded_row as usize) {
        pixels.extend_from_slice(&row[..unpadded_row as usize]);
    }
    drop(mapped);
    buffer.unmap();
    image::RgbaImage::from_raw(size.x, size.y, pixels)
        .ok_or_else(|| HeadlessError::Readback("the copied image has the wrong size".into()))
}

pub(super) fn wait_for_gpu(app: &mut App) -> Result<(), HeadlessError> {
    let Some(render_world) = super::gpu_render_world(app) else {
        return Ok(());
    };
    render_world
        .resource::<RenderDevice>()
        .poll(PollType::Wait {
            submission_index: None,
            timeout: None,
        })
        .map(|_| ())
        .map_err(|e| HeadlessError::Readback(e.to_string()))
}
