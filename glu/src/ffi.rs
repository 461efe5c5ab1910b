//! The exported GLU C ABI: argument conversion (the only pointer reads of
//! the crate) and a panic guard around each call.
#![allow(non_snake_case)]

use crate::quadric::{ErrorFn, Quadric};
use crate::mipmap::{self, Client, ClientMut};
use crate::{project, strings, tess};
use std::ffi::{c_char, c_int, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

fn guard<R>(default: R, f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|_| {
        eprintln!("GLU: internal error (panic caught at the C boundary)");
        default
    })
}

fn mat(p: *const f64) -> Option<project::Mat4> {
    (!p.is_null()).then(|| {
        let mut m = [0.0; 16];
        for (i, v) in m.iter_mut().enumerate() {
            *v = unsafe { *p.add(i) };
        }
        m
    })
}

fn viewport(p: *const c_int) -> Option<[i32; 4]> {
    (!p.is_null()).then(|| unsafe { [*p, *p.add(1), *p.add(2), *p.add(3)] })
}

fn store(ptrs: &[*mut f64], vals: &[f64]) {
    for (p, v) in ptrs.iter().zip(vals) {
        if !p.is_null() {
            unsafe { **p = *v };
        }
    }
}

fn quadric<'a>(q: *mut Quadric) -> Option<&'a mut Quadric> {
    unsafe { q.as_mut() }
}

#[no_mangle]
pub extern "C" fn gluPerspective(fovy: f64, aspect: f64, near: f64, far: f64) {
    guard((), || project::perspective(fovy, aspect, near, far))
}

#[no_mangle]
pub extern "C" fn gluLookAt(ex: f64, ey: f64, ez: f64, cx: f64, cy: f64, cz: f64, ux: f64, uy: f64, uz: f64) {
    guard((), || project::look_at([ex, ey, ez], [cx, cy, cz], [ux, uy, uz]))
}

#[no_mangle]
pub extern "C" fn gluOrtho2D(l: f64, r: f64, b: f64, t: f64) {
    guard((), || project::ortho2d(l, r, b, t))
}

#[no_mangle]
pub extern "C" fn gluPickMatrix(x: f64, y: f64, dx: f64, dy: f64, vp: *const c_int) {
    guard((), || {
        if let Some(vp) = viewport(vp) {
            project::pick_matrix(x, y, dx, dy, vp)
        }
    })
}

#[no_mangle]
pub extern "C" fn gluProject(
    ox: f64, oy: f64, oz: f64, model: *const f64, proj: *const f64, vp: *const c_int,
    wx: *mut f64, wy: *mut f64, wz: *mut f64,
) -> c_int {
    guard(0, || {
        let (Some(m), Some(p), Some(v)) = (mat(model), mat(proj), viewport(vp)) else { return 0 };
        match project::project([ox, oy, oz], &m, &p, v) {
            Some(w) => {
                store(&[wx, wy, wz], &w);
                1
            }
            None => 0,
        }
    })
}

#[no_mangle]
pub extern "C" fn gluUnProject(
    wx: f64, wy: f64, wz: f64, model: *const f64, proj: *const f64, vp: *const c_int,
    ox: *mut f64, oy: *mut f64, oz: *mut f64,
) -> c_int {
    guard(0, || {
        let (Some(m), Some(p), Some(v)) = (mat(model), mat(proj), viewport(vp)) else { return 0 };
        match project::unproject([wx, wy, wz], &m, &p, v) {
            Some(o) => {
                store(&[ox, oy, oz], &o);
                1
            }
            None => 0,
        }
    })
}

#[no_mangle]
pub extern "C" fn gluUnProject4(
    wx: f64, wy: f64, wz: f64, cw: f64, model: *const f64, proj: *const f64, vp: *const c_int,
    near: f64, far: f64, ox: *mut f64, oy: *mut f64, oz: *mut f64, ow: *mut f64,
) -> c_int {
    guard(0, || {
        let (Some(m), Some(p), Some(v)) = (mat(model), mat(proj), viewport(vp)) else { return 0 };
        match project::unproject4([wx, wy, wz, cw], &m, &p, v, Some((near, far))) {
            Some(o) => {
                store(&[ox, oy, oz, ow], &o);
                1
            }
            None => 0,
        }
    })
}

