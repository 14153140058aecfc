//! Probing the student's function (labs.md §11): the grader calls `shade` (or `vertex_color`)
//! on inputs written out to isolate one thing at a time — one term alone, one input halved, the
//! light moved along its ray, the normal made longer, the camera moved back — and holds each
//! answer to the course's formula ([`crate::lighting`]) on the same inputs. Each comparison is
//! a [`Property`]; [`super::diagnosis`] turns the failing ones into the sentences a student
//! reads.
//!
//! This module is the CPU side: the inputs ([`ProbeInput`]), the table of probes of an
//! exercise ([`probe_table`]) and the properties measured from the answers ([`properties`]).
//! The GPU side, which runs the student's own function on the table, is [`super::gpu_probe`].

use bevy::math::{Vec2, Vec3};
use serde::{Deserialize, Serialize};

use super::Exercise;
use crate::lighting::{
    LightKind, LightSample, LightingOptions, PhongTerms, SpecularModel, SurfaceCoefficients,
    phong_terms_with,
};

/// `Fragment` of the contract.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FragmentInput {
    /// `position`: the point, in world space.
    pub position: Vec3,
    /// `normal`: not unit length in general.
    pub normal: Vec3,
    /// `view_position`: the camera.
    pub view_position: Vec3,
    /// `uv`.
    pub uv: Vec2,
}

/// `Light` of the contract.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightInput {
    /// `position`.
    pub position: Vec3,
    /// `color`: Ip.
    pub color: Vec3,
    /// `ambient`: Ia.
    pub ambient: Vec3,
    /// `direction`: a spot's axis D, unit length.
    pub direction: Vec3,
    /// `cos_inner`.
    pub cos_inner: f32,
    /// `cos_outer`.
    pub cos_outer: f32,
}

/// `Material` of the contract.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialInput {
    /// `color`: C.
    pub color: Vec3,
    /// `ka`.
    pub ka: f32,
    /// `kd`.
    pub kd: f32,
    /// `ks`.
    pub ks: f32,
    /// `shininess`: n.
    pub shininess: f32,
}

/// One call of the student's function: its three arguments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProbeInput {
    /// The point.
    pub fragment: FragmentInput,
    /// The light.
    pub light: LightInput,
    /// The material.
    pub material: MaterialInput,
}

/// The number of `f32`s of one input on the GPU: eleven `vec4`s.
pub const GPU_FLOATS: usize = 44;

impl ProbeInput {
    /// The input as the probe shader reads it: eleven `vec4<f32>` (see `gpu_probe`).
    pub fn to_gpu(&self) -> [f32; GPU_FLOATS] {
        let (f, l, m) = (&self.fragment, &self.light, &self.material);
        let v4 = |v: Vec3| [v.x, v.y, v.z, 0.0];
        let rows: [[f32; 4]; 11] = [
            v4(f.position),
            v4(f.normal),
            v4(f.view_position),
            [f.uv.x, f.uv.y, 0.0, 0.0],
            v4(l.position),
            v4(l.color),
            v4(l.ambient),
            v4(l.direction),
            [l.cos_inner, l.cos_outer, 0.0, 0.0],
            v4(m.color),
            [m.ka, m.kd, m.ks, m.shininess],
        ];
        let mut out = [0.0; GPU_FLOATS];
        for (i, row) in rows.iter().enumerate() {
            out[i * 4..i * 4 + 4].copy_from_slice(row);
        }
        out
    }
}

/// The texture the probes' `texel` reads: a smooth picture that no flip of u or v, and no swap
/// of the two, leaves as it is. The probe shader's `texel` is the same expression.
pub fn probe_texel(uv: Vec2) -> Vec3 {
    Vec3::new(
        0.3 + 0.6 * uv.x,
        0.35 + 0.55 * uv.y,
        0.9 - 0.35 * uv.x - 0.25 * uv.y,
    )
}

/// [`probe_texel`] in WGSL.
pub const PROBE_TEXEL_WGSL: &str =
    "vec3(0.3 + 0.6 * uv.x, 0.35 + 0.55 * uv.y, 0.9 - 0.35 * uv.x - 0.25 * uv.y)";

/// One of the formula's terms.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Term {
    /// `Ka·Ia`.
    Ambient,
    /// `Kd·max(N·L, 0)·Ip`.
    Diffuse,
    /// `Ks·max(V·R, 0)^n·Ip`.
    Specular,
}

impl Term {
    /// The three, in the formula's order.
    pub const ALL: [Term; 3] = [Term::Ambient, Term::Diffuse, Term::Specular];

    /// Its name in ids and `--json`.
    pub fn name(self) -> &'static str {
        match self {
            Term::Ambient => "ambient",
            Term::Diffuse => "diffuse",
            Term::Specular => "specular",
        }
    }

    /// Whether `exercise` asks for it.
    pub fn asked(self, exercise: &Exercise) -> bool {
        match self {
            Term::Ambient => exercise.terms.ambient,
            Term::Diffuse => exercise.terms.diffuse,
            Term::Specular => exercise.terms.specular,
        }
    }
}

