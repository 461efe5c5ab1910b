//! Specifying texture images: glTexImage1D/2D/3D (and their proxies).
//!
//! In: a client image (bytes, format, type, the unpack modes of the call) or
//! none (a null pointer: the contents are undefined, we store zeros). Out: a
//! [`TexImage`] in the bound object's level, or the proxy's level state.
//!
//! The pixels take the path of glDrawPixels up to the final clamp (GL 1.4
//! §3.8.1): unpack (`pixels::convert`), then scale, bias and the colour maps
//! (`pixels::transfer`); colour indices go through the I_TO_* maps. Then each
//! group becomes a texel of the internal format (`image::InternalFormat`).

use crate::consts::*;
use crate::context::Context;
use crate::error::{GlError, GlResult};
use crate::pixels::{convert, Format, ImageLayout, PixelFormat};
use crate::state::texture::{TextureObject, TextureTarget, MAX_3D_TEXTURE_LEVELS, MAX_TEXTURE_LEVELS};
use crate::state::PixelStoreModes;

use super::image::{InternalFormat, TexImage};

/// Where a glTexImage call puts its image.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct ImageTarget {
    pub target: TextureTarget,
    /// The cube map face (0 = +X ... 5 = −Z), 0 otherwise.
    pub face: usize,
    pub proxy: bool,
}

impl ImageTarget {
    /// The targets of glTexImage{dims}D (INVALID_ENUM for others).
    pub fn decode(raw: u32, dims: usize) -> GlResult<Self> {
        let t = |target, face, proxy| Ok(Self { target, face, proxy });
        match (dims, raw) {
            (1, GL_TEXTURE_1D) => t(TextureTarget::Tex1D, 0, false),
            (1, GL_PROXY_TEXTURE_1D) => t(TextureTarget::Tex1D, 0, true),
            (2, GL_TEXTURE_2D) => t(TextureTarget::Tex2D, 0, false),
            (2, GL_PROXY_TEXTURE_2D) => t(TextureTarget::Tex2D, 0, true),
            (2, GL_PROXY_TEXTURE_CUBE_MAP) => t(TextureTarget::CubeMap, 0, true),
            (2, GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) => {
                t(TextureTarget::CubeMap, (raw - GL_TEXTURE_CUBE_MAP_POSITIVE_X) as usize, false)
            }
            (3, GL_TEXTURE_3D) => t(TextureTarget::Tex3D, 0, false),
            (3, GL_PROXY_TEXTURE_3D) => t(TextureTarget::Tex3D, 0, true),
            _ => Err(GlError::InvalidEnum),
        }
    }

    /// Whether `raw` is a proxy target (glTexImage with one executes at
    /// once, even while a display list is compiled: GL 1.4 §5.4).
    pub fn is_proxy(raw: u32) -> bool {
        matches!(raw, GL_PROXY_TEXTURE_1D | GL_PROXY_TEXTURE_2D | GL_PROXY_TEXTURE_3D | GL_PROXY_TEXTURE_CUBE_MAP)
    }
}

/// The arguments of glTexImage{1,2,3}D (1D: height = depth = 1; 2D: depth = 1).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct TexImageArgs {
    pub dims: usize,
    pub target: u32,
    pub level: i32,
    pub internal_format: i32,
    pub width: i32,
    pub height: i32,
    pub depth: i32,
    pub border: i32,
    pub format: u32,
    pub ty: u32,
}

/// A validated client image format for texture images: colour formats and
/// colour indices (GL_BITMAP too, as Mesa accepts), never depth or stencil
/// (INVALID_OPERATION, as Mesa: a depth image needs a depth internal format,
/// which fixedgl does not offer).
pub fn texture_pixel_format(format: u32, ty: u32) -> GlResult<PixelFormat> {
    let f = PixelFormat::decode(format, ty)?;
    match f.format {
        Format::StencilIndex | Format::DepthComponent => Err(GlError::InvalidOperation),
        _ => Ok(f),
    }
}

/// Bytes of client memory a `width × height × depth` image occupies under
/// `modes` (images follow each other IMAGE_HEIGHT rows apart, after
/// SKIP_IMAGES of them, for 3D images).
pub fn image_bytes(modes: &PixelStoreModes, f: PixelFormat, dims: usize, width: i32, height: i32, depth: i32) -> usize {
    if width <= 0 || height <= 0 || depth <= 0 {
        return 0;
    }
    let (layout, image_stride, first) = layout_3d(modes, f, dims, width as usize, height as usize);
    let last = layout.len();
    first.saturating_add(image_stride.saturating_mul(depth as usize - 1)).saturating_add(last)
}

