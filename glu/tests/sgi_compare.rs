//! Our libGLU against SGI's (the system libGLU.so.1, which Debian builds
//! from SGI's code): `tests/sgi/record.c` is a stand-in libGL that records
//! every GL call GLU makes (vertices, normals and texture coordinates as bit
//! patterns, texture images as bytes) and prints GLU's results; it runs the
//! same scenario once over each libGLU and the two transcripts must be equal
//! line for line.
//!
//! SGI's libGLU must be installed: without it the comparison cannot be made,
//! and the tests fail rather than pass without comparing.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

const SGI_CANDIDATES: &[&str] = &[
    "/usr/lib/x86_64-linux-gnu/libGLU.so.1",
    "/usr/lib/aarch64-linux-gnu/libGLU.so.1",
    "/usr/lib64/libGLU.so.1",
    "/usr/lib/libGLU.so.1",
];

fn sgi_glu() -> PathBuf {
    SGI_CANDIDATES.iter().map(PathBuf::from).find(|p| p.exists()).unwrap_or_else(|| {
        panic!("SGI's libGLU.so.1 is not installed (looked in {SGI_CANDIDATES:?}): install libglu1-mesa to compare")
    })
}

/// The libGLU.so cargo built for this test run, next to the test binary.
fn our_glu() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    for dir in [deps, deps.parent().unwrap()] {
        let p = dir.join("libGLU.so");
        if p.exists() {
            return p;
        }
    }
    panic!("libGLU.so not found next to {}", exe.display());
}

fn recorder() -> &'static Path {
    static BUILT: OnceLock<PathBuf> = OnceLock::new();
    BUILT.get_or_init(|| {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("glu-record");
        let status = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
            .args(["-std=gnu99", "-O1", "-Wall", "-Werror", "-rdynamic"])
            .arg(format!("-I{}", root.join("../include").display()))
            .arg(root.join("tests/sgi/record.c"))
            .arg("-o")
            .arg(&out)
            .arg("-lm")
            .status()
            .expect("run the C compiler");
        assert!(status.success(), "compiling tests/sgi/record.c failed");
        out
    })
}

fn transcript(glu: &Path, scenario: &str) -> String {
    let out = Command::new(recorder()).arg(glu).arg(scenario).output().expect("run the recorder");
    assert!(
        out.status.success(),
        "recorder over {} ({scenario}) failed: {}",
        glu.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("text transcript")
}

/// Runs a scenario over both libraries and reports the first differences.
fn compare(scenario: &str) {
    let sgi = transcript(&sgi_glu(), scenario);
    let ours = transcript(&our_glu(), scenario);
    let (a, b): (Vec<&str>, Vec<&str>) = (sgi.lines().collect(), ours.lines().collect());
    assert!(a.len() > 10, "{scenario}: SGI's transcript is too short to mean anything");
    let mut report = String::new();
    let mut differing = 0;
    let mut context = "";
    for i in 0..a.len().max(b.len()) {
        let (x, y) = (a.get(i).copied().unwrap_or("<end>"), b.get(i).copied().unwrap_or("<end>"));
        if !x.starts_with("  ") && x == y {
            context = x;
        }
        if x != y {
            differing += 1;
            if differing <= 6 {
                report += &format!("line {}: (after `{context}`)\n  sgi:  {x:.160}\n  ours: {y:.160}\n", i + 1);
            }
        }
    }
    assert!(differing == 0, "{scenario}: {differing} of {} lines differ from SGI's GLU\n{report}", a.len());
}

#[test]
fn quadric_vertices_normals_and_texture_coordinates_match_sgi() {
    compare("quadrics");
}

#[test]
fn scale_image_matches_sgi_byte_for_byte() {
    compare("scale");
}

#[test]
fn build_2d_mipmaps_matches_sgi() {
    compare("build2d");
}

#[test]
fn build_1d_mipmaps_matches_sgi() {
    compare("build1d");
}

#[test]
fn build_mipmap_levels_matches_sgi() {
    compare("levels");
}

#[test]
fn build_3d_mipmaps_matches_sgi() {
    compare("build3d");
}

/// Bad arguments to our GLU (not to SGI's, which crashes on a null image):
/// each call returns the GLU error, nothing crashes or allocates the world.
#[test]
fn mipmap_and_scaling_errors_are_reported_not_crashed() {
    let out = transcript(&our_glu(), "abuse");
    let expected = [
        "null 100901 100901 100901 100901 100901",
        "huge 100902 100902 100902 100902",
        "negative 100901 100901 100901",
        "enums 100900 100900 100904",
    ];
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines, expected, "our GLU's answers to bad arguments");
}

/// Tessellation where SGI's output is defined by its fast path: single
/// convex contours (both orientations, every winding rule, user and computed
/// normals, four planes, boundary-only), degenerate contours, huge
/// coordinates, the _DATA callbacks, and every error sequence (calls out of
/// order, bad enums and values, gluDeleteTess inside a contour).
#[test]
fn tessellation_fan_path_and_errors_match_sgi() {
    compare("tess");
}

/// Null tessellators, null coordinates and value pointers are ignored (SGI's
/// GLU would crash), and a vertex callback may start and finish another
/// polygon on the same tessellator: the nested polygon comes out whole, in
/// the middle of the outer one.
#[test]
fn tessellator_abuse_is_survived() {
    let out = transcript(&our_glu(), "tess_abuse");
    let expected = [
        "null tess 5", "begin 0x4", "  vertex 0 depth 0", "begin 0x4", "  vertex 3 depth 1", "  vertex 4 depth 2",
        "  vertex 5 depth 3", "end", "  vertex 1 depth 4", "  vertex 2 depth 5", "end", "reentered",
    ];
    assert_eq!(out.lines().collect::<Vec<_>>(), expected);
}
