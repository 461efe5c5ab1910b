//! Pixel rectangles and bitmaps as fragments.
//!
//! In: an image of RGBA groups or depth values (already converted and
//! transferred), the raster position and glPixelZoom; or a bitmap. Out:
//! [`crate::fragment::Span`]s through the draw's [`FragmentOps`], like the
//! rasterizers produce, with depth = the raster position's z (or the image's
//! depth), texture coordinates and fog distance from the raster position.
//!
//! Placement, measured on Mesa 22.3 (llvmpipe):
//! - glDrawPixels/glCopyPixels start at X = round(x_r) (half away from zero):
//!   raster x 10.3 → column 10, 10.5 and 10.7 → 11.
//! - With zoom z the image covers the pixels whose centre c satisfies
//!   min(X, X + w·z) ≤ c < max(X, X + w·z) (zoom 0.3 on 4 pixels → 1 column;
//!   −1.5 at X = 10 → columns 4..9), and column x shows image column
//!   floor((x + 0.5 − X) / z). Mesa samples a texture there, so where that
//!   quotient is exactly an integer its float rounding decides (zoom 1.5
//!   rounds those ties down, 0.5 and −1.5 up); we take the exact value.
//! - glBitmap's lower-left pixel is floor(x_r − x_orig + 10⁻⁴) (raster 10.9999,
//!   origin 0 → 11; 10.3 and origin 0.3 → 10), not zoomed.

use crate::fragment::{FragmentOps, SPAN_MAX};
use crate::framebuffer::{quantize_depth, Framebuffer};
use crate::raster::{RasterTarget, Varyings};
use crate::raster_pos::RasterPos;
use crate::state::Rect;
use crate::vertex::attr;

/// What each image pixel carries.
pub enum Pixels {
    Color(Vec<[f64; 4]>),
    Depth(Vec<f64>),
}

/// A converted image, row 0 at the bottom; `present` marks pixels that exist
/// (glCopyPixels from outside the framebuffer leaves holes).
pub struct Image {
    pub width: usize,
    pub height: usize,
    pub pixels: Pixels,
    pub present: Option<Vec<bool>>,
}

/// Columns (or rows) a zoomed image covers, and the source index of each.
fn zoomed_range(origin: i64, size: usize, zoom: f32) -> (i64, i64) {
    let a = origin as f64;
    let b = origin as f64 + size as f64 * zoom as f64;
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    // Pixels whose centre p + 0.5 lies in [lo, hi).
    ((lo - 0.5).ceil() as i64, (hi - 0.5).ceil() as i64)
}

#[inline]
fn source_index(p: i64, origin: i64, zoom: f32, size: usize) -> usize {
    let s = ((p as f64 + 0.5 - origin as f64) / zoom as f64).floor();
    s.clamp(0.0, size as f64 - 1.0) as usize
}

/// The integer start of a pixel rectangle at raster coordinate `v`.
pub fn rect_origin(v: f32) -> i64 {
    (v.round() as i64).clamp(-(1 << 40), 1 << 40)
}

/// Fills the constant attributes every pixel-rectangle fragment shares.
fn fragment_template(rp: &RasterPos) -> [f32; attr::COUNT] {
    let mut a = [0.0; attr::COUNT];
    a[attr::COLOR..attr::COLOR + 4].copy_from_slice(&rp.color.to_array());
    a[attr::BACK_COLOR..attr::BACK_COLOR + 4].copy_from_slice(&rp.color.to_array());
    a[attr::SPECULAR..attr::SPECULAR + 4].copy_from_slice(&rp.secondary_color.to_array());
    a[attr::FOG] = rp.distance;
    for (u, coord) in rp.tex_coords.iter().enumerate() {
        a[attr::TEX + 4 * u..attr::TEX + 4 * u + 4].copy_from_slice(&coord.to_array());
    }
    a
}

/// Draws `image` at the raster position with zoom `zoom`.
/// `texturing`: the draw's texturing stage (fragments carry the raster
/// position's texture coordinates).
pub fn draw_image<'a>(
    fb: &'a mut Framebuffer,
    ops: FragmentOps,
    texturing: Option<crate::texture::Texturing>,
    bounds: Rect,
    rp: &RasterPos,
    zoom: (f32, f32),
    image: &Image,
) {
    if image.width == 0 || image.height == 0 || bounds.width <= 0 || bounds.height <= 0 {
        return;
    }
    let x0 = rect_origin(rp.window.x);
    let y0 = rect_origin(rp.window.y);
    let (cx0, cx1) = zoomed_range(x0, image.width, zoom.0);
    let (cy0, cy1) = zoomed_range(y0, image.height, zoom.1);
    let cx0 = cx0.max(bounds.x as i64);
    let cx1 = cx1.min(bounds.x as i64 + bounds.width as i64);
    let cy0 = cy0.max(bounds.y as i64);
    let cy1 = cy1.min(bounds.y as i64 + bounds.height as i64);
    if cx0 >= cx1 || cy0 >= cy1 {
        return;
    }
    let template = fragment_template(rp);
    let z = quantize_depth(rp.window.z, fb.depth_bits);
    let depth_bits = fb.depth_bits;
    let columns: Vec<usize> = (cx0..cx1).map(|x| source_index(x, x0, zoom.0, image.width)).collect();
    let mut target = RasterTarget::new(fb.view(), ops, bounds, Varyings::default());
    target.texturing = texturing;
    for y in cy0..cy1 {
        let row = source_index(y, y0, zoom.1, image.height) * image.width;
        let mut x = cx0;
        while x < cx1 {
            let len = ((cx1 - x) as usize).min(SPAN_MAX);
            target.span.reset(x as usize, y as usize, len);
            let first = (x - cx0) as usize;
            let span = &mut *target.span;
            for (k, a) in span.attrs.iter_mut().enumerate() {
                a[..len].fill(template[k]);
            }
            if let Some(present) = &image.present {
                for i in 0..len {
                    span.alive[i] = present[row + columns[first + i]];
                }
            }
            match &image.pixels {
                Pixels::Color(px) => {
                    for i in 0..len {
                        let c = px[row + columns[first + i]].map(|v| v as f32);
                        span.set_color(i, c);
                    }
                    span.depth[..len].fill(z);
                }
                Pixels::Depth(d) => {
                    for i in 0..len {
                        span.depth[i] = quantize_depth(d[row + columns[first + i]] as f32, depth_bits);
                    }
                }
            }
            target.flush_span();
            x += len as i64;
        }
    }
}

