//! Primitive setup: from assembled primitives to the rasterizers.
//!
//! In: points, lines and triangles by index into the draw's [`ClipVertex`]es
//! (from `primitive`). Out: calls on the rasterizers with window-space
//! vertices. On the way: flat shading (the provoking vertex's colours go to
//! every vertex), clipping (only for primitives whose outcodes need it), the
//! perspective divide and viewport, facing and culling, the choice of front or
//! back colour, and glPolygonMode.
//!
//! Also the commands that set this stage's state (glCullFace, glPolygonMode...).
//!
//! Out, for draws rasterized on other threads: a [`TriangleList`] of packed
//! vertices (the projection writes them straight into it).
//!
//! Vertices inside the clip volume are projected once per draw, not once per
//! triangle that uses them; a filled triangle that needs no clipping goes to
//! the rasterizer without copying its vertices (unless flat shading or a back
//! face's colours need the copy: back-colour copies are made once per vertex
//! and shared by its back faces; recorded back faces need none, their lists
//! keep the back colours as well). What a triangle of either facing becomes
//! (culled, drawn, drawn with back colours, flat) is decided once per draw
//! (`FaceAction`), and only the unclipped filled case is inlined. In the tiny-triangles benchmark this took
//! setup from about 1400 to about 500 instructions a triangle (callgrind).
//! The projection pass runs the perspective divide and viewport in vector
//! lanes (`transform::WindowTransform`) and copies a constant attribute
//! prefix inline: ~120 → ~85 instructions a vertex.

use glam::Vec4;

use crate::clip::ClipPlanes;
use crate::context::Context;
use crate::enums::{Face, FrontFace, PolygonMode, ShadeModel};
use crate::error::{GlError, GlResult};
use crate::primitive::PrimitiveSink;
use crate::raster::{line, point, triangle, RasterTarget, WindowVertex};
use crate::state::{Viewport, MAX_LINE_WIDTH, MAX_POINT_SIZE};
use crate::transform::WindowTransform;
use crate::vertex::{attr, ClipVertex};

/// The state of this stage for one draw, read once from the context.
#[derive(Clone, Debug)]
pub struct SetupState {
    pub viewport: Viewport,
    pub depth_range: (f64, f64),
    pub planes: ClipPlanes,
    pub flat: bool,
    /// Faces culled: (front, back).
    pub cull: (bool, bool),
    pub front_face: FrontFace,
    pub polygon_mode: (PolygonMode, PolygonMode),
    pub two_sided: bool,
    /// The derived point size when it is the same for every vertex (point
    /// parameters without distance attenuation), else see `point_attenuation`.
    pub point_size: f32,
    pub point_attenuation: Option<PointAttenuation>,
    pub line_width: f32,
    /// glPolygonOffset and which polygon modes it applies to.
    pub offset: triangle::PolygonOffset,
    /// GL_LINE_STIPPLE on: (factor, pattern).
    pub line_stipple: Option<(i32, u16)>,
    /// The stipple counter restarts at every line (GL_LINES, polygon edges),
    /// not only at the start of the draw (strips and loops).
    pub stipple_restarts_per_line: bool,
    /// GL_POINT_SMOOTH and GL_LINE_SMOOTH: which rasterizer variant the draw uses.
    pub point_smooth: bool,
    pub line_smooth: bool,
    /// Some face is drawn as points.
    pub point_mode: bool,
    /// Unclipped triangles may take the copy-free path (both faces filled,
    /// no fill offset): decided here, once per draw. Only then are vertices
    /// projected ahead (`Setup::new`); the draw clears it when its mode
    /// makes no triangles (points and lines project their own).
    pub copy_free_fill: bool,
    /// The part of the attribute array the rasterizers read, for the copies
    /// into projected vertices (the draw narrows it from `All`).
    pub live_attrs: LiveAttrs,
    /// What a recorded draw's triangle list keeps of each vertex (the draw
    /// narrows it from `ALL`).
    pub packed_layout: PackedLayout,
}

/// How much of a vertex's attribute array (`vertex::attr`) a draw's
/// rasterizers read: the front and back colours and fog; those and the
/// texture coordinates; or everything (per-fragment lighting). Copying
/// only that into the projected vertices saves a 156-byte memcpy call a
/// vertex in the common draws; the slots left out are never read.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum LiveAttrs {
    Colours,
    Textures,
    All,
}

impl LiveAttrs {
    /// What the rasterizers of a draw with `varyings` read (the back
    /// colours, which setup moves to the front slots, included).
    pub fn for_varyings(varyings: &crate::raster::Varyings) -> LiveAttrs {
        if varyings.phong {
            LiveAttrs::All
        } else if varyings.tex.iter().any(|&n| n > 0) {
            LiveAttrs::Textures
        } else {
            LiveAttrs::Colours
        }
    }
}

/// Ends of the [`LiveAttrs`] prefixes.
const COLOURS_END: usize = attr::FOG + 1;
const TEXTURES_END: usize = attr::NORMAL;

impl SetupState {
    pub fn new(ctx: &Context) -> Self {
        use crate::enums::Capability;
        let r = &ctx.raster;
        let cull_on = ctx.enabled.contains(Capability::CullFace);
        let cull = match (cull_on, r.cull_face) {
            (false, _) => (false, false),
            (true, Face::Front) => (true, false),
            (true, Face::Back) => (false, true),
            (true, Face::FrontAndBack) => (true, true),
        };
        let fill_only = (r.polygon_mode_front, r.polygon_mode_back) == (PolygonMode::Fill, PolygonMode::Fill);
        let mut state = Self {
            viewport: ctx.transform.viewport,
            depth_range: ctx.transform.depth_range,
            planes: ClipPlanes { user: ctx.enabled_clip_planes() },
            flat: r.shade_model == ShadeModel::Flat,
            cull,
            front_face: r.front_face,
            polygon_mode: (r.polygon_mode_front, r.polygon_mode_back),
            two_sided: ctx.two_sided_lighting(),
            point_size: PointAttenuation::clamp(r.point_size, r.point_size_min, r.point_size_max),
            point_attenuation: (r.point_attenuation != [1.0, 0.0, 0.0]).then_some(PointAttenuation {
                size: r.point_size,
                abc: r.point_attenuation,
                min: r.point_size_min,
                max: r.point_size_max,
            }),
            line_width: r.line_width.min(MAX_LINE_WIDTH),
            offset: triangle::PolygonOffset::for_draw(ctx),
            line_stipple: ctx.enabled.contains(Capability::LineStipple).then_some(r.line_stipple),
            stipple_restarts_per_line: true,
            point_smooth: ctx.enabled.contains(Capability::PointSmooth),
            line_smooth: ctx.enabled.contains(Capability::LineSmooth),
            point_mode: r.polygon_mode_front == PolygonMode::Point || r.polygon_mode_back == PolygonMode::Point,
            copy_free_fill: false,
            live_attrs: LiveAttrs::All,
            packed_layout: PackedLayout::ALL,
        };
        state.copy_free_fill = fill_only && !state.offset.fill;
        state
    }
}

