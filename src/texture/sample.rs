//! Texture sampling: from a fragment's texture coordinates to a filtered
//! texel (GL 1.4 §3.8.7–3.8.9).
//!
//! In: per fragment s, t, r (after the division by q), per 2×2 quad the
//! scale factor ρ from the coordinates' screen-space differences, the
//! sampler parameters and the levels of one texture object. Out: RGBA in
//! [0, 1].
//!
//! The arithmetic follows llvmpipe's where the spec leaves room
//! (docs/TEXTURE.md, "Sampling", has the measurements):
//! - λ is computed once per 2×2 quad from the differences of the
//!   perspective-correct coordinates across the quad (right − left on the
//!   upper row, lower − upper on the left column), ρ² = max(|∂/∂x|², |∂/∂y|²)
//!   in texels of the base level, λ = ½·log2(ρ²) with llvmpipe's
//!   piecewise-linear log2 (exact at powers of two) where a fraction is needed.
//! - Texel centres are at integer + ½: u = s·w − ½ for LINEAR, ⌊s·w⌋ for NEAREST.
//! - With REPEAT or CLAMP_TO_EDGE on every used axis llvmpipe filters in
//!   8-bit fixed point ("AoS" path): u in 1/256 texel, rounded, the weight
//!   is its low 8 bits, each lerp is `a + ((w·(b − a) + 128) >> 8)`; the other
//!   wrap modes filter in f32. [`Sampler`] reproduces both.
//!
//! NaN and infinite coordinates give some texel of the image (never an
//! index outside it): every float is clamped before it becomes an integer.

use crate::fragment::SPAN_MAX;
use crate::state::texture::TextureTarget;
use crate::texture::bilinear::{self, SpanTexels};
use crate::texture::TexImage;

/// GL_TEXTURE_WRAP_S/T/R.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Wrap {
    Repeat,
    Clamp,
    ClampToEdge,
    ClampToBorder,
    MirroredRepeat,
}

/// NEAREST or LINEAR within one image.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Filter {
    Nearest,
    Linear,
}

/// How the minification filter chooses levels.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum MipFilter {
    /// NEAREST or LINEAR: the base level only.
    None,
    /// *_MIPMAP_NEAREST.
    Nearest,
    /// *_MIPMAP_LINEAR.
    Linear,
}

/// The sampler state of one texture object as a draw uses it.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct SamplerParams {
    pub min: Filter,
    pub mip: MipFilter,
    pub mag: Filter,
    pub wrap: [Wrap; 3],
    /// GL_TEXTURE_BORDER_COLOR, clamped to [0, 1].
    pub border: [f32; 4],
    pub min_lod: f32,
    pub max_lod: f32,
    /// The levels sampled: base level and q (GL 1.4 §3.8.8), q ≥ base.
    pub base_level: usize,
    pub max_level: usize,
    /// Texture object bias plus texture unit bias, clamped to
    /// ±GL_MAX_TEXTURE_LOD_BIAS.
    pub lod_bias: f32,
}

impl Default for SamplerParams {
    fn default() -> Self {
        Self {
            min: Filter::Nearest,
            mip: MipFilter::Linear,
            mag: Filter::Linear,
            wrap: [Wrap::Repeat; 3],
            border: [0.0; 4],
            min_lod: -1000.0,
            max_lod: 1000.0,
            base_level: 0,
            max_level: 1000,
            lod_bias: 0.0,
        }
    }
}

/// GL_MAX_TEXTURE_LOD_BIAS (as Mesa).
pub const MAX_LOD_BIAS: f32 = 15.0;

impl SamplerParams {
    /// The magnification/minification switch point c (GL 1.4 §3.8.9): 0.5
    /// when magnifying with LINEAR and minifying with a *_MIPMAP_NEAREST
    /// filter, else 0. (llvmpipe always uses 0, the GL 3.1 rule: see
    /// docs/MESA-DIFFERENCES.md.)
    pub fn switch_point(&self) -> f32 {
        if self.mag == Filter::Linear && self.mip == MipFilter::Nearest {
            0.5
        } else {
            0.0
        }
    }

    /// Whether any λ is needed: the filter differs between magnification
    /// and minification, or minification uses mipmaps.
    pub fn needs_lod(&self) -> bool {
        self.mip != MipFilter::None || self.min != self.mag
    }
}

/// One stored level (one face) as the sampler reads it.
#[derive(Clone, Debug)]
pub struct Level {
    texels: std::sync::Arc<Vec<[u8; 4]>>,
    /// Size without the border, per axis (1 for unused axes).
    size: [i32; 3],
    /// The border width on each axis (0 for unused axes).
    border: [i32; 3],
    /// Stored row and slice lengths in texels.
    row: usize,
    slice: usize,
    /// The image's quad chains (2D base levels, the bilinear span path).
    quads: crate::texture::image::QuadChains,
}

/// Levels are equal when they read the same stored texels (the same
/// allocation: an image changed since is a copy) the same way.
impl PartialEq for Level {
    fn eq(&self, other: &Level) -> bool {
        std::sync::Arc::ptr_eq(&self.texels, &other.texels)
            && (self.size, self.border, self.row, self.slice) == (other.size, other.border, other.row, other.slice)
    }
}

impl Level {
    /// A level of a `dims`-dimensional image. `None` when the stored texels
    /// do not cover the declared size (never the case for a complete texture).
    pub fn new(image: &TexImage, dims: usize) -> Option<Level> {
        let b = image.border as i32;
        let stored = [image.width, image.height, image.depth];
        let mut size = [1i32; 3];
        let mut border = [0i32; 3];
        for axis in 0..dims.min(3) {
            border[axis] = b;
            size[axis] = (stored[axis] as i32 - 2 * b).max(1);
        }
        if image.texels.len() < image.width * image.height * image.depth || image.width == 0 {
            return None;
        }
        Some(Level { texels: image.texels.clone(), size, border, row: image.width, slice: image.width * image.height, quads: image.quads.clone() })
    }

