//! The texturing stage: texture coordinates per vertex, and per fragment the
//! sampled texels of every enabled unit run through the units' environments.
//!
//! In, per vertex: the current coordinates of each unit, texgen, the texture
//! matrices ([`CoordSetup`], run by `Context::draw`). In, per fragment: the
//! interpolated STRQ of each enabled unit in the span (`attr::TEX + 4·u`),
//! the primitive's attribute planes ([`TexPlanes`], for λ), the primary
//! colour. Out: the textured colour in the span's primary colour slot, before
//! the secondary colour is added and before fog (GL 1.4 §3.9, §3.10).
//!
//! Everything is decided once per draw ([`Texturing::for_draw`]): which units
//! are enabled with a complete texture (in the spec's priority: cube map, 3D,
//! 2D, 1D), their samplers and resolved environments, whether a unit's q
//! varies (else the division by q is skipped), whether λ is needed at all.
//! A draw with no enabled unit builds nothing and pays nothing; one unit
//! on `bilinear`'s span path under a fixed environment hands that path the
//! span's colour (`bilinear::SpanOut::Env`); a single
//! NEAREST, unmipmapped, REPEAT 2D texture under MODULATE or REPLACE takes a loop of its
//! own ([`Texturing::apply`]): indices in one vectorizable pass (a
//! float-to-int floor by bit casts, a mask for the power-of-two sizes), the
//! gather of packed texels in a second, the products in a third. Measured
//! with callgrind on `bench/scenes/textured_nearest.c` (10.5 M fragments):
//! 2.94 G instructions with libm's `floorf` and a per-fragment loop, 1.21 G
//! now, of which texturing is 0.23 G; the untextured `overdraw_smooth.c`
//! takes 0.69 G.
//!
//! For `bilinear`'s span path over levels, λ becomes the quads' levels
//! (`bilinear::packed_levels`) in aligned groups of 8 quads, kept in the
//! span's planes ([`KeptLevels`]) for the other row of the quad row, which
//! has the same quads: textured_trilinear's λ went from 48 M to 41 M
//! instructions, textured_lit_mipmap's from 29 M to 27 M (their spans
//! are short: most of it is the cost of a span, not of its quads).

use glam::Vec4;

use crate::context::Context;
use crate::fragment::{Span, LANES, SPAN_MAX};
use crate::raster::triangle::Plane;
use crate::state::texture::{TextureObject, TextureState, TextureTarget, TextureUnit, MAX_TEXTURE_UNITS};
use crate::texture::bilinear::{self, SpanTexels, QUADS_MAX};
use crate::texture::env::{combine_fragment, fixed_fragment, fixed_span, AlphaOp, CombineInputs, EnvOp, RgbOp, Source};
use crate::texture::sample::{self, Filter, LevelChoice, MipFilter, Sampler, SamplerParams, Wrap};
use crate::texture::texgen::TexGenDraw;
use crate::transform::VertexTransform;
use crate::vertex::{attr, ClipVertex, SubmittedVertex};

/// The planes a primitive's attributes were interpolated from: value·(1/w)
/// of each texture coordinate and 1/w, so the texturing stage can evaluate
/// coordinates at the other pixels of a fragment's 2×2 quad. Set by the
/// triangle and line rasterizers once per primitive when the draw needs λ;
/// `valid` is false for points and pixel rectangles, whose ρ is 1 (GL 1.4
/// §3.8.8), so their λ is 0 before bias and clamps.
#[derive(Copy, Clone, Debug)]
pub struct TexPlanes {
    pub valid: bool,
    pub inv_w: Plane,
    pub coords: [Plane; 4 * MAX_TEXTURE_UNITS],
    /// Multiplies the quad's ρ²: 1 for triangles; for a segment, whose planes
    /// vary along the major axis only, (Δmajor / length)², which turns the
    /// difference per major-axis pixel into the spec's derivative along the line.
    pub rho2_scale: f32,
    /// Counts the planes set (the tag of [`KeptLevels`]' entries).
    generation: u64,
    /// The levels of the quads of the last spans.
    kept: KeptLevels,
}

impl Default for TexPlanes {
    fn default() -> Self {
        let zero = Plane { c: 0.0, dx: 0.0, dy: 0.0 };
        Self { valid: false, inv_w: zero, coords: [zero; 4 * MAX_TEXTURE_UNITS], rho2_scale: 1.0, generation: 1, kept: KeptLevels::EMPTY }
    }
}

impl TexPlanes {
    /// Takes the texture-coordinate planes out of a triangle's attribute planes.
    #[inline]
    pub fn set(&mut self, inv_w: &Plane, planes: &[Plane; attr::COUNT]) {
        self.valid = true;
        self.inv_w = *inv_w;
        self.coords.copy_from_slice(&planes[attr::TEX..attr::TEX + 4 * MAX_TEXTURE_UNITS]);
        self.rho2_scale = 1.0;
        self.next_generation();
    }

    /// A segment's planes: `coords(i)` is texture component `i`'s, and ρ² is
    /// scaled by `rho2_scale` (see the field).
    #[inline]
    pub fn set_line(&mut self, inv_w: Plane, coords: impl Fn(usize) -> Plane, rho2_scale: f32) {
        self.valid = true;
        self.inv_w = inv_w;
        self.coords = std::array::from_fn(coords);
        self.rho2_scale = rho2_scale;
        self.next_generation();
    }

    /// New planes: the kept levels are someone else's.
    #[inline]
    fn next_generation(&mut self) {
        self.generation += 1;
        if self.generation >= 1 << 35 {
            self.generation = 1;
            self.kept.tags = [0; KEPT_GROUPS];
        }
    }

