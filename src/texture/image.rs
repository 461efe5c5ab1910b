//! Stored texture images.
//!
//! In: the application's pixels after unpacking and pixel transfer (RGBA
//! groups in [0, 1]). Out: one [`TexImage`] per mipmap level (and cube face),
//! its texels quantized to the precision of the internal format the way Mesa
//! stores it, then expanded to RGBA8 by the base format's rule (GL 2.1 table
//! 3.15), so the sampler reads four bytes per texel whatever the format.
//!
//! The internal formats of GL 1.x and the precision each is stored with are
//! in [`InternalFormat`]; docs/TEXTURE.md has the measured table.

use crate::consts::*;
use crate::error::{GlError, GlResult};
use std::sync::{Arc, Mutex, Weak};

/// The base internal format: which components a texture has (GL 2.1 table 3.15);
/// the texture environment's functions depend on it.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum BaseFormat {
    Alpha,
    Luminance,
    LuminanceAlpha,
    Intensity,
    Rgb,
    Rgba,
}

impl BaseFormat {
    /// Which of R, G, B, A, L, I the format has (for the *_SIZE queries).
    pub fn has(self) -> [bool; 6] {
        match self {
            Self::Alpha => [false, false, false, true, false, false],
            Self::Luminance => [false, false, false, false, true, false],
            Self::LuminanceAlpha => [false, false, false, true, true, false],
            Self::Intensity => [false, false, false, false, false, true],
            Self::Rgb => [true, true, true, false, false, false],
            Self::Rgba => [true, true, true, true, false, false],
        }
    }

    /// The internal format glGetTexLevelParameter reports for an unsized
    /// request of this base (1–4 are reported as themselves, see
    /// [`InternalFormat::reported`]).
    pub fn to_gl(self) -> u32 {
        match self {
            Self::Alpha => GL_ALPHA,
            Self::Luminance => GL_LUMINANCE,
            Self::LuminanceAlpha => GL_LUMINANCE_ALPHA,
            Self::Intensity => GL_INTENSITY,
            Self::Rgb => GL_RGB,
            Self::Rgba => GL_RGBA,
        }
    }
}

/// A GL 1.x internal format: its base and the bits Mesa 22 (llvmpipe) keeps
/// of each component (R, G, B, A, L, I), 0 for components it lacks — the
/// table measured with glGetTexLevelParameter(*_SIZE) and a ramp read back
/// and sampled (docs/TEXTURE.md). Mesa widens ALPHA4, LUMINANCE4, INTENSITY4
/// and LUMINANCE6_ALPHA2 to 8 bits, 12 bits to 16, and stores RGBA2 as RGBA4,
/// but keeps LUMINANCE4_ALPHA4, R3_G3_B2, RGB4, RGB5, RGB5_A1, RGB10 and RGB10_A2.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct InternalFormat {
    /// The value the application passed (glGetTexLevelParameter answers it).
    pub requested: u32,
    pub base: BaseFormat,
    pub bits: [u8; 6],
}

