//! Does a vertex shader lose memory on this Vulkan driver? A wgpu program with no Bevy in it:
//! one render pipeline, one mesh drawn `--draws` times a frame into a small offscreen target,
//! and the process's resident memory read before and after `--frames` frames. Each variant
//! changes one thing in the vertex stage (the op, where its operand comes from, the loop, the
//! output count), so the table says which construct the driver loses memory on.
//!
//!     cargo bench --bench vertex_memory                  every variant, each in a process of its own
//!     cargo bench --bench vertex_memory -- pow_uniform   one variant, in this process
//!
//! `--frames N` (default 400), `--draws N` (default 20), `--segments N` (the sphere's, default
//! 48: 48 × 24 quads). Set Mesa's knobs (`LP_NATIVE_VECTOR_WIDTH`, `LP_NUM_THREADS`) in the
//! environment to see whether they change it. Writes the table to
//! `$CARGO_TARGET_DIR/bench-vertex-memory.md` (or `target/`).

use std::{
    fmt::Write as _,
    future::Future,
    pin::pin,
    process::Command,
    task::{Context, Poll, Waker},
};

use wgpu::util::DeviceExt as _;

/// One construct in the vertex stage: its name, what it tests, and the WGSL expression (or
/// statements ending in `color = …;`) that writes the vertex's colour. `n` is the vertex's
/// normal, `p` its position; `params` is a uniform, `lights` a storage buffer.
struct Variant {
    name: &'static str,
    what: &'static str,
    body: &'static str,
    /// Where the colour is computed: the vertex stage (the construct under test), or the
    /// fragment stage (the same expression per pixel, as a control).
    in_fragment: bool,
}

/// The formula's loop over the lights with V as `v` (diffuse and the lecture's specular).
macro_rules! formula_loop {
    () => {
        "color = vec3(0.0);
        for (var i = 0u; i < min(lights.count, 8u); i += 1u) {
            let l = normalize(lights.lights[i].position.xyz - p);
            let r = 2.0 * dot(n, l) * n - l;
            var s = 0.0;
            if dot(v, r) > 0.0 { s = pow(dot(v, r), params.shininess); }
            color += lights.lights[i].color.rgb * (max(dot(n, l), 0.0) + s);
        }"
    };
}

/// A loop over the lights with both specular models and 1/(1 + d²): enough work that a stage
/// is well over lavapipe's 100 SSA values.
macro_rules! heavy_loop {
    () => {
        "for (var i = 0u; i < min(lights.count, 8u); i += 1u) {
            let l = normalize(lights.lights[i].position.xyz - p);
            let r = 2.0 * dot(n, l) * n - l;
            let h = normalize(l + normalize(view.world_position.xyz - p));
            let d = length(lights.lights[i].position.xyz - p);
            color += lights.lights[i].color.rgb * (pow(max(r.z, 0.0), params.shininess)
                + pow(max(dot(n, h), 0.0), params.shininess) + max(dot(n, l), 0.0)) / (1.0 + d * d);
        }\n"
    };
}

