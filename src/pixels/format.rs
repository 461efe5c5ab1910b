//! Client pixel formats and types, and where a client image's pixels lie.
//!
//! In: the (format, type) pair of glDrawPixels/glReadPixels and the
//! glPixelStore modes of the direction. Out: a validated [`PixelFormat`]
//! (INVALID_ENUM for unknown values, INVALID_OPERATION for pairs GL 2.1
//! §3.6.4 forbids, such as a packed type with a format of the wrong component
//! count) and an [`ImageLayout`]: byte offsets of each row, the row stride
//! and the total size, from §3.6.4's rules (row length, skip pixels/rows,
//! alignment; bitmaps in bits).

use crate::consts::*;
use crate::error::{GlError, GlResult};
use crate::state::PixelStoreModes;

/// What a client pixel holds.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Format {
    ColorIndex,
    StencilIndex,
    DepthComponent,
    Red,
    Green,
    Blue,
    Alpha,
    Rgb,
    Rgba,
    Bgr,
    Bgra,
    Luminance,
    LuminanceAlpha,
}

/// Which RGBA channel each client component is (L counts as R on unpack).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Channel {
    R,
    G,
    B,
    A,
    L,
}

impl Format {
    pub fn decode(raw: u32) -> GlResult<Self> {
        Ok(match raw {
            GL_COLOR_INDEX => Self::ColorIndex,
            GL_STENCIL_INDEX => Self::StencilIndex,
            GL_DEPTH_COMPONENT => Self::DepthComponent,
            GL_RED => Self::Red,
            GL_GREEN => Self::Green,
            GL_BLUE => Self::Blue,
            GL_ALPHA => Self::Alpha,
            GL_RGB => Self::Rgb,
            GL_RGBA => Self::Rgba,
            GL_BGR => Self::Bgr,
            GL_BGRA => Self::Bgra,
            GL_LUMINANCE => Self::Luminance,
            GL_LUMINANCE_ALPHA => Self::LuminanceAlpha,
            _ => return Err(GlError::InvalidEnum),
        })
    }

    /// The client components of one pixel, in memory order.
    pub fn channels(self) -> &'static [Channel] {
        use Channel::*;
        match self {
            Self::Red => &[R],
            Self::Green => &[G],
            Self::Blue => &[B],
            Self::Alpha => &[A],
            Self::Rgb => &[R, G, B],
            Self::Rgba => &[R, G, B, A],
            Self::Bgr => &[B, G, R],
            Self::Bgra => &[B, G, R, A],
            Self::Luminance => &[L],
            Self::LuminanceAlpha => &[L, A],
            // One index or depth value, stored in the first slot.
            Self::ColorIndex | Self::StencilIndex | Self::DepthComponent => &[R],
        }
    }

    pub fn components(self) -> usize {
        self.channels().len()
    }

    pub fn is_color(self) -> bool {
        !matches!(self, Self::ColorIndex | Self::StencilIndex | Self::DepthComponent)
    }

    pub fn is_index(self) -> bool {
        matches!(self, Self::ColorIndex | Self::StencilIndex)
    }
}

/// The packed GL 1.2 types: total bits, component sizes in component order,
/// and whether the first component sits in the least significant bits (_REV).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Packed {
    pub bits: u32,
    pub sizes: [u32; 4],
    pub count: usize,
    pub reversed: bool,
}

impl Packed {
    const fn new(bits: u32, sizes: [u32; 4], count: usize, reversed: bool) -> Self {
        Self { bits, sizes, count, reversed }
    }

    /// Bit position of component `k`'s least significant bit.
    pub fn shift(&self, k: usize) -> u32 {
        let before: u32 = self.sizes[..k].iter().sum();
        if self.reversed {
            before
        } else {
            self.bits - before - self.sizes[k]
        }
    }

    pub fn bytes(&self) -> usize {
        self.bits as usize / 8
    }
}

/// The type of each client component (or packed pixel).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Type {
    Bitmap,
    UnsignedByte,
    Byte,
    UnsignedShort,
    Short,
    UnsignedInt,
    Int,
    Float,
    Packed(Packed),
}

