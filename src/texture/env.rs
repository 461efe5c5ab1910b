//! The texture environment: how a unit's filtered texel colour combines with
//! the incoming fragment colour (glTexEnv, GL 1.4 §3.8.13).
//!
//! In: per fragment the previous colour Cf (the primary colour for unit 0,
//! the previous unit's result after it), the texel Ct of this unit (and, for
//! GL_COMBINE, of any unit: GL 1.4's crossbar), the unit's environment colour.
//! Out: the unit's result colour, clamped to [0, 1].
//!
//! The fixed modes (MODULATE, DECAL, BLEND, REPLACE, ADD) depend on the base
//! format of the texture (tables 3.22/3.23): a format without colour
//! components (ALPHA) leaves RGB alone, one without alpha (LUMINANCE, RGB)
//! leaves alpha alone, and INTENSITY adds or blends its alpha too. So per draw
//! each unit's mode and format are resolved once into an [`EnvOp`] (one
//! operation for RGB, one for alpha) and the span loop matches on it once per
//! span. Arithmetic is f32, as llvmpipe's generated fragment shader does it;
//! the result is rounded to 8 bits once, at the end of the fragment stages.

use crate::consts::*;
use crate::error::{GlError, GlResult};
use crate::fragment::{LANES, SPAN_MAX};
use crate::texture::bilinear::SpanTexels;
use crate::texture::BaseFormat;

/// GL_TEXTURE_ENV_MODE.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum EnvMode {
    Modulate,
    Decal,
    Blend,
    Replace,
    Add,
    Combine,
}

/// GL_COMBINE_RGB and GL_COMBINE_ALPHA functions (DOT3 only for RGB).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum CombineFunc {
    Replace,
    Modulate,
    Add,
    AddSigned,
    Interpolate,
    Subtract,
    Dot3Rgb,
    Dot3Rgba,
}

/// GL_SOURCEn_RGB / GL_SOURCEn_ALPHA.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Source {
    /// This unit's texel.
    Texture,
    /// The texel of unit n (GL 1.4, ARB_texture_env_crossbar).
    TextureUnit(u8),
    Constant,
    PrimaryColor,
    Previous,
}

/// GL_OPERANDn_RGB / GL_OPERANDn_ALPHA.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Operand {
    SrcColor,
    OneMinusSrcColor,
    SrcAlpha,
    OneMinusSrcAlpha,
}

/// The environment state of one texture unit.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct TexEnv {
    pub mode: EnvMode,
    /// GL_TEXTURE_ENV_COLOR, clamped to [0, 1].
    pub color: [f32; 4],
    pub combine_rgb: CombineFunc,
    pub combine_alpha: CombineFunc,
    pub source_rgb: [Source; 3],
    pub source_alpha: [Source; 3],
    pub operand_rgb: [Operand; 3],
    pub operand_alpha: [Operand; 3],
    /// GL_RGB_SCALE and GL_ALPHA_SCALE: 1, 2 or 4.
    pub rgb_scale: f32,
    pub alpha_scale: f32,
    /// GL_TEXTURE_FILTER_CONTROL / GL_TEXTURE_LOD_BIAS of the unit (GL 1.4).
    pub lod_bias: f32,
}

impl Default for TexEnv {
    fn default() -> Self {
        Self {
            mode: EnvMode::Modulate,
            color: [0.0; 4],
            combine_rgb: CombineFunc::Modulate,
            combine_alpha: CombineFunc::Modulate,
            source_rgb: [Source::Texture, Source::Previous, Source::Constant],
            source_alpha: [Source::Texture, Source::Previous, Source::Constant],
            operand_rgb: [Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha],
            operand_alpha: [Operand::SrcAlpha, Operand::SrcAlpha, Operand::SrcAlpha],
            rgb_scale: 1.0,
            alpha_scale: 1.0,
            lod_bias: 0.0,
        }
    }
}

/// The glTexEnv targets.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum EnvTarget {
    Env,
    FilterControl,
}

