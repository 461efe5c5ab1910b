//! The NURBS renderer of GLU 1.3 (gluNewNurbsRenderer … gluPwlCurve).
//!
//! In: the calls of a NURBS object — properties, callbacks, and between
//! gluBegin/EndSurface or gluBegin/EndCurve the B-spline descriptions
//! (knots, orders and control points, already copied out of the caller's
//! strided arrays by `ffi`), with trimming loops (piecewise-linear and
//! NURBS trim curves) inside gluBegin/EndTrim.
//! Out: GL calls as SGI's GLU makes them. Each B-spline is cut into Bézier
//! pieces by knot insertion in floats, in SGI's order (along u, then v); every piece becomes glMap1f/glMap2f
//! (the maps given with the vertex map, newest first) and then, inside
//! glPushAttrib(GL_EVAL_BIT) with the polygon mode set for the display mode
//! and restored after glPopAttrib:
//! - GLU_DOMAIN_DISTANCE: one glMapGrid2d/glEvalMesh2 of max(1, ⌊step·range⌋)
//!   cells per direction (v runs from the top), curves and patch edges
//!   max(2, ⌊range / (1/step)⌋ + 1) segments (a float division) by
//!   glMapGrid1f/glEvalMesh1;
//! - GLU_PATH_LENGTH and the other methods: with b = (order − 1)·max |ΔP| /
//!   tolerance over a direction's control rows, P the control points through
//!   viewport × projection × modelview (floats, SGI's rounding), the piece
//!   gets ⌊2b_u⌋ + 2 by ⌊2b_v⌋ + 1 grid cells, of which the inner ones are
//!   one glEvalMesh2 and the outer ring is made of triangle fans zipping each
//!   edge (⌊b_edge⌋ + 1 samples, min. 2, parameters summed in floats) to the
//!   grid (`zip_edge`); curves get ⌊b⌋ + 1 segments (min. 2), a piece halved
//!   while b exceeds GLU_U_STEP;
//! - GLU_OUTLINE_PATCH: the piece's four edges as line strips of glEvalCoord2f.
//!
//! Errors go to the GLU_ERROR callback as GLU_NURBS_ERRORn (or
//! GLU_INVALID_ENUM / GLU_INVALID_VALUE for properties).
//!
//! Measured against SGI's libGLU with `tests/sgi/record.c`: equal
//! transcripts for everything above (`sgi_compare.rs`, scenarios `nurbs` and
//! `nurbs_path`, `nurbs_knots`: the Red Book surface.c scene at several
//! tolerances and windows, multi-piece, rational, lit maps, every display
//! mode, uniform/non-uniform/unclamped knots, errors),
//! and for a trim loop that is just the domain's frame. Not equal:
//! - a piece whose u grid exceeds GLU_U_STEP (100) cells: halved across v,
//!   then across u while still too fine, into SGI's parts with SGI's grids,
//!   but SGI also stitches the parts with degenerate fans, which we omit;
//! - GLU_PARAMETRIC_ERROR and the GLU_OBJECT_* methods: the same drawing
//!   with our own estimate of the counts (see `bound`); SGI's differ (on
//!   surface.c, tolerance 0.5: 43 × 41 grid cells against our 39 × 40);
//! - GLU_CULLING is kept but not applied (GL clips what SGI would skip);
//! - a piece smaller than the tolerance (no inner grid row): SGI has a path
//!   of its own, we draw the plain grid;
//! - a map given with other knots than the vertex map's (blossoms in f64 on
//!   the vertex map's pieces; SGI's handling not measured);
//! - trimming: SGI splits the domain and runs a monotone tessellation with
//!   row-wise glEvalMesh2; we keep the frame's fans where the outer loop is
//!   the domain's frame and cut the inner grid cells with the loops by the
//!   polygon tessellator (`cut_cells`), else cut all cells. On trim.c's scene
//!   (256², lit) that differs from Mesa + SGI in 1242 of 65536 px (max
//!   91/255, mostly the rim fans: SGI's trimmed grid is 56 not 54 cells),
//!   and 202 px of coverage along the hole;
//! - GLU_NURBS_TESSELLATOR: the same primitives go to the callbacks (the
//!   inner grid as quad strips across the longer side, a normal before every
//!   vertex; glPushAttrib and glEnable of the maps, no glMap), with points we
//!   evaluate in f64: within 1e-6 of SGI's float evaluation, not its bits.
use crate::gl;
use crate::tess;

pub const ERROR: u32 = 100103;
pub const BEGIN: u32 = 100164;
pub const VERTEX: u32 = 100165;
pub const NORMAL: u32 = 100166;
pub const COLOR: u32 = 100167;
pub const TEXTURE_COORD: u32 = 100168;
pub const END: u32 = 100169;
pub const BEGIN_DATA: u32 = 100170;
pub const VERTEX_DATA: u32 = 100171;
pub const NORMAL_DATA: u32 = 100172;
pub const COLOR_DATA: u32 = 100173;
pub const TEXTURE_COORD_DATA: u32 = 100174;
pub const END_DATA: u32 = 100175;

pub const AUTO_LOAD_MATRIX: u32 = 100200;
pub const CULLING: u32 = 100201;
pub const PARAMETRIC_TOLERANCE: u32 = 100202;
pub const SAMPLING_TOLERANCE: u32 = 100203;
pub const DISPLAY_MODE: u32 = 100204;
pub const SAMPLING_METHOD: u32 = 100205;
pub const U_STEP: u32 = 100206;
pub const V_STEP: u32 = 100207;
pub const NURBS_MODE: u32 = 100160;
pub const NURBS_TESSELLATOR: u32 = 100161;
pub const NURBS_RENDERER: u32 = 100162;
pub const OBJECT_PARAMETRIC_ERROR: u32 = 100208;
pub const OBJECT_PATH_LENGTH: u32 = 100209;
pub const PATH_LENGTH: u32 = 100215;
pub const PARAMETRIC_ERROR: u32 = 100216;
pub const DOMAIN_DISTANCE: u32 = 100217;
pub const MAP1_TRIM_2: u32 = 100210;
pub const MAP1_TRIM_3: u32 = 100211;
pub const FILL: u32 = 100012;
pub const OUTLINE_POLYGON: u32 = 100240;
pub const OUTLINE_PATCH: u32 = 100241;

const INVALID_ENUM: u32 = 100900;
const INVALID_VALUE: u32 = 100901;

/// GLU_NURBS_ERRORn.
const fn nurbs_error(n: u32) -> u32 {
    100250 + n
}

/// The highest order accepted (SGI takes order 9 without complaint).
pub const MAX_ORDER: usize = 24;

pub type ErrorFn = extern "C" fn(u32);
pub type BeginFn = extern "C" fn(u32);
pub type VertexFn = extern "C" fn(*const f32);
pub type EndFn = extern "C" fn();
pub type BeginDataFn = extern "C" fn(u32, usize);
pub type VertexDataFn = extern "C" fn(*const f32, usize);
pub type EndDataFn = extern "C" fn(usize);

/// The callbacks a C caller registered (functions taking float pointers are
/// called with pointers to our own arrays: safe to call from here).
#[derive(Default)]
pub struct Callbacks {
    pub error: Option<ErrorFn>,
    pub begin: Option<BeginFn>,
    pub vertex: Option<VertexFn>,
    pub normal: Option<VertexFn>,
    pub color: Option<VertexFn>,
    pub texture: Option<VertexFn>,
    pub end: Option<EndFn>,
    pub begin_data: Option<BeginDataFn>,
    pub vertex_data: Option<VertexDataFn>,
    pub normal_data: Option<VertexDataFn>,
    pub color_data: Option<VertexDataFn>,
    pub texture_data: Option<VertexDataFn>,
    pub end_data: Option<EndDataFn>,
    pub user_data: usize,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Props {
    pub auto_load: bool,
    pub culling: bool,
    pub parametric_tolerance: f32,
    pub sampling_tolerance: f32,
    pub display_mode: u32,
    pub sampling_method: u32,
    pub u_step: f32,
    pub v_step: f32,
    pub mode: u32,
}

impl Default for Props {
    fn default() -> Props {
        Props {
            auto_load: true,
            culling: false,
            parametric_tolerance: 0.5,
            sampling_tolerance: 50.0,
            display_mode: FILL,
            sampling_method: PATH_LENGTH,
            u_step: 100.0,
            v_step: 100.0,
            mode: NURBS_RENDERER,
        }
    }
}

/// The GL map a B-spline's points feed, with the floats per point.
pub fn map_dims(target: u32) -> Option<(usize, bool)> {
    // (dimensions, surface?)
    Some(match target {
        0x0D90 => (4, false), // GL_MAP1_COLOR_4
        0x0D91 => (1, false), // INDEX
        0x0D92 => (3, false), // NORMAL
        0x0D93 => (1, false),
        0x0D94 => (2, false),
        0x0D95 => (3, false),
        0x0D96 => (4, false), // TEXTURE_COORD_1..4
        0x0D97 => (3, false), // VERTEX_3
        0x0D98 => (4, false), // VERTEX_4
        0x0DB0 => (4, true),
        0x0DB1 => (1, true),
        0x0DB2 => (3, true),
        0x0DB3 => (1, true),
        0x0DB4 => (2, true),
        0x0DB5 => (3, true),
        0x0DB6 => (4, true),
        0x0DB7 => (3, true),
        0x0DB8 => (4, true),
        MAP1_TRIM_2 => (2, false),
        MAP1_TRIM_3 => (3, false),
        _ => return None,
    })
}

fn is_vertex(target: u32) -> bool {
    matches!(target, 0x0D97 | 0x0D98 | 0x0DB7 | 0x0DB8)
}

/// One B-spline direction: knots and order.
#[derive(Clone, Debug)]
pub struct Basis {
    pub knots: Vec<f32>,
    pub order: usize,
}

impl Basis {
    /// The control points the knots call for.
    pub fn points(&self) -> usize {
        self.knots.len().saturating_sub(self.order)
    }

