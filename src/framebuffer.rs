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
            // Fixed-size copies: a slice copy of run-time length `bpp` was a
            // memcpy call per pixel (12 % of the sphere benchmark's frame).
            if full && bpp == 4 {
                for px in row.chunks_exact_mut(4) {
                    px.copy_from_slice(&pixel);
                }
            } else if full {
                let rgb = [pixel[0], pixel[1], pixel[2]];
                for px in row.chunks_exact_mut(3) {
                    px.copy_from_slice(&rgb);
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

/// The rows of a framebuffer that one rasterizing thread may write.
///
/// The framebuffer is cut into bands of `band_rows` rows; a view owns either
/// all of them (one thread) or one range of consecutive bands as one piece (the banded rasterizer makes one view per range of
/// about equal work, `raster::bands`). Owning disjoint slices, threads need
/// no locks, and each pixel is written by one thread in primitive order, so
/// the picture is the same as with one thread.
pub struct FramebufferView<'a> {
    pub width: usize,
    pub height: usize,
    pub layout: ColorLayout,
    pub depth_bits: u32,
    pub stencil_bits: u32,
    band_shift: u32,
    /// The view owns every row (one thread): no look-up in `owns_any_row`.
    owns_all: bool,
    /// Per band of the framebuffer: the index in `bands` of the piece that
    /// holds it when this view owns it, else `NOT_OWNED` (a load where `% threads` was an integer division
    /// per row and per span).
    slot: Vec<u32>,
    /// The owned pieces (a band or a range of bands each), in band order.
    bands: Vec<Band<'a>>,
}

/// `FramebufferView::slot` of a band another view owns.
const NOT_OWNED: u32 = u32::MAX;

/// The memory of one band or range of bands: the colour bytes of its
/// rows, depth and stencil values from row `first_row`.
pub struct Band<'a> {
    color: &'a mut [u8],
    /// Where row `first_row` starts in `color`, and the step from a row to
    /// the next one up (negative for top-down memory).
    color_row0: usize,
    color_pitch: isize,
    first_row: usize,
    /// Rows in the piece (the last band may be short).
    rows: usize,
    depth: &'a mut [u32],
    stencil: &'a mut [u8],
}

impl Framebuffer {
    /// The whole framebuffer as one view (one thread).
    pub fn view(&mut self) -> FramebufferView<'_> {
        // One band holds every row.
        let shift = usize::BITS - self.height.max(1).leading_zeros();
        self.views_of_pieces(shift, 1, true, std::iter::once((0, 1, 0))).remove(0)
    }

    /// One view per range of bands (2^`band_shift` rows each): view i owns
    /// bands `cuts[i] .. cuts[i + 1]` as one piece of memory. `cuts` runs
    /// from 0 to the band count (`height` / 2^`band_shift`, rounded up),
    /// never decreasing.
    pub fn range_views(&mut self, band_shift: u32, cuts: &[usize]) -> Vec<FramebufferView<'_>> {
        let views = cuts.len().saturating_sub(1).max(1);
        let pieces = cuts.windows(2).enumerate().filter(|(_, c)| c[1] > c[0]).map(|(i, c)| (c[0], c[1], i));
        self.views_of_pieces(band_shift, views, false, pieces)
    }

    /// `views` views of the framebuffer, view `owner` owning the rows of
    /// bands `lo .. hi` for each (lo, hi, owner) of `pieces` (ascending,
    /// disjoint); `owns_all`: the one view owns every row.
    fn views_of_pieces(
        &mut self,
        band_shift: u32,
        views: usize,
        owns_all: bool,
        pieces: impl Iterator<Item = (usize, usize, usize)>,
    ) -> Vec<FramebufferView<'_>> {
        let (width, height, layout) = (self.width, self.height, self.layout);
        let band_rows = 1usize << band_shift;
        let band_count = height.div_ceil(band_rows).max(1);
        let bpp = layout.format.bytes_per_pixel();
        let pitch = (layout.row_length * bpp) as isize;
        let color_pitch = if layout.y_up { pitch } else { -pitch };
        let (depth_bits, stencil_bits) = (self.depth_bits, self.stencil_bits);
        let mut out: Vec<FramebufferView<'_>> = (0..views)
            .map(|_| FramebufferView {
                width,
                height,
                layout,
                depth_bits,
                stencil_bits,
                band_shift,
                owns_all,
                slot: vec![NOT_OWNED; band_count],
                bands: Vec::new(),
            })
            .collect();
        // Depth and stencil rows run bottom-up; colour rows run bottom-up in
        // memory with OSMESA_Y_UP and top-down without, so the colour memory
        // is cut from whichever end holds band 0.
        let mut depth = &mut self.depth[..];
        let mut stencil = &mut self.stencil[..];
        let mut color = self.color.bytes_mut();
        let mut color_front = 0usize;
        let mut depth_row = 0usize;
        for (band_lo, band_hi, owner) in pieces {
            let (y0, y1) = ((band_lo * band_rows).min(height), (band_hi * band_rows).min(height));
            let Some(view) = out.get_mut(owner) else { continue };
            if y1 <= y0 {
                continue;
            }
            let rows = y1 - y0;
            // Skip rows no piece owns (there are none for the callers here).
            let skip = (y0 - depth_row.min(y0)) * width;
            depth = std::mem::take(&mut depth).split_at_mut(skip.min(depth.len())).1;
            stencil = std::mem::take(&mut stencil).split_at_mut(skip.min(stencil.len())).1;
            depth_row = y1;
            let (depth_n, stencil_n) = ((rows * width).min(depth.len()), (rows * width).min(stencil.len()));
            let (d, rest) = std::mem::take(&mut depth).split_at_mut(depth_n);
            depth = rest;
            let (st, rest) = std::mem::take(&mut stencil).split_at_mut(stencil_n);
            stencil = rest;
            // Byte range of rows y0..y1 in memory (row length may exceed the width).
            let (lo, hi) = {
                let a = layout.offset(0, y0);
                let b = layout.offset(0, y1 - 1);
                (a.min(b), a.max(b) + width * bpp)
            };
            let piece = if layout.y_up {
                let (p, rest) = std::mem::take(&mut color).split_at_mut(hi - color_front);
                let gap = lo - color_front;
                color = rest;
                color_front = hi;
                p.split_at_mut(gap).1
            } else {
                let (rest, p) = std::mem::take(&mut color).split_at_mut(lo);
                color = rest;
                p.split_at_mut(hi - lo).0
            };
            let color_row0 = layout.offset(0, y0) - lo;
            for slot in &mut view.slot[band_lo.min(band_count)..band_hi.min(band_count)] {
                *slot = view.bands.len() as u32;
            }
            view.bands.push(Band { color: piece, color_row0, color_pitch, first_row: y0, rows, depth: d, stencil: st });
        }
        out
    }
}