const VARIANTS: &[Variant] = &[
    Variant {
        name: "constant",
        what: "a constant colour (the floor)",
        body: "color = vec3(0.5);",
        in_fragment: false,
    },
    Variant {
        name: "normal",
        what: "the normal as the colour",
        body: "color = n * 0.5 + 0.5;",
        in_fragment: false,
    },
    Variant {
        name: "pow_literal",
        what: "pow(x, 32.0), exponent a literal",
        body: "color = vec3(pow(max(n.z, 0.0), 32.0));",
        in_fragment: false,
    },
    Variant {
        name: "pow_uniform",
        what: "pow(x, n), n from a uniform",
        body: "color = vec3(pow(max(n.z, 0.0), params.shininess));",
        in_fragment: false,
    },
    Variant {
        name: "pow_storage",
        what: "pow(x, n), n from the storage buffer",
        body: "color = vec3(pow(max(n.z, 0.0), lights.lights[0].color.w));",
        in_fragment: false,
    },
    Variant {
        name: "exp2_log2",
        what: "exp2(n · log2 x), n from a uniform",
        body: "color = vec3(exp2(params.shininess * log2(max(n.z, 1e-6))));",
        in_fragment: false,
    },
    Variant {
        name: "exp2",
        what: "exp2(x) alone",
        body: "color = vec3(exp2(n.z * params.shininess) * 0.01);",
        in_fragment: false,
    },
    Variant {
        name: "log2",
        what: "log2(x) alone",
        body: "color = vec3(-log2(max(n.z, 1e-6)) * 0.1);",
        in_fragment: false,
    },
    Variant {
        name: "mul_loop",
        what: "x^32 by a loop of multiplications",
        body: "var x = max(n.z, 0.0); var y = 1.0;\n\
               for (var i = 0u; i < u32(params.shininess); i += 1u) { y *= x; }\n\
               color = vec3(y);",
        in_fragment: false,
    },
    Variant {
        name: "normalize_storage",
        what: "normalize(light − p), the light from the storage buffer",
        body: "color = vec3(max(dot(n, normalize(lights.lights[0].position.xyz - p)), 0.0));",
        in_fragment: false,
    },
    Variant {
        name: "loop_storage",
        what: "a loop over the storage buffer's lights, no pow",
        body: "color = vec3(0.0);\n\
               for (var i = 0u; i < min(lights.count, 8u); i += 1u) {\n\
                   let l = normalize(lights.lights[i].position.xyz - p);\n\
                   color += lights.lights[i].color.rgb * max(dot(n, l), 0.0);\n\
               }",
        in_fragment: false,
    },
    Variant {
        name: "loop_storage_pow",
        what: "the same loop with pow (the formula's shape)",
        body: "color = vec3(0.0);\n\
               for (var i = 0u; i < min(lights.count, 8u); i += 1u) {\n\
                   let l = normalize(lights.lights[i].position.xyz - p);\n\
                   let r = 2.0 * dot(n, l) * n - l;\n\
                   color += lights.lights[i].color.rgb * pow(max(r.z, 0.0), params.shininess);\n\
               }",
        in_fragment: false,
    },
    Variant {
        name: "view_select",
        what: "V by select() on a value of the dynamic-offset uniform",
        body: "color = vec3(dot(n, normalize(view_direction_select(p))));",
        in_fragment: false,
    },
    Variant {
        name: "view_if_return",
        what: "V by an if with a return on that value (the app's `view_direction`)",
        body: "color = vec3(dot(n, normalize(view_direction_if(p))));",
        in_fragment: false,
    },
    Variant {
        name: "view_if_else",
        what: "V by if / else assigning a variable, on that value",
        body: "var v = view.world_position.xyz - p;\n\
               if view.clip_from_view[3][3] == 1.0 { v = view.world_from_view[2].xyz; }\n\
               color = vec3(dot(n, normalize(v)));",
        in_fragment: false,
    },
    Variant {
        name: "uniform_if_return",
        what: "the same if with a return, on a plain uniform",
        body: "color = vec3(dot(n, normalize(params_direction_if(p))));",
        in_fragment: false,
    },
    Variant {
        name: "storage_if_return",
        what: "the same if with a return, on the storage buffer",
        body: "color = vec3(dot(n, normalize(storage_direction_if(p))));",
        in_fragment: false,
    },
    Variant {
        name: "view_if_loop",
        what: "that if, then the formula's loop over the lights (the app's Gouraud vertex)",
        body: concat!(
            "let v = normalize(view_direction_if(p));\n",
            formula_loop!()
        ),
        in_fragment: false,
    },
    Variant {
        name: "view_select_loop",
        what: "the same with V by select()",
        body: concat!(
            "let v = normalize(view_direction_select(p));\n",
            formula_loop!()
        ),
        in_fragment: false,
    },
    Variant {
        name: "view_if_heavy",
        what: "an if on the uniform's value around most of the stage's work",
        body: concat!(
            "color = n;\nif view.clip_from_view[3][3] == 1.0 {\n",
            heavy_loop!(),
            "}"
        ),
        in_fragment: false,
    },
    Variant {
        name: "view_select_heavy",
        what: "the same work, chosen by select() (no branch)",
        body: concat!(
            "color = n;\nlet before = color;\n{\n",
            heavy_loop!(),
            "}\ncolor = select(before, color, view.clip_from_view[3][3] == 1.0);"
        ),
        in_fragment: false,
    },
    Variant {
        name: "view_if_return_fragment",
        what: "the app's `view_direction` in the fragment stage (control)",
        body: "color = vec3(dot(n, normalize(view_direction_if(in.position))));",
        in_fragment: true,
    },
    Variant {
        name: "pow_fragment",
        what: "pow(x, n) from a uniform, in the fragment stage (control)",
        body: "color = vec3(pow(max(n.z, 0.0), params.shininess));",
        in_fragment: true,
    },
];