/// The 2D layout of one slice, the stride between slices and the offset of
/// the first slice (0 for 1D and 2D images).
pub(crate) fn layout_3d(modes: &PixelStoreModes, f: PixelFormat, dims: usize, width: usize, height: usize) -> (ImageLayout, usize, usize) {
    let layout = ImageLayout::new(modes, f, width, height);
    if dims < 3 {
        return (layout, 0, 0);
    }
    let rows = if modes.image_height > 0 { modes.image_height as usize } else { height };
    let stride = rows.saturating_mul(layout.row_stride);
    (layout, stride, (modes.skip_images.max(0) as usize).saturating_mul(stride))
}

/// Largest number of texels one image may have (larger ones are OUT_OF_MEMORY,
/// and a proxy of more answers 0).
/// llvmpipe refuses resources over 1 GiB: 2²⁸ RGBA8 texels (a 16384² image).
pub const MAX_TEXELS: usize = 1 << 28;

/// Checks one dimension of a level's image: `size − 2·border` a power of
/// two (GL 1.x) no larger than the level's maximum. A negative size is
/// INVALID_VALUE; `Ok(false)` when the size is not a power of two or too
/// large for the level: INVALID_VALUE for an image, while a proxy answers
/// 0 without an error (Mesa's reading of §3.8.1, for implementations
/// without non-power-of-two textures).
fn check_dimension(size: i32, border: i32, level: i32, max_levels: usize) -> GlResult<bool> {
    let inner = size - 2 * border;
    if size < 0 || inner < 0 {
        return Err(GlError::InvalidValue);
    }
    if inner != 0 && !(inner as u32).is_power_of_two() {
        return Ok(false);
    }
    let max = (1i64 << (max_levels - 1)) >> level;
    Ok(inner as i64 <= max)
}

impl Context {
    /// glTexImage{1,2,3}D. `pixels` is the client image (`None`: a null
    /// pointer), at least [`image_bytes`] long.
    pub fn tex_image(&mut self, a: &TexImageArgs, pixels: Option<&[u8]>, modes: &PixelStoreModes) -> GlResult {
        self.specify_image(a, |c, image, f| {
            if let Some(bytes) = pixels {
                if bytes.len() < image_bytes(modes, f, a.dims, image.width as i32, image.height as i32, image.depth as i32) {
                    return Err(GlError::InvalidOperation);
                }
                c.unpack_texels(bytes, modes, f, a.dims, image, (0, 0, 0), (image.width, image.height, image.depth));
            }
            Ok(())
        })
    }

    /// The checks and the storing of glTexImage and glCopyTexImage; `fill`
    /// writes the texels of the new (zeroed) image.
    fn specify_image(&mut self, a: &TexImageArgs, fill: impl FnOnce(&Context, &mut TexImage, PixelFormat) -> GlResult) -> GlResult {
        self.require_outside_begin_end()?;
        let target = ImageTarget::decode(a.target, a.dims)?;
        let max_levels = if target.target == TextureTarget::Tex3D { MAX_3D_TEXTURE_LEVELS } else { MAX_TEXTURE_LEVELS };
        if a.level < 0 || a.level as usize >= max_levels {
            return Err(GlError::InvalidValue);
        }
        let internal = InternalFormat::decode(a.internal_format)?;
        let f = texture_pixel_format(a.format, a.ty)?;
        if a.border != 0 && a.border != 1 {
            return Err(GlError::InvalidValue);
        }
        let (w, h, d) = match a.dims {
            1 => (a.width, 1 + 2 * a.border, 1 + 2 * a.border),
            2 => (a.width, a.height, 1 + 2 * a.border),
            _ => (a.width, a.height, a.depth),
        };
        let mut fits = check_dimension(w, a.border, a.level, max_levels)?;
        if a.dims >= 2 {
            fits &= check_dimension(h, a.border, a.level, max_levels)?;
        }
        if a.dims == 3 {
            fits &= check_dimension(d, a.border, a.level, max_levels)?;
        }
        if target.target == TextureTarget::CubeMap && w != h {
            // A proxy only answers that it is unsupported (Mesa).
            if !target.proxy {
                return Err(GlError::InvalidValue);
            }
            fits = false;
        }
        // 1D and 2D images have one row / slice; their border is in width (and height).
        let (w, h, d) = match a.dims {
            1 => (w as usize, 1, 1),
            2 => (w as usize, h as usize, 1),
            _ => (w as usize, h as usize, d as usize),
        };
        let texels = w.saturating_mul(h).saturating_mul(d);
        // The limit applies to the image without its border (Mesa hands
        // llvmpipe border-less resources: a 16386² bordered proxy is supported).
        let b2 = 2 * a.border as usize;
        let inner = |n: usize, k: usize| if a.dims > k { n - b2 } else { n };
        let inner_texels = inner(w, 0).saturating_mul(inner(h, 1)).saturating_mul(inner(d, 2));
        if target.proxy {
            self.flush_vertices();
            let image = (fits && inner_texels <= MAX_TEXELS).then(|| {
                let (internal_format, base, border) = (internal.reported(), internal.base, a.border as usize);
                TexImage { width: w, height: h, depth: d, border, internal_format, base, texels: Default::default(), wide: Vec::new(), quads: Default::default() }
            });
            self.set_proxy_level(target.target, a.level as usize, image);
            return Ok(());
        }
        if !fits {
            return Err(GlError::InvalidValue);
        }
        if inner_texels > MAX_TEXELS || texels > 2 * MAX_TEXELS {
            return Err(GlError::OutOfMemory);
        }
        // Deferred drawing first: a copy reads what was drawn before it.
        self.flush_vertices();
        let mut image = TexImage::filled(w, h, d, a.border as usize, &internal, [0.0; 4]);
        fill(self, &mut image, f)?;
        self.store_level(target, a.level as usize, image);
        Ok(())
    }

