//! What a failing file is told (labs.md §11): the failing [`Property`]s of the probes, said in
//! the course's words and the contract's names. Properties with one cause are gathered in one
//! [`Finding`] (the normal not normalized changes the diffuse and the specular term alike); the
//! finding that explains the most failing properties comes first, the others after it. Nothing
//! is said that no probe showed.

use bevy::math::Vec3;
use serde::{Deserialize, Serialize};

use super::{
    Exercise,
    probe::{Answers, Property, Term, expected_blinn, expected_with, probe_texel},
};
use crate::{lighting::Attenuation, text::Texts, text_id};

/// One cause, and the failing properties it explains.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Finding {
    /// Its name: `normal`, `follows.ip.missing`, `blinn`, …
    pub id: String,
    /// The parts of the formula it is about, in the course's vocabulary: `ambient`, `diffuse`,
    /// `specular`, `ip`, `color`, `normal`, `light`, `view`, `reflect`, `max`, `shininess`,
    /// `blinn`, `distance`, `cone`, `texture`.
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
        } else if failing(&|p| p.id.starts_with(&format!("{t}.")) && !p.id.ends_with("distance")) {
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

/// The diagnosis of a file: the findings, the one that explains most first.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Diagnosis {
    /// The first finding's id.
    pub id: String,
    /// The first finding's tags.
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

/// Findings under construction: one per id, gathering the properties it explains.
struct Findings<'t> {
    texts: &'t Texts,
    list: Vec<Finding>,
}

impl Findings<'_> {
    fn add(&mut self, id: &str, tags: &[&str], message: String, explains: &[&str]) {
        let explains: Vec<String> = explains.iter().map(|s| s.to_string()).collect();
        if let Some(found) = self.list.iter_mut().find(|f| f.id == id) {
            for e in explains {
                if !found.explains.contains(&e) {
                    found.explains.push(e);
                }
            }
            return;
        }
        self.list.push(Finding {
            id: id.into(),
            tags: tags.iter().map(|t| t.to_string()).collect(),
            message,
            explains,
        });
    }

    fn term_name(&self, term: &str) -> String {
        let id = match term {
            "ambient" => text_id!("term.name.ambient"),
            "diffuse" => text_id!("term.name.diffuse"),
            _ => text_id!("term.name.specular"),
        };
        self.texts.get(id).to_string()
    }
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

/// The tag of a halved input: what a student who got it wrong got wrong.
fn input_tag(input: &str) -> &'static str {
    match input {
        "ka" => "ambient",
        "kd" => "diffuse",
        "ks" => "specular",
        "ia" | "ip" => "ip",
        _ => "color",
    }
}

/// The diagnosis of a file from its probes, or `None` when every property holds.
pub fn diagnose(
    exercise: &Exercise,
    answers: &Answers,
    properties: &mut [Property],
    texts: &Texts,
) -> Option<Diagnosis> {
    let failing: Vec<Property> = properties.iter().filter(|p| !p.pass).cloned().collect();
    let not_finite = answers.not_finite();
    if failing.is_empty() && not_finite.is_empty() {
        return None;
    }
    let mut findings = Findings {
        texts,
        list: Vec::new(),
    };
    let all: Vec<&str> = failing.iter().map(|p| p.id.as_str()).collect();
    if answers.all_black() {
        let message = texts.fill(text_id!("probe.black"), &[&exercise.number]);
        findings.add("black", &[], message, &all);
    }
    composite_findings(exercise, answers, &failing, &mut findings);
    for property in &failing {
        property_finding(exercise, answers, property, &failing, &mut findings);
    }
    if !not_finite.is_empty() {
        let nan: Vec<&str> = failing
            .iter()
            .filter(|p| p.yours.iter().any(|y| !y.is_finite()))
            .map(|p| p.id.as_str())
            .collect();
        let (id, tags, message) = match nan_cause(exercise, answers, &not_finite) {
            Some((id, tags, text)) => (id, tags, texts.get(text).to_string()),
            None => (
                "not_finite",
                &[][..],
                texts.fill(text_id!("probe.not_finite"), &[&shown_probes(&not_finite)]),
            ),
        };
        findings.add(id, tags, message, &nan);
    }
    // Each failing property's sentence is its finding's.
    for property in properties.iter_mut().filter(|p| !p.pass) {
        if let Some(f) = findings
            .list
            .iter()
            .find(|f| f.explains.contains(&property.id))
        {
            property.message = f.message.clone();
        }
    }
    let mut list = findings.list;
    let explained = |f: &Finding| {
        f.explains
            .iter()
            .filter(|e| all.contains(&e.as_str()))
            .count()
    };
    // The finding that explains the most first (the earliest among equals: the list is in the
    // order of the properties, the most basic first).
    let mut ordered: Vec<Finding> = Vec::new();
    while !list.is_empty() {
        let best = (0..list.len())
            .max_by(|a, b| {
                explained(&list[*a])
                    .cmp(&explained(&list[*b]))
                    .then(b.cmp(a))
            })
            .unwrap_or(0);
        let chosen = list.remove(best);
        // What the chosen one explains is said: findings left with nothing new go.
        list.retain(|f| {
            f.id == "not_finite"
                || f.explains.is_empty()
                || f.explains.iter().any(|e| {
                    all.contains(&e.as_str())
                        && !chosen.explains.contains(e)
                        && !ordered.iter().any(|o| o.explains.contains(e))
                })
        });
        ordered.push(chosen);
    }
    Diagnosis::from_findings(ordered, texts)
}

