//! What a failing file is told (labs.md §11, §13). A cause is named only when a verified
//! [`Repair`] shows it: the edit of the student's own line, in the course's words, at the
//! [`Hint`] level asked for ([`Diagnosis::repaired`]). Without one, the failing [`Property`]s
//! are said as what they are, measurements ("with the light moved from 35° to 60° the diffuse
//! term becomes ×0.86; the formula's ×0.62"), one finding per part of the formula
//! ([`diagnose`]): incomplete, never wrong.

use serde::{Deserialize, Serialize};

use super::{
    Exercise,
    probe::{Answers, FALLOFF_DEG, Property, SHININESS, Term},
    repair::{Edit, EditKind, Hint, Repair},
};
use crate::{lighting::Attenuation, text::Texts, text_id};

/// One thing said: a repair's edit, or a part of the formula's measurements; and the failing
/// properties it is about.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Finding {
    /// Its name: `repair`, `measured.PROPERTY`, `black`, `not_finite`, `per_pixel`, `term`,
    /// `images`.
    pub id: String,
    /// The parts of the formula it is about (`ambient`, `diffuse`, `specular`, `distance`,
    /// `cone`, `texture`, `formula`) and, for a repair, its kind of edit (`field`, `local`,
    /// `sign`, `normalize`, `max`, `call`, `factor`, `square`, `arguments`, `number`, `point`,
    /// `term`, `condition`).
    pub tags: Vec<String>,
    /// The sentence for the student.
    pub message: String,
    /// The ids of the failing properties it explains.
    pub explains: Vec<String>,
}

/// How one part of the formula came out.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// As the formula has it.
    Right,
    /// There, but not as the formula has it.
    Wrong,
    /// Not there.
    Missing,
    /// Not part of this exercise (and not there).
    NotAsked,
}

/// Each part of the formula's status, for `--json`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct TermStatus {
    /// `Ka·Ia`.
    pub ambient: Status,
    /// `Kd·max(N·L, 0)·Ip`.
    pub diffuse: Status,
    /// `Ks·max(V·R, 0)^n·Ip`.
    pub specular: Status,
    /// The distance factor.
    pub distance: Status,
    /// The spot's cone factor.
    pub cone: Status,
    /// The texel in C.
    pub texture: Status,
}

/// The status of each part from the properties.
pub fn term_status(exercise: &Exercise, properties: &[Property]) -> TermStatus {
    let failing = |f: &dyn Fn(&Property) -> bool| properties.iter().any(|p| !p.pass && f(p));
    let of_term = |term: Term| {
        let t = term.name();
        if !term.asked(exercise) {
            return if failing(&|p| p.id == format!("{t}.absent")) {
                Status::Wrong
            } else {
                Status::NotAsked
            };
        }
        if failing(&|p| p.id == format!("{t}.present")) {
            Status::Missing
        } else if failing(&|p| {
            p.id.starts_with(&format!("{t}.")) && p.id != format!("{t}.distance")
        }) {
            Status::Wrong
        } else {
            Status::Right
        }
    };
    let part = |asked: bool, prefix: &str, missing: &dyn Fn(&Property) -> bool| {
        if failing(&|p| p.term == prefix && missing(p)) {
            Status::Missing
        } else if failing(&|p| p.term == prefix) {
            Status::Wrong
        } else if asked {
            Status::Right
        } else {
            Status::NotAsked
        }
    };
    let due = exercise.attenuation != Attenuation::None;
    TermStatus {
        ambient: of_term(Term::Ambient),
        diffuse: of_term(Term::Diffuse),
        specular: of_term(Term::Specular),
        distance: part(exercise.terms.diffuse, "distance", &|p| {
            due && p.yours.first().is_some_and(|y| y.abs() < 0.05)
        }),
        cone: part(exercise.spot, "cone", &|p| {
            p.id == "cone.outside" && p.yours.first().is_some_and(|y| *y > 0.9)
        }),
        texture: part(exercise.textured, "texture", &|_| false),
    }
}

/// The diagnosis of a file: its findings, in order (a repair's edits in the student's line
/// order; measurements in the order of the properties, the most basic first).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Diagnosis {
    /// The first finding's id: `repair` when a verified repair names the cause,
    /// `measured.PROPERTY` when only measurements are said.
    pub id: String,
    /// The first finding's tags (for a repair, every edit's).
    pub tags: Vec<String>,
    /// The first finding's sentence, then the others'.
    pub message: String,
    /// Every finding, the first one first.
    pub findings: Vec<Finding>,
}

