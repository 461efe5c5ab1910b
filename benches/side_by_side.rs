//! `cargo bench`: fixedgl against Mesa's llvmpipe on the same scenes, in one run.
//!
//! Each scene is a C program on the conformance harness (`bench/scenes/*.c`,
//! and some c-tests), built once against fixedgl (this build's release cdylib)
//! and once against Mesa's libOSMesa. Rounds alternate the renderers (fixedgl,
//! llvmpipe, llvmpipe on one thread, in rotating order) so that machine noise
//! hits all alike; each run draws `FRAMES` timed frames after a first, untimed
//! one (llvmpipe compiles its shaders then). Reported per scene: the median
//! frame time of each, the ratio fixedgl / llvmpipe, vertices/s and pixels/s
//! (from the `fixedgl-bench:` header of the scene), and the difference of the
//! two images (max and RMS per channel, share of pixels off by more than 1/255).
//!
//! Each scene is also built against the exact reference renderer
//! (`reference/`, crate fixedgl-reference: the spec's equations in f64, built
//! here with `cargo build --release -p fixedgl-reference` into
//! `target/bench/reference-target/`) and rendered once, one frame timed but
//! not part of the comparison of speeds. Every renderer's picture is measured
//! against the reference's: per channel max and RMS difference (in 1/255) and
//! the share of pixels off by more than 1/255.
//! Results go to `target/bench/results.csv` and `target/bench/time_vs_error.png`
//! (frame time, log scale, against RMS error vs the reference; red fixedgl,
//! blue llvmpipe, green llvmpipe on one thread, black the reference at 0).
//!
//! That is the part `scenes`. Four more live in `side_by_side/`: `curve`
//! (cost against vertex count and covered pixels, least-squares fits),
//! `disabled` (a feature set up then disabled against the scene without it),
//! `shading` (flat / Gouraud / Phong × tessellation, time against the
//! error from the exact sphere) and `glut` (unmodified GLUT programs, the cost
//! of a frame). docs/BENCHMARK.md says how to read each.
//!
//! Environment: `BENCH_PART` (comma-separated parts, default all),
//! `BENCH_ROUNDS` (default 5), `BENCH_FRAMES` (default 10), `BENCH_FILTER`
//! (substring of measurement names: `scenes/<scene>`, `curve/<family>`,
//! `disabled/<base>/<feature>`, `shading/<mode>`, `glut/<program>`; a scene
//! also matches by its bare name), `BENCH_DISABLED_ROUNDS` (21),
//! `BENCH_DISABLED_FRAMES` (5), `BENCH_GLUT_FRAMES` (30).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use image::{Rgba, RgbaImage};

#[path = "side_by_side/curve.rs"]
mod curve;
#[path = "side_by_side/disabled.rs"]
mod disabled;
#[path = "side_by_side/glut.rs"]
mod glut;
#[path = "side_by_side/plot.rs"]
mod plot;
#[path = "side_by_side/shading.rs"]
mod shading;
#[path = "side_by_side/stats.rs"]
mod stats;

/// c-tests that also serve as benchmark scenes (their headers carry no counts).
const EXTRA_SCENES: &[&str] = &["c-tests/shading/perspective_correct.c", "c-tests/depth/func.c"];

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Renderer {
    Fixedgl,
    Llvmpipe,
    LlvmpipeOneThread,
    /// fixedgl with `FIXEDGL_THREADS=1` (part `curve`): its counterpart.
    FixedglOneThread,
    /// The exact reference: rendered once, not in the timing rotation.
    Reference,
}

impl Renderer {
    const ALL: [Renderer; 3] = [Renderer::Fixedgl, Renderer::Llvmpipe, Renderer::LlvmpipeOneThread];

    fn label(self) -> &'static str {
        match self {
            Renderer::Fixedgl => "fixedgl",
            Renderer::Llvmpipe => "llvmpipe",
            Renderer::LlvmpipeOneThread => "llvmpipe-1t",
            Renderer::FixedglOneThread => "fixedgl-1t",
            Renderer::Reference => "reference",
        }
    }
}

struct Scene {
    name: String,
    source: PathBuf,
    vertices: f64,
    pixels: f64,
    kind: String,
}

fn header_value(text: &str, key: &str) -> Option<String> {
    let line = text.lines().find(|l| l.contains("fixedgl-bench:"))?;
    line.split_whitespace()
        .find_map(|w| w.strip_prefix(&format!("{key}=")).map(str::to_string))
}

