//! The properties of each term alone: absent where the exercise does not ask for it; else
//! there, its value, what it follows, how it falls off with d, what must not change it, and
//! the texel it reads.

use super::{
    Exercise, TINY, Term,
    property::{Answers, Property, PropertyId as Id, arr, close3},
    table::{Change, Input, Probe},
};

/// `term`'s properties, pushed onto `out`.
pub(super) fn term_properties(
    exercise: &Exercise,
    answers: &Answers,
    term: Term,
    out: &mut Vec<Property>,
) {
    let Some((y0, e0)) = answers.get(Probe::Alone(term)) else {
        return;
    };
    if !term.asked(exercise) {
        out.push(absent(answers, term));
        return;
    }
    if !y0.is_finite() {
        return;
    }
    let present = y0.abs().max_element() > TINY;
    out.push(Property::new(Id::Present(term), present, arr(y0), arr(e0)));
    out.push(Property::new(
        Id::Value(term),
        close3(y0, e0),
        arr(y0),
        arr(e0),
    ));
    if !present {
        return;
    }
    for input in Input::ALL {
        let probe = Probe::Half(term, input);
        out.extend(ratio_property(
            answers,
            term,
            Id::Follows(term, input),
            probe,
        ));
    }
    out.extend(distance_property(answers, term));
    for change in Change::ALL {
        let probe = Probe::Changed(term, change);
        out.extend(ratio_property(
            answers,
            term,
            Id::Changed(term, change),
            probe,
        ));
    }
    if exercise.textured {
        for (probe, elsewhere) in [(Probe::Alone(term), false), (Probe::Uv2(term), true)] {
            if let Some((y, e)) = answers.get(probe) {
                let id = Id::Texture(term, elsewhere);
                out.push(Property::new(id, close3(y, e), arr(y), arr(e)));
            }
        }
    }
}

/// A term the exercise does not ask for: black on every probe that keeps its coefficient alone
/// (the brightest answer is the one said).
fn absent(answers: &Answers, term: Term) -> Property {
    let of_term = answers
        .all()
        .filter(|(probe, ..)| probe.term() == Some(term));
    let brightest = of_term.max_by(|a, b| {
        let size = |v: bevy::math::Vec3| v.abs().max_element();
        size(a.1).total_cmp(&size(b.1))
    });
    let (_, y, e) = brightest.expect("the term alone is a probe");
    let black = y.is_finite() && y.abs().max_element() <= TINY;
    Property::new(Id::Absent(term), black, arr(y), arr(e))
}

/// How much of the term alone is left on `probe`, against the formula: a ratio per channel (a
/// channel the formula leaves black is skipped).
pub(super) fn ratio_property(
    answers: &Answers,
    term: Term,
    id: Id,
    probe: Probe,
) -> Option<Property> {
    let (y0, e0) = answers.get(Probe::Alone(term))?;
    let (y1, e1) = answers.get(probe)?;
    if !y0.is_finite() {
        return None;
    }
    if !y1.is_finite() {
        return Some(Property::new(id, false, arr(y1), arr(e1)));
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
    Some(Property::new(id, pass, yours, expected))
}

/// The exponent of `d` in a term: the light moved to twice its distance along the same ray.
fn distance_property(answers: &Answers, term: Term) -> Option<Property> {
    let exponent = |near: bevy::math::Vec3, far: bevy::math::Vec3| {
        let c = if near.x.abs() >= near.y.abs() { 0 } else { 1 };
        (far[c] / near[c]).log2()
    };
    let (y0, e0) = answers.get(Probe::Alone(term))?;
    let (y1, e1) = answers.get(Probe::Far(term))?;
    if !y1.is_finite() || y0.max_element() <= TINY || y1.max_element() <= TINY {
        return None;
    }
    let (y, e) = (exponent(y0, y1), exponent(e0, e1));
    let pass = (y - e).abs() < 0.05;
    Some(Property::new(Id::Distance(term), pass, vec![y], vec![e]))
}
