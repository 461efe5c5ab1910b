//! Every exported GL entry point, called with bad arguments, with and without
//! a context, inside and outside glBegin/glEnd.
//!
//! The calls are generated from `scripts/gl-api.txt`, the table the headers
//! come from, so "every" stays true as entry points are added: one C function
//! per prototype, switching over the scenarios of `tests/robust/entry_points.h`
//! (bad enums, negative and zero sizes, NULL pointers, NaN, ±Inf, 1e±30,
//! denormals, integer extremes) with argument values chosen from the
//! parameter types, and from `tests/robust/valid-args.txt` where a valid call
//! needs particular enums. `tests/robust/entry_points.c` drives them: it loads
//! the cdylib cargo built for this test with dlopen, looks up each entry point
//! with dlsym, runs each in its own forked child (a crash or hang fails that
//! entry point and the run goes on) and checks the GL error the spec names,
//! that nothing is drawn by commands that do not draw, that drawing commands
//! leave only colours they can produce and depth within 24 bits, that nothing
//! is written to stderr (a caught Rust panic still prints there), and that
//! without a context nothing happens at all. See that file for the details.
//!
//! Entry points still stubbed in `src/ffi/stubs.rs` are called in every
//! scenario too (no crash, nothing drawn) but their GL errors cannot be
//! checked yet; the summary line counts them. Once an engineer implements
//! one, its error checks start to apply with no change here.
//!
//! `FIXEDGL_ENTRY=<part of a name>` runs only the matching entry points.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

/// One parameter of a prototype.
#[derive(Debug, Clone)]
struct Param {
    ty: String,
}

#[derive(Debug, Clone)]
struct Proto {
    ret: String,
    name: String,
    params: Vec<Param>,
}

/// A line of valid-args.txt.
#[derive(Debug, Clone)]
struct ValidCall {
    args: Vec<String>,
    /// `?`: the call may fail for the state it meets.
    may_fail: bool,
    /// `-`: exempt from the negative-size check.
    no_size_check: bool,
}

// Scenario numbers, as in entry_points.h.
const S_BENIGN: usize = 0;
const S_BAD_ENUM: usize = 1;
const S_NEG_SIZE: usize = 2;
const S_ZERO_SIZE: usize = 3;
const S_NULL: usize = 4;
const S_NAN: usize = 5;
const S_PINF: usize = 6;
const S_NINF: usize = 7;
const S_HUGE: usize = 8;
const S_NHUGE: usize = 9;
const S_TINY: usize = 10;
const S_IMAX: usize = 11;
const S_IMIN: usize = 12;

fn parse_api(text: &str) -> (Vec<Proto>, Vec<Proto>) {
    let mut gl = Vec::new();
    let mut osmesa = Vec::new();
    let mut in_osmesa = false;
    for line in text.lines().map(str::trim) {
        if let Some(section) = line.strip_prefix('@') {
            in_osmesa = section.split_whitespace().any(|w| w == "osmesa");
            continue;
        }
        if line.starts_with('#') || line.starts_with("--") || !line.ends_with(')') {
            continue;
        }
        let Some(open) = line.find('(') else { continue };
        let head = &line[..open];
        let Some(name_start) = head.rfind(|c: char| !(c.is_alphanumeric() || c == '_')) else { continue };
        let name = head[name_start + 1..].to_string();
        let ret = head[..name_start + 1].trim().to_string();
        let inner = &line[open + 1..line.len() - 1];
        let params = inner
            .split(',')
            .map(str::trim)
            .filter(|p| !p.is_empty() && *p != "void")
            .map(|p| {
                let cut = p.rfind(|c: char| !(c.is_alphanumeric() || c == '_')).expect("a typed parameter");
                Param { ty: p[..cut + 1].trim().to_string() }
            })
            .collect();
        let proto = Proto { ret, name, params };
        if in_osmesa {
            osmesa.push(proto);
        } else {
            gl.push(proto);
        }
    }
    (gl, osmesa)
}

