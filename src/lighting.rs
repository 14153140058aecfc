//! The course's lighting formula on the CPU: the one implementation that the tests, the render
//! references and the inspector share. `shaders/phong_lighting.wgsl` is its GPU twin and must
//! stay term-for-term identical (the render-parity tests hold them together).
//!
//! ```text
//! I     = Ka·Ia + (Ip / d) · ( Kd·max(N·L, 0) + Ks·max(V·R, 0)^n )
//! pixel = clamp(I ⊙ C, 0, 1)
//! ```
//!
//! A light is a point light (the lecture's), a directional one (`L = −D/|D|` everywhere, no
//! `1/d`) or a spotlight (a point light whose diffuse and specular terms are multiplied by its
//! cone factor); see [`LightKind`]. A translucent pixel is blended over what is behind it by
//! [`blend_over`].
//!
//! Colours here are the formula's values (0..1 per channel), shown on screen as
//! `round(255 · value)`: they are not sRGB-decoded anywhere.

use bevy::math::Vec3;
use serde::Serialize;

/// Below this distance the light is taken to touch the surface: `L` falls back to `N`, so the
/// point is lit head-on instead of producing a NaN direction.
pub const TOUCHING_DISTANCE: f32 = 1e-6;

/// The attenuation denominator (`d` for the lecture's `Ip/d`) never drops below this, so a
/// light on the surface gives a very bright but finite value, never Inf.
pub const MIN_ATTENUATION_DENOMINATOR: f32 = 1e-4;

/// The attenuation's kind without its constants: the value of `--attenuation` and the
/// panel's choice.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, clap::ValueEnum)]
pub enum AttenuationMode {
    /// `Ip` as it is.
    None,
    /// `Ip / d`.
    InverseDistance,
    /// `Ip / (kc + kl·d + kq·d²)`.
    Quadratic,
}

impl AttenuationMode {
    /// The text id of its name in the panel.
    pub fn label(self) -> &'static str {
        match self {
            AttenuationMode::None => crate::text_id!("panel.no_attenuation"),
            AttenuationMode::InverseDistance => crate::text_id!("panel.inverse_distance"),
            AttenuationMode::Quadratic => crate::text_id!("panel.quadratic"),
        }
    }

    /// The attenuation of this mode; a quadratic one with `(kc, kl, kq)` = `k`.
    pub fn with(self, k: Vec3) -> Attenuation {
        match self {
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

/// How the point light's `Ip` falls off with the distance `d`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Default)]
#[serde(rename_all = "kebab-case", tag = "mode")]
pub enum Attenuation {
    /// `Ip` as it is: the lecture's shader listings.
    None,
    /// `Ip / d`: the lecture's formula, the default.
    #[default]
    InverseDistance,
    /// `Ip / (kc + kl·d + kq·d²)`.
    Quadratic {
        /// `kc`
        constant: f32,
        /// `kl`
        linear: f32,
        /// `kq`
        quadratic: f32,
    },
}

impl Attenuation {
    /// The quadratic falloff's usual constants (range ≈ 50 units).
    pub const DEFAULT_QUADRATIC: Attenuation = Attenuation::Quadratic {
        constant: 1.0,
        linear: 0.09,
        quadratic: 0.032,
    };

    /// Its kind, without the constants.
    pub fn mode(self) -> AttenuationMode {
        match self {
            Attenuation::None => AttenuationMode::None,
            Attenuation::InverseDistance => AttenuationMode::InverseDistance,
            Attenuation::Quadratic { .. } => AttenuationMode::Quadratic,
        }
    }

    /// `(kc, kl, kq)` of `1 / (kc + kl·d + kq·d²)`: every mode is one of these, which is how
    /// the shader evaluates all three with one expression.
    pub fn coefficients(self) -> Vec3 {
        match self {
            Attenuation::None => Vec3::new(1.0, 0.0, 0.0),
            Attenuation::InverseDistance => Vec3::new(0.0, 1.0, 0.0),
            Attenuation::Quadratic {
                constant,
                linear,
                quadratic,
            } => Vec3::new(constant, linear, quadratic),
        }
    }

    /// The factor that multiplies `Ip` at distance `d`.
    pub fn factor(self, distance: f32) -> f32 {
        let k = self.coefficients();
        let denominator = k.x + k.y * distance + k.z * distance * distance;
        1.0 / denominator.max(MIN_ATTENUATION_DENOMINATOR)
    }
}

/// Which specular term: the lecture's `(V·R)^n` or Blinn's `(N·H)^n`, `H = normalize(L + V)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Default, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum SpecularModel {
    /// The lecture's `Ks·max(V·R, 0)^n`, `R = reflect(-L, N)`.
    #[default]
    Phong,
    /// Blinn-Phong's `Ks·max(N·H, 0)^n`.
    BlinnPhong,
}

impl SpecularModel {
    /// The text id of its name in the panel.
    pub fn label(self) -> &'static str {
        match self {
            SpecularModel::Phong => crate::text_id!("panel.phong_specular"),
            SpecularModel::BlinnPhong => crate::text_id!("panel.blinn_phong_specular"),
        }
    }
}

