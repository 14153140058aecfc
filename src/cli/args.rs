//! The arguments: `phong-lab [--scene NAME]` opens the window; `phong-lab render ...` renders
//! one image headless; `phong-lab keys` prints the key tables. Their values are the domain's
//! own enums (`ShadingMode`, `TextureFilter`, …); `parse` checks the rest.

use std::{ops::RangeInclusive, path::PathBuf};

use bevy::math::{UVec2, Vec2, Vec3};
use clap::{Args, CommandFactory, FromArgMatches, Parser, Subcommand};

pub(crate) use super::parse::Terms;
use super::parse::*;
use crate::play::Play;
use crate::{
    exercise::repair::Hint,
    input::{
        keys::script_key_names,
        script::{HOLD_REPEAT_DELAY_FRAMES, HOLD_REPEAT_EVERY_FRAMES},
    },
    lab::edit_text::EDIT_FIELDS,
    lighting::{
        Attenuation, AttenuationMode, LightKindName, LightingOptions, SpecularModel, limits,
    },
    material::{LightingSettings, ShadingMode},
    scenes::{OPENING_SCENE, probe::ProbeSettings, stress::StressMaterial},
    text::{Lang, value_name},
    texture::{self, TextureFilter},
};

#[derive(Parser, Debug)]
#[command(
    name = "phong-lab",
    version,
    about = "The lighting labs of the course as interactive scenes lit by its Phong formula"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// The scene the window opens on.
    #[arg(long, value_name = "NAME", default_value_t = OPENING_SCENE.name().to_string())]
    pub scene: String,
    /// The window's language (default: the locale's, from LC_ALL, LC_MESSAGES or LANG).
    #[arg(long, value_enum)]
    pub lang: Option<Lang>,
    /// Draw the 3D views at this share of the window's width and height, 0.25…1, scaled up
    /// nearest (F7 changes it); `auto`: 1 on a GPU, 0.375 on a software renderer.
    #[arg(long, value_name = "S|auto", default_value = "auto", value_parser = parse_window_render_scale)]
    pub render_scale: WindowRenderScale,
    #[command(flatten)]
    pub lighting: LightingArgs,
}

/// The language `--lang` asks for, or the locale's.
pub fn lang_or_locale(arg: Option<Lang>) -> Lang {
    arg.unwrap_or_else(Lang::from_locale)
}

/// Parses the process's arguments; `--help` shows the library's defaults where clap's own
/// `default_value`s cannot (options that are `None` unless given).
pub fn parse() -> Result<Cli, clap::Error> {
    parse_from(std::env::args_os())
}

/// [`parse`] of the given arguments (the first is the program's name).
pub fn parse_from<I, T>(args: I) -> Result<Cli, clap::Error>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let matches = command().try_get_matches_from(args)?;
    let mut cli = Cli::from_arg_matches(&matches)?;
    if let (Some(Command::Render(render)), Some(given)) =
        (&mut cli.command, matches.subcommand_matches("render"))
    {
        render.take_play_header(given);
    }
    Ok(cli)
}

impl RenderArgs {
    /// A play's header fills in what the command line leaves out: the scene, the student's
    /// formula and the render scale it was recorded with.
    fn take_play_header(&mut self, given: &clap::ArgMatches) {
        let Some(header) = self.keys.as_ref().map(|play| play.header.clone()) else {
            return;
        };
        let unset =
            |id: &str| given.value_source(id) != Some(clap::parser::ValueSource::CommandLine);
        if let Some(scene) = header.scene.filter(|_| unset("scene")) {
            self.scene = scene;
            self.scene_from_play = true;
        }
        if let Some(formula) = header.formula.filter(|_| unset("formula")) {
            self.lighting.formula = Some(formula);
        }
        if let Some(scale) = header.render_scale.filter(|_| unset("render_scale")) {
            self.render_scale = scale;
        }
    }

    /// Every how many frames of the play the animation takes one.
    pub fn animation_every(&self) -> u32 {
        self.every.unwrap_or_else(|| (60 / self.fps).max(1))
    }
}

