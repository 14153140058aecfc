//! The grader's engine: for one file, the probes of the student's function (run on the GPU,
//! held to the CPU formula, turned into properties and a diagnosis) and the cases, each drawn
//! once for all its views side by side — the course's formula, the student's file, the
//! object's coverage and each term alone — then cut into the views and compared. The views
//! but the student's are the same for every file of an exercise: kept from its first file,
//! the files after it draw their own view alone.
//!
//! It draws through a [`GraderApp`], a headless app with [`grader_scene`] in it (the command
//! line's `check` worker builds one; `headless::HeadlessApp` implements the trait).

use bevy::{
    camera::visibility::RenderLayers,
    prelude::*,
    render::renderer::{RenderDevice, RenderQueue},
};
use image::RgbImage;

use super::{
    Exercise,
    basis::{Basis, basis_source},
    cases::{Case, SPOT_CONE_DEG, cases, grading_texture},
    diagnosis::{Diagnosis, diagnose, term_status},
    gpu_probe::run_probes,
    grade::{CaseImages, closeness, difference_image, fit_terms},
    interpret::{Interpreter, takes_derivatives},
    probe::{Answers, ProbeTable, Property, probe_table, properties},
    repair::{Hint, Probes, Repair, find_repairs},
    report::{CaseResult, FileResult},
    student_file::{StudentFile, probe_module, probe_source},
};
use crate::{
    lighting::LightKind,
    material::{
        LightingSettings, PhongLight, PhongMaterial, ShadingMode,
        student::{StudentFormula, StudentStage, StudentView, install_student_formula},
    },
    scenes::{Scene, SceneAppExt, kit::formula_camera},
    text::Texts,
    text_id,
    texture::TextureFilter,
};

/// Each view's size in pixels.
pub const VIEW: u32 = 128;

/// What a view of the check shows, left to right.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Shows {
    Expected,
    Yours,
    Basis(Basis),
}

/// The student's view's place in [`VIEWS`].
const YOURS: usize = 1;

/// The views of every case.
const VIEWS: [Shows; 6] = [
    Shows::Expected,
    Shows::Yours,
    Shows::Basis(Basis::Coverage),
    Shows::Basis(Basis::Ambient),
    Shows::Basis(Basis::Diffuse),
    Shows::Basis(Basis::Specular),
];

/// The width of the image the grader's app draws: every view side by side.
pub const WIDTH: u32 = VIEW * VIEWS.len() as u32;

const SCENE: Scene = Scene::new("exercise-check");

/// The camera of view `index` (each draws its own render layer into its part of the image).
#[derive(Component, Clone, Copy)]
struct GraderCamera(usize);

/// The object of view `index` (the sphere or the floor).
#[derive(Component, Clone, Copy)]
struct GraderObject(usize);

/// The app the grader draws with.
pub trait GraderApp {
    /// Its main world.
    fn world_mut(&mut self) -> &mut World;
    /// Its GPU, for the probes.
    fn gpu(&self) -> Option<(RenderDevice, RenderQueue)>;
    /// Draws a frame once every pipeline is ready and reads it back: [`WIDTH`] × [`VIEW`].
    fn draw(&mut self) -> Result<RgbImage, String>;
    /// Draws a frame as [`GraderApp::draw`] does, where every mesh, texture, shader and camera
    /// of it was drawn before and only values changed (the cameras' places, the materials', the
    /// light's): an app may then read back the first frame when it is complete.
    fn redraw(&mut self) -> Result<RgbImage, String> {
        self.draw()
    }
}

/// Adds the grader's scene (its views and light) to a headless app of [`WIDTH`] × [`VIEW`].
pub fn grader_scene(app: &mut App) {
    app.add_scene(SCENE, "Exercise check")
        .add_systems(OnEnter(SCENE), spawn_views)
        .insert_state(SCENE);
}