    pub fn size(&self) -> [i32; 3] {
        self.size
    }

    /// The stored texel at inner (i, j) of a 2D level, indices in range.
    #[inline(always)]
    pub fn texel(&self, i: i32, j: i32) -> [u8; 4] {
        self.stored(i, j, 0)
    }

    /// The stored texels, their row length and the border width (for the
    /// fast paths that index them directly).
    pub fn raw(&self) -> (&[[u8; 4]], usize, i32) {
        (&self.texels, self.row, self.border[0])
    }

    /// The inner image's texel (x, y) of a 2D level, packed RGBA8; zero
    /// for one not stored (never for a complete texture).
    #[inline(always)]
    pub(crate) fn packed(&self, x: usize, y: usize) -> u32 {
        let idx = (y + self.border[1] as usize) * self.row + x + self.border[0] as usize;
        u32::from_le_bytes(self.texels.get(idx).copied().unwrap_or([0; 4]))
    }

    /// The texel at (i, j, k) of the inner image, indices in [−border, size + border).
    #[inline(always)]
    fn stored(&self, i: i32, j: i32, k: i32) -> [u8; 4] {
        let x = (i + self.border[0]) as usize;
        let y = (j + self.border[1]) as usize;
        let z = (k + self.border[2]) as usize;
        let idx = z * self.slice + y * self.row + x;
        self.texels.get(idx).copied().unwrap_or([0; 4])
    }

    /// The texel at (i, j, k), or the border colour for indices outside the
    /// image and its border.
    #[inline(always)]
    fn fetch(&self, i: i32, j: i32, k: i32, border: &[f32; 4]) -> [f32; 4] {
        let inside = |v: i32, axis: usize| v >= -self.border[axis] && v < self.size[axis] + self.border[axis];
        if inside(i, 0) && inside(j, 1) && inside(k, 2) {
            to_float(self.stored(i, j, k))
        } else {
            *border
        }
    }
}

#[inline(always)]
pub fn to_float(t: [u8; 4]) -> [f32; 4] {
    t.map(|c| c as f32 * (1.0 / 255.0))
}

/// ⌊x⌋ as an integer, saturating (NaN gives 0). `f32::floor` is a libm call
/// on baseline x86-64 (no SSE4.1): ~90 instructions, measured by callgrind
/// on bench/scenes/textured_nearest.c, where it was a sixth of the frame.
#[inline(always)]
pub fn floor_i32(x: f32) -> i32 {
    let i = x as i32;
    i.saturating_sub(((i as f32) > x) as i32)
}

/// x clamped to [lo, hi] (lo < hi), NaN to lo, as two compare-selects:
/// x86's maxps and minps exactly (f32::max and f32::min take three
/// instructions each once vectorized, for their NaN rule). The same value
/// as `x.max(lo).min(hi)` but maybe for the sign of a zero.
#[inline(always)]
pub(crate) fn clamp_select(x: f32, lo: f32, hi: f32) -> f32 {
    let x = if x > lo { x } else { lo };
    if x < hi {
        x
    } else {
        hi
    }
}

/// ⌊x⌋ as an integer for span loops that should vectorize: x is clamped to
/// ±2²² (NaN to −2²²) and floored with the 1.5·2²³ magic number, all in
/// f32 and bit casts (no saturating float-to-int conversion).
#[inline(always)]
pub fn floor_index(x: f32) -> i32 {
    const MAGIC: f32 = 12_582_912.0;
    let xc = clamp_select(x, -4_194_304.0, 4_194_304.0);
    let r = (xc + MAGIC) - MAGIC;
    let f = r - if r > xc { 1.0 } else { 0.0 };
    (f + MAGIC).to_bits() as i32 - MAGIC.to_bits() as i32
}

/// ⌊x⌋ as a float, without the libm call (NaN and infinities pass through).
#[inline(always)]
pub fn floor_f(x: f32) -> f32 {
    if x.abs() < 8_388_608.0 {
        floor_i32(x) as f32
    } else {
        x
    }
}

/// x rounded to the nearest integer, ties to even (|x| < 2⁵¹; the f64
/// magic-number addition rounds in the FPU's default mode).
#[inline(always)]
fn round_even_i32(x: f32) -> i32 {
    const MAGIC: f64 = 6_755_399_441_055_744.0;
    ((x as f64 + MAGIC) - MAGIC) as i32
}

/// The fractional part s − ⌊s⌋ in [0, 1); 0 for NaN and infinities.
#[inline(always)]
fn fract(s: f32) -> f32 {
    let f = s - floor_f(s);
    if (0.0..1.0).contains(&f) {
        f
    } else {
        0.0
    }
}

/// `v` clamped to [lo, hi]; NaN becomes `lo`.
#[inline(always)]
fn clamp(v: f32, lo: f32, hi: f32) -> f32 {
    if v >= lo {
        v.min(hi)
    } else {
        lo
    }
}

/// GL 1.4's mirror(f): f − ⌊f⌋ when ⌊f⌋ is even, 1 − (f − ⌊f⌋) when odd.
#[inline(always)]
fn mirror(s: f32) -> f32 {
    let fl = floor_f(s);
    let f = fract(s);
    if !fl.is_finite() {
        return 0.0;
    }
    if floor_f(fl * 0.5) * 2.0 == fl {
        f
    } else {
        1.0 - f
    }
}