fn parse_valid_args(text: &str) -> BTreeMap<String, ValidCall> {
    let mut map = BTreeMap::new();
    for line in text.lines().map(str::trim) {
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let (may_fail, no_size_check, call) = match line.as_bytes()[0] {
            b'?' => (true, false, line[1..].trim()),
            b'-' => (true, true, line[1..].trim()),
            _ => (false, false, line),
        };
        let open = call.find('(').unwrap_or_else(|| panic!("valid-args.txt: not a call: {line}"));
        let name = call[..open].trim().to_string();
        let inner = call[open + 1..].strip_suffix(')').unwrap_or_else(|| panic!("valid-args.txt: {line}"));
        let args = inner.split(',').map(|a| a.trim().to_string()).filter(|a| !a.is_empty()).collect();
        assert!(map.insert(name.clone(), ValidCall { args, may_fail, no_size_check }).is_none(), "{name} twice");
    }
    map
}

/// The entry points `src/ffi/stubs.rs` exports as do-nothing stubs.
fn stub_names(text: &str) -> BTreeSet<String> {
    text.lines()
        .filter_map(|l| l.trim().strip_prefix("pub extern \"C\" fn "))
        .filter_map(|rest| rest.split('(').next())
        .map(str::to_string)
        .collect()
}

/// GL 2.1 §2.6.3: the only commands allowed between glBegin and glEnd.
fn allowed_in_begin_end(name: &str) -> bool {
    let Some(rest) = name.strip_prefix("gl") else { return false };
    let strip_v = |s: &str| s.strip_suffix('v').map(str::to_string).unwrap_or(s.to_string());
    let base = strip_v(rest);
    let families: &[(&str, &[&str], &[&str])] = &[
        ("Vertex", &["2", "3", "4"], &["s", "i", "f", "d"]),
        ("Color", &["3", "4"], &["b", "s", "i", "f", "d", "ub", "us", "ui"]),
        ("SecondaryColor", &["3"], &["b", "s", "i", "f", "d", "ub", "us", "ui"]),
        ("Index", &[""], &["s", "i", "f", "d", "ub"]),
        ("Normal", &["3"], &["b", "s", "i", "f", "d"]),
        ("TexCoord", &["1", "2", "3", "4"], &["s", "i", "f", "d"]),
        ("MultiTexCoord", &["1", "2", "3", "4"], &["s", "i", "f", "d"]),
        ("FogCoord", &[""], &["f", "d"]),
        ("EvalCoord", &["1", "2"], &["f", "d"]),
    ];
    for (family, counts, types) in families {
        for n in *counts {
            for t in *types {
                if base == format!("{family}{n}{t}") {
                    return true;
                }
            }
        }
    }
    matches!(
        rest,
        "ArrayElement" | "EvalPoint1" | "EvalPoint2" | "Materialf" | "Materiali" | "Materialfv" | "Materialiv"
            | "CallList" | "CallLists" | "EdgeFlag" | "EdgeFlagv" | "End"
    )
}

/// The optional imaging subset of GL 1.2 (colour tables, convolution,
/// histogram, minmax); glBlendColor and glBlendEquation are core since 1.4.
fn imaging_subset(name: &str) -> bool {
    ["ColorTable", "ColorSubTable", "Convolution", "SeparableFilter", "Histogram", "Minmax"]
        .iter()
        .any(|part| name.contains(part))
}

/// Commands that may legitimately change the framebuffer outside glBegin/glEnd.
fn draws(name: &str) -> bool {
    let rest = name.strip_prefix("gl").unwrap_or(name);
    rest == "Clear"
        || rest.starts_with("Rect")
        || matches!(
            rest,
            "DrawPixels" | "CopyPixels" | "Bitmap" | "Accum" | "EvalMesh1" | "EvalMesh2" | "DrawArrays"
                | "DrawElements" | "DrawRangeElements" | "MultiDrawArrays" | "MultiDrawElements"
        )
}

