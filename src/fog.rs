//! Fog: its state (glFog), the fog factor, and the fog stage of a span.
//!
//! In: per fragment the interpolated fog coordinate `c` at `attr::FOG` (the
//! eye-space |z| of the fragment, or the glFogCoord value when
//! GL_FOG_COORD_SRC is GL_FOG_COORD; chosen per draw in `draw.rs`), and the
//! colour after the colour sum. Out: the colour blended towards the fog
//! colour, `C' = f·C + (1 − f)·C_fog` on R, G, B (alpha untouched), with
//! f clamped to [0, 1]:
//! - GL_LINEAR: f = (end − c) / (end − start). With start = end GL's formula
//!   divides by zero and the spec gives no answer; we do what Mesa's llvmpipe
//!   does there (measured, `scripts/probes/fragops/f03_fog.c`): f = c − end,
//!   clamped, i.e. full fog up to `end`, a one-unit ramp to no fog beyond.
//!   (Odd — the limit of a steepening ramp would be the reverse step — but
//!   any finite answer is allowed, and this one matches the reference.)
//! - GL_EXP: f = e^(−density·c); GL_EXP2: f = e^(−(density·c)²).
//!
//! The factor is evaluated per fragment (as Mesa's llvmpipe does, in f32) for
//! every fog hint, the exponential in f64 by [`exp_nonpositive`] (own series,
//! in vector lanes, rounded once to f32: the float nearest to e^x). (GL_FASTEST
//! is allowed to evaluate it per vertex; not done: see docs/FRAGMENT.md for
//! why it would not pay.)
//!
//! Cost (callgrind, tori_8lights: EXP2 fog on spans of ~2 fragments): the
//! stage went from ~150 instructions a span (glibc `expf` called per
//! fragment, a scalar loop, a function of its own compiled for baseline
//! x86-64 only) to ~128 (a group of 8 lanes inlined into `process_span`;
//! most of it the exponential's two vectors of four f64, so longer spans
//! gain more: 8 fragments cost what 1 does), then to ~80 for spans of at
//! most 4 fragments (nearly all of tori's), which take half a group: one
//! vector of f64 (tori_8lights: 3.3 M instructions a frame less).

use crate::enums::FogMode;
use crate::fragment::{Span, LANES, SPAN_MAX};
use crate::vertex::attr;

/// Half a group of [`LANES`]: four fragments.
const HALF: usize = LANES / 2;

/// Where the fog coordinate comes from (GL_FOG_COORD_SRC).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum FogSource {
    /// The eye-space distance |z_eye| of the fragment.
    FragmentDepth,
    /// The vertices' glFogCoord values, interpolated.
    FogCoord,
}

/// glFog state.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct FogState {
    pub mode: FogMode,
    pub density: f32,
    pub start: f32,
    pub end: f32,
    /// Clamped to [0, 1] when set.
    pub color: [f32; 4],
    /// Colour-index fog (stored only: OSMesa contexts here are RGBA).
    pub index: f32,
    pub source: FogSource,
}

impl Default for FogState {
    fn default() -> Self {
        Self {
            mode: FogMode::Exp,
            density: 1.0,
            start: 0.0,
            end: 1.0,
            color: [0.0; 4],
            index: 0.0,
            source: FogSource::FragmentDepth,
        }
    }
}

/// The fog of one draw: the factor's formula and the fog colour.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Fog {
    pub factor: FogFactor,
    pub color: [f32; 3],
}

/// The fog factor as a function of the fog coordinate, with its constants
/// folded once per draw.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum FogFactor {
    /// f = (end − c) · scale, scale = 1 / (end − start).
    Linear { end: f32, scale: f32 },
    /// start = end: f = c − end (clamped), as Mesa.
    Step { end: f32 },
    /// f = e^(−density·c).
    Exp { density: f32 },
    /// f = e^(−(density·c)²).
    Exp2 { density: f32 },
}

impl FogFactor {
    pub fn new(state: &FogState) -> Self {
        match state.mode {
            FogMode::Linear => {
                let range = state.end - state.start;
                let scale = 1.0 / range;
                if range == 0.0 || !scale.is_finite() {
                    FogFactor::Step { end: state.end }
                } else {
                    FogFactor::Linear { end: state.end, scale }
                }
            }
            FogMode::Exp => FogFactor::Exp { density: state.density },
            FogMode::Exp2 => FogFactor::Exp2 { density: state.density },
        }
    }