/// The texel index for NEAREST on one axis of size `n`: in [0, n) except
/// −1 or n for CLAMP_TO_BORDER (the border).
#[inline(always)]
pub fn wrap_nearest(wrap: Wrap, s: f32, n: i32) -> i32 {
    let nf = n as f32;
    let i = match wrap {
        Wrap::Repeat => floor_f(fract(s) * nf).min(nf - 1.0),
        Wrap::Clamp => floor_f(clamp(s, 0.0, 1.0) * nf).min(nf - 1.0),
        Wrap::ClampToEdge => clamp(floor_f(s * nf), 0.0, nf - 1.0),
        Wrap::ClampToBorder => clamp(floor_f(s * nf), -1.0, nf),
        Wrap::MirroredRepeat => clamp(floor_f(mirror(s) * nf), 0.0, nf - 1.0),
    };
    i as i32
}

/// The two texel indices and the weight of the second for LINEAR on one
/// axis: u = s'·n − ½, i0 = ⌊u⌋, i1 = i0 + 1, weight u − i0 (GL 1.4 eq. 3.21);
/// indices outside [0, n) mean the border.
#[inline(always)]
pub fn wrap_linear(wrap: Wrap, s: f32, n: i32) -> (i32, i32, f32) {
    let nf = n as f32;
    let split = |u: f32| {
        let fl = floor_f(u);
        (fl as i32, u - fl)
    };
    match wrap {
        Wrap::Repeat => {
            let (i0, w) = split(fract(s) * nf - 0.5);
            (wrap_index(i0, n), wrap_index(i0.saturating_add(1), n), w)
        }
        Wrap::Clamp => {
            let (i0, w) = split(clamp(s, 0.0, 1.0) * nf - 0.5);
            (i0, i0 + 1, w)
        }
        Wrap::ClampToEdge => {
            let (i0, w) = split(clamp(s * nf - 0.5, -1.0, nf));
            (i0.clamp(0, n - 1), (i0 + 1).clamp(0, n - 1), w)
        }
        Wrap::ClampToBorder => {
            let (i0, w) = split(clamp(s * nf - 0.5, -1.0, nf));
            (i0, (i0 + 1).min(n), w)
        }
        Wrap::MirroredRepeat => {
            let (i0, w) = split(mirror(s) * nf - 0.5);
            (i0.clamp(0, n - 1), (i0 + 1).clamp(0, n - 1), w)
        }
    }
}

/// LINEAR on one axis in llvmpipe's 8-bit fixed point (REPEAT or
/// CLAMP_TO_EDGE only): u in 1/256 texel rounded to nearest, less ½ texel;
/// the weight is the low 8 bits.
#[inline(always)]
pub fn wrap_linear_fixed(wrap: Wrap, s: f32, n: i32) -> (i32, i32, i32) {
    let nf = n as f32;
    let u = match wrap {
        Wrap::Repeat => fract(s) * nf,
        _ => clamp(s * nf, -2.0, nf + 2.0),
    };
    let fixed = round_even_i32(u * 256.0) - 128;
    let (i0, w) = (fixed >> 8, fixed & 0xff);
    match wrap {
        Wrap::Repeat => (wrap_index(i0, n), wrap_index(i0 + 1, n), w),
        _ => (i0.clamp(0, n - 1), (i0 + 1).clamp(0, n - 1), w),
    }
}

/// i mod n for the REPEAT wrap: a mask for the power-of-two sizes of GL 1.x
/// (integer division is most of a texel fetch otherwise).
#[inline(always)]
fn wrap_index(i: i32, n: i32) -> i32 {
    if n & (n - 1) == 0 {
        i & (n - 1)
    } else {
        i.rem_euclid(n)
    }
}

/// x rounded half to even as an integer, for span loops: clamped to ±2²²
/// (NaN to −2²²), the 1.5·2²³ magic number in f32, bit casts.
#[inline(always)]
pub(crate) fn round_index(x: f32) -> i32 {
    const MAGIC: f32 = 12_582_912.0;
    let xc = clamp_select(x, -4_194_304.0, 4_194_304.0);
    (xc + MAGIC).to_bits() as i32 - MAGIC.to_bits() as i32
}

/// llvmpipe's 8-bit lerp: a + ⌊(w·(b − a) + 128) / 256⌋ (measured,
/// `scripts/probes/texture/t01_lerp.c`: all 2048 values of the probe).
#[inline(always)]
fn lerp8(a: [i32; 4], b: [i32; 4], w: i32) -> [i32; 4] {
    std::array::from_fn(|c| a[c] + ((w * (b[c] - a[c]) + 128) >> 8))
}

#[inline(always)]
fn lerpf(a: [f32; 4], b: [f32; 4], w: f32) -> [f32; 4] {
    std::array::from_fn(|c| a[c] + w * (b[c] - a[c]))
}

