//! A render scale for the 3D views (labs on a software renderer, where every pixel costs): each
//! 3D camera's main pass draws its viewport at [`RenderScale`] of its size (Bevy's
//! `MainPassResolutionOverride`, in the viewport's corner), and a pass after it copies that
//! smaller picture out and spreads it back over the viewport, nearest: every pixel on screen is one of the smaller picture's, byte for
//! byte, and each of those is the formula's value at its own centre. The interface (egui) has
//! a 2D camera of its own and stays at full resolution.

use bevy::{
    camera::MainPassResolutionOverride,
    core_pipeline::{Core3dSystems, FullscreenShader, schedule::Core3d},
    prelude::*,
    render::{
        Render, RenderApp, RenderStartup, RenderSystems,
        extract_component::{
            ComponentUniforms, DynamicUniformIndex, ExtractComponent, ExtractComponentPlugin,
            UniformComponentPlugin,
        },
        render_resource::{
            binding_types::{texture_2d, uniform_buffer},
            *,
        },
        renderer::{RenderContext, RenderDevice, ViewQuery},
        sync_component::SyncComponent,
        texture::{CachedTexture, TextureCache},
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
        .add_systems(
            Render,
            prepare_scaled_pictures.in_set(RenderSystems::PrepareResources),
        )
        .add_systems(Core3d, upscale.in_set(Core3dSystems::PostProcess));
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

/// The upscaling pipeline for a target format, queued the first time a view of it needs one.
#[derive(Default)]
struct UpscalePipelines(Vec<(TextureFormat, CachedRenderPipelineId)>);

/// A scaled view's smaller picture, copied out of the target so that the spread can write the
/// target in place, within the viewport only (views that share the target keep theirs).
#[derive(Component)]
struct ScaledPicture(CachedTexture);

/// A texture the size of each scaled view's smaller picture, from Bevy's cache (reused frame to
/// frame, so memory stays flat); none on a view back at scale 1.
fn prepare_scaled_pictures(
    views: Query<(Entity, &ViewTarget, &ScaledView)>,
    unscaled: Query<Entity, (With<ScaledPicture>, Without<ScaledView>)>,
    mut cache: ResMut<TextureCache>,
    device: Res<RenderDevice>,
    mut commands: Commands,
) {
    for (entity, target, scaled) in &views {
        let drawn = scaled.drawn.as_uvec2();
        let texture = cache.get(
            &device,
            TextureDescriptor {
                label: Some("phong_lab_scaled_picture"),
                size: Extent3d {
                    width: drawn.x,
                    height: drawn.y,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: TextureDimension::D2,
                format: target.main_texture_format(),
                usage: TextureUsages::COPY_DST | TextureUsages::TEXTURE_BINDING,
                view_formats: &[],
            },
        );
        commands.entity(entity).insert(ScaledPicture(texture));
    }
    for entity in &unscaled {
        commands.entity(entity).remove::<ScaledPicture>();
    }
}

/// The pipeline for `format`, queued the first time.
fn upscale_pipeline(
    pipelines: &mut UpscalePipelines,
    cache: &PipelineCache,
    (layout, shader, fullscreen): (&UpscaleLayout, &UpscaleShader, &FullscreenShader),
    format: TextureFormat,
) -> CachedRenderPipelineId {
    if let Some((_, id)) = pipelines.0.iter().find(|(f, _)| *f == format) {
        return *id;
    }
    let id = cache.queue_render_pipeline(RenderPipelineDescriptor {
        label: Some("phong_lab_upscale".into()),
        layout: vec![layout.0.clone()],
        vertex: fullscreen.to_vertex_state(),
        fragment: Some(FragmentState {
            shader: shader.0.clone(),
            targets: vec![Some(ColorTargetState {
                format,
                blend: None,
                write_mask: ColorWrites::ALL,
            })],
            ..default()
        }),
        ..default()
    });
    pipelines.0.push((format, id));
    id
}

/// Spreads the view's smaller picture over its viewport: the picture is copied out of the
/// viewport's corner, then drawn back over the viewport, nearest.
#[allow(clippy::too_many_arguments)]
fn upscale(
    // `ScaledView` itself, not only its uniform's index: the index outlives the component on
    // a view that went back to scale 1.
    view: ViewQuery<(
        &ViewTarget,
        &ScaledView,
        &ScaledPicture,
        &DynamicUniformIndex<ScaledView>,
    )>,
    layout: Option<Res<UpscaleLayout>>,
    (shader, fullscreen): (Res<UpscaleShader>, Res<FullscreenShader>),
    pipeline_cache: Res<PipelineCache>,
    uniforms: Res<ComponentUniforms<ScaledView>>,
    mut pipelines: Local<UpscalePipelines>,
    mut ctx: RenderContext,
) {
    let (Some(layout), Some(binding)) = (layout, uniforms.uniforms().binding()) else {
        return;
    };
    let (target, scaled, picture, index) = view.into_inner();
    let shaders = (&*layout, &*shader, &*fullscreen);
    let id = upscale_pipeline(
        &mut pipelines,
        &pipeline_cache,
        shaders,
        target.main_texture_format(),
    );
    let Some(pipeline) = pipeline_cache.get_render_pipeline(id) else {
        return;
    };
    let (origin, size, drawn) = (
        scaled.origin.as_uvec2(),
        scaled.size.as_uvec2(),
        scaled.drawn.as_uvec2(),
    );
    ctx.command_encoder().copy_texture_to_texture(
        TexelCopyTextureInfo {
            texture: target.main_texture(),
            mip_level: 0,
            origin: Origin3d {
                x: origin.x,
                y: origin.y,
                z: 0,
            },
            aspect: TextureAspect::All,
        },
        TexelCopyTextureInfo {
            texture: &picture.0.texture,
            mip_level: 0,
            origin: Origin3d::ZERO,
            aspect: TextureAspect::All,
        },
        Extent3d {
            width: drawn.x,
            height: drawn.y,
            depth_or_array_layers: 1,
        },
    );
    let bind_group = ctx.render_device().create_bind_group(
        "phong_lab_upscale",
        &pipeline_cache.get_bind_group_layout(&layout.0),
        &BindGroupEntries::sequential((&picture.0.default_view, binding.clone())),
    );
    let mut pass = ctx
        .command_encoder()
        .begin_render_pass(&RenderPassDescriptor {
            label: Some("phong_lab_upscale"),
            color_attachments: &[Some(RenderPassColorAttachment {
                view: target.main_texture_view(),
                depth_slice: None,
                resolve_target: None,
                ops: Operations {
                    load: LoadOp::Load,
                    store: StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
    pass.set_viewport(
        origin.x as f32,
        origin.y as f32,
        size.x as f32,
        size.y as f32,
        0.0,
        1.0,
    );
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