fn scenes(repo: &Path) -> Vec<Scene> {
    let mut sources: Vec<PathBuf> = std::fs::read_dir(repo.join("bench/scenes"))
        .expect("bench/scenes")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "c"))
        .collect();
    sources.sort();
    sources.extend(EXTRA_SCENES.iter().map(|s| repo.join(s)));
    let filter = std::env::var("BENCH_FILTER").unwrap_or_default();
    sources
        .into_iter()
        .filter_map(|source| {
            let text = std::fs::read_to_string(&source).ok()?;
            let name = source.file_stem()?.to_str()?.to_string();
            if !name.contains(&filter) && !selected(&format!("scenes/{name}")) {
                return None;
            }
            let num = |k| header_value(&text, k).and_then(|v| v.parse().ok()).unwrap_or(0.0);
            Some(Scene {
                vertices: num("vertices"),
                pixels: num("pixels"),
                kind: header_value(&text, "kind").unwrap_or_else(|| "c-test".into()),
                name,
                source,
            })
        })
        .collect()
}

struct Layout {
    repo: PathBuf,
    deps: PathBuf,
    out: PathBuf,
    gl_dir: PathBuf,
    /// Where libfixedgl_reference.so is.
    reference_dir: PathBuf,
}

fn layout() -> Layout {
    let repo = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap().to_path_buf();
    let out = deps.parent().unwrap().parent().unwrap().join("bench");
    let gl_dir = out.join("lib");
    std::fs::create_dir_all(&gl_dir).unwrap();
    let link = gl_dir.join("libGL.so.1");
    let _ = std::fs::remove_file(&link);
    std::os::unix::fs::symlink(deps.join("libfixedgl.so"), &link).unwrap();
    let reference_dir = build_reference(&repo, &out);
    Layout { repo, deps, out, gl_dir, reference_dir }
}

/// Builds the reference cdylib (release) in its own target folder, so that
/// this nested cargo does not wait for the lock of the bench's own.
fn build_reference(repo: &Path, out: &Path) -> PathBuf {
    let target = out.join("reference-target");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .args(["build", "--release", "-p", "fixedgl-reference", "--target-dir"])
        .arg(&target)
        .current_dir(repo)
        .status()
        .expect("cargo build -p fixedgl-reference");
    assert!(status.success(), "building the reference renderer");
    target.join("release")
}

fn build(l: &Layout, scene: &Scene, renderer: Renderer) -> PathBuf {
    build_program(l, &scene.source, &scene.name, &[], renderer)
}

/// Builds `source` on the harness for `renderer` as `target/bench/<name>-<renderer>`,
/// with extra compiler arguments (`-D...`).
fn build_program(l: &Layout, source: &Path, name: &str, cflags: &[String], renderer: Renderer) -> PathBuf {
    let mesa = matches!(renderer, Renderer::Llvmpipe | Renderer::LlvmpipeOneThread);
    let tag = match renderer {
        Renderer::Fixedgl | Renderer::FixedglOneThread => "fixedgl",
        Renderer::Reference => "reference",
        _ => "mesa",
    };
    let exe = l.out.join(format!("{name}-{tag}"));
    let mut cc = Command::new("cc");
    cc.args(["-std=gnu99", "-O2"])
        .args(cflags)
        .arg(format!("-I{}", l.repo.join("c-tests").display()))
        .arg(l.repo.join("c-tests/harness.c"))
        .arg(source)
        .arg("-o")
        .arg(&exe);
    if mesa {
        cc.arg("-lOSMesa");
    } else if renderer == Renderer::Reference {
        cc.arg(format!("-I{}", l.repo.join("include").display()))
            .arg(format!("-L{}", l.reference_dir.display()))
            .arg("-lfixedgl_reference")
            .arg("-Wl,--disable-new-dtags")
            .arg(format!("-Wl,-rpath,{}", l.reference_dir.display()));
    } else {
        cc.arg(format!("-I{}", l.repo.join("include").display()))
            .arg(format!("-L{}", l.deps.display()))
            .arg("-lfixedgl")
            .arg("-Wl,--disable-new-dtags")
            .arg(format!("-Wl,-rpath,{}", l.gl_dir.display()));
    }
    cc.arg("-lm");
    assert!(cc.status().expect("cc").success(), "building {name}");
    exe
}

/// Runs one program for `frames` timed frames; returns the frame times (ms).
fn run(exe: &Path, renderer: Renderer, png: &Path, frames: usize) -> Vec<f64> {
    run_with(exe, renderer, png, frames, &[]).0
}