/// The lighting lab's switches: each term on or off, and the specular model. The default is
/// the lecture's formula, all three terms with `(V·R)^n`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
pub struct LightingOptions {
    /// `Ka·Ia` is shown.
    pub ambient: bool,
    /// `Kd·max(N·L, 0)` is shown.
    pub diffuse: bool,
    /// The specular term is shown.
    pub specular: bool,
    /// Which specular term.
    pub specular_model: SpecularModel,
}

impl Default for LightingOptions {
    fn default() -> Self {
        Self {
            ambient: true,
            diffuse: true,
            specular: true,
            specular_model: SpecularModel::Phong,
        }
    }
}

/// A surface's material: the formula's `C`, `Ka`, `Kd`, `Ks` and `n`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SurfaceCoefficients {
    /// `C`, the object's colour, 0..1 per channel.
    pub color: Vec3,
    /// `Ka`, the ambient coefficient.
    pub ka: f32,
    /// `Kd`, the diffuse coefficient.
    pub kd: f32,
    /// `Ks`, the specular coefficient.
    pub ks: f32,
    /// `n`, the shininess.
    pub shininess: f32,
}

impl Default for SurfaceCoefficients {
    /// The lecture's Phong listing: objectColor (1, 0.5, 0.3), ambient 0.3, shininess 128.
    fn default() -> Self {
        Self {
            color: Vec3::new(1.0, 0.5, 0.3),
            ka: 0.3,
            kd: 1.0,
            ks: 1.0,
            shininess: 128.0,
        }
    }
}

/// A light's kind without its direction and cone: the value of `--light-kind` and the
/// panel's choice.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum LightKindName {
    /// Light from a point, falling off with the distance (the lecture's).
    Point,
    /// Light along one direction everywhere, no distance factor.
    Directional,
    /// A point light within a cone.
    Spot,
}

impl LightKindName {
    /// The text id of its name in the panel.
    pub fn label(self) -> &'static str {
        match self {
            LightKindName::Point => crate::text_id!("panel.point_light"),
            LightKindName::Directional => crate::text_id!("panel.directional_light"),
            LightKindName::Spot => crate::text_id!("panel.spot_light"),
        }
    }

    /// The light of this kind shining along `direction` (directional and spot) with the cone
    /// `(inner, outer)` in degrees (spot).
    pub fn with(self, direction: Vec3, (inner_deg, outer_deg): (f32, f32)) -> LightKind {
        match self {
            LightKindName::Point => LightKind::Point,
            LightKindName::Directional => LightKind::Directional { direction },
            LightKindName::Spot => LightKind::Spot {
                direction,
                inner_deg,
                outer_deg,
            },
        }
    }
}

/// What kind of light: where `L` comes from and what multiplies `Ip` (labs.md §9).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Default)]
#[serde(rename_all = "kebab-case", tag = "kind")]
pub enum LightKind {
    /// 점 조명: `L` towards the light's position, `Ip` times the distance factor.
    #[default]
    Point,
    /// 방향성 조명: light along `direction` everywhere, `L = −direction/|direction|`; no
    /// position and no distance factor (`Ip/d` becomes `Ip`).
    Directional {
        /// `D`, where the light travels; any length but zero.
        direction: Vec3,
    },
    /// 스포트라이트: a point light shining along `direction`, its diffuse and specular terms
    /// times [`LightKind::cone_factor`].
    Spot {
        /// `D`, the cone's axis; any length but zero.
        direction: Vec3,
        /// Degrees off the axis inside which the light is whole (`0 < inner ≤ outer`).
        inner_deg: f32,
        /// Degrees off the axis beyond which the light is gone (`outer < 90`).
        outer_deg: f32,
    },
}

impl LightKind {
    /// Its kind without the direction and cone.
    pub fn name(self) -> LightKindName {
        match self {
            LightKind::Point => LightKindName::Point,
            LightKind::Directional { .. } => LightKindName::Directional,
            LightKind::Spot { .. } => LightKindName::Spot,
        }
    }

