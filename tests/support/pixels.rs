//! Reading a core-API context's colour buffer back in tests.

use fixedgl::consts::*;
use fixedgl::context::Context;
use fixedgl::pixels::PixelFormat;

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