/// The command line, with each probe option's help ending in its default, read from
/// [`ProbeSettings::default`] so the two cannot disagree.
pub fn command() -> clap::Command {
    let d = ProbeSettings::default();
    let triple = |v: Vec3| format!("{},{},{}", v.x, v.y, v.z);
    let k = Attenuation::DEFAULT_QUADRATIC.coefficients();
    let span = |range: RangeInclusive<f32>| format!("{}…{}", range.start(), range.end());
    let coordinates = format!("each {}", span(limits::COORDINATE));
    let coefficient = span(limits::COEFFICIENT);
    let ranges = [
        ("camera", coordinates.clone()),
        ("fov", "0…180, exclusive".to_string()),
        ("light_pos", coordinates),
        ("light_intensity", span(limits::INTENSITY)),
        ("ka", coefficient.clone()),
        ("kd", coefficient.clone()),
        ("ks", coefficient),
        ("shininess", span(limits::SHININESS)),
        (
            "quadratic",
            format!("each {}, not all 0", span(limits::ATTENUATION_CONSTANT)),
        ),
    ];
    let defaults = [
        ("camera", triple(d.camera_position)),
        ("fov", d.fov_degrees.to_string()),
        ("light_pos", triple(d.light_position)),
        ("light_color", triple(d.light.color)),
        ("light_intensity", d.light.intensity.to_string()),
        ("object_color", triple(d.surface.color)),
        ("ka", d.surface.ka.to_string()),
        ("kd", d.surface.kd.to_string()),
        ("ks", d.surface.ks.to_string()),
        ("shininess", d.surface.shininess.to_string()),
        ("attenuation", value_name(d.light.attenuation.mode())),
        ("quadratic", triple(k)),
        ("sphere", format!("{},{}", d.sphere.x, d.sphere.y)),
    ];
    Cli::command().mut_subcommand("render", |render| {
        let render = render.mut_arg("keys", |arg| {
            arg.help(format!(
                "Keys to press first, space-separated: a letter (C is Shift+c) is pressed for one \
                 frame, wait=N runs N frames, hold=KEY:N holds a key N frames (repeating after {} \
                 frames, then every {}, as a desktop does), down=KEY / up=KEY / repeat=KEY send \
                 one key message, edit=FIELD:VALUE is the panel's edit ({EDIT_FIELDS}); @FILE reads a \
                 play file (any number a line, # starts a comment, a header of scene=, lang=, \
                 formula=, render-scale= that fills in those options; F8 in the window records \
                 one); key names: {}",
                HOLD_REPEAT_DELAY_FRAMES,
                HOLD_REPEAT_EVERY_FRAMES,
                script_key_names()
            ))
        });
        let ranges = ranges.map(|(id, range)| (id, format!(", {range}")));
        let defaults = defaults.map(|(id, value)| (id, format!(" [default: {value}]")));
        ranges
            .iter()
            .chain(defaults.iter())
            .fold(render, |render, (id, suffix)| {
                append_help(render, id, suffix)
            })
    })
}

/// `command` with `suffix` added to the help of its argument `id`.
fn append_help(command: clap::Command, id: &str, suffix: &str) -> clap::Command {
    command.mut_arg(id, |arg| {
        let help = arg.get_help().map(|h| h.to_string()).unwrap_or_default();
        arg.help(format!("{help}{suffix}"))
    })
}

/// The lighting lab's switches, for the window and for `render`.
#[derive(Args, Debug, Clone, PartialEq)]
pub struct LightingArgs {
    /// Where the formula is evaluated: per triangle, per vertex or per pixel.
    #[arg(long, value_enum, default_value_t = ShadingMode::default())]
    pub shading: ShadingMode,
    /// The terms of the formula to show, comma-separated (e.g. `specular` alone).
    #[arg(long, value_name = "TERMS", value_parser = parse_terms, default_value_t = LightingOptions::default().into())]
    pub terms: Terms,
    /// The specular term: the lecture's (V·R)^n or Blinn-Phong's (N·H)^n.
    #[arg(long, value_enum, default_value_t = SpecularModel::default())]
    pub specular: SpecularModel,
    /// The three shading modes side by side, flat | Gouraud | Phong, one view each from the
    /// same camera (F5 in the window); a render is then three views wide (--width a multiple
    /// of 3).
    #[arg(long)]
    pub compare: bool,
    /// Light the scene with your exercise file's formula (NN-name.wgsl: the number says which
    /// exercise), summed over the scene's lights; the kinds of light its exercise does not
    /// cover keep the course's formula. In the window the file is watched, and F6 switches to
    /// the course's formula and back.
    #[arg(long, value_name = "FILE")]
    pub formula: Option<PathBuf>,
}

