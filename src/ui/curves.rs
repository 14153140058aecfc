//! The formula's curves in the control panel (egui_plot): the specular factor against φ for
//! the current n (Blinn's `(N·H)^n` beside it when `F4` selects it), the diffuse factor
//! against θ, and the distance factor against d; each marks where the inspected point lies.
//! Every value comes from `src/lighting.rs`.

use bevy_egui::egui;
use egui_plot::{Legend, Line, Plot, PlotPoints, VLine};

use crate::{
    lab::inspector::InspectedPoint,
    lighting::{Attenuation, PhongTerms, SpecularModel, specular_power},
    text::Texts,
    text_id,
};

/// How many points each curve is drawn with.
const SAMPLES: usize = 181;

/// `max(cos φ, 0)^n` for φ from 0° to 90°: the lecture's `(V·R)^n`, φ the angle between V and R.
pub(crate) fn specular_curve(shininess: f32) -> Vec<[f64; 2]> {
    sample(0.0, 90.0, |deg| {
        specular_power(deg.to_radians().cos(), shininess)
    })
}

/// Blinn's `(N·H)^n` against the same φ: with V and L in one plane with N, the angle between
/// N and H is half the angle between V and R, so `N·H = cos(φ/2)`.
pub(crate) fn blinn_curve(shininess: f32) -> Vec<[f64; 2]> {
    sample(0.0, 90.0, |deg| {
        specular_power((deg / 2.0).to_radians().cos(), shininess)
    })
}

/// `max(cos θ, 0)` for θ from 0° to 120°, θ the angle between N and L.
pub(crate) fn diffuse_curve() -> Vec<[f64; 2]> {
    sample(0.0, 120.0, |deg| deg.to_radians().cos().max(0.0))
}

/// The distance factor for d from 0 to 20 (`1/d` starts where it falls to 20).
pub(crate) fn distance_curve(attenuation: Attenuation) -> Vec<[f64; 2]> {
    sample(0.05, 20.0, |d| attenuation.factor(d).min(20.0))
}

fn sample(from: f32, to: f32, f: impl Fn(f32) -> f32) -> Vec<[f64; 2]> {
    (0..SAMPLES)
        .map(|i| {
            let x = from + (to - from) * i as f32 / (SAMPLES - 1) as f32;
            [f64::from(x), f64::from(f(x))]
        })
        .collect()
}

/// Where the inspected point lies on each curve: φ, θ (degrees) and d (none for a
/// directional light).
pub(crate) fn marks(terms: &PhongTerms) -> (f32, f32, Option<f32>) {
    let degrees = |cos: f32| cos.clamp(-1.0, 1.0).acos().to_degrees();
    (
        degrees(terms.v_dot_r),
        degrees(terms.n_dot_l),
        terms.distance,
    )
}

