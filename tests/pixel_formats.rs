//! glDrawPixels then glReadPixels of every format/type pair, driven through
//! the core's `Context` API, checked against values computed here, from the
//! GL 2.1 rules, independently of `src/pixels/`:
//! - unpack (§3.6.4, table 2.9): unsigned c / (2^b − 1), signed
//!   (2c + 1) / (2^b − 1), floats as they are, packed fields c / (2^b − 1);
//!   R, G, B missing → 0, A missing → 1, L → R = G = B; clamp to [0, 1]; the
//!   framebuffer stores round(255 c) (half to even, as llvmpipe).
//! - pack (§4.3.2, table 4.9): luminance L = R + G + B clamped to [0, 1]
//!   (Mesa 22.3 agrees: a pixel (51, 76, 102) reads as L = 229), unsigned
//!   round(c (2^b − 1)), signed round(((2^b − 1) c − 1) / 2).
//! - depth: the same conversions; stencil and colour indices are integers.

use fixedgl::consts::*;
use fixedgl::context::{Context, Visual};
use fixedgl::enums::{Capability, CompareFunc};
use fixedgl::error::GlError;
use fixedgl::framebuffer::{ColorFormat, ColorLayout};
use fixedgl::state::PixelStoreModes;
use glam::Vec3;

const W: usize = 5;
const H: usize = 3;

fn context(stencil_bits: u32) -> Context {
    let mut c = Context::new(Visual { format: ColorFormat::Rgba, depth_bits: 24, stencil_bits, accum_bits: 0 });
    let layout = ColorLayout { format: ColorFormat::Rgba, width: 16, height: 16, row_length: 16, y_up: true };
    assert!(c.attach_drawable(Box::new(vec![0u8; 16 * 16 * 4]), layout));
    c.pixel_store(GL_UNPACK_ALIGNMENT, 1.0).unwrap();
    c.pixel_store(GL_PACK_ALIGNMENT, 1.0).unwrap();
    c
}

fn tight() -> PixelStoreModes {
    PixelStoreModes { alignment: 1, ..PixelStoreModes::default() }
}

/// A small deterministic generator.
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> u32 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 32) as u32
    }
}

const PLAIN: [u32; 7] = [GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT];
const COLOR_FORMATS: [u32; 10] =
    [GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA];

/// (type, bits per component in component order, first component in the low bits).
const PACKED: [(u32, &[u32], bool); 12] = [
    (GL_UNSIGNED_BYTE_3_3_2, &[3, 3, 2], false),
    (GL_UNSIGNED_BYTE_2_3_3_REV, &[3, 3, 2], true),
    (GL_UNSIGNED_SHORT_5_6_5, &[5, 6, 5], false),
    (GL_UNSIGNED_SHORT_5_6_5_REV, &[5, 6, 5], true),
    (GL_UNSIGNED_SHORT_4_4_4_4, &[4, 4, 4, 4], false),
    (GL_UNSIGNED_SHORT_4_4_4_4_REV, &[4, 4, 4, 4], true),
    (GL_UNSIGNED_SHORT_5_5_5_1, &[5, 5, 5, 1], false),
    (GL_UNSIGNED_SHORT_1_5_5_5_REV, &[5, 5, 5, 1], true),
    (GL_UNSIGNED_INT_8_8_8_8, &[8, 8, 8, 8], false),
    (GL_UNSIGNED_INT_8_8_8_8_REV, &[8, 8, 8, 8], true),
    (GL_UNSIGNED_INT_10_10_10_2, &[10, 10, 10, 2], false),
    (GL_UNSIGNED_INT_2_10_10_10_REV, &[10, 10, 10, 2], true),
];