/// Distance attenuation of point sizes (GL 1.4 §3.3), decided once per draw:
/// the derived size of a point at eye distance d is
/// size / √|a + b·d + c·d²| clamped to [min, max]. As Mesa (measured with
/// c-test primitives/point_parameters): d = |z_eye|, the square root of the
/// absolute value (TGSI's RSQ), ∞ (a zero denominator) becomes max; no alpha
/// fade, which the spec asks for only with multisampling.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct PointAttenuation {
    /// glPointSize.
    pub size: f32,
    pub abc: [f32; 3],
    pub min: f32,
    pub max: f32,
}

impl PointAttenuation {
    #[inline]
    fn clamp(size: f32, min: f32, max: f32) -> f32 {
        let s = if size.is_nan() { min } else { size };
        s.max(min).min(max).min(MAX_POINT_SIZE)
    }

    /// The derived size of a point at eye position `eye`.
    #[inline]
    pub fn size(&self, eye: glam::Vec4) -> f32 {
        let d = eye.z.abs();
        let [a, b, c] = self.abc;
        Self::clamp(self.size / (a + b * d + c * d * d).abs().sqrt(), self.min, self.max)
    }
}

/// The colour attributes flat shading copies from the provoking vertex.
const FLAT_ATTRS: std::ops::Range<usize> = attr::COLOR..attr::FOG;

/// Where setup sends what it makes: straight to a rasterizer, or into a
/// [`TriangleList`] that threads rasterize afterwards (`raster/bands.rs`).
pub enum SetupOutput<'t, 'fb> {
    Raster(&'t mut RasterTarget<'fb>),
    /// Only for draws that make nothing but filled triangles (no points or
    /// lines, no unfilled polygon mode): points and lines are dropped here.
    Record(&'t mut TriangleList),
}

impl SetupOutput<'_, '_> {
    /// A filled triangle: rasterized, or copied into the list.
    fn triangle(&mut self, v: [&WindowVertex; 3]) {
        match self {
            SetupOutput::Raster(target) => triangle::rasterize(target, v),
            SetupOutput::Record(list) => {
                let tri = v.map(|w| list.add_made(w));
                list.tris.push(tri);
                list.area += 0.5 * signed_area2(v.map(|w| [w.x, w.y])).abs();
            }
        }
    }
}

/// Twice the signed area of a window-space triangle (y up: positive when
/// counter-clockwise).
#[inline]
fn signed_area2([a, b, c]: [[f32; 2]; 3]) -> f64 {
    [(a, b), (b, c), (c, a)].iter().map(|(p, q)| p[0] as f64 * q[1] as f64 - q[0] as f64 * p[1] as f64).sum()
}

/// Calls `$with!(R, S, B)` with the run count, stride and back chunks
/// (`PackedLayout::back_code`) of `$list`'s layout where they are those of
/// a common layout (`for_varyings`: colour first, then the secondary colour
/// if kept; `with_back` appends the back colours), so that unpacking runs
/// on constants; 0s for any other layout.
macro_rules! for_each_layout {
    ($list:expr, $with:ident) => {{
        let layout = &$list.layout;
        const C1: u32 = PackedLayout::back_code([2]);
        const C2F: u32 = PackedLayout::back_code([3, 2]);
        const C2S: u32 = PackedLayout::back_code([3, 4]);
        const C3F: u32 = PackedLayout::back_code([4, 2, 3]);
        const C3S: u32 = PackedLayout::back_code([4, 5, 3]);
        match (layout.runs, layout.extra) {
            (1, 0) => $with!(1, 2, 0),
            (2, 0) => $with!(2, 3, 0),
            (3, 0) => $with!(3, 4, 0),
            (1, 1) if layout.has_back_code(C1) => $with!(1, 3, C1),
            (2, 1) if layout.has_back_code(C2F) => $with!(2, 4, C2F),
            (2, 2) if layout.has_back_code(C2S) => $with!(2, 5, C2S),
            (3, 1) if layout.has_back_code(C3F) => $with!(3, 5, C3F),
            (3, 2) if layout.has_back_code(C3S) => $with!(3, 6, C3S),
            _ => $with!(0, 0, 0),
        }
    }};
}

/// The filled triangles of one draw, in order, as setup made them: the draw's
/// projected vertices by index (the common, copy-free case) and the vertices
/// setup had to make (clipped, flat-shaded, offset) by index among the made
/// ones, marked with [`TriangleList::MADE`]. A smooth back face of a
/// two-sided draw is its projected vertices with [`TriangleList::BACK`] on
/// its first index: it unpacks their back colours into the front slots.
///
/// A list is made on the calling thread and rasterized on others, so what
/// crosses between cores is kept small: vertices are packed as setup
/// projects or makes them, with only the attributes the draw's rasterizers
/// read ([`PackedLayout`]: 32 bytes a vertex for a smooth, untextured draw
/// instead of a 180-byte `WindowVertex`; two-sided draws keep the back
/// colours too), and unpacked one triangle at a time where they are
/// rasterized.
#[derive(Default)]
pub struct TriangleList {
    pub tris: Vec<[u32; 3]>,
    /// Per vertex, `layout.stride()` chunks: x, y, z, 1/w, then the
    /// layout's attribute chunks; the projected vertices first (by draw
    /// index; those outside the clip volume hold zeros), then the made ones
    /// from `made_base` on (`add_made`).
    packed: Vec<[f32; 4]>,
    layout: PackedLayout,
    made_base: u32,
    /// The triangles' summed area in pixels (before scissor and depth test):
    /// what rasterizing them on several threads has to pay for.
    pub area: f64,
}

/// Which attributes a triangle list keeps per vertex: runs of four floats of
/// the attribute array, each starting at one of `starts` (a run may reach
/// past the attribute it is for: the extra floats are the vertex's own and
/// unpack into their own slots). The first `runs` are what a triangle
/// unpacks; `extra` more (`with_back`) hold back colours that no run has,
/// which back faces unpack instead of the front ones (`back`).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct PackedLayout {
    starts: [u8; PackedLayout::MAX_RUNS],
    runs: u8,
    extra: u8,
    /// For each of the first `runs`: the chunk of the packed vertex a back
    /// face unpacks into its slots (the run's own, `1 + run`, unless it is
    /// a front colour).
    back: [u8; PackedLayout::MAX_RUNS],
}

impl Default for PackedLayout {
    fn default() -> Self {
        PackedLayout::ALL
    }
}

impl PackedLayout {
    /// Colours, secondary colour, fog, four texture units, normal, eye
    /// position; and the back colours (`with_back`).
    const MAX_RUNS: usize = 12;