impl Diagnosis {
    /// One finding alone.
    pub fn single(id: &str, tags: &[&str], message: String) -> Self {
        let finding = Finding {
            id: id.into(),
            tags: tags.iter().map(|t| t.to_string()).collect(),
            message,
            explains: Vec::new(),
        };
        Self::from_findings(vec![finding], &Texts::default()).expect("one finding")
    }

    fn from_findings(findings: Vec<Finding>, texts: &Texts) -> Option<Self> {
        let first = findings.first()?.clone();
        let mut message = first.message.clone();
        if findings.len() > 1 {
            message += &format!(" {}", texts.get(text_id!("probe.also")));
            for other in &findings[1..] {
                message += &format!(" {}", other.message);
            }
        }
        Some(Self {
            id: first.id,
            tags: first.tags,
            message,
            findings,
        })
    }
}

/// `v` as the student reads it: `(0.123, 0.456, 0.789)`.
fn show(v: &[f32]) -> String {
    let parts: Vec<String> = v.iter().map(|x| format!("{x:.3}")).collect();
    if parts.len() == 1 {
        parts[0].clone()
    } else {
        format!("({})", parts.join(", "))
    }
}

/// The name of a part of the formula (`Property::term`) in the interface language.
fn part_name(texts: &Texts, part: &str) -> String {
    let id = match part {
        "ambient" => text_id!("part.ambient"),
        "diffuse" => text_id!("part.diffuse"),
        "specular" => text_id!("part.specular"),
        "distance" => text_id!("part.distance"),
        "cone" => text_id!("part.cone"),
        "texture" => text_id!("part.texture"),
        _ => text_id!("part.formula"),
    };
    texts.get(id).to_string()
}

fn term_name(texts: &Texts, term: &str) -> String {
    let id = match term {
        "ambient" => text_id!("term.name.ambient"),
        "diffuse" => text_id!("term.name.diffuse"),
        _ => text_id!("term.name.specular"),
    };
    texts.get(id).to_string()
}

/// The formula of a term, in the contract's names, for `exercise`.
fn term_formula(texts: &Texts, exercise: &Exercise, term: &str) -> String {
    let over_d = if exercise.attenuation == Attenuation::None {
        ""
    } else {
        " / d"
    };
    let cone = if exercise.spot { " · cone" } else { "" };
    match term {
        "ambient" => texts.get(text_id!("probe.formula.ambient")).to_string(),
        "diffuse" => texts.fill(text_id!("probe.formula.diffuse"), &[&over_d, &cone]),
        _ => texts.fill(text_id!("probe.formula.specular"), &[&over_d, &cone]),
    }
}

fn input_name(texts: &Texts, input: &str) -> String {
    let id = match input {
        "ka" => text_id!("probe.input.ka"),
        "kd" => text_id!("probe.input.kd"),
        "ks" => text_id!("probe.input.ks"),
        "ia" => text_id!("probe.input.ia"),
        "ip" => text_id!("probe.input.ip"),
        _ => text_id!("probe.input.color"),
    };
    texts.get(id).to_string()
}

