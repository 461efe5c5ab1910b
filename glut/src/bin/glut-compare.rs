//! `glut-compare A B [DIFF.png]`: compares two renders of a GLUT program
//! (PNG or PPM) against the bar in `fixedgl_glut::compare`, prints the
//! figures, writes a diff image, exits 0 on pass and 1 on fail.
use glut::compare;
use std::path::Path;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 2 {
        eprintln!("usage: glut-compare A B [DIFF.png]");
        return ExitCode::from(2);
    }
    let run = || -> Result<bool, String> {
        let (a, b) = (compare::load(Path::new(&args[0]))?, compare::load(Path::new(&args[1]))?);
        let (stats, diff) = compare::compare(&a, &b)?;
        println!("{}", stats.summary());
        if let Some(p) = args.get(2) {
            compare::save_png(&diff, Path::new(p))?;
        }
        Ok(stats.passes())
    };
    match run() {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(e) => {
            eprintln!("glut-compare: {e}");
            ExitCode::from(2)
        }
    }
}