impl EnvTarget {
    pub fn from_gl(target: u32) -> GlResult<Self> {
        match target {
            GL_TEXTURE_ENV => Ok(Self::Env),
            GL_TEXTURE_FILTER_CONTROL => Ok(Self::FilterControl),
            _ => Err(GlError::InvalidEnum),
        }
    }
}

fn source_from_gl(v: u32) -> GlResult<Source> {
    Ok(match v {
        GL_TEXTURE => Source::Texture,
        GL_CONSTANT => Source::Constant,
        GL_PRIMARY_COLOR => Source::PrimaryColor,
        GL_PREVIOUS => Source::Previous,
        v if (GL_TEXTURE0..GL_TEXTURE0 + crate::state::texture::MAX_TEXTURE_UNITS as u32).contains(&v) => {
            Source::TextureUnit((v - GL_TEXTURE0) as u8)
        }
        _ => return Err(GlError::InvalidEnum),
    })
}

fn source_to_gl(s: Source) -> u32 {
    match s {
        Source::Texture => GL_TEXTURE,
        Source::TextureUnit(n) => GL_TEXTURE0 + n as u32,
        Source::Constant => GL_CONSTANT,
        Source::PrimaryColor => GL_PRIMARY_COLOR,
        Source::Previous => GL_PREVIOUS,
    }
}

fn operand_from_gl(v: u32, alpha: bool) -> GlResult<Operand> {
    Ok(match v {
        GL_SRC_COLOR if !alpha => Operand::SrcColor,
        GL_ONE_MINUS_SRC_COLOR if !alpha => Operand::OneMinusSrcColor,
        GL_SRC_ALPHA => Operand::SrcAlpha,
        GL_ONE_MINUS_SRC_ALPHA => Operand::OneMinusSrcAlpha,
        _ => return Err(GlError::InvalidEnum),
    })
}

fn operand_to_gl(o: Operand) -> u32 {
    match o {
        Operand::SrcColor => GL_SRC_COLOR,
        Operand::OneMinusSrcColor => GL_ONE_MINUS_SRC_COLOR,
        Operand::SrcAlpha => GL_SRC_ALPHA,
        Operand::OneMinusSrcAlpha => GL_ONE_MINUS_SRC_ALPHA,
    }
}

fn combine_from_gl(v: u32, alpha: bool) -> GlResult<CombineFunc> {
    Ok(match v {
        GL_REPLACE => CombineFunc::Replace,
        GL_MODULATE => CombineFunc::Modulate,
        GL_ADD => CombineFunc::Add,
        GL_ADD_SIGNED => CombineFunc::AddSigned,
        GL_INTERPOLATE => CombineFunc::Interpolate,
        GL_SUBTRACT => CombineFunc::Subtract,
        GL_DOT3_RGB if !alpha => CombineFunc::Dot3Rgb,
        GL_DOT3_RGBA if !alpha => CombineFunc::Dot3Rgba,
        _ => return Err(GlError::InvalidEnum),
    })
}

fn combine_to_gl(c: CombineFunc) -> u32 {
    match c {
        CombineFunc::Replace => GL_REPLACE,
        CombineFunc::Modulate => GL_MODULATE,
        CombineFunc::Add => GL_ADD,
        CombineFunc::AddSigned => GL_ADD_SIGNED,
        CombineFunc::Interpolate => GL_INTERPOLATE,
        CombineFunc::Subtract => GL_SUBTRACT,
        CombineFunc::Dot3Rgb => GL_DOT3_RGB,
        CombineFunc::Dot3Rgba => GL_DOT3_RGBA,
    }
}

fn mode_to_gl(m: EnvMode) -> u32 {
    match m {
        EnvMode::Modulate => GL_MODULATE,
        EnvMode::Decal => GL_DECAL,
        EnvMode::Blend => GL_BLEND,
        EnvMode::Replace => GL_REPLACE,
        EnvMode::Add => GL_ADD,
        EnvMode::Combine => GL_COMBINE,
    }
}

/// An enum-valued parameter given as a float or integer: exact integers only.
fn as_enum(v: f64) -> GlResult<u32> {
    if v.is_finite() && v >= 0.0 && v.fract() == 0.0 && v <= u32::MAX as f64 {
        Ok(v as u32)
    } else {
        Err(GlError::InvalidEnum)
    }
}