/// Client components of a format as RGBA indices (4 = luminance).
fn channels(format: u32) -> &'static [usize] {
    match format {
        GL_RGBA => &[0, 1, 2, 3],
        GL_RGB => &[0, 1, 2],
        GL_BGRA => &[2, 1, 0, 3],
        GL_BGR => &[2, 1, 0],
        GL_RED => &[0],
        GL_GREEN => &[1],
        GL_BLUE => &[2],
        GL_ALPHA => &[3],
        GL_LUMINANCE => &[4],
        GL_LUMINANCE_ALPHA => &[4, 3],
        _ => unreachable!(),
    }
}

fn size_of(ty: u32) -> usize {
    match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => 1,
        GL_UNSIGNED_SHORT | GL_SHORT => 2,
        _ => 4,
    }
}

/// A random element of a plain type: its bytes and its unpacked value.
fn random_element(ty: u32, rng: &mut Lcg) -> (Vec<u8>, f64) {
    let r = rng.next();
    match ty {
        GL_UNSIGNED_BYTE => (vec![r as u8], (r as u8) as f64 / 255.0),
        GL_BYTE => (vec![r as u8], (2.0 * (r as u8 as i8) as f64 + 1.0) / 255.0),
        GL_UNSIGNED_SHORT => ((r as u16).to_ne_bytes().to_vec(), (r as u16) as f64 / 65535.0),
        GL_SHORT => ((r as u16).to_ne_bytes().to_vec(), (2.0 * (r as u16 as i16) as f64 + 1.0) / 65535.0),
        GL_UNSIGNED_INT => (r.to_ne_bytes().to_vec(), r as f64 / 4294967295.0),
        GL_INT => (r.to_ne_bytes().to_vec(), (2.0 * (r as i32) as f64 + 1.0) / 4294967295.0),
        _ => {
            let v = (r % 2001) as f32 / 1000.0 - 0.5; // −0.5 … 1.5
            (v.to_ne_bytes().to_vec(), v as f64)
        }
    }
}

/// The framebuffer byte of a component value.
fn stored(c: f64) -> u8 {
    let c = c.clamp(0.0, 1.0) as f32;
    (c * 255.0).round_ties_even() as u8
}

fn unsigned(c: f64, bits: u32) -> u64 {
    (c * ((1u64 << bits) - 1) as f64).round() as u64
}

fn signed(c: f64, bits: u32) -> i64 {
    let max = ((1u64 << bits) - 1) as f64;
    ((max * c - 1.0) / 2.0 + 0.5).floor() as i64
}

/// The bytes glReadPixels must return for framebuffer pixel `px` in a plain type.
fn packed_plain(px: [u8; 4], format: u32, ty: u32) -> Vec<u8> {
    let mut out = Vec::new();
    for &ch in channels(format) {
        let c = if ch == 4 { ((px[0] as f64 + px[1] as f64 + px[2] as f64) / 255.0).min(1.0) } else { px[ch] as f64 / 255.0 };
        match ty {
            GL_UNSIGNED_BYTE => out.push(unsigned(c, 8) as u8),
            GL_BYTE => out.push(signed(c, 8) as i8 as u8),
            GL_UNSIGNED_SHORT => out.extend((unsigned(c, 16) as u16).to_ne_bytes()),
            GL_SHORT => out.extend((signed(c, 16) as i16).to_ne_bytes()),
            GL_UNSIGNED_INT => out.extend((unsigned(c, 32) as u32).to_ne_bytes()),
            GL_INT => out.extend((signed(c, 32) as i32).to_ne_bytes()),
            _ => out.extend((c as f32).to_ne_bytes()),
        }
    }
    out
}

fn rgba_of(values: &[f64], format: u32) -> [f64; 4] {
    let mut px = [0.0, 0.0, 0.0, 1.0];
    for (&ch, &v) in channels(format).iter().zip(values) {
        if ch == 4 {
            px[0] = v;
            px[1] = v;
            px[2] = v;
        } else {
            px[ch] = v;
        }
    }
    px
}

fn framebuffer_pixels(c: &Context) -> Vec<[u8; 4]> {
    let fb = c.framebuffer.here().unwrap();
    (0..H).flat_map(|y| (0..W).map(move |x| (x, y))).map(|(x, y)| fb.read_rgba(x, y)).collect()
}

