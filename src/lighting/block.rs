//! Per-vertex lighting of a batch, up to 64 vertices at a time.
//!
//! In: a batch of submitted vertices (object normal, colour, material
//! snapshot index) with their eye positions in the `ClipVertex`es, the draw's
//! [`LightingSetup`], normal matrix and normal mode. Out: `attr::COLOR`,
//! `BACK_COLOR`, `SPECULAR`, `BACK_SPECULAR` of each `ClipVertex`.
//!
//! Vertices are taken in blocks of up to [`BLOCK`] as structure of arrays
//! (one `[f32; 64]` per component, the count rounded up to a multiple of 8
//! by repeating the last vertex). Each light is one loop over the lanes
//! ([`light_lanes`]: VP, attenuation, spot, h, both faces' terms) with
//! selects instead of branches and no calls, which LLVM's loop vectorizer
//! turns into SSE (4 wide) or, in the AVX2+FMA build `multiversion` makes,
//! 8-wide code; the powers use [`super::pow`] instead of libm's `powf`,
//! with its constants read from lanes ([`PowConstants`]). A light's ambient
//! term is a loop of its own ([`ambient_lanes`]), run only for lights
//! with an ambient colour (GL's default is black).
//! Measured on the way (callgrind, tori_8lights): blocks of exactly 8 lanes
//! were vectorized only in part (LLVM unrolls such loops completely first,
//! and the SLP vectorizer matched few of the unrolled bodies); with the
//! per-light loops inlined into the batch loop no loop of theirs was
//! vectorized at all, so [`light_lanes`] and [`combine`] are multiversioned
//! functions of their own (one dispatch per light and block); and a light
//! done in several passes through temporary arrays, whose last loop chose
//! between the faces' shininess arrays per lane (LLVM made that a gather
//! and the loop 4 wide), cost ~64 instructions per light and vertex where
//! the one 8-wide loop costs ~30. Later (session 6, per light and 8 lanes,
//! tori_8lights' directional / positional attenuated / spot loops: 212 /
//! 250 / 339 → 150 / 190 / 272 instructions): pow's ~25 splat constants,
//! too many for the registers beside a light's loop, were broadcast again
//! at each use (16 instructions a power; read as lanes they fold into the
//! arithmetic as memory operands); the checks for odd vectors were two
//! bool reductions, which made LLVM interleave one loop four times and
//! spill (now or-ed into [`Sums`]`::odd`, their bounds read as lanes so
//! that LLVM does not fuse the compares into a ten-instruction integer
//! class test); unlit faces selected their sums (masked loads and stores)
//! where adding 0·colour gives the same values; the ambient terms of black
//! light ambients were added. Tried and dropped: two lights of a kind per
//! loop (sums loaded once for both): more spills, tori_8lights +2.6 M.
//!
//! Everything per draw stays decided once per batch, as in the scalar
//! equation: the light kinds (no attenuation for directional lights, no spot
//! term at cutoff 180), the viewer model, whether any specular term exists
//! (no power at all without it), two-sidedness and colour material are
//! const parameters; the infinite-viewer half vector of a directional light
//! is the setup's. The operations and their order are those of the scalar
//! equation in `lighting/mod.rs` (which Phong shading still uses), so
//! results differ from it only by the powers (exponents ≥ 1 of a block
//! with one shininess, and spot exponents ≥ 1, take [`pow_at_least_one_by`],
//! which is [`pow_by`] except for x below 2^-126). Three rare cases leave
//! the lanes' fast form: vectors whose |v|² under- or overflows f32 (then
//! the block's lights are done again with every vector through
//! [`unit_and_length`]), light colours that are not finite (the same pass,
//! whose sums take selects: 0·∞ would be NaN),
//! and blocks whose vertices have different material snapshots (glMaterial
//! inside glBegin/glEnd: then the materials are gathered lane by lane and
//! the specular powers take [`pow_by`] with each lane's shininess; a block
//! of one snapshot is a broadcast). Colour material reads the
//! current colours' lanes in place of the tracked properties.
//!
//! tori_8lights (62 400 vertices a frame, 8 lights, two-sided, local
//! viewer, colour material; callgrind, 1 thread, `HARNESS_BENCH_FRAMES=1`,
//! which runs 2 frames): `shade_vertices` took 256.5 M instructions vertex
//! by vertex with libm's powf, 97.4 M in blocks of separate passes
//! (program 555.7 M), and takes 50.8 M with one loop per light, the setup
//! kept between draws, gathers without bounds checks and four-float
//! stores of the results (program 508.8 M), and 43.3 M after the session-6
//! changes above (program 397.1 → 389.6 M); sphere_1light 3.6 → 1.9 →
//! 1.45 → 1.37 M (program 101.96 → 101.87 M).

use glam::{Mat3, Vec3, Vec4};

use super::pow::{self, pow_at_least_one_by, pow_by};
use super::{unit_and_length, LightingSetup, NormalMode, PreparedLight, MAX_WEIGHT, MIN_ATTENUATION_DENOMINATOR};
use super::{DIRECTIONAL, DIRECTIONAL_SPOT, POSITIONAL, POSITIONAL_ATT, POSITIONAL_ATT_SPOT, POSITIONAL_SPOT};
use crate::state::lighting::{ColorMaterialMode, LightingState, Material};
use crate::vertex::{attr, ClipVertex, SubmittedVertex};

/// Most vertices in one block.
pub const BLOCK: usize = 64;

/// Lane counts are rounded up to a multiple of this (the widest vector).
const WIDTH: usize = 8;

/// One value per lane.
pub type Lanes = [f32; BLOCK];

const ZERO: Lanes = [0.0; BLOCK];

