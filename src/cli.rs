//! The command line: `phong-lab [--scene NAME]` opens the window; `phong-lab render ...` renders
//! one image headless.

use std::path::PathBuf;

use bevy::math::{UVec2, Vec3};
use clap::{Args, Parser, Subcommand, ValueEnum};

use crate::{
    input::script::{KeyScript, parse_script},
    lighting::{Attenuation, LightingOptions, SpecularModel},
    material::ShadingMode,
    scenes::Scene,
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
    #[arg(long, value_name = "NAME", value_parser = parse_scene, default_value = "solar")]
    pub scene: Scene,
    #[command(flatten)]
    pub lighting: LightingArgs,
}

/// The lighting lab's switches, for the window and for `render`.
#[derive(Args, Debug, Clone, PartialEq)]
pub struct LightingArgs {
    /// Where the formula is evaluated: per triangle, per vertex or per pixel.
    #[arg(long, value_enum, default_value = "phong")]
    pub shading: ShadingArg,
    /// The terms of the formula to show, comma-separated (e.g. `specular` alone).
    #[arg(long, value_name = "TERMS", value_parser = parse_terms, default_value = "ambient,diffuse,specular")]
    pub terms: Terms,
    /// The specular term: the lecture's (V·R)^n or Blinn-Phong's (N·H)^n.
    #[arg(long, value_enum, default_value = "phong")]
    pub specular: SpecularArg,
}

#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShadingArg {
    Flat,
    Gouraud,
    Phong,
}

#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpecularArg {
    Phong,
    BlinnPhong,
}

/// Which terms are on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Terms {
    pub ambient: bool,
    pub diffuse: bool,
    pub specular: bool,
}

impl LightingArgs {
    pub fn shading(&self) -> ShadingMode {
        match self.shading {
            ShadingArg::Flat => ShadingMode::Flat,
            ShadingArg::Gouraud => ShadingMode::Gouraud,
            ShadingArg::Phong => ShadingMode::Phong,
        }
    }

    pub fn options(&self) -> LightingOptions {
        LightingOptions {
            ambient: self.terms.ambient,
            diffuse: self.terms.diffuse,
            specular: self.terms.specular,
            specular_model: match self.specular {
                SpecularArg::Phong => SpecularModel::Phong,
                SpecularArg::BlinnPhong => SpecularModel::BlinnPhong,
            },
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
    Render(RenderArgs),
}

#[derive(Args, Debug, Clone, PartialEq)]
pub struct RenderArgs {
    #[arg(long, value_name = "NAME", value_parser = parse_scene, default_value = "probe")]
    pub scene: Scene,
    #[arg(long, value_name = "W", value_parser = parse_size)]
    pub width: u32,
    #[arg(long, value_name = "H", value_parser = parse_size)]
    pub height: u32,
    #[arg(long, value_name = "FILE.png")]
    pub out: PathBuf,
    /// Keys to press first, space-separated: a letter (C is Shift+c) is pressed for one frame,
    /// wait=N runs N frames; names: Space Backspace Up Down Left Right Plus Minus Esc Tab F1..F12.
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

/// The probe scene's set-up (they apply to `--scene probe` only).
#[derive(Args, Debug, Clone, PartialEq, Default)]
#[command(next_help_heading = "The probe scene (--scene probe only)")]
pub struct ProbeArgs {
    /// Camera position, looking at the origin, up +Y [default: 0,0,5].
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_position, allow_hyphen_values = true)]
    pub camera: Option<Vec3>,
    /// Vertical field of view in degrees (perspective) [default: 45].
    #[arg(long, value_name = "DEG", value_parser = parse_fov, allow_hyphen_values = true)]
    pub fov: Option<f32>,
    /// [default: 0,0,5]
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_position, allow_hyphen_values = true)]
    pub light_pos: Option<Vec3>,
    /// Light colour, each channel 0..1 [default: 1,1,1].
    #[arg(long, value_name = "R,G,B", value_parser = parse_color, allow_hyphen_values = true)]
    pub light_color: Option<Vec3>,
    /// [default: 1]
    #[arg(long, value_name = "F", value_parser = parse_non_negative, allow_hyphen_values = true)]
    pub light_intensity: Option<f32>,
    /// Switch the light off: only the ambient term remains.
    #[arg(long)]
    pub light_off: bool,
    /// Object colour, each channel 0..1 [default: 1,0.5,0.3].
    #[arg(long, value_name = "R,G,B", value_parser = parse_color, allow_hyphen_values = true)]
    pub object_color: Option<Vec3>,
    /// [default: 0.3]
    #[arg(long, value_name = "F", value_parser = parse_non_negative, allow_hyphen_values = true)]
    pub ka: Option<f32>,
    /// [default: 1]
    #[arg(long, value_name = "F", value_parser = parse_non_negative, allow_hyphen_values = true)]
    pub kd: Option<f32>,
    /// [default: 1]
    #[arg(long, value_name = "F", value_parser = parse_non_negative, allow_hyphen_values = true)]
    pub ks: Option<f32>,
    /// [default: 128]
    #[arg(long, value_name = "F", value_parser = parse_non_negative, allow_hyphen_values = true)]
    pub shininess: Option<f32>,
    /// [default: inverse-distance]
    #[arg(long, value_enum)]
    pub attenuation: Option<AttenuationMode>,
    /// Constants of 1/(kc + kl·d + kq·d²), for `--attenuation quadratic` [default: 1,0.09,0.032].
    #[arg(long, value_name = "KC,KL,KQ", value_parser = parse_quadratic, allow_hyphen_values = true)]
    pub quadratic: Option<Vec3>,
    /// The sphere's tessellation: a UV sphere of SECTORS × STACKS [default: 128,64].
    #[arg(long, value_name = "SECTORS,STACKS", value_parser = parse_sphere)]
    pub sphere: Option<UVec2>,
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

impl ProbeArgs {
    pub fn attenuation(&self) -> Attenuation {
        let k = self
            .quadratic
            .unwrap_or(Attenuation::DEFAULT_QUADRATIC.coefficients());
        match self.attenuation.unwrap_or(AttenuationMode::InverseDistance) {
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

fn parse_scene(s: &str) -> Result<Scene, String> {
    Scene::from_name(s).ok_or_else(|| {
        let names: Vec<&str> = Scene::ALL.iter().map(|scene| scene.name()).collect();
        format!("unknown scene; the scenes are {}", names.join(", "))
    })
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

fn parse_non_negative(s: &str) -> Result<f32, String> {
    let value = parse_number(s)?;
    if value >= 0.0 {
        Ok(value)
    } else {
        Err("must not be negative".into())
    }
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
    parse_triple(s)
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
    if k.cmplt(Vec3::ZERO).any() {
        Err("the constants must not be negative".into())
    } else if k == Vec3::ZERO {
        Err("the constants must not all be zero".into())
    } else {
        Ok(k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenes::probe::ProbeSettings;

    fn parse(args: &[&str]) -> Result<Cli, clap::Error> {
        Cli::try_parse_from(std::iter::once("phong-lab").chain(args.iter().copied()))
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
        assert_eq!(args.scene, Scene::Probe);
        let probe = ProbeSettings::from(&args.probe);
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
        assert_eq!(args.probe.attenuation(), Attenuation::DEFAULT_QUADRATIC);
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
            (["--scene", "moon"], "--scene"),
            (["--keys", "c Ctrl"], "--keys"),
            (["--terms", "ambient,glow"], "--terms"),
            (["--shading", "smooth"], "--shading"),
            (["--sphere", "2,1"], "--sphere"),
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
}