    /// Unpacks a `size` client image (pixel transfer applied) into `image`
    /// at `offset` (x, y, z of the stored array, border included).
    #[expect(clippy::too_many_arguments, reason = "the image, its client layout and the region")]
    pub(crate) fn unpack_texels(
        &self,
        bytes: &[u8],
        modes: &PixelStoreModes,
        f: PixelFormat,
        dims: usize,
        image: &mut TexImage,
        offset: (usize, usize, usize),
        size: (usize, usize, usize),
    ) {
        let (w, h, d) = size;
        let format = image.format();
        let (layout, image_stride, first) = layout_3d(modes, f, dims, w, h);
        let t = &self.pixel_transfer;
        // Decided once per image: unsigned bytes into a format of 8-bit
        // components, with no pixel transfer, are the texels themselves
        // (storing b / 255 at 8 bits gives b back), so they skip the
        // conversion to floats (a 1024² RGBA upload: 63 ms before, 9.5 ms with it).
        let bytes_are_texels = f.ty == crate::pixels::Type::UnsignedByte
            && f.format.is_color()
            && !t.color_scale_bias()
            && !t.map_color
            && format.bits.iter().all(|&b| b == 0 || b == 8);
        if bytes_are_texels {
            self.copy_byte_texels(bytes, &layout, image_stride, first, f, image, &format, offset, size);
            return;
        }
        let mut row = Vec::with_capacity(w);
        let mut indices = Vec::with_capacity(w);
        for z in 0..d {
            // Bitmap layouts count their first pixel in bits.
            let bits = if layout.bitmap { 8 } else { 1 };
            let slice = ImageLayout { first: layout.first + (first + z * image_stride) * bits, ..layout };
            for y in 0..h {
                if f.format == Format::ColorIndex {
                    convert::unpack_index_row(bytes, &slice, f.ty, modes.swap_bytes, modes.lsb_first, y, &mut indices);
                    row.clear();
                    row.extend(indices.iter().map(|&i| t.index_to_rgba(t.shift_offset(i))));
                } else {
                    convert::unpack_color_row(bytes, &slice, f, modes.swap_bytes, y, &mut row);
                    t.rgba(&mut row);
                }
                let start = ((offset.2 + z) * image.height + offset.1 + y) * image.width + offset.0;
                for (x, &px) in row.iter().enumerate() {
                    image.store(start + x, &format, px);
                }
            }
        }
    }

    /// The fast path of [`Self::unpack_texels`]: unsigned-byte client
    /// pixels placed straight into a format of 8-bit components.
    #[expect(clippy::too_many_arguments, reason = "the image, its client layout and the region")]
    fn copy_byte_texels(
        &self,
        bytes: &[u8],
        layout: &ImageLayout,
        image_stride: usize,
        first: usize,
        f: PixelFormat,
        image: &mut TexImage,
        format: &InternalFormat,
        offset: (usize, usize, usize),
        size: (usize, usize, usize),
    ) {
        use crate::pixels::format::Channel;
        use crate::texture::BaseFormat;
        let (w, h, d) = size;
        let channels = f.format.channels();
        let n = channels.len();
        // Where each of R, G, B, A comes from in a client pixel (None: 0, or 255 for A).
        let find = |want: Channel| channels.iter().position(|&c| c == want || (c == Channel::L && want != Channel::A));
        let src = [find(Channel::R), find(Channel::G), find(Channel::B), find(Channel::A)];
        let base = format.base;
        for z in 0..d {
            for y in 0..h {
                let row_start = layout.first + first + z * image_stride + y * layout.row_stride;
                let start = ((offset.2 + z) * image.height + offset.1 + y) * image.width + offset.0;
                let pixels = &bytes[row_start..row_start + w * n];
                let out = &mut image.texels_mut()[start..start + w];
                for (texel, px) in out.iter_mut().zip(pixels.chunks_exact(n)) {
                    let get = |k: usize, missing: u8| src[k].map_or(missing, |i| px[i]);
                    let (r, g, b, a) = (get(0, 0), get(1, 0), get(2, 0), get(3, 255));
                    *texel = match base {
                        BaseFormat::Alpha => [0, 0, 0, a],
                        BaseFormat::Luminance => [r, r, r, 255],
                        BaseFormat::LuminanceAlpha => [r, r, r, a],
                        BaseFormat::Intensity => [r, r, r, r],
                        BaseFormat::Rgb => [r, g, b, 255],
                        BaseFormat::Rgba => [r, g, b, a],
                    };
                }
            }
        }
    }

