//! Repairs (labs.md §13): small edits of the student's own lines, of the kinds a person makes
//! when fixing a lighting shader, each run on the probe table; an edit (or two) after which the
//! function agrees with the course's formula on every probe is a repair. The grader draws the
//! smallest one through the image cases on the GPU before it says anything of it, so a cause
//! is named only when a repair that was run again proves it.
//!
//! The candidates are run on the CPU ([`super::interpret`]): hundreds of files are parsed by
//! naga and walked in well under a second, where a GPU pipeline each would take minutes.

use bevy::math::Vec3;
use serde::{Deserialize, Serialize};

use super::{
    Exercise,
    interpret::Interpreter,
    probe::{
        Answers, ProbeInput, ProbeTable, Property, agrees, close, expected, formula_terms,
        properties,
    },
    student_file::probe_module,
    syntax::{FunctionSyntax, Node, NodeKind, functions},
};
use crate::material::student::StudentStage;

/// How much a diagnosis tells (`--hint`): the part of the formula and what was measured, then
/// the line and what is wrong there, then the replacement text.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum Hint {
    /// The part of the formula and the property measured.
    Term,
    /// And the line, and what is wrong there.
    #[default]
    Line,
    /// And the replacement text.
    Fix,
}

/// The kinds of edit a repair is made of.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EditKind {
    /// A contract field read where another of its type is due (`material.kd` → `material.ks`).
    Field,
    /// A local used where another is due (`dot(n, r)` → `dot(v, r)`).
    Local,
    /// A sign: `-x` ↔ `x`, or `a - b` → `b - a`.
    Sign,
    /// `normalize()` added.
    NormalizeAdded,
    /// `normalize()` removed.
    NormalizeRemoved,
    /// `max(…, 0.0)` added.
    MaxAdded,
    /// `clamp(…, 0.0, 1.0)` added to a ratio (the spot's cone step).
    ClampAdded,
    /// `abs(…)` where the formula has `max(…, 0.0)`: a surface facing away lit as if it faced
    /// the light.
    AbsToMax,
    /// A call that does not belong (`clamp`, `min`, `max`, `saturate`, `abs`, `pow`) removed.
    CallRemoved,
    /// A factor or divisor removed.
    FactorRemoved,
    /// A factor or divisor added.
    FactorAdded,
    /// A divisor squared (`/ d` → `/ (d * d)`).
    Squared,
    /// A square undone (`d * d` → `d`).
    Unsquared,
    /// A call's first two arguments swapped.
    ArgumentsSwapped,
    /// A number replaced by the contract input it stands for.
    Number,
    /// A point taken for a direction: the point's position subtracted.
    PointToDirection,
    /// A term of the sum left out, added (`ambient + specular` → `ambient + specular +
    /// diffuse`).
    TermAdded,
    /// A test the formula does not make taken away (`if n_dot_l > 0.0` → `if true`).
    ConditionRemoved,
    /// An operator for another (`ambient + material.color` → `ambient * material.color`).
    OperatorChanged,
    /// A term taken out of the product or quotient its sum is in (`(ambient + diffuse) / d` →
    /// `ambient + diffuse / d`).
    TermTakenOut,
    /// V·R written from the file's own N, L and V where a dot product is something else
    /// (Blinn's `dot(n, normalize(l + v))` → `dot(v, reflect(-l, n))`).
    ReflectionWritten,
    /// A divisor written another way than the formula's d replaced by the `let` that holds d
    /// (`1.0 / (1.0 + 0.09 * d + 0.032 * d * d)` → `1.0 / d`).
    DistanceWritten,
    /// The length of a normalized vector (always 1) taken of the vector before `normalize`
    /// (`length(l)` → `length(light.position - fragment.position)`).
    LengthBeforeNormalize,
    /// Two contract fields of one type swapped wherever they are read in an expression (the
    /// spot's `cos_inner` and `cos_outer`).
    FieldsSwapped,
    /// `smoothstep(a, b, x)`, which eases in and out, where the formula's step is linear:
    /// `clamp((x - a) / (b - a), 0.0, 1.0)`.
    SmoothstepToLinear,
    /// A factor raised to the power with the base, taken out of it: `pow(ks * x, n)` →
    /// `ks * pow(x, n)` (inside a `max(…, 0.0)` too).
    FactorOutOfPower,
}

/// One edit of the student's source.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Edit {
    /// The student's line (1 on).
    pub line: u32,
    /// The column of the edit's first character (1 on).
    pub column: u32,
    /// The text replaced.
    pub from: String,
    /// The text put in its place (empty where `--hint` does not tell it).
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub to: String,
    /// What kind of edit it is.
    pub kind: EditKind,
    /// The edit's bytes in the source.
    #[serde(skip)]
    pub bytes: (usize, usize),
    /// What the edit's sentence names besides `from` and `to`: the two operators, the term
    /// and its factor, the two fields, the `let` that holds d, or the normalized vector.
    #[serde(skip)]
    pub names: Vec<String>,
}

/// A repair of the student's file: its edits in the student's line order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Repair {
    /// The edits.
    pub edits: Vec<Edit>,
    /// Whether the repaired file was run again on the GPU (the probes and every image case)
    /// and agreed with the formula; a repair that is not verified names no cause.
    pub verified: bool,
    /// The parts of the formula each edit mends (`diffuse`, `specular`, `distance`, …), one
    /// list per edit, the part with the most failing properties it alone makes hold first.
    pub mends: Vec<Vec<String>>,
}

impl Repair {
    /// As much of the repair as `hint` tells: the parts it mends (`term`), and the lines with
    /// what is there (`line`), and the replacement text (`fix`).
    pub fn for_hint(mut self, hint: Hint) -> Self {
        match hint {
            Hint::Term => self.edits.clear(),
            Hint::Line => self.edits.iter_mut().for_each(|e| e.to.clear()),
            Hint::Fix => {}
        }
        self
    }

    /// The repaired source.
    pub fn apply(&self, source: &str) -> String {
        apply(source, &self.edits)
    }
}

fn apply(source: &str, edits: &[Edit]) -> String {
    let mut out = source.to_string();
    let mut sorted: Vec<&Edit> = edits.iter().collect();
    sorted.sort_by_key(|e| std::cmp::Reverse(e.bytes.0));
    for edit in sorted {
        out.replace_range(edit.bytes.0..edit.bytes.1, &edit.to);
    }
    out
}

