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

/// One polygon of the `tess_regions` scenario: its input contours and the
/// triangles a GLU drew (with their orientation).
struct Drawn {
    title: String,
    contours: Vec<Vec<[f64; 2]>>,
    triangles: Vec<[[f64; 2]; 3]>,
    loops: Vec<Vec<[f64; 2]>>,
}

fn parse_regions(text: &str) -> Vec<Drawn> {
    let mut cases: Vec<Drawn> = Vec::new();
    let mut mode = 0;
    let mut verts: Vec<[f64; 2]> = Vec::new();
    for line in text.lines() {
        let words: Vec<&str> = line.split(' ').collect();
        match words[0] {
            "==" => cases.push(Drawn { title: line.into(), contours: Vec::new(), triangles: Vec::new(), loops: Vec::new() }),
            "contour" => {
                let n: Vec<f64> = words[1..].iter().map(|w| w.parse().unwrap()).collect();
                cases.last_mut().unwrap().contours.push(n.chunks(2).map(|p| [p[0], p[1]]).collect());
            }
            "begin" => {
                mode = words[1].parse().unwrap();
                verts.clear();
            }
            "v" => verts.push([words[1].parse().unwrap(), words[2].parse().unwrap()]),
            "end" => {
                let case = cases.last_mut().unwrap();
                let tris = &mut case.triangles;
                match mode {
                    2 => case.loops.push(verts.clone()),
                    4 => tris.extend(verts.chunks(3).map(|c| [c[0], c[1], c[2]])),
                    5 => tris.extend((2..verts.len()).map(|i| {
                        if i % 2 == 0 { [verts[i - 2], verts[i - 1], verts[i]] } else { [verts[i - 1], verts[i - 2], verts[i]] }
                    })),
                    6 => tris.extend((2..verts.len()).map(|i| [verts[0], verts[i - 1], verts[i]])),
                    m => panic!("primitive {m}"),
                }
            }
            _ => panic!("unexpected line `{line}`"),
        }
    }
    cases
}

fn cross(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

fn near_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2], margin: f64) -> bool {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let u = if len2 > 0.0 { (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0) } else { 0.0 };
    (p[0] - a[0] - u * dx).hypot(p[1] - a[1] - u * dy) < margin
}

/// The general path's triangles are our own, so this compares regions, not
/// lines: 120 random integer polygons (1–3 contours, many degeneracies; some
/// on a tilted plane; normals computed, +z and -z) under the five winding
/// rules. At every sample point away from the edges both GLUs' triangles
/// cover it the same number of times, and the signed areas agree (SGI rounds
/// its crossings through float weights: to within 1e-4). With BOUNDARY_ONLY
/// the loops enclose the same signed area (not always the same length: SGI
/// sometimes adds a loop that runs along an edge and back, area 0).
#[test]
fn tessellated_regions_match_sgi() {
    let sgi = parse_regions(&transcript(&sgi_glu(), "tess_regions"));
    let ours = parse_regions(&transcript(&our_glu(), "tess_regions"));
    assert_eq!(sgi.len(), 1200);
    assert_eq!(sgi.len(), ours.len());
    let (mut compared, mut covered, mut loops) = (0, 0, 0);
    for (a, b) in sgi.iter().zip(&ours) {
        assert_eq!(a.title, b.title);
        let shoelace = |d: &Drawn| {
            d.loops.iter().map(|l| (0..l.len()).map(|i| 0.5 * cross([0.0; 2], l[i], l[(i + 1) % l.len()])).sum::<f64>()).sum::<f64>()
        };
        assert!((shoelace(a) - shoelace(b)).abs() < 1e-4, "{}: loops enclose {} (SGI) vs {}", a.title, shoelace(a), shoelace(b));
        loops += a.loops.len();
        let area = |d: &Drawn| d.triangles.iter().map(|t| 0.5 * cross(t[0], t[1], t[2])).sum::<f64>();
        assert!((area(a) - area(b)).abs() < 1e-4, "{}: signed area {} (SGI) vs {} (ours)", a.title, area(a), area(b));
        let edges: Vec<([f64; 2], [f64; 2])> = a
            .triangles
            .iter()
            .chain(&b.triangles)
            .flat_map(|t| (0..3).map(move |k| (t[k], t[(k + 1) % 3])))
            .chain(a.contours.iter().flat_map(|c| (0..c.len()).map(move |i| (c[i], c[(i + 1) % c.len()]))))
            .collect();
        let covers = |d: &Drawn, p: [f64; 2]| {
            d.triangles
                .iter()
                .filter(|t| {
                    let s = cross(t[0], t[1], t[2]).signum();
                    s != 0.0 && (0..3).all(|k| s * cross(t[k], t[(k + 1) % 3], p) > 0.0)
                })
                .count()
        };
        for i in 0..40 {
            for j in 0..30 {
                let p = [(i as f64 + 0.3137) * 8.0 / 40.0, (j as f64 + 0.5821) * 6.0 / 30.0];
                if edges.iter().any(|&(x, y)| near_segment(p, x, y, 1e-4)) {
                    continue;
                }
                assert_eq!(covers(a, p), covers(b, p), "{}: sample {p:?} (SGI vs ours)\n{:?}", a.title, a.contours);
                compared += 1;
                covered += (covers(a, p) > 0) as usize;
            }
        }
    }
    assert!(compared > 500_000 && covered > 50_000, "only {compared} samples compared, {covered} covered");
    assert!(loops > 200, "only {loops} boundary loops");
}