    /// SGI's checks, in its order: the error number if the knots are unusable.
    pub fn check(&self) -> Option<u32> {
        let (k, n) = (self.order, self.knots.len());
        if !(1..=MAX_ORDER).contains(&k) {
            return Some(nurbs_error(1));
        }
        if n < 2 * k {
            return Some(nurbs_error(2));
        }
        if self.knots[k - 1] >= self.knots[n - k] {
            return Some(nurbs_error(3));
        }
        if self.knots.windows(2).any(|w| w[1] < w[0]) {
            return Some(nurbs_error(4));
        }
        let mut run = 1;
        for w in self.knots.windows(2) {
            run = if w[1] == w[0] { run + 1 } else { 1 };
            if run > k {
                return Some(nurbs_error(5));
            }
        }
        None
    }

    /// The non-empty knot spans of the valid range: (span index, start, end).
    fn spans(&self) -> Vec<(usize, f32, f32)> {
        let k = self.order;
        (k - 1..self.points()).filter(|&i| self.knots[i] < self.knots[i + 1]).map(|i| (i, self.knots[i], self.knots[i + 1])).collect()
    }

    /// Every Bézier piece (start, end, `order` points) by knot insertion in
    /// floats, as SGI converts (measured bit for bit): the range's end, the
    /// inner knots from right to left, then its start, each raised to
    /// multiplicity order − 1 by Boehm's rule Q = (1 − α)·P₋ + α·P with
    /// α = (x − tⱼ) / (tⱼ₊ₚ − tⱼ).
    fn bezier_by_insertion(&self, pts: &[Vec<f32>]) -> Vec<Piece32> {
        let (k, p) = (self.order, self.order - 1);
        let mut t = self.knots.clone();
        let mut q: Vec<Vec<f32>> = pts.to_vec();
        let (lo, hi) = (t[p], t[t.len() - k]);
        let mut inner: Vec<f32> = t.iter().copied().filter(|&x| lo < x && x < hi).collect();
        inner.dedup();
        let order: Vec<f32> = std::iter::once(hi).chain(inner.into_iter().rev()).chain(std::iter::once(lo)).collect();
        for x in order {
            let have = t.iter().filter(|&&y| y == x).count();
            for _ in have..p {
                // The span holding x: t[s] <= x < t[s + 1].
                let Some(s) = (0..t.len() - 1).rev().find(|&i| t[i] <= x && x < t[i + 1]) else { break };
                if s < p {
                    break;
                }
                let mut out = Vec::with_capacity(q.len() + 1);
                for j in 0..=q.len() {
                    if j + p <= s {
                        out.push(q[j].clone());
                    } else if j > s {
                        out.push(q[j - 1].clone());
                    } else if j < q.len() {
                        let alpha = (x - t[j]) / (t[j + p] - t[j]);
                        out.push(q[j - 1].iter().zip(&q[j]).map(|(a, b)| (1.0 - alpha) * a + alpha * b).collect());
                    } else {
                        // Past the last point (x at the end of an unclamped
                        // range): outside every piece, any value will do.
                        out.push(q[j - 1].clone());
                    }
                }
                q = out;
                t.insert(s + 1, x);
            }
        }
        (p..t.len() - k)
            .filter(|&i| t[i] < t[i + 1] && lo <= t[i] && t[i + 1] <= hi)
            .map(|i| (t[i], t[i + 1], q[i - p..=i].to_vec()))
            .collect()
    }

    /// The Bézier points of the piece on [a, b] inside span `i`: blossoms of
    /// the span's `order` control points (each `dims` floats, read through
    /// `point`) at (a…a, b…b).
    fn bezier(&self, i: usize, a: f64, b: f64, dims: usize, point: impl Fn(usize) -> Vec<f64>) -> Vec<Vec<f64>> {
        let p = self.order - 1;
        let t: Vec<f64> = self.knots.iter().map(|&x| x as f64).collect();
        (0..=p)
            .map(|j| {
                let mut d: Vec<Vec<f64>> = (0..=p).map(|r| point(i - p + r)).collect();
                for l in 1..=p {
                    let x = if l <= p - j { a } else { b };
                    for r in (l..=p).rev() {
                        let (lo, hi) = (t[i - p + r], t[i + 1 + r - l]);
                        let alpha = if hi > lo { (x - lo) / (hi - lo) } else { 0.0 };
                        let (head, tail) = d.split_at_mut(r);
                        for (x, &y) in tail[0].iter_mut().zip(&head[r - 1]).take(dims) {
                            *x = (1.0 - alpha) * y + alpha * *x;
                        }
                    }
                }
                d[p].clone()
            })
            .collect()
    }
}

/// gluNurbsCurve's data (also a trim curve with MAP1_TRIM_2/3).
#[derive(Clone, Debug)]
pub struct Curve {
    pub basis: Basis,
    pub target: u32,
    pub dims: usize,
    /// `basis.points()` points of `dims` floats.
    pub points: Vec<f32>,
}

/// gluNurbsSurface's data: points u-major, `dims` floats each.
#[derive(Clone, Debug)]
pub struct Surface {
    pub u: Basis,
    pub v: Basis,
    pub target: u32,
    pub dims: usize,
    pub points: Vec<f32>,
}

/// One piece of a trimming loop.
#[derive(Clone, Debug)]
pub enum TrimPiece {
    /// gluPwlCurve: (u, v) points (homogeneous ones divided already).
    Pwl(Vec<[f64; 2]>),
    Curve(Curve),
}

enum State {
    Idle,
    /// `nested`: surfaces begun inside the curve and not ended yet.
    Curve { curves: Vec<Curve>, nested: u32 },
    /// `bad`: a trim loop holds a curve of another type (nothing is drawn);
    /// `nested`: curves begun inside, `nested_used` whether there were any.
    Surface {
        surfaces: Vec<Surface>,
        loops: Vec<Vec<TrimPiece>>,
        trim: Option<Vec<TrimPiece>>,
        bad: bool,
        nested: u32,
        nested_used: bool,
    },
}

/// Where control points go for sampling: the matrices (column-major) and the viewport.
#[derive(Clone, Copy)]
struct Sampling {
    model: [f32; 16],
    proj: [f32; 16],
    viewport: [i32; 4],
}

pub struct Nurbs {
    pub props: Props,
    pub callbacks: Callbacks,
    sampling: Sampling,
    state: State,
}

impl Default for Nurbs {
    fn default() -> Nurbs {
        let id = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
        Nurbs {
            props: Props::default(),
            callbacks: Callbacks::default(),
            sampling: Sampling { model: id, proj: id, viewport: [0, 0, 1, 1] },
            state: State::Idle,
        }
    }
}

impl Nurbs {
    pub fn error(&self, code: u32) {
        if let Some(f) = self.callbacks.error {
            f(code)
        }
    }

