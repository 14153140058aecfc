//! The interface's fonts: egui's own, with a Hangul font after them in every family, so Latin
//! text keeps egui's look and Korean text has glyphs (egui's fonts have none).

use std::sync::Arc;

use bevy::prelude::*;
use bevy_egui::{EguiContexts, egui};

/// The Hangul font shipped in `assets/fonts/` (a KS X 1001 subset of NanumGothic under the SIL
/// OFL; `assets/fonts/README.md` says how it was made), built into the binary.
pub const HANGUL_FONT: &[u8] = include_bytes!("../../assets/fonts/PhongLabHangul-Regular.ttf");

/// egui's default fonts, with [`HANGUL_FONT`] as the last fallback of every family.
pub fn font_definitions() -> egui::FontDefinitions {
    let mut fonts = egui::FontDefinitions::default();
    fonts.font_data.insert(
        "hangul".to_owned(),
        Arc::new(egui::FontData::from_static(HANGUL_FONT)),
    );
    for family in fonts.families.values_mut() {
        family.push("hangul".to_owned());
    }
    fonts
}

/// Gives the window's egui context [`font_definitions`], once it has one.
pub(super) fn install_fonts(mut contexts: EguiContexts, mut done: Local<bool>) {
    if *done {
        return;
    }
    if let Ok(ctx) = contexts.ctx_mut() {
        ctx.set_fonts(font_definitions());
        *done = true;
    }
}

#[cfg(test)]
mod tests {
    use skrifa::{FontRef, MetadataProvider};

    use super::*;
    use crate::text::{Lang, is_hangul};

    /// Whether some font of the proportional family (the one labels use) maps `c`.
    fn covered(fonts: &egui::FontDefinitions, family: &egui::FontFamily, c: char) -> bool {
        fonts.families[family].iter().any(|name| {
            let data = &fonts.font_data[name];
            FontRef::from_index(&data.font, data.index)
                .is_ok_and(|font| font.charmap().map(c).is_some())
        })
    }

    #[test]
    fn every_korean_character_has_a_glyph_in_the_shipped_font() {
        let fonts = font_definitions();
        let hangul = FontRef::new(HANGUL_FONT).expect("the shipped font parses");
        let mut missing = Vec::new();
        for (id, text) in Lang::Ko.table() {
            for c in text.chars().filter(|c| !c.is_whitespace()) {
                let ok = if is_hangul(c) {
                    hangul.charmap().map(c).is_some()
                } else {
                    // Latin, digits and symbols come from egui's own fonts first.
                    covered(&fonts, &egui::FontFamily::Proportional, c)
                        && covered(&fonts, &egui::FontFamily::Monospace, c)
                };
                if !ok {
                    missing.push(format!("'{c}' (U+{:04X}) in {id}", c as u32));
                }
            }
        }
        assert!(
            missing.is_empty(),
            "no glyph (run assets/fonts/subset.py): {missing:?}"
        );
    }

    #[test]
    fn the_hangul_font_comes_after_egui_s_own_in_every_family() {
        let fonts = font_definitions();
        for (family, names) in &fonts.families {
            assert_eq!(
                names.last().map(String::as_str),
                Some("hangul"),
                "{family:?}"
            );
            assert!(names.len() > 1, "{family:?} keeps egui's fonts first");
        }
    }
}
