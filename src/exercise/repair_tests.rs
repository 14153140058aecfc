//! The repair search on the CPU (labs.md §13), on the project's files of students: every right
//! file runs as the formula in the interpreter, each usual mistake is repaired at the line
//! that differs from the reference solution, and no right file is "repaired".

use std::path::{Path, PathBuf};

use super::{
    EXERCISES, Exercise,
    probe::probe_table,
    repair::{
        EditKind, Probes, Quantity, Repair, candidate_edits, candidate_edits_knowing, find_repairs,
        known_locals,
    },
};

fn folder(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/exercises")
        .join(name)
}

/// The `.wgsl` files of `folder`, by name.
fn files(folder: &Path) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = std::fs::read_dir(folder)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "wgsl"))
        .collect();
    out.sort();
    out
}

/// Whether the file's first line says it passes (`// expect: pass`).
fn expected_to_pass(source: &str) -> bool {
    source.lines().next().unwrap_or_default().trim() == "// expect: pass"
}

fn repairs_of(exercise: &Exercise, source: &str) -> Vec<Repair> {
    let table = probe_table(exercise);
    find_repairs(source, &Probes::new(exercise, &table, exercise.stage), 3)
}

fn all_agree(exercise: &Exercise, source: &str) -> bool {
    let table = probe_table(exercise);
    let probes = Probes::new(exercise, &table, exercise.stage);
    probes
        .answers(source)
        .is_some_and(|answers| probes.agreeing(&answers) == table.entries.len())
}

#[test]
fn every_reference_solution_runs_on_the_cpu_as_the_formula() {
    for exercise in &EXERCISES {
        let path = folder("").join(exercise.file_name());
        let source = std::fs::read_to_string(&path).unwrap();
        assert!(all_agree(exercise, &source), "{}", path.display());
        assert!(repairs_of(exercise, &source).is_empty());
    }
}

/// A function that takes derivatives (the fragment stage's alone) is run here, derivatives 0:
/// `fwidth` added to a right file leaves it right, and a wrong one is still repaired.
#[test]
fn derivatives_are_zero_at_a_probe() {
    use super::{interpret::takes_derivatives, student_file::probe_module};
    let exercise = &EXERCISES[1];
    let path = folder("").join(exercise.file_name());
    let reference = std::fs::read_to_string(path).unwrap();
    let line = "normalize(fragment.normal)";
    assert!(reference.contains(line));
    let with = "normalize(fragment.normal + 0.0 * fwidth(fragment.position))";
    let source = reference.replace(line, with);
    assert!(takes_derivatives(&probe_module(&source).unwrap()));
    assert!(!takes_derivatives(&probe_module(&reference).unwrap()));
    assert!(all_agree(exercise, &source));
    let wrong = source.replace("material.kd", "material.ka");
    assert!(!all_agree(exercise, &wrong));
    let repairs = repairs_of(exercise, &wrong);
    assert!(repairs.first().is_some_and(|r| r.apply(&wrong) == source));
}

/// Each usual mistake is the reference solution with a line or two changed: its repair is on
/// those lines, and the repaired file agrees with the formula.
#[test]
fn the_usual_mistakes_are_repaired_on_their_own_lines() {
    let mut unrepaired = Vec::new();
    let mut elsewhere = Vec::new();
    for path in files(&folder("mistakes")) {
        let exercise = Exercise::of_file(&path).unwrap();
        let source = std::fs::read_to_string(&path).unwrap();
        if source.contains("fn shade(") && exercise.number == 5 {
            continue; // per pixel where exercise 5 is per vertex: no edit of a line mends it
        }
        let reference = std::fs::read_to_string(folder("").join(exercise.file_name())).unwrap();
        let changed: Vec<u32> = source
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim_start().starts_with("//") && !reference.contains(*l))
            .map(|(i, _)| i as u32 + 1)
            .collect();
        let Some(repair) = repairs_of(exercise, &source).into_iter().next() else {
            unrepaired.push(path.display().to_string());
            continue;
        };
        for edit in &repair.edits {
            if !changed.contains(&edit.line) {
                elsewhere.push(format!(
                    "{}: {edit:?} is not on the changed lines {changed:?}",
                    path.display()
                ));
            }
        }
        assert!(all_agree(exercise, &repair.apply(&source)));
        assert!(!repair.mends.iter().all(Vec::is_empty), "{repair:?}");
    }
    assert!(elsewhere.is_empty(), "{}", elsewhere.join("\n"));
    assert!(unrepaired.is_empty(), "{unrepaired:?}");
}

