//! Rasterization commands of lines and points: glLineStipple.
//! (glLineWidth, glPointSize and glPolygonMode live in `gl.rs`.)

use super::state_command;
type GLint = i32;
type GLushort = u16;

#[no_mangle]
pub extern "C" fn glLineStipple(factor: GLint, pattern: GLushort) {
    state_command(move |c| c.line_stipple(factor, pattern))
}
