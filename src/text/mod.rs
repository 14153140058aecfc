//! Every word the window shows, in English and in Korean (the course's language): one table
//! per language (`src/text/en.rs`, `src/text/ko.rs`), looked up by id. Ids are written with
//! [`text_id!`](crate::text_id), which refuses to compile an id that either table lacks, so a
//! label can never come out empty or in the wrong language.
//!
//! Scenes from outside the crate may use plain text where an id goes: text that no table
//! knows is shown as it is. [`TextsAppExt::add_texts`] gives such text its translations.

mod en;
mod ko;

use std::fmt::Display;

use bevy::prelude::*;

/// A language the interface speaks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, clap::ValueEnum)]
pub enum Lang {
    /// English.
    #[default]
    En,
    /// 한국어 (Korean), the lecture's language.
    Ko,
}

impl Lang {
    /// Both languages.
    pub const ALL: [Lang; 2] = [Lang::En, Lang::Ko];

    /// The language the locale asks for: the first of `LC_ALL`, `LC_MESSAGES` and `LANG` that
    /// is set and not empty decides; `ko…` (`ko_KR.UTF-8`) is Korean, anything else English.
    pub fn from_locale() -> Self {
        Self::from_locale_vars(|name| std::env::var(name).ok())
    }

    /// [`Lang::from_locale`] with the variables read through `var` (for tests).
    pub fn from_locale_vars(var: impl Fn(&str) -> Option<String>) -> Self {
        let value = ["LC_ALL", "LC_MESSAGES", "LANG"]
            .iter()
            .filter_map(|name| var(name))
            .find(|value| !value.is_empty());
        match value {
            Some(value) if value.starts_with("ko") => Lang::Ko,
            _ => Lang::En,
        }
    }

    /// The built-in table of this language: `(id, text)` rows.
    pub fn table(self) -> &'static [(&'static str, &'static str)] {
        match self {
            Lang::En => en::TEXTS,
            Lang::Ko => ko::TEXTS,
        }
    }
}

/// The word for `value` on the command line and in `--state`: its clap name (`blinn-phong`).
pub fn value_name(value: impl clap::ValueEnum) -> String {
    value
        .to_possible_value()
        .map_or_else(String::new, |v| v.get_name().to_string())
}

/// Whether both built-in tables have `id`: what [`text_id!`](crate::text_id) checks while
/// compiling.
pub const fn is_known(id: &str) -> bool {
    table_has(en::TEXTS, id) && table_has(ko::TEXTS, id)
}

const fn table_has(table: &[(&str, &str)], id: &str) -> bool {
    let mut row = 0;
    while row < table.len() {
        if str_eq(table[row].0, id) {
            return true;
        }
        row += 1;
    }
    false
}