impl InternalFormat {
    /// Decodes glTexImage's `internalformat`: 1–4 or one of the GL 1.x
    /// base and sized formats; anything else is INVALID_VALUE (GL 1.4 §3.8.1).
    pub fn decode(raw: i32) -> GlResult<Self> {
        use BaseFormat::*;
        let raw_u = raw as u32;
        // (base, stored bits of its components in R, G, B, A, L, I order)
        let (base, bits): (BaseFormat, [u8; 6]) = match raw_u {
            // The generic compressed formats of GL 1.3 are stored uncompressed,
            // as the spec allows (Mesa compresses most of them: see
            // docs/MESA-DIFFERENCES.md).
            GL_COMPRESSED_ALPHA => (Alpha, [0, 0, 0, 8, 0, 0]),
            GL_COMPRESSED_LUMINANCE => (Luminance, [0, 0, 0, 0, 8, 0]),
            GL_COMPRESSED_LUMINANCE_ALPHA => (LuminanceAlpha, [0, 0, 0, 8, 8, 0]),
            GL_COMPRESSED_INTENSITY => (Intensity, [0, 0, 0, 0, 0, 8]),
            GL_COMPRESSED_RGB => (Rgb, [8, 8, 8, 0, 0, 0]),
            GL_COMPRESSED_RGBA => (Rgba, [8, 8, 8, 8, 0, 0]),
            1 | GL_LUMINANCE => (Luminance, [0, 0, 0, 0, 8, 0]),
            2 | GL_LUMINANCE_ALPHA => (LuminanceAlpha, [0, 0, 0, 8, 8, 0]),
            3 | GL_RGB => (Rgb, [8, 8, 8, 0, 0, 0]),
            4 | GL_RGBA => (Rgba, [8, 8, 8, 8, 0, 0]),
            GL_ALPHA => (Alpha, [0, 0, 0, 8, 0, 0]),
            GL_INTENSITY => (Intensity, [0, 0, 0, 0, 0, 8]),
            GL_ALPHA4 | GL_ALPHA8 => (Alpha, [0, 0, 0, 8, 0, 0]),
            GL_ALPHA12 | GL_ALPHA16 => (Alpha, [0, 0, 0, 16, 0, 0]),
            GL_LUMINANCE4 | GL_LUMINANCE8 => (Luminance, [0, 0, 0, 0, 8, 0]),
            GL_LUMINANCE12 | GL_LUMINANCE16 => (Luminance, [0, 0, 0, 0, 16, 0]),
            GL_LUMINANCE4_ALPHA4 => (LuminanceAlpha, [0, 0, 0, 4, 4, 0]),
            GL_LUMINANCE6_ALPHA2 | GL_LUMINANCE8_ALPHA8 => (LuminanceAlpha, [0, 0, 0, 8, 8, 0]),
            GL_LUMINANCE12_ALPHA4 | GL_LUMINANCE12_ALPHA12 | GL_LUMINANCE16_ALPHA16 => (LuminanceAlpha, [0, 0, 0, 16, 16, 0]),
            GL_INTENSITY4 | GL_INTENSITY8 => (Intensity, [0, 0, 0, 0, 0, 8]),
            GL_INTENSITY12 | GL_INTENSITY16 => (Intensity, [0, 0, 0, 0, 0, 16]),
            GL_R3_G3_B2 => (Rgb, [3, 3, 2, 0, 0, 0]),
            GL_RGB4 => (Rgb, [4, 4, 4, 0, 0, 0]),
            GL_RGB5 => (Rgb, [5, 5, 5, 0, 0, 0]),
            GL_RGB8 => (Rgb, [8, 8, 8, 0, 0, 0]),
            GL_RGB10 => (Rgb, [10, 10, 10, 0, 0, 0]),
            GL_RGB12 | GL_RGB16 => (Rgb, [16, 16, 16, 0, 0, 0]),
            GL_RGBA2 | GL_RGBA4 => (Rgba, [4, 4, 4, 4, 0, 0]),
            GL_RGB5_A1 => (Rgba, [5, 5, 5, 1, 0, 0]),
            GL_RGBA8 => (Rgba, [8, 8, 8, 8, 0, 0]),
            GL_RGB10_A2 => (Rgba, [10, 10, 10, 2, 0, 0]),
            GL_RGBA12 | GL_RGBA16 => (Rgba, [16, 16, 16, 16, 0, 0]),
            _ => return Err(GlError::InvalidValue),
        };
        Ok(Self { requested: raw_u, base, bits })
    }

    /// GL_TEXTURE_INTERNAL_FORMAT as Mesa reports it: what the application asked for.
    pub fn reported(&self) -> u32 {
        self.requested
    }

    /// Whether texels keep more than 8 bits (their exact values are then
    /// kept beside the bytes, for glGetTexImage).
    pub fn is_wide(&self) -> bool {
        self.bits.iter().any(|&b| b > 8)
    }