    pub fn set_property(&mut self, which: u32, value: f32) {
        let p = &mut self.props;
        match which {
            AUTO_LOAD_MATRIX => p.auto_load = value != 0.0,
            CULLING => p.culling = value != 0.0,
            PARAMETRIC_TOLERANCE => p.parametric_tolerance = value,
            SAMPLING_TOLERANCE => p.sampling_tolerance = value,
            DISPLAY_MODE => match value as u32 {
                m @ (FILL | OUTLINE_POLYGON | OUTLINE_PATCH) if value == m as f32 => p.display_mode = m,
                _ => self.error(INVALID_VALUE),
            },
            SAMPLING_METHOD => match value as u32 {
                m @ (PATH_LENGTH | PARAMETRIC_ERROR | DOMAIN_DISTANCE | OBJECT_PATH_LENGTH | OBJECT_PARAMETRIC_ERROR)
                    if value == m as f32 =>
                {
                    p.sampling_method = m
                }
                _ => self.error(INVALID_VALUE),
            },
            // SGI keeps a negative step as 0.
            U_STEP => p.u_step = value.max(0.0),
            V_STEP => p.v_step = value.max(0.0),
            NURBS_MODE => match value as u32 {
                m @ (NURBS_TESSELLATOR | NURBS_RENDERER) if value == m as f32 => p.mode = m,
                _ => self.error(INVALID_ENUM),
            },
            _ => self.error(INVALID_ENUM),
        }
    }

    pub fn get_property(&self, which: u32) -> Option<f32> {
        let p = &self.props;
        Some(match which {
            AUTO_LOAD_MATRIX => p.auto_load as u32 as f32,
            CULLING => p.culling as u32 as f32,
            PARAMETRIC_TOLERANCE => p.parametric_tolerance,
            SAMPLING_TOLERANCE => p.sampling_tolerance,
            DISPLAY_MODE => p.display_mode as f32,
            SAMPLING_METHOD => p.sampling_method as f32,
            U_STEP => p.u_step,
            V_STEP => p.v_step,
            NURBS_MODE => p.mode as f32,
            _ => {
                self.error(INVALID_ENUM);
                return None;
            }
        })
    }

    pub fn load_sampling_matrices(&mut self, model: [f32; 16], proj: [f32; 16], viewport: [i32; 4]) {
        self.sampling = Sampling { model, proj, viewport };
    }

    fn auto_load(&mut self) {
        if self.props.auto_load {
            let model = gl::get_matrix(gl::MODELVIEW_MATRIX);
            let proj = gl::get_matrix(gl::PROJECTION_MATRIX);
            let viewport = gl::get_integers(gl::VIEWPORT);
            self.sampling = Sampling { model, proj, viewport };
        }
    }

    // The call sequence follows SGI's state machine as measured (scenario
    // `nurbs_sequences`): a misplaced begin restarts, an open trim is closed
    // by gluEndSurface, a curve or surface begun inside the other is only
    // counted, and a trim loop that is empty is error 18 (nothing drawn),
    // one that is not closed or holds a non-trim curve draws nothing.

    pub fn begin_surface(&mut self) {
        match &mut self.state {
            State::Idle => {
                self.auto_load();
                self.state = State::Surface {
                    surfaces: Vec::new(),
                    loops: Vec::new(),
                    trim: None,
                    bad: false,
                    nested: 0,
                    nested_used: false,
                };
            }
            State::Curve { nested, .. } => {
                *nested += 1;
                self.auto_load();
            }
            State::Surface { .. } => {
                self.error(nurbs_error(27));
                self.auto_load();
            }
        }
    }

    pub fn begin_curve(&mut self) {
        match &mut self.state {
            State::Idle => {
                self.auto_load();
                self.state = State::Curve { curves: Vec::new(), nested: 0 };
            }
            State::Curve { .. } => {
                self.error(nurbs_error(6));
                self.end_curve();
                self.begin_curve();
            }
            State::Surface { nested, nested_used, .. } => {
                *nested += 1;
                *nested_used = true;
                self.auto_load();
            }
        }
    }

    pub fn end_surface(&mut self) {
        if let State::Curve { nested, .. } = &mut self.state {
            if *nested > 0 {
                *nested -= 1;
                return;
            }
        }
        match std::mem::replace(&mut self.state, State::Idle) {
            State::Surface { surfaces, mut loops, trim, bad, nested_used, .. } => {
                if let Some(open) = trim {
                    self.error(nurbs_error(12));
                    loops.push(open);
                }
                if bad {
                    return;
                }
                if loops.iter().any(|l| l.is_empty()) {
                    return self.error(nurbs_error(18));
                }
                if nested_used && surfaces.is_empty() {
                    return self.error(nurbs_error(9));
                }
                self.draw_surfaces(&surfaces, &loops);
            }
            other => {
                self.state = other;
                self.error(nurbs_error(13));
            }
        }
    }

    pub fn end_curve(&mut self) {
        if let State::Surface { nested, .. } = &mut self.state {
            if *nested > 0 {
                *nested -= 1;
                return;
            }
        }
        match std::mem::replace(&mut self.state, State::Idle) {
            // SGI reports an empty curve as NURBS error 9.
            State::Curve { curves, .. } if curves.is_empty() => self.error(nurbs_error(9)),
            State::Curve { curves, .. } => self.draw_curves(&curves),
            other => {
                self.state = other;
                self.error(nurbs_error(7));
            }
        }
    }

    pub fn begin_trim(&mut self) {
        match &mut self.state {
            State::Surface { trim: trim @ None, .. } => *trim = Some(Vec::new()),
            State::Surface { trim, loops, .. } => {
                loops.push(trim.replace(Vec::new()).unwrap_or_default());
                self.error(nurbs_error(16));
            }
            _ => {
                self.error(nurbs_error(15));
                self.begin_surface();
                self.begin_trim();
            }
        }
    }

    pub fn end_trim(&mut self) {
        match &mut self.state {
            State::Surface { trim, loops, .. } if trim.is_some() => loops.push(trim.take().unwrap_or_default()),
            _ => self.error(nurbs_error(17)),
        }
    }

    /// gluPwlCurve: `points` is None for a type that is not a trim type.
    pub fn pwl_curve(&mut self, points: Option<Vec<[f64; 2]>>) {
        match (&mut self.state, points) {
            (State::Surface { trim: Some(pieces), .. }, Some(points)) => pieces.push(TrimPiece::Pwl(points)),
            (State::Surface { trim: Some(_), .. }, None) => self.error(nurbs_error(22)),
            _ => self.error(nurbs_error(19)),
        }
    }

    /// gluNurbsCurve: a curve of its own, or a piece of a trimming loop.
    pub fn curve(&mut self, curve: Curve) {
        if let Some(e) = curve.basis.check() {
            return self.error(e);
        }
        let trim_target = matches!(curve.target, MAP1_TRIM_2 | MAP1_TRIM_3);
        match &mut self.state {
            State::Surface { trim: Some(pieces), .. } if trim_target => pieces.push(TrimPiece::Curve(curve)),
            State::Surface { trim: Some(_), bad, .. } => *bad = true,
            State::Curve { curves, .. } if !trim_target => curves.push(curve),
            State::Idle if !trim_target => {
                self.begin_curve();
                self.curve(curve);
                self.end_curve();
            }
            _ => self.error(nurbs_error(22)),
        }
    }

    pub fn surface(&mut self, surface: Surface) {
        if let Some(e) = surface.u.check().or_else(|| surface.v.check()) {
            return self.error(e);
        }
        match &mut self.state {
            State::Surface { surfaces, trim: None, .. } => surfaces.push(surface),
            State::Idle => {
                self.begin_surface();
                self.surface(surface);
                self.end_surface();
            }
            _ => self.error(nurbs_error(22)),
        }
    }

    // ---- sampling ------------------------------------------------------

    fn object_space(&self) -> bool {
        matches!(self.props.sampling_method, OBJECT_PATH_LENGTH | OBJECT_PARAMETRIC_ERROR)
    }

    /// A control point where the tolerance is measured: window coordinates
    /// (or object coordinates for the GLU_OBJECT_* methods).
    fn sample_space(&self, p: &[f64]) -> [f32; 2] {
        let w = if p.len() == 4 { p[3] } else { 1.0 };
        let h = [p[0] as f32, p.get(1).copied().unwrap_or(0.0) as f32, p.get(2).copied().unwrap_or(0.0) as f32, w as f32];
        if self.object_space() {
            return [h[0] / h[3], h[1] / h[3]];
        }
        let m = self.sampling_matrix();
        let mut c = [0.0f32; 4];
        for (r, out) in c.iter_mut().enumerate() {
            *out = (0..4).fold(0.0f32, |acc, k| acc + m[k * 4 + r] * h[k]);
        }
        if c[3] == 0.0 {
            return [0.0, 0.0];
        }
        [c[0] / c[3], c[1] / c[3]]
    }

