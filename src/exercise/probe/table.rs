//! The probes (labs.md §11): each one input of the student's function, made to isolate one
//! thing — a term alone, one input halved, the light moved along its ray, the normal made
//! longer, the camera moved back — and named by a [`Probe`].

use bevy::math::{Vec2, Vec3};

use super::{
    Exercise, Term,
    input::{FragmentInput, LightInput, MaterialInput, ProbeInput},
};

/// One probe of the table. Each is read by the [`PropertyId`](super::PropertyId) that
/// [`Probe::read_by`] names (a test holds that the property does read it).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Probe {
    /// The base input: every term on.
    Base,
    /// The base with `term`'s coefficient alone.
    Alone(Term),
    /// `term` alone with one input halved.
    Half(Term, Input),
    /// `term` alone with the light at twice its distance, along the same ray.
    Far(Term),
    /// `term` alone with one change that the formula's answer follows in a known way.
    Changed(Term, Change),
    /// `term` alone read at another `uv`.
    Uv2(Term),
    /// The diffuse term with the light 60° from the normal.
    DiffuseAngle60,
    /// The diffuse term with the light behind the surface.
    DiffuseBehind,
    /// The specular term with the camera on R.
    SpecularPeak,
    /// The specular term with the camera [`FALLOFF_DEG`] from R.
    SpecularOff,
    /// [`Probe::SpecularPeak`] at half the shininess.
    SpecularPeakHalfN,
    /// [`Probe::SpecularOff`] at half the shininess.
    SpecularOffHalfN,
    /// The specular term with V·R < 0, n = 1.
    SpecularBehind,
    /// The specular term with the light behind the surface and the camera on R.
    SpecularLightBehind,
    /// The specular term at n = 2, 30° off R.
    SpecularLowShininess,
    /// The camera `degrees` from the normal, swept through the plane of N and L.
    SpecularScan(i32),
    /// The base with the light bright enough for I > 1.
    Bright,
    /// Every coefficient 0.
    NoCoefficients,
    /// Every coefficient 0, the light 60° from the normal.
    NoCoefficientsAngle60,
    /// `term` alone with the spot turned so the point is inside its inner angle.
    ConeInside(Term),
    /// `term` alone with the point outside the spot's outer angle.
    ConeOutside(Term),
    /// `term` alone with the cone factor at [`CONE_STEPS`]`[step]`.
    ConeStep(Term, usize),
    /// `term` alone with the spot turned away from the point.
    ConeAway(Term),
}

/// A change of a term-alone probe whose effect the formula knows: nothing, or 1/d's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Change {
    /// The normal 2.5 times as long.
    LongNormal,
    /// The camera twice as far, on the same ray.
    CameraBack,
    /// The point, the camera and the light moved together.
    Moved,
    /// Everything moved so the camera is at the world origin.
    CameraAtOrigin,
    /// The light at half its distance.
    Near,
    /// The light at a quarter of its distance (d < 1), dimmer.
    Close,
    /// A point light given a spot's inputs (which it must not read).
    SpotInputs,
}

impl Change {
    /// Every change.
    pub const ALL: [Change; 7] = [
        Change::LongNormal,
        Change::CameraBack,
        Change::Moved,
        Change::CameraAtOrigin,
        Change::Near,
        Change::Close,
        Change::SpotInputs,
    ];

    /// Its name in a probe's name.
    pub fn probe_name(self) -> &'static str {
        match self {
            Change::LongNormal => "long_normal",
            Change::CameraBack => "camera_back",
            Change::Moved => "moved",
            Change::CameraAtOrigin => "camera_at_origin",
            Change::Near => "near",
            Change::Close => "close",
            Change::SpotInputs => "spot_inputs",
        }
    }

    /// Its name in a property's id.
    pub fn property_name(self) -> &'static str {
        match self {
            Change::LongNormal => "normal_length",
            Change::CameraBack => "camera_distance",
            Change::Moved => "moved",
            Change::CameraAtOrigin => "camera_at_origin",
            Change::Near => "nearer",
            Change::Close => "near_light",
            Change::SpotInputs => "spot_inputs",
        }
    }

    /// `alone` with this change.
    fn applied(self, alone: &ProbeInput) -> ProbeInput {
        let moved = |offset: Vec3| {
            let mut moved = *alone;
            moved.fragment.position += offset;
            moved.fragment.view_position += offset;
            moved.light.position += offset;
            moved
        };
        match self {
            Change::LongNormal => {
                let mut longer = *alone;
                longer.fragment.normal *= 2.5;
                longer
            }
            Change::CameraBack => {
                let (p, v) = (alone.fragment.position, alone.fragment.view_position);
                let mut back = *alone;
                back.fragment.view_position = p + (v - p) * 2.0;
                back
            }
            Change::Moved => moved(Vec3::new(4.0, -3.0, 5.0)),
            // Where a direction taken from the origin (as in view space) happens to be right.
            Change::CameraAtOrigin => moved(-alone.fragment.view_position),
            Change::Near => light_at_distance(alone, 0.5),
            // d = 0.5, dimmer so the answer stays below 1: where `min(1/d, 1)` differs.
            Change::Close => {
                let mut close = light_at_distance(alone, 0.25);
                close.light.color *= 0.25;
                close
            }
            Change::SpotInputs => {
                let mut other = *alone;
                other.light.direction = Vec3::new(0.6, -0.64, 0.48);
                other.light.cos_inner = 0.3;
                other.light.cos_outer = 0.1;
                other
            }
        }
    }
}

