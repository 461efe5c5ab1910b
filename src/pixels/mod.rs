//! Pixel rectangles: glPixelStore, glPixelTransfer, glPixelMap, glPixelZoom,
//! glDrawPixels, glReadPixels, glCopyPixels and glBitmap.
//!
//! In: client images (bytes plus format, type and the unpack modes) or window
//! rectangles. Out: fragments through the per-fragment operations
//! (draw, copy, bitmap), stencil writes, or packed client bytes (read).
//!
//! The stages, one module each: [`format`] validates (format, type) and lays
//! out client memory, [`convert`] turns rows into RGBA groups / depth /
//! indices and back, [`transfer`] applies scale, bias, shift, offset and the
//! pixel maps, [`rect`] turns images and bitmaps into spans. The C layer asks
//! for the byte count a call touches (`*_len`) and hands exactly that slice in.

pub mod convert;
pub mod format;
pub mod rect;
pub mod transfer;

use crate::consts::*;
use crate::context::Context;
use crate::error::{GlError, GlResult};
use crate::framebuffer::Framebuffer;
use crate::state::PixelStoreModes;
pub use format::{Format, ImageLayout, PixelFormat, Type};
use rect::{Image, Pixels};
use transfer::MapId;

/// The buffer glCopyPixels copies.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum CopyType {
    Color,
    Depth,
    Stencil,
}

impl CopyType {
    pub fn decode(raw: u32) -> GlResult<Self> {
        match raw {
            GL_COLOR => Ok(Self::Color),
            GL_DEPTH => Ok(Self::Depth),
            GL_STENCIL => Ok(Self::Stencil),
            _ => Err(GlError::InvalidEnum),
        }
    }
}

/// Width and height as sizes: INVALID_VALUE when negative.
fn sizes(width: i32, height: i32) -> GlResult<(usize, usize)> {
    if width < 0 || height < 0 {
        return Err(GlError::InvalidValue);
    }
    Ok((width as usize, height as usize))
}

/// OUT_OF_MEMORY for images too large to convert whole.
fn check_image_size(w: usize, h: usize) -> GlResult {
    if w.saturating_mul(h) > format::MAX_IMAGE_PIXELS {
        return Err(GlError::OutOfMemory);
    }
    Ok(())
}