impl Type {
    pub fn decode(raw: u32) -> GlResult<Self> {
        Ok(match raw {
            GL_BITMAP => Self::Bitmap,
            GL_UNSIGNED_BYTE => Self::UnsignedByte,
            GL_BYTE => Self::Byte,
            GL_UNSIGNED_SHORT => Self::UnsignedShort,
            GL_SHORT => Self::Short,
            GL_UNSIGNED_INT => Self::UnsignedInt,
            GL_INT => Self::Int,
            GL_FLOAT => Self::Float,
            GL_UNSIGNED_BYTE_3_3_2 => Self::Packed(Packed::new(8, [3, 3, 2, 0], 3, false)),
            GL_UNSIGNED_BYTE_2_3_3_REV => Self::Packed(Packed::new(8, [3, 3, 2, 0], 3, true)),
            GL_UNSIGNED_SHORT_5_6_5 => Self::Packed(Packed::new(16, [5, 6, 5, 0], 3, false)),
            GL_UNSIGNED_SHORT_5_6_5_REV => Self::Packed(Packed::new(16, [5, 6, 5, 0], 3, true)),
            GL_UNSIGNED_SHORT_4_4_4_4 => Self::Packed(Packed::new(16, [4, 4, 4, 4], 4, false)),
            GL_UNSIGNED_SHORT_4_4_4_4_REV => Self::Packed(Packed::new(16, [4, 4, 4, 4], 4, true)),
            GL_UNSIGNED_SHORT_5_5_5_1 => Self::Packed(Packed::new(16, [5, 5, 5, 1], 4, false)),
            GL_UNSIGNED_SHORT_1_5_5_5_REV => Self::Packed(Packed::new(16, [5, 5, 5, 1], 4, true)),
            GL_UNSIGNED_INT_8_8_8_8 => Self::Packed(Packed::new(32, [8, 8, 8, 8], 4, false)),
            GL_UNSIGNED_INT_8_8_8_8_REV => Self::Packed(Packed::new(32, [8, 8, 8, 8], 4, true)),
            GL_UNSIGNED_INT_10_10_10_2 => Self::Packed(Packed::new(32, [10, 10, 10, 2], 4, false)),
            GL_UNSIGNED_INT_2_10_10_10_REV => Self::Packed(Packed::new(32, [10, 10, 10, 2], 4, true)),
            _ => return Err(GlError::InvalidEnum),
        })
    }

    /// Bytes of one element (one component, or one packed pixel); 0 for bitmaps.
    pub fn element_bytes(self) -> usize {
        match self {
            Self::Bitmap => 0,
            Self::UnsignedByte | Self::Byte => 1,
            Self::UnsignedShort | Self::Short => 2,
            Self::UnsignedInt | Self::Int | Self::Float => 4,
            Self::Packed(p) => p.bytes(),
        }
    }
}

/// A validated client (format, type) pair.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct PixelFormat {
    pub format: Format,
    pub ty: Type,
}

impl PixelFormat {
    /// Decodes and checks a pair: unknown values are INVALID_ENUM, as is
    /// GL_BITMAP with anything but an index format; a packed type with a
    /// format of another component count (or a non-colour format) is
    /// INVALID_OPERATION (GL 2.1 §3.6.4).
    pub fn decode(format: u32, ty: u32) -> GlResult<Self> {
        let format = Format::decode(format)?;
        let ty = Type::decode(ty)?;
        match ty {
            Type::Bitmap if !format.is_index() => return Err(GlError::InvalidEnum),
            Type::Packed(p) => {
                let fits = match p.count {
                    3 => format == Format::Rgb,
                    _ => matches!(format, Format::Rgba | Format::Bgra),
                };
                if !fits {
                    return Err(GlError::InvalidOperation);
                }
            }
            _ => {}
        }
        Ok(Self { format, ty })
    }

    /// Elements of one pixel (1 for packed types).
    pub fn elements(&self) -> usize {
        match self.ty {
            Type::Packed(_) => 1,
            _ => self.format.components(),
        }
    }
}

/// Largest image, in pixels, the core converts (a bigger one is
/// GL_OUT_OF_MEMORY): it is converted whole before drawing.
pub const MAX_IMAGE_PIXELS: usize = 1 << 26;

/// Largest client image, in bytes, the C layer copies.
pub const MAX_IMAGE_BYTES: usize = 1 << 31;

/// Where a client image's rows lie in memory, in bytes (bits for bitmaps).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct ImageLayout {
    /// Offset of pixel (0, 0): in bytes, or in bits for bitmaps.
    pub first: usize,
    /// Bytes from one row to the next.
    pub row_stride: usize,
    /// Bytes of one pixel (0 for bitmaps).
    pub pixel_bytes: usize,
    pub width: usize,
    pub height: usize,
    pub bitmap: bool,
}

