//! The command line: `phong-lab [--scene NAME]` opens the window; `phong-lab render ...` renders
//! one image headless; `phong-lab keys` prints the key tables.

use std::{ops::RangeInclusive, path::PathBuf, sync::Arc};

use bevy::math::{UVec2, Vec2, Vec3};
use clap::{Args, CommandFactory, FromArgMatches, Parser, Subcommand, ValueEnum};

use crate::{
    input::keys::script_key_names,
    input::script::{KeyScript, parse_script},
    lighting::{
        Attenuation, DEFAULT_SPOT_DEG, LightKind, LightingOptions, SpecularModel,
        SurfaceCoefficients, limits,
    },
    material::{LightingSettings, PhongLight, ShadingMode},
    scenes::{
        Scene,
        probe::{ProbeSettings, ProbeTexture},
    },
    text::Lang,
    texture::{self, Texture, TextureFilter},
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
    #[arg(long, value_name = "NAME", default_value_t = Scene::default().name().to_string())]
    pub scene: String,
    /// The window's language (default: the locale's, from LC_ALL, LC_MESSAGES or LANG).
    #[arg(long, value_enum)]
    pub lang: Option<LangArg>,
    #[command(flatten)]
    pub lighting: LightingArgs,
}

/// `--lang`: the language of the text for people.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum LangArg {
    /// 한국어 (Korean).
    Ko,
    /// English.
    En,
}

impl From<LangArg> for Lang {
    fn from(arg: LangArg) -> Self {
        match arg {
            LangArg::Ko => Lang::Ko,
            LangArg::En => Lang::En,
        }
    }
}

