//! The student's file as text a repair can edit (labs.md §13): its tokens, each expression's
//! place in the student's own bytes, and the names each function declares. naga's IR folds
//! every use of a `let` into the expression it names, so the places where a name is *used*,
//! which is what a person edits, come from this small reader of WGSL's expression syntax
//! instead. It only reads files that naga already accepted.

/// One token: an identifier, a number, or punctuation, with its bytes in the source.
#[derive(Clone, Debug, PartialEq)]
pub struct Token {
    /// What it is.
    pub kind: TokenKind,
    /// Its first byte.
    pub start: usize,
    /// One past its last byte.
    pub end: usize,
}

/// The kinds of token.
#[derive(Clone, Debug, PartialEq)]
pub enum TokenKind {
    /// A name.
    Ident(String),
    /// A number literal.
    Number,
    /// Punctuation (`+`, `==`, `->`, …).
    Punct(String),
}

const TWO_CHAR: [&str; 13] = [
    "->", "==", "!=", "<=", ">=", "&&", "||", "+=", "-=", "*=", "/=", "++", "--",
];

/// The tokens of `source`, comments and spaces left out.
pub fn tokens(source: &str) -> Vec<Token> {
    let bytes = source.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < source.len() {
        let rest = &source[i..];
        let c = rest.chars().next().unwrap_or(' ');
        if c.is_whitespace() {
            i += c.len_utf8();
        } else if rest.starts_with("//") {
            i += rest.find('\n').unwrap_or(rest.len());
        } else if rest.starts_with("/*") {
            i += block_comment_length(rest);
        } else if c.is_alphabetic() || c == '_' {
            let length = rest
                .find(|c: char| !(c.is_alphanumeric() || c == '_'))
                .unwrap_or(rest.len());
            let kind = TokenKind::Ident(rest[..length].to_string());
            out.push(Token {
                kind,
                start: i,
                end: i + length,
            });
            i += length;
        } else if c.is_ascii_digit()
            || (c == '.' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit))
        {
            let length = number_length(rest);
            out.push(Token {
                kind: TokenKind::Number,
                start: i,
                end: i + length,
            });
            i += length;
        } else {
            let length = if TWO_CHAR.iter().any(|p| rest.starts_with(p)) {
                2
            } else {
                c.len_utf8()
            };
            let kind = TokenKind::Punct(rest[..length].to_string());
            out.push(Token {
                kind,
                start: i,
                end: i + length,
            });
            i += length;
        }
    }
    out
}

/// `/* … */`, nested as WGSL nests them.
fn block_comment_length(rest: &str) -> usize {
    let mut depth = 0;
    let mut i = 0;
    while i < rest.len() {
        if rest[i..].starts_with("/*") {
            depth += 1;
            i += 2;
        } else if rest[i..].starts_with("*/") {
            depth -= 1;
            i += 2;
            if depth == 0 {
                return i;
            }
        } else {
            i += rest[i..].chars().next().map_or(1, char::len_utf8);
        }
    }
    rest.len()
}

/// `1`, `1.5`, `.5`, `1e-3`, `2.0f`, `3u`, `0x1F`.
fn number_length(rest: &str) -> usize {
    let bytes = rest.as_bytes();
    let mut i = 0;
    if rest.starts_with("0x") || rest.starts_with("0X") {
        i = 2;
        while i < bytes.len() && (bytes[i].is_ascii_hexdigit() || bytes[i] == b'.') {
            i += 1;
        }
    } else {
        while i < bytes.len() && (bytes[i].is_ascii_digit() || bytes[i] == b'.') {
            i += 1;
        }
        if i < bytes.len() && (bytes[i] == b'e' || bytes[i] == b'E') {
            i += 1;
            if i < bytes.len() && (bytes[i] == b'+' || bytes[i] == b'-') {
                i += 1;
            }
            while i < bytes.len() && bytes[i].is_ascii_digit() {
                i += 1;
            }
        }
    }
    if i < bytes.len() && matches!(bytes[i], b'f' | b'h' | b'u' | b'i') {
        i += 1;
    }
    i
}

/// An expression of the student's, with its bytes.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    /// Its first byte.
    pub start: usize,
    /// One past its last byte.
    pub end: usize,
    /// What it is.
    pub kind: NodeKind,
}