/// Like [`run`], with extra environment variables (`BENCH_SIZE`, ...); also
/// returns the program's other stdout lines (`bench ...`, `bench-skip: ...`).
fn run_with(exe: &Path, renderer: Renderer, png: &Path, frames: usize, env: &[(&str, String)]) -> (Vec<f64>, String) {
    let mut cmd = Command::new(exe);
    cmd.arg(png).env("HARNESS_BENCH_FRAMES", frames.to_string());
    if renderer == Renderer::LlvmpipeOneThread {
        cmd.env("LP_NUM_THREADS", "0");
    }
    if renderer == Renderer::FixedglOneThread {
        cmd.env("FIXEDGL_THREADS", "1");
    }
    cmd.envs(env.iter().map(|(k, v)| (k, v)));
    let out = cmd.output().expect("run scene");
    assert!(out.status.success(), "{} failed: {}", exe.display(), String::from_utf8_lossy(&out.stderr));
    let stdout = String::from_utf8_lossy(&out.stdout);
    let times = stdout
        .lines()
        .filter_map(|l| l.strip_prefix("frame_ns "))
        .filter_map(|v| v.trim().parse::<f64>().ok())
        .map(|ns| ns / 1e6)
        .collect();
    let other = stdout.lines().filter(|l| !l.starts_with("frame_ns ")).collect::<Vec<_>>().join("\n");
    (times, other)
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    if v.is_empty() {
        return f64::NAN;
    }
    v[v.len() / 2]
}

/// Max and RMS channel difference (in 1/255 units) and the share of pixels off by more than 1.
fn image_error(a: &RgbaImage, b: &RgbaImage) -> (u8, f64, f64) {
    let (mut max, mut sum_sq, mut off) = (0u8, 0f64, 0usize);
    for (pa, pb) in a.pixels().zip(b.pixels()) {
        let mut pixel_max = 0u8;
        for c in 0..4 {
            let d = pa[c].abs_diff(pb[c]);
            pixel_max = pixel_max.max(d);
            sum_sq += (d as f64).powi(2);
        }
        max = max.max(pixel_max);
        off += (pixel_max > 1) as usize;
    }
    let n = (a.width() * a.height()) as f64;
    (max, (sum_sq / (4.0 * n)).sqrt(), off as f64 / n)
}

/// Error of `a` against the reference `r`: per channel max and RMS (in 1/255),
/// RMS over all channels, and the share of pixels off by more than 1/255.
struct RefError {
    max: [u8; 4],
    rms: [f64; 4],
    rms_all: f64,
    off: f64,
}

fn error_vs_reference(a: &RgbaImage, r: &RgbaImage) -> RefError {
    let (mut max, mut sum_sq, mut off) = ([0u8; 4], [0f64; 4], 0usize);
    for (pa, pr) in a.pixels().zip(r.pixels()) {
        let mut pixel_max = 0u8;
        for c in 0..4 {
            let d = pa[c].abs_diff(pr[c]);
            max[c] = max[c].max(d);
            pixel_max = pixel_max.max(d);
            sum_sq[c] += (d as f64).powi(2);
        }
        off += (pixel_max > 1) as usize;
    }
    let n = (a.width() * a.height()) as f64;
    RefError {
        max,
        rms: sum_sq.map(|s| (s / n).sqrt()),
        rms_all: (sum_sq.iter().sum::<f64>() / (4.0 * n)).sqrt(),
        off: off as f64 / n,
    }
}