/// Writes stencil values (already shifted, offset and mapped) with zoom,
/// through the scissor box and the stencil write mask only (GL 2.1 §3.6.4).
#[expect(clippy::too_many_arguments, reason = "GL's own parameter list plus the image it works on")]
pub fn draw_stencil(fb: &mut Framebuffer, bounds: Rect, rp: &RasterPos, zoom: (f32, f32), width: usize, height: usize, values: &[i64], present: Option<&[bool]>, write_mask: u8) {
    if width == 0 || height == 0 || fb.stencil.is_empty() {
        return;
    }
    let x0 = rect_origin(rp.window.x);
    let y0 = rect_origin(rp.window.y);
    let (cx0, cx1) = zoomed_range(x0, width, zoom.0);
    let (cy0, cy1) = zoomed_range(y0, height, zoom.1);
    let cx0 = cx0.max(bounds.x as i64);
    let cx1 = cx1.min(bounds.x as i64 + bounds.width as i64);
    let cy0 = cy0.max(bounds.y as i64);
    let cy1 = cy1.min(bounds.y as i64 + bounds.height as i64);
    let max = if fb.stencil_bits >= 8 { 0xff } else { (1u32 << fb.stencil_bits) as i64 - 1 };
    let fbw = fb.width;
    for y in cy0..cy1 {
        let row = source_index(y, y0, zoom.1, height) * width;
        for x in cx0..cx1 {
            let src = row + source_index(x, x0, zoom.0, width);
            if present.is_some_and(|p| !p[src]) {
                continue;
            }
            let v = (values[src] & max) as u8;
            let s = &mut fb.stencil[y as usize * fbw + x as usize];
            *s = (*s & !write_mask) | (v & write_mask);
        }
    }
}

/// glBitmap's fragments: the set bits of `bits` (row-major, row 0 at the
/// bottom) with the raster colour, lower-left pixel at `origin`.
#[expect(clippy::too_many_arguments, reason = "GL's own parameter list plus the image it works on")]
#[allow(clippy::too_many_arguments)]
pub fn draw_bitmap<'a>(
    fb: &'a mut Framebuffer,
    ops: FragmentOps,
    texturing: Option<crate::texture::Texturing>,
    bounds: Rect,
    rp: &RasterPos,
    origin: (i64, i64),
    width: usize,
    height: usize,
    bits: &[bool],
) {
    let x0 = origin.0.max(bounds.x as i64);
    let x1 = (origin.0 + width as i64).min(bounds.x as i64 + bounds.width as i64);
    let y0 = origin.1.max(bounds.y as i64);
    let y1 = (origin.1 + height as i64).min(bounds.y as i64 + bounds.height as i64);
    if x0 >= x1 || y0 >= y1 {
        return;
    }
    let template = fragment_template(rp);
    let z = quantize_depth(rp.window.z, fb.depth_bits);
    let mut target = RasterTarget::new(fb.view(), ops, bounds, Varyings::default());
    target.texturing = texturing;
    for y in y0..y1 {
        let row = (y - origin.1) as usize * width;
        let mut x = x0;
        while x < x1 {
            let len = ((x1 - x) as usize).min(SPAN_MAX);
            let first = row + (x - origin.0) as usize;
            let lit = &bits[first..first + len];
            if lit.iter().any(|&b| b) {
                target.span.reset(x as usize, y as usize, len);
                let span = &mut *target.span;
                span.alive[..len].copy_from_slice(lit);
                for (k, a) in span.attrs.iter_mut().enumerate() {
                    a[..len].fill(template[k]);
                }
                span.depth[..len].fill(z);
                target.flush_span();
            }
            x += len as i64;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zoom_footprints_match_mesa() {
        assert_eq!(zoomed_range(10, 4, 1.0), (10, 14));
        assert_eq!(zoomed_range(10, 4, -1.5), (4, 10));
        assert_eq!(zoomed_range(10, 4, 0.3), (10, 11));
        assert_eq!(zoomed_range(10, 4, -0.5), (8, 10));
        assert_eq!(zoomed_range(10, 4, 2.5), (10, 20));
        assert_eq!(rect_origin(10.5), 11);
        assert_eq!(rect_origin(10.3), 10);
        // Zoom 2.5: Mesa shows 0 0 0 1 1 2 2 here; column 32 is an exact tie,
        // which we give to the upper image column.
        let idx: Vec<usize> = (30..37).map(|x| source_index(x, 30, 2.5, 8)).collect();
        assert_eq!(idx, vec![0, 0, 1, 1, 1, 2, 2]);
    }
}
