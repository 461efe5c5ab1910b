//! The C ABI: the only place for `unsafe`, `#[no_mangle]` and panic guards.
//!
//! Every exported function is a line or three: read pointer arguments with
//! [`read`] (the one place raw pointers are checked), then hand a closure to
//! [`command`] (compilable into display lists), [`immediate`] (executed at
//! once, never compiled) or [`query`] (returns a value). These find the
//! current context (`current`), do nothing without one, and stop any panic
//! at the boundary. Raw GLenums are decoded inside the closures with the typed enums
//! of `crate::enums`, so a bad value recorded into a display list raises its
//! error when the list runs, as GL says.
#![allow(unsafe_code)]
#![allow(non_snake_case, clippy::missing_safety_doc)]

mod arrays;
mod current;
mod eval;
mod attrib;
mod fragment;
mod gl;
mod lighting;
mod raster;
mod osmesa;
mod pixels;
mod select;
mod stubs;
mod texenv;
mod texture;

use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::context::Context;
use current::with_current;
use crate::error::GlResult;

/// Runs `f`, turning a panic into `R::default()`.
#[inline(always)]
fn guard<R: Default>(f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_default()
}

/// A command that display lists may record.
#[inline(always)]
fn command<F>(f: F)
where
    F: Fn(&mut Context) -> GlResult + Send + Sync + 'static,
{
    guard(|| {
        with_current(|ctx| ctx.submit(f));
    })
}

/// A command that is not allowed between glBegin and glEnd (most of them).
#[inline]
fn state_command<F>(f: F)
where
    F: Fn(&mut Context) -> GlResult + Send + Sync + 'static,
{
    command(move |ctx| {
        // The core's setters flush deferred drawing themselves, and only when
        // they change something (as Mesa's do).
        ctx.require_outside_begin_end()?;
        f(ctx)
    })
}

/// A command executed at once even while a display list is compiled.
#[inline]
fn immediate(f: impl FnOnce(&mut Context) -> GlResult) {
    guard(|| {
        with_current(|ctx| {
            if !ctx.inside_begin_end() {
                ctx.flush_vertices();
            }
            let result = f(ctx);
            ctx.record(result);
        });
    })
}

/// A query: its value, or `R::default()` with the error recorded.
#[inline]
fn query<R: Default>(f: impl FnOnce(&mut Context) -> GlResult<R>) -> R {
    guard(|| {
        with_current(|ctx| {
            if !ctx.inside_begin_end() {
                ctx.flush_vertices();
            }
            match f(ctx) {
                Ok(v) => v,
                Err(e) => {
                    ctx.record(Err(e));
                    R::default()
                }
            }
        })
        .unwrap_or_default()
    })
}

/// Reads `N` values from a caller's array; `None` for a null pointer.
///
/// # Safety
/// `p` must be null or point to `N` readable values of `T`.
#[inline]
unsafe fn read<T: Copy, const N: usize>(p: *const T) -> Option<[T; N]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the caller promises N readable values; unaligned reads are fine.
    Some(std::array::from_fn(|i| unsafe { p.add(i).read_unaligned() }))
}

/// A caller's output array of `len` values as a slice; `None` for null.
///
/// # Safety
/// `p` must be null or point to `len` writable values of `T`.
#[inline]
unsafe fn out_slice<'a, T>(p: *mut T, len: usize) -> Option<&'a mut [T]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the caller promises `len` writable values.
    Some(unsafe { std::slice::from_raw_parts_mut(p, len) })
}
