//! A student's exercise file, read and checked before any GPU work: it must be there, be UTF-8
//! text of at most 1 MiB, parse and validate as WGSL against the contract
//! (`shaders/exercise.wgsl`), and define the exercise's function with the contract's
//! signature. Every failure is one line, `FILE:LINE:COLUMN: message` where the student's own
//! line and column are known.

use std::path::{Path, PathBuf};

use crate::material::{shaders::EXERCISE, student::StudentStage};

/// The largest exercise file read (a formula is a few dozen lines).
pub const MAX_FILE_BYTES: u64 = 1024 * 1024;

/// A student's file that compiles against the contract.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StudentFile {
    /// Where it was read from.
    pub path: PathBuf,
    /// Its text, as written.
    pub source: String,
}

/// Reads and checks `path` for an exercise whose function is `stage`'s; the error is the one
/// line to print.
pub fn read_student_file(path: &Path, stage: StudentStage) -> Result<StudentFile, String> {
    let name = path.display();
    let metadata =
        std::fs::metadata(path).map_err(|e| format!("error: {name}: {}", io_reason(&e)))?;
    if metadata.is_dir() {
        return Err(format!("error: {name}: a folder, not an exercise file"));
    }
    if metadata.len() > MAX_FILE_BYTES {
        return Err(format!(
            "error: {name}: {} bytes; an exercise file is at most {MAX_FILE_BYTES} bytes",
            metadata.len()
        ));
    }
    let bytes = std::fs::read(path).map_err(|e| format!("error: {name}: {}", io_reason(&e)))?;
    let source = String::from_utf8(bytes).map_err(|e| {
        format!(
            "error: {name}: not UTF-8 text (byte {} is not)",
            e.utf8_error().valid_up_to()
        )
    })?;
    check_source(&source, stage).map_err(|error| error.line(&name.to_string()))?;
    Ok(StudentFile {
        path: path.to_path_buf(),
        source,
    })
}

fn io_reason(error: &std::io::Error) -> String {
    match error.kind() {
        std::io::ErrorKind::NotFound => "no such file".into(),
        _ => error.to_string(),
    }
}

/// What is wrong with a source, and where in it (1-based line and column), when known.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SourceError {
    /// The student's line and column.
    pub at: Option<(u32, u32)>,
    /// What is wrong.
    pub message: String,
}

impl SourceError {
    /// The one line to print for the file called `name`.
    pub fn line(&self, name: &str) -> String {
        match self.at {
            Some((line, column)) => format!("{name}:{line}:{column}: {}", self.message),
            None => format!("{name}: {}", self.message),
        }
    }
}

/// The contract as one plain WGSL prelude: no import path, the material's bind group written
/// out, the textured fragment stage's variant (so `texel` is checked as the GPU sees it).
fn contract_prelude() -> String {
    let source = std::str::from_utf8(EXERCISE.source()).expect("the contract is UTF-8");
    let defined = |def: &str| def == "TEXTURED";
    let mut out = String::new();
    // Whether each open `#ifdef` block's current branch is kept.
    let mut kept: Vec<bool> = Vec::new();
    for line in source.lines() {
        let trimmed = line.trim();
        if let Some(def) = trimmed.strip_prefix("#ifdef ") {
            kept.push(defined(def.trim()));
        } else if let Some(def) = trimmed.strip_prefix("#ifndef ") {
            kept.push(!defined(def.trim()));
        } else if trimmed == "#else" {
            if let Some(last) = kept.last_mut() {
                *last = !*last;
            }
        } else if trimmed == "#endif" {
            kept.pop();
        } else if !trimmed.starts_with("#define_import_path") && kept.iter().all(|k| *k) {
            out += &line.replace("#{MATERIAL_BIND_GROUP}", "3");
            out.push('\n');
        }
    }
    out
}

/// The names a file may import from the contract.
const CONTRACT_NAMES: [&str; 4] = ["Fragment", "Light", "Material", "texel"];

