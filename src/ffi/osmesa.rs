//! The OSMesa context API, with Mesa's names and meaning.

use std::ffi::{c_char, c_void, CStr};
use std::sync::Arc;

use crate::consts::*;
use crate::context::{self, Context, ContextCell, Visual};
use crate::framebuffer::{ColorFormat, ColorLayout, PixelMemory};

type GLenum = u32;
type GLint = i32;
type GLsizei = i32;
type GLboolean = u8;

/// The handle C sees: a leaked `Arc<ContextCell>`.
pub type OSMesaContext = *const ContextCell;

/// OSMESA_MAX_WIDTH / OSMESA_MAX_HEIGHT (as Mesa's).
const MAX_SIZE: i32 = 16384;

/// The application's colour buffer, as bound by OSMesaMakeCurrent.
struct CallerBuffer {
    ptr: *mut u8,
    len: usize,
}

// SAFETY: OSMesa's contract: the buffer stays valid and is used by one thread
// (the one the context is current on) while it is bound.
unsafe impl Send for CallerBuffer {}

impl PixelMemory for CallerBuffer {
    fn bytes(&self) -> &[u8] {
        // SAFETY: `ptr` holds `len` bytes while bound (checked non-null at bind).
        unsafe { std::slice::from_raw_parts(self.ptr, self.len) }
    }
    fn bytes_mut(&mut self) -> &mut [u8] {
        // SAFETY: as above; only this context writes to it during a GL call.
        unsafe { std::slice::from_raw_parts_mut(self.ptr, self.len) }
    }
}

fn color_format(format: GLenum) -> Option<ColorFormat> {
    match format {
        OSMESA_RGBA => Some(ColorFormat::Rgba),
        OSMESA_BGRA => Some(ColorFormat::Bgra),
        OSMESA_ARGB => Some(ColorFormat::Argb),
        OSMESA_RGB => Some(ColorFormat::Rgb),
        OSMESA_BGR => Some(ColorFormat::Bgr),
        _ => None,
    }
}

fn osmesa_format(format: ColorFormat) -> GLenum {
    match format {
        ColorFormat::Rgba => OSMESA_RGBA,
        ColorFormat::Bgra => OSMESA_BGRA,
        ColorFormat::Argb => OSMESA_ARGB,
        ColorFormat::Rgb => OSMESA_RGB,
        ColorFormat::Bgr => OSMESA_BGR,
    }
}

/// Depth bits as Mesa's OSMesa provides them: 16 when asked for ≤ 16 without
/// stencil, otherwise 24 (a stencil request always brings a 24-bit depth).
fn depth_bits(depth: GLint, stencil: GLint) -> u32 {
    match (depth, stencil > 0) {
        (d, false) if d <= 0 => 0,
        (d, false) if d <= 16 => 16,
        _ => 24,
    }
}

fn guard<R: Default>(f: impl FnOnce() -> R) -> R {
    super::guard(f)
}

#[no_mangle]
pub extern "C" fn OSMesaCreateContext(format: GLenum, sharelist: OSMesaContext) -> OSMesaContext {
    OSMesaCreateContextExt(format, 24, 8, 0, sharelist)
}

/// Registers, once, what fork() needs: before it, the current context's
/// raster worker finishes (so the child gets the framebuffer); in the child,
/// the workers of the parent are forgotten (`raster::worker`).
fn watch_forks() {
    extern "C" fn before_fork() {
        guard(|| {
            crate::context::with_current(|ctx| ctx.settle_raster_work());
        })
    }
    extern "C" fn in_child() {
        guard(|| {
            crate::raster::worker::note_fork_in_child();
            super::current::after_fork_in_child();
        })
    }
    static REGISTER: std::sync::Once = std::sync::Once::new();
    REGISTER.call_once(|| {
        // SAFETY: both handlers are plain functions that never unwind (guard).
        unsafe {
            libc::pthread_atfork(Some(before_fork), None, Some(in_child));
        }
    });
}

