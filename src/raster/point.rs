//! Point rasterization, aliased and antialiased (GL_POINT_SMOOTH), any size.
//!
//! In: one [`WindowVertex`] and the point size. Out: a square of fragments
//! (aliased), or a disc of fragments whose alpha carries the coverage
//! (smooth: [`rasterize_smooth`]).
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
    // No λ planes (ρ is 1): a triangle's must not leak into this primitive.
    target.span.tex_planes.valid = false;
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

/// How one point is drawn, chosen once per draw: [`rasterize`] (aliased)
/// or [`rasterize_smooth`] (GL_POINT_SMOOTH).
pub type PointFn = fn(&mut RasterTarget, &WindowVertex, f32);

/// The radius of a smooth point and the squared normalised radius `k`
/// inside which coverage is full, as Mesa's draw module ("aapoint") sets
/// them: radius 1 for sizes ≤ 2 (so small smooth points never vanish), else
/// size/2; `k = (1 − 1/radius)²`, i.e. the coverage falls off over the
/// outermost pixel of the radius.
fn smooth_radius(size: f32) -> (f32, f32) {
    let r = if size <= 2.0 { 1.0 } else { 0.5 * size };
    let k = 1.0 - 1.0 / r;
    (r, k * k)
}

/// The coverage of a fragment at squared normalised distance `d` from the
/// centre of a smooth point (`d` = 1 on the rim): 1 up to `k`, then falling
/// linearly in `d` to 0 at the rim; `None` beyond it (no fragment).
///
/// This is the function Mesa's draw module describes for its AA points.
/// llvmpipe 22.3 runs it with the two branches swapped (measured,
/// docs/MESA-RASTER.md §6b): fragments inside `k` get `(1 − d)/(1 − k) ≥ 1`
/// times the colour's alpha (clamped at 1 by the colour buffer) and the rim
/// gets full alpha, so its smooth points have no falloff and can carry more
/// alpha than the fragment had. fixedgl follows the spec (coverage in [0, 1]
/// that falls off towards the edge); the footprint is the same as Mesa's.
#[inline]
fn smooth_coverage(d: f32, k: f32) -> Option<f32> {
    if !(d <= 1.0) {
        None
    } else if d > k {
        Some(((1.0 - d) / (1.0 - k)).clamp(0.0, 1.0))
    } else {
        Some(1.0)
    }
}

/// An antialiased point (GL_POINT_SMOOTH), as Mesa's draw module has
/// llvmpipe draw it: a square of half-side `r` around the point (see
/// [`smooth_radius`]) filled with the triangle rule (corners snapped to
/// 1/256 pixel; a centre on the left or bottom side is inside, on the right
/// or top side outside), keeping the fragments whose centre is within the
/// disc of radius `r` (on the rim included), each with alpha × coverage
/// ([`smooth_coverage`]). The footprint matches llvmpipe exactly
/// (`scripts/probes/p15_smooth.c`).
pub fn rasterize_smooth(target: &mut RasterTarget, v: &WindowVertex, size: f32) {
    // No λ planes (ρ is 1): a triangle's must not leak into this primitive.
    target.span.tex_planes.valid = false;
    let (r, k) = smooth_radius(size);
    let one = (1i64 << crate::state::SUBPIXEL_BITS) as f64;
    // Pixel centres c·ONE with lo ≤ c·ONE < hi, per axis.
    let range = |p: f32| {
        let (lo, hi) = (super::snap(p - r), super::snap(p + r));
        ((lo as f64 / one).ceil() as i64, ((hi - 1) as f64 / one).floor() as i64)
    };
    if !(v.x.is_finite() && v.y.is_finite() && r.is_finite()) {
        return;
    }
    let bounds = target.bounds;
    let (x0, x1) = range(v.x);
    let (y0, y1) = range(v.y);
    let x0 = x0.max(bounds.x as i64);
    let x1 = x1.min((bounds.x + bounds.width) as i64 - 1);
    let y0 = y0.max(bounds.y as i64);
    let y1 = y1.min((bounds.y + bounds.height) as i64 - 1);
    let z = quantize_depth(v.z, target.fb.depth_bits);
    let inv_r = 1.0 / r;
    for y in y0..=y1 {
        let t = (y as f32 + 0.5 - v.y) * inv_r;
        // The run of this row inside the disc, then spans of it.
        let mut x = x0;
        while x <= x1 {
            let s = (x as f32 + 0.5 - v.x) * inv_r;
            if smooth_coverage(s * s + t * t, k).is_some() {
                break;
            }
            x += 1;
        }
        let mut last = x1;
        while last >= x {
            let s = (last as f32 + 0.5 - v.x) * inv_r;
            if smooth_coverage(s * s + t * t, k).is_some() {
                break;
            }
            last -= 1;
        }
        while x <= last {
            let len = ((last - x + 1) as usize).min(SPAN_MAX);
            target.span.reset(x as usize, y as usize, len);
            // Coverage multiplies alpha after texturing and fog (GL 1.4 §3.12).
            target.span.has_coverage = true;
            for i in 0..len {
                target.set_fragment(i, v, |k| v.attrs[k]);
                let s = ((x + i as i64) as f32 + 0.5 - v.x) * inv_r;
                target.span.coverage[i] = smooth_coverage(s * s + t * t, k).unwrap_or(0.0);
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
    fn smooth_radius_and_knee() {
        assert_eq!(smooth_radius(1.0), (1.0, 0.0));
        assert_eq!(smooth_radius(2.0), (1.0, 0.0));
        let (r, k) = smooth_radius(10.0);
        assert_eq!(r, 5.0);
        assert!((k - 0.64).abs() < 1e-6);
    }

    #[test]
    fn smooth_coverage_is_a_falloff_within_0_and_1() {
        let k = 0.64;
        assert_eq!(smooth_coverage(0.0, k), Some(1.0));
        assert_eq!(smooth_coverage(0.64, k), Some(1.0));
        assert_eq!(smooth_coverage(1.0, k), Some(0.0));
        assert_eq!(smooth_coverage(1.0001, k), None);
        assert_eq!(smooth_coverage(f32::NAN, k), None);
        let mut last = 1.0;
        for i in 0..=100 {
            let c = smooth_coverage(i as f32 / 100.0, k).unwrap();
            assert!((0.0..=1.0).contains(&c) && c <= last);
            last = c;
        }
        // Radius 1 (k = 0): the centre alone has full coverage.
        assert_eq!(smooth_coverage(0.5, 0.0), Some(0.5));
    }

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
