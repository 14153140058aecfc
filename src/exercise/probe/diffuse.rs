//! The diffuse term's own properties: it follows N·L as the light goes round, and is black
//! behind the surface.

use super::{
    Term,
    property::{Answers, Property, PropertyId as Id, arr, close3},
    table::Probe,
    terms::ratio_property,
};

/// The diffuse term's properties, pushed onto `out`.
pub(super) fn diffuse_properties(answers: &Answers, out: &mut Vec<Property>) {
    let diffuse = Term::Diffuse;
    out.extend(ratio_property(
        answers,
        diffuse,
        Id::DiffuseCosine,
        Probe::DiffuseAngle60,
    ));
    if let Some((y, e)) = answers.get(Probe::DiffuseBehind) {
        let black = y.is_finite() && close3(y, e);
        out.push(Property::new(Id::DiffuseBehind, black, arr(y), arr(e)));
    }
}
