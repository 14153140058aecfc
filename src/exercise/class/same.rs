//! Files that are the same once renamed: the same tokens after every name the file declares
//! (its functions, parameters, `let`s, `var`s, structs and their fields) is replaced by its
//! order of first use, comments and spaces left out. Said to the teacher to look at, nothing
//! more: two students may well write the handout's listing alike.

use std::collections::BTreeMap;

use crate::exercise::syntax::{TokenKind, tokens};

/// The file's tokens with its own names renamed in order of first use.
pub fn renamed(source: &str) -> Vec<String> {
    let tokens = tokens(source);
    let text = |i: usize| match &tokens[i].kind {
        TokenKind::Ident(name) => name.as_str(),
        TokenKind::Punct(p) => p.as_str(),
        TokenKind::Number => &source[tokens[i].start..tokens[i].end],
    };
    let declares = ["let", "var", "const", "fn", "struct", "override"];
    let mut own: Vec<&str> = Vec::new();
    for i in 0..tokens.len() {
        let TokenKind::Ident(name) = &tokens[i].kind else {
            continue;
        };
        let after_declare = i > 0 && declares.contains(&text(i - 1));
        let before_colon = i + 1 < tokens.len() && text(i + 1) == ":";
        let after_dot = i > 0 && text(i - 1) == ".";
        if (after_declare || before_colon) && !after_dot && !own.contains(&name.as_str()) {
            own.push(name);
        }
    }
    (0..tokens.len())
        .map(|i| {
            let after_dot = i > 0 && text(i - 1) == ".";
            match own.iter().position(|n| *n == text(i)) {
                Some(k) if !after_dot || own_field(&tokens, i, &own) => format!("#{k}"),
                _ => text(i).to_string(),
            }
        })
        .collect()
}

/// Whether the field at token `i` is one of the file's own structs' (a field of the contract's
/// `Fragment`, `Light`, `Material` keeps its name: it is the same for everyone).
fn own_field(tokens: &[crate::exercise::syntax::Token], i: usize, own: &[&str]) -> bool {
    let contract = [
        "position",
        "normal",
        "view_position",
        "uv",
        "color",
        "ambient",
    ];
    let contract = [
        &contract[..],
        &["direction", "cos_inner", "cos_outer", "ka", "kd", "ks"],
    ];
    let name = match &tokens[i].kind {
        TokenKind::Ident(name) => name.as_str(),
        _ => return false,
    };
    own.contains(&name) && !contract.iter().any(|c| c.contains(&name)) && name != "shininess"
}

/// The groups of two or more of `files` (each a key and its source) that are the same once
/// renamed, each group in the order given; `left_out` sources (the starter file) are not
/// grouped, being everyone's.
pub fn same_after_renaming<K: Clone>(files: &[(K, String)], left_out: &[&str]) -> Vec<Vec<K>> {
    let left_out: Vec<Vec<String>> = left_out.iter().map(|s| renamed(s)).collect();
    let mut groups: BTreeMap<Vec<String>, Vec<K>> = BTreeMap::new();
    let mut order = Vec::new();
    for (key, source) in files {
        let form = renamed(source);
        if form.is_empty() || left_out.contains(&form) {
            continue;
        }
        if !groups.contains_key(&form) {
            order.push(form.clone());
        }
        groups.entry(form).or_default().push(key.clone());
    }
    (order.into_iter())
        .filter_map(|form| groups.remove(&form))
        .filter(|group| group.len() > 1)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_comments_and_spaces_do_not_count_and_the_contract_does() {
        let a = "fn shade(f: Fragment) -> vec3<f32> {\n  let n = normalize(f.normal); // N\n  return n;\n}";
        let b = "fn shade(frag: Fragment)->vec3<f32>{ let N=normalize(frag.normal);return N;}";
        let c = "fn shade(f: Fragment) -> vec3<f32> {\n  let n = normalize(f.position);\n  return n;\n}";
        let d =
            "fn shade(f: Fragment) -> vec3<f32> {\n  let n = normalize(f.normal);\n  return -n;\n}";
        assert_eq!(renamed(a), renamed(b));
        assert_ne!(renamed(a), renamed(c), "another field of the contract");
        let files = [(1, a.into()), (2, b.into()), (3, c.into()), (4, d.into())];
        assert_eq!(same_after_renaming(&files, &[]), vec![vec![1, 2]]);
        assert!(
            same_after_renaming(&files, &[a]).is_empty(),
            "the starter is everyone's"
        );
    }
}