    /// Chunks a back face reads where no layout has back colours.
    const OWN: [u8; PackedLayout::MAX_RUNS] = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12];

    /// Every attribute (for lists whose draw did not say what it reads).
    pub const ALL: PackedLayout =
        PackedLayout { starts: [0, 4, 8, 12, 16, 20, 24, 28, 32, 35, 0, 0], runs: 10, extra: 0, back: PackedLayout::OWN };

    /// What rasterizers interpolating `varyings` read. Back colours are
    /// not kept (see `with_back`).
    pub fn for_varyings(varyings: &crate::raster::Varyings) -> PackedLayout {
        let mut layout = PackedLayout { starts: [0; Self::MAX_RUNS], runs: 0, extra: 0, back: Self::OWN };
        let mut keep = |start: usize| {
            layout.starts[layout.runs as usize] = start as u8;
            layout.runs += 1;
        };
        keep(attr::COLOR);
        if varyings.specular {
            keep(attr::SPECULAR);
        }
        if varyings.fog {
            keep(attr::FOG);
        }
        for (u, &n) in varyings.tex.iter().enumerate() {
            if n > 0 {
                keep(attr::TEX + 4 * u);
            }
        }
        if varyings.phong {
            const { assert!(attr::EYE + 3 == attr::COUNT) };
            keep(attr::NORMAL);
            keep(attr::COUNT - 4);
        }
        layout
    }

    /// This layout with the back colours of its colour runs kept as well
    /// (extra runs where it has none), for the back faces of two-sided
    /// draws: as `WindowVertex::show_back_colours` moves them, a back face
    /// unpacks them into the front colours' slots (runs below the fog
    /// coordinate are whole colours: `ALL`, `for_varyings`).
    fn with_back(&self) -> PackedLayout {
        const { assert!(attr::COLOR + 4 == attr::BACK_COLOR && attr::SPECULAR + 4 == attr::BACK_SPECULAR) };
        let mut layout = *self;
        for run in 0..self.runs as usize {
            let start = layout.starts[run] as usize;
            debug_assert!(start >= attr::FOG || start % 4 == 0);
            let back = match start {
                attr::COLOR => attr::BACK_COLOR as u8,
                attr::SPECULAR => attr::BACK_SPECULAR as u8,
                _ => continue,
            };
            let kept = (layout.runs + layout.extra) as usize;
            let chunk = match layout.starts[..kept].iter().position(|&s| s == back) {
                Some(j) => j,
                None => {
                    layout.starts[kept] = back;
                    layout.extra += 1;
                    kept
                }
            };
            layout.back[run] = 1 + chunk as u8;
        }
        layout
    }

    /// The starts of every run packed, each at most `attr::COUNT − 4`.
    #[inline]
    fn starts(&self) -> &[u8] {
        &self.starts[..((self.runs + self.extra) as usize).min(Self::MAX_RUNS)]
    }

    /// Chunks per packed vertex: the position and every run (`runs` and
    /// `extra` sum to at most `MAX_RUNS`: only `ALL`, `for_varyings` and
    /// `with_back` make layouts).
    #[inline]
    fn stride(&self) -> usize {
        1 + self.runs as usize + self.extra as usize
    }

    /// The packed runs' starts, `R` of them when `R` > 0 (known at compile
    /// time: the copies unroll), else all.
    #[inline(always)]
    fn starts_for<const R: usize>(&self) -> &[u8] {
        if R > 0 { &self.starts[..R] } else { self.starts() }
    }

    /// Writes a vertex at window `position` with attributes `attrs` into
    /// `into` (`stride` chunks); `R` as for `starts_for`.
    #[inline(always)]
    fn pack<const R: usize>(&self, position: [f32; 4], attrs: &[f32; attr::COUNT], into: &mut [[f32; 4]]) {
        let Some((packed_position, runs)) = into.split_first_mut() else { return };
        *packed_position = position;
        for (run, &start) in runs.iter_mut().zip(self.starts_for::<R>()) {
            *run = Self::run_at(attrs, start);
        }
    }

    /// The run of `attrs` at `start`.
    #[inline(always)]
    fn run_at(attrs: &[f32; attr::COUNT], start: u8) -> [f32; 4] {
        attrs[(start as usize).min(attr::COUNT - 4)..].first_chunk().copied().unwrap_or_default()
    }

    /// Writes packed vertex `from` into the slots of `into` the first
    /// `runs` are for (the others keep whatever they held: the
    /// rasterizers do not read them), a back face's colours when `back`.
    /// `R` is `runs` when > 0 (known at compile time), else any; `B`, when
    /// not 0, is `back` known at compile time ([`PackedLayout::back_code`]).
    #[inline(always)]
    fn unpack<const R: usize, const B: u32>(&self, from: &[[f32; 4]], back: bool, into: &mut WindowVertex) {
        let Some(&position) = from.first() else { return };
        [into.x, into.y, into.z, into.inv_w] = position;
        let runs = if R > 0 { R } else { (self.runs as usize).min(Self::MAX_RUNS) };
        for (run, &start) in self.starts[..runs].iter().enumerate() {
            let chunk = match (back, B) {
                (false, _) => 1 + run,
                (true, 0) => self.back[run] as usize,
                (true, _) => (B >> (4 * run) & 15) as usize,
            };
            if let (Some(a), Some(c)) = (into.attrs[(start as usize).min(attr::COUNT - 4)..].first_chunk_mut(), from.get(chunk)) {
                *a = *c;
            }
        }
    }

    /// The back chunks of the first `R` runs as four bits each (run 0
    /// lowest): a const parameter of `unpack`.
    const fn back_code<const R: usize>(back: [u8; R]) -> u32 {
        let mut code = 0;
        let mut run = 0;
        while run < R {
            code |= (back[run] as u32) << (4 * run);
            run += 1;
        }
        code
    }

    /// Whether the first runs' back chunks are `code`'s.
    fn has_back_code(&self, code: u32) -> bool {
        let runs = (self.runs as usize).min(8);
        (0..runs).all(|run| self.back[run] as u32 == code >> (4 * run) & 15)
    }
}

impl TriangleList {
    /// Marks an index into `made` (draws have fewer than 2^30 vertices).
    pub const MADE: u32 = 1 << 31;
    /// Marks the first index of a back face drawn with its vertices' back
    /// colours.
    pub const BACK: u32 = 1 << 30;

    /// Empties the list for reuse, keeping its memory.
    pub fn clear(&mut self) {
        self.tris.clear();
        self.packed.clear();
        self.made_base = 0;
        self.area = 0.0;
    }

    /// Starts the list of a draw of `projected` vertices (0 when setup
    /// does not project ahead) kept as `layout` says: room for them,
    /// zeros until `project_packed` writes them.
    fn begin(&mut self, layout: PackedLayout, projected: usize) {
        self.layout = layout;
        self.made_base = projected as u32;
        self.packed.clear();
        self.packed.resize(projected * layout.stride(), [0.0; 4]);
    }

    /// Packs a vertex setup made (clipped, flat) after the others; its
    /// index, marked `MADE`.
    fn add_made(&mut self, w: &WindowVertex) -> u32 {
        let index = (self.packed.len() / self.layout.stride()) as u32 - self.made_base;
        let start = self.packed.len();
        self.packed.resize(start + self.layout.stride(), [0.0; 4]);
        self.layout.pack::<0>([w.x, w.y, w.z, w.inv_w], &w.attrs, &mut self.packed[start..]);
        index | Self::MADE
    }

    /// The window position (x, y, z, 1/w) of draw vertex `index`, as
    /// `project_packed` wrote it.
    #[inline(always)]
    fn position(&self, index: usize) -> Option<[f32; 4]> {
        self.packed.get(index * self.layout.stride()).copied()
    }