    /// λ before bias and clamps when there are no planes: ρ = 1.
    const NO_PLANES_LOD: f32 = 0.0;
}

/// The texture object a unit samples in the next draw: the highest-priority
/// enabled target, if its object is complete.
fn unit_texture<'a>(state: &'a TextureState, unit: &TextureUnit) -> Option<(TextureTarget, &'a TextureObject, SamplerParams)> {
    let target = if unit.enabled_cube_map {
        TextureTarget::CubeMap
    } else if unit.enabled_3d {
        TextureTarget::Tex3D
    } else if unit.enabled_2d {
        TextureTarget::Tex2D
    } else if unit.enabled_1d {
        TextureTarget::Tex1D
    } else {
        return None;
    };
    let name = match target {
        TextureTarget::Tex1D => unit.bound_1d,
        TextureTarget::Tex2D => unit.bound_2d,
        TextureTarget::Tex3D => unit.bound_3d,
        TextureTarget::CubeMap => unit.bound_cube_map,
    };
    let object = if name == 0 { state.defaults.get(&target)? } else { state.objects.get(&name)? };
    let params = crate::texture::units::sampler_params(object, unit)?;
    Some((target, object, params))
}

/// The units the next draw textures with, in unit order.
fn enabled_units(state: &TextureState) -> impl Iterator<Item = (usize, TextureTarget, &TextureObject, SamplerParams)> {
    state.units.iter().enumerate().filter_map(move |(u, unit)| unit_texture(state, unit).map(|(t, o, p)| (u, t, o, p)))
}

/// Per-vertex texture coordinates of one draw: for each enabled unit, texgen
/// (if any) and its texture matrix.
pub struct CoordSetup {
    units: Vec<(usize, Option<TexGenDraw>)>,
    normal_mode: Option<crate::lighting::NormalMode>,
}

impl CoordSetup {
    /// `None` when no unit is enabled (and the render mode is GL_RENDER): the
    /// vertices get no texture coordinates.
    pub fn for_draw(ctx: &Context, xf: &VertexTransform) -> Option<CoordSetup> {
        let mut units: Vec<(usize, Option<TexGenDraw>)> =
            enabled_units(&ctx.texture).map(|(u, ..)| (u, TexGenDraw::new(&ctx.texture.units[u].texgen))).collect();
        // Feedback reports unit 0's coordinates whether or not it textures.
        if !ctx.render_mode_draws() && units.first().is_none_or(|(u, _)| *u != 0) {
            units.insert(0, (0, TexGenDraw::new(&ctx.texture.units[0].texgen)));
        }
        if units.is_empty() {
            return None;
        }
        let needs_normal = units.iter().any(|(_, g)| g.as_ref().is_some_and(|g| g.needs_normal));
        Some(CoordSetup { units, normal_mode: needs_normal.then(|| ctx.normal_mode(xf)) })
    }

    /// Writes the enabled units' coordinates of `v` (eye position `eye`) into `out`.
    #[inline]
    pub fn apply(&self, xf: &VertexTransform, v: &SubmittedVertex, eye: Vec4, out: &mut ClipVertex) {
        let normal = self.normal_mode.map(|m| m.apply(xf.eye_normal(v.attribs.normal.into()))).unwrap_or(glam::Vec3::Z);
        for (u, gen) in &self.units {
            let mut c = v.attribs.tex_coords[*u];
            if let Some(g) = gen {
                c = g.apply(v.position, eye, normal, c);
            }
            out.set_vec4(attr::TEX + 4 * u, xf.texture_coord(*u, c));
        }
    }
}

impl Context {
    /// Unit `u`'s coordinates of the raster position (glRasterPos): texgen
    /// applies as for a vertex; the texture matrix is applied by the caller.
    pub fn raster_pos_tex_coord(&self, u: usize, v: &SubmittedVertex, eye: Vec4) -> Vec4 {
        let c = v.attribs.tex_coords[u];
        match TexGenDraw::new(&self.texture.units[u].texgen) {
            Some(g) => {
                let xf = VertexTransform::new(self);
                let n = self.normal_mode(&xf).apply(xf.eye_normal(v.attribs.normal.into()));
                g.apply(v.position, eye, n, c)
            }
            None => c,
        }
    }
}

/// How λ is found for a unit.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
enum LodMode {
    /// One filter whatever λ: no λ computed.
    None,
    /// λ per quad; `exact`: llvmpipe's correctly rounded integer path.
    PerQuad { exact: bool },
}

/// One enabled unit of a draw.
#[derive(Clone, PartialEq)]
struct UnitStage {
    unit: usize,
    sampler: Sampler,
    env: EnvOp,
    /// Some vertex has q ≠ 1: coordinates are divided by q per fragment.
    projective: bool,
    lod: LodMode,
    /// The span path of `bilinear::bilinear_span` the unit takes, if any.
    span_path: Option<SpanPath>,
}

/// How a unit's spans go through `bilinear::bilinear_span`.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
enum SpanPath {
    /// No λ: LINEAR on the base level (power-of-two size).
    Base,
    /// λ per quad, the levels it selects (`Sampler::bilinear_levels_apply`).
    Levels { exact: bool },
}

/// The texturing of one draw. Equal texturings sample the same texels in
/// the same way: consecutive draws with equal ones share a batch
/// (`raster::bands::PendingTriangles`).
#[derive(Clone, PartialEq)]
pub struct Texturing {
    units: Vec<UnitStage>,
    /// Some combiner reads GL_PRIMARY_COLOR.
    reads_primary: bool,
    /// The one-unit NEAREST / REPEAT / 2D / MODULATE or REPLACE case.
    fast_nearest: bool,
}