#[no_mangle]
pub extern "C" fn OSMesaCreateContextExt(
    format: GLenum,
    depth: GLint,
    stencil: GLint,
    accum: GLint,
    _sharelist: OSMesaContext,
) -> OSMesaContext {
    guard(|| {
        let Some(format) = color_format(format) else {
            return std::ptr::null();
        };
        let visual = Visual {
            format,
            depth_bits: depth_bits(depth, stencil),
            stencil_bits: if stencil > 0 { 8 } else { 0 },
            accum_bits: accum.max(0) as u32,
        };
        watch_forks();
        Arc::into_raw(ContextCell::new(Context::new(visual)))
    })
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(attribs: *const i32, sharelist: OSMesaContext) -> OSMesaContext {
    let (mut format, mut depth, mut stencil, mut accum) = (OSMESA_RGBA, 24, 8, 0);
    if !attribs.is_null() {
        let mut i = 0;
        loop {
            // SAFETY: a zero-terminated list of (name, value) pairs.
            let name = unsafe { *attribs.add(i) };
            if name == 0 || i > 64 {
                break;
            }
            let value = unsafe { *attribs.add(i + 1) };
            match name as u32 {
                OSMESA_FORMAT => format = value as u32,
                OSMESA_DEPTH_BITS => depth = value,
                OSMESA_STENCIL_BITS => stencil = value,
                OSMESA_ACCUM_BITS => accum = value,
                OSMESA_PROFILE if value as u32 == OSMESA_CORE_PROFILE => return std::ptr::null(),
                OSMESA_CONTEXT_MAJOR_VERSION if value > 1 => return std::ptr::null(),
                _ => {}
            }
            i += 2;
        }
    }
    OSMesaCreateContextExt(format, depth, stencil, accum, sharelist)
}

/// The Arc behind a handle, without taking C's reference.
///
/// # Safety
/// `ctx` must be a live handle from OSMesaCreateContext*.
unsafe fn borrow_cell(ctx: OSMesaContext) -> Arc<ContextCell> {
    // SAFETY: the handle came from Arc::into_raw and C still holds it.
    unsafe {
        Arc::increment_strong_count(ctx);
        Arc::from_raw(ctx)
    }
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaDestroyContext(ctx: OSMesaContext) {
    if ctx.is_null() {
        return;
    }
    guard(|| {
        // SAFETY: takes back the reference handed out at creation.
        let cell = unsafe { Arc::from_raw(ctx) };
        context::release_if_current(&cell);
    })
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaMakeCurrent(
    ctx: OSMesaContext,
    buffer: *mut c_void,
    ty: GLenum,
    width: GLsizei,
    height: GLsizei,
) -> GLboolean {
    guard(|| {
        if ctx.is_null() && buffer.is_null() {
            context::release_current();
            return 1;
        }
        if ctx.is_null() || buffer.is_null() || ty != GL_UNSIGNED_BYTE {
            return 0;
        }
        if !(1..=MAX_SIZE).contains(&width) || !(1..=MAX_SIZE).contains(&height) {
            return 0;
        }
        // SAFETY: a live handle.
        let cell = unsafe { borrow_cell(ctx) };
        let settings = cell.with_parked(|c| (c.visual.format, c.osmesa_row_length, c.osmesa_y_up));
        let current = context::current_cell().filter(|c| Arc::ptr_eq(c, &cell));
        let settings = settings.or_else(|| {
            current.and_then(|_| context::with_current(|c| (c.visual.format, c.osmesa_row_length, c.osmesa_y_up)))
        });
        let Some((format, row_length, y_up)) = settings else { return 0 };
        let (w, h) = (width as usize, height as usize);
        let layout = ColorLayout { format, width: w, height: h, row_length: row_length.max(w), y_up };
        let memory = CallerBuffer { ptr: buffer as *mut u8, len: layout.required_len() };
        let made = context::make_current(&cell, Box::new(memory), layout);
        if made {
            super::current::claim_fast_slot();
        }
        made as GLboolean
    })
}

#[no_mangle]
pub extern "C" fn OSMesaGetCurrentContext() -> OSMesaContext {
    guard(|| context::current_cell().map_or(std::ptr::null(), |cell| Arc::as_ptr(&cell)))
}

#[no_mangle]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    guard(|| {
        context::with_current(|c| {
            // Deferred drawing lands in the layout it was made under.
            c.flush_vertices();
            match pname as u32 {
                OSMESA_ROW_LENGTH if value >= 0 => c.osmesa_row_length = value as usize,
                OSMESA_Y_UP => c.osmesa_y_up = value != 0,
                OSMESA_ROW_LENGTH => c.record(Err(crate::error::GlError::InvalidValue)),
                _ => c.record(Err(crate::error::GlError::InvalidEnum)),
            }
            let (row_length, y_up) = (c.osmesa_row_length, c.osmesa_y_up);
            if let Some(fb) = c.framebuffer.get() {
                let mut layout = fb.layout;
                layout.row_length = row_length.max(layout.width);
                layout.y_up = y_up;
                fb.set_layout(layout);
            }
        });
    })
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    if value.is_null() {
        return;
    }
    let answer = guard(|| {
        context::with_current(|c| {
            let fb = c.framebuffer.shape();
            match pname as u32 {
                OSMESA_WIDTH => fb.map(|f| f.width as GLint),
                OSMESA_HEIGHT => fb.map(|f| f.height as GLint),
                OSMESA_FORMAT => Some(osmesa_format(c.visual.format) as GLint),
                OSMESA_TYPE => Some(GL_UNSIGNED_BYTE as GLint),
                OSMESA_ROW_LENGTH => Some(c.osmesa_row_length as GLint),
                OSMESA_Y_UP => Some(c.osmesa_y_up as GLint),
                OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => Some(MAX_SIZE),
                _ => None,
            }
        })
        .flatten()
    });
    if let Some(v) = answer {
        // SAFETY: checked non-null; the caller provides one GLint.
        unsafe { *value = v };
    }
}

