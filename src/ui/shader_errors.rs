//! A shader or pipeline that fails to compile is shown in the window, not just in the log:
//! the objects that use it are not drawn, and the person should know why.

use std::sync::{Arc, Mutex};

use bevy::{
    prelude::*,
    render::{
        Render, RenderApp, RenderSystems,
        render_resource::{CachedPipelineState, PipelineCache},
    },
};

/// The render world's failed pipelines, as messages, shared with the main world.
#[derive(Resource, Clone, Default)]
pub struct PipelineErrors(Arc<Mutex<Vec<String>>>);

impl PipelineErrors {
    pub fn current(&self) -> Vec<String> {
        self.0
            .lock()
            .map(|errors| errors.clone())
            .unwrap_or_default()
    }
}

pub(super) fn plugin(app: &mut App) {
    let errors = PipelineErrors::default();
    app.insert_resource(errors.clone());
    if let Some(render_app) = app.get_sub_app_mut(RenderApp) {
        render_app
            .insert_resource(errors)
            .add_systems(Render, collect_errors.in_set(RenderSystems::Cleanup));
    }
}

fn collect_errors(cache: Res<PipelineCache>, errors: Res<PipelineErrors>) {
    let mut current: Vec<String> = cache
        .pipelines()
        .filter_map(|pipeline| match &pipeline.state {
            CachedPipelineState::Err(error) => Some(error.to_string()),
            _ => None,
        })
        .collect();
    current.sort();
    current.dedup();
    if let Ok(mut shared) = errors.0.lock()
        && *shared != current
    {
        *shared = current;
    }
}