#[no_mangle]
pub extern "C" fn gluErrorString(code: u32) -> *const u8 {
    guard(std::ptr::null(), || strings::error_string(code).map_or(std::ptr::null(), |s| s.as_ptr()))
}

#[no_mangle]
pub extern "C" fn gluGetString(name: u32) -> *const u8 {
    guard(std::ptr::null(), || strings::get_string(name).map_or(std::ptr::null(), |s| s.as_ptr()))
}

#[no_mangle]
pub extern "C" fn gluCheckExtension(name: *const u8, list: *const u8) -> u8 {
    guard(0, || {
        if name.is_null() || list.is_null() {
            return 0;
        }
        let n = unsafe { CStr::from_ptr(name as *const c_char) }.to_bytes();
        let l = unsafe { CStr::from_ptr(list as *const c_char) }.to_bytes();
        strings::check_extension(n, l) as u8
    })
}

#[no_mangle]
pub extern "C" fn gluNewQuadric() -> *mut Quadric {
    guard(std::ptr::null_mut(), || Box::into_raw(Box::default()))
}

#[no_mangle]
pub extern "C" fn gluDeleteQuadric(q: *mut Quadric) {
    guard((), || {
        if !q.is_null() {
            drop(unsafe { Box::from_raw(q) });
        }
    })
}

macro_rules! quadric_setter {
    ($($name:ident($arg:ident: $ty:ty) => $method:ident;)*) => { $(
        #[no_mangle]
        pub extern "C" fn $name(q: *mut Quadric, $arg: $ty) {
            guard((), || if let Some(q) = quadric(q) { q.$method($arg) })
        }
    )* };
}

quadric_setter! {
    gluQuadricNormals(v: u32) => set_normals;
    gluQuadricOrientation(v: u32) => set_orientation;
    gluQuadricDrawStyle(v: u32) => set_draw_style;
}

#[no_mangle]
pub extern "C" fn gluQuadricTexture(q: *mut Quadric, on: u8) {
    guard((), || {
        if let Some(q) = quadric(q) {
            q.texture = on != 0;
        }
    })
}

#[no_mangle]
pub extern "C" fn gluQuadricCallback(q: *mut Quadric, which: u32, f: Option<ErrorFn>) {
    guard((), || {
        if let Some(q) = quadric(q) {
            q.set_callback(which, f)
        }
    })
}

#[no_mangle]
pub extern "C" fn gluCylinder(q: *mut Quadric, base: f64, top: f64, height: f64, slices: c_int, stacks: c_int) {
    guard((), || {
        if let Some(q) = quadric(q) {
            q.cylinder(base, top, height, slices, stacks)
        }
    })
}

#[no_mangle]
pub extern "C" fn gluDisk(q: *mut Quadric, inner: f64, outer: f64, slices: c_int, loops: c_int) {
    guard((), || {
        if let Some(q) = quadric(q) {
            q.partial_disk(inner, outer, slices, loops, 0.0, 360.0)
        }
    })
}

#[no_mangle]
pub extern "C" fn gluPartialDisk(q: *mut Quadric, inner: f64, outer: f64, slices: c_int, loops: c_int, start: f64, sweep: f64) {
    guard((), || {
        if let Some(q) = quadric(q) {
            q.partial_disk(inner, outer, slices, loops, start, sweep)
        }
    })
}

#[no_mangle]
pub extern "C" fn gluSphere(q: *mut Quadric, radius: f64, slices: c_int, stacks: c_int) {
    guard((), || {
        if let Some(q) = quadric(q) {
            q.sphere(radius, slices, stacks)
        }
    })
}

// Image scaling and mipmaps: the pointers are the client's images, read and
// written only within the sizes, types and pixel-store state given.