impl LightingArgs {
    /// The settings these switches ask for.
    pub fn settings(&self) -> LightingSettings {
        LightingSettings {
            shading: self.shading,
            options: LightingOptions {
                ambient: self.terms.ambient,
                diffuse: self.terms.diffuse,
                specular: self.terms.specular,
                specular_model: self.specular,
            },
            compare: self.compare,
            student_formula: self.formula.is_some(),
        }
    }
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Render one image headless (no window needed) and write it as PNG.
    Render(Box<RenderArgs>),
    /// Time the frames of a stress scene (N spheres, K lights) headless; prints one JSON line.
    Bench(BenchArgs),
    /// Print each scene's keys as Markdown tables (key, action), from the keymaps the app runs on.
    Keys(KeysArgs),
    /// Grade exercise files (NN-name.wgsl, or folders of them) against the course's formula.
    Check(CheckArgs),
    /// Grade a class (one folder a student) and write a report to open in a browser: what
    /// the class got wrong, each student's results, grades.csv and findings.csv.
    Report(ReportArgs),
    /// The exercises: `list` them, `start N` (writes the starter file, prints the lesson), or
    /// `N [FILE]` (the window: yours | expected | difference, graded on every save).
    Exercise(ExerciseArgs),
}

/// `phong-lab check`.
#[derive(Args, Debug, Clone, PartialEq)]
pub struct CheckArgs {
    /// Exercise files (NN-name.wgsl: the number says which exercise) or folders of them.
    #[arg(value_name = "FILE", required_unless_present = "exercise_of")]
    pub files: Vec<PathBuf>,
    /// The exercise every file is for (1…7), whatever its name.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=7))]
    pub exercise: Option<u32>,
    /// Write each case's yours / expected / difference PNGs under DIR/<file name>/.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// One JSON object a file (exercise, pass, cases, diagnosis), for an autograder; the same
    /// as `--format json`.
    #[arg(long)]
    pub json: bool,
    /// What to print: the tables (`text`), a JSON line a file (`json`), or Gradescope's
    /// `results.json` (`gradescope`: one test per exercise, exit status 0 once it is written).
    #[arg(long, value_enum, default_value_t = CheckFormat::Text)]
    pub format: CheckFormat,
    /// With `--format gradescope`: each exercise's points, `N=POINTS` comma-separated or a file
    /// of such lines; only the exercises named are graded (default: 1…7, one point each).
    #[arg(long, value_name = "FILE|N=POINTS,…")]
    pub points: Option<String>,
    /// The language of the verdicts (default: the locale's).
    #[arg(long, value_enum)]
    pub lang: Option<Lang>,
    /// How much a diagnosis tells: the part of the formula and what was measured (`term`), and
    /// the line and what is wrong there (`line`), and the replacement text (`fix`).
    #[arg(long, value_enum, default_value_t = Hint::Line)]
    pub hint: Hint,
    /// Seconds each file may take; a shader that does not finish in time fails its file.
    #[arg(long, value_name = "SECONDS", default_value_t = 60, value_parser = clap::value_parser!(u64).range(1..=3600))]
    pub timeout: u64,
    /// The grader's own worker process.
    #[arg(long, hide = true)]
    pub worker: bool,
    /// The worker's files, each with its exercise: N=FILE.
    #[arg(long, hide = true, value_name = "N=FILE")]
    pub exercise_of: Vec<String>,
    /// The exercise window's view, graded beside the cases (its JSON; see `exercise::cases`).
    #[arg(long, hide = true, value_name = "JSON")]
    pub view: Option<String>,
    /// With `--out`: each file's PNGs in a folder of its own path's (files of the same name
    /// from many students, as `report` grades them).
    #[arg(long, hide = true)]
    pub out_each_path: bool,
}