impl Probe {
    /// The term whose coefficient alone it keeps, if any.
    pub fn term(self) -> Option<Term> {
        use Probe::*;
        match self {
            Alone(t) | Half(t, _) | Far(t) | Changed(t, _) | Uv2(t) => Some(t),
            ConeInside(t) | ConeOutside(t) | ConeStep(t, _) | ConeAway(t) => Some(t),
            DiffuseAngle60 | DiffuseBehind => Some(Term::Diffuse),
            SpecularPeak | SpecularOff | SpecularPeakHalfN | SpecularOffHalfN => {
                Some(Term::Specular)
            }
            SpecularBehind | SpecularLightBehind | SpecularLowShininess | SpecularScan(_) => {
                Some(Term::Specular)
            }
            Base | Bright | NoCoefficients | NoCoefficientsAngle60 => None,
        }
    }

    /// Its name, as `--json` and the fallback property say it: `diffuse.half.kd`, …
    pub fn name(self) -> String {
        use Probe::*;
        let t = |t: Term| t.name();
        match self {
            Base => "base".into(),
            Alone(term) => t(term).into(),
            Half(term, input) => format!("{}.half.{}", t(term), input.name()),
            Far(term) => format!("{}.far", t(term)),
            Changed(term, change) => format!("{}.{}", t(term), change.probe_name()),
            Uv2(term) => format!("{}.uv2", t(term)),
            DiffuseAngle60 => "diffuse.angle60".into(),
            DiffuseBehind => "diffuse.behind".into(),
            SpecularPeak => "specular.peak".into(),
            SpecularOff => "specular.off".into(),
            SpecularPeakHalfN => "specular.peak_half_n".into(),
            SpecularOffHalfN => "specular.off_half_n".into(),
            SpecularBehind => "specular.behind".into(),
            SpecularLightBehind => "specular.light_behind".into(),
            SpecularLowShininess => "specular.low_shininess".into(),
            SpecularScan(degrees) => format!("specular.scan.{degrees}"),
            Bright => "bright".into(),
            NoCoefficients => "none".into(),
            NoCoefficientsAngle60 => "none.angle60".into(),
            ConeInside(term) => format!("{}.cone_inside", t(term)),
            ConeOutside(term) => format!("{}.cone_outside", t(term)),
            ConeStep(term, step) => format!("{}.cone_{}", t(term), CONE_STEPS[step]),
            ConeAway(term) => format!("{}.cone_away", t(term)),
        }
    }
}

/// The probes of an exercise: the inputs in one table (one GPU call), each with its name.
#[derive(Clone, Debug, Default)]
pub struct ProbeTable {
    /// `(probe, input)` in order.
    pub entries: Vec<(Probe, ProbeInput)>,
}

impl ProbeTable {
    fn add(&mut self, probe: Probe, input: ProbeInput) {
        self.entries.push((probe, input));
    }

    /// The inputs alone, in order.
    pub fn inputs(&self) -> Vec<ProbeInput> {
        self.entries.iter().map(|(_, input)| *input).collect()
    }

