//! Triangle rasterization with integer edge functions.
//!
//! In: three [`WindowVertex`]es and a [`RasterTarget`]. Out: one span per
//! covered run of each row, handed to the per-fragment operations (or, when
//! all they would do is store the colour, written to the buffer directly).
//!
//! Vertices are snapped to 1/256 pixel; coverage is decided in 64-bit integer
//! arithmetic, so it is exact and the same for both triangles of a shared edge.
//! Fill rule: a pixel centre exactly on an edge belongs to the triangle when
//! the edge is a left or a bottom edge in GL's y-up window space (llvmpipe's
//! rule for OSMesa buffers, measured: docs/MESA-RASTER.md §1); two triangles sharing an edge therefore
//! never both draw, nor both miss, a pixel on it. Each row's span is found by
//! solving the three edge inequalities for x (each solution stepped from row
//! to row as a quotient and remainder, [`EdgeWalk`]), so cost follows the
//! covered area, not the bounding box; a triangle at most 8 columns wide and
//! 8 pixels in extent instead evaluates the edge functions at all its
//! columns at once, in f32 lanes that hold them exactly ([`SmallRows`]). Attributes are planes through the unsnapped
//! positions, evaluated at pixel centres; colours are interpolated
//! perspective-correctly (both as llvmpipe).
//!
//! Such a small triangle with at most 10 interpolated attributes (most
//! triangles of detailed meshes) takes a path of its own ([`small`]): a
//! function apart from the edge walk's, so that its registers and stack
//! frame are its own, with the planes of depth, 1/w and the attributes set
//! up and evaluated together in one set of f64 lanes ([`SmallPlanes`]) and
//! one span of at most 8 fragments a row. Its fragments are bit for bit
//! the ones the general path makes: per lane the same arithmetic, and
//! each span's values from its first fragment's centre, stepped along the
//! row. Measured (callgrind, 1 thread, the rasterizer with its inlined
//! fragment stages): tiny_triangles (2-pixel triangles) ~1130 → ~950
//! instructions a triangle; tori_8lights (~4 pixels, fog, separate
//! specular) ~2010 → ~1930 (~550 of them `process_span`).
//!
//! A triangle that is not small and whose fragments only need their colour
//! stored once the early depth test is done ([`direct_writes`]) takes a
//! third path ([`direct_setup`], [`DirectSource::rows`]): its rows found by
//! the edge walk, each span's fragments made a group of [`LANES`] at a time
//! and tested against, and stored into, the buffer's memory directly, with
//! no [`Span`] between (the same values: each span's planes at its first
//! fragment's centre, stepped along the row). Measured (callgrind, 1
//! thread, 2 frames): sphere_1light (~35-pixel triangles, spans of ~6)
//! 100.0 → 92.8 M instructions; overdraw_flat (full-screen quads, flat
//! colour) 413 → 291 M, overdraw_smooth 435 → 408 M, clipped 716 → 702 M.

use super::{snap3, RasterTarget, WindowVertex};
use crate::context::Context;
use crate::enums::{Capability, CompareFunc};
use crate::error::GlResult;
use crate::fragment::{lanes, DepthTest, FragmentOps, Span, LANES, SPAN_MAX};
use crate::framebuffer::FramebufferRow;
use crate::state::PixelStoreModes;
use crate::framebuffer::quantize_depth;
use crate::vertex::attr;

mod direct;
mod occlusion;
mod small;
use direct::{direct_setup, DirectSource, DirectWalks};
use small::{SmallRows, SMALL_EXTENT};

/// A linear function of window position: `value(x, y) = c + dx·x + dy·y`.
#[derive(Copy, Clone, Debug)]
pub struct Plane {
    pub c: f64,
    pub dx: f64,
    pub dy: f64,
}

/// Lane by lane, the planes through values `v[k][j]` at the three positions
/// `p` (`inv_area2` is 1 / (2·signed area)): their value at the origin, their
/// x and y steps, and the x step rounded to f32 ([`Plane::through`]'s
/// arithmetic, in lanes).
#[inline(always)]
#[allow(clippy::type_complexity)]
fn plane_lanes<const N: usize>(p: [(f64, f64); 3], v: [[f64; N]; 3], inv_area2: f64) -> ([f64; N], [f64; N], [f64; N], [f32; N]) {
    let (e1x, e1y) = (p[1].0 - p[0].0, p[1].1 - p[0].1);
    let (e2x, e2y) = (p[2].0 - p[0].0, p[2].1 - p[0].1);
    let (mut c, mut dxs, mut dys, mut dx32) = ([0.0; N], [0.0; N], [0.0; N], [0.0f32; N]);
    for j in 0..N {
        let v0 = v[0][j];
        let (d1, d2) = (v[1][j] - v0, v[2][j] - v0);
        let dx = (d1 * e2y - d2 * e1y) * inv_area2;
        let dy = (d2 * e1x - d1 * e2x) * inv_area2;
        c[j] = v0 - dx * p[0].0 - dy * p[0].1;
        dxs[j] = dx;
        dys[j] = dy;
        dx32[j] = dx as f32;
    }
    (c, dxs, dys, dx32)
}

impl Plane {
    pub const ZERO: Plane = Plane { c: 0.0, dx: 0.0, dy: 0.0 };

    /// The plane through three (x, y, value) points; `inv_area2` is 1 / (2·signed area).
    #[inline]
    pub fn through(p: [(f64, f64); 3], v: [f64; 3], inv_area2: f64) -> Plane {
        let (e1x, e1y) = (p[1].0 - p[0].0, p[1].1 - p[0].1);
        let (e2x, e2y) = (p[2].0 - p[0].0, p[2].1 - p[0].1);
        let (d1, d2) = (v[1] - v[0], v[2] - v[0]);
        let dx = (d1 * e2y - d2 * e1y) * inv_area2;
        let dy = (d2 * e1x - d1 * e2x) * inv_area2;
        Plane { c: v[0] - dx * p[0].0 - dy * p[0].1, dx, dy }
    }

    #[inline(always)]
    pub fn at(&self, x: f64, y: f64) -> f64 {
        self.c + self.dx * x + self.dy * y
    }
}

/// The planes of a triangle's interpolated attributes (each attribute's
/// value divided by w), one array per coefficient: set up and evaluated at a
/// span's start for all attributes at once, in vector lanes, where one
/// [`Plane`] at a time cost ~28 instructions an attribute a triangle and as
/// many a span (tori_8lights: 8 attributes, spans of ~2 fragments). Entries
/// from `n` on are zero planes that nothing reads.
struct AttrPlanes<const N: usize> {
    c: [f64; N],
    dx: [f64; N],
    dy: [f64; N],
    /// `dx` in f32: the step from fragment to fragment along a row.
    dx32: [f32; N],
    /// The attribute (`vertex::attr`) entry j interpolates.
    slot: [usize; N],
    n: usize,
}

impl<const N: usize> AttrPlanes<N> {
    /// The planes through the three vertices' `attrs[k]·(1/w)`, k in
    /// `interpolated` (at most N): per entry the same arithmetic as
    /// [`Plane::through`], so the same bits.
    #[inline(always)]
    fn through(interpolated: &[usize], w: [&WindowVertex; 3], p: [(f64, f64); 3], iw: [f64; 3], inv_area2: f64) -> Self {
        // Entries past n repeat attribute 0 (read, never written): the
        // gather below then has a fixed trip count and no branch.
        let n = interpolated.len().min(N);
        let mut slot = [0usize; N];
        for (s, &k) in slot.iter_mut().zip(interpolated) {
            *s = k;
        }
        let mut a = [[0.0f32; N]; 3];
        for j in 0..N {
            let k = slot[j].min(attr::COUNT - 1);
            a[0][j] = w[0].attrs[k];
            a[1][j] = w[1].attrs[k];
            a[2][j] = w[2].attrs[k];
        }
        let v: [[f64; N]; 3] = std::array::from_fn(|k| std::array::from_fn(|j| a[k][j] as f64 * iw[k]));
        let (c, dx, dy, dx32) = plane_lanes(p, v, inv_area2);
        AttrPlanes { c, dx, dy, dx32, slot, n }
    }