impl Texturing {
    /// The texturing of the next draw over `processed` vertices, or `None`
    /// when no unit is enabled with a complete texture.
    pub fn for_draw(state: &TextureState, processed: &[ClipVertex]) -> Option<Texturing> {
        let mut units = Vec::new();
        for (u, target, object, params) in enabled_units(state) {
            let Some(sampler) = Sampler::new(target, params, &object.faces) else { continue };
            let base = object.faces[0][sampler.params.base_level].as_ref().map(|i| i.base)?;
            let env = EnvOp::resolve(&state.units[u].env, base);
            let q = attr::TEX + 4 * u + 3;
            let projective = target != TextureTarget::CubeMap && processed.iter().any(|v| v.attrs[q] != 1.0);
            let p = &sampler.params;
            let lod = if !p.needs_lod() {
                LodMode::None
            } else {
                let levels = (p.max_level - p.base_level) as f32;
                let exact = p.mip != MipFilter::Linear && p.lod_bias == 0.0 && p.min_lod <= 0.0 && p.max_lod >= levels;
                LodMode::PerQuad { exact }
            };
            let flat_2d = target == TextureTarget::Tex2D && !projective;
            let pot = |n: i32| n > 0 && n & (n - 1) == 0;
            let [w, h, _] = sampler.base_level().size();
            let span_path = match lod {
                _ if !flat_2d => None,
                LodMode::None if sampler.fixed_point && sampler.params.mag == Filter::Linear && pot(w) && pot(h) => Some(SpanPath::Base),
                LodMode::PerQuad { exact } if sampler.bilinear_levels_apply() => Some(SpanPath::Levels { exact }),
                _ => None,
            };
            units.push(UnitStage { unit: u, sampler, env, projective, lod, span_path });
        }
        if units.is_empty() {
            return None;
        }
        let reads_primary = units.iter().any(|s| match &s.env {
            EnvOp::Combine(e) => e.source_rgb.contains(&Source::PrimaryColor) || e.source_alpha.contains(&Source::PrimaryColor),
            EnvOp::Fixed { .. } => false,
        });
        let fast_nearest = units.len() == 1 && {
            let s = &units[0];
            let p = &s.sampler.params;
            s.sampler.target == TextureTarget::Tex2D
                && s.lod == LodMode::None
                && p.mag == Filter::Nearest
                && p.wrap[0] == Wrap::Repeat
                && p.wrap[1] == Wrap::Repeat
                && !s.projective
                && matches!(
                    s.env,
                    EnvOp::Fixed { rgb: RgbOp::Modulate | RgbOp::Replace, alpha: AlphaOp::Modulate | AlphaOp::Replace | AlphaOp::Keep, .. }
                )
        };
        Some(Texturing { units, reads_primary, fast_nearest })
    }

    /// The texturing of pixel rectangles and bitmaps: every fragment has the
    /// raster position's coordinates (ρ is 1, so λ is 0 before bias and clamps).
    pub fn for_raster_pos(state: &TextureState, rp: &crate::raster_pos::RasterPos) -> Option<Texturing> {
        let mut v = ClipVertex::ZERO;
        for (u, c) in rp.tex_coords.iter().enumerate() {
            v.set_vec4(attr::TEX + 4 * u, *c);
        }
        Texturing::for_draw(state, std::slice::from_ref(&v))
    }

    /// The texture-coordinate components the rasterizers interpolate per
    /// unit, and whether λ needs the triangles' planes.
    pub fn varyings(&self) -> ([u8; MAX_TEXTURE_UNITS], bool) {
        let mut tex = [0u8; MAX_TEXTURE_UNITS];
        for s in &self.units {
            tex[s.unit] = if s.projective { 4 } else { s.sampler.dims.max(if s.sampler.target == TextureTarget::CubeMap { 3 } else { 1 }) as u8 };
        }
        (tex, self.units.iter().any(|s| s.lod != LodMode::None))
    }

    /// Textures the span's primary colours.
    pub fn apply(&self, span: &mut Span) {
        if self.fast_nearest {
            return self.nearest(span);
        }
        let len = span.len;
        if let [stage] = self.units.as_slice() {
            if let (EnvOp::Fixed { rgb, alpha, color }, Some(path)) = (stage.env, stage.span_path) {
                // One unit on a span path, a fixed mode: the environment
                // applied group by group as the texels are filtered.
                return fixed_span_path(stage, span, path, (rgb, alpha, color));
            }
            if let EnvOp::Fixed { rgb, alpha, color } = stage.env {
                // One unit, a fixed mode: channel by channel over the span.
                let mut texels = [[0.0f32; SPAN_MAX]; 4];
                stage.sample_span(span, &mut texels);
                let lanes = len.div_ceil(LANES) * LANES;
                let colour = span.attrs[attr::COLOR..].first_chunk_mut::<4>().expect("four colour attributes");
                fixed_span(rgb, alpha, &color, colour, &texels, lanes);
                return;
            }
        }
        let mut texels = [[[0.0f32; SPAN_MAX]; 4]; MAX_TEXTURE_UNITS];
        for stage in &self.units {
            stage.sample_span(span, &mut texels[stage.unit]);
        }
        let texel = |u: usize, i: usize| -> [f32; 4] { std::array::from_fn(|ch| texels[u][ch][i]) };
        let primary: Option<Box<[[f32; 4]; SPAN_MAX]>> = self.reads_primary.then(|| Box::new(std::array::from_fn(|i| span.color(i))));
        for stage in &self.units {
            match &stage.env {
                EnvOp::Fixed { rgb, alpha, color } => {
                    for i in 0..len {
                        let c = fixed_fragment(*rgb, *alpha, color, span.color(i), texel(stage.unit, i));
                        span.set_color(i, c);
                    }
                }
                EnvOp::Combine(env) => {
                    for i in 0..len {
                        let all: [[f32; 4]; MAX_TEXTURE_UNITS] = std::array::from_fn(|u| texel(u, i));
                        let previous = span.color(i);
                        let inputs = CombineInputs {
                            previous,
                            primary: primary.as_ref().map_or(previous, |p| p[i]),
                            texels: &all,
                            this: stage.unit,
                        };
                        span.set_color(i, combine_fragment(env, &inputs));
                    }
                }
            }
        }
    }

