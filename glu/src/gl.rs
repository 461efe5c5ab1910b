//! The GL entry points GLU calls, through the public C ABI of the loaded
//! libGL.so.1, with thin safe wrappers. The only `unsafe` GL calls of the crate.
#![allow(non_snake_case)]

pub const POINTS: u32 = 0x0000;
pub const LINE_STRIP: u32 = 0x0003;
pub const TRIANGLE_FAN: u32 = 0x0006;
pub const QUAD_STRIP: u32 = 0x0008;

mod sys {
    extern "C" {
        pub fn glBegin(mode: u32);
        pub fn glEnd();
        pub fn glVertex3f(x: f32, y: f32, z: f32);
        pub fn glNormal3f(x: f32, y: f32, z: f32);
        pub fn glTexCoord2f(s: f32, t: f32);
        pub fn glMultMatrixd(m: *const f64);
        pub fn glMultMatrixf(m: *const f32);
        pub fn glTranslated(x: f64, y: f64, z: f64);
        pub fn glTranslatef(x: f32, y: f32, z: f32);
        pub fn glScalef(x: f32, y: f32, z: f32);
        pub fn glOrtho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64);
    }
}

pub fn begin(mode: u32) {
    unsafe { sys::glBegin(mode) }
}
pub fn end() {
    unsafe { sys::glEnd() }
}
pub fn vertex(x: f32, y: f32, z: f32) {
    unsafe { sys::glVertex3f(x, y, z) }
}
pub fn normal(x: f32, y: f32, z: f32) {
    unsafe { sys::glNormal3f(x, y, z) }
}
pub fn tex_coord(s: f32, t: f32) {
    unsafe { sys::glTexCoord2f(s, t) }
}
pub fn mult_matrixd(m: &[f64; 16]) {
    unsafe { sys::glMultMatrixd(m.as_ptr()) }
}
pub fn mult_matrixf(m: &[f32; 16]) {
    unsafe { sys::glMultMatrixf(m.as_ptr()) }
}
pub fn translated(x: f64, y: f64, z: f64) {
    unsafe { sys::glTranslated(x, y, z) }
}
pub fn translatef(x: f32, y: f32, z: f32) {
    unsafe { sys::glTranslatef(x, y, z) }
}
pub fn scalef(x: f32, y: f32, z: f32) {
    unsafe { sys::glScalef(x, y, z) }
}
pub fn ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
    unsafe { sys::glOrtho(l, r, b, t, n, f) }
}