    /// Viewport × projection × modelview, in floats (column-major).
    fn sampling_matrix(&self) -> [f32; 16] {
        let s = &self.sampling;
        let mul = |a: &[f32; 16], b: &[f32; 16]| {
            let mut o = [0.0f32; 16];
            for c in 0..4 {
                for r in 0..4 {
                    o[c * 4 + r] = (0..4).fold(0.0f32, |acc, k| acc + a[k * 4 + r] * b[c * 4 + k]);
                }
            }
            o
        };
        let (x, y, w, h) = (s.viewport[0] as f32, s.viewport[1] as f32, s.viewport[2] as f32, s.viewport[3] as f32);
        // Distances only: the viewport's offset is left out.
        let _ = (x, y);
        let vp = [w / 2.0, 0.0, 0.0, 0.0, 0.0, h / 2.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
        mul(&vp, &mul(&s.proj, &s.model))
    }

    /// (order − 1) · max |ΔP| / tolerance over consecutive points of the
    /// rows; for the parametric-error methods, the steps that keep a chord
    /// within the tolerance of the curve, √(max |P''| / (8 · tolerance)) with
    /// |P''| ≤ (order − 1)(order − 2) · max |Δ²P| (our estimate: SGI's
    /// counts differ).
    fn bound(&self, rows: &[Vec<&Vec<f64>>]) -> f64 {
        let parametric = matches!(self.props.sampling_method, PARAMETRIC_ERROR | OBJECT_PARAMETRIC_ERROR);
        let mut max: f32 = 0.0;
        let mut order = 1;
        for row in rows {
            order = row.len();
            let w: Vec<[f32; 2]> = row.iter().map(|p| self.sample_space(p)).collect();
            if parametric {
                for t in w.windows(3) {
                    let (dx, dy) = (t[2][0] - 2.0 * t[1][0] + t[0][0], t[2][1] - 2.0 * t[1][1] + t[0][1]);
                    max = max.max((dx * dx + dy * dy).sqrt());
                }
            } else {
                for t in w.windows(2) {
                    let (dx, dy) = (t[0][0] - t[1][0], t[0][1] - t[1][1]);
                    max = max.max((dx * dx + dy * dy).sqrt());
                }
            }
        }
        let tol = if parametric { self.props.parametric_tolerance } else { self.props.sampling_tolerance };
        if tol <= 0.0 {
            return 1.0e6;
        }
        if parametric {
            let second = (order.saturating_sub(1) * order.saturating_sub(2)) as f64 * max as f64;
            return (second / (8.0 * tol as f64)).sqrt();
        }
        (1.0f32 / (tol / ((order - 1) as f32 * max))) as f64
    }

    /// Segments along one direction of a piece whose parameter range is
    /// `range`: grid cells across u or v, or the segments of a curve or a
    /// patch edge (measured: see the module doc).
    fn segments(&self, step: f32, range: f32, rows: &[Vec<&Vec<f64>>], kind: Count) -> i32 {
        if self.props.sampling_method == DOMAIN_DISTANCE {
            let x = step * range;
            let x = if x.is_finite() { x.min(1.0e6) } else { 1.0 };
            // Grids: whole cells; curves and edges: the range over the step
            // length (a float division: 2 / (1/7) is 13.99…), plus one.
            let y = range / (1.0 / step);
            let y = if y.is_finite() { y.min(1.0e6) } else { 1.0 };
            return match kind {
                Count::Line => (y.floor() as i32 + 1).max(2),
                _ => (x.floor() as i32).max(1),
            };
        }
        let b = self.bound(rows).min(1.0e6);
        match kind {
            Count::Line => (b.floor() as i32 + 1).max(2),
            Count::GridU => (2.0 * b).floor() as i32 + 2,
            Count::GridV => (2.0 * b).floor() as i32 + 1,
        }
    }

    // ---- curves --------------------------------------------------------

    fn draw_curves(&self, curves: &[Curve]) {
        // Without a vertex map SGI draws the newest map alone.
        let Some(main) = curves.iter().rev().find(|c| is_vertex(c.target)).or(curves.last()) else { return };
        if self.props.mode == NURBS_TESSELLATOR {
            return self.tessellate_curve(curves, main);
        }
        gl::push_attrib(gl::EVAL_BIT);
        for &(i, a, b) in &main.basis.spans() {
            for c in curves.iter().rev() {
                let pts = curve_piece(c, a, b, i);
                gl::map1(gl_target(c.target), a, b, c.dims, c.basis.order, &flat(&pts));
                gl::enable(gl_target(c.target));
            }
            let pts = curve_piece(main, a, b, i);
            self.curve_grids(&pts, a, b, 0);
        }
        gl::pop_attrib();
    }

    /// One curve piece's grids: under the path-length methods SGI halves a
    /// piece while its bound exceeds GLU_U_STEP (six times at most).
    fn curve_grids(&self, pts: &[Vec<f64>], a: f32, b: f32, depth: u32) {
        let path = self.props.sampling_method != DOMAIN_DISTANCE;
        if path && depth < 6 && self.bound(&[pts.iter().collect()]) > self.props.u_step as f64 {
            let (lo, hi) = split_bezier(pts);
            let m = 0.5 * (a + b);
            self.curve_grids(&lo, a, m, depth + 1);
            self.curve_grids(&hi, m, b, depth + 1);
            return;
        }
        let n = self.segments(self.props.u_step, b - a, &[pts.iter().collect()], Count::Line);
        gl::map_grid1(n, a, b);
        gl::eval_mesh1(gl::LINE, 0, n);
    }

    fn tessellate_curve(&self, curves: &[Curve], main: &Curve) {
        for &(i, a, b) in &main.basis.spans() {
            let pts = curve_piece(main, a, b, i);
            let n = self.segments(self.props.u_step, b - a, &[pts.iter().collect()], Count::Line).max(1);
            let others: Vec<(u32, Vec<Vec<f64>>)> =
                curves.iter().filter(|c| !is_vertex(c.target)).map(|c| (c.target, curve_piece(c, a, b, i))).collect();
            // SGI enables the maps it does not load (and pushes no attributes).
            curves.iter().rev().for_each(|c| gl::enable(gl_target(c.target)));
            self.cb_begin(gl::LINE_STRIP);
            for u in steps(a, b, n) {
                let t = (u as f64 - a as f64) / (b as f64 - a as f64);
                for (target, p) in &others {
                    self.cb_attribute(*target, &de_casteljau(p, t));
                }
                self.cb_vertex(&de_casteljau(&pts, t));
            }
            self.cb_end();
        }
    }

    // ---- surfaces ------------------------------------------------------

    fn draw_surfaces(&self, surfaces: &[Surface], loops: &[Vec<TrimPiece>]) {
        let Some(main) = surfaces.iter().rev().find(|s| is_vertex(s.target)).or(surfaces.last()) else { return };
        let mut trims = trim_loops(self, loops);
        if trims.as_ref().is_some_and(|l| l.len() < loops.len()) {
            return; // a loop that does not close: SGI draws nothing
        }
        // A single counter-clockwise loop round the whole domain trims
        // nothing: SGI then takes the loop's points as the edge samples.
        let single = main.u.spans().len() == 1 && main.v.spans().len() == 1;
        let domain = (main.u.spans()[0].1, main.u.spans()[0].2, main.v.spans()[0].1, main.v.spans()[0].2);
        // A frame loop with holes inside: the frame's fans as above, the
        // holes cut out of the inner grid's cells (our own drawing there).
        let mut holes: Vec<Vec<[f64; 2]>> = Vec::new();
        let mut frame = None;
        if let (Some(l), true, false) = (&trims, single, self.props.sampling_method == DOMAIN_DISTANCE) {
            if let Some(k) = l.iter().position(|lp| domain_frame(lp, domain).is_some()) {
                frame = domain_frame(&l[k], domain);
                holes = l.iter().enumerate().filter(|&(i, _)| i != k).map(|(_, h)| h.clone()).collect();
            }
        }
        if frame.is_some() {
            trims = None;
        }
        let tessellator = self.props.mode == NURBS_TESSELLATOR;
        let mode = if self.props.display_mode == FILL { gl::FILL } else { gl::LINE };
        let mut saved = [gl::FILL as i32; 4];
        gl::push_attrib(gl::EVAL_BIT);
        if !tessellator {
            saved = gl::get_integers(gl::POLYGON_MODE);
            gl::polygon_mode(gl::FRONT_AND_BACK, mode);
        }
        for &(iu, u0, u1) in &main.u.spans() {
            for &(iv, v0, v1) in &main.v.spans() {
                let patch = Patch { u: (u0, u1), v: (v0, v1) };
                let pieces: Vec<(u32, usize, [usize; 2], Net)> = surfaces
                    .iter()
                    .rev()
                    .map(|s| {
                        let (su, sv) = (span_of(&s.u, u0, u1).unwrap_or(iu), span_of(&s.v, v0, v1).unwrap_or(iv));
                        (s.target, s.dims, [s.u.order, s.v.order], surface_piece(s, patch, su, sv))
                    })
                    .collect();
                let vertex = surface_piece(main, patch, iu, iv);
                let (u_rows, v_rows) = rows(&vertex);
                let grid = if self.props.display_mode != OUTLINE_PATCH && trims.is_none() { (Count::GridU, Count::GridV) } else { (Count::Line, Count::Line) };
                let nu = self.segments(self.props.u_step, u1 - u0, &u_rows, grid.0);
                let nv = self.segments(self.props.v_step, v1 - v0, &v_rows, grid.1);
                let maps: Vec<(u32, Vec<Vec<Vec<f64>>>)> = pieces.iter().map(|p| (p.0, p.3.clone())).collect();
                let sink = Sink { nurbs: self, tess: tessellator.then_some((&maps[..], patch)) };
                for (target, dims, order, pts) in &pieces {
                    if tessellator {
                        // SGI enables the map it does not load.
                        gl::enable(gl_target(*target));
                        continue;
                    }
                    let mut flat_pts = Vec::with_capacity(order[0] * order[1] * dims);
                    for col in pts {
                        for p in col {
                            flat_pts.extend(p.iter().map(|&x| x as f32));
                        }
                    }
                    let t = gl_target(*target);
                    gl::map2(t, (u0, u1), order[1] * dims, order[0], (v0, v1), *dims, order[1], &flat_pts);
                    gl::enable(t);
                }
                if self.props.display_mode == OUTLINE_PATCH {
                    let edge = |rows: &[Vec<&Vec<f64>>], step, range| self.segments(step, range, rows, Count::Line);
                    let left = edge(&v_rows[..1], self.props.v_step, v1 - v0);
                    let top = edge(&u_rows[u_rows.len() - 1..], self.props.u_step, u1 - u0);
                    let right = edge(&v_rows[v_rows.len() - 1..], self.props.v_step, v1 - v0);
                    let bottom = edge(&u_rows[..1], self.props.u_step, u1 - u0);
                    outline_edge((u0, v0), (u0, v1), left);
                    outline_edge((u0, v1), (u1, v1), top);
                    outline_edge((u1, v1), (u1, v0), right);
                    outline_edge((u1, v0), (u0, v0), bottom);
                } else if let Some(trims) = &trims {
                    let (nu, nv) = (nu.max(1) * 2, nv.max(1) * 2);
                    trim_cells(&sink, trims, patch, nu, nv, mode);
                } else if self.props.sampling_method == DOMAIN_DISTANCE {
                    sink.grid(&steps(u0, u1, nu), &steps(v0, v1, nv), mode);
                } else {
                    self.path_patch(&sink, &vertex, patch, mode, 0, frame.as_ref(), &holes);
                }
            }
        }
        gl::pop_attrib();
        if !tessellator {
            gl::polygon_mode(gl::FRONT, saved[0] as u32);
            gl::polygon_mode(gl::BACK, saved[1] as u32);
        }
    }

    /// A surface piece (or part of one) under the path-length methods, as
    /// SGI draws it: a grid inset by one cell, evaluated by glEvalMesh2, and
    /// each of the four edges, sampled at its own rate, zipped to the grid's
    /// outer row or column with triangle fans. A part whose u grid would
    /// exceed GLU_U_STEP cells is halved first, as SGI does (the grids then
    /// match SGI's, the fans SGI adds where the halves meet are not made).
    #[allow(clippy::too_many_arguments)]
    fn path_patch(
        &self, sink: &Sink, pts: &[Vec<Vec<f64>>], patch: Patch, mode: u32, depth: u32, frame: Option<&[Vec<f32>; 4]>,
        holes: &[Vec<[f64; 2]>],
    ) {
        let (u_rows, v_rows) = rows(pts);
        let (u0, u1) = patch.u;
        let (v0, v1) = patch.v;
        let nu = self.segments(self.props.u_step, u1 - u0, &u_rows, Count::GridU);
        let nv = self.segments(self.props.v_step, v1 - v0, &v_rows, Count::GridV);
        // (Measured: the u grid of ⌊2b⌋ + 2 cells splits once ⌊2b⌋ + 1 > the step.)
        if depth < 12 && (nu - 1) as f32 > self.props.u_step {
            // Halved across v, then each half across u if its u grid is
            // still too fine (SGI's order; only the u count decides).
            let (um, vm) = (0.5 * (u0 + u1), 0.5 * (v0 + v1));
            let (lo, hi) = split_patch_v(pts);
            for (half, v) in [(lo, (v0, vm)), (hi, (vm, v1))] {
                let (half_u_rows, _) = rows(&half);
                let half_nu = self.segments(self.props.u_step, u1 - u0, &half_u_rows, Count::GridU);
                if (half_nu - 1) as f32 > self.props.u_step {
                    let (a, b) = split_patch_u(&half);
                    self.path_patch(sink, &a, Patch { u: (u0, um), v }, mode, depth + 2, None, holes);
                    self.path_patch(sink, &b, Patch { u: (um, u1), v }, mode, depth + 2, None, holes);
                } else {
                    self.path_patch(sink, &half, Patch { u: (u0, u1), v }, mode, depth + 1, None, holes);
                }
            }
            return;
        }
        let edge = |rows: &[Vec<&Vec<f64>>], range| self.segments(self.props.u_step, range, rows, Count::Line);
        let [top, bottom, left, right] = match frame {
            Some(f) => f.clone(),
            None => [
                steps(u0, u1, edge(&u_rows[u_rows.len() - 1..], u1 - u0)),
                steps(u0, u1, edge(&u_rows[..1], u1 - u0)),
                steps(v0, v1, edge(&v_rows[..1], v1 - v0)),
                steps(v0, v1, edge(&v_rows[v_rows.len() - 1..], v1 - v0)),
            ],
        };
        let gu = steps(u0, u1, nu);
        let gv = steps(v0, v1, nv);
        if gu.len() < 3 || gv.len() < 3 {
            // No inner grid row or column: not SGI's drawing (it has a path of
            // its own for pieces smaller than the tolerance).
            return sink.grid(&gu, &gv, mode);
        }
        let (inner_u, inner_v) = (&gu[1..gu.len() - 1], &gv[1..gv.len() - 1]);
        let (g_top, g_bottom) = (gv[gv.len() - 2], gv[1]);
        let (g_left, g_right) = (gu[1], gu[gu.len() - 2]);
        let fits = holes.iter().flatten().all(|p| {
            (inner_u[0] as f64) < p[0] && p[0] < inner_u[inner_u.len() - 1] as f64 && (inner_v[0] as f64) < p[1]
                && p[1] < inner_v[inner_v.len() - 1] as f64
        });
        if !fits {
            // A hole reaching into the edge band: the whole part by cells.
            let frame = vec![[u0 as f64, v0 as f64], [u1 as f64, v0 as f64], [u1 as f64, v1 as f64], [u0 as f64, v1 as f64]];
            let loops: Vec<Vec<[f64; 2]>> = std::iter::once(frame).chain(holes.iter().cloned()).collect();
            let us: Vec<f64> = gu.iter().map(|&x| x as f64).collect();
            let vs: Vec<f64> = gv.iter().map(|&x| x as f64).collect();
            return cut_cells(sink, &loops, &us, &vs, 0, mode);
        }
        zip_edge(sink, &top, inner_u, |s| (s, v1), |s| (s, g_top), false, false);
        zip_edge(sink, &bottom, inner_u, |s| (s, v0), |s| (s, g_bottom), true, true);
        zip_edge(sink, &left, inner_v, |s| (u0, s), |s| (g_left, s), false, false);
        zip_edge(sink, &right, inner_v, |s| (u1, s), |s| (g_right, s), true, true);
        if !holes.is_empty() {
            let us: Vec<f64> = inner_u.iter().map(|&x| x as f64).collect();
            let vs: Vec<f64> = inner_v.iter().map(|&x| x as f64).collect();
            if us.len() > 1 && vs.len() > 1 {
                cut_cells(sink, holes, &us, &vs, 1, mode);
            }
        } else if nu > 2 && nv > 2 {
            sink.grid(inner_u, inner_v, mode);
        }
    }

    fn cb_begin(&self, mode: u32) {
        let c = &self.callbacks;
        if let Some(f) = c.begin_data {
            f(mode, c.user_data)
        } else if let Some(f) = c.begin {
            f(mode)
        }
    }
    fn cb_end(&self) {
        let c = &self.callbacks;
        if let Some(f) = c.end_data {
            f(c.user_data)
        } else if let Some(f) = c.end {
            f()
        }
    }
    fn cb_vertex(&self, p: &[f64]) {
        let v = homogeneous_to_3(p);
        let c = &self.callbacks;
        if let Some(f) = c.vertex_data {
            f(v.as_ptr(), c.user_data)
        } else if let Some(f) = c.vertex {
            f(v.as_ptr())
        }
    }
    fn cb_attribute(&self, target: u32, p: &[f64]) {
        let mut v = [0.0f32; 4];
        for (o, x) in v.iter_mut().zip(p) {
            *o = *x as f32;
        }
        let c = &self.callbacks;
        let (plain, data) = match target {
            0x0D92 | 0x0DB2 => (c.normal, c.normal_data),
            0x0D90 | 0x0DB0 => (c.color, c.color_data),
            0x0D93..=0x0D96 | 0x0DB3..=0x0DB6 => (c.texture, c.texture_data),
            _ => (None, None),
        };
        if let Some(f) = data {
            f(v.as_ptr(), c.user_data)
        } else if let Some(f) = plain {
            f(v.as_ptr())
        }
    }
}

/// Where a surface's primitives go: GL's evaluators (glEvalCoord2f, the
/// grid by glMapGrid2d + glEvalMesh2), or in GLU_NURBS_TESSELLATOR mode the
/// caller's callbacks with points we evaluate (the piece's maps and domain).
struct Sink<'a> {
    nurbs: &'a Nurbs,
    tess: Option<(&'a [(u32, Net)], Patch)>,
}

impl Sink<'_> {
    fn begin(&self, mode: u32) {
        match self.tess {
            None => gl::begin(mode),
            Some(_) => self.nurbs.cb_begin(mode),
        }
    }
    fn end(&self) {
        match self.tess {
            None => gl::end(),
            Some(_) => self.nurbs.cb_end(),
        }
    }
    fn point(&self, u: f32, v: f32) {
        let Some((maps, patch)) = self.tess else { return gl::eval_coord2(u, v) };
        let s = (u as f64 - patch.u.0 as f64) / (patch.u.1 as f64 - patch.u.0 as f64);
        let t = (v as f64 - patch.v.0 as f64) / (patch.v.1 as f64 - patch.v.0 as f64);
        let mut normal_map = false;
        for (target, pts) in maps.iter().filter(|m| !is_vertex(m.0)) {
            normal_map |= matches!(target, 0x0DB2);
            self.nurbs.cb_attribute(*target, &eval_patch(pts, s, t));
        }
        if let Some((_, pts)) = maps.iter().find(|m| is_vertex(m.0)) {
            if !normal_map {
                let n = patch_normal(pts, s, t);
                self.nurbs.cb_attribute(0x0DB2, &n);
            }
            self.nurbs.cb_vertex(&eval_patch(pts, s, t));
        }
    }
    /// The grid over `us` × `vs` (ascending). GL: one glMapGrid2d (v from
    /// the top) and glEvalMesh2. Callbacks: quad strips across the longer
    /// side, as SGI's tessellator mode sends them (measured).
    fn grid(&self, us: &[f32], vs: &[f32], mode: u32) {
        let (nu, nv) = (us.len() - 1, vs.len() - 1);
        if self.tess.is_none() {
            gl::map_grid2(nu as i32, us[0] as f64, us[nu] as f64, nv as i32, vs[nv] as f64, vs[0] as f64);
            return gl::eval_mesh2(mode, 0, nu as i32, 0, nv as i32);
        }
        if nu >= nv {
            for i in 0..nu {
                self.begin(gl::QUAD_STRIP);
                for &v in vs {
                    self.point(us[i], v);
                    self.point(us[i + 1], v);
                }
                self.end();
            }
        } else {
            for j in (0..nv).rev() {
                self.begin(gl::QUAD_STRIP);
                for &u in us.iter().rev() {
                    self.point(u, vs[j]);
                    self.point(u, vs[j + 1]);
                }
                self.end();
            }
        }
    }
}

/// The unit normal of a Bézier patch at (s, t): ∂P/∂u × ∂P/∂v of the
/// projected (rational) surface.
fn patch_normal(pts: &[Vec<Vec<f64>>], s: f64, t: f64) -> Vec<f64> {
    let h = 1e-6;
    let proj = |p: Vec<f64>| {
        let w = if p.len() == 4 && p[3] != 0.0 { p[3] } else { 1.0 };
        [p[0] / w, p[1] / w, p.get(2).copied().unwrap_or(0.0) / w]
    };
    let at = |s: f64, t: f64| proj(eval_patch(pts, s.clamp(0.0, 1.0), t.clamp(0.0, 1.0)));
    let diff = |a: [f64; 3], b: [f64; 3], d: f64| [(b[0] - a[0]) / d, (b[1] - a[1]) / d, (b[2] - a[2]) / d];
    let (s0, s1) = ((s - h).max(0.0), (s + h).min(1.0));
    let (t0, t1) = ((t - h).max(0.0), (t + h).min(1.0));
    let du = diff(at(s0, t), at(s1, t), s1 - s0);
    let dv = diff(at(s, t0), at(s, t1), t1 - t0);
    let n = [du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0]];
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if len > 0.0 { n.iter().map(|x| x / len).collect() } else { vec![0.0, 0.0, 1.0] }
}