    /// One 2D texture, NEAREST on one level, REPEAT, MODULATE or REPLACE, q = 1.
    fn nearest(&self, span: &mut Span) {
        let stage = &self.units[0];
        let base = attr::TEX + 4 * stage.unit;
        let (rgb, alpha) = match stage.env {
            EnvOp::Fixed { rgb, alpha, .. } => (rgb, alpha),
            EnvOp::Combine(_) => (RgbOp::Keep, AlphaOp::Keep),
        };
        let level = stage.sampler.base_level();
        let [w, h, _] = level.size();
        let (texels, row, border) = level.raw();
        // Power-of-two sizes (all of GL 1.x's): ⌊s·w⌋ mod w is a mask, and
        // equals llvmpipe's ⌊fract(s)·w⌋ exactly (s·w is exact for w = 2ᵏ).
        let pot = w & (w - 1) == 0 && h & (h - 1) == 0;
        let (wf, hf) = (w as f32, h as f32);
        let len = span.len;
        // Three passes so the first and the last vectorize: texel indices,
        // the gather, the products.
        let mut idx = [0u32; SPAN_MAX];
        if pot {
            let (sa, ta) = (&span.attrs[base], &span.attrs[base + 1]);
            for i in 0..len {
                let x = sample::floor_index(sa[i] * wf) & (w - 1);
                let y = sample::floor_index(ta[i] * hf) & (h - 1);
                idx[i] = ((y + border) as usize * row + (x + border) as usize) as u32;
            }
        } else {
            for (i, slot) in idx.iter_mut().enumerate().take(len) {
                let x = sample::wrap_nearest(Wrap::Repeat, span.attrs[base][i], w);
                let y = sample::wrap_nearest(Wrap::Repeat, span.attrs[base + 1][i], h);
                *slot = ((y + border) as usize * row + (x + border) as usize) as u32;
            }
        }
        let mut packed = [0u32; SPAN_MAX];
        for i in 0..len {
            packed[i] = u32::from_le_bytes(texels.get(idx[i] as usize).copied().unwrap_or([0; 4]));
        }
        const INV: f32 = 1.0 / 255.0;
        for ch in 0..4 {
            let (modulate, replace) = if ch < 3 {
                (rgb == RgbOp::Modulate, rgb == RgbOp::Replace)
            } else {
                (alpha == AlphaOp::Modulate, alpha == AlphaOp::Replace)
            };
            let c = &mut span.attrs[attr::COLOR + ch];
            let shift = 8 * ch as u32;
            if modulate {
                for i in 0..len {
                    c[i] *= ((packed[i] >> shift) & 0xff) as i32 as f32 * INV;
                }
            } else if replace {
                for i in 0..len {
                    c[i] = ((packed[i] >> shift) & 0xff) as i32 as f32 * INV;
                }
            }
        }
    }
}

impl UnitStage {
    /// The unit's coordinates of fragment `i` (divided by q when projective).
    #[inline(always)]
    fn coords(&self, span: &Span, i: usize) -> [f32; 4] {
        let base = attr::TEX + 4 * self.unit;
        let a = &span.attrs;
        let (s, t, r, q) = (a[base][i], a[base + 1][i], a[base + 2][i], a[base + 3][i]);
        if self.projective {
            let inv = 1.0 / q;
            [s * inv, t * inv, r * inv, 1.0]
        } else {
            [s, t, r, q]
        }
    }

    /// The unit's coordinates at pixel (x, y) from the primitive's planes.
    #[inline]
    fn coords_at(&self, planes: &TexPlanes, x: f64, y: f64) -> [f32; 3] {
        let (px, py) = (x + 0.5, y + 0.5);
        let w = 1.0 / planes.inv_w.at(px, py);
        let p = &planes.coords[4 * self.unit..4 * self.unit + 4];
        let v: [f64; 4] = std::array::from_fn(|k| p[k].at(px, py) * w);
        if self.projective {
            let inv = 1.0 / v[3];
            [(v[0] * inv) as f32, (v[1] * inv) as f32, (v[2] * inv) as f32]
        } else {
            [v[0] as f32, v[1] as f32, v[2] as f32]
        }
    }

    /// λ (after bias and clamps) of the 2×2 quad that holds pixel (x, y).
    /// The quad's upper row (y odd in GL's y-up window) is llvmpipe's first
    /// row: differences are right − left there and lower − upper on the left.
    fn quad_lod(&self, planes: &TexPlanes, x: usize, y: usize, exact: bool) -> f32 {
        if !planes.valid {
            return sample::adjust_lod(&self.sampler.params, TexPlanes::NO_PLANES_LOD);
        }
        let qx = (x & !1) as f64;
        let qy = (y & !1) as f64;
        let tl = self.coords_at(planes, qx, qy + 1.0);
        let tr = self.coords_at(planes, qx + 1.0, qy + 1.0);
        let bl = self.coords_at(planes, qx, qy);
        let s = &self.sampler;
        let (tl, tr, bl) = if s.target == TextureTarget::CubeMap {
            let (face, a) = sample::cube_face(tl);
            let on_face = |c: [f32; 3]| sample::cube_face_coords(face, c);
            ([a[0], a[1], 0.0], on_face(tr), on_face(bl))
        } else {
            (tl, tr, bl)
        };
        let dx = [tr[0] - tl[0], tr[1] - tl[1], tr[2] - tl[2]];
        let dy = [bl[0] - tl[0], bl[1] - tl[1], bl[2] - tl[2]];
        let rho2 = sample::rho2(dx, dy, s.base_size, s.dims) * planes.rho2_scale;
        sample::adjust_lod(&s.params, sample::lod_from_rho2(rho2, exact))
    }

