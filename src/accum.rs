//! The accumulation buffer: glAccum, glClearAccum, glClear(GL_ACCUM_BUFFER_BIT).
//!
//! In: the colour buffer (read as 8-bit values / 255), glAccum's operation
//! and value, the scissor box. Out: the accumulation buffer, and for
//! GL_RETURN the colour buffer (through the colour mask only: no other
//! per-fragment operation applies, as the spec says).
//!
//! Storage is what Mesa's OSMesa gives a context with accumulation bits
//! (measured: GL_ACCUM_RED_BITS = 16 for any accumBits > 0): four signed
//! 16-bit values a pixel, v/32767 in [−1, 1], with Mesa's arithmetic — each
//! product in f32 in units of 1/32767, truncated towards zero, sums in
//! integers, GL_RETURN multiplying by value/32767 and rounding half to even
//! like the colour buffer. The spec leaves the precision open; with the
//! same arithmetic the accumulated pictures equal Mesa's bit for bit
//! (`c-tests/accum/`: 0 pixels differ, where rounding each result to
//! nearest left 949 of 16384 pixels 1/255 apart). Results outside [−1, 1]
//! are undefined in GL: fixedgl saturates where Mesa's 16-bit sums wrap.

use crate::consts::*;
use crate::context::Context;
use crate::enums::AccumOp;
use crate::error::{GlError, GlResult};
use crate::framebuffer::quantize_channel;
use crate::state::Rect;

/// Bits per channel of the accumulation buffer.
pub const ACCUM_BITS: i64 = 16;

const SCALE: f32 = 32767.0;

/// The accumulation buffer of a context (empty without accumulation bits)
/// and its clear value.
#[derive(Clone, Debug, Default)]
pub struct Accum {
    /// glClearAccum, clamped to [−1, 1].
    pub clear_value: [f32; 4],
    width: usize,
    values: Vec<[i16; 4]>,
}

/// A float in accumulation units (×32767) as a stored value: truncated
/// towards zero like Mesa's conversion, saturated where Mesa's wraps.
#[inline]
fn to_units(x: f32) -> i32 {
    // Beyond ±2 the sum saturates anyway; NaN stays NaN through the clamp
    // and converts to 0.
    x.clamp(-2.0 * SCALE, 2.0 * SCALE) as i32
}

#[inline]
fn saturate(v: i32) -> i16 {
    v.clamp(i16::MIN as i32, i16::MAX as i32) as i16
}

/// glClearAccum's value stored: Mesa's FLOAT_TO_SHORT, (⌊65535·c⌋ − 1) / 2
/// with C's truncating division.
#[inline]
fn clear_units(c: f32) -> i16 {
    saturate(((65535.0 * c) as i32 - 1) / 2)
}

impl Accum {
    /// Sizes the buffer to the drawable (zeroed), keeping its contents when
    /// the size did not change.
    pub fn resize(&mut self, present: bool, width: usize, height: usize) {
        let len = if present { width * height } else { 0 };
        if self.width != width || self.values.len() != len {
            self.width = width;
            self.values = vec![[0; 4]; len];
        }
    }

    pub fn is_present(&self) -> bool {
        !self.values.is_empty()
    }

    fn rows(&mut self, rect: Rect) -> impl Iterator<Item = (usize, &mut [[i16; 4]])> {
        let width = self.width;
        let (x0, w) = (rect.x.max(0) as usize, rect.width.max(0) as usize);
        let y_range = rect.y.max(0) as usize..(rect.y.max(0) + rect.height.max(0)) as usize;
        self.values
            .chunks_exact_mut(width.max(1))
            .enumerate()
            .filter(move |(y, _)| y_range.contains(y))
            .map(move |(y, row)| (y, &mut row[x0.min(width)..(x0 + w).min(width)]))
    }

    /// glClear(GL_ACCUM_BUFFER_BIT) inside `rect`.
    pub fn clear(&mut self, rect: Rect) {
        let value = self.clear_value.map(clear_units);
        for (_, row) in self.rows(rect) {
            row.fill(value);
        }
    }
}

/// GL_ACCUM / GL_LOAD over one row: `pixels` are the colour bytes (`BPP` a
/// pixel), `channels` the byte of R, G, B, A in a pixel (`usize::MAX`: no
/// alpha, read as 255), `terms[b]` the stored term of the 8-bit value b.
#[inline]
fn accumulate<const BPP: usize, const LOAD: bool>(row: &mut [[i16; 4]], pixels: &[u8], channels: [usize; 4], terms: &[i32; 256]) {
    for (acc, px) in row.iter_mut().zip(pixels.as_chunks::<BPP>().0) {
        for c in 0..4 {
            let byte = if channels[c] < BPP { px[channels[c]] } else { 255 };
            let base = if LOAD { 0 } else { acc[c] as i32 };
            acc[c] = saturate(base + terms[byte as usize]);
        }
    }
}

