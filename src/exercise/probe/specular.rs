//! The specular term's own properties: its peak where V = R, its fall-off exponent (at n and
//! n/2), the camera angle where it is brightest, nothing where V·R < 0, and the highlight with
//! the light behind the surface and at a low shininess.

use bevy::math::Vec3;

use super::{
    TINY,
    property::{Answers, Property, PropertyId as Id, arr, close3},
    table::{FALLOFF_DEG, Probe, SCAN_DEG},
};

/// The specular term's properties, pushed onto `out`.
pub(super) fn specular_properties(answers: &Answers, out: &mut Vec<Property>) {
    let same = |probe: Probe, id: Id, out: &mut Vec<Property>| {
        if let Some((y, e)) = answers.get(probe) {
            out.push(Property::new(
                id,
                y.is_finite() && close3(y, e),
                arr(y),
                arr(e),
            ));
        }
    };
    same(Probe::SpecularPeak, Id::SpecularPeak, out);
    out.extend(exponent_property(answers));
    out.extend(direction_property(answers));
    same(Probe::SpecularBehind, Id::SpecularBehind, out);
    same(Probe::SpecularLightBehind, Id::SpecularLightBehind, out);
    same(Probe::SpecularLowShininess, Id::SpecularLowShininess, out);
}

/// The exponent of V·R, measured from the fall-off between the peak and [`FALLOFF_DEG`] off it,
/// at n and at n/2.
fn exponent_property(answers: &Answers) -> Option<Property> {
    let exponent = |peak: Probe, off: Probe| {
        let (yp, ep) = answers.get(peak)?;
        let (yo, eo) = answers.get(off)?;
        let cos = FALLOFF_DEG.to_radians().cos().ln();
        let m = |p: Vec3, o: Vec3| (o.x / p.x).ln() / cos;
        let measurable = yp.x > TINY && yo.x > TINY && yp.is_finite() && yo.is_finite();
        measurable.then(|| (m(yp, yo), m(ep, eo)))
    };
    let (y1, e1) = exponent(Probe::SpecularPeak, Probe::SpecularOff)?;
    let (y2, e2) = exponent(Probe::SpecularPeakHalfN, Probe::SpecularOffHalfN)?;
    let pass = (y1 - e1).abs() < 0.03 * e1 && (y2 - e2).abs() < 0.03 * e2;
    let id = Id::SpecularExponent;
    Some(Property::new(id, pass, vec![y1, y2], vec![e1, e2]))
}

/// The camera angle where the highlight is brightest; or, for a highlight that does not change
/// with the camera, that (said as such, not as its first sample).
fn direction_property(answers: &Answers) -> Option<Property> {
    let sweep = |of: &dyn Fn((Vec3, Vec3)) -> Vec3| -> Option<Vec<(i32, f32)>> {
        let scan = SCAN_DEG
            .iter()
            .map(|d| Some((*d, of(answers.get(Probe::SpecularScan(*d))?).x)));
        scan.collect()
    };
    let brightest = |samples: &[(i32, f32)]| {
        if samples.iter().any(|(_, v)| !v.is_finite()) {
            return None;
        }
        let best = samples
            .iter()
            .copied()
            .reduce(|a, b| if b.1 > a.1 { b } else { a })?;
        (best.1 > TINY).then_some(best.0 as f32)
    };
    let yours = sweep(&|(y, _)| y)?;
    let expected = brightest(&sweep(&|(_, e)| e)?)?;
    let (low, high) = (yours.iter()).fold((f32::MAX, f32::MIN), |(l, h), (_, v)| {
        (l.min(*v), h.max(*v))
    });
    if high > TINY && high - low <= 1e-3 * high {
        let id = Id::SpecularCameraBlind;
        return Some(Property::new(id, false, vec![high], vec![expected]));
    }
    let y = brightest(&yours)?;
    Some(Property::new(
        Id::SpecularDirection,
        y == expected,
        vec![y],
        vec![expected],
    ))
}