struct Options {
    frames: u32,
    draws: u32,
    segments: u32,
    /// How a frame's draws are issued: one `draw_indexed` each, or all of them in one
    /// `multi_draw_indexed_indirect_count` from a buffer (as Bevy's GPU preprocessing does).
    indirect: bool,
}

fn main() {
    let mut args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    let mut options = Options {
        frames: 400,
        draws: 20,
        segments: 48,
        indirect: false,
    };
    let mut take = |flag: &str, value: &mut u32| {
        if let Some(i) = args.iter().position(|a| a == flag) {
            *value = args
                .get(i + 1)
                .and_then(|v| v.parse().ok())
                .unwrap_or_else(|| panic!("{flag} takes a number"));
            args.drain(i..=i + 1);
        }
    };
    take("--frames", &mut options.frames);
    take("--draws", &mut options.draws);
    take("--segments", &mut options.segments);
    if let Some(i) = args.iter().position(|a| a == "--indirect") {
        options.indirect = true;
        args.remove(i);
    }
    match args.first() {
        Some(name) => {
            let variant = VARIANTS
                .iter()
                .find(|v| v.name == name)
                .unwrap_or_else(|| panic!("no variant {name}"));
            let (before, after) = run(variant, &options);
            println!("{before} {after}");
        }
        None => table(&options),
    }
}

/// Every variant in a child process of its own (resident memory is per process), as a table.
fn table(options: &Options) {
    let me = std::env::current_exe().expect("the bench's own path");
    let mut out = String::new();
    let knobs: Vec<String> = ["LP_NATIVE_VECTOR_WIDTH", "LP_NUM_THREADS"]
        .iter()
        .filter_map(|k| std::env::var(k).ok().map(|v| format!("{k}={v}")))
        .collect();
    writeln!(
        out,
        "{} frames of {} draws of a {}×{} sphere at 64×64{}\n",
        options.frames,
        options.draws,
        options.segments,
        options.segments / 2,
        if knobs.is_empty() {
            String::new()
        } else {
            format!(", {}", knobs.join(" "))
        }
    )
    .unwrap();
    writeln!(
        out,
        "| variant | what the vertex stage does | draws | RSS after warm-up | RSS at the end | per frame |"
    )
    .unwrap();
    writeln!(out, "| --- | --- | --- | ---: | ---: | ---: |").unwrap();
    let runs = VARIANTS
        .iter()
        .flat_map(|variant| [(variant, false), (variant, true)]);
    for (variant, indirect) in runs {
        let output = Command::new(&me)
            .arg(variant.name)
            .args(["--frames", &options.frames.to_string()])
            .args(["--draws", &options.draws.to_string()])
            .args(["--segments", &options.segments.to_string()])
            .args(indirect.then_some("--indirect"))
            .output()
            .expect("the bench runs itself");
        let text = String::from_utf8_lossy(&output.stdout);
        let numbers: Vec<u64> = text
            .split_whitespace()
            .filter_map(|w| w.parse().ok())
            .collect();
        let [before, after] = numbers[..] else {
            panic!(
                "{}: {}",
                variant.name,
                String::from_utf8_lossy(&output.stderr)
            );
        };
        let per_frame = (after as f64 - before as f64) / f64::from(options.frames);
        let line = format!(
            "| `{}` | {} | {} | {} MB | {} MB | {:.1} KB |",
            variant.name,
            variant.what,
            if indirect { "indirect" } else { "direct" },
            before / 1024,
            after / 1024,
            per_frame
        );
        eprintln!("{line}");
        writeln!(out, "{line}").unwrap();
    }
    print!("{out}");
    let dir = std::env::var("CARGO_TARGET_DIR").unwrap_or_else(|_| "target".into());
    let path = format!("{dir}/bench-vertex-memory.md");
    std::fs::write(&path, out).expect("write the table");
    eprintln!("written to {path}");
}

