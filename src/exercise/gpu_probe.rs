//! Runs the student's function on the probe table, on the GPU that draws the cases: one compute
//! dispatch of the probe shader ([`probe_source`](super::student_file::probe_source)), one
//! invocation per input, the answers read back as `f32`s. Every GPU error is caught in an
//! error scope and returned, so that a shader the driver refuses is the file's one line and
//! not a log of ERROR lines.

use bevy::{
    math::Vec3,
    render::renderer::{RenderDevice, RenderQueue},
};
use wgpu::util::DeviceExt;

use super::{
    probe::{GPU_FLOATS, ProbeInput},
    student_file::PROBE_ENTRY,
};

/// What went wrong running the probes.
#[derive(Debug, thiserror::Error)]
pub enum ProbeError {
    /// The GPU refused the shader or the dispatch: its message.
    #[error("{0}")]
    Gpu(String),
    /// The answers could not be read back.
    #[error("reading the probes' answers back failed: {0}")]
    Readback(String),
}

/// Runs `source` (the probe shader, validated) on `inputs`: one answer per input.
pub fn run_probes(
    render_device: &RenderDevice,
    queue: &RenderQueue,
    source: &str,
    inputs: &[ProbeInput],
) -> Result<Vec<Vec3>, ProbeError> {
    let device = render_device.wgpu_device();
    let validation = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let internal = device.push_error_scope(wgpu::ErrorFilter::Internal);
    let answers = dispatch(device, queue, source, inputs);
    let caught = [internal.pop(), validation.pop()]
        .into_iter()
        .find_map(bevy::tasks::block_on);
    if let Some(error) = caught {
        return Err(ProbeError::Gpu(first_line(&error.to_string())));
    }
    answers.map_err(ProbeError::Readback)
}

/// The first line of a wgpu error that says something (wgpu's own words come first).
fn first_line(message: &str) -> String {
    let lines: Vec<&str> = message
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    lines
        .iter()
        .rev()
        .find(|l| !l.starts_with("In ") && !l.starts_with("note:"))
        .or(lines.first())
        .map_or_else(String::new, |l| l.to_string())
}

fn dispatch(
    device: &wgpu::Device,
    queue: &RenderQueue,
    source: &str,
    inputs: &[ProbeInput],
) -> Result<Vec<Vec3>, String> {
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("phong-lab probes"),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    });
    let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some("phong-lab probes"),
        layout: None,
        module: &module,
        entry_point: Some(PROBE_ENTRY),
        compilation_options: Default::default(),
        cache: None,
    });
    let floats: Vec<f32> = inputs.iter().flat_map(|i| i.to_gpu()).collect();
    debug_assert_eq!(floats.len(), inputs.len() * GPU_FLOATS);
    let bytes: Vec<u8> = floats.iter().flat_map(|f| f.to_le_bytes()).collect();
    let input = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("phong-lab probe inputs"),
        contents: &bytes,
        usage: wgpu::BufferUsages::STORAGE,
    });
    let size = (inputs.len() * 16) as u64;
    let output = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("phong-lab probe answers"),
        size,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("phong-lab probe readback"),
        size,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("phong-lab probes"),
        layout: &pipeline.get_bind_group_layout(0),
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: input.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: output.as_entire_binding(),
            },
        ],
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let mut pass = encoder.begin_compute_pass(&Default::default());
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind_group, &[]);
        pass.dispatch_workgroups(inputs.len() as u32, 1, 1);
    }
    encoder.copy_buffer_to_buffer(&output, 0, &readback, 0, size);
    queue.submit([encoder.finish()]);
    let slice = readback.slice(..);
    let (send, receive) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |result| {
        let _ = send.send(result);
    });
    device
        .poll(wgpu::PollType::Wait {
            submission_index: None,
            timeout: None,
        })
        .map_err(|e| e.to_string())?;
    receive
        .recv()
        .map_err(|e| e.to_string())?
        .map_err(|e| e.to_string())?;
    let mapped = slice.get_mapped_range();
    let values: Vec<f32> = mapped
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect();
    drop(mapped);
    readback.unmap();
    Ok(values
        .chunks_exact(4)
        .map(|v| Vec3::new(v[0], v[1], v[2]))
        .collect())
}
