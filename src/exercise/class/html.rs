//! The class report's pages: `index.html` (the class at a glance, the findings of each
//! exercise with their students and pictures, the grid of students × exercises, the files that
//! are the same once renamed) and one page a student. Plain HTML with its style inline and
//! the charts as inline SVG: it opens from the folder, with no server, network or script.

use super::{
    Cell, Class, FindingGroup, Outcome, StudentRow,
    svg::{Bar, bar_chart},
};
use crate::{
    exercise::{
        Exercise,
        report::{CaseResult, FileResult},
    },
    text::Texts,
    text_id,
};

/// `text` with HTML's special characters escaped.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out += "&amp;",
            '<' => out += "&lt;",
            '>' => out += "&gt;",
            '"' => out += "&quot;",
            '\'' => out += "&#39;",
            c => out.push(c),
        }
    }
    out
}

/// The Hangul font the report carries (the app's own, `fonts/` beside `index.html`), so that
/// Korean reads on a machine with no Korean font.
pub const FONT_FILE: &str = "PhongLabHangul-Regular.ttf";

const STYLE: &str = "body{margin:2em;color:#222;max-width:80em}\
table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:.3em .6em;text-align:left;vertical-align:top}\
td.pass{background:#e3f4e3}td.fail{background:#fbe3e3}td.error{background:#f3e3fb}td.timed_out{background:#fbf0d9}\
td.missing{background:#eee;color:#777}.chart text{font-size:13px;fill:#222}.chart .track{fill:#eee}.chart .bar{fill:#3a78c2}\
.gallery{display:flex;flex-wrap:wrap;gap:1em}.gallery figure{margin:0}.gallery img,.cases img{image-rendering:pixelated;width:96px;height:96px}\
code{background:#f4f4f4;padding:0 .2em}.note{color:#555}";

/// The page around `body`; `root` leads from the page's folder to the report's.
fn page(lang: &str, title: &str, body: &str, root: &str) -> String {
    let face =
        format!("@font-face{{font-family:'PhongLab Hangul';src:url('{root}fonts/{FONT_FILE}')}}");
    // Korean in the report's own font first (a system font may lack some syllables).
    let family = match lang {
        "ko" => "'PhongLab Hangul',system-ui,sans-serif",
        _ => "system-ui,sans-serif,'PhongLab Hangul'",
    };
    let font = format!("{face}body{{font-family:{family}}}");
    format!(
        "<!DOCTYPE html>\n<html lang=\"{lang}\"><head><meta charset=\"utf-8\">\
         <meta name=\"viewport\" content=\"width=device-width\"><title>{}</title>\
         <style>{font}{STYLE}</style></head><body>\n{body}\n</body></html>\n",
        escape(title)
    )
}

fn lang_code(texts: &Texts) -> &'static str {
    match texts.lang() {
        crate::text::Lang::Ko => "ko",
        crate::text::Lang::En => "en",
    }
}

/// An exercise's name in the report: `3. Specular`.
fn exercise_name(texts: &Texts, number: u32) -> String {
    let title = Exercise::get(number).map_or("", |e| texts.get(e.title));
    format!("{number}. {title}")
}

/// What a cell says in a few words.
fn outcome_word(texts: &Texts, outcome: &Outcome) -> String {
    texts
        .get(match outcome {
            Outcome::Pass => text_id!("report.outcome.pass"),
            Outcome::Fail(_) => text_id!("report.outcome.fail"),
            Outcome::Error(_) => text_id!("report.outcome.error"),
            Outcome::TimedOut => text_id!("report.outcome.timed_out"),
            Outcome::Missing => text_id!("report.outcome.missing"),
        })
        .to_string()
}

/// The sentence a finding is shown with: the first of its students' own (their diagnosis's
/// first finding, or the line of a file that could not be checked).
fn finding_sentence(class: &Class, number: u32, group: &FindingGroup, texts: &Texts) -> String {
    let first = group.students.first().and_then(|row| {
        let cell = class.students[*row].cells.get(&number)?;
        Some(cell_sentence(cell, texts))
    });
    first.unwrap_or_default()
}