fn clear(c: &mut Context) {
    c.clear_color(glam::Vec4::new(0.0, 0.0, 0.0, 0.0)).unwrap();
    c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT).unwrap();
    c.window_pos(Vec3::ZERO).unwrap();
}

/// Draws `bytes`, checks the framebuffer against `expected`, reads back and
/// checks against the spec's packing of what the framebuffer holds.
fn check_pair(c: &mut Context, format: u32, ty: u32, bytes: &[u8], expected: &[[f64; 4]], pack: impl Fn([u8; 4]) -> Vec<u8>) {
    clear(c);
    c.draw_pixels(W as i32, H as i32, format, ty, bytes, &tight()).unwrap();
    let got = framebuffer_pixels(c);
    for (i, (g, e)) in got.iter().zip(expected).enumerate() {
        let e = e.map(stored);
        assert_eq!(*g, e, "draw 0x{format:x}/0x{ty:x} pixel {i}");
    }
    let want: Vec<u8> = got.iter().flat_map(|&px| pack(px)).collect();
    let mut out = vec![0xCDu8; want.len()];
    c.read_pixels(0, 0, W as i32, H as i32, format, ty, &mut out).unwrap();
    assert_eq!(out, want, "read 0x{format:x}/0x{ty:x}");
}

#[test]
fn every_plain_color_pair_round_trips() {
    let mut c = context(8);
    let mut rng = Lcg(7);
    let mut pairs = 0;
    for format in COLOR_FORMATS {
        for ty in PLAIN {
            let mut bytes = Vec::new();
            let mut expected = Vec::new();
            for _ in 0..W * H {
                let mut values = Vec::new();
                for _ in channels(format) {
                    let (b, v) = random_element(ty, &mut rng);
                    bytes.extend(b);
                    values.push(v);
                }
                expected.push(rgba_of(&values, format));
            }
            check_pair(&mut c, format, ty, &bytes, &expected, |px| packed_plain(px, format, ty));
            pairs += 1;
        }
    }
    assert_eq!(pairs, 70);
}

#[test]
fn every_packed_pair_round_trips() {
    let mut c = context(8);
    let mut rng = Lcg(11);
    let mut pairs = 0;
    for &(ty, sizes, rev) in &PACKED {
        let total: u32 = if sizes.len() == 3 && sizes[0] == 3 { 8 } else if sizes.iter().sum::<u32>() == 16 { 16 } else { 32 };
        let shift = |k: usize| -> u32 {
            let before: u32 = sizes[..k].iter().sum();
            if rev { before } else { total - before - sizes[k] }
        };
        let formats: &[u32] = if sizes.len() == 3 { &[GL_RGB] } else { &[GL_RGBA, GL_BGRA] };
        for &format in formats {
            let mut bytes = Vec::new();
            let mut expected = Vec::new();
            for _ in 0..W * H {
                let raw = rng.next() & if total == 32 { u32::MAX } else { (1 << total) - 1 };
                let values: Vec<f64> = (0..sizes.len())
                    .map(|k| ((raw >> shift(k)) & ((1 << sizes[k]) - 1)) as f64 / ((1u32 << sizes[k]) - 1) as f64)
                    .collect();
                bytes.extend_from_slice(&raw.to_ne_bytes()[..total as usize / 8]);
                expected.push(rgba_of(&values, format));
            }
            let pack = |px: [u8; 4]| {
                let mut raw = 0u32;
                for (k, &ch) in channels(format).iter().enumerate() {
                    raw |= (unsigned(px[ch] as f64 / 255.0, sizes[k]) as u32) << shift(k);
                }
                raw.to_ne_bytes()[..total as usize / 8].to_vec()
            };
            check_pair(&mut c, format, ty, &bytes, &expected, pack);
            pairs += 1;
        }
    }
    assert_eq!(pairs, 20);
}