/// The course's formula for `exercise` on `input`: `I ⊙ C` before the clamp, with the
/// exercise's terms, distance factor and light kind (`C = texel(uv) ⊙ colour` when textured).
pub fn expected(exercise: &Exercise, input: &ProbeInput) -> Vec3 {
    expected_with(exercise, input, SpecularModel::Phong, exercise.textured)
}

/// [`expected`] with another specular model, and with or without the texel (for naming what
/// a student wrote instead).
pub fn expected_with(
    exercise: &Exercise,
    input: &ProbeInput,
    specular_model: SpecularModel,
    textured: bool,
) -> Vec3 {
    let options = LightingOptions {
        specular_model,
        ..exercise.terms
    };
    let (terms, color) = formula_terms(exercise, input, specular_model, textured);
    terms.intensity_with(&options) * color
}

/// The course's formula's parts for `exercise` on `input` (N, L, V, R, d, each term, …) and
/// the colour C they are multiplied by.
pub fn formula_terms(
    exercise: &Exercise,
    input: &ProbeInput,
    specular_model: SpecularModel,
    textured: bool,
) -> (PhongTerms, Vec3) {
    let (f, l, m) = (&input.fragment, &input.light, &input.material);
    let color = if textured {
        probe_texel(f.uv) * m.color
    } else {
        m.color
    };
    let surface = SurfaceCoefficients {
        color,
        ka: m.ka,
        kd: m.kd,
        ks: m.ks,
        shininess: m.shininess,
    };
    let kind = if exercise.spot {
        LightKind::Spot {
            direction: l.direction,
            inner_deg: l.cos_inner.clamp(-1.0, 1.0).acos().to_degrees(),
            outer_deg: l.cos_outer.clamp(-1.0, 1.0).acos().to_degrees(),
        }
    } else {
        LightKind::Point
    };
    let light = LightSample {
        position: l.position,
        radiance: l.color,
        ambient: l.ambient,
        attenuation: exercise.attenuation,
        kind,
    };
    let options = LightingOptions {
        specular_model,
        ..exercise.terms
    };
    let terms = phong_terms_with(
        &options,
        &surface,
        &light,
        f.position,
        f.normal,
        f.view_position - f.position,
    );
    (terms, color)
}

/// The frame the probes are built in: a surface point off the origin, its unit normal and two
/// tangents, so that no mistake hides behind an axis or a zero.
#[derive(Clone, Copy, Debug)]
struct Frame {
    point: Vec3,
    n: Vec3,
    t: Vec3,
    b: Vec3,
}

impl Frame {
    fn new() -> Self {
        let n = Vec3::new(0.1, 0.2, 1.0).normalize();
        let t = n.cross(Vec3::Y).normalize();
        let b = n.cross(t);
        Self {
            point: Vec3::new(0.4, -0.3, 0.2),
            n,
            t,
            b,
        }
    }

    /// The unit vector `degrees` from the normal towards the tangent `t`.
    fn towards_t(&self, degrees: f32) -> Vec3 {
        let a = degrees.to_radians();
        a.cos() * self.n + a.sin() * self.t
    }
}

/// The base probe's shininess `n`.
pub const SHININESS: f32 = 10.0;
/// The base probe's numbers.
const LIGHT_DEG: f32 = 35.0;
const DISTANCE: f32 = 2.0;
const VIEW_OFF_R_DEG: f32 = 12.0;
const SPOT_INNER_DEG: f32 = 12.0;
const SPOT_OUTER_DEG: f32 = 24.0;
/// The angle from R at which the highlight's fall-off is measured (small: a steep highlight
/// is still measurable there).
pub const FALLOFF_DEG: f32 = 10.0;

/// The base input of `exercise`: the light 35° off the normal at distance 2, the camera 12°
/// off the mirror direction, every value of the answer below 1 (so that a file that clamps its
/// own result is measured alike), `Ia ≠ Ip` in every channel.
pub fn base_input(exercise: &Exercise) -> ProbeInput {
    let frame = Frame::new();
    let l = frame.towards_t(LIGHT_DEG);
    let r = frame.towards_t(-LIGHT_DEG);
    let v = (VIEW_OFF_R_DEG.to_radians().cos() * r + VIEW_OFF_R_DEG.to_radians().sin() * frame.b)
        .normalize();
    let falloff = if exercise.attenuation == crate::lighting::Attenuation::None {
        1.0
    } else {
        DISTANCE
    };
    ProbeInput {
        fragment: FragmentInput {
            position: frame.point,
            normal: frame.n,
            view_position: frame.point + 3.0 * v,
            uv: Vec2::new(0.2, 0.7),
        },
        light: LightInput {
            position: frame.point + DISTANCE * l,
            color: Vec3::new(0.8, 0.7, 0.6) * falloff,
            ambient: Vec3::new(0.55, 0.7, 0.45),
            direction: -l,
            cos_inner: SPOT_INNER_DEG.to_radians().cos(),
            cos_outer: SPOT_OUTER_DEG.to_radians().cos(),
        },
        material: MaterialInput {
            color: Vec3::new(0.9, 0.62, 0.4),
            ka: 0.35,
            kd: 0.6,
            ks: 0.45,
            shininess: SHININESS,
        },
    }
}