/// The first three of `probes`, and how many there are.
fn shown_probes(probes: &[String]) -> String {
    match probes.len() {
        0..=3 => probes.join(", "),
        n => format!("{}, … ({n})", probes[..3].join(", ")),
    }
}

/// What the probes that gave NaN have in common: V·R < 0 (a power of a negative number, no
/// max), or N·L < 0.
fn nan_cause(
    exercise: &Exercise,
    answers: &Answers,
    probes: &[String],
) -> Option<(&'static str, &'static [&'static str], &'static str)> {
    let dots = |name: &String| {
        let input = answers.input(name)?;
        let f = input.fragment;
        let n = f.normal.normalize();
        let l = (input.light.position - f.position).normalize();
        let v = (f.view_position - f.position).normalize();
        Some((n.dot(l), v.dot(2.0 * n.dot(l) * n - l)))
    };
    let all = |test: &dyn Fn(f32, f32) -> bool| {
        probes
            .iter()
            .all(|p| dots(p).is_some_and(|(nl, vr)| test(nl, vr)))
    };
    if exercise.terms.specular && all(&|_, vr| vr < 0.0) {
        Some((
            "specular.negative",
            &["max"],
            text_id!("probe.specular_negative"),
        ))
    } else if all(&|nl, _| nl < 0.0) {
        Some((
            "diffuse.negative",
            &["max"],
            text_id!("probe.diffuse_negative"),
        ))
    } else {
        None
    }
}

fn failing_id<'a>(failing: &'a [Property], id: &str) -> Option<&'a Property> {
    failing.iter().find(|p| p.id == id)
}

/// What the findings read: the exercise, the answers and the failing properties.
struct Evidence<'a> {
    exercise: &'a Exercise,
    answers: &'a Answers<'a>,
    failing: &'a [Property],
}

impl Evidence<'_> {
    fn yours(&self, probe: &str) -> Option<Vec3> {
        self.answers.get(probe).map(|(y, _)| y)
    }

    fn lit(&self, probe: &str) -> bool {
        self.yours(probe)
            .is_some_and(|v| v.is_finite() && v.max_element() > 1e-4)
    }

    fn dark(&self, probe: &str) -> bool {
        self.yours(probe)
            .is_some_and(|v| v.is_finite() && v.max_element() <= 1e-4)
    }

    /// Probe `probe`'s answer is the formula's, and lit.
    fn right(&self, probe: &str) -> bool {
        self.lit(probe)
            && self
                .answers
                .get(probe)
                .is_some_and(|(y, e)| (0..3).all(|c| super::probe::close(y[c], e[c])))
    }

    fn fails(&self, id: &str) -> Option<&Property> {
        failing_id(self.failing, id)
    }

    /// The failing properties whose ids start with one of `prefixes`.
    fn failing_of(&self, prefixes: &[&str]) -> Vec<&str> {
        self.failing
            .iter()
            .map(|p| p.id.as_str())
            .filter(|id| prefixes.iter().any(|prefix| id.starts_with(prefix)))
            .collect()
    }
}

