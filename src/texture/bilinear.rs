//! 8-bit bilinear and trilinear filtering of whole spans: the fast path of
//! texture sampling for 2D textures filtered LINEAR in llvmpipe's 8-bit
//! fixed point (REPEAT or CLAMP_TO_EDGE, power-of-two levels).
//!
//! In: a span's s and t (q = 1), and per 2×2 quad its levels ([`QuadLevels`],
//! packed by [`packed_levels`] from λ after bias and clamps) or none (the
//! base level alone). Out ([`SpanOut`]): the filtered texels as one array
//! per channel ([`SpanTexels`]), the same numbers as [`Sampler::sample`]
//! gives fragment by fragment (unit tests compare the two); or, for one
//! unit under a fixed texture environment, the span's colour through that
//! environment, applied group by group with the texels still in registers
//! ([`crate::texture::env::fixed_group`]: the same operations as after the
//! span).
//!
//! The span is taken in groups of 8 fragments (one AVX2 register of u32),
//! each through these steps with its data in registers; all but the gather
//! vectorize:
//! 1. the levels, unpacked from the quads' (first level, second level,
//!    8-bit weight), chosen per quad where λ is computed;
//! 2. per level, the fixed-point coordinates on both axes with the level's
//!    size taken per fragment (levels are complete: size = max(base size >>
//!    (level − base), 1), a power of two), and the index of the footprint;
//! 3. the gather: one 16-byte load a fragment, the four texels of its
//!    footprint ([`TexelQuad`]: texel (x, y) and its right, upper and
//!    upper-right neighbours, REPEAT's wrap included; CLAMP_TO_EDGE's
//!    x0 = x1 or y0 = y1 at an edge are selects), then a 4×4 transpose in
//!    AVX2 (the compiler had made the portable loop 32 four-byte loads and
//!    inserts a level), from one table that holds
//!    every level the draw samples ([`quad_chain`]), so fragments of a
//!    group on different levels load the same way. The table has 2ᵏ entries
//!    and is indexed through a mask, so no bounds check is left. Made once
//!    per set of levels, on first use and kept on the base image: four
//!    times the texels' memory (eight with the unused ends of the slots,
//!    never touched), for a quarter of the loads;
//! 4. the lerps, two channels at a time in the 16-bit halves of a u32
//!    (R, B and G, A): llvmpipe's a + ⌊(w·(b − a) + 128) / 256⌋ is
//!    ⌊(a·(256 − w) + b·w + 128) / 256⌋, whose sums stay below 2¹⁶; then
//!    the lerp between the two levels' results, the same way.
//!
//! Measured with callgrind (one thread, whole program) on
//! `bench/scenes/textured_trilinear.c`, about 3.4 M textured fragments:
//! 1234 M instructions before this file (channel-by-channel i32 lerps per
//! run of fragments on equal levels, usize index products, a libm log2f for
//! every quad), 641 M with the two-channel lanes and planar texels, 516 M
//! with groups of 8 and masked gathers, 487 M with the levels per group,
//! 461 M with texel pairs (and the λ loop made to vectorize again), 448 M
//! with the environment applied in the group loop (no [`SpanTexels`] to
//! zero, store and read back), 357 M with one table of footprints for all
//! levels (mixed-level groups had gathered lane by lane, level by level),
//! the levels packed per quad where λ is made (they had been chosen per
//! fragment from λ) and the environment's closure inlined. Session 8, same
//! harness: the AVX2 gather of 16-byte footprints took textured_trilinear
//! from 327.1 M to 312.0 M, textured_lit_mipmap from 255.2 M to 251.5 M
//! (a group of 8 on two levels: 373 instructions, then 336).

use crate::fragment::{LANES, SPAN_MAX};
use crate::texture::env::{self, AlphaOp, RgbOp};
use crate::texture::image::TexelQuad;
use crate::texture::sample::{clamp_select, floor_index, round_index, Level, MipFilter, Sampler, SamplerParams, Wrap};

const N: usize = SPAN_MAX;

/// Fragments taken together: one AVX2 register of f32 or u32.
const G: usize = LANES;

/// One quad more than half a span: a span may start on a quad's right pixel.
pub const QUADS_MAX: usize = SPAN_MAX / 2 + 1;

/// The texels of a span, one array per channel (R, G, B, A), in [0, 1].
pub type SpanTexels = [[f32; N]; 4];

/// The even (R, B) and odd (G, A) channels of packed RGBA8 texels.
const LO: u32 = 0x00ff_00ff;