#[no_mangle]
pub extern "C" fn gluScaleImage(
    format: u32, win: c_int, hin: c_int, tin: u32, data_in: *const u8, wout: c_int, hout: c_int, tout: u32,
    data_out: *mut u8,
) -> c_int {
    guard(mipmap::GLU_INVALID_VALUE, || {
        mipmap::scale_image(format, win, hin, tin, &Client { ptr: data_in }, wout, hout, tout, &ClientMut { ptr: data_out })
    })
}

#[no_mangle]
pub extern "C" fn gluBuild1DMipmaps(target: u32, internal: c_int, w: c_int, format: u32, ty: u32, data: *const u8) -> c_int {
    guard(mipmap::GLU_INVALID_VALUE, || mipmap::build_1d_mipmaps(target, internal, w, format, ty, &Client { ptr: data }))
}

#[no_mangle]
pub extern "C" fn gluBuild2DMipmaps(
    target: u32, internal: c_int, w: c_int, h: c_int, format: u32, ty: u32, data: *const u8,
) -> c_int {
    guard(mipmap::GLU_INVALID_VALUE, || mipmap::build_2d_mipmaps(target, internal, w, h, format, ty, &Client { ptr: data }))
}

#[no_mangle]
pub extern "C" fn gluBuild1DMipmapLevels(
    target: u32, internal: c_int, w: c_int, format: u32, ty: u32, user: c_int, base: c_int, max: c_int, data: *const u8,
) -> c_int {
    guard(mipmap::GLU_INVALID_VALUE, || {
        mipmap::build_1d_mipmap_levels(target, internal, w, format, ty, user, base, max, &Client { ptr: data })
    })
}

#[no_mangle]
pub extern "C" fn gluBuild2DMipmapLevels(
    target: u32, internal: c_int, w: c_int, h: c_int, format: u32, ty: u32, user: c_int, base: c_int, max: c_int,
    data: *const u8,
) -> c_int {
    guard(mipmap::GLU_INVALID_VALUE, || {
        mipmap::build_2d_mipmap_levels(target, internal, w, h, format, ty, user, base, max, &Client { ptr: data })
    })
}

#[no_mangle]
pub extern "C" fn gluBuild3DMipmaps(
    target: u32, internal: c_int, w: c_int, h: c_int, d: c_int, format: u32, ty: u32, data: *const u8,
) -> c_int {
    guard(mipmap::GLU_INVALID_VALUE, || mipmap::build_3d_mipmaps(target, internal, w, h, d, format, ty, &Client { ptr: data }))
}

#[no_mangle]
pub extern "C" fn gluBuild3DMipmapLevels(
    target: u32, internal: c_int, w: c_int, h: c_int, d: c_int, format: u32, ty: u32, user: c_int, base: c_int,
    max: c_int, data: *const u8,
) -> c_int {
    guard(mipmap::GLU_INVALID_VALUE, || {
        mipmap::build_3d_mipmap_levels(target, internal, w, h, d, format, ty, user, base, max, &Client { ptr: data })
    })
}

// Tessellation. The tessellator holds its core (`tess::Tess`) and the C
// callbacks as typed function pointers; every entry point lets go of the
// object before calling back, so a callback may call GLU again (even on the
// same tessellator).

type Ptr = *mut c_void;

#[derive(Clone, Copy, Default)]
struct TessCallbacks {
    begin: Option<extern "C" fn(u32)>,
    begin_data: Option<extern "C" fn(u32, Ptr)>,
    vertex: Option<extern "C" fn(Ptr)>,
    vertex_data: Option<extern "C" fn(Ptr, Ptr)>,
    end: Option<extern "C" fn()>,
    end_data: Option<extern "C" fn(Ptr)>,
    error: Option<extern "C" fn(u32)>,
    error_data: Option<extern "C" fn(u32, Ptr)>,
    edge_flag: Option<extern "C" fn(u8)>,
    edge_flag_data: Option<extern "C" fn(u8, Ptr)>,
    combine: Option<extern "C" fn(*const f64, *const Ptr, *const f32, *mut Ptr)>,
    combine_data: Option<extern "C" fn(*const f64, *const Ptr, *const f32, *mut Ptr, Ptr)>,
}

