//! Lighting: the colour of each vertex (or, with GL_WIN_phong_shading, of
//! each fragment), and the commands that set the lighting state.
//!
//! In: per vertex its eye position, eye normal and current colour, the
//! lighting state of `state::lighting` and the capabilities (LIGHTING,
//! LIGHTi, NORMALIZE, RESCALE_NORMAL, COLOR_MATERIAL). Out: front and back
//! primary and secondary colours, clamped to [0, 1], in the vertex's
//! attributes (`attr::COLOR`, `BACK_COLOR`, `SPECULAR`, `BACK_SPECULAR`); in
//! Phong mode the eye normal and position instead, and the colours are made
//! per fragment by [`PhongFragments::shade_span`], the first stage of
//! `fragment::FragmentOps`.
//!
//! The equation is GL 2.1 §2.14.1 (u⊙v = max(u·v, 0)):
//!
//! c = e_cm + a_cm·a_cs + Σ_i att_i·spot_i·[a_cm·a_cli + (n⊙VP_i)·d_cm·d_cli + f_i·(n⊙ĥ_i)^s_rm·s_cm·s_cli]
//!
//! computed as e_cm + a_cm·(a_cs + Σ A_i) + d_cm·Σ D_i + s_cm·Σ S_i, where the
//! sums over the lights do not depend on the material: colour material and
//! glMaterial between glBegin and glEnd then cost nothing in the light loop.
//!
//! What each light needs is decided once per lighting state
//! ([`LightingSetup::new`], kept by [`LightingSetup::with_cached`] while the
//! values it is made of stay the same): lights are sorted into six kinds
//! (directional or positional, with or without attenuation, with or
//! without a spot), each kind evaluated by its own monomorphised loop, and
//! the viewer model, the presence of any specular term and two-sidedness
//! are const parameters of the vertex loop chosen by one `match` per batch.
//! The infinite-viewer half vector of a directional light is computed once
//! per setup.
//!
//! Files: `block.rs` lights the vertices of a batch in blocks of up to 64
//! lanes (structure of arrays, vectorized; [`LightingSetup::shade`] goes
//! through it too), with the powers of `pow.rs`; the scalar equation below
//! (`eval`, `accumulate`, with libm's powf) lights Phong fragments;
//! `commands.rs` holds glLight, glMaterial and their queries.
//!
//! Choices where the spec leaves room, and where Mesa differs: docs/LIGHTING.md.

use glam::{Vec3, Vec4};

use crate::context::Context;
use crate::enums::{Capability, Face, ShadeModel};
use crate::fragment::Span;
use crate::state::lighting::*;
use crate::transform::VertexTransform;
use crate::vertex::{attr, ClipVertex, SubmittedVertex};

/// `$each!(KIND, positional, attenuated, spot)` for every light kind: the
/// one table of which terms each kind's loop computes.
macro_rules! for_each_light_kind {
    ($each:ident) => {
        $each!(DIRECTIONAL, false, false, false);
        $each!(DIRECTIONAL_SPOT, false, false, true);
        $each!(POSITIONAL, true, false, false);
        $each!(POSITIONAL_ATT, true, true, false);
        $each!(POSITIONAL_SPOT, true, false, true);
        $each!(POSITIONAL_ATT_SPOT, true, true, true);
    };
}

mod block;
mod commands;
mod pow;


/// The attenuation denominator is kept at or above this, so that a zero
/// denominator (all coefficients zero, or only k1, k2 with the light at the
/// vertex) gives a large finite factor instead of ∞ (and then NaN): the
/// limit k → 0 taken at 1e-30, where every term above 1e-30 saturates
/// (tests/stress.rs, "lighting-attenuation-zero", compares it with the f64
/// reference there).
const MIN_ATTENUATION_DENOMINATOR: f32 = 1e-30;

/// How eye normals are brought to unit length in one draw.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum NormalMode {
    AsIs,
    Normalize,
    /// GL_RESCALE_NORMAL: multiplied by this factor.
    Rescale(f32),
}

impl NormalMode {
    #[inline]
    pub fn apply(self, n: Vec3) -> Vec3 {
        match self {
            NormalMode::AsIs => n,
            NormalMode::Normalize => normalize_or_zero(n),
            NormalMode::Rescale(f) => n * f,
        }
    }
}

