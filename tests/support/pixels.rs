//! A core-API context for tests: made with a window-sized projection, and
//! its colour buffer read back.

use fixedgl::consts::*;
use fixedgl::context::{Context, Visual};
use fixedgl::framebuffer::{ColorFormat, ColorLayout};
use fixedgl::pixels::PixelFormat;

/// An RGBA context drawing into a `w` × `h` buffer with a 24-bit depth
/// buffer, object coordinates mapped to window pixels (glOrtho(0, w, 0, h)).
pub fn window_context(w: usize, h: usize) -> Context {
    let mut c = Context::new(Visual { format: ColorFormat::Rgba, depth_bits: 24, stencil_bits: 0, accum_bits: 0 });
    let layout = ColorLayout { format: ColorFormat::Rgba, width: w, height: h, row_length: w, y_up: true };
    assert!(c.attach_drawable(Box::new(vec![0u8; w * h * 4]), layout));
    c.matrix_mode(fixedgl::enums::MatrixMode::Projection).unwrap();
    c.ortho(0.0, w as f64, 0.0, h as f64, -1.0, 1.0).unwrap();
    c.matrix_mode(fixedgl::enums::MatrixMode::Modelview).unwrap();
    c
}

/// The whole `w` × `h` colour buffer as RGBA bytes, after finishing every
/// deferred draw; fails the test if a GL error is pending.
pub fn read_rgba(c: &mut Context, w: usize, h: usize) -> Vec<u8> {
    c.flush_vertices();
    let format = PixelFormat::decode(GL_RGBA, GL_UNSIGNED_BYTE).unwrap();
    let mut out = vec![0u8; c.read_pixels_len(w as i32, h as i32, format)];
    c.read_pixels(0, 0, w as i32, h as i32, GL_RGBA, GL_UNSIGNED_BYTE, &mut out).unwrap();
    assert_eq!(c.error, None, "a GL error is pending");
    out
}
