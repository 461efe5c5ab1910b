//! The GL entry points GLUT uses, called through the public C ABI of whichever
//! libGL.so.1 the loader found. This module holds the `extern` block and thin
//! safe wrappers; the rest of the crate never touches a raw GL call.
#![allow(non_snake_case)]

use std::ffi::{c_char, c_void, CStr};

pub const LINES: u32 = 0x0001;
pub const LINE_LOOP: u32 = 0x0002;
pub const LINE_STRIP: u32 = 0x0003;
pub const TRIANGLES: u32 = 0x0004;
pub const TRIANGLE_STRIP: u32 = 0x0005;
pub const CURRENT_NORMAL: u32 = 0x0B02;
pub const CURRENT_TEXTURE_COORDS: u32 = 0x0B03;
pub const EXTENSIONS: u32 = 0x1F03;
pub const UNPACK_SWAP_BYTES: u32 = 0x0CF0;
pub const UNPACK_LSB_FIRST: u32 = 0x0CF1;
pub const UNPACK_ROW_LENGTH: u32 = 0x0CF2;
pub const UNPACK_SKIP_ROWS: u32 = 0x0CF3;
pub const UNPACK_SKIP_PIXELS: u32 = 0x0CF4;
pub const UNPACK_ALIGNMENT: u32 = 0x0CF5;
pub const CLIENT_PIXEL_STORE_BIT: u32 = 0x0000_0001;
pub const VERTEX_ARRAY: u32 = 0x8074;
pub const NORMAL_ARRAY: u32 = 0x8075;
pub const TEXTURE_COORD_ARRAY: u32 = 0x8078;

mod sys {
    use std::ffi::{c_char, c_void};
    extern "C" {
        pub fn glBegin(mode: u32);
        pub fn glEnd();
        pub fn glVertex2f(x: f32, y: f32);
        pub fn glVertex3fv(v: *const f32);
        pub fn glNormal3fv(v: *const f32);
        pub fn glTexCoord2fv(v: *const f32);
        pub fn glGetFloatv(pname: u32, out: *mut f32);
        pub fn glTranslatef(x: f32, y: f32, z: f32);
        pub fn glBitmap(w: i32, h: i32, xo: f32, yo: f32, xm: f32, ym: f32, bits: *const u8);
        pub fn glPixelStorei(pname: u32, v: i32);
        pub fn glPushClientAttrib(mask: u32);
        pub fn glPopClientAttrib();
        pub fn glDisableClientState(array: u32);
        pub fn glViewport(x: i32, y: i32, w: i32, h: i32);
        pub fn glFinish();
        pub fn glGetString(name: u32) -> *const c_char;
    }
    #[allow(dead_code)]
    pub type Unused = *const c_void;
}

pub fn begin(mode: u32) {
    unsafe { sys::glBegin(mode) }
}
pub fn end() {
    unsafe { sys::glEnd() }
}
pub fn vertex2(x: f32, y: f32) {
    unsafe { sys::glVertex2f(x, y) }
}
pub fn vertex3(v: &[f32; 3]) {
    unsafe { sys::glVertex3fv(v.as_ptr()) }
}
pub fn normal3(n: &[f32; 3]) {
    unsafe { sys::glNormal3fv(n.as_ptr()) }
}
pub fn tex_coord2(t: &[f32; 2]) {
    unsafe { sys::glTexCoord2fv(t.as_ptr()) }
}
/// glGetFloatv for queries that return at most four values.
pub fn get_float4(pname: u32) -> [f32; 4] {
    let mut out = [0.0f32; 16];
    unsafe { sys::glGetFloatv(pname, out.as_mut_ptr()) };
    [out[0], out[1], out[2], out[3]]
}
pub fn translate(x: f32, y: f32, z: f32) {
    unsafe { sys::glTranslatef(x, y, z) }
}
/// glBitmap; `bits` must hold `height` rows of ceil(width/8) bytes (unpack alignment 1).
pub fn bitmap(width: i32, height: i32, xorig: f32, yorig: f32, xmove: f32, ymove: f32, bits: &[u8]) {
    let need = (height.max(0) as usize) * ((width.max(0) as usize + 7) / 8);
    assert!(bits.len() >= need, "glyph data too short");
    let ptr = if need == 0 { std::ptr::null() } else { bits.as_ptr() };
    unsafe { sys::glBitmap(width, height, xorig, yorig, xmove, ymove, ptr) }
}
pub fn pixel_store(pname: u32, v: i32) {
    unsafe { sys::glPixelStorei(pname, v) }
}
pub fn push_client_attrib(mask: u32) {
    unsafe { sys::glPushClientAttrib(mask) }
}
pub fn pop_client_attrib() {
    unsafe { sys::glPopClientAttrib() }
}
pub fn disable_client_state(array: u32) {
    unsafe { sys::glDisableClientState(array) }
}
pub fn viewport(x: i32, y: i32, w: i32, h: i32) {
    unsafe { sys::glViewport(x, y, w, h) }
}
pub fn finish() {
    unsafe { sys::glFinish() }
}
/// glGetString as an owned string (empty when the GL returns NULL).
pub fn get_string(name: u32) -> String {
    let p = unsafe { sys::glGetString(name) };
    if p.is_null() {
        return String::new();
    }
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

/// Looks a symbol up in the process's global scope (the GL library and the
/// program); used for OSMesa and for glutGetProcAddress.
pub fn lookup(name: &CStr) -> *mut c_void {
    unsafe { libc::dlsym(libc::RTLD_DEFAULT, name.as_ptr() as *const c_char) }
}