#[derive(PartialEq, Clone, Copy)]
enum Kind {
    Enum,
    Bool,
    Bitfield,
    Sizei,
    Int { min: &'static str, max: &'static str },
    Float,
    Double,
    PtrIn(&'static str),
    PtrOut,
}

fn kind(ty: &str) -> Kind {
    if ty.contains('*') {
        if !ty.starts_with("const") {
            return Kind::PtrOut;
        }
        let elem = ty.trim_start_matches("const").trim();
        let buffer = if elem.contains("*const") {
            "in_ptrs"
        } else {
            match elem.trim_end_matches('*').trim() {
                "GLfloat" | "GLclampf" => "in_f",
                "GLdouble" | "GLclampd" => "in_d",
                "GLint" => "in_i",
                "GLuint" => "in_ui",
                "GLshort" => "in_s",
                "GLushort" => "in_us",
                "GLbyte" => "in_b",
                "GLboolean" => "in_bool",
                "GLsizei" => "in_sizei",
                "GLubyte" | "GLvoid" | "void" | "char" => "in_ub",
                other => panic!("no input array for pointer type {other}"),
            }
        };
        return Kind::PtrIn(buffer);
    }
    match ty {
        "GLenum" => Kind::Enum,
        "GLboolean" => Kind::Bool,
        "GLbitfield" => Kind::Bitfield,
        "GLsizei" => Kind::Sizei,
        "GLbyte" => Kind::Int { min: "INT8_MIN", max: "INT8_MAX" },
        "GLshort" => Kind::Int { min: "INT16_MIN", max: "INT16_MAX" },
        "GLint" => Kind::Int { min: "INT32_MIN", max: "INT32_MAX" },
        "GLubyte" => Kind::Int { min: "0", max: "UINT8_MAX" },
        "GLushort" => Kind::Int { min: "0", max: "UINT16_MAX" },
        "GLuint" => Kind::Int { min: "0", max: "UINT32_MAX" },
        "GLfloat" | "GLclampf" => Kind::Float,
        "GLdouble" | "GLclampd" => Kind::Double,
        other => panic!("no argument rule for parameter type {other}"),
    }
}

fn float_value(s: usize, double: bool) -> Option<&'static str> {
    Some(match (s, double) {
        (S_NAN, _) => "NAN",
        (S_PINF, _) => "INFINITY",
        (S_NINF, _) => "-INFINITY",
        (S_HUGE, false) => "1e30f",
        (S_HUGE, true) => "1e300",
        (S_NHUGE, false) => "-1e30f",
        (S_NHUGE, true) => "-1e300",
        (S_TINY, false) => "1e-40f",
        (S_TINY, true) => "1e-310",
        _ => return None,
    })
}

/// The C expression for one argument in one scenario.
fn argument(ty: &str, s: usize, valid: Option<&str>) -> String {
    let valid = valid.filter(|v| *v != "_");
    let or = |default: &str| valid.unwrap_or(default).to_string();
    match kind(ty) {
        Kind::PtrIn(buffer) => {
            if s == S_NULL {
                "0".into()
            } else {
                format!("({ty}){buffer}")
            }
        }
        Kind::PtrOut => {
            if s == S_NULL {
                "0".into()
            } else {
                format!("({ty})out_buf")
            }
        }
        Kind::Enum => if s == S_BAD_ENUM { "0x7fff0000u".into() } else { or("0") },
        Kind::Bool => if s == S_IMAX { "255".into() } else { or("1") },
        Kind::Bitfield => match s {
            S_IMAX => "0xffffffffu".into(),
            S_IMIN => "0x80000000u".into(),
            _ => or("0"),
        },
        Kind::Sizei => match s {
            S_NEG_SIZE => "-1".into(),
            S_ZERO_SIZE => "0".into(),
            _ => or("1"),
        },
        Kind::Int { min, max } => match s {
            S_IMAX => max.into(),
            S_IMIN => min.into(),
            _ => or("1"),
        },
        Kind::Float => float_value(s, false).map(str::to_string).unwrap_or_else(|| or("0.5f")),
        Kind::Double => float_value(s, true).map(str::to_string).unwrap_or_else(|| or("0.5")),
    }
}