/// `phong-lab report`.
#[derive(Args, Debug, Clone, PartialEq)]
pub struct ReportArgs {
    /// The class: one folder a student (Gradescope's "Export Submissions", a GitHub Classroom
    /// clone, or alice/, bob/), the exercise files anywhere inside each.
    #[arg(value_name = "SUBMISSIONS")]
    pub submissions: PathBuf,
    /// The report's folder, index.html first (replaced if it holds an earlier report).
    #[arg(long, value_name = "DIR", default_value = "class-report")]
    pub out: PathBuf,
    /// The report's language (default: the locale's).
    #[arg(long, value_enum)]
    pub lang: Option<Lang>,
    /// Seconds each file may take; a shader that does not finish in time fails its file.
    #[arg(long, value_name = "SECONDS", default_value_t = 60, value_parser = clap::value_parser!(u64).range(1..=3600))]
    pub timeout: u64,
    /// Each exercise's points, `N=POINTS` comma-separated or a file of such lines; only the
    /// exercises named are graded (default: 1…7, one point each).
    #[arg(long, value_name = "FILE|N=POINTS,…")]
    pub points: Option<String>,
    /// The `check --json` lines of an earlier run (a report's grades.jsonl), instead of
    /// grading the class again.
    #[arg(long, value_name = "GRADES.jsonl")]
    pub from: Option<PathBuf>,
}

/// `check`'s output.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum CheckFormat {
    /// The cases' table, the verdict and the diagnosis of each file.
    Text,
    /// One JSON object a file (as `--json`).
    Json,
    /// Gradescope's `results.json`.
    Gradescope,
}

/// `phong-lab exercise`.
#[derive(Args, Debug, Clone, PartialEq)]
pub struct ExerciseArgs {
    /// `list` (the seven and where yours stand), `start` (writes exercise N's starter file,
    /// never over an existing one, and prints its lesson), or an exercise's number N (opens
    /// the window on it: yours | expected | difference).
    #[arg(value_name = "list|start|N")]
    pub what: String,
    /// After `start`: the exercise, 1…7; after N: the file (default DIR/NN-name.wgsl).
    #[arg(value_name = "N|FILE")]
    pub then: Option<String>,
    /// The folder of the exercise files.
    #[arg(long, value_name = "DIR", default_value = "exercises")]
    pub dir: PathBuf,
    /// The language of the lesson and the window (default: the locale's).
    #[arg(long, value_enum)]
    pub lang: Option<Lang>,
    /// How much the window's verdicts tell, as `check --hint`.
    #[arg(long, value_enum, default_value_t = Hint::Line)]
    pub hint: Hint,
}

#[derive(Args, Debug, Clone, PartialEq)]
pub struct KeysArgs {
    /// Only this scene's keys (and the keys every scene shares).
    #[arg(long, value_name = "NAME")]
    pub scene: Option<String>,
    /// The language of the tables (default: the locale's, from LC_ALL, LC_MESSAGES or LANG).
    #[arg(long, value_enum)]
    pub lang: Option<Lang>,
}

