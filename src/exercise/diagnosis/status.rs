//! Each part of the formula's status, from the properties: right, wrong, missing, or not
//! asked for (`--json`'s `terms`).

use serde::{Deserialize, Serialize};

use crate::exercise::{
    Exercise,
    probe::{ConePlace, Property, PropertyId as Id, Term},
};
use crate::lighting::Attenuation;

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
            return if failing(&|p| p.id == Id::Absent(term)) {
                Status::Wrong
            } else {
                Status::NotAsked
            };
        }
        if failing(&|p| p.id == Id::Present(term)) {
            Status::Missing
        } else if failing(&|p| p.term == t) {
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
            p.id == Id::Cone(ConePlace::Outside) && p.yours.first().is_some_and(|y| *y > 0.9)
        }),
        texture: part(exercise.textured, "texture", &|_| false),
    }
}