/// Draws `options.frames` frames with the variant's pipeline; the resident memory (KiB) after
/// a warm-up of 30 frames and at the end.
fn run(variant: &Variant, options: &Options) -> (u64, u64) {
    let gpu = Gpu::new();
    let pipeline = gpu.pipeline(variant);
    let mesh = Mesh::sphere(&gpu.device, options.segments);
    let warm_up = 30;
    let draws = Draws::new(&gpu.device, &mesh, options);
    for frame in 0..warm_up {
        gpu.frame(&pipeline, &mesh, &draws, frame);
    }
    let before = resident_kib();
    for frame in warm_up..warm_up + options.frames {
        gpu.frame(&pipeline, &mesh, &draws, frame);
    }
    (before, resident_kib())
}

fn resident_kib() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("Linux's /proc");
    let pages: u64 = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * 4
}

/// wgpu's futures resolve at once on native backends.
fn block_on<F: Future>(future: F) -> F::Output {
    let mut future = pin!(future);
    let mut context = Context::from_waker(Waker::noop());
    loop {
        if let Poll::Ready(value) = future.as_mut().poll(&mut context) {
            return value;
        }
    }
}

const SIZE: u32 = 64;
const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

struct Gpu {
    device: wgpu::Device,
    queue: wgpu::Queue,
    target: wgpu::TextureView,
    bind_group_layout: wgpu::BindGroupLayout,
    bind_group: wgpu::BindGroup,
    /// The view uniform's buffer and contents: written again every frame, as Bevy writes its
    /// view uniforms every frame (the same numbers while the camera stands still).
    view: (wgpu::Buffer, Vec<u8>),
}

struct Mesh {
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    count: u32,
}

