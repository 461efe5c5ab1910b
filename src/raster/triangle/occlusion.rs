//! Whether a triangle is hidden whole by the depth buffer.
//!
//! In: a triangle's [`Coverage`] (its box of pixel centres, within the
//! target's bounds), the early depth test and the framebuffer view. Out:
//! true when no fragment the triangle could make passes the test, found
//! from the depths stored in its box: then it is not set up at all. Only
//! asked when the depth test is early (no alpha or stencil test), so a
//! fragment that fails it has no effect at all, and skipping the triangle
//! changes no pixel.
//!
//! A bound of the triangle's fragment depths comes from its vertices'
//! window z: a covered pixel centre lies in the snapped triangle, whose
//! corners are within 1/512 pixel of the unsnapped ones the depth plane
//! passes through, so the plane there is within (|dz/dx| + |dz/dy|)/512 of
//! the vertices' range; the bound is widened by twice that. Rounding to f32
//! and quantizing keep the order, so the quantized bound is a bound of the
//! quantized fragment depths. The stored depths of the box (at most
//! [`MAX_BOX_PIXELS`]) are read row by row, and the first row with a value
//! the bound cannot exclude ends the search (a visible triangle pays for
//! about one row).
//!
//! A lit sphere drawn without culling (sphere_1light) draws each strip's
//! back half over its front half: those triangles are all hidden.

use super::{Coverage, CompareFunc, DepthTest};
use crate::framebuffer::{quantize_depth, FramebufferView};

/// Whether every fragment of the triangle `t` fails `test` against the
/// depths the view holds (`bits` bits each).
#[inline(always)]
pub(super) fn hidden(fb: &mut FramebufferView, t: &Coverage, test: DepthTest, bits: u32) -> bool {
    let [a, b, c] = t.w;
    let (z0, z1, z2) = (a.z as f64, b.z as f64, c.z as f64);
    // The depth plane's gradient, from the unsnapped positions.
    let (x1, y1, x2, y2) = ((b.x - a.x) as f64, (b.y - a.y) as f64, (c.x - a.x) as f64, (c.y - a.y) as f64);
    let area2 = x1 * y2 - x2 * y1;
    let (dz1, dz2) = (z1 - z0, z2 - z0);
    let (dzdx, dzdy) = ((dz1 * y2 - dz2 * y1) / area2, (x1 * dz2 - x2 * dz1) / area2);
    let margin = (dzdx.abs() + dzdy.abs()) * (1.0 / 256.0) + 1e-9;
    let low = z0.min(z1).min(z2) - margin;
    let high = z0.max(z1).max(z2) + margin;
    if !(low.is_finite() && high.is_finite()) {
        return false;
    }
    let (near, far) = (quantize_depth(low as f32, bits), quantize_depth(high as f32, bits));
    match test.func {
        // Hidden when the farthest stored depth is nearer than (or, for
        // LEQUAL, as near as) the nearest fragment's; GREATER and GEQUAL
        // the other way round.
        CompareFunc::Less => every_row(fb, t, 0, u32::max, |d| d <= near),
        CompareFunc::Lequal => every_row(fb, t, 0, u32::max, |d| d < near),
        CompareFunc::Greater => every_row(fb, t, u32::MAX, u32::min, |d| d >= far),
        CompareFunc::Gequal => every_row(fb, t, u32::MAX, u32::min, |d| d > far),
        _ => false,
    }
}

/// Boxes of more pixels than this are not searched: a large triangle's
/// set-up is small against its fragments, whose rows the early depth test
/// rejects whole where they are hidden (and a visible large triangle can
/// be hidden in many rows before the one that shows it).
const MAX_BOX_PIXELS: i64 = 1024;

/// Whether a box of `pixels` pixels is searched.
#[inline(always)]
pub(super) fn searches(pixels: i64) -> bool {
    pixels <= MAX_BOX_PIXELS
}