    /// One RGBA group (clamped to [0, 1]) as the stored components, in
    /// their RGBA slots as table 3.15 expands them (L → R = G = B, I → all
    /// four; a missing A is the largest value, missing RGB 0), each an
    /// integer of its stored bits ([`Self::slot_bits`]).
    pub fn stored(&self, rgba: [f64; 4]) -> [u32; 4] {
        let b = self.bits;
        let q = quantize;
        let [r, g, bl, a] = rgba;
        match self.base {
            BaseFormat::Alpha => [0, 0, 0, q(a, b[3])],
            BaseFormat::Luminance => {
                let l = q(r, b[4]);
                [l, l, l, 1]
            }
            BaseFormat::LuminanceAlpha => {
                let l = q(r, b[4]);
                [l, l, l, q(a, b[3])]
            }
            BaseFormat::Intensity => {
                let i = q(r, b[5]);
                [i, i, i, i]
            }
            BaseFormat::Rgb => [q(r, b[0]), q(g, b[1]), q(bl, b[2]), 1],
            BaseFormat::Rgba => [q(r, b[0]), q(g, b[1]), q(bl, b[2]), q(a, b[3])],
        }
    }

    /// A framebuffer pixel as glCopyTexImage stores it. llvmpipe copies with
    /// a blit whose conversions from bytes differ from texstore's for some
    /// widths (measured over all 256 values): 5-bit components truncate
    /// (b >> 3), 10- and 16-bit ones repeat the byte's bits, R3_G3_B2 rounds
    /// the byte with its low 3 (red, green) or 2 (blue) bits cleared, and
    /// the others round as [`Self::stored`] does.
    pub fn stored_from_framebuffer(&self, bytes: [u8; 4]) -> [u32; 4] {
        let mut out = self.stored(bytes.map(|b| b as f64 / 255.0));
        let bits = self.slot_bits();
        let present = self.base.has();
        for k in 0..4 {
            // The framebuffer channel a slot comes from (L and I from red);
            // slots the base format lacks keep their fixed values.
            let (source, has) = match self.base {
                BaseFormat::Luminance | BaseFormat::LuminanceAlpha | BaseFormat::Intensity if k < 3 => (0, true),
                BaseFormat::Intensity => (0, true),
                _ => (k, present[k]),
            };
            if !has {
                continue;
            }
            let b = bytes[source] as u32;
            out[k] = match bits[k] {
                3 => quantize((b & 0xf8) as f64 / 255.0, 3),
                2 if self.bits[2] == 2 => quantize((b & 0xfc) as f64 / 255.0, 2),
                5 => b >> 3,
                n @ (10 | 16) => {
                    let mut v = 0u32;
                    let mut filled = 0;
                    while filled < n {
                        let shift = n as i32 - filled as i32 - 8;
                        v |= if shift >= 0 { b << shift } else { b >> -shift };
                        filled += 8;
                    }
                    v
                }
                _ => out[k],
            };
        }
        out
    }

    /// The bits of each RGBA slot of [`Self::stored`] (1 for a missing alpha, whose value is 1).
    pub fn slot_bits(&self) -> [u8; 4] {
        let b = self.bits;
        match self.base {
            BaseFormat::Alpha => [1, 1, 1, b[3]],
            BaseFormat::Luminance => [b[4], b[4], b[4], 1],
            BaseFormat::LuminanceAlpha => [b[4], b[4], b[4], b[3]],
            BaseFormat::Intensity => [b[5]; 4],
            BaseFormat::Rgb => [b[0], b[1], b[2], 1],
            BaseFormat::Rgba => [b[0], b[1], b[2], b[3]],
        }
    }

    /// Stored components as the RGBA8 texel the sampler reads.
    pub fn widen(&self, stored: [u32; 4]) -> [u8; 4] {
        let bits = self.slot_bits();
        std::array::from_fn(|k| widen_to_u8(stored[k], bits[k]))
    }

    /// One RGBA group as the RGBA8 texel the sampler reads.
    pub fn texel(&self, rgba: [f64; 4]) -> [u8; 4] {
        self.widen(self.stored(rgba))
    }
}

/// A component clamped to [0, 1] as the `bits`-bit unsigned normalized
/// integer Mesa stores: the product v · (2^bits − 1) taken in f32, as Mesa's
/// texstore does, then rounded half to even for 8-bit components and half up
/// for the others (measured with float texels on exact ties: 0.3f · 255 =
/// 76.5 stores 76 in RGBA8; 0.7f · 15 = 10.5 stores 11 in RGBA4, and
/// 0.7f · 65535 = 45874.5 stores 45875 in RGBA16).
#[inline]
pub fn quantize(v: f64, bits: u8) -> u32 {
    let v = if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
    let product = v as f32 * ((1u32 << bits) - 1) as f32;
    if bits == 8 {
        product.round_ties_even() as u32
    } else {
        (product + 0.5).floor() as u32
    }
}