/// `input` with only `term`'s coefficient left (the other two at 0).
pub fn only(term: Term, input: &ProbeInput) -> ProbeInput {
    let mut out = *input;
    let m = &mut out.material;
    (m.ka, m.kd, m.ks) = match term {
        Term::Ambient => (m.ka, 0.0, 0.0),
        Term::Diffuse => (0.0, m.kd, 0.0),
        Term::Specular => (0.0, 0.0, m.ks),
    };
    out
}

/// One input of the formula that a probe halves, to see which terms follow it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    /// `material.ka`.
    Ka,
    /// `material.kd`.
    Kd,
    /// `material.ks`.
    Ks,
    /// `light.ambient`.
    Ia,
    /// `light.color`.
    Ip,
    /// `material.color`'s red channel alone.
    ColorRed,
}

impl Input {
    /// Every input a probe halves.
    pub const ALL: [Input; 6] = [
        Input::Ka,
        Input::Kd,
        Input::Ks,
        Input::Ia,
        Input::Ip,
        Input::ColorRed,
    ];

    /// Its name in property ids.
    pub fn name(self) -> &'static str {
        match self {
            Input::Ka => "ka",
            Input::Kd => "kd",
            Input::Ks => "ks",
            Input::Ia => "ia",
            Input::Ip => "ip",
            Input::ColorRed => "color",
        }
    }

    /// `input` with this one halved.
    fn halved(self, input: &ProbeInput) -> ProbeInput {
        let mut out = *input;
        match self {
            Input::Ka => out.material.ka *= 0.5,
            Input::Kd => out.material.kd *= 0.5,
            Input::Ks => out.material.ks *= 0.5,
            Input::Ia => out.light.ambient *= 0.5,
            Input::Ip => out.light.color *= 0.5,
            Input::ColorRed => out.material.color.x *= 0.5,
        }
        out
    }

    /// Whether halving it changes `term`'s value for the course's formula at all (the
    /// coefficient of another term does not: it is 0 in a term-alone probe).
    fn matters_for(self, term: Term) -> bool {
        !matches!(
            (self, term),
            (Input::Kd | Input::Ks, Term::Ambient)
                | (Input::Ka | Input::Ks, Term::Diffuse)
                | (Input::Ka | Input::Kd, Term::Specular)
        )
    }
}

/// The probes of an exercise by name: the inputs in one table (one GPU call), each under the
/// name a property reads it by.
#[derive(Clone, Debug, Default)]
pub struct ProbeTable {
    /// `(name, input)` in order.
    pub entries: Vec<(String, ProbeInput)>,
}

impl ProbeTable {
    fn add(&mut self, name: impl Into<String>, input: ProbeInput) {
        self.entries.push((name.into(), input));
    }

    /// The inputs alone, in order.
    pub fn inputs(&self) -> Vec<ProbeInput> {
        self.entries.iter().map(|(_, input)| *input).collect()
    }

    fn index(&self, name: &str) -> Option<usize> {
        self.entries.iter().position(|(n, _)| n == name)
    }
}

/// Moves the light along its ray from the point to `factor` times its distance.
fn light_at_distance(input: &ProbeInput, factor: f32) -> ProbeInput {
    let mut out = *input;
    let p = input.fragment.position;
    out.light.position = p + (input.light.position - p) * factor;
    out
}

/// The light at `degrees` from the normal, at the same distance.
fn light_at_angle(input: &ProbeInput, degrees: f32) -> ProbeInput {
    let frame = Frame::new();
    let mut out = *input;
    let d = (input.light.position - input.fragment.position).length();
    out.light.position = input.fragment.position + d * frame.towards_t(degrees);
    if (input.light.direction + (input.light.position - input.fragment.position).normalize())
        .length()
        < 1e-4
    {
        // A spot aimed at the point stays aimed at it.
        out.light.direction = -frame.towards_t(degrees);
    }
    out
}

/// The camera looking along `direction` (unit) from the point, 3 away.
fn view_along(input: &ProbeInput, direction: Vec3) -> ProbeInput {
    let mut out = *input;
    out.fragment.view_position = input.fragment.position + 3.0 * direction;
    out
}

/// The mirror direction R of the base light.
fn mirror() -> Vec3 {
    Frame::new().towards_t(-LIGHT_DEG)
}

