//! The grader's GPU side, in a process of its own (`check --worker`, started by `check`): one
//! headless app for every file it is given, each case drawn once for all the views at once —
//! the course's formula, the student's file, the object's coverage, each term alone and each
//! known mistake — side by side in one image, then cut into the views. It prints one JSON line
//! a file as it finishes, so that the parent can stop it at the time limit.

use std::path::{Path, PathBuf};

use bevy::{camera::visibility::RenderLayers, prelude::*};
use image::RgbImage;
use serde_json::{Value, json};

use super::CliError;
use crate::{
    PhongLabPlugin,
    exercise::{
        Exercise,
        cases::{Case, SPOT_CONE_DEG, cases},
        grade::{CaseImages, closeness, diagnose, difference_image},
        mistakes::{Basis, MISTAKES, Mistake, formula_source},
        student_file::StudentFile,
    },
    headless::HeadlessApp,
    lighting::LightKind,
    material::{
        LightingSettings, PhongLight, PhongMaterial, ShadingMode,
        student::{StudentFormula, StudentStage, StudentView, install_student_formula},
    },
    scenes::{Scene, SceneAppExt, kit::ImageStore, kit::formula_camera},
    text::Texts,
};

/// Each view's size in pixels.
pub const VIEW: u32 = 128;
/// The most views one case draws: expected, yours, coverage, three terms and every mistake.
pub const MOST_VIEWS: usize = 6 + MISTAKES.len();

const SCENE: Scene = Scene::new("exercise-check");

/// What a view of the check shows.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Shows {
    Expected,
    Yours,
    Basis(Basis),
    Mistake(Mistake),
}

/// The views of `exercise`, left to right.
fn views(exercise: &Exercise) -> Vec<Shows> {
    let mut all = vec![
        Shows::Expected,
        Shows::Yours,
        Shows::Basis(Basis::Coverage),
        Shows::Basis(Basis::Ambient),
        Shows::Basis(Basis::Diffuse),
        Shows::Basis(Basis::Specular),
    ];
    all.extend(
        MISTAKES
            .iter()
            .filter(|m| m.applies_to(exercise))
            .map(|m| Shows::Mistake(*m)),
    );
    all
}

/// View `index` of the check: its camera and its sphere share its render layer.
#[derive(Component, Clone, Copy)]
struct CheckView(usize);

/// The slot of view `index` of exercise `number` (the student's own is `number × 100 + 1`).
fn slot(number: u32, index: usize) -> StudentFormula {
    StudentFormula(number * 100 + index as u32)
}

fn spawn_views(
    mut commands: Commands,
    mut materials: ResMut<Assets<PhongMaterial>>,
    mut meshes: ResMut<Assets<Mesh>>,
) {
    let sphere = meshes.add(Sphere::new(1.0).mesh().uv(16, 8));
    for index in 0..MOST_VIEWS {
        let layer = RenderLayers::layer(index + 1);
        commands.spawn((
            CheckView(index),
            formula_camera(),
            Camera {
                order: index as isize,
                viewport: Some(bevy::camera::Viewport {
                    physical_position: UVec2::new(index as u32 * VIEW, 0),
                    physical_size: UVec2::splat(VIEW),
                    ..default()
                }),
                ..default()
            },
            Projection::Perspective(PerspectiveProjection::default()),
            Transform::from_xyz(0.0, 0.0, 3.0).looking_at(Vec3::ZERO, Vec3::Y),
            layer.clone(),
            DespawnOnExit(SCENE),
        ));
        commands.spawn((
            CheckView(index),
            Mesh3d(sphere.clone()),
            MeshMaterial3d(materials.add(PhongMaterial::default())),
            Transform::IDENTITY,
            layer,
            DespawnOnExit(SCENE),
        ));
    }
    commands.spawn((
        PhongLight::default(),
        Transform::default(),
        DespawnOnExit(SCENE),
    ));
}

/// One headless app for a run of files.
pub struct CheckBench {
    app: HeadlessApp,
    installed: Vec<u32>,
    meshes: Vec<((UVec2, bool), Handle<Mesh>)>,
}

impl CheckBench {
    /// The app, with `extend`'s plugins (an outside crate's).
    pub fn new(extend: &dyn Fn(&mut App)) -> Self {
        let app = HeadlessApp::new(VIEW * MOST_VIEWS as u32, VIEW, |app| {
            app.add_plugins(PhongLabPlugin);
            extend(app);
            app.add_scene(SCENE, "Exercise check")
                .add_systems(OnEnter(SCENE), spawn_views)
                .insert_state(SCENE);
        });
        let mut app = app;
        // The views are spawned as the check scene is entered, in the first frame.
        app.step_frames(2);
        Self {
            app,
            installed: Vec::new(),
            meshes: Vec::new(),
        }
    }