/// A scatter plot of frame time (x, log) against RMS error (y) per scene and renderer.
fn plot(rows: &[(String, Renderer, f64, f64)], path: &Path) {
    let (w, h) = (640u32, 400u32);
    let mut img = RgbaImage::from_pixel(w, h, Rgba([255, 255, 255, 255]));
    let (lo, hi) = rows.iter().fold((f64::MAX, f64::MIN), |(lo, hi), r| (lo.min(r.2.ln()), hi.max(r.2.ln())));
    let max_err = rows.iter().map(|r| r.3).fold(1.0f64, f64::max);
    for x in 40..w - 10 {
        img.put_pixel(x, h - 40, Rgba([0, 0, 0, 255]));
    }
    for y in 10..h - 40 {
        img.put_pixel(40, y, Rgba([0, 0, 0, 255]));
    }
    for (_, renderer, ms, err) in rows {
        let fx = if hi > lo { (ms.ln() - lo) / (hi - lo) } else { 0.5 };
        let x = 50 + (fx * (w - 70) as f64) as i64;
        let y = (h as f64 - 50.0 - err / max_err * (h - 70) as f64) as i64;
        let color = match renderer {
            Renderer::Fixedgl => Rgba([200, 30, 30, 255]),
            Renderer::Llvmpipe => Rgba([30, 30, 200, 255]),
            Renderer::LlvmpipeOneThread => Rgba([30, 160, 30, 255]),
            Renderer::FixedglOneThread => Rgba([240, 140, 0, 255]),
            Renderer::Reference => Rgba([0, 0, 0, 255]),
        };
        for dy in -3..=3 {
            for dx in -3..=3 {
                let (px, py) = (x + dx, y + dy);
                if px >= 0 && py >= 0 && (px as u32) < w && (py as u32) < h {
                    img.put_pixel(px as u32, py as u32, color);
                }
            }
        }
    }
    img.save(path).expect("write the plot");
}

/// A number from the environment, or `default`.
fn env_usize(name: &str, default: usize) -> usize {
    std::env::var(name).ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

/// Whether a measurement named `part/...` passes `BENCH_FILTER` (a substring;
/// scenes of the `scenes` part are matched by their bare name too).
fn selected(qualified: &str) -> bool {
    qualified.contains(&std::env::var("BENCH_FILTER").unwrap_or_default())
}

/// The parts `BENCH_PART` asks for (comma-separated; default all).
const PARTS: [&str; 5] = ["scenes", "curve", "disabled", "shading", "glut"];

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return;
    }
    stats::self_check();
    let wanted = std::env::var("BENCH_PART").unwrap_or_else(|_| "all".into());
    let parts: Vec<&str> = wanted.split(',').map(str::trim).filter(|p| !p.is_empty()).collect();
    if let Some(bad) = parts.iter().find(|p| **p != "all" && !PARTS.contains(p)) {
        eprintln!("BENCH_PART: unknown part {bad:?}; the parts are {PARTS:?} or all");
        std::process::exit(2);
    }
    let part = |name: &str| parts.iter().any(|p| *p == "all" || *p == name);
    let l = layout();
    let rounds = env_usize("BENCH_ROUNDS", 5);
    let frames = env_usize("BENCH_FRAMES", 10);
    let start = std::time::Instant::now();
    let mut took = Vec::new();
    let mut timed = |name: &'static str, f: &dyn Fn()| {
        if part(name) {
            let t = std::time::Instant::now();
            f();
            took.push(format!("{name} {:.0} s", t.elapsed().as_secs_f64()));
        }
    };
    timed("scenes", &|| run_scenes(&l, rounds, frames));
    timed("curve", &|| curve::run(&l, rounds, frames));
    timed("disabled", &|| {
        disabled::run(&l, env_usize("BENCH_DISABLED_ROUNDS", 21), env_usize("BENCH_DISABLED_FRAMES", 5))
    });
    timed("shading", &|| shading::run(&l, rounds, frames));
    timed("glut", &|| glut::run(&l, rounds, env_usize("BENCH_GLUT_FRAMES", 30)));
    println!("\nbench: {:.0} s in all ({})", start.elapsed().as_secs_f64(), took.join(", "));
}

