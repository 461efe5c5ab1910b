//! Per-fragment operations, in GL order.
//!
//! In: spans of fragments from the rasterizers (window x, y, depth already
//! quantized to the depth buffer's bits, the interpolated attributes of
//! `vertex::attr`: primary RGBA in [0, 1] at `attr::COLOR`, and whichever of
//! secondary colour, fog coordinate, texture coordinate, normal and eye
//! position the draw's [`crate::raster::Varyings`] asked for; optionally a
//! per-fragment coverage for antialiasing). Out: writes to the colour,
//! depth and stencil buffers for the fragments that survive the tests.
//!
//! The stages, in the order [`FragmentOps::process`] runs them:
//! 1. per-fragment (Phong) lighting when asked for, texturing
//!    (`crate::texture::texturing`), then the colour sum (secondary colour
//!    added: separate specular);
//! 2. fog (`crate::fog`), on RGB in float;
//! 3. coverage application: alpha ×= coverage (smooth primitives);
//! 4. alpha test, on the colour's and the reference's 8-bit values;
//! 5. stencil test and depth test, with the stencil operations;
//! 6. conversion to 8 bits (rounding half to even, as llvmpipe);
//! 7. blending or logic op, in 8-bit fixed point (see [`mul8`]);
//! 8. colour mask and write.
//!
//! A small triangle whose fragments need only stages 1 (the colour sum) and
//! 2 before they are stored hands them over as one span whose lanes come
//! from several rows ([`FragmentOps::colour_stages`], then [`rgba_words`]
//! and [`store_rgba_lanes`] row by row; `raster::triangle::small`): those
//! stages read no position, and a 4-pixel triangle then pays their fixed
//! cost once, not once for each of its 2–3 rows.
//!
//! Scissoring is done by the rasterizers (they never emit a fragment outside
//! the scissor box); dithering is accepted and does nothing (llvmpipe does
//! not dither). What a draw needs is decided once in
//! `Context::fragment_ops` (draw.rs); each stage then runs over a whole span
//! or not at all, and stages whose work depends on an enum (blend factor,
//! stencil op, logic op, compare function) choose their loop by one `match`
//! per span, so no per-pixel branch tests state that is fixed for the draw.
//!
//! Blending is llvmpipe's arithmetic for 8-bit unorm buffers, measured
//! (`scripts/probes/fragops/f01_blend.c`, `f01_fit.py`): the source colour and
//! the blend colour are first rounded to 8 bits; each product is
//! `t = a·b; (t + (t >> 8) + 128) >> 8` (≈ a rounded a·b/255); sums and
//! differences saturate to [0, 255]. This model reproduces all 143 360
//! channel values of the probe (every factor, every equation) exactly; float
//! blending followed by rounding would be off by up to 2/255 on 20–30 % of them.

use crate::enums::{BlendEquation, BlendFactor, CompareFunc, LogicOp, StencilOp};
use crate::fog::Fog;
use crate::framebuffer::{quantize_channel, FramebufferRow, FramebufferView};
use crate::vertex::attr;

/// Most fragments in one span.
pub const SPAN_MAX: usize = 64;

/// Span loops that may compute past a span's end run over whole groups of
/// this many fragments (SPAN_MAX is a multiple): a short span (sphere_1light
/// averages 3 fragments) then costs one vector iteration per array instead
/// of a scalar remainder loop. The lanes past `len` get values nothing reads.
pub const LANES: usize = 8;

/// `out[i] = f(i)` for every lane of the first `groups` groups of [`LANES`].
#[inline(always)]
pub fn lanes<T: Copy>(out: &mut [T; SPAN_MAX], groups: usize, f: impl Fn(usize) -> T) {
    lanes_update(out, groups, |i, _| f(i));
}

/// `out[i] = f(i, out[i])` for every lane of the first `groups` groups.
/// (Keep `f` one element-wise expression of lane i: the 8 lanes are
/// unrolled and then vectorized across lanes; an expression that combines
/// several arrays per lane, like packing four channels, gets vectorized
/// across those arrays instead, lane by lane.)
#[inline(always)]
pub fn lanes_update<T: Copy>(out: &mut [T; SPAN_MAX], groups: usize, f: impl Fn(usize, T) -> T) {
    for (g, chunk) in out.as_chunks_mut::<LANES>().0.iter_mut().enumerate().take(groups) {
        for (j, o) in chunk.iter_mut().enumerate() {
            *o = f(g * LANES + j, *o);
        }
    }
}

/// A run of fragments on one row, `x .. x + len`.
pub struct Span {
    pub x: usize,
    pub y: usize,
    pub len: usize,
    /// Fragments still alive.
    pub alive: [bool; SPAN_MAX],
    /// Interpolated attributes: `attrs[k][i]` is attribute k (`vertex::attr`)
    /// of fragment i. One array per attribute, so loops over a span vectorize.
    pub attrs: [[f32; SPAN_MAX]; attr::COUNT],
    pub depth: [u32; SPAN_MAX],
    /// Coverage in [0, 1] per fragment, used when `has_coverage` (smooth
    /// polygons, lines, points): the fragment's alpha is multiplied by it.
    pub coverage: [f32; SPAN_MAX],
    pub has_coverage: bool,
    /// The depth test already ran on this span, before its attributes were
    /// computed (`RasterTarget::early_depth`).
    pub depth_tested: bool,
    /// The colour as 8-bit RGBA, made by the conversion stage.
    pub rgba: [[u8; 4]; SPAN_MAX],
    /// The primitive's texture-coordinate planes, for λ (set by the
    /// triangle rasterizer when the draw's texturing needs them).
    pub tex_planes: crate::texture::TexPlanes,
}

impl Span {
    pub fn new() -> Self {
        Self {
            x: 0,
            y: 0,
            len: 0,
            alive: [true; SPAN_MAX],
            attrs: [[0.0; SPAN_MAX]; attr::COUNT],
            depth: [0; SPAN_MAX],
            coverage: [1.0; SPAN_MAX],
            has_coverage: false,
            depth_tested: false,
            rgba: [[0; 4]; SPAN_MAX],
            tex_planes: Default::default(),
        }
    }

    /// The primary colour of fragment `i`.
    #[inline]
    pub fn color(&self, i: usize) -> [f32; 4] {
        let a = &self.attrs;
        [a[attr::COLOR][i], a[attr::COLOR + 1][i], a[attr::COLOR + 2][i], a[attr::COLOR + 3][i]]
    }

    #[inline]
    pub fn set_color(&mut self, i: usize, c: [f32; 4]) {
        for (ch, v) in c.into_iter().enumerate() {
            self.attrs[attr::COLOR + ch][i] = v;
        }
    }

    /// Starts a span of `len` fragments at (x, y), all alive, full coverage.
    #[inline]
    pub fn reset(&mut self, x: usize, y: usize, len: usize) {
        debug_assert!(len <= SPAN_MAX);
        self.x = x;
        self.y = y;
        self.len = len;
        // Whole array: two vector stores, where a fill of `len` is a memset call.
        self.alive = [true; SPAN_MAX];
        self.has_coverage = false;
        self.depth_tested = false;
    }