/// The camera `degrees` away from R (towards the second tangent).
fn view_off_mirror(input: &ProbeInput, degrees: f32) -> ProbeInput {
    let (r, b) = (mirror(), Frame::new().b);
    let a = degrees.to_radians();
    view_along(input, (a.cos() * r + a.sin() * b).normalize())
}

/// The spot's axis turned `degrees` away from the line to the point (cos θ = cos(degrees)).
fn spot_turned(input: &ProbeInput, degrees: f32) -> ProbeInput {
    let frame = Frame::new();
    let to_point = (input.fragment.position - input.light.position).normalize();
    let aside = to_point.cross(frame.b).normalize();
    let a = degrees.to_radians();
    let mut out = *input;
    out.light.direction = (a.cos() * to_point + a.sin() * aside).normalize();
    out
}

/// The angle θ at which the cone factor is `f` (between the inner and the outer angle).
fn cone_angle(f: f32) -> f32 {
    let (ci, co) = (
        SPOT_INNER_DEG.to_radians().cos(),
        SPOT_OUTER_DEG.to_radians().cos(),
    );
    (co + f * (ci - co)).acos().to_degrees()
}

/// The camera's angles from the normal (towards the light's side, +) swept for the highlight.
pub const SCAN_DEG: [i32; 17] = [
    -80, -70, -60, -50, -40, -35, -30, -20, -10, 0, 10, 20, 35, 50, 60, 70, 80,
];

/// The spot's cone fractions probed between the two angles.
pub const CONE_STEPS: [f32; 2] = [0.25, 0.75];

/// Every probe of `exercise`.
pub fn probe_table(exercise: &Exercise) -> ProbeTable {
    let base = base_input(exercise);
    let mut table = ProbeTable::default();
    table.add("base", base);
    for term in Term::ALL {
        let t = term.name();
        let alone = only(term, &base);
        table.add(t, alone);
        for input in Input::ALL {
            table.add(format!("{t}.half.{}", input.name()), input.halved(&alone));
        }
        table.add(format!("{t}.far"), light_at_distance(&alone, 2.0));
        let mut longer = alone;
        longer.fragment.normal *= 2.5;
        table.add(format!("{t}.long_normal"), longer);
        let mut back = alone;
        back.fragment.view_position = alone.fragment.position
            + (alone.fragment.view_position - alone.fragment.position) * 2.0;
        table.add(format!("{t}.camera_back"), back);
        let moved = |offset: Vec3| {
            let mut moved = alone;
            moved.fragment.position += offset;
            moved.fragment.view_position += offset;
            moved.light.position += offset;
            moved
        };
        table.add(format!("{t}.moved"), moved(Vec3::new(4.0, -3.0, 5.0)));
        // The camera at the world origin: where a direction taken from the origin (as in view
        // space) happens to be right.
        table.add(
            format!("{t}.camera_at_origin"),
            moved(-alone.fragment.view_position),
        );
        table.add(format!("{t}.near"), light_at_distance(&alone, 0.5));
        // The light closer than 1 (d = 0.5), dimmer so that the answer stays below 1: where
        // a `min(1/d, 1)` differs from 1/d.
        let mut close = light_at_distance(&alone, 0.25);
        close.light.color *= 0.25;
        table.add(format!("{t}.close"), close);
        if !exercise.spot {
            let mut other = alone;
            other.light.direction = Vec3::new(0.6, -0.64, 0.48);
            other.light.cos_inner = 0.3;
            other.light.cos_outer = 0.1;
            table.add(format!("{t}.spot_inputs"), other);
        }
        if exercise.textured {
            let mut elsewhere = alone;
            elsewhere.fragment.uv = Vec2::new(0.75, 0.3);
            table.add(format!("{t}.uv2"), elsewhere);
        }
    }
    let diffuse = only(Term::Diffuse, &base);
    table.add("diffuse.angle60", light_at_angle(&diffuse, 60.0));
    table.add("diffuse.behind", light_at_angle(&diffuse, 127.0));
    let specular = only(Term::Specular, &base);
    table.add("specular.peak", view_off_mirror(&specular, 0.0));
    table.add("specular.off", view_off_mirror(&specular, FALLOFF_DEG));
    let mut blunt = specular;
    blunt.material.shininess *= 0.5;
    table.add("specular.peak_half_n", view_off_mirror(&blunt, 0.0));
    table.add("specular.off_half_n", view_off_mirror(&blunt, FALLOFF_DEG));
    // V 115° from R, still above the surface: V·R = −0.42; n = 1, so that a missing max
    // shows as a plain negative number (a power of it would be tiny).
    let mut behind = view_along(&specular, Frame::new().towards_t(115.0 - LIGHT_DEG));
    behind.material.shininess = 1.0;
    table.add("specular.behind", behind);
    // The light behind the surface and the camera on its mirror direction (below the surface:
    // the probe's inputs need not be a scene's): V·R = 1 where N·L < 0, and the formula's
    // specular term does not ask for N·L > 0.
    let light_behind = light_at_angle(&specular, 127.0);
    let to_light = (light_behind.light.position - light_behind.fragment.position).normalize();
    let r = 2.0 * Frame::new().n.dot(to_light) * Frame::new().n - to_light;
    table.add("specular.light_behind", view_along(&light_behind, r));
    // A blunt highlight, n = 2, 30° off R: where a shininess held at 4 or more differs.
    let mut low = specular;
    low.material.shininess = 2.0;
    table.add("specular.low_shininess", view_off_mirror(&low, 30.0));
    // Light enough for I > 1 (the answer is compared after the app's clamp): where a clamp of
    // I before × C differs from the clamp of I ⊙ C.
    let mut bright = base;
    bright.light.color *= 3.0;
    table.add("bright", bright);
    // Every coefficient 0: nothing is left.
    let mut none = base;
    (none.material.ka, none.material.kd, none.material.ks) = (0.0, 0.0, 0.0);
    table.add("none", none);
    table.add("none.angle60", light_at_angle(&none, 60.0));
    // The camera swept through the plane of N and L: where the highlight is brightest.
    for degrees in SCAN_DEG {
        let v = Frame::new().towards_t(degrees as f32);
        table.add(format!("specular.scan.{degrees}"), view_along(&specular, v));
    }
    if exercise.spot {
        for term in [Term::Ambient, Term::Diffuse] {
            let alone = only(term, &base);
            let t = term.name();
            table.add(
                format!("{t}.cone_inside"),
                spot_turned(&alone, SPOT_INNER_DEG * 0.5),
            );
            table.add(
                format!("{t}.cone_outside"),
                spot_turned(&alone, SPOT_OUTER_DEG + 6.0),
            );
            for f in CONE_STEPS {
                table.add(format!("{t}.cone_{f}"), spot_turned(&alone, cone_angle(f)));
            }
            table.add(format!("{t}.cone_away"), spot_turned(&alone, 180.0));
        }
        let specular = only(Term::Specular, &base);
        table.add(
            "specular.cone_outside",
            spot_turned(&specular, SPOT_OUTER_DEG + 6.0),
        );
        {}
    }
    table
}