/// Findings with one cause behind several properties, each from what the probes show.
fn composite_findings(
    exercise: &Exercise,
    answers: &Answers,
    failing: &[Property],
    findings: &mut Findings,
) {
    let evidence = Evidence {
        exercise,
        answers,
        failing,
    };
    light_vector_findings(&evidence, findings);
    highlight_findings(&evidence, findings);
    light_colour_findings(&evidence, findings);
    coefficient_swaps(exercise, answers, failing, findings);
    lit_elsewhere_findings(&evidence, findings);
    cone_findings(&evidence, findings);
    if evidence.fails("coefficients.zero").is_some() {
        coefficient_finding(exercise, answers, failing, findings);
    }
}

/// L reversed (the back lit, the front dark), L not normalized (the diffuse term grows with d
/// by one power, the specular by n).
fn light_vector_findings(evidence: &Evidence, findings: &mut Findings) {
    let texts = findings.texts;
    let terms = evidence.exercise.terms;
    if terms.diffuse
        && evidence.lit("diffuse.behind")
        && !evidence.lit("diffuse")
        && evidence.fails("diffuse.behind").is_some()
    {
        let message = texts.get(text_id!("probe.back_lit")).to_string();
        let explains = evidence.failing_of(&["diffuse.", "specular."]);
        findings.add("light.reversed", &["light"], message, &explains);
    }
    let Some(diffuse) = evidence.fails("diffuse.distance") else {
        return;
    };
    let off = diffuse.yours[0] - diffuse.expected[0];
    let specular_far_off = evidence
        .fails("specular.distance")
        .is_some_and(|s| s.yours[0] - s.expected[0] > 1.5);
    if (off - 1.0).abs() < 0.15 && (!terms.specular || specular_far_off) {
        let message = texts.fill(
            text_id!("probe.light_not_normalized"),
            &[&show(&diffuse.yours), &show(&diffuse.expected)],
        );
        let mut explains = evidence.failing_of(&["specular."]);
        explains.extend(["diffuse.distance", "diffuse.value"]);
        findings.add("light.not_normalized", &["light"], message, &explains);
    }
}

/// The highlight on the wrong side, Blinn's, too narrow to measure, brightest away from R.
fn highlight_findings(evidence: &Evidence, findings: &mut Findings) {
    let texts = findings.texts;
    if !evidence.exercise.terms.specular {
        return;
    }
    let specular = evidence.failing_of(&["specular."]);
    if evidence.lit("specular.behind") && evidence.dark("specular.peak") {
        let message = texts.get(text_id!("probe.wrong_side")).to_string();
        findings.add(
            "specular.wrong_side",
            &["reflect", "view"],
            message,
            &specular,
        );
    }
    let blinn = ["specular", "specular.off", "specular.off_half_n"]
        .iter()
        .all(|probe| {
            let (Some(y), Some(input)) = (evidence.yours(probe), evidence.answers.input(probe))
            else {
                return false;
            };
            let b = expected_blinn(evidence.exercise, &input);
            (0..3).all(|c| super::probe::close(y[c], b[c]))
        });
    if blinn && evidence.fails("specular.value").is_some() {
        let message = texts.get(text_id!("probe.blinn")).to_string();
        findings.add("blinn", &["blinn"], message, &specular);
    }
    if evidence.fails("specular.present").is_some() && evidence.right("specular.peak") {
        let message = texts.get(text_id!("probe.too_narrow")).to_string();
        let explains = ["specular.present", "specular.value", "specular.exponent"];
        findings.add("shininess", &["shininess"], message, &explains);
    }
    if let Some(direction) = evidence.fails("specular.direction") {
        let along_normal = direction.yours[0] == 0.0;
        let (message, tags): (String, &[&str]) = if along_normal {
            let message = texts.get(text_id!("probe.direction_normal")).to_string();
            (message, &["blinn", "view", "reflect"])
        } else {
            let args: [&dyn std::fmt::Display; 2] =
                [&show(&direction.yours), &show(&direction.expected)];
            let message = texts.fill(text_id!("probe.direction"), &args);
            (message, &["reflect", "view"])
        };
        findings.add("specular.direction", tags, message, &specular);
    }
}