    pub fn any_alive(&self) -> bool {
        // Eight flags at a time as one word, stopping at the first live
        // one. `Iterator::any` read one byte at a time, to the end of a
        // span the early depth test had killed whole (most of them under
        // overdraw: 27 % of the clipped benchmark's instructions); an OR
        // over the whole span cost more than that on live spans.
        let len = self.len.min(SPAN_MAX);
        let words = self.alive.as_chunks::<8>().0;
        let word = |k: usize| words.get(k).map_or(0, |w| u64::from_ne_bytes(w.map(u8::from)));
        for k in 0..len / 8 {
            if word(k) != 0 {
                return true;
            }
        }
        let rest = len % 8;
        rest > 0 && word(len / 8) & (u64::MAX >> (64 - 8 * rest)) != 0
    }
}

impl Default for Span {
    fn default() -> Self {
        Self::new()
    }
}

/// The depth test of a draw.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct DepthTest {
    pub func: CompareFunc,
    pub write: bool,
}

/// The alpha test: `alpha8 FUNC reference8` (both rounded to 8 bits, as
/// llvmpipe compares them: measured by `f02_misc.c`).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct AlphaTest {
    pub func: CompareFunc,
    pub reference: u8,
}

/// The stencil test and operations of a draw (one set for both faces: GL 1.x).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct StencilTest {
    pub func: CompareFunc,
    /// Reference, already clamped to the buffer's range.
    pub reference: u8,
    pub value_mask: u8,
    pub write_mask: u8,
    /// Stencil test fails / passes but depth fails / both pass.
    pub fail: StencilOp,
    pub depth_fail: StencilOp,
    pub pass: StencilOp,
}

/// Blending of a draw: factors for RGB and for alpha, the equations, the
/// blend colour in 8 bits.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Blend {
    pub src_rgb: BlendFactor,
    pub dst_rgb: BlendFactor,
    pub src_alpha: BlendFactor,
    pub dst_alpha: BlendFactor,
    pub equation: BlendEquation,
    pub color: [u8; 4],
}

/// The per-fragment work a draw needs, decided once per draw.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct FragmentOps {
    /// Per-fragment lighting (GL_WIN_phong_shading): the first stage.
    pub phong: Option<crate::lighting::PhongFragments>,
    /// Colour sum: the secondary colour added to the primary (after
    /// texturing, before fog).
    pub color_sum: bool,
    /// `None` when fog is off.
    pub fog: Option<Fog>,
    pub alpha: Option<AlphaTest>,
    /// `None` when the stencil test is off or there is no stencil buffer.
    pub stencil: Option<StencilTest>,
    /// `None` when the depth test is off or there is no depth buffer.
    pub depth: Option<DepthTest>,
    /// `None` when blending is off (or a logic op replaces it).
    pub blend: Option<Blend>,
    pub logic_op: Option<LogicOp>,
    /// Colour write mask R, G, B, A.
    pub color_mask: [bool; 4],
}

impl FragmentOps {
    /// No test, no fog, no blending: fragments are written as they come.
    pub const REPLACE: FragmentOps = FragmentOps {
        phong: None,
        color_sum: false,
        fog: None,
        alpha: None,
        stencil: None,
        depth: None,
        blend: None,
        logic_op: None,
        color_mask: [true; 4],
    };

    /// What the context's state asks of the next draw's fragments.
    pub fn for_draw(ctx: &crate::context::Context) -> FragmentOps {
        use crate::enums::Capability as C;
        let on = |cap| ctx.enabled.contains(cap);
        let f = &ctx.fragment;
        let (depth_bits, stencil_bits) = ctx.framebuffer.shape().map_or((0, 0), |fb| (fb.depth_bits, fb.stencil_bits));
        let depth = (depth_bits > 0 && on(C::DepthTest)).then_some(DepthTest { func: f.depth_func, write: f.depth_mask });
        let stencil = (stencil_bits > 0 && on(C::StencilTest)).then(|| {
            let s = &f.stencil;
            let max = ((1u32 << stencil_bits.min(8)) - 1) as i32;
            StencilTest {
                func: s.func,
                reference: s.reference.clamp(0, max) as u8,
                value_mask: s.value_mask as u8,
                write_mask: s.write_mask as u8,
                fail: s.fail,
                depth_fail: s.depth_fail,
                pass: s.depth_pass,
            }
        });
        let alpha = (on(C::AlphaTest) && f.alpha_func != CompareFunc::Always)
            .then_some(AlphaTest { func: f.alpha_func, reference: quantize_channel(f.alpha_ref) });
        let logic_op = (on(C::ColorLogicOp) && f.logic_op != LogicOp::Copy).then_some(f.logic_op);
        let b = &f.blend;
        let blend = (on(C::Blend) && !on(C::ColorLogicOp)).then_some(Blend {
            src_rgb: b.src_rgb,
            dst_rgb: b.dst_rgb,
            src_alpha: b.src_alpha,
            dst_alpha: b.dst_alpha,
            equation: b.equation,
            color: b.color.map(quantize_channel),
        });
        let fog = on(C::Fog).then(|| Fog::new(&ctx.fog));
        FragmentOps {
            phong: ctx.phong_fragments(),
            color_sum: ctx.color_sum(),
            fog,
            alpha,
            stencil,
            depth,
            blend,
            logic_op,
            color_mask: if ctx.draws_color() { f.color_mask } else { [false; 4] },
        }
    }

    /// Runs every enabled operation on `span` and writes the survivors.
    ///
    /// Compiled twice, for baseline x86-64 and for AVX2 (chosen once at run
    /// time by `multiversion`, whose generated dispatch is the only unsafe
    /// code involved): the span loops run eight lanes wide where the CPU has
    /// them. Floating-point results are the same in both (no contraction into
    /// FMA happens without an explicit `mul_add`).
    #[inline]
    pub fn process(&self, fb: &mut FramebufferView, span: &mut Span) {
        self.process_textured(fb, span, None);
    }

    /// Whether a span these operations get, once its depth test (if any)
    /// has run, only needs its colour converted and stored: no lighting,
    /// colour sum, fog, alpha or stencil test, blending or logic op, all
    /// four channels written, an RGBA buffer. [`write_plain_rgba`] then does
    /// all of [`FragmentOps::process`] (coverage and texturing aside: the
    /// caller knows it has none). Inlined: a triangle asks it once, and a
    /// call there spills the setup's registers (~40 instructions).
    #[inline(always)]
    pub fn only_writes_rgba(&self, fb: &FramebufferView) -> bool {
        !self.color_sum && self.fog.is_none() && self.only_colour_stages(fb)
    }

    /// Whether a span these operations get, once its depth test (if any)
    /// has run, needs at most the colour sum and fog before its colour is
    /// stored: [`FragmentOps::only_writes_rgba`] but for those two stages,
    /// both per fragment. Such fragments may come in a batch from several
    /// rows ([`FragmentOps::colour_stages`], then [`store_rgba_lanes`] row
    /// by row: the small-triangle path).
    #[inline(always)]
    pub fn only_colour_stages(&self, fb: &FramebufferView) -> bool {
        self.phong.is_none()
            && self.alpha.is_none()
            && self.stencil.is_none()
            && self.logic_op.is_none()
            && self.blend.is_none()
            && self.color_mask == [true; 4]
            && fb.layout.format == crate::framebuffer::ColorFormat::Rgba
    }

    /// The colour sum and fog, the stages [`FragmentOps::only_colour_stages`]
    /// allows, on lanes `0..span.len` (which may lie on different rows:
    /// neither stage reads a position).
    #[inline(always)]
    pub fn colour_stages(&self, span: &mut Span) {
        if self.color_sum {
            color_sum(span);
        }
        if let Some(fog) = &self.fog {
            fog.apply(span);
        }
    }