/// Each `#import` is the contract's, as the app's shader composer reads it:
/// `#import phong_lab::exercise::{Fragment, Light, Material, texel}` (any of the four, over
/// several lines too) or `#import phong_lab::exercise::Fragment`. Another import, or a
/// malformed one, would pass naga here (the imports are blanked for it) and fail only in the
/// GPU pipeline.
fn check_imports(source: &str) -> Result<(), SourceError> {
    let lines: Vec<&str> = source.lines().collect();
    let mut i = 0;
    while i < lines.len() {
        let line = lines[i].trim();
        if !line.starts_with("#import") {
            i += 1;
            continue;
        }
        let first = i;
        let mut text = line.to_string();
        while text.contains('{') && !text.contains('}') && i + 1 < lines.len() {
            i += 1;
            text += " ";
            text += lines[i].trim();
        }
        i += 1;
        if !import_is_the_contracts(&text) {
            return Err(SourceError {
                at: Some((first as u32 + 1, 1)),
                message: format!(
                    "`{}` is not the contract's import: `#import phong_lab::exercise::{{Fragment, Light, Material, texel}}`",
                    text.split_whitespace().collect::<Vec<_>>().join(" ")
                ),
            });
        }
    }
    Ok(())
}

fn import_is_the_contracts(text: &str) -> bool {
    let Some(path) = text.strip_prefix("#import") else {
        return false;
    };
    let path = path.split("//").next().unwrap_or_default().trim();
    let Some(names) = path.strip_prefix("phong_lab::exercise::") else {
        return false;
    };
    let names = names.trim();
    let listed = match names.strip_prefix('{').and_then(|n| n.strip_suffix('}')) {
        Some(inside) => inside
            .split(',')
            .map(str::trim)
            .filter(|n| !n.is_empty())
            .collect::<Vec<_>>(),
        None => vec![names],
    };
    !listed.is_empty() && listed.iter().all(|n| CONTRACT_NAMES.contains(n))
}

/// The student's source with its `#import` directives blanked (their lines kept, so the line
/// numbers stay the student's): the contract is put in front instead.
fn without_imports(source: &str) -> String {
    let mut out = String::with_capacity(source.len());
    let mut in_import = false;
    for line in source.split_inclusive('\n') {
        let blank = if line.ends_with('\n') { "\n" } else { "" };
        if line.trim_start().starts_with("#import") {
            in_import = line.contains('{') && !line.contains('}');
            out += blank;
        } else if in_import {
            in_import = !line.contains('}');
            out += blank;
        } else {
            out += line;
        }
    }
    out
}

/// Parses and validates `source` against the contract and checks that it defines `stage`'s
/// function as `fn NAME(Fragment, Light, Material) -> vec3<f32>`.
pub fn check_source(source: &str, stage: StudentStage) -> Result<(), SourceError> {
    check_imports(source)?;
    let prelude = contract_prelude();
    let offset = prelude.lines().count() as u32;
    let composed = prelude + &without_imports(source);
    let module = parse_and_validate(&composed, offset, naga::valid::Capabilities::all(), &|e| {
        e.to_string()
    })?;
    check_globals(&module, &composed, offset)?;
    check_signature(&module, stage)
}

/// The names a student from GLSL gives the inputs, and where the contract has them.
const GLSL_NAMES: [(&str, &str); 10] = [
    ("lightpos", "light.position"),
    ("lightcolor", "light.color"),
    ("lightdir", "light.direction"),
    ("viewpos", "fragment.view_position"),
    ("campos", "fragment.view_position"),
    ("fragpos", "fragment.position"),
    ("normal", "fragment.normal"),
    ("objectcolor", "material.color"),
    ("shininess", "material.shininess"),
    ("ambient", "light.ambient"),
];