fn cell_sentence(cell: &Cell, texts: &Texts) -> String {
    match (&cell.outcome, &cell.result) {
        (Outcome::Error(line), _) => line.clone(),
        (Outcome::TimedOut, _) => texts.get(text_id!("report.outcome.timed_out")).into(),
        (Outcome::Missing, _) => texts.get(text_id!("report.outcome.missing")).into(),
        (_, Some(result)) => (result.diagnosis.as_ref())
            .and_then(|d| d.findings.first())
            .map(|f| f.message.clone())
            .unwrap_or_default(),
        _ => String::new(),
    }
}

/// `index.html`. `thumbnails(row, exercise)` says whether the row's pictures of that exercise
/// were kept (`thumbs/<slug>-<N>-{yours,expected,difference}.png`).
pub fn index(
    class: &Class,
    same: &[(u32, Vec<usize>)],
    texts: &Texts,
    thumbnails: &dyn Fn(usize, u32) -> bool,
) -> String {
    let title = texts.fill(text_id!("report.title"), &[&class.title]);
    let mut body = format!("<h1>{}</h1>\n", escape(&title));
    let summary = [
        &class.students.len() as &dyn std::fmt::Display,
        &class.files(),
    ];
    body += &format!(
        "<p>{}</p>\n",
        escape(&texts.fill(text_id!("report.summary"), &summary))
    );
    body += &format!(
        "<h2>{}</h2>\n",
        escape(texts.get(text_id!("report.pass_rates")))
    );
    let students = class.students.len();
    let bars: Vec<Bar> = (class.exercises.iter())
        .map(|n| Bar {
            label: exercise_name(texts, *n),
            value: class.passed(*n) as f64,
            note: format!("{} / {students}", class.passed(*n)),
        })
        .collect();
    body += &bar_chart(
        texts.get(text_id!("report.pass_rates")),
        &bars,
        students as f64,
    );
    body += &format!(
        "<p>{}</p>\n",
        texts.fill(
            text_id!("report.downloads"),
            &[
                &"<a href=\"grades.csv\">grades.csv</a>",
                &"<a href=\"findings.csv\">findings.csv</a>"
            ]
        )
    );
    body += &findings_section(class, texts, thumbnails);
    body += &grid(class, texts);
    body += &same_section(class, same, texts);
    page(lang_code(texts), &title, &body, "")
}

fn findings_section(
    class: &Class,
    texts: &Texts,
    thumbnails: &dyn Fn(usize, u32) -> bool,
) -> String {
    let mut out = format!(
        "<h2>{}</h2>\n",
        escape(texts.get(text_id!("report.findings")))
    );
    for number in &class.exercises {
        let number = *number;
        out += &format!(
            "<section id=\"exercise-{number}\"><h3>{}</h3>\n",
            escape(&exercise_name(texts, number))
        );
        let groups = class.findings(number);
        if groups.is_empty() {
            out += &format!(
                "<p>{}</p></section>\n",
                escape(texts.get(text_id!("report.no_findings")))
            );
            continue;
        }
        let most = groups.iter().map(|g| g.students.len()).max().unwrap_or(0) as f64;
        let bars: Vec<Bar> = (groups.iter())
            .map(|g| Bar {
                label: g.id.clone(),
                value: g.students.len() as f64,
                note: g.students.len().to_string(),
            })
            .collect();
        out += &bar_chart(&exercise_name(texts, number), &bars, most);
        for group in &groups {
            out += &finding(class, number, group, texts, thumbnails);
        }
        out += "</section>\n";
    }
    out
}

