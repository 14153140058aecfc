//! The class as tables for the grade book and a spreadsheet: `grades.csv` (a row per student
//! and exercise) and `findings.csv` (a row per finding of each exercise). RFC 4180: a field
//! with a comma, a quote or a line break is quoted, its quotes doubled.

use super::Class;

/// One field as CSV has it.
fn field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

fn row(fields: &[String]) -> String {
    let fields: Vec<String> = fields.iter().map(|f| field(f)).collect();
    fields.join(",") + "\r\n"
}

/// `student,exercise,outcome,pass,points,finding`: the points the exercise's (`--points`)
/// when it passes, else 0.
pub fn grades(class: &Class) -> String {
    let mut out = row(&[
        "student", "exercise", "outcome", "pass", "points", "finding",
    ]
    .map(String::from));
    for student in &class.students {
        for (number, cell) in &student.cells {
            let pass = cell.outcome == super::Outcome::Pass;
            let points = if pass { class.points[number] } else { 0.0 };
            out += &row(&[
                student.name.clone(),
                number.to_string(),
                cell.outcome.name().into(),
                pass.to_string(),
                points.to_string(),
                cell.outcome.finding().into(),
            ]);
        }
    }
    out
}

/// `exercise,finding,count,students`: the students `; `-separated, the most common first.
pub fn findings(class: &Class) -> String {
    let mut out = row(&["exercise", "finding", "count", "students"].map(String::from));
    for number in &class.exercises {
        for group in class.findings(*number) {
            let names: Vec<&str> = (group.students.iter())
                .map(|r| class.students[*r].name.as_str())
                .collect();
            out += &row(&[
                number.to_string(),
                group.id.clone(),
                group.students.len().to_string(),
                names.join("; "),
            ]);
        }
    }
    out
}

/// The rows of CSV `text`, each its fields (for tests and for reading a report back).
pub fn parse(text: &str) -> Vec<Vec<String>> {
    let mut rows = Vec::new();
    let (mut row, mut field, mut quoted) = (Vec::new(), String::new(), false);
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                field.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => row.push(std::mem::take(&mut field)),
            ('\r', false) => {}
            ('\n', false) => {
                row.push(std::mem::take(&mut field));
                rows.push(std::mem::take(&mut row));
            }
            (c, _) => field.push(c),
        }
    }
    if !field.is_empty() || !row.is_empty() {
        row.push(field);
        rows.push(row);
    }
    rows
}

#[cfg(test)]
mod tests {
    #[test]
    fn quoted_fields_read_back() {
        let text = super::row(&["a,b".into(), "say \"hi\"".into(), "c".into()]);
        assert_eq!(text, "\"a,b\",\"say \"\"hi\"\"\",c\r\n");
        assert_eq!(super::parse(&text), vec![vec!["a,b", "say \"hi\"", "c"]]);
    }
}