/// `v / |v|`, or zero for a zero (or non-finite) vector.
#[inline]
pub fn normalize_or_zero(v: Vec3) -> Vec3 {
    unit_and_length(v).0
}

/// `(v / |v|, |v|)`; `(0, 0)` for a zero vector, `(0, NaN or ∞)` for a
/// non-finite one. |v|² under- or overflows f32 for components below 1e-19
/// or above 1e19 (a glNormal3f(1e-30, 0, 0) with GL_NORMALIZE, a light 1e20
/// away): then the vector is scaled by its largest component first, so the
/// direction is still the unit vector the spec asks for (tests/stress.rs,
/// "lighting-normals").
#[inline]
pub fn unit_and_length(v: Vec3) -> (Vec3, f32) {
    let len2 = v.length_squared();
    if len2.is_normal() && len2 < f32::INFINITY {
        let len = len2.sqrt();
        return (v * len.recip(), len);
    }
    let largest = v.abs().max_element();
    if largest > 0.0 && largest < f32::INFINITY {
        let u = v / largest;
        let len = u.length();
        (u / len, len * largest)
    } else {
        (Vec3::ZERO, if largest == 0.0 { 0.0 } else { largest + v.x + v.y + v.z })
    }
}

/// Largest weight a light's term or a sum of terms is given. Colours are
/// clamped to [0, 1] in the end, so beyond this a term has saturated anyway;
/// capping keeps ∞ out, and with it ∞ · 0 = NaN, which would turn a channel
/// whose light or material colour is 0 into 0 instead of its other terms
/// (a normal of length 1e30 without GL_NORMALIZE, zero attenuation).
const MAX_WEIGHT: f32 = 1e30;

/// A light as one draw uses it.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
struct PreparedLight {
    ambient: Vec3,
    diffuse: Vec3,
    specular: Vec3,
    /// Positional: the eye position. Directional: the unit vector toward the light.
    position: Vec3,
    /// Directional light, infinite viewer: the unit half vector.
    half: Vec3,
    attenuation: [f32; 3],
    /// Unit spot direction, exponent, cos(cutoff).
    spot_direction: Vec3,
    spot_exponent: f32,
    spot_cos_cutoff: f32,
}

/// The kinds a light can be, each with its own loop.
const KINDS: usize = 6;
const DIRECTIONAL: usize = 0;
const DIRECTIONAL_SPOT: usize = 1;
const POSITIONAL: usize = 2;
const POSITIONAL_ATT: usize = 3;
const POSITIONAL_SPOT: usize = 4;
const POSITIONAL_ATT_SPOT: usize = 5;

/// Everything the lighting of one draw needs, derived once from the state.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct LightingSetup {
    /// The enabled lights, sorted by kind.
    lights: [PreparedLight; MAX_LIGHTS],
    /// `lights[kinds[k].0 .. kinds[k].1]` are of kind k.
    kinds: [(u8, u8); KINDS],
    model_ambient: Vec4,
    local_viewer: bool,
    two_side: bool,
    separate_specular: bool,
    /// Whether any specular term can be non-zero in this draw.
    specular: bool,
    /// Whether every enabled light's diffuse and specular colour is finite
    /// (the lanes add 0·colour for unlit faces only then).
    finite_colours: bool,
    /// Colour material: which faces (front, back) and which property.
    color_material: Option<([bool; 2], ColorMaterialMode)>,
}

/// Whether a material of `state` (the current ones or a snapshot of
/// glMaterial inside glBegin/glEnd) has a non-zero specular colour.
fn any_material_specular(state: &LightingState) -> bool {
    state.materials.iter().chain(state.material_log.iter().flatten()).any(|m| m.specular.truncate() != Vec3::ZERO)
}

/// Everything [`LightingSetup::new`] reads: the lights and which are
/// enabled, the light model, colour material and whether some material
/// has a specular colour. Compared bit for bit ([`SetupInputs::same`]), so
/// that −0 and 0 or NaNs are told apart as the setup might tell them.
#[derive(Clone)]
struct SetupInputs {
    lights: [Light; MAX_LIGHTS],
    enabled: [bool; MAX_LIGHTS],
    model: LightModel,
    color_material: Option<(Face, ColorMaterialMode)>,
    material_specular: bool,
}