/// The kinds of expression.
#[derive(Clone, Debug, PartialEq)]
pub enum NodeKind {
    /// A name used.
    Name(String),
    /// A number.
    Number,
    /// `base.field` (a swizzle too).
    Member(Box<Node>, String),
    /// `base[index]`.
    Index(Box<Node>, Box<Node>),
    /// `name(args)`, a type's constructor (`vec3<f32>(…)`) included.
    Call(String, Vec<Node>),
    /// `( inner )`.
    Paren(Box<Node>),
    /// `-x`, `!x`.
    Unary(String, Box<Node>),
    /// `left op right`.
    Binary(String, Box<Node>, Box<Node>),
}

impl Node {
    /// The node and every node inside it, outermost first.
    pub fn walk<'a>(&'a self, out: &mut Vec<&'a Node>) {
        out.push(self);
        match &self.kind {
            NodeKind::Member(base, _) => base.walk(out),
            NodeKind::Index(base, index) => {
                base.walk(out);
                index.walk(out);
            }
            NodeKind::Call(_, args) => args.iter().for_each(|a| a.walk(out)),
            NodeKind::Paren(inner) | NodeKind::Unary(_, inner) => inner.walk(out),
            NodeKind::Binary(_, left, right) => {
                left.walk(out);
                right.walk(out);
            }
            NodeKind::Name(_) | NodeKind::Number => {}
        }
    }
}

/// A name a function declares: a parameter, a `let`, `var` or `const`.
#[derive(Clone, Debug, PartialEq)]
pub struct Declared {
    /// The name.
    pub name: String,
    /// Its type as written, for a parameter (`Fragment`, `vec3<f32>`); empty for a local.
    pub ty: String,
    /// Where it is declared (a byte of the source): it is in scope after.
    pub at: usize,
}

/// One function of the file.
#[derive(Clone, Debug, PartialEq)]
pub struct FunctionSyntax {
    /// Its name.
    pub name: String,
    /// Its body's bytes.
    pub body: (usize, usize),
    /// Its parameters and locals, in order.
    pub declared: Vec<Declared>,
    /// Each expression of its body that a statement computes (a `let`'s value, a `return`'s,
    /// an assignment's right side, an `if`'s condition).
    pub expressions: Vec<Node>,
    /// Which of `expressions` are an `if`'s or a `while`'s condition.
    pub conditions: Vec<bool>,
}

/// The functions of `source`.
pub fn functions(source: &str) -> Vec<FunctionSyntax> {
    let tokens = tokens(source);
    let mut out = Vec::new();
    let mut i = 0;
    while i < tokens.len() {
        if ident(&tokens, i) == Some("fn")
            && let Some(function) = function_at(&tokens, i)
        {
            i = function.1;
            out.push(function.0);
        } else {
            i += 1;
        }
    }
    out
}

fn ident(tokens: &[Token], i: usize) -> Option<&str> {
    match &tokens.get(i)?.kind {
        TokenKind::Ident(name) => Some(name),
        _ => None,
    }
}

fn punct(tokens: &[Token], i: usize) -> Option<&str> {
    match &tokens.get(i)?.kind {
        TokenKind::Punct(p) => Some(p),
        _ => None,
    }
}

/// The function whose `fn` is token `i`, and the token after its body.
fn function_at(tokens: &[Token], i: usize) -> Option<(FunctionSyntax, usize)> {
    let name = ident(tokens, i + 1)?.to_string();
    let mut j = i + 2;
    if punct(tokens, j)? != "(" {
        return None;
    }
    let close = matching(tokens, j)?;
    let mut declared = Vec::new();
    j += 1;
    while j < close {
        if let Some(param) = ident(tokens, j)
            && punct(tokens, j + 1) == Some(":")
        {
            let ty_end = (j + 2..close)
                .find(|k| punct(tokens, *k) == Some(",") && depth_between(tokens, j + 2, *k) == 0)
                .unwrap_or(close);
            let ty = (j + 2..ty_end)
                .map(|k| text_of(tokens, k))
                .collect::<Vec<_>>()
                .join("");
            declared.push(Declared {
                name: param.to_string(),
                ty,
                at: tokens[j].start,
            });
            j = ty_end;
        }
        j += 1;
    }
    let open = (close..tokens.len()).find(|k| punct(tokens, *k) == Some("{"))?;
    let end = matching(tokens, open)?;
    let mut function = FunctionSyntax {
        name,
        body: (tokens[open].start, tokens[end].end),
        declared,
        expressions: Vec::new(),
        conditions: Vec::new(),
    };
    read_body(tokens, open + 1, end, &mut function);
    Some((function, end + 1))
}