fn scale_from(v: f64) -> GlResult<f32> {
    if v == 1.0 || v == 2.0 || v == 4.0 {
        Ok(v as f32)
    } else {
        Err(GlError::InvalidValue)
    }
}

impl TexEnv {
    /// glTexEnv{if}[v] on GL_TEXTURE_ENV / GL_TEXTURE_FILTER_CONTROL: `values`
    /// holds one value (four for GL_TEXTURE_ENV_COLOR). Nothing changes on error.
    pub fn set(&mut self, target: EnvTarget, pname: u32, values: &[f64]) -> GlResult {
        let first = *values.first().ok_or(GlError::InvalidValue)?;
        if target == EnvTarget::FilterControl {
            return match pname {
                GL_TEXTURE_LOD_BIAS => {
                    self.lod_bias = if first.is_nan() { 0.0 } else { first as f32 };
                    Ok(())
                }
                _ => Err(GlError::InvalidEnum),
            };
        }
        match pname {
            GL_TEXTURE_ENV_MODE => {
                self.mode = match as_enum(first)? {
                    GL_MODULATE => EnvMode::Modulate,
                    GL_DECAL => EnvMode::Decal,
                    GL_BLEND => EnvMode::Blend,
                    GL_REPLACE => EnvMode::Replace,
                    GL_ADD => EnvMode::Add,
                    GL_COMBINE => EnvMode::Combine,
                    _ => return Err(GlError::InvalidEnum),
                }
            }
            GL_TEXTURE_ENV_COLOR => {
                if values.len() < 4 {
                    return Err(GlError::InvalidEnum);
                }
                self.color = std::array::from_fn(|i| {
                    let v = values[i] as f32;
                    if v.is_nan() {
                        0.0
                    } else {
                        v.clamp(0.0, 1.0)
                    }
                });
            }
            GL_COMBINE_RGB => self.combine_rgb = combine_from_gl(as_enum(first)?, false)?,
            GL_COMBINE_ALPHA => self.combine_alpha = combine_from_gl(as_enum(first)?, true)?,
            GL_SOURCE0_RGB | GL_SOURCE1_RGB | GL_SOURCE2_RGB => {
                self.source_rgb[(pname - GL_SOURCE0_RGB) as usize] = source_from_gl(as_enum(first)?)?
            }
            GL_SOURCE0_ALPHA | GL_SOURCE1_ALPHA | GL_SOURCE2_ALPHA => {
                self.source_alpha[(pname - GL_SOURCE0_ALPHA) as usize] = source_from_gl(as_enum(first)?)?
            }
            GL_OPERAND0_RGB | GL_OPERAND1_RGB | GL_OPERAND2_RGB => {
                self.operand_rgb[(pname - GL_OPERAND0_RGB) as usize] = operand_from_gl(as_enum(first)?, false)?
            }
            GL_OPERAND0_ALPHA | GL_OPERAND1_ALPHA | GL_OPERAND2_ALPHA => {
                self.operand_alpha[(pname - GL_OPERAND0_ALPHA) as usize] = operand_from_gl(as_enum(first)?, true)?
            }
            GL_RGB_SCALE => self.rgb_scale = scale_from(first)?,
            GL_ALPHA_SCALE => self.alpha_scale = scale_from(first)?,
            _ => return Err(GlError::InvalidEnum),
        }
        Ok(())
    }