/// A repair on the line of a `let` that then holds one of the formula's quantities is told in
/// that quantity's part: a spot's cos θ written with L is the cone's mistake, though the
/// terms it darkens mend more properties.
#[test]
fn a_repair_is_told_in_the_part_its_line_computes() {
    let reference = std::fs::read_to_string(folder("").join("07-spot.wgsl")).unwrap();
    let wrong = "let cos_theta = dot(l, light.direction);";
    let source = reference.replace("let cos_theta = dot(-l, light.direction);", wrong);
    assert!(source.contains(wrong));
    let repair = repairs_of(&EXERCISES[6], &source)
        .into_iter()
        .next()
        .unwrap();
    assert_eq!(repair.edits.len(), 1, "{repair:?}");
    assert_eq!(
        (repair.edits[0].from.as_str(), repair.edits[0].line),
        ("l", 11)
    );
    assert_eq!(
        repair.mends[0].first().map(String::as_str),
        Some("cone"),
        "{repair:?}"
    );
}

/// On the classes written by people who never saw the grader: no right file is repaired, and
/// at least as many wrong ones as when the search was written are (BENCHMARKS.md).
#[test]
fn the_classes_files_are_repaired_where_an_edit_mends_them() {
    let mut repaired = 0;
    let mut wrong = 0;
    for name in ["students", "heldout-1", "heldout-2"] {
        for path in files(&folder(name)) {
            let exercise = Exercise::of_file(&path).unwrap();
            let source = std::fs::read_to_string(&path).unwrap();
            let repairs = repairs_of(exercise, &source);
            if expected_to_pass(&source) {
                assert!(repairs.is_empty(), "{}: {repairs:?}", path.display());
                continue;
            }
            wrong += 1;
            if let Some(repair) = repairs.first() {
                repaired += 1;
                assert!(all_agree(exercise, &repair.apply(&source)));
                assert!(repair.edits.len() <= 2);
            }
        }
    }
    assert_eq!(wrong, 166);
    println!("{repaired} of {wrong} repaired on the CPU");
    // What one candidate costs (printed for BENCHMARKS.md, not held to a time): every single
    // edit of the students' files parsed, validated and run on the probe table.
    let started = std::time::Instant::now();
    let mut tried = 0;
    for path in files(&folder("students")) {
        let exercise = Exercise::of_file(&path).unwrap();
        let source = std::fs::read_to_string(&path).unwrap();
        let table = probe_table(exercise);
        let probes = Probes::new(exercise, &table, exercise.stage);
        for edit in candidate_edits(&source) {
            let edited = Repair {
                edits: vec![edit],
                verified: false,
                mends: Vec::new(),
            };
            let _ = probes.answers(&edited.apply(&source));
            tried += 1;
        }
    }
    let seconds = started.elapsed().as_secs_f64();
    println!(
        "{tried} single edits of 72 files run on the probe table in {seconds:.1} s: {:.0} a second",
        tried as f64 / seconds
    );
    assert!(repaired >= REPAIRED_AT_LEAST, "{repaired} of {wrong}");
}

/// The wrong files of the three classes the CPU search repairs (measured: BENCHMARKS.md).
const REPAIRED_AT_LEAST: usize = 146;

