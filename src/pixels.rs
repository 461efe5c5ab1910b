//! Pixel rectangles: glPixelStore and glReadPixels.
//!
//! In: a window rectangle and a client format/type with the pack modes. Out:
//! the bytes the client memory receives. The C layer asks [`Context::read_pixels_len`]
//! how many bytes a call touches and hands exactly that slice in.

use crate::consts::*;
use crate::context::Context;
use crate::error::{GlError, GlResult};
use crate::state::PixelStoreModes;

/// A client pixel format/type pair glReadPixels accepts so far.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum ReadFormat {
    RgbaU8,
    RgbU8,
    DepthU32,
    DepthU16,
    DepthF32,
}

impl ReadFormat {
    /// Decodes (format, type): INVALID_ENUM for unknown values.
    pub fn decode(format: u32, ty: u32) -> GlResult<Self> {
        match (format, ty) {
            (GL_RGBA, GL_UNSIGNED_BYTE) => Ok(Self::RgbaU8),
            (GL_RGB, GL_UNSIGNED_BYTE) => Ok(Self::RgbU8),
            (GL_DEPTH_COMPONENT, GL_UNSIGNED_INT) => Ok(Self::DepthU32),
            (GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT) => Ok(Self::DepthU16),
            (GL_DEPTH_COMPONENT, GL_FLOAT) => Ok(Self::DepthF32),
            _ => Err(GlError::InvalidEnum),
        }
    }

    fn bytes_per_pixel(self) -> usize {
        match self {
            Self::RgbaU8 | Self::DepthU32 | Self::DepthF32 => 4,
            Self::RgbU8 => 3,
            Self::DepthU16 => 2,
        }
    }

    fn component_size(self) -> usize {
        match self {
            Self::RgbaU8 | Self::RgbU8 => 1,
            Self::DepthU16 => 2,
            Self::DepthU32 | Self::DepthF32 => 4,
        }
    }
}

/// Where row `r` and the first pixel of a packed image start, in bytes.
#[derive(Copy, Clone, Debug)]
struct PackedImage {
    row_stride: usize,
    first: usize,
    row_bytes: usize,
    rows: usize,
}

impl PackedImage {
    fn new(modes: &PixelStoreModes, format: ReadFormat, width: usize, height: usize) -> Self {
        let bpp = format.bytes_per_pixel();
        let row_pixels = if modes.row_length > 0 { modes.row_length as usize } else { width };
        let align = modes.alignment.max(1) as usize;
        let raw = row_pixels * bpp;
        let row_stride = if format.component_size() >= align { raw } else { raw.div_ceil(align) * align };
        let first = modes.skip_rows.max(0) as usize * row_stride + modes.skip_pixels.max(0) as usize * bpp;
        Self { row_stride, first, row_bytes: width * bpp, rows: height }
    }

    fn len(&self) -> usize {
        if self.rows == 0 || self.row_bytes == 0 {
            return 0;
        }
        self.first + (self.rows - 1) * self.row_stride + self.row_bytes
    }
}

impl Context {
    /// glPixelStore{i,f}.
    pub fn pixel_store(&mut self, pname: u32, value: f64) -> GlResult {
        self.state_change()?;
        let (modes, name) = match pname {
            GL_PACK_SWAP_BYTES | GL_PACK_LSB_FIRST | GL_PACK_ROW_LENGTH | GL_PACK_IMAGE_HEIGHT
            | GL_PACK_SKIP_ROWS | GL_PACK_SKIP_PIXELS | GL_PACK_SKIP_IMAGES | GL_PACK_ALIGNMENT => {
                (&mut self.pixel_store.pack, pname)
            }
            GL_UNPACK_SWAP_BYTES | GL_UNPACK_LSB_FIRST | GL_UNPACK_ROW_LENGTH | GL_UNPACK_IMAGE_HEIGHT
            | GL_UNPACK_SKIP_ROWS | GL_UNPACK_SKIP_PIXELS | GL_UNPACK_SKIP_IMAGES | GL_UNPACK_ALIGNMENT => {
                (&mut self.pixel_store.unpack, pname)
            }
            _ => return Err(GlError::InvalidEnum),
        };
        if value.is_nan() {
            return Err(GlError::InvalidValue);
        }
        let int = value.round().clamp(i32::MIN as f64, i32::MAX as f64) as i32;
        let flag = value != 0.0;
        match name {
            GL_PACK_SWAP_BYTES | GL_UNPACK_SWAP_BYTES => modes.swap_bytes = flag,
            GL_PACK_LSB_FIRST | GL_UNPACK_LSB_FIRST => modes.lsb_first = flag,
            GL_PACK_ALIGNMENT | GL_UNPACK_ALIGNMENT => {
                if ![1, 2, 4, 8].contains(&int) {
                    return Err(GlError::InvalidValue);
                }
                modes.alignment = int;
            }
            _ => {
                if int < 0 {
                    return Err(GlError::InvalidValue);
                }
                match name {
                    GL_PACK_ROW_LENGTH | GL_UNPACK_ROW_LENGTH => modes.row_length = int,
                    GL_PACK_IMAGE_HEIGHT | GL_UNPACK_IMAGE_HEIGHT => modes.image_height = int,
                    GL_PACK_SKIP_ROWS | GL_UNPACK_SKIP_ROWS => modes.skip_rows = int,
                    GL_PACK_SKIP_PIXELS | GL_UNPACK_SKIP_PIXELS => modes.skip_pixels = int,
                    _ => modes.skip_images = int,
                }
            }
        }
        Ok(())
    }

