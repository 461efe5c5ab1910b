//! GLU for fixedgl: the matrix helpers, projection, error strings and
//! quadrics of GLU 1.3, computing what SGI's GLU (the system libGLU.so.1)
//! computes and calling GL only through its public C entry points, so the
//! same libGLU.so runs over Mesa and over fixedgl.
//!
//! `ffi` is the C ABI (thin, panic-guarded); `project`, `quadric` and
//! `mipmap` (image scaling and mipmap building) hold the behaviour; `gl` is
//! the only module with GL calls. Not implemented yet: tessellation, NURBS,
//! GL_BITMAP images in the mipmap builders.

#![allow(non_snake_case)] // the library must be called libGLU.so

mod ffi;
mod gl;
pub mod mipmap;
pub mod project;
pub mod quadric;
pub mod strings;
pub mod tess;