#[test]
fn depth_in_every_type() {
    let mut c = context(8);
    c.set_capability(Capability::DepthTest, true).unwrap();
    c.depth_func(CompareFunc::Always).unwrap();
    let mut rng = Lcg(3);
    for ty in PLAIN {
        let mut bytes = Vec::new();
        let mut expected = Vec::new();
        for _ in 0..W * H {
            let (b, v) = random_element(ty, &mut rng);
            bytes.extend(b);
            expected.push(v.clamp(0.0, 1.0));
        }
        clear(&mut c);
        c.draw_pixels(W as i32, H as i32, GL_DEPTH_COMPONENT, ty, &bytes, &tight()).unwrap();
        let fb = c.framebuffer.get().unwrap();
        let max = 16777215.0f32;
        let stored: Vec<u32> = (0..H).flat_map(|y| (0..W).map(move |x| (x, y))).map(|(x, y)| fb.depth[y * 16 + x]).collect();
        for (i, (&s, &e)) in stored.iter().zip(&expected).enumerate() {
            assert_eq!(s, ((e as f32) * max).round_ties_even() as u32, "depth 0x{ty:x} pixel {i}");
        }
        // Read back in the same type.
        let mut out = vec![0u8; W * H * size_of(ty)];
        c.read_pixels(0, 0, W as i32, H as i32, GL_DEPTH_COMPONENT, ty, &mut out).unwrap();
        for (i, &s) in stored.iter().enumerate() {
            let d = s as f64 / max as f64;
            let at = &out[i * size_of(ty)..(i + 1) * size_of(ty)];
            match ty {
                GL_UNSIGNED_BYTE => assert_eq!(at[0] as u64, unsigned(d, 8)),
                GL_BYTE => assert_eq!(at[0] as i8 as i64, signed(d, 8)),
                GL_UNSIGNED_SHORT => assert_eq!(u16::from_ne_bytes([at[0], at[1]]) as u64, unsigned(d, 16)),
                GL_SHORT => assert_eq!(i16::from_ne_bytes([at[0], at[1]]) as i64, signed(d, 16)),
                GL_UNSIGNED_INT => assert_eq!(u32::from_ne_bytes(at.try_into().unwrap()) as u64, unsigned(d, 32)),
                GL_INT => assert_eq!(i32::from_ne_bytes(at.try_into().unwrap()) as i64, signed(d, 32)),
                _ => assert_eq!(f32::from_ne_bytes(at.try_into().unwrap()), d as f32),
            }
        }
    }
}

