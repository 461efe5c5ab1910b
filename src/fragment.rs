//! Per-fragment operations, in GL order.
//!
//! In: spans of fragments from the rasterizers (window x, y, depth already
//! quantized to the depth buffer's bits, and the interpolated attributes of
//! `vertex::attr`: primary RGBA in [0, 1] at `attr::COLOR`, and whichever of
//! secondary colour, fog coordinate, texture coordinate, normal and eye
//! position the draw's [`crate::raster::Varyings`] asked for). Out: writes
//! to the framebuffer for the fragments that survive the tests.
//!
//! Scissoring is done by the rasterizers (they never emit a fragment outside
//! the scissor box). What a draw needs is decided once in [`FragmentOps::new`];
//! each stage then runs over a whole span or not at all, so a disabled test
//! costs one branch per span, not one per pixel.

use crate::enums::CompareFunc;
use crate::framebuffer::{quantize_channel, Framebuffer};
use crate::vertex::attr;

/// Most fragments in one span.
pub const SPAN_MAX: usize = 64;

/// A run of fragments on one row, `x .. x + len`.
pub struct Span {
    pub x: usize,
    pub y: usize,
    pub len: usize,
    /// Fragments still alive.
    pub alive: [bool; SPAN_MAX],
    /// Interpolated attributes per fragment, laid out as `vertex::attr`.
    pub attrs: [[f32; attr::COUNT]; SPAN_MAX],
    pub depth: [u32; SPAN_MAX],
}

impl Span {
    pub fn new() -> Self {
        Self { x: 0, y: 0, len: 0, alive: [true; SPAN_MAX], attrs: [[0.0; attr::COUNT]; SPAN_MAX], depth: [0; SPAN_MAX] }
    }

    /// The primary colour of fragment `i`.
    #[inline]
    pub fn color(&self, i: usize) -> [f32; 4] {
        let a = &self.attrs[i];
        [a[attr::COLOR], a[attr::COLOR + 1], a[attr::COLOR + 2], a[attr::COLOR + 3]]
    }

    #[inline]
    pub fn set_color(&mut self, i: usize, c: [f32; 4]) {
        self.attrs[i][attr::COLOR..attr::COLOR + 4].copy_from_slice(&c);
    }

    /// Starts a span of `len` fragments at (x, y), all alive.
    #[inline]
    pub fn reset(&mut self, x: usize, y: usize, len: usize) {
        debug_assert!(len <= SPAN_MAX);
        self.x = x;
        self.y = y;
        self.len = len;
        self.alive[..len].fill(true);
    }
}

impl Default for Span {
    fn default() -> Self {
        Self::new()
    }
}

/// The depth test of a draw.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct DepthTest {
    pub func: CompareFunc,
    pub write: bool,
}

/// The per-fragment work a draw needs, decided once per draw.
#[derive(Copy, Clone, Debug)]
pub struct FragmentOps {
    /// Per-fragment lighting (GL_WIN_phong_shading): the first stage.
    pub phong: Option<crate::lighting::PhongFragments>,
    /// Colour sum: the secondary colour added to the primary (after
    /// texturing, before fog).
    pub color_sum: bool,
    /// `None` when the depth test is off or there is no depth buffer.
    pub depth: Option<DepthTest>,
    /// Colour write mask R, G, B, A.
    pub color_mask: [bool; 4],
}

impl FragmentOps {
    /// Runs every enabled operation on `span` and writes the survivors.
    pub fn process(&self, fb: &mut Framebuffer, span: &mut Span) {
        if let Some(phong) = &self.phong {
            phong.shade_span(span);
        }
        if self.color_sum {
            color_sum(span);
        }
        if let Some(depth) = self.depth {
            depth_test(fb, span, depth);
        }
        write_color(fb, span, self.color_mask);
    }
}

/// The colour sum: primary RGB += secondary RGB, clamped to [0, 1].
fn color_sum(span: &mut Span) {
    for i in 0..span.len {
        let a = &mut span.attrs[i];
        for ch in 0..3 {
            a[attr::COLOR + ch] = (a[attr::COLOR + ch] + a[attr::SPECULAR + ch]).min(1.0);
        }
    }
}

fn depth_test(fb: &mut Framebuffer, span: &mut Span, test: DepthTest) {
    let row = span.y * fb.width + span.x;
    let stored = &mut fb.depth[row..row + span.len];
    for i in 0..span.len {
        if span.alive[i] {
            let pass = test.func.test(span.depth[i], stored[i]);
            span.alive[i] = pass;
            if pass && test.write {
                stored[i] = span.depth[i];
            }
        }
    }
}

