//! Shader edits while the app runs (hot reload from the source tree): a WGSL change that fails
//! to compile is reported, and the last shader that compiled goes back in use, so the objects
//! stay on screen. Saving a fixed file takes it up again.

use std::{
    path::{Path, PathBuf},
    sync::{Arc, Mutex},
};

use bevy::{
    platform::collections::{HashMap, HashSet},
    prelude::*,
    render::{Render, RenderApp, RenderSystems, render_resource::PipelineCache},
};

use super::{PhongShaders, pipeline_errors};

/// What the render world's pipeline cache holds, shared with the main world each frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PipelineReport {
    /// The failed pipelines' errors, each once.
    pub errors: Vec<String>,
    /// Pipelines still compiling (or waiting for a shader).
    pub waiting: usize,
}

/// The render world's [`PipelineReport`], shared with the main world.
#[derive(Resource, Clone, Default)]
pub struct SharedPipelineReport(Arc<Mutex<PipelineReport>>);

impl SharedPipelineReport {
    /// The latest report.
    pub fn get(&self) -> PipelineReport {
        self.0.lock().map(|r| r.clone()).unwrap_or_default()
    }

    /// Replaces the report (the render world does, each frame).
    pub(crate) fn set(&self, report: PipelineReport) {
        if let Ok(mut current) = self.0.lock() {
            *current = report;
        }
    }
}

/// The project's shaders' state for people: empty when all is well.
#[derive(Resource, Clone, Debug, Default, PartialEq)]
pub struct ShaderStatus {
    /// Edits that did not compile, with the error: the last good version is in use.
    pub rejected: Vec<String>,
    /// Errors with no good version to fall back on (the objects are not drawn).
    pub failing: Vec<String>,
    /// Shader files deleted while hot reload watches them: the version loaded before stays.
    pub deleted: Vec<String>,
}

impl ShaderStatus {
    /// Whether nothing is wrong.
    pub fn is_ok(&self) -> bool {
        self.rejected.is_empty() && self.failing.is_empty() && self.deleted.is_empty()
    }
}

/// The project's shader files, below the folder hot reload watches.
pub const SHADER_FILES: [&str; 3] = [
    "shaders/phong_lighting.wgsl",
    "shaders/phong.wgsl",
    "shaders/light_marker.wgsl",
];

/// The shader files missing below `root` (the folder hot reload watches).
pub fn missing_shader_files(root: &Path) -> Vec<String> {
    SHADER_FILES
        .iter()
        .filter(|file| !root.join(file).is_file())
        .map(|file| file.to_string())
        .collect()
}

/// The folder Bevy's embedded watcher watches: the project root when run by `cargo run`.
fn watched_root() -> Option<PathBuf> {
    std::env::var_os("CARGO_MANIFEST_DIR")
        .map(PathBuf::from)
        .or_else(|| {
            std::env::current_exe()
                .ok()?
                .parent()
                .map(Path::to_path_buf)
        })
}

/// While hot reload watches the shader files, one that disappears is reported (the shader in
/// use stays as it was last loaded), once a second.
fn watch_for_deleted_shaders(
    time: Res<Time<Real>>,
    server: Res<AssetServer>,
    mut last_check: Local<Option<std::time::Duration>>,
    mut status: ResMut<ShaderStatus>,
) {
    if !server.watching_for_changes() {
        return;
    }
    let now = time.elapsed();
    if last_check.is_some_and(|last| now - last < std::time::Duration::from_secs(1)) {
        return;
    }
    *last_check = Some(now);
    let Some(root) = watched_root() else {
        return;
    };
    let deleted = missing_shader_files(&root);
    // Only a project with the shaders there to begin with (not a binary run elsewhere).
    if deleted.len() == SHADER_FILES.len() {
        return;
    }
    if deleted != status.deleted {
        for file in deleted.iter().filter(|file| !status.deleted.contains(file)) {
            warn!("{file} was deleted; the version loaded before stays in use");
        }
        status.deleted = deleted;
    }
}

/// An edit is judged broken when its pipelines still fail this many frames after it...
const EDIT_ERROR_FRAMES: u32 = 4;
/// ...and good after this many frames without an error.
const EDIT_CLEAN_FRAMES: u32 = 10;