fn finding(
    class: &Class,
    number: u32,
    group: &FindingGroup,
    texts: &Texts,
    thumbnails: &dyn Fn(usize, u32) -> bool,
) -> String {
    let count = group.students.len();
    let mut out = format!(
        "<div class=\"finding\" data-finding=\"{}\" data-count=\"{count}\"><h4><code>{}</code> — {}</h4>\n",
        escape(&group.id),
        escape(&group.id),
        escape(&texts.fill(text_id!("report.students_count"), &[&count]))
    );
    let sentence = finding_sentence(class, number, group, texts);
    if let Some(first) = group.students.first() {
        let name = &class.students[*first].name;
        out += &format!(
            "<p>{}</p>\n",
            escape(&texts.fill(text_id!("report.for_example"), &[name, &sentence]))
        );
    }
    let links: Vec<String> = (group.students.iter())
        .map(|row| student_link(&class.students[*row], "students/"))
        .collect();
    out += &format!(
        "<p>{} {}</p>\n",
        escape(texts.get(text_id!("report.students"))),
        links.join(", ")
    );
    let pictured: Vec<&usize> = (group.students.iter())
        .filter(|row| thumbnails(**row, number))
        .take(8)
        .collect();
    if !pictured.is_empty() {
        out += "<div class=\"gallery\">";
        for row in pictured {
            let student = &class.students[*row];
            out += &format!(
                "<figure>{}<figcaption>{}</figcaption></figure>",
                pictures(texts, &format!("thumbs/{}-{number}", student.slug)),
                escape(&student.name)
            );
        }
        out += "</div>\n";
    }
    out + "</div>\n"
}

/// The yours | expected | difference pictures whose files start with `stem`.
fn pictures(texts: &Texts, stem: &str) -> String {
    let mut out = String::new();
    for (name, id) in [
        ("yours", text_id!("exercise.view.yours")),
        ("expected", text_id!("exercise.view.expected")),
        ("difference", text_id!("exercise.view.difference")),
    ] {
        let alt = escape(texts.get(id));
        out += &format!("<img src=\"{stem}-{name}.png\" alt=\"{alt}\" title=\"{alt}\">");
    }
    out
}

fn student_link(student: &StudentRow, folder: &str) -> String {
    format!(
        "<a href=\"{folder}{}.html\">{}</a>",
        escape(&student.slug),
        escape(&student.name)
    )
}

fn grid(class: &Class, texts: &Texts) -> String {
    let mut out = format!(
        "<h2>{}</h2>\n<table class=\"grid\"><thead><tr><th>{}</th>",
        escape(texts.get(text_id!("report.grid"))),
        escape(texts.get(text_id!("report.student")))
    );
    for number in &class.exercises {
        out += &format!("<th>{}</th>", escape(&exercise_name(texts, *number)));
    }
    out += "</tr></thead><tbody>\n";
    for student in &class.students {
        out += &format!(
            "<tr class=\"student\"><th>{}",
            student_link(student, "students/")
        );
        if let Some(note) = &student.note {
            out += &format!(
                " <span class=\"note\">({})</span>",
                escape(&note.text(texts))
            );
        }
        out += "</th>";
        for cell in student.cells.values() {
            let name = cell.outcome.name();
            let word = outcome_word(texts, &cell.outcome);
            let finding = match &cell.outcome {
                Outcome::Fail(id) => format!("<br><code>{}</code>", escape(id)),
                _ => String::new(),
            };
            out += &format!(
                "<td class=\"{name}\"><a href=\"students/{}.html\">{}</a>{finding}</td>",
                escape(&student.slug),
                escape(&word)
            );
        }
        out += "</tr>\n";
    }
    out + "</tbody></table>\n"
}

