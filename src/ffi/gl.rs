//! GL 1.x entry points of the foundation: immediate mode, matrices, state,
//! queries, display lists.

use std::ffi::c_void;

use glam::{DMat4, DVec3, DVec4, Vec3A, Vec4};

use super::{command, immediate, out_slice, query, read, state_command};
use crate::consts::*;
use crate::display_list::ListMode;
use crate::enums::*;
use crate::error::GlError;
use crate::query::Value;

type GLenum = u32;
type GLboolean = u8;
type GLbitfield = u32;
type GLint = i32;
type GLsizei = i32;
type GLuint = u32;
type GLfloat = f32;
type GLdouble = f64;
type GLclampf = f32;
type GLclampd = f64;

/// Conversions of integer colour and normal components to floats (GL 2.1 table 2.9).
pub(super) trait Component: Copy {
    /// As a colour component: unsigned types map [0, max] to [0, 1],
    /// signed ones (2c + 1) / (2^b − 1) onto [−1, 1].
    fn normalized(self) -> f32;
    /// As a coordinate: the plain value.
    fn value(self) -> f32;
}

macro_rules! float_component {
    ($($t:ty),*) => {$(
        impl Component for $t {
            fn normalized(self) -> f32 { self as f32 }
            fn value(self) -> f32 { self as f32 }
        }
    )*};
}
float_component!(f32, f64);

macro_rules! unsigned_component {
    ($($t:ty),*) => {$(
        impl Component for $t {
            fn normalized(self) -> f32 { (self as f64 / <$t>::MAX as f64) as f32 }
            fn value(self) -> f32 { self as f32 }
        }
    )*};
}
unsigned_component!(u8, u16, u32);

macro_rules! signed_component {
    ($($t:ty),*) => {$(
        impl Component for $t {
            fn normalized(self) -> f32 {
                ((2.0 * self as f64 + 1.0) / (2.0 * <$t>::MAX as f64 + 1.0)) as f32
            }
            fn value(self) -> f32 { self as f32 }
        }
    )*};
}
signed_component!(i8, i16, i32);

// The per-vertex commands, as macros: each entry point gets a closure of
// its own type, so its panic guard is inlined into it (one function shared
// by all 24 glVertex entry points was not: a call and a spill a vertex).
macro_rules! vertex {
    ($v:expr) => {{
        let v: Vec4 = $v;
        command(move |c| c.vertex(v))
    }};
}

macro_rules! color {
    ($v:expr) => {{
        let v: Vec4 = $v;
        command(move |c| c.color(v))
    }};
}

macro_rules! normal {
    ($v:expr) => {{
        // One vector register: three f32 captures were stored 4 bytes at a
        // time and reloaded as 8, a failed store-to-load forward a call.
        let v: Vec3A = $v;
        command(move |c| c.normal(v))
    }};
}

macro_rules! tex_coord {
    ($v:expr) => {{
        let v: Vec4 = $v;
        command(move |c| c.tex_coord(v))
    }};
}