    /// Every plane at (x, y), rounded to f32 (as [`Plane::at`]).
    #[inline(always)]
    fn at(&self, x: f64, y: f64) -> [f32; N] {
        let mut out = [0.0f32; N];
        for j in 0..N {
            out[j] = (self.c[j] + self.dx[j] * x + self.dy[j] * y) as f32;
        }
        out
    }
}

/// An edge function in fixed point, for pixel index x on a given row:
/// inside when `step·x + offset ≥ 0`.
#[derive(Copy, Clone, Debug)]
struct Edge {
    ax: i64,
    ay: i64,
    dx: i64,
    dy: i64,
    /// 0 when pixels exactly on the edge belong to the triangle, else −1.
    bias: i64,
}

impl Edge {
    /// Edge a→b of a counter-clockwise triangle (interior on the left).
    fn new(a: (i64, i64), b: (i64, i64)) -> Edge {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        // Left edges run downwards, bottom edges run rightwards (y up, CCW).
        let owned = dy < 0 || (dy == 0 && dx > 0);
        Edge { ax: a.0, ay: a.1, dx, dy, bias: if owned { 0 } else { -1 } }
    }

    /// The edge function (plus bias) at pixel centre (px, py), fixed point:
    /// the centre is inside this edge when it is ≥ 0.
    #[cfg(test)]
    fn value(&self, px: i64, py: i64) -> i64 {
        self.dx * (py - self.ay) - self.dy * (px - self.ax) + self.bias
    }

    /// Range of pixel indices x on the row with centre `py` (fixed point)
    /// that are inside this edge, as (lowest, highest), inclusive, by
    /// division: the reference [`EdgeWalk`] is tested against.
    #[cfg(test)]
    fn x_range(&self, py: i64) -> (i64, i64) {
        const ONE: i64 = 1 << crate::state::SUBPIXEL_BITS;
        // E(px) = dx·(py − ay) − dy·(px − ax), px = x·ONE (snapping made centres integral).
        let step = -self.dy * ONE;
        let offset = self.dx * (py - self.ay) + self.dy * self.ax + self.bias;
        if step > 0 {
            (div_ceil(-offset, step), i64::MAX)
        } else if step < 0 {
            (i64::MIN, div_floor(offset, -step))
        } else if offset >= 0 {
            (i64::MIN, i64::MAX)
        } else {
            (1, 0)
        }
    }
}

#[inline]
fn div_floor(a: i64, b: i64) -> i64 {
    a.div_euclid(b)
}

#[inline]
fn div_ceil(a: i64, b: i64) -> i64 {
    -((-a).div_euclid(b))
}

/// ⌊a / b⌋ and a − b·⌊a / b⌋ (in 0 .. b) for b > 0, from one division.
#[inline(always)]
fn floor_div_rem(a: i64, b: i64) -> (i64, i64) {
    if b <= 0 {
        // Never: callers divide by |dy|·ONE > 0 or 1. (The test lets the
        // compiler drop the division's checks for 0 and −1.)
        return (0, 0);
    }
    let (q, r) = (a / b, a % b);
    if r < 0 {
        (q - 1, r + b)
    } else {
        (q, r)
    }
}

/// One edge's bound on the columns of successive rows, stepped from row to
/// row without a division.
///
/// On the row with centre py (fixed point) the edge function at column x is
/// `−dy·ONE·x + offset`, `offset = dx·(py − ay) + dy·ax + bias`, and offset
/// grows by dx·ONE a row. With s = |dy|·ONE a left edge (dy < 0) admits
/// x ≥ −⌊offset/s⌋, a right edge (dy > 0) x ≤ ⌊offset/s⌋. ⌊offset/s⌋ is
/// carried as quotient and remainder, so a row costs two additions and a
/// compare an edge instead of a 64-bit division, and gives the same
/// integers the division did. A horizontal edge bounds rows, not columns
/// ([`flat_edge_rows`]); its walk bounds nothing.
#[derive(Copy, Clone, Debug)]
struct EdgeWalk {
    /// ⌊offset / s⌋ and offset mod s on the current row.
    q: i64,
    r: i64,
    s: i64,
    /// dx·ONE as quotient and remainder of s: the change from row to row.
    dq: i64,
    dr: i64,
    /// dy < 0: the edge gives the lowest column; dy > 0: the highest.
    left: bool,
    right: bool,
}

impl EdgeWalk {
    /// The walk of `e` from the row with pixel index `row`; `more_rows`
    /// false when that row is the only one (no step is taken).
    #[inline(always)]
    fn new(e: &Edge, row: i64, more_rows: bool) -> EdgeWalk {
        const ONE: i64 = 1 << crate::state::SUBPIXEL_BITS;
        let offset = e.dx * (row * ONE - e.ay) + e.dy * e.ax + e.bias;
        let s = if e.dy == 0 { 1 } else { e.dy.abs() * ONE };
        let (q, r) = floor_div_rem(offset, s);
        let (dq, dr) = if more_rows { floor_div_rem(e.dx * ONE, s) } else { (0, 0) };
        EdgeWalk { q, r, s, dq, dr, left: e.dy < 0, right: e.dy > 0 }
    }

    /// (lo, hi) narrowed to this edge's inside on the current row.
    #[inline(always)]
    fn clip(&self, lo: i64, hi: i64) -> (i64, i64) {
        let lo = lo.max(if self.left { -self.q } else { i64::MIN });
        let hi = hi.min(if self.right { self.q } else { i64::MAX });
        (lo, hi)
    }

    #[inline(always)]
    fn next_row(&mut self) {
        self.q += self.dq;
        self.r += self.dr;
        if self.r >= self.s {
            self.r -= self.s;
            self.q += 1;
        }
    }
}

/// The rows (inclusive) whose centres are inside horizontal edge `e`: its
/// function `dx·(py − ay) + bias` does not depend on x.
#[inline(always)]
fn flat_edge_rows(e: &Edge) -> (i64, i64) {
    const ONE: i64 = 1 << crate::state::SUBPIXEL_BITS;
    // dx·ONE·y + (bias − dx·ay) ≥ 0, solved for the row index y.
    let offset = e.bias - e.dx * e.ay;
    let q = floor_div_rem(offset, e.dx.abs() * ONE).0;
    if e.dx > 0 {
        (-q, i64::MAX)
    } else {
        (i64::MIN, q)
    }
}

/// How a draw fills polygons beyond plain coverage, decided once per draw.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct PolygonFill {
    /// GL_POLYGON_STIPPLE: row `y mod 32` of the pattern, bit `x mod 32` set
    /// where fragments survive (window coordinates).
    pub stipple: Option<[u32; 32]>,
    /// GL_POLYGON_SMOOTH: coverage of each pixel square goes to alpha.
    pub smooth: bool,
}

impl PolygonFill {
    pub fn for_draw(ctx: &Context) -> Self {
        let stipple = ctx.enabled.contains(Capability::PolygonStipple).then_some(ctx.raster.polygon_stipple);
        // An all-ones pattern changes nothing: no per-fragment work.
        let stipple = stipple.filter(|rows| rows.iter().any(|&r| r != !0));
        PolygonFill { stipple, smooth: ctx.enabled.contains(Capability::PolygonSmooth) }
    }
}

/// Kills the fragments of the span that the stipple pattern masks.
#[inline]
fn stipple_span(span: &mut Span, rows: &[u32; 32]) {
    let row = rows[span.y % 32];
    for i in 0..span.len {
        span.alive[i] &= (row >> ((span.x + i) % 32)) & 1 != 0;
    }
}