    /// `D`, normalized, for the kinds that have one.
    pub fn direction(self) -> Option<Vec3> {
        match self {
            LightKind::Point => None,
            LightKind::Directional { direction } | LightKind::Spot { direction, .. } => {
                Some(direction_or(direction, Vec3::NEG_Y))
            }
        }
    }

    /// The same kind with its direction `D` turned by `rotation` (a light's world rotation).
    pub fn rotated(self, rotation: bevy::math::Quat) -> Self {
        match self {
            LightKind::Point => self,
            LightKind::Directional { direction } => LightKind::Directional {
                direction: rotation * direction,
            },
            LightKind::Spot {
                direction,
                inner_deg,
                outer_deg,
            } => LightKind::Spot {
                direction: rotation * direction,
                inner_deg,
                outer_deg,
            },
        }
    }

    /// A spot's `clamp((cos θ − cos outer) / (cos inner − cos outer), 0, 1)`, `cos θ = (−L)·D`
    /// for the unit vector `l` towards the light: 1 inside the inner cone, 0 outside the outer
    /// one; inner = outer is a hard edge. `None` for the other kinds, which have no cone.
    pub fn cone_factor(self, l: Vec3) -> Option<f32> {
        let LightKind::Spot {
            inner_deg,
            outer_deg,
            ..
        } = self
        else {
            return None;
        };
        let axis = self.direction().unwrap_or(Vec3::NEG_Y);
        let (cos_inner, cos_outer) = spot_cosines(inner_deg, outer_deg);
        Some(cone(-l.dot(axis), cos_inner, cos_outer))
    }
}

/// A spot's (inner, outer) angles in degrees where none are given (the command line's
/// `--spot`, a light the panel turns into a spot).
pub const DEFAULT_SPOT_DEG: (f32, f32) = (15.0, 25.0);

/// `(cos inner, cos outer)` of a spot's angles in degrees.
pub fn spot_cosines(inner_deg: f32, outer_deg: f32) -> (f32, f32) {
    (inner_deg.to_radians().cos(), outer_deg.to_radians().cos())
}

/// The cone factor for `cos θ` (the shader's `cone`): a hard step where the cosines meet.
fn cone(cos_theta: f32, cos_inner: f32, cos_outer: f32) -> f32 {
    let width = cos_inner - cos_outer;
    if width <= 0.0 {
        if cos_theta >= cos_outer { 1.0 } else { 0.0 }
    } else {
        ((cos_theta - cos_outer) / width).clamp(0.0, 1.0)
    }
}

/// One light as the formula sees it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LightSample {
    /// Where the light is, in world space (unused by a directional light).
    pub position: Vec3,
    /// `Ip`: the light's colour times its intensity; zero when the light is off.
    pub radiance: Vec3,
    /// `Ia`: by default the light's colour (not times the intensity), kept when it is off.
    pub ambient: Vec3,
    /// How `Ip` falls off with the distance `d` (unused by a directional light).
    pub attenuation: Attenuation,
    /// Point, directional or spot, with its direction in world space.
    pub kind: LightKind,
}

impl LightSample {
    /// A point light as the course sets it up: `Ia` = its colour, `Ip` = colour × intensity
    /// when on.
    pub fn new(position: Vec3, color: Vec3, intensity: f32, on: bool) -> Self {
        Self {
            position,
            radiance: if on { color * intensity } else { Vec3::ZERO },
            ambient: color,
            attenuation: Attenuation::default(),
            kind: LightKind::Point,
        }
    }

    /// The same light of another kind.
    pub fn with_kind(mut self, kind: LightKind) -> Self {
        self.kind = kind;
        self
    }

    /// The same light with another attenuation.
    pub fn with_attenuation(mut self, attenuation: Attenuation) -> Self {
        self.attenuation = attenuation;
        self
    }
}

/// Everything the formula computed at one point for one light: the vectors, the dot products
/// and each term, for tests and the inspector.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PhongTerms {
    /// `N`, the unit normal.
    pub n: Vec3,
    /// `L`, the unit vector to the light (`−D/|D|` for a directional light).
    pub l: Vec3,
    /// `V`, the unit vector to the camera.
    pub v: Vec3,
    /// `R = reflect(-L, N)`.
    pub r: Vec3,
    /// The half vector `normalize(L + V)` (Blinn-Phong).
    pub h: Vec3,
    /// `d`, the distance to the light; `None` for a directional light, which has no position.
    pub distance: Option<f32>,
    /// `N·L`.
    pub n_dot_l: f32,
    /// `V·R`.
    pub v_dot_r: f32,
    /// `N·H`.
    pub n_dot_h: f32,
    /// The distance factor on `Ip`: `1/d` by default; 1 for a directional light.
    pub attenuation: f32,
    /// A spot's cone factor on the diffuse and specular terms; `None` for the other kinds,
    /// which have no cone.
    pub cone: Option<f32>,
    /// `Ka·Ia`
    pub ambient: Vec3,
    /// `Ip·att·cone·Kd·max(N·L, 0)`
    pub diffuse: Vec3,
    /// `Ip·att·cone·Ks·max(V·R, 0)^n` (or `max(N·H, 0)^n` for Blinn-Phong)
    pub specular: Vec3,
}

