//! 8-bit bilinear and trilinear filtering of whole spans: the fast path of
//! texture sampling for 2D textures filtered LINEAR in llvmpipe's 8-bit
//! fixed point (REPEAT or CLAMP_TO_EDGE, power-of-two levels).
//!
//! In: a span's s and t (q = 1), and per fragment λ (after bias and clamps;
//! the same for the two fragments of a 2×2 quad, [`QuadLambdas`]) or none
//! (the base level alone). Out ([`SpanOut`]): the filtered texels as one
//! array per channel ([`SpanTexels`]), the same numbers as
//! [`Sampler::sample`] gives fragment by fragment (unit tests compare the
//! two); or, for one unit under a fixed texture environment, the span's
//! colour through that environment, applied group by group with the
//! texels still in registers ([`crate::texture::env::fixed_group`]: the
//! same operations as after the span).
//!
//! The span is taken in groups of 8 fragments (one AVX2 register of u32),
//! each through these steps with its data in registers; all but the gather
//! vectorize:
//! 1. the levels from λ (first level, second level, 8-bit weight) in selects;
//! 2. per level, the fixed-point coordinates on both axes with the level's
//!    size taken per fragment (levels are complete: size = max(base size >>
//!    (level − base), 1), a power of two), and the indices of two texel
//!    pairs;
//! 3. the gather of two pairs of packed RGBA8 texels a fragment from the
//!    level's [`TexelPair`]s (texel x and its right neighbour, REPEAT's wrap
//!    included; CLAMP_TO_EDGE's x0 = x1 at an edge is a select), from one
//!    level when the group's fragments share it, else lane by lane. A level
//!    has 2ᵏ pairs and is indexed through a mask, so no bounds check is left
//!    (about 4 instructions a pair). The pairs are made once per image, on
//!    first use: twice the texels' memory, for half the loads;
//! 4. the lerps, two channels at a time in the 16-bit halves of a u32
//!    (R, B and G, A): llvmpipe's a + ⌊(w·(b − a) + 128) / 256⌋ is
//!    ⌊(a·(256 − w) + b·w + 128) / 256⌋, whose sums stay below 2¹⁶; then
//!    the lerp between the two levels' results, the same way.
//!
//! Measured with callgrind (one thread, whole program) on
//! `bench/scenes/textured_trilinear.c`, about 3.2 M textured fragments:
//! 1234 M instructions before this file (channel-by-channel i32 lerps per
//! run of fragments on equal levels, usize index products, a libm log2f for
//! every quad), 641 M with the two-channel lanes and planar texels, 516 M
//! with groups of 8 and masked gathers, 487 M with the levels per group,
//! 461 M with texel pairs (and the λ loop made to vectorize again), 448 M
//! with the environment applied in the group loop (no [`SpanTexels`] to
//! zero, store and read back).
//! Of those, this file is about 75 instructions a fragment (most sample two
//! levels), a quarter of it the scalar gather of 2 × 8 pairs.

use std::sync::Arc;

use crate::fragment::{LANES, SPAN_MAX};
use crate::texture::env::{self, AlphaOp, RgbOp};
use crate::texture::image::TexelPair;
use crate::texture::sample::{clamp_select, floor_index, round_index, MipFilter, Sampler, SamplerParams, Wrap};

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

/// The λ of a span's 2×2 quads: `quad[k]` for quad k of the span, whose
/// fragment i is in quad (i + phase) / 2, `phase` being 1 when the span
/// starts on the right pixel of its first quad.
#[derive(Copy, Clone)]
pub struct QuadLambdas<'a> {
    pub quad: &'a [f32; QUADS_MAX],
    pub phase: usize,
}

impl QuadLambdas<'_> {
    /// The λ of group k's fragments: quads 4k .. 4k + 4 two by two, one
    /// fragment later with phase 1 (two fixed shuffles and a select).
    #[inline(always)]
    fn group(&self, k: usize) -> [f32; G] {
        let q: &[f32; 5] = self.quad[(4 * k).min(QUADS_MAX - 5)..].first_chunk().expect("five quads");
        let even = [q[0], q[0], q[1], q[1], q[2], q[2], q[3], q[3]];
        let odd = [q[0], q[1], q[1], q[2], q[2], q[3], q[3], q[4]];
        if self.phase & 1 == 0 {
            even
        } else {
            odd
        }
    }
}

