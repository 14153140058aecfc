//! Whether a frame drew the whole scene: every visible mesh has a compiled pipeline.

use bevy::{
    camera::visibility::ViewVisibility,
    pbr::SpecializedMaterialPipelineCache,
    platform::collections::HashSet,
    prelude::*,
    render::{
        render_resource::{CachedPipelineState, PipelineCache},
        sync_world::MainEntity,
    },
};

use crate::material::pipeline_errors;

/// What the last frame drew.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RenderStatus {
    /// Every visible mesh was drawn with a compiled pipeline.
    Ready,
    /// Something is still loading or compiling (what, in words).
    Waiting(String),
    /// A shader or pipeline failed; it will not recover by waiting.
    Failed(String),
}

pub(super) fn render_status(app: &mut App) -> RenderStatus {
    let visible: Vec<Entity> = app
        .world_mut()
        .query_filtered::<(Entity, &ViewVisibility), With<Mesh3d>>()
        .iter(app.world())
        .filter(|(_, visibility)| visibility.get())
        .map(|(entity, _)| entity)
        .collect();
    match super::gpu_render_world(app) {
        Some(render_world) => status_in_render_world(render_world, &visible),
        None => RenderStatus::Failed("this app renders nothing (no GPU backend)".into()),
    }
}

/// Checks the render world's pipelines for the given visible main-world meshes.
pub fn status_in_render_world(render_world: &World, visible: &[Entity]) -> RenderStatus {
    let pipeline_cache = render_world.resource::<PipelineCache>();
    let errors = pipeline_errors(pipeline_cache);
    if !errors.is_empty() {
        return RenderStatus::Failed(errors.join("; "));
    }
    // Bevy's own pipelines (the blit into the target, for one) load their shaders
    // asynchronously too: until they are compiled the frame does not reach the target.
    let waiting = pipeline_cache.waiting_pipelines().count();
    if waiting > 0 {
        return RenderStatus::Waiting(format!("{waiting} pipelines still compiling"));
    }
    if visible.is_empty() {
        return RenderStatus::Waiting("no visible mesh yet".into());
    }
    let Some(specialized) = render_world.get_resource::<SpecializedMaterialPipelineCache>() else {
        return RenderStatus::Waiting("no material pipelines yet".into());
    };
    let mut drawn = HashSet::new();
    for view in specialized.values() {
        for (entity, pipeline) in view.iter() {
            if matches!(
                pipeline_cache.get_render_pipeline_state(*pipeline),
                CachedPipelineState::Ok(_)
            ) {
                drawn.insert(*entity);
            }
        }
    }
    let missing = visible
        .iter()
        .filter(|entity| !drawn.contains(&MainEntity::from(**entity)))
        .count();
    if missing > 0 {
        return RenderStatus::Waiting(format!(
            "{missing} of {} visible meshes have no compiled pipeline",
            visible.len()
        ));
    }
    RenderStatus::Ready
}
