//! GLU for fixedgl: the matrix helpers, projection, error strings,
//! quadrics, mipmaps, polygon tessellation and NURBS of GLU 1.3, computing what SGI's GLU (the system libGLU.so.1)
//! computes and calling GL only through its public C entry points, so the
//! same libGLU.so runs over Mesa and over fixedgl.
//!
//! `ffi` is the C ABI (thin, panic-guarded); `project`, `quadric`,
//! `mipmap` (image scaling and mipmap building) and `tess` (the polygon
//! tessellator, which calls no GL: its output goes to the caller's
//! callbacks) and `nurbs` (B-splines to evaluator calls, as SGI's GLU
//! makes them) hold the behaviour; `gl` is the only module with GL calls.
//! Not implemented yet: GL_BITMAP images in the mipmap builders.

#![allow(non_snake_case)] // the library must be called libGLU.so

mod ffi;
mod gl;
pub mod mipmap;
pub mod project;
pub mod quadric;
pub mod strings;
pub mod nurbs;
pub mod tess;