/// The 32×32 stipple bitmap in `bytes` (laid out as the unpack `modes` say,
/// rows `stride` bytes apart) as rows of bits, bit x = pixel x.
pub fn unpack_stipple(bytes: &[u8], stride: usize, modes: &PixelStoreModes) -> [u32; 32] {
    let skip = modes.skip_rows.max(0) as usize * stride * 8 + modes.skip_pixels.max(0) as usize;
    let mut rows = [0u32; 32];
    for (r, row) in rows.iter_mut().enumerate() {
        for x in 0..32 {
            let bit = skip + r * stride * 8 + x;
            let Some(&byte) = bytes.get(bit / 8) else { continue };
            let shift = if modes.lsb_first { bit % 8 } else { 7 - bit % 8 };
            if (byte >> shift) & 1 != 0 {
                *row |= 1 << x;
            }
        }
    }
    rows
}

/// glPolygonOffset for one draw: which polygon modes it applies to and
/// its two terms in window-depth units.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct PolygonOffset {
    /// GL_POLYGON_OFFSET_FILL, _LINE, _POINT.
    pub fill: bool,
    pub line: bool,
    pub point: bool,
    pub factor: f64,
    /// units · r, r the depth buffer's resolvable difference.
    pub units: f64,
}

/// The minimum resolvable difference r of a `bits`-bit depth buffer, as
/// Mesa's llvmpipe applies it (measured, `scripts/probes/fragops/f02_misc.c`):
/// one unit moves depth by 2/2²⁴ in Z24 buffers and by 2/65535 in Z16
/// buffers, i.e. two steps of the stored value. (GL leaves r to the
/// implementation; it only has to be resolvable.)
pub fn resolvable_difference(bits: u32) -> f64 {
    match bits {
        0 => 0.0,
        1..=16 => 2.0 / ((1u64 << bits) - 1) as f64,
        _ => 2.0 / (1u64 << 24) as f64,
    }
}

impl PolygonOffset {
    pub fn for_draw(ctx: &Context) -> Self {
        let on = |c| ctx.enabled.contains(c);
        let bits = ctx.framebuffer.shape().map_or(0, |fb| fb.depth_bits);
        let (factor, units) = ctx.raster.polygon_offset;
        PolygonOffset {
            fill: on(Capability::PolygonOffsetFill),
            line: on(Capability::PolygonOffsetLine),
            point: on(Capability::PolygonOffsetPoint),
            factor: factor as f64,
            units: units as f64 * resolvable_difference(bits),
        }
    }

    /// The offset for a polygon through `window` (≥ 3 vertices): factor ·
    /// max(|∂z/∂x|, |∂z/∂y|) + units · r, the slope taken from the fan
    /// triangle of largest area (all give the same for a planar polygon).
    pub fn delta(&self, window: &[WindowVertex]) -> f32 {
        let mut best = (0.0f64, 0usize);
        for i in 1..window.len().saturating_sub(1) {
            let (a, b, c) = (&window[0], &window[i], &window[i + 1]);
            let area = ((b.x - a.x) as f64 * (c.y - a.y) as f64 - (c.x - a.x) as f64 * (b.y - a.y) as f64).abs();
            if area > best.0 {
                best = (area, i);
            }
        }
        let mut slope = 0.0;
        if best.0 > 0.0 && self.factor != 0.0 {
            let (a, b, c) = (&window[0], &window[best.1], &window[best.1 + 1]);
            let pos = [a, b, c].map(|v| (v.x as f64, v.y as f64));
            let area2 = (pos[1].0 - pos[0].0) * (pos[2].1 - pos[0].1) - (pos[2].0 - pos[0].0) * (pos[1].1 - pos[0].1);
            let plane = Plane::through(pos, [a.z as f64, b.z as f64, c.z as f64], 1.0 / area2);
            slope = plane.dx.abs().max(plane.dy.abs());
        }
        let d = self.factor * slope + self.units;
        if d.is_finite() {
            d as f32
        } else {
            0.0
        }
    }
}

impl Context {
    pub fn polygon_offset(&mut self, factor: f32, units: f32) -> GlResult {
        self.state_change()?;
        self.raster.polygon_offset = (factor, units);
        Ok(())
    }

    pub fn polygon_stipple(&mut self, rows: [u32; 32]) -> GlResult {
        self.state_change()?;
        self.raster.polygon_stipple = rows;
        Ok(())
    }
}

/// Rasterizes one triangle. The attributes the target's varyings name are
/// interpolated; the constant ones (flat colours) are taken from `v[0]`.
/// Compiled for baseline x86-64 and AVX2, like `FragmentOps::process`.
///
/// The coverage setup (snapping, edges, the rows and columns of the
/// bounding box) is done here; the rest in one of two functions of their
/// own, so that the small triangles' path, most triangles of detailed
/// meshes, has its own registers and a small stack frame, not those of
/// the edge walk and its 64-fragment spans.
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
pub fn rasterize(target: &mut RasterTarget, v: [&WindowVertex; 3]) {
    /// The coverage setup, then the small path with `M` lanes of planes
    /// (none when `M` is 0) or the edge walk with `N`.
    #[multiversion::inherit_target]
    #[inline(never)]
    fn path<const M: usize, const N: usize>(target: &mut RasterTarget, v: [&WindowVertex; 3]) {
        let Some(t) = Coverage::new(target, v) else { return };
        if M > 0 && t.small {
            small::small::<M>(target, &t)
        } else {
            scan_path::<N>(target, t)
        }
    }
    /// `path` for the draws whose small triangles [`small::batches`]
    /// takes: a function of its own, chosen before `path` is called, so
    /// that `path` stays as it was for the others (deciding after the
    /// coverage setup cost tiny_triangles ~40 instructions a triangle).
    #[multiversion::inherit_target]
    #[inline(never)]
    fn batched_path<const M: usize, const N: usize>(target: &mut RasterTarget, v: [&WindowVertex; 3]) {
        let Some(t) = Coverage::new(target, v) else { return };
        if t.small {
            small::small_batched::<M>(target, &t)
        } else {
            scan_path::<N>(target, t)
        }
    }
    #[multiversion::inherit_target]
    #[inline(never)]
    fn scan_path<const N: usize>(target: &mut RasterTarget, t: Coverage) {
        // A triangle the depth buffer hides whole is not set up. (Not
        // asked of small ones: there it cost more than it saved, tori_8lights
        // +2.9 M and tiny_triangles +2.5 M instructions in 2 frames.)
        let bits = target.fb.depth_bits;
        if let Some(test) = target.early_depth.filter(|_| bits > 0) {
            if occlusion::hidden(&mut target.fb, &t, test, bits) {
                return;
            }
        }
        // Decided here, not in `path`: there the test cost small
        // triangles ~10 instructions each (tiny_triangles).
        if !t.small && direct_writes(target) {
            direct_path(target, &t)
        } else {
            scan::<N>(target, &t)
        }
    }
    #[multiversion::inherit_target]
    #[inline(never)]
    fn direct_path(target: &mut RasterTarget, t: &Coverage) {
        if let Some((source, walks)) = direct_setup(target, t) {
            direct_rows(source, &mut target.fb, &walks)
        }
    }
    /// The rows of the direct path: a function of their own, so that
    /// the loop's registers are not the setup's. `source` is its own
    /// (by value, its address taken by nothing that escapes): the groups'
    /// `black_box` then cannot change it and its constants stay in
    /// registers (read through a reference, each group reloaded and
    /// broadcast them: ~15 instructions a group in overdraw_flat).
    #[multiversion::inherit_target]
    #[inline(never)]
    fn direct_rows(source: DirectSource, fb: &mut crate::framebuffer::FramebufferView, walks: &DirectWalks) {
        source.rows(fb, walks)
    }
    if target.polygon.smooth {
        return rasterize_smooth(target, v);
    }
    // The planes of the interpolated attributes, packed, in arrays of a
    // size fixed per draw (their loops run over all of it, branch-free):
    // smooth colour alone needs 4, colour, separate specular and fog or a
    // texture unit at most 8 (tori_8lights: 8), Phong shading more. The
    // small path's lanes hold depth and 1/w too (`SmallPlanes`).
    // (The draws whose small triangles go in batches take `batched_path`.)
    let batches = small::batches(target);
    match target.interpolated.len() {
        0..=4 if batches => batched_path::<8, 4>(target, v),
        5..=6 if batches => batched_path::<8, FEW_PLANES>(target, v),
        7..=8 if batches => batched_path::<12, FEW_PLANES>(target, v),
        9..=10 if batches => batched_path::<12, { attr::COUNT }>(target, v),
        0..=4 => path::<8, 4>(target, v),
        5..=6 => path::<8, FEW_PLANES>(target, v),
        7..=8 => path::<12, FEW_PLANES>(target, v),
        9..=10 => path::<12, { attr::COUNT }>(target, v),
        _ => path::<0, { attr::COUNT }>(target, v),
    }
}