#[derive(Args, Debug, Clone, PartialEq)]
pub struct BenchArgs {
    /// A lab scene to time as the window draws it (`exercise`: the exercise window), instead
    /// of the stress scene.
    #[arg(long, value_name = "NAME", conflicts_with_all = ["bodies", "material"])]
    pub scene: Option<String>,
    /// How many spheres (16×8 UV spheres sharing one mesh and one material), 1..=100000.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=100_000), required_unless_present = "scene")]
    pub bodies: Option<u32>,
    /// Which material lights them.
    #[arg(long, value_enum, required_unless_present = "scene")]
    pub material: Option<StressMaterial>,
    /// Draw the 3D views at this share of the width and height, 0.25…1, or `auto`: the scale
    /// the window picks for this size on this adapter (`--render-scale` of the window).
    #[arg(long, value_name = "S|auto", default_value = "1", value_parser = parse_window_render_scale)]
    pub render_scale: WindowRenderScale,
    /// Where PhongMaterial evaluates the formula (StandardMaterial ignores it).
    #[arg(long, value_enum, default_value_t = ShadingMode::default())]
    pub shading: ShadingMode,
    /// How many point lights, 1..=8.
    #[arg(long, value_name = "K", default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=8))]
    pub lights: u32,
    /// The image's width in pixels, 1..=8192.
    #[arg(long, value_name = "W", default_value_t = 512, value_parser = parse_size)]
    pub width: u32,
    /// The image's height in pixels, 1..=8192.
    #[arg(long, value_name = "H", default_value_t = 512, value_parser = parse_size)]
    pub height: u32,
    /// A texture on PhongMaterial's spheres: `checker` or `earth` (the others ignore it).
    #[arg(long, value_name = "checker|earth", value_parser = clap::builder::PossibleValuesParser::new(texture::BUILTIN))]
    pub texture: Option<String>,
    /// How the texture is read.
    #[arg(long, value_enum, default_value_t = TextureFilter::Linear)]
    pub filter: TextureFilter,
    /// The lights' kind: point lights in front of the grid, directional lights shining at it,
    /// or spots in front aimed at it (a cone of 25° / 35°).
    #[arg(long, value_enum, default_value_t = LightKindName::Point)]
    pub light_kind: LightKindName,
    /// PhongMaterial with its lighting off (the pixel is C): what reading a texture costs
    /// with no formula beside it.
    #[arg(long)]
    pub no_lighting: bool,
    /// The three shading modes side by side (F5's split), each view a third of the image.
    #[arg(long)]
    pub compare: bool,
    /// PhongMaterial drawn with a student's exercise file (NN-name.wgsl), as `--formula` draws
    /// the scenes: what the student's formula costs beside the course's.
    #[arg(long, value_name = "FILE")]
    pub formula: Option<PathBuf>,
    /// How many frames to time (after the warm-up), 1..=216000 (an hour at 60 a second).
    #[arg(long, value_name = "F", default_value_t = 60, value_parser = clap::value_parser!(u32).range(1..=216_000))]
    pub frames: u32,
    /// Record a play while timing, as F8 does in the window, with a key going down or up every
    /// frame: what recording costs (the line gains the play's size and the memory it took).
    #[arg(long)]
    pub record: bool,
}

impl BenchArgs {
    /// The render scale to draw at: `--render-scale`'s, or for `auto` the window's automatic
    /// scale at `--width` × `--height` on an adapter of `device_type`.
    pub fn render_scale(&self, device_type: wgpu::DeviceType) -> f32 {
        let size = bevy::math::UVec2::new(self.width, self.height);
        self.render_scale.0.unwrap_or_else(|| {
            crate::material::AutoRenderScale::new(true, device_type)
                .scale(size)
                .0
        })
    }
}

#[derive(Args, Debug, Clone, PartialEq)]
pub struct RenderArgs {
    /// The scene to render.
    #[arg(long, value_name = "NAME", default_value_t = crate::scenes::probe::SCENE.name().to_string())]
    pub scene: String,
    /// The image's width in pixels, 1..=8192.
    #[arg(long, value_name = "W", value_parser = parse_size)]
    pub width: u32,
    /// The image's height in pixels, 1..=8192.
    #[arg(long, value_name = "H", value_parser = parse_size)]
    pub height: u32,
    /// Where to write the PNG of the last frame (its folder must exist); needed unless
    /// --animation is given.
    #[arg(long, value_name = "FILE.png", required_unless_present = "animation")]
    pub out: Option<PathBuf>,
    /// Keys to press first (the names are filled in by `command()`).
    #[arg(long, value_name = "SCRIPT", value_parser = parse_keys, allow_hyphen_values = true)]
    pub keys: Option<Play>,
    /// Write the play's frames as an animation: FILE.png (APNG, lossless: every pixel the
    /// formula's value) or FILE.gif (256 colours a frame, no dithering), a frame every
    /// --every frames of the play, played at --fps.
    #[arg(long, value_name = "FILE.png|FILE.gif", requires = "keys")]
    pub animation: Option<PathBuf>,
    /// The animation's frames a second, 1…60.
    #[arg(long, value_name = "N", default_value_t = 15, value_parser = clap::value_parser!(u32).range(1..=60))]
    pub fps: u32,
    /// Take every Nth frame of the play (1…3600) [default: 60 ÷ --fps, so it plays in real time].
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=3600))]
    pub every: Option<u32>,
    /// Write the scene's state after the last frame as JSON.
    #[arg(long, value_name = "FILE.json")]
    pub state: Option<PathBuf>,
    /// Draw the 3D views at this share of the image's width and height, 0.25…1, and scale
    /// them up, nearest (as the window does on a software renderer).
    #[arg(long, value_name = "S", default_value_t = 1.0, value_parser = parse_render_scale)]
    pub render_scale: f32,
    #[command(flatten)]
    pub lighting: LightingArgs,
    #[command(flatten)]
    pub probe: ProbeArgs,
    /// The scene is the one the play's header names (not given on the command line).
    #[arg(skip)]
    pub scene_from_play: bool,
}