    /// Checks `file` for `exercise`: the result as the JSON line, the PNGs in `out`.
    pub fn check(
        &mut self,
        exercise: &Exercise,
        file: &StudentFile,
        stage: StudentStage,
        out: Option<&Path>,
        texts: &Texts,
        window_view: Option<&Case>,
    ) -> Result<Value, CliError> {
        let views = views(exercise);
        self.install(exercise, &views, file, stage);
        // The window's view first, graded apart from the cases.
        let view = match window_view {
            Some(case) => {
                let images = self.draw(exercise, case, &views)?;
                let close = closeness(&images.yours, &images.expected, &images.coverage);
                json!({"within": close.within, "worst": close.worst, "pass": close.passes()})
            }
            None => Value::Null,
        };
        let mut results = Vec::new();
        let mut all = Vec::new();
        for (number, case) in cases(exercise).iter().enumerate() {
            let images = self.draw(exercise, case, &views)?;
            let close = closeness(&images.yours, &images.expected, &images.coverage);
            if let Some(out) = out {
                save_case(out, &file.path, number + 1, &images)?;
            }
            results.push(json!({
                "case": case.name,
                "within": close.within,
                "worst": close.worst,
                "pass": close.passes(),
            }));
            all.push(images);
        }
        let passed = results.iter().filter(|r| r["pass"] == true).count();
        let pass = passed == results.len();
        let diagnosis = match (pass, stage != exercise.stage) {
            (true, _) => None,
            (false, true) => Some(crate::exercise::grade::Diagnosis::Mistake(
                Mistake::PerPixel,
            )),
            (false, false) => Some(diagnose(&all)),
        };
        Ok(json!({
            "file": file.path.display().to_string(),
            "exercise": exercise.number,
            "pass": pass,
            "passed_cases": passed,
            "cases": results,
            "view": view,
            "diagnosis": diagnosis.map(|d| json!({"id": d.id(), "message": d.message(texts)})),
        }))
    }

    /// Puts every view's formula in place: the exercise's variants once per process, the
    /// student's file each time.
    fn install(
        &mut self,
        exercise: &Exercise,
        views: &[Shows],
        file: &StudentFile,
        stage: StudentStage,
    ) {
        let world = self.app.world_mut();
        let mut shaders = world.resource_mut::<Assets<Shader>>();
        let first_time = !self.installed.contains(&exercise.number);
        for (index, shows) in views.iter().enumerate() {
            let path = format!("phong_lab/check/{}-{index}.wgsl", exercise.number);
            match *shows {
                Shows::Expected => {}
                Shows::Yours => {
                    let name = file.path.display().to_string();
                    install_student_formula(
                        &mut shaders,
                        slot(exercise.number, index),
                        &file.source,
                        &name,
                        stage,
                        StudentView::Yours,
                    );
                }
                Shows::Basis(basis) if first_time => {
                    let source = formula_source(exercise, None, Some(basis));
                    install_student_formula(
                        &mut shaders,
                        slot(exercise.number, index),
                        &source,
                        &path,
                        exercise.stage,
                        StudentView::Yours,
                    );
                }
                Shows::Mistake(mistake) if first_time => {
                    let source = formula_source(exercise, Some(mistake), None);
                    let stage = if mistake == Mistake::PerPixel {
                        StudentStage::Fragment
                    } else {
                        exercise.stage
                    };
                    install_student_formula(
                        &mut shaders,
                        slot(exercise.number, index),
                        &source,
                        &path,
                        stage,
                        StudentView::Yours,
                    );
                }
                _ => {}
            }
        }
        self.installed.push(exercise.number);
        let shading = match exercise.stage {
            StudentStage::Vertex => ShadingMode::Gouraud,
            StudentStage::Fragment => ShadingMode::Phong,
        };
        let mut settings = world.resource_mut::<LightingSettings>();
        settings.shading = shading;
        settings.options = exercise.terms;
    }

    /// The case's mesh: its sphere, or the floor (a 3 × 3 square in y = 0, 16 × 16 quads, so
    /// that Gouraud shading has vertices to light), each made once.
    fn mesh(&mut self, case: &Case) -> Handle<Mesh> {
        let key = (case.sphere, case.floor);
        if let Some((_, mesh)) = self.meshes.iter().find(|(k, _)| *k == key) {
            return mesh.clone();
        }
        let mesh = if case.floor {
            Plane3d::new(Vec3::Y, Vec2::splat(1.5))
                .mesh()
                .subdivisions(15)
                .build()
        } else {
            Sphere::new(1.0).mesh().uv(case.sphere.x, case.sphere.y)
        };
        let handle = self
            .app
            .world_mut()
            .resource_mut::<Assets<Mesh>>()
            .add(mesh);
        self.meshes.push((key, handle.clone()));
        handle
    }

