//! Line rasterization (non-antialiased, any width).
//!
//! In: the two [`WindowVertex`]es of a clipped segment and the line width.
//! Out: fragments, one column (x-major) or row (y-major) span per step.
//!
//! A one-pixel line lights, in each column (row) whose centre it crosses, the
//! pixel the line passes through, with the column of the last endpoint left
//! out, so that a strip draws its shared vertices once (the diamond-exit rule
//! of the spec, in its usual half-open form). A wide line extends each step to
//! a span of `width` pixels across the major axis, as GL 1.x describes
//! non-antialiased wide lines.

use super::{RasterTarget, WindowVertex};
use crate::framebuffer::quantize_depth;

/// Rasterizes the segment a→b.
/// The constant (flat) attributes come from `b`, the provoking vertex.
pub fn rasterize(target: &mut RasterTarget, a: &WindowVertex, b: &WindowVertex, width: f32) {
    let (dx, dy) = ((b.x - a.x) as f64, (b.y - a.y) as f64);
    if dx == 0.0 && dy == 0.0 {
        return;
    }
    let x_major = dx.abs() >= dy.abs();
    // Work in (major, minor) coordinates.
    let (a_major, b_major, a_minor, d_major, d_minor) = if x_major {
        (a.x as f64, b.x as f64, a.y as f64, dx, dy)
    } else {
        (a.y as f64, b.y as f64, a.x as f64, dy, dx)
    };
    // Pixel indices along the major axis whose centres lie in the half-open
    // interval from a (included) to b (excluded).
    let (first, last) = if d_major > 0.0 {
        ((a_major - 0.5).ceil() as i64, (b_major - 0.5).ceil() as i64 - 1)
    } else {
        ((b_major - 0.5).floor() as i64 + 1, (a_major - 0.5).floor() as i64)
    };
    let w = (width.round().max(1.0)) as i64;
    let bounds = target.bounds;
    let (major_lo, major_hi, minor_lo, minor_hi) = if x_major {
        (bounds.x as i64, (bounds.x + bounds.width) as i64 - 1, bounds.y as i64, (bounds.y + bounds.height) as i64 - 1)
    } else {
        (bounds.y as i64, (bounds.y + bounds.height) as i64 - 1, bounds.x as i64, (bounds.x + bounds.width) as i64 - 1)
    };
    let first = first.max(major_lo);
    let last = last.min(major_hi);
    let depth_bits = target.fb.depth_bits;
    for m in first..=last {
        let centre = m as f64 + 0.5;
        let t = (centre - a_major) / d_major;
        let minor = a_minor + t * d_minor;
        let lo = (minor - w as f64 / 2.0 - 0.5).ceil() as i64;
        let lo = if w == 1 { minor.floor() as i64 } else { lo };
        let z = quantize_depth(a.z + t as f32 * (b.z - a.z), depth_bits);
        // Perspective-correct: interpolate a/w and 1/w.
        let inv_w = a.inv_w as f64 + t * (b.inv_w as f64 - a.inv_w as f64);
        let value = |k: usize| {
            let va = a.attrs[k] as f64 * a.inv_w as f64;
            let vb = b.attrs[k] as f64 * b.inv_w as f64;
            ((va + t * (vb - va)) / inv_w) as f32
        };
        for n in lo.max(minor_lo)..=(lo + w - 1).min(minor_hi) {
            let (x, y) = if x_major { (m, n) } else { (n, m) };
            target.span.reset(x as usize, y as usize, 1);
            target.set_fragment(0, b, value);
            target.span.depth[0] = z;
            target.flush_span();
        }
    }
}
