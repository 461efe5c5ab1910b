//! x^y for the lighting equation's two powers, (n⊙ĥ)^s_rm and the spot
//! term (−VP·ŝ)^s_rli, written so that a loop over lanes vectorizes: no
//! branches, no calls into libm (glibc's `powf` was 15 % of the tori_8lights
//! frame, one call per light, face and vertex).
//!
//! In: x ≥ 0 (+∞ and subnormals included; the callers clamp n·h and the spot
//! dot with `max(0)`, which also turns NaN into 0) and a finite exponent
//! 0 ≤ y ≤ 128 (glMaterial and glLight refuse others). Out: x^y as
//! exp2(y·log2 x), with 0⁰ = 1, 0^y = 0, ∞^y = ∞ for y > 0, and results
//! below 2^-126 flushed to 0 (a colour term that small is 0 anyway).
//!
//! Accuracy (unit tests below, against f64 `powf`, x in (0, 1], y in
//! [0, 128]): relative error ≤ 2.5e-7·(1 + |y·log2 x|) wherever x^y ≥ 2^-126
//! (measured 1.65e-7), and absolute error ≤ 2e-7 everywhere (measured
//! 9.3e-8) — below 1/20 000 of the 0.5/255 the lighting test allows a
//! colour channel.
//!
//! log2: x = 2^e·m with m in [√½, √2) (bit arithmetic; subnormals scaled by
//! 2^23 first), then log2 m = (2/ln 2)·atanh(s), s = (m − 1)/(m + 1),
//! |s| ≤ 0.172, by its series to s⁹ (truncation < 3e-9 relative); m − 1 is
//! exact, so log2 stays accurate relative to itself near x = 1, where
//! (n⊙ĥ)^128 needs it. exp2: t = k + r with k = round(t) (by the 1.5·2^23
//! trick, whose sum also holds k in its low bits), 2^r by its Taylor
//! series to r⁷ on [−½, ½] (truncation < 6e-9), 2^k built from bits.
//!
//! Two forms: [`pow_by`] for any exponent in [0, 128], and
//! [`pow_at_least_one_by`] for exponents ≥ 1 (the usual shininess and spot
//! exponents), which leaves out what only y = 0, x = 0 and subnormal x need
//! and is otherwise the same operations. Both take their constants through
//! a function (see [`CONSTANTS`]).

/// 1.5·2^23: t + MAGIC rounds t to an integer k held in the low mantissa bits.
const MAGIC: f32 = 12_582_912.0;
/// Bits of √½: subtracting them splits x into exponent and mantissa in [√½, √2).
const SQRT_HALF_BITS: i32 = 0x3f35_04f3;
/// 2^23, which brings a subnormal x into the normal range.
const TWO_POW_23: f32 = 8_388_608.0;

/// (2/ln 2)/(2j + 1): the series log2((1 + s)/(1 − s)) = Σ L_j s^(2j+1).
const L1: f32 = 2.885_39;
const L3: f32 = 0.961_796_7;
const L5: f32 = 0.577_078_04;
const L7: f32 = 0.412_198_6;
const L9: f32 = 0.320_598_9;

/// (ln 2)^j / j!: 2^r = Σ E_j r^j.
#[allow(clippy::approx_constant)] // written like the other coefficients
const E1: f32 = 0.693_147_2;
const E2: f32 = 0.240_226_5;
const E3: f32 = 0.055_504_11;
const E4: f32 = 0.009_618_129;
const E5: f32 = 0.001_333_355_8;
const E6: f32 = 0.000_154_035_3;
const E7: f32 = 0.000_015_252_734;

