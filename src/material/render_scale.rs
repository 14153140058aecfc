//! A render scale for the 3D views (labs on a software renderer, where every pixel costs): each
//! 3D camera's main pass draws its viewport at [`RenderScale`] of its size (Bevy's
//! `MainPassResolutionOverride`, in the viewport's corner), and in place of Bevy's upscaling
//! pass one pass spreads that smaller picture over the viewport of the output, nearest: every
//! pixel on screen is one of the smaller picture's, byte for byte, and each of those is the
//! formula's value at its own centre. The interface (egui) has a 2D camera of its own and stays
//! at full resolution.

use bevy::{
    camera::{CameraOutputMode, ClearColorConfig, CompositingSpace, MainPassResolutionOverride},
    core_pipeline::{Core3dSystems, FullscreenShader, schedule::Core3d},
    prelude::*,
    render::{
        Render, RenderApp, RenderStartup, RenderSystems,
        camera::ExtractedCamera,
        extract_component::{
            ComponentUniforms, DynamicUniformIndex, ExtractComponent, ExtractComponentPlugin,
            UniformComponentPlugin,
        },
        render_resource::{
            binding_types::{texture_2d, uniform_buffer},
            *,
        },
        renderer::{RenderContext, ViewQuery},
        sync_component::SyncComponent,
        view::ViewTarget,
    },
};

use super::shaders::{PhongShaders, UPSCALE};

/// The share of each 3D view's width and height its main pass draws, 0.25…1 (1: every pixel).
/// Insert it, or change it while the app runs; the window keeps it at
/// [`RenderScale::automatic`] for its size while [`AutoRenderScale`] is on.
#[derive(Resource, Clone, Copy, Debug, PartialEq)]
pub struct RenderScale(pub f32);

impl Default for RenderScale {
    fn default() -> Self {
        Self(1.0)
    }
}

impl RenderScale {
    /// The scales `--render-scale` accepts.
    pub const RANGE: std::ops::RangeInclusive<f32> = 0.25..=1.0;
    /// The steps the window's key goes through, largest first.
    pub const STEPS: [f32; 5] = [1.0, 0.75, 0.5, 0.375, 0.25];
    /// How many pixels a frame's 3D views draw per CPU thread on a software renderer (lavapipe,
    /// llvmpipe, SwiftShader), whose cost is per pixel: 1280 × 720 at 0.375 on two threads, at
    /// which every lab scene draws at 28 frames a second or more there (BENCHMARKS.md).
    pub const SOFTWARE_PIXELS_PER_THREAD: f32 = 1280.0 * 720.0 * 0.375 * 0.375 / 2.0;
    /// The most threads [`RenderScale::automatic`] counts on: past them, a software renderer's
    /// time goes into work that more threads do not split (the floor in BENCHMARKS.md).
    pub const MAX_SOFTWARE_THREADS: usize = 8;

    /// The scale the window picks for itself (`--render-scale auto`): 1 on a GPU; on a CPU
    /// adapter, the largest step whose views draw at most
    /// [`SOFTWARE_PIXELS_PER_THREAD`](Self::SOFTWARE_PIXELS_PER_THREAD) × `threads` pixels of a
    /// `window`-sized frame (estimated, not measured: `F7` and the panel choose another), the
    /// smallest step when none does.
    pub fn automatic(device_type: wgpu::DeviceType, window: UVec2, threads: usize) -> Self {
        if device_type != wgpu::DeviceType::Cpu {
            return Self(1.0);
        }
        let threads = threads.clamp(1, Self::MAX_SOFTWARE_THREADS) as f32;
        let budget = Self::SOFTWARE_PIXELS_PER_THREAD * threads;
        let pixels = window.max(UVec2::ONE).as_vec2().element_product();
        let fits = |step: &&f32| *step * *step * pixels <= budget * (1.0 + 1e-4);
        Self(Self::STEPS.iter().find(fits).copied().unwrap_or(0.25))
    }

    /// The next smaller step, after the smallest the largest.
    pub fn next(self) -> Self {
        let next = Self::STEPS.iter().find(|step| **step < self.0 - 1e-3);
        Self(next.copied().unwrap_or(Self::STEPS[0]))
    }

    /// Whether the views are drawn smaller than they are shown.
    pub fn is_scaled(self) -> bool {
        self.0 < 1.0
    }