    /// Puts `image` at `level` of the target's bound object.
    fn store_level(&mut self, target: ImageTarget, level: usize, image: TexImage) {
        let unit = self.texture.active_unit;
        let object = self.texture.bound_object_mut(unit, target.target).expect("the active unit exists");
        put_level(object, target.face, level, Some(image));
        self.after_level_change(target, level);
    }

    /// GENERATE_MIPMAP (GL 1.4 §3.8.8): a change of the base level of an
    /// object that asks for it rebuilds levels base+1 ..= q.
    fn after_level_change(&mut self, target: ImageTarget, level: usize) {
        let unit = self.texture.active_unit;
        let Some(object) = self.texture.bound_object_mut(unit, target.target) else { return };
        if object.generate_mipmap && level as i32 == object.base_level {
            super::mipmap::generate(object, target.face);
        }
    }

    /// The proxy object of `target` (its images carry no texels).
    fn set_proxy_level(&mut self, target: TextureTarget, level: usize, image: Option<TexImage>) {
        let proxy = self.texture.proxies.entry(target).or_insert_with(|| TextureObject::new(target));
        put_level(proxy, 0, level, image);
    }
}

/// The arguments of glTexSubImage{1,2,3}D and glCopyTexSubImage{1,2,3}D:
/// the region's offset (border texels at −1) and size.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct SubRegion {
    pub dims: usize,
    pub target: u32,
    pub level: i32,
    pub offset: [i32; 3],
    pub size: [i32; 3],
}

/// What a glCopyTexImage call copies from.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct ReadRect {
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
}

impl Context {
    /// Decodes a non-proxy image target and a level (glTexSubImage,
    /// glCopyTex*, glGetTexImage): INVALID_ENUM, INVALID_VALUE.
    pub(crate) fn image_target_level(&self, raw: u32, dims: usize, level: i32) -> GlResult<(ImageTarget, usize)> {
        let target = ImageTarget::decode(raw, dims)?;
        if target.proxy {
            return Err(GlError::InvalidEnum);
        }
        if level < 0 || level as usize >= target.target.max_levels() {
            return Err(GlError::InvalidValue);
        }
        Ok((target, level as usize))
    }

    /// The image a sub-image command updates and the texel index of its
    /// region's corner, after the spec's checks: no image is
    /// INVALID_OPERATION, a region outside it (border included) INVALID_VALUE.
    fn sub_image_region(&mut self, r: &SubRegion) -> GlResult<(ImageTarget, usize, Extent, Extent)> {
        let (target, level) = self.image_target_level(r.target, r.dims, r.level)?;
        let unit = self.texture.active_unit;
        let object = self.texture.bound_object(unit, target.target).ok_or(GlError::InvalidOperation)?;
        let image = object.image(target.face, level).ok_or(GlError::InvalidOperation)?;
        let b = image.border as i64;
        let extent = [image.width as i64, image.height as i64, image.depth as i64];
        let mut corner = [0usize; 3];
        let mut size = [1usize; 3];
        for k in 0..r.dims {
            let (o, n) = (r.offset[k] as i64, r.size[k] as i64);
            if n < 0 || o < -b || o + n > extent[k] - b {
                return Err(GlError::InvalidValue);
            }
            corner[k] = (o + b) as usize;
            size[k] = n as usize;
        }
        Ok((target, level, (corner[0], corner[1], corner[2]), (size[0], size[1], size[2])))
    }

    /// glTexSubImage{1,2,3}D.
    pub fn tex_sub_image(&mut self, r: &SubRegion, format: u32, ty: u32, pixels: Option<&[u8]>, modes: &PixelStoreModes) -> GlResult {
        self.require_outside_begin_end()?;
        let (target, level, corner, size) = self.sub_image_region(r)?;
        let f = texture_pixel_format(format, ty)?;
        let (w, h, d) = size;
        if w == 0 || h == 0 || d == 0 {
            return Ok(());
        }
        let Some(bytes) = pixels else { return Ok(()) };
        if bytes.len() < image_bytes(modes, f, r.dims, w as i32, h as i32, d as i32) {
            return Err(GlError::InvalidOperation);
        }
        self.flush_vertices();
        let unit = self.texture.active_unit;
        let object = self.texture.bound_object_mut(unit, target.target).expect("checked above");
        let mut image = object.faces[target.face][level].take().expect("checked above");
        self.unpack_texels(bytes, modes, f, r.dims, &mut image, corner, size);
        self.store_level(target, level, image);
        Ok(())
    }

