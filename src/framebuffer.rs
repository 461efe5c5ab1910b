//! The framebuffer: the caller's colour buffer plus our depth and stencil.
//!
//! In: fragments that passed every test (from `fragment`), glClear, and
//! glReadPixels requests. Out: bytes in the application's buffer, in the
//! OSMesa layout it asked for (channel order, row length, bottom-up or
//! top-down rows).
//!
//! The colour memory belongs to the application; the C layer wraps it in a
//! [`PixelMemory`] so this module never touches a raw pointer.

use crate::state::Rect;

/// Bytes the framebuffer renders into.
pub trait PixelMemory: Send {
    fn bytes(&self) -> &[u8];
    fn bytes_mut(&mut self) -> &mut [u8];
}

impl PixelMemory for Vec<u8> {
    fn bytes(&self) -> &[u8] {
        self
    }
    fn bytes_mut(&mut self) -> &mut [u8] {
        self
    }
}

/// The colour layouts OSMesa offers with GL_UNSIGNED_BYTE.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum ColorFormat {
    Rgba,
    Bgra,
    Argb,
    Rgb,
    Bgr,
}

impl ColorFormat {
    pub fn bytes_per_pixel(self) -> usize {
        match self {
            Self::Rgba | Self::Bgra | Self::Argb => 4,
            Self::Rgb | Self::Bgr => 3,
        }
    }

    /// Byte offsets of R, G, B and A within a pixel (A is `None` for RGB/BGR).
    pub fn offsets(self) -> ([usize; 3], Option<usize>) {
        match self {
            Self::Rgba => ([0, 1, 2], Some(3)),
            Self::Bgra => ([2, 1, 0], Some(3)),
            Self::Argb => ([1, 2, 3], Some(0)),
            Self::Rgb => ([0, 1, 2], None),
            Self::Bgr => ([2, 1, 0], None),
        }
    }
}

/// How pixel (x, y) maps to a byte offset in the colour memory.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct ColorLayout {
    pub format: ColorFormat,
    pub width: usize,
    pub height: usize,
    /// Pixels per row in memory (OSMESA_ROW_LENGTH; ≥ width).
    pub row_length: usize,
    /// Row 0 of memory is the bottom row (OSMESA_Y_UP, the default).
    pub y_up: bool,
}

impl ColorLayout {
    /// Byte offset of pixel (x, y) in GL window coordinates.
    #[inline]
    pub fn offset(&self, x: usize, y: usize) -> usize {
        let row = if self.y_up { y } else { self.height - 1 - y };
        (row * self.row_length + x) * self.format.bytes_per_pixel()
    }

    /// Bytes the layout needs.
    pub fn required_len(&self) -> usize {
        if self.height == 0 {
            return 0;
        }
        ((self.height - 1) * self.row_length + self.width) * self.format.bytes_per_pixel()
    }
}

/// An RGBA8 pixel in channel order R, G, B, A.
pub type Rgba8 = [u8; 4];

/// Colour, depth and stencil of the current drawable.
pub struct Framebuffer {
    pub width: usize,
    pub height: usize,
    pub layout: ColorLayout,
    color: Box<dyn PixelMemory>,
    /// Depth values scaled to `depth_bits` bits, row-major from the bottom.
    pub depth: Vec<u32>,
    pub depth_bits: u32,
    pub stencil: Vec<u8>,
    pub stencil_bits: u32,
}

impl Framebuffer {
    /// A framebuffer over `color`, or `None` when the memory is too small for the layout.
    pub fn new(color: Box<dyn PixelMemory>, layout: ColorLayout, depth_bits: u32, stencil_bits: u32) -> Option<Self> {
        if color.bytes().len() < layout.required_len() {
            return None;
        }
        let pixels = layout.width * layout.height;
        let depth_max = max_depth_value(depth_bits);
        Some(Self {
            width: layout.width,
            height: layout.height,
            layout,
            color,
            depth: if depth_bits > 0 { vec![depth_max; pixels] } else { Vec::new() },
            depth_bits,
            stencil: if stencil_bits > 0 { vec![0; pixels] } else { Vec::new() },
            stencil_bits,
        })
    }