/// A Bézier patch's points, [u index][v index][coordinate].
type Net = Vec<Vec<Vec<f64>>>;
/// One Bézier piece of a basis: its range and points.
type Piece32 = (f32, f32, Vec<Vec<f32>>);

#[derive(Clone, Copy, PartialEq)]
enum Count {
    GridU,
    GridV,
    Line,
}

#[derive(Clone, Copy)]
struct Patch {
    u: (f32, f32),
    v: (f32, f32),
}

fn gl_target(target: u32) -> u32 {
    target
}

fn homogeneous_to_3(p: &[f64]) -> [f32; 3] {
    let w = if p.len() == 4 && p[3] != 0.0 { p[3] } else { 1.0 };
    [(p[0] / w) as f32, (p[1] / w) as f32, (p.get(2).copied().unwrap_or(0.0) / w) as f32]
}

fn flat(pts: &[Vec<f64>]) -> Vec<f32> {
    pts.iter().flat_map(|p| p.iter().map(|&x| x as f32)).collect()
}

/// The span of `basis` holding [a, b] (None: outside every span).
fn span_of(basis: &Basis, a: f32, b: f32) -> Option<usize> {
    let mid = 0.5 * (a as f64 + b as f64);
    basis.spans().into_iter().find(|&(_, x, y)| (x as f64) <= mid && mid <= y as f64).map(|(i, _, _)| i)
}

