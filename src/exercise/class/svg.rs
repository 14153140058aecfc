//! Bar charts as inline SVG: no script, no file beside the page, readable with scripts off and
//! printed as they are.

use super::html::escape;

/// One bar: its label, its value, the text written after it.
pub struct Bar {
    /// Left of the bar.
    pub label: String,
    /// Its length, from 0 to the chart's `most`.
    pub value: f64,
    /// Right of the bar (`12 / 20`).
    pub note: String,
}

/// A horizontal bar chart of `bars`, `most` the longest possible bar; `title` is its name for
/// a screen reader.
pub fn bar_chart(title: &str, bars: &[Bar], most: f64) -> String {
    const ROW: f64 = 26.0;
    const LABEL: f64 = 220.0;
    const LENGTH: f64 = 360.0;
    let height = ROW * bars.len().max(1) as f64 + 8.0;
    let width = LABEL + LENGTH + 90.0;
    let mut out = format!(
        "<svg class=\"chart\" role=\"img\" viewBox=\"0 0 {width} {height}\" width=\"{width}\" \
         height=\"{height}\" xmlns=\"http://www.w3.org/2000/svg\"><title>{}</title>",
        escape(title)
    );
    for (i, bar) in bars.iter().enumerate() {
        let y = 4.0 + ROW * i as f64;
        let length = if most > 0.0 {
            (bar.value / most).clamp(0.0, 1.0) * LENGTH
        } else {
            0.0
        };
        out += &format!(
            "<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\
             <rect x=\"{LABEL}\" y=\"{}\" width=\"{LENGTH}\" height=\"18\" class=\"track\"/>\
             <rect x=\"{LABEL}\" y=\"{}\" width=\"{length:.1}\" height=\"18\" class=\"bar\"/>\
             <text x=\"{}\" y=\"{}\">{}</text>",
            LABEL - 8.0,
            y + 14.0,
            escape(&bar.label),
            y,
            y,
            LABEL + LENGTH + 8.0,
            y + 14.0,
            escape(&bar.note),
        );
    }
    out + "</svg>"
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bar_is_as_long_as_its_share_and_labels_are_escaped() {
        let bars = [
            Bar {
                label: "a < b".into(),
                value: 5.0,
                note: "5".into(),
            },
            Bar {
                label: "c".into(),
                value: 10.0,
                note: "10".into(),
            },
        ];
        let svg = bar_chart("t", &bars, 10.0);
        assert!(svg.contains("a &lt; b"));
        assert!(
            svg.contains("width=\"180.0\"") && svg.contains("width=\"360.0\""),
            "{svg}"
        );
    }
}