/// What the probes measured for `property`, as a measurement: the change made, the student's
/// value and the formula's. It names no cause.
pub fn measurement(texts: &Texts, exercise: &Exercise, property: &Property) -> String {
    let (y, e) = (&property.yours, &property.expected);
    let (head, rest) = property.id.split_once('.').unwrap_or((&property.id, ""));
    let term = term_name(texts, head);
    let ratio = |id: &str| texts.fill(id, &[&term, &show(y), &show(e)]);
    match (head, rest) {
        ("coefficients", _) => texts.fill(text_id!("measure.zero"), &[&show(y), &show(e)]),
        ("formula", "bright") => texts.fill(text_id!("measure.bright"), &[&show(y), &show(e)]),
        ("specular", "light_behind") => {
            texts.fill(text_id!("measure.light_behind"), &[&show(y), &show(e)])
        }
        ("specular", "low_shininess") => {
            texts.fill(text_id!("measure.low_shininess"), &[&show(y), &show(e)])
        }
        (_, "nearer") => ratio(text_id!("measure.nearer")),
        (_, "near_light") => ratio(text_id!("measure.near_light")),
        ("texture", probe) => {
            let uv = if probe.ends_with("uv2") {
                "(0.75, 0.3)"
            } else {
                "(0.2, 0.7)"
            };
            let term = term_name(texts, probe.split('.').next().unwrap_or(probe));
            texts.fill(
                text_id!("measure.texture"),
                &[&term, &uv, &show(y), &show(e)],
            )
        }
        ("cone", "specular") => {
            texts.fill(text_id!("measure.cone_specular"), &[&show(y), &show(e)])
        }
        ("cone", place) => {
            let at = texts.get(match place {
                "inside" => text_id!("measure.cone.inside"),
                "outside" => text_id!("measure.cone.outside"),
                "away" => text_id!("measure.cone.away"),
                _ => text_id!("measure.cone.between"),
            });
            texts.fill(text_id!("measure.cone"), &[&at, &show(y), &show(e)])
        }
        (_, "present") => texts.fill(
            text_id!("measure.present"),
            &[&term, &show(e), &term_formula(texts, exercise, head)],
        ),
        (_, "absent") => texts.fill(
            text_id!("measure.absent"),
            &[&term, &show(y), &exercise.number],
        ),
        (_, "value") => texts.fill(
            text_id!("measure.value"),
            &[
                &term,
                &show(y),
                &show(e),
                &term_formula(texts, exercise, head),
            ],
        ),
        (_, follows) if follows.starts_with("follows.") => {
            let input = input_name(texts, &follows["follows.".len()..]);
            texts.fill(
                text_id!("measure.follows"),
                &[&term, &input, &show(y), &show(e)],
            )
        }
        (_, "distance") => texts.fill(
            text_id!("measure.distance"),
            &[&term, &format!("{:.2}", y[0]), &format!("{:.0}", e[0])],
        ),
        (_, "normal_length") => ratio(text_id!("measure.normal_length")),
        (_, "camera_distance") => ratio(text_id!("measure.camera_distance")),
        (_, "moved") => ratio(text_id!("measure.moved")),
        (_, "spot_inputs") => ratio(text_id!("measure.spot_inputs")),
        ("ambient", "cone") => texts.fill(text_id!("measure.ambient_cone"), &[&show(y), &show(e)]),
        ("diffuse", "cosine") => texts.fill(text_id!("measure.cosine"), &[&show(y), &show(e)]),
        ("diffuse", "behind") => {
            texts.fill(text_id!("measure.diffuse_behind"), &[&show(y), &show(e)])
        }
        ("specular", "peak") => {
            texts.fill(text_id!("measure.specular_peak"), &[&show(y), &show(e)])
        }
        ("specular", "behind") => {
            texts.fill(text_id!("measure.specular_behind"), &[&show(y), &show(e)])
        }
        ("specular", "camera_blind") => texts.fill(
            text_id!("measure.camera_blind"),
            &[&show(y), &format!("{:.0}", e[0])],
        ),
        ("specular", "direction") => texts.fill(
            text_id!("measure.specular_direction"),
            &[&format!("{:.0}", y[0]), &format!("{:.0}", e[0])],
        ),
        ("specular", "exponent") => texts.fill(
            text_id!("measure.specular_exponent"),
            &[
                &FALLOFF_DEG,
                &SHININESS,
                &format!("{:.1}", y[0]),
                &format!("{:.0}", e[0]),
                &(SHININESS * 0.5),
                &format!("{:.1}", y[1]),
                &format!("{:.0}", e[1]),
            ],
        ),
        _ => texts.fill(
            text_id!("measure.other"),
            &[&property.id, &show(y), &show(e)],
        ),
    }
}