    /// The factor at coordinate `c`, clamped to [0, 1] (0 for a NaN coordinate).
    #[inline(always)]
    pub fn at(self, c: f32) -> f32 {
        let f = match self {
            FogFactor::Linear { end, scale } => (end - c) * scale,
            FogFactor::Step { end } => c - end,
            FogFactor::Exp { density } => exp_nonpositive(-(density * c)),
            FogFactor::Exp2 { density } => {
                let t = density * c;
                exp_nonpositive(-(t * t))
            }
        };
        // `max` first: a NaN factor becomes 0 (full fog), never reaching the colour.
        f.max(0.0).min(1.0)
    }
}

impl Fog {
    pub fn new(state: &FogState) -> Self {
        Self { factor: FogFactor::new(state), color: [state.color[0], state.color[1], state.color[2]] }
    }

    /// The fog stage over `span`, a group of [`LANES`] fragments at a time
    /// (the lanes past the span's end compute values nothing reads): the
    /// formula is chosen once per span, and each loop over a group's lanes
    /// is branch-free, so it vectorizes, the exponential included. Inlined
    /// into `process_span`, so it runs eight lanes wide where that does.
    #[inline(always)]
    pub fn apply(&self, span: &mut Span) {
        match self.factor {
            FogFactor::Linear { end, scale } => self.apply_with(span, |c| (end - c) * scale),
            FogFactor::Step { end } => self.apply_with(span, |c| c - end),
            FogFactor::Exp { density } => self.apply_with(span, |c| exp_nonpositive(-(density * c))),
            FogFactor::Exp2 { density } => self.apply_with(span, |c| {
                let t = density * c;
                exp_nonpositive(-(t * t))
            }),
        }
    }

    /// [`Fog::apply`] with the unclamped factor `factor(c)`. A span of one
    /// group (nearly all of them with small triangles) takes it without the
    /// group loop, whose set-up (the fog colour broadcast and kept on the
    /// stack across iterations) cost ~15 instructions a span.
    #[inline(always)]
    fn apply_with(&self, span: &mut Span, factor: impl Fn(f32) -> f32) {
        // Spans of at most four fragments (most of small triangles': one
        // or two) take a half group: the exponential's f64 lanes are then
        // one vector, not two.
        if span.len <= HALF {
            self.apply_group::<HALF>(span, 0, &factor);
            return;
        }
        if span.len <= LANES {
            self.apply_group::<LANES>(span, 0, &factor);
            return;
        }
        for g in 0..span.len.div_ceil(LANES).min(SPAN_MAX / LANES) {
            self.apply_group::<LANES>(span, g, &factor);
        }
    }

    /// The fog stage on the span's group `g` of `W` fragments.
    #[inline(always)]
    fn apply_group<const W: usize>(&self, span: &mut Span, g: usize, factor: &impl Fn(f32) -> f32) {
        let Some(&c) = span.attrs[attr::FOG].as_chunks::<W>().0.get(g) else { return };
        let mut f = [0.0f32; W];
        for (f, &c) in f.iter_mut().zip(&c) {
            // `max` first: a NaN factor becomes 0 (full fog), never reaching the colour.
            *f = factor(c).max(0.0).min(1.0);
        }
        for ch in 0..3 {
            let fog = self.color[ch];
            let Some(out) = span.attrs[attr::COLOR + ch].as_chunks_mut::<W>().0.get_mut(g) else { return };
            for (o, &f) in out.iter_mut().zip(&f) {
                *o = f * *o + (1.0 - f) * fog;
            }
        }
    }
}

/// ln 2 split in two: `LN2_HI` has its low 32 bits zero, so k·LN2_HI is
/// exact for |k| < 2^20; `LN2_LO` is ln 2 − LN2_HI to f64 precision.
const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
const LN2_LO: f64 = 1.908_214_929_270_587_7e-10;
/// 1.5·2^52: y + MAGIC rounds y to an integer held in the low mantissa bits.
const MAGIC: f64 = 6_755_399_441_055_744.0;