/// The framebuffer's colour at (x, y) as floats.
fn read_color(fb: &Framebuffer, x: usize, y: usize) -> [f64; 4] {
    fb.read_rgba(x, y).map(|c| c as f64 / 255.0)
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

    /// glPixelTransfer{i,f}.
    pub fn pixel_transfer(&mut self, pname: u32, value: f64) -> GlResult {
        self.state_change()?;
        self.pixel_transfer.set(pname, value)
    }

    /// glPixelZoom.
    pub fn pixel_zoom(&mut self, x: f32, y: f32) -> GlResult {
        self.state_change()?;
        let finite = |v: f32| if v.is_finite() { v } else { 1.0 };
        self.pixel_transfer.zoom = (finite(x), finite(y));
        Ok(())
    }

    /// glPixelMap{fv,uiv,usv}, the values already as floats (colour maps
    /// normalized by the C layer, index maps as integers).
    pub fn pixel_map(&mut self, map: u32, values: Vec<f32>) -> GlResult {
        self.state_change()?;
        let id = MapId::decode(map)?;
        self.pixel_transfer.set_map(id, values)
    }

    /// The contents of a pixel map (glGetPixelMap*).
    pub fn get_pixel_map(&self, map: u32) -> GlResult<(Vec<f32>, bool)> {
        self.require_outside_begin_end()?;
        let id = MapId::decode(map)?;
        Ok((self.pixel_transfer.map(id).to_vec(), id.holds_indices()))
    }

    /// Bytes of client memory an image of this format and size occupies
    /// under `modes` (0 for an empty image).
    pub fn image_len(modes: &PixelStoreModes, format: PixelFormat, width: i32, height: i32) -> usize {
        if width <= 0 || height <= 0 {
            return 0;
        }
        ImageLayout::new(modes, format, width as usize, height as usize).len()
    }

    /// Checks a glDrawPixels / glReadPixels request against the framebuffer:
    /// depth and stencil formats need their buffer (INVALID_OPERATION).
    /// Reading colour with glReadBuffer(GL_NONE) is INVALID_OPERATION (as Mesa).
    fn check_read_buffer(&self, format: Format) -> GlResult {
        let color = !matches!(format, Format::DepthComponent | Format::StencilIndex);
        if color && self.fragment.read_buffer == crate::consts::GL_NONE {
            return Err(GlError::InvalidOperation);
        }
        Ok(())
    }

    fn check_buffers(&self, format: Format) -> GlResult {
        let (depth, stencil) = self.framebuffer.shape().map_or((self.visual.depth_bits, self.visual.stencil_bits), |fb| (fb.depth_bits, fb.stencil_bits));
        match format {
            Format::DepthComponent if depth == 0 => Err(GlError::InvalidOperation),
            Format::StencilIndex if stencil == 0 => Err(GlError::InvalidOperation),
            _ => Ok(()),
        }
    }

    /// glDrawPixels from `bytes`, laid out under `modes` (the unpack modes
    /// when the command was issued; display lists keep their own copy).
    pub fn draw_pixels(&mut self, width: i32, height: i32, format: u32, ty: u32, bytes: &[u8], modes: &PixelStoreModes) -> GlResult {
        self.framebuffer_access()?;
        let (w, h) = sizes(width, height)?;
        let f = PixelFormat::decode(format, ty)?;
        self.check_buffers(f.format)?;
        if !self.render_mode_draws() {
            self.feedback_pixels(crate::feedback::PixelToken::DrawPixels);
            return Ok(());
        }
        let layout = ImageLayout::new(modes, f, w, h);
        if layout.is_empty() || !self.raster_pos.valid || self.framebuffer.shape().is_none() {
            return Ok(());
        }
        if bytes.len() < layout.len() {
            return Err(GlError::InvalidOperation);
        }
        check_image_size(w, h)?;
        let t = &self.pixel_transfer;
        let pixels = match f.format {
            Format::DepthComponent => {
                let mut all = Vec::with_capacity(w * h);
                let mut row = Vec::new();
                for r in 0..h {
                    convert::unpack_depth_row(bytes, &layout, f.ty, modes.swap_bytes, r, &mut row);
                    all.extend_from_slice(&row);
                }
                t.depth(&mut all);
                Pixels::Depth(all)
            }
            Format::StencilIndex => {
                let mut all = Vec::with_capacity(w * h);
                let mut row = Vec::new();
                for r in 0..h {
                    convert::unpack_index_row(bytes, &layout, f.ty, modes.swap_bytes, modes.lsb_first, r, &mut row);
                    all.extend(row.iter().map(|&i| t.stencil(i)));
                }
                self.write_stencil_image(w, h, &all, None);
                return Ok(());
            }
            Format::ColorIndex => {
                let mut all = Vec::with_capacity(w * h);
                let mut row = Vec::new();
                for r in 0..h {
                    convert::unpack_index_row(bytes, &layout, f.ty, modes.swap_bytes, modes.lsb_first, r, &mut row);
                    all.extend(row.iter().map(|&i| t.index_to_rgba(t.shift_offset(i))));
                }
                Pixels::Color(all)
            }
            _ => {
                let mut all = Vec::with_capacity(w * h);
                let mut row = Vec::new();
                for r in 0..h {
                    convert::unpack_color_row(bytes, &layout, f, modes.swap_bytes, r, &mut row);
                    all.extend_from_slice(&row);
                }
                t.rgba(&mut all);
                Pixels::Color(all)
            }
        };
        self.draw_image(&Image { width: w, height: h, pixels, present: None });
        Ok(())
    }

    /// Draws a converted image at the raster position.
    fn draw_image(&mut self, image: &Image) {
        let ops = self.pixel_fragment_ops();
        let bounds = self.fragment_bounds();
        let rp = self.raster_pos;
        let zoom = self.pixel_transfer.zoom;
        let texturing = crate::texture::Texturing::for_raster_pos(&self.texture, &rp);
        if let Some(fb) = self.framebuffer.get() {
            rect::draw_image(fb, ops, texturing, bounds, &rp, zoom, image);
        }
    }

    /// The per-fragment operations of pixel rectangles and bitmaps: those of
    /// any draw, without the stages that need a primitive's interpolated
    /// attributes (per-fragment lighting; texturing is off for them).
    fn pixel_fragment_ops(&self) -> crate::fragment::FragmentOps {
        crate::fragment::FragmentOps { phong: None, ..self.fragment_ops() }
    }

    fn write_stencil_image(&mut self, w: usize, h: usize, values: &[i64], present: Option<&[bool]>) {
        let bounds = self.fragment_bounds();
        let rp = self.raster_pos;
        let zoom = self.pixel_transfer.zoom;
        let write_mask = self.fragment.stencil.write_mask as u8;
        if let Some(fb) = self.framebuffer.get() {
            rect::draw_stencil(fb, bounds, &rp, zoom, w, h, values, present, write_mask);
        }
    }

    /// Bytes of client memory glReadPixels would touch (pack modes).
    pub fn read_pixels_len(&self, width: i32, height: i32, format: PixelFormat) -> usize {
        Self::image_len(&self.pixel_store.pack, format, width, height)
    }

    /// glReadPixels into `out` (at least `read_pixels_len` bytes). Pixels
    /// outside the framebuffer leave their bytes untouched.
    #[expect(clippy::too_many_arguments, reason = "GL's own parameter list plus the image it works on")]
    pub fn read_pixels(&mut self, x: i32, y: i32, width: i32, height: i32, format: u32, ty: u32, out: &mut [u8]) -> GlResult {
        self.framebuffer_access()?;
        let (w, h) = sizes(width, height)?;
        let f = PixelFormat::decode(format, ty)?;
        if f.format == Format::ColorIndex {
            return Err(GlError::InvalidOperation);
        }
        self.check_buffers(f.format)?;
        self.check_read_buffer(f.format)?;
        let modes = self.pixel_store.pack;
        let layout = ImageLayout::new(&modes, f, w, h);
        let Some(fb) = self.framebuffer.get() else { return Ok(()) };
        if layout.is_empty() {
            return Ok(());
        }
        if out.len() < layout.len() {
            return Err(GlError::InvalidOperation);
        }
        let t = &self.pixel_transfer;
        let mut inside = vec![false; w];
        let mut colors = vec![[0.0f64; 4]; w];
        let mut depths = vec![0.0f64; w];
        let mut indices = vec![0i64; w];
        let depth_max = fb.depth_max() as f64;
        let (ds, db) = (t.scale[4] as f64, t.bias[4] as f64);
        for row in 0..h {
            let fy = y as i64 + row as i64;
            let row_inside = fy >= 0 && fy < fb.height as i64;
            for (col, slot) in inside.iter_mut().enumerate() {
                let fx = x as i64 + col as i64;
                *slot = row_inside && fx >= 0 && fx < fb.width as i64;
            }
            if !row_inside {
                continue;
            }
            let fy = fy as usize;
            let fx = |col: usize| (x as i64 + col as i64) as usize;
            match f.format {
                Format::DepthComponent => {
                    for col in (0..w).filter(|&c| inside[c]) {
                        let d = fb.depth[fy * fb.width + fx(col)] as f64 / depth_max;
                        depths[col] = (d * ds + db).clamp(0.0, 1.0);
                    }
                    convert::pack_depth_row(out, &layout, f.ty, modes.swap_bytes, row, &depths, &inside);
                }
                Format::StencilIndex => {
                    for col in (0..w).filter(|&c| inside[c]) {
                        indices[col] = t.stencil(fb.stencil[fy * fb.width + fx(col)] as i64);
                    }
                    convert::pack_index_row(out, &layout, f.ty, modes.swap_bytes, modes.lsb_first, row, &indices, &inside);
                }
                _ => {
                    for col in (0..w).filter(|&c| inside[c]) {
                        colors[col] = read_color(fb, fx(col), fy);
                    }
                    t.rgba(&mut colors);
                    convert::pack_color_row(out, &layout, f, modes.swap_bytes, row, &colors, &inside);
                }
            }
        }
        Ok(())
    }

    /// glCopyPixels: the source rectangle read as glReadPixels would (pixel
    /// transfer applied once), then drawn at the raster position like
    /// glDrawPixels. Source pixels outside the framebuffer draw nothing.
    pub fn copy_pixels(&mut self, x: i32, y: i32, width: i32, height: i32, ty: u32) -> GlResult {
        self.framebuffer_access()?;
        let (w, h) = sizes(width, height)?;
        let ty = CopyType::decode(ty)?;
        let format = match ty {
            CopyType::Color => Format::Rgba,
            CopyType::Depth => Format::DepthComponent,
            CopyType::Stencil => Format::StencilIndex,
        };
        self.check_buffers(format)?;
        self.check_read_buffer(format)?;
        if !self.render_mode_draws() {
            self.feedback_pixels(crate::feedback::PixelToken::CopyPixels);
            return Ok(());
        }
        if w == 0 || h == 0 || !self.raster_pos.valid {
            return Ok(());
        }
        check_image_size(w, h)?;
        let Some(fb) = self.framebuffer.get() else { return Ok(()) };
        let t = &self.pixel_transfer;
        let mut present = Vec::with_capacity(w * h);
        let mut colors = Vec::new();
        let mut depths = Vec::new();
        let mut indices = Vec::new();
        let depth_max = fb.depth_max() as f64;
        for row in 0..h {
            let fy = y as i64 + row as i64;
            for col in 0..w {
                let fx = x as i64 + col as i64;
                let inside = fy >= 0 && fy < fb.height as i64 && fx >= 0 && fx < fb.width as i64;
                present.push(inside);
                let (fx, fy) = (fx.max(0) as usize, fy.max(0) as usize);
                match ty {
                    CopyType::Color => colors.push(if inside { read_color(fb, fx, fy) } else { [0.0; 4] }),
                    CopyType::Depth => depths.push(if inside { fb.depth[fy * fb.width + fx] as f64 / depth_max } else { 0.0 }),
                    CopyType::Stencil => indices.push(if inside { t.stencil(fb.stencil[fy * fb.width + fx] as i64) } else { 0 }),
                }
            }
        }
        let all_present = present.iter().all(|&p| p);
        let present = (!all_present).then_some(present);
        match ty {
            CopyType::Color => {
                t.rgba(&mut colors);
                self.draw_image(&Image { width: w, height: h, pixels: Pixels::Color(colors), present });
            }
            CopyType::Depth => {
                t.depth(&mut depths);
                self.draw_image(&Image { width: w, height: h, pixels: Pixels::Depth(depths), present });
            }
            CopyType::Stencil => self.write_stencil_image(w, h, &indices, present.as_deref()),
        }
        Ok(())
    }

    /// Bytes glBitmap reads for a `width` × `height` bitmap under `modes`.
    pub fn bitmap_len(modes: &PixelStoreModes, width: i32, height: i32) -> usize {
        if width <= 0 || height <= 0 {
            return 0;
        }
        ImageLayout::bitmap(modes, width as usize, height as usize).len()
    }

    /// glBitmap: the set bits drawn with the raster colour, the lower-left
    /// corner at floor(raster − origin + 10⁻⁴) (measured on Mesa, see
    /// `rect`), then the raster position moves by (xmove, ymove). `bytes`
    /// `None` (a null pointer) only moves. An invalid raster position draws
    /// and moves nothing.
    pub fn bitmap(&mut self, width: i32, height: i32, orig: (f32, f32), moves: (f32, f32), bytes: Option<&[u8]>, modes: &PixelStoreModes) -> GlResult {
        self.framebuffer_access()?;
        let (w, h) = sizes(width, height)?;
        if !self.raster_pos.valid {
            return Ok(());
        }
        self.feedback_pixels(crate::feedback::PixelToken::Bitmap);
        if let (Some(bytes), true) = (bytes, w > 0 && h > 0 && self.render_mode_draws()) {
            let layout = ImageLayout::bitmap(modes, w, h);
            if bytes.len() < layout.len() {
                return Err(GlError::InvalidOperation);
            }
            check_image_size(w, h)?;
            let mut bits = Vec::with_capacity(w * h);
            for row in 0..h {
                for col in 0..w {
                    let (byte, bit) = layout.bit(col, row, modes.lsb_first);
                    bits.push((bytes[byte] >> bit) & 1 == 1);
                }
            }
            const EPSILON: f32 = 1e-4;
            let rp = self.raster_pos;
            let corner = |p: f32, o: f32| ((p - o + EPSILON).floor() as i64).clamp(-(1 << 40), 1 << 40);
            let origin = (corner(rp.window.x, orig.0), corner(rp.window.y, orig.1));
            let ops = self.pixel_fragment_ops();
            let bounds = self.fragment_bounds();
            let texturing = crate::texture::Texturing::for_raster_pos(&self.texture, &rp);
            if let Some(fb) = self.framebuffer.get() {
                rect::draw_bitmap(fb, ops, texturing, bounds, &rp, origin, w, h, &bits);
            }
        }
        let finite = |v: f32| if v.is_finite() { v } else { 0.0 };
        self.raster_pos.window.x = finite(self.raster_pos.window.x + moves.0);
        self.raster_pos.window.y = finite(self.raster_pos.window.y + moves.1);
        Ok(())
    }
}