/// A stored `bits`-bit component as the byte the sampler reads: narrower
/// components repeat their bits (Mesa's unorm widening: 5-bit 3 is 24, not
/// round(3·255/31) = 25; measured on llvmpipe, sampled and read back alike),
/// wider ones round.
#[inline]
pub fn widen_to_u8(q: u32, bits: u8) -> u8 {
    match bits {
        8 => q as u8,
        0 => 0,
        b if b < 8 => {
            let mut out = 0u32;
            let mut filled = 0u32;
            while filled < 8 {
                let shift = 8i32 - filled as i32 - b as i32;
                out |= if shift >= 0 { q << shift } else { q >> -shift };
                filled += b as u32;
            }
            out as u8
        }
        b => {
            let max = (1u64 << b) - 1;
            ((q as u64 * 255 + max / 2) / max) as u8
        }
    }
}

/// One level of one face: `width × height × depth` texels including the border,
/// row-major from the lower-left (s = 0, t = 0) corner, slices one after another.
#[derive(Clone, Debug, PartialEq)]
pub struct TexImage {
    pub width: usize,
    pub height: usize,
    pub depth: usize,
    /// 0 or 1 (GL 1.x borders).
    pub border: usize,
    /// The internal format as the application gave it (glGetTexLevelParameter).
    pub internal_format: u32,
    pub base: BaseFormat,
    /// RGBA8 after expansion: Luminance L → (L, L, L, 255), Alpha A → (0, 0, 0, A),
    /// Intensity I → (I, I, I, I), Rgb → (R, G, B, 255).
    /// Shared with the samplers of draws still waiting to be rasterized
    /// (`raster::worker`): a change to the image copies it first
    /// (`Arc::make_mut`), so those draws keep the texels they were made with.
    pub texels: Arc<Vec<[u8; 4]>>,
    /// For internal formats of more than 8 bits (RGB10, RGBA16 ...): the
    /// stored components ([`InternalFormat::stored`]), so glGetTexImage
    /// returns them whole. Empty otherwise: the bytes then determine them.
    pub wide: Vec<[u16; 4]>,
    /// The mipmap chain of 2×2 texel quads the bilinear span path reads,
    /// with this image as its base level (see [`QuadChains`]).
    pub quads: QuadChains,
}

/// Four texels a bilinear footprint reads, packed RGBA8 (little-endian):
/// (x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1), the neighbours wrapped
/// (mod w, mod h): one load fetches a fragment's footprint.
pub type TexelQuad = [u32; 4];

/// The last quad chain made with this image as base level
/// (`texture::bilinear::quad_chain`: all the levels a draw samples in one
/// table), with the levels it was made from. Shared with the image's
/// clones and the levels made from it; a change to the texels detaches it
/// ([`TexImage::texels_mut`]). Derived data: any two compare equal.
#[derive(Clone, Default)]
pub struct QuadChains(Arc<Mutex<Option<QuadChain>>>);

/// A chain and the level texels it was made from (weak: a chain does not
/// keep old texels alive; a changed level has a new allocation, see
/// [`QuadChains::get_or_make`]).
struct QuadChain {
    from: Vec<(Weak<Vec<[u8; 4]>>, LevelShape)>,
    table: Arc<[TexelQuad]>,
}

/// How a level's texels are laid out: inner width and height, stored
/// row length, border.
pub type LevelShape = [usize; 4];

impl QuadChains {
    /// The chain of the levels `from` (their texels and a shape each),
    /// made by `make` unless the last one made came from the same ones.
    /// Texels change only through `Arc::make_mut`, which moves them to a
    /// new allocation while a weak reference is held, so a level whose
    /// allocation is the same still holds the same texels.
    pub fn get_or_make(&self, from: &[(&Arc<Vec<[u8; 4]>>, LevelShape)], make: impl FnOnce() -> Vec<TexelQuad>) -> Arc<[TexelQuad]> {
        let mut cell = self.0.lock().unwrap_or_else(|e| e.into_inner());
        let same = |c: &QuadChain| {
            c.from.len() == from.len() && c.from.iter().zip(from).all(|((w, shape), (a, s))| shape == s && std::ptr::eq(w.as_ptr(), Arc::as_ptr(a)))
        };
        match cell.as_ref() {
            Some(c) if same(c) => c.table.clone(),
            _ => {
                let table: Arc<[TexelQuad]> = make().into();
                *cell = Some(QuadChain { from: from.iter().map(|(a, s)| (Arc::downgrade(a), *s)).collect(), table: table.clone() });
                table
            }
        }
    }