    /// glGetTexEnv: the values of `pname` (enums as their GL values).
    pub fn get(&self, target: EnvTarget, pname: u32) -> GlResult<Vec<f64>> {
        if target == EnvTarget::FilterControl {
            return match pname {
                GL_TEXTURE_LOD_BIAS => Ok(vec![self.lod_bias as f64]),
                _ => Err(GlError::InvalidEnum),
            };
        }
        let e = |v: u32| Ok(vec![v as f64]);
        match pname {
            GL_TEXTURE_ENV_MODE => e(mode_to_gl(self.mode)),
            GL_TEXTURE_ENV_COLOR => Ok(self.color.iter().map(|&c| c as f64).collect()),
            GL_COMBINE_RGB => e(combine_to_gl(self.combine_rgb)),
            GL_COMBINE_ALPHA => e(combine_to_gl(self.combine_alpha)),
            GL_SOURCE0_RGB | GL_SOURCE1_RGB | GL_SOURCE2_RGB => e(source_to_gl(self.source_rgb[(pname - GL_SOURCE0_RGB) as usize])),
            GL_SOURCE0_ALPHA | GL_SOURCE1_ALPHA | GL_SOURCE2_ALPHA => {
                e(source_to_gl(self.source_alpha[(pname - GL_SOURCE0_ALPHA) as usize]))
            }
            GL_OPERAND0_RGB | GL_OPERAND1_RGB | GL_OPERAND2_RGB => {
                e(operand_to_gl(self.operand_rgb[(pname - GL_OPERAND0_RGB) as usize]))
            }
            GL_OPERAND0_ALPHA | GL_OPERAND1_ALPHA | GL_OPERAND2_ALPHA => {
                e(operand_to_gl(self.operand_alpha[(pname - GL_OPERAND0_ALPHA) as usize]))
            }
            GL_RGB_SCALE => Ok(vec![self.rgb_scale as f64]),
            GL_ALPHA_SCALE => Ok(vec![self.alpha_scale as f64]),
            _ => Err(GlError::InvalidEnum),
        }
    }
}

/// What a fixed mode does to RGB for one base format.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum RgbOp {
    /// Cv = Cf.
    Keep,
    /// Cv = Cf·Ct.
    Modulate,
    /// Cv = Ct.
    Replace,
    /// Cv = Cf + Ct.
    Add,
    /// Cv = Cf·(1 − Ct) + Cc·Ct.
    Blend,
    /// Cv = Cf·(1 − At) + Ct·At.
    Decal,
}

/// What a fixed mode does to alpha for one base format.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum AlphaOp {
    Keep,
    Modulate,
    Replace,
    Add,
    /// Av = Af·(1 − At) + Ac·At (INTENSITY under BLEND).
    Blend,
}

/// A unit's environment resolved for one draw.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum EnvOp {
    Fixed { rgb: RgbOp, alpha: AlphaOp, color: [f32; 4] },
    Combine(TexEnv),
}

impl EnvOp {
    /// Tables 3.22 and 3.23 of GL 1.4 for `env.mode` and the texture's base
    /// format. DECAL is undefined for formats other than RGB and RGBA; like
    /// Mesa (measured: c-test texture-sampling/env_modes) it leaves the
    /// fragment colour unchanged for them.
    pub fn resolve(env: &TexEnv, base: BaseFormat) -> EnvOp {
        use BaseFormat as F;
        let has_rgb = base != F::Alpha;
        let has_alpha = matches!(base, F::Alpha | F::LuminanceAlpha | F::Intensity | F::Rgba);
        let rgb_or_keep = |op| if has_rgb { op } else { RgbOp::Keep };
        let alpha_or_keep = |op| if has_alpha { op } else { AlphaOp::Keep };
        let (rgb, alpha) = match env.mode {
            EnvMode::Combine => return EnvOp::Combine(*env),
            EnvMode::Modulate => (rgb_or_keep(RgbOp::Modulate), alpha_or_keep(AlphaOp::Modulate)),
            EnvMode::Replace => (rgb_or_keep(RgbOp::Replace), alpha_or_keep(AlphaOp::Replace)),
            EnvMode::Decal => (if matches!(base, F::Rgb | F::Rgba) { RgbOp::Decal } else { RgbOp::Keep }, AlphaOp::Keep),
            EnvMode::Add => (
                rgb_or_keep(RgbOp::Add),
                if base == F::Intensity { AlphaOp::Add } else { alpha_or_keep(AlphaOp::Modulate) },
            ),
            EnvMode::Blend => (
                rgb_or_keep(RgbOp::Blend),
                if base == F::Intensity { AlphaOp::Blend } else { alpha_or_keep(AlphaOp::Modulate) },
            ),
        };
        EnvOp::Fixed { rgb, alpha, color: env.color }
    }
}

