//! Vertex-array entry points, and the one view of the application's memory
//! the core reads arrays through ([`AppMemory`]).
//!
//! Pointer commands, client state and glInterleavedArrays are client state:
//! executed at once, never compiled. The draws (glArrayElement, glDrawArrays,
//! glDrawElements ...) read the arrays when called — the core asks
//! [`AppMemory`] for exactly the bytes of the index range the draw references
//! — and submit the decoded vertices as a command, so a display list records
//! the values, not the pointers.

use std::ffi::c_void;

use super::{guard, immediate, out_slice, query};
use crate::arrays::{ArrayBatch, ClientArray, ClientMemory, ClientPointer};
use crate::consts::GL_UNSIGNED_BYTE;
use crate::context::Context;
use super::current::with_current;
use crate::error::{GlError, GlResult};

type GLenum = u32;
type GLint = i32;
type GLsizei = i32;
type GLuint = u32;

/// The application's address space. Every read of client array memory goes
/// through [`ClientMemory::bytes`] here.
struct AppMemory;

impl ClientMemory for AppMemory {
    fn bytes(&self, pointer: ClientPointer, offset: usize, len: usize) -> Option<&[u8]> {
        if pointer.is_null() {
            return None;
        }
        let start = pointer.addr().checked_add(offset)?;
        let end = start.checked_add(len)?;
        if end > isize::MAX as usize {
            return None;
        }
        let p = std::ptr::with_exposed_provenance::<u8>(start);
        // SAFETY: GL's contract: an enabled array holds every element a draw
        // references; the core asks for exactly the elements from the
        // smallest to the largest index the draw uses, for the duration of
        // the entry point call.
        Some(unsafe { std::slice::from_raw_parts(p, len) })
    }

    fn offset(&self, pointer: ClientPointer, offset: usize) -> ClientPointer {
        ClientPointer::from_addr(pointer.addr().wrapping_add(offset))
    }
}

fn client_pointer(p: *const c_void) -> ClientPointer {
    ClientPointer::from_addr(p.expose_provenance())
}

/// Copies `n` values from a caller's array; `None` for null.
///
/// # Safety
/// `p` must be null or point to `n` readable values.
unsafe fn read_vec<T: Copy>(p: *const T, n: usize) -> Option<Vec<T>> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the caller promises n readable values; unaligned reads are fine.
    Some((0..n).map(|i| unsafe { p.add(i).read_unaligned() }).collect())
}

/// Reads what a draw needs now, then runs it at once with `now` (which may
/// consume it), or, while a list is compiled, submits it as a command
/// holding the values (`run`); a read error becomes a command raising it.
fn fetch_then<B: Send + Sync + 'static>(
    fetch: impl FnOnce(&Context, &AppMemory) -> GlResult<B>,
    run: fn(&mut Context, &B) -> GlResult,
    now: fn(&mut Context, B) -> GlResult,
) {
    guard(|| {
        with_current(|ctx| match fetch(ctx, &AppMemory) {
            Ok(b) if !ctx.lists.is_compiling() => {
                let result = now(ctx, b);
                ctx.record(result);
            }
            Ok(b) => ctx.submit(move |c| run(c, &b)),
            Err(e) => ctx.submit(move |_| Err(e)),
        });
    })
}

/// The draw commands' `run` and `now`.
mod draws {
    use super::*;

    pub fn one(c: &mut Context, batch: &Option<ArrayBatch>) -> GlResult {
        match batch {
            Some(b) => c.draw_array_batch(b),
            None => c.state_change(),
        }
    }

    pub fn one_now(c: &mut Context, batch: Option<ArrayBatch>) -> GlResult {
        match batch {
            Some(b) => c.draw_array_batch_now(b),
            None => c.state_change(),
        }
    }

    #[allow(clippy::ptr_arg, reason = "`fetch_then` passes its value by reference")]
    pub fn many(c: &mut Context, batches: &Vec<ArrayBatch>) -> GlResult {
        c.state_change()?;
        batches.iter().try_for_each(|b| c.draw_array_batch(b))
    }

    pub fn many_now(c: &mut Context, batches: Vec<ArrayBatch>) -> GlResult {
        c.state_change()?;
        batches.into_iter().try_for_each(|b| c.draw_array_batch_now(b))
    }
}

fn pointer(array: ClientArray, size: GLint, ty: GLenum, stride: GLsizei, p: *const c_void) {
    let p = client_pointer(p);
    immediate(move |c| c.array_pointer(array, size, ty, stride, p))
}

#[no_mangle]
pub extern "C" fn glVertexPointer(size: GLint, ty: GLenum, stride: GLsizei, p: *const c_void) {
    pointer(ClientArray::Vertex, size, ty, stride, p)
}

#[no_mangle]
pub extern "C" fn glNormalPointer(ty: GLenum, stride: GLsizei, p: *const c_void) {
    pointer(ClientArray::Normal, 3, ty, stride, p)
}

#[no_mangle]
pub extern "C" fn glColorPointer(size: GLint, ty: GLenum, stride: GLsizei, p: *const c_void) {
    pointer(ClientArray::Color, size, ty, stride, p)
}