/// One property of the formula, measured on the student's function.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Property {
    /// Its name: `diffuse.follows.ip`, `specular.distance`, …
    pub id: String,
    /// The part of the formula it is about: `ambient`, `diffuse`, `specular`, `distance`,
    /// `cone`, `texture` or `formula`.
    pub term: String,
    /// Whether the student's function has it.
    pub pass: bool,
    /// What the student's function gave (a value's channels, a ratio, an exponent; `null`
    /// in JSON for what is not a number).
    #[serde(with = "numbers")]
    pub yours: Vec<f32>,
    /// What the course's formula gives.
    #[serde(with = "numbers")]
    pub expected: Vec<f32>,
    /// The sentence for the student (filled by the diagnosis when it fails).
    pub message: String,
}

/// Numbers in JSON, NaN and ±∞ as `null` (JSON has no such numbers) and back as NaN.
mod numbers {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer>(values: &[f32], serializer: S) -> Result<S::Ok, S::Error> {
        let values: Vec<Option<f32>> = values.iter().map(|v| v.is_finite().then_some(*v)).collect();
        values.serialize(serializer)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Vec<f32>, D::Error> {
        let values = Vec::<Option<f32>>::deserialize(deserializer)?;
        Ok(values.into_iter().map(|v| v.unwrap_or(f32::NAN)).collect())
    }
}

/// `a` and `b` agree to rounding: 0.5 % and 5·10⁻⁴ (the GPU's `pow` and `normalize` are not
/// the CPU's to the last bit).
pub fn close(a: f32, b: f32) -> bool {
    (a - b).abs() <= 0.005 * a.abs().max(b.abs()) + 5e-4
}

fn close3(a: Vec3, b: Vec3) -> bool {
    close(a.x, b.x) && close(a.y, b.y) && close(a.z, b.z)
}

/// Whether the student's answer `yours` to a probe is the formula's `expected`: to rounding,
/// and where the formula's answer is beyond 0…1, after the app's clamp (a file may clamp its
/// own result, as the pixel is clamped anyway).
pub fn agrees(yours: Vec3, expected: Vec3) -> bool {
    if !finite3(yours) {
        return false;
    }
    let in_range = expected.min_element() >= 0.0 && expected.max_element() <= 1.0;
    if in_range {
        close3(yours, expected)
    } else {
        close3(
            yours.clamp(Vec3::ZERO, Vec3::ONE),
            expected.clamp(Vec3::ZERO, Vec3::ONE),
        )
    }
}

fn finite3(v: Vec3) -> bool {
    v.is_finite()
}

fn arr(v: Vec3) -> Vec<f32> {
    vec![v.x, v.y, v.z]
}

/// The answers of one run of the table: the student's and the course's, by probe name.
pub struct Answers<'a> {
    table: &'a ProbeTable,
    yours: &'a [Vec3],
    expected: Vec<Vec3>,
}