    /// [`FragmentOps::process`] with the draw's texturing (after lighting,
    /// before the colour sum and fog). Fragments of a row `fb` does not
    /// own are dropped.
    #[inline]
    pub fn process_textured(&self, fb: &mut FramebufferView, span: &mut Span, texturing: Option<&crate::texture::Texturing>) {
        if let Some(mut row) = fb.row(span.y) {
            process_span(self, &mut row, span, texturing);
        }
    }

    /// [`FragmentOps::process_textured`] on a row already looked up.
    #[inline]
    pub fn process_row(&self, row: &mut FramebufferRow, span: &mut Span, texturing: Option<&crate::texture::Texturing>) {
        process_span(self, row, span, texturing);
    }
}

/// The body of [`FragmentOps::process`] (a free function: `multiversion` takes no methods).
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
fn process_span(ops: &FragmentOps, fb: &mut FramebufferRow, span: &mut Span, texturing: Option<&crate::texture::Texturing>) {
    if let Some(phong) = &ops.phong {
        phong.shade_span(span);
    }
    if let Some(texturing) = texturing {
        texturing.apply(span);
    }
    if ops.color_sum {
        color_sum(span);
    }
    if let Some(fog) = &ops.fog {
        fog.apply(span);
    }
    if span.has_coverage {
        apply_coverage(span);
    }
    if let Some(alpha) = ops.alpha {
        alpha_test(span, alpha);
    }
    if let Some(stencil) = ops.stencil {
        stencil_and_depth(fb, span, stencil, ops.depth);
    } else if let Some(depth) = ops.depth.filter(|_| !span.depth_tested) {
        depth_test(fb.depth_span(span.x, span.len), span, depth);
    }
    // A span whose depth test ran early was only handed on with survivors.
    let may_have_died = ops.alpha.is_some() || ops.stencil.is_some() || (ops.depth.is_some() && !span.depth_tested);
    if may_have_died && !span.any_alive() {
        return;
    }
    let plain_rgba = ops.logic_op.is_none()
        && ops.blend.is_none()
        && ops.color_mask == [true; 4]
        && fb.format == crate::framebuffer::ColorFormat::Rgba;
    if plain_rgba {
        write_rgba_direct(fb, span);
        return;
    }
    to_bytes(span);
    if let Some(op) = ops.logic_op {
        logic_op(fb, span, op);
    } else if let Some(blend) = ops.blend {
        blend_span(fb, span, &blend);
    }
    write_color(fb, span, ops.color_mask);
}

#[inline(always)]
fn apply_coverage(span: &mut Span) {
    for i in 0..span.len {
        span.attrs[attr::COLOR + 3][i] *= span.coverage[i];
    }
}

/// Runs `$body` with `$cmp` bound to the comparison `func` names: one copy
/// of the loop per function, each with its comparison inlined.
macro_rules! with_compare {
    ($func:expr, $cmp:ident => $body:block) => {
        match $func {
            CompareFunc::Never => { let $cmp = |_: u32, _: u32| false; $body }
            CompareFunc::Less => { let $cmp = |a: u32, b: u32| a < b; $body }
            CompareFunc::Equal => { let $cmp = |a: u32, b: u32| a == b; $body }
            CompareFunc::Lequal => { let $cmp = |a: u32, b: u32| a <= b; $body }
            CompareFunc::Greater => { let $cmp = |a: u32, b: u32| a > b; $body }
            CompareFunc::Notequal => { let $cmp = |a: u32, b: u32| a != b; $body }
            CompareFunc::Gequal => { let $cmp = |a: u32, b: u32| a >= b; $body }
            CompareFunc::Always => { let $cmp = |_: u32, _: u32| true; $body }
        }
    };
}

#[inline(always)]
fn alpha_test(span: &mut Span, test: AlphaTest) {
    let reference = test.reference as u32;
    with_compare!(test.func, cmp => {
        for i in 0..span.len {
            span.alive[i] &= cmp(quantize_channel(span.attrs[attr::COLOR + 3][i]) as u32, reference);
        }
    });
}

/// The colour sum: primary RGB += secondary RGB, clamped to [0, 1]. Over
/// whole groups of lanes, and the secondary colour borrowed, not copied
/// (a copy of its 256-byte array per channel and a scalar loop were ~45
/// instructions a span of 2 fragments in tori_8lights).
#[inline(always)]
fn color_sum(span: &mut Span) {
    // One group (small triangles' spans) without the group loop's set-up.
    if span.len <= LANES {
        color_sum_group(span, 0);
        return;
    }
    for g in 0..span.len.div_ceil(LANES).min(SPAN_MAX / LANES) {
        color_sum_group(span, g);
    }
}

#[inline(always)]
fn color_sum_group(span: &mut Span, g: usize) {
    for ch in 0..3 {
        // A copy of the group: no aliasing between the two arrays to rule out.
        let Some(&secondary) = span.attrs[attr::SPECULAR + ch].as_chunks::<LANES>().0.get(g) else { return };
        let Some(primary) = span.attrs[attr::COLOR + ch].as_chunks_mut::<LANES>().0.get_mut(g) else { return };
        for (p, &s) in primary.iter_mut().zip(&secondary) {
            *p = (*p + s).min(1.0);
        }
    }
}

/// The depth test of `span` against `stored`, its pixels' stored depths
/// (exactly `span.len` of them): a fragment stays alive if it was and
/// `depth FUNC stored` holds (u32, unsigned: 16-, 24- and 32-bit buffers
/// alike); with `write`, its depth replaces the stored one.
///
/// One pass over fixed-size groups (straight-line vector code, nothing read
/// past `stored`): whole groups of [`LANES`], then the remainder as at most
/// one group of 4, one of 2 and one of 1. Spans shorter than [`LANES`] (small
/// triangles: ~2 fragments in tori_8lights) take a scalar loop, cheapest
/// there. Before, three loops over the span's length (outcome, store,
/// flags), each a 32-wide body with 4-wide and scalar remainders, the first
/// not vectorized at all, were ~24 % of the clipped benchmark (spans of ~42
/// fragments); this made it 1293 M → 1099 M instructions (callgrind, one
/// thread). (An 8-wide last group overlapping the one before, its old lanes
/// masked off, measured worse: the masks split it into pieces.)
#[inline(always)]
pub(crate) fn depth_test(stored: &mut [u32], span: &mut Span, test: DepthTest) {
    let len = span.len.min(SPAN_MAX);
    let stored = &mut stored[..len];
    with_compare!(test.func, cmp => {
        if test.write {
            depth_groups::<true>(stored, &span.depth, &mut span.alive, cmp)
        } else {
            depth_groups::<false>(stored, &span.depth, &mut span.alive, cmp)
        }
    });
}