impl SetupInputs {
    /// Whether `self` are the inputs `state`, `enabled`, `color_material`.
    fn same(&self, state: &LightingState, enabled: [bool; MAX_LIGHTS], color_material: Option<(Face, ColorMaterialMode)>) -> bool {
        let same4 = |a: Vec4, b: Vec4| a.to_array().map(f32::to_bits) == b.to_array().map(f32::to_bits);
        let same_light = |a: &Light, b: &Light| {
            let rest = |l: &Light| {
                let ([d0, d1, d2], [a0, a1, a2]) = (l.spot_direction.to_array(), l.attenuation);
                [d0, d1, d2, l.spot_exponent, l.spot_cutoff, a0, a1, a2].map(f32::to_bits)
            };
            same4(a.ambient, b.ambient)
                && same4(a.diffuse, b.diffuse)
                && same4(a.specular, b.specular)
                && same4(a.position, b.position)
                && rest(a) == rest(b)
        };
        let (m, n) = (&self.model, &state.model);
        self.enabled == enabled
            && self.color_material == color_material
            && (m.local_viewer, m.two_side, m.separate_specular) == (n.local_viewer, n.two_side, n.separate_specular)
            && same4(m.ambient, n.ambient)
            && self.material_specular == any_material_specular(state)
            && self.lights.iter().zip(&state.lights).zip(enabled).all(|((a, b), on)| !on || same_light(a, b))
    }
}

thread_local! {
    /// The last setup made on this thread and what it was made of.
    static SETUP_CACHE: std::cell::RefCell<Option<Box<(SetupInputs, LightingSetup)>>> = const { std::cell::RefCell::new(None) };
}

/// The lit colours of one vertex (or fragment), clamped to [0, 1].
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Shaded {
    pub front: Vec4,
    /// Secondary colour (the specular sum with SEPARATE_SPECULAR_COLOR, else zero).
    pub front_specular: Vec4,
    pub back: Vec4,
    pub back_specular: Vec4,
}

/// Per-light sums of one face: Σ A_i, Σ D_i, Σ S_i.
#[derive(Copy, Clone, Default)]
struct Sums {
    ambient: Vec3,
    diffuse: Vec3,
    specular: Vec3,
}

/// cos of a cutoff in degrees, exact at 90 (cos 90° = 0, not 6e-17).
fn cos_cutoff(degrees: f32) -> f32 {
    if degrees == 90.0 {
        0.0
    } else {
        (degrees as f64).to_radians().cos() as f32
    }
}

impl LightingSetup {
    /// The setup for the lights `enabled` of `state`, with colour material
    /// `color_material` (None when GL_COLOR_MATERIAL is off). The materials
    /// later passed to [`LightingSetup::shade`] must be `state.materials` or
    /// entries of `state.material_log` (they decide whether specular is needed).
    pub fn new(state: &LightingState, enabled: [bool; MAX_LIGHTS], color_material: Option<(Face, ColorMaterialMode)>) -> Self {
        let model = &state.model;
        let color_material = color_material.map(|(face, mode)| {
            let f = faces(face);
            ([f.contains(&0), f.contains(&1)], mode)
        });
        let tracks_specular = matches!(color_material, Some((_, ColorMaterialMode::Specular)));
        let material_specular = tracks_specular || any_material_specular(state);

        let mut by_kind: [Vec<PreparedLight>; KINDS] = Default::default();
        for (light, _) in state.lights.iter().zip(enabled).filter(|(_, on)| *on) {
            let positional = light.position.w != 0.0;
            let spot = light.spot_cutoff != 180.0;
            let attenuated = positional && light.attenuation != [1.0, 0.0, 0.0];
            let position = if positional {
                light.position.truncate() / light.position.w
            } else {
                normalize_or_zero(light.position.truncate())
            };
            let prepared = PreparedLight {
                ambient: light.ambient.truncate(),
                diffuse: light.diffuse.truncate(),
                specular: light.specular.truncate(),
                position,
                half: normalize_or_zero(position + Vec3::Z),
                attenuation: light.attenuation,
                spot_direction: normalize_or_zero(light.spot_direction),
                spot_exponent: light.spot_exponent,
                spot_cos_cutoff: cos_cutoff(light.spot_cutoff),
            };
            let kind = match (positional, attenuated, spot) {
                (false, _, false) => DIRECTIONAL,
                (false, _, true) => DIRECTIONAL_SPOT,
                (true, false, false) => POSITIONAL,
                (true, true, false) => POSITIONAL_ATT,
                (true, false, true) => POSITIONAL_SPOT,
                (true, true, true) => POSITIONAL_ATT_SPOT,
            };
            by_kind[kind].push(prepared);
        }
        let mut lights = [PreparedLight::default(); MAX_LIGHTS];
        let mut kinds = [(0u8, 0u8); KINDS];
        let mut n = 0;
        let mut any_light_specular = false;
        for (k, group) in by_kind.iter().enumerate() {
            let start = n;
            for l in group {
                any_light_specular |= l.specular != Vec3::ZERO;
                lights[n] = *l;
                n += 1;
            }
            kinds[k] = (start as u8, n as u8);
        }
        Self {
            lights,
            kinds,
            model_ambient: model.ambient,
            local_viewer: model.local_viewer,
            two_side: model.two_side,
            separate_specular: model.separate_specular,
            specular: any_light_specular && material_specular,
            finite_colours: lights[..n].iter().all(|l| l.diffuse.is_finite() && l.specular.is_finite()),
            color_material,
        }
    }