impl<'a> Answers<'a> {
    /// The student's answers `yours` (one per entry of `table`) beside the formula's.
    pub fn new(exercise: &Exercise, table: &'a ProbeTable, yours: &'a [Vec3]) -> Self {
        let expected = table
            .entries
            .iter()
            .map(|(_, input)| expected(exercise, input))
            .collect();
        Self {
            table,
            yours,
            expected,
        }
    }

    /// The student's and the course's answer to probe `name`.
    pub fn get(&self, name: &str) -> Option<(Vec3, Vec3)> {
        let i = self.table.index(name)?;
        Some((*self.yours.get(i)?, self.expected[i]))
    }

    /// The input of probe `name`.
    pub fn input(&self, name: &str) -> Option<ProbeInput> {
        self.table.index(name).map(|i| self.table.entries[i].1)
    }

    /// The student's and the course's answer to every probe, in the table's order.
    pub fn pairs(&self) -> impl Iterator<Item = (Vec3, Vec3)> + '_ {
        self.yours
            .iter()
            .copied()
            .zip(self.expected.iter().copied())
    }

    /// The probes whose answer is not a number.
    pub fn not_finite(&self) -> Vec<String> {
        self.table
            .entries
            .iter()
            .zip(self.yours)
            .filter(|(_, y)| !finite3(**y))
            .map(|((name, _), _)| name.clone())
            .collect()
    }

    /// Whether every answer is black.
    pub fn all_black(&self) -> bool {
        self.yours.iter().all(|y| *y == Vec3::ZERO)
    }
}

/// A term's value too small to measure a ratio or an exponent on.
const TINY: f32 = 1e-4;

fn property(id: String, term: &str, pass: bool, yours: Vec<f32>, expected: Vec<f32>) -> Property {
    Property {
        id,
        term: term.into(),
        pass,
        yours,
        expected,
        message: String::new(),
    }
}

/// Every property of `exercise` measured from `answers`, the most basic first. A property that
/// cannot be measured (the term is black or not a number there) is left out: the property that
/// says so explains it.
pub fn properties(exercise: &Exercise, answers: &Answers) -> Vec<Property> {
    let mut out = Vec::new();
    for term in Term::ALL {
        term_properties(exercise, answers, term, &mut out);
    }
    diffuse_properties(answers, &mut out);
    if exercise.terms.specular {
        specular_properties(answers, &mut out);
    }
    if exercise.spot {
        cone_properties(answers, &mut out);
    }
    for (id, term, probe) in [
        ("specular.light_behind", "specular", "specular.light_behind"),
        (
            "specular.low_shininess",
            "specular",
            "specular.low_shininess",
        ),
        ("formula.bright", "formula", "bright"),
    ] {
        let asked = exercise.terms.specular || term == "formula";
        if asked && let Some((y, e)) = answers.get(probe) {
            // As the pixel has them: the bright probe is compared after the clamp.
            let shown = |v: Vec3| arr(v.clamp(Vec3::ZERO, Vec3::ONE));
            let (ys, es) = if term == "formula" {
                (shown(y), shown(e))
            } else {
                (arr(y), arr(e))
            };
            out.push(property(id.into(), term, agrees(y, e), ys, es));
        }
    }
    // A probe that disagrees where every property holds is said as it is.
    if out.iter().all(|p| p.pass) {
        for ((name, _), (y, e)) in answers.table.entries.iter().zip(answers.pairs()) {
            if !agrees(y, e) {
                let term = name.split('.').next().unwrap_or("formula");
                let term = if Term::ALL.iter().any(|t| t.name() == term) {
                    term
                } else {
                    "formula"
                };
                out.push(property(
                    format!("probe.{name}"),
                    term,
                    false,
                    arr(y),
                    arr(e),
                ));
            }
        }
    }
    if let Some((y, e)) = answers.get("none") {
        out.insert(
            0,
            property(
                "coefficients.zero".into(),
                "formula",
                finite3(y) && close3(y, e),
                arr(y),
                arr(e),
            ),
        );
    }
    out
}