/// As SGI does, a _DATA callback wins over the plain one when both are set.
impl tess::Callbacks for TessCallbacks {
    fn begin(&mut self, mode: u32, poly: usize) {
        match (self.begin_data, self.begin) {
            (Some(f), _) => f(mode, poly as Ptr),
            (None, Some(f)) => f(mode),
            _ => {}
        }
    }
    fn vertex(&mut self, data: usize, poly: usize) {
        match (self.vertex_data, self.vertex) {
            (Some(f), _) => f(data as Ptr, poly as Ptr),
            (None, Some(f)) => f(data as Ptr),
            _ => {}
        }
    }
    fn end(&mut self, poly: usize) {
        match (self.end_data, self.end) {
            (Some(f), _) => f(poly as Ptr),
            (None, Some(f)) => f(),
            _ => {}
        }
    }
    fn edge_flag(&mut self, boundary: bool, poly: usize) {
        match (self.edge_flag_data, self.edge_flag) {
            (Some(f), _) => f(boundary as u8, poly as Ptr),
            (None, Some(f)) => f(boundary as u8),
            _ => {}
        }
    }
    fn error(&mut self, code: u32, poly: usize) {
        match (self.error_data, self.error) {
            (Some(f), _) => f(code, poly as Ptr),
            (None, Some(f)) => f(code),
            _ => {}
        }
    }
    fn combine(&mut self, coords: [f64; 3], data: [usize; 4], weights: [f32; 4], poly: usize) -> usize {
        let data = data.map(|d| d as Ptr);
        let mut out: Ptr = std::ptr::null_mut();
        match (self.combine_data, self.combine) {
            (Some(f), _) => f(coords.as_ptr(), data.as_ptr(), weights.as_ptr(), &mut out, poly as Ptr),
            (None, Some(f)) => f(coords.as_ptr(), data.as_ptr(), weights.as_ptr(), &mut out),
            _ => {}
        }
        out as usize
    }
}

pub struct Tesselator {
    core: tess::Tess,
    callbacks: TessCallbacks,
}

/// Runs `f` on the tessellator, then reports the errors it collected once
/// the object is no longer borrowed.
fn with_tess<R: Default>(t: *mut Tesselator, f: impl FnOnce(&mut Tesselator, &mut tess::Errors) -> R) -> R {
    guard(R::default(), || {
        let mut errors = Vec::new();
        let (r, mut cb) = {
            let Some(t) = (unsafe { t.as_mut() }) else { return R::default() };
            (f(t, &mut errors), t.callbacks)
        };
        for (code, poly) in errors {
            tess::Callbacks::error(&mut cb, code, poly);
        }
        r
    })
}

#[no_mangle]
pub extern "C" fn gluNewTess() -> *mut Tesselator {
    guard(std::ptr::null_mut(), || {
        Box::into_raw(Box::new(Tesselator { core: tess::Tess::default(), callbacks: TessCallbacks::default() }))
    })
}

#[no_mangle]
pub extern "C" fn gluDeleteTess(t: *mut Tesselator) {
    if t.is_null() {
        return;
    }
    with_tess(t, |t, errors| t.core.delete(errors));
    guard((), || drop(unsafe { Box::from_raw(t) }))
}

#[no_mangle]
pub extern "C" fn gluTessCallback(t: *mut Tesselator, which: u32, f: Option<unsafe extern "C" fn()>) {
    with_tess(t, |t, errors| {
        // The casts: the GLU API makes the caller pass a function of the
        // type `which` names, cast to _GLUfuncptr.
        let (core, slot) = (&mut t.core, &mut t.callbacks);
        use std::mem::transmute as cast;
        unsafe {
            match which {
                tess::BEGIN => slot.begin = f.map(|f| cast(f)),
                tess::BEGIN_DATA => slot.begin_data = f.map(|f| cast(f)),
                tess::VERTEX => slot.vertex = f.map(|f| cast(f)),
                tess::VERTEX_DATA => slot.vertex_data = f.map(|f| cast(f)),
                tess::END => slot.end = f.map(|f| cast(f)),
                tess::END_DATA => slot.end_data = f.map(|f| cast(f)),
                tess::ERROR => slot.error = f.map(|f| cast(f)),
                tess::ERROR_DATA => slot.error_data = f.map(|f| cast(f)),
                tess::EDGE_FLAG => slot.edge_flag = f.map(|f| cast(f)),
                tess::EDGE_FLAG_DATA => slot.edge_flag_data = f.map(|f| cast(f)),
                tess::COMBINE => slot.combine = f.map(|f| cast(f)),
                tess::COMBINE_DATA => slot.combine_data = f.map(|f| cast(f)),
                _ => return errors.push((tess::INVALID_ENUM, core.polygon_data())),
            }
        }
        // SGI: the last edge-flag callback set (or cleared) decides whether
        // edges are flagged.
        if which == tess::EDGE_FLAG || which == tess::EDGE_FLAG_DATA {
            core.flag_boundary = f.is_some();
        }
    })
}