#[test]
fn the_edits_are_the_kinds_a_person_makes() {
    let source = "fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {\n\
        let n = normalize(fragment.normal);\n\
        let l = fragment.position - light.position;\n\
        let d = length(l);\n\
        let back = abs(dot(n, l));\n\
        let far = select(0.0, 1.0, d > 2.0);\n\
        let spec = material.ks * pow(dot(n, l), 32.0) / d;\n\
        return material.kd * max(dot(n, l), 0.0) * light.color / (d * d) + back + spec;\n\
        }\n";
    let edits = candidate_edits(source);
    let has = |kind: EditKind, from: &str, to: &str| {
        edits
            .iter()
            .any(|e| e.kind == kind && e.from == from && e.to == to)
    };
    assert!(has(EditKind::Field, "material.kd", "material.ks"));
    assert!(has(EditKind::Local, "n", "l"));
    assert!(has(
        EditKind::Sign,
        "fragment.position - light.position",
        "light.position - fragment.position"
    ));
    assert!(has(
        EditKind::NormalizeRemoved,
        "normalize(fragment.normal)",
        "fragment.normal"
    ));
    assert!(has(EditKind::Unsquared, "d * d", "d"));
    assert!(has(EditKind::ArgumentsSwapped, "dot(n, l)", "dot(l, n)"));
    assert!(has(
        EditKind::CallRemoved,
        "max(dot(n, l), 0.0)",
        "dot(n, l)"
    ));
    assert!(has(
        EditKind::AbsToMax,
        "abs(dot(n, l))",
        "max(dot(n, l), 0.0)"
    ));
    let max_in_abs = (edits.iter())
        .any(|e| e.kind == EditKind::MaxAdded && e.from == "dot(n, l)" && e.line == 5);
    assert!(
        !max_in_abs,
        "a max inside an abs is said as the abs turned to a max"
    );
    assert!(has(
        EditKind::NormalizeAdded,
        "fragment.normal",
        "normalize(fragment.normal)"
    ));
    assert!(has(EditKind::MaxAdded, "back", "max(back, 0.0)"));
    assert!(has(
        EditKind::PointToDirection,
        "light.position",
        "(light.position - fragment.position)"
    ));
    assert!(has(
        EditKind::ConditionRemoved,
        "select(0.0, 1.0, d > 2.0)",
        "1.0"
    ));
    assert!(has(EditKind::Number, "32.0", "material.shininess"));
    let spec = "material.ks * pow(dot(n, l), 32.0) / d";
    let undivided = "material.ks * pow(dot(n, l), 32.0)";
    assert!(has(EditKind::FactorRemoved, spec, undivided));
    assert!(has(
        EditKind::Squared,
        spec,
        &format!("{undivided} / (d * d)")
    ));
    // A sum gets its factor outside parentheses; a unit vector gets none.
    assert!(has(
        EditKind::FactorAdded,
        "fragment.position - light.position",
        "(fragment.position - light.position) * light.color"
    ));
    assert!(!has(
        EditKind::FactorAdded,
        "normalize(fragment.normal)",
        "normalize(fragment.normal) * light.color"
    ));
    assert!(
        !edits
            .iter()
            .any(|e| e.kind == EditKind::FactorAdded && e.to.ends_with("* n"))
    );
    let sum = "material.kd * max(dot(n, l), 0.0) * light.color / (d * d) + back";
    assert!(has(EditKind::TermAdded, sum, &format!("{sum} + far")));
    // Every kind of edit is made somewhere in this function.
    let kinds = [
        EditKind::Field,
        EditKind::Local,
        EditKind::Sign,
        EditKind::NormalizeAdded,
        EditKind::NormalizeRemoved,
        EditKind::MaxAdded,
        EditKind::ClampAdded,
        EditKind::AbsToMax,
        EditKind::CallRemoved,
        EditKind::FactorRemoved,
        EditKind::FactorAdded,
        EditKind::Squared,
        EditKind::Unsquared,
        EditKind::ArgumentsSwapped,
        EditKind::Number,
        EditKind::PointToDirection,
        EditKind::TermAdded,
        EditKind::ConditionRemoved,
    ];
    for kind in kinds {
        assert!(edits.iter().any(|e| e.kind == kind), "{kind:?}");
    }
    // A new kind fails to compile here until it is in `kinds` above.
    let _listed = |kind: EditKind| match kind {
        EditKind::Field | EditKind::Local | EditKind::Sign | EditKind::NormalizeAdded => {}
        EditKind::NormalizeRemoved | EditKind::MaxAdded | EditKind::ClampAdded => {}
        EditKind::AbsToMax | EditKind::CallRemoved | EditKind::FactorRemoved => {}
        EditKind::FactorAdded | EditKind::Squared | EditKind::Unsquared => {}
        EditKind::ArgumentsSwapped | EditKind::Number | EditKind::PointToDirection => {}
        EditKind::TermAdded | EditKind::ConditionRemoved => {}
        // In `the_edits_that_write_an_expression_anew`.
        EditKind::OperatorChanged | EditKind::TermTakenOut | EditKind::ReflectionWritten => {}
        EditKind::DistanceWritten | EditKind::LengthBeforeNormalize => {}
        EditKind::FieldsSwapped | EditKind::SmoothstepToLinear => {}
        EditKind::FactorOutOfPower => {}
    };
    let line = edits.iter().find(|e| e.from == "d * d").unwrap();
    assert_eq!((line.line, line.column), (8, 59));
}