    /// A framebuffer over memory of its own (tests, benchmarks).
    pub fn owned(format: ColorFormat, width: usize, height: usize, depth_bits: u32, stencil_bits: u32) -> Self {
        let layout = ColorLayout { format, width, height, row_length: width, y_up: true };
        let memory = vec![0u8; layout.required_len()];
        Self::new(Box::new(memory), layout, depth_bits, stencil_bits).expect("memory sized for its layout")
    }

    pub fn color_bytes(&self) -> &[u8] {
        self.color.bytes()
    }

    pub fn color_bytes_mut(&mut self) -> &mut [u8] {
        self.color.bytes_mut()
    }

    /// Changes row length and orientation (OSMesaPixelStore); false if the memory is too small.
    pub fn set_layout(&mut self, layout: ColorLayout) -> bool {
        if self.color.bytes().len() < layout.required_len() {
            return false;
        }
        self.layout = layout;
        true
    }

    pub fn read_rgba(&self, x: usize, y: usize) -> Rgba8 {
        let bytes = self.color.bytes();
        let base = self.layout.offset(x, y);
        let (rgb, a) = self.layout.format.offsets();
        [
            bytes[base + rgb[0]],
            bytes[base + rgb[1]],
            bytes[base + rgb[2]],
            a.map_or(255, |a| bytes[base + a]),
        ]
    }

    /// Largest stored depth value (depth 1.0).
    pub fn depth_max(&self) -> u32 {
        max_depth_value(self.depth_bits)
    }

    /// glClear of the colour buffer inside `rect`, honouring the colour mask.
    pub fn clear_color(&mut self, rect: Rect, value: Rgba8, mask: [bool; 4]) {
        let layout = self.layout;
        let (rgb, a) = layout.format.offsets();
        let mut channels: Vec<(usize, u8)> = Vec::with_capacity(4);
        for c in 0..3 {
            if mask[c] {
                channels.push((rgb[c], value[c]));
            }
        }
        if let (Some(a), true) = (a, mask[3]) {
            channels.push((a, value[3]));
        }
        let bpp = layout.format.bytes_per_pixel();
        let mut pixel = [0u8; 4];
        for &(offset, v) in &channels {
            pixel[offset] = v;
        }
        let full = channels.len() == bpp;
        let bytes = self.color.bytes_mut();
        for y in rect.y..rect.y + rect.height {
            let start = layout.offset(rect.x as usize, y as usize);
            let row = &mut bytes[start..start + rect.width as usize * bpp];
            if full {
                for px in row.chunks_exact_mut(bpp) {
                    px.copy_from_slice(&pixel[..bpp]);
                }
            } else {
                for px in row.chunks_exact_mut(bpp) {
                    for &(offset, v) in &channels {
                        px[offset] = v;
                    }
                }
            }
        }
    }

    pub fn clear_depth(&mut self, rect: Rect, value: u32) {
        if self.depth.is_empty() {
            return;
        }
        for y in rect.y..rect.y + rect.height {
            let start = y as usize * self.width + rect.x as usize;
            self.depth[start..start + rect.width as usize].fill(value);
        }
    }

    pub fn clear_stencil(&mut self, rect: Rect, value: u8, write_mask: u8) {
        if self.stencil.is_empty() {
            return;
        }
        for y in rect.y..rect.y + rect.height {
            let start = y as usize * self.width + rect.x as usize;
            for s in &mut self.stencil[start..start + rect.width as usize] {
                *s = (*s & !write_mask) | (value & write_mask);
            }
        }
    }