impl ImageLayout {
    pub fn new(modes: &PixelStoreModes, format: PixelFormat, width: usize, height: usize) -> Self {
        let row_pixels = if modes.row_length > 0 { modes.row_length as usize } else { width };
        let align = modes.alignment.max(1) as usize;
        let skip_pixels = modes.skip_pixels.max(0) as usize;
        let skip_rows = modes.skip_rows.max(0) as usize;
        // Saturating arithmetic: absurd sizes give an absurd length (which the
        // callers refuse), never an overflow.
        if format.ty == Type::Bitmap {
            let row_stride = row_pixels.div_ceil(8 * align).saturating_mul(align);
            let first = skip_rows.saturating_mul(row_stride).saturating_mul(8).saturating_add(skip_pixels);
            return Self { first, row_stride, pixel_bytes: 0, width, height, bitmap: true };
        }
        let size = format.ty.element_bytes();
        let n = format.elements();
        let raw = row_pixels.saturating_mul(n * size);
        let row_stride = if size >= align { raw } else { raw.div_ceil(align).saturating_mul(align) };
        let first = skip_rows.saturating_mul(row_stride).saturating_add(skip_pixels.saturating_mul(n * size));
        Self { first, row_stride, pixel_bytes: n * size, width, height, bitmap: false }
    }

    /// A bitmap layout for glBitmap (one bit per pixel, unpack modes).
    pub fn bitmap(modes: &PixelStoreModes, width: usize, height: usize) -> Self {
        let f = PixelFormat { format: Format::ColorIndex, ty: Type::Bitmap };
        Self::new(modes, f, width, height)
    }

    /// Bytes of client memory the image touches.
    pub fn len(&self) -> usize {
        if self.width == 0 || self.height == 0 {
            return 0;
        }
        if self.bitmap {
            let last_bit = self
                .first
                .saturating_add((self.height - 1).saturating_mul(self.row_stride).saturating_mul(8))
                .saturating_add(self.width - 1);
            return (last_bit / 8).saturating_add(1);
        }
        self.first
            .saturating_add((self.height - 1).saturating_mul(self.row_stride))
            .saturating_add(self.width.saturating_mul(self.pixel_bytes))
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Byte offset of pixel (0, `row`) (non-bitmaps).
    #[inline]
    pub fn row_start(&self, row: usize) -> usize {
        self.first + row * self.row_stride
    }

    /// Byte and bit (0 = most significant) of bitmap pixel (col, row).
    #[inline]
    pub fn bit(&self, col: usize, row: usize, lsb_first: bool) -> (usize, u32) {
        let at = self.first + row * self.row_stride * 8 + col;
        let bit = (at % 8) as u32;
        (at / 8, if lsb_first { bit } else { 7 - bit })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn packed_pairs_need_their_component_count() {
        assert_eq!(PixelFormat::decode(GL_RGBA, GL_UNSIGNED_SHORT_5_6_5), Err(GlError::InvalidOperation));
        assert_eq!(PixelFormat::decode(GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4), Err(GlError::InvalidOperation));
        assert_eq!(PixelFormat::decode(GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE_3_3_2), Err(GlError::InvalidOperation));
        assert_eq!(PixelFormat::decode(GL_RGBA, GL_BITMAP), Err(GlError::InvalidEnum));
        assert_eq!(PixelFormat::decode(0x1234, GL_FLOAT), Err(GlError::InvalidEnum));
        assert!(PixelFormat::decode(GL_BGRA, GL_UNSIGNED_INT_2_10_10_10_REV).is_ok());
        assert!(PixelFormat::decode(GL_STENCIL_INDEX, GL_BITMAP).is_ok());
    }

    #[test]
    fn packed_shifts() {
        let Type::Packed(p) = Type::decode(GL_UNSIGNED_SHORT_5_6_5).unwrap() else { panic!() };
        assert_eq!((p.shift(0), p.shift(1), p.shift(2)), (11, 5, 0));
        let Type::Packed(p) = Type::decode(GL_UNSIGNED_SHORT_1_5_5_5_REV).unwrap() else { panic!() };
        assert_eq!((p.shift(0), p.shift(1), p.shift(2), p.shift(3)), (0, 5, 10, 15));
        let Type::Packed(p) = Type::decode(GL_UNSIGNED_INT_10_10_10_2).unwrap() else { panic!() };
        assert_eq!((p.shift(0), p.shift(3)), (22, 0));
    }

    #[test]
    fn rows_follow_alignment_row_length_and_skips() {
        let mut modes = PixelStoreModes::default();
        let rgb = PixelFormat::decode(GL_RGB, GL_UNSIGNED_BYTE).unwrap();
        let img = ImageLayout::new(&modes, rgb, 3, 2);
        assert_eq!(img.row_stride, 12);
        assert_eq!(img.len(), 12 + 9);
        modes.alignment = 1;
        modes.row_length = 5;
        modes.skip_rows = 1;
        modes.skip_pixels = 2;
        let img = ImageLayout::new(&modes, rgb, 3, 2);
        assert_eq!(img.row_stride, 15);
        assert_eq!(img.first, 15 + 6);
        let bm = ImageLayout::bitmap(&PixelStoreModes::default(), 10, 3);
        assert_eq!(bm.row_stride, 4);
        assert_eq!(bm.len(), 2 * 4 + 2);
        assert_eq!(bm.bit(9, 1, false), (5, 6));
    }
}