/// Pass 1, for a group of fragments: their levels from their λ, as
/// [`crate::texture::sample::choose_levels`] chooses them, with the weight
/// quantized as [`Sampler::sample`] does (⌊fract(λ)·256⌋ in [0, 255]), in
/// selects so the loops vectorize. First level, second level, weight.
#[inline(always)]
#[expect(clippy::neg_cmp_op_on_partial_ord, reason = "NaN must magnify")]
fn levels(p: &SamplerParams, mip: MipFilter, lambda: &[f32; G]) -> [[u32; G]; 3] {
    let base = p.base_level as u32;
    let q = p.max_level as u32;
    let switch = p.switch_point();
    let span = (q - base) as f32;
    let mut out = [[base; G], [base; G], [0; G]];
    match mip {
        MipFilter::None => {}
        MipFilter::Nearest => {
            for j in 0..G {
                let l = lambda[j];
                // d = 0 if λ ≤ ½, else ⌈λ + ½⌉ − 1 = −⌊−(λ + ½)⌋ − 1, in [0, q − base].
                let d = if l <= 0.5 { 0 } else { (-floor_index(-(l + 0.5)) - 1).max(0).min((q - base) as i32) };
                let level = if !(l > switch) { base } else { base + d as u32 };
                out[0][j] = level;
                out[1][j] = level;
            }
        }
        MipFilter::Linear => {
            for j in 0..G {
                let l = lambda[j];
                let fl = floor_index(l);
                let d1 = base.wrapping_add(fl as u32);
                let w = floor_index(clamp_select((l - fl as f32) * 256.0, 0.0, 255.0)) as u32;
                let (a, b, w) = if !(l > switch) {
                    (base, base, 0)
                } else if l >= span {
                    (q, q, 0)
                } else {
                    (d1, d1 + 1, w)
                };
                out[0][j] = a;
                out[1][j] = b;
                out[2][j] = w;
            }
        }
    }
    out
}

/// [`crate::texture::sample::wrap_linear_fixed`] on one axis of size n (a
/// power of two), with the arithmetic of the span loop it replaced (⌊s⌋
/// and rounding by magic numbers): texel indices i0, i1 and the 8-bit
/// weight of i1.
#[inline(always)]
fn axis<const REPEAT: bool>(s: f32, n: u32) -> (u32, u32, u32) {
    let n = n as i32;
    let nf = n as f32;
    let u = if REPEAT { (s - floor_index(s) as f32) * nf } else { clamp_select(s, -2.0 / nf, 1.0 + 2.0 / nf) * nf };
    let fixed = round_index(u * 256.0) - 128;
    let lo = fixed >> 8;
    let w = (fixed & 0xff) as u32;
    if REPEAT {
        ((lo & (n - 1)) as u32, ((lo + 1) & (n - 1)) as u32, w)
    } else {
        (lo.max(0).min(n - 1) as u32, (lo + 1).max(0).min(n - 1) as u32, w)
    }
}

/// The base level's size as powers of two: a level's size is max(base
/// size >> (level − base), 1) ([`Sampler::bilinear_levels_apply`] checked it).
#[derive(Copy, Clone)]
struct Geometry {
    base: u32,
    /// log2 of the base level's width and height.
    lw0: u32,
    lh0: u32,
}

/// The inner image of a 2D level as horizontal pairs of texels: entry
/// y·w + x holds texel (x, y) (low half) and ((x + 1) mod w, y) (high
/// half). `texels` are stored with rows of `row` and a border of `border`;
/// missing texels read as zeros.
pub fn texel_pairs(texels: &[[u8; 4]], row: usize, border: usize, w: usize, h: usize) -> Vec<TexelPair> {
    let mut out = Vec::with_capacity(w * h);
    for y in 0..h {
        let start = (y + border) * row + border;
        match texels.get(start..start + w) {
            Some(r) if w > 0 => {
                let next = r[1..].iter().chain(&r[..1]);
                out.extend(r.iter().zip(next).map(|(a, b)| [u32::from_le_bytes(*a), u32::from_le_bytes(*b)]));
            }
            _ => out.resize(out.len() + w, [0; 2]),
        }
    }
    out
}

/// The pairs at `idx` (two rows) of one level, into `out`. A level has 2ᵏ
/// entries, indexed through a mask, so the compiler drops the bounds checks
/// (the indices are in range by construction).
#[inline(always)]
fn gather(tex: &[TexelPair], idx: &[[u32; G]; 2], out: &mut [[TexelPair; G]; 2]) {
    let len = tex.len();
    if len.is_power_of_two() {
        let mask = len - 1;
        let tex = &tex[..=mask];
        for k in 0..2 {
            for j in 0..G {
                out[k][j] = tex[idx[k][j] as usize & mask];
            }
        }
    }
}