/// The language `--lang` asks for, or the locale's.
pub fn lang_or_locale(arg: Option<LangArg>) -> Lang {
    arg.map_or_else(Lang::from_locale, Lang::from)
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
    Cli::from_arg_matches(&matches)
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
        (
            "attenuation",
            AttenuationMode::from(d.light.attenuation)
                .to_possible_value()
                .map_or_else(String::new, |v| v.get_name().to_string()),
        ),
        ("quadratic", triple(k)),
        ("sphere", format!("{},{}", d.sphere.x, d.sphere.y)),
    ];
    Cli::command().mut_subcommand("render", |render| {
        let render = render.mut_arg("keys", |arg| {
            arg.help(format!(
                "Keys to press first, space-separated: a letter (C is Shift+c) is pressed for one \
                 frame, wait=N runs N frames; names: {}",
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
    #[arg(long, value_enum, default_value_t = ShadingMode::default().into())]
    pub shading: ShadingArg,
    /// The terms of the formula to show, comma-separated (e.g. `specular` alone).
    #[arg(long, value_name = "TERMS", value_parser = parse_terms, default_value_t = LightingOptions::default().into())]
    pub terms: Terms,
    /// The specular term: the lecture's (V·R)^n or Blinn-Phong's (N·H)^n.
    #[arg(long, value_enum, default_value_t = SpecularModel::default().into())]
    pub specular: SpecularArg,
    /// The three shading modes side by side, flat | Gouraud | Phong, one view each from the
    /// same camera (F5 in the window); a render is then three views wide (--width a multiple
    /// of 3).
    #[arg(long)]
    pub compare: bool,
}

#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShadingArg {
    Flat,
    Gouraud,
    Phong,
}

impl From<ShadingArg> for ShadingMode {
    fn from(arg: ShadingArg) -> Self {
        match arg {
            ShadingArg::Flat => ShadingMode::Flat,
            ShadingArg::Gouraud => ShadingMode::Gouraud,
            ShadingArg::Phong => ShadingMode::Phong,
        }
    }
}

impl From<ShadingMode> for ShadingArg {
    fn from(mode: ShadingMode) -> Self {
        match mode {
            ShadingMode::Flat => ShadingArg::Flat,
            ShadingMode::Gouraud => ShadingArg::Gouraud,
            ShadingMode::Phong => ShadingArg::Phong,
        }
    }
}

#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpecularArg {
    Phong,
    BlinnPhong,
}

impl From<SpecularArg> for SpecularModel {
    fn from(arg: SpecularArg) -> Self {
        match arg {
            SpecularArg::Phong => SpecularModel::Phong,
            SpecularArg::BlinnPhong => SpecularModel::BlinnPhong,
        }
    }
}

impl From<SpecularModel> for SpecularArg {
    fn from(model: SpecularModel) -> Self {
        match model {
            SpecularModel::Phong => SpecularArg::Phong,
            SpecularModel::BlinnPhong => SpecularArg::BlinnPhong,
        }
    }
}

/// Which terms are on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Terms {
    pub ambient: bool,
    pub diffuse: bool,
    pub specular: bool,
}

impl From<LightingOptions> for Terms {
    fn from(options: LightingOptions) -> Self {
        Self {
            ambient: options.ambient,
            diffuse: options.diffuse,
            specular: options.specular,
        }
    }
}

impl std::fmt::Display for Terms {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let on: Vec<&str> = [
            (self.ambient, "ambient"),
            (self.diffuse, "diffuse"),
            (self.specular, "specular"),
        ]
        .into_iter()
        .filter(|(on, _)| *on)
        .map(|(_, name)| name)
        .collect();
        f.write_str(&on.join(","))
    }
}

impl LightingArgs {
    /// The settings these switches ask for.
    pub fn settings(&self) -> LightingSettings {
        LightingSettings {
            shading: self.shading.into(),
            options: LightingOptions {
                ambient: self.terms.ambient,
                diffuse: self.terms.diffuse,
                specular: self.terms.specular,
                specular_model: self.specular.into(),
            },
            compare: self.compare,
        }
    }
}

fn parse_terms(s: &str) -> Result<Terms, String> {
    let mut terms = Terms {
        ambient: false,
        diffuse: false,
        specular: false,
    };
    for term in s.split(',').map(str::trim) {
        match term {
            "ambient" => terms.ambient = true,
            "diffuse" => terms.diffuse = true,
            "specular" => terms.specular = true,
            "" => {}
            other => {
                return Err(format!(
                    "unknown term '{other}'; the terms are ambient, diffuse, specular"
                ));
            }
        }
    }
    Ok(terms)
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Render one image headless (no window needed) and write it as PNG.
    Render(Box<RenderArgs>),
    /// Time the frames of a stress scene (N spheres, K lights) headless; prints one JSON line.
    Bench(BenchArgs),
    /// Print each scene's keys as Markdown tables (key, action), from the keymaps the app runs on.
    Keys(KeysArgs),
}

#[derive(Args, Debug, Clone, PartialEq)]
pub struct KeysArgs {
    /// Only this scene's keys (and the keys every scene shares).
    #[arg(long, value_name = "NAME")]
    pub scene: Option<String>,
    /// The language of the tables (default: the locale's, from LC_ALL, LC_MESSAGES or LANG).
    #[arg(long, value_enum)]
    pub lang: Option<LangArg>,
}

#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum BenchMaterial {
    /// The course's formula (PhongMaterial, PhongLight).
    Phong,
    /// Bevy's PBR (StandardMaterial, PointLight without shadows).
    Standard,
    /// The floor: the same mesh path with a material that does no work (the position only,
    /// one constant colour).
    Unlit,
}

