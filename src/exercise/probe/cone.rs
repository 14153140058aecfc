//! The spot's cone factor: on the diffuse term 1 inside the inner angle, 0 outside the outer
//! one and away, the linear step between; none on the ambient term; the specular term dark
//! outside.

use super::{
    TINY, Term,
    property::{Answers, ConePlace, Property, PropertyId as Id, arr, close3},
    table::{CONE_STEPS, Probe},
};

/// The cone's properties, pushed onto `out`.
pub(super) fn cone_properties(answers: &Answers, out: &mut Vec<Property>) {
    let diffuse = Term::Diffuse;
    let places = [
        (ConePlace::Inside, vec![Probe::ConeInside(diffuse)]),
        (ConePlace::Outside, vec![Probe::ConeOutside(diffuse)]),
        (ConePlace::Away, vec![Probe::ConeAway(diffuse)]),
        (ConePlace::Between, steps(diffuse)),
    ];
    for (place, probes) in places {
        out.extend(factor_property(
            answers,
            Id::Cone(place),
            diffuse,
            &probes,
            0.02,
        ));
    }
    let ambient = Term::Ambient;
    let mut probes = vec![Probe::ConeInside(ambient), Probe::ConeOutside(ambient)];
    probes.push(Probe::ConeAway(ambient));
    probes.extend(steps(ambient));
    out.extend(factor_property(
        answers,
        Id::AmbientCone,
        ambient,
        &probes,
        0.003,
    ));
    if let Some((y, e)) = answers.get(Probe::ConeOutside(Term::Specular)) {
        let dark = y.is_finite() && close3(y, e);
        out.push(Property::new(Id::ConeSpecular, dark, arr(y), arr(e)));
    }
}

/// `term`'s probes between the spot's two angles.
fn steps(term: Term) -> Vec<Probe> {
    (0..CONE_STEPS.len())
        .map(|step| Probe::ConeStep(term, step))
        .collect()
}

/// The cone factor on `term` at each of `probes`: the term against itself on the spot's axis
/// (factor 1 there), so that a mistake elsewhere in the term cancels out.
fn factor_property(
    answers: &Answers,
    id: Id,
    term: Term,
    probes: &[Probe],
    tolerance: f32,
) -> Option<Property> {
    let (y0, e0) = answers.get(Probe::Alone(term))?;
    if y0.x.abs() <= TINY {
        return None;
    }
    let mut factors = (Vec::new(), Vec::new());
    for probe in probes {
        let (y, e) = answers.get(*probe)?;
        factors
            .0
            .push(if y.is_finite() { y.x / y0.x } else { f32::NAN });
        factors.1.push(e.x / e0.x);
    }
    let (yours, expected) = factors;
    let near = |(y, e): (&f32, &f32)| (y - e).abs() < tolerance * e.abs().max(1.0);
    let pass = yours.iter().zip(&expected).all(near);
    Some(Property::new(id, pass, yours, expected))
}