/// llvmpipe's 8-bit lerp on the two channels in bits 0–7 and 16–23 of `a`
/// and `b`, weight `w` in [0, 255]: ⌊(a·(256 − w) + b·w + 128) / 256⌋ per
/// channel, which equals a + ⌊(w·(b − a) + 128) / 256⌋ (a is an integer) and
/// never carries into the other half (at most 255·256 + 128 < 2¹⁶).
#[inline(always)]
fn lerp_pair(a: u32, b: u32, w: u32) -> u32 {
    ((a * (256 - w) + b * w + 0x0080_0080) >> 8) & LO
}

/// The levels of a span's 2×2 quads ([`packed_levels`]): `quad[k]` for quad
/// k of the span, whose fragment i is in quad (i + phase) / 2, `phase`
/// being 1 when the span starts on the right pixel of its first quad.
#[derive(Copy, Clone)]
pub struct QuadLevels<'a> {
    pub quad: &'a [u32; QUADS_MAX],
    pub phase: usize,
}

impl QuadLevels<'_> {
    /// The levels of group k's fragments: quads 4k .. 4k + 4 two by two, one
    /// fragment later with phase 1 (two fixed shuffles and a select).
    #[inline(always)]
    fn group(&self, k: usize) -> [u32; G] {
        let q: &[u32; 5] = self.quad[(4 * k).min(QUADS_MAX - 5)..].first_chunk().expect("five quads");
        let even = [q[0], q[0], q[1], q[1], q[2], q[2], q[3], q[3]];
        let odd = [q[0], q[1], q[1], q[2], q[2], q[3], q[3], q[4]];
        if self.phase & 1 == 0 {
            even
        } else {
            odd
        }
    }
}

/// The levels λ selects, as [`crate::texture::sample::choose_levels`]
/// chooses them, with the weight quantized as [`Sampler::sample`] does
/// (⌊fract(λ)·256⌋ in [0, 255]), packed for [`QuadLevels`]: first level −
/// base in bits 0–7, second level − base in bits 8–15, the weight in bits
/// 16–23. `out[q]` for `lambda[q]`, in selects so the loops vectorize
/// (the filter chosen outside them).
#[inline(always)]
#[expect(clippy::neg_cmp_op_on_partial_ord, reason = "NaN must magnify")]
pub fn packed_levels(p: &SamplerParams, lambda: &[f32], out: &mut [u32]) {
    let top = (p.max_level - p.base_level) as u32;
    let switch = p.switch_point();
    let n = lambda.len().min(out.len());
    let (lambda, out) = (&lambda[..n], &mut out[..n]);
    match p.mip {
        MipFilter::None => out.fill(0),
        MipFilter::Nearest => {
            for (o, &l) in out.iter_mut().zip(lambda) {
                // d = 0 if λ ≤ ½, else ⌈λ + ½⌉ − 1 = −⌊−(λ + ½)⌋ − 1, in [0, q − base].
                let d = if l <= 0.5 { 0 } else { (-floor_index(-(l + 0.5)) - 1).max(0).min(top as i32) as u32 };
                let d = if !(l > switch) { 0 } else { d };
                *o = d | d << 8;
            }
        }
        MipFilter::Linear => {
            let span = top as f32;
            for (o, &l) in out.iter_mut().zip(lambda) {
                let fl = floor_index(l);
                let w = floor_index(clamp_select((l - fl as f32) * 256.0, 0.0, 255.0)) as u32;
                let d = fl as u32;
                *o = if !(l > switch) {
                    0
                } else if l >= span {
                    top | top << 8
                } else {
                    d | (d + 1) << 8 | w << 16
                };
            }
        }
    }
}

/// ⌊x⌋ as a float, equal to `floor_index(x) as f32` (x clamped to ±2²²,
/// NaN to −2²²) without the round trip through an integer.
#[inline(always)]
fn floor_clamped(x: f32) -> f32 {
    const MAGIC: f32 = 12_582_912.0;
    let xc = clamp_select(x, -4_194_304.0, 4_194_304.0);
    let r = (xc + MAGIC) - MAGIC;
    r - if r > xc { 1.0 } else { 0.0 }
}

/// [`crate::texture::sample::wrap_linear_fixed`] on one axis of size 2^lg,
/// with the arithmetic of the span loop it replaced (⌊s⌋ and rounding by
/// magic numbers): the first texel index i0, the 8-bit weight of i0 + 1,
/// and whether the second texel is i0 itself (CLAMP_TO_EDGE at an edge;
/// REPEAT's second texel is (i0 + 1) mod n, the footprint's neighbour).
#[inline(always)]
fn axis<const REPEAT: bool>(s: f32, lg: u32) -> (u32, u32, bool) {
    let n = 1i32 << lg;
    let nf = n as f32;
    // The products by n and by 256 in one (powers of two: exact either way).
    let n256 = (n << 8) as f32;
    let u256 = if REPEAT { (s - floor_clamped(s)) * n256 } else { clamp_select(s, -2.0 / nf, 1.0 + 2.0 / nf) * n256 };
    let fixed = round_index(u256) - 128;
    let lo = fixed >> 8;
    let w = (fixed & 0xff) as u32;
    if REPEAT {
        ((lo & (n - 1)) as u32, w, false)
    } else {
        (lo.max(0).min(n - 1) as u32, w, lo < 0 || lo >= n - 1)
    }
}