    /// The size a main pass draws for a viewport of `size` pixels: rounded up, at least 1.
    pub fn of(self, size: UVec2) -> UVec2 {
        let scaled = (size.as_vec2() * self.0).ceil().as_uvec2();
        scaled.max(UVec2::ONE).min(size.max(UVec2::ONE))
    }
}

/// The window's automatic render scale (`--render-scale auto`, the default): while `on`, the
/// window keeps [`RenderScale`] at [`RenderScale::automatic`] for its size, so a bigger window
/// keeps its frame rate. `F7` goes through the steps and back to automatic; the panel picks
/// either.
#[derive(Resource, Clone, Copy, Debug, PartialEq)]
pub struct AutoRenderScale {
    /// Whether the window picks its scale itself.
    pub on: bool,
    /// The adapter's kind: on a GPU the automatic scale is 1.
    pub device_type: wgpu::DeviceType,
    /// The CPU's threads, which a software renderer draws with.
    pub threads: usize,
}

impl AutoRenderScale {
    /// On (or not) for this adapter and this machine's threads.
    pub fn new(on: bool, device_type: wgpu::DeviceType) -> Self {
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
        Self {
            on,
            device_type,
            threads,
        }
    }

    /// The automatic scale for a window of `size` physical pixels.
    pub fn scale(&self, size: UVec2) -> RenderScale {
        RenderScale::automatic(self.device_type, size, self.threads)
    }
}

/// Set, the next frame is drawn at scale 1 whatever [`RenderScale`] says (a screenshot's
/// frame, which is the window's every pixel); it clears itself.
#[derive(Resource, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FullScaleFrame(pub bool);

/// A scaled view: where its viewport is in its target and how the smaller picture maps onto
/// it (the upscaling pass's uniform; see `shaders/upscale.wgsl`).
#[derive(Component, Clone, Copy, Debug, PartialEq, ShaderType)]
pub struct ScaledView {
    origin: Vec2,
    size: Vec2,
    /// The smaller picture's size over the viewport's, per axis.
    ratio: Vec2,
    drawn: Vec2,
}

impl SyncComponent for ScaledView {
    type Target = (ScaledView, MainPassResolutionOverride);
}

impl ExtractComponent for ScaledView {
    type QueryData = &'static ScaledView;
    type QueryFilter = ();
    type Out = (ScaledView, MainPassResolutionOverride);

    fn extract_component(view: &ScaledView) -> Option<Self::Out> {
        let drawn = MainPassResolutionOverride(view.drawn.as_uvec2());
        Some((*view, drawn))
    }
}

pub(super) fn plugin(app: &mut App) {
    app.init_resource::<RenderScale>()
        .init_resource::<FullScaleFrame>()
        .add_plugins((
            ExtractComponentPlugin::<ScaledView>::default(),
            UniformComponentPlugin::<ScaledView>::default(),
        ))
        .add_systems(
            PostUpdate,
            scale_views.after(bevy::camera::CameraUpdateSystems),
        );
    let shader = app.world().resource::<PhongShaders>().get(UPSCALE);
    let Some(render_app) = app.get_sub_app_mut(RenderApp) else {
        return;
    };
    render_app
        .insert_resource(UpscaleShader(shader))
        .add_systems(RenderStartup, init_upscale_layout)
        .init_resource::<UpscalePipelines>()
        // After the views' targets are made (a skipping camera gets none), before Bevy's
        // upscaling pass reads the camera's output mode.
        .add_systems(Render, take_over_output.in_set(RenderSystems::Prepare))
        .add_systems(Core3d, upscale.after(Core3dSystems::PostProcess));
}

/// Keeps a [`ScaledView`] on each 3D camera while the scale is below 1, none otherwise.
fn scale_views(
    scale: Res<RenderScale>,
    mut full: ResMut<FullScaleFrame>,
    cameras: Query<(Entity, &Camera, Option<&ScaledView>), With<Camera3d>>,
    mut commands: Commands,
) {
    let scale = if full.0 { RenderScale(1.0) } else { *scale };
    if full.0 {
        full.0 = false;
    }
    for (entity, camera, current) in &cameras {
        let wanted = camera
            .physical_viewport_rect()
            .filter(|_| scale.is_scaled())
            .map(|rect| {
                let size = rect.size().max(UVec2::ONE);
                let drawn = scale.of(size);
                ScaledView {
                    origin: rect.min.as_vec2(),
                    size: size.as_vec2(),
                    ratio: drawn.as_vec2() / size.as_vec2(),
                    drawn: drawn.as_vec2(),
                }
            });
        match (wanted, current) {
            (Some(wanted), current) if current != Some(&wanted) => {
                commands.entity(entity).insert(wanted);
            }
            (None, Some(_)) => {
                commands.entity(entity).remove::<ScaledView>();
            }
            _ => {}
        }
    }
}

