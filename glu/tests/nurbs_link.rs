//! A C program written like the Red Book's surface.c and trim.c (NURBS
//! renderer, GLU_ERROR callback cast the old way, trimming loops) compiles
//! against include/GL/glu.h, links with `-lGLU` to our libGLU and draws:
//! the program is its own GL and counts the calls.

use std::path::{Path, PathBuf};
use std::process::Command;

fn our_glu() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    [deps, deps.parent().unwrap()]
        .iter()
        .map(|d| d.join("libGLU.so"))
        .find(|p| p.exists())
        .unwrap_or_else(|| panic!("libGLU.so not found next to {}", exe.display()))
}

#[test]
fn surface_c_and_trim_c_style_programs_link_and_draw() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("nurbs-link");
    std::fs::create_dir_all(&dir).unwrap();
    for name in ["libGLU.so", "libGLU.so.1"] {
        let link = dir.join(name);
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink(our_glu(), &link).unwrap();
    }
    let program = dir.join("nurbs_program");
    let status = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
        .args(["-std=gnu99", "-O1", "-Wall", "-Werror", "-rdynamic"])
        .arg(format!("-I{}", root.join("../include").display()))
        .arg(root.join("tests/c/nurbs_program.c"))
        .arg("-o")
        .arg(&program)
        .arg(format!("-L{}", dir.display()))
        .arg(format!("-Wl,-rpath,{}", dir.display()))
        .arg("-Wl,--disable-new-dtags")
        .args(["-lGLU", "-lm"])
        .status()
        .expect("run the C compiler");
    assert!(status.success(), "tests/c/nurbs_program.c does not build against our glu.h and libGLU");
    let out = Command::new(&program).output().expect("run the program");
    assert!(out.status.success(), "the program failed: {}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    // One bicubic piece: one map, the inner grid, the edge fans; the
    // matrices and viewport read once (auto-load), attributes restored.
    let surface = lines.iter().find(|l| l.starts_with("surface ")).unwrap_or_else(|| panic!("{text}"));
    let n: Vec<i32> = surface.split(' ').filter_map(|w| w.parse().ok()).collect();
    assert_eq!((n[0], n[1], n[3], n[4], n[5]), (1, 1, 1, 1, 2), "{text}");
    assert!(n[2] > 20, "too few edge fans: {text}");
    let trimmed = lines.iter().find(|l| l.starts_with("trimmed ")).unwrap_or_else(|| panic!("{text}"));
    let t: Vec<i32> = trimmed.split(' ').filter_map(|w| w.parse().ok()).collect();
    // The frame as four fans (its pwl has only the corners), the cells as triangles.
    assert!(t[0] == 1 && t[1] >= 5 && t[2] > 500, "trimmed surface: {text}");
    assert!(lines.contains(&"tolerance 25"), "{text}");
    assert!(lines.contains(&"errors 0"), "{text}");
    assert_eq!(lines.last(), Some(&"error gluBeginSurface() must precede gluEndSurface()"), "{text}");
}
