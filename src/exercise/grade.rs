//! The grader's judgement over the images the check drew: a case passes at the project's parity
//! bar (99.5 % of the object's pixels within 2/255, none beyond 16/255, and the object covering
//! at least [`MIN_COVERED`] pixels). When every probe agrees and a case still fails, the
//! difference is fitted to the term images to say which term it is.

use image::RgbImage;

use super::probe::Term;

/// A pixel channel this close to the expected one counts as right (rounding).
pub const WITHIN: u8 = 2;
/// The share of the object's pixels that must be within [`WITHIN`].
pub const PASS_SHARE: f64 = 0.995;
/// No pixel channel of a passing case is further off than this.
pub const MAX_WORST: u8 = 16;
/// The fewest of the object's pixels a case passes on (an empty image proves nothing).
pub const MIN_COVERED: u64 = 400;

/// How close one image is to another over the object's pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Closeness {
    /// The share of the object's pixels whose every channel is within [`WITHIN`].
    pub within: f64,
    /// The largest difference of any channel, in 1/255 steps.
    pub worst: u8,
    /// The sum of every channel's difference (to rank near matches).
    pub total: u64,
    /// How many of the image's pixels are the object's.
    pub covered: u64,
}

impl Closeness {
    /// Whether it is within the parity bar.
    pub fn passes(&self) -> bool {
        self.within >= PASS_SHARE && self.worst <= MAX_WORST && self.covered >= MIN_COVERED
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
        covered: pixels,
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

/// What one case drew: the expected image, the student's, the object's coverage and each
/// term alone (ambient, diffuse, specular).
#[derive(Clone, Debug)]
pub struct CaseImages {
    /// The course's formula.
    pub expected: RgbImage,
    /// The student's file.
    pub yours: RgbImage,
    /// White where the object is.
    pub coverage: RgbImage,
    /// The ambient, diffuse and specular terms alone.
    pub terms: [RgbImage; 3],
}

/// Fits `yours − expected` to the three term images by least squares over every case's object
/// pixels: the term that explains most of it and what the student's term is as a multiple of
/// the right one (0: missing), when the fit explains most of it.
pub fn fit_terms(cases: &[CaseImages]) -> Option<(Term, f64)> {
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
    let k = solve3(ata, atb)?;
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
    (all > 0.0 && left / all < 0.2 && alone / all < 0.3 && k[term].abs() > 0.1)
        .then(|| (Term::ALL[term], 1.0 + k[term]))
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
        RgbImage::from_pixel(32, 32, image::Rgb([value; 3]))
    }

    #[test]
    fn the_parity_bar_and_the_term_fit() {
        let object = RgbImage::from_pixel(32, 32, image::Rgb([255; 3]));
        let close = closeness(&flat(100), &flat(102), &object);
        assert!(close.passes() && close.worst == 2);
        assert!(!closeness(&flat(100), &flat(103), &object).passes());
        // An object that covers nothing (or next to nothing) proves nothing.
        let nothing = RgbImage::new(32, 32);
        let empty = closeness(&flat(100), &flat(100), &nothing);
        assert_eq!((empty.covered, empty.passes()), (0, false));
        let mut speck = nothing.clone();
        speck.put_pixel(3, 3, image::Rgb([255; 3]));
        assert!(!closeness(&flat(100), &flat(100), &speck).passes());
        // The diffuse term twice what it should be, the others right.
        let (ambient, diffuse, specular) = (flat(20), flat(50), flat(10));
        let case = CaseImages {
            expected: flat(80),
            yours: flat(130),
            coverage: object.clone(),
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
        let (term, factor) = fit_terms(&[case, second, third]).unwrap();
        assert_eq!(term, Term::Diffuse);
        assert!((factor - 2.0).abs() < 0.05, "{factor}");
        assert_eq!(solve3([[0.0; 3]; 3], [1.0; 3]), None);
    }

    /// A doubled term that saturates a channel says nothing there of how far off it is: the
    /// fit leaves clamped channels out, and still finds 2×.
    #[test]
    fn the_term_fit_leaves_clamped_channels_out() {
        let image = |f: &dyn Fn(u32) -> u8| RgbImage::from_fn(32, 32, |x, _| image::Rgb([f(x); 3]));
        let diffuse = |x: u32| (20 + 7 * x) as u8;
        let ambient = |x: u32| (30 + (x % 5) * 3) as u8;
        let expected = |x: u32| ambient(x) + diffuse(x);
        // The student's diffuse term is twice the formula's, clamped at 255 where it overflows.
        let yours = |x: u32| (u32::from(ambient(x)) + 2 * u32::from(diffuse(x))).min(255) as u8;
        assert!((0..32).any(|x| yours(x) == 255), "some channels clamp");
        let case = CaseImages {
            expected: image(&expected),
            yours: image(&yours),
            coverage: RgbImage::from_pixel(32, 32, image::Rgb([255; 3])),
            terms: [
                image(&ambient),
                image(&diffuse),
                image(&|x| (x % 3) as u8 * 10),
            ],
        };
        let (term, factor) = fit_terms(&[case]).unwrap();
        assert_eq!(term, Term::Diffuse);
        assert!((factor - 2.0).abs() < 0.05, "{factor}");
    }

    #[test]
    fn one_step_of_difference_shows() {
        assert_eq!(
            difference_image(&flat(10), &flat(11)).get_pixel(0, 0).0,
            [32; 3]
        );
    }
}