/// [`depth_test`] with its function and write flag fixed.
#[inline(always)]
fn depth_groups<const WRITE: bool>(
    stored: &mut [u32],
    depth: &[u32; SPAN_MAX],
    alive: &mut [bool; SPAN_MAX],
    cmp: impl Fn(u32, u32) -> bool + Copy,
) {
    let len = stored.len();
    if len < LANES {
        // A scalar loop is cheapest for the few fragments of a short span.
        for i in 0..len {
            let pass = alive[i] & cmp(depth[i], stored[i]);
            if WRITE && pass {
                stored[i] = depth[i];
            }
            alive[i] = pass;
        }
        return;
    }
    let (groups, rest) = stored.as_chunks_mut::<LANES>();
    let full = groups.len() * LANES;
    for ((s, d), a) in groups.iter_mut().zip(depth.as_chunks::<LANES>().0).zip(alive.as_chunks_mut::<LANES>().0) {
        depth_group::<LANES, WRITE>(s, d, a, cmp);
    }
    // The remainder (under LANES) as at most one group of 4, of 2 and of 1.
    let mut k = 0;
    if let Some(s) = rest.get_mut(k..).and_then(|r| r.first_chunk_mut::<4>()) {
        depth_window::<4, WRITE>(s, depth, alive, full + k, cmp);
        k += 4;
    }
    if let Some(s) = rest.get_mut(k..).and_then(|r| r.first_chunk_mut::<2>()) {
        depth_window::<2, WRITE>(s, depth, alive, full + k, cmp);
        k += 2;
    }
    if let Some(s) = rest.get_mut(k..).and_then(|r| r.first_chunk_mut::<1>()) {
        depth_window::<1, WRITE>(s, depth, alive, full + k, cmp);
    }
}

/// [`depth_group`] on the `W` stored depths `s` of the fragments from `at`.
#[inline(always)]
fn depth_window<const W: usize, const WRITE: bool>(
    s: &mut [u32; W],
    depth: &[u32; SPAN_MAX],
    alive: &mut [bool; SPAN_MAX],
    at: usize,
    cmp: impl Fn(u32, u32) -> bool + Copy,
) {
    let d = depth.get(at..).and_then(|d| d.first_chunk::<W>());
    let a = alive.get_mut(at..).and_then(|a| a.first_chunk_mut::<W>());
    if let (Some(d), Some(a)) = (d, a) {
        depth_group::<W, WRITE>(s, d, a, cmp);
    }
}

/// The depth test of `W` fragments, branch-free.
#[inline(always)]
fn depth_group<const W: usize, const WRITE: bool>(
    stored: &mut [u32; W],
    depth: &[u32; W],
    alive: &mut [bool; W],
    cmp: impl Fn(u32, u32) -> bool,
) {
    // The outcome as u32 lane masks, selected by bit operations: a `bool`
    // select of two loads becomes a select of their addresses, scalar.
    let mut pass = [0u32; W];
    for j in 0..W {
        pass[j] = (alive[j] as u32 & cmp(depth[j], stored[j]) as u32).wrapping_neg();
    }
    if WRITE {
        for j in 0..W {
            stored[j] = (depth[j] & pass[j]) | (stored[j] & !pass[j]);
        }
    }
    for j in 0..W {
        alive[j] = pass[j] != 0;
    }
}

/// The early depth test of the fragments in lanes `depth[..n]` against
/// `stored` (n = `stored.len()`, the pixels' stored depths): `alive[i]`
/// becomes the outcome (whatever it was), and with `test.write` a passing
/// depth is stored. Whether any passed. Scalar, as [`depth_groups`] for
/// short spans: a small triangle's rows have ~2 fragments.
#[inline(always)]
pub(crate) fn depth_test_lanes(stored: &mut [u32], depth: &[u32], alive: &mut [bool], test: DepthTest) -> bool {
    let mut any = false;
    with_compare!(test.func, cmp => {
        for ((s, &d), a) in stored.iter_mut().zip(depth).zip(alive.iter_mut()) {
            let pass = cmp(d, *s);
            if test.write && pass {
                *s = d;
            }
            *a = pass;
            any |= pass;
        }
    });
    any
}

/// A stencil operation applied to a stored value.
#[inline(always)]
fn stencil_value(op: StencilOp, old: u8, reference: u8) -> u8 {
    match op {
        StencilOp::Keep => old,
        StencilOp::Zero => 0,
        StencilOp::Replace => reference,
        StencilOp::Incr => old.saturating_add(1),
        StencilOp::Decr => old.saturating_sub(1),
        StencilOp::Invert => !old,
        StencilOp::IncrWrap => old.wrapping_add(1),
        StencilOp::DecrWrap => old.wrapping_sub(1),
    }
}

/// Stencil test, then the depth test for the fragments that pass it, then
/// the stencil operation each fragment's outcome selects.
#[inline(always)]
fn stencil_and_depth(fb: &mut FramebufferRow, span: &mut Span, st: StencilTest, depth: Option<DepthTest>) {
    let len = span.len;
    // 0: stencil failed, 1: depth failed, 2: both passed; 3: dead already.
    let mut outcome = [3u8; SPAN_MAX];
    {
        let stencil = fb.stencil_span(span.x, len);
        let masked_ref = (st.reference & st.value_mask) as u32;
        let mask = st.value_mask;
        with_compare!(st.func, cmp => {
            for i in 0..len {
                if span.alive[i] {
                    let pass = cmp(masked_ref, (stencil[i] & mask) as u32);
                    outcome[i] = if pass { 2 } else { 0 };
                    span.alive[i] = pass;
                }
            }
        });
    }
    if let Some(depth) = depth {
        depth_test(fb.depth_span(span.x, len), span, depth);
        for i in 0..len {
            if outcome[i] == 2 && !span.alive[i] {
                outcome[i] = 1;
            }
        }
    }
    let ops = [st.fail, st.depth_fail, st.pass];
    if ops.iter().all(|&op| op == StencilOp::Keep) || st.write_mask == 0 {
        return;
    }
    let stencil = fb.stencil_span(span.x, len);
    let wm = st.write_mask;
    for i in 0..len {
        if let Some(&op) = ops.get(outcome[i] as usize) {
            let old = stencil[i];
            let new = stencil_value(op, old, st.reference);
            stencil[i] = (old & !wm) | (new & wm);
        }
    }
}

/// Conversion and write fused for the common case (no blending or logic op,
/// all channels written, an RGBA buffer): each fragment becomes one u32 from
/// the four channel arrays and is selected against the stored pixel, all in
/// vector lanes; the separate byte-per-channel conversion does not vectorize.
#[inline(always)]
pub fn write_plain_rgba(fb: &mut FramebufferRow, span: &Span) {
    write_rgba_direct(fb, span);
}

#[inline(always)]
fn write_rgba_direct(fb: &mut FramebufferRow, span: &Span) {
    let len = span.len;
    let c = attr::COLOR;
    let (r, g, b, a) = (&span.attrs[c], &span.attrs[c + 1], &span.attrs[c + 2], &span.attrs[c + 3]);
    if len <= LANES {
        // One group (nearly every span of small triangles): its words in an
        // array of one group, where zeroing the whole span's array was 8
        // vector stores a span.
        let group = |c: &[f32; SPAN_MAX]| -> [f32; LANES] { c.as_chunks::<LANES>().0[0] };
        let rgba = [group(r), group(g), group(b), group(a)];
        write_rgba_group(fb, span.x, len, &span.alive, &rgba);
        return;
    }
    let row = fb.color_span(span.x, len);
    // One channel at a time (see `lanes_update`).
    let mut words = [0u32; SPAN_MAX];
    let groups = len.div_ceil(LANES);
    lanes(&mut words, groups, |i| quantize_channel(r[i]) as u32);
    lanes_update(&mut words, groups, |i, w| w | (quantize_channel(g[i]) as u32) << 8);
    lanes_update(&mut words, groups, |i, w| w | (quantize_channel(b[i]) as u32) << 16);
    lanes_update(&mut words, groups, |i, w| w | (quantize_channel(a[i]) as u32) << 24);
    for ((px, &new), &alive) in row.chunks_exact_mut(4).zip(&words).zip(&span.alive) {
        let old = u32::from_le_bytes([px[0], px[1], px[2], px[3]]);
        px.copy_from_slice(&(if alive { new } else { old }).to_le_bytes());
    }
}