/// Eye positions and eye normals of a block.
#[derive(Copy, Clone, Debug)]
pub struct Geometry {
    pub eye: [Lanes; 3],
    pub normal: [Lanes; 3],
}

/// The material of one face for each lane.
#[derive(Copy, Clone, Debug)]
pub struct MaterialLanes {
    pub emission: [Lanes; 3],
    pub ambient: [Lanes; 3],
    pub diffuse: [Lanes; 4],
    pub specular: [Lanes; 3],
    pub shininess: Lanes,
}

impl MaterialLanes {
    pub fn splat(m: &Material) -> Self {
        let s3 = |v: Vec4| [[v.x; BLOCK], [v.y; BLOCK], [v.z; BLOCK]];
        Self {
            emission: s3(m.emission),
            ambient: s3(m.ambient),
            diffuse: [[m.diffuse.x; BLOCK], [m.diffuse.y; BLOCK], [m.diffuse.z; BLOCK], [m.diffuse.w; BLOCK]],
            specular: s3(m.specular),
            shininess: [m.shininess; BLOCK],
        }
    }

    fn set_lane(&mut self, i: usize, m: &Material) {
        for c in 0..3 {
            self.emission[c][i] = m.emission[c];
            self.ambient[c][i] = m.ambient[c];
            self.specular[c][i] = m.specular[c];
        }
        for c in 0..4 {
            self.diffuse[c][i] = m.diffuse[c];
        }
        self.shininess[i] = m.shininess;
    }

    /// These lanes, but `color` for the property colour material tracks
    /// (`mode`, if any): read in place, not copied into the broadcast (two
    /// memcpy calls of up to 1 KiB per face and block).
    fn tracking<'a>(&'a self, mode: Option<ColorMaterialMode>, color: &'a [Lanes; 4]) -> FaceMaterial<'a> {
        let rgb = color.first_chunk::<3>().expect("four channels");
        let mut m = FaceMaterial { emission: &self.emission, ambient: &self.ambient, diffuse: &self.diffuse, specular: &self.specular };
        match mode {
            None => {}
            Some(ColorMaterialMode::Emission) => m.emission = rgb,
            Some(ColorMaterialMode::Ambient) => m.ambient = rgb,
            Some(ColorMaterialMode::Diffuse) => m.diffuse = color,
            Some(ColorMaterialMode::Specular) => m.specular = rgb,
            Some(ColorMaterialMode::AmbientAndDiffuse) => {
                m.ambient = rgb;
                m.diffuse = color;
            }
        }
        m
    }
}

/// The colours of one face's material for each lane as [`combine`] reads
/// them (see [`MaterialLanes::tracking`]).
#[derive(Copy, Clone)]
pub struct FaceMaterial<'a> {
    emission: &'a [Lanes; 3],
    ambient: &'a [Lanes; 3],
    diffuse: &'a [Lanes; 4],
    specular: &'a [Lanes; 3],
}

/// The lit colours of a block, clamped: primary RGBA and secondary RGB
/// (its alpha is 0) of the front (0) and back (1) face.
#[derive(Copy, Clone, Debug)]
pub struct ShadedLanes {
    pub color: [[Lanes; 4]; 2],
    pub specular: [[Lanes; 3]; 2],
}

/// Per-light sums Σ A_i (the same for both faces), Σ D_i and Σ S_i per face.
pub struct Sums {
    ambient: [Lanes; 3],
    diffuse: [[Lanes; 3]; 2],
    specular: [[Lanes; 3]; 2],
    /// Lanes where some vector's |v|² was not a normal finite f32 (all ones).
    odd: [u32; BLOCK],
    /// The last light's attenuation × spot factor.
    factor: Lanes,
}

/// Arrays the normals and the view vectors of a block are made in.
pub struct Temps {
    d: [Lanes; 3],
    distance: Lanes,
}

/// Every array of a block, made once per thread and kept between batches
/// (with the material broadcast, remade only when the materials change): zeroing and filling the 64-lane arrays for each batch
/// made sphere_1light's lighting (short strips, one light) cost 4.0 M
/// instructions instead of 3.6 M vertex by vertex; kept, it costs 1.9 M.
/// Each lane a block uses is written before it is read.
pub struct Scratch {
    g: Geometry,
    raw: [Lanes; 3],
    /// Eye w.
    w: Lanes,
    /// The current colours (colour material).
    color: [Lanes; 4],
    /// What colour material makes each face's material track, if anything.
    tracks: [Option<ColorMaterialMode>; 2],
    shaded: ShadedLanes,
    sums: Sums,
    temps: Temps,
    view: [Lanes; 3],
    m: [MaterialLanes; 2],
    /// What `m` is a broadcast of, if anything.
    m_of: Option<[Material; 2]>,
    /// The shininess of every lane of each face, if one.
    shininess_of: Option<[f32; 2]>,
    /// [`pow::CONSTANTS`], each as lanes.
    pow_constants: PowConstants,
}

/// [`pow::CONSTANTS`], each as lanes: constants LLVM cannot keep in
/// registers it then reads as memory operands of the arithmetic instead of
/// broadcasting them again at each use (see the module doc).
pub type PowConstants = [Lanes; pow::COUNT];

/// [`pow::CONSTANTS`] as lanes (a loop: `map` with a closure was a call per
/// constant, ~34 000 instructions for each `Scratch`).
fn pow_constants() -> PowConstants {
    let mut lanes = [ZERO; pow::COUNT];
    for (l, c) in lanes.iter_mut().zip(pow::CONSTANTS) {
        *l = [c; BLOCK];
    }
    lanes
}