#[test]
fn stencil_and_color_index_in_every_type() {
    let mut c = context(8);
    let types = [GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT];
    let mut rng = Lcg(5);
    for ty in types {
        let mut bytes = Vec::new();
        let mut expected = Vec::new();
        for _ in 0..W * H {
            let r = rng.next();
            let v: i64 = match ty {
                GL_UNSIGNED_BYTE => {
                    bytes.push(r as u8);
                    r as u8 as i64
                }
                GL_BYTE => {
                    bytes.push(r as u8);
                    r as u8 as i8 as i64
                }
                GL_UNSIGNED_SHORT | GL_SHORT => {
                    bytes.extend((r as u16).to_ne_bytes());
                    if ty == GL_SHORT { r as u16 as i16 as i64 } else { r as u16 as i64 }
                }
                GL_UNSIGNED_INT | GL_INT => {
                    bytes.extend(r.to_ne_bytes());
                    if ty == GL_INT { r as i32 as i64 } else { r as i64 }
                }
                _ => {
                    let f = (r % 5000) as f32 / 10.0; // fractions truncate
                    bytes.extend(f.to_ne_bytes());
                    f as i64
                }
            };
            expected.push((v & 0xff) as u8);
        }
        clear(&mut c);
        c.draw_pixels(W as i32, H as i32, GL_STENCIL_INDEX, ty, &bytes, &tight()).unwrap();
        let mut out = vec![0u8; W * H];
        c.read_pixels(0, 0, W as i32, H as i32, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &mut out).unwrap();
        assert_eq!(out, expected, "stencil 0x{ty:x}");
        // Colour indices through the I_TO_* maps (16 entries: index & 15).
        let ramp: Vec<f32> = (0..16).map(|i| i as f32 / 15.0).collect();
        for map in [GL_PIXEL_MAP_I_TO_R, GL_PIXEL_MAP_I_TO_G, GL_PIXEL_MAP_I_TO_B, GL_PIXEL_MAP_I_TO_A] {
            c.pixel_map(map, ramp.clone()).unwrap();
        }
        c.pixel_map(GL_PIXEL_MAP_I_TO_G, ramp.iter().rev().copied().collect()).unwrap();
        clear(&mut c);
        c.draw_pixels(W as i32, H as i32, GL_COLOR_INDEX, ty, &bytes, &tight()).unwrap();
        for (i, px) in framebuffer_pixels(&c).iter().enumerate() {
            let k = (expected[i] & 15) as f64 / 15.0;
            assert_eq!(*px, [stored(k), stored(1.0 - k), stored(k), stored(k)], "colour index 0x{ty:x} pixel {i}");
        }
    }
    // Stencil read back in every index type including GL_BITMAP.
    let values: Vec<u8> = (0..W * H).map(|i| (i * 37 + 11) as u8).collect();
    clear(&mut c);
    c.draw_pixels(W as i32, H as i32, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &values, &tight()).unwrap();
    let mut out = vec![0u8; W * H * 4];
    c.read_pixels(0, 0, W as i32, H as i32, GL_STENCIL_INDEX, GL_SHORT, &mut out).unwrap();
    for (i, &v) in values.iter().enumerate() {
        assert_eq!(i16::from_ne_bytes([out[2 * i], out[2 * i + 1]]), v as i16);
    }
    c.read_pixels(0, 0, W as i32, H as i32, GL_STENCIL_INDEX, GL_FLOAT, &mut out).unwrap();
    assert_eq!(f32::from_ne_bytes(out[8..12].try_into().unwrap()), values[2] as f32);
    let mut bits = vec![0u8; H];
    c.read_pixels(0, 0, W as i32, H as i32, GL_STENCIL_INDEX, GL_BITMAP, &mut bits).unwrap();
    for y in 0..H {
        for x in 0..W {
            assert_eq!((bits[y] >> (7 - x)) & 1, values[y * W + x] & 1, "bitmap bit {x},{y}");
        }
    }
}

#[test]
fn transfer_scale_bias_and_maps_apply_on_draw_and_read() {
    let mut c = context(8);
    c.pixel_transfer(GL_RED_SCALE, 0.5).unwrap();
    c.pixel_transfer(GL_BLUE_BIAS, 0.25).unwrap();
    let bytes: Vec<u8> = (0..W * H).flat_map(|i| [200, (i * 10) as u8, 100, 255]).collect();
    clear(&mut c);
    c.draw_pixels(W as i32, H as i32, GL_RGBA, GL_UNSIGNED_BYTE, &bytes, &tight()).unwrap();
    let px = framebuffer_pixels(&c)[3];
    assert_eq!(px, [stored(100.0 / 255.0), 30, stored(100.0 / 255.0 + 0.25), 255]);
    // MAP_COLOR: G → 1 − G through a 256-entry map; the other maps keep
    // their initial single entry 0, so R, B and A read as 0.
    c.pixel_transfer(GL_RED_SCALE, 1.0).unwrap();
    c.pixel_transfer(GL_BLUE_BIAS, 0.0).unwrap();
    c.pixel_map(GL_PIXEL_MAP_G_TO_G, (0..256).map(|i| 1.0 - i as f32 / 255.0).collect()).unwrap();
    c.pixel_transfer(GL_MAP_COLOR, 1.0).unwrap();
    let mut out = vec![0u8; W * H * 4];
    c.read_pixels(0, 0, W as i32, H as i32, GL_RGBA, GL_UNSIGNED_BYTE, &mut out).unwrap();
    assert_eq!(&out[12..16], &[0, 225, 0, 0]);
}

