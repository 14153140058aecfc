//! A verified repair in words (labs.md §13): for each edit, the part of the formula it mends
//! and what was measured there; the line and what is wrong on it; the line as the repair
//! writes it — as much as the [`Hint`] asks for.

use super::{Diagnosis, Finding, measure::part_name, measurement};
use crate::{
    exercise::{
        Exercise,
        probe::Property,
        repair::{Edit, EditKind, Hint, Repair},
    },
    text::Texts,
    text_id,
};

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
            // What was measured in that part, or else in the next part it mends (a cone that
            // darkens the terms it multiplies shows in those terms).
            let measured = (mends.iter())
                .find_map(|part| properties.iter().find(|p| !p.pass && p.term == *part))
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
                .map(|p| p.id)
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
        EditKind::MaxAdded | EditKind::AbsToMax => "max",
        EditKind::ClampAdded => "clamp",
        EditKind::CallRemoved => "call",
        EditKind::FactorRemoved | EditKind::FactorAdded => "factor",
        EditKind::Squared | EditKind::Unsquared => "square",
        EditKind::ArgumentsSwapped => "arguments",
        EditKind::Number => "number",
        EditKind::PointToDirection => "point",
        EditKind::TermAdded => "term",
        EditKind::ConditionRemoved => "condition",
        EditKind::OperatorChanged => "operator",
        EditKind::TermTakenOut => "term",
        EditKind::ReflectionWritten => "reflect",
        EditKind::DistanceWritten => "distance",
        EditKind::LengthBeforeNormalize => "normalize",
        EditKind::FieldsSwapped => "field",
        EditKind::SmoothstepToLinear => "smoothstep",
        EditKind::FactorOutOfPower => "factor",
    }
}

/// What is wrong at the edit's place, in the course's words: `Line 12: …`.
fn edit_sentence(texts: &Texts, edit: &Edit) -> String {
    let (from, to) = (code(&edit.from), code(&edit.to));
    let named = |i: usize| edit.names.get(i).map_or(String::new(), |n| code(n));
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
        EditKind::AbsToMax => texts.fill(text_id!("repair.abs_to_max"), &[&from]),
        EditKind::ClampAdded => texts.fill(text_id!("repair.clamp_added"), &[&from]),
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
        EditKind::Number => {
            // The input itself, not the conversion an integer `let` needs (`i32(…)`).
            let input = edit
                .to
                .strip_prefix("i32(")
                .and_then(|t| t.strip_suffix(')'));
            let input = input.map_or(to.clone(), code);
            texts.fill(text_id!("repair.number"), &[&from, &input])
        }
        EditKind::PointToDirection => texts.fill(text_id!("repair.point"), &[&from, &to]),
        EditKind::ConditionRemoved => texts.fill(text_id!("repair.condition"), &[&from]),
        EditKind::TermAdded => {
            let term = added.map_or(to.clone(), |a| code(a.trim_start_matches('+').trim()));
            texts.fill(text_id!("repair.term_added"), &[&from, &term])
        }
        EditKind::OperatorChanged => {
            texts.fill(text_id!("repair.operator"), &[&from, &named(0), &named(1)])
        }
        EditKind::TermTakenOut => texts.fill(
            text_id!("repair.term_taken_out"),
            &[&from, &named(0), &named(1)],
        ),
        EditKind::ReflectionWritten => texts.fill(text_id!("repair.reflection"), &[&from, &to]),
        EditKind::DistanceWritten => texts.fill(text_id!("repair.distance"), &[&from, &named(0)]),
        EditKind::LengthBeforeNormalize => {
            texts.fill(text_id!("repair.length_normalized"), &[&to, &named(0)])
        }
        EditKind::SmoothstepToLinear => texts.fill(text_id!("repair.smoothstep"), &[&from, &to]),
        EditKind::FactorOutOfPower => {
            texts.fill(text_id!("repair.out_of_power"), &[&from, &named(0)])
        }
        EditKind::FieldsSwapped => {
            texts.fill(text_id!("repair.fields_swapped"), &[&named(0), &named(1)])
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
