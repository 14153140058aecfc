//! What a failing file is told (labs.md §11, §13). A cause is named only when a verified
//! [`Repair`] shows it: the edit of the student's own line, in the course's words, at the
//! [`Hint`] level asked for ([`Diagnosis::repaired`]). Without one, the failing [`Property`]s
//! are said as what they are, measurements ("with the light moved from 35° to 60° the diffuse
//! term becomes ×0.86; the formula's ×0.62"), one finding per part of the formula
//! ([`diagnose`]): incomplete, never wrong.

mod measure;
mod repaired;
mod status;

use serde::{Deserialize, Serialize};

pub use measure::measurement;
pub use status::{Status, TermStatus, term_status};

use super::{
    Exercise,
    probe::{Answers, Property, PropertyId},
};
use crate::{text::Texts, text_id};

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
    /// `term`, `condition`, `clamp`).
    pub tags: Vec<String>,
    /// The sentence for the student.
    pub message: String,
    /// The ids of the failing properties it explains.
    pub explains: Vec<PropertyId>,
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
        let explains = failing.iter().map(|p| p.id).collect();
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
            Some(found) => found.explains.push(property.id),
            None => findings.push(Finding {
                id: format!("measured.{}", property.id),
                tags: vec![tag],
                message: property.message.clone(),
                explains: vec![property.id],
            }),
        }
    }
    Diagnosis::from_findings(findings, texts)
}