    /// Whether pixel transfer leaves copied pixels as they are, so a copy
    /// stores the framebuffer's bytes the way llvmpipe's blit does.
    fn copies_plain_bytes(&self) -> bool {
        let t = &self.pixel_transfer;
        !t.color_scale_bias() && !t.map_color
    }

    /// Reads the part of a framebuffer rectangle inside the framebuffer as
    /// RGBA groups after pixel transfer, as glCopyPixels reads it. Returns
    /// that part's offset in the rectangle (columns, rows), its width and
    /// the groups row after row; `None` when nothing is inside. (Memory is
    /// bounded by the framebuffer, whatever the rectangle's size.)
    fn read_clipped(&self, rect: ReadRect) -> Option<ClippedRead> {
        let fb = self.framebuffer.here()?;
        let clip = |start: i32, len: i32, limit: usize| {
            let lo = (start as i64).max(0);
            let hi = (start as i64 + len.max(0) as i64).min(limit as i64);
            (hi > lo).then(|| ((lo - start as i64) as usize, lo as usize, (hi - lo) as usize))
        };
        let (col0, fx0, w) = clip(rect.x, rect.width, fb.width)?;
        let (row0, fy0, h) = clip(rect.y, rect.height, fb.height)?;
        let mut groups = Vec::with_capacity(w * h);
        for fy in fy0..fy0 + h {
            let start = groups.len();
            groups.extend((fx0..fx0 + w).map(|fx| fb.read_rgba(fx, fy).map(|c| c as f64 / 255.0)));
            self.pixel_transfer.rgba(&mut groups[start..]);
        }
        Some(ClippedRead { col0, row0, width: w, groups })
    }

    /// glCopyTexImage{1,2}D: a new level from the framebuffer. The internal
    /// formats 1–4 are not accepted here (GL 1.4 §3.8.2).
    pub fn copy_tex_image(&mut self, dims: usize, target: u32, level: i32, internal_format: u32, rect: ReadRect, border: i32) -> GlResult {
        self.require_outside_begin_end()?;
        self.image_target_level(target, dims, level)?;
        // The formats 1–4 are not accepted here, and Mesa answers any bad
        // value with INVALID_ENUM.
        if (1..=4).contains(&internal_format) {
            return Err(GlError::InvalidEnum);
        }
        let internal = InternalFormat::decode(internal_format as i32).map_err(|_| GlError::InvalidEnum)?;
        let height = if dims == 1 { 1 } else { rect.height };
        let args = TexImageArgs {
            dims,
            target,
            level,
            internal_format: internal_format as i32,
            width: rect.width,
            height,
            depth: 1,
            border,
            format: GL_RGBA,
            ty: GL_FLOAT,
        };
        self.specify_image(&args, |c, image, _| {
            // Pixels outside the framebuffer are undefined: they stay 0.
            if let Some(read) = c.read_clipped(ReadRect { height, ..rect }) {
                let plain = c.copies_plain_bytes();
                for (k, &g) in read.groups.iter().enumerate() {
                    let (row, col) = (read.row0 + k / read.width, read.col0 + k % read.width);
                    store_copied(image, row * image.width + col, &internal, g, plain);
                }
            }
            Ok(())
        })
    }

    /// glCopyTexSubImage{1,2,3}D: `r.size` of the framebuffer at (x, y) into
    /// the region (one slice at z = offset[2] for 3D textures).
    pub fn copy_tex_sub_image(&mut self, r: &SubRegion, x: i32, y: i32) -> GlResult {
        self.require_outside_begin_end()?;
        let mut region = *r;
        if r.dims == 3 {
            // One slice of the region is written.
            region.size[2] = 1;
        }
        let (target, level, corner, size) = self.sub_image_region(&region)?;
        let (w, h, _) = size;
        if w == 0 || h == 0 {
            return Ok(());
        }
        self.flush_vertices();
        // Texels whose pixel is outside the framebuffer keep their value (as Mesa).
        let Some(read) = self.read_clipped(ReadRect { x, y, width: w as i32, height: h as i32 }) else { return Ok(()) };
        let unit = self.texture.active_unit;
        let format = self.texture.bound_object(unit, target.target).and_then(|o| o.image(target.face, level)).expect("checked above").format();
        let plain = self.copies_plain_bytes();
        let object = self.texture.bound_object_mut(unit, target.target).expect("checked above");
        let image = object.faces[target.face][level].as_mut().expect("checked above");
        for (k, &g) in read.groups.iter().enumerate() {
            let (row, col) = (read.row0 + k / read.width, read.col0 + k % read.width);
            let i = (corner.2 * image.height + corner.1 + row) * image.width + corner.0 + col;
            store_copied(image, i, &format, g, plain);
        }
        self.after_level_change(target, level);
        Ok(())
    }
}

