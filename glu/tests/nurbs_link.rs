//! A C program written like the Red Book's surface.c and trim.c (NURBS
//! renderer, GLU_ERROR callback cast the old way, trimming loops) compiles
//! against include/GL/glu.h, links with `-lGLU` to our libGLU and draws:
//! the program is its own GL and counts the calls.

mod common;

#[test]
fn surface_c_and_trim_c_style_programs_link_and_draw() {
    let text = common::build_and_run("nurbs_program");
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
