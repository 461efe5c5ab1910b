//! 8-bit bilinear and trilinear filtering of whole spans: the fast path of
//! texture sampling for 2D textures filtered LINEAR in llvmpipe's 8-bit
//! fixed point (REPEAT or CLAMP_TO_EDGE, power-of-two levels).
//!
//! In: a span's s and t (q = 1), and per 2×2 quad λ (after bias and
//! clamps) or none (one level). Out: the filtered texels as one array per
//! channel ([`SpanTexels`]), the same numbers as [`Sampler::sample`] gives
//! fragment by fragment (unit tests compare the two).
//!
//! The span is taken in passes so that all but the gather vectorize (eight
//! fragments an instruction with AVX2):
//! 1. the levels of every quad (λ → first level, second level, 8-bit weight,
//!    [`span_levels`]), spread to its two fragments;
//! 2. per level, the fixed-point coordinates of every fragment on both axes,
//!    with the level's size taken per fragment (levels are complete:
//!    size = max(base size >> (level − base), 1)), and the four texel indices;
//! 3. the gather of four packed RGBA8 texels, per run of fragments on the
//!    same level (the only scalar pass; the index is clamped into the
//!    level so no bounds check is left in the loop);
//! 4. the lerps, two channels at a time in the 16-bit halves of a u32
//!    (R, B and G, A): llvmpipe's a + ⌊(w·(b − a) + 128) / 256⌋ is
//!    ⌊(a·(256 − w) + b·w + 128) / 256⌋, whose sums stay below 2¹⁶.
//!
//! Measured with callgrind on `bench/scenes/textured_trilinear.c` (about
//! 3.2 M textured fragments, one thread): the sampling took 0.64 G
//! instructions with the channel-by-channel i32 lerps per run of equal
//! levels, see docs/TEXTURE.md for the figures of this version.

use crate::fragment::{LANES, SPAN_MAX};
use crate::texture::sample::{floor_index, round_index, Level, MipFilter, Sampler, SamplerParams, Wrap};

const N: usize = SPAN_MAX;

/// One quad more than half a span: a span may start on a quad's right pixel.
pub const QUADS_MAX: usize = SPAN_MAX / 2 + 1;

/// The texels of a span, one array per channel (R, G, B, A), in [0, 1].
pub type SpanTexels = [[f32; N]; 4];

/// The levels each fragment of a span samples: first and second level
/// (equal when one level is used) and the 8-bit weight of the second, as
/// [`Sampler::sample`] quantizes a [`crate::texture::sample::LevelChoice`].
#[derive(Clone, Debug)]
pub struct SpanLevels {
    pub first: [u32; N],
    pub second: [u32; N],
    pub weight: [u32; N],
}

impl Default for SpanLevels {
    fn default() -> Self {
        Self { first: [0; N], second: [0; N], weight: [0; N] }
    }
}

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

/// The fragments of a span in whole groups of [`LANES`] (lanes past `len`
/// compute values nothing reads).
#[inline(always)]
fn lanes_of(len: usize) -> usize {
    len.div_ceil(LANES).min(N / LANES) * LANES
}

/// The levels of `quads` quads from their λ (pass 1, per quad): the level
/// choice of [`crate::texture::sample::choose_levels`] with the weight
/// quantized as [`crate::texture::sample::LevelPick`]... as
/// [`Sampler::sample`] does, in selects so the loop vectorizes.
#[inline(always)]
#[expect(clippy::neg_cmp_op_on_partial_ord, reason = "NaN must magnify")]
fn quad_levels(p: &SamplerParams, lambda: &[f32; QUADS_MAX], quads: usize, out: &mut [[u32; QUADS_MAX]; 3]) {
    let base = p.base_level as u32;
    let q = p.max_level as u32;
    let switch = p.switch_point();
    let span = (q - base) as f32;
    let n = quads.min(QUADS_MAX);
    match p.mip {
        MipFilter::None => {
            out[0][..n].fill(base);
            out[1][..n].fill(base);
            out[2][..n].fill(0);
        }
        MipFilter::Nearest => {
            for k in 0..n {
                let l = lambda[k];
                // d = 0 if λ ≤ ½, else ⌈λ + ½⌉ − 1 = −⌊−(λ + ½)⌋ − 1, in [0, q − base].
                let d = if l <= 0.5 { 0 } else { (-floor_index(-(l + 0.5)) - 1).max(0).min((q - base) as i32) };
                let level = if !(l > switch) { base } else { base + d as u32 };
                out[0][k] = level;
                out[1][k] = level;
                out[2][k] = 0;
            }
        }
        MipFilter::Linear => {
            for k in 0..n {
                let l = lambda[k];
                let fl = floor_index(l);
                let first = base.wrapping_add(fl as u32);
                // ⌊fract(λ)·256⌋ truncated to [0, 255].
                let w = floor_index(((l - fl as f32) * 256.0).max(0.0).min(255.0)) as u32;
                let (a, b, w) = if !(l > switch) {
                    (base, base, 0)
                } else if l >= span {
                    (q, q, 0)
                } else {
                    (first, first + 1, w)
                };
                out[0][k] = a;
                out[1][k] = b;
                out[2][k] = w;
            }
        }
    }
}