/// The base level's size as powers of two: a level's size is max(base
/// size >> (level − base), 1) ([`Sampler::bilinear_levels_apply`] checked it).
#[derive(Copy, Clone)]
struct Geometry {
    /// log2 of the base level's width and height.
    lw0: u32,
    lh0: u32,
    /// The chain's length ([`quad_chain`]).
    chain: u32,
}

/// Where level k (from the base) of a chain of `len` = 2·(base width ×
/// base height) entries starts: len − len / 2ᵏ. Slot k holds len / 2ᵏ⁺¹
/// entries, room for the level's max(w >> k, 1) · max(h >> k, 1).
#[inline(always)]
fn slot(len: u32, k: u32) -> u32 {
    len - (len >> k)
}

/// The footprints ([`TexelQuad`]) of `levels` (the base first, each half
/// the size of the one before down to 1, power-of-two sizes) in one
/// table: level k's entry y·w + x at [`slot`] k, the rest zeros.
pub fn quad_chain(levels: &[&Level]) -> Vec<TexelQuad> {
    let Some(base) = levels.first() else { return Vec::new() };
    let [w0, h0, _] = base.size();
    let len = 2 * (w0.max(1) as usize) * (h0.max(1) as usize);
    let mut out = vec![[0u32; 4]; len];
    for (k, lv) in levels.iter().enumerate() {
        let [w, h, _] = lv.size();
        let (w, h) = (w.max(1) as usize, h.max(1) as usize);
        let start = slot(len as u32, k as u32) as usize;
        let Some(dst) = out.get_mut(start..start + w * h) else { break };
        for y in 0..h {
            let y1 = (y + 1) % h;
            for x in 0..w {
                let x1 = (x + 1) % w;
                dst[y * w + x] = [lv.packed(x, y), lv.packed(x1, y), lv.packed(x, y1), lv.packed(x1, y1)];
            }
        }
    }
    out
}

/// The four texels of each fragment's footprint (entry `idx[j]` of
/// `chain`, `chain.len()` a power of two), apart: (x0, y0), (x1, y0),
/// (x0, y1), (x1, y1), each an array over the group. `bilinear_span`
/// picks [`gather_avx2`] or this one per target.
#[inline(always)]
pub(crate) fn gather_portable(chain: &[TexelQuad], idx: &[u32; G]) -> [[u32; G]; 4] {
    let mask = chain.len() - 1;
    let chain = &chain[..=mask];
    let mut tx = [[0u32; G]; 4];
    for j in 0..G {
        let q = chain[idx[j] as usize & mask];
        for c in 0..4 {
            tx[c][j] = q[c];
        }
    }
    tx
}

/// [`gather_portable`] in AVX2: one 16-byte load a footprint (two
/// fragments a register, j and j + 4) and a 4×4 transpose in each half,
/// where the compiler made the portable loop 32 four-byte loads and
/// inserts. A macro, so its intrinsics are called in the AVX2 clone of
/// [`bilinear_span`] (they are safe only where AVX2 is enabled).
macro_rules! gather_avx2 {
    () => {
        #[inline(always)]
        |chain: &[$crate::texture::image::TexelQuad], idx: &[u32; $crate::fragment::LANES]| -> [[u32; $crate::fragment::LANES]; 4] {
            use std::arch::x86_64::*;
            let mask = chain.len() - 1;
            let chain = &chain[..=mask];
            let load = |j: usize| {
                let q = chain[idx[j] as usize & mask];
                // Four consecutive u32: the compiler makes one load of them.
                _mm_set_epi32(q[3] as i32, q[2] as i32, q[1] as i32, q[0] as i32)
            };
            let (r0, r1) = (_mm256_set_m128i(load(4), load(0)), _mm256_set_m128i(load(5), load(1)));
            let (r2, r3) = (_mm256_set_m128i(load(6), load(2)), _mm256_set_m128i(load(7), load(3)));
            // Per half: (a0 a1 b0 b1), (a2 a3 b2 b3), (c0 c1 d0 d1), (c2 c3 d2 d3).
            let (t0, t1) = (_mm256_unpacklo_epi32(r0, r1), _mm256_unpacklo_epi32(r2, r3));
            let (t2, t3) = (_mm256_unpackhi_epi32(r0, r1), _mm256_unpackhi_epi32(r2, r3));
            // Lane extracts of a whole register: the compiler keeps it in the register.
            let lanes = |v: __m256i| -> [u32; $crate::fragment::LANES] {
                [
                    _mm256_extract_epi32::<0>(v) as u32,
                    _mm256_extract_epi32::<1>(v) as u32,
                    _mm256_extract_epi32::<2>(v) as u32,
                    _mm256_extract_epi32::<3>(v) as u32,
                    _mm256_extract_epi32::<4>(v) as u32,
                    _mm256_extract_epi32::<5>(v) as u32,
                    _mm256_extract_epi32::<6>(v) as u32,
                    _mm256_extract_epi32::<7>(v) as u32,
                ]
            };
            [
                lanes(_mm256_unpacklo_epi64(t0, t1)),
                lanes(_mm256_unpackhi_epi64(t0, t1)),
                lanes(_mm256_unpacklo_epi64(t2, t3)),
                lanes(_mm256_unpackhi_epi64(t2, t3)),
            ]
        }
    };
}