/// Whether `hides(r)` holds for every row of the box, r being the row's
/// stored depths folded from `start` with `fold` (max or min).
#[inline(always)]
fn every_row(fb: &mut FramebufferView, t: &Coverage, start: u32, fold: fn(u32, u32) -> u32, hides: impl Fn(u32) -> bool) -> bool {
    if !searches((t.col_hi - t.col_lo + 1) * (t.row_hi - t.row_lo + 1)) {
        return false;
    }
    let (lo, hi) = (t.col_lo as usize, t.col_hi as usize);
    let mut memory = fb.rows(t.row_lo as usize, t.row_hi as usize);
    for y in t.row_lo..=t.row_hi {
        let Some(mut row) = memory.row(y as usize) else { return false };
        if !hides(row.depth_span(lo, hi - lo + 1).iter().fold(start, |m, &d| fold(m, d))) {
            return false;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::super::{rasterize, Coverage, RasterTarget, WindowVertex};
    use super::hidden;
    use crate::enums::CompareFunc;
    use crate::fragment::{AlphaTest, DepthTest, FragmentOps};
    use crate::framebuffer::{quantize_depth, ColorFormat, Framebuffer};
    use crate::raster::Varyings;
    use crate::vertex::attr;

    /// Random triangles over random stored depths, under each function that
    /// can hide: wherever `hidden` says so, drawing the triangle with the
    /// depth test (late, through an alpha test that passes all, so nothing
    /// asks `hidden`) changes no colour and no depth. Both answers must come
    /// up often, and the triangles include slivers and ones that stick out of
    /// the view.
    #[test]
    fn a_hidden_triangle_changes_no_pixel() {
        const W: usize = 40;
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut random = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut hidden_count, mut shown_count) = (0, 0);
        for case in 0..8000 {
            let func = [CompareFunc::Less, CompareFunc::Lequal, CompareFunc::Greater, CompareFunc::Gequal][case % 4];
            let mut fb = Framebuffer::owned(ColorFormat::Rgba, W, W, 24, 0);
            // Stored: a tilted plane around 0.5 with a little noise, or flat.
            // A quarter of the cases: flat stored depth and a flat triangle
            // a few steps of 2^-24 from it (the rounding at the very edge).
            let exact = (case / 16) % 4 == 0;
            let (base, tilt, noise) = (0.3 + 0.4 * random(), 0.004 * (random() - 0.5), if case % 3 == 0 { 0.0 } else { 1e-5 });
            let (tilt, noise) = if exact { (0.0, 0.0) } else { (tilt, noise) };
            for y in 0..W {
                for x in 0..W {
                    let z = base + tilt * (x as f64 + y as f64) + noise * (random() - 0.5);
                    fb.depth[y * W + x] = quantize_depth(z as f32, 24);
                }
            }
            // A triangle of up to 30 pixels a side (or a sliver), its depths
            // near the stored ones: ahead, behind or across.
            let scale = if exact { 0.0 } else { [0.02, 1e-3, 1e-4, 1e-5][(case / 4) % 4] };
            let offset = if exact { ((random() * 7.0).floor() - 3.0) / (1 << 24) as f64 } else { scale * (random() - 0.5) };
            let size = if case % 5 == 0 { 3.0 } else { 30.0 };
            let corner = |random: &mut dyn FnMut() -> f64| {
                let (x, y) = (-4.0 + (W as f64 + 8.0) * random(), -4.0 + (W as f64 + 8.0) * random());
                (x, y)
            };
            let (x0, y0) = corner(&mut random);
            let mut v = [(x0, y0); 3];
            for p in &mut v[1..] {
                *p = (x0 + size * (random() - 0.5), y0 + size * (random() - 0.5));
            }
            if case % 7 == 0 {
                // A sliver: the third corner nearly on the first edge.
                let t = random();
                v[2] = (v[0].0 + t * (v[1].0 - v[0].0) + 0.01, v[0].1 + t * (v[1].1 - v[0].1));
            }
            let mut vertex = |(x, y): (f64, f64)| {
                let mut attrs = [0.0; attr::COUNT];
                attrs[attr::COLOR..attr::COLOR + 4].copy_from_slice(&[0.2, 0.9, 0.4, 1.0]);
                let z = base + tilt * (x + y) + offset + scale * 0.5 * (random() - 0.5);
                WindowVertex { x: x as f32, y: y as f32, z: z as f32, inv_w: 1.0, attrs, edge_flag: true }
            };
            let w = [vertex(v[0]), vertex(v[1]), vertex(v[2])];
            let depth = DepthTest { func, write: true };
            let early = FragmentOps { depth: Some(depth), ..FragmentOps::REPLACE };
            let bounds = fb.bounds();
            let says_hidden = {
                let target = RasterTarget::new(fb.view(), early, bounds, Varyings { smooth: true, ..Varyings::default() });
                let mut target = target;
                match Coverage::new(&target, [&w[0], &w[1], &w[2]]) {
                    Some(t) => hidden(&mut target.fb, &t, depth, 24),
                    None => continue,
                }
            };
            let (color_before, depth_before) = (fb.color_bytes().to_vec(), fb.depth.clone());
            let late = FragmentOps { alpha: Some(AlphaTest { func: CompareFunc::Always, reference: 0 }), ..early };
            let mut target = RasterTarget::new(fb.view(), late, bounds, Varyings { smooth: true, ..Varyings::default() });
            rasterize(&mut target, [&w[0], &w[1], &w[2]]);
            drop(target);
            let unchanged = fb.color_bytes() == &color_before[..] && fb.depth == depth_before;
            if says_hidden {
                hidden_count += 1;
                assert!(unchanged, "case {case}: {func:?} triangle {v:?} said hidden, but it drew");
            } else if !unchanged {
                shown_count += 1;
            }
        }
        assert!(hidden_count > 300 && shown_count > 300, "hidden {hidden_count}, shown {shown_count}");
    }
}