/// Pass 1: the levels of a span's `len` fragments from the λ of its quads;
/// `phase` is 1 when the span starts on the right pixel of its first quad.
pub fn span_levels(p: &SamplerParams, lambda: &[f32; QUADS_MAX], phase: usize, len: usize, out: &mut SpanLevels) {
    let quads = (len + phase).div_ceil(2);
    let mut per_quad = [[0u32; QUADS_MAX]; 3];
    quad_levels(p, lambda, quads, &mut per_quad);
    let n = len.min(N);
    let phase = phase & 1;
    for i in 0..n {
        let k = (i + phase) >> 1;
        out.first[i] = per_quad[0][k];
        out.second[i] = per_quad[1][k];
        out.weight[i] = per_quad[2][k];
    }
}

/// Pass 2 on one axis: for every lane, the level's size n = max(n0 >>
/// shift, 1), then [`crate::texture::sample::wrap_linear_fixed`]'s texel
/// indices i0, i1 and 8-bit weight (the arithmetic of the span loop it
/// replaced: ⌊s⌋ and rounding by magic numbers).
#[inline(always)]
#[expect(clippy::manual_clamp, reason = "f32::clamp keeps NaN; max/min map it to the lower bound")]
fn axis<const REPEAT: bool>(s: &[f32; N], lanes: usize, n0: u32, shift: &[u32; N], i0: &mut [u32; N], i1: &mut [u32; N], weight: &mut [u32; N]) {
    for i in 0..lanes {
        let n = (n0.wrapping_shr(shift[i])).max(1) as i32;
        let nf = n as f32;
        let s = s[i];
        let u = if REPEAT { (s - floor_index(s) as f32) * nf } else { s.max(-2.0 / nf).min(1.0 + 2.0 / nf) * nf };
        let fixed = round_index(u * 256.0) - 128;
        let lo = fixed >> 8;
        weight[i] = (fixed & 0xff) as u32;
        if REPEAT {
            i0[i] = (lo & (n - 1)) as u32;
            i1[i] = ((lo + 1) & (n - 1)) as u32;
        } else {
            i0[i] = lo.max(0).min(n - 1) as u32;
            i1[i] = (lo + 1).max(0).min(n - 1) as u32;
        }
    }
}

/// One level's bilinear result per lane, as even and odd channel pairs.
struct Filtered {
    even: [u32; N],
    odd: [u32; N],
}