/// The contract's fields: `(struct, field, type)`.
const FIELDS: [(&str, &str, &str); 15] = [
    ("Fragment", "position", "vec3"),
    ("Fragment", "normal", "vec3"),
    ("Fragment", "view_position", "vec3"),
    ("Fragment", "uv", "vec2"),
    ("Light", "position", "vec3"),
    ("Light", "color", "vec3"),
    ("Light", "ambient", "vec3"),
    ("Light", "direction", "vec3"),
    ("Light", "cos_inner", "f32"),
    ("Light", "cos_outer", "f32"),
    ("Material", "color", "vec3"),
    ("Material", "ka", "f32"),
    ("Material", "kd", "f32"),
    ("Material", "ks", "f32"),
    ("Material", "shininess", "f32"),
];

/// The factors a term may lack: the inputs the formula multiplies a term by.
const FACTORS: [(&str, &str); 6] = [
    ("Light", "color"),
    ("Light", "ambient"),
    ("Material", "color"),
    ("Material", "ka"),
    ("Material", "kd"),
    ("Material", "ks"),
];

/// The calls whose first two arguments are swapped by mistake.
const SWAPPABLE: [&str; 8] = [
    "reflect",
    "dot",
    "pow",
    "clamp",
    "distance",
    "step",
    "mix",
    "smoothstep",
];

/// The calls a repair may take away, leaving their first argument.
const REMOVABLE: [&str; 6] = ["max", "min", "clamp", "saturate", "abs", "pow"];

/// The edits a person would try on one function.
struct EditMaker<'s> {
    source: &'s str,
    function: &'s FunctionSyntax,
    out: Vec<Edit>,
    /// The bytes of the arguments of `length` and `distance` calls seen, and of `dot(x, x)`
    /// (a length squared): a `normalize` there would take the length away, not mend it.
    measured: Vec<(usize, usize)>,
    /// The bytes of the arguments of `abs` calls seen (a `max` inside an `abs` is said better
    /// as the `abs` turned into the `max`).
    in_abs: Vec<(usize, usize)>,
    /// The `let`s known to hold one of the formula's quantities.
    known: &'s [KnownLocal],
    /// The bytes of the expression being walked (a let's value, a return's).
    root: (usize, usize),
}