fn spawn_views(
    mut commands: Commands,
    mut materials: ResMut<Assets<PhongMaterial>>,
    mut meshes: ResMut<Assets<Mesh>>,
) {
    let sphere = meshes.add(Sphere::new(1.0).mesh().uv(16, 8));
    for index in 0..VIEWS.len() {
        let layer = RenderLayers::layer(index + 1);
        commands.spawn((
            GraderCamera(index),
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
            GraderObject(index),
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

/// The slot of view `index` of exercise `number` (the student's own is `number × 100 + 1`).
fn slot(number: u32, index: usize) -> StudentFormula {
    StudentFormula(number * 100 + index as u32)
}

/// The grader over one app, for any number of files.
pub struct Grader<A: GraderApp> {
    app: A,
    hint: Hint,
    installed: Vec<u32>,
    meshes: Vec<((UVec2, bool), Handle<Mesh>)>,
    textures: Vec<(TextureFilter, Handle<Image>)>,
    /// Each exercise's cases as drawn once: the views but the student's are the same for every
    /// file, so the files after the first draw the student's view alone.
    drawn: Vec<(u32, Case, CaseImages)>,
    /// The one view whose camera is on, or `None` where every view's is.
    alone: Option<usize>,
    /// Whether everything the next frame draws was drawn before (see [`GraderApp::redraw`]).
    settled: bool,
}

/// What a case drew, and the PNGs to write of it.
pub struct DrawnCase {
    /// The case's number (1 on).
    pub number: usize,
    /// Its images.
    pub images: CaseImages,
}

impl<A: GraderApp> Grader<A> {
    /// The grader on `app` (built with [`grader_scene`]).
    pub fn new(app: A) -> Self {
        Self {
            app,
            hint: Hint::default(),
            installed: Vec::new(),
            meshes: Vec::new(),
            textures: Vec::new(),
            drawn: Vec::new(),
            alone: None,
            settled: false,
        }
    }

    /// How much the diagnoses tell from now on.
    pub fn set_hint(&mut self, hint: Hint) {
        self.hint = hint;
    }

    /// Grades `file` for `exercise`, its function in `stage`; `window_view` is graded apart
    /// from the cases; `each_case` sees every case drawn (for `--out`).
    pub fn check(
        &mut self,
        exercise: &Exercise,
        file: &StudentFile,
        stage: StudentStage,
        texts: &Texts,
        window_view: Option<&Case>,
        each_case: &mut dyn FnMut(&DrawnCase) -> Result<(), String>,
    ) -> FileResult {
        let name = file.path.display().to_string();
        let refused = |message: String| FileResult::error(&name, exercise.number, message);
        // The probes first: a shader the GPU refuses is found here, before any pipeline.
        let (measured, probed) = match self.probe(exercise, file, stage, texts) {
            Ok(probed) => probed,
            Err(line) => return refused(line),
        };
        self.install(exercise, file, stage);
        let mut result = FileResult {
            file: name.clone(),
            exercise: exercise.number,
            ..FileResult::default()
        };
        if let Some(case) = window_view {
            match self.draw(exercise, case) {
                Ok(images) => result.view = Some(case_result(case, &images)),
                Err(error) => return refused(gpu_line(texts, &name, &error)),
            }
        }
        let mut drawn = Vec::new();
        for (number, case) in cases(exercise).iter().enumerate() {
            let images = match self.draw(exercise, case) {
                Ok(images) => images,
                Err(error) => return refused(gpu_line(texts, &name, &error)),
            };
            result.cases.push(case_result(case, &images));
            let case = DrawnCase {
                number: number + 1,
                images,
            };
            if let Err(error) = each_case(&case) {
                return refused(error);
            }
            drawn.push(case.images);
        }
        result.passed_cases = result.cases.iter().filter(|c| c.pass).count();
        result.pass = result.passed_cases == result.cases.len();
        result.terms = Some(term_status(exercise, &measured));
        if !result.pass {
            result.diagnosis = Some(if stage != exercise.stage {
                let message = texts.get(text_id!("probe.per_pixel")).to_string();
                Diagnosis::single("per_pixel", &["per-vertex"], message)
            } else if let Some(probed) = probed {
                match self.verified_repair(exercise, file, stage, texts) {
                    Some(repair) => {
                        let (source, hint) = (&file.source, self.hint);
                        let said =
                            Diagnosis::repaired(&repair, source, &measured, exercise, hint, texts);
                        result.repair = Some(repair.for_hint(hint));
                        said
                    }
                    None => probed,
                }
            } else {
                from_images(&result, &drawn, texts)
            });
        }
        result.properties = measured;
        result
    }

    /// Runs the probes on the student's function: the properties measured and what they
    /// say, or the one line for a file the GPU refuses.
    fn probe(
        &self,
        exercise: &Exercise,
        file: &StudentFile,
        stage: StudentStage,
        texts: &Texts,
    ) -> Result<(Vec<Property>, Option<Diagnosis>), String> {
        let name = file.path.display().to_string();
        let table = probe_table(exercise);
        let yours = self.answers(&file.source, stage, &table, &name, texts)?;
        let answers = Answers::new(exercise, &table, &yours);
        let mut measured = properties(exercise, &answers);
        let probed = diagnose(exercise, &answers, &mut measured, texts);
        Ok((measured, probed))
    }

    /// The student's function's answers to `table`: from the GPU, the function compiled as
    /// it is; or, for a `shade` that takes derivatives (`fwidth`, `dpdx`: the fragment
    /// stage's alone, which a compute dispatch cannot run), from naga's IR run on the CPU,
    /// where a probe's derivatives are 0 as on a quad whose pixels all see its inputs.
    fn answers(
        &self,
        source: &str,
        stage: StudentStage,
        table: &ProbeTable,
        name: &str,
        texts: &Texts,
    ) -> Result<Vec<Vec3>, String> {
        let refused = |error: &dyn std::fmt::Display| {
            texts.fill(text_id!("check.gpu_refused"), &[&name, error])
        };
        let module = probe_module(source).map_err(|error| error.line(name))?;
        // A vertex stage has no derivatives: the compute stage's refusal below says so.
        if stage == StudentStage::Fragment && takes_derivatives(&module) {
            let interpreter = Interpreter::new(&module);
            let answers = table.entries.iter().map(|(_, input)| {
                (interpreter.shade(stage.function(), input)).map_err(|e| refused(&e.0))
            });
            return answers.collect();
        }
        let shader = probe_source(source, stage).map_err(|error| error.line(name))?;
        let (device, queue) = self
            .app
            .gpu()
            .ok_or_else(|| format!("{name}: no GPU to run the probes on"))?;
        run_probes(&device, &queue, &shader, &table.inputs()).map_err(|error| refused(&error))
    }

    /// The smallest repair of `file` found on the CPU that holds again on the GPU (labs.md
    /// §13): the repaired function's probes agree with the formula there, and every image case
    /// passes. The next candidate is tried when one does not.
    fn verified_repair(
        &mut self,
        exercise: &Exercise,
        file: &StudentFile,
        stage: StudentStage,
        texts: &Texts,
    ) -> Option<Repair> {
        const TRIES: usize = 3;
        let table = probe_table(exercise);
        let probes = Probes::new(exercise, &table, stage);
        for mut repair in find_repairs(&file.source, &probes, TRIES) {
            let repaired = StudentFile {
                path: file.path.clone(),
                source: repair.apply(&file.source),
            };
            let name = repaired.path.display().to_string();
            let agrees = (self.answers(&repaired.source, stage, &table, &name, texts))
                .is_ok_and(|answers| probes.agreeing(&answers) == table.entries.len());
            if !agrees {
                continue;
            }
            self.install(exercise, &repaired, stage);
            let passes = cases(exercise).iter().all(|case| {
                self.draw(exercise, case)
                    .is_ok_and(|images| case_result(case, &images).pass)
            });
            if passes {
                repair.verified = true;
                return Some(repair);
            }
        }
        None
    }

    /// Puts the views' formulas in place: the term images once per exercise, the student's
    /// file each time; the shading mode and terms the exercise's.
    fn install(&mut self, exercise: &Exercise, file: &StudentFile, stage: StudentStage) {
        let world = self.app.world_mut();
        let mut shaders = world.resource_mut::<Assets<Shader>>();
        let first_time = !self.installed.contains(&exercise.number);
        for (index, shows) in VIEWS.iter().enumerate() {
            let formula = slot(exercise.number, index);
            match *shows {
                Shows::Expected => {}
                Shows::Yours => {
                    let name = file.path.display().to_string();
                    let view = StudentView::Yours;
                    install_student_formula(
                        &mut shaders,
                        formula,
                        &file.source,
                        &name,
                        stage,
                        view,
                    );
                }
                Shows::Basis(basis) if first_time => {
                    let source = basis_source(exercise, basis);
                    let path = format!("phong_lab/check/{}-{index}.wgsl", exercise.number);
                    let (stage, view) = (exercise.stage, StudentView::Yours);
                    install_student_formula(&mut shaders, formula, &source, &path, stage, view);
                }
                Shows::Basis(_) => {}
            }
        }
        self.installed.push(exercise.number);
        self.settled = false;
        let mut settings = world.resource_mut::<LightingSettings>();
        settings.shading = match exercise.stage {
            StudentStage::Vertex => ShadingMode::Gouraud,
            StudentStage::Fragment => ShadingMode::Phong,
        };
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
        let world = self.app.world_mut();
        let handle = world.resource_mut::<Assets<Mesh>>().add(mesh);
        self.meshes.push((key, handle.clone()));
        self.settled = false;
        handle
    }

    /// The grading texture read with `filter`, made once.
    fn texture(&mut self, filter: TextureFilter) -> Handle<Image> {
        if let Some((_, made)) = self.textures.iter().find(|(f, _)| *f == filter) {
            return made.clone();
        }
        let image = grading_texture().to_image(filter);
        let made = self
            .app
            .world_mut()
            .resource_mut::<Assets<Image>>()
            .add(image);
        self.textures.push((filter, made.clone()));
        self.settled = false;
        made
    }

    /// Draws `case`: every view the first time for this exercise (a case of its table is kept),
    /// then the student's view alone beside the views kept.
    fn draw(&mut self, exercise: &Exercise, case: &Case) -> Result<CaseImages, String> {
        let number = exercise.number;
        let kept = (self.drawn.iter()).position(|(n, c, _)| *n == number && c == case);
        let Some(kept) = kept else {
            let images = self.draw_every_view(exercise, case)?;
            if cases(exercise).contains(case) {
                self.drawn.push((number, *case, images.clone()));
            }
            return Ok(images);
        };
        // The textured exercise's student view is drawn in the expected image's place (see
        // `draw_every_view`); any other in its own.
        let view = if exercise.textured { 0 } else { YOURS };
        let formula = |index: usize| (index == view).then(|| slot(number, YOURS));
        self.set_case(exercise, case, &formula);
        self.activate(Some(view));
        let yours = cut(&self.frame()?, view);
        Ok(CaseImages {
            yours,
            ..self.drawn[kept].2.clone()
        })
    }

    /// Sets every view to `case` and draws it; the views cut out of the one image.
    fn draw_every_view(&mut self, exercise: &Exercise, case: &Case) -> Result<CaseImages, String> {
        let number = exercise.number;
        let formula = |index: usize| match VIEWS[index] {
            Shows::Expected => None,
            _ => Some(slot(number, index)),
        };
        self.set_case(exercise, case, &formula);
        self.activate(None);
        let rgb = self.frame()?;
        let at = |shows: Shows| cut(&rgb, VIEWS.iter().position(|v| *v == shows).unwrap_or(0));
        let mut yours = at(Shows::Yours);
        if exercise.textured {
            // Drawn again in the expected image's place: a nearest texel at a boundary can
            // flip with the view's place on the target, so the two are compared in one place.
            let swapped = |index: usize| match index {
                0 => Some(slot(number, YOURS)),
                YOURS => None,
                _ => formula(index),
            };
            self.set_case(exercise, case, &swapped);
            yours = cut(&self.frame()?, 0);
        }
        Ok(CaseImages {
            expected: at(Shows::Expected),
            yours,
            coverage: at(Shows::Basis(Basis::Coverage)),
            terms: [Basis::Ambient, Basis::Diffuse, Basis::Specular].map(|b| at(Shows::Basis(b))),
        })
    }

    /// Turns on the camera of view `alone` only, or with `None` every view's.
    fn activate(&mut self, alone: Option<usize>) {
        if self.alone == alone {
            return;
        }
        let world = self.app.world_mut();
        let mut cameras = world.query::<(&GraderCamera, &mut Camera)>();
        for (view, mut camera) in cameras.iter_mut(world) {
            camera.is_active = alone.is_none_or(|alone| alone == view.0);
        }
        self.alone = alone;
        self.settled = false;
    }

    /// Draws a frame: one frame where nothing in it is new, more where something is.
    fn frame(&mut self) -> Result<RgbImage, String> {
        let frame = if self.settled {
            self.app.redraw()
        } else {
            self.app.draw()
        };
        self.settled = frame.is_ok();
        frame
    }

    /// Puts `case` in every view: the camera, the object, the material (view `i` drawn with
    /// `formula(i)`) and the light.
    fn set_case(
        &mut self,
        exercise: &Exercise,
        case: &Case,
        formula: &dyn Fn(usize) -> Option<StudentFormula>,
    ) {
        let mesh = self.mesh(case);
        let texture = exercise.textured.then(|| self.texture(case.filter));
        let world = self.app.world_mut();
        let camera = Transform::from_translation(case.camera).looking_at(Vec3::ZERO, Vec3::Y);
        let mut cameras =
            world.query_filtered::<&mut Transform, (With<GraderCamera>, Without<GraderObject>)>();
        for mut transform in cameras.iter_mut(world) {
            *transform = camera;
        }
        let mut objects = world.query_filtered::<(
            &GraderObject,
            &mut Mesh3d,
            &mut Transform,
            &MeshMaterial3d<PhongMaterial>,
        ), Without<GraderCamera>>();
        let mut handles = Vec::new();
        for (object, mut mesh3d, mut transform, material) in objects.iter_mut(world) {
            mesh3d.0 = mesh.clone();
            transform.scale = Vec3::splat(case.scale);
            handles.push((material.0.clone(), object.0));
        }
        let mut materials = world.resource_mut::<Assets<PhongMaterial>>();
        for (handle, index) in handles {
            let mut material = PhongMaterial::from(case.surface);
            material.texture = texture.clone();
            material.student = formula(index);
            let _ = materials.insert(&handle, material);
        }
        let mut lights = world.query::<(&mut PhongLight, &mut Transform)>();
        for (mut light, mut transform) in lights.iter_mut(world) {
            *transform = Transform::from_translation(case.light_position);
            light.color = case.light_color;
            light.intensity = case.intensity;
            light.ambient = case.ambient;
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

/// View `index` of the grader's image.
fn cut(image: &RgbImage, index: usize) -> RgbImage {
    image::imageops::crop_imm(image, index as u32 * VIEW, 0, VIEW, VIEW).to_image()
}

fn case_result(case: &Case, images: &CaseImages) -> CaseResult {
    let close = closeness(&images.yours, &images.expected, &images.coverage);
    CaseResult {
        case: case.name.into(),
        within: close.within,
        worst: close.worst,
        covered: close.covered,
        pass: close.passes(),
    }
}

fn gpu_line(texts: &Texts, name: &str, error: &str) -> String {
    texts.fill(text_id!("check.gpu_refused"), &[&name, &error])
}

/// The diagnosis when every probe agrees and a case fails: the term the images' difference is
/// a multiple of, or the first case that differs.
fn from_images(result: &FileResult, drawn: &[CaseImages], texts: &Texts) -> Diagnosis {
    if let Some((term, factor)) = fit_terms(drawn) {
        let name = texts.get(match term.name() {
            "ambient" => text_id!("term.name.ambient"),
            "diffuse" => text_id!("term.name.diffuse"),
            _ => text_id!("term.name.specular"),
        });
        let message = if factor.abs() < 0.15 {
            texts.fill(text_id!("check.term_missing"), &[&name])
        } else {
            texts.fill(
                text_id!("check.term_scaled"),
                &[&name, &format_args!("{factor:.1}")],
            )
        };
        return Diagnosis::single("term", &[term.name()], message);
    }
    let case = result
        .cases
        .iter()
        .find(|c| !c.pass)
        .map_or("", |c| c.case.as_str());
    let message = texts.fill(text_id!("probe.images"), &[&case]);
    Diagnosis::single("images", &[], message)
}

/// `|yours − expected| × 32`, the difference PNG of `--out`.
pub fn difference(images: &CaseImages) -> RgbImage {
    difference_image(&images.yours, &images.expected)
}