#[no_mangle]
pub extern "C" fn gluTessProperty(t: *mut Tesselator, which: u32, value: f64) {
    with_tess(t, |t, errors| t.core.set_property(which, value, errors))
}

#[no_mangle]
pub extern "C" fn gluGetTessProperty(t: *mut Tesselator, which: u32, value: *mut f64) {
    let v = with_tess(t, |t, errors| Some(t.core.get_property(which, errors)));
    if let (Some(v), false) = (v, value.is_null()) {
        unsafe { *value = v };
    }
}

#[no_mangle]
pub extern "C" fn gluTessNormal(t: *mut Tesselator, x: f64, y: f64, z: f64) {
    with_tess(t, |t, _| t.core.normal = [x, y, z])
}

#[no_mangle]
pub extern "C" fn gluTessBeginPolygon(t: *mut Tesselator, data: Ptr) {
    with_tess(t, |t, errors| t.core.begin_polygon(data as usize, errors))
}

#[no_mangle]
pub extern "C" fn gluTessBeginContour(t: *mut Tesselator) {
    with_tess(t, |t, errors| t.core.begin_contour(errors))
}

/// A null `coords` is ignored (SGI would read through it).
#[no_mangle]
pub extern "C" fn gluTessVertex(t: *mut Tesselator, coords: *const f64, data: Ptr) {
    if coords.is_null() {
        return;
    }
    let c = unsafe { [*coords, *coords.add(1), *coords.add(2)] };
    with_tess(t, |t, errors| t.core.vertex(c, data as usize, errors))
}

#[no_mangle]
pub extern "C" fn gluTessEndContour(t: *mut Tesselator) {
    with_tess(t, |t, errors| t.core.end_contour(errors))
}

#[no_mangle]
pub extern "C" fn gluTessEndPolygon(t: *mut Tesselator) {
    // The job runs with a copy of the callbacks and the tessellator let go.
    let job = with_tess(t, |t, errors| Some((t.core.end_polygon(errors), t.callbacks)));
    if let Some((job, mut cb)) = job {
        guard((), || job.run(&mut cb))
    }
}

#[no_mangle]
pub extern "C" fn gluBeginPolygon(t: *mut Tesselator) {
    gluTessBeginPolygon(t, std::ptr::null_mut());
    gluTessBeginContour(t);
}

/// The contour type is a hint GLU 1.2 and later ignore.
#[no_mangle]
pub extern "C" fn gluNextContour(t: *mut Tesselator, _kind: u32) {
    gluTessEndContour(t);
    gluTessBeginContour(t);
}

#[no_mangle]
pub extern "C" fn gluEndPolygon(t: *mut Tesselator) {
    gluTessEndContour(t);
    gluTessEndPolygon(t);
}

// NURBS. The C side passes strided float arrays; they are copied here into
// the plain vectors `nurbs` works on, once their sizes are known valid.

use crate::nurbs::{self, Basis, Nurbs};

fn with_nurbs(n: *mut Nurbs, f: impl FnOnce(&mut Nurbs)) {
    guard((), || {
        if let Some(n) = unsafe { n.as_mut() } {
            f(n)
        }
    })
}