/// [`write_plain_rgba`] of a span of at most [`LANES`] fragments from
/// column `x`, its colour given as one group of lanes per channel. The
/// pixels are stored one by one: for spans of one to three fragments that
/// is cheaper than a masked vector of eight (tori_8lights: ~35
/// instructions a span more, measured).
#[inline(always)]
pub fn write_rgba_group(fb: &mut FramebufferRow, x: usize, len: usize, alive: &[bool; SPAN_MAX], rgba: &[[f32; LANES]; 4]) {
    let mut words = [0u32; LANES];
    for (w, &r) in words.iter_mut().zip(&rgba[0]) {
        *w = quantize_channel(r) as u32;
    }
    for (w, &g) in words.iter_mut().zip(&rgba[1]) {
        *w |= (quantize_channel(g) as u32) << 8;
    }
    for (w, &b) in words.iter_mut().zip(&rgba[2]) {
        *w |= (quantize_channel(b) as u32) << 16;
    }
    for (w, &a) in words.iter_mut().zip(&rgba[3]) {
        *w |= (quantize_channel(a) as u32) << 24;
    }
    let row = fb.color_span(x, len);
    for ((px, &new), &alive) in row.chunks_exact_mut(4).zip(&words).zip(alive) {
        let old = u32::from_le_bytes([px[0], px[1], px[2], px[3]]);
        px.copy_from_slice(&(if alive { new } else { old }).to_le_bytes());
    }
}

/// The colour of the first `groups` groups of lanes as RGBA8 words (the
/// conversion of [`write_plain_rgba`]), for [`store_rgba_lanes`].
#[inline(always)]
pub fn rgba_words(span: &Span, groups: usize) -> [u32; SPAN_MAX] {
    let c = attr::COLOR;
    let (r, g, b, a) = (&span.attrs[c], &span.attrs[c + 1], &span.attrs[c + 2], &span.attrs[c + 3]);
    // One channel at a time (see `lanes_update`).
    let mut words = [0u32; SPAN_MAX];
    lanes(&mut words, groups, |i| quantize_channel(r[i]) as u32);
    lanes_update(&mut words, groups, |i, w| w | (quantize_channel(g[i]) as u32) << 8);
    lanes_update(&mut words, groups, |i, w| w | (quantize_channel(b[i]) as u32) << 16);
    lanes_update(&mut words, groups, |i, w| w | (quantize_channel(a[i]) as u32) << 24);
    words
}

/// Stores `words` (RGBA8, [`rgba_words`]) to the `len` pixels from column
/// `x` of an RGBA row, one pixel a word, where `alive` (the same lanes)
/// holds.
#[inline(always)]
pub fn store_rgba_lanes(fb: &mut FramebufferRow, x: usize, len: usize, words: &[u32], alive: &[bool]) {
    let row = fb.color_span(x, len);
    for ((px, &new), &alive) in row.chunks_exact_mut(4).zip(words).zip(alive) {
        if alive {
            px.copy_from_slice(&new.to_le_bytes());
        }
    }
}

#[inline(always)]
fn to_bytes(span: &mut Span) {
    for ch in 0..4 {
        let channel = &span.attrs[attr::COLOR + ch];
        for i in 0..span.len {
            span.rgba[i][ch] = quantize_channel(channel[i]);
        }
    }
}

/// The destination pixels under `span` as RGBA (alpha 255 without an alpha channel).
#[inline(always)]
fn read_destination(fb: &mut FramebufferRow, span: &Span, out: &mut [[u8; 4]; SPAN_MAX]) {
    let format = fb.format;
    let (rgb, alpha) = format.offsets();
    let bpp = format.bytes_per_pixel();
    let row = fb.color_span(span.x, span.len);
    for (px, o) in row.chunks_exact(bpp).zip(out.iter_mut()) {
        *o = [px[rgb[0]], px[rgb[1]], px[rgb[2]], alpha.map_or(255, |a| px[a])];
    }
}

/// a·b/255 as llvmpipe rounds it for 8-bit unorm values (within 0.51 of the
/// exact quotient; not always the nearest integer).
#[inline(always)]
pub fn mul8(a: u8, b: u8) -> u8 {
    let t = a as u32 * b as u32;
    ((t + (t >> 8) + 0x80) >> 8) as u8
}

/// Fills `out[i][ch]` for `ch` in `channels` with factor `f` (one loop per factor).
fn blend_factors(
    f: BlendFactor,
    channels: std::ops::Range<usize>,
    len: usize,
    src: &[[u8; 4]; SPAN_MAX],
    dst: &[[u8; 4]; SPAN_MAX],
    constant: [u8; 4],
    out: &mut [[u8; 4]; SPAN_MAX],
) {
    let alpha_slot = channels.start == 3;
    let (c0, c1) = (channels.start, channels.end);
    use BlendFactor as F;
    match f {
        F::Zero => fill(out, len, c0, c1, |_, _| 0),
        F::One => fill(out, len, c0, c1, |_, _| 255),
        F::SrcColor => fill(out, len, c0, c1, |i, ch| src[i][ch]),
        F::OneMinusSrcColor => fill(out, len, c0, c1, |i, ch| 255 - src[i][ch]),
        F::DstColor => fill(out, len, c0, c1, |i, ch| dst[i][ch]),
        F::OneMinusDstColor => fill(out, len, c0, c1, |i, ch| 255 - dst[i][ch]),
        F::SrcAlpha => fill(out, len, c0, c1, |i, _| src[i][3]),
        F::OneMinusSrcAlpha => fill(out, len, c0, c1, |i, _| 255 - src[i][3]),
        F::DstAlpha => fill(out, len, c0, c1, |i, _| dst[i][3]),
        F::OneMinusDstAlpha => fill(out, len, c0, c1, |i, _| 255 - dst[i][3]),
        F::ConstantColor => fill(out, len, c0, c1, |_, ch| constant[ch]),
        F::OneMinusConstantColor => fill(out, len, c0, c1, |_, ch| 255 - constant[ch]),
        F::ConstantAlpha => fill(out, len, c0, c1, |_, _| constant[3]),
        F::OneMinusConstantAlpha => fill(out, len, c0, c1, |_, _| 255 - constant[3]),
        F::SrcAlphaSaturate if alpha_slot => fill(out, len, c0, c1, |_, _| 255),
        F::SrcAlphaSaturate => fill(out, len, c0, c1, |i, _| src[i][3].min(255 - dst[i][3])),
    }
}

/// `out[i][ch] = g(i, ch)` for the span's fragments and channels `c0..c1`.
#[inline(always)]
fn fill(out: &mut [[u8; 4]; SPAN_MAX], len: usize, c0: usize, c1: usize, g: impl Fn(usize, usize) -> u8) {
    for (i, o) in out[..len].iter_mut().enumerate() {
        for ch in c0..c1 {
            o[ch] = g(i, ch);
        }
    }
}