/// The candidate edits of a function that declares `n`, `l` and `v`, then `lines`, and
/// returns `s`.
fn edits_in(lines: &str) -> Vec<super::repair::Edit> {
    let source = format!(
        "fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {{\n\
        let n = normalize(fragment.normal);\n\
        let l = normalize(light.position - fragment.position);\n\
        let v = normalize(fragment.view_position - fragment.position);\n\
        {lines}\n\
        return vec3<f32>(s);\n\
        }}\n"
    );
    candidate_edits(&source)
}

/// The edits that write more than a name or a call: an operator, a term taken out of a
/// product, V·R and d from the `let`s that hold N, L, V and d, the length of the vector before
/// `normalize`, two fields swapped throughout an expression, the linear step for `smoothstep`,
/// a factor taken out of a power, `dot(x, x)` unsquared.
#[test]
fn the_edits_that_write_an_expression_anew() {
    let source = "fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {\n\
        let n = normalize(fragment.normal);\n\
        let to_light = light.position - fragment.position;\n\
        let l = normalize(to_light);\n\
        let dist = length(to_light);\n\
        let unit = length(l);\n\
        let v = normalize(fragment.view_position - fragment.position);\n\
        let spec = pow(max(dot(n, normalize(l + v)), 0.0), material.shininess);\n\
        let cone = (dot(-l, light.direction) - light.cos_inner) / (light.cos_outer - light.cos_inner);\n\
        let falloff = 1.0 / (1.0 + 0.09 * dist);\n\
        let sum = (material.ka * light.ambient + material.kd * max(dot(n, l), 0.0)) / dist;\n\
        return sum + material.color + spec * cone * falloff * unit;\n\
        }\n";
    let exercise = &EXERCISES[6];
    let table = probe_table(exercise);
    let known = known_locals(source, &Probes::new(exercise, &table, exercise.stage));
    let names: Vec<(&str, Quantity)> = known
        .iter()
        .map(|k| (k.name.as_str(), k.quantity))
        .collect();
    for held in [
        ("n", Quantity::N),
        ("l", Quantity::L),
        ("dist", Quantity::D),
    ] {
        assert!(names.contains(&held), "{held:?} in {names:?}");
    }
    let edits = candidate_edits_knowing(source, &known);
    let has = |kind: EditKind, from: &str, to: &str| {
        edits
            .iter()
            .any(|e| e.kind == kind && e.from == from && e.to == to)
    };
    let sum = "sum + material.color";
    assert!(has(EditKind::OperatorChanged, sum, "sum * material.color"));
    // Parentheses kept where the new operator binds tighter than an operand.
    let whole = "sum + material.color + spec * cone * falloff * unit";
    let product = "(sum + material.color) * spec * cone * falloff * unit";
    assert!(has(EditKind::OperatorChanged, whole, product));
    let divided = "(material.ka * light.ambient + material.kd * max(dot(n, l), 0.0)) / dist";
    let taken_out = "material.ka * light.ambient + material.kd * max(dot(n, l), 0.0) / dist";
    assert!(has(EditKind::TermTakenOut, divided, taken_out));
    let blinn = "dot(n, normalize(l + v))";
    assert!(has(
        EditKind::ReflectionWritten,
        blinn,
        "dot(v, reflect(-l, n))"
    ));
    assert!(has(
        EditKind::DistanceWritten,
        "(1.0 + 0.09 * dist)",
        "dist"
    ));
    assert!(has(EditKind::LengthBeforeNormalize, "l", "to_light"));
    let smooth = "smoothstep(light.cos_outer, light.cos_inner, dot(-l, light.direction))";
    let linear = "clamp((dot(-l, light.direction) - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0)";
    let spot = source.replace(
        "(dot(-l, light.direction) - light.cos_inner) / (light.cos_outer - light.cos_inner)",
        smooth,
    );
    let spot_edits = candidate_edits(&spot);
    assert!(
        spot_edits
            .iter()
            .any(|e| e.kind == EditKind::SmoothstepToLinear && e.from == smooth && e.to == linear)
    );
    // Ks raised to the power with V·R, inside the max too.
    let inside = "pow(max(material.ks * dot(v, r), 0.0), material.shininess)";
    let outside = "material.ks * pow(max(dot(v, r), 0.0), material.shininess)";
    let ks_inside = format!("let s = {inside};");
    let power = edits_in(&format!("let r = reflect(-l, n);\n{ks_inside}"));
    assert!(
        power
            .iter()
            .any(|e| e.kind == EditKind::FactorOutOfPower && e.to == outside)
    );
    // A length squared as a dot product is unsquared, not half normalized.
    let square = "fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {\n\
        let t = light.position - fragment.position;\n\
        return light.color / dot(t, t);\n\
        }\n";
    let edits_of_square = candidate_edits(square);
    let unsquared = |e: &&super::repair::Edit| e.kind == EditKind::Unsquared && e.to == "length(t)";
    assert!(edits_of_square.iter().any(|e| unsquared(&e)));
    assert!(
        !edits_of_square
            .iter()
            .any(|e| e.kind == EditKind::NormalizeAdded && e.from == "t")
    );
    let cone = "light.cos_inner) / (light.cos_outer - light.cos_inner";
    let swapped = "light.cos_outer) / (light.cos_inner - light.cos_outer";
    assert!(has(EditKind::FieldsSwapped, cone, swapped));
    let swap = edits.iter().find(|e| e.from == cone).unwrap();
    assert_eq!(swap.names, ["light.cos_inner", "light.cos_outer"]);
    // Known nothing, none writes V·R or d.
    let blind = candidate_edits(source);
    assert!(!blind.iter().any(|e| matches!(
        e.kind,
        EditKind::ReflectionWritten | EditKind::DistanceWritten
    )));
}