/// Ia and Ip swapped in a term: it follows the one it has not and not the one it has.
fn light_colour_findings(evidence: &Evidence, findings: &mut Findings) {
    let texts = findings.texts;
    for term in Term::ALL {
        let t = term.name();
        let (ia, ip) = (format!("{t}.follows.ia"), format!("{t}.follows.ip"));
        if evidence.fails(&ia).is_none() || evidence.fails(&ip).is_none() {
            continue;
        }
        let value = format!("{t}.value");
        let explains = [ia.as_str(), ip.as_str(), value.as_str()];
        if term == Term::Ambient {
            let message = texts.get(text_id!("probe.ia_ip_ambient")).to_string();
            findings.add("ambient.ia_ip", &["ambient", "ip"], message, &explains);
        } else {
            let message = texts.fill(text_id!("probe.ia_ip_light"), &[&findings.term_name(t)]);
            findings.add("light.ia_ip", &["ip"], message, &explains);
        }
    }
}

/// A term dark in the base probe that is right with the camera at the origin (a direction
/// taken from the origin), or lit with the light nearer (a distance factor that is 0 at d = 2).
fn lit_elsewhere_findings(evidence: &Evidence, findings: &mut Findings) {
    let texts = findings.texts;
    for term in [Term::Diffuse, Term::Specular] {
        let t = term.name();
        if evidence.fails(&format!("{t}.present")).is_none() {
            continue;
        }
        let name = findings.term_name(t);
        if evidence.right(&format!("{t}.camera_at_origin")) {
            let message = texts.fill(text_id!("probe.origin"), &[&name]);
            let explains = evidence.failing_of(&[&format!("{t}.")]);
            findings.add(
                &format!("{t}.origin"),
                &["view", "light"],
                message,
                &explains,
            );
        } else if evidence.lit(&format!("{t}.near")) {
            let message = texts.fill(text_id!("probe.dark_at_distance"), &[&name]);
            let explains = evidence.failing_of(&[&format!("{t}."), "specular."]);
            findings.add("distance.whole", &["distance"], message, &explains);
        }
    }
}

/// The spot dark on its axis and lit where it does not point, or with no cone at all.
fn cone_findings(evidence: &Evidence, findings: &mut Findings) {
    let texts = findings.texts;
    if !evidence.exercise.spot {
        return;
    }
    let elsewhere = [
        "diffuse.cone_outside",
        "diffuse.cone_away",
        "diffuse.cone_0.25",
    ];
    if !evidence.lit("diffuse") && elsewhere.iter().any(|p| evidence.lit(p)) {
        let message = texts.get(text_id!("probe.cone_inverted")).to_string();
        let explains = evidence.failing_of(&["diffuse.", "specular.", "cone."]);
        findings.add("cone.inverted", &["cone"], message, &explains);
    }
    if evidence
        .fails("cone.outside")
        .is_some_and(|p| p.yours[0] > 0.9)
    {
        let message = texts.get(text_id!("probe.cone_missing")).to_string();
        let mut explains = evidence.failing_of(&["cone."]);
        explains.extend(["diffuse.value", "specular.value", "specular.peak"]);
        findings.add("cone.missing", &["cone"], message, &explains);
    }
}