/// Passes 2–4 for a group of fragments, each on level `k[j]` from the base:
/// the bilinear result as even and odd channel pairs. `chain` has
/// `g.chain` entries, a power of two; `gather` is [`gather_portable`] or
/// [`gather_avx2`].
#[inline(always)]
fn filter_group<const RS: bool, const RT: bool>(chain: &[TexelQuad], g: Geometry, s: &[f32; G], t: &[f32; G], k: &[u32; G], gather: impl Gather) -> ([u32; G], [u32; G]) {
    let mut idx = [0u32; G];
    let (mut fx, mut fy) = ([0u32; G], [0u32; G]);
    let (mut same_x, mut same_y) = ([false; G], [false; G]);
    for j in 0..G {
        let (lw, lh) = (g.lw0.saturating_sub(k[j]), g.lh0.saturating_sub(k[j]));
        let (x0, wx, sx) = axis::<RS>(s[j], lw);
        let (y0, wy, sy) = axis::<RT>(t[j], lh);
        idx[j] = slot(g.chain, k[j]) + (y0 << lw) + x0;
        (same_x[j], same_y[j]) = (sx, sy);
        (fx[j], fy[j]) = (wx, wy);
    }
    // The gather: the only pass not in vector lanes.
    let mut tx = gather(chain, &idx);
    if !RS {
        for j in 0..G {
            if same_x[j] {
                (tx[1][j], tx[3][j]) = (tx[0][j], tx[2][j]);
            }
        }
    }
    if !RT {
        for j in 0..G {
            if same_y[j] {
                (tx[2][j], tx[3][j]) = (tx[0][j], tx[1][j]);
            }
        }
    }
    let (mut even, mut odd) = ([0u32; G], [0u32; G]);
    for j in 0..G {
        let (a, bb, c, d) = (tx[0][j], tx[1][j], tx[2][j], tx[3][j]);
        let (wx, wy) = (fx[j], fy[j]);
        even[j] = lerp_pair(lerp_pair(a & LO, bb & LO, wx), lerp_pair(c & LO, d & LO, wx), wy);
        odd[j] = lerp_pair(lerp_pair((a >> 8) & LO, (bb >> 8) & LO, wx), lerp_pair((c >> 8) & LO, (d >> 8) & LO, wx), wy);
    }
    (even, odd)
}

/// A group's gather ([`gather_portable`], [`gather_avx2`]).
pub(crate) trait Gather: Fn(&[TexelQuad], &[u32; G]) -> [[u32; G]; 4] + Copy {}
impl<F: Fn(&[TexelQuad], &[u32; G]) -> [[u32; G]; 4] + Copy> Gather for F {}