/// The interpreter runs what a student's function may hold: helpers, a struct of its own, a
/// `var` assigned in a loop, `if`/`else`, `select`, `switch`, a vector's component stored.
#[test]
fn the_interpreter_runs_a_function_written_its_own_way() {
    let source = "#import phong_lab::exercise::{Fragment, Light, Material, texel}\n\
        struct Dots { nl: f32, vr: f32 }\n\
        fn dots(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> Dots {\n\
            let r = 2.0 * dot(n, l) * n - l;\n\
            return Dots(max(dot(n, l), 0.0), select(0.0, dot(v, r), dot(v, r) > 0.0));\n\
        }\n\
        fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {\n\
            let n = normalize(fragment.normal);\n\
            let to_light = light.position - fragment.position;\n\
            let d = length(to_light);\n\
            let k = dots(n, to_light * inverseSqrt(dot(to_light, to_light)),\n\
                normalize(fragment.view_position - fragment.position));\n\
            var highlight = 1.0;\n\
            for (var i = 0; i < i32(material.shininess); i++) { highlight *= k.vr; }\n\
            var s = material.shininess - floor(material.shininess);\n\
            if s > 0.0 { highlight = pow(k.vr, material.shininess); } else { s = 0.0; }\n\
            var lit = vec3(0.0);\n\
            switch 1u { case 1u: { lit = light.color / d; } default: {} }\n\
            var c = material.color;\n\
            c.x = material.color.x;\n\
            let i = material.ka * light.ambient + lit * (material.kd * k.nl + material.ks * highlight);\n\
            return i * c;\n\
        }\n";
    assert!(all_agree(Exercise::get(4).unwrap(), source));
    // The same file with the loop one step short is not the formula.
    let short = source.replace(
        "i < i32(material.shininess)",
        "i < i32(material.shininess) - 1",
    );
    assert!(!all_agree(Exercise::get(4).unwrap(), &short));
}

/// `smoothstep`, `mix` and `fma` run on scalars as on vectors: a spot written with them is the
/// formula where it should be, and a smoothstep cone is repaired to the linear one.
#[test]
fn three_argument_calls_run_on_scalars_and_vectors() {
    let exercise = Exercise::get(7).unwrap();
    let reference = std::fs::read_to_string(folder("").join(exercise.file_name())).unwrap();
    let linear =
        "clamp((cos_theta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0)";
    assert!(reference.contains(linear));
    let mixed = format!("mix(0.0, 1.0, fma(1.0, {linear}, 0.0))");
    let same = reference.replace(linear, &mixed).replace(
        "light.color / d",
        "mix(light.color, vec3<f32>(0.0), 0.0) / d",
    );
    assert!(all_agree(exercise, &same));
    let smooth = reference.replace(
        linear,
        "smoothstep(light.cos_outer, light.cos_inner, cos_theta)",
    );
    assert!(!all_agree(exercise, &smooth));
    let repair = repairs_of(exercise, &smooth).into_iter().next().unwrap();
    assert_eq!(repair.edits[0].kind, EditKind::SmoothstepToLinear);
    assert_eq!(repair.apply(&smooth), reference);
}