impl EditMaker<'_> {
    fn text(&self, node: &Node) -> &str {
        &self.source[node.start..node.end]
    }

    fn push(&mut self, node: &Node, to: String, kind: EditKind) {
        self.push_bytes((node.start, node.end), to, kind);
    }

    fn push_bytes(&mut self, bytes: (usize, usize), to: String, kind: EditKind) {
        self.push_named(bytes, to, kind, Vec::new());
    }

    fn push_named(
        &mut self,
        bytes: (usize, usize),
        to: String,
        kind: EditKind,
        names: Vec<String>,
    ) {
        let from = &self.source[bytes.0..bytes.1];
        if from == to || self.out.iter().any(|e| e.bytes == bytes && e.to == to) {
            return;
        }
        let (line, column) = line_column(self.source, bytes.0);
        self.out.push(Edit {
            line,
            column,
            from: from.to_string(),
            to,
            kind,
            bytes,
            names,
        });
    }

    /// The `let` declared before byte `at` that holds `quantity`, if any.
    fn known_before(&self, quantity: Quantity, at: usize) -> Option<&str> {
        self.known
            .iter()
            .filter(|k| k.quantity == quantity)
            .find(|k| self.declared_before(&k.name, at))
            .map(|k| k.name.as_str())
    }

    fn declared_before(&self, name: &str, at: usize) -> bool {
        let declared = self.function.declared.iter().find(|d| d.name == name);
        declared.is_some_and(|d| d.at < at)
    }

    /// The parameter of contract struct `ty`, by its name in this function.
    fn param_of(&self, ty: &str) -> Option<&str> {
        self.function
            .declared
            .iter()
            .find(|d| d.ty == ty)
            .map(|d| d.name.as_str())
    }

    fn struct_of(&self, name: &str) -> Option<&'static str> {
        let declared = self.function.declared.iter().find(|d| d.name == name)?;
        ["Fragment", "Light", "Material"]
            .into_iter()
            .find(|s| declared.ty == *s)
    }

    /// Every contract field of type `ty` this function can read, as `param.field`.
    fn fields_of_type(&self, ty: &str) -> Vec<String> {
        FIELDS
            .iter()
            .filter(|(_, _, t)| *t == ty)
            .filter_map(|(s, f, _)| self.param_of(s).map(|p| format!("{p}.{f}")))
            .collect()
    }

    /// The text `local` is declared as (`let l = normalize(…);` → `normalize(…)`).
    fn initializer(&self, local: &str) -> Option<&str> {
        let declared = self.function.declared.iter().find(|d| d.name == local)?;
        let rest = &self.source[declared.at..];
        let (equals, end) = (rest.find('=')?, rest.find(';')?);
        (equals < end).then(|| rest[equals + 1..end].trim())
    }

    /// Whether `local` is declared as `normalize(…)` or `reflect(…)`: a unit vector.
    fn is_direction(&self, local: &str) -> bool {
        self.initializer(local)
            .is_some_and(|i| i.starts_with("normalize(") || i.starts_with("reflect("))
    }

    /// The locals (and non-contract parameters) declared before byte `at`.
    fn locals_before(&self, at: usize) -> Vec<String> {
        self.function
            .declared
            .iter()
            .filter(|d| d.at < at && self.struct_of(&d.name).is_none())
            .map(|d| d.name.clone())
            .collect()
    }

    fn node(&mut self, node: &Node, term: bool) {
        let text = self.text(node).to_string();
        match &node.kind {
            NodeKind::Member(base, field) => self.member(node, base, field),
            NodeKind::Name(name) => {
                if self.struct_of(name).is_none() {
                    for other in self.locals_before(node.start) {
                        if &other != name {
                            self.push(node, other, EditKind::Local);
                        }
                    }
                }
            }
            NodeKind::Number => {
                let value: Option<f32> = text.trim_end_matches(['f', 'h', 'i', 'u']).parse().ok();
                // An integer (`let n: i32 = 128;`) is replaced by the input in its own type.
                let integer = !text.contains(['.', 'e', 'f', 'h']);
                for field in self.fields_of_type("f32") {
                    if value.is_some_and(|v| stands_for(v, &field)) {
                        let to = if integer {
                            format!("i32({field})")
                        } else {
                            field
                        };
                        self.push(node, to, EditKind::Number);
                    }
                }
            }
            NodeKind::Call(name, args) => self.call(node, name, args),
            NodeKind::Unary(op, operand) if op == "-" => {
                let inner = self.text(operand).to_string();
                self.push(node, inner, EditKind::Sign);
            }
            NodeKind::Binary(op, left, right) => self.binary(node, op, left, right),
            NodeKind::Paren(_) | NodeKind::Unary(..) | NodeKind::Index(..) => {}
        }
        // A struct is not a number: `-light` would read as `-(light.direction)`.
        let a_struct = matches!(&node.kind, NodeKind::Name(name) if self.struct_of(name).is_some());
        let atom = !a_struct
            && matches!(
                node.kind,
                NodeKind::Name(_) | NodeKind::Member(..) | NodeKind::Call(..) | NodeKind::Paren(_)
            );
        if atom {
            self.push(node, format!("-{text}"), EditKind::Sign);
            if !self.in_abs.contains(&(node.start, node.end)) {
                self.push(node, format!("max({text}, 0.0)"), EditKind::MaxAdded);
            }
        }
        if matches!(&node.kind, NodeKind::Binary(op, ..) if op == "/") {
            // A ratio that the formula holds to 0…1 (the spot's cone step).
            let to = format!("clamp({text}, 0.0, 1.0)");
            self.push(node, to, EditKind::ClampAdded);
        }
        let normalizable = atom || matches!(&node.kind, NodeKind::Binary(op, ..) if op == "-");
        // A length of a normalized vector is 1: that would take `d` away, not mend it.
        let measured = self.measured.contains(&(node.start, node.end));
        if normalizable
            && !measured
            && !matches!(&node.kind, NodeKind::Call(n, _) if n == "normalize")
        {
            self.push(node, format!("normalize({text})"), EditKind::NormalizeAdded);
        }
        // A unit vector is never a term's missing factor's place.
        let direction = match &node.kind {
            NodeKind::Call(name, _) => name == "normalize" || name == "reflect",
            NodeKind::Name(name) => self.is_direction(name),
            _ => false,
        };
        if term && !direction {
            self.factors(node, &text);
        }
    }

    fn member(&mut self, node: &Node, base: &Node, field: &str) {
        // A swizzle that reorders or picks channels (`color.bgr`, `uv.yx`) taken away.
        let swizzle = field.len() > 1
            && (field.chars().all(|c| "xyzw".contains(c))
                || field.chars().all(|c| "rgba".contains(c)));
        if swizzle {
            let base = self.text(base).to_string();
            self.push(node, base, EditKind::Field);
        }
        let NodeKind::Name(param) = &base.kind else {
            return;
        };
        let Some(ty) = self.struct_of(param) else {
            return;
        };
        let Some((_, _, field_type)) = FIELDS.iter().find(|(s, f, _)| *s == ty && *f == field)
        else {
            return;
        };
        for other in self.fields_of_type(field_type) {
            self.push(node, other, EditKind::Field);
        }
        let is_point = matches!(
            (ty, field),
            ("Light", "position") | ("Fragment", "view_position")
        );
        if let (true, Some(fragment)) = (is_point, self.param_of("Fragment")) {
            let text = self.text(node).to_string();
            let to = format!("({text} - {fragment}.position)");
            self.push(node, to, EditKind::PointToDirection);
        }
    }

    fn call(&mut self, node: &Node, name: &str, args: &[Node]) {
        if name == "length" || name == "distance" {
            self.measured.extend(args.iter().map(|a| (a.start, a.end)));
        }
        // An argument put in the call's place keeps its precedence: `(a + b)`.
        let arg = |i: usize| {
            args.get(i).map(|a| {
                let text = &self.source[a.start..a.end];
                match a.kind {
                    NodeKind::Binary(..) => format!("({text})"),
                    _ => text.to_string(),
                }
            })
        };
        if name == "abs"
            && let Some(inner) = args.first()
        {
            self.in_abs.push((inner.start, inner.end));
            let inner = self.text(inner).to_string();
            self.push(node, format!("max({inner}, 0.0)"), EditKind::AbsToMax);
        }
        if name == "select"
            && let Some(accept) = arg(1)
        {
            self.push(node, accept, EditKind::ConditionRemoved);
        }
        if name == "normalize"
            && let Some(inner) = arg(0)
        {
            self.push(node, inner, EditKind::NormalizeRemoved);
        }
        if REMOVABLE.contains(&name)
            && let Some(inner) = arg(0)
        {
            self.push(node, inner, EditKind::CallRemoved);
        }
        if SWAPPABLE.contains(&name) && args.len() >= 2 {
            let (a, b) = (&args[0], &args[1]);
            let head = &self.source[node.start..a.start];
            let middle = &self.source[a.end..b.start];
            let tail = &self.source[b.end..node.end];
            let to = format!("{head}{}{middle}{}{tail}", self.text(b), self.text(a));
            self.push(node, to, EditKind::ArgumentsSwapped);
        }
        if name == "dot" {
            self.dot_pairs(node, args);
            self.reflection(node);
            if let [a, b] = args
                && self.text(a) == self.text(b)
            {
                self.measured.extend([(a.start, a.end), (b.start, b.end)]);
                let to = format!("length({})", self.text(a));
                self.push(node, to, EditKind::Unsquared);
            }
        }
        if let ("smoothstep", [Some(a), Some(b), Some(x)]) = (name, [0, 1, 2].map(arg)) {
            let to = format!("clamp(({x} - {a}) / ({b} - {a}), 0.0, 1.0)");
            self.push(node, to, EditKind::SmoothstepToLinear);
        }
        if name == "pow"
            && let [base, exponent] = args
        {
            self.factor_out_of_power(node, base, exponent);
        }
        if name == "length"
            && let Some(arg) = args.first()
        {
            self.length_before_normalize(arg);
        }
        if name == "texel"
            && let (Some(uv), Some(fragment)) = (args.first(), self.param_of("Fragment"))
        {
            self.push(uv, format!("{fragment}.uv"), EditKind::Field);
        }
        let constant = !args.is_empty() && args.iter().all(|a| a.kind == NodeKind::Number);
        if name.starts_with("vec3") && constant {
            for field in self.fields_of_type("vec3") {
                self.push(node, field, EditKind::Number);
            }
        }
    }

    /// Both vectors of a dot product of two locals replaced (Blinn's `dot(n, h)` for
    /// `dot(v, r)`).
    fn dot_pairs(&mut self, node: &Node, args: &[Node]) {
        let [a, b] = args else {
            return;
        };
        if !matches!((&a.kind, &b.kind), (NodeKind::Name(_), NodeKind::Name(_))) {
            return;
        }
        let locals = self.locals_before(node.start);
        let head = &self.source[node.start..a.start];
        let middle = &self.source[a.end..b.start];
        let tail = &self.source[b.end..node.end];
        let mut tried = Vec::new();
        for x in locals.iter().filter(|x| **x != self.text(a)) {
            for y in locals.iter().filter(|y| **y != self.text(b) && *y != x) {
                tried.push(format!("{head}{x}{middle}{y}{tail}"));
            }
        }
        for to in tried {
            self.push(node, to, EditKind::Local);
        }
    }

    /// V·R from the file's own N, L and V, in place of a dot product of other vectors.
    fn reflection(&mut self, node: &Node) {
        use Quantity::{L, N, V};
        let [Some(n), Some(l), Some(v)] = [N, L, V].map(|q| self.known_before(q, node.start))
        else {
            return;
        };
        let to = format!("dot({v}, reflect(-{l}, {n}))");
        self.push(node, to, EditKind::ReflectionWritten);
    }

    /// `pow(a * b, n)` → `a * pow(b, n)` and `b * pow(a, n)`, and so inside `max(a * b, 0.0)`.
    fn factor_out_of_power(&mut self, node: &Node, base: &Node, exponent: &Node) {
        let (product, clamp) = match &base.kind {
            NodeKind::Call(name, inner) if name == "max" && inner.len() == 2 => {
                (&inner[0], Some(self.text(&inner[1]).to_string()))
            }
            _ => (base, None),
        };
        let NodeKind::Binary(op, left, right) = &product.kind else {
            return;
        };
        if op != "*" {
            return;
        }
        let exponent = self.text(exponent).to_string();
        for (factor, rest) in [(left, right), (right, left)] {
            let (factor, rest) = (self.text(factor).to_string(), self.text(rest));
            let base = match &clamp {
                Some(zero) => format!("max({rest}, {zero})"),
                None => rest.to_string(),
            };
            let to = format!("{factor} * pow({base}, {exponent})");
            let names = vec![factor];
            self.push_named(
                (node.start, node.end),
                to,
                EditKind::FactorOutOfPower,
                names,
            );
        }
    }

    /// `length(l)` of `let l = normalize(x)`: the length of `x`.
    fn length_before_normalize(&mut self, arg: &Node) {
        let NodeKind::Name(local) = &arg.kind else {
            return;
        };
        let Some(inner) = self
            .initializer(local)
            .and_then(|i| call_argument(i, "normalize"))
        else {
            return;
        };
        let (to, names) = (inner.to_string(), vec![local.clone()]);
        self.push_named(
            (arg.start, arg.end),
            to,
            EditKind::LengthBeforeNormalize,
            names,
        );
    }

    /// `*` for `+` (a colour added), `/` for `*` and `*` for `/`, the operands kept:
    /// parentheses where the new operator binds tighter than an operand's. (`+` for `-` is a
    /// sign, said as such; `+` for `*` never came up in the classes, and every candidate costs.)
    fn operator_changed(&mut self, node: &Node, op: &str, left: &Node, right: &Node) {
        let others: &[&str] = match op {
            "+" => &["*"],
            "*" => &["/"],
            "/" => &["*"],
            _ => &[],
        };
        let additive =
            |n: &Node| matches!(&n.kind, NodeKind::Binary(o, ..) if o == "+" || o == "-");
        for new in others {
            let operand = |n: &Node| match additive(n) {
                true => format!("({})", self.text(n)),
                false => self.text(n).to_string(),
            };
            let to = format!("{} {new} {}", operand(left), operand(right));
            let names = vec![op.to_string(), new.to_string()];
            self.push_named((node.start, node.end), to, EditKind::OperatorChanged, names);
        }
    }

    /// `(a + b + c) * f` (or `f * (a + b + c)`, or `(a + b + c) / f`) with one term taken out:
    /// `a + (b + c) * f`.
    fn term_taken_out(&mut self, node: &Node, op: &str, left: &Node, right: &Node) {
        let sides = [(left, right, true), (right, left, false)];
        for (sum, factor, sum_first) in sides {
            let Some(terms) = sum_terms(sum) else {
                continue;
            };
            if !sum_first && op != "*" {
                continue;
            }
            let factor = self.text(factor).to_string();
            for (i, (sign, term)) in terms.iter().enumerate() {
                if *sign != "+" {
                    continue;
                }
                let rest: Vec<String> = (terms.iter().enumerate().filter(|(j, _)| *j != i))
                    .enumerate()
                    .map(|(k, (_, (sign, t)))| match (k, *sign) {
                        (0, "+") => self.text(t).to_string(),
                        (0, _) => format!("-{}", self.text(t)),
                        _ => format!("{sign} {}", self.text(t)),
                    })
                    .collect();
                let rest = match rest.len() {
                    1 => rest[0].clone(),
                    _ => format!("({})", rest.join(" ")),
                };
                let term = self.text(term).to_string();
                let product = match sum_first {
                    true => format!("{rest} {op} {factor}"),
                    false => format!("{factor} * {rest}"),
                };
                let mut to = format!("{term} + {product}");
                if (node.start, node.end) != self.root {
                    to = format!("({to})");
                }
                let applied = match sum_first {
                    true => format!("{op} {factor}"),
                    false => format!("{factor} *"),
                };
                let names = vec![term, applied];
                self.push_named((node.start, node.end), to, EditKind::TermTakenOut, names);
            }
        }
    }

    /// A divisor other than a name replaced by the `let` that holds d.
    fn distance_written(&mut self, node: &Node, right: &Node) {
        if matches!(right.kind, NodeKind::Name(_)) {
            return;
        }
        if let Some(d) = self.known_before(Quantity::D, node.start) {
            let (to, names) = (d.to_string(), vec![d.to_string()]);
            self.push_named(
                (right.start, right.end),
                to,
                EditKind::DistanceWritten,
                names,
            );
        }
    }

    fn binary(&mut self, node: &Node, op: &str, left: &Node, right: &Node) {
        self.operator_changed(node, op, left, right);
        if matches!(op, "*" | "/") {
            self.term_taken_out(node, op, left, right);
        }
        if op == "/" {
            self.distance_written(node, right);
        }
        let (l, r) = (self.text(left).to_string(), self.text(right).to_string());
        if op == "+" {
            let used = self.text(node).to_string();
            for local in self.locals_before(node.start) {
                let uses = |t: &str| {
                    t.split(|c: char| !(c.is_alphanumeric() || c == '_'))
                        .any(|w| w == local)
                };
                if !uses(&used) {
                    self.push(node, format!("{used} + {local}"), EditKind::TermAdded);
                }
            }
        }
        match op {
            "-" => self.push(node, format!("{r} - {l}"), EditKind::Sign),
            "*" | "/" => {
                if op == "*" && l == r {
                    self.push(node, l.clone(), EditKind::Unsquared);
                }
                self.push(node, l.clone(), EditKind::FactorRemoved);
                if op == "*" {
                    self.push(node, r.clone(), EditKind::FactorRemoved);
                }
                if op == "/" {
                    self.push(node, format!("{l} / ({r} * {r})"), EditKind::Squared);
                }
            }
            _ => {}
        }
    }

    /// A term lacking a factor of the formula (an input, the texel, or a local: `d`, `cone`).
    fn factors(&mut self, node: &Node, text: &str) {
        let wrapped = match &node.kind {
            NodeKind::Binary(op, ..) if op == "+" || op == "-" => format!("({text})"),
            _ => text.to_string(),
        };
        for (ty, field) in FACTORS {
            if let Some(p) = self.param_of(ty) {
                self.push(
                    node,
                    format!("{wrapped} * {p}.{field}"),
                    EditKind::FactorAdded,
                );
            }
        }
        if let Some(fragment) = self.param_of("Fragment") {
            let texel = format!("texel({fragment}.uv)");
            self.push(node, format!("{texel} * {wrapped}"), EditKind::FactorAdded);
        }
        // Not by a local the function divides by elsewhere, nor divided by one it multiplies
        // by: `* d` in a sum later divided by `d` would make up for the division instead of
        // mending it.
        let body = &self.source[self.function.body.0..self.function.body.1];
        let uses = |op: char, local: &str| {
            let mut rest = body;
            while let Some(at) = rest.find(op) {
                rest = &rest[at + 1..];
                let word: String = rest
                    .trim_start()
                    .trim_start_matches('(')
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                if word == local {
                    return true;
                }
            }
            false
        };
        for local in self.locals_before(node.start) {
            // A unit vector (`let n = normalize(…)`, `reflect(…)`) is never a term's factor.
            if self.is_direction(&local) {
                continue;
            }
            if !uses('*', &local) {
                self.push(node, format!("{wrapped} / {local}"), EditKind::FactorAdded);
            }
            if !uses('/', &local) {
                self.push(node, format!("{wrapped} * {local}"), EditKind::FactorAdded);
            }
        }
    }
}

