//! Rasterization: window-space primitives to spans of fragments.
//!
//! In: [`WindowVertex`]es (window x, y, depth, 1/w and the interpolated
//! attributes) of a clipped, culled primitive, and the rectangle fragments may
//! land in (scissor ∩ framebuffer). Out: [`crate::fragment::Span`]s handed to
//! the per-fragment operations.
//!
//! Pixel centres are at half-integers; vertices are snapped to
//! [`crate::state::SUBPIXEL_BITS`] bits of sub-pixel precision, as llvmpipe.

pub mod bands;
pub mod line;
pub mod point;
pub mod triangle;
pub mod worker;

use glam::Vec4;

use crate::fragment::{FragmentOps, Span};
use crate::framebuffer::FramebufferView;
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
    /// All attributes; the front slots (`attr::COLOR`, `attr::SPECULAR`) hold
    /// the colours of the face the primitive shows.
    pub attrs: [f32; attr::COUNT],
    pub edge_flag: bool,
}

impl WindowVertex {
    pub const ZERO: WindowVertex = WindowVertex { x: 0.0, y: 0.0, z: 0.0, inv_w: 0.0, attrs: [0.0; attr::COUNT], edge_flag: true };

    /// Puts the back face's colours in the front slots the rasterizers
    /// read (two-sided lighting, for a back-facing primitive).
    #[inline]
    pub fn show_back_colours(&mut self) {
        self.attrs.copy_within(attr::BACK_COLOR..attr::BACK_COLOR + 4, attr::COLOR);
        self.attrs.copy_within(attr::BACK_SPECULAR..attr::BACK_SPECULAR + 4, attr::SPECULAR);
    }

    #[inline]
    pub fn color(&self) -> Vec4 {
        Vec4::from_slice(&self.attrs[attr::COLOR..attr::COLOR + 4])
    }
}

/// Which attributes a draw interpolates, decided once per draw.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct Varyings {
    /// Primary and secondary colour vary across primitives (smooth or Phong shading).
    pub smooth: bool,
    /// The secondary colour is needed (separate specular, colour sum).
    pub specular: bool,
    pub fog: bool,
    /// Texture-coordinate components to interpolate per unit (0: none;
    /// s, t, r, q in that order: 2 for a 2D texture, 4 when q varies).
    pub tex: [u8; crate::state::texture::MAX_TEXTURE_UNITS],
    /// The texturing stage needs λ: triangles hand it their attribute planes.
    pub tex_lod: bool,
    /// Eye-space normal and position, for per-fragment lighting.
    pub phong: bool,
}

impl Varyings {
    /// The attribute indices to interpolate; `constant` gets those that are
    /// the same across the primitive (flat colours).
    pub fn indices(&self, interpolated: &mut Vec<usize>, constant: &mut Vec<usize>) {
        interpolated.clear();
        constant.clear();
        let colors = if self.smooth { &mut *interpolated } else { &mut *constant };
        colors.extend(attr::COLOR..attr::COLOR + 4);
        if self.specular {
            colors.extend(attr::SPECULAR..attr::SPECULAR + 3);
        }
        if self.fog {
            interpolated.push(attr::FOG);
        }
        for (u, &n) in self.tex.iter().enumerate() {
            interpolated.extend(attr::TEX + 4 * u..attr::TEX + 4 * u + n as usize);
        }
        if self.phong {
            interpolated.extend(attr::NORMAL..attr::NORMAL + 3);
            interpolated.extend(attr::EYE..attr::EYE + 3);
        }
    }
}

/// Where fragments go and what happens to them: fixed for one draw.
pub struct RasterTarget<'a> {
    /// The rows this target may write (all of them, or one thread's bands).
    pub fb: FramebufferView<'a>,
    pub ops: FragmentOps,
    /// The draw's texturing stage, `None` when no unit textures.
    pub texturing: Option<crate::texture::Texturing>,
    /// Fragments outside this rectangle are never produced.
    pub bounds: Rect,
    pub varyings: Varyings,
    /// `varyings` as attribute indices: interpolated, and constant per primitive.
    pub interpolated: Vec<usize>,
    pub constant: Vec<usize>,
    pub span: Box<Span>,
    /// Polygon stipple and smoothing of filled polygons (`triangle.rs`).
    pub polygon: triangle::PolygonFill,
    /// Rows a triangle scan has visited in this target: a measure of work for
    /// tests (tests/stress.rs bounds it by the visible rows).
    pub rows_visited: u64,
    /// The depth test of a draw whose fragments nothing can kill before it
    /// (no alpha or stencil test): triangles run it as soon as a span's depths
    /// are known and skip the attributes of spans that fail whole.
    pub early_depth: Option<crate::fragment::DepthTest>,
    /// `interpolated` in a fixed array (entries past its length are 0), so
    /// the small-triangle path gathers the vertices' attributes with no
    /// copy of the list and no bounds check per triangle.
    pub slots: [u8; attr::COUNT],
    /// `ops.only_writes_rgba(&fb)`, decided once: `ops` and `fb` do not
    /// change after construction.
    pub plain_rgba: bool,
}

impl<'a> RasterTarget<'a> {
    pub fn new(fb: FramebufferView<'a>, ops: FragmentOps, bounds: Rect, varyings: Varyings) -> Self {
        Self::with_span(fb, ops, bounds, varyings, Box::new(Span::new()))
    }