impl Gpu {
    fn new() -> Self {
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
            backends: wgpu::Backends::VULKAN,
            ..wgpu::InstanceDescriptor::new_without_display_handle_from_env()
        });
        let adapter = block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default()))
            .expect("a Vulkan adapter (on a machine without a GPU: mesa-vulkan-drivers)");
        let (device, queue) = block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            required_features: adapter.features() & wgpu::Features::MULTI_DRAW_INDIRECT_COUNT,
            ..Default::default()
        }))
        .expect("a device");
        let target = device
            .create_texture(&wgpu::TextureDescriptor {
                label: Some("target"),
                size: wgpu::Extent3d {
                    width: SIZE,
                    height: SIZE,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: FORMAT,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                view_formats: &[],
            })
            .create_view(&wgpu::TextureViewDescriptor::default());
        let entry = |binding, ty, has_dynamic_offset| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty,
                has_dynamic_offset,
                min_binding_size: None,
            },
            count: None,
        };
        let bind_group_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: None,
            entries: &[
                entry(0, wgpu::BufferBindingType::Uniform, false),
                entry(
                    1,
                    wgpu::BufferBindingType::Storage { read_only: true },
                    false,
                ),
                entry(2, wgpu::BufferBindingType::Uniform, true),
            ],
        });
        // params: shininess 32; lights: count 1, then 8 × (position, colour).
        let params = floats(&[32.0, 0.0, 0.0, 0.0]);
        let mut lights = vec![0u8; 16];
        lights[..4].copy_from_slice(&1u32.to_le_bytes());
        for _ in 0..8 {
            lights.extend(floats(&[2.0, 2.0, 4.0, 1.0, 1.0, 1.0, 1.0, 32.0]));
        }
        let buffer = |contents: &[u8], usage| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: None,
                contents,
                usage,
            })
        };
        let params = buffer(&params, wgpu::BufferUsages::UNIFORM);
        let lights = buffer(&lights, wgpu::BufferUsages::STORAGE);
        // A perspective view (clip_from_view[3][3] = 0) from (0, 0, 4).
        let mut view = vec![0.0f32; 40];
        for i in [0, 5, 10, 16, 21, 26, 31] {
            view[i] = 1.0;
        }
        view[32..36].copy_from_slice(&[0.0, 0.0, 4.0, 1.0]);
        let view_bytes = floats(&view);
        let view = buffer(
            &view_bytes,
            wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        );
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &bind_group_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: params.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: lights.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: view.as_entire_binding(),
                },
            ],
        });
        Self {
            device,
            queue,
            target,
            bind_group_layout,
            bind_group,
            view: (view, view_bytes),
        }
    }

    fn pipeline(&self, variant: &Variant) -> wgpu::RenderPipeline {
        let source = shader_source(variant);
        let module = self
            .device
            .create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some(variant.name),
                source: wgpu::ShaderSource::Wgsl(source.into()),
            });
        let layout = self
            .device
            .create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: None,
                bind_group_layouts: &[Some(&self.bind_group_layout)],
                immediate_size: 0,
            });
        let attributes = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];
        self.device
            .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(variant.name),
                layout: Some(&layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vertex"),
                    compilation_options: Default::default(),
                    buffers: &[wgpu::VertexBufferLayout {
                        array_stride: 24,
                        step_mode: wgpu::VertexStepMode::Vertex,
                        attributes: &attributes,
                    }],
                },
                primitive: wgpu::PrimitiveState {
                    cull_mode: Some(wgpu::Face::Back),
                    ..Default::default()
                },
                depth_stencil: None,
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some("fragment"),
                    compilation_options: Default::default(),
                    targets: &[Some(FORMAT.into())],
                }),
                multiview_mask: None,
                cache: None,
            })
    }

    /// One frame: the mesh drawn as `draws` says, submitted and waited for.
    fn frame(&self, pipeline: &wgpu::RenderPipeline, mesh: &Mesh, draws: &Draws, frame: u32) {
        // The same view but for its frame count, as Bevy's view uniform.
        self.queue
            .write_buffer(&self.view.0, 0, &self.view.1[..144]);
        self.queue
            .write_buffer(&self.view.0, 144, &frame.to_le_bytes());
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: None,
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &self.target,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(pipeline);
            pass.set_bind_group(0, &self.bind_group, &[0]);
            pass.set_vertex_buffer(0, mesh.vertices.slice(..));
            pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
            match &draws.indirect {
                Some((buffer, count)) => {
                    pass.multi_draw_indexed_indirect_count(buffer, 0, count, 0, draws.count)
                }
                None => {
                    for _ in 0..draws.count {
                        pass.draw_indexed(0..mesh.count, 0, 0..1);
                    }
                }
            }
        }
        self.queue.submit([encoder.finish()]);
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .expect("the frame finishes");
    }
}

/// A frame's draws: how many, and for indirect ones their parameters and count buffers.
struct Draws {
    count: u32,
    indirect: Option<(wgpu::Buffer, wgpu::Buffer)>,
}

impl Draws {
    fn new(device: &wgpu::Device, mesh: &Mesh, options: &Options) -> Self {
        let indirect = options.indirect.then(|| {
            // index count, instance count, first index, base vertex, first instance
            let parameters: Vec<u8> = (0..options.draws)
                .flat_map(|_| [mesh.count, 1, 0, 0, 0])
                .flat_map(u32::to_le_bytes)
                .collect();
            let init = |contents: &[u8]| {
                device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: None,
                    contents,
                    usage: wgpu::BufferUsages::INDIRECT,
                })
            };
            (init(&parameters), init(&options.draws.to_le_bytes()))
        });
        Self {
            count: options.draws,
            indirect,
        }
    }
}

