//! Which way a motion goes ([`Sign`]), and how the status lines and `--state` write it.

use serde::Serialize;
use serde_json::{Value, json};

use crate::{text::Texts, text_id};

/// Which way something turns or moves: `+` (lower-case key) or `−` (Shift).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Sign {
    /// The positive direction (a positive angle by the right-hand rule).
    #[default]
    Plus,
    /// The negative direction.
    Minus,
}

impl Sign {
    /// +1 or −1.
    pub fn value(self) -> f32 {
        match self {
            Sign::Plus => 1.0,
            Sign::Minus => -1.0,
        }
    }

    /// The other direction.
    pub fn opposite(self) -> Sign {
        match self {
            Sign::Plus => Sign::Minus,
            Sign::Minus => Sign::Plus,
        }
    }

    /// `"+"` or `"-"`, as `--state` writes a motion.
    pub fn symbol(self) -> &'static str {
        match self {
            Sign::Plus => "+",
            Sign::Minus => "-",
        }
    }

    /// `"+"` or `"−"` (a minus sign), as the help overlay shows a motion.
    pub fn display_symbol(self) -> &'static str {
        match self {
            Sign::Plus => "+",
            Sign::Minus => "−",
        }
    }

    /// `Some(sign)` becomes `None` when the same sign comes again, `Some(sign)` otherwise: a
    /// key that starts a motion stops it when pressed again.
    pub fn toggle(motion: &mut Option<Sign>, sign: Sign) {
        *motion = if *motion == Some(sign) {
            None
        } else {
            Some(sign)
        };
    }
}

/// A motion for the status lines: `+`, `−`, or "still" in the language shown.
pub fn motion_text(texts: &Texts, motion: Option<Sign>) -> &str {
    match motion {
        Some(sign) => sign.display_symbol(),
        None => texts.get(text_id!("value.still")),
    }
}

/// A motion as `--state` writes it: `"+"`, `"-"` or `null` when still.
pub fn motion_json(motion: Option<Sign>) -> Value {
    motion.map_or(Value::Null, |sign| json!(sign.symbol()))
}