/// No bindings, no module-scope `var` and no entry points of the student's own: the inputs
/// come as the function's arguments, and the app writes the shader around it. (Left in, they
/// compile alone and break only in the GPU pipeline, where the app's bindings are.)
fn check_globals(module: &naga::Module, composed: &str, offset: u32) -> Result<(), SourceError> {
    let at = |span: naga::Span| {
        span.location(composed)
            .line_number
            .checked_sub(offset)
            .filter(|line| *line > 0)
            .map(|line| (line, span.location(composed).line_position))
    };
    for (handle, global) in module.global_variables.iter() {
        let Some(at) = at(module.global_variables.get_span(handle)) else {
            continue;
        };
        let name = global.name.clone().unwrap_or_default();
        let lower = name.to_lowercase();
        let hint = GLSL_NAMES
            .iter()
            .find(|(glsl, _)| lower.contains(glsl))
            .map(|(_, contract)| format!(" (`{name}` is `{contract}`)"))
            .unwrap_or_default();
        return Err(SourceError {
            at: Some(at),
            message: format!(
                "`var {name}` is a global or a binding, which an exercise file has none of: the inputs come in Fragment, Light and Material{hint}"
            ),
        });
    }
    if let Some(entry) = module.entry_points.first() {
        // The attribute's line in the student's file.
        let line = composed
            .lines()
            .enumerate()
            .skip(offset as usize)
            .find(|(_, l)| {
                ["@vertex", "@fragment", "@compute"]
                    .iter()
                    .any(|a| l.contains(a))
            })
            .map(|(i, l)| (i as u32 + 1 - offset, l.find('@').unwrap_or(0) as u32 + 1));
        return Err(SourceError {
            at: line,
            message: format!(
                "`fn {}` is an entry point (@vertex, @fragment or @compute): the app writes the shader's entry points, an exercise file defines its function and helpers only",
                entry.name
            ),
        });
    }
    if let Some((_, over)) = module.overrides.iter().next() {
        let line = composed
            .lines()
            .enumerate()
            .skip(offset as usize)
            .find(|(_, l)| l.trim_start().starts_with("override"))
            .map(|(i, l)| (i as u32 + 1 - offset, l.find('o').unwrap_or(0) as u32 + 1));
        return Err(SourceError {
            at: line,
            message: format!(
                "`override {}` is a pipeline constant, which an exercise file has none of: use `const`",
                over.name.clone().unwrap_or_default()
            ),
        });
    }
    Ok(())
}

/// The name of the probe shader's entry point.
pub const PROBE_ENTRY: &str = "phong_lab_probe_main";

/// The probe shader (labs.md §11): the contract with the probes' `texel`, the student's file
/// (its lines as they are), and a compute entry point that calls the student's `stage` function
/// on every input of a storage buffer (eleven `vec4`s each, see `probe::ProbeInput::to_gpu`)
/// and writes each answer to another. Validated here, so an error is in the student's lines.
pub fn probe_source(source: &str, stage: StudentStage) -> Result<String, SourceError> {
    let prelude = probe_prelude();
    let offset = prelude.lines().count() as u32;
    let function = stage.function();
    let entry = format!(
        "
@group(0) @binding(0) var<storage, read> phong_lab_probe_in: array<vec4<f32>>;
@group(0) @binding(1) var<storage, read_write> phong_lab_probe_out: array<vec4<f32>>;

@compute @workgroup_size(1)
fn {PROBE_ENTRY}(@builtin(global_invocation_id) id: vec3<u32>) {{
    let b = id.x * 11u;
    let fragment = Fragment(phong_lab_probe_in[b].xyz, phong_lab_probe_in[b + 1u].xyz,
        phong_lab_probe_in[b + 2u].xyz, phong_lab_probe_in[b + 3u].xy);
    let light = Light(phong_lab_probe_in[b + 4u].xyz, phong_lab_probe_in[b + 5u].xyz,
        phong_lab_probe_in[b + 6u].xyz, phong_lab_probe_in[b + 7u].xyz,
        phong_lab_probe_in[b + 8u].x, phong_lab_probe_in[b + 8u].y);
    let m = phong_lab_probe_in[b + 10u];
    let material = Material(phong_lab_probe_in[b + 9u].xyz, m.x, m.y, m.z, m.w);
    phong_lab_probe_out[id.x] = vec4({function}(fragment, light, material), 0.0);
}}
"
    );
    let mut student = without_imports(source);
    if !student.ends_with('\n') {
        student.push('\n');
    }
    let composed = prelude + &student + &entry;
    // The probe's own entry point is not the student's: say why the student's function
    // cannot run there (the deepest cause).
    let deepest = |error: &naga::valid::ValidationError| {
        let mut cause: &dyn std::error::Error = error;
        while let Some(deeper) = cause.source() {
            cause = deeper;
        }
        format!("`{function}` cannot run on the GPU: {cause}")
    };
    parse_and_validate(
        &composed,
        offset,
        naga::valid::Capabilities::default(),
        &deepest,
    )?;
    Ok(composed)
}