    /// The packed chunks of vertex `index` (a draw index, or a made one;
    /// without `BACK`), `stride` chunks a vertex.
    #[inline(always)]
    fn packed_vertex(&self, index: u32, stride: usize) -> Option<&[[f32; 4]]> {
        let i = if index & Self::MADE != 0 { self.made_base as usize + (index & !Self::MADE) as usize } else { index as usize };
        self.packed.get(i * stride..(i + 1) * stride)
    }

    /// Triangle `i`'s vertex indices without `BACK`, and whether it had it.
    #[inline(always)]
    fn triangle(&self, i: usize) -> Option<([u32; 3], bool)> {
        let &[a, b, c] = self.tris.get(i)?;
        Some(([a & !Self::BACK, b, c], a & Self::BACK != 0))
    }

    /// The window y of triangle `i`'s vertices.
    #[inline]
    pub fn triangle_ys(&self, i: usize) -> Option<[f32; 3]> {
        let (tri, _) = self.triangle(i)?;
        let stride = self.layout.stride();
        let y = |index: u32| self.packed_vertex(index, stride).map(|p| p[0][1]);
        Some([y(tri[0])?, y(tri[1])?, y(tri[2])?])
    }

    /// Calls `f` with the lowest and highest window y of each triangle's
    /// vertices, triangle by triangle (for binning by rows: `raster::bands`).
    #[inline]
    pub fn for_each_y_extent(&self, mut f: impl FnMut(f32, f32)) {
        let stride = self.layout.stride();
        let made_base = self.made_base as usize;
        let y = |index: u32| {
            let i = if index & Self::MADE != 0 { made_base + (index & !Self::MADE) as usize } else { index as usize };
            self.packed.get(i * stride).map_or(f32::NAN, |p| p[1])
        };
        // Compares, not f32::min/max: NaN (no vertex) needs no care here,
        // and those cost ~25 instructions a triangle more.
        let (min, max) = (|a: f32, b: f32| if a < b { a } else { b }, |a: f32, b: f32| if a > b { a } else { b });
        for &[a, b, c] in &self.tris {
            let (ya, yb, yc) = (y(a & !Self::BACK), y(b), y(c));
            f(min(min(ya, yb), yc), max(max(ya, yb), yc));
        }
    }

    /// Unpacks the vertices of triangle `i` into `into`; false if it has none.
    #[inline]
    pub fn unpack_triangle(&self, i: usize, into: &mut [WindowVertex; 3]) -> bool {
        macro_rules! with {
            ($r:literal, $s:literal, $b:expr) => {
                self.unpack_triangle_with::<$r, $s, $b>(i, into)
            };
        }
        for_each_layout!(self, with)
    }

    /// [`TriangleList::unpack_triangle`] for layouts of `R` runs, a stride
    /// of `S` chunks and back chunks `B` (0: any of each).
    #[inline(always)]
    fn unpack_triangle_with<const R: usize, const S: usize, const B: u32>(&self, i: usize, into: &mut [WindowVertex; 3]) -> bool {
        let Some((tri, back)) = self.triangle(i) else { return false };
        let made = |index: u32| if index & Self::MADE != 0 { self.made_base as usize + (index & !Self::MADE) as usize } else { index as usize };
        if S > 0 {
            // As arrays: one bounds check a vertex, and none for its chunks.
            let vertices = self.packed.as_chunks::<S>().0;
            for (&index, w) in tri.iter().zip(into.iter_mut()) {
                let Some(p) = vertices.get(made(index)) else { return false };
                self.layout.unpack::<R, B>(p, back, w);
            }
        } else {
            for (&index, w) in tri.iter().zip(into.iter_mut()) {
                let Some(p) = self.packed_vertex(index, self.layout.stride()) else { return false };
                self.layout.unpack::<R, B>(p, back, w);
            }
        }
        true
    }

    /// Rasterizes every triangle into `target` (which drops the rows it does not own).
    pub fn rasterize(&self, target: &mut RasterTarget) {
        macro_rules! with {
            ($r:literal, $s:literal, $b:expr) => {
                self.rasterize_with::<$r, $s, $b>(target)
            };
        }
        for_each_layout!(self, with)
    }

    fn rasterize_with<const R: usize, const S: usize, const B: u32>(&self, target: &mut RasterTarget) {
        let mut v = [WindowVertex::ZERO; 3];
        for i in 0..self.tris.len() {
            if self.unpack_triangle_with::<R, S, B>(i, &mut v) {
                triangle::rasterize(target, [&v[0], &v[1], &v[2]]);
            }
        }
    }
}

/// Turns assembled primitives into rasterizer calls for one draw.
pub struct Setup<'v, 't, 'fb> {
    pub state: SetupState,
    /// The perspective divide and viewport.
    window: WindowTransform,
    pub vertices: &'v [ClipVertex],
    /// Per vertex: bit k set when outside clip plane k.
    pub outcodes: Vec<u32>,
    /// Per vertex inside every clip plane: its window-space form.
    projected: Vec<Option<WindowVertex>>,
    pub output: SetupOutput<'t, 'fb>,
    polygon: Vec<ClipVertex>,
    window_polygon: Vec<WindowVertex>,
    /// Per vertex: its back-face copy (two-sided lighting) in `back_copies`
    /// when rasterizing now, or [`NOT_MADE`]; empty until needed.
    back_made: Vec<u32>,
    back_copies: Vec<WindowVertex>,
    /// [`FaceAction::by_sign`].
    facing: [FaceAction; 2],
    stipple: Option<line::Stipple>,
    /// The point and line rasterizers of this draw (aliased or smooth), chosen once.
    draw_point: point::PointFn,
    draw_segment: line::LineFn,
}

/// The per-vertex arrays of a setup, kept between draws for their memory
/// (`Setup::new` takes them, `Setup::finish` gives them back).
#[derive(Default)]
pub struct SetupBuffers {
    /// Per vertex of the draw: `ClipPlanes::checked_outcode`, written by the
    /// transform (`Context::process_vertices`, which has the positions at
    /// hand) into [`SetupBuffers::outcodes_for`].
    outcodes: Vec<u32>,
    projected: Vec<Option<WindowVertex>>,
    back_made: Vec<u32>,
    back_copies: Vec<WindowVertex>,
}

impl SetupBuffers {
    /// The outcodes of the next setup's `n` vertices, to be written (stale
    /// values until then: the array only grows).
    pub fn outcodes_for(&mut self, n: usize) -> &mut [u32] {
        if self.outcodes.len() < n {
            self.outcodes.resize(n, 0);
        }
        self.outcodes.truncate(n);
        &mut self.outcodes
    }
}

/// A vertex with no back-face copy yet (`Setup::back_made`).
const NOT_MADE: u32 = u32::MAX;

/// What a filled, unclipped triangle of one facing becomes, decided once per
/// draw (`Setup::facing`).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
enum FaceAction {
    Cull,
    /// Drawn from the projected vertices as they are.
    Draw,
    /// Drawn with the vertices' back colours (two-sided lighting).
    Back,
    /// Drawn with copies that take the provoking vertex's colours (front
    /// or back ones; fieldless variants make the match one jump).
    FlatFront,
    FlatBack,
}