/// An answer left with every coefficient at 0: a term not multiplied by its coefficient (the
/// one whose shape it has), which is in every term-alone probe then, and so explains them all.
fn coefficient_finding(
    exercise: &Exercise,
    answers: &Answers,
    failing: &[Property],
    findings: &mut Findings,
) {
    let texts = findings.texts;
    let Some(((yours, _), none)) = answers.get("none").zip(answers.input("none")) else {
        return;
    };
    if !yours.is_finite() {
        return;
    }
    let all: Vec<&str> = failing.iter().map(|p| p.id.as_str()).collect();
    let turned = answers
        .get("none.angle60")
        .zip(answers.input("none.angle60"));
    for term in Term::ALL.into_iter().filter(|t| t.asked(exercise)) {
        // The term with its coefficient 1: what is left is a multiple of it, the same
        // multiple with the light elsewhere (the other terms change otherwise with it).
        let ratio = |yours: Vec3, mut input: super::probe::ProbeInput| {
            match term {
                Term::Ambient => input.material.ka = 1.0,
                Term::Diffuse => input.material.kd = 1.0,
                Term::Specular => input.material.ks = 1.0,
            }
            let shape = super::probe::expected(exercise, &input);
            let ratios: Vec<f32> = (0..3)
                .filter(|c| shape[*c].abs() > 1e-4)
                .map(|c| yours[c] / shape[c])
                .collect();
            let same = |a: f32, b: f32| (a - b).abs() < 0.01 * a.abs().max(b.abs()).max(1e-3);
            let first = *ratios.first()?;
            (first.is_finite() && first > 1e-3 && ratios.iter().all(|r| same(*r, first)))
                .then_some(first)
        };
        let here = ratio(yours, none);
        let there = turned.and_then(|((y, _), input)| ratio(y, input));
        let proportional = match (here, there) {
            (Some(a), Some(b)) => (a - b).abs() < 0.01 * a.abs().max(b.abs()),
            (Some(_), None) => term == Term::Ambient,
            _ => false,
        };
        if proportional {
            let t = term.name();
            let message = texts.fill(
                text_id!("probe.no_coefficient"),
                &[
                    &findings.term_name(t),
                    &input_name(texts, ["ka", "kd", "ks"][term as usize]),
                ],
            );
            findings.add(&format!("{t}.no_coefficient"), &[t], message, &all);
            return;
        }
    }
    if (0..3).all(|c| super::probe::close(yours[c], none.material.color[c])) {
        let message = texts.get(text_id!("probe.color_added")).to_string();
        findings.add("color.added", &["color"], message, &all);
        return;
    }
    let message = texts.fill(
        text_id!("probe.not_zero"),
        &[&show(&[yours.x, yours.y, yours.z])],
    );
    findings.add("coefficients.zero", &[], message, &all);
}

/// A term multiplied by another term's coefficient (the diffuse term by Ks): it is black where
/// its own coefficient is alone, and shows up, as it should be with the other coefficient, in
/// the other term's probe.
fn coefficient_swaps(
    exercise: &Exercise,
    answers: &Answers,
    failing: &[Property],
    findings: &mut Findings,
) {
    let texts = findings.texts;
    for missing in Term::ALL.into_iter().filter(|t| t.asked(exercise)) {
        if failing_id(failing, &format!("{}.present", missing.name())).is_none() {
            continue;
        }
        for other in Term::ALL
            .into_iter()
            .filter(|t| *t != missing && t.asked(exercise))
        {
            let (Some((yours, expected)), Some(mut input)) =
                (answers.get(other.name()), answers.input(other.name()))
            else {
                continue;
            };
            let coefficient = |t: Term, m: &super::probe::MaterialInput| match t {
                Term::Ambient => m.ka,
                Term::Diffuse => m.kd,
                Term::Specular => m.ks,
            };
            let k = coefficient(other, &input.material);
            let m = &mut input.material;
            (m.ka, m.kd, m.ks) = (0.0, 0.0, 0.0);
            match missing {
                Term::Ambient => m.ka = k,
                Term::Diffuse => m.kd = k,
                Term::Specular => m.ks = k,
            }
            let borrowed = expected + super::probe::expected(exercise, &input);
            if (0..3).all(|c| super::probe::close(yours[c], borrowed[c])) {
                let names = ["ka", "kd", "ks"];
                let message = texts.fill(
                    text_id!("probe.swapped_coefficient"),
                    &[
                        &findings.term_name(missing.name()),
                        &input_name(texts, names[other as usize]),
                        &input_name(texts, names[missing as usize]),
                    ],
                );
                let explains: Vec<&str> = failing
                    .iter()
                    .map(|p| p.id.as_str())
                    .filter(|p| p.starts_with(missing.name()) || p.starts_with(other.name()))
                    .collect();
                let id = format!("{}.coefficient", missing.name());
                findings.add(&id, &[missing.name()], message, &explains);
            }
        }
    }
}

