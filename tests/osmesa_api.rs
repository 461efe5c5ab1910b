//! The OSMesa context API, checked against Mesa's: `tests/c/osmesa_api.c`
//! prints what it observes, built once against fixedgl and once against
//! libOSMesa; the outputs must be the same line for line, except for the lines
//! listed in `MESA_DIFFERS`, where Mesa 22.3 is wrong or lenient and fixedgl's
//! own line is asserted instead. `tests/c/threads.c` renders from two threads
//! with two contexts at once.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Lines where fixedgl deliberately differs from Mesa, with fixedgl's line.
const MESA_DIFFERS: &[(&str, &str, &str)] = &[
    (
        "RGB:",
        "Mesa 22.3 writes OSMESA_RGB buffers with a wrong pixel stride",
        "RGB: |0000ff ff0000 0000ff 0000ff 0000ff 0000ff 0000ff 0000ff  |0000ff 0000ff 0000ff 0000ff 0000ff 0000ff 0000ff 0000ff  |0000ff 0000ff 0000ff 0000ff 0000ff 0000ff 0000ff 0000ff  |0000ff 0000ff 0000ff 0000ff 0000ff 0000ff 00ff00 0000ff ",
    ),
    ("BGR make current:", "Mesa 22.3 (gallium) refuses OSMESA_BGR buffers", "BGR make current: 1"),
    (
        "BGR:",
        "follows from the previous line",
        "BGR: |ff0000 0000ff ff0000 ff0000 ff0000 ff0000 ff0000 ff0000  |ff0000 ff0000 ff0000 ff0000 ff0000 ff0000 ff0000 ff0000  |ff0000 ff0000 ff0000 ff0000 ff0000 ff0000 ff0000 ff0000  |ff0000 ff0000 ff0000 ff0000 ff0000 ff0000 00ff00 ff0000 ",
    ),
    (
        "proc bogus found",
        "Mesa returns a no-op stub for unknown names; fixedgl returns NULL",
        "proc bogus found 0",
    ),
];

struct Dirs {
    repo: PathBuf,
    /// Holds libGL.so.1 → the fixedgl cdylib this test was built with.
    gl: PathBuf,
    out: PathBuf,
}

fn dirs() -> Dirs {
    let repo = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap().to_path_buf();
    let out = deps.parent().unwrap().join("osmesa-api");
    let gl = out.join("lib");
    std::fs::create_dir_all(&gl).unwrap();
    let link = gl.join("libGL.so.1");
    // Both tests make the same link, maybe at once: an existing one is fine.
    if std::fs::read_link(&link).ok() != Some(deps.join("libfixedgl.so")) {
        let _ = std::fs::remove_file(&link);
        if let Err(e) = std::os::unix::fs::symlink(deps.join("libfixedgl.so"), &link) {
            assert_eq!(e.kind(), std::io::ErrorKind::AlreadyExists, "link libGL.so.1: {e}");
        }
    }
    Dirs { repo, gl, out }
}

fn build(d: &Dirs, source: &str, mesa: bool) -> PathBuf {
    let name = Path::new(source).file_stem().unwrap().to_str().unwrap();
    let exe = d.out.join(format!("{name}-{}", if mesa { "mesa" } else { "fixedgl" }));
    let mut cc = Command::new("cc");
    cc.arg(d.repo.join(source)).arg("-o").arg(&exe);
    if mesa {
        cc.args(["-lOSMesa", "-lpthread"]);
    } else {
        let deps = d.gl.parent().unwrap().parent().unwrap().join("deps");
        cc.arg(format!("-I{}", d.repo.join("include").display()))
            .arg(format!("-L{}", deps.display()))
            .arg("-lfixedgl")
            .arg("-Wl,--disable-new-dtags")
            .arg(format!("-Wl,-rpath,{}", d.gl.display()))
            .arg("-lpthread");
    }
    let status = cc.status().expect("run cc");
    assert!(status.success(), "compiling {source} failed");
    exe
}

fn run(exe: &Path) -> String {
    let out = Command::new(exe).output().expect("run the program");
    assert!(out.status.success(), "{} failed: {}\n{}", exe.display(), out.status, String::from_utf8_lossy(&out.stdout));
    String::from_utf8(out.stdout).unwrap()
}

fn mesa_available() -> bool {
    let ok = Path::new("/usr/lib/x86_64-linux-gnu/libOSMesa.so").exists();
    if !ok {
        assert!(std::env::var_os("CI").is_none(), "libOSMesa (libosmesa6-dev) is required in CI");
        eprintln!("WARNING: libOSMesa missing: osmesa_api compares only fixedgl's own expected lines");
    }
    ok
}

#[test]
fn osmesa_api_behaves_as_mesas() {
    let d = dirs();
    let ours = run(&build(&d, "tests/c/osmesa_api.c", false));
    let ours: Vec<&str> = ours.lines().collect();
    for (prefix, _, expected) in MESA_DIFFERS {
        let line = ours.iter().find(|l| l.starts_with(prefix)).unwrap_or_else(|| panic!("no line {prefix}"));
        assert_eq!(line, expected, "fixedgl's {prefix} line");
    }
    assert_eq!(ours.last(), Some(&"done"));
    if !mesa_available() {
        return;
    }
    let theirs = run(&build(&d, "tests/c/osmesa_api.c", true));
    let theirs: Vec<&str> = theirs.lines().collect();
    assert_eq!(ours.len(), theirs.len(), "same number of observations");
    let mut compared = 0;
    for (a, b) in ours.iter().zip(&theirs) {
        if MESA_DIFFERS.iter().any(|(p, _, _)| a.starts_with(p)) {
            continue;
        }
        assert_eq!(a, b, "fixedgl vs Mesa");
        compared += 1;
    }
    eprintln!("osmesa_api: {compared} observations equal to Mesa's, {} known differences", MESA_DIFFERS.len());
}

#[test]
fn two_threads_render_with_two_contexts() {
    let d = dirs();
    let out = run(&build(&d, "tests/c/threads.c", false));
    assert!(out.contains("bad frames: 0 0"), "{out}");
}

/// fork() with a context: the child goes on rendering, whether the raster
/// worker was idle or still had a batch when the process forked (the child
/// has no worker thread of its own until it starts one).
#[test]
fn a_forked_child_goes_on_rendering() {
    let d = dirs();
    let out = run(&build(&d, "tests/c/fork.c", false));
    assert!(out.contains("ok"), "{out}");
}

/// Threads that exit with a context current, new threads that get their
/// stacks (and thread pointers) back, and a fork while another thread holds
/// a context: no thread reaches another's context (`src/ffi/current.rs`).
/// The program dlopen()s the library, so its thread-locals are allocated per
/// thread and freed at exit.
#[test]
fn threads_reach_only_their_own_context() {
    let d = dirs();
    let exe = d.out.join("current_threads");
    let status = Command::new("cc")
        .arg(d.repo.join("tests/c/current_threads.c"))
        .arg("-o")
        .arg(&exe)
        .args(["-lpthread", "-ldl"])
        .status()
        .expect("run cc");
    assert!(status.success(), "compiling tests/c/current_threads.c failed");
    let out = Command::new(&exe).arg(d.gl.join("libGL.so.1")).output().expect("run the program");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success() && stdout.contains("ok"), "{}: {}\n{stdout}", exe.display(), out.status);
}