/// The three plots, one under the other.
pub(crate) fn curves_section(
    ui: &mut egui::Ui,
    shininess: f32,
    model: SpecularModel,
    attenuation: Attenuation,
    inspected: Option<&InspectedPoint>,
    texts: &Texts,
) {
    let marks = inspected.and_then(|p| p.terms.first()).map(marks);
    let mark = |plot: &mut egui_plot::PlotUi, at: Option<f32>| {
        if let Some(x) = at {
            let name = texts.get(text_id!("curves.inspected"));
            plot.vline(VLine::new(name, f64::from(x)).color(egui::Color32::YELLOW));
        }
    };
    let plot = |id: &str, x_label: &str| {
        Plot::new(id.to_string())
            .height(90.0)
            .width(300.0)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .include_y(0.0)
            .include_y(1.0)
            .legend(Legend::default())
            .x_axis_label(x_label.to_string())
    };
    plot("specular curve", "φ (°)").show(ui, |plot| {
        let name = format!("max(cos φ,0)^{shininess:.0}");
        plot.line(Line::new(name, PlotPoints::from(specular_curve(shininess))));
        if model == SpecularModel::BlinnPhong {
            let name = format!("(N·H)^{shininess:.0}");
            plot.line(Line::new(name, PlotPoints::from(blinn_curve(shininess))));
        }
        mark(plot, marks.map(|m| m.0));
    });
    plot("diffuse curve", "θ (°)").show(ui, |plot| {
        plot.line(Line::new("max(cos θ,0)", PlotPoints::from(diffuse_curve())));
        mark(plot, marks.map(|m| m.1));
    });
    let label = texts.get(text_id!("panel.attenuation"));
    plot("distance curve", "d").show(ui, |plot| {
        plot.line(Line::new(
            label,
            PlotPoints::from(distance_curve(attenuation)),
        ));
        mark(plot, marks.and_then(|m| m.2));
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lighting::{LightSample, SurfaceCoefficients, phong_terms};
    use bevy::math::Vec3;

    /// Each curve's points are the formula's own values at those angles and distances: the
    /// specular and diffuse terms of a unit light with Kd = Ks = 1 and no falloff.
    #[test]
    fn the_curves_are_the_formulas_factors() {
        let n = 16.0;
        let surface = SurfaceCoefficients {
            color: Vec3::ONE,
            ka: 0.0,
            kd: 1.0,
            ks: 1.0,
            shininess: n,
        };
        let light = |l: Vec3| {
            LightSample::new(l * 1000.0, Vec3::ONE, 1.0, true).with_attenuation(Attenuation::None)
        };
        for [deg, value] in specular_curve(n).into_iter().step_by(10) {
            // L straight above, V turned φ from R (= N): the specular term alone is the curve's.
            let phi = (deg as f32).to_radians();
            let v = Vec3::new(phi.sin(), phi.cos(), 0.0);
            let t = phong_terms(&surface, &light(Vec3::Y), Vec3::ZERO, Vec3::Y, v);
            assert!((t.specular.x - value as f32).abs() < 1e-5, "φ {deg}: {t:?}");
        }
        for [deg, value] in diffuse_curve().into_iter().step_by(10) {
            let theta = (deg as f32).to_radians();
            let l = Vec3::new(theta.sin(), theta.cos(), 0.0);
            let t = phong_terms(&surface, &light(l), Vec3::ZERO, Vec3::Y, Vec3::Y);
            assert!((t.diffuse.x - value as f32).abs() < 1e-5, "θ {deg}: {t:?}");
        }
        // The distance factor written out, not taken from the code that draws it: 1/d, and
        // the quadratic 1 / (1 + 0.09·d + 0.032·d²); the plot stops at 20.
        let inverse = |d: f32| 1.0 / d;
        let quadratic = |d: f32| 1.0 / (1.0 + 0.09 * d + 0.032 * d * d);
        let cases: [(Attenuation, &dyn Fn(f32) -> f32); 2] = [
            (Attenuation::InverseDistance, &inverse),
            (Attenuation::DEFAULT_QUADRATIC, &quadratic),
        ];
        for (attenuation, factor) in cases {
            let curve = distance_curve(attenuation);
            assert_eq!(curve.len(), SAMPLES);
            for [d, value] in curve.into_iter().step_by(20) {
                let expected = factor(d as f32).min(20.0);
                assert!(
                    (expected - value as f32).abs() < 1e-4 * expected.max(1.0),
                    "{attenuation:?} at d {d}: {value} against {expected}"
                );
            }
        }
        // Blinn's curve: N·H for V at φ from R, in the plane of N and L.
        for [deg, value] in blinn_curve(n).into_iter().step_by(10) {
            let phi = (deg as f32).to_radians();
            let l = Vec3::new(-0.3f32.sin(), 0.3f32.cos(), 0.0);
            let r = Vec3::new(0.3f32.sin(), 0.3f32.cos(), 0.0);
            let v = bevy::math::Quat::from_rotation_z(-phi) * r;
            let options = crate::lighting::LightingOptions {
                specular_model: SpecularModel::BlinnPhong,
                ..Default::default()
            };
            let t = crate::lighting::phong_terms_with(
                &options,
                &surface,
                &light(l),
                Vec3::ZERO,
                Vec3::Y,
                v,
            );
            assert!((t.specular.x - value as f32).abs() < 1e-4, "φ {deg}: {t:?}");
        }
    }

    #[test]
    fn the_marks_are_the_inspected_points_angles_and_distance() {
        let surface = SurfaceCoefficients::default();
        let light = LightSample::new(Vec3::new(0.0, 2.0, 2.0), Vec3::ONE, 1.0, true);
        let t = phong_terms(&surface, &light, Vec3::ZERO, Vec3::Y, Vec3::Y);
        let (phi, theta, d) = marks(&t);
        assert!(
            (theta - 45.0).abs() < 1e-3 && (phi - 45.0).abs() < 1e-3,
            "{phi} {theta}"
        );
        assert!((d.unwrap() - 8f32.sqrt()).abs() < 1e-5);
    }
}