fn same_section(class: &Class, same: &[(u32, Vec<usize>)], texts: &Texts) -> String {
    let mut out = format!(
        "<h2>{}</h2>\n<p class=\"note\">{}</p>\n",
        escape(texts.get(text_id!("report.same"))),
        escape(texts.get(text_id!("report.same_note")))
    );
    if same.is_empty() {
        return out
            + &format!(
                "<p>{}</p>\n",
                escape(texts.get(text_id!("report.none_same")))
            );
    }
    out += "<ul class=\"same\">\n";
    for (number, rows) in same {
        let links: Vec<String> = (rows.iter())
            .map(|row| student_link(&class.students[*row], "students/"))
            .collect();
        out += &format!(
            "<li>{}: {}</li>\n",
            escape(&exercise_name(texts, *number)),
            links.join(", ")
        );
    }
    out + "</ul>\n"
}

/// `students/<slug>.html`: each exercise's outcome, the diagnosis, the repair, the cases and
/// the pictures kept.
pub fn student_page(
    class: &Class,
    row: usize,
    texts: &Texts,
    thumbnails: &dyn Fn(usize, u32) -> bool,
) -> String {
    let student = &class.students[row];
    let mut body = format!(
        "<p><a href=\"../index.html\">{}</a></p><h1>{}</h1>\n",
        escape(texts.get(text_id!("report.back"))),
        escape(&student.name)
    );
    if let Some(note) = &student.note {
        body += &format!("<p class=\"note\">{}</p>\n", escape(&note.text(texts)));
    }
    for (number, cell) in &student.cells {
        body += &format!(
            "<section class=\"{}\"><h2>{} — {}</h2>\n",
            cell.outcome.name(),
            escape(&exercise_name(texts, *number)),
            escape(&outcome_word(texts, &cell.outcome))
        );
        if let Some(file) = &cell.file {
            body += &format!(
                "<p><code>{}</code></p>\n",
                escape(&file.display().to_string())
            );
        }
        let sentence = match &cell.result {
            Some(result) => result.diagnosis.as_ref().map(|d| d.message.clone()),
            None => Some(cell_sentence(cell, texts)),
        };
        let sentence = sentence.or_else(|| cell.result.as_ref()?.error.clone());
        if let Some(sentence) = sentence.filter(|s| !s.is_empty()) {
            body += &format!("<p>{}</p>\n", escape(&sentence));
        }
        if let Some(result) = &cell.result {
            body += &repair_table(result, texts);
            body += &cases_table(result, texts);
        }
        if thumbnails(row, *number) {
            let stem = format!("../thumbs/{}-{number}", student.slug);
            body += &format!("<p class=\"cases\">{}</p>\n", pictures(texts, &stem));
        }
        body += "</section>\n";
    }
    page(lang_code(texts), &student.name, &body, "../")
}

fn repair_table(result: &FileResult, texts: &Texts) -> String {
    let Some(repair) = &result.repair else {
        return String::new();
    };
    let mut out = format!(
        "<table class=\"repair\"><caption>{}</caption><tr><th>{}</th><th>{}</th><th>{}</th></tr>",
        escape(texts.get(text_id!("report.repair"))),
        escape(texts.get(text_id!("report.line"))),
        escape(texts.get(text_id!("report.written"))),
        escape(texts.get(text_id!("report.kind")))
    );
    for edit in &repair.edits {
        let kind = serde_json::to_value(edit.kind).unwrap_or_default();
        out += &format!(
            "<tr><td>{}</td><td><code>{}</code></td><td>{}</td></tr>",
            edit.line,
            escape(&edit.from),
            escape(kind.as_str().unwrap_or_default())
        );
    }
    out + "</table>\n"
}

fn cases_table(result: &FileResult, texts: &Texts) -> String {
    if result.cases.is_empty() {
        return String::new();
    }
    let row = |cells: [String; 4], tag: &str| {
        let cells = cells.map(|c| format!("<{tag}>{}</{tag}>", escape(&c)));
        format!("<tr>{}</tr>", cells.concat())
    };
    let mut out = format!(
        "<table class=\"cases\">{}",
        row(CaseResult::headings(texts), "th")
    );
    for case in &result.cases {
        out += &row(case.cells(texts), "td");
    }
    out + "</table>\n"
}