/// The probe scene's set-up (they apply to `--scene probe` only); each is `None` unless given,
/// and `command()` writes its default into its help.
#[derive(Args, Debug, Clone, PartialEq, Default)]
#[command(next_help_heading = "The probe scene (--scene probe only)")]
pub struct ProbeArgs {
    /// Camera position, looking at the origin, up +Y.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_position, allow_hyphen_values = true)]
    pub camera: Option<Vec3>,
    /// Vertical field of view in degrees (perspective).
    #[arg(long, value_name = "DEG", value_parser = parse_fov, allow_hyphen_values = true)]
    pub fov: Option<f32>,
    /// Light position.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_position, allow_hyphen_values = true)]
    pub light_pos: Option<Vec3>,
    /// Light colour, each channel 0..1.
    #[arg(long, value_name = "R,G,B", value_parser = parse_color, allow_hyphen_values = true)]
    pub light_color: Option<Vec3>,
    /// Light intensity (Ip = colour × intensity).
    #[arg(long, value_name = "F", value_parser = parse_intensity, allow_hyphen_values = true)]
    pub light_intensity: Option<f32>,
    /// Switch the light off: only the ambient term remains.
    #[arg(long)]
    pub light_off: bool,
    /// Object colour, each channel 0..1.
    #[arg(long, value_name = "R,G,B", value_parser = parse_color, allow_hyphen_values = true)]
    pub object_color: Option<Vec3>,
    /// Ambient coefficient Ka.
    #[arg(long, value_name = "F", value_parser = parse_coefficient, allow_hyphen_values = true)]
    pub ka: Option<f32>,
    /// Diffuse coefficient Kd.
    #[arg(long, value_name = "F", value_parser = parse_coefficient, allow_hyphen_values = true)]
    pub kd: Option<f32>,
    /// Specular coefficient Ks.
    #[arg(long, value_name = "F", value_parser = parse_coefficient, allow_hyphen_values = true)]
    pub ks: Option<f32>,
    /// Shininess n.
    #[arg(long, value_name = "F", value_parser = parse_shininess, allow_hyphen_values = true)]
    pub shininess: Option<f32>,
    /// How the light falls off with distance d.
    #[arg(long, value_enum)]
    pub attenuation: Option<AttenuationMode>,
    /// Constants of 1/(kc + kl·d + kq·d²), for `--attenuation quadratic`.
    #[arg(long, value_name = "KC,KL,KQ", value_parser = parse_quadratic, allow_hyphen_values = true)]
    pub quadratic: Option<Vec3>,
    /// The sphere's tessellation: a UV sphere of SECTORS × STACKS.
    #[arg(long, value_name = "SECTORS,STACKS", value_parser = parse_sphere)]
    pub sphere: Option<UVec2>,
    /// A texture on the sphere, C = texel ⊙ object colour: `checker`, `earth` or a PNG file's
    /// path (the sphere turns its poles to ±y).
    #[arg(long, value_name = "checker|earth|FILE.png")]
    pub texture: Option<String>,
    /// How the texture is read between texels.
    #[arg(long, value_enum)]
    pub filter: Option<TextureFilter>,
    /// The light's kind: a point light, a directional light along --light-dir, or a spot at
    /// --light-pos shining along --light-dir with the cone of --spot.
    #[arg(long, value_enum)]
    pub light_kind: Option<LightKindName>,
    /// The direction D a directional light or a spot shines along (not zero); default: from the
    /// light's position towards the sphere's centre.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_direction, allow_hyphen_values = true)]
    pub light_dir: Option<Vec3>,
    /// A spot's inner and outer angles, degrees off its axis, 0 ≤ INNER ≤ OUTER ≤ 90; the
    /// light is whole inside INNER and gone beyond OUTER (INNER = OUTER: a hard edge); default
    /// 15,25.
    #[arg(long, value_name = "INNER,OUTER", value_parser = parse_spot, allow_hyphen_values = true)]
    pub spot: Option<Vec2>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenes::probe::ProbeSettings;