impl Scratch {
    pub fn new() -> Box<Self> {
        let m = MaterialLanes::splat(&Material::default());
        Box::new(Self {
            g: Geometry { eye: [ZERO; 3], normal: [ZERO; 3] },
            raw: [ZERO; 3],
            w: ZERO,
            color: [ZERO; 4],
            tracks: [None; 2],
            shaded: ShadedLanes { color: [[ZERO; 4]; 2], specular: [[ZERO; 3]; 2] },
            sums: Sums { ambient: [ZERO; 3], diffuse: [[ZERO; 3]; 2], specular: [[ZERO; 3]; 2], odd: [0; BLOCK], factor: ZERO },
            temps: Temps { d: [ZERO; 3], distance: ZERO },
            view: [ZERO; 3],
            m: [m, m],
            m_of: None,
            shininess_of: None,
            pow_constants: pow_constants(),
        })
    }
}

impl Scratch {
    /// A block whose lanes are all one vertex (`LightingSetup::shade`).
    pub fn set_single(&mut self, eye: Vec3, normal: Vec3, m: &[Material; 2]) {
        self.g = Geometry { eye: eye.to_array().map(|x| [x; BLOCK]), normal: normal.to_array().map(|x| [x; BLOCK]) };
        self.m = [MaterialLanes::splat(&m[0]), MaterialLanes::splat(&m[1])];
        self.m_of = None;
        self.shininess_of = Some([m[0].shininess, m[1].shininess]);
        self.tracks = [None; 2];
    }

    /// Lane 0 of `shaded`: primary and secondary colour of front and back.
    pub fn shaded_lane0(&self, two_side: bool) -> ([Vec4; 2], [Vec4; 2]) {
        let s = &self.shaded;
        let f = |f: usize| {
            let (c, sp) = (&s.color[f], &s.specular[f]);
            (Vec4::new(c[0][0], c[1][0], c[2][0], c[3][0]), Vec4::new(sp[0][0], sp[1][0], sp[2][0], 0.0))
        };
        let (front, back) = (f(0), f(if two_side { 1 } else { 0 }));
        ([front.0, back.0], [front.1, back.1])
    }
}

thread_local! {
    static SCRATCH: std::cell::RefCell<Box<Scratch>> = std::cell::RefCell::new(Scratch::new());
}

/// Lane-wise [`unit_and_length`] of the first `len` lanes of `v`: the same
/// operations where |v|² is a normal finite f32, the scalar function for
/// the lanes where it is not.
#[inline(always)]
fn unit_lanes(v: &[Lanes; 3], len: usize, unit: &mut [Lanes; 3], length: &mut Lanes) {
    let len = len.min(BLOCK); // (no bounds checks in the loops)
    let mut odd = false;
    for i in 0..len {
        let len2 = v[0][i] * v[0][i] + v[1][i] * v[1][i] + v[2][i] * v[2][i];
        let l = len2.sqrt();
        let r = 1.0 / l;
        for c in 0..3 {
            unit[c][i] = v[c][i] * r;
        }
        length[i] = l;
        odd |= !(f32::MIN_POSITIVE..f32::INFINITY).contains(&len2);
    }
    if odd {
        unit_lanes_cold(v, len, unit, length);
    }
}

#[cold]
#[inline(never)]
fn unit_lanes_cold(v: &[Lanes; 3], len: usize, unit: &mut [Lanes; 3], length: &mut Lanes) {
    let len = len.min(BLOCK); // (no bounds checks in the loops)
    for i in 0..len {
        let (u, l) = unit_and_length(Vec3::new(v[0][i], v[1][i], v[2][i]));
        for c in 0..3 {
            unit[c][i] = u[c];
        }
        length[i] = l;
    }
}

/// What the powers of a block read.
#[derive(Copy, Clone)]
struct Powers<'a> {
    /// The shininess of each face per lane.
    shininess: [&'a Lanes; 2],
    /// The shininess of every lane and face where that is one value ≥ 1
    /// (else 0): then the specular powers are [`pow_at_least_one_by`]s.
    uniform: f32,
    constants: &'a PowConstants,
}

/// The sums of the first `len` lanes into `sums` (the back face's only
/// when `TWO`).
#[inline(always)]
fn light_sums<const LOCAL: bool, const SPEC: bool, const TWO: bool>(
    setup: &LightingSetup,
    g: &Geometry,
    powers: &Powers,
    len: usize,
    sums: &mut Sums,
    view: &mut [Lanes; 3],
    temps: &mut Temps,
) {
    if LOCAL {
        unit_lanes(&g.eye, len, view, &mut temps.distance);
        let len = len.min(BLOCK); // (no bounds checks in the loops)
        for c in 0..3 {
            for i in 0..len {
                view[c][i] = -view[c][i];
            }
        }
    }
    if !setup.finite_colours || !all_lights::<LOCAL, SPEC, TWO, false>(setup, g, view, powers, len, sums) {
        // Some vector's |v|² under- or overflowed f32: the block again, every
        // vector through `unit_and_length` (the same values where it did
        // not). Light colours that are not finite go this way at once.
        all_lights::<LOCAL, SPEC, TWO, true>(setup, g, view, powers, len, sums);
    }
}

