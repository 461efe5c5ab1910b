//! Conversion between client memory and pixel groups (GL 2.1 §3.6.4, §4.3.2).
//!
//! In: one row of client memory described by a [`PixelFormat`] and an
//! [`ImageLayout`], and the swap-bytes / LSB-first modes. Out (unpack): RGBA
//! groups as floats (missing R, G, B are 0, missing A is 1, L goes to R, G
//! and B), depth values in [0, 1] or integer indices. Pack is the reverse,
//! from RGBA groups in [0, 1] (luminance L = R + G + B, clamped), depth or
//! indices to client bytes.
//!
//! Component conversions follow the spec's tables: unsigned c / (2^b − 1),
//! signed (2c + 1) / (2^b − 1) on unpack; on pack unsigned round(f (2^b − 1))
//! and signed round(((2^b − 1) f − 1) / 2) (measured: Mesa 22.3 agrees, e.g.
//! byte 64 draws as 129/255 and 128/255 reads back as byte 64). Each row's
//! type is matched once, outside the per-pixel loop.

use super::format::{Channel, ImageLayout, Packed, PixelFormat, Type};

/// Reads the `size`-byte element at `at`, honouring SWAP_BYTES.
#[inline(always)]
fn element(bytes: &[u8], at: usize, size: usize, swap: bool) -> u32 {
    let e = &bytes[at..at + size];
    match (size, swap) {
        (1, _) => e[0] as u32,
        (2, false) => u16::from_ne_bytes([e[0], e[1]]) as u32,
        (2, true) => u16::from_ne_bytes([e[1], e[0]]) as u32,
        (_, false) => u32::from_ne_bytes([e[0], e[1], e[2], e[3]]),
        (_, true) => u32::from_ne_bytes([e[3], e[2], e[1], e[0]]),
    }
}

#[inline(always)]
fn put_element(bytes: &mut [u8], at: usize, size: usize, swap: bool, v: u32) {
    let e = &mut bytes[at..at + size];
    match size {
        1 => e[0] = v as u8,
        2 => {
            let mut b = (v as u16).to_ne_bytes();
            if swap {
                b.reverse();
            }
            e.copy_from_slice(&b);
        }
        _ => {
            let mut b = v.to_ne_bytes();
            if swap {
                b.reverse();
            }
            e.copy_from_slice(&b);
        }
    }
}

/// An element's raw bits as a normalized component (or a float's value).
#[inline(always)]
fn normalized(ty: Type, raw: u32) -> f64 {
    match ty {
        Type::UnsignedByte => raw as f64 / 255.0,
        Type::Byte => (2.0 * (raw as u8 as i8) as f64 + 1.0) / 255.0,
        Type::UnsignedShort => raw as f64 / 65535.0,
        Type::Short => (2.0 * (raw as u16 as i16) as f64 + 1.0) / 65535.0,
        Type::UnsignedInt => raw as f64 / u32::MAX as f64,
        Type::Int => (2.0 * (raw as i32) as f64 + 1.0) / u32::MAX as f64,
        Type::Float => f32::from_bits(raw) as f64,
        Type::Bitmap | Type::Packed(_) => 0.0,
    }
}

fn place(out: &mut [f64; 4], ch: Channel, v: f64) {
    match ch {
        Channel::R => out[0] = v,
        Channel::G => out[1] = v,
        Channel::B => out[2] = v,
        Channel::A => out[3] = v,
        Channel::L => {
            out[0] = v;
            out[1] = v;
            out[2] = v;
        }
    }
}

/// Unpacks row `row` of a colour image into RGBA groups.
pub fn unpack_color_row(bytes: &[u8], layout: &ImageLayout, f: PixelFormat, swap: bool, row: usize, out: &mut Vec<[f64; 4]>) {
    out.clear();
    let start = layout.row_start(row);
    let channels = f.format.channels();
    match f.ty {
        Type::Packed(p) => {
            let size = p.bytes();
            for col in 0..layout.width {
                let raw = element(bytes, start + col * size, size, swap);
                let mut px = [0.0, 0.0, 0.0, 1.0];
                for (k, &ch) in channels.iter().enumerate() {
                    place(&mut px, ch, packed_component(&p, raw, k));
                }
                out.push(px);
            }
        }
        ty => {
            let size = ty.element_bytes();
            let n = channels.len();
            for col in 0..layout.width {
                let at = start + col * n * size;
                let mut px = [0.0, 0.0, 0.0, 1.0];
                for (k, &ch) in channels.iter().enumerate() {
                    place(&mut px, ch, normalized(ty, element(bytes, at + k * size, size, swap)));
                }
                out.push(px);
            }
        }
    }
}