/// The properties of one term alone: there (or not), its value, what it follows, how it falls
/// off with d, what must not change it.
fn term_properties(exercise: &Exercise, answers: &Answers, term: Term, out: &mut Vec<Property>) {
    let t = term.name();
    let Some((y0, e0)) = answers.get(t) else {
        return;
    };
    if !term.asked(exercise) {
        out.push(property(
            format!("{t}.absent"),
            t,
            finite3(y0) && y0.abs().max_element() <= TINY,
            arr(y0),
            arr(e0),
        ));
        return;
    }
    if !finite3(y0) {
        return;
    }
    let present = y0.abs().max_element() > TINY;
    out.push(property(
        format!("{t}.present"),
        t,
        present,
        arr(y0),
        arr(e0),
    ));
    out.push(property(
        format!("{t}.value"),
        t,
        close3(y0, e0),
        arr(y0),
        arr(e0),
    ));
    if !present {
        return;
    }
    for input in Input::ALL.into_iter().filter(|i| i.matters_for(term)) {
        if let Some(p) = ratio_property(
            answers,
            t,
            &format!("{t}.follows.{}", input.name()),
            &format!("{t}.half.{}", input.name()),
        ) {
            out.push(p);
        }
    }
    if let Some(p) = distance_property(answers, t) {
        out.push(p);
    }
    let invariant = |name: &str| format!("{t}.{name}");
    for (id, probe) in [
        ("normal_length", "long_normal"),
        ("camera_distance", "camera_back"),
        ("moved", "moved"),
        ("spot_inputs", "spot_inputs"),
        ("nearer", "near"),
        ("near_light", "close"),
    ] {
        if let Some(p) = ratio_property(answers, t, &invariant(id), &invariant(probe)) {
            out.push(p);
        }
    }
    if exercise.textured {
        for probe in [t.to_string(), format!("{t}.uv2")] {
            let Some((y, e)) = answers.get(&probe) else {
                continue;
            };
            out.push(property(
                format!("texture.{probe}"),
                "texture",
                close3(y, e),
                arr(y),
                arr(e),
            ));
        }
    }
}

/// How much of the term alone is left on probe `probe`, against the formula: a ratio per
/// channel (a channel the formula leaves black is skipped).
fn ratio_property(answers: &Answers, term: &str, id: &str, probe: &str) -> Option<Property> {
    let (y0, e0) = answers.get(term)?;
    let (y1, e1) = answers.get(probe)?;
    if !finite3(y0) {
        return None;
    }
    if !finite3(y1) {
        return Some(property(id.into(), term, false, arr(y1), arr(e1)));
    }
    let mut yours = Vec::new();
    let mut expected = Vec::new();
    for c in 0..3 {
        if e0[c].abs() <= TINY || y0[c].abs() <= TINY {
            continue;
        }
        yours.push(y1[c] / y0[c]);
        expected.push(e1[c] / e0[c]);
    }
    if yours.is_empty() {
        return None;
    }
    let pass = yours
        .iter()
        .zip(&expected)
        .all(|(y, e)| (y - e).abs() <= 0.003 + 0.003 * e.abs());
    Some(property(id.into(), term, pass, yours, expected))
}

/// The exponent of `d` in a term: the light moved to twice its distance along the same ray.
fn distance_property(answers: &Answers, term: &str) -> Option<Property> {
    let exponent = |near: Vec3, far: Vec3| {
        let c = if near.x.abs() >= near.y.abs() { 0 } else { 1 };
        (far[c] / near[c]).log2()
    };
    let (y0, e0) = answers.get(term)?;
    let (y1, e1) = answers.get(&format!("{term}.far"))?;
    if !finite3(y1) || y0.max_element() <= TINY || y1.max_element() <= TINY {
        return None;
    }
    let (y, e) = (exponent(y0, y1), exponent(e0, e1));
    Some(property(
        format!("{term}.distance"),
        "distance",
        (y - e).abs() < 0.05,
        vec![y],
        vec![e],
    ))
}

/// The diffuse term's own: it follows N·L as the light goes round, and is black behind.
fn diffuse_properties(answers: &Answers, out: &mut Vec<Property>) {
    // Exercise 1 has no diffuse term to follow N·L.
    if answers
        .get("diffuse")
        .is_none_or(|(_, e)| e.max_element() <= TINY)
    {
        return;
    }
    if let Some(p) = ratio_property(answers, "diffuse", "diffuse.cosine", "diffuse.angle60") {
        out.push(p);
    }
    if let Some((y, e)) = answers.get("diffuse.behind") {
        out.push(property(
            "diffuse.behind".into(),
            "diffuse",
            finite3(y) && close3(y, e),
            arr(y),
            arr(e),
        ));
    }
}