    /// `f` of [`LightingSetup::new`]'s setup, made again only when what it
    /// is made of changed since the last call on this thread: a draw per
    /// glBegin/glEnd under one lighting state (tori_8lights: 1 200 a frame)
    /// derived it each time, ~3 300 instructions. Keyed by the values
    /// themselves, not by a counter the commands bump: nothing that changes
    /// the state (glPopAttrib, display lists, another context on the
    /// thread) can leave it stale.
    pub fn with_cached<R>(
        state: &LightingState,
        enabled: [bool; MAX_LIGHTS],
        color_material: Option<(Face, ColorMaterialMode)>,
        f: impl FnOnce(&LightingSetup) -> R,
    ) -> R {
        SETUP_CACHE.with(|cache| {
            let mut cache = cache.borrow_mut();
            if !cache.as_ref().is_some_and(|c| c.0.same(state, enabled, color_material)) {
                let inputs = SetupInputs {
                    lights: state.lights,
                    enabled,
                    model: state.model,
                    color_material,
                    material_specular: any_material_specular(state),
                };
                *cache = Some(Box::new((inputs, Self::new(state, enabled, color_material))));
            }
            f(&cache.as_ref().expect("just made").1)
        })
    }

    /// The materials of a vertex: `materials` with colour material applied.
    #[inline]
    fn resolve<const CM: bool>(&self, materials: &[Material; 2], color: Vec4) -> [Material; 2] {
        let mut m = *materials;
        if CM {
            if let Some((faces, mode)) = self.color_material {
                for f in 0..2 {
                    if faces[f] {
                        mode.apply(&mut m[f], color);
                    }
                }
            }
        }
        m
    }

    /// Lights one vertex: eye position `eye` (w divided out), unit (or, as
    /// GL says, whatever length the normal modes left) eye normal `normal`,
    /// current colour `color` (used by colour material). The plain entry
    /// point the reference tests call; batches use the same code.
    pub fn shade(&self, materials: &[Material; 2], eye: Vec3, normal: Vec3, color: Vec4) -> Shaded {
        let m = if self.color_material.is_some() {
            self.resolve::<true>(materials, color)
        } else {
            *materials
        };
        // A block of one vertex (eight lanes, all this vertex), through the batch code.
        let mut scratch = block::Scratch::new();
        scratch.set_single(eye, normal, &m);
        macro_rules! go {
            ($($l:literal $s:literal $t:literal)*) => {
                match (self.local_viewer, self.specular, self.two_side) {
                    $(($l, $s, $t) => block::shade_block::<$l, $s, $t>(self, &mut scratch, 8),)*
                }
            };
        }
        go!(false false false false false true false true false false true true
            true false false true false true true true false true true true);
        let (c, sp) = scratch.shaded_lane0(self.two_side);
        Shaded { front: c[0], front_specular: sp[0], back: c[1], back_specular: sp[1] }
    }

