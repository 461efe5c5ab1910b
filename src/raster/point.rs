//! Point rasterization (non-antialiased, any size).
//!
//! In: one [`WindowVertex`] and the point size. Out: a square of fragments.
//!
//! The size is rounded half down to an integer n ≥ 1, and the square holds
//! the pixels whose centre c satisfies p − n/2 < c ≤ p + n/2 on each axis:
//! llvmpipe's footprint (docs/MESA-RASTER.md §7), which for odd n is GL 1.x's
//! square centred on the pixel holding the point.

use super::{RasterTarget, WindowVertex};
use crate::fragment::SPAN_MAX;
use crate::framebuffer::quantize_depth;

/// The size as a whole number of pixels: rounded half down, at least 1.
fn whole_size(size: f32) -> i64 {
    ((size - 0.5).ceil() as i64).max(1)
}

/// Pixel indices i with p − n/2 < i + 0.5 ≤ p + n/2, as (first, last).
fn pixel_range(p: f32, n: i64) -> (i64, i64) {
    let half = n as f32 * 0.5;
    let first = (p - half - 0.5).floor() as i64 + 1;
    let last = (p + half - 0.5).floor() as i64;
    (first, last)
}

pub fn rasterize(target: &mut RasterTarget, v: &WindowVertex, size: f32) {
    let n = whole_size(size);
    let bounds = target.bounds;
    let (x0, x1) = pixel_range(v.x, n);
    let (y0, y1) = pixel_range(v.y, n);
    let x0 = x0.max(bounds.x as i64);
    let x1 = x1.min((bounds.x + bounds.width) as i64 - 1);
    let y0 = y0.max(bounds.y as i64);
    let y1 = y1.min((bounds.y + bounds.height) as i64 - 1);
    let z = quantize_depth(v.z, target.fb.depth_bits);
    for y in y0..=y1 {
        let mut x = x0;
        while x <= x1 {
            let len = ((x1 - x + 1) as usize).min(SPAN_MAX);
            target.span.reset(x as usize, y as usize, len);
            for i in 0..len {
                target.set_fragment(i, v, |k| v.attrs[k]);
            }
            target.span.depth[..len].fill(z);
            target.flush_span();
            x += len as i64;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_round_half_down() {
        assert_eq!(whole_size(0.1), 1);
        assert_eq!(whole_size(2.5), 2);
        assert_eq!(whole_size(3.5), 3);
        assert_eq!(whole_size(4.5), 4);
        assert_eq!(whole_size(4.6), 5);
    }

    #[test]
    fn footprint_owns_right_and_top() {
        assert_eq!(pixel_range(5.3, 1), (5, 5));
        assert_eq!(pixel_range(5.3, 3), (4, 6));
        assert_eq!(pixel_range(5.3, 2), (4, 5));
        // A point exactly on a pixel boundary with n = 1 takes the pixel above it.
        assert_eq!(pixel_range(5.0, 1), (5, 5));
        assert_eq!(pixel_range(5.5, 2), (5, 6));
    }
}
