//! For the tests that build a C program against our glu.h and libGLU.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The libGLU.so cargo built for this test run, next to the test binary.
fn our_glu() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    [deps, deps.parent().unwrap()]
        .iter()
        .map(|d| d.join("libGLU.so"))
        .find(|p| p.exists())
        .unwrap_or_else(|| panic!("libGLU.so not found next to {}", exe.display()))
}

/// Builds tests/c/`name`.c against include/GL/glu.h with `-lGLU` (our
/// libGLU, under both its names) and runs it; its standard output.
pub fn build_and_run(name: &str) -> String {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("{name}-link"));
    std::fs::create_dir_all(&dir).unwrap();
    // -lGLU finds libGLU.so; the program records the soname libGLU.so.1.
    for soname in ["libGLU.so", "libGLU.so.1"] {
        let link = dir.join(soname);
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink(our_glu(), &link).unwrap();
    }
    let program = dir.join(name);
    let source = root.join("tests/c").join(format!("{name}.c"));
    let status = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
        .args(["-std=gnu99", "-O1", "-Wall", "-Werror", "-rdynamic"])
        .arg(format!("-I{}", root.join("../include").display()))
        .arg(&source)
        .arg("-o")
        .arg(&program)
        .arg(format!("-L{}", dir.display()))
        .arg(format!("-Wl,-rpath,{}", dir.display()))
        .arg("-Wl,--disable-new-dtags")
        .args(["-lGLU", "-lm"])
        .status()
        .expect("run the C compiler");
    assert!(status.success(), "{} does not build against our glu.h and libGLU", source.display());
    let out = Command::new(&program).output().expect("run the program");
    assert!(out.status.success(), "the program failed: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}