/// Passes 2–4 for a group of fragments, each on its level `level[j]`:
/// the bilinear result as even and odd channel pairs.
#[inline(always)]
fn filter_group<const RS: bool, const RT: bool>(levels: &[Arc<[TexelPair]>], g: Geometry, s: &[f32; G], t: &[f32; G], level: &[u32; G]) -> ([u32; G], [u32; G]) {
    let mut idx = [[0u32; G]; 2];
    let (mut fx, mut fy) = ([0u32; G], [0u32; G]);
    // x0 = x1 (CLAMP_TO_EDGE at an edge): a row's two texels are both x0.
    let mut same = [false; G];
    for j in 0..G {
        let shift = level[j].wrapping_sub(g.base);
        let (lw, lh) = (g.lw0.saturating_sub(shift), g.lh0.saturating_sub(shift));
        let (x0, x1, wx) = axis::<RS>(s[j], 1 << lw);
        let (y0, y1, wy) = axis::<RT>(t[j], 1 << lh);
        (idx[0][j], idx[1][j]) = ((y0 << lw) + x0, (y1 << lw) + x0);
        same[j] = x0 == x1;
        (fx[j], fy[j]) = (wx, wy);
    }
    // The gather: the only scalar pass.
    let mut q = [[[0u32; 2]; G]; 2];
    // The level's pairs, by index from the base (a missing one has none).
    let pairs = |l: u32| -> &[TexelPair] { levels.get(l.wrapping_sub(g.base) as usize).map_or(&[], |p| p) };
    if level.iter().all(|&l| l == level[0]) {
        gather(pairs(level[0]), &idx, &mut q);
    } else {
        // Fragments on other levels than their neighbours' (λ changes
        // slowly, but the levels of a group often differ on small
        // triangles), lane by lane.
        for j in 0..G {
            let tex = pairs(level[j]);
            if tex.len().is_power_of_two() {
                let mask = tex.len() - 1;
                let tex = &tex[..=mask];
                for k in 0..2 {
                    q[k][j] = tex[idx[k][j] as usize & mask];
                }
            }
        }
    }
    // black_box: the pairs then go through memory and come apart in vector
    // shuffles; without it LLVM kept them in scalar registers and inserted
    // the halves one by one (~50 instructions more a group).
    let q = std::hint::black_box(q);
    // The four texels apart: row 0's (x0, x1), row 1's.
    let mut tx = [[0u32; G]; 4];
    for j in 0..G {
        [tx[0][j], tx[1][j]] = q[0][j];
        [tx[2][j], tx[3][j]] = q[1][j];
    }
    if !RS {
        // REPEAT's pairs are (x0, x1) as stored.
        for j in 0..G {
            if same[j] {
                (tx[1][j], tx[3][j]) = (tx[0][j], tx[2][j]);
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

/// Where [`bilinear_span`] puts the filtered texels.
pub enum SpanOut<'a> {
    /// Into the arrays of a [`SpanTexels`].
    Texels(&'a mut SpanTexels),
    /// Straight through a fixed texture environment ([`env::fixed_group`],
    /// `cc` its constant colour) into the span's colour (R, G, B, A
    /// arrays), group by group while they are in registers.
    Env { rgb: RgbOp, alpha: AlphaOp, cc: [f32; 4], color: &'a mut [[f32; N]; 4] },
}

/// The filtered texels of the first `len` fragments of a span: with `lambda`
/// (per fragment, after bias and clamps) the levels it selects, lerped by
/// the 8-bit weight; without, the base level alone. Only when
/// [`Sampler::bilinear_levels_apply`].
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
pub fn bilinear_span(sampler: &Sampler, s: &[f32; N], t: &[f32; N], len: usize, lambda: Option<QuadLambdas>, out: SpanOut) {
    // The output and the common environments are type parameters of the
    // loop (a closure each), so the group loop has no dispatch: with the
    // modes read in it, the compiler kept a jump table per channel and
    // speculated DECAL's 1 − alpha (~60 instructions a group).
    use {AlphaOp as A, RgbOp as C};
    let fixed = |rgb, alpha, cc: &[f32; 4], color: &mut [[f32; N]; 4], k, tex: &[[f32; G]; 4]| env::fixed_group(rgb, alpha, cc, color, k, tex);
    match out {
        SpanOut::Texels(texels) => wraps(sampler, s, t, len, lambda, |k, tex| {
            for (plane, v) in texels.iter_mut().zip(tex) {
                plane.as_chunks_mut::<G>().0[k] = *v;
            }
        }),
        SpanOut::Env { rgb, alpha, cc, color } => match (rgb, alpha) {
            (C::Modulate, A::Modulate) => wraps(sampler, s, t, len, lambda, |k, tex| fixed(C::Modulate, A::Modulate, &cc, color, k, tex)),
            (C::Modulate, A::Keep) => wraps(sampler, s, t, len, lambda, |k, tex| fixed(C::Modulate, A::Keep, &cc, color, k, tex)),
            _ => wraps(sampler, s, t, len, lambda, |k, tex| fixed(rgb, alpha, &cc, color, k, tex)),
        },
    }
}

/// [`span`] for the sampler's pair of wraps.
#[inline(always)]
fn wraps(sampler: &Sampler, s: &[f32; N], t: &[f32; N], len: usize, lambda: Option<QuadLambdas>, out: impl FnMut(usize, &[[f32; G]; 4])) {
    let wrap = sampler.params.wrap;
    match (wrap[0] == Wrap::Repeat, wrap[1] == Wrap::Repeat) {
        (true, true) => span::<true, true>(sampler, s, t, len, lambda, out),
        (true, false) => span::<true, false>(sampler, s, t, len, lambda, out),
        (false, true) => span::<false, true>(sampler, s, t, len, lambda, out),
        (false, false) => span::<false, false>(sampler, s, t, len, lambda, out),
    }
}

/// [`bilinear_span`] for one pair of wraps (REPEAT or CLAMP_TO_EDGE on s,
/// t): group k's texels (R, G, B, A arrays) go to `out(k, texels)`.
#[inline(always)]
fn span<const RS: bool, const RT: bool>(sampler: &Sampler, s: &[f32; N], t: &[f32; N], len: usize, lambda: Option<QuadLambdas>, mut out: impl FnMut(usize, &[[f32; G]; 4])) {
    let groups = len.div_ceil(G).min(N / G);
    let (lambda, mip) = match lambda {
        Some(l) => (l, sampler.params.mip),
        None => (QuadLambdas { quad: &[0.0; QUADS_MAX], phase: 0 }, MipFilter::None),
    };
    let [w0, h0, _] = sampler.base_level().size();
    let tables = sampler.level_pairs();
    let g = Geometry { base: sampler.params.base_level as u32, lw0: w0.trailing_zeros(), lh0: h0.trailing_zeros() };
    const INV: f32 = 1.0 / 255.0;
    for k in 0..groups {
        let r = k * G..k * G + G;
        let group = |a: &[f32; N]| -> [f32; G] { a[r.clone()].try_into().expect("a group") };
        let (sg, tg) = (&group(s), &group(t));
        let [first, second, weight] = levels(&sampler.params, mip, &lambda.group(k));
        let (mut even, mut odd) = filter_group::<RS, RT>(tables, g, sg, tg, &first);
        if first != second {
            let (e2, o2) = filter_group::<RS, RT>(tables, g, sg, tg, &second);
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

    #[test]
    fn pairs_hold_each_texel_and_its_right_neighbour() {
        // 4 × 2 inner texels inside a border of 1 (stored 6 × 4).
        let stored: Vec<[u8; 4]> = (0..24u8).map(|i| [i, 100 + i, 0, 255]).collect();
        let packed = |i: usize| u32::from_le_bytes(stored[i]);
        let pairs = texel_pairs(&stored, 6, 1, 4, 2);
        assert_eq!(pairs.len(), 8);
        for y in 0..2 {
            for x in 0..4 {
                assert_eq!(pairs[y * 4 + x], [packed((y + 1) * 6 + x + 1), packed((y + 1) * 6 + (x + 1) % 4 + 1)]);
            }
        }
        // Texels that are not there read as zeros.
        assert_eq!(texel_pairs(&stored[..10], 6, 1, 4, 2), vec![[0; 2]; 8]);
    }

    #[test]
    fn changed_texels_get_new_pairs_and_old_levels_keep_theirs() {
        let mut img = image(2, 2, vec![[1, 0, 0, 0], [2, 0, 0, 0], [3, 0, 0, 0], [4, 0, 0, 0]]);
        let before = crate::texture::sample::Level::new(&img, 2).unwrap();
        assert_eq!(before.pairs()[0], [1, 2]);
        img.texels_mut()[1] = [9, 0, 0, 0];
        let after = crate::texture::sample::Level::new(&img, 2).unwrap();
        assert_eq!(after.pairs()[0], [1, 9]);
        assert_eq!(before.pairs()[0], [1, 2]);
        // A level made before the change but asked for its pairs only after
        // it still pairs the texels it holds.
        let mut img = image(2, 1, vec![[5, 0, 0, 0], [6, 0, 0, 0]]);
        let early = crate::texture::sample::Level::new(&img, 2).unwrap();
        img.texels_mut()[0] = [7, 0, 0, 0];
        assert_eq!(early.pairs()[0], [5, 6]);
        assert_eq!(crate::texture::sample::Level::new(&img, 2).unwrap().pairs()[0], [7, 6]);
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
                            bilinear_span(&sampler, &s, &t, len, Some(QuadLambdas { quad: &lambda, phase }), SpanOut::Texels(&mut out));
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