/// The colours a combiner can read for one fragment.
pub struct CombineInputs<'a> {
    pub previous: [f32; 4],
    pub primary: [f32; 4],
    /// Texels of every unit (index = unit); `this` is the unit's own.
    pub texels: &'a [[f32; 4]],
    pub this: usize,
}

impl CombineInputs<'_> {
    #[inline]
    fn source(&self, s: Source, constant: &[f32; 4]) -> [f32; 4] {
        match s {
            Source::Texture => self.texels[self.this],
            Source::TextureUnit(n) => self.texels.get(n as usize).copied().unwrap_or([0.0; 4]),
            Source::Constant => *constant,
            Source::PrimaryColor => self.primary,
            Source::Previous => self.previous,
        }
    }
}

#[inline]
fn operand_rgb(c: [f32; 4], op: Operand) -> [f32; 3] {
    match op {
        Operand::SrcColor => [c[0], c[1], c[2]],
        Operand::OneMinusSrcColor => [1.0 - c[0], 1.0 - c[1], 1.0 - c[2]],
        Operand::SrcAlpha => [c[3]; 3],
        Operand::OneMinusSrcAlpha => [1.0 - c[3]; 3],
    }
}

#[inline]
fn operand_alpha(c: [f32; 4], op: Operand) -> f32 {
    match op {
        Operand::SrcAlpha | Operand::SrcColor => c[3],
        Operand::OneMinusSrcAlpha | Operand::OneMinusSrcColor => 1.0 - c[3],
    }
}

#[inline]
fn combine(f: CombineFunc, a0: f32, a1: f32, a2: f32) -> f32 {
    match f {
        CombineFunc::Replace => a0,
        CombineFunc::Modulate => a0 * a1,
        CombineFunc::Add => a0 + a1,
        CombineFunc::AddSigned => a0 + a1 - 0.5,
        CombineFunc::Interpolate => a0 * a2 + a1 * (1.0 - a2),
        CombineFunc::Subtract => a0 - a1,
        // DOT3 is handled on the whole vector.
        CombineFunc::Dot3Rgb | CombineFunc::Dot3Rgba => a0,
    }
}

/// GL_COMBINE for one fragment (GL 1.4 tables 3.24–3.26), clamped to [0, 1].
pub fn combine_fragment(env: &TexEnv, inputs: &CombineInputs) -> [f32; 4] {
    let src = |i: usize| inputs.source(env.source_rgb[i], &env.color);
    let srca = |i: usize| inputs.source(env.source_alpha[i], &env.color);
    let uses = |f: CombineFunc| match f {
        CombineFunc::Replace => 1,
        CombineFunc::Interpolate => 3,
        _ => 2,
    };
    let n_rgb = uses(env.combine_rgb);
    let mut a = [[0.0f32; 3]; 3];
    for (i, slot) in a.iter_mut().enumerate().take(n_rgb) {
        *slot = operand_rgb(src(i), env.operand_rgb[i]);
    }
    let clamp = |v: f32| v.clamp(0.0, 1.0);
    let mut out = [0.0f32; 4];
    match env.combine_rgb {
        CombineFunc::Dot3Rgb | CombineFunc::Dot3Rgba => {
            let d = 4.0 * ((a[0][0] - 0.5) * (a[1][0] - 0.5) + (a[0][1] - 0.5) * (a[1][1] - 0.5) + (a[0][2] - 0.5) * (a[1][2] - 0.5));
            let v = clamp(d * env.rgb_scale);
            out[..3].fill(v);
            if env.combine_rgb == CombineFunc::Dot3Rgba {
                out[3] = v;
                return out;
            }
        }
        f => {
            for ch in 0..3 {
                out[ch] = clamp(combine(f, a[0][ch], a[1][ch], a[2][ch]) * env.rgb_scale);
            }
        }
    }
    let n_alpha = uses(env.combine_alpha);
    let mut b = [0.0f32; 3];
    for (i, slot) in b.iter_mut().enumerate().take(n_alpha) {
        *slot = operand_alpha(srca(i), env.operand_alpha[i]);
    }
    out[3] = clamp(combine(env.combine_alpha, b[0], b[1], b[2]) * env.alpha_scale);
    out
}