fn curve_piece(c: &Curve, a: f32, b: f32, span: usize) -> Vec<Vec<f64>> {
    let pts: Vec<Vec<f32>> = c.points.chunks(c.dims).map(|p| p.to_vec()).collect();
    if let Some(piece) = c.basis.bezier_by_insertion(&pts).into_iter().find(|p| p.0 == a && p.1 == b) {
        return piece.2.into_iter().map(|p| p.into_iter().map(f64::from).collect()).collect();
    }
    // [a, b] is not one of the curve's own pieces (a map given with other
    // knots than the vertex map's): blossoms on the span holding it.
    let span = span_of(&c.basis, a, b).unwrap_or(span);
    c.basis.bezier(span, a as f64, b as f64, c.dims, |k| c.points[k * c.dims..(k + 1) * c.dims].iter().map(|&x| x as f64).collect())
}

/// The Bézier points [i][j] (u index, v index) of surface `s` on the patch:
/// knot insertion along u for every v index, then along v (SGI's order and
/// rounding) when the patch is one of the surface's own
/// pieces, else blossoms.
fn surface_piece(s: &Surface, patch: Patch, su: usize, sv: usize) -> Vec<Vec<Vec<f64>>> {
    let (nu, nv, d) = (s.u.points(), s.v.points(), s.dims);
    let (ku, kv) = (s.u.order, s.v.order);
    let u_pieces = |j: usize| {
        let col: Vec<Vec<f32>> = (0..nu).map(|i| s.points[(i * nv + j) * d..(i * nv + j + 1) * d].to_vec()).collect();
        s.u.bezier_by_insertion(&col)
    };
    let first = u_pieces(0);
    if let Some(uk) = first.iter().position(|p| p.0 == patch.u.0 && p.1 == patch.u.1) {
        let cols: Vec<Vec<Vec<f32>>> = (0..nv).map(|j| u_pieces(j).swap_remove(uk).2).collect();
        let rows: Vec<Vec<Piece32>> =
            (0..ku).map(|i| s.v.bezier_by_insertion(&cols.iter().map(|c| c[i].clone()).collect::<Vec<_>>())).collect();
        if let Some(vk) = rows[0].iter().position(|p| p.0 == patch.v.0 && p.1 == patch.v.1) {
            let mut out = vec![vec![Vec::new(); kv]; ku];
            for (i, row) in rows.iter().enumerate() {
                for (j, p) in row[vk].2.iter().enumerate() {
                    out[i][j] = p.iter().map(|&x| x as f64).collect();
                }
            }
            return out;
        }
    }
    let rows: Vec<Vec<Vec<f64>>> = (0..nu)
        .map(|i| {
            s.v.bezier(sv, patch.v.0 as f64, patch.v.1 as f64, d, |j| {
                s.points[(i * nv + j) * d..(i * nv + j + 1) * d].iter().map(|&x| x as f64).collect()
            })
        })
        .collect();
    let mut out = vec![vec![Vec::new(); kv]; ku];
    for j in 0..kv {
        let col = s.u.bezier(su, patch.u.0 as f64, patch.u.1 as f64, d, |i| rows[i][j].clone());
        for (i, p) in col.into_iter().enumerate() {
            out[i][j] = p;
        }
    }
    out
}