    /// The levels of the 2×2 quads of the span at (x, y) of `len`
    /// fragments for `path` (none for the base level alone): those of its
    /// groups of quads that the spans before left in `planes`
    /// ([`KeptLevels`]), the others made and kept; read where they are
    /// kept, or copied into `buf` when they wrap around.
    /// `make` is [`make_levels`] or, in a multiversioned caller, its body.
    #[inline(always)]
    fn span_levels_with<'a>(
        &self,
        planes: &'a mut TexPlanes,
        (x, y, len): (usize, usize, usize),
        path: SpanPath,
        buf: &'a mut LevelBuf,
        make: impl Fn(&UnitStage, &mut TexPlanes, (usize, usize), Option<u64>, usize, bool, &mut LevelBuf),
    ) -> Option<bilinear::QuadLevels<'a>> {
        let SpanPath::Levels { exact } = path else { return None };
        let first_quad = x >> 1;
        let quads = (((x + len.max(1) - 1) >> 1) - first_quad + 1).min(QUADS_MAX);
        let phase = x & 1;
        let (g0, g1) = (first_quad / LANES, (first_quad + quads - 1) / LANES);
        if !planes.valid {
            let lambda = [sample::adjust_lod(&self.sampler.params, TexPlanes::NO_PLANES_LOD); QUADS_MAX];
            bilinear::packed_levels(&self.sampler.params, &lambda, buf.as_flattened_mut());
            return Some(bilinear::QuadLevels { quad: span_quads(buf.as_flattened(), 0), phase });
        }
        let Some(tag) = KeptLevels::tag(planes.generation, y >> 1, self.unit) else {
            make(self, planes, (g0, g1), None, y, exact, buf);
            return Some(bilinear::QuadLevels { quad: span_quads(buf.as_flattened(), first_quad % LANES), phase });
        };
        make(self, planes, (g0, g1), Some(tag), y, exact, buf);
        let s0 = g0 % KEPT_GROUPS;
        if s0 + ROW_GROUPS <= KEPT_GROUPS {
            // In order in the ring, and the next groups after them (read
            // by lanes past the span's end) too.
            return Some(bilinear::QuadLevels { quad: span_quads(planes.kept.levels.as_flattened(), s0 * LANES + first_quad % LANES), phase });
        }
        for (i, g) in (g0..=g1).enumerate() {
            buf[i] = planes.kept.levels[g % KEPT_GROUPS];
        }
        Some(bilinear::QuadLevels { quad: span_quads(buf.as_flattened(), first_quad % LANES), phase })
    }

    /// [`UnitStage::span_levels_with`] through [`make_levels`].
    fn span_levels<'a>(&self, planes: &'a mut TexPlanes, at: (usize, usize, usize), path: SpanPath, buf: &'a mut LevelBuf) -> Option<bilinear::QuadLevels<'a>> {
        self.span_levels_with(planes, at, path, buf, make_levels)
    }

    /// The filtered texels of the span's fragments.
    fn sample_span(&self, span: &mut Span, out: &mut SpanTexels) {
        let cube = self.sampler.target == TextureTarget::CubeMap;
        let base = attr::TEX + 4 * self.unit;
        let len = span.len;
        if let Some(path) = self.span_path {
            let mut buf = [[0u32; LANES]; ROW_GROUPS + 1];
            let levels = self.span_levels(&mut span.tex_planes, (span.x, span.y, len), path, &mut buf);
            return bilinear::bilinear_span(&self.sampler, &span.attrs[base], &span.attrs[base + 1], len, levels, bilinear::SpanOut::Texels(out));
        }
        let mut choice = LevelChoice::Magnify;
        let mut quad = usize::MAX;
        for i in 0..len.min(SPAN_MAX) {
            if let LodMode::PerQuad { exact } = self.lod {
                let x = span.x + i;
                if x >> 1 != quad {
                    quad = x >> 1;
                    let lambda = self.quad_lod(&span.tex_planes, x, span.y, exact);
                    choice = sample::choose_levels(&self.sampler.params, lambda);
                }
            }
            let c = self.coords(span, i);
            let texel = if cube {
                let (face, st) = sample::cube_face([c[0], c[1], c[2]]);
                self.sampler.sample(face, [st[0], st[1], 0.0], choice)
            } else {
                self.sampler.sample(0, [c[0], c[1], c[2]], choice)
            };
            for (plane, v) in out.iter_mut().zip(texel) {
                plane[i] = v;
            }
        }
    }
}

/// The most groups of [`LANES`] quads a span's quads (at most
/// [`QUADS_MAX`]) fall in.
const ROW_GROUPS: usize = (QUADS_MAX + LANES - 1).div_ceil(LANES);

/// The [`QUADS_MAX`] levels of `levels` from `start`, which has them.
#[inline]
fn span_quads(levels: &[u32], start: usize) -> &[u32; QUADS_MAX] {
    levels[start..].first_chunk().expect("a span's quads")
}