/// A fixed-mode environment on one fragment: `cf` previous colour, `ct` texel.
#[inline(always)]
pub fn fixed_fragment(rgb: RgbOp, alpha: AlphaOp, cc: &[f32; 4], cf: [f32; 4], ct: [f32; 4]) -> [f32; 4] {
    let mut out = cf;
    for ch in 0..3 {
        out[ch] = match rgb {
            RgbOp::Keep => cf[ch],
            RgbOp::Modulate => cf[ch] * ct[ch],
            RgbOp::Replace => ct[ch],
            RgbOp::Add => (cf[ch] + ct[ch]).min(1.0),
            RgbOp::Blend => cf[ch] * (1.0 - ct[ch]) + cc[ch] * ct[ch],
            RgbOp::Decal => cf[ch] * (1.0 - ct[3]) + ct[ch] * ct[3],
        };
    }
    out[3] = match alpha {
        AlphaOp::Keep => cf[3],
        AlphaOp::Modulate => cf[3] * ct[3],
        AlphaOp::Replace => ct[3],
        AlphaOp::Add => (cf[3] + ct[3]).min(1.0),
        AlphaOp::Blend => cf[3] * (1.0 - ct[3]) + cc[3] * ct[3],
    };
    out
}

/// [`fixed_fragment`] over the first `lanes` fragments of a span (a
/// multiple of [`LANES`]), group by group ([`fixed_group`]): `color` is the
/// span's colour (R, G, B, A arrays), `tex` the unit's texels.
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
pub fn fixed_span(rgb: RgbOp, alpha: AlphaOp, cc: &[f32; 4], color: &mut [[f32; SPAN_MAX]; 4], tex: &SpanTexels, lanes: usize) {
    for k in 0..lanes.min(SPAN_MAX) / LANES {
        let group: [[f32; LANES]; 4] = std::array::from_fn(|ch| *tex[ch][k * LANES..].first_chunk().expect("a group"));
        fixed_group(rgb, alpha, cc, color, k, &group);
    }
}