#[no_mangle]
pub extern "C" fn glSecondaryColorPointer(size: GLint, ty: GLenum, stride: GLsizei, p: *const c_void) {
    pointer(ClientArray::SecondaryColor, size, ty, stride, p)
}

#[no_mangle]
pub extern "C" fn glTexCoordPointer(size: GLint, ty: GLenum, stride: GLsizei, p: *const c_void) {
    pointer(ClientArray::TexCoord, size, ty, stride, p)
}

#[no_mangle]
pub extern "C" fn glFogCoordPointer(ty: GLenum, stride: GLsizei, p: *const c_void) {
    pointer(ClientArray::FogCoord, 1, ty, stride, p)
}

#[no_mangle]
pub extern "C" fn glIndexPointer(ty: GLenum, stride: GLsizei, p: *const c_void) {
    pointer(ClientArray::Index, 1, ty, stride, p)
}

#[no_mangle]
pub extern "C" fn glEdgeFlagPointer(stride: GLsizei, p: *const c_void) {
    pointer(ClientArray::EdgeFlag, 1, GL_UNSIGNED_BYTE, stride, p)
}

#[no_mangle]
pub extern "C" fn glEnableClientState(array: GLenum) {
    immediate(|c| c.client_state(ClientArray::from_gl(array)?, true))
}

#[no_mangle]
pub extern "C" fn glDisableClientState(array: GLenum) {
    immediate(|c| c.client_state(ClientArray::from_gl(array)?, false))
}

#[no_mangle]
pub extern "C" fn glInterleavedArrays(format: GLenum, stride: GLsizei, p: *const c_void) {
    let p = client_pointer(p);
    immediate(|c| c.interleaved_arrays(format, stride, p, &AppMemory))
}

#[no_mangle]
pub unsafe extern "C" fn glGetPointerv(pname: GLenum, params: *mut *mut c_void) {
    let value: Option<ClientPointer> = query(|c| {
        c.require_outside_begin_end()?;
        match c.render_buffer_pointer(pname) {
            Some(pointer) => Ok(Some(pointer)),
            None => c.array_pointer_value(pname).map(Some),
        }
    });
    // SAFETY: GL's contract: `params` holds one pointer.
    if let (Some(v), Some(out)) = (value, unsafe { out_slice(params, 1) }) {
        out[0] = std::ptr::with_exposed_provenance_mut(v.addr());
    }
}

#[no_mangle]
pub extern "C" fn glArrayElement(i: GLint) {
    fetch_then(move |c, m| c.fetch_element(i, m), |c, (v, mask)| c.array_element(v, *mask), |c, (v, mask)| c.array_element(&v, mask))
}

#[no_mangle]
pub extern "C" fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) {
    fetch_then(move |c, m| c.fetch_draw_arrays(mode, first, count, m), draws::one, draws::one_now)
}

#[no_mangle]
pub extern "C" fn glDrawElements(mode: GLenum, count: GLsizei, ty: GLenum, indices: *const c_void) {
    let indices = client_pointer(indices);
    fetch_then(move |c, m| c.fetch_draw_elements(mode, count, ty, indices, m), draws::one, draws::one_now)
}

#[no_mangle]
pub extern "C" fn glDrawRangeElements(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    ty: GLenum,
    indices: *const c_void,
) {
    let indices = client_pointer(indices);
    fetch_then(
        move |c, m| {
            if end < start {
                return Err(GlError::InvalidValue);
            }
            c.fetch_draw_elements(mode, count, ty, indices, m)
        },
        draws::one,
        draws::one_now,
    )
}

#[no_mangle]
pub unsafe extern "C" fn glMultiDrawArrays(mode: GLenum, first: *const GLint, count: *const GLsizei, primcount: GLsizei) {
    let n = primcount.max(0) as usize;
    // SAFETY: GL's contract: both arrays hold `primcount` values.
    let (firsts, counts) = unsafe { (read_vec(first, n), read_vec(count, n)) };
    fetch_then(
        move |c, m| {
            if primcount < 0 {
                return Err(GlError::InvalidValue);
            }
            let (Some(firsts), Some(counts)) = (firsts, counts) else {
                return if n == 0 { Ok(Vec::new()) } else { Err(GlError::InvalidValue) };
            };
            c.fetch_multi_draw_arrays(mode, &firsts, &counts, m)
        },
        draws::many,
        draws::many_now,
    )
}

#[no_mangle]
pub unsafe extern "C" fn glMultiDrawElements(
    mode: GLenum,
    count: *const GLsizei,
    ty: GLenum,
    indices: *const *const c_void,
    primcount: GLsizei,
) {
    let n = primcount.max(0) as usize;
    // SAFETY: GL's contract: both arrays hold `primcount` values.
    let (counts, pointers) = unsafe { (read_vec(count, n), read_vec(indices, n)) };
    let pointers = pointers.map(|v| v.into_iter().map(client_pointer).collect::<Vec<_>>());
    fetch_then(
        move |c, m| {
            if primcount < 0 {
                return Err(GlError::InvalidValue);
            }
            let (Some(counts), Some(pointers)) = (counts, pointers) else {
                return if n == 0 { Ok(Vec::new()) } else { Err(GlError::InvalidValue) };
            };
            c.fetch_multi_draw_elements(mode, &counts, ty, &pointers, m)
        },
        draws::many,
        draws::many_now,
    )
}