impl FaceAction {
    /// The actions for a triangle with twice its signed area ≤ 0 and > 0.
    fn by_sign(state: &SetupState) -> [FaceAction; 2] {
        let action = |front: bool| {
            let culled = if front { state.cull.0 } else { state.cull.1 };
            let back = !front && state.two_sided;
            match (culled, state.flat, back) {
                (true, _, _) => FaceAction::Cull,
                (false, true, false) => FaceAction::FlatFront,
                (false, true, true) => FaceAction::FlatBack,
                (false, false, true) => FaceAction::Back,
                (false, false, false) => FaceAction::Draw,
            }
        };
        let ccw = state.front_face == FrontFace::Ccw;
        [action(!ccw), action(ccw)]
    }
}

/// Window x, y, z and 1/w of clip position `clip`, if it has them (w > 0,
/// finite x, y and 1/w).
#[inline(always)]
#[allow(clippy::eq_op)] // p − p is 0 exactly where p is finite
fn window_position(window: &WindowTransform, clip: Vec4) -> Option<Vec4> {
    if !(clip.w > 0.0) {
        return None;
    }
    let p = window.apply(clip);
    // Lanes x, y and w (1/w) finite; z is clamped.
    ((p - p).cmpeq(Vec4::ZERO).bitmask() & 0b1011 == 0b1011).then_some(p)
}

/// A copy of projected vertex `i`, to be changed (back colours, flat
/// colours): from `projected`, or when the draw is recorded (`packed`, the
/// list's layout and vertices) from its packed position and the whole
/// attributes of `vertices[i]`.
fn projected_copy(
    projected: &[Option<WindowVertex>],
    packed: Option<(PackedLayout, &[[f32; 4]])>,
    vertices: &[ClipVertex],
    i: usize,
) -> Option<WindowVertex> {
    match packed {
        None => projected.get(i).copied().flatten(),
        Some((layout, packed)) => {
            let [x, y, z, inv_w] = *packed.get(i * layout.stride())?;
            let v = vertices.get(i)?;
            Some(WindowVertex { x, y, z, inv_w, attrs: v.attrs, edge_flag: v.edge_flag })
        }
    }
}

/// One pass over a draw's vertices: for those inside the clip volume
/// (`outcodes`), the window form with the first `N` attributes, written
/// straight into its slot (returning the 176-byte vertex and moving it in
/// costs a memcpy call per vertex). Slots of vertices outside become `None`.
/// With `FRONT`, the back colours are left out of the copy: only two-sided
/// draws read them (`WindowVertex::show_back_colours`).
fn project<const N: usize, const FRONT: bool>(
    window: &WindowTransform,
    vertices: &[ClipVertex],
    outcodes: &[u32],
    projected: &mut [Option<WindowVertex>],
) {
    for ((v, &code), slot) in vertices.iter().zip(outcodes).zip(projected.iter_mut()) {
        let p = if code == 0 { window_position(window, v.clip) } else { None };
        match (p, slot.as_mut()) {
            (None, _) => *slot = None,
            (Some(p), Some(w)) => {
                (w.x, w.y, w.z, w.inv_w) = (p.x, p.y, p.z, p.w);
                if FRONT {
                    const { assert!(attr::COLOR + 4 == attr::BACK_COLOR && attr::BACK_SPECULAR + 4 == attr::FOG) };
                    w.attrs[attr::COLOR..attr::COLOR + 4].copy_from_slice(&v.attrs[attr::COLOR..attr::COLOR + 4]);
                    w.attrs[attr::SPECULAR..attr::SPECULAR + 4].copy_from_slice(&v.attrs[attr::SPECULAR..attr::SPECULAR + 4]);
                    w.attrs[attr::FOG..N].copy_from_slice(&v.attrs[attr::FOG..N]);
                } else {
                    w.attrs[..N].copy_from_slice(&v.attrs[..N]);
                }
                w.edge_flag = v.edge_flag;
            }
            (Some(p), None) => {
                *slot = Some(WindowVertex { x: p.x, y: p.y, z: p.z, inv_w: p.w, attrs: v.attrs, edge_flag: v.edge_flag })
            }
        }
    }
}

/// `project` for a recorded draw: the window position and the attribute
/// runs of `layout` (`R` of them with its extra ones, 0: any number) of each vertex inside the
/// clip volume, straight into the list's packed vertices. A vertex inside
/// the volume without a window position (w ≤ 0, or not finite after the
/// divide) gets outcode `u32::MAX`, which culls every primitive using it,
/// as a missing projected vertex does.
fn project_packed<const R: usize>(
    window: &WindowTransform,
    vertices: &[ClipVertex],
    outcodes: &mut [u32],
    layout: PackedLayout,
    packed: &mut [[f32; 4]],
) {
    let stride = if R > 0 { 1 + R } else { layout.stride() };
    for ((v, code), into) in vertices.iter().zip(outcodes.iter_mut()).zip(packed.chunks_exact_mut(stride)) {
        if *code != 0 {
            continue;
        }
        let Some(p) = window_position(window, v.clip) else {
            *code = u32::MAX;
            continue;
        };
        layout.pack::<R>(p.to_array(), &v.attrs, into);
    }
}

impl<'v, 't, 'fb> Setup<'v, 't, 'fb> {
    pub fn new(state: SetupState, vertices: &'v [ClipVertex], mut output: SetupOutput<'t, 'fb>, buffers: SetupBuffers) -> Self {
        let SetupBuffers { mut outcodes, mut projected, mut back_made, mut back_copies } = buffers;
        assert_eq!(outcodes.len(), vertices.len(), "outcodes come with the vertices (SetupBuffers::outcodes_for)");
        back_made.clear();
        back_copies.clear();
        // Projected ahead only for the copy-free fill path: into the list
        // when recording, else into `projected` (overwritten in place, it
        // only grows: see `project`).
        let projecting = state.copy_free_fill;
        let window = WindowTransform::new(&state.viewport, state.depth_range);
        let facing = FaceAction::by_sign(&state);
        if let SetupOutput::Record(list) = &mut output {
            // Smooth back faces of two-sided draws unpack the back colours.
            let back = projecting && facing.contains(&FaceAction::Back);
            let layout = if back { state.packed_layout.with_back() } else { state.packed_layout };
            list.begin(layout, if projecting { vertices.len() } else { 0 });
            if projecting {
                let project = match layout.runs + layout.extra {
                    1 => project_packed::<1>,
                    2 => project_packed::<2>,
                    3 => project_packed::<3>,
                    5 => project_packed::<5>,
                    _ => project_packed::<0>,
                };
                project(&window, vertices, &mut outcodes, layout, &mut list.packed);
            }
        }
        let projecting = projecting && matches!(output, SetupOutput::Raster(_));
        let projected_len = if projecting { vertices.len() } else { 0 };
        if projected.len() < projected_len {
            projected.resize(projected_len, None);
        }
        projected.truncate(projected_len);
        if projecting {
            // The attribute prefix is a constant of each loop: copied inline.
            let project = match (state.live_attrs, state.two_sided) {
                (LiveAttrs::Colours, false) => project::<COLOURS_END, true>,
                (LiveAttrs::Colours, true) => project::<COLOURS_END, false>,
                (LiveAttrs::Textures, false) => project::<TEXTURES_END, true>,
                (LiveAttrs::Textures, true) => project::<TEXTURES_END, false>,
                (LiveAttrs::All, _) => project::<{ attr::COUNT }, false>,
            };
            project(&window, vertices, &outcodes, &mut projected);
        }
        let stipple = state.line_stipple.map(|(factor, pattern)| line::Stipple {
            euclidean: state.line_smooth,
            ..line::Stipple::new(factor, pattern)
        });
        let draw_point: point::PointFn = if state.point_smooth { point::rasterize_smooth } else { point::rasterize };
        let draw_segment: line::LineFn = if state.line_smooth { line::rasterize_smooth } else { line::rasterize };
        Self {
            state,
            window,
            vertices,
            outcodes,
            output,
            projected,
            polygon: Vec::new(),
            window_polygon: Vec::new(),
            back_made,
            back_copies,
            facing,
            stipple,
            draw_point,
            draw_segment,
        }
    }