impl PhongTerms {
    /// `I`, before the object colour: ambient + diffuse + specular.
    pub fn intensity(&self) -> Vec3 {
        self.ambient + self.diffuse + self.specular
    }

    /// `I` with only the switched-on terms.
    pub fn intensity_with(&self, options: &LightingOptions) -> Vec3 {
        let on = |enabled: bool, term: Vec3| if enabled { term } else { Vec3::ZERO };
        on(options.ambient, self.ambient)
            + on(options.diffuse, self.diffuse)
            + on(options.specular, self.specular)
    }
}

/// `max(V·R, 0)^n`, with `0^0 = 1` (as `pow` on the CPU) and no NaN for any `n ≥ 0`.
pub fn specular_power(v_dot_r: f32, shininess: f32) -> f32 {
    if shininess <= 0.0 {
        1.0
    } else if v_dot_r <= 0.0 {
        0.0
    } else {
        v_dot_r.powf(shininess)
    }
}

/// Normalizes `v`, or returns `fallback` when `v` has no direction.
fn direction_or(v: Vec3, fallback: Vec3) -> Vec3 {
    v.try_normalize().unwrap_or(fallback)
}

/// The formula for one light at a surface point.
///
/// `normal` need not be unit length (it is normalized, as the shader renormalizes interpolated
/// normals); `view_direction` points from the surface towards the viewer.
pub fn phong_terms(
    surface: &SurfaceCoefficients,
    light: &LightSample,
    position: Vec3,
    normal: Vec3,
    view_direction: Vec3,
) -> PhongTerms {
    phong_terms_with(
        &LightingOptions::default(),
        surface,
        light,
        position,
        normal,
        view_direction,
    )
}

/// [`phong_terms`] with the specular model of `options` (the term switches apply in
/// [`PhongTerms::intensity_with`]).
pub fn phong_terms_with(
    options: &LightingOptions,
    surface: &SurfaceCoefficients,
    light: &LightSample,
    position: Vec3,
    normal: Vec3,
    view_direction: Vec3,
) -> PhongTerms {
    let n = direction_or(normal, Vec3::Z);
    let v = direction_or(view_direction, n);
    let (l, distance) = match light.kind {
        LightKind::Directional { direction } => (-direction_or(direction, -n), None),
        LightKind::Point | LightKind::Spot { .. } => {
            let to_light = light.position - position;
            let distance = to_light.length();
            let l = if distance < TOUCHING_DISTANCE {
                n
            } else {
                to_light / distance
            };
            (l, Some(distance))
        }
    };
    // reflect(-L, N) = -L + 2(N·L)N
    let n_dot_l = n.dot(l);
    let r = 2.0 * n_dot_l * n - l;
    let v_dot_r = v.dot(r);
    let h = direction_or(l + v, n);
    let n_dot_h = n.dot(h);
    let attenuation = distance.map_or(1.0, |d| light.attenuation.factor(d));
    let cone = light.kind.cone_factor(l);
    let lit = light.radiance * attenuation * cone.unwrap_or(1.0);
    let highlight = match options.specular_model {
        SpecularModel::Phong => v_dot_r,
        SpecularModel::BlinnPhong => n_dot_h,
    };
    PhongTerms {
        n,
        l,
        v,
        r,
        h,
        distance,
        n_dot_l,
        v_dot_r,
        n_dot_h,
        attenuation,
        cone,
        ambient: surface.ka * light.ambient,
        diffuse: lit * surface.kd * n_dot_l.max(0.0),
        specular: lit * surface.ks * specular_power(highlight, surface.shininess),
    }
}

/// `I` summed over every light, before the object colour.
pub fn total_intensity(
    options: &LightingOptions,
    surface: &SurfaceCoefficients,
    lights: &[LightSample],
    position: Vec3,
    normal: Vec3,
    view_direction: Vec3,
) -> Vec3 {
    lights
        .iter()
        .map(|light| {
            phong_terms_with(options, surface, light, position, normal, view_direction)
                .intensity_with(options)
        })
        .sum()
}