/// `count` floats from `p` (None for a null pointer or a negative count).
fn floats(p: *const f32, count: c_int) -> Option<Vec<f32>> {
    (!p.is_null() && count >= 0).then(|| (0..count as usize).map(|i| unsafe { *p.add(i) }).collect())
}

#[no_mangle]
pub extern "C" fn gluNewNurbsRenderer() -> *mut Nurbs {
    guard(std::ptr::null_mut(), || Box::into_raw(Box::default()))
}

#[no_mangle]
pub extern "C" fn gluDeleteNurbsRenderer(n: *mut Nurbs) {
    guard((), || {
        if !n.is_null() {
            drop(unsafe { Box::from_raw(n) });
        }
    })
}

#[no_mangle]
pub extern "C" fn gluNurbsProperty(n: *mut Nurbs, which: u32, value: f32) {
    with_nurbs(n, |n| n.set_property(which, value))
}

#[no_mangle]
pub extern "C" fn gluGetNurbsProperty(n: *mut Nurbs, which: u32, out: *mut f32) {
    with_nurbs(n, |n| {
        if let (Some(v), false) = (n.get_property(which), out.is_null()) {
            unsafe { *out = v };
        }
    })
}

#[no_mangle]
pub extern "C" fn gluLoadSamplingMatrices(n: *mut Nurbs, model: *const f32, proj: *const f32, view: *const c_int) {
    with_nurbs(n, |n| {
        if let (Some(m), Some(p), Some(v)) = (floats(model, 16), floats(proj, 16), viewport(view)) {
            let (mut mm, mut pp) = ([0.0; 16], [0.0; 16]);
            mm.copy_from_slice(&m);
            pp.copy_from_slice(&p);
            n.load_sampling_matrices(mm, pp, v);
        }
    })
}

#[no_mangle]
pub extern "C" fn gluNurbsCallback(n: *mut Nurbs, which: u32, f: Option<unsafe extern "C" fn()>) {
    with_nurbs(n, |n| {
        // The casts: the GLU API makes the caller pass a function of the
        // type `which` names, cast to _GLUfuncptr.
        use std::mem::transmute as cast;
        let c = &mut n.callbacks;
        unsafe {
            match which {
                nurbs::ERROR => c.error = f.map(|f| cast(f)),
                nurbs::BEGIN => c.begin = f.map(|f| cast(f)),
                nurbs::VERTEX => c.vertex = f.map(|f| cast(f)),
                nurbs::NORMAL => c.normal = f.map(|f| cast(f)),
                nurbs::COLOR => c.color = f.map(|f| cast(f)),
                nurbs::TEXTURE_COORD => c.texture = f.map(|f| cast(f)),
                nurbs::END => c.end = f.map(|f| cast(f)),
                nurbs::BEGIN_DATA => c.begin_data = f.map(|f| cast(f)),
                nurbs::VERTEX_DATA => c.vertex_data = f.map(|f| cast(f)),
                nurbs::NORMAL_DATA => c.normal_data = f.map(|f| cast(f)),
                nurbs::COLOR_DATA => c.color_data = f.map(|f| cast(f)),
                nurbs::TEXTURE_COORD_DATA => c.texture_data = f.map(|f| cast(f)),
                nurbs::END_DATA => c.end_data = f.map(|f| cast(f)),
                _ => n.error(100900),
            }
        }
    })
}

#[no_mangle]
pub extern "C" fn gluNurbsCallbackData(n: *mut Nurbs, data: *mut c_void) {
    with_nurbs(n, |n| n.callbacks.user_data = data as usize)
}

#[no_mangle]
pub extern "C" fn gluNurbsCallbackDataEXT(n: *mut Nurbs, data: *mut c_void) {
    gluNurbsCallbackData(n, data)
}

macro_rules! nurbs_call {
    ($($name:ident => $method:ident;)*) => { $(
        #[no_mangle]
        pub extern "C" fn $name(n: *mut Nurbs) {
            with_nurbs(n, |n| n.$method())
        }
    )* };
}