/// x, y, z (a corner or a size) in texels.
type Extent = (usize, usize, usize);

/// The part of a copy's rectangle inside the framebuffer (`read_clipped`).
struct ClippedRead {
    col0: usize,
    row0: usize,
    width: usize,
    groups: Vec<[f64; 4]>,
}

impl Context {
    /// glCompressedTexImage{1,2,3}D and glCompressedTexSubImage{1,2,3}D:
    /// fixedgl offers no specific compressed format
    /// (GL_NUM_COMPRESSED_TEXTURE_FORMATS is 0) and the generic ones are not
    /// accepted here (GL 1.4 §3.8.3), so after the target and level checks
    /// every format is INVALID_ENUM.
    pub fn compressed_tex_image(&mut self, dims: usize, target: u32, level: i32, sub: bool) -> GlResult {
        self.require_outside_begin_end()?;
        let t = ImageTarget::decode(target, dims)?;
        if sub && t.proxy {
            return Err(GlError::InvalidEnum);
        }
        if level < 0 || level as usize >= t.target.max_levels() {
            return Err(GlError::InvalidValue);
        }
        Err(GlError::InvalidEnum)
    }
}

/// Stores one copied group: as the framebuffer's bytes when pixel transfer
/// changed nothing, as a colour otherwise.
fn store_copied(image: &mut TexImage, i: usize, format: &InternalFormat, rgba: [f64; 4], plain: bool) {
    if plain {
        image.store_copied(i, format, rgba.map(|c| (c * 255.0).round() as u8));
    } else {
        image.store(i, format, rgba);
    }
}