/// Samples one level with one filter. `D` is the number of axes used (1–3).
#[inline(always)]
fn sample_level<const D: usize>(
    level: &Level,
    filter: Filter,
    fixed: bool,
    p: &SamplerParams,
    coord: [f32; 3],
) -> Level8OrFloat {
    let n = level.size;
    match filter {
        Filter::Nearest => {
            let mut idx = [0i32; 3];
            for a in 0..D {
                idx[a] = wrap_nearest(p.wrap[a], coord[a], n[a]);
            }
            if fixed {
                Level8OrFloat::Fixed(level.stored(idx[0], idx[1], idx[2]).map(|c| c as i32))
            } else {
                Level8OrFloat::Float(level.fetch(idx[0], idx[1], idx[2], &p.border))
            }
        }
        Filter::Linear if fixed => {
            let mut i0 = [0i32; 3];
            let mut i1 = [0i32; 3];
            let mut w = [0i32; 3];
            for a in 0..D {
                (i0[a], i1[a], w[a]) = wrap_linear_fixed(p.wrap[a], coord[a], n[a]);
            }
            let t = |i: i32, j: i32, k: i32| level.stored(i, j, k).map(|c| c as i32);
            let row = |j: i32, k: i32| lerp8(t(i0[0], j, k), t(i1[0], j, k), w[0]);
            let out = match D {
                1 => row(0, 0),
                2 => lerp8(row(i0[1], 0), row(i1[1], 0), w[1]),
                _ => {
                    let slice = |k: i32| lerp8(row(i0[1], k), row(i1[1], k), w[1]);
                    lerp8(slice(i0[2]), slice(i1[2]), w[2])
                }
            };
            Level8OrFloat::Fixed(out)
        }
        Filter::Linear => {
            let mut i0 = [0i32; 3];
            let mut i1 = [0i32; 3];
            let mut w = [0f32; 3];
            for a in 0..D {
                (i0[a], i1[a], w[a]) = wrap_linear(p.wrap[a], coord[a], n[a]);
            }
            let t = |i: i32, j: i32, k: i32| level.fetch(i, j, k, &p.border);
            let row = |j: i32, k: i32| lerpf(t(i0[0], j, k), t(i1[0], j, k), w[0]);
            let out = match D {
                1 => row(0, 0),
                2 => lerpf(row(i0[1], 0), row(i1[1], 0), w[1]),
                _ => {
                    let slice = |k: i32| lerpf(row(i0[1], k), row(i1[1], k), w[1]);
                    lerpf(slice(i0[2]), slice(i1[2]), w[2])
                }
            };
            Level8OrFloat::Float(out)
        }
    }
}

/// A level's filtered value: 8-bit (fixed-point path) or float.
#[derive(Copy, Clone, Debug)]
enum Level8OrFloat {
    Fixed([i32; 4]),
    Float([f32; 4]),
}

impl Level8OrFloat {
    #[inline(always)]
    fn to_float(self) -> [f32; 4] {
        match self {
            Level8OrFloat::Fixed(v) => v.map(|c| c as f32 * (1.0 / 255.0)),
            Level8OrFloat::Float(v) => v,
        }
    }
}

/// llvmpipe's fast log2: ⌊log2 x⌋ + (mantissa − 1), piecewise linear between
/// powers of two (exact at them). −∞ for ±0, NaN for NaN and negatives, ∞
/// for ∞. The special cases are selects on compares LLVM keeps as vector
/// compares (`x == ∞` and the like become scalar class tests), so span
/// loops of it vectorize.
#[inline(always)]
pub fn fast_log2(x: f32) -> f32 {
    let bits = x.to_bits();
    let exponent = ((bits >> 23) & 0xff) as i32 - 127;
    let mantissa = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    let v = exponent as f32 + mantissa - 1.0;
    // ±∞ and NaN (all exponent bits set) stay themselves, then negatives
    // (−∞ included) are NaN.
    let v = if bits & 0x7f80_0000 == 0x7f80_0000 { x } else { v };
    let v = if x < 0.0 { f32::NAN } else { v };
    if x == 0.0 {
        f32::NEG_INFINITY
    } else {
        v
    }
}

/// λ_base from ρ² (the squared scale factor in texels): ½·log2(ρ²).
/// `exact`: the correctly rounded integer path llvmpipe takes for NEAREST
/// mip filters without bias or LOD clamps; else its piecewise-linear log2.
#[inline(always)]
pub fn lod_from_rho2(rho2: f32, exact: bool) -> f32 {
    if exact {
        0.5 * rho2.log2()
    } else {
        0.5 * fast_log2(rho2)
    }
}

/// ρ² of a quad: the larger squared length of the coordinate differences
/// along x and along y, scaled to texels of the base level (`size`).
#[inline]
pub fn rho2(dx: [f32; 3], dy: [f32; 3], size: [f32; 3], dims: usize) -> f32 {
    let (mut lx, mut ly) = (0.0f32, 0.0f32);
    for a in 0..dims {
        let (x, y) = (dx[a] * size[a], dy[a] * size[a]);
        lx += x * x;
        ly += y * y;
    }
    lx.max(ly)
}

/// The levels a λ selects (GL 1.4 §3.8.8) and the weight of the second.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum LevelChoice {
    /// Magnification, or a non-mipmapped minification filter: the base level.
    Magnify,
    /// One level, minification filter.
    One(usize),
    /// Two levels and the weight of the second (MIPMAP_LINEAR).
    Two(usize, usize, f32),
}

/// The level choice for λ (after bias and clamping). `NaN` magnifies.
#[inline]
#[expect(clippy::neg_cmp_op_on_partial_ord, reason = "NaN must magnify")]
pub fn choose_levels(p: &SamplerParams, lambda: f32) -> LevelChoice {
    if !(lambda > p.switch_point()) {
        return LevelChoice::Magnify;
    }
    let base = p.base_level;
    let q = p.max_level;
    match p.mip {
        MipFilter::None => LevelChoice::One(base),
        MipFilter::Nearest => {
            // d = base if λ ≤ ½, else ⌈base + λ + ½⌉ − 1, at most q.
            // ⌈x⌉ − 1 = −⌊−x⌋ − 1.
            let d = if lambda <= 0.5 { 0.0 } else { -floor_f(-(lambda + 0.5)) - 1.0 };
            let d = clamp(d, 0.0, (q - base) as f32) as usize;
            LevelChoice::One(base + d)
        }
        MipFilter::Linear => {
            let span = (q - base) as f32;
            if lambda >= span {
                return LevelChoice::One(q);
            }
            let fl = floor_f(lambda);
            let d1 = base + fl as usize;
            LevelChoice::Two(d1, d1 + 1, lambda - fl)
        }
    }
}