/// The finding of one failing property, gathered with others of the same cause.
fn property_finding(
    exercise: &Exercise,
    answers: &Answers,
    property: &Property,
    failing: &[Property],
    findings: &mut Findings,
) {
    let texts = findings.texts;
    let id = property.id.as_str();
    let (head, rest) = id.split_once('.').unwrap_or((id, ""));
    let term = head;
    let term_name = findings.term_name(term);
    let formula = term_formula(texts, exercise, term);
    let value_of = format!("{term}.value");
    let (y, e) = (&property.yours, &property.expected);
    let negative_or_nan = y.iter().any(|v| !v.is_finite() || *v < -1e-4);
    // What a change that must not matter explains: every other failing property of the term.
    let prefix = format!("{term}.");
    let of_term: Vec<&str> = failing
        .iter()
        .map(|p| p.id.as_str())
        .filter(|p| {
            p.starts_with(&prefix)
                || (term == "diffuse" || term == "specular") && p.starts_with("texture.")
        })
        .collect();
    match (head, rest) {
        // Said by `coefficient_finding`, with what it explains.
        ("coefficients", _) => {}
        ("texture", probe) => {
            texture_finding(exercise, answers, probe, property, failing, findings);
        }
        ("cone", kind) => {
            let message = match kind {
                "inside" => texts.fill(text_id!("probe.cone_inside"), &[&show(y)]),
                "outside" | "away" => texts.fill(text_id!("probe.cone_outside"), &[&show(y)]),
                "specular" => texts.get(text_id!("probe.cone_specular")).to_string(),
                _ => texts.fill(text_id!("probe.cone_between"), &[&show(y), &show(e)]),
            };
            // The base probes stand in the cone: a wrong factor shows in their values too.
            let explains = [id, "diffuse.value", "specular.value", "specular.peak"];
            findings.add("cone", &["cone"], message, &explains);
        }
        (_, "present") => {
            let message = texts.fill(text_id!("probe.missing"), &[&term_name, &formula]);
            findings.add(
                &format!("{term}.missing"),
                &[term],
                message,
                &[id, &value_of],
            );
        }
        (_, "absent") => {
            let message = texts.fill(text_id!("probe.unwanted"), &[&term_name, &exercise.number]);
            findings.add(&format!("{term}.unwanted"), &[term], message, &[id]);
        }
        (_, "value") => {
            let message = texts.fill(
                text_id!("probe.value"),
                &[&term_name, &show(y), &show(e), &formula],
            );
            findings.add(id, &[term], message, &[id]);
        }
        (_, follows) if follows.starts_with("follows.") => {
            let input = &follows["follows.".len()..];
            follows_finding(exercise, term, input, property, findings);
        }
        (_, "distance") => {
            let hint = distance_hint(texts, y[0], e[0]);
            let message = texts.fill(
                text_id!("probe.distance"),
                &[
                    &term_name,
                    &format!("{:.2}", y[0]),
                    &format!("{:.0}", e[0]),
                    &hint,
                ],
            );
            findings.add("distance", &["distance"], message, &[id, &value_of]);
        }
        (_, "normal_length") => {
            let message = texts.get(text_id!("probe.normal")).to_string();
            findings.add("normal", &["normal"], message, &of_term);
        }
        ("specular", "camera_distance") => {
            let message = texts.fill(text_id!("probe.view_length"), &[&term_name]);
            findings.add("view.length", &["view"], message, &of_term);
        }
        (_, "camera_distance") => {
            let message = texts.fill(text_id!("probe.camera_in_term"), &[&term_name]);
            let tags: &[&str] = &[term, "distance", "light"];
            // L and d are the specular term's too: what put the camera in them explains it.
            let mut explains = of_term.clone();
            explains.extend(
                failing
                    .iter()
                    .map(|p| p.id.as_str())
                    .filter(|p| p.starts_with("specular.")),
            );
            findings.add(&format!("{term}.camera"), tags, message, &explains);
        }
        (_, "moved") => {
            let message = texts.fill(text_id!("probe.origin"), &[&term_name]);
            let tags: &[&str] = if term == "diffuse" {
                &["light"]
            } else {
                &["view", "light"]
            };
            findings.add(&format!("{term}.origin"), tags, message, &of_term);
        }
        (_, "spot_inputs") => {
            let message = texts.fill(text_id!("probe.point_light"), &[&term_name]);
            findings.add("point_light", &["cone", "light"], message, &of_term);
        }
        ("ambient", "cone") => {
            let message = texts.get(text_id!("probe.ambient_cone")).to_string();
            findings.add("ambient.cone", &["ambient", "cone"], message, &[id]);
        }
        ("diffuse", "cosine") => {
            let message = texts.fill(text_id!("probe.cosine"), &[&show(y), &show(e)]);
            findings.add(id, &["light", "diffuse"], message, &[id, "diffuse.value"]);
        }
        ("diffuse", "behind") if negative_or_nan => {
            let message = texts.get(text_id!("probe.diffuse_negative")).to_string();
            findings.add("diffuse.negative", &["max"], message, &[id]);
        }
        ("diffuse", "behind") => {
            let front_right = answers
                .get("diffuse")
                .is_some_and(|(y, e)| (0..3).all(|c| super::probe::close(y[c], e[c])));
            if front_right {
                let message = texts.get(text_id!("probe.two_sided")).to_string();
                findings.add("diffuse.two_sided", &["max"], message, &[id]);
            } else {
                let message = texts.get(text_id!("probe.back_lit")).to_string();
                findings.add("light.reversed", &["light"], message, &[id]);
            }
        }
        ("specular", "behind") if negative_or_nan => {
            let message = texts.get(text_id!("probe.specular_negative")).to_string();
            findings.add("specular.negative", &["max"], message, &[id]);
        }
        ("specular", "behind") => {
            let message = texts.get(text_id!("probe.wrong_side")).to_string();
            findings.add("specular.wrong_side", &["reflect", "view"], message, &[id]);
        }
        ("specular", "peak") => {
            let message = texts.fill(text_id!("probe.peak"), &[&show(y), &show(e)]);
            findings.add(id, &["specular"], message, &[id]);
        }
        ("specular", "exponent") => {
            let fixed = (y[0] - y[1]).abs() < 0.05 * y[0].abs().max(1.0);
            let args: [&dyn std::fmt::Display; 4] = [
                &format!("{:.1}", y[0]),
                &format!("{:.0}", e[0]),
                &format!("{:.1}", y[1]),
                &format!("{:.0}", e[1]),
            ];
            let message = if fixed {
                texts.fill(text_id!("probe.shininess_fixed"), &args)
            } else {
                texts.fill(text_id!("probe.shininess"), &args)
            };
            findings.add(
                "shininess",
                &["shininess"],
                message,
                &[id, "specular.value", "specular.peak"],
            );
        }
        _ => {
            let message = texts.fill(
                text_id!("probe.value"),
                &[&term_name, &show(y), &show(e), &formula],
            );
            findings.add(id, &[term], message, &[id]);
        }
    }
}