nurbs_call! {
    gluBeginSurface => begin_surface;
    gluEndSurface => end_surface;
    gluBeginCurve => begin_curve;
    gluEndCurve => end_curve;
    gluBeginTrim => begin_trim;
    gluEndTrim => end_trim;
}

/// Knots and order as a basis, or the NURBS error that stops the call.
fn basis(count: c_int, knots: *const f32, order: c_int) -> Result<Basis, u32> {
    let knots = if count <= 0 { Vec::new() } else { floats(knots, count).ok_or(100286u32)? };
    let b = Basis { knots, order: order.max(0) as usize };
    match b.check() {
        Some(e) => Err(e),
        None => Ok(b),
    }
}

/// `rows` × `cols` points of `dims` floats, point (i, j) at
/// `p + i * stride_i + j * stride_j`.
fn grid(p: *const f32, rows: usize, cols: usize, stride_i: usize, stride_j: usize, dims: usize) -> Vec<f32> {
    let mut out = Vec::with_capacity(rows * cols * dims);
    for i in 0..rows {
        for j in 0..cols {
            for k in 0..dims {
                out.push(unsafe { *p.add(i * stride_i + j * stride_j + k) });
            }
        }
    }
    out
}

#[no_mangle]
pub extern "C" fn gluNurbsCurve(
    n: *mut Nurbs, count: c_int, knots: *mut f32, stride: c_int, control: *mut f32, order: c_int, ty: u32,
) {
    with_nurbs(n, |n| {
        let Some((dims, false)) = nurbs::map_dims(ty) else { return n.error(100285) };
        let b = match basis(count, knots, order) {
            Ok(b) => b,
            Err(e) => return n.error(e),
        };
        if control.is_null() {
            return n.error(100286);
        }
        if stride < 0 {
            return n.error(100284);
        }
        let points = grid(control, b.points(), 1, stride as usize, 0, dims);
        n.curve(nurbs::Curve { basis: b, target: ty, dims, points })
    })
}

#[no_mangle]
pub extern "C" fn gluNurbsSurface(
    n: *mut Nurbs, u_count: c_int, u_knots: *mut f32, v_count: c_int, v_knots: *mut f32, u_stride: c_int,
    v_stride: c_int, control: *mut f32, u_order: c_int, v_order: c_int, ty: u32,
) {
    with_nurbs(n, |n| {
        // SGI takes a curve's map type here too, and passes it on to glMap2f.
        let Some((dims, _)) = nurbs::map_dims(ty).filter(|_| !matches!(ty, nurbs::MAP1_TRIM_2 | nurbs::MAP1_TRIM_3))
        else {
            return n.error(100285);
        };
        let (u, v) = match (basis(u_count, u_knots, u_order), basis(v_count, v_knots, v_order)) {
            (Ok(u), Ok(v)) => (u, v),
            (Err(e), _) | (_, Err(e)) => return n.error(e),
        };
        if control.is_null() {
            return n.error(100286);
        }
        if u_stride < 0 || v_stride < 0 {
            return n.error(100284);
        }
        let points = grid(control, u.points(), v.points(), u_stride as usize, v_stride as usize, dims);
        n.surface(nurbs::Surface { u, v, target: ty, dims, points })
    })
}

#[no_mangle]
pub extern "C" fn gluPwlCurve(n: *mut Nurbs, count: c_int, data: *mut f32, stride: c_int, ty: u32) {
    with_nurbs(n, |n| {
        let dims = match ty {
            nurbs::MAP1_TRIM_2 => 2,
            nurbs::MAP1_TRIM_3 => 3,
            _ => return n.pwl_curve(None),
        };
        if count < 0 {
            return n.error(100283);
        }
        if data.is_null() {
            return n.error(100286);
        }
        if stride < 0 {
            return n.error(100284);
        }
        let flat = grid(data, count as usize, 1, stride as usize, 0, dims);
        let points = flat
            .chunks(dims)
            .map(|p| {
                let w = if dims == 3 && p[2] != 0.0 { p[2] as f64 } else { 1.0 };
                [p[0] as f64 / w, p[1] as f64 / w]
            })
            .collect();
        n.pwl_curve(Some(points))
    })
}