/// The specular term's own: its peak where V = R, its exponent (at n and n/2), and nothing where
/// V·R < 0.
fn specular_properties(answers: &Answers, out: &mut Vec<Property>) {
    if let Some((y, e)) = answers.get("specular.peak") {
        out.push(property(
            "specular.peak".into(),
            "specular",
            finite3(y) && close3(y, e),
            arr(y),
            arr(e),
        ));
    }
    let exponent = |peak: &str, off: &str| {
        let (yp, ep) = answers.get(peak)?;
        let (yo, eo) = answers.get(off)?;
        let cos = FALLOFF_DEG.to_radians().cos().ln();
        let m = |p: Vec3, o: Vec3| (o.x / p.x).ln() / cos;
        let measurable = yp.x > TINY && yo.x > TINY && finite3(yp) && finite3(yo);
        measurable.then(|| (m(yp, yo), m(ep, eo)))
    };
    if let (Some((y1, e1)), Some((y2, e2))) = (
        exponent("specular.peak", "specular.off"),
        exponent("specular.peak_half_n", "specular.off_half_n"),
    ) {
        let pass = (y1 - e1).abs() < 0.03 * e1 && (y2 - e2).abs() < 0.03 * e2;
        out.push(property(
            "specular.exponent".into(),
            "specular",
            pass,
            vec![y1, y2],
            vec![e1, e2],
        ));
    }
    let brightest = |of: &dyn Fn(&str) -> Option<f32>| {
        let mut best: Option<(i32, f32)> = None;
        for degrees in SCAN_DEG {
            let value = of(&format!("specular.scan.{degrees}"))?;
            if !value.is_finite() {
                return None;
            }
            if best.is_none_or(|(_, b)| value > b) {
                best = Some((degrees, value));
            }
        }
        best.filter(|(_, b)| *b > TINY).map(|(d, _)| d as f32)
    };
    let yours = brightest(&|name| answers.get(name).map(|(y, _)| y.x));
    let expected = brightest(&|name| answers.get(name).map(|(_, e)| e.x));
    // A highlight that does not change with the camera has no brightest angle: said as such,
    // not as its first sample.
    let swept: Vec<f32> = SCAN_DEG
        .iter()
        .filter_map(|d| answers.get(&format!("specular.scan.{d}")).map(|(y, _)| y.x))
        .collect();
    let (low, high) = swept
        .iter()
        .fold((f32::MAX, f32::MIN), |(l, h), v| (l.min(*v), h.max(*v)));
    if let (Some(e), true) = (expected, high > TINY && high - low <= 1e-3 * high) {
        out.push(property(
            "specular.camera_blind".into(),
            "specular",
            false,
            vec![high],
            vec![e],
        ));
    } else if let (Some(y), Some(e)) = (yours, expected) {
        out.push(property(
            "specular.direction".into(),
            "specular",
            y == e,
            vec![y],
            vec![e],
        ));
    }
    if let Some((y, e)) = answers.get("specular.behind") {
        out.push(property(
            "specular.behind".into(),
            "specular",
            finite3(y) && close3(y, e),
            arr(y),
            arr(e),
        ));
    }
}

/// The spot's cone on the diffuse term (1 inside, 0 outside, the linear step between) and none
/// on the ambient term.
fn cone_properties(answers: &Answers, out: &mut Vec<Property>) {
    // The light against its own on the spot's axis (factor 1 there), so that a mistake
    // elsewhere in the term cancels out.
    let factor = |probe: &str| {
        let (y0, e0) = answers.get("diffuse")?;
        let (y, e) = answers.get(probe)?;
        (y0.x.abs() > TINY && finite3(y)).then(|| (y.x / y0.x, e.x / e0.x))
    };
    let mut steps = vec![("inside", "diffuse.cone_inside".to_string())];
    steps.push(("outside", "diffuse.cone_outside".into()));
    steps.push(("away", "diffuse.cone_away".into()));
    for f in CONE_STEPS {
        steps.push(("between", format!("diffuse.cone_{f}")));
    }
    let mut between = (Vec::new(), Vec::new());
    for (kind, probe) in steps {
        let Some((y, e)) = factor(&probe) else {
            continue;
        };
        if kind == "between" {
            between.0.push(y);
            between.1.push(e);
            continue;
        }
        out.push(property(
            format!("cone.{kind}"),
            "cone",
            (y - e).abs() < 0.02,
            vec![y],
            vec![e],
        ));
    }
    if !between.0.is_empty() {
        let pass = between
            .0
            .iter()
            .zip(&between.1)
            .all(|(y, e)| (y - e).abs() < 0.02);
        out.push(property(
            "cone.between".into(),
            "cone",
            pass,
            between.0,
            between.1,
        ));
    }
    if let Some(p) = ratio_property(answers, "ambient", "ambient.cone", "ambient.cone_outside") {
        out.push(p);
    }
    if let Some((y, e)) = answers.get("specular.cone_outside") {
        out.push(property(
            "cone.specular".into(),
            "cone",
            finite3(y) && close3(y, e),
            arr(y),
            arr(e),
        ));
    }
}

/// [`expected`] with Blinn's specular term `max(N·H, 0)^n` (to recognise it in an answer).
pub fn expected_blinn(exercise: &Exercise, input: &ProbeInput) -> Vec3 {
    expected_with(
        exercise,
        input,
        SpecularModel::BlinnPhong,
        exercise.textured,
    )
}