/// Whether a triangle's fragments only need their colour stored once
/// its coverage and early depth test are done: no texturing, stipple or
/// other per-fragment stage (the span path's `direct_write`).
#[inline(always)]
fn direct_writes(target: &RasterTarget) -> bool {
    target.plain_rgba && target.texturing.is_none() && target.polygon.stipple.is_none() && (target.ops.depth.is_none() || target.early_depth.is_some())
}

/// Packed attribute planes a triangle of an ordinary draw needs at most.
const FEW_PLANES: usize = 8;

/// What decides a triangle's pixels: its vertices in counter-clockwise
/// order, its edges, and the rows and columns (within the target's bounds)
/// whose centres its bounding box holds.
#[derive(Copy, Clone)]
struct Coverage<'v> {
    /// The vertices, counter-clockwise.
    w: [&'v WindowVertex; 3],
    /// The provoking vertex, for the constant attributes.
    first: &'v WindowVertex,
    edges: [Edge; 3],
    row_lo: i64,
    row_hi: i64,
    col_lo: i64,
    col_hi: i64,
    /// At most 8 columns and [`SMALL_EXTENT`] in extent: [`SmallRows`] may scan it.
    small: bool,
}

impl<'v> Coverage<'v> {
    /// `None` when the triangle covers no pixel centre this target may
    /// write for certain (zero area, outside the bounds or the view's rows).
    #[inline(always)]
    fn new(target: &RasterTarget, v: [&'v WindowVertex; 3]) -> Option<Self> {
        // Setup is written out vertex by vertex, without `array::map` closures:
        // they are not inlined here and cost a call per vertex, which small
        // triangles feel (tiny_triangles: ~240 instructions a triangle).
        let [sa, sb, sc] = snap3(v);
        let area2 = (sb.0 - sa.0) * (sc.1 - sa.1) - (sc.0 - sa.0) * (sb.1 - sa.1);
        if area2 == 0 {
            return None;
        }
        // Make the triangle counter-clockwise; attribute planes don't care.
        let (w, s) = if area2 > 0 { ([v[0], v[1], v[2]], [sa, sb, sc]) } else { ([v[0], v[2], v[1]], [sa, sc, sb]) };
        let edges = [Edge::new(s[0], s[1]), Edge::new(s[1], s[2]), Edge::new(s[2], s[0])];

        let bounds = target.bounds;
        let (min_y, max_y) = (s[0].1.min(s[1].1).min(s[2].1), s[0].1.max(s[1].1).max(s[2].1));
        let (min_x, max_x) = (s[0].0.min(s[1].0).min(s[2].0), s[0].0.max(s[1].0).max(s[2].0));
        let unit = 1i64 << crate::state::SUBPIXEL_BITS;
        // Rows and columns whose centre lies within the bounding box.
        let row_lo = div_ceil(min_y, unit).max(bounds.y as i64);
        let row_hi = div_floor(max_y, unit).min((bounds.y + bounds.height) as i64 - 1);
        let col_lo = div_ceil(min_x, unit).max(bounds.x as i64);
        let col_hi = div_floor(max_x, unit).min((bounds.x + bounds.width) as i64 - 1);
        if row_lo > row_hi || col_lo > col_hi {
            return None;
        }
        if !target.fb.owns_any_row(row_lo as usize, row_hi as usize) {
            return None;
        }
        let small = col_hi - col_lo < 8 && max_x - min_x <= SMALL_EXTENT && max_y - min_y <= SMALL_EXTENT;
        Some(Coverage { w, first: v[0], edges, row_lo, row_hi, col_lo, col_hi, small })
    }
}

/// [`rasterize`] with room for `N` interpolated attributes' planes.
#[inline(always)]
fn scan<const N: usize>(target: &mut RasterTarget, t: &Coverage) {
    let Coverage { w, first, edges, row_lo, row_hi, col_lo, col_hi, small } = *t;
    // Attribute planes over the unsnapped positions.
    let pos = [(w[0].x as f64, w[0].y as f64), (w[1].x as f64, w[1].y as f64), (w[2].x as f64, w[2].y as f64)];
    let float_area2 = (pos[1].0 - pos[0].0) * (pos[2].1 - pos[0].1) - (pos[2].0 - pos[0].0) * (pos[1].1 - pos[0].1);
    if float_area2 == 0.0 || !float_area2.is_finite() {
        return;
    }
    let inv_area2 = 1.0 / float_area2;
    let depth = Plane::through(pos, [w[0].z as f64, w[1].z as f64, w[2].z as f64], inv_area2);
    let iw = [w[0].inv_w as f64, w[1].inv_w as f64, w[2].inv_w as f64];
    let inv_w = Plane::through(pos, iw, inv_area2);
    // w = 1 at all three vertices (orthographic views): no divide per fragment.
    let perspective = !(iw[0] == 1.0 && iw[1] == 1.0 && iw[2] == 1.0);
    let planes = AttrPlanes::<N>::through(&target.interpolated, w, pos, iw, inv_area2);
    if target.varyings.tex_lod {
        let mut by_attr = [Plane::ZERO; attr::COUNT];
        for j in 0..planes.n {
            by_attr[planes.slot[j]] = Plane { c: planes.c[j], dx: planes.dx[j], dy: planes.dy[j] };
        }
        target.span.tex_planes.set(&inv_w, &by_attr);
    }
    let depth_bits = target.fb.depth_bits;
    // A stipple kills fragments after the span is filled: no early test then.
    let early_depth = target.early_depth.filter(|_| target.polygon.stipple.is_none());
    // Spans that, after fill_span, only need their colour stored skip the
    // per-fragment stage's dispatch and checks (a span is ~3 fragments in
    // sphere_1light, 1–2 in tiny_triangles, so those are a real share).
    let direct_write = target.texturing.is_none()
        && target.polygon.stipple.is_none()
        && (target.ops.depth.is_none() || early_depth.is_some())
        && target.ops.only_writes_rgba(&target.fb);

    target.rows_visited += (row_hi - row_lo + 1) as u64;
    let spans = SpanSource {
        first,
        depth: &depth,
        inv_w: &inv_w,
        planes: &planes,
        depth_bits,
        early_depth,
        // Functions for which no span fails whole by its ends never test.
        whole_tests: std::cell::Cell::new(match early_depth.map(|d| d.func) {
            Some(CompareFunc::Less | CompareFunc::Lequal | CompareFunc::Greater | CompareFunc::Gequal | CompareFunc::Never) => WHOLE_TEST_MISSES,
            _ => 0,
        }),
        perspective,
        constant: &target.constant,
        ops: &target.ops,
        texturing: target.texturing.as_ref(),
        stipple: target.polygon.stipple.as_ref(),
    };
    // The span and the framebuffer borrowed once: through `target` the
    // span's box pointer was reloaded, and its attribute rows' addresses
    // recomputed, on every row.
    let (span, fb) = (&mut *target.span, &mut target.fb);
    // A triangle at most 8 columns wide (and not tall) has its rows'
    // coverage computed in lanes, with no division; others walk their edges.
    // (Two loops: one loop choosing per row made the walk's rows spill.)
    if small {
        let mut rows = SmallRows::new(&edges, row_lo, col_lo, col_hi);
        let mut memory = fb.rows(row_lo as usize, row_hi as usize);
        for y in row_lo..=row_hi {
            let mask = rows.next_row();
            if mask == 0 {
                continue;
            }
            let Some(mut row) = memory.row(y as usize) else { continue };
            let (lo, hi) = (col_lo + mask.trailing_zeros() as i64, col_lo + 31 - mask.leading_zeros() as i64);
            spans.row(span, &mut row, y, lo, hi, direct_write);
        }
        return;
    }
    let (mut row_lo, mut row_hi) = (row_lo, row_hi);
    for e in &edges {
        if e.dy == 0 {
            let (lo, hi) = flat_edge_rows(e);
            (row_lo, row_hi) = (row_lo.max(lo), row_hi.min(hi));
        }
    }
    let more_rows = row_hi > row_lo;
    let mut walks = [
        EdgeWalk::new(&edges[0], row_lo, more_rows),
        EdgeWalk::new(&edges[1], row_lo, more_rows),
        EdgeWalk::new(&edges[2], row_lo, more_rows),
    ];
    let mut memory = fb.rows(row_lo as usize, row_hi as usize);
    for y in row_lo..=row_hi {
        let (mut lo, mut hi) = (col_lo, col_hi);
        for w in &mut walks {
            (lo, hi) = w.clip(lo, hi);
            w.next_row();
        }
        let Some(mut row) = memory.row(y as usize) else { continue };
        spans.row(span, &mut row, y, lo, hi, direct_write);
    }
}

/// What a triangle's spans are made from, fixed once its setup is done
/// (references: a copy of the planes per triangle costs ~30 moves).
struct SpanSource<'a, const N: usize> {
    /// The provoking vertex, for the constant attributes.
    first: &'a WindowVertex,
    depth: &'a Plane,
    inv_w: &'a Plane,
    planes: &'a AttrPlanes<N>,
    depth_bits: u32,
    early_depth: Option<DepthTest>,
    /// Whole-span tests this triangle may still make that reject nothing
    /// before it stops making them (a triangle in front of what it covers
    /// would pay for them at every span).
    whole_tests: std::cell::Cell<u32>,
    perspective: bool,
    /// The target's constant attributes, fragment operations, texturing
    /// and stipple (borrowed apart from its span and framebuffer).
    constant: &'a [usize],
    ops: &'a FragmentOps,
    texturing: Option<&'a crate::texture::Texturing>,
    stipple: Option<&'a [u32; 32]>,
}