/// The diagnosis of a file from its probes alone (no verified repair), or `None` when every
/// property holds: what was measured, one finding per part of the formula in the order of
/// the properties (the most basic first), each with the failing properties of its part.
pub fn diagnose(
    exercise: &Exercise,
    answers: &Answers,
    properties: &mut [Property],
    texts: &Texts,
) -> Option<Diagnosis> {
    for property in properties.iter_mut().filter(|p| !p.pass) {
        property.message = measurement(texts, exercise, property);
    }
    let failing: Vec<&Property> = properties.iter().filter(|p| !p.pass).collect();
    let not_finite = answers.not_finite();
    if failing.is_empty() && not_finite.is_empty() {
        return None;
    }
    let mut findings: Vec<Finding> = Vec::new();
    if answers.all_black() {
        let message = texts.fill(text_id!("probe.black"), &[&exercise.number]);
        let explains = failing.iter().map(|p| p.id.clone()).collect();
        findings.push(Finding {
            id: "black".into(),
            tags: Vec::new(),
            message,
            explains,
        });
    }
    if !not_finite.is_empty() && !answers.all_black() {
        let shown = match not_finite.len() {
            0..=3 => not_finite.join(", "),
            n => format!("{}, … ({n})", not_finite[..3].join(", ")),
        };
        findings.push(Finding {
            id: "not_finite".into(),
            tags: Vec::new(),
            message: texts.fill(text_id!("measure.not_finite"), &[&shown]),
            explains: Vec::new(),
        });
    }
    for property in &failing {
        if findings.first().is_some_and(|f| f.id == "black") {
            break;
        }
        let tag = property.term.clone();
        match findings.iter_mut().find(|f| f.tags == [tag.clone()]) {
            Some(found) => found.explains.push(property.id.clone()),
            None => findings.push(Finding {
                id: format!("measured.{}", property.id),
                tags: vec![tag],
                message: property.message.clone(),
                explains: vec![property.id.clone()],
            }),
        }
    }
    Diagnosis::from_findings(findings, texts)
}

impl Diagnosis {
    /// The diagnosis a verified `repair` of `source` gives, at `hint`: for each part of the
    /// formula the repair mends, what was measured there; at `line`, each edit's line and what
    /// is wrong there; at `fix`, the line as the repair writes it.
    pub fn repaired(
        repair: &Repair,
        source: &str,
        properties: &[Property],
        exercise: &Exercise,
        hint: Hint,
        texts: &Texts,
    ) -> Self {
        let repaired = repair.apply(source);
        let mut findings = Vec::new();
        for (edit, mends) in repair.edits.iter().zip(&repair.mends) {
            let part = mends.first().map_or("formula", String::as_str);
            let measured = properties
                .iter()
                .find(|p| !p.pass && p.term == part)
                .map(|p| measurement(texts, exercise, p));
            let mut message = texts.fill(text_id!("repair.part"), &[&part_name(texts, part)]);
            if let Some(measured) = measured {
                message += &format!(" {measured}");
            }
            if hint != Hint::Term {
                message += &format!(" {}", edit_sentence(texts, edit));
            }
            if hint == Hint::Fix {
                let shift: isize = repair
                    .edits
                    .iter()
                    .filter(|e| e.bytes.0 < edit.bytes.0)
                    .map(|e| e.to.len() as isize - e.from.len() as isize)
                    .sum();
                let line = repaired_line(&repaired, edit, shift);
                message += &format!(
                    " {}",
                    texts.fill(text_id!("repair.becomes"), &[&edit.line, &line])
                );
            }
            let mut tags = mends.clone();
            tags.push(edit_tag(edit.kind).into());
            let explains = properties
                .iter()
                .filter(|p| !p.pass && mends.contains(&p.term))
                .map(|p| p.id.clone())
                .collect();
            findings.push(Finding {
                id: "repair".into(),
                tags,
                message,
                explains,
            });
        }
        let mut diagnosis = Self::from_findings(findings, texts).expect("a repair has an edit");
        // The first finding's tags are the whole repair's.
        diagnosis.tags = diagnosis.findings.iter().flat_map(|f| f.tags.clone()).fold(
            Vec::new(),
            |mut all, t| {
                if !all.contains(&t) {
                    all.push(t);
                }
                all
            },
        );
        diagnosis
    }
}

/// The edit's kind as a tag.
fn edit_tag(kind: EditKind) -> &'static str {
    match kind {
        EditKind::Field => "field",
        EditKind::Local => "local",
        EditKind::Sign => "sign",
        EditKind::NormalizeAdded | EditKind::NormalizeRemoved => "normalize",
        EditKind::MaxAdded => "max",
        EditKind::CallRemoved => "call",
        EditKind::FactorRemoved | EditKind::FactorAdded => "factor",
        EditKind::Squared | EditKind::Unsquared => "square",
        EditKind::ArgumentsSwapped => "arguments",
        EditKind::Number => "number",
        EditKind::PointToDirection => "point",
        EditKind::TermAdded => "term",
        EditKind::ConditionRemoved => "condition",
    }
}