/// The displayed colour: `clamp(I ⊙ C, 0, 1)`, the lecture's formula.
pub fn shade(
    surface: &SurfaceCoefficients,
    lights: &[LightSample],
    position: Vec3,
    normal: Vec3,
    view_direction: Vec3,
) -> Vec3 {
    shade_with(
        &LightingOptions::default(),
        surface,
        lights,
        position,
        normal,
        view_direction,
    )
}

/// [`shade`] with the term switches and specular model of `options`.
pub fn shade_with(
    options: &LightingOptions,
    surface: &SurfaceCoefficients,
    lights: &[LightSample],
    position: Vec3,
    normal: Vec3,
    view_direction: Vec3,
) -> Vec3 {
    let intensity = total_intensity(options, surface, lights, position, normal, view_direction);
    displayed(intensity, surface.color)
}

/// The second line of the formula: `clamp(I ⊙ C, 0, 1)`.
pub fn displayed(intensity: Vec3, color: Vec3) -> Vec3 {
    (intensity * color).clamp(Vec3::ZERO, Vec3::ONE)
}

/// A translucent pixel over what is behind it: `α·clamp(value) + (1 − α)·behind` (the blend
/// the pipeline does, on the displayed values).
pub fn blend_over(value: Vec3, alpha: f32, behind: Vec3) -> Vec3 {
    let alpha = alpha.clamp(0.0, 1.0);
    value.clamp(Vec3::ZERO, Vec3::ONE) * alpha + behind * (1.0 - alpha)
}

/// The 8-bit pixel the person sees for a formula value: `round(255 · clamp(value))`.
pub fn to_8bit(color: Vec3) -> [u8; 3] {
    let c = color.clamp(Vec3::ZERO, Vec3::ONE) * 255.0;
    [c.x.round() as u8, c.y.round() as u8, c.z.round() as u8]
}

/// The values each input of the formula may take, wherever it is set: the command line refuses
/// what lies outside, the control panel's sliders span exactly these, and the lab's edits
/// clamp to them. Wide enough for any lab, narrow enough that the formula stays finite
/// everywhere (the largest `I`, `Ka·Ia + Ip·(1/1e-4)·(Kd + Ks)`, is far below f32's range), so
/// the shader and the CPU formula saturate alike.
pub mod limits {
    use std::ops::RangeInclusive;

    /// `Ka`, `Kd` and `Ks`.
    pub const COEFFICIENT: RangeInclusive<f32> = 0.0..=100.0;
    /// The shininess `n`.
    pub const SHININESS: RangeInclusive<f32> = 0.0..=100_000.0;
    /// A light's intensity (`Ip = colour × intensity`).
    pub const INTENSITY: RangeInclusive<f32> = 0.0..=10_000.0;
    /// Each constant of the quadratic attenuation `1/(kc + kl·d + kq·d²)` (not all three 0).
    pub const ATTENUATION_CONSTANT: RangeInclusive<f32> = 0.0..=10_000.0;
    /// Each coordinate of a position the command line sets (camera, light).
    pub const COORDINATE: RangeInclusive<f32> = -10_000.0..=10_000.0;
    /// A spot's inner and outer angles, degrees off its axis (inner ≤ outer).
    pub const SPOT_ANGLE: RangeInclusive<f32> = 0.0..=90.0;