impl<const N: usize> SpanSource<'_, N> {
    /// Whether the early depth test fails at every fragment of the span of
    /// `len` fragments from column x of the row at py ([`fails_whole`],
    /// with the depths `fill_span` computes at its ends).
    #[inline(always)]
    fn fails_whole(&self, row: &mut FramebufferRow, x: usize, len: usize, py: f64) -> bool {
        let Some(test) = self.early_depth else { return false };
        let (z0, dz) = (self.depth.at(x as f64 + 0.5, py), self.depth.dx);
        if !(z0.is_finite() && dz.is_finite()) {
            return false;
        }
        let z = |i: usize| quantize_depth((z0 + STEPS_F64[i] * dz) as f32, self.depth_bits);
        fails_whole(row.depth_span(x, len), z(0), z(len - 1), test.func)
    }

    /// The spans of columns lo ..= hi of row y (whose memory is `row`),
    /// filled and handed on; `direct`: they only need their colour stored
    /// (`FragmentOps::only_writes_rgba`), decided once a row, not a span.
    #[inline(always)]
    fn row(&self, span: &mut Span, row: &mut FramebufferRow, y: i64, lo: i64, hi: i64, direct: bool) {
        if direct {
            self.row_spans::<true>(span, row, y, lo, hi)
        } else {
            self.row_spans::<false>(span, row, y, lo, hi)
        }
    }

    #[inline(always)]
    fn row_spans<const DIRECT: bool>(&self, span: &mut Span, row: &mut FramebufferRow, y: i64, lo: i64, hi: i64) {
        let py = y as f64 + 0.5;
        let mut x = lo;
        while x <= hi {
            let len = ((hi - x + 1) as usize).min(SPAN_MAX);
            if len >= WHOLE_TEST_MIN && self.whole_tests.get() > 0 {
                if self.fails_whole(row, x as usize, len, py) {
                    x += len as i64;
                    self.whole_tests.set(WHOLE_TEST_MISSES);
                    continue;
                }
                self.whole_tests.set(self.whole_tests.get() - 1);
            }
            span.reset(x as usize, y as usize, len);
            let (px, bits, early, persp) = (x as f64 + 0.5, self.depth_bits, self.early_depth, self.perspective);
            let any_alive = fill_span(span, row, self.constant, self.first, self.depth, self.inv_w, self.planes, px, py, len, bits, early, persp);
            x += len as i64;
            if any_alive {
                if DIRECT {
                    crate::fragment::write_plain_rgba(row, span);
                } else {
                    if let Some(rows) = self.stipple {
                        stipple_span(span, rows);
                    }
                    self.ops.process_row(row, span, self.texturing);
                }
            }
            span.len = 0;
        }
    }
}

/// 0, 1, 2, ... : the fragment offsets within a span, as floats.
const STEPS_F32: [f32; SPAN_MAX] = {
    let mut steps = [0.0f32; SPAN_MAX];
    let mut i = 0;
    while i < SPAN_MAX {
        steps[i] = i as f32;
        i += 1;
    }
    steps
};
const STEPS_F64: [f64; SPAN_MAX] = {
    let mut steps = [0.0f64; SPAN_MAX];
    let mut i = 0;
    while i < SPAN_MAX {
        steps[i] = i as f64;
        i += 1;
    }
    steps
};

/// Writes the depth and attributes of the span's `len` fragments, starting at
/// pixel centre (px, py): each plane is evaluated once at the start and then
/// stepped along the row (in f64, so 64 steps add no visible error), which is
/// what the row loop spends its time on.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn fill_span<const N: usize>(
    span: &mut Span,
    row: &mut FramebufferRow,
    constant: &[usize],
    first: &WindowVertex,
    depth: &Plane,
    inv_w: &Plane,
    planes: &AttrPlanes<N>,
    px: f64,
    py: f64,
    len: usize,
    depth_bits: u32,
    early_depth: Option<DepthTest>,
    perspective: bool,
) -> bool {
    let groups = len.div_ceil(LANES);
    // black_box: without it the compiler hoists `STEPS · slope` for all 64
    // lanes out of the row loop, ~70 instructions a triangle, which costs a
    // triangle of a few short spans more than it saves.
    let (z0, dz) = (depth.at(px, py), std::hint::black_box(depth.dx));
    let z = |i: usize| (z0 + STEPS_F64[i] * dz) as f32;
    // The depth size decided outside the loop, so it is branch-free.
    if depth_bits <= 24 {
        lanes(&mut span.depth, groups, |i| quantize_depth(z(i), depth_bits));
    } else {
        lanes(&mut span.depth, groups, |i| quantize_depth(z(i), depth_bits));
    }
    if let Some(test) = early_depth {
        crate::fragment::depth_test(row.depth_span(span.x, len), span, test);
        span.depth_tested = true;
        if !span.any_alive() {
            return false;
        }
    }
    // 1/w at each fragment, then each attribute as (a/w)·w, one array at a
    // time, in f32 (as llvmpipe) from the f64 value at the span's start, so
    // the loops run four fragments an instruction.
    let a0 = planes.at(px, py);
    let attrs = a0.iter().zip(&planes.dx32).zip(&planes.slot).take(planes.n);
    // A span of at most LANES fragments (nearly all of them in scenes of
    // small triangles) fills one group per attribute without the group loop.
    let one_group = groups == 1;
    if perspective {
        let mut w = [0.0f32; SPAN_MAX];
        let (iw0, diw) = (inv_w.at(px, py) as f32, std::hint::black_box(inv_w.dx as f32));
        lanes(&mut w, groups, |i| 1.0 / (iw0 + STEPS_F32[i] * diw));
        if one_group {
            for ((&a, &da), &k) in attrs {
                first_lanes(&mut span.attrs[k], |i| (a + STEPS_F32[i] * da) * w[i]);
            }
        } else {
            for ((&a, &da), &k) in attrs {
                lanes(&mut span.attrs[k], groups, |i| (a + STEPS_F32[i] * da) * w[i]);
            }
        }
    } else {
        // All three 1/w are 1: the 1/w plane is exactly 1 everywhere (its
        // slopes are ±0 and its constant 1), every w is 1.0 and the product
        // by w changes no bit, so it is left out.
        if one_group {
            for ((&a, &da), &k) in attrs {
                first_lanes(&mut span.attrs[k], |i| a + STEPS_F32[i] * da);
            }
        } else {
            for ((&a, &da), &k) in attrs {
                lanes(&mut span.attrs[k], groups, |i| a + STEPS_F32[i] * da);
            }
        }
    }
    for &k in constant {
        let value = first.attrs[k];
        lanes(&mut span.attrs[k], groups, |_| value);
    }
    true
}