    /// Ends the setup, giving back its buffers.
    pub fn finish(self) -> SetupBuffers {
        SetupBuffers { outcodes: self.outcodes, projected: self.projected, back_made: self.back_made, back_copies: self.back_copies }
    }

    /// Window x, y, z and 1/w of `v`, if it has them (w > 0, finite results).
    #[inline(always)]
    fn window_position(&self, v: &ClipVertex) -> Option<(f32, f32, f32, f32)> {
        window_position(&self.window, v.clip).map(|p| (p.x, p.y, p.z, p.w))
    }

    fn window_vertex(&self, v: &ClipVertex) -> Option<WindowVertex> {
        let (x, y, z, inv_w) = self.window_position(v)?;
        Some(WindowVertex { x, y, z, inv_w, attrs: v.attrs, edge_flag: v.edge_flag })
    }

    /// Copies the provoking vertex's colours when shading is flat.
    fn shaded(&self, index: usize, provoking: usize) -> ClipVertex {
        let mut v = self.vertices[index];
        if self.state.flat && index != provoking {
            let p = &self.vertices[provoking];
            v.attrs[FLAT_ATTRS].copy_from_slice(&p.attrs[FLAT_ATTRS]);
        }
        v
    }

    fn is_front(&self, window: &[WindowVertex]) -> bool {
        self.is_front_of(window.len(), |i| &window[i])
    }

    /// Facing of the polygon whose i-th of `n` vertices is `vertex(i)`.
    fn is_front_of<'w>(&self, n: usize, vertex: impl Fn(usize) -> &'w WindowVertex) -> bool {
        // Twice the signed area (y up): positive for counter-clockwise.
        let mut area = 0.0f64;
        for i in 0..n {
            let (a, b) = (vertex(i), vertex((i + 1) % n));
            area += a.x as f64 * b.y as f64 - b.x as f64 * a.y as f64;
        }
        (area > 0.0) == (self.state.front_face == FrontFace::Ccw)
    }
}

impl PrimitiveSink for Setup<'_, '_, '_> {
    fn point(&mut self, v: usize) {
        if self.outcodes[v] != 0 {
            return;
        }
        let size = self.point_size_of(v);
        if let (Some(w), SetupOutput::Raster(target)) = (self.window_vertex(&self.vertices[v]), &mut self.output) {
            (self.draw_point)(target, &w, size);
        }
    }

    fn line(&mut self, a: usize, b: usize, provoking: usize) {
        let codes = (self.outcodes[a], self.outcodes[b]);
        if codes.0 & codes.1 != 0 || codes.0 == u32::MAX || codes.1 == u32::MAX {
            return;
        }
        let (va, vb) = (self.shaded(a, provoking), self.shaded(b, provoking));
        let (va, vb) = if codes.0 | codes.1 == 0 {
            (va, vb)
        } else {
            match self.state.planes.clip_line(&va, &vb, codes.0 | codes.1) {
                Some(segment) => segment,
                None => return,
            }
        };
        let (Some(wa), Some(wb)) = (self.window_vertex(&va), self.window_vertex(&vb)) else {
            return;
        };
        self.draw_line(&wa, &wb);
    }

    /// Inlined into each assembly loop: the common filled triangle is a few
    /// loads and a push.
    #[inline(always)]
    fn triangle(&mut self, v: [usize; 3], provoking: usize, boundary: [bool; 3]) {
        let codes = v.map(|i| self.outcodes[i]);
        if codes[0] | codes[1] | codes[2] == 0 && self.state.copy_free_fill {
            self.filled_triangle(v, provoking);
        } else {
            self.general_triangle(v, codes, provoking, boundary);
        }
    }
}