    /// The equation for both faces (the back one only when `TWO`).
    #[inline(always)]
    fn eval<const LOCAL: bool, const SPEC: bool, const TWO: bool>(&self, m: &[Material; 2], v: Vec3, n: Vec3) -> Shaded {
        let view = if LOCAL { -normalize_or_zero(v) } else { Vec3::Z };
        let shininess = [m[0].shininess, m[1].shininess];
        let mut sums = [Sums::default(); 2];
        let k = &self.kinds;
        let l = &self.lights;
        macro_rules! kind {
            ($kind:expr, $pos:literal, $att:literal, $spot:literal) => {
                for light in &l[k[$kind].0 as usize..k[$kind].1 as usize] {
                    accumulate::<$pos, $att, $spot, LOCAL, SPEC, TWO>(light, n, v, view, shininess, &mut sums);
                }
            };
        }
        for_each_light_kind!(kind);
        let (front, front_specular) = self.combine(&m[0], &sums[0]);
        let (back, back_specular) = if TWO { self.combine(&m[1], &sums[1]) } else { (front, front_specular) };
        Shaded { front, front_specular, back, back_specular }
    }

    /// Material × sums, clamped: (primary, secondary).
    #[inline(always)]
    fn combine(&self, m: &Material, s: &Sums) -> (Vec4, Vec4) {
        let a_cm = m.ambient.truncate();
        // Sums of huge light colours can still be ∞: capped so that a zero material channel gives 0.
        let cap = |v: Vec3| v.clamp(Vec3::splat(-MAX_WEIGHT), Vec3::splat(MAX_WEIGHT));
        let base = m.emission.truncate()
            + a_cm * cap(self.model_ambient.truncate() + s.ambient)
            + m.diffuse.truncate() * cap(s.diffuse);
        let spec = m.specular.truncate() * cap(s.specular);
        let alpha = m.diffuse.w;
        if self.separate_specular {
            (clamp01(base.extend(alpha)), clamp01(spec.extend(0.0)))
        } else {
            (clamp01((base + spec).extend(alpha)), Vec4::ZERO)
        }
    }
}

/// Clamps to [0, 1]; NaN becomes 0 (f32::max returns the non-NaN operand).
#[inline(always)]
fn clamp01(c: Vec4) -> Vec4 {
    Vec4::new(c.x.max(0.0).min(1.0), c.y.max(0.0).min(1.0), c.z.max(0.0).min(1.0), c.w.max(0.0).min(1.0))
}

/// Adds light `l`'s terms at a vertex `v` with normal `n` to `sums` (front,
/// and back with −n when `TWO`).
#[inline(always)]
fn accumulate<const POS: bool, const ATT: bool, const SPOT: bool, const LOCAL: bool, const SPEC: bool, const TWO: bool>(
    l: &PreparedLight,
    n: Vec3,
    v: Vec3,
    view: Vec3,
    shininess: [f32; 2],
    sums: &mut [Sums; 2],
) {
    let (vp, distance) = if POS {
        unit_and_length(l.position - v)
    } else {
        (l.position, 0.0)
    };
    let mut factor = 1.0f32;
    if ATT {
        let [k0, k1, k2] = l.attenuation;
        let denominator = k0 + k1 * distance + k2 * distance * distance;
        factor = 1.0 / denominator.max(MIN_ATTENUATION_DENOMINATOR);
    }
    if SPOT {
        let cos = (-vp).dot(l.spot_direction).max(0.0);
        factor *= if cos >= l.spot_cos_cutoff { cos.powf(l.spot_exponent) } else { 0.0 };
    }
    let ambient = factor * l.ambient;
    let n_dot_l = n.dot(vp);
    let half = if SPEC {
        if !POS && !LOCAL {
            l.half
        } else {
            normalize_or_zero(vp + view)
        }
    } else {
        Vec3::ZERO
    };
    sums[0].ambient += ambient;
    if n_dot_l > 0.0 {
        sums[0].diffuse += (factor * n_dot_l).min(MAX_WEIGHT) * l.diffuse;
        if SPEC {
            let n_dot_h = n.dot(half).max(0.0);
            sums[0].specular += (factor * n_dot_h.powf(shininess[0])).min(MAX_WEIGHT) * l.specular;
        }
    }
    if TWO {
        sums[1].ambient += ambient;
        if n_dot_l < 0.0 {
            sums[1].diffuse += (factor * -n_dot_l).min(MAX_WEIGHT) * l.diffuse;
            if SPEC {
                let n_dot_h = (-n.dot(half)).max(0.0);
                sums[1].specular += (factor * n_dot_h.powf(shininess[1])).min(MAX_WEIGHT) * l.specular;
            }
        }
    }
}