/// Spans at least this long are depth-tested whole first ([`fails_whole`]);
/// for shorter ones the test costs about what it may save.
const WHOLE_TEST_MIN: usize = 16;

/// Whole-span tests in a row that reject nothing after which a triangle
/// makes no more.
const WHOLE_TEST_MISSES: u32 = 2;

/// Whether the depth test `func` fails at every fragment of a span whose
/// depths run from `first` to `last`, against its pixels' `stored` depths:
/// the span's nearest (for LESS, LEQUAL; farthest for GREATER, GEQUAL)
/// depth against the farthest (nearest) stored one. Depths stepped from a
/// finite start by a finite step never turn back along a span, so its ends
/// bound it. One vectorized pass over the stored values, where the test of
/// each fragment needs the span's depths first (callgrind, one thread, one
/// frame): the heavily clipped benchmark, whose far triangles mostly fail
/// whole, 665 → 402 M instructions; textured_nearest, whose quads lie behind
/// a front one, 145 → 86 M.
#[inline(always)]
fn fails_whole(stored: &[u32], first: u32, last: u32, func: CompareFunc) -> bool {
    let (nearest, farthest) = (first.min(last), first.max(last));
    match func {
        CompareFunc::Less => nearest >= stored.iter().fold(0, |m, &s| m.max(s)),
        CompareFunc::Lequal => nearest > stored.iter().fold(0, |m, &s| m.max(s)),
        CompareFunc::Greater => farthest <= stored.iter().fold(u32::MAX, |m, &s| m.min(s)),
        CompareFunc::Gequal => farthest < stored.iter().fold(u32::MAX, |m, &s| m.min(s)),
        CompareFunc::Never => true,
        CompareFunc::Equal | CompareFunc::Notequal | CompareFunc::Always => false,
    }
}

/// `out[i] = f(i)` for the first [`LANES`] entries: [`lanes`] for one group.
#[inline(always)]
fn first_lanes<T: Copy>(out: &mut [T; SPAN_MAX], f: impl Fn(usize) -> T) {
    let group: &mut [T; LANES] = &mut out.as_chunks_mut::<LANES>().0[0];
    for (i, o) in group.iter_mut().enumerate() {
        *o = f(i);
    }
}

/// Sub-samples per pixel side for polygon smoothing (8 × 8 = 64 samples).
const SMOOTH_GRID: usize = 8;