/// The most quads made at once: [`ROW_GROUPS`] groups.
const ROW_QUADS: usize = ROW_GROUPS * LANES;

/// Where a span's levels are copied when [`KeptLevels`] does not hold them
/// in order: its groups, and one more (lanes past the span's end read it).
type LevelBuf = [[u32; LANES]; ROW_GROUPS + 1];

/// Groups of [`LANES`] quads [`KeptLevels`] holds: a row of 64·16 pixels.
const KEPT_GROUPS: usize = 64;

/// The levels of the quads of the last spans, by aligned group of
/// [`LANES`] quads (quads 8g .. 8g + 8 of one quad row, in entry g mod
/// [`KEPT_GROUPS`]): the spans of a triangle come row by row, and the two
/// rows of a quad row have the same quads, so the second row's spans find
/// their quads' levels here (the same numbers: the same planes, quads and
/// unit). An entry's tag names its planes (a count [`TexPlanes::set`]
/// advances), quad row and unit; 0 is no entry.
#[derive(Copy, Clone, Debug)]
pub struct KeptLevels {
    tags: [u64; KEPT_GROUPS],
    levels: [[u32; LANES]; KEPT_GROUPS],
}

impl KeptLevels {
    const EMPTY: KeptLevels = KeptLevels { tags: [0; KEPT_GROUPS], levels: [[0; LANES]; KEPT_GROUPS] };

    /// The tag of quad row `row`'s entries for `unit` under planes
    /// `generation` (≥ 1, below 2³⁵), or none for rows past 2²⁴.
    #[inline]
    fn tag(generation: u64, row: usize, unit: usize) -> Option<u64> {
        (row < 1 << 24).then_some(generation << 28 | (row as u64) << 4 | unit as u64)
    }
}

/// [`quad_lods_2d_into`] as a returned array (tests).
#[cfg(test)]
fn quad_lods_2d(stage: &UnitStage, planes: &TexPlanes, first_quad: usize, groups: usize, y: usize, exact: bool) -> [f32; ROW_QUADS] {
    let mut lod = [0.0f32; ROW_QUADS];
    quad_lods_2d_into(stage, planes, first_quad, groups, y, exact, &mut lod);
    lod
}

/// λ ([`UnitStage::quad_lod`]) of a 2D texture with q = 1 for the
/// `groups` × [`LANES`] quads `first_quad ..` (quad q holds pixels 2q and
/// 2q + 1) on row `y` (at most [`ROW_GROUPS`] groups), into the first
/// `groups` × [`LANES`] entries of `lod` (each λ over its quad's ρ²: no
/// second array to zero, no copy of a result), the planes valid: only s
/// and t are evaluated at the corners (r and q do not enter ρ), in passes
/// over the quads so the f64 plane evaluations vectorize (AVX2 too); the
/// same numbers as [`UnitStage::quad_lod`].
#[inline(always)]
fn quad_lods_2d_into(stage: &UnitStage, planes: &TexPlanes, first_quad: usize, groups: usize, y: usize, exact: bool, lod: &mut [f32; ROW_QUADS]) {
    let n = groups.min(ROW_GROUPS) * LANES;
    let p = &planes.coords[4 * stage.unit..4 * stage.unit + 2];
    let qy = (y & !1) as f64;
    // Corners: top left (qx, qy + 1), top right (qx + 1, qy + 1), bottom left (qx, qy).
    let (upper, lower) = (qy + 1.0 + 0.5, qy + 0.5);
    // Pixel x of quad q's left column: 2·(first_quad + q), an integer
    // summed exactly in f64 (usize → f64 conversions do not vectorize). A
    // static: a const array was copied to the stack on every call.
    static STEPS: [f64; ROW_QUADS] = {
        let mut s = [0.0; ROW_QUADS];
        let mut q = 0;
        while q < ROW_QUADS {
            s[q] = (2 * q) as f64;
            q += 1;
        }
        s
    };
    let left = (2 * first_quad) as f64;
    let size = stage.sampler.base_size;
    let at = |px: f64, py: f64| {
        let w = 1.0 / planes.inv_w.at(px, py);
        ((p[0].at(px, py) * w) as f32, (p[1].at(px, py) * w) as f32)
    };
    // All three corners in one loop body.
    for (r, &step) in lod[..n].iter_mut().zip(&STEPS) {
        let x = left + step;
        let tl = at(x + 0.0 + 0.5, upper);
        let tr = at(x + 1.0 + 0.5, upper);
        let bl = at(x + 0.0 + 0.5, lower);
        let (sx, tx) = ((tr.0 - tl.0) * size[0], (tr.1 - tl.1) * size[1]);
        let (sy, ty) = ((bl.0 - tl.0) * size[0], (bl.1 - tl.1) * size[1]);
        *r = (sx * sx + tx * tx).max(sy * sy + ty * ty) * planes.rho2_scale;
    }
    // The parameters copied to a local: the form the loop vectorizer
    // takes. The two log2s in loops of their own (in one, the libm call
    // ran for every quad whichever was asked for).
    let params = stage.sampler.params;
    if exact {
        for l in lod[..n].iter_mut() {
            *l = sample::adjust_lod(&params, sample::lod_from_rho2(*l, true));
        }
    } else {
        for l in lod[..n].iter_mut() {
            *l = sample::adjust_lod(&params, sample::lod_from_rho2(*l, false));
        }
    }
}