/// Per-fragment lighting of one draw (GL_WIN_phong_shading).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct PhongFragments {
    setup: LightingSetup,
    materials: [Material; 2],
}

/// In Phong mode with two-sided lighting, back faces are told apart by an
/// alpha raised by this much in `attr::BACK_COLOR` (setup copies it into
/// `attr::COLOR` for back faces; the colour-material colour is in [0, 1]).
const BACK_FACE_ALPHA_OFFSET: f32 = 2.0;

impl PhongFragments {
    /// Lights every live fragment of `span` from its interpolated eye normal
    /// (renormalised), eye position and colour: `attr::COLOR` and
    /// `attr::SPECULAR` get the result.
    pub fn shade_span(&self, span: &mut Span) {
        let s = &self.setup;
        macro_rules! go {
            ($($l:literal $sp:literal)*) => {
                match (s.local_viewer, s.specular) {
                    $(($l, $sp) => self.shade_span_impl::<$l, $sp>(span),)*
                }
            };
        }
        go!(false false false true true false true true)
    }

    fn shade_span_impl<const LOCAL: bool, const SPEC: bool>(&self, span: &mut Span) {
        for i in 0..span.len {
            if !span.alive[i] {
                continue;
            }
            let a = &mut span.attrs;
            let n = normalize_or_zero(Vec3::new(a[attr::NORMAL][i], a[attr::NORMAL + 1][i], a[attr::NORMAL + 2][i]));
            let eye = Vec3::new(a[attr::EYE][i], a[attr::EYE + 1][i], a[attr::EYE + 2][i]);
            let mut color = Vec4::new(a[attr::COLOR][i], a[attr::COLOR + 1][i], a[attr::COLOR + 2][i], a[attr::COLOR + 3][i]);
            let back = self.setup.two_side && color.w > 0.5 * BACK_FACE_ALPHA_OFFSET;
            if back {
                color.w -= BACK_FACE_ALPHA_OFFSET;
            }
            let m = self.setup.resolve::<true>(&self.materials, color);
            let (primary, secondary) = if back {
                let shaded = self.setup.eval::<LOCAL, SPEC, false>(&[m[1], m[1]], eye, -n);
                (shaded.front, shaded.front_specular)
            } else {
                let shaded = self.setup.eval::<LOCAL, SPEC, false>(&m, eye, n);
                (shaded.front, shaded.front_specular)
            };
            for ch in 0..4 {
                a[attr::COLOR + ch][i] = primary[ch];
                a[attr::SPECULAR + ch][i] = secondary[ch];
            }
        }
    }
}

/// Unlit colouring: the vertex's colour, clamped to [0, 1].
#[inline]
pub fn shade_unlit(input: &SubmittedVertex, out: &mut ClipVertex) {
    let color = clamp01(input.attribs.color);
    out.set_vec4(attr::COLOR, color);
    out.set_vec4(attr::BACK_COLOR, color);
    let secondary = clamp01(input.attribs.secondary_color);
    out.set_vec4(attr::SPECULAR, secondary);
    out.set_vec4(attr::BACK_SPECULAR, secondary);
}

/// Eye position of a clip vertex with w divided out.
#[inline]
fn eye_point(v: &ClipVertex) -> Vec3 {
    let e = v.eye;
    if e.w != 0.0 && e.w != 1.0 {
        e.truncate() / e.w
    } else {
        e.truncate()
    }
}

impl Context {
    /// Whether lighting is on for the next draw.
    pub fn lighting_enabled(&self) -> bool {
        self.enabled.contains(Capability::Lighting)
    }