mod queries {
    use crate::consts::*;
    use crate::context::Context;
    use crate::query::Value;

    use super::transfer::{scale_bias_slot, MapId};

    /// GL 2.1's GL_CURRENT_RASTER_SECONDARY_COLOR (not in the GL 1.4 headers).
    pub const GL_CURRENT_RASTER_SECONDARY_COLOR: u32 = 0x845F;

    impl Context {
        /// The pnames of the raster position and the pixel transfer state.
        pub fn query_pixels(&self, pname: u32) -> Option<Value> {
            let rp = &self.raster_pos;
            let t = &self.pixel_transfer;
            let floats = |v: &[f32]| Value::Floats(v.iter().map(|&x| x as f64).collect());
            let colors = |v: &[f32]| Value::Normalized(v.iter().map(|&x| x as f64).collect());
            Some(match pname {
                GL_CURRENT_RASTER_POSITION => floats(&rp.window.to_array()),
                GL_CURRENT_RASTER_POSITION_VALID => Value::Bools(vec![rp.valid]),
                GL_CURRENT_RASTER_COLOR => colors(&rp.color.to_array()),
                GL_CURRENT_RASTER_SECONDARY_COLOR => colors(&rp.secondary_color.to_array()),
                GL_CURRENT_RASTER_TEXTURE_COORDS => floats(&rp.tex_coords[self.texture.active_unit].to_array()),
                GL_CURRENT_RASTER_DISTANCE => floats(&[rp.distance]),
                GL_CURRENT_RASTER_INDEX => floats(&[rp.index]),
                GL_ZOOM_X => floats(&[t.zoom.0]),
                GL_ZOOM_Y => floats(&[t.zoom.1]),
                GL_MAP_COLOR => Value::Bools(vec![t.map_color]),
                GL_MAP_STENCIL => Value::Bools(vec![t.map_stencil]),
                GL_INDEX_SHIFT => Value::Ints(vec![t.index_shift as i64]),
                GL_INDEX_OFFSET => Value::Ints(vec![t.index_offset as i64]),
                GL_PIXEL_MAP_I_TO_I_SIZE..=GL_PIXEL_MAP_A_TO_A_SIZE => {
                    let id = MapId::ALL[(pname - GL_PIXEL_MAP_I_TO_I_SIZE) as usize];
                    Value::Ints(vec![t.map(id).len() as i64])
                }
                _ => {
                    let (k, scale) = scale_bias_slot(pname)?;
                    floats(&[if scale { t.scale[k] } else { t.bias[k] }])
                }
            })
        }
    }
}