/// NURBS: the property defaults, errors on fresh renderers (each surface or
/// curve call sequence SGI rejects or accepts), and untrimmed surfaces under
/// GLU_DOMAIN_DISTANCE — single and multi-piece B-splines, the three display
/// modes, rational surfaces, normal/colour/texture maps alongside the vertex
/// map, and a curve with a colour map: every glMap2f control point, grid and
/// glEvalCoord2f the same bits.
#[test]
fn nurbs_domain_distance_and_errors_match_sgi() {
    compare("nurbs");
}

/// NURBS under GLU_PATH_LENGTH, the default: the Red Book surface.c scene at
/// four tolerances and two window sizes, a two-piece surface, curves of
/// orders 2–6, the three display modes, a rational surface with normal and
/// texture maps, orders 3 × 5, and flat surfaces seen straight on (where
/// SGI's counts sit exactly on their rounding boundaries): the inset grids,
/// every edge sample and every fan the same bits as SGI's.
#[test]
fn nurbs_path_length_matches_sgi() {
    compare("nurbs_path");
}

/// GLU_NURBS_TESSELLATOR: the same callbacks in the same order as SGI's
/// (the edge fans, the inner grid as quad strips across the longer side,
/// line strips for curves, a normal before every vertex), and the points and
/// normals we evaluate within 1e-5 of SGI's (it evaluates in floats its own
/// way, so the last bits differ: measured 9e-7 at most).
#[test]
fn nurbs_tessellator_callbacks_match_sgi() {
    let bits = |w: &str| f32::from_bits(u32::from_str_radix(w, 16).unwrap());
    let (sgi, ours) = (transcript(&sgi_glu(), "nurbs_tess"), transcript(&our_glu(), "nurbs_tess"));
    let (a, b): (Vec<&str>, Vec<&str>) = (sgi.lines().collect(), ours.lines().collect());
    assert!(a.len() > 1000, "SGI's transcript is too short");
    assert_eq!(a.len(), b.len(), "line counts");
    let mut worst: f32 = 0.0;
    for (i, (x, y)) in a.iter().zip(&b).enumerate() {
        if x.starts_with("cb v ") || x.starts_with("cb n ") {
            assert_eq!(x[..5], y[..5], "line {}: {x} vs {y}", i + 1);
            for (p, q) in x.split(' ').skip(2).zip(y.split(' ').skip(2)) {
                let (p, q) = (bits(p), bits(q));
                worst = worst.max((p - q).abs() / p.abs().max(1.0));
            }
        } else {
            assert_eq!(x, y, "line {}", i + 1);
        }
    }
    assert!(worst < 1e-5, "evaluated points differ from SGI's by {worst} (relative)");
}

/// B-splines to Bézier pieces: curves and (rational) surfaces over uniform,
/// non-uniform, unclamped and multiple-knot vectors of orders 2–4 give
/// SGI's control points bit for bit (knot insertion in its order and
/// rounding), and GLU_DOMAIN_DISTANCE curve counts on odd ranges.
#[test]
fn nurbs_knot_insertion_matches_sgi() {
    compare("nurbs_knots");
}

/// gluNurbsProperty: every property with in-range, out-of-range and
/// nonsense values on a fresh renderer — the error reported (or not) and the
/// value gluGetNurbsProperty reads back.
#[test]
fn nurbs_properties_match_sgi() {
    compare("nurbs_props");
}

/// NURBS call sequences, each on a fresh renderer: misplaced begins and
/// ends, trims outside surfaces, unclosed, empty and doubled trims, curves
/// of the wrong type in trims, surfaces begun inside curves and the other
/// way round, maps without a vertex map — SGI's errors and drawing.
#[test]
fn nurbs_call_sequences_match_sgi() {
    compare("nurbs_sequences");
}