#[inline(always)]
fn blend_span(fb: &mut FramebufferRow, span: &mut Span, blend: &Blend) {
    let len = span.len;
    let mut dst = [[0u8; 4]; SPAN_MAX];
    read_destination(fb, span, &mut dst);
    let src = span.rgba;
    let (mut sf, mut df) = ([[0u8; 4]; SPAN_MAX], [[0u8; 4]; SPAN_MAX]);
    if !matches!(blend.equation, BlendEquation::Min | BlendEquation::Max) {
        blend_factors(blend.src_rgb, 0..3, len, &src, &dst, blend.color, &mut sf);
        blend_factors(blend.src_alpha, 3..4, len, &src, &dst, blend.color, &mut sf);
        blend_factors(blend.dst_rgb, 0..3, len, &src, &dst, blend.color, &mut df);
        blend_factors(blend.dst_alpha, 3..4, len, &src, &dst, blend.color, &mut df);
    }
    let out = &mut span.rgba;
    match blend.equation {
        BlendEquation::Add => fill(out, len, 0, 4, |i, c| mul8(src[i][c], sf[i][c]).saturating_add(mul8(dst[i][c], df[i][c]))),
        BlendEquation::Subtract => {
            fill(out, len, 0, 4, |i, c| mul8(src[i][c], sf[i][c]).saturating_sub(mul8(dst[i][c], df[i][c])))
        }
        BlendEquation::ReverseSubtract => {
            fill(out, len, 0, 4, |i, c| mul8(dst[i][c], df[i][c]).saturating_sub(mul8(src[i][c], sf[i][c])))
        }
        // GL 1.4: MIN and MAX ignore the factors.
        BlendEquation::Min => fill(out, len, 0, 4, |i, c| src[i][c].min(dst[i][c])),
        BlendEquation::Max => fill(out, len, 0, 4, |i, c| src[i][c].max(dst[i][c])),
    }
}

#[inline(always)]
fn logic_op(fb: &mut FramebufferRow, span: &mut Span, op: LogicOp) {
    let len = span.len;
    let mut dst = [[0u8; 4]; SPAN_MAX];
    read_destination(fb, span, &mut dst);
    let src = span.rgba;
    let out = &mut span.rgba;
    #[inline(always)]
    fn run(out: &mut [[u8; 4]; SPAN_MAX], len: usize, src: &[[u8; 4]; SPAN_MAX], dst: &[[u8; 4]; SPAN_MAX], f: impl Fn(u8, u8) -> u8) {
        fill(out, len, 0, 4, |i, c| f(src[i][c], dst[i][c]))
    }
    use LogicOp as L;
    match op {
        L::Clear => run(out, len, &src, &dst, |_, _| 0),
        L::And => run(out, len, &src, &dst, |s, d| s & d),
        L::AndReverse => run(out, len, &src, &dst, |s, d| s & !d),
        L::Copy => run(out, len, &src, &dst, |s, _| s),
        L::AndInverted => run(out, len, &src, &dst, |s, d| !s & d),
        L::Noop => run(out, len, &src, &dst, |_, d| d),
        L::Xor => run(out, len, &src, &dst, |s, d| s ^ d),
        L::Or => run(out, len, &src, &dst, |s, d| s | d),
        L::Nor => run(out, len, &src, &dst, |s, d| !(s | d)),
        L::Equiv => run(out, len, &src, &dst, |s, d| !(s ^ d)),
        L::Invert => run(out, len, &src, &dst, |_, d| !d),
        L::OrReverse => run(out, len, &src, &dst, |s, d| s | !d),
        L::CopyInverted => run(out, len, &src, &dst, |s, _| !s),
        L::OrInverted => run(out, len, &src, &dst, |s, d| !s | d),
        L::Nand => run(out, len, &src, &dst, |s, d| !(s & d)),
        L::Set => run(out, len, &src, &dst, |_, _| 255),
    }
}