/// Which scenarios change anything for this prototype.
fn scenarios(p: &Proto) -> Vec<usize> {
    let kinds: Vec<Kind> = p.params.iter().map(|q| kind(&q.ty)).collect();
    let any = |f: &dyn Fn(&Kind) -> bool| kinds.iter().any(f);
    let has_float = any(&|k| {
        matches!(k, Kind::Float | Kind::Double | Kind::PtrIn("in_f") | Kind::PtrIn("in_d") | Kind::PtrIn("in_ptrs"))
    });
    let has_int = any(&|k| {
        matches!(k, Kind::Int { .. } | Kind::Bool | Kind::Bitfield)
            || matches!(k, Kind::PtrIn(b) if *b != "in_f" && *b != "in_d")
    });
    let mut list = vec![S_BENIGN];
    if any(&|k| *k == Kind::Enum) {
        list.push(S_BAD_ENUM);
    }
    if any(&|k| *k == Kind::Sizei) {
        list.extend([S_NEG_SIZE, S_ZERO_SIZE]);
    }
    if any(&|k| matches!(k, Kind::PtrIn(_) | Kind::PtrOut)) {
        list.push(S_NULL);
    }
    if has_float {
        list.extend([S_NAN, S_PINF, S_NINF, S_HUGE, S_NHUGE, S_TINY]);
    }
    if has_int {
        list.extend([S_IMAX, S_IMIN]);
    }
    list
}

/// The C file of calls: one function and one table row per GL prototype.
fn generate(protos: &[Proto], stubs: &BTreeSet<String>, valid: &BTreeMap<String, ValidCall>) -> String {
    let mut c = String::from("/* Generated by tests/every_entry_point.rs from scripts/gl-api.txt. */\n");
    c += "#include \"entry_points.h\"\n#include <math.h>\n#include <stdint.h>\n\n";
    for (i, p) in protos.iter().enumerate() {
        let types: Vec<&str> = p.params.iter().map(|q| q.ty.as_str()).collect();
        let types = if types.is_empty() { "void".to_string() } else { types.join(", ") };
        let _ = writeln!(c, "typedef {} (*t{i})({types});", p.ret);
        let _ = writeln!(c, "static void c{i}(void *sym, int s) {{\n    t{i} f = (t{i})sym;\n    switch (s) {{");
        let v = valid.get(&p.name);
        for s in scenarios(p) {
            let args: Vec<String> = p
                .params
                .iter()
                .enumerate()
                .map(|(k, q)| argument(&q.ty, s, v.map(|v| v.args[k].as_str())))
                .collect();
            let _ = writeln!(c, "    case {s}: (void)f({}); break;", args.join(", "));
        }
        c += "    }\n}\n";
    }
    c += "struct entry entries[] = {\n";
    for (i, p) in protos.iter().enumerate() {
        let mask: u32 = scenarios(p).iter().map(|s| 1u32 << s).sum();
        let has_enum = p.params.iter().any(|q| kind(&q.ty) == Kind::Enum);
        let has_sizei = p.params.iter().any(|q| kind(&q.ty) == Kind::Sizei);
        let v = valid.get(&p.name);
        // No error is required of a valid call that is not marked `?`/`-`, and,
        // between glBegin/glEnd, of an allowed command that takes no GLenum.
        let check_no_error = v.map_or(!has_enum, |v| !v.may_fail);
        // Negative sizes must give INVALID_VALUE when every other argument is
        // valid: no GLenum, or valid ones from a line not marked `-`.
        let check_negative_size = has_sizei && v.map_or(!has_enum, |v| !v.no_size_check);
        let _ = writeln!(
            c,
            "    {{\"{}\", 0, {mask}u, {}, {}, {}, {}, {}, {}, c{i}}},",
            p.name,
            !stubs.contains(&p.name) as u8,
            allowed_in_begin_end(&p.name) as u8,
            draws(&p.name) as u8,
            check_no_error as u8,
            check_negative_size as u8,
            imaging_subset(&p.name) as u8,
        );
    }
    let _ = writeln!(c, "}};\nconst int entry_count = {};", protos.len());
    c
}