/// Every constant the functions below use, by index (`K_*`; integers as
/// their bits). They are read through a function `c(index)` so that a lane
/// loop can take them from arrays with one value per lane
/// ([`super::block`]), which LLVM folds into the arithmetic as memory
/// operands: as splat constants, too many to stay in registers next to the
/// rest of a light's loop, each was broadcast again at every use (tori_8lights:
/// 16 of the ~70 instructions of a power).
pub const CONSTANTS: [f32; COUNT] = [
    f32::MIN_POSITIVE,
    TWO_POW_23,
    f32::from_bits(SQRT_HALF_BITS as u32),
    f32::from_bits(0x007f_ffff),
    f32::from_bits(23),
    1.0,
    2.0,
    L1,
    L3,
    L5,
    L7,
    L9,
    f32::INFINITY,
    f32::NEG_INFINITY,
    -127.0,
    128.0,
    MAGIC,
    // (k_bits + 127) << 23 with k_bits = bits(t + MAGIC) − bits(MAGIC), as
    // bits(t + MAGIC) << 23 plus this (wrapping: the same bits).
    f32::from_bits((127i32.wrapping_sub(MAGIC.to_bits() as i32) << 23) as u32),
    E1,
    E2,
    E3,
    E4,
    E5,
    E6,
    E7,
];
pub const COUNT: usize = 25;
pub const K_MIN_POSITIVE: usize = 0;
const K_TWO_POW_23: usize = 1;
const K_SQRT_HALF_BITS: usize = 2;
const K_MANTISSA_MASK: usize = 3;
const K_23: usize = 4;
const K_ONE: usize = 5;
const K_TWO: usize = 6;
const K_L: [usize; 5] = [7, 8, 9, 10, 11];
pub const K_INFINITY: usize = 12;
const K_NEG_INFINITY: usize = 13;
const K_MINUS_127: usize = 14;
const K_128: usize = 15;
const K_MAGIC: usize = 16;
const K_SCALE_BIAS: usize = 17;
const K_E: [usize; 7] = [18, 19, 20, 21, 22, 23, 24];

/// The constant `k` of [`CONSTANTS`].
#[cfg(test)] // (the lanes use the `_by` forms)
#[inline(always)]
fn constant(k: usize) -> f32 {
    CONSTANTS[k]
}

/// log2 of the mantissa m in [√½, √2) of `bits` (bits of x minus those of
/// √½) and the exponent e.
#[inline(always)]
fn split_log2(bits: i32, c: &impl Fn(usize) -> f32) -> (i32, f32) {
    let sqrt_half = c(K_SQRT_HALF_BITS).to_bits() as i32;
    let e = bits >> 23;
    let m = f32::from_bits(((bits & c(K_MANTISSA_MASK).to_bits() as i32) + sqrt_half) as u32);
    let f = m - c(K_ONE);
    let s = f / (c(K_TWO) + f);
    let s2 = s * s;
    let (l1, l3, l5, l7, l9) = (c(K_L[0]), c(K_L[1]), c(K_L[2]), c(K_L[3]), c(K_L[4]));
    (e, s * (l1 + s2 * (l3 + s2 * (l5 + s2 * (l7 + s2 * l9)))))
}

/// log2 x for x ≥ 0: −∞ at 0, +∞ at +∞ (NaN gives an arbitrary finite value).
#[cfg(test)] // (the lanes use the `_by` forms)
#[inline(always)]
pub fn log2(x: f32) -> f32 {
    log2_by(x, &constant)
}

#[inline(always)]
fn log2_by(x: f32, c: &impl Fn(usize) -> f32) -> f32 {
    let tiny = x < c(K_MIN_POSITIVE);
    let scaled = if tiny { x * c(K_TWO_POW_23) } else { x };
    let bits = (scaled.to_bits() as i32).wrapping_sub(c(K_SQRT_HALF_BITS).to_bits() as i32);
    let (e, log2_m) = split_log2(bits, c);
    let e = e - if tiny { c(K_23).to_bits() as i32 } else { 0 };
    let r = e as f32 + log2_m;
    if x == 0.0 {
        c(K_NEG_INFINITY)
    } else if x == c(K_INFINITY) {
        c(K_INFINITY)
    } else {
        r
    }
}

/// 2^t: 0 for t ≤ −127 (and NaN), +∞ from t ≥ 127.5.
#[cfg(test)] // (the lanes use the `_by` forms)
#[inline(always)]
pub fn exp2(t: f32) -> f32 {
    exp2_by(t, &constant)
}