fn write_color(fb: &mut Framebuffer, span: &Span, mask: [bool; 4]) {
    let layout = fb.layout;
    let (rgb, alpha) = layout.format.offsets();
    let bpp = layout.format.bytes_per_pixel();
    let start = layout.offset(span.x, span.y);
    let bytes = fb.color_bytes_mut();
    let row = &mut bytes[start..start + span.len * bpp];
    let all = mask == [true; 4];
    for (i, px) in row.chunks_exact_mut(bpp).enumerate() {
        if !span.alive[i] {
            continue;
        }
        let c = span.color(i);
        if all {
            px[rgb[0]] = quantize_channel(c[0]);
            px[rgb[1]] = quantize_channel(c[1]);
            px[rgb[2]] = quantize_channel(c[2]);
            if let Some(a) = alpha {
                px[a] = quantize_channel(c[3]);
            }
        } else {
            for ch in 0..3 {
                if mask[ch] {
                    px[rgb[ch]] = quantize_channel(c[ch]);
                }
            }
            if let (Some(a), true) = (alpha, mask[3]) {
                px[a] = quantize_channel(c[3]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::ColorFormat;

    #[test]
    fn depth_test_kills_and_writes() {
        let mut fb = Framebuffer::owned(ColorFormat::Rgba, 4, 1, 16, 0);
        fb.depth[1] = 100;
        let ops = FragmentOps { phong: None, color_sum: false, depth: Some(DepthTest { func: CompareFunc::Less, write: true }), color_mask: [true; 4] };
        let mut span = Span::new();
        span.reset(0, 0, 2);
        span.depth[0] = 200;
        span.depth[1] = 200;
        span.set_color(0, [1.0, 0.0, 0.0, 1.0]);
        span.set_color(1, [1.0, 0.0, 0.0, 1.0]);
        ops.process(&mut fb, &mut span);
        assert_eq!(fb.read_rgba(0, 0), [255, 0, 0, 255]);
        assert_eq!(fb.read_rgba(1, 0), [0, 0, 0, 0]);
        assert_eq!(fb.depth[0], 200);
        assert_eq!(fb.depth[1], 100);
    }

    #[test]
    fn color_mask_keeps_masked_channels() {
        let mut fb = Framebuffer::owned(ColorFormat::Rgb, 2, 1, 0, 0);
        let ops = FragmentOps { phong: None, color_sum: false, depth: None, color_mask: [false, true, false, true] };
        let mut span = Span::new();
        span.reset(1, 0, 1);
        span.set_color(0, [1.0, 0.5, 1.0, 1.0]);
        ops.process(&mut fb, &mut span);
        assert_eq!(fb.read_rgba(1, 0), [0, 128, 0, 255]);
    }
}

mod commands {
    use glam::Vec4;

    use crate::consts::*;
    use crate::context::Context;
    use crate::enums::CompareFunc;
    use crate::error::{GlError, GlResult};
    use crate::framebuffer::{quantize_channel, quantize_depth};
    use crate::state::Rect;

    impl Context {
        pub fn depth_func(&mut self, func: CompareFunc) -> GlResult {
            self.state_change()?;
            self.fragment.depth_func = func;
            Ok(())
        }

        pub fn depth_mask(&mut self, write: bool) -> GlResult {
            self.state_change()?;
            self.fragment.depth_mask = write;
            Ok(())
        }

        pub fn color_mask(&mut self, mask: [bool; 4]) -> GlResult {
            self.state_change()?;
            self.fragment.color_mask = mask;
            Ok(())
        }

        pub fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32) -> GlResult {
            self.state_change()?;
            if width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            self.fragment.scissor = Rect { x, y, width, height };
            Ok(())
        }

        /// glClearColor (clamped to [0, 1], as GL 1.x says).
        pub fn clear_color(&mut self, color: Vec4) -> GlResult {
            self.state_change()?;
            self.fragment.clear_color = color.max(Vec4::ZERO).min(Vec4::ONE);
            Ok(())
        }

        pub fn clear_depth(&mut self, depth: f64) -> GlResult {
            self.state_change()?;
            self.fragment.clear_depth = if depth.is_nan() { 0.0 } else { depth.clamp(0.0, 1.0) };
            Ok(())
        }

        pub fn clear_stencil(&mut self, value: i32) -> GlResult {
            self.state_change()?;
            self.fragment.clear_stencil = value;
            Ok(())
        }

        /// glClear: the buffers in `mask`, inside the scissor box when it is on.
        pub fn clear(&mut self, mask: u32) -> GlResult {
            self.state_change()?;
            let known = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
            if mask & !known != 0 {
                return Err(GlError::InvalidValue);
            }
            let rect = self.fragment_bounds();
            if rect.width == 0 || rect.height == 0 {
                return Ok(());
            }
            let state = self.fragment;
            let stencil_mask = 0xff;
            let Some(fb) = self.framebuffer.as_mut() else { return Ok(()) };
            if mask & GL_COLOR_BUFFER_BIT != 0 {
                let c = state.clear_color.to_array().map(quantize_channel);
                fb.clear_color(rect, c, state.color_mask);
            }
            if mask & GL_DEPTH_BUFFER_BIT != 0 && state.depth_mask {
                let value = quantize_depth(state.clear_depth as f32, fb.depth_bits);
                fb.clear_depth(rect, value);
            }
            if mask & GL_STENCIL_BUFFER_BIT != 0 {
                fb.clear_stencil(rect, state.clear_stencil as u8, stencil_mask);
            }
            Ok(())
        }
    }
}