/// Whether the number `value` could stand for the contract input `field`: a shininess is 1 or
/// more, a coefficient between 0 and 1, a cosine between −1 and 1.
fn stands_for(value: f32, field: &str) -> bool {
    if field.ends_with(".shininess") {
        value >= 1.0
    } else if field.ends_with(".cos_inner") || field.ends_with(".cos_outer") {
        (-1.0..=1.0).contains(&value)
    } else {
        (0.0..=1.0).contains(&value)
    }
}

/// The 1-based line and column of byte `at`.
fn line_column(source: &str, at: usize) -> (u32, u32) {
    let before = &source[..at];
    let line = before.matches('\n').count() as u32 + 1;
    let column = before[before.rfind('\n').map_or(0, |i| i + 1)..]
        .chars()
        .count() as u32
        + 1;
    (line, column)
}

/// The argument of `text` when it is one call of `name` (`normalize(a - b)` → `a - b`).
fn call_argument<'t>(text: &'t str, name: &str) -> Option<&'t str> {
    let inner = text.strip_prefix(name)?.trim_start().strip_prefix('(')?;
    let inner = inner.strip_suffix(')')?;
    // The parentheses close at the end, not before (`normalize(a) * (b)`).
    let mut depth = 0i32;
    for c in inner.chars() {
        depth += match c {
            '(' => 1,
            ')' => -1,
            _ => 0,
        };
        if depth < 0 {
            return None;
        }
    }
    (depth == 0 && !inner.contains(',')).then_some(inner.trim())
}