    /// Forgets the chain before the texels change: emptied in place when
    /// nothing else holds it, else replaced (a level of a waiting draw
    /// keeps the old one).
    fn detach(&mut self) {
        match Arc::get_mut(&mut self.0) {
            Some(cell) => *cell.get_mut().unwrap_or_else(|e| e.into_inner()) = None,
            None => *self = QuadChains::default(),
        }
    }
}

impl PartialEq for QuadChains {
    fn eq(&self, _: &QuadChains) -> bool {
        true
    }
}

impl std::fmt::Debug for QuadChains {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("QuadChains")
    }
}

impl TexImage {
    pub fn new(width: usize, height: usize, depth: usize, border: usize, internal_format: u32, base: BaseFormat, texels: Vec<[u8; 4]>) -> Self {
        debug_assert_eq!(texels.len(), width * height * depth);
        Self { width, height, depth, border, internal_format, base, texels: Arc::new(texels), wide: Vec::new(), quads: QuadChains::default() }
    }

    /// An image of `format` with every texel the stored form of `fill`.
    pub fn filled(width: usize, height: usize, depth: usize, border: usize, format: &InternalFormat, fill: [f64; 4]) -> Self {
        let n = width * height * depth;
        let stored = format.stored(fill);
        let wide = if format.is_wide() { vec![stored.map(|c| c as u16); n] } else { Vec::new() };
        Self {
            width,
            height,
            depth,
            border,
            internal_format: format.reported(),
            base: format.base,
            texels: Arc::new(vec![format.widen(stored); n]),
            wide,
            quads: QuadChains::default(),
        }
    }

    /// The internal format the image was specified with.
    pub fn format(&self) -> InternalFormat {
        InternalFormat::decode(self.internal_format as i32).expect("images keep a valid internal format")
    }

    /// The texels, to change them: copied first if a waiting draw shares them.
    #[inline]
    pub fn texels_mut(&mut self) -> &mut Vec<[u8; 4]> {
        self.quads.detach();
        Arc::make_mut(&mut self.texels)
    }

    /// Stores one RGBA group at texel index `i` (row-major, slices after each other).
    #[inline]
    pub fn store(&mut self, i: usize, format: &InternalFormat, rgba: [f64; 4]) {
        let stored = format.stored(rgba);
        self.texels_mut()[i] = format.widen(stored);
        if let Some(w) = self.wide.get_mut(i) {
            *w = stored.map(|c| c as u16);
        }
    }

    /// Stores a framebuffer pixel copied by glCopyTexImage (see
    /// [`InternalFormat::stored_from_framebuffer`]).
    #[inline]
    pub fn store_copied(&mut self, i: usize, format: &InternalFormat, bytes: [u8; 4]) {
        let stored = format.stored_from_framebuffer(bytes);
        self.texels_mut()[i] = format.widen(stored);
        if let Some(w) = self.wide.get_mut(i) {
            *w = stored.map(|c| c as u16);
        }
    }

    /// The stored components of texel `i` as values in [0, 1], RGBA slots as
    /// the sampler sees them (glGetTexImage starts from these).
    pub fn components(&self, i: usize, format: &InternalFormat) -> [f64; 4] {
        let bits = format.slot_bits();
        match self.wide.get(i) {
            Some(w) => std::array::from_fn(|k| w[k] as f64 / ((1u32 << bits[k]) - 1) as f64),
            // A narrow component is the top bits of its widened byte.
            None => std::array::from_fn(|k| {
                let b = bits[k].min(8);
                (self.texels[i][k] >> (8 - b)) as f64 / ((1u32 << b) - 1) as f64
            }),
        }
    }

