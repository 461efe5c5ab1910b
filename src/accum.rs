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
    if x.is_nan() {
        0
    } else {
        // Beyond ±2 the sum saturates anyway.
        x.clamp(-2.0 * SCALE, 2.0 * SCALE) as i32
    }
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
        match op {
            AccumOp::Accum | AccumOp::Load => {
                let load = op == AccumOp::Load;
                let scale = value * SCALE;
                for (y, row) in self.accum.rows(rect) {
                    for (i, acc) in row.iter_mut().enumerate() {
                        let colour = fb.read_rgba(x0 + i, y);
                        for c in 0..4 {
                            let term = to_units(colour[c] as f32 / 255.0 * scale);
                            let base = if load { 0 } else { acc[c] as i32 };
                            acc[c] = saturate(base + term);
                        }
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
                    for c in row.iter_mut().flatten() {
                        *c = saturate(to_units(*c as f32 * value));
                    }
                }
            }
            AccumOp::Return => {
                let mask = self.fragment.color_mask;
                let scale = value / SCALE;
                let layout = fb.layout;
                let (rgb, alpha) = layout.format.offsets();
                let offsets = [Some(rgb[0]), Some(rgb[1]), Some(rgb[2]), alpha];
                let bytes = fb.color_bytes_mut();
                for (y, row) in self.accum.rows(rect) {
                    for (i, acc) in row.iter().enumerate() {
                        let base = layout.offset(x0 + i, y);
                        for c in 0..4 {
                            if let (true, Some(offset)) = (mask[c], offsets[c]) {
                                bytes[base + offset] = quantize_channel(acc[c] as f32 * scale);
                            }
                        }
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
