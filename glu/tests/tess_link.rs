//! A C program written like the Red Book's tess.c (gluNewTess, callbacks
//! cast the old way, GLU 1.0 calls) compiles against include/GL/glu.h and
//! links with `-lGLU` to our libGLU unmodified, and draws the right areas.

mod common;

#[test]
fn a_tess_c_style_program_links_and_draws_the_right_areas() {
    let text = common::build_and_run("tess_program");
    let value = |key: &str| -> f64 {
        let line = text.lines().find(|l| l.starts_with(key)).unwrap_or_else(|| panic!("no `{key}` in\n{text}"));
        line.rsplit(' ').next().unwrap().parse().unwrap()
    };
    // 150 x 150 minus the triangle (base 100, height 100).
    assert!((value("hole ") - 17500.0).abs() < 1e-6, "{text}");
    assert!((value("glu10 ") - 17500.0).abs() < 1e-6, "{text}");
    // The star is given clockwise: with a computed normal its windings are
    // positive (NEGATIVE keeps nothing) and the triangles keep its
    // orientation, so their areas add up negative, as with SGI's libGLU
    // (which prints the same figures to within 4e-4, its crossings being
    // rounded differently). Points: winding 1, the middle pentagon: 2.
    for (key, want) in [("star 0 ", -6250.0), ("star 1 ", -8750.0), ("star 2 ", -8750.0), ("star 3 ", 0.0), ("star 4 ", -2500.0)] {
        assert!((value(key) - want).abs() < 1e-6, "{key}: want {want}\n{text}");
    }
    // The vertex given outside a polygon, then gluTessEndPolygon: SGI's
    // three errors in SGI's order.
    let errors: Vec<&str> = text.lines().filter(|l| l.starts_with("error")).collect();
    assert_eq!(errors.len(), 3, "{text}");
    assert!(errors[0].contains("gluTessBeginPolygon"), "{text}");
    assert!(errors[1].contains("gluTessBeginContour"), "{text}");
    assert!(errors[2].contains("gluTessEndContour"), "{text}");
}