    /// Whether fragments are lit per fragment (GL_PHONG_WIN with lighting on).
    pub fn phong_lighting(&self) -> bool {
        self.lighting_enabled() && self.raster.shade_model == ShadeModel::PhongWin
    }

    /// Whether the secondary colour is added to the primary one per fragment.
    pub fn color_sum(&self) -> bool {
        if self.lighting_enabled() {
            self.lighting.model.separate_specular || self.enabled.contains(Capability::ColorSum)
        } else {
            self.enabled.contains(Capability::ColorSum)
        }
    }

    pub fn normal_mode(&self, xf: &VertexTransform) -> NormalMode {
        if self.enabled.contains(Capability::Normalize) {
            NormalMode::Normalize
        } else if self.enabled.contains(Capability::RescaleNormal) {
            // (|z_axis|² overflows f32 under a modelview scaled by 1e-20.)
            let len = unit_and_length(xf.normal.z_axis).1;
            NormalMode::Rescale(if len > 0.0 && len.is_finite() { 1.0 / len } else { 0.0 })
        } else {
            NormalMode::AsIs
        }
    }

    fn color_material(&self) -> Option<(Face, ColorMaterialMode)> {
        self.enabled
            .contains(Capability::ColorMaterial)
            .then_some((self.lighting.color_material_face, self.lighting.color_material_mode))
    }

    /// `f` of the lighting setup of the next draw.
    pub fn with_lighting_setup<R>(&self, f: impl FnOnce(&LightingSetup) -> R) -> R {
        let enabled = std::array::from_fn(|i| self.enabled.contains(Capability::light(i)));
        LightingSetup::with_cached(&self.lighting, enabled, self.color_material(), f)
    }

    /// The lighting setup of the next draw.
    pub fn lighting_setup(&self) -> LightingSetup {
        self.with_lighting_setup(|setup| *setup)
    }

    /// The per-fragment lighting of the next draw, if any.
    pub fn phong_fragments(&self) -> Option<PhongFragments> {
        self.phong_lighting().then(|| PhongFragments { setup: self.lighting_setup(), materials: self.lighting.materials })
    }