/// glVertex{2,3,4}{type}[v] for one component type.
macro_rules! vertex_family {
    ($t:ty => $v2:ident $v3:ident $v4:ident $v2v:ident $v3v:ident $v4v:ident) => {
        #[no_mangle]
        pub extern "C" fn $v2(x: $t, y: $t) {
            vertex!(Vec4::new(x.value(), y.value(), 0.0, 1.0))
        }
        #[no_mangle]
        pub extern "C" fn $v3(x: $t, y: $t, z: $t) {
            vertex!(Vec4::new(x.value(), y.value(), z.value(), 1.0))
        }
        #[no_mangle]
        pub extern "C" fn $v4(x: $t, y: $t, z: $t, w: $t) {
            vertex!(Vec4::new(x.value(), y.value(), z.value(), w.value()))
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v2v(v: *const $t) {
            if let Some([x, y]) = unsafe { read::<$t, 2>(v) } {
                $v2(x, y)
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v3v(v: *const $t) {
            if let Some([x, y, z]) = unsafe { read::<$t, 3>(v) } {
                $v3(x, y, z)
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $v4v(v: *const $t) {
            if let Some([x, y, z, w]) = unsafe { read::<$t, 4>(v) } {
                $v4(x, y, z, w)
            }
        }
    };
}
vertex_family!(i16 => glVertex2s glVertex3s glVertex4s glVertex2sv glVertex3sv glVertex4sv);
vertex_family!(i32 => glVertex2i glVertex3i glVertex4i glVertex2iv glVertex3iv glVertex4iv);
vertex_family!(f32 => glVertex2f glVertex3f glVertex4f glVertex2fv glVertex3fv glVertex4fv);
vertex_family!(f64 => glVertex2d glVertex3d glVertex4d glVertex2dv glVertex3dv glVertex4dv);

/// glColor{3,4}{type}[v] for one component type.
macro_rules! color_family {
    ($t:ty => $c3:ident $c4:ident $c3v:ident $c4v:ident) => {
        #[no_mangle]
        pub extern "C" fn $c3(r: $t, g: $t, b: $t) {
            color!(Vec4::new(r.normalized(), g.normalized(), b.normalized(), 1.0))
        }
        #[no_mangle]
        pub extern "C" fn $c4(r: $t, g: $t, b: $t, a: $t) {
            color!(Vec4::new(r.normalized(), g.normalized(), b.normalized(), a.normalized()))
        }
        #[no_mangle]
        pub unsafe extern "C" fn $c3v(v: *const $t) {
            if let Some([r, g, b]) = unsafe { read::<$t, 3>(v) } {
                $c3(r, g, b)
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $c4v(v: *const $t) {
            if let Some([r, g, b, a]) = unsafe { read::<$t, 4>(v) } {
                $c4(r, g, b, a)
            }
        }
    };
}
color_family!(i8 => glColor3b glColor4b glColor3bv glColor4bv);
color_family!(i16 => glColor3s glColor4s glColor3sv glColor4sv);
color_family!(i32 => glColor3i glColor4i glColor3iv glColor4iv);
color_family!(f32 => glColor3f glColor4f glColor3fv glColor4fv);
color_family!(f64 => glColor3d glColor4d glColor3dv glColor4dv);
color_family!(u8 => glColor3ub glColor4ub glColor3ubv glColor4ubv);
color_family!(u16 => glColor3us glColor4us glColor3usv glColor4usv);
color_family!(u32 => glColor3ui glColor4ui glColor3uiv glColor4uiv);

/// glSecondaryColor3{type}[v] (GL 1.4): components converted as glColor's.
macro_rules! secondary_color_family {
    ($t:ty => $c3:ident $c3v:ident) => {
        #[no_mangle]
        pub extern "C" fn $c3(r: $t, g: $t, b: $t) {
            // Captured as one vector register (see `normal!`).
            let v = Vec3A::new(r.normalized(), g.normalized(), b.normalized());
            command(move |c| c.secondary_color(v))
        }
        #[no_mangle]
        pub unsafe extern "C" fn $c3v(v: *const $t) {
            if let Some([r, g, b]) = unsafe { read::<$t, 3>(v) } {
                $c3(r, g, b)
            }
        }
    };
}
secondary_color_family!(i8 => glSecondaryColor3b glSecondaryColor3bv);
secondary_color_family!(i16 => glSecondaryColor3s glSecondaryColor3sv);
secondary_color_family!(i32 => glSecondaryColor3i glSecondaryColor3iv);
secondary_color_family!(f32 => glSecondaryColor3f glSecondaryColor3fv);
secondary_color_family!(f64 => glSecondaryColor3d glSecondaryColor3dv);
secondary_color_family!(u8 => glSecondaryColor3ub glSecondaryColor3ubv);
secondary_color_family!(u16 => glSecondaryColor3us glSecondaryColor3usv);
secondary_color_family!(u32 => glSecondaryColor3ui glSecondaryColor3uiv);

/// glIndex{type}[v]: the current colour index, stored as a float (unsigned
/// bytes are not normalised: glIndexub(200) is index 200, as Mesa).
macro_rules! index_family {
    ($t:ty => $i:ident $iv:ident) => {
        #[no_mangle]
        pub extern "C" fn $i(index: $t) {
            let index = index.value();
            command(move |c| c.index(index))
        }
        #[no_mangle]
        pub unsafe extern "C" fn $iv(v: *const $t) {
            if let Some([index]) = unsafe { read::<$t, 1>(v) } {
                $i(index)
            }
        }
    };
}
index_family!(i16 => glIndexs glIndexsv);
index_family!(i32 => glIndexi glIndexiv);
index_family!(f32 => glIndexf glIndexfv);
index_family!(f64 => glIndexd glIndexdv);
index_family!(u8 => glIndexub glIndexubv);

/// glNormal3{type}[v].
macro_rules! normal_family {
    ($t:ty => $n:ident $nv:ident) => {
        #[no_mangle]
        pub extern "C" fn $n(x: $t, y: $t, z: $t) {
            normal!(Vec3A::new(x.normalized(), y.normalized(), z.normalized()))
        }
        #[no_mangle]
        pub unsafe extern "C" fn $nv(v: *const $t) {
            if let Some([x, y, z]) = unsafe { read::<$t, 3>(v) } {
                $n(x, y, z)
            }
        }
    };
}
normal_family!(i8 => glNormal3b glNormal3bv);
normal_family!(i16 => glNormal3s glNormal3sv);
normal_family!(i32 => glNormal3i glNormal3iv);
normal_family!(f32 => glNormal3f glNormal3fv);
normal_family!(f64 => glNormal3d glNormal3dv);

/// glTexCoord{1,2,3,4}{type}[v].
macro_rules! tex_coord_family {
    ($t:ty => $t1:ident $t2:ident $t3:ident $t4:ident $t1v:ident $t2v:ident $t3v:ident $t4v:ident) => {
        #[no_mangle]
        pub extern "C" fn $t1(s: $t) {
            tex_coord!(Vec4::new(s.value(), 0.0, 0.0, 1.0))
        }
        #[no_mangle]
        pub extern "C" fn $t2(s: $t, t: $t) {
            tex_coord!(Vec4::new(s.value(), t.value(), 0.0, 1.0))
        }
        #[no_mangle]
        pub extern "C" fn $t3(s: $t, t: $t, r: $t) {
            tex_coord!(Vec4::new(s.value(), t.value(), r.value(), 1.0))
        }
        #[no_mangle]
        pub extern "C" fn $t4(s: $t, t: $t, r: $t, q: $t) {
            tex_coord!(Vec4::new(s.value(), t.value(), r.value(), q.value()))
        }
        #[no_mangle]
        pub unsafe extern "C" fn $t1v(v: *const $t) {
            if let Some([s]) = unsafe { read::<$t, 1>(v) } {
                $t1(s)
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $t2v(v: *const $t) {
            if let Some([s, t]) = unsafe { read::<$t, 2>(v) } {
                $t2(s, t)
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $t3v(v: *const $t) {
            if let Some([s, t, r]) = unsafe { read::<$t, 3>(v) } {
                $t3(s, t, r)
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $t4v(v: *const $t) {
            if let Some([s, t, r, q]) = unsafe { read::<$t, 4>(v) } {
                $t4(s, t, r, q)
            }
        }
    };
}
tex_coord_family!(i16 => glTexCoord1s glTexCoord2s glTexCoord3s glTexCoord4s glTexCoord1sv glTexCoord2sv glTexCoord3sv glTexCoord4sv);
tex_coord_family!(i32 => glTexCoord1i glTexCoord2i glTexCoord3i glTexCoord4i glTexCoord1iv glTexCoord2iv glTexCoord3iv glTexCoord4iv);
tex_coord_family!(f32 => glTexCoord1f glTexCoord2f glTexCoord3f glTexCoord4f glTexCoord1fv glTexCoord2fv glTexCoord3fv glTexCoord4fv);
tex_coord_family!(f64 => glTexCoord1d glTexCoord2d glTexCoord3d glTexCoord4d glTexCoord1dv glTexCoord2dv glTexCoord3dv glTexCoord4dv);

/// glRect{type}[v].
macro_rules! rect_family {
    ($t:ty => $r:ident $rv:ident) => {
        #[no_mangle]
        pub extern "C" fn $r(x1: $t, y1: $t, x2: $t, y2: $t) {
            let (x1, y1, x2, y2) = (x1.value(), y1.value(), x2.value(), y2.value());
            command(move |c| c.rect(x1, y1, x2, y2))
        }
        #[no_mangle]
        pub unsafe extern "C" fn $rv(v1: *const $t, v2: *const $t) {
            if let (Some([x1, y1]), Some([x2, y2])) = unsafe { (read::<$t, 2>(v1), read::<$t, 2>(v2)) } {
                $r(x1, y1, x2, y2)
            }
        }
    };
}
rect_family!(i16 => glRects glRectsv);
rect_family!(i32 => glRecti glRectiv);
rect_family!(f32 => glRectf glRectfv);
rect_family!(f64 => glRectd glRectdv);

#[no_mangle]
pub extern "C" fn glBegin(mode: GLenum) {
    command(move |c| c.begin(PrimitiveMode::try_from(mode)?))
}

#[no_mangle]
pub extern "C" fn glEnd() {
    command(|c| c.end())
}

#[no_mangle]
pub extern "C" fn glEdgeFlag(flag: GLboolean) {
    command(move |c| c.edge_flag(flag != 0))
}

#[no_mangle]
pub unsafe extern "C" fn glEdgeFlagv(flag: *const GLboolean) {
    if let Some([f]) = unsafe { read::<GLboolean, 1>(flag) } {
        glEdgeFlag(f)
    }
}

// Matrices.

#[no_mangle]
pub extern "C" fn glMatrixMode(mode: GLenum) {
    state_command(move |c| c.matrix_mode(MatrixMode::try_from(mode)?))
}

#[no_mangle]
pub extern "C" fn glLoadIdentity() {
    state_command(|c| c.load_identity())
}

fn matrix_from<T: Copy + Into<f64>>(m: [T; 16]) -> DMat4 {
    DMat4::from_cols_array(&m.map(Into::into))
}

#[no_mangle]
pub unsafe extern "C" fn glLoadMatrixf(m: *const GLfloat) {
    if let Some(m) = unsafe { read::<GLfloat, 16>(m) } {
        let m = matrix_from(m);
        state_command(move |c| c.load_matrix(m))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glLoadMatrixd(m: *const GLdouble) {
    if let Some(m) = unsafe { read::<GLdouble, 16>(m) } {
        let m = matrix_from(m);
        state_command(move |c| c.load_matrix(m))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glMultMatrixf(m: *const GLfloat) {
    if let Some(m) = unsafe { read::<GLfloat, 16>(m) } {
        let m = matrix_from(m);
        state_command(move |c| c.mult_matrix(m))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glMultMatrixd(m: *const GLdouble) {
    if let Some(m) = unsafe { read::<GLdouble, 16>(m) } {
        let m = matrix_from(m);
        state_command(move |c| c.mult_matrix(m))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glLoadTransposeMatrixf(m: *const GLfloat) {
    if let Some(m) = unsafe { read::<GLfloat, 16>(m) } {
        let m = matrix_from(m).transpose();
        state_command(move |c| c.load_matrix(m))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glLoadTransposeMatrixd(m: *const GLdouble) {
    if let Some(m) = unsafe { read::<GLdouble, 16>(m) } {
        let m = matrix_from(m).transpose();
        state_command(move |c| c.load_matrix(m))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glMultTransposeMatrixf(m: *const GLfloat) {
    if let Some(m) = unsafe { read::<GLfloat, 16>(m) } {
        let m = matrix_from(m).transpose();
        state_command(move |c| c.mult_matrix(m))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glMultTransposeMatrixd(m: *const GLdouble) {
    if let Some(m) = unsafe { read::<GLdouble, 16>(m) } {
        let m = matrix_from(m).transpose();
        state_command(move |c| c.mult_matrix(m))
    }
}

#[no_mangle]
pub extern "C" fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat) {
    glTranslated(x as f64, y as f64, z as f64)
}

#[no_mangle]
pub extern "C" fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble) {
    state_command(move |c| c.translate(DVec3::new(x, y, z)))
}

#[no_mangle]
pub extern "C" fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat) {
    glScaled(x as f64, y as f64, z as f64)
}

#[no_mangle]
pub extern "C" fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble) {
    state_command(move |c| c.scale(DVec3::new(x, y, z)))
}

#[no_mangle]
pub extern "C" fn glRotatef(angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
    glRotated(angle as f64, x as f64, y as f64, z as f64)
}

#[no_mangle]
pub extern "C" fn glRotated(angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) {
    state_command(move |c| c.rotate(angle, DVec3::new(x, y, z)))
}

#[no_mangle]
pub extern "C" fn glFrustum(l: GLdouble, r: GLdouble, b: GLdouble, t: GLdouble, n: GLdouble, f: GLdouble) {
    state_command(move |c| c.frustum(l, r, b, t, n, f))
}

#[no_mangle]
pub extern "C" fn glOrtho(l: GLdouble, r: GLdouble, b: GLdouble, t: GLdouble, n: GLdouble, f: GLdouble) {
    state_command(move |c| c.ortho(l, r, b, t, n, f))
}

#[no_mangle]
pub extern "C" fn glPushMatrix() {
    state_command(|c| c.push_matrix())
}

#[no_mangle]
pub extern "C" fn glPopMatrix() {
    state_command(|c| c.pop_matrix())
}

#[no_mangle]
pub extern "C" fn glViewport(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    state_command(move |c| c.viewport(x, y, width, height))
}

#[no_mangle]
pub extern "C" fn glDepthRange(near: GLclampd, far: GLclampd) {
    state_command(move |c| c.depth_range(near, far))
}

#[no_mangle]
pub unsafe extern "C" fn glClipPlane(plane: GLenum, equation: *const GLdouble) {
    if let Some(e) = unsafe { read::<GLdouble, 4>(equation) } {
        let index = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
        state_command(move |c| c.clip_plane(index, DVec4::from_array(e)))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetClipPlane(plane: GLenum, equation: *mut GLdouble) {
    let index = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
    let value = query(|c| c.get_clip_plane(index).map(Some));
    if let (Some(v), Some(out)) = (value, unsafe { out_slice(equation, 4) }) {
        out.copy_from_slice(&v);
    }
}

// Capabilities, hints, errors, strings.

#[no_mangle]
pub extern "C" fn glEnable(cap: GLenum) {
    state_command(move |c| c.set_capability(Capability::try_from(cap)?, true))
}

#[no_mangle]
pub extern "C" fn glDisable(cap: GLenum) {
    state_command(move |c| c.set_capability(Capability::try_from(cap)?, false))
}

#[no_mangle]
pub extern "C" fn glIsEnabled(cap: GLenum) -> GLboolean {
    query(|c| {
        c.require_outside_begin_end()?;
        Ok(c.is_enabled(Capability::try_from(cap)?) as GLboolean)
    })
}

#[no_mangle]
pub extern "C" fn glHint(target: GLenum, mode: GLenum) {
    state_command(move |c| c.hint(HintTarget::try_from(target)?, HintMode::try_from(mode)?))
}

#[no_mangle]
pub extern "C" fn glFlush() {
    immediate(|c| c.finish())
}

#[no_mangle]
pub extern "C" fn glFinish() {
    immediate(|c| c.finish())
}

#[no_mangle]
pub extern "C" fn glGetError() -> GLenum {
    query(|c| Ok(c.take_error()))
}

#[no_mangle]
pub extern "C" fn glGetString(name: GLenum) -> *const u8 {
    let text: Option<&'static str> = query(|c| {
        c.require_outside_begin_end()?;
        Ok(Some(c.string(StringName::try_from(name)?)))
    });
    text.map_or(std::ptr::null(), str::as_ptr)
}

/// Writes a query's value into the caller's array with `convert`.
unsafe fn write_query<T: Copy>(pname: GLenum, params: *mut T, convert: impl FnOnce(&Value) -> Vec<T>) {
    let value: Option<Value> = query(|c| c.query(pname).map(Some));
    if let Some(value) = value {
        let values = convert(&value);
        if let Some(out) = unsafe { out_slice(params, values.len()) } {
            out.copy_from_slice(&values);
        }
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetBooleanv(pname: GLenum, params: *mut GLboolean) {
    unsafe { write_query(pname, params, |v| v.as_bools().into_iter().map(|b| b as u8).collect()) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetIntegerv(pname: GLenum, params: *mut GLint) {
    unsafe { write_query(pname, params, Value::as_ints) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetFloatv(pname: GLenum, params: *mut GLfloat) {
    unsafe { write_query(pname, params, |v| v.as_doubles().into_iter().map(|d| d as f32).collect()) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetDoublev(pname: GLenum, params: *mut GLdouble) {
    unsafe { write_query(pname, params, Value::as_doubles) }
}

// Rasterization state.

#[no_mangle]
pub extern "C" fn glShadeModel(mode: GLenum) {
    state_command(move |c| c.shade_model(ShadeModel::try_from(mode)?))
}

#[no_mangle]
pub extern "C" fn glCullFace(mode: GLenum) {
    state_command(move |c| c.cull_face(Face::try_from(mode)?))
}

#[no_mangle]
pub extern "C" fn glFrontFace(mode: GLenum) {
    state_command(move |c| c.front_face(FrontFace::try_from(mode)?))
}

#[no_mangle]
pub extern "C" fn glPolygonMode(face: GLenum, mode: GLenum) {
    state_command(move |c| c.polygon_mode(Face::try_from(face)?, PolygonMode::try_from(mode)?))
}

#[no_mangle]
pub extern "C" fn glPointSize(size: GLfloat) {
    state_command(move |c| c.point_size(size))
}

/// glPointParameter{f,i}[v] (GL 1.4). A null pointer is ignored.
fn point_parameter(pname: GLenum, values: Vec<f32>) {
    state_command(move |c| c.point_parameter(pname, &values))
}

/// How many values a glPointParameter*v pname takes.
fn point_parameter_count(pname: GLenum) -> usize {
    if pname == GL_POINT_DISTANCE_ATTENUATION { 3 } else { 1 }
}

#[no_mangle]
pub extern "C" fn glPointParameterf(pname: GLenum, param: GLfloat) {
    point_parameter(pname, vec![param])
}

#[no_mangle]
pub extern "C" fn glPointParameteri(pname: GLenum, param: GLint) {
    point_parameter(pname, vec![param as f32])
}

#[no_mangle]
pub unsafe extern "C" fn glPointParameterfv(pname: GLenum, params: *const GLfloat) {
    let values = if point_parameter_count(pname) == 3 {
        unsafe { read::<GLfloat, 3>(params) }.map(|v| v.to_vec())
    } else {
        unsafe { read::<GLfloat, 1>(params) }.map(|v| v.to_vec())
    };
    if let Some(values) = values {
        point_parameter(pname, values)
    }
}

#[no_mangle]
pub unsafe extern "C" fn glPointParameteriv(pname: GLenum, params: *const GLint) {
    let values = if point_parameter_count(pname) == 3 {
        unsafe { read::<GLint, 3>(params) }.map(|v| v.map(|x| x as f32).to_vec())
    } else {
        unsafe { read::<GLint, 1>(params) }.map(|v| v.map(|x| x as f32).to_vec())
    };
    if let Some(values) = values {
        point_parameter(pname, values)
    }
}

#[no_mangle]
pub extern "C" fn glLineWidth(width: GLfloat) {
    state_command(move |c| c.line_width(width))
}

// Per-fragment state and clearing.

#[no_mangle]
pub extern "C" fn glDepthFunc(func: GLenum) {
    state_command(move |c| c.depth_func(CompareFunc::try_from(func)?))
}

#[no_mangle]
pub extern "C" fn glDepthMask(flag: GLboolean) {
    state_command(move |c| c.depth_mask(flag != 0))
}

#[no_mangle]
pub extern "C" fn glColorMask(r: GLboolean, g: GLboolean, b: GLboolean, a: GLboolean) {
    state_command(move |c| c.color_mask([r != 0, g != 0, b != 0, a != 0]))
}

#[no_mangle]
pub extern "C" fn glScissor(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    state_command(move |c| c.scissor(x, y, width, height))
}

#[no_mangle]
pub extern "C" fn glClearColor(r: GLclampf, g: GLclampf, b: GLclampf, a: GLclampf) {
    state_command(move |c| c.clear_color(Vec4::new(r, g, b, a)))
}

#[no_mangle]
pub extern "C" fn glClearDepth(depth: GLclampd) {
    state_command(move |c| c.clear_depth(depth))
}

#[no_mangle]
pub extern "C" fn glClearStencil(s: GLint) {
    state_command(move |c| c.clear_stencil(s))
}

#[no_mangle]
pub extern "C" fn glClear(mask: GLbitfield) {
    state_command(move |c| c.clear(mask))
}

// Display lists.

#[no_mangle]
pub extern "C" fn glGenLists(range: GLsizei) -> GLuint {
    query(|c| c.gen_lists(range))
}

#[no_mangle]
pub extern "C" fn glNewList(list: GLuint, mode: GLenum) {
    immediate(|c| {
        let mode = match mode {
            GL_COMPILE => ListMode::Compile,
            GL_COMPILE_AND_EXECUTE => ListMode::CompileAndExecute,
            _ => return Err(GlError::InvalidEnum),
        };
        c.new_list(list, mode)
    })
}

#[no_mangle]
pub extern "C" fn glEndList() {
    immediate(|c| c.end_list())
}

#[no_mangle]
pub extern "C" fn glCallList(list: GLuint) {
    command(move |c| c.call_list(list))
}

/// The list names of glCallLists, decoded from the caller's array.
unsafe fn list_names(n: GLsizei, ty: GLenum, lists: *const c_void) -> Result<Vec<u32>, GlError> {
    if n < 0 {
        return Err(GlError::InvalidValue);
    }
    let n = n as usize;
    let size = match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT | GL_2_BYTES => 2,
        GL_3_BYTES => 3,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT | GL_4_BYTES => 4,
        _ => return Err(GlError::InvalidEnum),
    };
    if n == 0 {
        return Ok(Vec::new());
    }
    if lists.is_null() {
        // No error in the spec; Mesa ignores the call too.
        return Ok(Vec::new());
    }
    // SAFETY: GL's contract: `lists` holds n values of `ty`.
    let bytes = unsafe { std::slice::from_raw_parts(lists as *const u8, n * size) };
    let names = bytes
        .chunks_exact(size)
        .map(|b| match ty {
            GL_BYTE => b[0] as i8 as i32 as u32,
            GL_UNSIGNED_BYTE => b[0] as u32,
            GL_SHORT => i16::from_ne_bytes([b[0], b[1]]) as i32 as u32,
            GL_UNSIGNED_SHORT => u16::from_ne_bytes([b[0], b[1]]) as u32,
            GL_INT => i32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as u32,
            GL_UNSIGNED_INT => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
            GL_FLOAT => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as u32,
            GL_2_BYTES => (b[0] as u32) << 8 | b[1] as u32,
            GL_3_BYTES => (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32,
            _ => (b[0] as u32) << 24 | (b[1] as u32) << 16 | (b[2] as u32) << 8 | b[3] as u32,
        })
        .collect();
    Ok(names)
}

#[no_mangle]
pub unsafe extern "C" fn glCallLists(n: GLsizei, ty: GLenum, lists: *const c_void) {
    match unsafe { list_names(n, ty, lists) } {
        Ok(names) => command(move |c| {
            let base = c.lists.base;
            for &name in &names {
                c.call_list(base.wrapping_add(name))?;
            }
            Ok(())
        }),
        Err(e) => command(move |_| Err(e)),
    }
}

#[no_mangle]
pub extern "C" fn glListBase(base: GLuint) {
    state_command(move |c| {
        c.lists.base = base;
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glDeleteLists(list: GLuint, range: GLsizei) {
    immediate(|c| c.delete_lists(list, range))
}

#[no_mangle]
pub extern "C" fn glIsList(list: GLuint) -> GLboolean {
    query(|c| {
        c.require_outside_begin_end()?;
        Ok(c.lists.is_list(list) as GLboolean)
    })
}