/// Where [`bilinear_span`] puts the filtered texels.
pub enum SpanOut<'a> {
    /// Into the arrays of a [`SpanTexels`].
    Texels(&'a mut SpanTexels),
    /// Straight through a fixed texture environment ([`env::fixed_group`],
    /// `cc` its constant colour) into the span's colour (R, G, B, A
    /// arrays), group by group while they are in registers.
    Env { rgb: RgbOp, alpha: AlphaOp, cc: [f32; 4], color: &'a mut [[f32; N]; 4] },
}

/// The filtered texels of the first `len` fragments of a span: with
/// `levels` (per quad) the levels they select, lerped by the 8-bit weight;
/// without, the base level alone. Only when
/// [`Sampler::bilinear_levels_apply`].
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
pub fn bilinear_span(sampler: &Sampler, s: &[f32; N], t: &[f32; N], len: usize, levels: Option<QuadLevels>, out: SpanOut) {
    filter_span(sampler, target_gather!(), s, t, len, levels, out)
}

/// The gather of the target of the multiversioned function it is written
/// in: [`gather_avx2`] in its AVX2 clone, else [`gather_portable`].
macro_rules! target_gather {
    () => {
        multiversion::target::match_target! {
            "x86_64+avx2" => $crate::texture::bilinear::gather_avx2!(),
            _ => $crate::texture::bilinear::gather_portable,
        }
    };
}
pub(crate) use {gather_avx2, target_gather};

/// [`bilinear_span`]'s body, for callers that are multiversioned
/// themselves (`gather` from [`target_gather`]).
#[inline(always)]
pub(crate) fn filter_span(sampler: &Sampler, gather: impl Gather, s: &[f32; N], t: &[f32; N], len: usize, levels: Option<QuadLevels>, out: SpanOut) {
    // The output and the common environments are type parameters of the
    // loop (a closure each, inlined), so the group loop has no dispatch:
    // with the modes read in it, the compiler kept a jump table per channel
    // and speculated DECAL's 1 − alpha (~60 instructions a group).
    use {AlphaOp as A, RgbOp as C};
    let fixed = env::fixed_group;
    match out {
        SpanOut::Texels(texels) => wraps(
            sampler,
            gather,
            s,
            t,
            len,
            levels,
            #[inline(always)]
            |k, tex| {
                for (plane, v) in texels.iter_mut().zip(tex) {
                    plane.as_chunks_mut::<G>().0[k] = *v;
                }
            },
        ),
        SpanOut::Env { rgb, alpha, cc, color } => match (rgb, alpha) {
            (C::Modulate, A::Modulate) => wraps(sampler, gather, s, t, len, levels, #[inline(always)] |k, tex| fixed(C::Modulate, A::Modulate, &cc, color, k, tex)),
            (C::Modulate, A::Keep) => wraps(sampler, gather, s, t, len, levels, #[inline(always)] |k, tex| fixed(C::Modulate, A::Keep, &cc, color, k, tex)),
            _ => wraps(sampler, gather, s, t, len, levels, #[inline(always)] |k, tex| fixed(rgb, alpha, &cc, color, k, tex)),
        },
    }
}

/// [`span`] for the sampler's pair of wraps.
#[inline(always)]
fn wraps(sampler: &Sampler, gather: impl Gather, s: &[f32; N], t: &[f32; N], len: usize, levels: Option<QuadLevels>, out: impl FnMut(usize, &[[f32; G]; 4])) {
    let wrap = sampler.params.wrap;
    match (wrap[0] == Wrap::Repeat, wrap[1] == Wrap::Repeat) {
        (true, true) => span::<true, true>(sampler, gather, s, t, len, levels, out),
        (true, false) => span::<true, false>(sampler, gather, s, t, len, levels, out),
        (false, true) => span::<false, true>(sampler, gather, s, t, len, levels, out),
        (false, false) => span::<false, false>(sampler, gather, s, t, len, levels, out),
    }
}

/// [`bilinear_span`] for one pair of wraps (REPEAT or CLAMP_TO_EDGE on s,
/// t): group k's texels (R, G, B, A arrays) go to `out(k, texels)`.
#[inline(always)]
fn span<const RS: bool, const RT: bool>(
    sampler: &Sampler,
    gather: impl Gather,
    s: &[f32; N],
    t: &[f32; N],
    len: usize,
    levels: Option<QuadLevels>,
    mut out: impl FnMut(usize, &[[f32; G]; 4]),
) {
    let groups = len.div_ceil(G).min(N / G);
    let chain = sampler.level_quads();
    if !chain.len().is_power_of_two() || chain.len() > u32::MAX as usize {
        return;
    }
    // The base size from the sampler's floats (exact: sizes are below
    // 2²⁴), not through `base_level`, a call a span.
    let [w0, h0, _] = sampler.base_size.map(|v| v as u32);
    let g = Geometry { lw0: w0.trailing_zeros(), lh0: h0.trailing_zeros(), chain: chain.len() as u32 };
    const INV: f32 = 1.0 / 255.0;
    for k in 0..groups {
        let r = k * G..k * G + G;
        let group = |a: &[f32; N]| -> [f32; G] { a[r.clone()].try_into().expect("a group") };
        let (sg, tg) = (&group(s), &group(t));
        let packed = levels.map_or([0; G], |l| l.group(k));
        let (mut first, mut second, mut weight) = ([0u32; G], [0u32; G], [0u32; G]);
        for j in 0..G {
            (first[j], second[j], weight[j]) = (packed[j] & 0xff, (packed[j] >> 8) & 0xff, packed[j] >> 16);
        }
        let (mut even, mut odd) = filter_group::<RS, RT>(chain, g, sg, tg, &first, gather);
        if first != second {
            let (e2, o2) = filter_group::<RS, RT>(chain, g, sg, tg, &second, gather);
            for j in 0..G {
                even[j] = lerp_pair(even[j], e2[j], weight[j]);
                odd[j] = lerp_pair(odd[j], o2[j], weight[j]);
            }
        }
        let mut tex = [[0.0f32; G]; 4];
        for j in 0..G {
            tex[0][j] = (even[j] & 0xff) as f32 * INV;
            tex[1][j] = (odd[j] & 0xff) as f32 * INV;
            tex[2][j] = (even[j] >> 16) as f32 * INV;
            tex[3][j] = (odd[j] >> 16) as f32 * INV;
        }
        out(k, &tex);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::texture::TextureTarget;
    use crate::texture::sample::{choose_levels, Filter, LevelChoice};
    use crate::texture::{BaseFormat, TexImage};

    fn image(w: usize, h: usize, texels: Vec<[u8; 4]>) -> TexImage {
        TexImage::new(w, h, 1, 0, 0, BaseFormat::Rgba, texels)
    }

    /// `out`'s fragment `i` as [`Sampler::sample`] gives it.
    fn texel(out: &SpanTexels, i: usize) -> [f32; 4] {
        std::array::from_fn(|ch| out[ch][i])
    }

    #[test]
    fn the_environment_in_the_span_equals_the_one_after_it() {
        let texels: Vec<[u8; 4]> = (0..64u32).map(|i| [(i * 37 % 256) as u8, (i * 11 % 256) as u8, (255 - i * 3) as u8, (i * 90 % 256) as u8]).collect();
        let faces = vec![vec![Some(image(8, 8, texels))]];
        let params = SamplerParams { min: Filter::Linear, mag: Filter::Linear, mip: MipFilter::None, ..SamplerParams::default() };
        let sampler = Sampler::new(TextureTarget::Tex2D, params, &faces).unwrap();
        let (mut s, mut t, mut colour) = ([0.0f32; N], [0.0f32; N], [[0.0f32; N]; 4]);
        for i in 0..N {
            (s[i], t[i]) = (-0.4 + i as f32 * 0.031, 0.9 - i as f32 * 0.017);
            for (ch, c) in colour.iter_mut().enumerate() {
                c[i] = ((i * 7 + ch * 13) % 29) as f32 / 28.0;
            }
        }
        let cc = [0.1, 0.5, 0.7, 0.3];
        for rgb in [RgbOp::Keep, RgbOp::Modulate, RgbOp::Replace, RgbOp::Add, RgbOp::Blend, RgbOp::Decal] {
            for alpha in [AlphaOp::Keep, AlphaOp::Modulate, AlphaOp::Replace, AlphaOp::Add, AlphaOp::Blend] {
                for len in [64, 13] {
                    let mut fused = colour;
                    bilinear_span(&sampler, &s, &t, len, None, SpanOut::Env { rgb, alpha, cc, color: &mut fused });
                    let mut tex = [[0.0f32; N]; 4];
                    bilinear_span(&sampler, &s, &t, len, None, SpanOut::Texels(&mut tex));
                    let mut after = colour;
                    env::fixed_span(rgb, alpha, &cc, &mut after, &tex, len.div_ceil(G) * G);
                    assert_eq!(fused, after, "{rgb:?} {alpha:?} {len}");
                }
            }
        }
    }

    /// Both gathers of the target, for the same footprints.
    #[multiversion::multiversion(targets("x86_64+avx2+fma"))]
    fn both_gathers(chain: &[TexelQuad], idx: &[u32; G]) -> ([[u32; G]; 4], [[u32; G]; 4]) {
        (target_gather!()(chain, idx), gather_portable(chain, idx))
    }

    #[test]
    fn the_gathers_agree() {
        let chain: Vec<TexelQuad> = (0..64u32).map(|i| [i, i.wrapping_mul(2_654_435_761), !i, i << 16 | 7]).collect();
        let idx = [3, 63, 0, 64 + 5, 17, 17, 40, u32::MAX];
        let (fast, portable) = both_gathers(&chain, &idx);
        assert_eq!(fast, portable);
        assert_eq!(portable[1][3], chain[5][1]);
        assert_eq!(portable[3][7], chain[63][3]);
    }

    #[test]
    fn quads_hold_each_footprint_level_after_level() {
        // 4 × 2 inner texels inside a border of 1 (stored 6 × 4), then 2 × 1 and 1 × 1.
        let stored: Vec<[u8; 4]> = (0..24u8).map(|i| [i, 100 + i, 0, 255]).collect();
        let packed = |i: usize| u32::from_le_bytes(stored[i]);
        let at = |x: usize, y: usize| packed((y % 2 + 1) * 6 + x % 4 + 1);
        let base = crate::texture::sample::Level::new(&TexImage::new(6, 4, 1, 1, 0, BaseFormat::Rgba, stored.clone()), 2).unwrap();
        let one = crate::texture::sample::Level::new(&image(2, 1, vec![[1, 0, 0, 0], [2, 0, 0, 0]]), 2).unwrap();
        let two = crate::texture::sample::Level::new(&image(1, 1, vec![[3, 0, 0, 0]]), 2).unwrap();
        let chain = quad_chain(&[&base, &one, &two]);
        assert_eq!(chain.len(), 16);
        for y in 0..2 {
            for x in 0..4 {
                assert_eq!(chain[y * 4 + x], [at(x, y), at(x + 1, y), at(x, y + 1), at(x + 1, y + 1)]);
            }
        }
        assert_eq!((slot(16, 1), slot(16, 2)), (8, 12));
        assert_eq!(chain[8..10], [[1, 2, 1, 2], [2, 1, 2, 1]]);
        assert_eq!(chain[12], [3; 4]);
        assert!(chain[10..12].iter().chain(&chain[13..]).all(|q| *q == [0; 4]));
    }

    #[test]
    fn changed_levels_get_a_new_chain_and_old_samplers_keep_theirs() {
        let level = |w: usize, h: usize, v: u8| Some(image(w, h, vec![[v, 0, 0, 0]; w * h]));
        let mut faces = vec![vec![level(2, 2, 1), level(1, 1, 2)]];
        let params = SamplerParams { min: Filter::Linear, mag: Filter::Linear, mip: MipFilter::Linear, ..SamplerParams::default() };
        let old = Sampler::new(TextureTarget::Tex2D, params, &faces).unwrap();
        let again = Sampler::new(TextureTarget::Tex2D, params, &faces).unwrap();
        assert_eq!(old.level_quads()[4], [2; 4]);
        // The same levels: the base image's chain, not a new one.
        assert!(std::ptr::eq(old.level_quads(), again.level_quads()));
        faces[0][1].as_mut().unwrap().texels_mut()[0] = [9, 0, 0, 0];
        let new = Sampler::new(TextureTarget::Tex2D, params, &faces).unwrap();
        assert_eq!(new.level_quads()[4], [9; 4]);
        assert_eq!(old.level_quads()[4], [2; 4]);
        // The base level changed in place (nothing else holds its texels).
        drop((old, again, new));
        faces[0][0].as_mut().unwrap().texels_mut()[3] = [7, 0, 0, 0];
        let last = Sampler::new(TextureTarget::Tex2D, params, &faces).unwrap();
        assert_eq!(last.level_quads()[0], [1, 1, 1, 7]);
    }

    #[test]
    fn the_span_bilinear_equals_the_per_fragment_one() {
        let texels: Vec<[u8; 4]> = (0..64u32).map(|i| [(i * 37 % 256) as u8, (i * 11 % 256) as u8, (255 - i * 3) as u8, (i * 90 % 256) as u8]).collect();
        let faces = vec![vec![Some(TexImage::new(8, 8, 1, 0, 0, BaseFormat::Rgba, texels))]];
        for wrap in [Wrap::Repeat, Wrap::ClampToEdge] {
            let params = SamplerParams { min: Filter::Linear, mag: Filter::Linear, mip: MipFilter::None, wrap: [wrap; 3], ..SamplerParams::default() };
            let sampler = Sampler::new(TextureTarget::Tex2D, params, &faces).unwrap();
            let s: Vec<f32> = (0..64).map(|i| -1.3 + i as f32 * 0.0571).chain([f32::NAN, 1e30, -1e30, 0.0]).collect();
            let t: Vec<f32> = (0..68).map(|i| 2.1 - i as f32 * 0.043).collect();
            for (start, len) in [(0, 34), (34, 34), (3, 5), (10, 64)] {
                let (mut sa, mut ta) = ([0.0f32; N], [0.0f32; N]);
                let len = len.min(s.len() - start);
                sa[..len].copy_from_slice(&s[start..start + len]);
                ta[..len].copy_from_slice(&t[start..start + len]);
                let mut out = [[0.0f32; N]; 4];
                sampler.bilinear_fixed_2d(&sa, &ta, len, &mut out);
                for k in 0..len {
                    if sa[k].is_finite() && sa[k].abs() < 1e6 {
                        assert_eq!(texel(&out, k), sampler.sample(0, [sa[k], ta[k], 0.0], LevelChoice::Magnify), "{wrap:?} s={} t={}", sa[k], ta[k]);
                    }
                    assert!(texel(&out, k).iter().all(|c| (0.0..=1.0).contains(c)));
                }
            }
        }
    }

    #[test]
    fn the_span_path_over_levels_equals_the_per_fragment_one() {
        // A 16 × 8 texture with all its levels (16×8 … 1×1), texels from a hash.
        let hash = |i: usize, l: usize| {
            let h = (i as u32 + 1).wrapping_mul(2_654_435_761).wrapping_add(l as u32 * 97);
            [(h >> 24) as u8, (h >> 16) as u8, (h >> 8) as u8, h as u8]
        };
        let mut levels = vec![];
        let (mut w, mut h) = (16, 8);
        for l in 0.. {
            levels.push(Some(image(w, h, (0..w * h).map(|i| hash(i, l)).collect())));
            if w == 1 && h == 1 {
                break;
            }
            (w, h) = ((w / 2).max(1), (h / 2).max(1));
        }
        let faces = vec![levels];
        for wrap in [[Wrap::Repeat; 3], [Wrap::ClampToEdge; 3], [Wrap::Repeat, Wrap::ClampToEdge, Wrap::Repeat]] {
            for mip in [MipFilter::None, MipFilter::Nearest, MipFilter::Linear] {
                for (base_level, max_level) in [(0, 1000), (1, 3)] {
                    let params = SamplerParams { min: Filter::Linear, mag: Filter::Linear, mip, wrap, base_level, max_level, ..SamplerParams::default() };
                    let sampler = Sampler::new(TextureTarget::Tex2D, params, &faces).unwrap();
                    assert!(sampler.bilinear_levels_apply());
                    let p = &sampler.params;
                    for phase in [0, 1] {
                        for len in [64, 63, 7, 1] {
                            let mut s = [0.0f32; N];
                            let mut t = [0.0f32; N];
                            for i in 0..N {
                                s[i] = -1.3 + i as f32 * 0.0571;
                                t[i] = 2.1 - i as f32 * 0.043;
                            }
                            // λ from below the switch to beyond the last level, fractions included,
                            // and the odd ones.
                            let mut lambda = [0.0f32; QUADS_MAX];
                            for (k, l) in lambda.iter_mut().enumerate() {
                                *l = match k {
                                    0 => f32::NAN,
                                    1 => f32::INFINITY,
                                    2 => f32::NEG_INFINITY,
                                    3 => 0.5,
                                    4 => 1e30,
                                    _ => -0.7 + k as f32 * 0.193,
                                };
                            }
                            let mut out = [[0.0f32; N]; 4];
                            let mut packed = [0u32; QUADS_MAX];
                            packed_levels(p, &lambda, &mut packed);
                            bilinear_span(&sampler, &s, &t, len, Some(QuadLevels { quad: &packed, phase }), SpanOut::Texels(&mut out));
                            let mut two = false;
                            for i in 0..len {
                                let choice = choose_levels(p, lambda[(i + phase) >> 1]);
                                two |= matches!(choice, LevelChoice::Two(_, _, w) if w > 0.1);
                                let want = sampler.sample(0, [s[i], t[i], 0.0], choice);
                                assert_eq!(texel(&out, i), want, "{wrap:?} {mip:?} {choice:?} s={} t={}", s[i], t[i]);
                            }
                            assert!(two || mip != MipFilter::Linear || len < 20);
                        }
                    }
                }
            }
        }
        // A nearest magnification filter is not this path's.
        let params = SamplerParams { min: Filter::Linear, mag: Filter::Nearest, ..SamplerParams::default() };
        assert!(!Sampler::new(TextureTarget::Tex2D, params, &faces).unwrap().bilinear_levels_apply());
        // Nor levels of the wrong size.
        let mut odd = faces.clone();
        odd[0][2] = Some(image(3, 2, vec![[0; 4]; 6]));
        let params = SamplerParams { min: Filter::Linear, mag: Filter::Linear, mip: MipFilter::Linear, ..SamplerParams::default() };
        assert!(!Sampler::new(TextureTarget::Tex2D, params, &odd).unwrap().bilinear_levels_apply());
        let params = SamplerParams { mip: MipFilter::None, ..params };
        assert!(Sampler::new(TextureTarget::Tex2D, params, &odd).unwrap().bilinear_levels_apply());
    }
}