/// Zeroes `sums` and adds every light's terms; false if some lane met a
/// vector whose |v|² is not a normal finite f32 (only without `EXACT`:
/// then the sums are not to be used).
#[inline(always)]
fn all_lights<const LOCAL: bool, const SPEC: bool, const TWO: bool, const EXACT: bool>(
    setup: &LightingSetup,
    g: &Geometry,
    view: &[Lanes; 3],
    powers: &Powers,
    len: usize,
    sums: &mut Sums,
) -> bool {
    let len = len.min(BLOCK); // (no bounds checks in the loops)
    for i in 0..len {
        for c in 0..3 {
            sums.ambient[c][i] = 0.0;
            for f in 0..2 {
                sums.diffuse[f][c][i] = 0.0;
                sums.specular[f][c][i] = 0.0;
            }
        }
    }
    let k = &setup.kinds;
    let l = &setup.lights;
    // Only VP of positional lights and a local viewer's h can be odd.
    let checked = !EXACT && ((LOCAL && SPEC) || k[POSITIONAL].0 < k[POSITIONAL_ATT_SPOT].1);
    if checked {
        sums.odd[..len].fill(0);
    }
    macro_rules! kind {
        ($kind:expr, $pos:literal, $att:literal, $spot:literal) => {
            for light in &l[k[$kind].0 as usize..k[$kind].1 as usize] {
                // Both powers (where the light has them) with exponents ≥ 1.
                let fast = (SPEC || $spot) && (!SPEC || powers.uniform >= 1.0) && (!$spot || light.spot_exponent >= 1.0);
                match (EXACT, fast) {
                    (true, true) => light_lanes_exact::<$pos, $att, $spot, LOCAL, SPEC, TWO, true>(light, g, view, powers, len, sums),
                    (true, false) => light_lanes_exact::<$pos, $att, $spot, LOCAL, SPEC, TWO, false>(light, g, view, powers, len, sums),
                    (false, true) => light_lanes::<$pos, $att, $spot, LOCAL, SPEC, TWO, true>(light, g, view, powers, len, sums),
                    (false, false) => light_lanes::<$pos, $att, $spot, LOCAL, SPEC, TWO, false>(light, g, view, powers, len, sums),
                }
                if light.ambient != Vec3::ZERO {
                    ambient_lanes::<{ $att || $spot }>(light, len, sums);
                }
            }
        };
    }
    for_each_light_kind!(kind);
    !checked || sums.odd[..len].iter().fold(0, |a, &o| a | o) == 0
}

/// `(v / |v|, |v|)` of one lane as [`unit_and_length`] computes it where
/// |v|² is a normal finite f32, and |v|² (for the caller's check); with
/// `EXACT`, [`unit_and_length`] itself.
#[inline(always)]
fn unit_lane<const EXACT: bool>(v: [f32; 3]) -> ([f32; 3], f32, f32) {
    if EXACT {
        let (u, l) = unit_and_length(Vec3::from_array(v));
        return (u.to_array(), l, 1.0);
    }
    let len2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    let l = len2.sqrt();
    let r = 1.0 / l;
    ([v[0] * r, v[1] * r, v[2] * r], l, len2)
}

/// Adds light `l`'s terms at each lane to `sums` (front, and back with −n
/// when `TWO`): the scalar `accumulate`, with selects for its branches, in
/// one loop over the lanes, which LLVM vectorizes (eight lanes wide in the
/// AVX2 build). A function of its own: inlined into the whole batch loop,
/// LLVM vectorized none of its loops. False if some lane's |v|² under- or
/// overflowed (see [`all_lights`]).
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
fn light_lanes<const POS: bool, const ATT: bool, const SPOT: bool, const LOCAL: bool, const SPEC: bool, const TWO: bool, const FAST: bool>(
    l: &PreparedLight,
    g: &Geometry,
    view: &[Lanes; 3],
    powers: &Powers,
    len: usize,
    sums: &mut Sums,
) {
    light_lanes_impl::<POS, ATT, SPOT, LOCAL, SPEC, TWO, FAST, false>(l, g, view, powers, len, sums)
}

/// [`light_lanes`] with every vector through [`unit_and_length`] (not
/// vectorized; blocks with an odd vector only).
#[cold]
#[inline(never)]
fn light_lanes_exact<const POS: bool, const ATT: bool, const SPOT: bool, const LOCAL: bool, const SPEC: bool, const TWO: bool, const FAST: bool>(
    l: &PreparedLight,
    g: &Geometry,
    view: &[Lanes; 3],
    powers: &Powers,
    len: usize,
    sums: &mut Sums,
) {
    light_lanes_impl::<POS, ATT, SPOT, LOCAL, SPEC, TWO, FAST, true>(l, g, view, powers, len, sums)
}

