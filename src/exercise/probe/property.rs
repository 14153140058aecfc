//! What the probes measure: each [`Property`] of the formula, named by a [`PropertyId`], and the
//! answers it is measured from ([`Answers`]).

use std::fmt;

use bevy::math::Vec3;
use serde::{Deserialize, Serialize};

use super::{
    Exercise, Term, expected,
    table::{Change, Input, Probe, ProbeTable, probe_table},
};

/// Where a spot's cone factor is measured on the diffuse term.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ConePlace {
    /// Inside the inner angle: 1.
    Inside,
    /// Outside the outer angle: 0.
    Outside,
    /// The spot turned away: 0.
    Away,
    /// Between the angles: the linear step.
    Between,
}

/// The name of one property: which part of the formula it measures, and how.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PropertyId {
    /// Every coefficient 0 leaves black.
    CoefficientsZero,
    /// The whole formula on the base input.
    FormulaValue,
    /// The answer with I > 1, after the app's clamp.
    FormulaBright,
    /// A term the exercise does not ask for is black on every probe of it.
    Absent(Term),
    /// The term alone is not black.
    Present(Term),
    /// The term alone has the formula's value.
    Value(Term),
    /// Halving an input scales the term as the formula's.
    Follows(Term, Input),
    /// The exponent of d in the term.
    Distance(Term),
    /// A change scales the term as the formula's (by 1, or by 1/d's ratio).
    Changed(Term, Change),
    /// The term alone read at the base `uv` (`false`) or at another (`true`).
    Texture(Term, bool),
    /// The diffuse term follows N·L as the light goes round.
    DiffuseCosine,
    /// The diffuse term is black with the light behind.
    DiffuseBehind,
    /// The highlight's value with the camera on R.
    SpecularPeak,
    /// The highlight's fall-off exponent, at n and n/2.
    SpecularExponent,
    /// The highlight does not change with the camera.
    SpecularCameraBlind,
    /// The camera angle of the brightest highlight.
    SpecularDirection,
    /// Nothing where V·R < 0.
    SpecularBehind,
    /// The highlight with the light behind and the camera on R.
    SpecularLightBehind,
    /// The highlight at n = 2.
    SpecularLowShininess,
    /// The cone factor on the diffuse term.
    Cone(ConePlace),
    /// The ambient term does not follow the cone.
    AmbientCone,
    /// The specular term outside the cone.
    ConeSpecular,
    /// One probe disagrees where every other property holds.
    Disagrees(Probe),
}

impl PropertyId {
    /// The part of the formula it is about: `ambient`, `diffuse`, `specular`, `distance`,
    /// `cone`, `texture` or `formula`.
    pub fn part(self) -> &'static str {
        use PropertyId::*;
        match self {
            CoefficientsZero | FormulaValue | FormulaBright => "formula",
            Absent(t) | Present(t) | Value(t) | Follows(t, _) | Changed(t, _) => t.name(),
            Distance(_) => "distance",
            Texture(..) => "texture",
            DiffuseCosine | DiffuseBehind => "diffuse",
            SpecularPeak | SpecularExponent | SpecularCameraBlind | SpecularDirection => "specular",
            SpecularBehind | SpecularLightBehind | SpecularLowShininess => "specular",
            Cone(_) | ConeSpecular => "cone",
            AmbientCone => "ambient",
            Disagrees(probe) => probe.term().map_or("formula", Term::name),
        }
    }

    /// Every id a table of the course's exercises can have (to read one back from `--json`).
    fn every() -> Vec<PropertyId> {
        use PropertyId::*;
        let mut out = vec![CoefficientsZero, FormulaValue, FormulaBright];
        for t in Term::ALL {
            out.extend([Absent(t), Present(t), Value(t), Distance(t)]);
            out.extend([Texture(t, false), Texture(t, true)]);
            out.extend(Input::ALL.map(|input| Follows(t, input)));
            out.extend(Change::ALL.map(|change| Changed(t, change)));
        }
        out.extend([DiffuseCosine, DiffuseBehind, SpecularPeak, SpecularExponent]);
        out.extend([SpecularCameraBlind, SpecularDirection, SpecularBehind]);
        out.extend([
            SpecularLightBehind,
            SpecularLowShininess,
            AmbientCone,
            ConeSpecular,
        ]);
        use ConePlace as P;
        out.extend([P::Inside, P::Outside, P::Away, P::Between].map(Cone));
        let probes = super::EXERCISES.iter().flat_map(|e| probe_table(e).entries);
        out.extend(probes.map(|(probe, _)| Disagrees(probe)));
        out
    }
}

