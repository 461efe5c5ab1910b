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
        pub fn glGetIntegerv(pname: u32, out: *mut i32);
        pub fn glPixelStorei(pname: u32, value: i32);
        pub fn glGetTexLevelParameteriv(target: u32, level: i32, pname: u32, out: *mut i32);
        pub fn glTexImage1D(target: u32, level: i32, internal: i32, w: i32, border: i32, format: u32, ty: u32, pixels: *const u8);
        pub fn glTexImage2D(
            target: u32, level: i32, internal: i32, w: i32, h: i32, border: i32, format: u32, ty: u32,
            pixels: *const u8,
        );
        pub fn glTexImage3D(
            target: u32, level: i32, internal: i32, w: i32, h: i32, d: i32, border: i32, format: u32, ty: u32,
            pixels: *const u8,
        );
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

pub fn get_integer(pname: u32) -> i32 {
    let mut v = 0;
    unsafe { sys::glGetIntegerv(pname, &mut v) };
    v
}
pub fn pixel_store(pname: u32, value: i32) {
    unsafe { sys::glPixelStorei(pname, value) }
}
pub fn tex_level_parameter(target: u32, level: i32, pname: u32) -> i32 {
    let mut v = 0;
    unsafe { sys::glGetTexLevelParameteriv(target, level, pname, &mut v) };
    v
}
/// `pixels` None uploads no data (proxies); otherwise it holds the whole
/// image, tightly packed as the current unpack state describes.
pub fn tex_image_1d(target: u32, level: i32, internal: i32, w: i32, format: u32, ty: u32, pixels: Option<&[u8]>) {
    let p = pixels.map_or(std::ptr::null(), |p| p.as_ptr());
    unsafe { sys::glTexImage1D(target, level, internal, w, 0, format, ty, p) }
}
#[allow(clippy::too_many_arguments)]
pub fn tex_image_2d(target: u32, level: i32, internal: i32, w: i32, h: i32, format: u32, ty: u32, pixels: Option<&[u8]>) {
    let p = pixels.map_or(std::ptr::null(), |p| p.as_ptr());
    unsafe { sys::glTexImage2D(target, level, internal, w, h, 0, format, ty, p) }
}
#[allow(clippy::too_many_arguments)]
pub fn tex_image_3d(
    target: u32, level: i32, internal: i32, w: i32, h: i32, d: i32, format: u32, ty: u32, pixels: Option<&[u8]>,
) {
    let p = pixels.map_or(std::ptr::null(), |p| p.as_ptr());
    unsafe { sys::glTexImage3D(target, level, internal, w, h, d, 0, format, ty, p) }
}

pub const TRIANGLES: u32 = 0x0004;
pub const FILL: u32 = 0x1B02;
pub const LINE: u32 = 0x1B01;
pub const FRONT: u32 = 0x0404;
pub const BACK: u32 = 0x0405;
pub const FRONT_AND_BACK: u32 = 0x0408;
pub const EVAL_BIT: u32 = 0x0001_0000;
pub const MODELVIEW_MATRIX: u32 = 0x0BA6;
pub const PROJECTION_MATRIX: u32 = 0x0BA7;
pub const VIEWPORT: u32 = 0x0BA2;
pub const POLYGON_MODE: u32 = 0x0B40;

mod eval_sys {
    extern "C" {
        pub fn glMap1f(target: u32, u1: f32, u2: f32, stride: i32, order: i32, points: *const f32);
        pub fn glMap2f(
            target: u32, u1: f32, u2: f32, ustride: i32, uorder: i32, v1: f32, v2: f32, vstride: i32, vorder: i32,
            points: *const f32,
        );
        pub fn glMapGrid1f(n: i32, u1: f32, u2: f32);
        pub fn glMapGrid2d(nu: i32, u1: f64, u2: f64, nv: i32, v1: f64, v2: f64);
        pub fn glEvalMesh1(mode: u32, i1: i32, i2: i32);
        pub fn glEvalMesh2(mode: u32, i1: i32, i2: i32, j1: i32, j2: i32);
        pub fn glEvalCoord2f(u: f32, v: f32);
        pub fn glEnable(cap: u32);
        pub fn glPushAttrib(mask: u32);
        pub fn glPopAttrib();
        pub fn glPolygonMode(face: u32, mode: u32);
        pub fn glGetFloatv(pname: u32, out: *mut f32);
    }
}

/// `points` holds `order` points of `stride` floats (the last may be short).
pub fn map1(target: u32, u1: f32, u2: f32, stride: usize, order: usize, points: &[f32]) {
    assert!(points.len() > (order - 1) * stride);
    unsafe { eval_sys::glMap1f(target, u1, u2, stride as i32, order as i32, points.as_ptr()) }
}
/// `points` is u-major: point (i, j) at `i * ustride + j * vstride`.
#[allow(clippy::too_many_arguments)]
pub fn map2(
    target: u32, u: (f32, f32), ustride: usize, uorder: usize, v: (f32, f32), vstride: usize, vorder: usize,
    points: &[f32],
) {
    assert!(points.len() > (uorder - 1) * ustride + (vorder - 1) * vstride);
    unsafe {
        eval_sys::glMap2f(
            target, u.0, u.1, ustride as i32, uorder as i32, v.0, v.1, vstride as i32, vorder as i32, points.as_ptr(),
        )
    }
}
pub fn map_grid1(n: i32, u1: f32, u2: f32) {
    unsafe { eval_sys::glMapGrid1f(n, u1, u2) }
}
pub fn map_grid2(nu: i32, u1: f64, u2: f64, nv: i32, v1: f64, v2: f64) {
    unsafe { eval_sys::glMapGrid2d(nu, u1, u2, nv, v1, v2) }
}
pub fn eval_mesh1(mode: u32, i1: i32, i2: i32) {
    unsafe { eval_sys::glEvalMesh1(mode, i1, i2) }
}
pub fn eval_mesh2(mode: u32, i1: i32, i2: i32, j1: i32, j2: i32) {
    unsafe { eval_sys::glEvalMesh2(mode, i1, i2, j1, j2) }
}
pub fn eval_coord2(u: f32, v: f32) {
    unsafe { eval_sys::glEvalCoord2f(u, v) }
}
pub fn enable(cap: u32) {
    unsafe { eval_sys::glEnable(cap) }
}
pub fn push_attrib(mask: u32) {
    unsafe { eval_sys::glPushAttrib(mask) }
}
pub fn pop_attrib() {
    unsafe { eval_sys::glPopAttrib() }
}
pub fn polygon_mode(face: u32, mode: u32) {
    unsafe { eval_sys::glPolygonMode(face, mode) }
}
/// A matrix query (16 floats).
pub fn get_matrix(pname: u32) -> [f32; 16] {
    let mut m = [0.0; 16];
    unsafe { eval_sys::glGetFloatv(pname, m.as_mut_ptr()) };
    m
}
/// A query answering with up to four integers (the viewport, the polygon modes).
pub fn get_integers(pname: u32) -> [i32; 4] {
    let mut v = [0; 4];
    unsafe { sys::glGetIntegerv(pname, v.as_mut_ptr()) };
    v
}
