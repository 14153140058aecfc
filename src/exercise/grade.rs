//! The grader's judgement over the images the check drew: a case passes at the project's parity
//! bar (99.5 % of the object's pixels within 2/255, none beyond 16/255), and a file that fails
//! gets a diagnosis — the known mistake whose image it matches in every case, or else the term
//! its difference is (a multiple of), or else no more than that it differs.

use image::RgbImage;

use super::mistakes::Mistake;
use crate::text::Texts;

/// A pixel channel this close to the expected one counts as right (rounding).
pub const WITHIN: u8 = 2;
/// The share of the object's pixels that must be within [`WITHIN`].
pub const PASS_SHARE: f64 = 0.995;
/// No pixel channel of a passing case is further off than this.
pub const MAX_WORST: u8 = 16;

/// How close one image is to another over the object's pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Closeness {
    /// The share of the object's pixels whose every channel is within [`WITHIN`].
    pub within: f64,
    /// The largest difference of any channel, in 1/255 steps.
    pub worst: u8,
    /// The sum of every channel's difference (to rank near matches).
    pub total: u64,
}

impl Closeness {
    /// Whether it is within the parity bar.
    pub fn passes(&self) -> bool {
        self.within >= PASS_SHARE && self.worst <= MAX_WORST
    }
}

/// `a` against `b` where `object` (the coverage image) is lit.
pub fn closeness(a: &RgbImage, b: &RgbImage, object: &RgbImage) -> Closeness {
    let (mut pixels, mut close, mut worst, mut total) = (0u64, 0u64, 0u8, 0u64);
    for ((pa, pb), po) in a.pixels().zip(b.pixels()).zip(object.pixels()) {
        if po.0 == [0, 0, 0] {
            continue;
        }
        pixels += 1;
        let d = (0..3).map(|c| pa.0[c].abs_diff(pb.0[c])).max().unwrap_or(0);
        worst = worst.max(d);
        total += u64::from(d);
        if d <= WITHIN {
            close += 1;
        }
    }
    let within = if pixels == 0 {
        1.0
    } else {
        close as f64 / pixels as f64
    };
    Closeness {
        within,
        worst,
        total,
    }
}

/// `|yours − expected|` per channel, amplified 32× so that one step of 1/255 shows.
pub fn difference_image(yours: &RgbImage, expected: &RgbImage) -> RgbImage {
    let mut out = yours.clone();
    for (o, e) in out.pixels_mut().zip(expected.pixels()) {
        for c in 0..3 {
            o.0[c] = (u32::from(o.0[c].abs_diff(e.0[c])) * 32).min(255) as u8;
        }
    }
    out
}

/// What one case drew: the expected image, the student's, the object's coverage, each
/// applicable mistake's and each term's alone (ambient, diffuse, specular).
#[derive(Clone, Debug)]
pub struct CaseImages {
    /// The course's formula.
    pub expected: RgbImage,
    /// The student's file.
    pub yours: RgbImage,
    /// White where the object is.
    pub coverage: RgbImage,
    /// Each mistake's image.
    pub mistakes: Vec<(Mistake, RgbImage)>,
    /// The ambient, diffuse and specular terms alone.
    pub terms: [RgbImage; 3],
}

/// What is wrong with a file that fails.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Diagnosis {
    /// It matches this known mistake in every case.
    Mistake(Mistake),
    /// Its difference is about `factor − 1` times this term (0 ambient, 1 diffuse, 2 specular):
    /// `factor` 0 means the term is missing.
    Term {
        /// 0 ambient, 1 diffuse, 2 specular.
        term: usize,
        /// What the student's term is, as a multiple of the right one.
        factor: f64,
    },
    /// Nothing known explains it.
    Unknown,
}

impl Diagnosis {
    /// The sentence for the student, in the language of `texts`.
    pub fn message(&self, texts: &Texts) -> String {
        use crate::text_id;
        let names = [
            text_id!("term.name.ambient"),
            text_id!("term.name.diffuse"),
            text_id!("term.name.specular"),
        ];
        match *self {
            Diagnosis::Mistake(mistake) => texts.get(mistake.message()).to_string(),
            Diagnosis::Term { term, factor } if factor.abs() < 0.15 => {
                texts.fill(text_id!("check.term_missing"), &[&texts.get(names[term])])
            }
            Diagnosis::Term { term, factor } => texts.fill(
                text_id!("check.term_scaled"),
                &[&texts.get(names[term]), &format_args!("{factor:.1}")],
            ),
            Diagnosis::Unknown => texts.get(text_id!("check.unknown_difference")).to_string(),
        }
    }

    /// Its name in `--json`: the mistake's id, `term` or `unknown`.
    pub fn id(&self) -> &'static str {
        match self {
            Diagnosis::Mistake(mistake) => mistake.id(),
            Diagnosis::Term { .. } => "term",
            Diagnosis::Unknown => "unknown",
        }
    }
}