    fn parse(args: &[&str]) -> Result<Cli, clap::Error> {
        parse_from(std::iter::once("phong-lab").chain(args.iter().copied()))
    }

    #[test]
    fn render_defaults_match_the_contract() {
        let cli = parse(&[
            "render", "--width", "64", "--height", "32", "--out", "x.png",
        ])
        .unwrap();
        let Some(Command::Render(args)) = cli.command else {
            panic!("expected render");
        };
        assert_eq!(args.scene, "probe");
        assert_eq!(args.lighting.settings(), LightingSettings::default());
        let probe = ProbeSettings::try_from(&args.probe).unwrap();
        assert_eq!(probe.camera_position, Vec3::new(0.0, 0.0, 5.0));
        assert_eq!(probe.fov_degrees, 45.0);
        assert_eq!(probe.light_position, Vec3::new(0.0, 0.0, 5.0));
        assert_eq!(probe.light.color, Vec3::ONE);
        assert_eq!(probe.light.intensity, 1.0);
        assert!(probe.light.on);
        let s = probe.surface;
        assert_eq!(s.color, Vec3::new(1.0, 0.5, 0.3));
        assert_eq!((s.ka, s.kd, s.ks, s.shininess), (0.3, 1.0, 1.0, 128.0));
        assert_eq!(probe.light.attenuation, Attenuation::InverseDistance);
        let quadratic = [
            "render",
            "--width=8",
            "--height=8",
            "--out=x.png",
            "--attenuation=quadratic",
        ];
        let Some(Command::Render(args)) = parse(&quadratic).unwrap().command else {
            panic!("expected render");
        };
        assert_eq!(
            ProbeSettings::try_from(&args.probe)
                .unwrap()
                .light
                .attenuation,
            Attenuation::DEFAULT_QUADRATIC
        );
    }

    #[test]
    fn bad_arguments_name_the_argument() {
        let base = [
            "render", "--width", "64", "--height", "32", "--out", "x.png",
        ];
        for (extra, name) in [
            (["--fov", "200"], "--fov"),
            (["--camera", "1,2"], "--camera"),
            (["--light-color", "2,0,0"], "--light-color"),
            (["--ka", "-1"], "--ka"),
            (["--attenuation", "linear"], "--attenuation"),
            (["--quadratic", "0,0,0"], "--quadratic"),
            (["--keys", "c Ctrl"], "--keys"),
            (["--terms", "ambient,glow"], "--terms"),
            (["--shading", "smooth"], "--shading"),
            (["--sphere", "2,1"], "--sphere"),
            (["--light-intensity", "1e35"], "--light-intensity"),
            (["--ka", "1e38"], "--ka"),
            (["--kd", "101"], "--kd"),
            (["--ks", "-0.5"], "--ks"),
            (["--shininess", "1e6"], "--shininess"),
            (["--light-pos", "0,0,1e5"], "--light-pos"),
            (["--camera", "-20000,0,5"], "--camera"),
            (["--quadratic", "1,0,1e5"], "--quadratic"),
            (["--keys", "wait=4000000000"], "--keys"),
        ] {
            let args: Vec<&str> = base.iter().copied().chain(extra).collect();
            let error = parse(&args).unwrap_err().to_string();
            let first_line = error.lines().next().unwrap();
            assert!(first_line.contains(name), "{first_line}");
        }
        let error = parse(&["render", "--width", "0", "--height", "32", "--out", "x.png"]);
        let error = error.unwrap_err().to_string();
        assert!(error.lines().next().unwrap().contains("--width"), "{error}");
    }

    #[test]
    fn help_shows_the_library_defaults() {
        let mut command = command();
        let render = command.find_subcommand_mut("render").unwrap();
        let help = render.render_help().to_string();
        let d = ProbeSettings::default();
        for expected in [
            format!("[default: {}]", d.surface.shininess),
            format!("[default: {}]", d.fov_degrees),
            "[default: 1,0.5,0.3]".to_string(),
            "[default: inverse-distance]".to_string(),
            "[default: ambient,diffuse,specular]".to_string(),
            "[default: probe]".to_string(),
            "0…10000".to_string(),
            "each -10000…10000".to_string(),
            "Backspace".to_string(),
        ] {
            assert!(help.contains(&expected), "{expected} missing from:\n{help}");
        }
    }