    /// Where `probe` is in the table.
    pub fn index(&self, probe: Probe) -> Option<usize> {
        self.entries.iter().position(|(p, _)| *p == probe)
    }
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
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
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
    table.add(Probe::Base, base);
    for term in Term::ALL {
        let alone = only(term, &base);
        table.add(Probe::Alone(term), alone);
        for input in Input::ALL.into_iter().filter(|i| i.matters_for(term)) {
            table.add(Probe::Half(term, input), input.halved(&alone));
        }
        table.add(Probe::Far(term), light_at_distance(&alone, 2.0));
        for change in Change::ALL {
            if change != Change::SpotInputs || !exercise.spot {
                table.add(Probe::Changed(term, change), change.applied(&alone));
            }
        }
        if exercise.textured {
            let mut elsewhere = alone;
            elsewhere.fragment.uv = Vec2::new(0.75, 0.3);
            table.add(Probe::Uv2(term), elsewhere);
        }
    }
    diffuse_probes(&base, &mut table);
    specular_probes(&base, &mut table);
    // Light enough for I > 1 (the answer is compared after the app's clamp): where a clamp of
    // I before × C differs from the clamp of I ⊙ C.
    let mut bright = base;
    bright.light.color *= 3.0;
    table.add(Probe::Bright, bright);
    // Every coefficient 0: nothing is left.
    let mut none = base;
    (none.material.ka, none.material.kd, none.material.ks) = (0.0, 0.0, 0.0);
    table.add(Probe::NoCoefficients, none);
    table.add(Probe::NoCoefficientsAngle60, light_at_angle(&none, 60.0));
    if exercise.spot {
        cone_probes(&base, &mut table);
    }
    table
}

fn diffuse_probes(base: &ProbeInput, table: &mut ProbeTable) {
    let diffuse = only(Term::Diffuse, base);
    table.add(Probe::DiffuseAngle60, light_at_angle(&diffuse, 60.0));
    table.add(Probe::DiffuseBehind, light_at_angle(&diffuse, 127.0));
}

fn specular_probes(base: &ProbeInput, table: &mut ProbeTable) {
    let specular = only(Term::Specular, base);
    table.add(Probe::SpecularPeak, view_off_mirror(&specular, 0.0));
    table.add(Probe::SpecularOff, view_off_mirror(&specular, FALLOFF_DEG));
    let mut blunt = specular;
    blunt.material.shininess *= 0.5;
    table.add(Probe::SpecularPeakHalfN, view_off_mirror(&blunt, 0.0));
    table.add(
        Probe::SpecularOffHalfN,
        view_off_mirror(&blunt, FALLOFF_DEG),
    );
    // V 115° from R, still above the surface: V·R = −0.42; n = 1, so that a missing max
    // shows as a plain negative number (a power of it would be tiny).
    let mut behind = view_along(&specular, Frame::new().towards_t(115.0 - LIGHT_DEG));
    behind.material.shininess = 1.0;
    table.add(Probe::SpecularBehind, behind);
    // The light behind the surface and the camera on its mirror direction (below the surface:
    // the probe's inputs need not be a scene's): V·R = 1 where N·L < 0, and the formula's
    // specular term does not ask for N·L > 0.
    let light_behind = light_at_angle(&specular, 127.0);
    let to_light = (light_behind.light.position - light_behind.fragment.position).normalize();
    let r = 2.0 * Frame::new().n.dot(to_light) * Frame::new().n - to_light;
    table.add(Probe::SpecularLightBehind, view_along(&light_behind, r));
    // A blunt highlight, n = 2, 30° off R: where a shininess held at 4 or more differs.
    let mut low = specular;
    low.material.shininess = 2.0;
    table.add(Probe::SpecularLowShininess, view_off_mirror(&low, 30.0));
    // The camera swept through the plane of N and L: where the highlight is brightest.
    for degrees in SCAN_DEG {
        let v = Frame::new().towards_t(degrees as f32);
        table.add(Probe::SpecularScan(degrees), view_along(&specular, v));
    }
}

fn cone_probes(base: &ProbeInput, table: &mut ProbeTable) {
    for term in [Term::Ambient, Term::Diffuse] {
        let alone = only(term, base);
        let inside = spot_turned(&alone, SPOT_INNER_DEG * 0.5);
        table.add(Probe::ConeInside(term), inside);
        let outside = spot_turned(&alone, SPOT_OUTER_DEG + 6.0);
        table.add(Probe::ConeOutside(term), outside);
        for (step, f) in CONE_STEPS.into_iter().enumerate() {
            table.add(
                Probe::ConeStep(term, step),
                spot_turned(&alone, cone_angle(f)),
            );
        }
        table.add(Probe::ConeAway(term), spot_turned(&alone, 180.0));
    }
    let specular = only(Term::Specular, base);
    let outside = spot_turned(&specular, SPOT_OUTER_DEG + 6.0);
    table.add(Probe::ConeOutside(Term::Specular), outside);
}