fn text_of(tokens: &[Token], k: usize) -> String {
    match &tokens[k].kind {
        TokenKind::Ident(s) | TokenKind::Punct(s) => s.clone(),
        TokenKind::Number => String::new(),
    }
}

/// How deep in `<…>` token `to` is, counted from `from`.
fn depth_between(tokens: &[Token], from: usize, to: usize) -> i32 {
    (from..to)
        .map(|k| match punct(tokens, k) {
            Some("<") => 1,
            Some(">") => -1,
            _ => 0,
        })
        .sum()
}

/// The bracket that closes the one at token `open`.
fn matching(tokens: &[Token], open: usize) -> Option<usize> {
    let (left, right) = match punct(tokens, open)? {
        "(" => ("(", ")"),
        "{" => ("{", "}"),
        "[" => ("[", "]"),
        _ => return None,
    };
    let mut depth = 0;
    for k in open..tokens.len() {
        match punct(tokens, k) {
            Some(p) if p == left => depth += 1,
            Some(p) if p == right => {
                depth -= 1;
                if depth == 0 {
                    return Some(k);
                }
            }
            _ => {}
        }
    }
    None
}

/// The declarations and expressions of a body's tokens `from..to`.
fn read_body(tokens: &[Token], from: usize, to: usize, function: &mut FunctionSyntax) {
    let mut k = from;
    while k < to {
        let word = ident(tokens, k);
        if matches!(word, Some("let" | "var" | "const"))
            && let Some(name) = ident(tokens, k + 1)
        {
            function.declared.push(Declared {
                name: name.to_string(),
                ty: String::new(),
                at: tokens[k + 1].end,
            });
        }
        let starts_expression = matches!(word, Some("return" | "if" | "while" | "switch"))
            || matches!(punct(tokens, k), Some("=" | "+=" | "-=" | "*=" | "/="));
        if starts_expression {
            let mut parser = Parser {
                tokens: &tokens[..to],
                at: k + 1,
            };
            if let Some(node) = parser.expression(0) {
                function.expressions.push(node);
                function
                    .conditions
                    .push(matches!(word, Some("if" | "while")));
                k = parser.at;
                continue;
            }
        }
        k += 1;
    }
}

/// A precedence-climbing reader of one expression.
struct Parser<'t> {
    tokens: &'t [Token],
    at: usize,
}

fn precedence(op: &str) -> Option<u8> {
    Some(match op {
        "||" => 1,
        "&&" => 2,
        "|" => 3,
        "^" => 4,
        "&" => 5,
        "==" | "!=" => 6,
        "<" | ">" | "<=" | ">=" => 7,
        "+" | "-" => 9,
        "*" | "/" | "%" => 10,
        _ => return None,
    })
}