impl<'a> FramebufferView<'a> {
    /// Whether this view may write row `y`.
    #[inline]
    pub fn owns_row(&self, y: usize) -> bool {
        self.slot.get(y >> self.band_shift).is_some_and(|&s| s != NOT_OWNED)
    }

    /// Whether this view owns any row of `lo..=hi`.
    #[inline]
    pub fn owns_any_row(&self, lo: usize, hi: usize) -> bool {
        if self.owns_all {
            return true;
        }
        let (first_band, last_band) = (lo >> self.band_shift, hi >> self.band_shift);
        (first_band..=last_band).any(|b| self.slot.get(b).is_some_and(|&s| s != NOT_OWNED))
    }

    /// Row `y`'s depth, stencil and colour memory, or `None` when another
    /// view owns the row (or it is past the top). Looked up once per row:
    /// a span then slices what it touches with one bounds check (the band
    /// lookup, orientation branch and offset arithmetic for each buffer a
    /// span touched were ~35 instructions a span in sphere_1light).
    #[inline]
    pub fn row(&mut self, y: usize) -> Option<FramebufferRow<'_, 'a>> {
        let &slot = self.slot.get(y >> self.band_shift)?;
        // NOT_OWNED is never an index of `bands`.
        let band = self.bands.get_mut(slot as usize)?;
        // y ≥ first_row: the slot of y's band led here.
        let in_band = y.wrapping_sub(band.first_row);
        if in_band >= band.rows {
            return None;
        }
        let color_start = band.color_row0.wrapping_add_signed(in_band as isize * band.color_pitch);
        Some(FramebufferRow { band, start: in_band * self.width, color_start, format: self.layout.format })
    }
}

/// The rows a primitive may write, looked up once for all of them: when
/// they lie in one band the view owns, that band, so each row is an offset
/// computation (the view's lookup per row, through its band table, was ~20
/// instructions, a tenth of a row of a tiny triangle); otherwise the view.
pub enum ViewRows<'r, 'a> {
    Band { band: &'r mut Band<'a>, width: usize, format: ColorFormat },
    View(&'r mut FramebufferView<'a>),
}

impl<'a> FramebufferView<'a> {
    /// The rows `lo..=hi` (`lo` ≤ `hi`) as [`ViewRows`].
    #[inline]
    pub fn rows(&mut self, lo: usize, hi: usize) -> ViewRows<'_, 'a> {
        let slot = self.slot.get(lo >> self.band_shift).map_or(usize::MAX, |&slot| slot as usize);
        // The piece's rows start at or below `lo` (lo's band led to it).
        let whole = self.bands.get(slot).is_some_and(|b| hi.wrapping_sub(b.first_row) < b.rows);
        if !whole {
            return ViewRows::View(self);
        }
        let (width, format) = (self.width, self.layout.format);
        ViewRows::Band { band: &mut self.bands[slot], width, format }
    }
}