impl Setup<'_, '_, '_> {
    /// The derived size of point `v` (point parameters).
    #[inline]
    fn point_size_of(&self, v: usize) -> f32 {
        match &self.state.point_attenuation {
            None => self.state.point_size,
            Some(a) => a.size(self.vertices[v].eye),
        }
    }

    /// A triangle that needs clipping, or is drawn unfilled or offset.
    #[inline(never)]
    fn general_triangle(&mut self, v: [usize; 3], codes: [u32; 3], provoking: usize, boundary: [bool; 3]) {
        if codes[0] & codes[1] & codes[2] != 0 || codes.contains(&u32::MAX) {
            return;
        }
        let mut polygon = std::mem::take(&mut self.polygon);
        polygon.clear();
        for (k, &i) in v.iter().enumerate() {
            let mut cv = self.shaded(i, provoking);
            cv.edge_flag = boundary[k];
            polygon.push(cv);
        }
        // Point mode draws the original vertices that are inside the volume
        // and start a boundary edge (so each polygon vertex is drawn once).
        let points: [Option<WindowVertex>; 3] = std::array::from_fn(|k| {
            if !self.state.point_mode {
                return None;
            }
            (codes[k] == 0 && boundary[k]).then(|| self.window_vertex(&polygon[k])).flatten()
        });
        let any_out = codes[0] | codes[1] | codes[2];
        if any_out != 0 {
            // Edges made by clipping are not boundary edges (as llvmpipe).
            self.state.planes.clip_polygon(&mut polygon, any_out, false);
        }
        self.draw_polygon(&polygon, &points);
        self.polygon = polygon;
    }

    /// A filled triangle wholly inside the clip volume, from the projected vertices.
    #[inline(always)]
    fn filled_triangle(&mut self, v: [usize; 3], provoking: usize) {
        let area2 = match &mut self.output {
            SetupOutput::Raster(target) => {
                let (Some(a), Some(b), Some(c)) = (&self.projected[v[0]], &self.projected[v[1]], &self.projected[v[2]]) else {
                    return;
                };
                let area2 = signed_area2([a, b, c].map(|w| [w.x, w.y]));
                if self.facing[(area2 > 0.0) as usize] == FaceAction::Draw {
                    triangle::rasterize(target, [a, b, c]);
                    return;
                }
                area2
            }
            SetupOutput::Record(list) => {
                // Vertices without a window position have outcode u32::MAX
                // (`project_packed`) and never come here.
                let (Some(a), Some(b), Some(c)) = (list.position(v[0]), list.position(v[1]), list.position(v[2])) else {
                    return;
                };
                if self.facing == [FaceAction::Draw; 2] {
                    // Either facing is drawn as it is: no exact sign needed,
                    // only the area for `TriangleList::area` (an estimate of
                    // the work; in f32, ~20 instructions a triangle less).
                    let cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
                    list.tris.push(v.map(|i| i as u32));
                    list.area += 0.5 * cross.abs() as f64;
                    return;
                }
                let area2 = signed_area2([a, b, c].map(|p| [p[0], p[1]]));
                let tri = match self.facing[(area2 > 0.0) as usize] {
                    FaceAction::Draw => v.map(|i| i as u32),
                    // (A push, as for `Draw`: see `back_triangle`.)
                    FaceAction::Back => [v[0] as u32 | TriangleList::BACK, v[1] as u32, v[2] as u32],
                    _ => return self.made_triangle(v, provoking, area2),
                };
                list.tris.push(tri);
                list.area += 0.5 * area2.abs();
                return;
            }
        };
        self.made_triangle(v, provoking, area2);
    }

    /// A filled, unclipped triangle (twice its signed area `area2`) that is
    /// not drawn from its projected vertices as they are: culled, or drawn
    /// with back colours or flat.
    #[inline(always)]
    fn made_triangle(&mut self, v: [usize; 3], provoking: usize, area2: f64) {
        match self.facing[(area2 > 0.0) as usize] {
            FaceAction::Cull | FaceAction::Draw => {}
            FaceAction::Back => self.back_triangle(v, area2),
            FaceAction::FlatFront => self.flat_triangle(v, provoking, false),
            FaceAction::FlatBack => self.flat_triangle(v, provoking, true),
        }
    }

    /// A back face of a two-sided, smooth draw. Recorded (`filled_triangle`
    /// does that inline): the projected vertices, marked
    /// [`TriangleList::BACK`] (their back colours are packed with them:
    /// `PackedLayout::with_back`); per vertex copies with the back colours
    /// in front, shared by its back faces, cost ~250 instructions a back
    /// face (tori_8lights). Rasterized now: each
    /// vertex's back-colour copy is made once per run and shared by all its
    /// back faces (a mesh vertex has up to six), not copied per triangle.
    #[inline(never)]
    fn back_triangle(&mut self, v: [usize; 3], area2: f64) {
        let target = match &mut self.output {
            SetupOutput::Record(list) => {
                list.tris.push([v[0] as u32 | TriangleList::BACK, v[1] as u32, v[2] as u32]);
                list.area += 0.5 * area2.abs();
                return;
            }
            SetupOutput::Raster(target) => target,
        };
        if self.back_made.is_empty() {
            self.back_made.resize(self.vertices.len(), NOT_MADE);
        }
        let mut tri = [0u32; 3];
        for k in 0..3 {
            let slot = &mut self.back_made[v[k]];
            if *slot == NOT_MADE {
                let Some(Some(mut back)) = self.projected.get(v[k]).copied() else { return };
                back.show_back_colours();
                self.back_copies.push(back);
                *slot = (self.back_copies.len() - 1) as u32;
            }
            tri[k] = *slot;
        }
        let w = &self.back_copies;
        triangle::rasterize(target, [&w[tri[0] as usize], &w[tri[1] as usize], &w[tri[2] as usize]]);
    }

    /// A flat-shaded triangle: copies with the provoking vertex's colours
    /// (the back face's, when `back`).
    #[inline(never)]
    fn flat_triangle(&mut self, v: [usize; 3], provoking: usize, back: bool) {
        let packed = match &self.output {
            SetupOutput::Record(list) => Some((list.layout, &list.packed[..])),
            SetupOutput::Raster(_) => None,
        };
        let copy = |i| projected_copy(&self.projected, packed, self.vertices, i);
        let (Some(a), Some(b), Some(c)) = (copy(v[0]), copy(v[1]), copy(v[2])) else {
            return;
        };
        let mut w = [a, b, c];
        let p = self.vertices[provoking].attrs;
        for w in &mut w {
            w.attrs[FLAT_ATTRS].copy_from_slice(&p[FLAT_ATTRS]);
        }
        if back {
            for w in &mut w {
                w.show_back_colours();
            }
        }
        self.output.triangle([&w[0], &w[1], &w[2]]);
    }

    /// A line in window space, stippled when GL_LINE_STIPPLE is on.
    fn draw_line(&mut self, a: &WindowVertex, b: &WindowVertex) {
        // Draws with lines are never recorded (`TriangleList`).
        let SetupOutput::Raster(target) = &mut self.output else { return };
        match self.stipple.as_mut() {
            None => (self.draw_segment)(target, a, b, self.state.line_width),
            Some(stipple) => {
                if self.state.stipple_restarts_per_line {
                    stipple.counter = 0;
                }
                line::rasterize_stippled(target, a, b, self.state.line_width, stipple, self.draw_segment);
            }
        }
    }

    /// Projects a clipped convex polygon, culls it, and draws it in the
    /// polygon mode of its face; `points` are the vertices point mode draws.
    fn draw_polygon(&mut self, polygon: &[ClipVertex], points: &[Option<WindowVertex>; 3]) {
        if polygon.len() < 3 {
            return;
        }
        let mut window = std::mem::take(&mut self.window_polygon);
        window.clear();
        for v in polygon {
            match self.window_vertex(v) {
                Some(w) => window.push(w),
                None => {
                    self.window_polygon = window;
                    return;
                }
            }
        }
        let front = self.is_front(&window);
        let culled = if front { self.state.cull.0 } else { self.state.cull.1 };
        if !culled {
            if !front && self.state.two_sided {
                for w in window.iter_mut() {
                    w.show_back_colours();
                }
            }
            let mode = if front { self.state.polygon_mode.0 } else { self.state.polygon_mode.1 };
            let o = &self.state.offset;
            let offset = match mode {
                PolygonMode::Fill => o.fill,
                PolygonMode::Line => o.line,
                PolygonMode::Point => o.point,
            };
            let dz = if offset { o.delta(&window) } else { 0.0 };
            if dz != 0.0 {
                for w in window.iter_mut() {
                    w.z += dz;
                }
            }
            match mode {
                PolygonMode::Fill => {
                    for i in 1..window.len() - 1 {
                        self.output.triangle([&window[0], &window[i], &window[i + 1]]);
                    }
                }
                PolygonMode::Line => {
                    let n = window.len();
                    for i in 0..n {
                        if window[i].edge_flag {
                            let (a, b) = (window[i], window[(i + 1) % n]);
                            self.draw_line(&a, &b);
                        }
                    }
                }
                PolygonMode::Point => {
                    for w in points.iter().flatten() {
                        let mut w = *w;
                        w.z += dz;
                        if !front && self.state.two_sided {
                            w.show_back_colours();
                        }
                        if let SetupOutput::Raster(target) = &mut self.output {
                            (self.draw_point)(target, &w, self.state.point_size);
                        }
                    }
                }
            }
        }
        self.window_polygon = window;
    }
}