/// GL_MULT over values: each × `value`, in accumulation units.
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
fn multiply(values: &mut [i16], value: f32) {
    if !value.is_finite() {
        // 0 × ∞ is NaN: to_units' own path.
        for v in values {
            *v = saturate(to_units(*v as f32 * value));
        }
        return;
    }
    // to_units in vector lanes: the clamped product is finite, so truncating
    // it and reading the integer from the bits of t + 1.5·2^23 (exact for
    // |t| < 2^22) is the same number as the saturating conversion.
    const MAGIC: f32 = 12_582_912.0;
    for v in values {
        let t = (*v as f32 * value).clamp(-2.0 * SCALE, 2.0 * SCALE).trunc();
        let units = (t + MAGIC).to_bits() as i32 - MAGIC.to_bits() as i32;
        *v = saturate(units);
    }
}

/// [`accumulate`] of an RGBA buffer, whose bytes are in the order of the
/// accumulation values.
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
fn accumulate_in_order(values: &mut [i16], bytes: &[u8], terms: &[i32; 256], load: bool) {
    if load {
        for (v, &b) in values.iter_mut().zip(bytes) {
            *v = saturate(terms[b as usize]);
        }
    } else {
        for (v, &b) in values.iter_mut().zip(bytes) {
            *v = saturate(*v as i32 + terms[b as usize]);
        }
    }
}

/// [`give_back`] of an RGBA buffer with every channel written.
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
fn give_back_in_order(values: &[i16], bytes: &mut [u8], scale: f32) {
    for (&v, b) in values.iter().zip(bytes) {
        *b = quantize_channel(v as f32 * scale);
    }
}

/// GL_RETURN over one row: each channel's value × `scale`, quantized, into
/// its byte `write[c]` of the pixel (`usize::MAX`: not written).
#[inline]
fn give_back<const BPP: usize>(row: &[[i16; 4]], pixels: &mut [u8], write: [usize; 4], scale: f32) {
    for (acc, px) in row.iter().zip(pixels.as_chunks_mut::<BPP>().0) {
        for c in 0..4 {
            if write[c] < BPP {
                px[write[c]] = quantize_channel(acc[c] as f32 * scale);
            }
        }
    }
}

impl Context {
    /// glClearAccum.
    pub fn clear_accum(&mut self, rgba: [f32; 4]) -> GlResult {
        self.state_change()?;
        self.accum.clear_value = rgba.map(|c| if c.is_nan() { 0.0 } else { c.clamp(-1.0, 1.0) });
        Ok(())
    }

    /// glAccum: INVALID_ENUM for an unknown operation, then INVALID_OPERATION
    /// without an accumulation buffer (Mesa's order). Works inside the
    /// scissor box; does nothing outside GL_RENDER (as Mesa).
    pub fn accum(&mut self, op: u32, value: f32) -> GlResult {
        self.framebuffer_access()?;
        let op = AccumOp::try_from(op)?;
        if !self.accum.is_present() {
            return Err(GlError::InvalidOperation);
        }
        let rect = self.fragment_bounds();
        if rect.width == 0 || rect.height == 0 || !self.render_mode_draws() {
            return Ok(());
        }
        let value = if value.is_nan() { 0.0 } else { value };
        let Some(fb) = self.framebuffer.get() else { return Ok(()) };
        let x0 = rect.x as usize;
        let layout = fb.layout;
        let (rgb, alpha) = layout.format.offsets();
        match op {
            AccumOp::Accum | AccumOp::Load => {
                // A term depends on the 8-bit value alone: the same f32
                // arithmetic, once for each of the 256 values.
                let scale = value * SCALE;
                let terms: [i32; 256] = std::array::from_fn(|b| to_units(b as f32 / 255.0 * scale));
                let bytes = fb.color_bytes();
                let channels = [rgb[0], rgb[1], rgb[2], alpha.unwrap_or(usize::MAX)];
                for (y, row) in self.accum.rows(rect) {
                    let start = layout.offset(x0, y);
                    let pixels = &bytes[start..start + row.len() * layout.format.bytes_per_pixel()];
                    if channels == [0, 1, 2, 3] {
                        // R, G, B, A in memory order: value for value.
                        accumulate_in_order(row.as_flattened_mut(), pixels, &terms, op == AccumOp::Load);
                        continue;
                    }
                    match (layout.format.bytes_per_pixel(), op == AccumOp::Load) {
                        (4, false) => accumulate::<4, false>(row, pixels, channels, &terms),
                        (4, true) => accumulate::<4, true>(row, pixels, channels, &terms),
                        (_, false) => accumulate::<3, false>(row, pixels, channels, &terms),
                        (_, true) => accumulate::<3, true>(row, pixels, channels, &terms),
                    }
                }
            }
            AccumOp::Add => {
                let increment = to_units(value * SCALE);
                for (_, row) in self.accum.rows(rect) {
                    for c in row.iter_mut().flatten() {
                        *c = saturate(*c as i32 + increment);
                    }
                }
            }
            AccumOp::Mult => {
                for (_, row) in self.accum.rows(rect) {
                    multiply(row.as_flattened_mut(), value);
                }
            }
            AccumOp::Return => {
                let mask = self.fragment.color_mask;
                let scale = value / SCALE;
                let bpp = layout.format.bytes_per_pixel();
                // The masked-off channels (and alpha of RGB buffers) keep their bytes.
                let mut write = [usize::MAX; 4];
                for c in 0..3 {
                    if mask[c] {
                        write[c] = rgb[c];
                    }
                }
                if let (true, Some(a)) = (mask[3], alpha) {
                    write[3] = a;
                }
                let bytes = fb.color_bytes_mut();
                for (y, row) in self.accum.rows(rect) {
                    let start = layout.offset(x0, y);
                    let pixels = &mut bytes[start..start + row.len() * bpp];
                    if write == [0, 1, 2, 3] {
                        give_back_in_order(row.as_flattened(), pixels, scale);
                    } else if bpp == 4 {
                        give_back::<4>(row, pixels, write, scale);
                    } else {
                        give_back::<3>(row, pixels, write, scale);
                    }
                }
            }
        }
        Ok(())
    }