/// Sets (or clears) one level of one face.
pub(crate) fn put_level(object: &mut TextureObject, face: usize, level: usize, image: Option<TexImage>) {
    let levels = &mut object.faces[face];
    if levels.len() <= level {
        if image.is_none() {
            return;
        }
        levels.resize(level + 1, None);
    }
    levels[level] = image;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::Visual;
    use crate::framebuffer::ColorFormat;

    fn context() -> Context {
        Context::new(Visual { format: ColorFormat::Rgba, depth_bits: 24, stencil_bits: 8, accum_bits: 0 })
    }

    fn args2d(w: i32, h: i32, border: i32) -> TexImageArgs {
        TexImageArgs {
            dims: 2,
            target: GL_TEXTURE_2D,
            level: 0,
            internal_format: GL_RGBA as i32,
            width: w,
            height: h,
            depth: 1,
            border,
            format: GL_RGBA,
            ty: GL_UNSIGNED_BYTE,
        }
    }

    #[test]
    fn an_rgba_image_is_stored_bottom_row_first() {
        let mut c = context();
        let modes = PixelStoreModes::default();
        let bytes: Vec<u8> = (0..16).collect();
        c.tex_image(&args2d(2, 2, 0), Some(&bytes), &modes).unwrap();
        let o = c.texture.bound_object(0, TextureTarget::Tex2D).unwrap();
        let img = o.image(0, 0).unwrap();
        assert_eq!(img.texels.as_slice(), vec![[0, 1, 2, 3], [4, 5, 6, 7], [8, 9, 10, 11], [12, 13, 14, 15]]);
    }

    #[test]
    fn sizes_must_be_powers_of_two_plus_borders() {
        let mut c = context();
        let m = PixelStoreModes::default();
        assert_eq!(c.tex_image(&args2d(3, 4, 0), None, &m), Err(GlError::InvalidValue));
        assert_eq!(c.tex_image(&args2d(5, 4, 1), None, &m), Err(GlError::InvalidValue));
        assert_eq!(c.tex_image(&args2d(6, 3, 1), None, &m), Ok(()));
        assert_eq!(c.tex_image(&args2d(-2, 4, 0), None, &m), Err(GlError::InvalidValue));
        assert_eq!(c.tex_image(&args2d(4, 4, 2), None, &m), Err(GlError::InvalidValue));
        assert_eq!(c.tex_image(&args2d(0, 0, 0), None, &m), Ok(()));
        assert_eq!(c.tex_image(&TexImageArgs { level: -1, ..args2d(4, 4, 0) }, None, &m), Err(GlError::InvalidValue));
        assert_eq!(c.tex_image(&TexImageArgs { level: 15, ..args2d(1, 1, 0) }, None, &m), Err(GlError::InvalidValue));
        assert_eq!(c.tex_image(&TexImageArgs { level: 14, ..args2d(2, 1, 0) }, None, &m), Err(GlError::InvalidValue));
        assert_eq!(c.tex_image(&TexImageArgs { internal_format: 0x1234, ..args2d(4, 4, 0) }, None, &m), Err(GlError::InvalidValue));
        assert_eq!(c.tex_image(&TexImageArgs { target: GL_TEXTURE_1D, ..args2d(4, 4, 0) }, None, &m), Err(GlError::InvalidEnum));
        assert_eq!(c.tex_image(&TexImageArgs { format: GL_DEPTH_COMPONENT, ..args2d(4, 4, 0) }, None, &m), Err(GlError::InvalidOperation));
        assert_eq!(c.tex_image(&TexImageArgs { ty: GL_UNSIGNED_SHORT_5_6_5, ..args2d(4, 4, 0) }, None, &m), Err(GlError::InvalidOperation));
        assert_eq!(c.tex_image(&TexImageArgs { target: GL_TEXTURE_CUBE_MAP_POSITIVE_Y, ..args2d(4, 2, 0) }, None, &m), Err(GlError::InvalidValue));
    }

    #[test]
    fn proxies_answer_without_errors_for_too_large_images() {
        let mut c = context();
        let m = PixelStoreModes::default();
        let proxy = TexImageArgs { target: GL_PROXY_TEXTURE_2D, ..args2d(1 << 15, 4, 0) };
        assert_eq!(c.tex_image(&proxy, None, &m), Ok(()));
        assert!(c.texture.proxies[&TextureTarget::Tex2D].image(0, 0).is_none());
        let npot = TexImageArgs { target: GL_PROXY_TEXTURE_2D, ..args2d(100, 64, 0) };
        assert_eq!(c.tex_image(&npot, None, &m), Ok(()));
        assert!(c.texture.proxies[&TextureTarget::Tex2D].image(0, 0).is_none());
        let negative = TexImageArgs { target: GL_PROXY_TEXTURE_2D, ..args2d(-1, 64, 0) };
        assert_eq!(c.tex_image(&negative, None, &m), Err(GlError::InvalidValue));
        let proxy = TexImageArgs { target: GL_PROXY_TEXTURE_2D, ..args2d(64, 4, 0) };
        c.tex_image(&proxy, None, &m).unwrap();
        assert_eq!(c.texture.proxies[&TextureTarget::Tex2D].image(0, 0).map(|i| i.width), Some(64));
        assert_eq!(c.tex_image(&TexImageArgs { target: GL_TEXTURE_2D, ..args2d(1 << 15, 1, 0) }, None, &m), Err(GlError::InvalidValue));
    }

    #[test]
    fn sub_images_check_their_region_and_write_into_it() {
        let mut c = context();
        let m = PixelStoreModes::default();
        let sub = |level, x, y, w, h| SubRegion { dims: 2, target: GL_TEXTURE_2D, level, offset: [x, y, 0], size: [w, h, 1] };
        let px = [9u8; 16];
        assert_eq!(c.tex_sub_image(&sub(0, 0, 0, 1, 1), GL_RGBA, GL_UNSIGNED_BYTE, Some(&px), &m), Err(GlError::InvalidOperation));
        c.tex_image(&args2d(4, 4, 0), None, &m).unwrap();
        assert_eq!(c.tex_sub_image(&sub(0, 3, 0, 2, 1), GL_RGBA, GL_UNSIGNED_BYTE, Some(&px), &m), Err(GlError::InvalidValue));
        assert_eq!(c.tex_sub_image(&sub(0, -1, 0, 1, 1), GL_RGBA, GL_UNSIGNED_BYTE, Some(&px), &m), Err(GlError::InvalidValue));
        assert_eq!(c.tex_sub_image(&sub(0, 0, 0, -1, 1), GL_RGBA, GL_UNSIGNED_BYTE, Some(&px), &m), Err(GlError::InvalidValue));
        assert_eq!(c.tex_sub_image(&sub(1, 0, 0, 1, 1), GL_RGBA, GL_UNSIGNED_BYTE, Some(&px), &m), Err(GlError::InvalidOperation));
        assert_eq!(c.tex_sub_image(&sub(0, 0, 0, 1, 1), GL_RGBA, 0x1234, Some(&px), &m), Err(GlError::InvalidEnum));
        let proxy = SubRegion { target: GL_PROXY_TEXTURE_2D, ..sub(0, 0, 0, 1, 1) };
        assert_eq!(c.tex_sub_image(&proxy, GL_RGBA, GL_UNSIGNED_BYTE, Some(&px), &m), Err(GlError::InvalidEnum));
        c.tex_sub_image(&sub(0, 2, 1, 2, 2), GL_RGBA, GL_UNSIGNED_BYTE, Some(&px), &m).unwrap();
        let img = c.texture.bound_object(0, TextureTarget::Tex2D).unwrap().image(0, 0).unwrap();
        assert_eq!(img.texel(2, 1, 0), [9; 4]);
        assert_eq!(img.texel(3, 2, 0), [9; 4]);
        assert_eq!(img.texel(1, 1, 0), [0; 4]);
        // A bordered image: offset −1 is the border.
        c.tex_image(&args2d(6, 6, 1), None, &m).unwrap();
        c.tex_sub_image(&sub(0, -1, -1, 1, 1), GL_RGBA, GL_UNSIGNED_BYTE, Some(&px), &m).unwrap();
        let img = c.texture.bound_object(0, TextureTarget::Tex2D).unwrap().image(0, 0).unwrap();
        assert_eq!(img.texel(0, 0, 0), [9; 4]);
    }

    #[test]
    fn generate_mipmap_follows_the_base_level() {
        let mut c = context();
        let m = PixelStoreModes::default();
        c.tex_parameter(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, crate::texture::object::TexParam::Scalar(1.0)).unwrap();
        let bytes = vec![200u8; 4 * 4 * 4];
        c.tex_image(&args2d(4, 4, 0), Some(&bytes), &m).unwrap();
        let o = c.texture.bound_object(0, TextureTarget::Tex2D).unwrap();
        assert_eq!(o.image(0, 2).map(|i| (i.width, i.texels[0])), Some((1, [200; 4])));
        assert!(o.is_complete());
        // Another level changing regenerates nothing.
        c.tex_sub_image(&SubRegion { dims: 2, target: GL_TEXTURE_2D, level: 1, offset: [0; 3], size: [1, 1, 1] }, GL_RGBA, GL_UNSIGNED_BYTE, Some(&[0; 4]), &m).unwrap();
        let o = c.texture.bound_object(0, TextureTarget::Tex2D).unwrap();
        assert_eq!(o.image(0, 2).unwrap().texels[0], [200; 4]);
        assert_eq!(o.image(0, 1).unwrap().texels[0], [0; 4]);
    }

    #[test]
    fn copies_need_a_framebuffer_region_and_a_valid_format() {
        let mut c = context();
        let rect = ReadRect { x: 0, y: 0, width: 4, height: 4 };
        assert_eq!(c.copy_tex_image(2, GL_TEXTURE_2D, 0, 3, rect, 0), Err(GlError::InvalidEnum));
        assert_eq!(c.copy_tex_image(2, GL_PROXY_TEXTURE_2D, 0, GL_RGBA, rect, 0), Err(GlError::InvalidEnum));
        assert_eq!(c.copy_tex_image(2, GL_TEXTURE_2D, 0, GL_RGBA, ReadRect { width: 3, ..rect }, 0), Err(GlError::InvalidValue));
        // No drawable: the image is made, its texels undefined (0).
        assert_eq!(c.copy_tex_image(2, GL_TEXTURE_2D, 0, GL_RGB5, rect, 0), Ok(()));
        assert_eq!(c.texture.bound_object(0, TextureTarget::Tex2D).unwrap().image(0, 0).map(|i| i.width), Some(4));
        let r = SubRegion { dims: 2, target: GL_TEXTURE_2D, level: 0, offset: [2, 2, 0], size: [3, 1, 1] };
        assert_eq!(c.copy_tex_sub_image(&r, 0, 0), Err(GlError::InvalidValue));
        let r = SubRegion { dims: 3, target: GL_TEXTURE_3D, level: 0, offset: [0; 3], size: [1, 1, 1] };
        assert_eq!(c.copy_tex_sub_image(&r, 0, 0), Err(GlError::InvalidOperation));
    }

    #[test]
    fn byte_uploads_equal_the_float_path() {
        // The unsigned-byte fast path gives the texels of the general path.
        let m = PixelStoreModes::default();
        let bytes: Vec<u8> = (0..4 * 4 * 4).map(|i| (i * 37 % 256) as u8).collect();
        for internal in [GL_RGBA, GL_RGB8, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_ALPHA] {
            for format in [GL_RGBA, GL_BGRA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA, GL_GREEN] {
                let n = PixelFormat::decode(format, GL_UNSIGNED_BYTE).unwrap().format.components();
                let client = &bytes[..16 * n];
                let floats: Vec<u8> = client.iter().flat_map(|&b| (b as f32 / 255.0).to_ne_bytes()).collect();
                let a = TexImageArgs { internal_format: internal as i32, format, ..args2d(4, 4, 0) };
                let mut c = context();
                c.tex_image(&a, Some(client), &m).unwrap();
                let fast = c.texture.bound_object(0, TextureTarget::Tex2D).unwrap().image(0, 0).unwrap().texels.clone();
                c.tex_image(&TexImageArgs { ty: GL_FLOAT, ..a }, Some(&floats), &m).unwrap();
                let general = &c.texture.bound_object(0, TextureTarget::Tex2D).unwrap().image(0, 0).unwrap().texels;
                assert_eq!(&fast, general, "internal {internal:#x} format {format:#x}");
            }
        }
    }
}
