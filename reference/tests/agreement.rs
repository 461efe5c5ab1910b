//! Validates the reference renderer.
//!
//! 1. Unlit c-tests rendered by the reference agree with Mesa's stored
//!    pictures (`tests/reference/`) within 1/255 on at least 99.9 % of the
//!    pixels: the reference draws the same scenes (decomposition, coverage,
//!    clipping, depth) and differs only by rounding.
//! 2. Lit scenes: the reference's pixels equal round(255·c) of the lighting
//!    equation (GL 2.1 §2.14.1), evaluated here independently of the
//!    reference's code — a flat-shaded scene with three kinds of light and
//!    two-sided lighting (`tests/scenes/lit_flat.c`), and the smooth sphere
//!    of `bench/scenes/sphere_1light.c` (lit per vertex, interpolated).

use std::path::{Path, PathBuf};
use std::process::Command;

use image::RgbaImage;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

/// target/<profile>/, where cargo puts the reference's cdylib.
fn lib_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    for dir in [deps, deps.parent().unwrap()] {
        if dir.join("libfixedgl_reference.so").exists() {
            return dir.to_path_buf();
        }
    }
    panic!("libfixedgl_reference.so not found next to {}", exe.display());
}

/// Builds `source` on the c-test harness against the reference and renders it.
fn render(source: &Path) -> RgbaImage {
    let repo = repo();
    let out = lib_dir().join("reference-tests");
    std::fs::create_dir_all(&out).unwrap();
    let name = source.file_stem().unwrap().to_str().unwrap().to_string();
    let tag = source.parent().unwrap().file_name().unwrap().to_str().unwrap();
    let exe = out.join(format!("{tag}_{name}"));
    let lib = lib_dir();
    let status = Command::new("cc")
        .args(["-std=gnu99", "-O1"])
        .arg(format!("-I{}", repo.join("include").display()))
        .arg(format!("-I{}", repo.join("c-tests").display()))
        .arg(repo.join("c-tests/harness.c"))
        .arg(source)
        .arg("-o")
        .arg(&exe)
        .arg(format!("-L{}", lib.display()))
        .arg("-lfixedgl_reference")
        .arg(format!("-Wl,-rpath,{}", lib.display()))
        .arg("-lm")
        .status()
        .expect("cc");
    assert!(status.success(), "building {}", source.display());
    let png = out.join(format!("{tag}_{name}.png"));
    // Cargo's LD_LIBRARY_PATH would outrank the rpath (and may name a stale
    // copy of the library in target/<profile>/): run with the rpath only.
    let run = Command::new(&exe).arg(&png).env_remove("LD_LIBRARY_PATH").output().expect("run");
    assert!(run.status.success(), "{} failed: {}", exe.display(), String::from_utf8_lossy(&run.stderr));
    assert!(String::from_utf8_lossy(&run.stdout).contains("fixedgl-reference"), "not linked to the reference");
    // Entry points catch panics; one caught is still a bug.
    assert!(!String::from_utf8_lossy(&run.stderr).contains("panicked"), "{}", String::from_utf8_lossy(&run.stderr));
    image::open(&png).unwrap().to_rgba8()
}

/// Share of pixels whose channels are all within 1/255, and the largest difference.
fn agreement(a: &RgbaImage, b: &RgbaImage) -> (f64, u8) {
    assert_eq!(a.dimensions(), b.dimensions());
    let mut within = 0usize;
    let mut max = 0u8;
    for (pa, pb) in a.pixels().zip(b.pixels()) {
        let d = (0..4).map(|c| pa[c].abs_diff(pb[c])).max().unwrap();
        max = max.max(d);
        within += (d <= 1) as usize;
    }
    (within as f64 / (a.width() * a.height()) as f64, max)
}