    /// `--keys @FILE` reads a script file; its mistake is one line naming the file, the line
    /// and the column.
    #[test]
    fn keys_read_from_a_file_say_where_a_mistake_is() {
        let folder = std::env::temp_dir().join(format!("phong-lab-keys-{}", std::process::id()));
        std::fs::create_dir_all(&folder).unwrap();
        let (good, bad) = (folder.join("play.keys"), folder.join("bad.keys"));
        std::fs::write(&good, "# the crane\nb wait=30\nB\n").unwrap();
        std::fs::write(&bad, "b\nwait=3 Hyper\n").unwrap();
        let keys = |file: &std::path::Path| {
            let keys = format!("--keys=@{}", file.display());
            parse(&["render", "--width=8", "--height=8", "--out=x.png", &keys])
        };
        let Ok(Cli {
            command: Some(Command::Render(args)),
            ..
        }) = keys(&good)
        else {
            panic!("the file parses");
        };
        let expected = Play::parse_inline("b wait=30 B").unwrap();
        assert_eq!(args.keys.unwrap().steps, expected.steps);
        let error = keys(&bad).unwrap_err().to_string();
        let at = format!("{}:2:8: unknown key 'Hyper'", bad.display());
        assert!(error.contains(&at), "{error}");
        assert!(keys(&folder.join("none.keys")).is_err());
        let _ = std::fs::remove_dir_all(folder);
    }

    /// An edit beyond what the command line accepts is held at the same bound, so the panel
    /// and `render` cannot disagree about what a value may be.
    #[test]
    fn panel_edits_keep_to_the_command_line_bounds() {
        use crate::{
            PhongLabPlugin,
            headless::HeadlessApp,
            lab::edits::{Edit, EditTarget, LightField, LightTarget, MaterialField},
            material::{PhongLight, PhongMaterial, SceneObject},
            scenes::probe,
        };
        use bevy::prelude::{AppExtStates, Assets, MeshMaterial3d};
        let mut app = HeadlessApp::simulation(|app| {
            app.add_plugins(PhongLabPlugin).insert_state(probe::SCENE);
        });
        app.step_frames(2);
        for field in [
            MaterialField::Ka(1e9),
            MaterialField::Kd(-3.0),
            MaterialField::Ks(f32::NAN),
            MaterialField::Shininess(1e12),
        ] {
            app.world_mut()
                .write_message(Edit::Material(EditTarget::All, field));
        }
        app.world_mut()
            .write_message(Edit::Light(LightTarget::All, LightField::Intensity(1e9)));
        app.step();
        let world = app.world_mut();
        let handle = world
            .query_filtered::<&MeshMaterial3d<PhongMaterial>, SceneObject>()
            .iter(world)
            .next()
            .unwrap()
            .0
            .clone();
        let material = world
            .resource::<Assets<PhongMaterial>>()
            .get(&handle)
            .unwrap()
            .clone();
        let intensity = world
            .query::<&PhongLight>()
            .single(world)
            .unwrap()
            .intensity;
        // What the material now holds, the command line accepts, and a hair more it refuses.
        let accepts = |option: &str, value: f32| {
            let value = format!("--{option}={value}");
            let args = [
                "phong-lab",
                "render",
                "--width=8",
                "--height=8",
                "--out=x.png",
                &value,
            ];
            matches!(
                parse_from(args),
                Ok(Cli {
                    command: Some(Command::Render(_)),
                    ..
                })
            )
        };
        for (option, value) in [
            ("ka", material.ka),
            ("kd", material.kd),
            ("ks", material.ks),
            ("shininess", material.shininess),
            ("light-intensity", intensity),
        ] {
            assert!(accepts(option, value), "--{option}={value}");
            let outside = if value == 0.0 { -1e-3 } else { value * 1.001 };
            assert!(!accepts(option, outside), "--{option}={outside}");
        }
        assert_eq!((material.kd, material.ks), (0.0, 0.0));
    }
}