    /// [`RasterTarget::new`] with a span kept from an earlier draw (10 KB
    /// that need no clearing: every rasterizer writes what a span's stages
    /// read before they read it, except the texture planes, reset here).
    /// [`RasterTarget::into_span`] gives it back.
    pub fn with_span(fb: FramebufferView<'a>, ops: FragmentOps, bounds: Rect, varyings: Varyings, mut span: Box<Span>) -> Self {
        span.tex_planes.valid = false;
        let (mut interpolated, mut constant) = (Vec::new(), Vec::new());
        varyings.indices(&mut interpolated, &mut constant);
        let mut slots = [0u8; attr::COUNT];
        for (s, &k) in slots.iter_mut().zip(&interpolated) {
            *s = k as u8;
        }
        let plain_rgba = ops.only_writes_rgba(&fb);
        Self {
            fb,
            ops,
            texturing: None,
            bounds,
            varyings,
            interpolated,
            constant,
            span,
            polygon: triangle::PolygonFill::default(),
            rows_visited: 0,
            early_depth: ops.depth.filter(|_| ops.alpha.is_none() && ops.stencil.is_none()),
            slots,
            plain_rgba,
        }
    }

    /// The span, for the next draw's target.
    pub fn into_span(self) -> Box<Span> {
        self.span
    }

    /// Writes fragment `i` of the span: the constant attributes from `v`, the
    /// interpolated ones from `value(index)`.
    #[inline(always)]
    pub fn set_fragment(&mut self, i: usize, v: &WindowVertex, value: impl Fn(usize) -> f32) {
        let out = &mut self.span.attrs;
        for &k in &self.constant {
            out[k][i] = v.attrs[k];
        }
        for &k in &self.interpolated {
            out[k][i] = value(k);
        }
    }

    #[inline]
    pub fn flush_span(&mut self) {
        // Rows of other threads' bands are dropped by `process_textured`
        // (lines and points compute them; triangles skip them before any work).
        if self.span.len > 0 {
            self.ops.process_textured(&mut self.fb, &mut self.span, self.texturing.as_ref());
        }
        self.span.len = 0;
    }
}

/// Snaps a window coordinate to the sub-pixel grid, relative to pixel
/// centres: pixel i's centre is at `i << SUBPIXEL_BITS`. Computed in f32 and
/// rounded half to even, as llvmpipe does (docs/MESA-RASTER.md §1).
#[inline]
pub fn snap(v: f32) -> i64 {
    crate::framebuffer::round_half_even(((v - 0.5) * (1u32 << crate::state::SUBPIXEL_BITS) as f32) as f64) as i64
}

/// [`snap`] of the three vertices' x and y at once, as (x, y) pairs: the
/// same integers. The six values go through vector lanes: the product in
/// f32, then round half to even by adding 1.5·2^52 in f64 and reading the
/// integer out of the sum's bits (in [2^52, 2^53) an f64's bits grow by one
/// per integer), where six scalar conversions, with `as i64`'s saturation
/// checks, were ~60 instructions a triangle. Values beyond the range where
/// that holds (|v| ≥ 2^51, infinities, NaN) take the scalar path.
#[inline(always)]
pub fn snap3(v: [&WindowVertex; 3]) -> [(i64, i64); 3] {
    const MAGIC: f64 = 6755399441055744.0;
    const LIMIT: f64 = 2251799813685248.0;
    let scale = (1u32 << crate::state::SUBPIXEL_BITS) as f32;
    // Eight lanes (two unused) so the loops map onto whole vectors.
    let c = [v[0].x, v[0].y, v[1].x, v[1].y, v[2].x, v[2].y, 0.5, 0.5];
    let mut f = [0.0f64; 8];
    for (f, &c) in f.iter_mut().zip(&c) {
        *f = ((c - 0.5) * scale) as f64;
    }
    let mut in_range = true;
    for &f in &f {
        in_range &= f.abs() < LIMIT;
    }
    if !in_range {
        return [(snap(v[0].x), snap(v[0].y)), (snap(v[1].x), snap(v[1].y)), (snap(v[2].x), snap(v[2].y))];
    }
    let mut s = [0i64; 8];
    for (s, &f) in s.iter_mut().zip(&f) {
        *s = ((f + MAGIC).to_bits() as i64).wrapping_sub(MAGIC.to_bits() as i64);
    }
    [(s[0], s[1]), (s[2], s[3]), (s[4], s[5])]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `snap3` gives `snap`'s integers: ties (x.5/256 after the offset),
    /// negatives, values past 2^51 / 256, infinities and NaN.
    #[test]
    fn snap3_matches_snap() {
        let mut values = vec![0.5f32, 0.0, -0.0, 1.0, 0.5 + 1.5 / 256.0, 0.5 + 2.5 / 256.0, -3.75, 1e13, -1e13, 3e15, -3e15];
        values.extend([f32::MAX, f32::MIN, f32::INFINITY, f32::NEG_INFINITY, f32::NAN, 1234.5678, -0.001953125]);
        let mut bits = 0x1234_5678u32;
        for _ in 0..2000 {
            bits ^= bits << 13;
            bits ^= bits >> 17;
            bits ^= bits << 5;
            values.push(f32::from_bits(bits));
            values.push((bits % 8_000_000) as f32 / 256.0 - 15_000.0);
        }
        let vertex = |x: f32, y: f32| WindowVertex { x, y, z: 0.0, inv_w: 1.0, attrs: [0.0; attr::COUNT], edge_flag: true };
        for w in values.windows(6) {
            let v = [vertex(w[0], w[1]), vertex(w[2], w[3]), vertex(w[4], w[5])];
            let expected = v.map(|v| (snap(v.x), snap(v.y)));
            assert_eq!(snap3([&v[0], &v[1], &v[2]]), expected, "{w:?}");
        }
    }
}