#[test]
fn unlit_scenes_agree_with_mesa() {
    let repo = repo();
    let mut tests: Vec<String> = Vec::new();
    for area in ["shading", "clip"] {
        let mut names: Vec<String> = std::fs::read_dir(repo.join("c-tests").join(area))
            .unwrap()
            .filter_map(|e| e.ok()?.path().file_stem()?.to_str().map(str::to_string))
            .filter(|n| n != "common")
            .map(|n| format!("{area}/{n}"))
            .collect();
        names.sort();
        names.dedup();
        tests.extend(names);
    }
    tests.push("depth/func".into());
    // Mesa's merging of consecutive GL_QUADS blocks (it decides the diagonal).
    tests.push("primitives/quads_merged".into());
    assert!(tests.len() >= 15, "found only {tests:?}");
    let mut failures = Vec::new();
    for t in &tests {
        let ours = render(&repo.join("c-tests").join(format!("{t}.c")));
        let mut mesa = image::open(repo.join("tests/reference").join(format!("{t}.png"))).unwrap().to_rgba8();
        if t == "depth/func" {
            check_coplanar_depth(&ours, &mut mesa);
        }
        let (share, max) = agreement(&ours, &mesa);
        println!("{t:<28} within 1/255: {:.4} %  max diff {max}", share * 100.0);
        if share < 0.999 {
            failures.push(format!("{t}: {:.4} % within 1/255", share * 100.0));
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}

/// depth/func draws a blue bar at exactly the depth of a grey square (same
/// vertex z): in exact arithmetic the depths are equal at every pixel, so the
/// bar shows where the function accepts equality (EQUAL, LEQUAL, GEQUAL,
/// ALWAYS) and nowhere else. llvmpipe's f32 plane setup depends on vertex
/// order and could pass or fail such pixels at random (docs/MESA-RASTER.md
/// §4; here, with the same vertex order, it happens not to). This asserts the
/// exact outcome on those pixels in the reference, reports how often Mesa
/// differs there, and then takes them out of the comparison with Mesa.
fn check_coplanar_depth(ours: &RgbaImage, mesa: &mut RgbaImage) {
    let accepts_equal = [false, false, true, true, false, false, true, true];
    let (mut cells, mut mesa_differs) = (0, 0);
    for (i, &eq) in accepts_equal.iter().enumerate() {
        let (x0, y0) = ((i % 4) as u32 * 64, if i < 4 { 64 } else { 0 });
        // Pixel centres inside square ∩ bar: x in [x0+4.3, x0+40.3), y in [y0+26.4, y0+36.4).
        for y in y0 + 26..=y0 + 35 {
            for x in x0 + 4..=x0 + 39 {
                let row = ours.height() - 1 - y;
                let want = if eq { [0, 0, 255, 255] } else { [128, 128, 128, 255] };
                assert_eq!(ours.get_pixel(x, row).0, want, "depth/func cell {i} pixel ({x},{y})");
                cells += 1;
                mesa_differs += (mesa.get_pixel(x, row).0 != want) as usize;
                mesa.put_pixel(x, row, *ours.get_pixel(x, row));
            }
        }
    }
    println!("depth/func: coplanar pixels exact in the reference: {cells}; Mesa differs on {mesa_differs} of them");
    assert!(cells == 8 * 36 * 10);
}

// ---- An independent evaluation of the lighting equation -------------------

type V3 = [f64; 3];

fn f(x: f32) -> f64 {
    x as f64
}

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn unit(a: V3) -> V3 {
    let l = dot(a, a).sqrt();
    [a[0] / l, a[1] / l, a[2] / l]
}

struct L {
    pos: [f64; 4],
    amb: V3,
    dif: V3,
    spe: V3,
    spot: Option<(V3, f64, f64)>, // direction, cos cutoff, exponent
    att: V3,
}

struct M {
    amb: V3,
    dif: [f64; 4],
    spe: V3,
    emi: V3,
    shin: f64,
}

/// Local viewer, separate specular: returns (primary, secondary) per channel,
/// each clamped, and the alpha.
fn light_vertex(v: V3, n: V3, lights: &[L], m: &M, scene_amb: V3) -> ([f64; 3], [f64; 3], f64) {
    let mut pri = [0.0; 3];
    let mut sec = [0.0; 3];
    for c in 0..3 {
        pri[c] = m.emi[c] + m.amb[c] * scene_amb[c];
    }
    for l in lights {
        let (vp, att) = if l.pos[3] == 0.0 {
            (unit([l.pos[0], l.pos[1], l.pos[2]]), 1.0)
        } else {
            let d = sub([l.pos[0], l.pos[1], l.pos[2]], v);
            let dist = dot(d, d).sqrt();
            (unit(d), 1.0 / (l.att[0] + l.att[1] * dist + l.att[2] * dist * dist))
        };
        let spot = match l.spot {
            None => 1.0,
            Some((dir, cos_cut, e)) => {
                let s = dot([-vp[0], -vp[1], -vp[2]], unit(dir)).max(0.0);
                if s >= cos_cut {
                    s.powf(e)
                } else {
                    0.0
                }
            }
        };
        let ndl = dot(n, vp).max(0.0);
        let h = unit([vp[0] - unit(v)[0], vp[1] - unit(v)[1], vp[2] - unit(v)[2]]);
        let spec = if ndl > 0.0 { dot(n, h).max(0.0).powf(m.shin) } else { 0.0 };
        for c in 0..3 {
            pri[c] += att * spot * (m.amb[c] * l.amb[c] + ndl * m.dif[c] * l.dif[c]);
            sec[c] += att * spot * spec * m.spe[c] * l.spe[c];
        }
    }
    (pri.map(|x| x.clamp(0.0, 1.0)), sec.map(|x| x.clamp(0.0, 1.0)), m.dif[3])
}

/// round(255·c), asserting c is not within 1e-9 of a rounding tie.
fn byte(c: f64) -> u8 {
    let c = c.clamp(0.0, 1.0) * 255.0;
    assert!(((c - c.floor()) - 0.5).abs() > 1e-9, "expected value {c} too close to a tie to test");
    c.round() as u8
}

#[test]
fn flat_lit_triangles_equal_the_lighting_equation() {
    let img = render(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scenes/lit_flat.c"));
    let white = [1.0; 3];
    let lights = [
        L {
            pos: [0.5, 1.0, 1.0, 1.0],
            amb: [0.1; 3].map(|x: f32| f(x)),
            dif: [f(0.9), f(0.7), f(0.5)],
            spe: white,
            spot: None,
            att: [1.0, f(0.1), f(0.05)],
        },
        L {
            pos: [0.0, 3.0, -3.0, 1.0],
            amb: [0.0; 3],
            dif: [f(0.2), f(0.5), f(0.9)],
            spe: white,
            spot: Some(([0.0, -1.0, f(0.2)], (60.0f64).to_radians().cos(), 2.0)),
            att: [1.0, 0.0, 0.0],
        },
        L { pos: [-1.0, 0.5, 1.0, 0.0], amb: [0.0; 3], dif: [f(0.3); 3], spe: [0.5; 3], spot: None, att: [1.0, 0.0, 0.0] },
    ];
    let front = M {
        amb: [f(0.3), f(0.2), f(0.1)],
        dif: [f(0.6), f(0.6), f(0.7), 0.75],
        spe: [f(0.8); 3],
        emi: [f(0.05), 0.0, f(0.02)],
        shin: 20.0,
    };
    let back = M { amb: [f(0.1), f(0.3), f(0.1)], dif: [f(0.9), f(0.1), f(0.1), f(0.6)], spe: [f(0.2), f(0.9), f(0.2)], emi: [0.0; 3], shin: 5.0 };
    let scene_amb = [f(0.1), f(0.1), f(0.15)];
    // (provoking vertex, its normal as the face sees it, material, a pixel inside).
    let cases = [
        ([-1.0, f(0.9), -4.0], unit([f(0.6), f(0.8), f(1.7)]), &front, (32u32, 24u32)),
        ([1.0, f(0.9), -4.0], unit([f(0.5), f(-0.2), f(1.3)]), &back, (96, 24)),
    ];
    for (v, n, m, (px, py)) in cases {
        let (pri, sec, alpha) = light_vertex(v, n, &lights, m, scene_amb);
        let want = [byte(pri[0] + sec[0]), byte(pri[1] + sec[1]), byte(pri[2] + sec[2]), byte(alpha)];
        let got = img.get_pixel(px, img.height() - 1 - py).0;
        println!("pixel ({px},{py}): reference {got:?}, equation {want:?} (primary {pri:?}, secondary {sec:?})");
        assert_eq!(got, want, "pixel ({px},{py})");
    }
    // Every covered pixel of a flat triangle has the same colour.
    let left = img.get_pixel(32, 63 - 24).0;
    let count = img.pixels().filter(|p| p.0 == left).count();
    assert!(count > 600, "flat triangle covers only {count} px of its colour");
}

#[test]
fn smooth_lit_sphere_equals_interpolated_lighting() {
    let img = render(&repo().join("bench/scenes/sphere_1light.c"));
    assert_eq!(img.dimensions(), (512, 512));
    // The scene's mesh, with the same f32 vertices (normal = position).
    let n = 64;
    let pi = std::f64::consts::PI;
    let point = |t: f64, p: f64| -> V3 { [f((t.cos() * p.cos()) as f32), f(t.sin() as f32), f((t.cos() * p.sin()) as f32)] };
    let light = unit([1.0, 1.0, 2.0]);
    // Default material and light 0, no specular material: c = 0.2·0.2 + 0.8·(n⊙L).
    let color = |v: V3| 0.04 + 0.8 * dot(v, light).max(0.0);
    let win = |v: V3| [(v[0] / 1.2 + 1.0) * 256.0, (v[1] / 1.2 + 1.0) * 256.0];
    let mut triangles: Vec<[V3; 3]> = Vec::new();
    for j in 0..n {
        let t0 = pi * j as f64 / n as f64 - pi / 2.0;
        let t1 = pi * (j + 1) as f64 / n as f64 - pi / 2.0;
        let strip: Vec<V3> = (0..=n)
            .flat_map(|i| {
                let p = 2.0 * pi * i as f64 / n as f64;
                [point(t1, p), point(t0, p)]
            })
            .collect();
        let mut i = 0;
        while i + 3 < strip.len() {
            triangles.push([strip[i], strip[i + 1], strip[i + 3]]);
            triangles.push([strip[i], strip[i + 3], strip[i + 2]]);
            i += 2;
        }
    }
    let mut checked = 0;
    for py in (40..472).step_by(24) {
        for px in (40..472).step_by(24) {
            let (cx, cy) = (px as f64 + 0.5, py as f64 + 0.5);
            // The nearest (largest z) triangle containing the centre, well inside it.
            let mut best: Option<(f64, f64)> = None; // (z, colour)
            let mut ambiguous = false;
            for tri in &triangles {
                let w = tri.map(win);
                let area = (w[1][0] - w[0][0]) * (w[2][1] - w[0][1]) - (w[2][0] - w[0][0]) * (w[1][1] - w[0][1]);
                if area.abs() < 1e-9 {
                    continue;
                }
                let l: [f64; 3] = std::array::from_fn(|k| {
                    let (a, b) = (w[(k + 1) % 3], w[(k + 2) % 3]);
                    ((a[0] - cx) * (b[1] - cy) - (b[0] - cx) * (a[1] - cy)) / area
                });
                if l.iter().any(|&x| x < 0.0) {
                    continue;
                }
                if l.iter().any(|&x| x < 0.01) {
                    ambiguous = true;
                }
                let z = (0..3).map(|k| l[k] * tri[k][2]).sum::<f64>();
                let c = (0..3).map(|k| l[k] * color(tri[k])).sum::<f64>();
                if best.is_none_or(|(bz, _)| z > bz) {
                    best = Some((z, c));
                }
            }
            let got = img.get_pixel(px, 511 - py).0;
            match best {
                None => assert_eq!(got, [0, 0, 0, 255], "background at ({px},{py})"),
                Some(_) if ambiguous => continue,
                Some((_, c)) => {
                    let v = byte(c);
                    assert_eq!(got, [v, v, v, 255], "pixel ({px},{py}): want {c}·255");
                    checked += 1;
                }
            }
        }
    }
    println!("sphere: {checked} interior pixels equal the interpolated lighting equation");
    assert!(checked > 150, "only {checked} pixels checked");
}

#[test]
fn bad_input_sets_errors_and_draws_nothing_wrong() {
    // The program CHECKs the errors itself; `render` fails if it crashes or a
    // CHECK fails.
    let img = render(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scenes/abuse.c"));
    // The clear colour survives in the corner: no garbage from NaN geometry.
    assert_eq!(img.get_pixel(0, 0).0, [64, 128, 191, 255]);
}