/// e^x for the fog factor, x ≤ 0 wanted (a larger x gives 1, which the
/// factor's clamp would make of e^x anyway; NaN gives 0, as NaN clamps):
/// computed in f64 without a call into libm, so that a span's factors
/// vectorize, and rounded to f32 once.
///
/// x = k·ln 2 + r, k = round(x/ln 2), |r| ≤ ln 2 / 2; e^r by its Taylor
/// series to r^11 (truncation < 7e-15 relative; Estrin's scheme), 2^k from bits. Before
/// the rounding to f32 the result is within ~1e-14 relative of e^x, so
/// the f32 it gives is the nearest one to the exact value except when that
/// lies within 1e-14 of a halfway point between two floats. Measured over
/// every float of [−104, 0] (1 120 927 745 values) against f64 `exp`
/// rounded to f32: 1 differs (the unit test below checks every 97th
/// float). glibc's `expf`, used before, allows 0.502 ulp and misses the
/// nearest float for 97 052 of them; where the two differ (by one ulp) a
/// fogged 8-bit channel moves only if it lies within ~1e-5 of a rounding
/// boundary (none does in the c-tests and bench scenes: same bytes).
#[inline(always)]
pub fn exp_nonpositive(x: f32) -> f32 {
    // Written as selects so that they become maxps/minps: NaN fails the
    // first test and becomes −150, whose e^x rounds to 0 in f32.
    let x = if x > -150.0 { x } else { -150.0 };
    let x = if x < 0.0 { x } else { 0.0 };
    let x = x as f64;
    let shifted = x * std::f64::consts::LOG2_E + MAGIC;
    let k = shifted - MAGIC;
    let r = (x - k * LN2_HI) - k * LN2_LO;
    // k in [−217, 0]: the biased exponent k + 1023 is a normal one.
    let k_bits = shifted.to_bits().wrapping_sub(MAGIC.to_bits()) as i64;
    let scale = f64::from_bits(((k_bits + 1023) as u64) << 52);
    // Σ r^j / j! for j ≤ 11 by Estrin's scheme (pairs, then pairs of
    // pairs): a dependency chain of ~8 operations, where Horner's is 22
    // and a span's few fragments would wait on its latency.
    let (r2, r4) = (r * r, (r * r) * (r * r));
    let p01 = 1.0 + r;
    let p23 = 0.5 + r * (1.0 / 6.0);
    let p45 = 1.0 / 24.0 + r * (1.0 / 120.0);
    let p67 = 1.0 / 720.0 + r * (1.0 / 5_040.0);
    let p89 = 1.0 / 40_320.0 + r * (1.0 / 362_880.0);
    let p1011 = 1.0 / 3_628_800.0 + r * (1.0 / 39_916_800.0);
    let q0 = p01 + r2 * p23;
    let q1 = p45 + r2 * p67;
    let q2 = p89 + r2 * p1011;
    let p = q0 + r4 * (q1 + r4 * q2);
    (p * scale) as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state(mode: FogMode, density: f32, start: f32, end: f32) -> FogState {
        FogState { mode, density, start, end, ..FogState::default() }
    }

    fn close(a: f32, b: f64) -> bool {
        (a as f64 - b).abs() < 1e-6
    }

    #[test]
    fn linear_at_start_end_before_and_beyond() {
        let f = FogFactor::new(&state(FogMode::Linear, 1.0, 2.0, 10.0));
        assert!(close(f.at(2.0), 1.0));
        assert!(close(f.at(10.0), 0.0));
        assert!(close(f.at(6.0), 0.5));
        assert!(close(f.at(4.0), 0.75));
        // Before the start and beyond the end the factor is clamped.
        assert_eq!(f.at(0.0), 1.0);
        assert_eq!(f.at(-5.0), 1.0);
        assert_eq!(f.at(11.0), 0.0);
        assert_eq!(f.at(1e30), 0.0);
        // Reversed range (start > end): the formula still holds.
        let r = FogFactor::new(&state(FogMode::Linear, 1.0, 10.0, 2.0));
        assert!(close(r.at(4.0), (2.0 - 4.0) / (2.0 - 10.0)));
    }

    #[test]
    fn linear_with_start_equal_to_end_does_not_divide_by_zero() {
        let f = FogFactor::new(&state(FogMode::Linear, 1.0, 5.0, 5.0));
        assert_eq!(f, FogFactor::Step { end: 5.0 });
        // Mesa's answer (f = c − end): full fog up to `end`, none one unit beyond.
        assert_eq!(f.at(0.0), 0.0);
        assert_eq!(f.at(5.0), 0.0);
        assert_eq!(f.at(5.5), 0.5);
        assert_eq!(f.at(6.0), 1.0);
        assert_eq!(f.at(100.0), 1.0);
        assert!(f.at(f32::NAN).is_finite());
    }

    #[test]
    fn exp_and_exp2_follow_the_formulas() {
        for &d in &[0.0f32, 0.05, 0.5, 2.0] {
            let e = FogFactor::new(&state(FogMode::Exp, d, 0.0, 1.0));
            let e2 = FogFactor::new(&state(FogMode::Exp2, d, 0.0, 1.0));
            for &c in &[0.0f32, 0.5, 1.0, 3.0, 20.0] {
                let (d64, c64) = (d as f64, c as f64);
                assert!(close(e.at(c), (-d64 * c64).exp()), "exp d={d} c={c}");
                assert!(close(e2.at(c), (-(d64 * c64) * (d64 * c64)).exp()), "exp2 d={d} c={c}");
            }
        }
        // Density 0: no fog at any distance.
        let none = FogFactor::new(&state(FogMode::Exp, 0.0, 0.0, 1.0));
        assert_eq!(none.at(1e6), 1.0);
        assert_eq!(FogFactor::new(&state(FogMode::Exp2, 0.0, 0.0, 1.0)).at(1e6), 1.0);
        // A negative coordinate (glFogCoord) gives e^(+x), clamped to 1.
        assert_eq!(FogFactor::new(&state(FogMode::Exp, 1.0, 0.0, 1.0)).at(-3.0), 1.0);
    }

    /// The nearest f32 to e^x, from f64 `exp` (within 1 ulp of f64, so its
    /// rounding to f32 is the nearest float but for ties that close).
    fn nearest_exp(x: f32) -> f32 {
        (x as f64).exp() as f32
    }

    #[test]
    fn exp_is_the_nearest_float_to_the_f64_exponential() {
        // Every 97th float of [−104, 0] (where e^x is a normal or subnormal
        // f32 above 0): the result is e^x rounded to nearest, and within one
        // ulp of glibc's expf, which the fog factor used before.
        let (lo, hi) = ((-104.0f32).to_bits(), (-0.0f32).to_bits());
        let (mut n, mut off_libm) = (0u32, 0u32);
        let mut bits = hi;
        while bits <= lo {
            let x = f32::from_bits(bits);
            let got = exp_nonpositive(x);
            assert_eq!(got, nearest_exp(x), "e^{x}");
            let libm = x.exp();
            off_libm += (got != libm) as u32;
            assert!(got.to_bits().abs_diff(libm.to_bits()) <= 1, "e^{x}: {got} vs expf {libm}");
            n += 1;
            bits += 97;
        }
        assert!(n > 10_000_000 / 1000 && off_libm <= n / 1000, "{off_libm} of {n} differ from expf");
        // Below −104 the f32 result is 0 (e^−104 ≈ 6.8e−46 rounds to 0), as is NaN's.
        assert_eq!(exp_nonpositive(-104.0), nearest_exp(-104.0));
        assert_eq!(exp_nonpositive(-200.0), 0.0);
        assert_eq!(exp_nonpositive(f32::NEG_INFINITY), 0.0);
        assert_eq!(exp_nonpositive(f32::NAN), 0.0);
        // At 0 and above: 1, which the factor's clamp makes of e^x anyway.
        assert_eq!(exp_nonpositive(0.0), 1.0);
        assert_eq!(exp_nonpositive(-0.0), 1.0);
        assert_eq!(exp_nonpositive(3.0), 1.0);
        assert_eq!(exp_nonpositive(f32::INFINITY), 1.0);
    }

    #[test]
    fn nan_and_infinite_coordinates_stay_finite() {
        for mode in [FogMode::Linear, FogMode::Exp, FogMode::Exp2] {
            let f = FogFactor::new(&state(mode, 1.0, 0.0, 1.0));
            for c in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
                let v = f.at(c);
                assert!((0.0..=1.0).contains(&v), "{mode:?} {c}: {v}");
            }
        }
    }

    /// Every span length and mode: the span stage gives, bit for bit, the
    /// colour the factor of each fragment gives (one group or several).
    #[test]
    fn span_stage_matches_the_per_fragment_factor() {
        for mode in [FogMode::Linear, FogMode::Exp, FogMode::Exp2] {
            let mut st = state(mode, 0.37, 1.0, 9.0);
            st.color = [0.2, 0.6, 1.0, 1.0];
            let fog = Fog::new(&st);
            for len in 0..=SPAN_MAX {
                let mut span = Span::new();
                span.reset(0, 0, len);
                for i in 0..SPAN_MAX {
                    span.attrs[attr::FOG][i] = i as f32 * 0.173;
                    span.set_color(i, [i as f32 / 64.0, 1.0 - i as f32 / 64.0, 0.5, 0.75]);
                }
                let before = span.attrs;
                fog.apply(&mut span);
                for i in 0..len {
                    let f = fog.factor.at(before[attr::FOG][i]);
                    for ch in 0..3 {
                        let want = f * before[attr::COLOR + ch][i] + (1.0 - f) * st.color[ch];
                        assert_eq!(span.attrs[attr::COLOR + ch][i].to_bits(), want.to_bits(), "{mode:?} len {len} fragment {i}");
                    }
                    assert_eq!(span.attrs[attr::COLOR + 3][i], 0.75);
                }
            }
        }
    }

    #[test]
    fn fog_blends_rgb_and_keeps_alpha() {
        let mut st = state(FogMode::Linear, 1.0, 0.0, 4.0);
        st.color = [1.0, 0.0, 0.0, 0.25];
        let fog = Fog::new(&st);
        let mut span = Span::new();
        span.reset(0, 0, 2);
        span.set_color(0, [0.0, 1.0, 0.0, 0.5]);
        span.attrs[attr::FOG][0] = 1.0; // f = 0.75
        span.set_color(1, [0.0, 1.0, 0.0, 0.5]);
        span.attrs[attr::FOG][1] = 8.0; // f = 0
        fog.apply(&mut span);
        assert_eq!(span.color(0), [0.25, 0.75, 0.0, 0.5]);
        assert_eq!(span.color(1), [1.0, 0.0, 0.0, 0.5]);
    }
}