    /// The pnames of the accumulation buffer.
    pub fn query_accum(&self, pname: u32) -> Option<crate::query::Value> {
        use crate::query::Value;
        let bits = if self.visual.accum_bits > 0 { ACCUM_BITS } else { 0 };
        Some(match pname {
            GL_ACCUM_RED_BITS | GL_ACCUM_GREEN_BITS | GL_ACCUM_BLUE_BITS | GL_ACCUM_ALPHA_BITS => Value::int(bits),
            GL_ACCUM_CLEAR_VALUE => Value::Normalized(self.accum.clear_value.map(|c| c as f64).to_vec()),
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lane_paths_are_the_scalar_arithmetic() {
        let all: Vec<i16> = (i16::MIN..=i16::MAX).collect();
        for value in [0.6f32, -0.37, 1.0, 0.0, 1.9, -2.5, 1e-7, 3.0e9, f32::INFINITY, f32::NEG_INFINITY, f32::NAN] {
            let mut lanes = all.clone();
            multiply(&mut lanes, value);
            for (&v, &m) in all.iter().zip(&lanes) {
                assert_eq!(m, saturate(to_units(v as f32 * value)), "{v} × {value}");
            }
        }
        let bytes: Vec<u8> = (0..=255u8).cycle().take(1024).collect();
        for scale in [0.4f32 * SCALE, -1.3 * SCALE, 2.5 * SCALE] {
            let terms: [i32; 256] = std::array::from_fn(|b| to_units(b as f32 / 255.0 * scale));
            for load in [false, true] {
                let start: Vec<i16> = (0..1024).map(|i| (i * 61 % 65536 - 32768) as i16).collect();
                let mut in_order = start.clone();
                accumulate_in_order(&mut in_order, &bytes, &terms, load);
                let mut pixels: Vec<[i16; 4]> = start.chunks_exact(4).map(|c| [c[0], c[1], c[2], c[3]]).collect();
                if load {
                    accumulate::<4, true>(&mut pixels, &bytes, [0, 1, 2, 3], &terms);
                } else {
                    accumulate::<4, false>(&mut pixels, &bytes, [0, 1, 2, 3], &terms);
                }
                assert_eq!(pixels.as_flattened(), &in_order[..]);
            }
        }
        let mut a = vec![0u8; 1024];
        let mut b = vec![0u8; 1024];
        let values: Vec<[i16; 4]> = (0..256).map(|i| [i * 128, -i * 3, i * 127 + 1, 32767 - i]).collect();
        give_back_in_order(values.as_flattened(), &mut a, 1.0 / SCALE);
        give_back::<4>(&values, &mut b, [0, 1, 2, 3], 1.0 / SCALE);
        assert_eq!(a, b);
    }

    #[test]
    fn units_truncate_and_saturate() {
        assert_eq!(to_units(0.9 * SCALE), 29490); // 29490.3
        assert_eq!(to_units(-0.9 * SCALE), -29490);
        assert_eq!(saturate(to_units(3.0 * SCALE) + 40000), 32767);
        assert_eq!(to_units(f32::NAN), 0);
        // Mesa's FLOAT_TO_SHORT.
        assert_eq!(clear_units(1.0), 32767);
        assert_eq!(clear_units(0.5), 16383);
        assert_eq!(clear_units(0.0), 0);
        assert_eq!(clear_units(-0.5), -16384);
        assert_eq!(clear_units(-1.0), -32768);
    }

    #[test]
    fn clear_respects_the_rectangle() {
        let mut a = Accum { clear_value: [0.5, -0.5, 1.0, 0.0], ..Default::default() };
        a.resize(true, 4, 3);
        a.clear(Rect { x: 1, y: 1, width: 2, height: 5 });
        assert_eq!(a.values[0], [0; 4]);
        assert_eq!(a.values[4 + 1], [16383, -16384, 32767, 0]);
        assert_eq!(a.values[4 + 3], [0; 4]);
        assert_eq!(a.values[8 + 2], [16383, -16384, 32767, 0]);
    }
}