#[derive(Resource)]
struct UpscaleShader(Handle<Shader>);

#[derive(Resource)]
struct UpscaleLayout(BindGroupLayoutDescriptor);

fn init_upscale_layout(mut commands: Commands) {
    let layout = BindGroupLayoutDescriptor::new(
        "phong_lab_upscale_layout",
        &BindGroupLayoutEntries::sequential(
            ShaderStages::FRAGMENT,
            (
                texture_2d(TextureSampleType::Float { filterable: false }),
                uniform_buffer::<ScaledView>(true),
            ),
        ),
    );
    commands.insert_resource(UpscaleLayout(layout));
}

/// What a scaled view's spread writes in place of Bevy's upscaling pass, which it skips: the
/// same output, clear colour and blend as that pass (see `bevy_core_pipeline::upscaling`), so
/// the spread and the copy to the output are one full-size pass instead of two.
#[derive(Component)]
struct ScaledOutput {
    clear_color: Option<LinearRgba>,
    pipeline: CachedRenderPipelineId,
}

/// What selects an upscaling pipeline: the output's format, the blend, and whether the view's
/// bytes are sRGB-encoded (decoded before they are written, as Bevy's blit does).
#[derive(Clone, Copy, PartialEq)]
struct UpscaleKey {
    format: TextureFormat,
    blend: Option<BlendState>,
    srgb_source: bool,
}

/// The pipelines queued so far, one per key.
#[derive(Resource, Default)]
struct UpscalePipelines(Vec<(UpscaleKey, CachedRenderPipelineId)>);

/// Takes each scaled view's output over from Bevy's upscaling pass (its camera is set to skip
/// it this frame); a view back at scale 1 keeps Bevy's.
fn take_over_output(
    mut views: Query<(Entity, &ViewTarget, &mut ExtractedCamera), With<ScaledView>>,
    unscaled: Query<Entity, (With<ScaledOutput>, Without<ScaledView>)>,
    (layout, shader, fullscreen): (
        Option<Res<UpscaleLayout>>,
        Res<UpscaleShader>,
        Res<FullscreenShader>,
    ),
    clear_color: Res<ClearColor>,
    mut pipelines: ResMut<UpscalePipelines>,
    mut cache: ResMut<PipelineCache>,
    mut commands: Commands,
) {
    for entity in &unscaled {
        commands.entity(entity).remove::<ScaledOutput>();
    }
    let Some(layout) = layout else {
        return;
    };
    for (entity, target, mut camera) in &mut views {
        let (
            CameraOutputMode::Write {
                blend_state,
                clear_color: clear,
            },
            Some(format),
        ) = (camera.output_mode, target.out_texture_view_format())
        else {
            continue;
        };
        // Bevy's own choices: a later camera on the same target blends over the earlier ones.
        let blend = blend_state.or_else(|| {
            (camera.sorted_camera_index_for_target > 0).then_some(BlendState::ALPHA_BLENDING)
        });
        let key = UpscaleKey {
            format,
            blend,
            srgb_source: target.compositing_space == Some(CompositingSpace::Srgb),
        };
        let pipeline = upscale_pipeline(
            &mut pipelines,
            &mut cache,
            (&layout, &shader, &fullscreen),
            key,
        );
        // A frame whose pipeline is not compiled yet would show nothing: wait, as Bevy's does.
        cache.block_on_render_pipeline(pipeline);
        let clear_color = match clear {
            ClearColorConfig::Default => Some(clear_color.0.into()),
            ClearColorConfig::Custom(color) => Some(color.into()),
            ClearColorConfig::None => None,
        };
        camera.output_mode = CameraOutputMode::Skip;
        commands.entity(entity).insert(ScaledOutput {
            clear_color,
            pipeline,
        });
    }
}