impl Parser<'_> {
    fn expression(&mut self, min: u8) -> Option<Node> {
        let mut left = self.unary()?;
        while let Some(op) = punct(self.tokens, self.at) {
            let Some(p) = precedence(op).filter(|p| *p > min) else {
                break;
            };
            let op = op.to_string();
            self.at += 1;
            let right = self.expression(p)?;
            left = Node {
                start: left.start,
                end: right.end,
                kind: NodeKind::Binary(op, Box::new(left), Box::new(right)),
            };
        }
        Some(left)
    }

    fn unary(&mut self) -> Option<Node> {
        if let Some(op @ ("-" | "!" | "~" | "*" | "&")) = punct(self.tokens, self.at) {
            let op = op.to_string();
            let start = self.tokens[self.at].start;
            self.at += 1;
            let operand = self.unary()?;
            return Some(Node {
                start,
                end: operand.end,
                kind: NodeKind::Unary(op, Box::new(operand)),
            });
        }
        let primary = self.primary()?;
        self.postfix(primary)
    }

    fn primary(&mut self) -> Option<Node> {
        let token = self.tokens.get(self.at)?.clone();
        match &token.kind {
            TokenKind::Number => {
                self.at += 1;
                Some(Node {
                    start: token.start,
                    end: token.end,
                    kind: NodeKind::Number,
                })
            }
            TokenKind::Ident(name) => {
                self.at += 1;
                // A type's template: `vec3<f32>(…)`, `array<f32, 3>(…)`, `bitcast<u32>(…)`.
                if punct(self.tokens, self.at) == Some("<") && self.template_then_call() {
                    self.skip_template();
                }
                if punct(self.tokens, self.at) == Some("(") {
                    let (args, end) = self.arguments()?;
                    return Some(Node {
                        start: token.start,
                        end,
                        kind: NodeKind::Call(name.clone(), args),
                    });
                }
                Some(Node {
                    start: token.start,
                    end: token.end,
                    kind: NodeKind::Name(name.clone()),
                })
            }
            TokenKind::Punct(p) if p == "(" => {
                self.at += 1;
                let inner = self.expression(0)?;
                let close = self.tokens.get(self.at)?;
                if close.kind != TokenKind::Punct(")".into()) {
                    return None;
                }
                self.at += 1;
                Some(Node {
                    start: token.start,
                    end: close.end,
                    kind: NodeKind::Paren(Box::new(inner)),
                })
            }
            TokenKind::Punct(_) => None,
        }
    }

    /// Whether the `<` here opens a template that a call follows.
    fn template_then_call(&self) -> bool {
        let mut depth = 0;
        for k in self.at..self.tokens.len() {
            match punct(self.tokens, k) {
                Some("<") => depth += 1,
                Some(">") => {
                    depth -= 1;
                    if depth == 0 {
                        return punct(self.tokens, k + 1) == Some("(");
                    }
                }
                Some(";" | "{" | "}" | "=") => return false,
                _ => {}
            }
        }
        false
    }

    fn skip_template(&mut self) {
        let mut depth = 0;
        while let Some(token) = self.tokens.get(self.at) {
            self.at += 1;
            match &token.kind {
                TokenKind::Punct(p) if p == "<" => depth += 1,
                TokenKind::Punct(p) if p == ">" => {
                    depth -= 1;
                    if depth == 0 {
                        return;
                    }
                }
                _ => {}
            }
        }
    }

    /// `( a, b, … )` from here: the arguments and the byte after `)`.
    fn arguments(&mut self) -> Option<(Vec<Node>, usize)> {
        self.at += 1;
        let mut args = Vec::new();
        loop {
            if let Some(")") = punct(self.tokens, self.at) {
                let end = self.tokens[self.at].end;
                self.at += 1;
                return Some((args, end));
            }
            args.push(self.expression(0)?);
            match punct(self.tokens, self.at)? {
                "," => self.at += 1,
                ")" => {}
                _ => return None,
            }
        }
    }

    fn postfix(&mut self, mut node: Node) -> Option<Node> {
        loop {
            match punct(self.tokens, self.at) {
                Some(".") => {
                    let field = ident(self.tokens, self.at + 1)?.to_string();
                    let end = self.tokens[self.at + 1].end;
                    self.at += 2;
                    node = Node {
                        start: node.start,
                        end,
                        kind: NodeKind::Member(Box::new(node), field),
                    };
                }
                Some("[") => {
                    self.at += 1;
                    let index = self.expression(0)?;
                    let close = self.tokens.get(self.at)?;
                    if close.kind != TokenKind::Punct("]".into()) {
                        return None;
                    }
                    self.at += 1;
                    node = Node {
                        start: node.start,
                        end: close.end,
                        kind: NodeKind::Index(Box::new(node), Box::new(index)),
                    };
                }
                _ => return Some(node),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn expressions_and_names_are_found_with_their_bytes() {
        let source = "fn shade(fragment: Fragment, light: Light, m: Material) -> vec3<f32> {\n\
            // a comment: return 0;\n\
            let n = normalize(fragment.normal);\n\
            var s = vec3<f32>(0.0, 1.0, 2.5e-1) * -m.ka / (1.0 + 2.0);\n\
            s += n;\n\
            return s * max(dot(n, n), 0.0);\n\
            }\n";
        let functions = functions(source);
        assert_eq!(functions.len(), 1);
        let shade = &functions[0];
        let names: Vec<&str> = shade.declared.iter().map(|d| d.name.as_str()).collect();
        assert_eq!(names, ["fragment", "light", "m", "n", "s"]);
        assert_eq!(shade.declared[0].ty, "Fragment");
        let texts: Vec<&str> = shade
            .expressions
            .iter()
            .map(|e| &source[e.start..e.end])
            .collect();
        assert_eq!(
            texts,
            [
                "normalize(fragment.normal)",
                "vec3<f32>(0.0, 1.0, 2.5e-1) * -m.ka / (1.0 + 2.0)",
                "n",
                "s * max(dot(n, n), 0.0)"
            ]
        );
        let NodeKind::Binary(op, left, _) = &shade.expressions[1].kind else {
            panic!("{:?}", shade.expressions[1]);
        };
        assert_eq!(op, "/");
        assert_eq!(
            &source[left.start..left.end],
            "vec3<f32>(0.0, 1.0, 2.5e-1) * -m.ka"
        );
    }
}