    /// Sets every view to `case` and draws it; the views cut out of the one image.
    fn draw(
        &mut self,
        exercise: &Exercise,
        case: &Case,
        views: &[Shows],
    ) -> Result<CaseImages, CliError> {
        let number = exercise.number;
        let formula = |index: usize| match views.get(index) {
            Some(Shows::Expected) | None => None,
            Some(_) => Some(slot(number, index)),
        };
        self.set_case(exercise, case, views.len(), &formula);
        let rgb = self.capture()?;
        let cut = |image: &RgbImage, index: usize| {
            image::imageops::crop_imm(image, index as u32 * VIEW, 0, VIEW, VIEW).to_image()
        };
        let at = |shows: Shows| {
            let index = views.iter().position(|v| *v == shows).unwrap_or(0);
            cut(&rgb, index)
        };
        let mut yours = at(Shows::Yours);
        if exercise.textured {
            // Drawn again in the expected image's place: a nearest texel at a boundary can
            // flip with the view's place on the target, so the two are compared in one place.
            let swapped = |index: usize| match index {
                0 => Some(slot(number, 1)),
                1 => None,
                _ => formula(index),
            };
            self.set_case(exercise, case, views.len(), &swapped);
            yours = cut(&self.capture()?, 0);
        }
        Ok(CaseImages {
            expected: at(Shows::Expected),
            yours,
            coverage: at(Shows::Basis(Basis::Coverage)),
            mistakes: views
                .iter()
                .enumerate()
                .filter_map(|(i, v)| match v {
                    Shows::Mistake(m) => Some((*m, cut(&rgb, i))),
                    _ => None,
                })
                .collect(),
            terms: [Basis::Ambient, Basis::Diffuse, Basis::Specular].map(|b| at(Shows::Basis(b))),
        })
    }

    /// Puts `case` in every view: the camera, the sphere, the material (view `i` drawn with
    /// `formula(i)`; views past `count` hidden) and the light.
    fn set_case(
        &mut self,
        exercise: &Exercise,
        case: &Case,
        count: usize,
        formula: &dyn Fn(usize) -> Option<StudentFormula>,
    ) {
        let mesh = self.mesh(case);
        let world = self.app.world_mut();
        let texture = exercise.textured.then(|| {
            world.resource_scope(|world, mut store: Mut<ImageStore>| {
                let mut images = world.resource_mut::<Assets<Image>>();
                store.image("checker", case.filter, &mut images)
            })
        });
        let camera = Transform::from_translation(case.camera).looking_at(Vec3::ZERO, Vec3::Y);
        let mut spheres = Vec::new();
        let mut entities = world.query::<(
            &CheckView,
            &mut Transform,
            Option<&mut Mesh3d>,
            Option<&MeshMaterial3d<PhongMaterial>>,
        )>();
        for (view, mut transform, mesh3d, material) in entities.iter_mut(world) {
            match (mesh3d, material) {
                (Some(mut mesh3d), Some(material)) => {
                    mesh3d.0 = mesh.clone();
                    transform.scale = Vec3::splat(if view.0 < count { 1.0 } else { 0.0 });
                    spheres.push((material.0.clone(), view.0));
                }
                _ => *transform = camera,
            }
        }
        let mut materials = world.resource_mut::<Assets<PhongMaterial>>();
        for (handle, index) in spheres {
            let mut material = PhongMaterial::from(case.surface);
            material.texture = texture.clone();
            material.student = formula(index);
            let _ = materials.insert(&handle, material);
        }
        self.set_light(exercise, case);
    }

    /// Draws until every view's pipeline is ready, and reads the image back.
    fn capture(&mut self) -> Result<RgbImage, CliError> {
        let failed = |e: crate::headless::HeadlessError| CliError::failed(format!("error: {e}"));
        self.app.step();
        self.app.run_until_ready().map_err(failed)?;
        let image = self.app.capture().map_err(failed)?;
        Ok(image::DynamicImage::ImageRgba8(image).into_rgb8())
    }

    fn set_light(&mut self, exercise: &Exercise, case: &Case) {
        let world = self.app.world_mut();
        let mut lights = world.query::<(&mut PhongLight, &mut Transform)>();
        for (mut light, mut transform) in lights.iter_mut(world) {
            *transform = Transform::from_translation(case.light_position);
            light.color = case.light_color;
            light.intensity = case.intensity;
            light.attenuation = exercise.attenuation;
            light.kind = if exercise.spot {
                LightKind::Spot {
                    direction: -case.light_position,
                    inner_deg: SPOT_CONE_DEG.0,
                    outer_deg: SPOT_CONE_DEG.1,
                }
            } else {
                LightKind::Point
            };
        }
    }
}

/// Case `number`'s yours / expected / difference PNGs under `out/<file's stem>/`.
fn save_case(out: &Path, file: &Path, number: usize, images: &CaseImages) -> Result<(), CliError> {
    let stem = file
        .file_stem()
        .map_or_else(|| "file".into(), |s| s.to_string_lossy().to_string());
    let folder: PathBuf = out.join(stem);
    let write_error = |e: &dyn std::fmt::Display| {
        CliError::failed(format!(
            "error: could not write in {}: {e}",
            folder.display()
        ))
    };
    std::fs::create_dir_all(&folder).map_err(|e| write_error(&e))?;
    let difference = difference_image(&images.yours, &images.expected);
    for (name, image) in [
        ("yours", &images.yours),
        ("expected", &images.expected),
        ("difference", &difference),
    ] {
        image
            .save(folder.join(format!("case-{number}-{name}.png")))
            .map_err(|e| write_error(&e))?;
    }
    Ok(())
}
