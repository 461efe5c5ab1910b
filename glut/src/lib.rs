//! Headless GLUT: the GLUT 3 / freeglut 3 API over OSMesa, for fixedgl and Mesa.
//!
//! Windows are off-screen OSMesa contexts over RGBA byte buffers; the main
//! loop runs on a virtual clock and writes finished frames as PNG files; input
//! comes from a script in the environment. GL is reached only through its
//! public C entry points (`gl`), OSMesa through `dlsym` (`osmesa`), so the same
//! libglut.so runs on Mesa's libOSMesa.so.8 and on fixedgl's libGL.so.1.
//! See glut/README.md for the environment variables.
//!
//! Layout: `ffi` (the C ABI, thin) → `api` (GLUT behaviour) → `state`
//! (windows, menus, timers), `window` (contexts, frame capture), `events` and
//! `config` (the headless script), `fonts`, `shapes`. All `unsafe` sits in
//! `gl`, `osmesa` and `cptr`.

pub mod api;
pub mod compare;
pub mod config;
mod cptr;
pub mod enums;
pub mod events;
pub mod ffi;
pub mod fonts;
mod gl;
pub mod messages;
pub mod modes;
mod osmesa;
pub mod shapes;
pub mod state;
pub mod window;