#[inline(always)]
fn light_lanes_impl<const POS: bool, const ATT: bool, const SPOT: bool, const LOCAL: bool, const SPEC: bool, const TWO: bool, const FAST: bool, const EXACT: bool>(
    l: &PreparedLight,
    g: &Geometry,
    view: &[Lanes; 3],
    powers: &Powers,
    len: usize,
    sums: &mut Sums,
) {
    let len = len.min(BLOCK); // (no bounds checks in the loops)
    let Powers { shininess, uniform, constants } = *powers;
    let p = l.position.to_array();
    let [k0, k1, k2] = l.attenuation;
    let s = l.spot_direction.to_array();
    let (diffuse, specular) = (l.diffuse.to_array(), l.specular.to_array());
    let n = &g.normal;
    for i in 0..len {
        let c = |k: usize| constants[k][i];
        // All ones where some |v|² is below the least normal f32, NaN or ∞;
        // or-ed into `sums.odd`, not reduced to one flag here: LLVM
        // interleaves loops with reductions four times, and then spills
        // (tori_8lights: 268 instructions per light and 8 lanes, not 200).
        let mut odd = 0u32;
        let (vp, distance) = if POS {
            let (vp, distance, len2) = unit_lane::<EXACT>([p[0] - g.eye[0][i], p[1] - g.eye[1][i], p[2] - g.eye[2][i]]);
            // (The bounds read as lanes: as constants, LLVM makes the two
            // compares an integer class test of ten instructions.)
            odd |= mask(!(len2 >= c(pow::K_MIN_POSITIVE)) | !(len2 < c(pow::K_INFINITY)));
            (vp, distance)
        } else {
            (p, 0.0)
        };
        let mut f = 1.0;
        if ATT {
            let denominator = k0 + k1 * distance + k2 * distance * distance;
            f = 1.0 / denominator.max(MIN_ATTENUATION_DENOMINATOR);
        }
        if SPOT {
            let cos = ((-vp[0]) * s[0] + (-vp[1]) * s[1] + (-vp[2]) * s[2]).max(0.0);
            let p = if FAST { pow_at_least_one_by(cos, l.spot_exponent, &c) } else { pow_by(cos, l.spot_exponent, &c) };
            f *= if cos >= l.spot_cos_cutoff { p } else { 0.0 };
        }
        if ATT || SPOT {
            // (The ambient terms, where the light has them: `ambient_lanes`.)
            sums.factor[i] = f;
        }
        let n_dot_l = n[0][i] * vp[0] + n[1][i] * vp[1] + n[2][i] * vp[2];
        let front = n_dot_l > 0.0;
        let back = TWO && n_dot_l < 0.0;
        add_if::<EXACT>(&mut sums.diffuse[0], i, front, (f * n_dot_l).min(MAX_WEIGHT), diffuse);
        if TWO {
            add_if::<EXACT>(&mut sums.diffuse[1], i, back, (f * -n_dot_l).min(MAX_WEIGHT), diffuse);
        }
        if SPEC {
            let half = if POS || LOCAL {
                let v = if LOCAL { [view[0][i], view[1][i], view[2][i]] } else { [0.0, 0.0, 1.0] };
                let (half, _, len2) = unit_lane::<EXACT>([vp[0] + v[0], vp[1] + v[1], vp[2] + v[2]]);
                // VP and the view vector are unit or caught above: |h|² ≤ 4.
                odd |= mask(!(len2 >= c(pow::K_MIN_POSITIVE)));
                half
            } else {
                l.half.to_array()
            };
            // The faces are lit by turns (n·VP > 0 or < 0): one power a lane.
            let n_dot_h = n[0][i] * half[0] + n[1][i] * half[1] + n[2][i] * half[2];
            let x = if TWO && back { (-n_dot_h).max(0.0) } else { n_dot_h.max(0.0) };
            let p = if FAST {
                pow_at_least_one_by(x, uniform, &c)
            } else {
                let y = if TWO {
                    // The exponent by products, exact for finite shininess: a
                    // select of the two loads would become a gather.
                    let b = if back { 1.0 } else { 0.0 };
                    shininess[0][i] * (1.0 - b) + shininess[1][i] * b
                } else {
                    shininess[0][i]
                };
                pow_by(x, y, &c)
            };
            let w = (f * p).min(MAX_WEIGHT);
            add_if::<EXACT>(&mut sums.specular[0], i, front, w, specular);
            if TWO {
                add_if::<EXACT>(&mut sums.specular[1], i, back, w, specular);
            }
        }
        if !EXACT && (POS || (SPEC && LOCAL)) {
            sums.odd[i] |= odd;
        }
    }
}

/// `sum + w·colour` in lane `i` where `lit`, else `sum` as it was. With
/// `SELECT` by a select of the sums (two masked loads and a masked store
/// per channel, as LLVM makes it); without, by adding 0·colour where not
/// lit, the same values for a finite colour (s + ±0 = s, and sums are never
/// −0) and a load, a product, a sum and a store per channel. Light colours
/// that are not finite (0·∞ = NaN) take the `SELECT` form
/// ([`LightingSetup::finite_colours`]).
#[inline(always)]
fn add_if<const SELECT: bool>(sum: &mut [Lanes; 3], i: usize, lit: bool, w: f32, colour: [f32; 3]) {
    if SELECT {
        for c in 0..3 {
            let s = sum[c][i];
            sum[c][i] = if lit { s + w * colour[c] } else { s };
        }
    } else {
        let w = if lit { w } else { 0.0 };
        for c in 0..3 {
            sum[c][i] += w * colour[c];
        }
    }
}

/// Adds light `l`'s ambient terms to the first `len` lanes of
/// `sums.ambient`, its factor (attenuation × spot) from `sums.factor` when
/// `VARYING` (else 1). A loop of its own, after the light's: most lights
/// have no ambient colour (GL's default), and then none runs (adding f·0
/// would change nothing: f is finite and ≥ 0). Not inlined: the bounds of
/// its loops, computed ahead of the light loop, cost ~80 instructions a
/// kind and block even where no light has an ambient colour.
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
fn ambient_lanes<const VARYING: bool>(l: &PreparedLight, len: usize, sums: &mut Sums) {
    let len = len.min(BLOCK); // (no bounds checks in the loops)
    let a = l.ambient.to_array();
    for c in 0..3 {
        for i in 0..len {
            let f = if VARYING { sums.factor[i] } else { 1.0 };
            sums.ambient[c][i] += f * a[c];
        }
    }
}

/// All ones for true, 0 for false (a vector compare's own result).
#[inline(always)]
fn mask(b: bool) -> u32 {
    0u32.wrapping_sub(b as u32)
}

/// Clamps to [0, 1]; NaN becomes 0 (as the scalar `clamp01`).
#[inline(always)]
fn clamp01(x: f32) -> f32 {
    x.max(0.0).min(1.0)
}

/// Keeps a sum within ±MAX_WEIGHT as glam's `Vec3::clamp` does (NaN → −MAX).
#[inline(always)]
fn cap(x: f32) -> f32 {
    let x = if x > -MAX_WEIGHT { x } else { -MAX_WEIGHT };
    if x < MAX_WEIGHT {
        x
    } else {
        MAX_WEIGHT
    }
}