    /// Colours every vertex of a batch: `out[i]` is `vertices[i]` transformed.
    pub fn shade_vertices(&self, xf: &VertexTransform, vertices: &[SubmittedVertex], out: &mut [ClipVertex]) {
        if !self.lighting_enabled() {
            for (v, o) in vertices.iter().zip(out.iter_mut()) {
                shade_unlit(v, o);
            }
            return;
        }
        let mode = self.normal_mode(xf);
        if self.phong_lighting() {
            let two_side = self.lighting.model.two_side;
            for (v, o) in vertices.iter().zip(out.iter_mut()) {
                let n = mode.apply(xf.eye_normal(v.attribs.normal.into()));
                let e = eye_point(o);
                o.attrs[attr::NORMAL..attr::NORMAL + 3].copy_from_slice(&n.to_array());
                o.attrs[attr::EYE..attr::EYE + 3].copy_from_slice(&e.to_array());
                let color = clamp01(v.attribs.color);
                o.set_vec4(attr::COLOR, color);
                let back_alpha = if two_side { color.w + BACK_FACE_ALPHA_OFFSET } else { color.w };
                o.set_vec4(attr::BACK_COLOR, color.truncate().extend(back_alpha));
                o.set_vec4(attr::SPECULAR, Vec4::ZERO);
                o.set_vec4(attr::BACK_SPECULAR, Vec4::ZERO);
            }
            return;
        }
        self.with_lighting_setup(|setup| {
            macro_rules! go {
                ($($l:literal $s:literal $t:literal $c:literal)*) => {
                    match (setup.local_viewer, setup.specular, setup.two_side, setup.color_material.is_some()) {
                        $(($l, $s, $t, $c) => block::shade_batch::<$l, $s, $t, $c>(setup, &self.lighting, &xf.normal, mode, vertices, out),)*
                    }
                };
            }
            go!(false false false false false false false true false false true false false false true true
                false true false false false true false true false true true false false true true true
                true false false false true false false true true false true false true false true true
                true true false false true true false true true true true false true true true true)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state_with(light: Light, material: Material) -> LightingState {
        let mut s = LightingState::default();
        s.lights[0] = light;
        s.materials = [material; 2];
        s
    }

    #[test]
    fn default_light0_on_default_material() {
        let s = LightingState::default();
        let mut on = [false; 8];
        on[0] = true;
        let setup = LightingSetup::new(&s, on, None);
        let c = setup.shade(&s.materials, Vec3::new(0.0, 0.0, -5.0), Vec3::Z, Vec4::ONE);
        // 0.2·0.2 (scene ambient) + 0.8 (diffuse, n·l = 1); no specular (black material).
        assert!((c.front.x - (0.04 + 0.8)).abs() < 1e-6, "{:?}", c.front);
        assert_eq!(c.front.w, 1.0);
    }

    #[test]
    fn degenerate_inputs_stay_finite() {
        let mut light = Light::initial(0);
        light.position = Vec4::new(0.0, 0.0, 0.0, 1.0);
        light.attenuation = [0.0, 0.0, 0.0];
        light.spot_cutoff = 45.0;
        let material = Material { specular: Vec4::ONE, shininess: 0.0, ..Material::default() };
        let mut s = state_with(light, material);
        s.model.local_viewer = true;
        s.model.two_side = true;
        let mut on = [false; 8];
        on[0] = true;
        let setup = LightingSetup::new(&s, on, None);
        for (eye, n) in [
            (Vec3::ZERO, Vec3::ZERO),
            (Vec3::new(0.0, 0.0, 0.0), Vec3::Z),
            (Vec3::new(0.0, 0.0, -1.0), Vec3::Z),
            (Vec3::new(1.0, 0.0, 0.0), Vec3::X),
        ] {
            let c = setup.shade(&s.materials, eye, n, Vec4::ONE);
            for v in [c.front, c.back, c.front_specular, c.back_specular] {
                assert!(v.is_finite(), "{eye:?} {n:?} → {c:?}");
            }
        }
        // l = −v: a directional light from −z with the infinite viewer: h = 0.
        let mut light = Light::initial(0);
        light.position = Vec4::new(0.0, 0.0, -1.0, 0.0);
        let s = state_with(light, material);
        let setup = LightingSetup::new(&s, on, None);
        let c = setup.shade(&s.materials, Vec3::ZERO, -Vec3::Z, Vec4::ONE);
        assert!(c.front.is_finite());
    }

    /// The cached setup is the one `new` makes, whichever input changed
    /// (a disabled light's changes aside, which it does not read).
    #[test]
    fn cached_setup_follows_every_input() {
        let mut s = LightingState::default();
        let mut on = [false; 8];
        on[0] = true;
        let check = |s: &LightingState, on: [bool; 8], cm: Option<(Face, ColorMaterialMode)>| {
            let new = LightingSetup::new(s, on, cm);
            assert_eq!(LightingSetup::with_cached(s, on, cm, |c| *c), new);
            assert_eq!(LightingSetup::with_cached(s, on, cm, |c| *c), new);
        };
        check(&s, on, None);
        s.lights[0].diffuse.x = 0.5;
        check(&s, on, None);
        s.lights[3].position = Vec4::new(1.0, 2.0, 3.0, 1.0);
        check(&s, on, None);
        on[3] = true;
        check(&s, on, None);
        s.lights[3].attenuation[2] = 0.25;
        check(&s, on, None);
        s.lights[3].spot_cutoff = 30.0;
        check(&s, on, None);
        s.model.two_side = true;
        check(&s, on, None);
        s.model.ambient.y = 0.7;
        check(&s, on, None);
        s.materials[1].specular = Vec4::ONE;
        check(&s, on, None);
        s.material_log = vec![[Material::default(); 2]];
        s.materials[1].specular = Vec4::ZERO;
        check(&s, on, None);
        check(&s, on, Some((Face::Back, ColorMaterialMode::Specular)));
        check(&s, on, Some((Face::Front, ColorMaterialMode::Specular)));
        s.lights[0].position.x = -0.0;
        check(&s, on, None);
    }

    #[test]
    fn cutoff_90_is_exact() {
        assert_eq!(cos_cutoff(90.0), 0.0);
        assert!((cos_cutoff(60.0) - 0.5).abs() < 1e-7);
    }
}
