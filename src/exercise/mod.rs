//! Exercise mode's library: the seven exercises of the handout, in its order, as data — each
//! one's name, title and lesson (both languages, in the text tables), its starter file, the
//! function the student writes and the formula its expected image uses — and the student's
//! file, checked before any GPU work ([`student_file`]). The grader ([`grader`]) probes the
//! student's function ([`probe`], run on the GPU by [`gpu_probe`]) and says what fails
//! ([`diagnosis`]); it draws the [`cases`] and compares them ([`grade`]), with each term's image
//! ([`basis`]) to fit a difference no probe explains. [`report`] is its result, typed, and
//! [`class`] a class's results put together (`phong-lab report`). A
//! student's file also lights the labs' scenes ([`scene_formula`], `--formula FILE`); both it
//! and the exercise window follow the file as editors save it ([`watch`]).

pub mod basis;
pub mod cases;
pub mod class;
pub mod diagnosis;
pub mod gpu_probe;
pub mod grade;
pub mod grader;
pub mod interpret;
pub mod probe;
#[cfg(test)]
mod probe_tests;
pub mod repair;
#[cfg(test)]
mod repair_tests;
pub mod report;
pub mod scene_formula;
pub mod student_file;
pub mod syntax;
pub mod watch;
pub mod window;

use std::path::Path;

use crate::{
    lighting::{Attenuation, LightingOptions, SpecularModel},
    material::student::StudentStage,
    text_id,
};

/// One exercise of the handout.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exercise {
    /// 1 to 7.
    pub number: u32,
    /// Its file name's part after `NN-`: `ambient`, `diffuse`, …
    pub name: &'static str,
    /// The text id of its title.
    pub title: &'static str,
    /// The text id of its lesson: what to compute, the handout's lines it follows, the inputs.
    pub lesson: &'static str,
    /// The function the student writes.
    pub stage: StudentStage,
    /// The terms of the expected image.
    pub terms: LightingOptions,
    /// The expected image's distance factor.
    pub attenuation: Attenuation,
    /// The expected image is textured (`C = texel ⊙ colour`).
    pub textured: bool,
    /// The light is a spot.
    pub spot: bool,
    /// The file `exercise start` writes.
    pub starter: &'static str,
}

const fn terms(ambient: bool, diffuse: bool, specular: bool) -> LightingOptions {
    LightingOptions {
        ambient,
        diffuse,
        specular,
        specular_model: SpecularModel::Phong,
    }
}

const ALL_TERMS: LightingOptions = terms(true, true, true);

/// The seven, in the handout's order.
pub const EXERCISES: [Exercise; 7] = [
    Exercise {
        number: 1,
        name: "ambient",
        title: text_id!("exercise.1.title"),
        lesson: text_id!("exercise.1.lesson"),
        stage: StudentStage::Fragment,
        terms: terms(true, false, false),
        attenuation: Attenuation::None,
        textured: false,
        spot: false,
        starter: include_str!("../../shaders/exercises/01-ambient.wgsl"),
    },
    Exercise {
        number: 2,
        name: "diffuse",
        title: text_id!("exercise.2.title"),
        lesson: text_id!("exercise.2.lesson"),
        stage: StudentStage::Fragment,
        terms: terms(true, true, false),
        attenuation: Attenuation::None,
        textured: false,
        spot: false,
        starter: include_str!("../../shaders/exercises/02-diffuse.wgsl"),
    },
    Exercise {
        number: 3,
        name: "specular",
        title: text_id!("exercise.3.title"),
        lesson: text_id!("exercise.3.lesson"),
        stage: StudentStage::Fragment,
        terms: ALL_TERMS,
        attenuation: Attenuation::None,
        textured: false,
        spot: false,
        starter: include_str!("../../shaders/exercises/03-specular.wgsl"),
    },
    Exercise {
        number: 4,
        name: "distance",
        title: text_id!("exercise.4.title"),
        lesson: text_id!("exercise.4.lesson"),
        stage: StudentStage::Fragment,
        terms: ALL_TERMS,
        attenuation: Attenuation::InverseDistance,
        textured: false,
        spot: false,
        starter: include_str!("../../shaders/exercises/04-distance.wgsl"),
    },
    Exercise {
        number: 5,
        name: "gouraud",
        title: text_id!("exercise.5.title"),
        lesson: text_id!("exercise.5.lesson"),
        stage: StudentStage::Vertex,
        terms: ALL_TERMS,
        attenuation: Attenuation::InverseDistance,
        textured: false,
        spot: false,
        starter: include_str!("../../shaders/exercises/05-gouraud.wgsl"),
    },
    Exercise {
        number: 6,
        name: "texture",
        title: text_id!("exercise.6.title"),
        lesson: text_id!("exercise.6.lesson"),
        stage: StudentStage::Fragment,
        terms: ALL_TERMS,
        attenuation: Attenuation::InverseDistance,
        textured: true,
        spot: false,
        starter: include_str!("../../shaders/exercises/06-texture.wgsl"),
    },
    Exercise {
        number: 7,
        name: "spot",
        title: text_id!("exercise.7.title"),
        lesson: text_id!("exercise.7.lesson"),
        stage: StudentStage::Fragment,
        terms: ALL_TERMS,
        attenuation: Attenuation::InverseDistance,
        textured: false,
        spot: true,
        starter: include_str!("../../shaders/exercises/07-spot.wgsl"),
    },
];

impl Exercise {
    /// Exercise `number` (1 to 7).
    pub fn get(number: u32) -> Option<&'static Exercise> {
        EXERCISES.iter().find(|e| e.number == number)
    }

    /// Its file's name: `04-distance.wgsl`.
    pub fn file_name(&self) -> String {
        format!("{:02}-{}.wgsl", self.number, self.name)
    }

    /// The exercise a file's name is for, by its `NN-` prefix (`04-mine.wgsl` is exercise 4).
    pub fn of_file(path: &Path) -> Option<&'static Exercise> {
        let name = path.file_name()?.to_str()?;
        let (number, rest) = name.split_once('-')?;
        let valid = number.len() == 2 && rest.ends_with(".wgsl");
        Exercise::get(number.parse().ok()?).filter(|_| valid)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::text::{Lang, Texts, is_hangul};

    #[test]
    fn seven_exercises_in_order_with_their_files_and_texts() {
        for (index, exercise) in EXERCISES.iter().enumerate() {
            assert_eq!(exercise.number, index as u32 + 1);
            let file = exercise.file_name();
            assert_eq!(Exercise::of_file(Path::new(&file)), Some(exercise));
            assert!(
                exercise
                    .starter
                    .contains(&format!("fn {}(", exercise.stage.function()))
            );
            let korean = Texts::new(Lang::Ko);
            assert!(korean.get(exercise.lesson).chars().any(is_hangul));
            assert!(Texts::new(Lang::En).get(exercise.lesson).len() > 200);
        }
        assert_eq!(Exercise::of_file(Path::new("dir/08-x.wgsl")), None);
        assert_eq!(Exercise::of_file(Path::new("4-distance.wgsl")), None);
        assert_eq!(Exercise::of_file(Path::new("04-distance.txt")), None);
    }
}