/// Makes the levels ([`bilinear::packed_levels`] of [`quad_lods_2d_into`]) of
/// the groups `g0 ..= g1` (at most [`ROW_GROUPS`]) of the quad row of `y`
/// that `planes` does not keep under `tag`, and keeps them; or makes them
/// all into `out` without `tag`.
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
fn make_levels(stage: &UnitStage, planes: &mut TexPlanes, groups: (usize, usize), tag: Option<u64>, y: usize, exact: bool, out: &mut LevelBuf) {
    make_levels_body(stage, planes, groups, tag, y, exact, out)
}

/// [`make_levels`]' body, for multiversioned callers ([`fixed_span_path`]).
#[inline(always)]
fn make_levels_body(stage: &UnitStage, planes: &mut TexPlanes, (g0, g1): (usize, usize), tag: Option<u64>, y: usize, exact: bool, out: &mut LevelBuf) {
    // The first and last groups not kept.
    let (mut lo, mut hi) = (g0, g1);
    if let Some(tag) = tag {
        (lo, hi) = (usize::MAX, 0);
        for g in g0..=g1 {
            if planes.kept.tags[g % KEPT_GROUPS] != tag {
                (lo, hi) = (lo.min(g), g);
            }
        }
        if lo > hi {
            return;
        }
    }
    let groups = (hi - lo + 1).min(ROW_GROUPS);
    let mut lambda = [0.0f32; ROW_QUADS];
    quad_lods_2d_into(stage, planes, lo * LANES, groups, y, exact, &mut lambda);
    let made = &mut out[..groups];
    bilinear::packed_levels(&stage.sampler.params, &lambda[..groups * LANES], made.as_flattened_mut());
    if let Some(tag) = tag {
        for (g, levels) in (lo..).zip(made.iter()) {
            planes.kept.tags[g % KEPT_GROUPS] = tag;
            planes.kept.levels[g % KEPT_GROUPS] = *levels;
        }
    }
}

/// One unit on a span path of `bilinear` under a fixed environment (`env`:
/// RGB and alpha operations, constant colour): the span's levels
/// ([`UnitStage::span_levels_with`]), then its texels filtered and put
/// through the environment group by group. One function for the AVX2
/// clone to hold all of it: called apart (the levels, then the filter, each
/// behind its own dispatch), the two cost about 90 instructions a span more.
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
fn fixed_span_path(stage: &UnitStage, span: &mut Span, path: SpanPath, (rgb, alpha, cc): (RgbOp, AlphaOp, [f32; 4])) {
    let mut buf = [[0u32; LANES]; ROW_GROUPS + 1];
    let (x, y, len) = (span.x, span.y, span.len);
    // A closure, so the body is compiled with this clone's features (a
    // function item passed here went through a call shim without them).
    let levels = stage.span_levels_with(
        &mut span.tex_planes,
        (x, y, len),
        path,
        &mut buf,
        #[inline(always)]
        |st: &UnitStage, p: &mut TexPlanes, g, tag, y, exact, out: &mut LevelBuf| make_levels_body(st, p, g, tag, y, exact, out),
    );
    let base = attr::TEX + 4 * stage.unit;
    let (head, coords) = span.attrs.split_at_mut(base);
    let colour = head[attr::COLOR..].first_chunk_mut::<4>().expect("four colour attributes");
    let out = bilinear::SpanOut::Env { rgb, alpha, cc, color: colour };
    bilinear::filter_span(&stage.sampler, bilinear::target_gather!(), &coords[0], &coords[1], len, levels, out)
}