fn de_casteljau(pts: &[Vec<f64>], t: f64) -> Vec<f64> {
    let mut d: Vec<Vec<f64>> = pts.to_vec();
    for l in 1..d.len() {
        for r in 0..d.len() - l {
            for c in 0..d[r].len() {
                d[r][c] = (1.0 - t) * d[r][c] + t * d[r + 1][c];
            }
        }
    }
    d.swap_remove(0)
}

fn eval_patch(p: &[Vec<Vec<f64>>], s: f64, t: f64) -> Vec<f64> {
    let col: Vec<Vec<f64>> = p.iter().map(|row| de_casteljau(row, t)).collect();
    de_casteljau(&col, s)
}

/// A GLU_OUTLINE_PATCH edge: a line strip of `n` segments by glEvalCoord2f.
/// The parameters are summed step by step from the lower end of the range
/// (SGI's rounding), whichever way the edge runs.
fn outline_edge(a: (f32, f32), b: (f32, f32), n: i32) {
    let n = n.max(1);
    let steps = |x: f32, y: f32| -> Vec<f32> {
        if x == y {
            return vec![x; n as usize + 1];
        }
        let (lo, hi) = (x.min(y), x.max(y));
        let du = (hi - lo) / n as f32;
        let mut t = Vec::with_capacity(n as usize + 1);
        let mut u = lo;
        for _ in 0..n {
            t.push(u);
            u += du;
        }
        t.push(hi);
        if x > y {
            t.reverse();
        }
        t
    };
    let (us, vs) = (steps(a.0, b.0), steps(a.1, b.1));
    gl::begin(gl::LINE_STRIP);
    for (u, v) in us.into_iter().zip(vs) {
        gl::eval_coord2(u, v);
    }
    gl::end();
}

/// The control rows of a Bézier patch: along u (one per v index) and along v.
#[allow(clippy::type_complexity)]
fn rows(pts: &[Vec<Vec<f64>>]) -> (Vec<Vec<&Vec<f64>>>, Vec<Vec<&Vec<f64>>>) {
    let (ku, kv) = (pts.len(), pts[0].len());
    let u_rows = (0..kv).map(|j| (0..ku).map(|i| &pts[i][j]).collect()).collect();
    let v_rows = pts.iter().map(|col| col.iter().collect()).collect();
    (u_rows, v_rows)
}

/// A Bézier curve's halves (de Casteljau at ½).
fn split_bezier(pts: &[Vec<f64>]) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let mut lo = Vec::with_capacity(pts.len());
    let mut hi = Vec::with_capacity(pts.len());
    let mut d: Vec<Vec<f64>> = pts.to_vec();
    while !d.is_empty() {
        lo.push(d[0].clone());
        hi.push(d[d.len() - 1].clone());
        d = d.windows(2).map(|w| w[0].iter().zip(&w[1]).map(|(a, b)| 0.5 * (a + b)).collect()).collect();
    }
    hi.reverse();
    (lo, hi)
}

#[allow(clippy::type_complexity)]
fn split_patch_u(pts: &[Vec<Vec<f64>>]) -> (Vec<Vec<Vec<f64>>>, Vec<Vec<Vec<f64>>>) {
    let (ku, kv) = (pts.len(), pts[0].len());
    let mut lo = vec![vec![Vec::new(); kv]; ku];
    let mut hi = lo.clone();
    for j in 0..kv {
        let col: Vec<Vec<f64>> = (0..ku).map(|i| pts[i][j].clone()).collect();
        let (a, b) = split_bezier(&col);
        for i in 0..ku {
            lo[i][j] = a[i].clone();
            hi[i][j] = b[i].clone();
        }
    }
    (lo, hi)
}

#[allow(clippy::type_complexity)]
fn split_patch_v(pts: &[Vec<Vec<f64>>]) -> (Vec<Vec<Vec<f64>>>, Vec<Vec<Vec<f64>>>) {
    pts.iter().map(|row| split_bezier(row)).unzip()
}

/// `n` steps from `lo` to `hi` as SGI counts them: the step added up in
/// floats, the last point exactly `hi`.
fn steps(lo: f32, hi: f32, n: i32) -> Vec<f32> {
    let n = n.max(1);
    let du = (hi - lo) / n as f32;
    let mut out = Vec::with_capacity(n as usize + 1);
    let mut u = lo;
    for _ in 0..n {
        out.push(u);
        u += du;
    }
    out.push(hi);
    out
}

/// Zips an edge's samples `edge` (parameters along it, both ends included)
/// to the inner grid's parallel row `grid` with triangle fans: each edge
/// sample fans over the previous one and the grid points before it, and a
/// triangle centred on the next grid point closes the gap. `reversed`
/// lists each fan's rim backwards (the bottom and right edges, so every
/// triangle keeps SGI's orientation).
/// A grid point level with an edge sample goes with it on the u edges
/// (`inclusive`), after it on the v edges (measured).
fn zip_edge(
    sink: &Sink, edge: &[f32], grid: &[f32], on_edge: impl Fn(f32) -> (f32, f32), on_grid: impl Fn(f32) -> (f32, f32), reversed: bool,
    inclusive: bool,
) {
    let fan = |centre: (f32, f32), rim: &mut Vec<(f32, f32)>| {
        if reversed {
            rim.reverse();
        }
        sink.begin(gl::TRIANGLE_FAN);
        sink.point(centre.0, centre.1);
        for p in rim.iter() {
            sink.point(p.0, p.1);
        }
        sink.end();
    };
    let n = edge.len() - 1;
    let mut j = 0;
    for k in 1..=n {
        let mut rim = vec![on_edge(edge[k - 1])];
        while j < grid.len() && (k == n || grid[j] < edge[k] || (inclusive && grid[j] == edge[k])) {
            rim.push(on_grid(grid[j]));
            j += 1;
        }
        if rim.len() == 1 {
            // No grid point before this sample: the triangle on the edge
            // segment is centred on the nearest grid point instead.
            let g = grid[j.min(grid.len() - 1)];
            fan(on_grid(g), &mut vec![on_edge(edge[k]), on_edge(edge[k - 1])]);
            continue;
        }
        fan(on_edge(edge[k]), &mut rim);
        if k < n && j < grid.len() {
            fan(on_grid(grid[j]), &mut vec![on_edge(edge[k]), on_grid(grid[j - 1])]);
        }
    }
}

// ---- trimming ---------------------------------------------------------

/// If `poly` runs counter-clockwise round the rectangle `d` = (u0, u1, v0,
/// v1) along its sides only, through all four corners: its points on the
/// top, bottom, left and right sides, ascending.
fn domain_frame(poly: &[[f64; 2]], d: (f32, f32, f32, f32)) -> Option<[Vec<f32>; 4]> {
    let (u0, u1, v0, v1) = (d.0 as f64, d.1 as f64, d.2 as f64, d.3 as f64);
    let on_side = |p: [f64; 2]| (p[0] == u0 || p[0] == u1) && (v0..=v1).contains(&p[1])
        || (p[1] == v0 || p[1] == v1) && (u0..=u1).contains(&p[0]);
    if !poly.iter().all(|&p| on_side(p)) {
        return None;
    }
    let area: f64 = (0..poly.len()).map(|i| {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        a[0] * b[1] - b[0] * a[1]
    }).sum();
    let full = 2.0 * (u1 - u0) * (v1 - v0);
    if (area - full).abs() > 1e-9 * full.abs().max(1.0) {
        return None;
    }
    let side = |pick: &dyn Fn([f64; 2]) -> Option<f64>| {
        let mut v: Vec<f32> = poly.iter().filter_map(|&p| pick(p)).map(|x| x as f32).collect();
        v.sort_by(f32::total_cmp);
        v.dedup();
        v
    };
    Some([
        side(&|p| (p[1] == v1).then_some(p[0])),
        side(&|p| (p[1] == v0).then_some(p[0])),
        side(&|p| (p[0] == u0).then_some(p[1])),
        side(&|p| (p[0] == u1).then_some(p[1])),
    ])
}