    /// `value` brought into `range` (NaN becomes the range's start).
    pub fn clamp_to(value: f32, range: &RangeInclusive<f32>) -> f32 {
        if value.is_nan() {
            *range.start()
        } else {
            value.clamp(*range.start(), *range.end())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const WHITE: Vec3 = Vec3::ONE;

    fn full_diffuse_only(color: Vec3) -> SurfaceCoefficients {
        SurfaceCoefficients {
            color,
            ka: 0.0,
            kd: 1.0,
            ks: 0.0,
            shininess: 128.0,
        }
    }

    /// A light at distance 1 straight above the point: N·L = 1 and 1/d = 1.
    fn head_on(color: Vec3) -> LightSample {
        LightSample::new(Vec3::Y, color, 1.0, true)
    }

    fn shade_head_on(surface: SurfaceCoefficients, light_color: Vec3) -> [u8; 3] {
        to_8bit(shade(
            &surface,
            &[head_on(light_color)],
            Vec3::ZERO,
            Vec3::Y,
            Vec3::Y,
        ))
    }

    #[test]
    fn lecture_colour_mixing_examples() {
        let red = Vec3::new(1.0, 0.0, 0.0);
        let blue = Vec3::new(0.0, 0.0, 1.0);
        let yellow = Vec3::new(1.0, 1.0, 0.0);
        let cyan = Vec3::new(0.0, 1.0, 1.0);
        // white light × red material = red
        assert_eq!(shade_head_on(full_diffuse_only(red), WHITE), [255, 0, 0]);
        // red light × white material = red
        assert_eq!(shade_head_on(full_diffuse_only(WHITE), red), [255, 0, 0]);
        // red light × blue material = black
        assert_eq!(shade_head_on(full_diffuse_only(blue), red), [0, 0, 0]);
        // yellow light × cyan material = green
        assert_eq!(shade_head_on(full_diffuse_only(cyan), yellow), [0, 255, 0]);
        // (0.8, 0.5, 0.2) material under white light keeps its colour
        let orange = Vec3::new(0.8, 0.5, 0.2);
        assert_eq!(
            shade_head_on(full_diffuse_only(orange), WHITE),
            [204, 128, 51]
        );
    }

    #[test]
    fn ambient_listing_is_ka_times_light_colour_times_object_colour() {
        // The handout's first listing: ambientLight = 0.5, result = ambient * objectColor.
        let surface = SurfaceCoefficients {
            color: Vec3::new(1.0, 0.5, 0.3),
            ka: 0.5,
            kd: 0.0,
            ks: 0.0,
            shininess: 128.0,
        };
        let light = LightSample::new(Vec3::new(0.0, 0.0, 5.0), WHITE, 1.0, true);
        let c = shade(&surface, &[light], Vec3::ZERO, -Vec3::Z, Vec3::Z);
        assert!((c - Vec3::new(0.5, 0.25, 0.15)).abs().max_element() < 1e-6);
    }

    #[test]
    fn hand_computed_point_with_all_three_terms() {
        // Point (0,0,1) on the unit sphere, N = +z, light at (3,0,5): to light (3,0,4), d = 5,
        // L = (0.6, 0, 0.8), N·L = 0.8, R = 2·0.8·N − L = (−0.6, 0, 0.8).
        // Camera at (0,0,5): V = +z, V·R = 0.8, 0.8^2 = 0.64 with n = 2.
        let surface = SurfaceCoefficients {
            color: Vec3::ONE,
            ka: 0.3,
            kd: 1.0,
            ks: 1.0,
            shininess: 2.0,
        };
        let light = LightSample::new(Vec3::new(3.0, 0.0, 5.0), WHITE, 5.0, true);
        let t = phong_terms(&surface, &light, Vec3::Z, Vec3::Z, Vec3::new(0.0, 0.0, 4.0));
        assert!((t.distance.unwrap() - 5.0).abs() < 1e-6);
        assert!((t.l - Vec3::new(0.6, 0.0, 0.8)).length() < 1e-6);
        assert!((t.r - Vec3::new(-0.6, 0.0, 0.8)).length() < 1e-6);
        assert!((t.n_dot_l - 0.8).abs() < 1e-6);
        assert!((t.v_dot_r - 0.8).abs() < 1e-6);
        assert!((t.attenuation - 0.2).abs() < 1e-7);
        // Ip/d = 5/5 = 1: I = 0.3 + 0.8 + 0.64
        assert!((t.ambient - Vec3::splat(0.3)).length() < 1e-6);
        assert!((t.diffuse - Vec3::splat(0.8)).length() < 1e-6);
        assert!((t.specular - Vec3::splat(0.64)).length() < 1e-5);
        assert!((t.intensity() - Vec3::splat(1.74)).length() < 1e-5);
    }

    #[test]
    fn attenuation_modes() {
        assert_eq!(Attenuation::None.factor(7.0), 1.0);
        assert!((Attenuation::InverseDistance.factor(4.0) - 0.25).abs() < 1e-7);
        let q = Attenuation::DEFAULT_QUADRATIC.factor(2.0);
        assert!((q - 1.0 / (1.0 + 0.18 + 0.128)).abs() < 1e-6);
        // At the light, the factor is large but finite.
        let at_light = Attenuation::InverseDistance.factor(0.0);
        assert!(at_light.is_finite() && at_light > 1000.0);
    }

    #[test]
    fn light_off_leaves_only_the_ambient_term() {
        let surface = SurfaceCoefficients::default();
        let on = LightSample::new(
            Vec3::new(0.0, 0.0, 5.0),
            Vec3::new(1.0, 1.0, 0.0),
            3.0,
            true,
        );
        let off = LightSample {
            radiance: Vec3::ZERO,
            ..on
        };
        let t = phong_terms(&surface, &off, Vec3::Z, Vec3::Z, Vec3::Z);
        assert_eq!(t.diffuse, Vec3::ZERO);
        assert_eq!(t.specular, Vec3::ZERO);
        // Ia is the light's colour, not times its intensity.
        assert_eq!(t.ambient, 0.3 * Vec3::new(1.0, 1.0, 0.0));
    }

    #[test]
    fn no_nan_with_light_on_the_surface_or_zero_shininess() {
        let surface = SurfaceCoefficients {
            shininess: 0.0,
            ..SurfaceCoefficients::default()
        };
        let light = LightSample::new(Vec3::Z, WHITE, 1.0, true);
        for normal in [Vec3::Z, Vec3::ZERO, Vec3::new(0.0, 1.0, 1.0)] {
            let t = phong_terms(&surface, &light, Vec3::Z, normal, Vec3::Z);
            for v in [t.l, t.r, t.ambient, t.diffuse, t.specular] {
                assert!(v.is_finite(), "{t:?}");
            }
            assert!(shade(&surface, &[light], Vec3::Z, normal, Vec3::Z).is_finite());
        }
        assert_eq!(specular_power(0.0, 0.0), 1.0);
        assert_eq!(specular_power(-0.5, 128.0), 0.0);
    }

    #[test]
    fn blinn_phong_and_term_switches() {
        // Light and viewer mirror each other about N = +z: H = N, N·H = 1, and V·R = 1 too.
        let surface = SurfaceCoefficients {
            color: Vec3::ONE,
            ka: 0.2,
            kd: 0.5,
            ks: 0.25,
            shininess: 8.0,
        };
        let light = LightSample::new(Vec3::new(1.0, 0.0, 1.0), WHITE, 2.0f32.sqrt(), true)
            .with_attenuation(Attenuation::None);
        let blinn = LightingOptions {
            specular_model: SpecularModel::BlinnPhong,
            ..LightingOptions::default()
        };
        let view = Vec3::new(-1.0, 0.0, 1.0);
        let t = phong_terms_with(&blinn, &surface, &light, Vec3::ZERO, Vec3::Z, view);
        assert!((t.h - Vec3::Z).length() < 1e-6 && (t.n_dot_h - 1.0).abs() < 1e-6);
        assert!((t.specular.x - 0.25 * 2.0f32.sqrt()).abs() < 1e-5);
        // Off the mirror direction Blinn's highlight is wider than Phong's for the same n.
        let view = Vec3::new(-0.5, 0.0, 1.0);
        let phong = phong_terms(&surface, &light, Vec3::ZERO, Vec3::Z, view);
        let blinn_terms = phong_terms_with(&blinn, &surface, &light, Vec3::ZERO, Vec3::Z, view);
        assert!(blinn_terms.specular.x > phong.specular.x);
        for (ambient, diffuse, specular) in [
            (true, false, false),
            (false, true, false),
            (false, false, true),
        ] {
            let only = LightingOptions {
                ambient,
                diffuse,
                specular,
                ..LightingOptions::default()
            };
            let expected = if ambient {
                phong.ambient
            } else if diffuse {
                phong.diffuse
            } else {
                phong.specular
            };
            assert_eq!(phong.intensity_with(&only), expected);
        }
    }

    #[test]
    fn the_shader_uses_the_same_constants() {
        let wgsl = include_str!("../shaders/phong_lighting.wgsl");
        let constant = |name: &str| -> f32 {
            let line = wgsl
                .lines()
                .find(|line| line.starts_with(&format!("const {name}: f32 = ")))
                .unwrap_or_else(|| panic!("{name} is in the WGSL"));
            line.rsplit("= ")
                .next()
                .unwrap()
                .trim_end_matches(';')
                .parse()
                .unwrap()
        };
        assert_eq!(constant("TOUCHING_DISTANCE"), TOUCHING_DISTANCE);
        assert_eq!(
            constant("MIN_ATTENUATION_DENOMINATOR"),
            MIN_ATTENUATION_DENOMINATOR
        );
    }

    #[test]
    fn eight_bit_rounding() {
        assert_eq!(to_8bit(Vec3::new(0.5, 1.5, -1.0)), [128, 255, 0]);
        assert_eq!(to_8bit(Vec3::splat(1.0 / 255.0)), [1, 1, 1]);
    }

    fn lit_diffuse(light: LightSample, position: Vec3) -> f32 {
        phong_terms(
            &full_diffuse_only(WHITE),
            &light,
            position,
            Vec3::Y,
            Vec3::Y,
        )
        .intensity()
        .x
    }

    #[test]
    fn a_directional_light_is_the_same_everywhere_and_has_no_distance_factor() {
        // D = (0, −2, 0): straight down on a floor facing up, N·L = 1 at any point.
        let light = LightSample::new(Vec3::new(0.0, 100.0, 0.0), WHITE, 0.8, true).with_kind(
            LightKind::Directional {
                direction: Vec3::new(0.0, -2.0, 0.0),
            },
        );
        for x in [-50.0, 0.0, 7.0] {
            let t = phong_terms(
                &full_diffuse_only(WHITE),
                &light,
                Vec3::new(x, 0.0, 3.0),
                Vec3::Y,
                Vec3::Y,
            );
            assert_eq!(t.l, Vec3::Y);
            assert_eq!(t.distance, None);
            assert_eq!(t.attenuation, 1.0);
            assert!(
                (t.intensity().x - 0.8).abs() < 1e-6,
                "{x}: {}",
                t.intensity().x
            );
        }
        // 45° off the normal: N·L = cos 45°.
        let slanted = light.with_kind(LightKind::Directional {
            direction: Vec3::new(-1.0, -1.0, 0.0),
        });
        assert!((lit_diffuse(slanted, Vec3::ZERO) - 0.8 * 0.5f32.sqrt()).abs() < 1e-6);
    }

    /// A spot 1 above the origin pointing straight down; the point at x = tan θ is θ off the axis.
    fn spot_at(inner_deg: f32, outer_deg: f32, theta_deg: f32) -> f32 {
        let light = LightSample::new(Vec3::Y, WHITE, 1.0, true)
            .with_attenuation(Attenuation::None)
            .with_kind(LightKind::Spot {
                direction: Vec3::NEG_Y,
                inner_deg,
                outer_deg,
            });
        let x = theta_deg.to_radians().tan();
        let t = phong_terms(
            &full_diffuse_only(WHITE),
            &light,
            Vec3::new(x, 0.0, 0.0),
            Vec3::Y,
            Vec3::Y,
        );
        t.cone.expect("a spot has a cone factor")
    }

    #[test]
    fn a_spot_is_whole_inside_its_inner_cone_soft_between_and_dark_outside() {
        assert!((spot_at(10.0, 30.0, 5.0) - 1.0).abs() < 1e-6);
        // (cos 20° − cos 30°) / (cos 10° − cos 30°), worked out by hand.
        assert!((spot_at(10.0, 30.0, 20.0) - 0.6202).abs() < 1e-3);
        assert_eq!(spot_at(10.0, 30.0, 35.0), 0.0);
        // inner = outer: a hard edge.
        assert_eq!(spot_at(20.0, 20.0, 19.5), 1.0);
        assert_eq!(spot_at(20.0, 20.0, 20.5), 0.0);
    }

    #[test]
    fn outside_a_spots_cone_only_the_ambient_term_remains() {
        let light = LightSample::new(Vec3::Y, WHITE, 3.0, true).with_kind(LightKind::Spot {
            direction: Vec3::NEG_Y,
            inner_deg: 5.0,
            outer_deg: 10.0,
        });
        let surface = SurfaceCoefficients::default();
        let t = phong_terms(&surface, &light, Vec3::new(1.0, 0.0, 0.0), Vec3::Y, Vec3::Y);
        assert_eq!(t.diffuse + t.specular, Vec3::ZERO);
        assert_eq!(t.ambient, Vec3::splat(surface.ka));
    }

    #[test]
    fn a_lights_direction_turns_with_its_rotation() {
        let kind = LightKind::Spot {
            direction: Vec3::Z,
            inner_deg: 15.0,
            outer_deg: 25.0,
        };
        let turned = kind.rotated(bevy::math::Quat::from_rotation_y(
            std::f32::consts::FRAC_PI_2,
        ));
        assert!(turned.direction().unwrap().distance(Vec3::X) < 1e-6);
        assert_eq!(
            LightKind::Point.rotated(bevy::math::Quat::IDENTITY),
            LightKind::Point
        );
    }

    #[test]
    fn a_translucent_pixel_blends_over_what_is_behind() {
        let behind = Vec3::new(0.0, 0.0, 1.0);
        assert_eq!(
            blend_over(Vec3::new(1.0, 0.0, 0.0), 0.25, behind),
            Vec3::new(0.25, 0.0, 0.75)
        );
        // The formula's value is clamped before it is blended.
        assert_eq!(
            blend_over(Vec3::splat(4.0), 0.5, Vec3::ZERO),
            Vec3::splat(0.5)
        );
    }
}
