//! The render world's pipeline cache, read for people: what failed, leaving out what is only
//! still loading. The shader guard and the headless harness both read it.

use bevy::{
    render::render_resource::{CachedPipelineState, PipelineCache},
    shader::ShaderCacheError,
};

/// A shader still loading fails its pipeline for now; Bevy retries it.
pub(crate) fn is_transient(error: &ShaderCacheError) -> bool {
    matches!(
        error,
        ShaderCacheError::ShaderNotLoaded(_) | ShaderCacheError::ShaderImportNotYetAvailable
    )
}

/// The failed pipelines' errors, each once (one broken shader fails every pipeline built from
/// it), leaving out shaders still loading.
pub(crate) fn pipeline_errors(pipeline_cache: &PipelineCache) -> Vec<String> {
    let mut errors: Vec<String> = pipeline_cache
        .pipelines()
        .filter_map(|pipeline| match &pipeline.state {
            CachedPipelineState::Err(error) if !is_transient(error) => Some(error.to_string()),
            _ => None,
        })
        .collect();
    errors.sort();
    errors.dedup();
    errors
}
