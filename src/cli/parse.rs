//! The values of the command line's options, each checked against the formula's limits with a
//! one-line reason, and the probe scene set up from them.

use std::ops::RangeInclusive;

use bevy::math::{UVec2, Vec2, Vec3};

use crate::{
    lighting::{LightingOptions, limits},
    play::Play,
};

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

pub(super) fn parse_terms(s: &str) -> Result<Terms, String> {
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

pub(super) fn parse_direction(s: &str) -> Result<Vec3, String> {
    let direction = parse_position(s)?;
    if direction.length() > 0.0 {
        Ok(direction)
    } else {
        Err("a direction must not be zero".into())
    }
}

pub(super) fn parse_spot(s: &str) -> Result<Vec2, String> {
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

pub(super) fn parse_sphere(s: &str) -> Result<UVec2, String> {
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

/// `--keys`: a script, or `@FILE` for a play file (steps on any number of lines, `#`
/// comments, a header); a file's error names its line and column.
pub(super) fn parse_keys(s: &str) -> Result<Play, String> {
    match s.strip_prefix('@') {
        Some(path) => Play::read(std::path::Path::new(path)),
        None => Play::parse_inline(s),
    }
}

pub(super) fn parse_size(s: &str) -> Result<u32, String> {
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

pub(super) fn parse_intensity(s: &str) -> Result<f32, String> {
    parse_between(s, &limits::INTENSITY)
}

pub(super) fn parse_coefficient(s: &str) -> Result<f32, String> {
    parse_between(s, &limits::COEFFICIENT)
}

pub(super) fn parse_shininess(s: &str) -> Result<f32, String> {
    parse_between(s, &limits::SHININESS)
}

pub(super) fn parse_fov(s: &str) -> Result<f32, String> {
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

pub(super) fn parse_position(s: &str) -> Result<Vec3, String> {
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

pub(super) fn parse_color(s: &str) -> Result<Vec3, String> {
    let color = parse_triple(s)?;
    if color.cmpge(Vec3::ZERO).all() && color.cmple(Vec3::ONE).all() {
        Ok(color)
    } else {
        Err("each channel must be between 0 and 1".into())
    }
}

pub(super) fn parse_quadratic(s: &str) -> Result<Vec3, String> {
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

/// A render scale, 0.25…1.
pub fn parse_render_scale(text: &str) -> Result<f32, String> {
    let range = crate::material::RenderScale::RANGE;
    match text.parse::<f32>() {
        Ok(scale) if range.contains(&scale) => Ok(scale),
        _ => Err(format!(
            "a scale from {} to {} (0.5: half the width and half the height)",
            range.start(),
            range.end()
        )),
    }
}

/// The window's `--render-scale`: a scale, or `None` for `auto` (from the adapter).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindowRenderScale(pub Option<f32>);

/// The window's render scale: `auto` or a scale, 0.25…1.
pub fn parse_window_render_scale(text: &str) -> Result<WindowRenderScale, String> {
    match text {
        "auto" => Ok(WindowRenderScale(None)),
        _ => parse_render_scale(text).map(|scale| WindowRenderScale(Some(scale))),
    }
}