/// Runs `f` on the context of handle `ctx`, whether it is current on this
/// thread or parked; `None` for a null handle or one current elsewhere.
///
/// # Safety
/// `ctx` must be null or a live handle.
unsafe fn with_context<R>(ctx: OSMesaContext, f: impl FnOnce(&mut Context) -> Option<R>) -> Option<R> {
    guard(|| {
        if ctx.is_null() {
            return None;
        }
        // SAFETY: a live handle.
        let cell = unsafe { borrow_cell(ctx) };
        let is_current = context::current_cell().is_some_and(|c| Arc::ptr_eq(&c, &cell));
        if is_current { context::with_current(f).flatten() } else { cell.with_parked(f).flatten() }
    })
}

/// Writes `v` through `p` when `p` is not null.
unsafe fn put<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: the caller passes a valid pointer or null.
        unsafe { *p = v };
    }
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    ctx: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    bytes_per_value: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    // SAFETY: a live handle or null.
    let found = unsafe {
        with_context(ctx, |c| {
            c.flush_vertices();
            let fb = c.framebuffer.get()?;
            if fb.depth.is_empty() {
                return None;
            }
            Some((fb.width as GLint, fb.height as GLint, fb.depth.as_mut_ptr() as *mut c_void))
        })
    };
    // SAFETY: output pointers are valid or null.
    unsafe {
        match found {
            Some((w, h, p)) => {
                put(width, w);
                put(height, h);
                put(bytes_per_value, 4);
                put(buffer, p);
                1
            }
            None => {
                put(width, 0);
                put(height, 0);
                put(bytes_per_value, 0);
                put(buffer, std::ptr::null_mut());
                0
            }
        }
    }
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    ctx: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    format: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    // SAFETY: a live handle or null.
    let found = unsafe {
        with_context(ctx, |c| {
            c.flush_vertices();
            let f = osmesa_format(c.visual.format) as GLint;
            let fb = c.framebuffer.get()?;
            Some((fb.width as GLint, fb.height as GLint, f, fb.color_bytes_mut().as_mut_ptr() as *mut c_void))
        })
    };
    // SAFETY: output pointers are valid or null.
    unsafe {
        match found {
            Some((w, h, f, p)) => {
                put(width, w);
                put(height, h);
                put(format, f);
                put(buffer, p);
                1
            }
            None => {
                put(buffer, std::ptr::null_mut());
                0
            }
        }
    }
}

/// A GL or OSMesa entry point of this library, looked up by name in its own
/// dynamic symbol table (so the table never goes stale).
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetProcAddress(name: *const c_char) -> Option<unsafe extern "C" fn()> {
    if name.is_null() {
        return None;
    }
    // SAFETY: a NUL-terminated string from the caller.
    let text = unsafe { CStr::from_ptr(name) };
    let bytes = text.to_bytes();
    if !(bytes.starts_with(b"gl") || bytes.starts_with(b"OSMesa")) {
        return None;
    }
    // SAFETY: dladdr/dlopen/dlsym on our own loaded image.
    unsafe {
        let mut info: libc::Dl_info = std::mem::zeroed();
        if libc::dladdr(OSMesaGetProcAddress as *const c_void, &mut info) == 0 || info.dli_fname.is_null() {
            return None;
        }
        let handle = libc::dlopen(info.dli_fname, libc::RTLD_LAZY | libc::RTLD_NOLOAD);
        if handle.is_null() {
            return None;
        }
        let symbol = libc::dlsym(handle, name);
        libc::dlclose(handle);
        if symbol.is_null() {
            None
        } else {
            Some(std::mem::transmute::<*mut c_void, unsafe extern "C" fn()>(symbol))
        }
    }
}

#[no_mangle]
pub extern "C" fn OSMesaColorClamp(_enable: GLboolean) {}

#[no_mangle]
pub extern "C" fn OSMesaPostprocess(_ctx: OSMesaContext, _filter: *const c_char, _enable: u32) {}