impl Context {
    /// Whether back faces take the back colours (GL_LIGHT_MODEL_TWO_SIDE with lighting on).
    pub fn two_sided_lighting(&self) -> bool {
        self.lighting.model.two_side && self.lighting_enabled()
    }

    pub fn cull_face(&mut self, face: Face) -> GlResult {
        self.state_change()?;
        self.raster.cull_face = face;
        Ok(())
    }

    pub fn front_face(&mut self, winding: FrontFace) -> GlResult {
        self.state_change()?;
        self.raster.front_face = winding;
        Ok(())
    }

    pub fn polygon_mode(&mut self, face: Face, mode: PolygonMode) -> GlResult {
        self.state_change()?;
        if matches!(face, Face::Front | Face::FrontAndBack) {
            self.raster.polygon_mode_front = mode;
        }
        if matches!(face, Face::Back | Face::FrontAndBack) {
            self.raster.polygon_mode_back = mode;
        }
        Ok(())
    }

    pub fn shade_model(&mut self, model: ShadeModel) -> GlResult {
        self.state_change()?;
        self.raster.shade_model = model;
        Ok(())
    }

    /// glPointSize: sizes ≤ 0 are INVALID_VALUE; large ones are clamped when drawn.
    pub fn point_size(&mut self, size: f32) -> GlResult {
        self.state_change()?;
        if !(size > 0.0) {
            return Err(GlError::InvalidValue);
        }
        self.raster.point_size = size;
        Ok(())
    }

    /// glPointParameter{f,i}[v] (GL 1.4): sizes and the fade threshold must
    /// be ≥ 0 (INVALID_VALUE); GL_POINT_DISTANCE_ATTENUATION takes three
    /// values, so only the vector forms accept it (`values.len() == 3`;
    /// INVALID_ENUM for the scalar ones, as the spec says — Mesa 22.3 takes
    /// the scalar as a).
    pub fn point_parameter(&mut self, pname: u32, values: &[f32]) -> GlResult {
        use crate::consts::*;
        let v = *values.first().ok_or(GlError::InvalidEnum)?;
        match pname {
            GL_POINT_SIZE_MIN | GL_POINT_SIZE_MAX | GL_POINT_FADE_THRESHOLD_SIZE if !(v >= 0.0) => Err(GlError::InvalidValue),
            GL_POINT_SIZE_MIN | GL_POINT_SIZE_MAX | GL_POINT_FADE_THRESHOLD_SIZE => {
                self.state_change()?;
                let r = &mut self.raster;
                *match pname {
                    GL_POINT_SIZE_MIN => &mut r.point_size_min,
                    GL_POINT_SIZE_MAX => &mut r.point_size_max,
                    _ => &mut r.point_fade_threshold,
                } = v;
                Ok(())
            }
            GL_POINT_DISTANCE_ATTENUATION if values.len() == 3 => {
                self.state_change()?;
                self.raster.point_attenuation = [values[0], values[1], values[2]];
                Ok(())
            }
            _ => Err(GlError::InvalidEnum),
        }
    }

    /// glLineWidth: widths ≤ 0 are INVALID_VALUE.
    pub fn line_width(&mut self, width: f32) -> GlResult {
        self.state_change()?;
        if !(width > 0.0) {
            return Err(GlError::InvalidValue);
        }
        self.raster.line_width = width;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::Varyings;

    /// Every combination of varyings: the packed vertex, unpacked over a
    /// vertex holding something else, gives back every attribute the
    /// rasterizers interpolate or hold constant, and the position.
    #[test]
    fn packed_vertices_keep_what_the_rasterizers_read() {
        let mut source = WindowVertex { x: 1.5, y: -2.0, z: 0.25, inv_w: 4.0, ..WindowVertex::ZERO };
        for (k, a) in source.attrs.iter_mut().enumerate() {
            *a = 100.0 + k as f32;
        }
        let (mut interpolated, mut constant) = (Vec::new(), Vec::new());
        for bits in 0..1u32 << 12 {
            let bit = |b: u32| bits & (1 << b) != 0;
            let varyings = Varyings {
                smooth: bit(0),
                specular: bit(1),
                fog: bit(2),
                tex: std::array::from_fn(|u| if bit(3 + u as u32) { 2 + 2 * bit(7) as u8 } else { 0 }),
                tex_lod: bit(8),
                phong: bit(9),
            };
            let layout = PackedLayout::for_varyings(&varyings);
            let mut back = source;
            back.show_back_colours();
            for layout in [layout, layout.with_back()] {
                let mut packed = vec![[0.0; 4]; layout.stride()];
                layout.pack::<0>([source.x, source.y, source.z, source.inv_w], &source.attrs, &mut packed);
                let mut unpacked = WindowVertex { attrs: [-1.0; attr::COUNT], ..WindowVertex::ZERO };
                layout.unpack::<0, 0>(&packed, false, &mut unpacked);
                assert_eq!((unpacked.x, unpacked.y, unpacked.z, unpacked.inv_w), (1.5, -2.0, 0.25, 4.0));
                varyings.indices(&mut interpolated, &mut constant);
                for &k in interpolated.iter().chain(&constant) {
                    assert_eq!(unpacked.attrs[k], source.attrs[k], "attribute {k} of {varyings:?}");
                }
                // A back face unpacks the vertex with its back colours shown.
                if layout.extra > 0 {
                    let mut unpacked = WindowVertex { attrs: [-1.0; attr::COUNT], ..WindowVertex::ZERO };
                    layout.unpack::<0, 0>(&packed, true, &mut unpacked);
                    for &k in interpolated.iter().chain(&constant) {
                        assert_eq!(unpacked.attrs[k], back.attrs[k], "back attribute {k} of {varyings:?}");
                    }
                }
            }
            let units = varyings.tex.iter().filter(|&&n| n > 0).count();
            let runs = 1 + varyings.specular as usize + varyings.fog as usize + units + 2 * varyings.phong as usize;
            assert_eq!(layout.stride(), 1 + runs, "{varyings:?}");
            assert_eq!(layout.with_back().stride(), 2 + runs + varyings.specular as usize, "{varyings:?}");
        }
        for all in [PackedLayout::ALL, PackedLayout::ALL.with_back()] {
            assert_eq!(all.stride(), 11);
            let mut packed = vec![[0.0; 4]; all.stride()];
            all.pack::<0>([source.x, source.y, source.z, source.inv_w], &source.attrs, &mut packed);
            let mut unpacked = WindowVertex::ZERO;
            all.unpack::<0, 0>(&packed, false, &mut unpacked);
            assert_eq!(unpacked.attrs, source.attrs);
        }
        let mut back = source;
        back.show_back_colours();
        let all = PackedLayout::ALL.with_back();
        let mut packed = vec![[0.0; 4]; all.stride()];
        all.pack::<0>([source.x, source.y, source.z, source.inv_w], &source.attrs, &mut packed);
        let mut unpacked = WindowVertex::ZERO;
        all.unpack::<0, 0>(&packed, true, &mut unpacked);
        assert_eq!(unpacked.attrs, back.attrs, "back face, every attribute");
    }
}