/// The terms of a sum in parentheses, each with its sign (`"+"` for the first):
/// `(a + b - c)` → `[("+", a), ("+", b), ("-", c)]`; `None` for anything else, or one term.
fn sum_terms(node: &Node) -> Option<Vec<(&'static str, &Node)>> {
    let NodeKind::Paren(inner) = &node.kind else {
        return None;
    };
    let mut terms = Vec::new();
    let mut at = &**inner;
    while let NodeKind::Binary(op, left, right) = &at.kind {
        let sign = match op.as_str() {
            "+" => "+",
            "-" => "-",
            _ => break,
        };
        terms.push((sign, &**right));
        at = left;
    }
    terms.push(("+", at));
    terms.reverse();
    (terms.len() > 1).then_some(terms)
}

/// Two contract fields of one type, both read in `root`, swapped wherever they are: one edit
/// from the first of them to the last.
fn fields_swapped(maker: &mut EditMaker, root: &Node) {
    let mut nodes = Vec::new();
    root.walk(&mut nodes);
    let fields: Vec<(&Node, &'static str)> = nodes
        .into_iter()
        .filter_map(|n| {
            let NodeKind::Member(base, field) = &n.kind else {
                return None;
            };
            let NodeKind::Name(param) = &base.kind else {
                return None;
            };
            let ty = maker.struct_of(param)?;
            let (_, _, field_type) = FIELDS.iter().find(|(s, f, _)| *s == ty && f == field)?;
            Some((n, *field_type))
        })
        .collect();
    let source = maker.source;
    let texts: Vec<&str> = fields
        .iter()
        .map(|(n, _)| &source[n.start..n.end])
        .collect();
    let mut pairs: Vec<(&str, &str)> = Vec::new();
    for (i, (_, ty)) in fields.iter().enumerate() {
        for (j, (_, other)) in fields.iter().enumerate().skip(i + 1) {
            let (a, b) = (texts[i].min(texts[j]), texts[i].max(texts[j]));
            if ty == other && a != b && !pairs.contains(&(a, b)) {
                pairs.push((a, b));
            }
        }
    }
    for (a, b) in pairs {
        let swapped: Vec<&(&Node, &str)> = (fields.iter().zip(&texts))
            .filter(|(_, t)| **t == a || **t == b)
            .map(|(f, _)| f)
            .collect();
        let (start, end) = (swapped[0].0.start, swapped[swapped.len() - 1].0.end);
        let mut to = String::new();
        let mut at = start;
        for (node, _) in &swapped {
            to += &source[at..node.start];
            to += if &source[node.start..node.end] == a {
                b
            } else {
                a
            };
            at = node.end;
        }
        to += &source[at..end];
        let names = vec![a.to_string(), b.to_string()];
        maker.push_named((start, end), to, EditKind::FieldsSwapped, names);
    }
}

/// Every single edit tried on `source`, knowing nothing of what its `let`s hold.
pub fn candidate_edits(source: &str) -> Vec<Edit> {
    candidate_edits_knowing(source, &[])
}

/// Every single edit tried on `source`, with those that write one of the formula's quantities
/// from the `known` lets that hold others (V·R from N, L and V; d).
pub(crate) fn candidate_edits_knowing(source: &str, known: &[KnownLocal]) -> Vec<Edit> {
    let mut out = Vec::new();
    for function in functions(source) {
        let mut maker = EditMaker {
            source,
            function: &function,
            out: Vec::new(),
            measured: Vec::new(),
            in_abs: Vec::new(),
            known,
            root: (0, 0),
        };
        for (root, condition) in function.expressions.iter().zip(&function.conditions) {
            maker.root = (root.start, root.end);
            if *condition {
                // Only the test itself goes: a name swapped inside it could make it always
                // hold without saying that the formula has no such test.
                let to = if matches!(root.kind, NodeKind::Paren(_)) {
                    "(true)"
                } else {
                    "true"
                };
                maker.push(root, to.into(), EditKind::ConditionRemoved);
                continue;
            }
            let mut terms = vec![root];
            collect_terms(root, &mut terms);
            let mut nodes = Vec::new();
            root.walk(&mut nodes);
            for node in nodes {
                let term = terms.iter().any(|t| std::ptr::eq(*t, node));
                maker.node(node, term);
            }
            // After the walk: `a - b` with two fields swapped is said as the sign it is.
            fields_swapped(&mut maker, root);
        }
        out.extend(maker.out);
    }
    out
}

/// The operands of a sum (its terms), inside parentheses too.
fn collect_terms<'a>(node: &'a Node, out: &mut Vec<&'a Node>) {
    match &node.kind {
        NodeKind::Binary(op, left, right) if op == "+" || op == "-" => {
            out.push(left);
            out.push(right);
            collect_terms(left, out);
            collect_terms(right, out);
        }
        NodeKind::Paren(inner) => collect_terms(inner, out),
        NodeKind::Binary(op, left, right) if op == "*" || op == "/" => {
            collect_terms(left, out);
            collect_terms(right, out);
        }
        _ => {}
    }
}

