//! Texturing (GL 1.0–1.4): texture objects and images, and their use by the
//! pipeline.
//!
//! Two halves meet here through the types of this module and
//! `state/texture.rs`:
//! - images and objects (`image.rs`, `object.rs`): glTexImage*, glTexSubImage*,
//!   glCopyTex*, glGetTexImage, glTexParameter, texture names and bindings,
//!   completeness. In: the application's pixels (through `pixels/`). Out:
//!   [`TexImage`] levels in their stored precision, expanded to RGBA8.
//! - sampling (`sample.rs`, `env.rs`, `texgen.rs`): texture coordinates per
//!   vertex, λ, filtering and wrapping, the texture environment. In: a
//!   fragment's interpolated coordinates. Out: the textured colour, before the
//!   secondary colour is added and before fog.

pub mod bilinear;
pub mod env;
pub mod get;
pub mod image;
pub mod mipmap;
pub mod object;
pub mod sample;
pub mod specify;
pub mod texgen;
pub mod texturing;
pub mod units;

pub use image::{BaseFormat, TexImage};
pub use texturing::{TexPlanes, Texturing};