#[derive(Args, Debug, Clone, PartialEq)]
pub struct BenchArgs {
    /// How many spheres (16×8 UV spheres sharing one mesh and one material), 1..=100000.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=100_000))]
    pub bodies: u32,
    /// Which material lights them.
    #[arg(long, value_enum)]
    pub material: BenchMaterial,
    /// Where PhongMaterial evaluates the formula (StandardMaterial ignores it).
    #[arg(long, value_enum, default_value_t = ShadingMode::default().into())]
    pub shading: ShadingArg,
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
    #[arg(long, value_enum, default_value_t = FilterArg::Linear)]
    pub filter: FilterArg,
    /// The lights' kind: point lights in front of the grid, directional lights shining at it,
    /// or spots in front aimed at it (a cone of 25° / 35°).
    #[arg(long, value_enum, default_value_t = LightKindArg::Point)]
    pub light_kind: LightKindArg,
    /// PhongMaterial with its lighting off (the pixel is C): what reading a texture costs
    /// with no formula beside it.
    #[arg(long)]
    pub no_lighting: bool,
    /// The three shading modes side by side (F5's split), each view a third of the image.
    #[arg(long)]
    pub compare: bool,
    /// How many frames to time (after the warm-up), 1..=10000.
    #[arg(long, value_name = "F", default_value_t = 60, value_parser = clap::value_parser!(u32).range(1..=10_000))]
    pub frames: u32,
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
    /// Where to write the PNG (its folder must exist).
    #[arg(long, value_name = "FILE.png")]
    pub out: PathBuf,
    /// Keys to press first (the names are filled in by `command()`).
    #[arg(long, value_name = "SCRIPT", value_parser = parse_keys, allow_hyphen_values = true)]
    pub keys: Option<KeyScript>,
    /// Write the scene's state after the last frame as JSON.
    #[arg(long, value_name = "FILE.json")]
    pub state: Option<PathBuf>,
    #[command(flatten)]
    pub lighting: LightingArgs,
    #[command(flatten)]
    pub probe: ProbeArgs,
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
    pub filter: Option<FilterArg>,
    /// The light's kind: a point light, a directional light along --light-dir, or a spot at
    /// --light-pos shining along --light-dir with the cone of --spot.
    #[arg(long, value_enum)]
    pub light_kind: Option<LightKindArg>,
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

/// `--light-kind`: the probe light's kind.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum LightKindArg {
    /// Light from a point, falling off with the distance (the lecture's).
    Point,
    /// Light along one direction everywhere, no distance factor.
    Directional,
    /// A point light within a cone.
    Spot,
}

impl ProbeArgs {
    /// The light's kind as `--light-kind`, `--light-dir` and `--spot` set it, for a light at
    /// `light_position`; an option that the kind does not use is an error.
    pub fn light_kind(&self, light_position: Vec3) -> Result<LightKind, String> {
        let kind = self.light_kind.unwrap_or(LightKindArg::Point);
        if self.spot.is_some() && kind != LightKindArg::Spot {
            return Err("error: --spot shapes a spotlight: give --light-kind spot too".into());
        }
        if self.light_dir.is_some() && kind == LightKindArg::Point {
            return Err(
                "error: --light-dir aims a directional light or a spot: give --light-kind too"
                    .into(),
            );
        }
        let direction = self
            .light_dir
            .unwrap_or_else(|| (-light_position).try_normalize().unwrap_or(Vec3::NEG_Z));
        let spot = self.spot.unwrap_or(Vec2::from(DEFAULT_SPOT_DEG));
        Ok(match kind {
            LightKindArg::Point => LightKind::Point,
            LightKindArg::Directional => LightKind::Directional { direction },
            LightKindArg::Spot => LightKind::Spot {
                direction,
                inner_deg: spot.x,
                outer_deg: spot.y,
            },
        })
    }
}

/// `--filter`: how a texture is read between its texels.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum FilterArg {
    /// The texel under the point.
    Nearest,
    /// Bilinear: the four texels around the point.
    Linear,
    /// Trilinear over the mip chain.
    Mipmap,
}

impl From<FilterArg> for TextureFilter {
    fn from(arg: FilterArg) -> Self {
        match arg {
            FilterArg::Nearest => TextureFilter::Nearest,
            FilterArg::Linear => TextureFilter::Linear,
            FilterArg::Mipmap => TextureFilter::Mipmap,
        }
    }
}

impl ProbeArgs {
    /// The texture `--texture` names, read with `--filter` (`linear` unless given), or the
    /// one-line error for a file that cannot be read or is not a PNG image.
    pub fn texture(&self) -> Result<Option<ProbeTexture>, String> {
        let filter = self.filter.map_or_else(TextureFilter::default, Into::into);
        let Some(name) = &self.texture else {
            return match self.filter {
                Some(_) => Err("error: --filter reads a texture: give --texture too".into()),
                None => Ok(None),
            };
        };
        let texture = match texture::builtin(name) {
            Some(texture) => texture,
            None => {
                let bad =
                    |why: String| format!("error: invalid value for '--texture': {name}: {why}");
                let bytes = std::fs::read(name).map_err(|e| bad(e.to_string()))?;
                Texture::from_png(&bytes).map_err(|e| bad(e.to_string()))?
            }
        };
        Ok(Some(ProbeTexture {
            texture: Arc::new(texture),
            filter,
        }))
    }
}