    /// The texel at (x, y, z), counted from the lower-left corner of the
    /// stored array (border included).
    #[inline]
    pub fn texel(&self, x: usize, y: usize, z: usize) -> [u8; 4] {
        self.texels[(z * self.height + y) * self.width + x]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base_formats_expand_by_table_3_15() {
        let rgba = [0.2, 0.4, 0.6, 0.8];
        let f = |raw: u32| InternalFormat::decode(raw as i32).unwrap().texel(rgba);
        assert_eq!(f(GL_ALPHA), [0, 0, 0, 204]);
        assert_eq!(f(GL_LUMINANCE), [51, 51, 51, 255]);
        assert_eq!(f(2), [51, 51, 51, 204]);
        assert_eq!(f(GL_INTENSITY), [51, 51, 51, 51]);
        assert_eq!(f(3), [51, 102, 153, 255]);
        assert_eq!(f(GL_RGBA8), [51, 102, 153, 204]);
    }

    #[test]
    fn narrow_components_widen_by_repeating_their_bits() {
        // Measured on llvmpipe: RGB5 level 3 samples as 24, R3_G3_B2's 3-bit 2 as 73.
        assert_eq!(widen_to_u8(3, 5), 24);
        assert_eq!(widen_to_u8(4, 5), 33);
        assert_eq!(widen_to_u8(2, 3), 73);
        assert_eq!(widen_to_u8(1, 2), 85);
        assert_eq!(widen_to_u8(1, 1), 255);
        assert_eq!(widen_to_u8(7, 4), 119);
        assert_eq!(widen_to_u8(1023, 10), 255);
        assert_eq!(widen_to_u8(2, 10), 0);
        assert_eq!(widen_to_u8(3, 10), 1);
        // Storing rounds: byte 5 is 5-bit 1 (0.608), byte 4 is 0.
        assert_eq!(quantize(5.0 / 255.0, 5), 1);
        assert_eq!(quantize(4.0 / 255.0, 5), 0);
        // Ties in f32, as Mesa: even for 8 bits, up for fewer.
        assert_eq!(quantize(0.3f32 as f64, 8), 76);
        assert_eq!(quantize(0.7f32 as f64, 4), 11);
        assert_eq!(quantize(0.7f32 as f64, 16), 45875);
        for b in 0..=255u32 {
            assert_eq!(quantize(b as f64 / 255.0, 8), b);
        }
        let f = InternalFormat::decode(GL_RGB5 as i32).unwrap();
        assert_eq!(f.texel([21.0 / 255.0, 20.0 / 255.0, 1.0, 0.0]), [24, 16, 255, 255]);
    }

    #[test]
    fn copies_convert_bytes_as_llvmpipes_blit() {
        let f = |raw: u32| InternalFormat::decode(raw as i32).unwrap();
        // 5 bits truncate: byte 7 is 0 (texstore would round it to 1).
        assert_eq!(f(GL_RGB5).stored_from_framebuffer([7, 15, 255, 0]), [0, 1, 31, 1]);
        assert_eq!(f(GL_RGB10_A2).stored_from_framebuffer([1, 255, 128, 200]), [4, 1023, 514, 2]);
        assert_eq!(f(GL_RGBA16).stored_from_framebuffer([1, 0, 0, 255]), [257, 0, 0, 65535]);
        assert_eq!(f(GL_RGBA4).stored_from_framebuffer([8, 9, 0, 0]), [0, 1, 0, 0]);
        assert_eq!(f(GL_LUMINANCE).stored_from_framebuffer([9, 1, 2, 3]), [9, 9, 9, 1]);
        // R3_G3_B2: red steps at 24, 56 ... (not 19), blue at 44, 128, 216.
        assert_eq!(f(GL_R3_G3_B2).stored_from_framebuffer([23, 24, 43, 0]), [0, 1, 0, 1]);
        assert_eq!(f(GL_R3_G3_B2).stored_from_framebuffer([167, 168, 44, 0]), [4, 5, 1, 1]);
    }

    #[test]
    fn unknown_internal_formats_are_invalid_values() {
        assert_eq!(InternalFormat::decode(0), Err(GlError::InvalidValue));
        assert_eq!(InternalFormat::decode(5), Err(GlError::InvalidValue));
        assert_eq!(InternalFormat::decode(GL_COLOR_INDEX as i32), Err(GlError::InvalidValue));
        assert_eq!(InternalFormat::decode(-1), Err(GlError::InvalidValue));
    }
}