#[inline(always)]
fn write_color(fb: &mut FramebufferRow, span: &Span, mask: [bool; 4]) {
    let format = fb.format;
    let (rgb, alpha) = format.offsets();
    let bpp = format.bytes_per_pixel();
    let row = fb.color_span(span.x, span.len);
    let all = mask == [true; 4];
    if all && format == crate::framebuffer::ColorFormat::Rgba {
        // The usual case: whole RGBA pixels, stored in the order they are kept.
        // As one u32 per pixel, selected without a branch: this vectorizes,
        // a per-byte copy does not.
        let mut words = [0u32; SPAN_MAX];
        for (w, px) in words.iter_mut().zip(row.chunks_exact(4)) {
            *w = u32::from_ne_bytes([px[0], px[1], px[2], px[3]]);
        }
        for i in 0..span.len {
            let new = u32::from_ne_bytes(span.rgba[i]);
            words[i] = if span.alive[i] { new } else { words[i] };
        }
        for (w, px) in words.iter().zip(row.chunks_exact_mut(4)) {
            px.copy_from_slice(&w.to_ne_bytes());
        }
        return;
    }
    for (i, px) in row.chunks_exact_mut(bpp).enumerate() {
        if !span.alive[i] {
            continue;
        }
        let c = span.rgba[i];
        if all {
            px[rgb[0]] = c[0];
            px[rgb[1]] = c[1];
            px[rgb[2]] = c[2];
            if let Some(a) = alpha {
                px[a] = c[3];
            }
        } else {
            for ch in 0..3 {
                if mask[ch] {
                    px[rgb[ch]] = c[ch];
                }
            }
            if let (Some(a), true) = (alpha, mask[3]) {
                px[a] = c[3];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::{ColorFormat, Framebuffer};

    fn one(fb: &mut Framebuffer, ops: &FragmentOps, x: usize, color: [f32; 4], depth: u32) {
        let mut span = Span::new();
        span.reset(x, 0, 1);
        span.depth[0] = depth;
        span.set_color(0, color);
        ops.process(&mut fb.view(), &mut span);
    }

    /// Every span length, with no live fragment or one at each place, and
    /// live flags past the end that must not count.
    #[test]
    fn any_alive_looks_at_the_span_only() {
        let mut span = Span::new();
        for len in 0..=SPAN_MAX {
            span.reset(0, 0, len);
            span.alive[..len].fill(false);
            assert!(!span.any_alive(), "len {len}, none alive");
            for i in 0..len {
                span.alive[i] = true;
                assert!(span.any_alive(), "len {len}, fragment {i} alive");
                span.alive[i] = false;
            }
        }
    }

    /// Every function, with and without writes, every span length, values
    /// at both ends of the u32 range (unsigned compares), dead fragments
    /// among live ones: the same outcome as the test fragment by fragment,
    /// and nothing touched past the span (in `stored` or `alive`).
    #[test]
    fn depth_test_matches_the_fragment_by_fragment_test() {
        use CompareFunc as F;
        let funcs = [F::Never, F::Less, F::Equal, F::Lequal, F::Greater, F::Notequal, F::Gequal, F::Always];
        let holds = |func: F, a: u32, b: u32| func.test(a, b);
        // Values near 0, near 2^31 (where a signed compare would go wrong)
        // and near 2^32 − 1, and 24-bit ones.
        let values = [0, 1, 2, 0x7fff_ffff, 0x8000_0000, 0x8000_0001, 0x00ff_fffe, 0x00ff_ffff, u32::MAX - 1, u32::MAX];
        let mut seed = 0x2545_f491_u32;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed
        };
        for func in funcs {
            for write in [false, true] {
                for len in 0..=SPAN_MAX {
                    for _round in 0..4 {
                        let mut span = Span::new();
                        span.reset(0, 0, len);
                        let mut buffer = [0u32; SPAN_MAX + 8];
                        for i in 0..SPAN_MAX {
                            span.depth[i] = values[next() as usize % values.len()];
                            span.alive[i] = next() % 5 != 0;
                        }
                        for b in buffer.iter_mut() {
                            *b = values[next() as usize % values.len()];
                        }
                        let (before, alive_before) = (buffer, span.alive);
                        depth_test(&mut buffer[..len], &mut span, DepthTest { func, write });
                        for i in 0..SPAN_MAX + 8 {
                            let inside = i < len;
                            let pass = inside && alive_before[i] && holds(func, span.depth[i], before[i]);
                            let want = if pass && write { span.depth[i] } else { before[i] };
                            assert_eq!(buffer[i], want, "{func:?} write {write} len {len}: stored {i}");
                            if i < SPAN_MAX {
                                let alive = if inside { pass } else { alive_before[i] };
                                assert_eq!(span.alive[i], alive, "{func:?} write {write} len {len}: alive {i}");
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn depth_test_kills_and_writes() {
        let mut fb = Framebuffer::owned(ColorFormat::Rgba, 4, 1, 16, 0);
        fb.depth[1] = 100;
        let ops = FragmentOps { depth: Some(DepthTest { func: CompareFunc::Less, write: true }), ..FragmentOps::REPLACE };
        let mut span = Span::new();
        span.reset(0, 0, 2);
        span.depth[0] = 200;
        span.depth[1] = 200;
        span.set_color(0, [1.0, 0.0, 0.0, 1.0]);
        span.set_color(1, [1.0, 0.0, 0.0, 1.0]);
        ops.process(&mut fb.view(), &mut span);
        assert_eq!(fb.read_rgba(0, 0), [255, 0, 0, 255]);
        assert_eq!(fb.read_rgba(1, 0), [0, 0, 0, 0]);
        assert_eq!(fb.depth[0], 200);
        assert_eq!(fb.depth[1], 100);
    }

    #[test]
    fn color_mask_keeps_masked_channels() {
        let mut fb = Framebuffer::owned(ColorFormat::Rgb, 2, 1, 0, 0);
        let ops = FragmentOps { color_mask: [false, true, false, true], ..FragmentOps::REPLACE };
        let mut span = Span::new();
        span.reset(1, 0, 1);
        span.set_color(0, [1.0, 0.5, 1.0, 1.0]);
        ops.process(&mut fb.view(), &mut span);
        assert_eq!(fb.read_rgba(1, 0), [0, 128, 0, 255]);
    }

    #[test]
    fn mul8_is_a_rounded_product() {
        for a in 0..=255u32 {
            for b in 0..=255u32 {
                let exact = (a * b) as f64 / 255.0;
                let got = mul8(a as u8, b as u8) as f64;
                // Not always the nearest value (152·229/255 = 136.502 gives 136), never far.
                assert!((got - exact).abs() < 0.51, "{a}·{b}: {got} vs {exact}");
            }
        }
        assert_eq!(mul8(255, 255), 255);
        assert_eq!(mul8(255, 0), 0);
    }

    #[test]
    fn blending_source_alpha_over() {
        let mut fb = Framebuffer::owned(ColorFormat::Rgba, 1, 1, 0, 0);
        fb.clear_color(fb.bounds(), [200, 100, 0, 255], [true; 4]);
        let blend = Blend {
            src_rgb: BlendFactor::SrcAlpha,
            dst_rgb: BlendFactor::OneMinusSrcAlpha,
            src_alpha: BlendFactor::One,
            dst_alpha: BlendFactor::Zero,
            equation: BlendEquation::Add,
            color: [0; 4],
        };
        let ops = FragmentOps { blend: Some(blend), ..FragmentOps::REPLACE };
        one(&mut fb, &ops, 0, [0.0, 0.0, 1.0, 0.5], 0);
        // s = (0, 0, 255, 128): 255·128/255 + 200·127/255 ...
        assert_eq!(fb.read_rgba(0, 0), [mul8(200, 127), mul8(100, 127), mul8(255, 128), 128]);
    }

    #[test]
    fn stencil_ops_follow_the_outcome() {
        let mut fb = Framebuffer::owned(ColorFormat::Rgba, 3, 1, 24, 8);
        fb.stencil.copy_from_slice(&[1, 5, 5]);
        fb.depth[2] = 0;
        let st = StencilTest {
            func: CompareFunc::Equal,
            reference: 5,
            value_mask: 0xff,
            write_mask: 0x0f,
            fail: StencilOp::Invert,
            depth_fail: StencilOp::Zero,
            pass: StencilOp::Incr,
        };
        let ops = FragmentOps {
            stencil: Some(st),
            depth: Some(DepthTest { func: CompareFunc::Less, write: true }),
            ..FragmentOps::REPLACE
        };
        let mut span = Span::new();
        span.reset(0, 0, 3);
        span.depth[..3].fill(100);
        ops.process(&mut fb.view(), &mut span);
        // 0: stencil fails → invert under mask 0x0f: 1 → 0x0e; 1: passes both → 6;
        // 2: depth fails (stored 0) → zero.
        assert_eq!(fb.stencil, vec![0x0e, 6, 0]);
        assert_eq!(span.alive[..3], [false, true, false]);
    }

    #[test]
    fn alpha_test_compares_8_bit_values() {
        let mut fb = Framebuffer::owned(ColorFormat::Rgba, 2, 1, 0, 0);
        let ops = FragmentOps { alpha: Some(AlphaTest { func: CompareFunc::Equal, reference: 128 }), ..FragmentOps::REPLACE };
        one(&mut fb, &ops, 0, [1.0, 1.0, 1.0, 128.0 / 255.0], 0);
        one(&mut fb, &ops, 1, [1.0, 1.0, 1.0, 0.4], 0);
        assert_eq!(fb.read_rgba(0, 0)[0], 255);
        assert_eq!(fb.read_rgba(1, 0)[0], 0);
    }

    #[test]
    fn logic_op_xor() {
        let mut fb = Framebuffer::owned(ColorFormat::Rgba, 1, 1, 0, 0);
        fb.clear_color(fb.bounds(), [0x0f, 0xff, 0x00, 0xaa], [true; 4]);
        let ops = FragmentOps { logic_op: Some(LogicOp::Xor), ..FragmentOps::REPLACE };
        one(&mut fb, &ops, 0, [1.0, 1.0, 0.0, 0.0], 0);
        assert_eq!(fb.read_rgba(0, 0), [0xf0, 0x00, 0x00, 0xaa]);
    }
}

mod queries {
    use crate::consts::*;
    use crate::context::Context;
    use crate::fog::FogSource;
    use crate::query::Value;

    impl Context {
        /// glGet pnames of fog and the per-fragment operations.
        pub fn query_fragment(&self, pname: u32) -> Option<Value> {
            let f = &self.fragment;
            let s = &f.stencil;
            let b = &f.blend;
            let fog = &self.fog;
            let mask = |m: u32| Value::int(m as i32 as i64);
            Some(match pname {
                GL_FOG_MODE => Value::enum_(fog.mode.to_gl()),
                GL_FOG_DENSITY => Value::float(fog.density as f64),
                GL_FOG_START => Value::float(fog.start as f64),
                GL_FOG_END => Value::float(fog.end as f64),
                GL_FOG_INDEX => Value::float(fog.index as f64),
                GL_FOG_COLOR => Value::Normalized(fog.color.map(|c| c as f64).to_vec()),
                GL_FOG_COORD_SRC => Value::enum_(match fog.source {
                    FogSource::FragmentDepth => GL_FRAGMENT_DEPTH,
                    FogSource::FogCoord => GL_FOG_COORD,
                }),
                GL_ALPHA_TEST_FUNC => Value::enum_(f.alpha_func.to_gl()),
                GL_ALPHA_TEST_REF => Value::Normalized(vec![f.alpha_ref as f64]),
                GL_STENCIL_FUNC => Value::enum_(s.func.to_gl()),
                GL_STENCIL_REF => Value::int(s.reference as i64),
                GL_STENCIL_VALUE_MASK => mask(s.value_mask),
                GL_STENCIL_WRITEMASK => mask(s.write_mask),
                GL_STENCIL_FAIL => Value::enum_(s.fail.to_gl()),
                GL_STENCIL_PASS_DEPTH_FAIL => Value::enum_(s.depth_fail.to_gl()),
                GL_STENCIL_PASS_DEPTH_PASS => Value::enum_(s.depth_pass.to_gl()),
                GL_BLEND_SRC | GL_BLEND_SRC_RGB => Value::enum_(b.src_rgb.to_gl()),
                GL_BLEND_DST | GL_BLEND_DST_RGB => Value::enum_(b.dst_rgb.to_gl()),
                GL_BLEND_SRC_ALPHA => Value::enum_(b.src_alpha.to_gl()),
                GL_BLEND_DST_ALPHA => Value::enum_(b.dst_alpha.to_gl()),
                GL_BLEND_EQUATION => Value::enum_(b.equation.to_gl()),
                GL_BLEND_COLOR => Value::Normalized(b.color.map(|c| c as f64).to_vec()),
                GL_LOGIC_OP_MODE => Value::enum_(f.logic_op.to_gl()),
                _ => return None,
            })
        }
    }
}

mod commands {
    use glam::Vec4;

    use crate::consts::*;
    use crate::context::Context;
    use crate::enums::{BlendEquation, BlendFactor, CompareFunc, LogicOp, StencilOp};
    use crate::error::{GlError, GlResult};
    use crate::framebuffer::{quantize_channel, quantize_depth};
    use crate::state::Rect;

    impl Context {
        pub fn depth_func(&mut self, func: CompareFunc) -> GlResult {
            self.state_change()?;
            self.fragment.depth_func = func;
            Ok(())
        }

        pub fn depth_mask(&mut self, write: bool) -> GlResult {
            self.state_change()?;
            self.fragment.depth_mask = write;
            Ok(())
        }

        pub fn color_mask(&mut self, mask: [bool; 4]) -> GlResult {
            self.state_change()?;
            self.fragment.color_mask = mask;
            Ok(())
        }

        pub fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32) -> GlResult {
            self.state_change()?;
            if width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            self.fragment.scissor = Rect { x, y, width, height };
            Ok(())
        }

        /// glClearColor (clamped to [0, 1], as GL 1.x says).
        pub fn clear_color(&mut self, color: Vec4) -> GlResult {
            self.state_change()?;
            self.fragment.clear_color = color.max(Vec4::ZERO).min(Vec4::ONE);
            Ok(())
        }

        pub fn clear_depth(&mut self, depth: f64) -> GlResult {
            self.state_change()?;
            self.fragment.clear_depth = if depth.is_nan() { 0.0 } else { depth.clamp(0.0, 1.0) };
            Ok(())
        }

        pub fn clear_stencil(&mut self, value: i32) -> GlResult {
            self.state_change()?;
            self.fragment.clear_stencil = value;
            Ok(())
        }

        /// glAlphaFunc (the reference is clamped to [0, 1]).
        pub fn alpha_func(&mut self, func: CompareFunc, reference: f32) -> GlResult {
            self.state_change()?;
            self.fragment.alpha_func = func;
            self.fragment.alpha_ref = if reference.is_nan() { 0.0 } else { reference.clamp(0.0, 1.0) };
            Ok(())
        }

        pub fn stencil_func(&mut self, func: CompareFunc, reference: i32, mask: u32) -> GlResult {
            self.state_change()?;
            let s = &mut self.fragment.stencil;
            s.func = func;
            s.reference = reference;
            s.value_mask = mask;
            Ok(())
        }

        pub fn stencil_op(&mut self, fail: StencilOp, depth_fail: StencilOp, depth_pass: StencilOp) -> GlResult {
            self.state_change()?;
            let s = &mut self.fragment.stencil;
            s.fail = fail;
            s.depth_fail = depth_fail;
            s.depth_pass = depth_pass;
            Ok(())
        }

        pub fn stencil_mask(&mut self, mask: u32) -> GlResult {
            self.state_change()?;
            self.fragment.stencil.write_mask = mask;
            Ok(())
        }

        /// glBlendFuncSeparate (glBlendFunc sets both pairs). GL 1.4 allows
        /// SRC_ALPHA_SATURATE only as a source factor.
        pub fn blend_func(&mut self, src_rgb: BlendFactor, dst_rgb: BlendFactor, src_alpha: BlendFactor, dst_alpha: BlendFactor) -> GlResult {
            self.state_change()?;
            if dst_rgb == BlendFactor::SrcAlphaSaturate || dst_alpha == BlendFactor::SrcAlphaSaturate {
                return Err(GlError::InvalidEnum);
            }
            let b = &mut self.fragment.blend;
            (b.src_rgb, b.dst_rgb, b.src_alpha, b.dst_alpha) = (src_rgb, dst_rgb, src_alpha, dst_alpha);
            Ok(())
        }

        pub fn blend_equation(&mut self, equation: BlendEquation) -> GlResult {
            self.state_change()?;
            self.fragment.blend.equation = equation;
            Ok(())
        }

        /// glBlendColor (clamped to [0, 1], as GL 1.x says).
        pub fn blend_color(&mut self, color: [f32; 4]) -> GlResult {
            self.state_change()?;
            self.fragment.blend.color = color.map(|c| if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) });
            Ok(())
        }

        pub fn logic_op(&mut self, op: LogicOp) -> GlResult {
            self.state_change()?;
            self.fragment.logic_op = op;
            Ok(())
        }

        /// glClear: the buffers in `mask`, inside the scissor box when it is on.
        pub fn clear(&mut self, mask: u32) -> GlResult {
            self.framebuffer_access()?;
            let known = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
            if mask & !known != 0 {
                return Err(GlError::InvalidValue);
            }
            let rect = self.fragment_bounds();
            if rect.width == 0 || rect.height == 0 || !self.render_mode_draws() {
                return Ok(());
            }
            if mask & GL_ACCUM_BUFFER_BIT != 0 {
                self.accum.clear(rect);
            }
            let state = self.fragment;
            let Some(shape) = self.framebuffer.shape() else { return Ok(()) };
            let clear = crate::raster::worker::Clear {
                rect,
                color: (mask & GL_COLOR_BUFFER_BIT != 0 && state.draw_buffer != GL_NONE)
                    .then(|| (state.clear_color.to_array().map(quantize_channel), state.color_mask)),
                depth: (mask & GL_DEPTH_BUFFER_BIT != 0 && state.depth_mask).then(|| quantize_depth(state.clear_depth as f32, shape.depth_bits)),
                stencil: (mask & GL_STENCIL_BUFFER_BIT != 0).then_some((state.clear_stencil as u8, state.stencil.write_mask as u8)),
            };
            // Possibly at the raster worker, while this thread goes on.
            self.framebuffer.clear(clear);
            Ok(())
        }
    }
}