/// GL_POLYGON_SMOOTH: every pixel whose square the triangle touches gets a
/// fragment whose coverage is the share of 8 × 8 sample points of the square
/// inside the triangle (exact for pixels wholly inside). Attributes are
/// evaluated at the pixel centre, as for aliased triangles.
fn rasterize_smooth(target: &mut RasterTarget, v: [&WindowVertex; 3]) {
    let p = v.map(|v| (v.x as f64, v.y as f64));
    let area2 = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
    if area2 == 0.0 || !area2.is_finite() {
        return;
    }
    let order = if area2 > 0.0 { [0, 1, 2] } else { [0, 2, 1] };
    let w = order.map(|i| v[i]);
    let pos = w.map(|v| (v.x as f64, v.y as f64));
    // Edge a→b of the CCW triangle: inside where e(x, y) ≥ 0.
    let edges: [(f64, f64, f64); 3] = std::array::from_fn(|k| {
        let (a, b) = (pos[k], pos[(k + 1) % 3]);
        let (nx, ny) = (-(b.1 - a.1), b.0 - a.0);
        (nx, ny, -(nx * a.0 + ny * a.1))
    });
    let inside = |x: f64, y: f64| edges.iter().all(|&(nx, ny, c)| nx * x + ny * y + c >= 0.0);
    let inv_area2 = 1.0 / area2.abs();
    let depth = Plane::through(pos, w.map(|v| v.z as f64), inv_area2);
    let inv_w = Plane::through(pos, w.map(|v| v.inv_w as f64), inv_area2);
    let mut planes = [Plane { c: 0.0, dx: 0.0, dy: 0.0 }; attr::COUNT];
    for &k in &target.interpolated {
        planes[k] = Plane::through(pos, w.map(|v| v.attrs[k] as f64 * v.inv_w as f64), inv_area2);
    }
    if target.varyings.tex_lod {
        target.span.tex_planes.set(&inv_w, &planes);
    }
    let bounds = target.bounds;
    let min_y = pos.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let max_y = pos.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    let row_lo = (min_y.floor() as i64).max(bounds.y as i64);
    let row_hi = ((max_y.ceil() as i64) - 1).min((bounds.y + bounds.height) as i64 - 1);
    let depth_bits = target.fb.depth_bits;
    let first = v[0];
    let step = 1.0 / SMOOTH_GRID as f64;
    for y in row_lo..=row_hi {
        if !target.fb.owns_row(y as usize) {
            continue;
        }
        // The triangle's x extent within the strip y .. y + 1.
        let (y0, y1) = (y as f64, y as f64 + 1.0);
        let (mut x_min, mut x_max) = (f64::INFINITY, f64::NEG_INFINITY);
        for k in 0..3 {
            let (a, b) = (pos[k], pos[(k + 1) % 3]);
            if a.1 >= y0 && a.1 <= y1 {
                x_min = x_min.min(a.0);
                x_max = x_max.max(a.0);
            }
            for yy in [y0, y1] {
                if (a.1 - yy) * (b.1 - yy) < 0.0 {
                    let x = a.0 + (yy - a.1) / (b.1 - a.1) * (b.0 - a.0);
                    x_min = x_min.min(x);
                    x_max = x_max.max(x);
                }
            }
        }
        if !(x_min <= x_max) {
            continue;
        }
        let col_lo = (x_min.floor() as i64).max(bounds.x as i64);
        let col_hi = ((x_max.ceil() as i64) - 1).max(x_min.floor() as i64).min((bounds.x + bounds.width) as i64 - 1);
        let py = y as f64 + 0.5;
        let mut x = col_lo;
        while x <= col_hi {
            let len = ((col_hi - x + 1) as usize).min(SPAN_MAX);
            target.span.reset(x as usize, y as usize, len);
            target.span.has_coverage = true;
            for i in 0..len {
                let xi = (x + i as i64) as f64;
                let corners = [(xi, y0), (xi + 1.0, y0), (xi, y1), (xi + 1.0, y1)];
                let coverage = if corners.iter().all(|&(cx, cy)| inside(cx, cy)) {
                    1.0
                } else {
                    let mut n = 0;
                    for sy in 0..SMOOTH_GRID {
                        for sx in 0..SMOOTH_GRID {
                            n += inside(xi + (sx as f64 + 0.5) * step, y0 + (sy as f64 + 0.5) * step) as u32;
                        }
                    }
                    n as f32 / (SMOOTH_GRID * SMOOTH_GRID) as f32
                };
                target.span.coverage[i] = coverage;
                target.span.alive[i] = coverage > 0.0;
                let px = xi + 0.5;
                target.span.depth[i] = quantize_depth(depth.at(px, py) as f32, depth_bits);
                let iw = inv_w.at(px, py);
                if iw > 0.0 && iw.is_finite() {
                    let w = 1.0 / iw;
                    target.set_fragment(i, first, |k| (planes[k].at(px, py) * w) as f32);
                } else {
                    target.set_fragment(i, first, |k| first.attrs[k]);
                }
            }
            if let Some(rows) = &target.polygon.stipple {
                let rows = *rows;
                stipple_span(&mut target.span, &rows);
            }
            target.flush_span();
            x += len as i64;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use super::direct::{channel_bits, compare_outcomes};
    use crate::enums::CompareFunc;
    use crate::fragment::{DepthTest, FragmentOps};
    use crate::framebuffer::{quantize_channel, ColorFormat, Framebuffer};
    use crate::raster::Varyings;
    use glam::Vec4;

    fn wv(x: f32, y: f32, color: Vec4) -> WindowVertex {
        let mut attrs = [0.0; attr::COUNT];
        attrs[attr::COLOR..attr::COLOR + 4].copy_from_slice(&color.to_array());
        WindowVertex { x, y, z: 0.5, inv_w: 1.0, attrs, edge_flag: true }
    }

    fn smooth() -> Varyings {
        Varyings { smooth: true, ..Varyings::default() }
    }

    fn draw(fb: &mut Framebuffer, tris: &[[WindowVertex; 3]]) {
        let ops = FragmentOps::REPLACE;
        let bounds = fb.bounds();
        let mut t = RasterTarget::new(fb.view(), ops, bounds, smooth());
        for tri in tris {
            rasterize(&mut t, [&tri[0], &tri[1], &tri[2]]);
        }
    }

    /// Counts how often each pixel is written by adding 1/255 in red per write,
    /// via a tiny additive pass: draw each triangle into its own buffer and sum.
    fn coverage_counts(w: usize, h: usize, tris: &[[WindowVertex; 3]]) -> Vec<u32> {
        let mut counts = vec![0u32; w * h];
        for tri in tris {
            let mut fb = Framebuffer::owned(ColorFormat::Rgba, w, h, 0, 0);
            draw(&mut fb, std::slice::from_ref(tri));
            for y in 0..h {
                for x in 0..w {
                    if fb.read_rgba(x, y)[0] > 0 {
                        counts[y * w + x] += 1;
                    }
                }
            }
        }
        counts
    }

    #[test]
    fn shared_edges_cover_each_pixel_exactly_once() {
        let red = Vec4::new(1.0, 0.0, 0.0, 1.0);
        // A square split along a diagonal, edges exactly through pixel centres.
        let (a, b, c, d) = (wv(0.5, 0.5, red), wv(6.5, 0.5, red), wv(6.5, 6.5, red), wv(0.5, 6.5, red));
        let counts = coverage_counts(8, 8, &[[a, b, c], [a, c, d]]);
        assert!(counts.iter().all(|&n| n <= 1));
        // A fan of triangles around an interior point covers its hull once.
        let centre = wv(4.3, 3.7, red);
        let ring: Vec<WindowVertex> = (0..12)
            .map(|i| {
                let t = i as f32 / 12.0 * std::f32::consts::TAU;
                wv(4.0 + 3.5 * t.cos(), 4.0 + 3.5 * t.sin(), red)
            })
            .collect();
        let fan: Vec<[WindowVertex; 3]> = (0..12).map(|i| [centre, ring[i], ring[(i + 1) % 12]]).collect();
        let counts = coverage_counts(8, 8, &fan);
        assert!(counts.iter().all(|&n| n <= 1));
        assert!(counts[4 * 8 + 4] == 1 && counts[3 * 8 + 2] == 1);
    }

    #[test]
    fn left_bottom_rule_on_an_axis_aligned_square() {
        let red = Vec4::new(1.0, 0.0, 0.0, 1.0);
        // Square with edges through the centres of columns 1 and 3, rows 1 and 3:
        // the left column and the bottom row are included, right and top not.
        let (a, b, c, d) = (wv(1.5, 1.5, red), wv(3.5, 1.5, red), wv(3.5, 3.5, red), wv(1.5, 3.5, red));
        let counts = coverage_counts(5, 5, &[[a, b, c], [a, c, d]]);
        let lit: Vec<(usize, usize)> =
            (0..25).filter(|&i| counts[i] > 0).map(|i| (i % 5, i / 5)).collect();
        assert_eq!(lit, vec![(1, 1), (2, 1), (1, 2), (2, 2)]);
    }

    #[test]
    fn colours_interpolate_at_pixel_centres() {
        let mut fb = Framebuffer::owned(ColorFormat::Rgba, 4, 1, 0, 0);
        let black = Vec4::new(0.0, 0.0, 0.0, 1.0);
        let white = Vec4::ONE;
        let tri = [wv(0.0, -1.0, black), wv(4.0, -1.0, white), wv(0.0, 3.0, black)];
        draw(&mut fb, &[tri]);
        // Along y = 0.5 the value is x/4 at the centre... minus the y part: (x - 0)/4 where
        // the plane is value = x/4 (independent of y as v2 = v0).
        assert_eq!(fb.read_rgba(0, 0)[0], quantize_channel(0.5 / 4.0));
        assert_eq!(fb.read_rgba(1, 0)[0], quantize_channel(1.5 / 4.0));
    }

    #[test]
    fn depth_is_tested_per_fragment() {
        let mut fb = Framebuffer::owned(ColorFormat::Rgba, 4, 4, 24, 0);
        let red = Vec4::new(1.0, 0.0, 0.0, 1.0);
        let mut tri = [wv(0.0, 0.0, red), wv(8.0, 0.0, red), wv(0.0, 8.0, red)];
        let ops = FragmentOps { depth: Some(DepthTest { func: CompareFunc::Less, write: true }), ..FragmentOps::REPLACE };
        let bounds = fb.bounds();
        {
            let mut t = RasterTarget::new(fb.view(), ops, bounds, smooth());
            rasterize(&mut t, [&tri[0], &tri[1], &tri[2]]);
        }
        assert_eq!(fb.depth[0], quantize_depth(0.5, 24));
        for v in &mut tri {
            v.z = 0.7f32;
            v.attrs[attr::COLOR..attr::COLOR + 4].copy_from_slice(&[0.0, 1.0, 0.0, 1.0]);
        }
        let mut t = RasterTarget::new(fb.view(), ops, bounds, smooth());
        rasterize(&mut t, [&tri[0], &tri[1], &tri[2]]);
        drop(t);
        assert_eq!(fb.read_rgba(0, 0), [255, 0, 0, 255]);
    }

    /// Spans of 16 fragments and more are first depth-tested whole, from
    /// their ends (`fails_whole`): every function, spans wholly behind, wholly
    /// in front and crossing what is stored, and the 64-fragment split.
    #[test]
    fn whole_span_tests_keep_every_fragment_outcome() {
        const W: usize = 150;
        // A rectangle over columns x0..x1, all rows, depth z0 at x = 0 to z1 at x = W.
        let quad = |fb: &mut Framebuffer, x0: f32, x1: f32, (z0, z1): (f32, f32), color: Vec4, func: CompareFunc| {
            let at = |x: f32, y: f32| {
                let mut v = wv(x, y, color);
                v.z = z0 + (z1 - z0) * x / W as f32;
                v
            };
            let ops = FragmentOps { depth: Some(DepthTest { func, write: true }), ..FragmentOps::REPLACE };
            let bounds = fb.bounds();
            let mut t = RasterTarget::new(fb.view(), ops, bounds, smooth());
            let (a, b, c, d) = (at(x0, 0.0), at(x1, 0.0), at(x1, 4.0), at(x0, 4.0));
            rasterize(&mut t, [&a, &b, &c]);
            rasterize(&mut t, [&a, &c, &d]);
        };
        let (red, green) = (Vec4::new(1.0, 0.0, 0.0, 1.0), Vec4::new(0.0, 1.0, 0.0, 1.0));
        let funcs = [CompareFunc::Less, CompareFunc::Lequal, CompareFunc::Greater, CompareFunc::Gequal, CompareFunc::Equal, CompareFunc::Never];
        for func in funcs {
            for (z0, z1) in [(0.9, 0.9), (0.1, 0.1), (0.5, 0.5), (0.2, 0.8), (0.8, 0.2)] {
                let mut fb = Framebuffer::owned(ColorFormat::Rgba, W, 4, 24, 0);
                // Stored: 0.5 over the left two thirds, 1.0 (the clear value) elsewhere.
                quad(&mut fb, 0.0, 100.0, (0.5, 0.5), red, CompareFunc::Always);
                quad(&mut fb, 0.0, W as f32, (z0, z1), green, func);
                for x in 0..W {
                    let z = z0 + (z1 - z0) * (x as f32 + 0.5) / W as f32;
                    let stored = if x < 100 { 0.5 } else { 1.0 };
                    // Pixels where the two depths are close may round either way.
                    if (z - stored).abs() < 1e-3 && z0 != z1 {
                        continue;
                    }
                    let pass = match func {
                        CompareFunc::Less => z < stored,
                        CompareFunc::Lequal => z <= stored,
                        CompareFunc::Greater => z > stored,
                        CompareFunc::Gequal => z >= stored,
                        CompareFunc::Equal => z == stored,
                        _ => false,
                    };
                    let old = if x < 100 { [255, 0, 0, 255] } else { [0, 0, 0, 0] };
                    let expected = if pass { [0, 255, 0, 255] } else { old };
                    for y in 0..4 {
                        assert_eq!(fb.read_rgba(x, y), expected, "{func:?} z {z0}..{z1} at ({x}, {y})");
                    }
                }
            }
        }
    }

    /// Pseudo-random integers in −range ..= range (xorshift from `seed`).
    fn integers_from(mut seed: u64) -> impl FnMut(i64) -> i64 {
        move |range: i64| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed % (2 * range as u64 + 1)) as i64 - range
        }
    }

    #[test]
    fn small_rows_give_the_edge_functions_coverage() {
        // Random counter-clockwise triangles up to SMALL_EXTENT on a side
        // (the limit included), anywhere in a 16k-pixel window, scanned from
        // the top of their bounding box over 8 columns: each row's mask is
        // exactly the columns where all three edge functions are ≥ 0.
        let mut next = integers_from(0x9e37_79b9_7f4a_7c15);
        let unit = 1i64 << crate::state::SUBPIXEL_BITS;
        let mut covered = 0;
        for case in 0..20_000 {
            let origin = (next(4000 * unit), next(4000 * unit));
            let mut p: Vec<(i64, i64)> = (0..3)
                .map(|_| {
                    let d = |r: i64| (r + SMALL_EXTENT) / 2;
                    (origin.0 + d(next(SMALL_EXTENT)), origin.1 + d(next(SMALL_EXTENT)))
                })
                .collect();
            if case % 5 == 0 {
                // Extreme corners: extents of exactly SMALL_EXTENT.
                p = vec![origin, (origin.0 + SMALL_EXTENT, origin.1 + next(SMALL_EXTENT).abs()), (origin.0, origin.1 + SMALL_EXTENT)];
            }
            if case % 7 == 0 {
                p[1].1 = p[0].1; // a horizontal edge
            }
            let area2 = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
            if area2 == 0 {
                continue;
            }
            if area2 < 0 {
                p.swap(1, 2);
            }
            let edges = [Edge::new(p[0], p[1]), Edge::new(p[1], p[2]), Edge::new(p[2], p[0])];
            let min_x = p.iter().map(|v| v.0).min().unwrap();
            let (min_y, max_y) = (p.iter().map(|v| v.1).min().unwrap(), p.iter().map(|v| v.1).max().unwrap());
            let max_x = p.iter().map(|v| v.0).max().unwrap();
            assert!(max_x - min_x <= SMALL_EXTENT && max_y - min_y <= SMALL_EXTENT);
            let col_lo = div_ceil(min_x, unit);
            let col_hi = (col_lo + 7).min(div_floor(max_x, unit));
            if col_hi < col_lo {
                continue;
            }
            let (row_lo, row_hi) = (div_ceil(min_y, unit), div_floor(max_y, unit));
            let mut rows = SmallRows::new(&edges, row_lo, col_lo, col_hi);
            for y in row_lo..=row_hi {
                let mask = rows.next_row();
                for j in 0..=(col_hi - col_lo) {
                    let x = col_lo + j;
                    let inside = edges.iter().all(|e| e.value(x * unit, y * unit) >= 0);
                    assert_eq!(mask >> j & 1 == 1, inside, "triangle {p:?}, pixel ({x}, {y})");
                    covered += inside as u32;
                }
                assert_eq!(mask >> (col_hi - col_lo + 1), 0);
            }
        }
        assert!(covered > 100_000, "{covered}");
    }

    #[test]
    fn direct_path_rounding_and_tests_match_the_fragment_stages() {
        // channel_bits is quantize_channel (NaN, signed zeros, out of range
        // and every f32 step around the rounding ties included).
        let mut values = vec![f32::NAN, -f32::NAN, 0.0, -0.0, 1.0, -1.0, 2.0, f32::INFINITY, f32::NEG_INFINITY, 1e-40];
        values.extend((0..=255 * 8).map(|k| k as f32 / (255.0 * 8.0)));
        values.extend((0..=255).flat_map(|k| {
            let t = (k as f32 + 0.5) / 255.0;
            [t, f32::from_bits(t.to_bits() + 1), f32::from_bits(t.to_bits() - 1)]
        }));
        for v in values {
            assert_eq!(channel_bits(v), crate::framebuffer::quantize_channel(v) as u32, "{v}");
        }
        // The outcome masks pass as the functions do.
        use CompareFunc as F;
        for func in [F::Never, F::Less, F::Equal, F::Lequal, F::Greater, F::Notequal, F::Gequal, F::Always] {
            let [lt, eq, gt] = compare_outcomes(func);
            for (a, b) in [(1u32, 2u32), (2, 2), (3, 2), (0, u32::MAX), (u32::MAX, 0)] {
                let pass = func.test(a, b);
                let mask = if a < b { lt } else if a == b { eq } else { gt };
                assert_eq!(mask == !0, pass, "{func:?} {a} {b}");
            }
        }
    }

    #[test]
    fn edge_walk_gives_the_divided_column_bounds() {
        // Random edges (horizontal and vertical ones too), walked over rows
        // from a random start, against x_range's division on every row.
        let mut next = integers_from(0x2545_f491_4f6c_dd1d);
        let unit = 1i64 << crate::state::SUBPIXEL_BITS;
        for case in 0..4000 {
            let a = (next(4000), next(4000));
            let mut b = (next(4000), next(4000));
            match case % 4 {
                0 => b.1 = a.1,
                1 => b.0 = a.0,
                _ => {}
            }
            if a == b {
                continue;
            }
            let e = Edge::new(a, b);
            let first = next(40);
            if e.dy == 0 {
                let (lo, hi) = flat_edge_rows(&e);
                for y in first..first + 40 {
                    let inside = e.x_range(y * unit).0 <= e.x_range(y * unit).1;
                    assert_eq!(inside, lo <= y && y <= hi, "edge {e:?} row {y}");
                }
                continue;
            }
            let mut walk = EdgeWalk::new(&e, first, true);
            for y in first..first + 40 {
                let (lo, hi) = e.x_range(y * unit);
                let (wlo, whi) = walk.clip(i64::MIN, i64::MAX);
                assert_eq!((wlo, whi), (lo, hi), "edge {e:?} row {y}");
                for x in [lo, hi] {
                    if x.unsigned_abs() < 1 << 40 {
                        assert!(e.value(x * unit, y * unit) >= 0);
                        let outside = if x == lo { x - 1 } else { x + 1 };
                        assert!(e.value(outside * unit, y * unit) < 0);
                    }
                }
                walk.next_row();
            }
        }
    }
}