struct Layout {
    repo: PathBuf,
    lib: PathBuf,
    build: PathBuf,
}

fn layout() -> Layout {
    let repo = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let exe = std::env::current_exe().expect("test executable");
    let deps = exe.parent().expect("<target>/<profile>/deps");
    Layout {
        lib: deps.join("libfixedgl.so"),
        build: deps.parent().expect("<target>/<profile>").join("every_entry_point"),
        repo,
    }
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Checks the tables against the API, generates the calls and compiles the driver.
fn build_driver(l: &Layout, dir: &Path) -> (PathBuf, usize) {
    let (gl, osmesa) = parse_api(&read(&l.repo.join("scripts/gl-api.txt")));
    let stubs = stub_names(&read(&l.repo.join("src/ffi/stubs.rs")));
    let valid = parse_valid_args(&read(&l.repo.join("tests/robust/valid-args.txt")));
    let driver = l.repo.join("tests/robust/entry_points.c");

    // The tables must fit the API: every valid call names a prototype with
    // that many arguments; every entry point taking a GLenum and a GLsizei
    // has valid enums for the negative-size check; every OSMesa entry point
    // has its hand-written case in the driver.
    let mut problems = Vec::new();
    for (name, call) in &valid {
        match gl.iter().find(|p| &p.name == name) {
            None => problems.push(format!("valid-args.txt: {name} is not in scripts/gl-api.txt")),
            Some(p) if p.params.len() != call.args.len() => problems.push(format!(
                "valid-args.txt: {name} takes {} arguments, the line has {}",
                p.params.len(),
                call.args.len()
            )),
            Some(_) => {}
        }
    }
    for p in &gl {
        let kinds: Vec<Kind> = p.params.iter().map(|q| kind(&q.ty)).collect();
        if kinds.contains(&Kind::Enum) && kinds.contains(&Kind::Sizei) && !valid.contains_key(&p.name) {
            problems.push(format!(
                "{} takes a GLenum and a GLsizei: give it a valid call in tests/robust/valid-args.txt",
                p.name
            ));
        }
    }
    let driver_text = read(&driver);
    for p in &osmesa {
        let short = p.name.trim_start_matches("OSMesa");
        if !driver_text.contains(&format!("\"{}\"", p.name)) || !driver_text.contains(&format!("p_{short}(")) {
            problems.push(format!("{} has no hand-written case in tests/robust/entry_points.c", p.name));
        }
    }
    assert!(problems.is_empty(), "\n{}", problems.join("\n"));

    std::fs::create_dir_all(dir).expect("build folder");
    let calls = dir.join("calls.c");
    std::fs::write(&calls, generate(&gl, &stubs, &valid)).expect("write calls.c");
    let program = dir.join("entry_points");
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let out = Command::new(&cc)
        .args(["-std=c11", "-O1", "-g", "-Wall", "-Wno-unused-result"])
        .arg("-I")
        .arg(l.repo.join("include"))
        .arg("-I")
        .arg(l.repo.join("tests/robust"))
        .arg(&driver)
        .arg(&calls)
        .args(["-ldl", "-lm", "-o"])
        .arg(&program)
        .output()
        .expect("run the C compiler");
    assert!(out.status.success(), "compiling the entry-point driver failed:\n{}", String::from_utf8_lossy(&out.stderr));
    (program, gl.len())
}

/// What one run of the driver printed.
struct DriverRun {
    failures: Vec<String>,
    summary: String,
    calls: u64,
    success: bool,
    stderr: String,
}

fn run_driver(program: &Path, args: &[&std::ffi::OsStr], report: &Path) -> DriverRun {
    let out = Command::new(program).args(args).output().expect("run the entry-point driver");
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    std::fs::write(report, stdout.as_bytes()).expect("write report");
    DriverRun {
        failures: stdout
            .lines()
            .filter(|l| l.starts_with("FAIL") || l.starts_with("STDERR"))
            .map(str::to_string)
            .collect(),
        summary: stdout.lines().find(|l| l.starts_with("SUMMARY")).unwrap_or("(no summary line)").to_string(),
        calls: stdout.lines().filter_map(|l| l.strip_prefix("CALLS ")).filter_map(|n| n.trim().parse::<u64>().ok()).sum(),
        success: out.status.success(),
        stderr: String::from_utf8_lossy(&out.stderr).to_string(),
    }
}

#[test]
fn every_entry_point_survives_bad_arguments() {
    let l = layout();
    assert!(l.lib.exists(), "{} is missing (cargo builds the cdylib next to the test)", l.lib.display());
    let (program, prototypes) = build_driver(&l, &l.build.join("fixedgl"));
    let filter = std::env::var("FIXEDGL_ENTRY").ok().filter(|f| !f.is_empty());
    let mut args = vec![l.lib.as_os_str()];
    if let Some(f) = &filter {
        args.push(std::ffi::OsStr::new(f.as_str()));
    }
    let report = l.build.join("fixedgl/report.txt");
    let run = run_driver(&program, &args, &report);
    eprintln!("{} calls={}", run.summary, run.calls);
    assert!(
        run.failures.is_empty() && run.success,
        "\n{} problem(s) (full output in {}):\n{}\n{}\n{}",
        run.failures.len(),
        report.display(),
        run.failures.iter().take(200).cloned().collect::<Vec<_>>().join("\n"),
        run.summary,
        run.stderr,
    );
    if filter.is_none() {
        let ran: usize = run
            .summary
            .split_whitespace()
            .find_map(|w| w.strip_prefix("ran="))
            .and_then(|n| n.parse().ok())
            .expect("ran= in the summary");
        assert_eq!(ran, prototypes, "every GL entry point of scripts/gl-api.txt runs");
    }
}

/// The expectations themselves, checked against Mesa's libOSMesa: every
/// error check, with every entry point counted as implemented, must hold for
/// Mesa too, except where Mesa is known to be more lenient than the spec
/// (listed here). Without libOSMesa this warns, and fails on CI.
#[test]
fn expectations_hold_for_mesa() {
    /// Mesa does not check glMultiTexCoord's target (GL says INVALID_ENUM).
    const MESA_LENIENCY: &[(&str, &str)] = &[("glMultiTexCoord", "bad-enum")];
    let l = layout();
    let mesa = ["/usr/lib/x86_64-linux-gnu/libOSMesa.so.8", "/usr/lib64/libOSMesa.so.8", "/usr/lib/libOSMesa.so.8"]
        .into_iter()
        .map(PathBuf::from)
        .find(|p| p.exists());
    let Some(mesa) = mesa else {
        let message = "libOSMesa.so.8 not found: the entry-point expectations were NOT checked against Mesa";
        assert!(std::env::var_os("CI").is_none(), "CI is set and {message}");
        eprintln!("!!!!!!!! WARNING: {message}");
        return;
    };
    let (program, _) = build_driver(&l, &l.build.join("mesa"));
    let report = l.build.join("mesa/report.txt");
    let run = run_driver(&program, &[std::ffi::OsStr::new("--mesa"), mesa.as_os_str()], &report);
    eprintln!("Mesa: {} calls={}", run.summary, run.calls);
    let unexpected: Vec<&String> = run
        .failures
        .iter()
        .filter(|f| !MESA_LENIENCY.iter().any(|(name, scenario)| f.contains(name) && f.contains(scenario)))
        .collect();
    assert!(run.summary.starts_with("SUMMARY"), "the driver did not finish on Mesa: {}", run.stderr);
    assert!(
        unexpected.is_empty(),
        "expectations that Mesa does not meet either (see {}):\n{}",
        report.display(),
        unexpected.iter().map(|s| s.as_str()).collect::<Vec<_>>().join("\n")
    );
}