impl<'a> ViewRows<'_, 'a> {
    /// Row `y`'s memory, as [`FramebufferView::row`] gives it.
    #[inline(always)]
    pub fn row(&mut self, y: usize) -> Option<FramebufferRow<'_, 'a>> {
        match self {
            ViewRows::Band { band, width, format } => {
                let in_band = y.wrapping_sub(band.first_row);
                if in_band >= band.rows {
                    return None;
                }
                let color_start = band.color_row0.wrapping_add_signed(in_band as isize * band.color_pitch);
                Some(FramebufferRow { start: in_band * *width, color_start, format: *format, band })
            }
            ViewRows::View(view) => view.row(y),
        }
    }
}

/// One row of a framebuffer view: all the memory a span's fragment
/// operations touch (`FramebufferView::row`).
pub struct FramebufferRow<'r, 'a> {
    band: &'r mut Band<'a>,
    /// Index of the row's column 0 in the band's depth and stencil values.
    start: usize,
    /// Offset of the row's column 0 in the band's colour bytes.
    color_start: usize,
    pub format: ColorFormat,
}

impl FramebufferRow<'_, '_> {
    /// Depth values of `len` pixels from column x.
    #[inline(always)]
    pub fn depth_span(&mut self, x: usize, len: usize) -> &mut [u32] {
        let start = self.start + x;
        &mut self.band.depth[start..start + len]
    }

    /// Stencil values of `len` pixels from column x.
    #[inline(always)]
    pub fn stencil_span(&mut self, x: usize, len: usize) -> &mut [u8] {
        let start = self.start + x;
        &mut self.band.stencil[start..start + len]
    }

    /// Colour bytes of `len` pixels from column x, in the row's format.
    #[inline(always)]
    pub fn color_span(&mut self, x: usize, len: usize) -> &mut [u8] {
        let bpp = self.format.bytes_per_pixel();
        let start = self.color_start + x * bpp;
        &mut self.band.color[start..start + len * bpp]
    }

    /// `groups` whole groups of `LANES` depth values (when `depth`) and of
    /// 4-byte colour pixels from column x, past the end of the row into
    /// what follows it in the band (the next row or its padding: memory
    /// only this view writes), so that a span's groups of lanes can be
    /// loaded and stored back whole, unchanged where not covered; `None`
    /// where the band's memory ends first.
    #[allow(clippy::type_complexity)]
    #[inline(always)]
    pub fn groups<const LANES: usize, const BYTES: usize>(
        &mut self,
        x: usize,
        groups: usize,
        depth: bool,
    ) -> Option<(Option<&mut [[u32; LANES]]>, &mut [[u8; BYTES]])> {
        let (d, c) = (self.start + x, self.color_start + 4 * x);
        let color = self.band.color.get_mut(c..c + BYTES * groups)?.as_chunks_mut::<BYTES>().0;
        if depth {
            let depth = self.band.depth.get_mut(d..d + LANES * groups)?.as_chunks_mut::<LANES>().0;
            Some((Some(depth), color))
        } else {
            Some((None, color))
        }
    }