/// The probe table with the formula's answers.
pub struct Probes<'t> {
    exercise: &'t Exercise,
    table: &'t ProbeTable,
    expected: Vec<Vec3>,
    function: &'static str,
}

impl<'t> Probes<'t> {
    /// The probes of `table` for `exercise`, the student's function in `stage`.
    pub fn new(exercise: &'t Exercise, table: &'t ProbeTable, stage: StudentStage) -> Self {
        let expected = table
            .entries
            .iter()
            .map(|(_, input)| expected(exercise, input))
            .collect();
        Self {
            exercise,
            table,
            expected,
            function: stage.function(),
        }
    }

    /// `source`'s answers on every probe (run on the CPU), or `None` when it does not compile
    /// or cannot run here.
    pub fn answers(&self, source: &str) -> Option<Vec<Vec3>> {
        let module = probe_module(source).ok()?;
        let interpreter = Interpreter::new(&module);
        self.table
            .entries
            .iter()
            .map(|(_, input)| interpreter.shade(self.function, input).ok())
            .collect()
    }

    /// Whether `source` agrees with the formula on every probe, run on the CPU up to the first
    /// probe it does not agree on (most candidates fail within a few).
    pub fn all_agree(&self, source: &str) -> bool {
        let Ok(module) = probe_module(source) else {
            return false;
        };
        let interpreter = Interpreter::new(&module);
        (self.table.entries.iter().zip(&self.expected)).all(|((_, input), expected)| {
            (interpreter.shade(self.function, input)).is_ok_and(|y| agrees(y, *expected))
        })
    }

    /// How many probes `answers` agree with the formula on.
    pub fn agreeing(&self, answers: &[Vec3]) -> usize {
        answers
            .iter()
            .zip(&self.expected)
            .filter(|(y, e)| agrees(**y, **e))
            .count()
    }

    /// The properties `answers` have.
    pub fn properties(&self, answers: &[Vec3]) -> Vec<Property> {
        properties(
            self.exercise,
            &Answers::new(self.exercise, self.table, answers),
        )
    }
}

/// One of the formula's quantities a `let` can hold (see `known_quantities`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Quantity {
    N,
    ToLight,
    L,
    ToCamera,
    V,
    R,
    Lit,
    Intensity,
    IntensityTimesC,
    C,
    Ambient,
    Diffuse,
    Specular,
    AmbientTimesC,
    DiffuseTimesC,
    SpecularTimesC,
    D,
    Attenuation,
    NDotL,
    VDotR,
    Shine,
    KdNDotL,
    KsShine,
    /// A spot's cos θ, (−L)·D.
    CosTheta,
    Cone,
}

impl Quantity {
    /// The part of the formula it belongs to.
    fn part(self) -> &'static str {
        use Quantity::*;
        match self {
            N | ToLight | L | NDotL | KdNDotL | Diffuse | DiffuseTimesC => "diffuse",
            ToCamera | V | R | VDotR | Shine | KsShine | Specular | SpecularTimesC => "specular",
            Lit | D | Attenuation => "distance",
            Intensity | IntensityTimesC => "formula",
            C => "texture",
            Ambient | AmbientTimesC => "ambient",
            CosTheta | Cone => "cone",
        }
    }

    /// Whether it is one of the factors the terms are multiplied by (d, 1/d, the cone and its
    /// cos θ), not a term or a vector.
    fn is_a_factor(self) -> bool {
        matches!(
            self,
            Quantity::D | Quantity::Attenuation | Quantity::CosTheta | Quantity::Cone
        )
    }
}