impl Mesh {
    /// A UV sphere of radius 0.9: positions and normals, `segments` round, `segments / 2` high.
    fn sphere(device: &wgpu::Device, segments: u32) -> Self {
        let rings = (segments / 2).max(2);
        let mut vertices = Vec::new();
        for ring in 0..=rings {
            let theta = std::f32::consts::PI * ring as f32 / rings as f32;
            for segment in 0..=segments {
                let phi = std::f32::consts::TAU * segment as f32 / segments as f32;
                let n = [
                    theta.sin() * phi.cos(),
                    theta.cos(),
                    theta.sin() * phi.sin(),
                ];
                vertices.extend(n.map(|c| c * 0.9));
                vertices.extend(n);
            }
        }
        let mut indices = Vec::new();
        let row = segments + 1;
        for ring in 0..rings {
            for segment in 0..segments {
                let a = ring * row + segment;
                let b = a + row;
                indices.extend([a, a + 1, b, a + 1, b + 1, b]);
            }
        }
        let init = |contents: &[u8], usage| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: None,
                contents,
                usage,
            })
        };
        let index_bytes: Vec<u8> = indices.iter().flat_map(|i| i.to_le_bytes()).collect();
        Self {
            vertices: init(&floats(&vertices), wgpu::BufferUsages::VERTEX),
            indices: init(&index_bytes, wgpu::BufferUsages::INDEX),
            count: indices.len() as u32,
        }
    }
}

fn floats(values: &[f32]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

/// The variant's shader: its body in the vertex stage (or, for a control, the fragment stage).
fn shader_source(variant: &Variant) -> String {
    let (vertex_body, fragment_body) = if variant.in_fragment {
        ("color = n;", variant.body)
    } else {
        (variant.body, "color = in.color;")
    };
    format!(
        r#"
struct Params {{ shininess: f32, pad0: f32, pad1: f32, pad2: f32 }}
struct Light {{ position: vec4<f32>, color: vec4<f32> }}
struct Lights {{ count: u32, lights: array<Light, 8> }}
@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var<storage, read> lights: Lights;
// Bound with a dynamic offset, as Bevy binds its view uniform.
struct View {{ clip_from_view: mat4x4<f32>, world_from_view: mat4x4<f32>, world_position: vec4<f32>, frame_count: vec4<u32> }}
@group(0) @binding(2) var<uniform> view: View;

fn view_direction_select(p: vec3<f32>) -> vec3<f32> {{
    return select(view.world_position.xyz - p, view.world_from_view[2].xyz, view.clip_from_view[3][3] == 1.0);
}}
fn view_direction_if(p: vec3<f32>) -> vec3<f32> {{
    if view.clip_from_view[3][3] == 1.0 {{
        return view.world_from_view[2].xyz;
    }}
    return view.world_position.xyz - p;
}}
fn params_direction_if(p: vec3<f32>) -> vec3<f32> {{
    if params.pad0 == 1.0 {{
        return view.world_from_view[2].xyz;
    }}
    return view.world_position.xyz - p;
}}
fn storage_direction_if(p: vec3<f32>) -> vec3<f32> {{
    if lights.lights[0].position.w == 0.0 {{
        return view.world_from_view[2].xyz;
    }}
    return view.world_position.xyz - p;
}}

struct Out {{
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) position: vec3<f32>,
}}

@vertex
fn vertex(@location(0) p: vec3<f32>, @location(1) n: vec3<f32>) -> Out {{
    var out: Out;
    out.clip = vec4(p.xy, p.z * 0.5 + 0.5, 1.0);
    out.normal = n;
    out.position = p;
    var color: vec3<f32>;
    {vertex_body}
    out.color = color;
    return out;
}}

@fragment
fn fragment(in: Out) -> @location(0) vec4<f32> {{
    let n = normalize(in.normal);
    var color: vec3<f32>;
    {fragment_body}
    return vec4(color, 1.0);
}}
"#
    )
}