/// The trimming loops as closed polylines in the domain (NURBS trim curves
/// sampled by the curve rule); None when there are none.
fn trim_loops(nurbs: &Nurbs, loops: &[Vec<TrimPiece>]) -> Option<Vec<Vec<[f64; 2]>>> {
    if loops.is_empty() {
        return None;
    }
    let out: Vec<Vec<[f64; 2]>> = loops
        .iter()
        .map(|pieces| {
            let mut poly: Vec<[f64; 2]> = Vec::new();
            for piece in pieces {
                let pts: Vec<[f64; 2]> = match piece {
                    TrimPiece::Pwl(p) => p.clone(),
                    TrimPiece::Curve(c) => {
                        let mut v = Vec::new();
                        for &(i, a, b) in &c.basis.spans() {
                            let bez = curve_piece(c, a, b, i);
                            // Trim curves live in the domain: sampled by their
                            // control polygon's length there, densely.
                            let _ = nurbs;
                            let len: f64 = bez.windows(2).map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1])).sum();
                            let n = ((64.0 * len).ceil() as i32).clamp(8, 256);
                            for s in 0..=n {
                                let p = de_casteljau(&bez, s as f64 / n as f64);
                                let w = if c.dims == 3 && p[2] != 0.0 { p[2] } else { 1.0 };
                                v.push([p[0] / w, p[1] / w]);
                            }
                        }
                        v
                    }
                };
                for p in pts {
                    if poly.last() != Some(&p) {
                        poly.push(p);
                    }
                }
            }
            let closed = poly.len() > 1 && {
                let (a, b) = (poly[0], poly[poly.len() - 1]);
                (a[0] - b[0]).abs() <= 1e-6 && (a[1] - b[1]).abs() <= 1e-6
            };
            if !closed {
                return Vec::new(); // dropped below: the caller draws nothing
            }
            poly.pop();
            poly
        })
        .filter(|p| p.len() >= 3)
        .collect();
    Some(out)
}

/// A trimmed patch, our own way (SGI's triangulation is not reproduced):
/// the domain is cut into `nu` × `nv` cells; a cell no trim edge crosses is
/// drawn whole if its centre is inside (nonzero winding of the loops: outer
/// loops counter-clockwise, holes clockwise, as GLU asks), and a crossed
/// cell is intersected with the loops by the polygon tessellator (the cell
/// as one more contour, winding ≥ 2). Everything is drawn as triangles of
/// glEvalCoord2f, so GL evaluates every map at the same points.
fn trim_cells(sink: &Sink, loops: &[Vec<[f64; 2]>], patch: Patch, nu: i32, nv: i32, mode: u32) {
    let (u0, u1) = (patch.u.0 as f64, patch.u.1 as f64);
    let (v0, v1) = (patch.v.0 as f64, patch.v.1 as f64);
    let us: Vec<f64> = (0..=nu).map(|i| u0 + (u1 - u0) * i as f64 / nu as f64).collect();
    let vs: Vec<f64> = (0..=nv).map(|j| v0 + (v1 - v0) * j as f64 / nv as f64).collect();
    cut_cells(sink, loops, &us, &vs, 0, mode)
}

/// The cells between consecutive `us` and `vs` inside the region the loops
/// bound (`base` 1: inside the grid unless inside a hole; 0: inside the
/// outer loops), drawn as triangles of glEvalCoord2f.
fn cut_cells(sink: &Sink, loops: &[Vec<[f64; 2]>], us: &[f64], vs: &[f64], base: i32, mode: u32) {
    let edges: Vec<([f64; 2], [f64; 2])> =
        loops.iter().flat_map(|l| (0..l.len()).map(move |i| (l[i], l[(i + 1) % l.len()]))).collect();
    let winding = |p: [f64; 2]| {
        let mut w = 0;
        for &(a, b) in &edges {
            if (a[1] <= p[1]) != (b[1] <= p[1]) {
                let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
                if x > p[0] {
                    w += if b[1] > a[1] { 1 } else { -1 };
                }
            }
        }
        w
    };
    let mut tris: Vec<[[f64; 2]; 3]> = Vec::new();
    let mut cut: Vec<[[f64; 2]; 4]> = Vec::new();
    for j in 0..vs.len() - 1 {
        for i in 0..us.len() - 1 {
            let (a, b, c, d) = (us[i], us[i + 1], vs[j], vs[j + 1]);
            let crossed = edges.iter().any(|&(p, q)| {
                p[0].min(q[0]) <= b && p[0].max(q[0]) >= a && p[1].min(q[1]) <= d && p[1].max(q[1]) >= c
            });
            if crossed {
                cut.push([[a, c], [b, c], [b, d], [a, d]]);
            } else if base + winding([0.5 * (a + b), 0.5 * (c + d)]) != 0 {
                tris.push([[a, c], [b, c], [b, d]]);
                tris.push([[a, c], [b, d], [a, d]]);
            }
        }
    }
    for cell in &cut {
        tris.extend(clip_cell(loops, cell, base));
    }
    if mode == gl::LINE {
        for t in &tris {
            sink.begin(0x0002); // GL_LINE_LOOP
            t.iter().for_each(|p| sink.point(p[0] as f32, p[1] as f32));
            sink.end();
        }
    } else if !tris.is_empty() {
        sink.begin(gl::TRIANGLES);
        tris.iter().flatten().for_each(|p| sink.point(p[0] as f32, p[1] as f32));
        sink.end();
    }
}

/// The triangles of `cell` ∩ (the region the loops enclose).
fn clip_cell(loops: &[Vec<[f64; 2]>], cell: &[[f64; 2]], base: i32) -> Vec<[[f64; 2]; 3]> {
    struct Out {
        verts: Vec<[f64; 2]>,
        current: Vec<usize>,
        mode: u32,
        tris: Vec<[[f64; 2]; 3]>,
    }
    impl tess::Callbacks for Out {
        fn begin(&mut self, mode: u32, _: usize) {
            self.mode = mode;
            self.current.clear();
        }
        fn vertex(&mut self, data: usize, _: usize) {
            self.current.push(data);
        }
        fn end(&mut self, _: usize) {
            let v = |k: usize| self.verts[self.current[k]];
            let n = self.current.len();
            match self.mode {
                0x0004 => (0..n / 3).for_each(|t| self.tris.push([v(3 * t), v(3 * t + 1), v(3 * t + 2)])),
                0x0005 => (2..n).for_each(|k| {
                    self.tris.push(if k % 2 == 0 { [v(k - 2), v(k - 1), v(k)] } else { [v(k - 1), v(k - 2), v(k)] })
                }),
                0x0006 => (2..n).for_each(|k| self.tris.push([v(0), v(k - 1), v(k)])),
                _ => {}
            }
        }
        fn edge_flag(&mut self, _: bool, _: usize) {}
        fn error(&mut self, _: u32, _: usize) {}
        fn combine(&mut self, coords: [f64; 3], _: [usize; 4], _: [f32; 4], _: usize) -> usize {
            self.verts.push([coords[0], coords[1]]);
            self.verts.len() - 1
        }
    }
    let mut t = tess::Tess::default();
    let mut errors = tess::Errors::default();
    let mut out = Out { verts: Vec::new(), current: Vec::new(), mode: 0, tris: Vec::new() };
    // The cell counts once: inside it and the outer loops is winding 2,
    // inside it and outside the holes (base 1) winding 1.
    t.set_property(100140, if base == 1 { 100132.0 } else { 100134.0 }, &mut errors); // POSITIVE / ABS_GEQ_TWO
    t.normal = [0.0, 0.0, 1.0];
    t.begin_polygon(0, &mut errors);
    for contour in loops.iter().map(|l| l.as_slice()).chain(std::iter::once(cell)) {
        t.begin_contour(&mut errors);
        for p in contour {
            out.verts.push(*p);
            t.vertex([p[0], p[1], 0.0], out.verts.len() - 1, &mut errors);
        }
        t.end_contour(&mut errors);
    }
    t.end_polygon(&mut errors).run(&mut out);
    out.tris
}