/// Part `scenes`: every scene of bench/scenes/ and EXTRA_SCENES side by side.
fn run_scenes(l: &Layout, rounds: usize, frames: usize) {
    let scenes = scenes(&l.repo);
    if scenes.is_empty() {
        return;
    }
    let mut csv = String::from(
        "scene,kind,renderer,median_ms,ratio_to_llvmpipe,vertices_per_s,pixels_per_s,max_diff_vs_mesa,rms_diff_vs_mesa,share_off_by_more_than_1,\
         max_vs_ref_r,max_vs_ref_g,max_vs_ref_b,max_vs_ref_a,rms_vs_ref_r,rms_vs_ref_g,rms_vs_ref_b,rms_vs_ref_a,rms_vs_ref,share_off_vs_ref\n",
    );
    let mut plot_rows = Vec::new();
    println!("{:<24} {:>10} {:>10} {:>12} {:>8} {:>10} {:>10} {:>18}", "scene", "fixedgl", "llvmpipe", "llvmpipe-1t", "ratio", "Mvert/s", "Mpix/s", "vs Mesa max/rms/off");
    for scene in &scenes {
        let exes: BTreeMap<Renderer, PathBuf> = Renderer::ALL
            .iter()
            .chain([Renderer::Reference].iter())
            .map(|&r| (r, build(l, scene, r)))
            .collect();
        let mut times: BTreeMap<Renderer, Vec<f64>> = BTreeMap::new();
        let png = |r: Renderer| l.out.join(format!("{}-{}.png", scene.name, r.label()));
        for round in 0..rounds {
            for k in 0..3 {
                let r = Renderer::ALL[(round + k) % 3];
                let t = run(&exes[&r], r, &png(r), frames);
                times.entry(r).or_default().extend(t);
            }
        }
        // The reference once: one frame (its time is reported, labelled, not
        // compared), and its picture is the yardstick.
        let reference_ms = median(&mut run(&exes[&Renderer::Reference], Renderer::Reference, &png(Renderer::Reference), 1));
        let mut med: BTreeMap<Renderer, f64> = times.iter_mut().map(|(r, t)| (*r, median(t))).collect();
        med.insert(Renderer::Reference, reference_ms);
        let reference = image::open(png(Renderer::Reference)).unwrap().to_rgba8();
        let vs_ref: BTreeMap<Renderer, RefError> = Renderer::ALL
            .iter()
            .chain([Renderer::Reference].iter())
            .map(|&r| (r, error_vs_reference(&image::open(png(r)).unwrap().to_rgba8(), &reference)))
            .collect();
        let ours = image::open(png(Renderer::Fixedgl)).unwrap().to_rgba8();
        let mesa = image::open(png(Renderer::Llvmpipe)).unwrap().to_rgba8();
        let (max, rms, off) = image_error(&ours, &mesa);
        let ratio = med[&Renderer::Fixedgl] / med[&Renderer::Llvmpipe];
        let per_s = |n: f64, ms: f64| n / (ms / 1e3) / 1e6;
        println!(
            "{:<24} {:>8.2}ms {:>8.2}ms {:>10.2}ms {:>8.2} {:>10.1} {:>10.1} {:>6}/{:.2}/{:.3}%",
            scene.name,
            med[&Renderer::Fixedgl],
            med[&Renderer::Llvmpipe],
            med[&Renderer::LlvmpipeOneThread],
            ratio,
            per_s(scene.vertices, med[&Renderer::Fixedgl]),
            per_s(scene.pixels, med[&Renderer::Fixedgl]),
            max,
            rms,
            off * 100.0
        );
        for r in Renderer::ALL.iter().chain([Renderer::Reference].iter()) {
            let e = &vs_ref[r];
            println!(
                "    vs reference {:<12} max r/g/b/a {:>3}/{:>3}/{:>3}/{:>3}  rms r/g/b/a {:.3}/{:.3}/{:.3}/{:.3}  off by >1: {:.3}%{}",
                r.label(),
                e.max[0],
                e.max[1],
                e.max[2],
                e.max[3],
                e.rms[0],
                e.rms[1],
                e.rms[2],
                e.rms[3],
                e.off * 100.0,
                if *r == Renderer::Reference { format!("  (one frame {reference_ms:.1} ms, not timed against the others)") } else { String::new() }
            );
        }
        for r in Renderer::ALL.into_iter().chain([Renderer::Reference]) {
            let ms = med[&r];
            let e = &vs_ref[&r];
            csv += &format!(
                "{},{},{},{:.4},{:.4},{:.0},{:.0},{},{:.4},{:.6},{},{},{},{},{:.4},{:.4},{:.4},{:.4},{:.4},{:.6}\n",
                scene.name,
                scene.kind,
                r.label(),
                ms,
                ms / med[&Renderer::Llvmpipe],
                scene.vertices / (ms / 1e3),
                scene.pixels / (ms / 1e3),
                if r == Renderer::Fixedgl { max } else { 0 },
                if r == Renderer::Fixedgl { rms } else { 0.0 },
                if r == Renderer::Fixedgl { off } else { 0.0 },
                e.max[0],
                e.max[1],
                e.max[2],
                e.max[3],
                e.rms[0],
                e.rms[1],
                e.rms[2],
                e.rms[3],
                e.rms_all,
                e.off
            );
            plot_rows.push((scene.name.clone(), r, ms, e.rms_all));
        }
    }
    std::fs::write(l.out.join("results.csv"), csv).unwrap();
    plot(&plot_rows, &l.out.join("time_vs_error.png"));
    println!("results: {}", l.out.join("results.csv").display());
}