#[inline(always)]
fn packed_component(p: &Packed, raw: u32, k: usize) -> f64 {
    let max = (1u32 << p.sizes[k]) - 1;
    ((raw >> p.shift(k)) & max) as f64 / max as f64
}

/// Unpacks a row of depth values (normalized as colour components).
pub fn unpack_depth_row(bytes: &[u8], layout: &ImageLayout, ty: Type, swap: bool, row: usize, out: &mut Vec<f64>) {
    out.clear();
    let start = layout.row_start(row);
    let size = ty.element_bytes();
    out.extend((0..layout.width).map(|col| normalized(ty, element(bytes, start + col * size, size, swap))));
}

/// Unpacks a row of colour or stencil indices. Floats are truncated toward
/// zero (the spec leaves the fraction's fate to the implementation).
pub fn unpack_index_row(bytes: &[u8], layout: &ImageLayout, ty: Type, swap: bool, lsb_first: bool, row: usize, out: &mut Vec<i64>) {
    out.clear();
    if ty == Type::Bitmap {
        out.extend((0..layout.width).map(|col| {
            let (byte, bit) = layout.bit(col, row, lsb_first);
            ((bytes[byte] >> bit) & 1) as i64
        }));
        return;
    }
    let start = layout.row_start(row);
    let size = ty.element_bytes();
    let read = |col: usize| element(bytes, start + col * size, size, swap);
    match ty {
        Type::Byte => out.extend((0..layout.width).map(|c| read(c) as u8 as i8 as i64)),
        Type::Short => out.extend((0..layout.width).map(|c| read(c) as u16 as i16 as i64)),
        Type::Int => out.extend((0..layout.width).map(|c| read(c) as i32 as i64)),
        Type::Float => out.extend((0..layout.width).map(|c| {
            let v = f32::from_bits(read(c));
            if v.is_nan() {
                0
            } else {
                v.trunc().clamp(i64::MIN as f32, i64::MAX as f32) as i64
            }
        })),
        _ => out.extend((0..layout.width).map(|c| read(c) as i64)),
    }
}

/// A component in [0, 1] as the integer of an unsigned `bits`-bit field.
#[inline(always)]
fn to_unsigned(c: f64, bits: u32) -> u32 {
    let max = if bits >= 32 { u32::MAX as f64 } else { ((1u64 << bits) - 1) as f64 };
    (c * max).round_ties_even() as u32
}

/// A component in [−1, 1] as a signed `bits`-bit integer: ((2^b − 1) f − 1) / 2.
#[inline(always)]
fn to_signed(c: f64, bits: u32) -> u32 {
    let max = ((1u64 << bits) - 1) as f64;
    let half = (1i64 << (bits - 1)) as f64;
    // Exact ties ((2^b − 1) c odd) round up; a relative nudge keeps the float
    // noise of sums like L = R + G + B from turning them down.
    let v = (max * c - 1.0) / 2.0;
    let v = (v + 0.5 + v.abs() * 1e-12 + 1e-9).floor().clamp(-half, half - 1.0);
    v as i64 as u32
}

#[inline(always)]
fn component_bits(ty: Type, c: f64) -> u32 {
    match ty {
        Type::UnsignedByte => to_unsigned(c, 8),
        Type::Byte => to_signed(c, 8),
        Type::UnsignedShort => to_unsigned(c, 16),
        Type::Short => to_signed(c, 16),
        Type::UnsignedInt => to_unsigned(c, 32),
        Type::Int => to_signed(c, 32),
        Type::Float => (c as f32).to_bits(),
        Type::Bitmap | Type::Packed(_) => 0,
    }
}

/// The value of client component `ch` of an RGBA group (L = R + G + B, clamped).
#[inline(always)]
fn pick(px: &[f64; 4], ch: Channel) -> f64 {
    match ch {
        Channel::R => px[0],
        Channel::G => px[1],
        Channel::B => px[2],
        Channel::A => px[3],
        Channel::L => (px[0] + px[1] + px[2]).clamp(0.0, 1.0),
    }
}