    /// The depth values (none unless `depth`) and the 4-byte colour pixels
    /// of `len` pixels from column x.
    #[inline(always)]
    pub fn spans(&mut self, x: usize, len: usize, depth: bool) -> (&mut [u32], &mut [u8]) {
        let start = self.start + x;
        let depth: &mut [u32] = if depth { &mut self.band.depth[start..start + len] } else { &mut [] };
        let c = self.color_start + x * 4;
        (depth, &mut self.band.color[c..c + 4 * len])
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

/// [`round_half_even`] for values known to be in [0, 2^51): no branch, so
/// span loops over it vectorize.
#[inline(always)]
fn round_in_range(v: f64) -> f64 {
    const MAGIC: f64 = 6755399441055744.0;
    (v + MAGIC) - MAGIC
}

/// `v` in [0, 2^24) rounded half to even, as an integer, read from the bits
/// of an f32 instead of converted (a float-to-int conversion does not
/// vectorize on baseline x86-64): below 2^23, v + 2^23 holds round(v) in its
/// mantissa; from 2^23 on, v is an integer already.
#[inline(always)]
fn unorm_bits(v: f32) -> u32 {
    // In [2^23, 2^24] an f32's bits grow by one per integer step, from
    // 0x4b00_0000 at 2^23 (so rounding up to 2^24 still reads right).
    const MAGIC: f32 = 8388608.0;
    if v < MAGIC {
        (v + MAGIC).to_bits() - 0x4b00_0000
    } else {
        v.to_bits() - 0x4a80_0000
    }
}

/// Depth in [0, 1] as a `bits`-bit unsigned normalized integer: the product
/// in f32, rounded half to even, as llvmpipe (docs/MESA-RASTER.md §4).
#[inline]
pub fn quantize_depth(z: f32, bits: u32) -> u32 {
    let max = max_depth_value(bits);
    // max/min rather than clamp: NaN becomes 0, and the loop stays branch-free.
    let z = z.max(0.0).min(1.0);
    if bits >= 32 {
        return round_in_range(z as f64 * max as f64) as u32;
    }
    if bits > 24 {
        return (round_in_range((z * max as f32) as f64) as u32).min(max);
    }
    // z·max ≤ max exactly, so the rounded value never exceeds it.
    unorm_bits(z * max as f32)
}

/// [`quantize_depth`] over a span: the depth size is decided once, so the
/// loop over the fragments is branch-free and vectorizes.
#[inline]
pub fn quantize_depths(z: &[f32], bits: u32, out: &mut [u32]) {
    let max = max_depth_value(bits);
    if bits > 24 {
        for (o, &z) in out.iter_mut().zip(z) {
            *o = quantize_depth(z, bits);
        }
        return;
    }
    let scale = max as f32;
    for (o, &z) in out.iter_mut().zip(z) {
        // v ≤ max exactly, so the rounded value never exceeds max.
        let v = z.max(0.0).min(1.0) * scale;
        *o = unorm_bits(v);
    }
}

/// A colour channel in [0, 1] as an 8-bit value: the product in f32, rounded
/// half to even, as llvmpipe (docs/MESA-RASTER.md §3).
#[inline]
pub fn quantize_channel(c: f32) -> u8 {
    let c = c.max(0.0).min(1.0);
    unorm_bits(c * 255.0) as u8
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every pixel, depth and stencil value is reachable through exactly one
    /// range view, at its own place in memory, for both row orders and a row
    /// length beyond the width.
    #[test]
    fn range_views_cover_each_pixel_once_in_place() {
        for y_up in [true, false] {
            let layout = ColorLayout { format: ColorFormat::Rgba, width: 5, height: 11, row_length: 7, y_up };
            let mut fb = Framebuffer::new(Box::new(vec![0u8; layout.required_len()]), layout, 24, 8).unwrap();
            // Bands of 2 rows: 6 of them, in ranges of 2, 0, 1 and 3 bands.
            for mut view in fb.range_views(1, &[0, 2, 2, 3, 6]) {
                for y in 0..11 {
                    let owned = view.owns_row(y);
                    let Some(mut row) = view.row(y) else {
                        assert!(!owned, "row {y} owned but not reachable");
                        continue;
                    };
                    assert!(owned, "row {y} reachable but not owned");
                    for x in 0..5 {
                        let tag = (y * 5 + x) as u8;
                        row.color_span(x, 1).copy_from_slice(&[tag, 0, 0, 1]);
                        row.depth_span(x, 1)[0] += 1;
                        row.stencil_span(x, 1)[0] += 1;
                    }
                }
                // Rows past the top are nobody's.
                assert!(view.row(11).is_none() && view.row(12).is_none());
            }
            for y in 0..11 {
                for x in 0..5 {
                    assert_eq!(fb.read_rgba(x, y), [(y * 5 + x) as u8, 0, 0, 1], "y_up {y_up} ({x}, {y})");
                    let max = max_depth_value(24);
                    assert_eq!(fb.depth[y * 5 + x], max.wrapping_add(1), "depth written once");
                    assert_eq!(fb.stencil[y * 5 + x], 1, "stencil written once");
                }
            }
        }
    }

    /// The f32 rounding gives what rounding the same f32 product in f64 gives,
    /// for every 61st f32 in [0, 1] and every depth size.
    #[test]
    fn f32_rounding_equals_f64_rounding_of_the_product() {
        let one = 1.0f32.to_bits();
        // Ties that round up across a power of two, and a sweep.
        let ties = [0.5f32, 0.25, 0.125, 0.5 / 255.0, 127.5 / 255.0, 254.5 / 255.0].map(f32::to_bits);
        for bits in (0..=one).step_by(61).chain([one]).chain(ties) {
            let z = f32::from_bits(bits);
            assert_eq!(quantize_channel(z) as f64, round_half_even((z * 255.0) as f64), "channel {z}");
            for depth_bits in [16, 24, 31] {
                let max = max_depth_value(depth_bits);
                let expected = (round_half_even((z * max as f32) as f64) as u64).min(max as u64) as u32;
                assert_eq!(quantize_depth(z, depth_bits), expected, "depth {z} at {depth_bits} bits");
                let mut span = [0u32];
                quantize_depths(&[z], depth_bits, &mut span);
                assert_eq!(span[0], expected, "span depth {z} at {depth_bits} bits");
            }
        }
    }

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