/// λ after the bias and the LOD clamps (NaN stays NaN, and magnifies): a
/// select, so span loops of it vectorize.
#[inline(always)]
pub fn adjust_lod(p: &SamplerParams, lambda_base: f32) -> f32 {
    let l = lambda_base + p.lod_bias;
    let clamped = l.min(p.max_lod).max(p.min_lod);
    if l.is_nan() {
        l
    } else {
        clamped
    }
}

/// A texture object bound and complete on a unit, ready to sample.
#[derive(Clone, Debug, PartialEq)]
pub struct Sampler {
    pub target: TextureTarget,
    pub params: SamplerParams,
    /// `levels[face][level]`; one face except for cube maps (+X, −X, +Y, −Y, +Z, −Z).
    levels: Vec<Vec<Option<Level>>>,
    /// Axes used: 1, 2 or 3 (cube maps sample 2D faces).
    pub dims: usize,
    /// Base level size per axis, as floats (ρ is measured in its texels).
    pub base_size: [f32; 3],
    /// llvmpipe's 8-bit filtering applies (REPEAT / CLAMP_TO_EDGE on every axis).
    pub fixed_point: bool,
    /// The quad chain of the levels the bilinear span path reads, found
    /// or made on its first span ([`Sampler::level_quads`]).
    quads: LevelQuads,
}

/// [`Sampler::level_quads`]' table: derived from the levels, so any two
/// compare equal.
#[derive(Clone, Debug, Default)]
struct LevelQuads(std::sync::OnceLock<std::sync::Arc<[crate::texture::image::TexelQuad]>>);

impl PartialEq for LevelQuads {
    fn eq(&self, _: &LevelQuads) -> bool {
        true
    }
}

impl Sampler {
    /// A sampler over `faces[face][level]` of an object with `params`;
    /// `None` if the base level is missing.
    pub fn new(target: TextureTarget, params: SamplerParams, faces: &[Vec<Option<TexImage>>]) -> Option<Sampler> {
        let dims = match target {
            TextureTarget::Tex1D => 1,
            TextureTarget::Tex2D | TextureTarget::CubeMap => 2,
            TextureTarget::Tex3D => 3,
        };
        let levels: Vec<Vec<Option<Level>>> =
            faces.iter().map(|f| f.iter().map(|l| l.as_ref().and_then(|img| Level::new(img, dims))).collect()).collect();
        let base = levels.first()?.get(params.base_level)?.as_ref()?;
        let size = base.size;
        let simple = |w: Wrap| matches!(w, Wrap::Repeat | Wrap::ClampToEdge);
        let fixed_point = params.wrap[..dims].iter().all(|&w| simple(w));
        let mut params = params;
        // q never beyond the levels that exist.
        let last = levels[0].len().saturating_sub(1);
        params.max_level = params.max_level.min(last).max(params.base_level);
        Some(Sampler {
            target,
            params,
            levels,
            dims,
            base_size: [size[0] as f32, size[1] as f32, size[2] as f32],
            fixed_point,
            quads: LevelQuads::default(),
        })
    }

    /// The base level of the first face (it exists: [`Sampler::new`] checked).
    pub fn base_level(&self) -> &Level {
        self.levels[0][self.params.base_level].as_ref().expect("base level checked at construction")
    }

    pub(crate) fn level(&self, face: usize, level: usize) -> Option<&Level> {
        self.levels.get(face)?.get(level)?.as_ref()
    }

    /// LINEAR on the base level of a 2D texture in 8-bit fixed point (REPEAT
    /// or CLAMP_TO_EDGE on both axes) for the first `len` fragments of a
    /// span: [`bilinear::bilinear_span`] on one level. Sizes that are not
    /// powers of two take the per-fragment path.
    pub fn bilinear_fixed_2d(&self, s: &[f32; SPAN_MAX], t: &[f32; SPAN_MAX], len: usize, out: &mut SpanTexels) {
        let [w, h, _] = self.base_level().size;
        let len = len.min(SPAN_MAX);
        if w & (w - 1) != 0 || h & (h - 1) != 0 {
            for i in 0..len {
                let c = self.sample(0, [s[i], t[i], 0.0], LevelChoice::Magnify);
                for ch in 0..4 {
                    out[ch][i] = c[ch];
                }
            }
            return;
        }
        bilinear::bilinear_span(self, s, t, len, None, bilinear::SpanOut::Texels(out));
    }

    /// The quad chain ([`bilinear::quad_chain`]) of the levels from the
    /// base to q (the base alone without mipmaps): found on the base
    /// image if it was made from the same levels, else made there. Asked
    /// once per draw, by its first span.
    pub(crate) fn level_quads(&self) -> &[crate::texture::image::TexelQuad] {
        self.quads.0.get_or_init(|| {
            let p = &self.params;
            let last = if p.mip == MipFilter::None { p.base_level } else { p.max_level };
            let levels: Vec<&Level> = (p.base_level..=last).filter_map(|l| self.level(0, l)).collect();
            let from: Vec<_> = levels.iter().map(|lv| (&lv.texels, [lv.size[0] as usize, lv.size[1] as usize, lv.row, lv.border[0] as usize])).collect();
            self.base_level().quads.get_or_make(&from, || bilinear::quad_chain(&levels))
        })
    }

