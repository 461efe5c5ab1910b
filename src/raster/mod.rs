//! Rasterization: window-space primitives to spans of fragments.
//!
//! In: [`WindowVertex`]es (window x, y, depth, 1/w and the interpolated
//! attributes) of a clipped, culled primitive, and the rectangle fragments may
//! land in (scissor ∩ framebuffer). Out: [`crate::fragment::Span`]s handed to
//! the per-fragment operations.
//!
//! Pixel centres are at half-integers; vertices are snapped to
//! [`crate::state::SUBPIXEL_BITS`] bits of sub-pixel precision, as llvmpipe.

pub mod line;
pub mod point;
pub mod triangle;

use glam::Vec4;

use crate::fragment::{FragmentOps, Span};
use crate::framebuffer::Framebuffer;
use crate::state::Rect;
use crate::vertex::attr;

/// A vertex after the perspective divide and the viewport transform.
#[derive(Copy, Clone, Debug)]
pub struct WindowVertex {
    pub x: f32,
    pub y: f32,
    /// Window depth in [0, 1] (after glDepthRange).
    pub z: f32,
    /// 1 / w_clip, for perspective-correct interpolation.
    pub inv_w: f32,
    /// Primary colour chosen for the primitive's facing.
    pub color: Vec4,
    /// All attributes, as they came out of clipping.
    pub attrs: [f32; attr::COUNT],
    pub edge_flag: bool,
}

/// Where fragments go and what happens to them: fixed for one draw.
pub struct RasterTarget<'a> {
    pub fb: &'a mut Framebuffer,
    pub ops: FragmentOps,
    /// Fragments outside this rectangle are never produced.
    pub bounds: Rect,
    pub span: Span,
}

impl<'a> RasterTarget<'a> {
    pub fn new(fb: &'a mut Framebuffer, ops: FragmentOps, bounds: Rect) -> Self {
        Self { fb, ops, bounds, span: Span::new() }
    }

    #[inline]
    pub fn flush_span(&mut self) {
        if self.span.len > 0 {
            self.ops.process(self.fb, &mut self.span);
            self.span.len = 0;
        }
    }
}

/// Snaps a window coordinate to the sub-pixel grid, relative to pixel
/// centres: pixel i's centre is at `i << SUBPIXEL_BITS`. Computed in f32 and
/// rounded half to even, as llvmpipe does (docs/MESA-RASTER.md §1).
#[inline]
pub fn snap(v: f32) -> i64 {
    ((v - 0.5) * (1u32 << crate::state::SUBPIXEL_BITS) as f32).round_ties_even() as i64
}