/// Material × sums of face `f`, clamped (the scalar `combine`).
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
fn combine(setup: &LightingSetup, m: &FaceMaterial, s: &Sums, f: usize, len: usize, out: &mut ShadedLanes) {
    let len = len.min(BLOCK); // (no bounds checks in the loops)
    let model = setup.model_ambient;
    for c in 0..3 {
        for i in 0..len {
            let base = m.emission[c][i] + m.ambient[c][i] * cap(model[c] + s.ambient[c][i]) + m.diffuse[c][i] * cap(s.diffuse[f][c][i]);
            let spec = m.specular[c][i] * cap(s.specular[f][c][i]);
            if setup.separate_specular {
                out.color[f][c][i] = clamp01(base);
                out.specular[f][c][i] = clamp01(spec);
            } else {
                out.color[f][c][i] = clamp01(base + spec);
                out.specular[f][c][i] = 0.0;
            }
        }
    }
    for i in 0..len {
        out.color[f][3][i] = clamp01(m.diffuse[3][i]);
    }
}

/// Lights the first `len` lanes of the block in `scratch` (geometry `g`,
/// materials `m` with colour material applied) into `scratch.shaded`.
/// Without `TWO` only the front colours are made (the back ones are them).
#[inline(always)]
pub fn shade_block<const LOCAL: bool, const SPEC: bool, const TWO: bool>(setup: &LightingSetup, scratch: &mut Scratch, len: usize) {
    let Scratch { g, m, sums, temps, view, shaded, color, tracks, shininess_of, pow_constants, .. } = scratch;
    let uniform = match *shininess_of {
        Some([front, back]) if (!TWO || front == back) && front >= 1.0 => front,
        _ => 0.0,
    };
    let powers = Powers { shininess: [&m[0].shininess, &m[1].shininess], uniform, constants: pow_constants };
    light_sums::<LOCAL, SPEC, TWO>(setup, g, &powers, len, sums, view, temps);
    combine(setup, &m[0].tracking(tracks[0], color), sums, 0, len, shaded);
    if TWO {
        combine(setup, &m[1].tracking(tracks[1], color), sums, 1, len, shaded);
    }
}

/// Lights the vertices of a batch (see the module doc). `state` holds the
/// materials and the material snapshots the vertices refer to.
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
pub fn shade_batch<const LOCAL: bool, const SPEC: bool, const TWO: bool, const CM: bool>(
    setup: &LightingSetup,
    state: &LightingState,
    normal_matrix: &Mat3,
    mode: NormalMode,
    vertices: &[SubmittedVertex],
    out: &mut [ClipVertex],
) {
    let n = vertices.len().min(out.len());
    if n == 0 {
        return;
    }
    SCRATCH.with(|scratch| shade_batch_in::<LOCAL, SPEC, TWO, CM>(setup, state, normal_matrix, mode, &vertices[..n], &mut out[..n], &mut scratch.borrow_mut()));
}