/// The student's source after the probes' contract (their `texel` included), parsed and
/// validated: the module the repair search runs on the CPU ([`super::interpret`]).
pub fn probe_module(source: &str) -> Result<naga::Module, SourceError> {
    check_imports(source)?;
    let prelude = probe_prelude();
    let offset = prelude.lines().count() as u32;
    let composed = prelude + &without_imports(source);
    let capabilities = naga::valid::Capabilities::default();
    parse_and_validate(&composed, offset, capabilities, &|e| e.to_string())
}

/// `composed` parsed and validated by naga, an error in the student's lines (those after the
/// first `offset`), a validation error said by `say`.
fn parse_and_validate(
    composed: &str,
    offset: u32,
    capabilities: naga::valid::Capabilities,
    say: &dyn Fn(&naga::valid::ValidationError) -> String,
) -> Result<naga::Module, SourceError> {
    let at = |location: Option<naga::SourceLocation>| {
        location
            .filter(|l| l.line_number > offset)
            .map(|l| (l.line_number - offset, l.line_position))
    };
    let module = naga::front::wgsl::parse_str(composed).map_err(|error| SourceError {
        at: at(error.location(composed)),
        message: error.message().to_string(),
    })?;
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), capabilities)
        .validate(&module)
        .map_err(|error| SourceError {
            at: at(error.location(composed)),
            message: say(error.as_inner()),
        })?;
    Ok(module)
}

/// The contract's structs with the probes' `texel` (a known picture, no texture bound).
fn probe_prelude() -> String {
    let source = std::str::from_utf8(EXERCISE.source()).expect("the contract is UTF-8");
    let mut out = String::new();
    for line in source.lines() {
        if line.trim() == "#ifdef TEXTURED" {
            break;
        }
        if !line.trim_start().starts_with("#define_import_path") {
            out += line;
            out.push('\n');
        }
    }
    out += &format!(
        "fn texel(uv: vec2<f32>) -> vec3<f32> {{ return {}; }}\n",
        super::probe::PROBE_TEXEL_WGSL
    );
    out
}