impl TryFrom<&ProbeArgs> for ProbeSettings {
    type Error = String;

    /// The probe as the arguments set it up: every option not given keeps
    /// [`ProbeSettings::default`]'s value. Fails with the one line to print for options that do
    /// not go together or a texture file that cannot be read.
    fn try_from(args: &ProbeArgs) -> Result<Self, String> {
        let defaults = ProbeSettings::default();
        let surface = defaults.surface;
        let light_position = args.light_pos.unwrap_or(defaults.light_position);
        Ok(ProbeSettings {
            camera_position: args.camera.unwrap_or(defaults.camera_position),
            fov_degrees: args.fov.unwrap_or(defaults.fov_degrees),
            light_position,
            light: PhongLight {
                color: args.light_color.unwrap_or(defaults.light.color),
                intensity: args.light_intensity.unwrap_or(defaults.light.intensity),
                on: !args.light_off,
                ambient: defaults.light.ambient,
                attenuation: args.attenuation(defaults.light.attenuation),
                kind: args.light_kind(light_position)?,
            },
            surface: SurfaceCoefficients {
                color: args.object_color.unwrap_or(surface.color),
                ka: args.ka.unwrap_or(surface.ka),
                kd: args.kd.unwrap_or(surface.kd),
                ks: args.ks.unwrap_or(surface.ks),
                shininess: args.shininess.unwrap_or(surface.shininess),
            },
            show_marker: false,
            sphere: args.sphere.unwrap_or(defaults.sphere),
            texture: args.texture()?,
        })
    }
}

fn parse_direction(s: &str) -> Result<Vec3, String> {
    let direction = parse_position(s)?;
    if direction.length() > 0.0 {
        Ok(direction)
    } else {
        Err("a direction must not be zero".into())
    }
}

fn parse_spot(s: &str) -> Result<Vec2, String> {
    let parts: Vec<&str> = s.split(',').collect();
    let [inner, outer] = parts.as_slice() else {
        return Err("expected INNER,OUTER in degrees, like 15,25".into());
    };
    let parse = |p: &str| {
        p.trim()
            .parse::<f32>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("'{p}' is not a number"))
    };
    let (inner, outer) = (parse(inner)?, parse(outer)?);
    let range = limits::SPOT_ANGLE;
    if !(range.contains(&inner) && range.contains(&outer)) {
        Err(format!(
            "each angle must be between {} and {} degrees",
            range.start(),
            range.end()
        ))
    } else if inner > outer {
        Err("the inner angle must not be larger than the outer one".into())
    } else {
        Ok(Vec2::new(inner, outer))
    }
}

fn parse_sphere(s: &str) -> Result<UVec2, String> {
    let parts: Vec<&str> = s.split(',').collect();
    let [sectors, stacks] = parts.as_slice() else {
        return Err("expected SECTORS,STACKS, like 16,8".into());
    };
    let parse = |p: &str| {
        p.trim()
            .parse::<u32>()
            .map_err(|_| format!("'{p}' is not a whole number"))
    };
    let (sectors, stacks) = (parse(sectors)?, parse(stacks)?);
    if (3..=1024).contains(&sectors) && (2..=1024).contains(&stacks) {
        Ok(UVec2::new(sectors, stacks))
    } else {
        Err("sectors must be 3..=1024 and stacks 2..=1024".into())
    }
}

impl ProbeArgs {
    /// Whether any of the probe's options was given.
    pub fn any_given(&self) -> bool {
        *self != ProbeArgs::default()
    }
}

#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum AttenuationMode {
    None,
    InverseDistance,
    Quadratic,
}

impl From<Attenuation> for AttenuationMode {
    fn from(attenuation: Attenuation) -> Self {
        match attenuation {
            Attenuation::None => AttenuationMode::None,
            Attenuation::InverseDistance => AttenuationMode::InverseDistance,
            Attenuation::Quadratic { .. } => AttenuationMode::Quadratic,
        }
    }
}