#[test]
fn bad_input_gives_the_spec_error_and_writes_nothing() {
    let mut c = context(8);
    clear(&mut c);
    let bytes = vec![0xFFu8; 256];
    let before = framebuffer_pixels(&c);
    let cases = [
        (GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, GlError::InvalidOperation),
        (GL_RGB, GL_UNSIGNED_INT_8_8_8_8, GlError::InvalidOperation),
        (GL_LUMINANCE, GL_UNSIGNED_BYTE_3_3_2, GlError::InvalidOperation),
        (GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT_4_4_4_4, GlError::InvalidOperation),
        (GL_RGBA, GL_BITMAP, GlError::InvalidEnum),
        (0x1234, GL_UNSIGNED_BYTE, GlError::InvalidEnum),
        (GL_RGBA, 0x1234, GlError::InvalidEnum),
    ];
    for (format, ty, err) in cases {
        assert_eq!(c.draw_pixels(2, 2, format, ty, &bytes, &tight()), Err(err), "draw 0x{format:x}/0x{ty:x}");
        let mut out = vec![0xABu8; 64];
        assert_eq!(c.read_pixels(0, 0, 2, 2, format, ty, &mut out), Err(err), "read 0x{format:x}/0x{ty:x}");
        assert!(out.iter().all(|&b| b == 0xAB));
    }
    assert_eq!(c.draw_pixels(-1, 2, GL_RGBA, GL_UNSIGNED_BYTE, &bytes, &tight()), Err(GlError::InvalidValue));
    assert_eq!(c.read_pixels(0, 0, 2, -2, GL_RGBA, GL_UNSIGNED_BYTE, &mut [0u8; 64]), Err(GlError::InvalidValue));
    assert_eq!(c.read_pixels(0, 0, 2, 2, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, &mut [0u8; 64]), Err(GlError::InvalidOperation));
    assert_eq!(c.copy_pixels(0, 0, 2, 2, 0x1234), Err(GlError::InvalidEnum));
    assert_eq!(c.bitmap(-1, 1, (0.0, 0.0), (0.0, 0.0), Some(&bytes), &tight()), Err(GlError::InvalidValue));
    assert_eq!(framebuffer_pixels(&c), before);
    let mut no_stencil = context(0);
    assert_eq!(no_stencil.draw_pixels(2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &bytes, &tight()), Err(GlError::InvalidOperation));
    assert_eq!(no_stencil.copy_pixels(0, 0, 2, 2, GL_STENCIL), Err(GlError::InvalidOperation));
}