#[inline(always)]
fn exp2_by(t: f32, c: &impl Fn(usize) -> f32) -> f32 {
    // Written as selects so that they become maxps/minps (NaN → −127).
    let (lo, hi) = (c(K_MINUS_127), c(K_128));
    let t = if t > lo { t } else { lo };
    let t = if t < hi { t } else { hi };
    let magic = c(K_MAGIC);
    let shifted = t + magic;
    let k = shifted - magic;
    let r = t - k;
    // k in [−127, 128]: biased exponent 0 gives 0.0, 255 gives +∞.
    let scale = f32::from_bits(((shifted.to_bits() as i32) << 23).wrapping_add(c(K_SCALE_BIAS).to_bits() as i32) as u32);
    // (Not `K_E.map(c)`: that call is not inlined, and the lane loop not vectorized.)
    let (e1, e2, e3, e4, e5, e6, e7) = (c(K_E[0]), c(K_E[1]), c(K_E[2]), c(K_E[3]), c(K_E[4]), c(K_E[5]), c(K_E[6]));
    let p = c(K_ONE) + r * (e1 + r * (e2 + r * (e3 + r * (e4 + r * (e5 + r * (e6 + r * e7))))));
    p * scale
}

/// x^y for x ≥ 0 and finite y ≥ 0 (see the module doc); 0⁰ = 1.
#[cfg(test)] // (the lanes use the `_by` forms)
#[inline(always)]
pub fn pow(x: f32, y: f32) -> f32 {
    pow_by(x, y, &constant)
}

/// [`pow`] with its constants from `c` (see [`CONSTANTS`]).
#[inline(always)]
pub fn pow_by(x: f32, y: f32, c: &impl Fn(usize) -> f32) -> f32 {
    // y = 0 with log2 x = ±∞ gives NaN here, replaced by 1.
    let r = exp2_by(y * log2_by(x, c), c);
    if y == 0.0 {
        c(K_ONE)
    } else {
        r
    }
}

/// x^y for x ≥ 0 and 1 ≤ y ≤ 128, constants from `c`: [`pow`] wherever x
/// is a normal f32 or +∞ (the same operations), and 0 for x below 2^-126,
/// where x^y < 2^-126 too (pow gives 0 or a subnormal there). Without the
/// cases y = 0, x = 0 and subnormal x it needs ~10 instructions fewer
/// (a select on x instead of four).
#[inline(always)]
pub fn pow_at_least_one_by(x: f32, y: f32, c: &impl Fn(usize) -> f32) -> f32 {
    // +∞ splits into e = 128, m = 1: y·128 ≥ 128, and exp2 gives +∞.
    let bits = (x.to_bits() as i32).wrapping_sub(c(K_SQRT_HALF_BITS).to_bits() as i32);
    let (e, log2_m) = split_log2(bits, c);
    let r = exp2_by(y * (e as f32 + log2_m), c);
    if x < c(K_MIN_POSITIVE) {
        0.0
    } else {
        r
    }
}