/// The quantities of the formula on `input`, with their numbers: N, L and its unnormalized
/// vector, d, V and its vector, R, the clamped dot products, each term (with and without C),
/// I, and C. A `let` that holds one of them on every probe is right.
fn known_quantities(exercise: &Exercise, input: &ProbeInput) -> Vec<(Quantity, Vec<f32>)> {
    use Quantity::*;
    let (t, color) = formula_terms(exercise, input, Default::default(), exercise.textured);
    let (f, l) = (&input.fragment, &input.light);
    let to_light = l.position - f.position;
    let lit = l.color * t.attenuation * t.cone.unwrap_or(1.0);
    let shine = t.v_dot_r.max(0.0).powf(input.material.shininess);
    let intensity = t.intensity_with(&exercise.terms);
    let vectors = [
        (N, t.n),
        (ToLight, to_light),
        (L, t.l),
        (ToCamera, f.view_position - f.position),
        (V, t.v),
        (R, t.r),
        (Lit, lit),
        (Intensity, intensity),
        (IntensityTimesC, intensity * color),
        (C, color),
        (Ambient, t.ambient),
        (Diffuse, t.diffuse),
        (Specular, t.specular),
        (AmbientTimesC, t.ambient * color),
        (DiffuseTimesC, t.diffuse * color),
        (SpecularTimesC, t.specular * color),
    ];
    let scalars = [
        (D, to_light.length()),
        (Attenuation, t.attenuation),
        (NDotL, t.n_dot_l.max(0.0)),
        (VDotR, t.v_dot_r.max(0.0)),
        (Shine, shine),
        (KdNDotL, input.material.kd * t.n_dot_l.max(0.0)),
        (KsShine, input.material.ks * shine),
        (Cone, t.cone.unwrap_or(1.0)),
    ];
    let mut out: Vec<(Quantity, Vec<f32>)> = vectors
        .iter()
        .map(|(q, v)| (*q, v.to_array().to_vec()))
        .collect();
    out.extend(scalars.iter().map(|(q, s)| (*q, vec![*s])));
    if exercise.spot {
        out.push((CosTheta, vec![-t.l.dot(l.direction)]));
    }
    out
}

/// A `let` of the student's function that holds one of the formula's quantities on every
/// probe.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct KnownLocal {
    /// Its name.
    pub name: String,
    /// Its line (1 on).
    pub line: u32,
    /// The quantity it holds.
    pub quantity: Quantity,
}

/// The `let`s of the student's function in `source` that hold one of the formula's
/// quantities on every probe (a `let` holding two, such as C and C × I where I is 1, is
/// listed once, by the first).
pub(crate) fn known_locals(source: &str, probes: &Probes) -> Vec<KnownLocal> {
    let Ok(module) = probe_module(source) else {
        return Vec::new();
    };
    let interpreter = Interpreter::new(&module);
    let Some(function) = functions(source)
        .into_iter()
        .find(|f| f.name == probes.function)
    else {
        return Vec::new();
    };
    // Each let's candidates, kept while every probe agrees.
    let mut held: Option<Vec<(String, Quantity)>> = None;
    for (_, input) in &probes.table.entries {
        let Ok((_, lets)) = interpreter.shade_with_lets(probes.function, input) else {
            return Vec::new();
        };
        let known = known_quantities(probes.exercise, input);
        let matches = |numbers: &[f32], k: &[f32]| {
            k.len() == numbers.len()
                && k.iter()
                    .zip(numbers)
                    .all(|(a, b)| b.is_finite() && close(*a, *b))
        };
        let here: Vec<(String, Quantity)> = lets
            .iter()
            .flat_map(|(name, numbers)| {
                known
                    .iter()
                    .filter(|(_, k)| matches(numbers, k))
                    .map(|(q, _)| (name.clone(), *q))
            })
            .collect();
        held = Some(match held {
            None => here,
            Some(before) => before.into_iter().filter(|h| here.contains(h)).collect(),
        });
    }
    let held = held.unwrap_or_default();
    function
        .declared
        .iter()
        .filter(|d| d.ty.is_empty())
        .filter_map(|d| {
            let (_, quantity) = held.iter().find(|(name, _)| *name == d.name)?;
            Some(KnownLocal {
                name: d.name.clone(),
                line: line_column(source, d.at).0,
                quantity: *quantity,
            })
        })
        .collect()
}

/// For each `let` that holds one of the formula's quantities on every probe: its line and the
/// quantity's part of the formula.
fn known_lets(source: &str, probes: &Probes) -> Vec<(u32, &'static str)> {
    known_locals(source, probes)
        .iter()
        .map(|k| (k.line, k.quantity.part()))
        .collect()
}

/// The most single edits whose pairs are tried when no single edit repairs the file.
const PAIRED: usize = 40;

/// The best `most` repairs of `source` on `probes`, best first (see `rank`): each makes the
/// function agree with the formula on every probe, run on the CPU. Not yet verified on the GPU.
pub fn find_repairs(source: &str, probes: &Probes, most: usize) -> Vec<Repair> {
    let Some(original) = probes.answers(source) else {
        return Vec::new();
    };
    if probes.agreeing(&original) == probes.table.entries.len() {
        return Vec::new();
    }
    let mut repairs = mending_edits(source, probes, &original);
    rank(source, probes, &mut repairs);
    repairs.truncate(most);
    repairs
        .into_iter()
        .map(|mut edits| {
            edits.sort_by_key(|e| e.bytes.0);
            let mends = mends(source, probes, &original, &edits);
            Repair {
                edits,
                verified: false,
                mends,
            }
        })
        .collect()
}

