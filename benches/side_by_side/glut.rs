//! Part `glut`: unmodified GLUT programs, fixedgl against llvmpipe.
//!
//! Each program (bench/glut/*.c and some of glut-tests/programs/) is built
//! once with `cc prog.c -lglut -lGLU -lGL -lm` against our headers, GLUT and
//! GLU (release builds, made here in their own target folder), and run with
//! `LD_LIBRARY_PATH` pointing at a folder whose libGL.so.1 is fixedgl or Mesa's
//! libOSMesa: only the GL library differs. A GLUT program has no frame timer,
//! so a run of 1 frame and a run of 1 + `frames` frames (`FIXEDGL_GLUT_FRAMES`)
//! are both timed as whole processes and the difference, divided by `frames`,
//! is the cost of a frame (start-up, the first frame and exit cancel out).
//! Only frame 0 is written (`FIXEDGL_GLUT_KEEP=0`), in both runs. Rounds
//! alternate the renderers. Reported: the median cost of a frame, the ratio,
//! and the difference of the two pictures of frame 0 (the exact reference
//! renders only a GL subset without GLUT's shapes, so it is not used here).
//! Writes `glut_programs.csv`.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use crate::stats::median;
use crate::{image_error, selected, Layout};

/// Programs that draw a new picture every frame (an idle callback).
const PROGRAMS: &[&str] = &["bench/glut/spinning_scene.c", "glut-tests/programs/idle_anim.c", "glut-tests/programs/accum_blur.c"];

/// Builds our libglut and libGLU (release) in their own target folder, so
/// this nested cargo does not wait for the lock of the bench's own.
fn build_glut(l: &Layout) -> PathBuf {
    let target = l.out.join("glut-target");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .args(["build", "--release", "-p", "fixedgl-glut", "-p", "fixedgl-glu", "--target-dir"])
        .arg(&target)
        .current_dir(&l.repo)
        .status()
        .expect("cargo build -p fixedgl-glut -p fixedgl-glu");
    assert!(status.success(), "building GLUT and GLU");
    target.join("release")
}

/// A folder with libGL.so.1 = `gl` and our GLUT and GLU, to link against
/// (libGL.so too, when `gl` is fixedgl) and to run with.
fn library_folder(l: &Layout, name: &str, gl: &Path, glut: &Path) -> PathBuf {
    let dir = l.out.join(name);
    std::fs::create_dir_all(&dir).unwrap();
    let mut links = vec![("libGL.so.1", gl.to_path_buf())];
    for n in ["libglut.so.3", "libglut.so"] {
        links.push((n, glut.join("libglut.so")));
    }
    for n in ["libGLU.so.1", "libGLU.so"] {
        links.push((n, glut.join("libGLU.so")));
    }
    for (link, to) in links {
        let path = dir.join(link);
        let _ = std::fs::remove_file(&path);
        std::os::unix::fs::symlink(to, &path).unwrap();
    }
    dir
}

/// Seconds of one whole run of `exe` for `frames` frames.
fn run_once(exe: &Path, libs: &Path, png: &Path, frames: usize) -> f64 {
    let start = Instant::now();
    let out = Command::new(exe)
        .env("LD_LIBRARY_PATH", libs)
        .env("FIXEDGL_GLUT_FRAMES", frames.to_string())
        .env("FIXEDGL_GLUT_KEEP", "0")
        .env("FIXEDGL_GLUT_OUTPUT", png)
        .output()
        .expect("run a GLUT program");
    let took = start.elapsed().as_secs_f64();
    assert!(out.status.success(), "{} failed: {}", exe.display(), String::from_utf8_lossy(&out.stderr));
    took
}

pub fn run(l: &Layout, rounds: usize, frames: usize) {
    let programs: Vec<&str> = PROGRAMS
        .iter()
        .copied()
        .filter(|p| selected(&format!("glut/{}", Path::new(p).file_stem().unwrap().to_str().unwrap())))
        .collect();
    if programs.is_empty() {
        return;
    }
    let frames = frames.max(1);
    let glut = build_glut(l);
    let ours = library_folder(l, "glut-fixedgl", &l.deps.join("libfixedgl.so"), &glut);
    let osmesa = Path::new("/usr/lib/x86_64-linux-gnu/libOSMesa.so.8");
    assert!(osmesa.exists(), "Mesa's libOSMesa.so.8 is needed (apt-get install libosmesa6)");
    let mesa = library_folder(l, "glut-mesa", osmesa, &glut);
    println!("\n== glut: GLUT programs, cost of a frame from runs of 1 and 1 + {frames} frames ({rounds} rounds) ==");
    println!("{:<20} {:>10} {:>10} {:>8} {:>20}", "program", "fixedgl", "llvmpipe", "ratio", "vs Mesa max/rms/off");
    let mut csv = String::from("program,fixedgl_ms_per_frame,llvmpipe_ms_per_frame,ratio,max_diff_vs_mesa,rms_diff_vs_mesa,share_off_by_more_than_1\n");
    for source in programs {
        let name = Path::new(source).file_stem().unwrap().to_str().unwrap().to_string();
        let exe = l.out.join(format!("glut-{name}"));
        let status = Command::new("cc")
            .args(["-O2", "-std=gnu99"])
            .arg(l.repo.join(source))
            .arg(format!("-I{}", l.repo.join("include").display()))
            .arg(format!("-L{}", ours.display()))
            .args(["-lglut", "-lGLU", "-lGL", "-lm", "-o"])
            .arg(&exe)
            .status()
            .expect("cc");
        assert!(status.success(), "building {source}");
        let sides = [("fixedgl", &ours), ("llvmpipe", &mesa)];
        // FIXEDGL_GLUT_OUTPUT's %d is the frame number: frame 0 is kept.
        let output = |side: &str| l.out.join(format!("glut-{name}-{side}-%d.png"));
        let png = |side: &str| l.out.join(format!("glut-{name}-{side}-0.png"));
        let mut per_frame: [Vec<f64>; 2] = [Vec::new(), Vec::new()];
        for round in 0..rounds {
            for k in 0..2 {
                let i = (round + k) % 2;
                let (side, libs) = sides[i];
                let one = run_once(&exe, libs, &output(side), 1);
                let many = run_once(&exe, libs, &output(side), 1 + frames);
                per_frame[i].push((many - one) * 1e3 / frames as f64);
            }
        }
        let (a, b) = (median(&per_frame[0]), median(&per_frame[1]));
        let ours_png = image::open(png("fixedgl")).unwrap().to_rgba8();
        let mesa_png = image::open(png("llvmpipe")).unwrap().to_rgba8();
        let (max, rms, off) = image_error(&ours_png, &mesa_png);
        println!("{name:<20} {a:>8.2}ms {b:>8.2}ms {:>8.2} {max:>8}/{rms:.2}/{:.3}%", a / b, off * 100.0);
        csv += &format!("{name},{a:.4},{b:.4},{:.4},{max},{rms:.4},{off:.6}\n", a / b);
    }
    std::fs::write(l.out.join("glut_programs.csv"), csv).unwrap();
}