/// [`pow_at_least_one_by`] with the constants themselves.
#[cfg(test)] // (the lanes use the `_by` forms)
#[inline(always)]
pub fn pow_at_least_one(x: f32, y: f32) -> f32 {
    pow_at_least_one_by(x, y, &constant)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn magic_is_one_and_a_half_times_two_to_the_23() {
        assert_eq!(MAGIC, 1.5 * TWO_POW_23);
    }

    /// Samples of (0, 1]: a uniform grid, the neighbourhood of 1 (where
    /// high exponents live), and a log-uniform sweep down to subnormals.
    fn xs() -> Vec<f32> {
        let mut v: Vec<f32> = (1..=20_000).map(|i| i as f32 / 20_000.0).collect();
        v.extend((0..4_000).map(|i| 1.0 - i as f32 * 2f32.powi(-24)));
        v.extend((0..4_000).map(|i| 1.0 - (i as f32 * 1e-3).exp2() * 1e-7));
        v.extend((0..3_000).map(|i| (-(i as f32) * 0.05).exp2()));
        v.extend([f32::MIN_POSITIVE, f32::MIN_POSITIVE / 3.0, 1e-45, f32::from_bits(1), 1.0]);
        v
    }

    fn ys() -> Vec<f32> {
        let mut v: Vec<f32> = (0..=512).map(|i| i as f32 * 0.25).collect();
        v.extend([1e-3, 0.01, 0.3, 0.5, 1.0 / 3.0, 1.5, 39.999, 40.0, 127.99, 128.0]);
        v.extend((0..64).map(|i| 128.0 * ((i as f32 + 0.37) / 64.0)));
        v
    }

    #[test]
    fn pow_matches_f64_over_the_unit_interval_and_exponents_to_128() {
        let (mut worst_abs, mut worst_rel) = ((0.0f64, 0.0, 0.0), (0.0f64, 0.0, 0.0));
        let ys = ys();
        for x in xs() {
            for &y in &ys {
                let want = (x as f64).powf(y as f64);
                let got = pow(x, y) as f64;
                let abs = (got - want).abs();
                if abs > worst_abs.0 {
                    worst_abs = (abs, x as f64, y as f64);
                }
                assert!(abs <= 2e-7, "pow({x:e}, {y}) = {got:e}, want {want:e}");
                if want >= 2f64.powi(-126) {
                    let t = (y as f64 * (x as f64).log2()).abs();
                    let rel = abs / want / (1.0 + t);
                    if rel > worst_rel.0 {
                        worst_rel = (rel, x as f64, y as f64);
                    }
                    assert!(rel <= 2.5e-7, "pow({x:e}, {y}) = {got:e}, want {want:e}: relative {:.3e}", abs / want);
                }
            }
        }
        println!("pow: worst absolute {worst_abs:?}, worst relative/(1+|t|) {worst_rel:?}");
    }

    /// `pow_at_least_one` is `pow`, bit for bit, for normal x and +∞, and
    /// 0 below 2^-126, where `pow` is below 2^-126 too; the lanes' form
    /// (constants by index) is the same function.
    #[test]
    fn pow_at_least_one_is_pow_above_the_subnormals() {
        let ys: Vec<f32> = ys().into_iter().filter(|&y| y >= 1.0).collect();
        let mut xs = xs();
        xs.extend([1.5, 3.0, 1e30, f32::MAX, f32::INFINITY, 0.0]);
        for x in xs {
            for &y in &ys {
                let (want, got) = (pow(x, y), pow_at_least_one(x, y));
                if x >= f32::MIN_POSITIVE {
                    assert_eq!(got.to_bits(), want.to_bits(), "{x:e}^{y}");
                } else {
                    assert_eq!(got, 0.0);
                    assert!(want < f32::MIN_POSITIVE, "{x:e}^{y}");
                }
                let lanes = [CONSTANTS; 3];
                assert_eq!(pow_by(x, y, &|k| lanes[1][k]).to_bits(), want.to_bits());
            }
        }
    }

    #[test]
    fn special_values() {
        assert_eq!(pow(0.0, 0.0), 1.0);
        assert_eq!(pow(0.0, 1e-3), 0.0);
        assert_eq!(pow(0.0, 128.0), 0.0);
        assert_eq!(pow(1.0, 128.0), 1.0);
        assert_eq!(pow(1.0, 0.0), 1.0);
        assert_eq!(pow(0.5, 1.0), 0.5);
        assert_eq!(pow(f32::INFINITY, 0.0), 1.0);
        assert_eq!(pow(f32::INFINITY, 1e-3), f32::INFINITY);
        assert_eq!(pow(1e30, 40.0), f32::INFINITY);
        assert_eq!(pow(1e-30, 40.0), 0.0);
        assert_eq!(log2(1.0), 0.0);
        assert_eq!(log2(0.0), f32::NEG_INFINITY);
        assert_eq!(exp2(f32::NEG_INFINITY), 0.0);
        assert_eq!(exp2(f32::NAN), 0.0);
        assert_eq!(exp2(f32::INFINITY), f32::INFINITY);
        assert_eq!(exp2(0.0), 1.0);
        // Above 1 (n·h of a normal longer than 1 without GL_NORMALIZE).
        for (x, y) in [(1.5f32, 40.0f32), (3.0, 8.0), (1.0001, 128.0), (7.0, 0.5)] {
            let want = (x as f64).powf(y as f64);
            assert!(((pow(x, y) as f64) - want).abs() <= want * 1e-5, "{x}^{y}");
        }
    }

    #[test]
    fn log2_and_exp2_on_their_own() {
        for i in 0..12_000 {
            // 2^-149 (the least subnormal) to 2^127.
            let x = (-149.0 + i as f64 * (276.0 / 12_000.0)).exp2() as f32;
            let want = (x as f64).log2();
            assert!((log2(x) as f64 - want).abs() <= 2e-7 * want.abs().max(1.0), "log2({x:e})");
        }
        let mut t = -126.0f32;
        while t < 127.0 {
            let want = (t as f64).exp2();
            assert!(((exp2(t) as f64) - want).abs() <= 3e-7 * want, "exp2({t})");
            t += 0.0173;
        }
    }
}