    /// Whether [`bilinear::bilinear_span`] may sample this texture: a 2D
    /// texture filtered LINEAR both ways (mipmapped or not) in 8-bit fixed
    /// point, whose levels from the base to q (the base alone without
    /// mipmaps) exist with power-of-two sizes max(base size >> k, 1) and the
    /// base level's border (as for a complete texture).
    pub fn bilinear_levels_apply(&self) -> bool {
        let p = &self.params;
        let base = self.base_level();
        let pot = |n: i32| n > 0 && n & (n - 1) == 0;
        let last = if p.mip == MipFilter::None { p.base_level } else { p.max_level };
        self.target == TextureTarget::Tex2D
            && self.fixed_point
            && p.mag == Filter::Linear
            && p.min == Filter::Linear
            && pot(base.size[0])
            && pot(base.size[1])
            && (p.base_level..=last).all(|l| {
                let k = (l - p.base_level) as u32;
                self.level(0, l).is_some_and(|lv| {
                    lv.size[0] == (base.size[0] >> k.min(31)).max(1) && lv.size[1] == (base.size[1] >> k.min(31)).max(1) && lv.border == base.border
                })
            })
    }

    /// The filtered colour at `coord` (s, t, r after any division by q, or
    /// for cube maps the face coordinates) on `face`, for the level choice.
    #[inline]
    pub fn sample(&self, face: usize, coord: [f32; 3], choice: LevelChoice) -> [f32; 4] {
        match self.dims {
            1 => self.sample_dims::<1>(face, coord, choice),
            2 => self.sample_dims::<2>(face, coord, choice),
            _ => self.sample_dims::<3>(face, coord, choice),
        }
    }

    #[inline(always)]
    fn sample_dims<const D: usize>(&self, face: usize, coord: [f32; 3], choice: LevelChoice) -> [f32; 4] {
        let p = &self.params;
        let one = |level: usize, filter: Filter| match self.level(face, level) {
            Some(l) => sample_level::<D>(l, filter, self.fixed_point, p, coord),
            None => Level8OrFloat::Float([0.0; 4]),
        };
        match choice {
            LevelChoice::Magnify => one(p.base_level, p.mag).to_float(),
            LevelChoice::One(l) => one(l, p.min).to_float(),
            LevelChoice::Two(l0, l1, w) => match (one(l0, p.min), one(l1, p.min)) {
                (Level8OrFloat::Fixed(a), Level8OrFloat::Fixed(b)) => {
                    let w8 = clamp(w * 256.0, 0.0, 255.0) as i32;
                    Level8OrFloat::Fixed(lerp8(a, b, w8)).to_float()
                }
                (a, b) => lerpf(a.to_float(), b.to_float(), w),
            },
        }
    }
}

/// Cube map face selection (GL 1.4 table 3.19): the face of the major axis
/// of (rx, ry, rz) and its (s, t) in [0, 1]. Faces are numbered +X, −X, +Y,
/// −Y, +Z, −Z. A zero or NaN direction gives face +X at its centre.
#[inline]
pub fn cube_face(r: [f32; 3]) -> (usize, [f32; 2]) {
    let [x, y, z] = r;
    let (ax, ay, az) = (x.abs(), y.abs(), z.abs());
    let face = if ax >= ay && ax >= az {
        if x >= 0.0 { 0 } else { 1 }
    } else if ay >= az {
        if y >= 0.0 { 2 } else { 3 }
    } else if z >= 0.0 {
        4
    } else {
        5
    };
    let [s, t, _] = cube_face_coords(face, r);
    (face, [s, t])
}