/// Every single edit that repairs `source`; where none does, every pair of the best
/// [`PAIRED`] single edits (those that make the most probes agree) that does.
fn mending_edits(source: &str, probes: &Probes, original: &[Vec3]) -> Vec<Vec<Edit>> {
    let before = probes.agreeing(original);
    let known = known_locals(source, probes);
    let singles: Vec<Vec<Edit>> = candidate_edits_knowing(source, &known)
        .into_iter()
        .map(|e| vec![e])
        .collect();
    // Each single first run only until a probe disagrees; the counts that rank them for
    // pairing are taken only where no single repairs the file.
    let mends = in_parallel(&singles, |edits| probes.all_agree(&apply(source, edits)));
    let repairs: Vec<Vec<Edit>> = (singles.iter().zip(&mends))
        .filter(|(_, mends)| **mends)
        .map(|(edits, _)| edits.clone())
        .collect();
    if !repairs.is_empty() {
        return repairs;
    }
    let agreeing = in_parallel(&singles, |edits| {
        probes
            .answers(&apply(source, edits))
            .map_or(0, |answers| probes.agreeing(&answers))
    });
    let mut scored: Vec<(usize, Edit)> = Vec::new();
    for (mut edits, agreeing) in singles.into_iter().zip(agreeing) {
        if agreeing > before {
            scored.push((agreeing, edits.remove(0)));
        }
    }
    scored.sort_by_key(|(agreeing, edit)| (std::cmp::Reverse(*agreeing), size(edit)));
    scored.truncate(PAIRED);
    let mut pairs = Vec::new();
    for (i, (_, a)) in scored.iter().enumerate() {
        for (_, b) in &scored[i + 1..] {
            let overlap = a.bytes.0 < b.bytes.1 && b.bytes.0 < a.bytes.1;
            if !overlap {
                pairs.push(vec![a.clone(), b.clone()]);
            }
        }
    }
    let mends = in_parallel(&pairs, |pair| probes.all_agree(&apply(source, pair)));
    pairs
        .into_iter()
        .zip(mends)
        .filter_map(|(pair, mends)| mends.then_some(pair))
        .collect()
}

/// `run` of every item, on as many threads as the machine has (the candidates are
/// independent; each thread parses its own modules).
fn in_parallel<T: Sync, R: Send>(items: &[T], run: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let chunk = items.len().div_ceil(threads).max(1);
    std::thread::scope(|scope| {
        let run = &run;
        let handles: Vec<_> = items
            .chunks(chunk)
            .map(|part| scope.spawn(move || part.iter().map(run).collect::<Vec<R>>()))
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("a candidate's run does not panic"))
            .collect()
    })
}

/// Orders repairs, the best first. Several can mend a file (`reflect(L, N)` where `-L` is due,
/// or V negated): the fewest edits, then the one that leaves the lines holding the formula's
/// own quantities alone, then the one after which the most `let`s hold them (the factor put where the term is made, not where it is used), then
/// the earliest (a mistake is carried
/// forward from where it is made), then by kind (`kind_rank`), then the most local, then the
/// smallest.
fn rank(source: &str, probes: &Probes, repairs: &mut Vec<Vec<Edit>>) {
    let right: Vec<u32> = known_lets(source, probes)
        .iter()
        .map(|(line, _)| *line)
        .collect();
    let mut ranked: Vec<(_, Vec<Edit>)> = repairs
        .drain(..)
        .map(|edits| {
            let on_right_lines = edits.iter().filter(|e| right.contains(&e.line)).count();
            let repaired = apply(source, &edits);
            let known_after = known_lets(&repaired, probes).len();
            let first_line = edits.iter().map(|e| e.line).min().unwrap_or(0);
            let kinds: usize = edits.iter().map(|e| kind_rank(e.kind)).sum();
            let from: usize = edits.iter().map(|e| e.from.len()).sum();
            let size: usize = edits.iter().map(size).sum();
            let key = (
                edits.len(),
                on_right_lines,
                std::cmp::Reverse(known_after),
                first_line,
                kinds,
                from,
                size,
            );
            (key, edits)
        })
        .collect();
    ranked.sort_by_key(|(key, _)| *key);
    repairs.extend(ranked.into_iter().map(|(_, edits)| edits));
}

/// The parts of the formula each of a repair's `edits` mends, the part its line holds once
/// repaired first (when it mends that part or the line holds a factor).
fn mends(source: &str, probes: &Probes, original: &[Vec3], edits: &[Edit]) -> Vec<Vec<String>> {
    let repaired_lets = known_locals(&apply(source, edits), probes);
    edits
        .iter()
        .map(|edit| {
            let mut parts = mended(source, edit, original, probes);
            // The part the repaired line computes comes first: where it mends that part, or
            // where the line is one of the factors (a spot's cos θ written with L darkens the
            // terms it feeds, which are measured wrong where the cone is not).
            let line = repaired_lets.iter().find(|known| known.line == edit.line);
            if let Some(quantity) = line.map(|known| known.quantity) {
                let part = quantity.part();
                if quantity.is_a_factor() || parts.iter().any(|p| p == part) {
                    parts.retain(|p| p != part);
                    parts.insert(0, part.to_string());
                }
            }
            parts
        })
        .collect()
}

/// Edits that mend what the student wrote come before a local swapped or a normalize taken
/// away, and those before a factor added: the later kinds can make up for a mistake elsewhere
/// on the line instead of mending it.
fn kind_rank(kind: EditKind) -> usize {
    match kind {
        EditKind::FactorAdded => 2,
        // A local for another, or a number for an input, can make up for a factor elsewhere
        // (`dot(n, to_light) / d`, `max(n, 4.0)` → `max(n, material.ka)`).
        EditKind::Local | EditKind::Number | EditKind::NormalizeRemoved => 1,
        // Whole expressions written anew: a smaller edit that mends the file says more.
        EditKind::TermTakenOut | EditKind::ReflectionWritten | EditKind::DistanceWritten => 1,
        _ => 0,
    }
}

/// How big a change is: the characters that differ between its two texts.
fn size(edit: &Edit) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (edit.from.chars().collect(), edit.to.chars().collect());
    let prefix = a.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let suffix = a[prefix..]
        .iter()
        .rev()
        .zip(b[prefix..].iter().rev())
        .take_while(|(x, y)| x == y)
        .count();
    (a.len() - prefix - suffix).max(b.len() - prefix - suffix)
}

/// The parts of the formula `edit` alone mends: those of the properties that fail before it
/// and hold after it.
fn mended(source: &str, edit: &Edit, original: &[Vec3], probes: &Probes) -> Vec<String> {
    let failing_before: Vec<Property> = probes
        .properties(original)
        .into_iter()
        .filter(|p| !p.pass)
        .collect();
    let after = probes
        .answers(&apply(source, std::slice::from_ref(edit)))
        .map(|answers| probes.properties(&answers))
        .unwrap_or_default();
    // The parts with how many of their properties the edit mends, the most first.
    let mut parts: Vec<(String, usize)> = Vec::new();
    for property in &failing_before {
        if !after.iter().any(|p| p.id == property.id && p.pass) {
            continue;
        }
        match parts.iter_mut().find(|(part, _)| *part == property.term) {
            Some((_, count)) => *count += 1,
            None => parts.push((property.term.clone(), 1)),
        }
    }
    parts.sort_by_key(|(_, count)| std::cmp::Reverse(*count));
    parts.into_iter().map(|(part, _)| part).collect()
}