#[inline(always)]
fn shade_batch_in<const LOCAL: bool, const SPEC: bool, const TWO: bool, const CM: bool>(
    setup: &LightingSetup,
    state: &LightingState,
    normal_matrix: &Mat3,
    mode: NormalMode,
    vertices: &[SubmittedVertex],
    out: &mut [ClipVertex],
    scratch: &mut Scratch,
) {
    let n = vertices.len().min(out.len());
    let cm = if CM { setup.color_material } else { None };
    for start in (0..n).step_by(BLOCK) {
        let vs = &vertices[start..n.min(start + BLOCK)];
        let os = &mut out[start..n.min(start + BLOCK)];
        let live = vs.len();
        let len = (live.div_ceil(WIDTH) * WIDTH).min(BLOCK);
        let Scratch { g, raw, w, color, tracks, temps, m, m_of, shininess_of, .. } = &mut *scratch;
        // (Zipped with 0..BLOCK: no bounds checks.)
        for ((v, o), i) in vs.iter().zip(os.iter()).zip(0..BLOCK) {
            let (e, normal) = (o.eye, v.attribs.normal);
            for c in 0..3 {
                g.eye[c][i] = e[c];
                raw[c][i] = normal[c];
            }
            w[i] = e.w;
            if CM {
                let c = v.attribs.color;
                for ch in 0..4 {
                    color[ch][i] = c[ch];
                }
            }
        }
        // Short blocks repeat their last vertex up to a multiple of WIDTH,
        // so no lane meets an odd case.
        for i in live..len {
            for c in 0..3 {
                g.eye[c][i] = g.eye[c][live - 1];
                raw[c][i] = raw[c][live - 1];
            }
            w[i] = w[live - 1];
            if CM {
                for ch in 0..4 {
                    color[ch][i] = color[ch][live - 1];
                }
            }
        }
        // w divided out as `eye_point` does it (w = 0 or 1 by dividing by 1, which is exact).
        for i in 0..len {
            let d = if w[i] != 0.0 && w[i] != 1.0 { w[i] } else { 1.0 };
            for c in 0..3 {
                g.eye[c][i] /= d;
            }
        }
        // The normal matrix as glam's Mat3 * Vec3 computes it.
        let (x, y, z) = (normal_matrix.x_axis, normal_matrix.y_axis, normal_matrix.z_axis);
        let target = if mode == NormalMode::Normalize { &mut temps.d } else { &mut g.normal };
        for c in 0..3 {
            for i in 0..len {
                target[c][i] = x[c] * raw[0][i] + y[c] * raw[1][i] + z[c] * raw[2][i];
            }
        }
        match mode {
            NormalMode::AsIs => {}
            NormalMode::Normalize => unit_lanes(&temps.d, len, &mut g.normal, &mut temps.distance),
            NormalMode::Rescale(f) => {
                for c in 0..3 {
                    for i in 0..len {
                        g.normal[c][i] *= f;
                    }
                }
            }
        }
        let first = vs[0].attribs.material;
        if vs.iter().any(|v| v.attribs.material != first) {
            for i in 0..len {
                let snapshot = state.materials_at(vs[i.min(live - 1)].attribs.material);
                for f in 0..2 {
                    m[f].set_lane(i, &snapshot[f]);
                }
            }
            *m_of = None;
            *shininess_of = None;
        } else {
            let materials = state.materials_at(first);
            if *m_of != Some(*materials) {
                *m = [MaterialLanes::splat(&materials[0]), MaterialLanes::splat(&materials[1])];
                *m_of = Some(*materials);
            }
            *shininess_of = Some([materials[0].shininess, materials[1].shininess]);
        }
        *tracks = match cm {
            Some((faces, mode)) => faces.map(|on| on.then_some(mode)),
            None => [None; 2],
        };
        shade_block::<LOCAL, SPEC, TWO>(setup, scratch, len);
        let s = &scratch.shaded;
        let back = if TWO { 1 } else { 0 };
        // Lanes to vertices as four-float vectors (a store each, not four).
        for (o, i) in os.iter_mut().zip(0..BLOCK) {
            let rgba = |c: &[Lanes; 4]| Vec4::new(c[0][i], c[1][i], c[2][i], c[3][i]);
            let rgb = |c: &[Lanes; 3]| Vec4::new(c[0][i], c[1][i], c[2][i], 0.0);
            // (One-sided: the front vectors again, not gathered twice.)
            let (color, specular) = (rgba(&s.color[0]), rgb(&s.specular[0]));
            o.set_vec4(attr::COLOR, color);
            o.set_vec4(attr::BACK_COLOR, if TWO { rgba(&s.color[back]) } else { color });
            o.set_vec4(attr::SPECULAR, specular);
            o.set_vec4(attr::BACK_SPECULAR, if TWO { rgb(&s.specular[back]) } else { specular });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::lighting::Light;
    use glam::Vec4;

    /// A batch of 70 vertices (a full block and a short one) whose material
    /// snapshot changes within blocks, with colour material, two-sided
    /// lighting, a local viewer and GL_NORMALIZE: every vertex gets exactly
    /// the colours `LightingSetup::shade` gives it on its own.
    #[test]
    fn batches_with_material_changes_equal_vertices_lit_one_by_one() {
        let mut state = LightingState::default();
        let mut spot = Light::initial(1);
        spot.position = Vec4::new(1.0, 2.0, 1.0, 1.0);
        spot.spot_cutoff = 60.0;
        spot.spot_exponent = 7.5;
        spot.spot_direction = Vec3::new(-0.2, -0.5, -1.0);
        spot.attenuation = [1.0, 0.1, 0.02];
        spot.specular = Vec4::new(0.9, 0.8, 0.7, 1.0);
        state.lights[0] = Light::initial(0);
        state.lights[1] = spot;
        state.model.local_viewer = true;
        state.model.two_side = true;
        state.model.separate_specular = true;
        let shiny = |s: f32, d: f32| Material { specular: Vec4::new(0.6, 0.5, 0.4, 1.0), diffuse: Vec4::new(d, 0.3, 0.2, 1.0), shininess: s, ..Material::default() };
        state.materials = [shiny(30.0, 0.5), shiny(90.0, 0.1)];
        state.material_log = vec![[shiny(5.0, 0.9), shiny(128.0, 0.4)], [shiny(0.0, 0.2), shiny(17.0, 0.7)]];
        let mut enabled = [false; 8];
        enabled[0] = true;
        enabled[1] = true;
        let setup = LightingSetup::new(&state, enabled, Some((crate::enums::Face::Front, ColorMaterialMode::AmbientAndDiffuse)));
        let mut vertices = Vec::new();
        let mut out = Vec::new();
        for i in 0..BLOCK + 6 {
            let t = i as f32 * 0.37;
            let mut v = SubmittedVertex { position: Vec4::ZERO, attribs: Default::default() };
            v.attribs.normal = glam::Vec3A::new(t.sin(), t.cos(), 0.3 * (2.0 * t).sin()) * 1.7;
            v.attribs.color = Vec4::new(0.5 + 0.5 * t.sin(), 0.4, 0.3, 0.8);
            // Mixed snapshots in the first block, one in the short second block.
            v.attribs.material = if i < BLOCK { [0, 1, 2, 1, 1][i % 5] } else { 1 };
            vertices.push(v);
            let mut o = ClipVertex::ZERO;
            o.eye = Vec4::new(t.cos(), 0.5 * t.sin(), -3.0 - t * 0.1, 1.0);
            out.push(o);
        }
        // First one snapshot throughout (kept as the broadcast), then the
        // mixed block, whose lanes must not be taken for that broadcast.
        let mixed: Vec<u32> = vertices.iter().map(|v| v.attribs.material).collect();
        vertices.iter_mut().for_each(|v| v.attribs.material = 1);
        shade_batch::<true, true, true, true>(&setup, &state, &Mat3::IDENTITY, NormalMode::Normalize, &vertices, &mut out);
        check(&setup, &state, &vertices, &out);
        vertices.iter_mut().zip(mixed).for_each(|(v, m)| v.attribs.material = m);
        shade_batch::<true, true, true, true>(&setup, &state, &Mat3::IDENTITY, NormalMode::Normalize, &vertices, &mut out);
        check(&setup, &state, &vertices, &out);
        // Another batch, one snapshot throughout (the kept broadcast is remade).
        vertices.iter_mut().for_each(|v| v.attribs.material = 2);
        shade_batch::<true, true, true, true>(&setup, &state, &Mat3::IDENTITY, NormalMode::Normalize, &vertices, &mut out);
        check(&setup, &state, &vertices, &out);
        vertices.iter_mut().for_each(|v| v.attribs.material = 0);
        shade_batch::<true, true, true, true>(&setup, &state, &Mat3::IDENTITY, NormalMode::Normalize, &vertices, &mut out);
        check(&setup, &state, &vertices, &out);
        assert_ne!(out[0].attrs[attr::SPECULAR..attr::SPECULAR + 3], [0.0; 3]);
    }

    /// A vertex exactly at a positional light (VP = 0, |VP|² not a normal
    /// f32) sends its block through `unit_and_length`: every other vertex
    /// of the block still gets exactly what it gets on its own.
    #[test]
    fn a_block_with_an_odd_vector_equals_vertices_lit_one_by_one() {
        let mut state = LightingState::default();
        let mut light = Light::initial(1);
        light.position = Vec4::new(0.5, 0.25, -2.0, 1.0);
        light.attenuation = [0.5, 0.2, 0.1];
        light.specular = Vec4::new(0.9, 0.8, 0.7, 1.0);
        state.lights[0] = Light::initial(0);
        state.lights[1] = light;
        state.model.local_viewer = true;
        state.model.two_side = true;
        let material = Material { specular: Vec4::new(0.6, 0.5, 0.4, 1.0), shininess: 20.0, ..Material::default() };
        state.materials = [material; 2];
        let mut enabled = [false; 8];
        enabled[0] = true;
        enabled[1] = true;
        let setup = LightingSetup::new(&state, enabled, None);
        let mut vertices = Vec::new();
        let mut out = Vec::new();
        for i in 0..20 {
            let t = i as f32 * 0.41;
            let mut v = SubmittedVertex { position: Vec4::ZERO, attribs: Default::default() };
            v.attribs.normal = glam::Vec3A::new(t.sin(), t.cos(), 0.5);
            vertices.push(v);
            let mut o = ClipVertex::ZERO;
            o.eye = if i == 5 { light.position } else { Vec4::new(t.cos(), 0.5 * t.sin(), -3.0 - t * 0.1, 1.0) };
            out.push(o);
        }
        shade_batch::<true, true, true, false>(&setup, &state, &Mat3::IDENTITY, NormalMode::Normalize, &vertices, &mut out);
        check(&setup, &state, &vertices, &out);
        assert!(out.iter().all(|o| o.attrs[..16].iter().all(|x| x.is_finite())));
    }

    /// An infinite light colour leaves the faces it does not light alone
    /// (0·∞ would be NaN, and the colour 0): the block takes the select
    /// form of the sums then.
    #[test]
    fn infinite_light_colours_do_not_reach_unlit_faces() {
        let mut state = LightingState::default();
        let mut light = Light::initial(0);
        light.diffuse = Vec4::new(f32::INFINITY, 1.0, f32::INFINITY, 1.0);
        light.specular = Vec4::splat(f32::INFINITY);
        state.lights[0] = light;
        state.model.two_side = true;
        state.materials = [Material { specular: Vec4::new(0.5, 0.5, 0.5, 1.0), shininess: 10.0, ..Material::default() }; 2];
        let mut enabled = [false; 8];
        enabled[0] = true;
        let setup = LightingSetup::new(&state, enabled, None);
        assert!(!setup.finite_colours);
        let mut vertices = Vec::new();
        let mut out = Vec::new();
        for i in 0..12 {
            let mut v = SubmittedVertex { position: Vec4::ZERO, attribs: Default::default() };
            // Light 0 shines along −z: +z normals lit in front, −z at the back.
            v.attribs.normal = if i % 2 == 0 { glam::Vec3A::Z } else { -glam::Vec3A::Z };
            vertices.push(v);
            let mut o = ClipVertex::ZERO;
            o.eye = Vec4::new(0.1 * i as f32, 0.0, -3.0, 1.0);
            out.push(o);
        }
        shade_batch::<false, true, true, false>(&setup, &state, &Mat3::IDENTITY, NormalMode::AsIs, &vertices, &mut out);
        check(&setup, &state, &vertices, &out);
        for (i, o) in out.iter().enumerate() {
            // The unlit face: the scene ambient on the material ambient, 0.2 · 0.2.
            let unlit = if i % 2 == 0 { attr::BACK_COLOR } else { attr::COLOR };
            assert_eq!(o.attrs[unlit..unlit + 3], [0.2f32 * 0.2; 3], "vertex {i}");
        }
    }

    fn check(setup: &LightingSetup, state: &LightingState, vertices: &[SubmittedVertex], out: &[ClipVertex]) {
        for (i, (v, o)) in vertices.iter().zip(out).enumerate() {
            let want = setup.shade(state.materials_at(v.attribs.material), o.eye.truncate(), super::super::normalize_or_zero(v.attribs.normal.into()), v.attribs.color);
            let got = |at: usize| Vec4::from_slice(&o.attrs[at..at + 4]);
            assert_eq!(got(attr::COLOR), want.front, "vertex {i}");
            assert_eq!(got(attr::BACK_COLOR), want.back, "vertex {i}");
            assert_eq!(got(attr::SPECULAR), want.front_specular, "vertex {i}");
            assert_eq!(got(attr::BACK_SPECULAR), want.back_specular, "vertex {i}");
        }
    }
}