/// What a wrong exponent of `d` means.
fn distance_hint(texts: &Texts, yours: f32, expected: f32) -> String {
    let near = |a: f32, b: f32| (a - b).abs() < 0.1;
    let id = if near(expected, -1.0) && near(yours, 0.0) {
        text_id!("probe.hint.no_distance")
    } else if near(expected, 0.0) && near(yours, -1.0) {
        text_id!("probe.hint.unwanted_distance")
    } else if near(yours, -2.0) {
        text_id!("probe.hint.square")
    } else {
        text_id!("probe.hint.distance")
    };
    texts.get(id).to_string()
}

/// A term that follows a halved input where the formula does not, or not where it does.
fn follows_finding(
    exercise: &Exercise,
    term: &str,
    input: &str,
    property: &Property,
    findings: &mut Findings,
) {
    let texts = findings.texts;
    let near = |a: &[f32], b: f32| a.iter().all(|x| (x - b).abs() < 0.02);
    let (y, e) = (&property.yours, &property.expected);
    let term_name = findings.term_name(term);
    let input_text = input_name(texts, input);
    let formula = term_formula(texts, exercise, term);
    let (kind, message) = if near(e, 1.0) {
        (
            "extra",
            texts.fill(
                text_id!("probe.follows_extra"),
                &[&term_name, &input_text, &formula],
            ),
        )
    } else if near(y, 1.0) {
        (
            "missing",
            texts.fill(
                text_id!("probe.follows_missing"),
                &[&term_name, &input_text, &formula],
            ),
        )
    } else if term == "specular"
        && input == "ks"
        && y.iter()
            .all(|r| (r.ln() / 0.5f32.ln() - super::probe::SHININESS).abs() < 0.1)
    {
        (
            "in_power",
            texts.get(text_id!("probe.ks_in_power")).to_string(),
        )
    } else {
        (
            "scaled",
            texts.fill(
                text_id!("probe.follows_scaled"),
                &[&term_name, &input_text, &formula, &show(y), &show(e)],
            ),
        )
    };
    let id = format!("follows.{input}.{kind}.{term}");
    let value = format!("{term}.value");
    let tags: &[&str] = if kind == "in_power" {
        &["specular", "shininess"]
    } else {
        &[term, input_tag(input)]
    };
    let explains = [property.id.as_str(), value.as_str(), "specular.peak"];
    findings.add(&id, tags, message, &explains);
}