    /// The whole framebuffer as a rectangle.
    pub fn bounds(&self) -> Rect {
        Rect { x: 0, y: 0, width: self.width as i32, height: self.height as i32 }
    }
}

/// 2^bits − 1, the stored value of depth 1.0.
pub fn max_depth_value(bits: u32) -> u32 {
    if bits >= 32 {
        u32::MAX
    } else if bits == 0 {
        0
    } else {
        (1u32 << bits) - 1
    }
}

/// Rounds half to even, for |v| < 2^51: adding and removing 1.5·2^52 leaves
/// the rounding to the FPU's default mode (which is to nearest, ties to even).
/// `f64::round_ties_even` compiles to a libm call on baseline x86-64; this is
/// two additions (measured: 27 M of 462 M instructions in the tiny-triangles
/// benchmark were `rintf` before).
#[inline(always)]
pub fn round_half_even(v: f64) -> f64 {
    const MAGIC: f64 = 6755399441055744.0;
    if v.abs() < 2251799813685248.0 {
        (v + MAGIC) - MAGIC
    } else {
        v
    }
}

/// Depth in [0, 1] as a `bits`-bit unsigned normalized integer: the product
/// in f32, rounded half to even, as llvmpipe (docs/MESA-RASTER.md §4).
#[inline]
pub fn quantize_depth(z: f32, bits: u32) -> u32 {
    let max = max_depth_value(bits);
    let z = if z.is_nan() { 0.0 } else { z.clamp(0.0, 1.0) };
    if bits >= 32 {
        return round_half_even(z as f64 * max as f64) as u32;
    }
    (round_half_even((z * max as f32) as f64) as u32).min(max)
}

/// A colour channel in [0, 1] as an 8-bit value: the product in f32, rounded
/// half to even, as llvmpipe (docs/MESA-RASTER.md §3).
#[inline]
pub fn quantize_channel(c: f32) -> u8 {
    let c = if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) };
    round_half_even((c * 255.0) as f64) as u8
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_follow_row_length_and_orientation() {
        let mut layout = ColorLayout { format: ColorFormat::Rgba, width: 4, height: 3, row_length: 6, y_up: true };
        assert_eq!(layout.offset(1, 0), 4);
        assert_eq!(layout.offset(0, 2), 2 * 6 * 4);
        layout.y_up = false;
        assert_eq!(layout.offset(0, 2), 0);
        assert_eq!(layout.required_len(), (2 * 6 + 4) * 4);
    }

    #[test]
    fn clear_honours_rect_and_mask() {
        let mut fb = Framebuffer::owned(ColorFormat::Bgra, 4, 4, 24, 8);
        fb.clear_color(fb.bounds(), [10, 20, 30, 40], [true; 4]);
        assert_eq!(fb.read_rgba(3, 3), [10, 20, 30, 40]);
        assert_eq!(&fb.color_bytes()[0..4], &[30, 20, 10, 40]);
        fb.clear_color(Rect { x: 1, y: 1, width: 2, height: 2 }, [99, 99, 99, 99], [false, true, false, false]);
        assert_eq!(fb.read_rgba(1, 1), [10, 99, 30, 40]);
        assert_eq!(fb.read_rgba(0, 0), [10, 20, 30, 40]);
    }

    #[test]
    fn quantization_rounds_to_nearest_and_tolerates_nan() {
        assert_eq!(quantize_channel(0.5), 128);
        assert_eq!(quantize_channel(1.5 / 255.0), 2);
        assert_eq!(quantize_channel(2.5 / 255.0), 2);
        assert_eq!(quantize_channel(1.5), 255);
        assert_eq!(quantize_channel(f32::NAN), 0);
        assert_eq!(quantize_depth(1.0, 24), 0xff_ffff);
        assert_eq!(quantize_depth(0.5, 16), 32768);
        assert_eq!(quantize_depth(0.75, 24), 0xbf_ffff);
        assert_eq!(quantize_depth(1.0, 32), u32::MAX);
    }
}