/// The (s, t, 0) of direction `r` on a given cube face (for the differences
/// of a quad whose pixels may look at other faces).
#[inline]
pub fn cube_face_coords(face: usize, r: [f32; 3]) -> [f32; 3] {
    let [x, y, z] = r;
    let (sc, tc, ma) = match face {
        0 => (-z, -y, x),
        1 => (z, -y, -x),
        2 => (x, z, y),
        3 => (x, -z, -y),
        4 => (x, -y, z),
        _ => (-x, -y, -z),
    };
    let ma = ma.abs();
    if ma.is_nan() || ma == 0.0 || ma.is_infinite() {
        return [0.5, 0.5, 0.0];
    }
    [(sc / ma + 1.0) * 0.5, (tc / ma + 1.0) * 0.5, 0.0]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::BaseFormat;

    fn image(w: usize, h: usize, texels: Vec<[u8; 4]>) -> TexImage {
        TexImage::new(w, h, 1, 0, 0, BaseFormat::Rgba, texels)
    }

    #[test]
    fn fast_floor_and_rounding_agree_with_libm() {
        for x in [0.0f32, -0.0, 0.5, -0.5, 1.0, -1.0, 1.5, -1.5, 2.5, 1e-30, -1e-30, 123456.7, -123456.7, 8388607.5, -8388607.5, 3e9, -3e9] {
            assert_eq!(floor_f(x), x.floor(), "{x}");
            if x.abs() < 2e9 {
                assert_eq!(floor_i32(x), x.floor() as i32, "{x}");
                assert_eq!(round_even_i32(x), x.round_ties_even() as i32, "{x}");
            }
        }
        for x in [0.0f32, -0.0, 0.5, -0.5, 1.0, -1.0, 1.5, -1.5, 2.5, -2.5, 1e-30, -1e-30, 123456.7, -123456.7, 4194303.5, -4194303.5] {
            assert_eq!(floor_index(x), x.floor() as i32, "{x}");
        }
        assert_eq!(floor_index(f32::NAN), -4_194_304);
        assert_eq!(floor_index(1e30), 4_194_304);
        assert!(floor_f(f32::NAN).is_nan());
        assert_eq!(floor_f(f32::INFINITY), f32::INFINITY);
        assert_eq!(floor_i32(f32::NAN), 0);
        assert_eq!(floor_i32(f32::NEG_INFINITY), i32::MIN);
        assert_eq!(floor_i32(f32::INFINITY), i32::MAX);
    }

    #[test]
    fn wrap_nearest_at_the_edges() {
        let n = 4;
        for w in [Wrap::Repeat, Wrap::Clamp, Wrap::ClampToEdge, Wrap::ClampToBorder, Wrap::MirroredRepeat] {
            for s in [0.0, 1.0, -0.0, -1.0, -1e-7, 1.0 + 1e-7, 1e30, -1e30, f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 0.999_999] {
                let i = wrap_nearest(w, s, n);
                let (lo, hi) = if w == Wrap::ClampToBorder { (-1, n) } else { (0, n - 1) };
                assert!(i >= lo && i <= hi, "{w:?} s={s} gave {i}");
            }
        }
        assert_eq!(wrap_nearest(Wrap::Repeat, 1.0, 4), 0);
        assert_eq!(wrap_nearest(Wrap::Repeat, -0.1, 4), 3);
        assert_eq!(wrap_nearest(Wrap::Clamp, 1.0, 4), 3);
        assert_eq!(wrap_nearest(Wrap::ClampToEdge, 1.5, 4), 3);
        assert_eq!(wrap_nearest(Wrap::ClampToBorder, 1.5, 4), 4);
        assert_eq!(wrap_nearest(Wrap::ClampToBorder, -0.01, 4), -1);
        // Mirrored: [1, 2) runs backwards.
        assert_eq!(wrap_nearest(Wrap::MirroredRepeat, 1.1, 4), 3);
        assert_eq!(wrap_nearest(Wrap::MirroredRepeat, -0.1, 4), 0);
        assert_eq!(wrap_nearest(Wrap::MirroredRepeat, 2.1, 4), 0);
    }

    #[test]
    fn wrap_linear_follows_the_spec() {
        // s = 0 with REPEAT straddles the last and the first texel, half each.
        assert_eq!(wrap_linear(Wrap::Repeat, 0.0, 4), (3, 0, 0.5));
        // CLAMP blends with the border at s = 0.
        assert_eq!(wrap_linear(Wrap::Clamp, -3.0, 4), (-1, 0, 0.5));
        assert_eq!(wrap_linear(Wrap::ClampToEdge, 0.0, 4), (0, 0, 0.5));
        assert_eq!(wrap_linear(Wrap::ClampToEdge, 1.0, 4), (3, 3, 0.5));
        assert_eq!(wrap_linear(Wrap::ClampToBorder, 5.0, 4), (4, 4, 0.0));
        assert_eq!(wrap_linear(Wrap::ClampToBorder, -5.0, 4), (-1, 0, 0.0));
        // At a texel centre the weight is 0.
        assert_eq!(wrap_linear(Wrap::Repeat, 0.625, 4), (2, 3, 0.0));
        for w in [Wrap::Repeat, Wrap::Clamp, Wrap::ClampToEdge, Wrap::ClampToBorder, Wrap::MirroredRepeat] {
            for s in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e30, -1e30] {
                let (i0, i1, wt) = wrap_linear(w, s, 8);
                assert!((-1..=8).contains(&i0) && (-1..=8).contains(&i1) && (0.0..=1.0).contains(&wt), "{w:?} {s}");
            }
            for s in [f32::NAN, f32::INFINITY, 1e30, -1e30] {
                if matches!(w, Wrap::Repeat | Wrap::ClampToEdge) {
                    let (i0, i1, wt) = wrap_linear_fixed(w, s, 8);
                    assert!((0..8).contains(&i0) && (0..8).contains(&i1) && (0..256).contains(&wt));
                }
            }
        }
    }

    #[test]
    fn bilinear_weights_match_the_spec_formula() {
        // 2×2 texture: values 0, 100 / 200, 255 in red.
        let img = image(2, 2, vec![[0, 0, 0, 255], [100, 0, 0, 255], [200, 0, 0, 255], [255, 0, 0, 255]]);
        let params = SamplerParams { min: Filter::Linear, mag: Filter::Linear, mip: MipFilter::None, wrap: [Wrap::Clamp; 3], ..SamplerParams::default() };
        let faces = vec![vec![Some(img.clone())]];
        let s = Sampler::new(TextureTarget::Tex2D, params, &faces).unwrap();
        assert!(!s.fixed_point);
        // At (0.6, 0.35): u = 0.7, v = 0.2 → α = 0.7, β = 0.2 (GL eq. 3.23).
        let c = s.sample(0, [0.6, 0.35, 0.0], LevelChoice::Magnify);
        let (a, b) = (0.7f32, 0.2f32);
        let expect = ((1.0 - a) * (1.0 - b) * 0.0 + a * (1.0 - b) * 100.0 + (1.0 - a) * b * 200.0 + a * b * 255.0) / 255.0;
        assert!((c[0] - expect).abs() < 1e-5, "{} vs {}", c[0], expect);
        // The fixed-point path: weights in 1/256, each lerp floors.
        let params = SamplerParams { wrap: [Wrap::ClampToEdge; 3], ..params };
        let s = Sampler::new(TextureTarget::Tex2D, params, &faces).unwrap();
        assert!(s.fixed_point);
        let c = s.sample(0, [0.6, 0.35, 0.0], LevelChoice::Magnify);
        // u·256 = 1.2·256 − 128 = 179.2 → 179 → (0, w 179); v: 0.7·256 − 128 = 51.2 → 51.
        let lerp = |x: i32, y: i32, w: i32| x + ((w * (y - x) + 128) >> 8);
        let expect = lerp(lerp(0, 100, 179), lerp(200, 255, 179), 51);
        assert_eq!((c[0] * 255.0).round() as i32, expect);
    }

    #[test]
    fn lod_and_level_selection() {
        let p = SamplerParams { min: Filter::Nearest, mip: MipFilter::Nearest, mag: Filter::Nearest, base_level: 0, max_level: 6, ..SamplerParams::default() };
        // ρ = 1 is the switch point c = 0: magnification.
        assert_eq!(choose_levels(&p, lod_from_rho2(1.0, true)), LevelChoice::Magnify);
        // ρ = 2^1.4 → level 1; ρ = 2^1.6 → level 2; beyond q → q.
        assert_eq!(choose_levels(&p, 1.4), LevelChoice::One(1));
        assert_eq!(choose_levels(&p, 1.6), LevelChoice::One(2));
        assert_eq!(choose_levels(&p, 0.3), LevelChoice::One(0));
        assert_eq!(choose_levels(&p, 40.0), LevelChoice::One(6));
        assert_eq!(choose_levels(&p, f32::NAN), LevelChoice::Magnify);
        assert_eq!(choose_levels(&p, f32::INFINITY), LevelChoice::One(6));
        // c = 0.5 for LINEAR magnification with a MIPMAP_NEAREST minification.
        let q = SamplerParams { mag: Filter::Linear, ..p };
        assert_eq!(choose_levels(&q, 0.4), LevelChoice::Magnify);
        assert_eq!(choose_levels(&q, 0.6), LevelChoice::One(1));
        let l = SamplerParams { mip: MipFilter::Linear, mag: Filter::Linear, base_level: 1, max_level: 3, ..p };
        assert_eq!(l.switch_point(), 0.0);
        assert_eq!(choose_levels(&l, 0.25), LevelChoice::Two(1, 2, 0.25));
        assert_eq!(choose_levels(&l, 1.5), LevelChoice::Two(2, 3, 0.5));
        assert_eq!(choose_levels(&l, 2.0), LevelChoice::One(3));
        // Bias and clamps.
        let b = SamplerParams { lod_bias: 1.0, min_lod: 0.5, max_lod: 2.5, ..l };
        assert_eq!(adjust_lod(&b, -4.0), 0.5);
        assert_eq!(adjust_lod(&b, 3.0), 2.5);
        assert!(adjust_lod(&b, f32::NAN).is_nan());
        // The fast log2 is exact at powers of two and linear between.
        assert_eq!(fast_log2(8.0), 3.0);
        assert_eq!(fast_log2(12.0), 3.5);
        assert_eq!(lod_from_rho2(16.0, false), 2.0);
        // ρ² takes the longer of the two derivative vectors, in texels.
        assert_eq!(rho2([0.25, 0.0, 0.0], [0.0, 0.125, 0.0], [16.0, 16.0, 1.0], 2), 16.0);
    }

    #[test]
    fn cube_faces_follow_the_table() {
        assert_eq!(cube_face([1.0, 0.0, 0.0]), (0, [0.5, 0.5]));
        assert_eq!(cube_face([-1.0, 0.5, 0.0]).0, 1);
        assert_eq!(cube_face([0.0, 2.0, 1.0]), (2, [0.5, 0.75]));
        assert_eq!(cube_face([0.0, -2.0, 1.0]), (3, [0.5, 0.25]));
        assert_eq!(cube_face([0.5, 0.0, 1.0]), (4, [0.75, 0.5]));
        assert_eq!(cube_face([0.5, 0.0, -1.0]), (5, [0.25, 0.5]));
        assert_eq!(cube_face([f32::NAN; 3]).1, [0.5, 0.5]);
        assert_eq!(cube_face([0.0; 3]).1, [0.5, 0.5]);
    }

    #[test]
    fn borders_and_the_border_colour() {
        // 2×1 image with a border: stored 4×3, the inner texels are red and green.
        let mut texels = vec![[0, 0, 255, 255]; 12];
        texels[5] = [255, 0, 0, 255];
        texels[6] = [0, 255, 0, 255];
        let img = TexImage::new(4, 3, 1, 1, 0, BaseFormat::Rgba, texels);
        let faces = vec![vec![Some(img)]];
        let params = SamplerParams { min: Filter::Nearest, mag: Filter::Nearest, mip: MipFilter::None, wrap: [Wrap::ClampToBorder; 3], border: [1.0, 1.0, 1.0, 1.0], ..SamplerParams::default() };
        let s = Sampler::new(TextureTarget::Tex2D, params, &faces).unwrap();
        assert_eq!(s.base_size, [2.0, 1.0, 1.0]);
        assert_eq!(s.sample(0, [0.25, 0.5, 0.0], LevelChoice::Magnify), [1.0, 0.0, 0.0, 1.0]);
        // Outside: the border texel (blue), not the border colour.
        assert_eq!(s.sample(0, [1.2, 0.5, 0.0], LevelChoice::Magnify), [0.0, 0.0, 1.0, 1.0]);
        // Without a border the border colour is used.
        let img = image(2, 1, vec![[255, 0, 0, 255], [0, 255, 0, 255]]);
        let faces = vec![vec![Some(img)]];
        let s = Sampler::new(TextureTarget::Tex2D, params, &faces).unwrap();
        assert_eq!(s.sample(0, [-0.2, 0.5, 0.0], LevelChoice::Magnify), [1.0; 4]);
        assert_eq!(s.sample(0, [f32::NAN, f32::INFINITY, 0.0], LevelChoice::Magnify).len(), 4);
    }
}