impl ProbeArgs {
    /// The attenuation asked for, or `default` when `--attenuation` is not given.
    pub fn attenuation(&self, default: Attenuation) -> Attenuation {
        let k = self
            .quadratic
            .unwrap_or(Attenuation::DEFAULT_QUADRATIC.coefficients());
        match self.attenuation.unwrap_or(default.into()) {
            AttenuationMode::None => Attenuation::None,
            AttenuationMode::InverseDistance => Attenuation::InverseDistance,
            AttenuationMode::Quadratic => Attenuation::Quadratic {
                constant: k.x,
                linear: k.y,
                quadratic: k.z,
            },
        }
    }
}

fn parse_keys(s: &str) -> Result<KeyScript, String> {
    parse_script(s).map(KeyScript)
}

fn parse_size(s: &str) -> Result<u32, String> {
    let value: u32 = s
        .parse()
        .map_err(|_| "expected a whole number of pixels".to_string())?;
    if (1..=8192).contains(&value) {
        Ok(value)
    } else {
        Err("must be between 1 and 8192 pixels".into())
    }
}

fn parse_number(s: &str) -> Result<f32, String> {
    let value: f32 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{}' is not a number", s.trim()))?;
    if value.is_finite() {
        Ok(value)
    } else {
        Err("must be a finite number".into())
    }
}

fn parse_between(s: &str, range: &RangeInclusive<f32>) -> Result<f32, String> {
    let value = parse_number(s)?;
    if range.contains(&value) {
        Ok(value)
    } else {
        Err(format!(
            "must be between {} and {}",
            range.start(),
            range.end()
        ))
    }
}

fn parse_intensity(s: &str) -> Result<f32, String> {
    parse_between(s, &limits::INTENSITY)
}

fn parse_coefficient(s: &str) -> Result<f32, String> {
    parse_between(s, &limits::COEFFICIENT)
}

fn parse_shininess(s: &str) -> Result<f32, String> {
    parse_between(s, &limits::SHININESS)
}

fn parse_fov(s: &str) -> Result<f32, String> {
    let value = parse_number(s)?;
    if value > 0.0 && value < 180.0 {
        Ok(value)
    } else {
        Err("must be between 0 and 180 degrees, exclusive".into())
    }
}

fn parse_triple(s: &str) -> Result<Vec3, String> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 3 {
        return Err("expected three comma-separated numbers, like 0,0,5".into());
    }
    Ok(Vec3::new(
        parse_number(parts[0])?,
        parse_number(parts[1])?,
        parse_number(parts[2])?,
    ))
}

fn parse_position(s: &str) -> Result<Vec3, String> {
    let position = parse_triple(s)?;
    let range = limits::COORDINATE;
    if position.to_array().iter().all(|c| range.contains(c)) {
        Ok(position)
    } else {
        Err(format!(
            "each coordinate must be between {} and {}",
            range.start(),
            range.end()
        ))
    }
}

fn parse_color(s: &str) -> Result<Vec3, String> {
    let color = parse_triple(s)?;
    if color.cmpge(Vec3::ZERO).all() && color.cmple(Vec3::ONE).all() {
        Ok(color)
    } else {
        Err("each channel must be between 0 and 1".into())
    }
}

fn parse_quadratic(s: &str) -> Result<Vec3, String> {
    let k = parse_triple(s)?;
    let range = limits::ATTENUATION_CONSTANT;
    if !k.to_array().iter().all(|c| range.contains(c)) {
        Err(format!(
            "each constant must be between {} and {}",
            range.start(),
            range.end()
        ))
    } else if k == Vec3::ZERO {
        Err("the constants must not all be zero".into())
    } else {
        Ok(k)
    }
}

/// Whether `name` is a scene of the app `extend` makes, asked of an app that renders nothing,
/// so that a mistyped name costs no GPU set-up.
pub(crate) fn check_scene(name: &str, extend: &dyn Fn(&mut bevy::app::App)) -> Result<(), String> {
    let app = crate::headless::HeadlessApp::simulation(|app| {
        app.add_plugins(crate::PhongLabPlugin);
        extend(app);
    });
    app.world()
        .resource::<crate::scenes::SceneRegistry>()
        .find(name)
        .map(|_| ())
        .map_err(scene_error)
}

/// The one line for a `--scene` that names no scene (`error` says which there are).
pub(crate) fn scene_error(error: impl std::fmt::Display) -> String {
    format!("error: invalid value for '--scene': {error}")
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
}