/// [`fixed_fragment`] on group `k` of a span's [`LANES`]-fragment groups
/// (`color` the span's colour, `tex` the group's texels), channel by
/// channel so each loop vectorizes: the same operations, so the same
/// numbers. The sampler's span path calls it with the texels still in
/// registers.
#[inline(always)]
pub fn fixed_group(rgb: RgbOp, alpha: AlphaOp, cc: &[f32; 4], color: &mut [[f32; SPAN_MAX]; 4], k: usize, tex: &[[f32; LANES]; 4]) {
    let ta = &tex[3];
    let k = k.min(SPAN_MAX / LANES - 1);
    for ch in 0..3 {
        let (c, t, kc) = (&mut color[ch].as_chunks_mut::<LANES>().0[k], &tex[ch], cc[ch]);
        match rgb {
            RgbOp::Keep => {}
            RgbOp::Modulate => (0..LANES).for_each(|i| c[i] *= t[i]),
            RgbOp::Replace => *c = *t,
            RgbOp::Add => (0..LANES).for_each(|i| c[i] = (c[i] + t[i]).min(1.0)),
            RgbOp::Blend => (0..LANES).for_each(|i| c[i] = c[i] * (1.0 - t[i]) + kc * t[i]),
            RgbOp::Decal => (0..LANES).for_each(|i| c[i] = c[i] * (1.0 - ta[i]) + t[i] * ta[i]),
        }
    }
    let (c, kc) = (&mut color[3].as_chunks_mut::<LANES>().0[k], cc[3]);
    match alpha {
        AlphaOp::Keep => {}
        AlphaOp::Modulate => (0..LANES).for_each(|i| c[i] *= ta[i]),
        AlphaOp::Replace => *c = *ta,
        AlphaOp::Add => (0..LANES).for_each(|i| c[i] = (c[i] + ta[i]).min(1.0)),
        AlphaOp::Blend => (0..LANES).for_each(|i| c[i] = c[i] * (1.0 - ta[i]) + kc * ta[i]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_modes_follow_the_base_format_tables() {
        let env = TexEnv { mode: EnvMode::Modulate, ..TexEnv::default() };
        assert_eq!(
            EnvOp::resolve(&env, BaseFormat::Alpha),
            EnvOp::Fixed { rgb: RgbOp::Keep, alpha: AlphaOp::Modulate, color: [0.0; 4] }
        );
        assert_eq!(
            EnvOp::resolve(&env, BaseFormat::Rgb),
            EnvOp::Fixed { rgb: RgbOp::Modulate, alpha: AlphaOp::Keep, color: [0.0; 4] }
        );
        let add = TexEnv { mode: EnvMode::Add, ..TexEnv::default() };
        assert!(matches!(EnvOp::resolve(&add, BaseFormat::Intensity), EnvOp::Fixed { alpha: AlphaOp::Add, .. }));
        assert!(matches!(EnvOp::resolve(&add, BaseFormat::Rgba), EnvOp::Fixed { alpha: AlphaOp::Modulate, .. }));
        let decal = TexEnv { mode: EnvMode::Decal, ..TexEnv::default() };
        let cf = [0.2, 0.4, 0.6, 0.8];
        let ct = [1.0, 0.0, 0.5, 0.25];
        let EnvOp::Fixed { rgb, alpha, color } = EnvOp::resolve(&decal, BaseFormat::Rgba) else { panic!() };
        let v = fixed_fragment(rgb, alpha, &color, cf, ct);
        assert!((v[0] - (0.2 * 0.75 + 0.25)).abs() < 1e-6 && v[3] == 0.8);
    }

    #[test]
    fn combine_dot3_and_interpolate() {
        let mut env = TexEnv { mode: EnvMode::Combine, combine_rgb: CombineFunc::Dot3Rgba, ..TexEnv::default() };
        let texels = [[1.0, 0.5, 0.5, 1.0]];
        let inputs = CombineInputs { previous: [1.0, 0.5, 0.5, 0.0], primary: [0.0; 4], texels: &texels, this: 0 };
        // 4·(0.5·0.5) = 1 in every channel, alpha too.
        assert_eq!(combine_fragment(&env, &inputs), [1.0; 4]);
        env.combine_rgb = CombineFunc::Interpolate;
        env.combine_alpha = CombineFunc::Subtract;
        env.color = [0.0, 0.0, 0.0, 0.25];
        // a0·a2 + a1·(1 − a2), a2 = constant alpha 0.25.
        let out = combine_fragment(&env, &inputs);
        assert!((out[1] - (0.5 * 0.25 + 0.5 * 0.75)).abs() < 1e-6);
        assert!((out[0] - (0.25 + 0.75)).abs() < 1e-6);
        assert_eq!(out[3], 1.0);
        env.rgb_scale = 4.0;
        env.combine_rgb = CombineFunc::AddSigned;
        assert_eq!(combine_fragment(&env, &inputs)[1], 1.0);
    }

    #[test]
    fn bad_values_change_nothing() {
        let mut env = TexEnv::default();
        assert_eq!(env.set(EnvTarget::Env, GL_RGB_SCALE, &[3.0]), Err(GlError::InvalidValue));
        assert_eq!(env.set(EnvTarget::Env, GL_TEXTURE_ENV_MODE, &[f64::NAN]), Err(GlError::InvalidEnum));
        assert_eq!(env.set(EnvTarget::Env, GL_OPERAND0_ALPHA, &[GL_SRC_COLOR as f64]), Err(GlError::InvalidEnum));
        assert_eq!(env.set(EnvTarget::Env, GL_COMBINE_ALPHA, &[GL_DOT3_RGB as f64]), Err(GlError::InvalidEnum));
        assert_eq!(env, TexEnv::default());
        env.set(EnvTarget::Env, GL_SOURCE1_RGB, &[(GL_TEXTURE0 + 2) as f64]).unwrap();
        assert_eq!(env.source_rgb[1], Source::TextureUnit(2));
        assert_eq!(env.get(EnvTarget::Env, GL_SOURCE1_RGB).unwrap(), vec![(GL_TEXTURE0 + 2) as f64]);
    }
}