impl fmt::Display for PropertyId {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        use PropertyId::*;
        let named = |name: &str| name.to_string();
        let id = match *self {
            CoefficientsZero => named("coefficients.zero"),
            FormulaValue => named("formula.value"),
            FormulaBright => named("formula.bright"),
            Absent(t) => format!("{}.absent", t.name()),
            Present(t) => format!("{}.present", t.name()),
            Value(t) => format!("{}.value", t.name()),
            Follows(t, input) => format!("{}.follows.{}", t.name(), input.name()),
            Distance(t) => format!("{}.distance", t.name()),
            Changed(t, change) => format!("{}.{}", t.name(), change.property_name()),
            Texture(t, false) => format!("texture.{}", t.name()),
            Texture(t, true) => format!("texture.{}.uv2", t.name()),
            DiffuseCosine => named("diffuse.cosine"),
            DiffuseBehind => named("diffuse.behind"),
            SpecularPeak => named("specular.peak"),
            SpecularExponent => named("specular.exponent"),
            SpecularCameraBlind => named("specular.camera_blind"),
            SpecularDirection => named("specular.direction"),
            SpecularBehind => named("specular.behind"),
            SpecularLightBehind => named("specular.light_behind"),
            SpecularLowShininess => named("specular.low_shininess"),
            Cone(ConePlace::Inside) => named("cone.inside"),
            Cone(ConePlace::Outside) => named("cone.outside"),
            Cone(ConePlace::Away) => named("cone.away"),
            Cone(ConePlace::Between) => named("cone.between"),
            AmbientCone => named("ambient.cone"),
            ConeSpecular => named("cone.specular"),
            Disagrees(probe) => format!("probe.{}", probe.name()),
        };
        f.write_str(&id)
    }
}

impl std::str::FromStr for PropertyId {
    type Err = String;

    fn from_str(name: &str) -> Result<Self, String> {
        // Every id by name, made once: a file's JSON line holds a hundred of them.
        static BY_NAME: std::sync::OnceLock<std::collections::HashMap<String, PropertyId>> =
            std::sync::OnceLock::new();
        let by_name = BY_NAME.get_or_init(|| {
            let ids = PropertyId::every().into_iter();
            ids.map(|id| (id.to_string(), id)).collect()
        });
        (by_name.get(name).copied()).ok_or_else(|| format!("no property is named `{name}`"))
    }
}

impl Serialize for PropertyId {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

impl<'de> Deserialize<'de> for PropertyId {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let name = String::deserialize(deserializer)?;
        name.parse().map_err(serde::de::Error::custom)
    }
}

/// One property of the formula, measured on the student's function.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Property {
    /// Its name: `diffuse.follows.ip`, `specular.distance`, …
    pub id: PropertyId,
    /// The part of the formula it is about ([`PropertyId::part`]).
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

impl Property {
    /// Property `id` as measured: `yours` against `expected`.
    pub(super) fn new(id: PropertyId, pass: bool, yours: Vec<f32>, expected: Vec<f32>) -> Self {
        Self {
            id,
            term: id.part().into(),
            pass,
            yours,
            expected,
            message: String::new(),
        }
    }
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

pub(super) fn close3(a: Vec3, b: Vec3) -> bool {
    close(a.x, b.x) && close(a.y, b.y) && close(a.z, b.z)
}

/// Whether the student's answer `yours` to a probe is the formula's `expected`: to rounding,
/// and where the formula's answer is beyond 0…1, after the app's clamp (a file may clamp its
/// own result, as the pixel is clamped anyway).
pub fn agrees(yours: Vec3, expected: Vec3) -> bool {
    if !yours.is_finite() {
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

/// A vector's channels, as a property holds them.
pub(super) fn arr(v: Vec3) -> Vec<f32> {
    vec![v.x, v.y, v.z]
}

/// The answers of one run of the table: the student's and the course's, by probe.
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

    /// The student's and the course's answer to `probe`.
    pub fn get(&self, probe: Probe) -> Option<(Vec3, Vec3)> {
        let i = self.table.index(probe)?;
        Some((*self.yours.get(i)?, self.expected[i]))
    }

    /// The input of `probe`.
    pub fn input(&self, probe: Probe) -> Option<super::ProbeInput> {
        self.table.index(probe).map(|i| self.table.entries[i].1)
    }

    /// Every probe with the student's and the course's answer, in the table's order.
    pub fn all(&self) -> impl Iterator<Item = (Probe, Vec3, Vec3)> + '_ {
        let probes = self.table.entries.iter().map(|(probe, _)| *probe);
        let answers = self
            .yours
            .iter()
            .copied()
            .zip(self.expected.iter().copied());
        probes.zip(answers).map(|(probe, (y, e))| (probe, y, e))
    }

    /// The student's and the course's answer to every probe, in the table's order.
    pub fn pairs(&self) -> impl Iterator<Item = (Vec3, Vec3)> + '_ {
        self.all().map(|(_, y, e)| (y, e))
    }

    /// The probes whose answer is not a number.
    pub fn not_finite(&self) -> Vec<String> {
        let odd = self.all().filter(|(_, y, _)| !y.is_finite());
        odd.map(|(probe, ..)| probe.name()).collect()
    }

    /// Whether every answer is black.
    pub fn all_black(&self) -> bool {
        self.yours.iter().all(|y| *y == Vec3::ZERO)
    }
}