/// What is wrong at the edit's place, in the course's words: `Line 12: …`.
fn edit_sentence(texts: &Texts, edit: &Edit) -> String {
    let (from, to) = (code(&edit.from), code(&edit.to));
    // What the edit adds or takes away, when it is one piece of `to` or of `from`.
    let wrapped = format!("({})", edit.from);
    let added = edit
        .to
        .strip_prefix(&edit.from)
        .or_else(|| edit.to.strip_prefix(&wrapped))
        .map(str::trim);
    let removed = edit
        .from
        .strip_prefix(&edit.to)
        .or_else(|| edit.from.strip_suffix(&edit.to))
        .map(|rest| {
            rest.trim()
                .trim_start_matches(['*', '/'])
                .trim_end_matches('*')
        });
    let what = match edit.kind {
        EditKind::Field => texts.fill(text_id!("repair.field"), &[&from, &to]),
        EditKind::Local => texts.fill(text_id!("repair.local"), &[&from, &to]),
        EditKind::Sign if edit.to.strip_prefix('-') == Some(edit.from.as_str()) => {
            texts.fill(text_id!("repair.sign_needed"), &[&from])
        }
        EditKind::Sign if edit.from.starts_with('-') => {
            texts.fill(text_id!("repair.sign_extra"), &[&from])
        }
        EditKind::Sign => texts.fill(text_id!("repair.reversed"), &[&from]),
        EditKind::NormalizeAdded => texts.fill(text_id!("repair.normalize_added"), &[&from]),
        EditKind::NormalizeRemoved => texts.fill(text_id!("repair.normalize_removed"), &[&from]),
        EditKind::MaxAdded => texts.fill(text_id!("repair.max_added"), &[&from]),
        EditKind::CallRemoved => {
            let call = edit.from.split('(').next().unwrap_or_default().trim();
            texts.fill(
                text_id!("repair.call_removed"),
                &[&from, &code(&format!("{call}(…)"))],
            )
        }
        EditKind::FactorRemoved => {
            let factor = removed.map_or(to.clone(), code);
            let divides = edit
                .from
                .strip_prefix(&edit.to)
                .is_some_and(|r| r.trim().starts_with('/'));
            let id = if divides {
                text_id!("repair.divisor_removed")
            } else {
                text_id!("repair.factor_removed")
            };
            texts.fill(id, &[&from, &factor])
        }
        EditKind::FactorAdded => {
            let prefix = edit
                .to
                .strip_suffix(&edit.from)
                .map(|p| p.trim().trim_end_matches('*'));
            let factor = added.or(prefix).unwrap_or_default();
            match factor.strip_prefix('/') {
                Some(divisor) => texts.fill(
                    text_id!("repair.divisor_added"),
                    &[&from, &code(divisor.trim())],
                ),
                None => texts.fill(
                    text_id!("repair.factor_added"),
                    &[&from, &code(factor.trim_start_matches('*').trim())],
                ),
            }
        }
        EditKind::Squared => texts.fill(text_id!("repair.squared"), &[&from, &to]),
        EditKind::Unsquared => texts.fill(text_id!("repair.unsquared"), &[&from, &to]),
        EditKind::ArgumentsSwapped => {
            let call = edit.from.split('(').next().unwrap_or_default().trim();
            texts.fill(text_id!("repair.arguments"), &[&from, &code(call)])
        }
        EditKind::Number => texts.fill(text_id!("repair.number"), &[&from, &to]),
        EditKind::PointToDirection => texts.fill(text_id!("repair.point"), &[&from, &to]),
        EditKind::ConditionRemoved => texts.fill(text_id!("repair.condition"), &[&from]),
        EditKind::TermAdded => {
            let term = added.map_or(to.clone(), |a| code(a.trim_start_matches('+').trim()));
            texts.fill(text_id!("repair.term_added"), &[&from, &term])
        }
    };
    texts.fill(text_id!("repair.line"), &[&edit.line, &what])
}

fn code(text: &str) -> String {
    format!(
        "`{}`",
        text.split_whitespace().collect::<Vec<_>>().join(" ")
    )
}

/// The edit's line as the repaired source has it, trimmed.
/// `shift` is how many bytes the edits before this one added.
fn repaired_line(repaired: &str, edit: &Edit, shift: isize) -> String {
    let at = (edit.bytes.0 as isize + shift) as usize;
    let start = repaired[..at].rfind('\n').map_or(0, |i| i + 1);
    let end = at + edit.to.len();
    let end = repaired[end..]
        .find('\n')
        .map_or(repaired.len(), |i| end + i);
    code(repaired[start..end].trim())
}
