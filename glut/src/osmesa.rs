//! The OSMesa context API, found at run time in the process's global scope.
//!
//! Why not a plain `extern` block like the GL calls: a program is linked against
//! libglut.so with the system's libGL.so (glvnd), which has no OSMesa symbols,
//! and the link would fail on them. Resolving the five functions with dlsym
//! when the first window is made keeps the link line the usual one; the
//! libGL.so.1 of the drop-in folder (Mesa's libOSMesa.so.8 or fixedgl)
//! provides them at run time.

use std::ffi::{c_void, CStr};
use std::sync::OnceLock;

pub const RGBA: u32 = 0x1908;
pub const UNSIGNED_BYTE: u32 = 0x1401;

type CreateExt = unsafe extern "C" fn(u32, i32, i32, i32, *mut c_void) -> *mut c_void;
type MakeCurrent = unsafe extern "C" fn(*mut c_void, *mut c_void, u32, i32, i32) -> u8;
type Destroy = unsafe extern "C" fn(*mut c_void);

struct Api {
    create_ext: CreateExt,
    make_current: MakeCurrent,
    destroy: Destroy,
}

static API: OnceLock<Option<Api>> = OnceLock::new();

fn api() -> Option<&'static Api> {
    API.get_or_init(|| {
        let f = |n: &CStr| crate::gl::lookup(n);
        let (c, m, d) = (
            f(c"OSMesaCreateContextExt"),
            f(c"OSMesaMakeCurrent"),
            f(c"OSMesaDestroyContext"),
        );
        if c.is_null() || m.is_null() || d.is_null() {
            return None;
        }
        // SAFETY: the symbols are OSMesa's documented entry points with these signatures.
        unsafe {
            Some(Api {
                create_ext: std::mem::transmute::<*mut c_void, CreateExt>(c),
                make_current: std::mem::transmute::<*mut c_void, MakeCurrent>(m),
                destroy: std::mem::transmute::<*mut c_void, Destroy>(d),
            })
        }
    })
    .as_ref()
}

/// True when the loaded GL library offers the OSMesa API.
pub fn available() -> bool {
    api().is_some()
}

/// An OSMesa context (opaque handle). Not shared between windows, like
/// freeglut's GLX contexts.
#[derive(Debug)]
pub struct Context(*mut c_void);

impl Context {
    pub fn new(depth: i32, stencil: i32, accum: i32) -> Option<Context> {
        let a = api()?;
        let p = unsafe { (a.create_ext)(RGBA, depth, stencil, accum, std::ptr::null_mut()) };
        (!p.is_null()).then_some(Context(p))
    }

    /// Binds the context to `buf` (RGBA bytes, `w`×`h`, bottom row first).
    /// The buffer must outlive the binding: the window owns both and drops
    /// the context first.
    pub fn make_current(&self, buf: &mut [u8], w: i32, h: i32) -> bool {
        let Some(a) = api() else { return false };
        assert!(buf.len() >= (w.max(1) * h.max(1) * 4) as usize);
        unsafe { (a.make_current)(self.0, buf.as_mut_ptr() as *mut c_void, UNSIGNED_BYTE, w, h) != 0 }
    }

    pub fn as_ptr(&self) -> *mut c_void {
        self.0
    }
}

impl Drop for Context {
    fn drop(&mut self) {
        if let Some(a) = api() {
            unsafe { (a.destroy)(self.0) }
        }
    }
}