#[derive(Resource, Default)]
struct Guard {
    /// The last version of each shader that compiled.
    good: HashMap<AssetId<Shader>, Shader>,
    /// Shaders edited and not yet judged, with the frames since the edit.
    pending: HashMap<AssetId<Shader>, u32>,
    /// Our own restores, whose change events are not edits.
    restoring: HashSet<AssetId<Shader>>,
}

pub(super) fn plugin(app: &mut App) {
    let report = SharedPipelineReport::default();
    app.insert_resource(report.clone())
        .init_resource::<ShaderStatus>()
        .init_resource::<Guard>()
        .add_systems(Last, (guard_shaders, watch_for_deleted_shaders));
    if let Some(render_app) = app.get_sub_app_mut(RenderApp) {
        render_app
            .insert_resource(report)
            .add_systems(Render, report_pipelines.in_set(RenderSystems::Cleanup));
    }
}

fn report_pipelines(cache: Res<PipelineCache>, shared: Res<SharedPipelineReport>) {
    let report = PipelineReport {
        errors: pipeline_errors(&cache),
        waiting: cache.waiting_pipelines().count(),
    };
    shared.set(report);
}

fn guard_shaders(
    mut events: MessageReader<AssetEvent<Shader>>,
    ours: Res<PhongShaders>,
    report: Res<SharedPipelineReport>,
    mut shaders: ResMut<Assets<Shader>>,
    mut guard: ResMut<Guard>,
    mut status: ResMut<ShaderStatus>,
) {
    let ids = ours.ids();
    for event in events.read() {
        if let AssetEvent::Modified { id } = event
            && ids.contains(id)
            && !guard.restoring.remove(id)
        {
            guard.pending.insert(*id, 0);
        }
    }
    let report = report.get();
    if guard.pending.is_empty() {
        // The versions in use while nothing fails are good.
        if report.errors.is_empty() {
            for id in ids {
                if !guard.good.contains_key(&id)
                    && let Some(shader) = shaders.get(id)
                {
                    guard.good.insert(id, shader.clone());
                }
            }
        }
    } else {
        for frames in guard.pending.values_mut() {
            *frames += 1;
        }
        // The render world reports a frame or two late, and a failed pipeline stays failed
        // until its shader changes: errors a few frames after the edit are the edit's, and
        // a clean run of frames means it compiled.
        let youngest = guard.pending.values().copied().min().unwrap_or(0);
        let broken = !report.errors.is_empty() && youngest >= EDIT_ERROR_FRAMES;
        let compiled = report.errors.is_empty() && youngest >= EDIT_CLEAN_FRAMES;
        if broken {
            let edited: Vec<AssetId<Shader>> = guard.pending.drain().map(|(id, _)| id).collect();
            for id in edited {
                if let Some(good) = guard.good.get(&id).cloned() {
                    warn!(
                        "{} does not compile; keeping its last good version: {:?}",
                        good.path, report.errors
                    );
                    guard.restoring.insert(id);
                    let _ = shaders.insert(id, good);
                }
            }
            status.rejected = report.errors.clone();
        } else if compiled {
            let edited: Vec<AssetId<Shader>> = guard.pending.drain().map(|(id, _)| id).collect();
            for id in edited {
                if let Some(shader) = shaders.get(id) {
                    guard.good.insert(id, shader.clone());
                }
            }
            status.rejected.clear();
        }
    }
    // Anything failing with nothing to fall back on (a broken shader at start-up).
    let failing = if guard.pending.is_empty() && status.rejected.is_empty() {
        report.errors.clone()
    } else {
        Vec::new()
    };
    // Written only when it changes, so a change of status is a change people see.
    if status.failing != failing {
        status.failing = failing;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_deleted_shader_file_is_named() {
        let root = std::env::temp_dir().join(format!("phong-lab-shaders-{}", std::process::id()));
        std::fs::create_dir_all(root.join("shaders")).unwrap();
        for file in SHADER_FILES {
            std::fs::write(root.join(file), "// wgsl").unwrap();
        }
        assert!(missing_shader_files(&root).is_empty());
        std::fs::remove_file(root.join("shaders/phong.wgsl")).unwrap();
        assert_eq!(missing_shader_files(&root), ["shaders/phong.wgsl"]);
        let _ = std::fs::remove_dir_all(&root);
        assert_eq!(missing_shader_files(&root).len(), SHADER_FILES.len());
    }
}
