//! freeglut's error and warning messages, with its wording, on stderr.
//! An error exits the process with status 1, as freeglut's does.

use std::io::Write;

fn prefix() -> String {
    match crate::state::try_program() {
        Some(p) => format!("freeglut ({p}): "),
        None => "freeglut ".to_string(),
    }
}

pub fn fatal(msg: &str) -> ! {
    let _ = writeln!(std::io::stderr(), "{}{}", prefix(), msg);
    std::process::exit(1)
}

/// For errors found before the state exists (bad environment settings).
pub fn fatal_raw(msg: &str) -> ! {
    let _ = writeln!(std::io::stderr(), "freeglut (headless): {msg}");
    std::process::exit(1)
}

pub fn warning(msg: &str) {
    let _ = writeln!(std::io::stderr(), "{}{}", prefix(), msg);
}

/// freeglut's FREEGLUT_EXIT_IF_NOT_INITIALISED.
pub fn not_initialised(function: &str) -> ! {
    fatal(&format!(" ERROR:  Function <{function}> called without first calling 'glutInit'."))
}

/// freeglut's FREEGLUT_EXIT_IF_NO_WINDOW.
pub fn no_window(function: &str) -> ! {
    fatal(&format!(" ERROR:  Function <{function}> called with no current window defined."))
}