/// Where Mesa 22.3 departs from the spec (see c-tests/pixels/transfer.c),
/// fixedgl follows the spec: index shift / offset and MAP_STENCIL apply to
/// drawn indices, DEPTH_SCALE / DEPTH_BIAS to drawn depth, UNPACK_LSB_FIRST
/// to GL_BITMAP colour indices.
#[test]
fn transfer_applies_to_drawn_indices_and_depth() {
    let mut c = context(8);
    let ramp: Vec<f32> = (0..16).map(|i| i as f32 / 15.0).collect();
    for map in [GL_PIXEL_MAP_I_TO_R, GL_PIXEL_MAP_I_TO_G, GL_PIXEL_MAP_I_TO_B, GL_PIXEL_MAP_I_TO_A] {
        c.pixel_map(map, ramp.clone()).unwrap();
    }
    c.pixel_transfer(GL_INDEX_SHIFT, 1.0).unwrap();
    c.pixel_transfer(GL_INDEX_OFFSET, 3.0).unwrap();
    let idx: Vec<u8> = (0..(W * H) as u8).collect();
    clear(&mut c);
    c.draw_pixels(W as i32, H as i32, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, &idx, &tight()).unwrap();
    // Index 5 → (5 << 1) + 3 = 13.
    assert_eq!(framebuffer_pixels(&c)[5], [stored(13.0 / 15.0); 4]);
    // Stencil: shift and offset, then S_TO_S.
    c.pixel_map(GL_PIXEL_MAP_S_TO_S, (0..256).map(|i| ((i * 37) & 255) as f32).collect()).unwrap();
    c.pixel_transfer(GL_MAP_STENCIL, 1.0).unwrap();
    clear(&mut c);
    c.draw_pixels(W as i32, H as i32, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &idx, &tight()).unwrap();
    c.pixel_transfer(GL_MAP_STENCIL, 0.0).unwrap();
    c.pixel_transfer(GL_INDEX_SHIFT, 0.0).unwrap();
    c.pixel_transfer(GL_INDEX_OFFSET, 0.0).unwrap();
    let mut out = vec![0u8; W * H];
    c.read_pixels(0, 0, W as i32, H as i32, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &mut out).unwrap();
    assert_eq!(out[5], ((13 * 37) & 255) as u8);
    // Depth scale and bias on draw.
    c.set_capability(Capability::DepthTest, true).unwrap();
    c.depth_func(CompareFunc::Always).unwrap();
    c.pixel_transfer(GL_DEPTH_SCALE, 0.5).unwrap();
    c.pixel_transfer(GL_DEPTH_BIAS, 0.25).unwrap();
    let depth: Vec<u8> = (0..W * H).flat_map(|_| 0.75f32.to_ne_bytes()).collect();
    c.draw_pixels(W as i32, H as i32, GL_DEPTH_COMPONENT, GL_FLOAT, &depth, &tight()).unwrap();
    assert_eq!(c.framebuffer.get().unwrap().depth[0], (0.625f32 * 16777215.0).round_ties_even() as u32);
    c.pixel_transfer(GL_DEPTH_SCALE, 1.0).unwrap();
    c.pixel_transfer(GL_DEPTH_BIAS, 0.0).unwrap();
    // LSB_FIRST bitmaps of colour indices: bit 0 of each byte is the first pixel.
    let lsb = PixelStoreModes { alignment: 1, lsb_first: true, ..PixelStoreModes::default() };
    clear(&mut c);
    c.draw_pixels(W as i32, 1, GL_COLOR_INDEX, GL_BITMAP, &[0b0000_0101], &lsb).unwrap();
    let row: Vec<u8> = framebuffer_pixels(&c)[..W].iter().map(|p| p[0]).collect();
    let one = stored(1.0 / 15.0);
    assert_eq!(row, vec![one, 0, one, 0, 0]);
}

#[test]
fn absurd_sizes_are_refused_without_panicking() {
    let mut c = context(8);
    let modes = PixelStoreModes { row_length: i32::MAX, skip_rows: i32::MAX, skip_pixels: i32::MAX, ..tight() };
    let f = fixedgl::pixels::PixelFormat::decode(GL_RGBA, GL_FLOAT).unwrap();
    let len = Context::image_len(&modes, f, i32::MAX, i32::MAX);
    assert!(len > 1 << 40);
    assert_eq!(c.draw_pixels(i32::MAX, i32::MAX, GL_RGBA, GL_FLOAT, &[0u8; 64], &modes), Err(GlError::InvalidOperation));
    assert_eq!(c.copy_pixels(0, 0, i32::MAX, i32::MAX, GL_COLOR), Err(GlError::OutOfMemory));
    assert!(Context::bitmap_len(&modes, i32::MAX, i32::MAX) > 1 << 40);
    c.window_pos(Vec3::new(f32::MAX, -f32::MAX, 0.0)).unwrap();
    c.bitmap(8, 1, (f32::MIN, 0.0), (f32::MAX, f32::MAX), Some(&[0xff]), &tight()).unwrap();
    c.pixel_zoom(1e30, -1e30).unwrap();
    c.window_pos(Vec3::new(2.0, 2.0, 0.0)).unwrap();
    c.draw_pixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &[255; 4], &tight()).unwrap();
}