/// The texel in a term: not used, read elsewhere, or something else.
fn texture_finding(
    exercise: &Exercise,
    answers: &Answers,
    probe: &str,
    property: &Property,
    failing: &[Property],
    findings: &mut Findings,
) {
    let texts = findings.texts;
    let term = probe.split('.').next().unwrap_or(probe);
    let term_name = findings.term_name(term);
    let Some((yours, _)) = answers.get(probe) else {
        return;
    };
    let Some(input) = answers.input(probe) else {
        return;
    };
    let agrees = |v: Vec3| (0..3).all(|c| super::probe::close(yours[c], v[c]));
    let plain = expected_with(exercise, &input, Default::default(), false);
    let uv = input.fragment.uv;
    let read_at = [
        ("(1 − u, v)", bevy::math::Vec2::new(1.0 - uv.x, uv.y)),
        ("(u, 1 − v)", bevy::math::Vec2::new(uv.x, 1.0 - uv.y)),
        (
            "(1 − u, 1 − v)",
            bevy::math::Vec2::new(1.0 - uv.x, 1.0 - uv.y),
        ),
        ("(v, u)", bevy::math::Vec2::new(uv.y, uv.x)),
    ];
    // Every probe reads the texel: a wrong read shows in the terms' values too.
    let mut explains = vec![property.id.as_str()];
    explains.extend(
        failing
            .iter()
            .map(|p| p.id.as_str())
            .filter(|id| id.ends_with(".value") || *id == "specular.peak"),
    );
    if agrees(plain) {
        let message = texts.fill(text_id!("probe.texture_missing"), &[&term_name]);
        findings.add("texture.missing", &["texture"], message, &explains);
        return;
    }
    for (name, at) in read_at {
        if agrees(plain * probe_texel(at)) {
            let message = texts.fill(text_id!("probe.texture_where"), &[&name]);
            findings.add("texture.where", &["texture"], message, &explains);
            return;
        }
    }
    let t = probe_texel(uv);
    let swizzles = [
        ("bgr", Vec3::new(t.z, t.y, t.x)),
        ("brg", Vec3::new(t.z, t.x, t.y)),
        ("gbr", Vec3::new(t.y, t.z, t.x)),
        ("grb", Vec3::new(t.y, t.x, t.z)),
        ("rbg", Vec3::new(t.x, t.z, t.y)),
    ];
    for (name, swizzled) in swizzles {
        if agrees(plain * swizzled) {
            let message = texts.fill(text_id!("probe.texture_channels"), &[&name]);
            findings.add(
                "texture.channels",
                &["texture", "color"],
                message,
                &explains,
            );
            return;
        }
    }
    let message = texts.fill(
        text_id!("probe.texture_value"),
        &[
            &term_name,
            &show(&property.yours),
            &show(&property.expected),
        ],
    );
    // No cause found: it explains itself alone.
    let id = format!("texture.{term}");
    findings.add(&id, &["texture", term], message, &[property.id.as_str()]);
}