    /// Bytes of client memory glReadPixels would touch.
    pub fn read_pixels_len(&self, width: i32, height: i32, format: ReadFormat) -> usize {
        if width <= 0 || height <= 0 {
            return 0;
        }
        PackedImage::new(&self.pixel_store.pack, format, width as usize, height as usize).len()
    }

    /// glReadPixels into `out` (exactly `read_pixels_len` bytes). Pixels
    /// outside the framebuffer leave their bytes untouched.
    pub fn read_pixels(&mut self, x: i32, y: i32, width: i32, height: i32, format: ReadFormat, out: &mut [u8]) -> GlResult {
        self.state_change()?;
        if width < 0 || height < 0 {
            return Err(GlError::InvalidValue);
        }
        let Some(fb) = self.framebuffer.as_ref() else { return Ok(()) };
        let is_depth = matches!(format, ReadFormat::DepthU32 | ReadFormat::DepthU16 | ReadFormat::DepthF32);
        if is_depth && fb.depth_bits == 0 {
            return Err(GlError::InvalidOperation);
        }
        let image = PackedImage::new(&self.pixel_store.pack, format, width as usize, height as usize);
        if out.len() < image.len() {
            return Err(GlError::InvalidOperation);
        }
        let bpp = format.bytes_per_pixel();
        let depth_max = fb.depth_max() as f64;
        for row in 0..height as i64 {
            let fy = y as i64 + row;
            if fy < 0 || fy >= fb.height as i64 {
                continue;
            }
            for col in 0..width as i64 {
                let fx = x as i64 + col;
                if fx < 0 || fx >= fb.width as i64 {
                    continue;
                }
                let at = image.first + row as usize * image.row_stride + col as usize * bpp;
                let dst = &mut out[at..at + bpp];
                let (fx, fy) = (fx as usize, fy as usize);
                match format {
                    ReadFormat::RgbaU8 => dst.copy_from_slice(&fb.read_rgba(fx, fy)),
                    ReadFormat::RgbU8 => dst.copy_from_slice(&fb.read_rgba(fx, fy)[..3]),
                    ReadFormat::DepthU32 | ReadFormat::DepthU16 | ReadFormat::DepthF32 => {
                        let d = fb.depth[fy * fb.width + fx] as f64 / depth_max;
                        match format {
                            ReadFormat::DepthU32 => dst.copy_from_slice(&((d * u32::MAX as f64).round() as u32).to_ne_bytes()),
                            ReadFormat::DepthU16 => dst.copy_from_slice(&((d * 65535.0).round() as u16).to_ne_bytes()),
                            _ => dst.copy_from_slice(&(d as f32).to_ne_bytes()),
                        }
                    }
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn packed_rows_follow_alignment_and_row_length() {
        let mut modes = PixelStoreModes::default();
        let img = PackedImage::new(&modes, ReadFormat::RgbU8, 3, 2);
        assert_eq!(img.row_stride, 12); // 9 bytes padded to 4
        assert_eq!(img.len(), 12 + 9);
        modes.alignment = 1;
        modes.row_length = 5;
        let img = PackedImage::new(&modes, ReadFormat::RgbU8, 3, 2);
        assert_eq!(img.row_stride, 15);
        modes.skip_rows = 1;
        modes.skip_pixels = 2;
        let img = PackedImage::new(&modes, ReadFormat::RgbU8, 3, 2);
        assert_eq!(img.first, 15 + 6);
    }
}