/// Passes 2–4 for the level `level[i]` of every fragment.
#[inline(always)]
fn filter_level(sampler: &Sampler, s: &[f32; N], t: &[f32; N], len: usize, level: &[u32; N], out: &mut Filtered) {
    let lanes = lanes_of(len);
    let base = sampler.params.base_level as u32;
    let base_level = sampler.base_level();
    let [w0, h0, _] = base_level.size();
    let b = base_level.raw().2 as u32;
    let mut shift = [0u32; N];
    for i in 0..lanes {
        shift[i] = level[i].wrapping_sub(base);
    }
    let (mut x0, mut x1, mut fx) = ([0u32; N], [0u32; N], [0u32; N]);
    let (mut y0, mut y1, mut fy) = ([0u32; N], [0u32; N], [0u32; N]);
    let wrap = sampler.params.wrap;
    if wrap[0] == Wrap::Repeat {
        axis::<true>(s, lanes, w0 as u32, &shift, &mut x0, &mut x1, &mut fx);
    } else {
        axis::<false>(s, lanes, w0 as u32, &shift, &mut x0, &mut x1, &mut fx);
    }
    if wrap[1] == Wrap::Repeat {
        axis::<true>(t, lanes, h0 as u32, &shift, &mut y0, &mut y1, &mut fy);
    } else {
        axis::<false>(t, lanes, h0 as u32, &shift, &mut y0, &mut y1, &mut fy);
    }
    // Stored index (y + b)·row + x + b, row = level width + 2·border.
    let mut idx = [[0u32; N]; 4];
    for i in 0..lanes {
        let row = (w0 as u32).wrapping_shr(shift[i]).max(1) + 2 * b;
        let (r0, r1) = ((y0[i] + b) * row + b, (y1[i] + b) * row + b);
        idx[0][i] = r0 + x0[i];
        idx[1][i] = r0 + x1[i];
        idx[2][i] = r1 + x0[i];
        idx[3][i] = r1 + x1[i];
    }
    // The gather, per run of fragments on one level.
    let mut quad = [[0u32; N]; 4];
    let n = len.min(N);
    let mut start = 0;
    while start < n {
        let l = level[start];
        let mut end = start + 1;
        while end < n && level[end] == l {
            end += 1;
        }
        if let Some(lv) = sampler.level(0, l as usize) {
            gather(lv, &idx, start, end, &mut quad);
        }
        start = end;
    }
    for i in 0..lanes {
        let (a, bb, c, d) = (quad[0][i], quad[1][i], quad[2][i], quad[3][i]);
        let (wx, wy) = (fx[i], fy[i]);
        let top = lerp_pair(a & LO, bb & LO, wx);
        let bottom = lerp_pair(c & LO, d & LO, wx);
        out.even[i] = lerp_pair(top, bottom, wy);
        let top = lerp_pair((a >> 8) & LO, (bb >> 8) & LO, wx);
        let bottom = lerp_pair((c >> 8) & LO, (d >> 8) & LO, wx);
        out.odd[i] = lerp_pair(top, bottom, wy);
    }
}

/// Pass 3 for fragments `start..end`, all on level `lv`.
#[inline(always)]
fn gather(lv: &Level, idx: &[[u32; N]; 4], start: usize, end: usize, quad: &mut [[u32; N]; 4]) {
    let texels = lv.raw().0;
    let Some(last) = texels.len().checked_sub(1) else { return };
    for k in 0..4 {
        for i in start..end.min(N) {
            quad[k][i] = u32::from_le_bytes(texels[(idx[k][i] as usize).min(last)]);
        }
    }
}

/// The filtered texels of a span: the first level's alone, or lerped with
/// the second's by the 8-bit weight. Only when [`Sampler::bilinear_levels_apply`].
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
pub fn bilinear_span(sampler: &Sampler, s: &[f32; N], t: &[f32; N], len: usize, levels: &SpanLevels, out: &mut SpanTexels) {
    let lanes = lanes_of(len);
    let mut a = Filtered { even: [0; N], odd: [0; N] };
    filter_level(sampler, s, t, len, &levels.first, &mut a);
    let two = levels.first[..len.min(N)] != levels.second[..len.min(N)];
    let (even, odd) = if two {
        let mut b = Filtered { even: [0; N], odd: [0; N] };
        filter_level(sampler, s, t, len, &levels.second, &mut b);
        for i in 0..lanes {
            let w = levels.weight[i];
            b.even[i] = lerp_pair(a.even[i], b.even[i], w);
            b.odd[i] = lerp_pair(a.odd[i], b.odd[i], w);
        }
        (b.even, b.odd)
    } else {
        (a.even, a.odd)
    };
    const INV: f32 = 1.0 / 255.0;
    for i in 0..lanes {
        out[0][i] = (even[i] & 0xff) as f32 * INV;
        out[1][i] = (odd[i] & 0xff) as f32 * INV;
        out[2][i] = (even[i] >> 16) as f32 * INV;
        out[3][i] = (odd[i] >> 16) as f32 * INV;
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
                            let mut lv = SpanLevels::default();
                            span_levels(p, &lambda, phase, len, &mut lv);
                            let mut out = [[0.0f32; N]; 4];
                            bilinear_span(&sampler, &s, &t, len, &lv, &mut out);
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