/// The pipeline for `key`, queued the first time.
fn upscale_pipeline(
    pipelines: &mut UpscalePipelines,
    cache: &mut PipelineCache,
    (layout, shader, fullscreen): (&UpscaleLayout, &UpscaleShader, &FullscreenShader),
    key: UpscaleKey,
) -> CachedRenderPipelineId {
    if let Some((_, id)) = pipelines.0.iter().find(|(k, _)| *k == key) {
        return *id;
    }
    let shader_defs = if key.srgb_source {
        vec!["SRGB_TO_LINEAR".into()]
    } else {
        Vec::new()
    };
    let id = cache.queue_render_pipeline(RenderPipelineDescriptor {
        label: Some("phong_lab_upscale".into()),
        layout: vec![layout.0.clone()],
        vertex: fullscreen.to_vertex_state(),
        fragment: Some(FragmentState {
            shader: shader.0.clone(),
            shader_defs,
            targets: vec![Some(ColorTargetState {
                format: key.format,
                blend: key.blend,
                write_mask: ColorWrites::ALL,
            })],
            ..default()
        }),
        ..default()
    });
    pipelines.0.push((key, id));
    id
}

/// Spreads the view's smaller picture, in its viewport's corner of the main texture, over the
/// viewport of the output, nearest.
fn upscale(
    // `ScaledView` itself, not only its uniform's index: the index outlives the component on
    // a view that went back to scale 1.
    view: ViewQuery<(
        &ViewTarget,
        &ScaledView,
        &ScaledOutput,
        &DynamicUniformIndex<ScaledView>,
    )>,
    layout: Option<Res<UpscaleLayout>>,
    pipeline_cache: Res<PipelineCache>,
    uniforms: Res<ComponentUniforms<ScaledView>>,
    mut ctx: RenderContext,
) {
    let (Some(layout), Some(binding)) = (layout, uniforms.uniforms().binding()) else {
        return;
    };
    let (target, scaled, output, index) = view.into_inner();
    let Some(pipeline) = pipeline_cache.get_render_pipeline(output.pipeline) else {
        return;
    };
    let bind_group = ctx.render_device().create_bind_group(
        "phong_lab_upscale",
        &pipeline_cache.get_bind_group_layout(&layout.0),
        &BindGroupEntries::sequential((target.main_texture_view(), binding.clone())),
    );
    let Some(attachment) = target.out_texture_color_attachment(output.clear_color) else {
        return;
    };
    let mut pass = ctx
        .command_encoder()
        .begin_render_pass(&RenderPassDescriptor {
            label: Some("phong_lab_upscale"),
            color_attachments: &[Some(attachment)],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
    let (origin, size) = (scaled.origin, scaled.size);
    pass.set_viewport(origin.x, origin.y, size.x, size.y, 0.0, 1.0);
    pass.set_pipeline(pipeline);
    pass.set_bind_group(0, &bind_group, &[index.index()]);
    pass.draw(0..3, 0..1);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_steps_cycle_and_a_scaled_size_rounds_up() {
        let mut scale = RenderScale(1.0);
        let mut seen = Vec::new();
        for _ in 0..5 {
            scale = scale.next();
            seen.push(scale.0);
        }
        assert_eq!(seen, [0.75, 0.5, 0.375, 0.25, 1.0]);
        assert_eq!(
            RenderScale(0.5).of(UVec2::new(1280, 720)),
            UVec2::new(640, 360)
        );
        assert_eq!(RenderScale(0.5).of(UVec2::new(427, 1)), UVec2::new(214, 1));
        assert_eq!(RenderScale(0.25).of(UVec2::new(1, 1)), UVec2::ONE);
    }

    /// On a CPU adapter the scale keeps the pixels drawn per thread: a bigger window or fewer
    /// threads draw smaller, more threads larger; a GPU draws every pixel.
    #[test]
    fn the_automatic_scale_follows_the_window_and_the_threads() {
        use wgpu::DeviceType::{Cpu, DiscreteGpu, IntegratedGpu};
        let auto =
            |device, (w, h), threads| RenderScale::automatic(device, UVec2::new(w, h), threads).0;
        assert_eq!(auto(Cpu, (1280, 720), 2), 0.375);
        assert_eq!(auto(Cpu, (1920, 1080), 2), 0.25);
        assert_eq!(auto(Cpu, (640, 360), 2), 0.75);
        assert_eq!(auto(Cpu, (1280, 720), 1), 0.25);
        assert_eq!(auto(Cpu, (1280, 720), 4), 0.5);
        assert_eq!(auto(Cpu, (1280, 720), 64), auto(Cpu, (1280, 720), 8));
        assert_eq!(auto(Cpu, (3840, 2160), 2), 0.25, "none fits: the smallest");
        assert_eq!(auto(Cpu, (0, 0), 2), 1.0, "a minimized window");
        for device in [DiscreteGpu, IntegratedGpu] {
            assert_eq!(auto(device, (3840, 2160), 1), 1.0);
        }
    }
}