/// The diagnosis of a file that fails some of `cases`.
pub fn diagnose(cases: &[CaseImages]) -> Diagnosis {
    let count = cases.first().map_or(0, |c| c.mistakes.len());
    let mut matched: Option<(Mistake, u64)> = None;
    for index in 0..count {
        let mut total = 0;
        let all = cases.iter().all(|case| {
            let close = closeness(&case.yours, &case.mistakes[index].1, &case.coverage);
            total += close.total;
            close.passes()
        });
        if all && matched.is_none_or(|(_, best)| total < best) {
            matched = Some((cases[0].mistakes[index].0, total));
        }
    }
    if let Some((mistake, _)) = matched {
        return Diagnosis::Mistake(mistake);
    }
    fit_terms(cases)
}

/// Fits `yours − expected` to the three term images by least squares over every case's object
/// pixels; names the term that explains most of it, when the fit explains most of it.
fn fit_terms(cases: &[CaseImages]) -> Diagnosis {
    let mut ata = [[0.0f64; 3]; 3];
    let mut atb = [0.0f64; 3];
    let mut samples: Vec<([f64; 3], f64)> = Vec::new();
    for case in cases {
        for (i, object) in case.coverage.pixels().enumerate() {
            if object.0 == [0, 0, 0] {
                continue;
            }
            let (x, y) = (
                i as u32 % case.coverage.width(),
                i as u32 / case.coverage.width(),
            );
            for c in 0..3 {
                let value = |image: &RgbImage| f64::from(image.get_pixel(x, y).0[c]);
                // A clamped channel says nothing of how far off the term is.
                if value(&case.yours) >= 254.0 || value(&case.expected) >= 254.0 {
                    continue;
                }
                let residual = value(&case.yours) - value(&case.expected);
                let row = [0, 1, 2].map(|t| value(&case.terms[t]));
                for a in 0..3 {
                    for b in 0..3 {
                        ata[a][b] += row[a] * row[b];
                    }
                    atb[a] += row[a] * residual;
                }
                samples.push((row, residual));
            }
        }
    }
    let Some(k) = solve3(ata, atb) else {
        return Diagnosis::Unknown;
    };
    let (mut left, mut all) = (0.0, 0.0);
    for (row, residual) in &samples {
        let fit: f64 = (0..3).map(|t| k[t] * row[t]).sum();
        left += (residual - fit).powi(2);
        all += residual.powi(2);
    }
    let term = (0..3)
        .max_by(|a, b| k[*a].abs().total_cmp(&k[*b].abs()))
        .unwrap_or(0);
    // The term's share alone must explain most of the difference.
    let alone: f64 = samples
        .iter()
        .map(|(row, residual)| (residual - k[term] * row[term]).powi(2))
        .sum();
    if all > 0.0 && left / all < 0.2 && alone / all < 0.3 && k[term].abs() > 0.1 {
        Diagnosis::Term {
            term,
            factor: 1.0 + k[term],
        }
    } else {
        Diagnosis::Unknown
    }
}

/// `m x = b` for a 3 × 3 `m` (Cramer's rule), or `None` when `m` is singular.
fn solve3(m: [[f64; 3]; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(m);
    if d.abs() < 1e-9 {
        return None;
    }
    Some([0, 1, 2].map(|col| {
        let mut mc = m;
        for row in 0..3 {
            mc[row][col] = b[row];
        }
        det(mc) / d
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flat(value: u8) -> RgbImage {
        RgbImage::from_pixel(4, 4, image::Rgb([value; 3]))
    }

    #[test]
    fn the_parity_bar_and_the_term_fit() {
        let object = flat(255);
        let close = closeness(&flat(100), &flat(102), &object);
        assert!(close.passes() && close.worst == 2);
        assert!(!closeness(&flat(100), &flat(103), &object).passes());
        // The diffuse term twice what it should be, the others right.
        let (ambient, diffuse, specular) = (flat(20), flat(50), flat(10));
        let case = CaseImages {
            expected: flat(80),
            yours: flat(130),
            coverage: object.clone(),
            mistakes: Vec::new(),
            terms: [ambient, diffuse.clone(), specular],
        };
        let mut second = case.clone();
        second.terms = [flat(40), flat(30), flat(5)];
        second.expected = flat(75);
        second.yours = flat(105);
        let mut third = case.clone();
        third.terms = [flat(10), flat(10), flat(60)];
        third.expected = flat(80);
        third.yours = flat(90);
        let diagnosis = diagnose(&[case, second, third]);
        let Diagnosis::Term { term, factor } = diagnosis else {
            panic!("{diagnosis:?}");
        };
        assert_eq!(term, 1);
        assert!((factor - 2.0).abs() < 0.05, "{factor}");
        assert_eq!(solve3([[0.0; 3]; 3], [1.0; 3]), None);
        assert_eq!(
            difference_image(&flat(10), &flat(11)).get_pixel(0, 0).0,
            [32; 3]
        );
    }
}