/// The texture and the state of unit `u`, for tests and queries.
pub fn is_unit_textured(state: &TextureState, u: usize) -> bool {
    enabled_units(state).any(|(unit, ..)| unit == u)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::{BaseFormat, TexImage};

    #[test]
    fn planes_give_the_quad_differences() {
        // s = x/8, t = y/4 over the window, w = 1: ρ = max(8/8, 8/4)·... with a
        // 8×8 texture, ∂s/∂x·8 = 1, ∂t/∂y·8 = 2 → λ = 1.
        let img = TexImage::new(8, 8, 1, 0, 0, BaseFormat::Rgba, vec![[0; 4]; 64]);
        let faces = vec![vec![Some(img)]];
        let params = SamplerParams { min: Filter::Nearest, mip: MipFilter::Nearest, mag: Filter::Nearest, max_level: 0, ..SamplerParams::default() };
        let sampler = Sampler::new(TextureTarget::Tex2D, params, &faces).unwrap();
        let stage = UnitStage { unit: 1, sampler, env: EnvOp::Combine(Default::default()), projective: false, lod: LodMode::PerQuad { exact: true }, span_path: None };
        let mut planes = TexPlanes::default();
        planes.valid = true;
        planes.inv_w = Plane { c: 1.0, dx: 0.0, dy: 0.0 };
        planes.coords[4] = Plane { c: 0.0, dx: 1.0 / 8.0, dy: 0.0 };
        planes.coords[5] = Plane { c: 0.0, dx: 0.0, dy: 1.0 / 4.0 };
        planes.coords[7] = Plane { c: 1.0, dx: 0.0, dy: 0.0 };
        let lambda = stage.quad_lod(&planes, 5, 7, true);
        assert!((lambda - 1.0).abs() < 1e-6, "{lambda}");
        // The s, t-only λ of 2D textures is the same number, perspective included.
        for k in 0..200 {
            let f = |i: u32| ((k * 7919 + i * 104_729) % 1000) as f64 / 1000.0 - 0.5;
            planes.inv_w = Plane { c: 1.0 + f(1), dx: f(2) * 0.01, dy: f(3) * 0.01 };
            planes.coords[4] = Plane { c: f(4) * 9.0, dx: f(5), dy: f(6) * 0.3 };
            planes.coords[5] = Plane { c: f(7), dx: f(8) * 0.2, dy: f(9) * 2.0 };
            planes.coords[6] = Plane { c: f(10), dx: f(11), dy: f(12) };
            let (x, y) = (k as usize % 37, k as usize % 23);
            for exact in [true, false] {
                let lambdas = quad_lods_2d(&stage, &planes, x >> 1, ROW_GROUPS, y, exact);
                for (q, lambda) in lambdas.iter().enumerate() {
                    assert_eq!(lambda.to_bits(), stage.quad_lod(&planes, x + 2 * q, y, exact).to_bits());
                }
            }
        }
        // A segment: ρ is the texel rate along it (GL 1.4 §3.8.8), not per
        // major-axis pixel. s runs over 48 texels (6 of the 8) along a line
        // 30 to the right and 40 up (length 50): ρ = 48/50.
        let vertex = |x: f32, y: f32, s: f32| {
            let mut attrs = [0.0; attr::COUNT];
            attrs[attr::TEX + 4] = s;
            attrs[attr::TEX + 7] = 1.0;
            crate::raster::WindowVertex { x, y, z: 0.5, inv_w: 1.0, attrs, edge_flag: true }
        };
        let mut line = TexPlanes::default();
        crate::raster::line::lod_planes(&vertex(10.0, 20.0, 0.0), &vertex(40.0, 60.0, 6.0), &mut line);
        let lambda = stage.quad_lod(&line, 20, 33, true);
        assert!((lambda - (48.0f32 / 50.0).log2()).abs() < 1e-5, "{lambda}");
        // A segment of no length has no planes.
        let mut point_like = TexPlanes::default();
        crate::raster::line::lod_planes(&vertex(10.0, 20.0, 0.0), &vertex(10.0, 20.0, 6.0), &mut point_like);
        assert!(!point_like.valid);
        // Without planes (points, pixel rectangles) ρ is 1: λ = 0.
        planes.valid = false;
        assert_eq!(stage.quad_lod(&planes, 5, 7, true), 0.0);
    }

    #[test]
    fn kept_levels_are_the_ones_made_afresh() {
        // A 64 × 64 texture with all its levels, MIPMAP_LINEAR; a floor in
        // perspective, so λ changes along and across the rows.
        let mut levels = vec![];
        let mut n = 64;
        while n >= 1 {
            levels.push(Some(TexImage::new(n, n, 1, 0, 0, BaseFormat::Rgba, vec![[n as u8; 4]; n * n])));
            n /= 2;
        }
        let faces = vec![levels];
        let params = SamplerParams { min: Filter::Linear, mip: MipFilter::Linear, mag: Filter::Linear, ..SamplerParams::default() };
        let sampler = Sampler::new(TextureTarget::Tex2D, params, &faces).unwrap();
        let path = SpanPath::Levels { exact: false };
        let stage = UnitStage { unit: 0, sampler, env: EnvOp::Combine(Default::default()), projective: false, lod: LodMode::PerQuad { exact: false }, span_path: Some(path) };
        let zero = Plane { c: 0.0, dx: 0.0, dy: 0.0 };
        let mut by_attr = [zero; attr::COUNT];
        by_attr[attr::TEX] = Plane { c: 0.1, dx: 0.03, dy: 0.004 };
        by_attr[attr::TEX + 1] = Plane { c: 0.2, dx: 0.002, dy: 0.06 };
        let mut span = Span::new();
        let mut seen = std::collections::HashSet::new();
        let mut reused = 0;
        for triangle in 0..3 {
            let inv_w = Plane { c: 1.0, dx: 0.01 * triangle as f64, dy: 0.04 };
            span.tex_planes.set(&inv_w, &by_attr);
            // Spans that grow, shrink and move from row to row.
            let shapes: [fn(usize) -> (usize, usize); 4] = [|y| (5 + y % 3, 7 + y % 5), |y| (20 - y / 4, 40 + y), |_| (0, 64), |_| (61, 1)];
            for shape in shapes {
                for y in 3..40 {
                    let (x, len) = shape(y);
                    (span.x, span.y, span.len) = (x, y, len);
                    let before = span.tex_planes.kept.tags;
                    let mut buf = [[0u32; LANES]; ROW_GROUPS + 1];
                    let planes = span.tex_planes;
                    let kept = stage.span_levels(&mut span.tex_planes, (x, y, len), path, &mut buf).unwrap();
                    let quads = (((x + len - 1) >> 1) - (x >> 1) + 1).min(QUADS_MAX);
                    let mut fresh = [0u32; ROW_QUADS];
                    let lambda = quad_lods_2d(&stage, &planes, x >> 1, ROW_GROUPS, y, false);
                    bilinear::packed_levels(&stage.sampler.params, &lambda, &mut fresh);
                    assert_eq!(kept.quad[..quads], fresh[..quads], "triangle {triangle} y {y} x {x} len {len}");
                    reused += (before == span.tex_planes.kept.tags) as usize;
                    seen.extend(fresh);
                }
            }
        }
        // Most odd rows found their quads.
        assert!(reused > 3 * 4 * 12, "{reused}");
        // Two levels and weights, more than a few of them.
        assert!(seen.len() > 100 && seen.iter().any(|l| l & 0xff == 3 && l >> 8 & 0xff == 4), "{seen:?}");
        // Without planes (points, pixel rectangles) ρ is 1: λ = 0, magnification.
        span.tex_planes.valid = false;
        let mut buf = [[1u32; LANES]; ROW_GROUPS + 1];
        assert!(stage.span_levels(&mut span.tex_planes, (5, 6, 64), path, &mut buf).unwrap().quad[..33].iter().all(|&l| l == 0));
    }
}