const fn str_eq(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// A text id that both built-in tables have, checked while compiling:
/// `text_id!("panel.material")` is `"panel.material"`, and an id that a table lacks is a
/// compile error naming it:
///
/// ```compile_fail
/// let label = phong_lab::text_id!("panel.no_such_text");
/// ```
#[macro_export]
macro_rules! text_id {
    ($id:literal) => {{
        const _: () = assert!(
            $crate::text::is_known($id),
            concat!(
                "text '",
                $id,
                "' is missing from src/text/en.rs or src/text/ko.rs"
            )
        );
        $id
    }};
}

/// The interface's language and its words: the built-in table, and any a scene added.
#[derive(Resource, Clone, Debug, Default)]
pub struct Texts {
    lang: Lang,
    added: Vec<(Lang, &'static [(&'static str, &'static str)])>,
}

impl Texts {
    /// The texts of `lang`.
    pub fn new(lang: Lang) -> Self {
        Self {
            lang,
            added: Vec::new(),
        }
    }

    /// The language shown.
    pub fn lang(&self) -> Lang {
        self.lang
    }

    /// Shows `lang` from now on (added translations are kept).
    pub fn set_lang(&mut self, lang: Lang) {
        self.lang = lang;
    }

    /// The text of `id` in the language shown: added tables first, then the built-in one; an
    /// id that none has is shown as it is (plain text from a scene outside the crate).
    pub fn get<'a>(&'a self, id: &'a str) -> &'a str {
        let added = self
            .added
            .iter()
            .rev()
            .filter(|(lang, _)| *lang == self.lang)
            .map(|(_, table)| *table);
        added
            .chain(std::iter::once(self.lang.table()))
            .find_map(|table| table.iter().find(|(key, _)| *key == id))
            .map_or(id, |(_, text)| text)
    }

    /// An object's `Name` as the interface shows it: `object.STEM` of the table, with any
    /// number the name ends in kept (`planet-2` is "행성-2" in Korean, `flake 12` "눈송이 12");
    /// a name no table has is shown as it is.
    pub fn object_name(&self, name: &str) -> String {
        // A number or a capital letter at the end is the object's own ("planet-2", "cube face A").
        let stem = name.trim_end_matches(|c: char| c.is_ascii_digit() || c.is_ascii_uppercase());
        let stem = stem.strip_suffix(['-', ' ']).unwrap_or(stem);
        let id = format!("object.{}", stem.replace(' ', "_"));
        match self.get(&id) {
            text if text == id => name.to_string(),
            text => format!("{text}{}", &name[stem.len()..]),
        }
    }

    /// The text of `id` with its placeholders `{0}`, `{1}`… replaced by `args`.
    pub fn fill(&self, id: &str, args: &[&dyn Display]) -> String {
        fill(self.get(id), args)
    }
}

/// `template` with `{0}`, `{1}`… replaced by `args` (in any order: Korean puts words where
/// English does not).
pub fn fill(template: &str, args: &[&dyn Display]) -> String {
    let mut out = template.to_string();
    for (i, arg) in args.iter().enumerate() {
        out = out.replace(&format!("{{{i}}}"), &arg.to_string());
    }
    out
}

/// The placeholders `{0}`, `{1}`… a text uses, in order of number.
pub fn placeholders(text: &str) -> Vec<usize> {
    (0..10)
        .filter(|i| text.contains(&format!("{{{i}}}")))
        .collect()
}

/// Adding translations for a scene's own text.
pub trait TextsAppExt {
    /// Adds `table`'s `(id, text)` rows to `lang`: an outside scene's labels, which are their
    /// own ids (plain English, say), get their Korean this way.
    ///
    /// ```
    /// use bevy::prelude::*;
    /// use phong_lab::text::{Lang, Texts, TextsAppExt};
    ///
    /// let mut app = App::new();
    /// app.insert_resource(Texts::new(Lang::Ko))
    ///     .add_texts(Lang::Ko, &[("spin the cube", "정육면체 회전")]);
    /// let texts = app.world().resource::<Texts>();
    /// assert_eq!(texts.get("spin the cube"), "정육면체 회전");
    /// assert_eq!(texts.get("not translated"), "not translated");
    /// ```
    fn add_texts(
        &mut self,
        lang: Lang,
        table: &'static [(&'static str, &'static str)],
    ) -> &mut Self;
}

impl TextsAppExt for App {
    fn add_texts(
        &mut self,
        lang: Lang,
        table: &'static [(&'static str, &'static str)],
    ) -> &mut Self {
        self.world_mut()
            .get_resource_or_init::<Texts>()
            .added
            .push((lang, table));
        self
    }
}

/// Whether `c` is Hangul (a syllable or a jamo).
pub fn is_hangul(c: char) -> bool {
    matches!(c, '\u{AC00}'..='\u{D7A3}' | '\u{1100}'..='\u{11FF}' | '\u{3130}'..='\u{318F}')
}

/// Keeps the [`Texts`] resource the app was given (English if none).
pub(crate) fn plugin(app: &mut App) {
    app.init_resource::<Texts>();
}

#[cfg(test)]
mod tests {
    use std::collections::HashSet;

    use super::*;

    #[test]
    fn both_tables_have_every_id_once_with_the_same_placeholders() {
        for lang in Lang::ALL {
            let mut seen = HashSet::new();
            for (id, text) in lang.table() {
                assert!(seen.insert(id), "{lang:?}: '{id}' twice");
                assert!(!text.trim().is_empty(), "{lang:?}: '{id}' is empty");
            }
        }
        let ids = |lang: Lang| lang.table().iter().map(|(id, _)| *id).collect::<Vec<_>>();
        let (en_ids, ko_ids) = (ids(Lang::En), ids(Lang::Ko));
        for id in &en_ids {
            assert!(ko_ids.contains(id), "'{id}' has no Korean");
        }
        for id in &ko_ids {
            assert!(en_ids.contains(id), "'{id}' has no English");
        }
        let texts = |lang: Lang| Texts::new(lang);
        for id in en_ids {
            let (en, ko) = (texts(Lang::En), texts(Lang::Ko));
            assert_eq!(
                placeholders(en.get(id)),
                placeholders(ko.get(id)),
                "'{id}': the languages fill different blanks"
            );
        }
    }

    #[test]
    fn korean_is_korean_and_english_is_not() {
        for (id, text) in Lang::En.table() {
            assert!(!text.chars().any(is_hangul), "English '{id}' has Hangul");
        }
        for (id, text) in Lang::Ko.table() {
            // Symbols (N·L, Ka) are the same in both; words are not.
            let english = Texts::new(Lang::En);
            let words = english
                .get(id)
                .chars()
                .filter(|c| c.is_alphabetic())
                .count();
            assert!(
                words <= 3 || text.chars().any(is_hangul),
                "Korean '{id}' is \"{text}\""
            );
        }
    }

    #[test]
    fn the_locale_picks_the_language_lc_all_first() {
        let vars = |pairs: &'static [(&'static str, &'static str)]| {
            move |name: &str| {
                pairs
                    .iter()
                    .find(|(key, _)| *key == name)
                    .map(|(_, value)| value.to_string())
            }
        };
        assert_eq!(
            Lang::from_locale_vars(vars(&[("LANG", "ko_KR.UTF-8")])),
            Lang::Ko
        );
        assert_eq!(
            Lang::from_locale_vars(vars(&[("LANG", "en_US.UTF-8")])),
            Lang::En
        );
        assert_eq!(Lang::from_locale_vars(vars(&[])), Lang::En);
        assert_eq!(
            Lang::from_locale_vars(vars(&[("LC_ALL", "C"), ("LANG", "ko_KR.UTF-8")])),
            Lang::En
        );
        assert_eq!(
            Lang::from_locale_vars(vars(&[
                ("LC_ALL", ""),
                ("LC_MESSAGES", "ko"),
                ("LANG", "C")
            ])),
            Lang::Ko
        );
    }

    #[test]
    fn object_names_keep_their_numbers() {
        let ko = Texts::new(Lang::Ko);
        assert_eq!(ko.object_name("planet-2"), "행성-2");
        assert_eq!(ko.object_name("flake 12"), "눈송이 12");
        assert_eq!(ko.object_name("lower body"), "아래 몸체");
        assert_eq!(ko.object_name("cube face C"), "정육면체 면 C");
        assert_eq!(ko.object_name("my cube"), "my cube");
        assert_eq!(Texts::new(Lang::En).object_name("moon-3"), "moon-3");
    }

    #[test]
    fn placeholders_fill_in_any_order() {
        assert_eq!(fill("{1} 다음 {0}", &[&"a", &2]), "2 다음 a");
        assert_eq!(placeholders("{0} ({1}° / {2}°)"), vec![0, 1, 2]);
    }
}