/// Packs RGBA groups (in [0, 1]) into row `row` of the client image; pixels
/// whose `inside` flag is false keep their bytes.
pub fn pack_color_row(bytes: &mut [u8], layout: &ImageLayout, f: PixelFormat, swap: bool, row: usize, pixels: &[[f64; 4]], inside: &[bool]) {
    let start = layout.row_start(row);
    let channels = f.format.channels();
    match f.ty {
        Type::Packed(p) => {
            let size = p.bytes();
            for (col, px) in pixels.iter().enumerate() {
                if !inside[col] {
                    continue;
                }
                let mut raw = 0u32;
                for (k, &ch) in channels.iter().enumerate() {
                    raw |= to_unsigned(pick(px, ch), p.sizes[k]) << p.shift(k);
                }
                put_element(bytes, start + col * size, size, swap, raw);
            }
        }
        ty => {
            let size = ty.element_bytes();
            let n = channels.len();
            for (col, px) in pixels.iter().enumerate() {
                if !inside[col] {
                    continue;
                }
                for (k, &ch) in channels.iter().enumerate() {
                    put_element(bytes, start + (col * n + k) * size, size, swap, component_bits(ty, pick(px, ch)));
                }
            }
        }
    }
}

/// Packs depth values in [0, 1] (in f64, so 24-bit depth survives to 32-bit types).
pub fn pack_depth_row(bytes: &mut [u8], layout: &ImageLayout, ty: Type, swap: bool, row: usize, values: &[f64], inside: &[bool]) {
    let start = layout.row_start(row);
    let size = ty.element_bytes();
    for (col, &d) in values.iter().enumerate() {
        if inside[col] {
            let raw = match ty {
                Type::UnsignedInt => (d * u32::MAX as f64).round() as u32,
                Type::UnsignedShort => (d * 65535.0).round() as u32,
                _ => component_bits(ty, d),
            };
            put_element(bytes, start + col * size, size, swap, raw);
        }
    }
}

/// Packs indices: integer types keep the bits that fit (signed ones their
/// non-negative range), floats the value, bitmaps bit 0.
#[expect(clippy::too_many_arguments, reason = "GL's own parameter list plus the image it works on")]
pub fn pack_index_row(bytes: &mut [u8], layout: &ImageLayout, ty: Type, swap: bool, lsb_first: bool, row: usize, values: &[i64], inside: &[bool]) {
    if ty == Type::Bitmap {
        for (col, &v) in values.iter().enumerate() {
            if inside[col] {
                let (byte, bit) = layout.bit(col, row, lsb_first);
                bytes[byte] = (bytes[byte] & !(1 << bit)) | (((v & 1) as u8) << bit);
            }
        }
        return;
    }
    let start = layout.row_start(row);
    let size = ty.element_bytes();
    for (col, &v) in values.iter().enumerate() {
        if !inside[col] {
            continue;
        }
        let raw = match ty {
            Type::UnsignedByte => (v & 0xff) as u32,
            Type::Byte => (v & 0x7f) as u32,
            Type::UnsignedShort => (v & 0xffff) as u32,
            Type::Short => (v & 0x7fff) as u32,
            Type::UnsignedInt => (v & 0xffff_ffff) as u32,
            Type::Int => (v & 0x7fff_ffff) as u32,
            Type::Float => (v as f32).to_bits(),
            _ => 0,
        };
        put_element(bytes, start + col * size, size, swap, raw);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::consts::*;
    use crate::state::PixelStoreModes;

    #[test]
    fn conversions_match_the_spec_tables() {
        assert_eq!(normalized(Type::Byte, 64), 129.0 / 255.0);
        assert_eq!(normalized(Type::UnsignedShort, 65535), 1.0);
        assert_eq!(to_signed(128.0 / 255.0, 8), 64);
        assert_eq!(to_signed(1.0, 8), 127);
        assert_eq!(to_signed(0.0, 8), 0);
        assert_eq!(to_signed(128.0 / 255.0, 32), 1077952576);
        assert_eq!(to_unsigned(128.0 / 255.0, 32), 2155905152);
    }

    #[test]
    fn packed_round_trip() {
        let f = PixelFormat::decode(GL_RGB, GL_UNSIGNED_BYTE_3_3_2).unwrap();
        let layout = ImageLayout::new(&PixelStoreModes::default(), f, 1, 1);
        let mut bytes = [0u8; 4];
        pack_color_row(&mut bytes, &layout, f, false, 0, &[[128.0 / 255.0, 153.0 / 255.0, 179.0 / 255.0, 1.0]], &[true]);
        assert_eq!(bytes[0], 0x92); // measured on Mesa
        let mut out = Vec::new();
        unpack_color_row(&bytes, &layout, f, false, 0, &mut out);
        assert_eq!(out[0], [4.0 / 7.0, 4.0 / 7.0, 2.0 / 3.0, 1.0f64]);
    }
}