fn check_signature(module: &naga::Module, stage: StudentStage) -> Result<(), SourceError> {
    let name = stage.function();
    let wanted =
        format!("`fn {name}(fragment: Fragment, light: Light, material: Material) -> vec3<f32>`");
    let other = match stage {
        StudentStage::Fragment => StudentStage::Vertex,
        StudentStage::Vertex => StudentStage::Fragment,
    };
    let find = |n: &str| {
        module
            .functions
            .iter()
            .find(|(_, f)| f.name.as_deref() == Some(n))
    };
    let Some((_, function)) = find(name) else {
        let message = match find(other.function()) {
            Some(_) => format!(
                "defines `{}` where this exercise asks for {wanted}",
                other.function()
            ),
            None => format!("defines no {wanted}"),
        };
        return Err(SourceError { at: None, message });
    };
    let type_name = |ty: naga::Handle<naga::Type>| module.types[ty].name.clone();
    let arguments: Vec<Option<String>> =
        function.arguments.iter().map(|a| type_name(a.ty)).collect();
    let expected = ["Fragment", "Light", "Material"].map(|n| Some(n.to_string()));
    let returns_vec3 = function.result.as_ref().is_some_and(|r| {
        matches!(
            module.types[r.ty].inner,
            naga::TypeInner::Vector {
                size: naga::VectorSize::Tri,
                scalar: naga::Scalar::F32
            }
        )
    });
    if arguments != expected || !returns_vec3 {
        return Err(SourceError {
            at: None,
            message: format!("`{name}` must be {wanted}"),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const RIGHT: &str = "#import phong_lab::exercise::{Fragment, Light, Material, texel}\n\
        \n\
        fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {\n\
        \x20   return material.ka * light.ambient * material.color;\n\
        }\n";

    #[test]
    fn a_right_file_passes_and_errors_are_in_the_students_lines() {
        assert_eq!(check_source(RIGHT, StudentStage::Fragment), Ok(()));
        let typo = RIGHT.replace("material.ka *", "material.kaa *");
        let error = check_source(&typo, StudentStage::Fragment).unwrap_err();
        assert_eq!(error.at.map(|(line, _)| line), Some(4), "{error:?}");
        let syntax = RIGHT.replace("return", "retrun");
        let error = check_source(&syntax, StudentStage::Fragment).unwrap_err();
        assert_eq!(error.at.map(|(line, _)| line), Some(4), "{error:?}");
        assert!(
            error.line("04-x.wgsl").starts_with("04-x.wgsl:4:"),
            "{error:?}"
        );
    }

    #[test]
    fn the_wrong_function_or_none_is_named() {
        let error = check_source(RIGHT, StudentStage::Vertex).unwrap_err();
        assert!(error.message.contains("defines `shade` where"), "{error:?}");
        let none = "fn other() -> f32 { return 1.0; }\n";
        let error = check_source(none, StudentStage::Fragment).unwrap_err();
        assert!(
            error.message.starts_with("defines no `fn shade("),
            "{error:?}"
        );
        let wrong = "#import phong_lab::exercise::Fragment\nfn shade(f: Fragment) -> vec3<f32> { return vec3(1.0); }\n";
        let error = check_source(wrong, StudentStage::Fragment).unwrap_err();
        assert!(error.message.contains("must be"), "{error:?}");
    }

    /// An import the app's composer would refuse on the GPU is refused here, at its line.
    #[test]
    fn only_the_contracts_import_is_taken() {
        for good in [
            "#import phong_lab::exercise::{Fragment, Light, Material, texel}",
            "#import phong_lab::exercise::{Fragment, Light, Material,}",
            "#import phong_lab::exercise::{\n    Fragment,\n    Light,\n    Material,\n}",
            "#import phong_lab::exercise::Fragment",
        ] {
            assert_eq!(check_imports(good), Ok(()), "{good}");
        }
        for bad in [
            "#import phong_lab::exercise::{Fragment, Light Material, texel}",
            "#import phong_lab::exercise::{Fragment, Lights}",
            "#import bevy_pbr::mesh_view_bindings::view",
            "#import phong_lab::exercise::{Fragment",
        ] {
            let source = format!("// mine\n{bad}\n");
            let error = check_imports(&source).unwrap_err();
            assert_eq!(error.at, Some((2, 1)), "{bad}");
        }
    }

    #[test]
    fn a_multi_line_import_keeps_the_line_numbers() {
        let source = "#import phong_lab::exercise::{\n    Fragment,\n    Light,\n    Material,\n}\nfn shade(f: Fragment, l: Light, m: Material) -> vec3<f32> {\n    return nope;\n}\n";
        let error = check_source(source, StudentStage::Fragment).unwrap_err();
        assert_eq!(error.at.map(|(line, _)| line), Some(7), "{error:?}");
    }
}