mod commands {
    use super::FogSource;
    use crate::consts::*;
    use crate::context::Context;
    use crate::enums::FogMode;
    use crate::error::{GlError, GlResult};

    impl Context {
        /// glFog{f,i}[v]: `values` holds one value, or four for GL_FOG_COLOR
        /// (`vector` tells whether the application used a v form).
        pub fn fog_param(&mut self, pname: u32, values: [f32; 4], vector: bool) -> GlResult {
            self.state_change()?;
            let v = values[0];
            let f = &mut self.fog;
            match pname {
                GL_FOG_MODE => f.mode = FogMode::try_from(enum_value(v)?)?,
                GL_FOG_DENSITY => {
                    if !(v >= 0.0) {
                        return Err(GlError::InvalidValue);
                    }
                    f.density = v;
                }
                GL_FOG_START => f.start = finite(v)?,
                GL_FOG_END => f.end = finite(v)?,
                GL_FOG_INDEX => f.index = finite(v)?,
                GL_FOG_COLOR if vector => {
                    f.color = values.map(|c| if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) });
                }
                GL_FOG_COORD_SRC => {
                    f.source = match enum_value(v)? {
                        GL_FRAGMENT_DEPTH => FogSource::FragmentDepth,
                        GL_FOG_COORD => FogSource::FogCoord,
                        _ => return Err(GlError::InvalidEnum),
                    }
                }
                _ => return Err(GlError::InvalidEnum),
            }
            Ok(())
        }

    }

    /// A GLenum passed as a float parameter.
    fn enum_value(v: f32) -> GlResult<u32> {
        if v.is_finite() && v >= 0.0 && v <= u32::MAX as f32 && v.fract() == 0.0 {
            Ok(v as u32)
        } else {
            Err(GlError::InvalidEnum)
        }
    }

    /// Start, end and index take any value; `FogFactor` keeps a NaN or an
    /// infinity out of the colours.
    fn finite(v: f32) -> GlResult<f32> {
        Ok(v)
    }
}
