//! glRenderMode, and the path of primitives when they are not rasterized.
//!
//! In: a draw's transformed and lit vertices (from `draw`) while the render
//! mode is GL_SELECT or GL_FEEDBACK, and the setup state of the draw. Out:
//! points, lines and triangles in window coordinates, after clipping,
//! culling and glPolygonMode, handed to a [`Recorder`]: the selection's hit
//! record (`select`) or the feedback buffer (`feedback`). Nothing reaches the
//! framebuffer. In GL_RENDER the draw never comes here: `Context::draw`
//! tests the mode once per draw.
//!
//! Polygons are reported as triangles, as GL allows for an implementation
//! that draws polygons by decomposing them, and in the order Mesa's draw
//! module emits them (measured on Mesa 22.3, llvmpipe), so that feedback
//! buffers of the same program agree value for value:
//! - every triangle has its provoking vertex last: strips' odd triangles are
//!   (i+1, i, i+2), quads (0,1,3) then (1,2,3), a quad strip's quad
//!   (2,0,3) then (0,1,3), polygons (i, i+1, 0);
//! - a triangle is clipped by the view planes in the order right, left, top,
//!   bottom, near, far, then the user planes, each pass starting at the
//!   polygon's first vertex and computing a new vertex from the edge's
//!   outside end (segments: each new end from its own end); the clipped
//!   polygon p0…pn−1 is sent as the fan (p[i−1], p[i], p0), leaving out a
//!   triangle without area after one with area or another without;
//! - window y is computed as Mesa's draw module does it, in its top-down
//!   coordinates and mapped back (the roundings differ from y-up's);
//! - polygon mode LINE sends each triangle's boundary edges in the order
//!   v2→v0, v0→v1, v1→v2; POINT its vertices that start a boundary edge.
//!   A vertex made by clipping where the polygon re-enters the volume starts
//!   a boundary edge, an edge along a clip plane is not one;
//! - facing is the sign of Mesa's determinant in its top-down window
//!   coordinates, per (clipped) triangle; one of zero area is a back face
//!   for culling and polygon mode and keeps its front colours.
//!
//! With the same arithmetic the window coordinates are bit-identical to
//! Mesa's where the clip coordinates are (`c-tests/select/feedback.c`).
//! Where fixedgl follows the spec instead (docs/MESA-DIFFERENCES.md):
//! colours are flat shaded when GL_FLAT is on (Mesa reports each vertex's
//! own colour), and the line stipple counter's resets are reported for line
//! primitives too (each GL_LINES segment, the first segment of a strip or
//! loop); Mesa reports LINE_RESET_TOKEN only for polygon edges.

use glam::Vec4;

use crate::arrays::ClientPointer;
use crate::clip::ClipPlanes;
use crate::context::Context;
use crate::enums::{FrontFace, PolygonMode, PrimitiveMode, RenderMode};
use crate::error::{GlError, GlResult};
use crate::setup::SetupState;
use crate::transform::to_window;
use crate::vertex::{attr, ClipVertex};

/// A vertex as selection and feedback see it: window coordinates, clip w,
/// the colour after lighting (and the choice of face) and the texture coordinate.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct WindowPoint {
    pub x: f32,
    pub y: f32,
    pub z: f32,
    pub w: f32,
    pub color: Vec4,
    pub tex: Vec4,
    /// y in the top-down coordinates of Mesa's draw module (decides facing).
    pub y_down: f32,
}

/// Receives the primitives a draw would rasterize.
pub trait Recorder {
    fn point(&mut self, v: &WindowPoint);
    /// `reset`: the line stipple counter was reset before this segment.
    fn line(&mut self, a: &WindowPoint, b: &WindowPoint, reset: bool);
    fn triangle(&mut self, v: [&WindowPoint; 3]);
}

/// The render mode and the state of the two modes that do not draw.
#[derive(Debug, Default)]
pub struct RenderModeState {
    pub mode: RenderMode,
    pub select: crate::select::Selection,
    pub feedback: crate::feedback::Feedback,
}

#[expect(clippy::derivable_impls, reason = "the enum is defined by the gl_enum! macro")]
impl Default for RenderMode {
    fn default() -> Self {
        RenderMode::Render
    }
}

/// The application's selection or feedback buffer as the core keeps it: the
/// pointer and size glSelectBuffer / glFeedbackBuffer gave, and the values
/// written so far (at most the size; the count of all goes on, for overflow).
#[derive(Debug)]
pub struct RecordBuffer<T> {
    buffer: Option<(ClientPointer, usize)>,
    values: Vec<T>,
    produced: usize,
}

impl<T> Default for RecordBuffer<T> {
    fn default() -> Self {
        Self { buffer: None, values: Vec::new(), produced: 0 }
    }
}

impl<T> RecordBuffer<T> {
    /// A new buffer (nothing written yet).
    pub fn set(&mut self, pointer: ClientPointer, size: usize) {
        self.buffer = Some((pointer, size));
        self.values.clear();
        self.produced = 0;
    }

    /// Whether glSelectBuffer / glFeedbackBuffer was called.
    pub fn is_set(&self) -> bool {
        self.buffer.is_some()
    }

    pub fn size(&self) -> usize {
        self.buffer.map_or(0, |(_, size)| size)
    }

    pub fn pointer(&self) -> ClientPointer {
        self.buffer.map_or(ClientPointer::NULL, |(p, _)| p)
    }

    /// Appends a value, or only counts it when the buffer is full.
    #[inline]
    pub fn write(&mut self, value: T) {
        if self.produced < self.size() {
            self.values.push(value);
        }
        self.produced += 1;
    }

    /// Ends the mode: whether values were lost, how many were produced, and
    /// the values for the application's buffer; writing restarts at its start.
    pub fn take(&mut self) -> (bool, usize, Vec<T>) {
        let produced = std::mem::take(&mut self.produced);
        (produced > self.size(), produced, std::mem::take(&mut self.values))
    }
}

/// What glRenderMode leaves in the application's buffer when it ends a mode.
#[derive(Debug, PartialEq)]
pub enum BufferContents {
    Nothing,
    Select(ClientPointer, Vec<u32>),
    Feedback(ClientPointer, Vec<f32>),
}

/// glRenderMode's answer: the value it returns and what the C layer writes
/// into the buffer of the mode that ended.
#[derive(Debug, PartialEq)]
pub struct RenderModeExit {
    pub result: i32,
    pub contents: BufferContents,
}

impl Default for RenderModeExit {
    fn default() -> Self {
        Self { result: 0, contents: BufferContents::Nothing }
    }
}

/// Signed distances of `v` to the planes in the draw module's numbering:
/// right, left, top, bottom, near, far (each one rounding, as Mesa's dot
/// product with planes of 0 and ±1), then the user planes.
#[inline]
fn plane_distance(planes: &ClipPlanes, k: usize, v: &ClipVertex) -> f32 {
    let c = v.clip;
    match k {
        0 => c.w - c.x,
        1 => c.x + c.w,
        2 => c.w - c.y,
        3 => c.y + c.w,
        4 => c.z + c.w,
        5 => c.w - c.z,
        _ => planes.user[k - 6].dot(v.eye),
    }
}

/// Our outcode bits (left, right, bottom, top, near, far, user...) in the
/// draw module's numbering (right, left, top, bottom, near, far, user...).
fn draw_module_mask(outcode: u32) -> u32 {
    let swap_pairs = ((outcode & 0b0101) << 1) | ((outcode & 0b1010) >> 1);
    (outcode & !0b1111) | swap_pairs
}

/// The new vertex on an edge, computed from its outside end (as Mesa).
#[inline]
fn cut(t: f32, outside: &ClipVertex, inside: &ClipVertex) -> ClipVertex {
    ClipVertex::lerp(outside, inside, t)
}

/// Clips the polygon `poly` (edge flags: the edge from each vertex is a
/// boundary edge) like Mesa's draw module: planes in its order, each pass
/// starting at the first vertex, new vertices interpolated from the outside
/// end. False if a distance is NaN or infinite (Mesa drops the triangle).
fn clip_polygon(planes: &ClipPlanes, poly: &mut Vec<ClipVertex>, outcode: u32) -> bool {
    let mut mask = draw_module_mask(outcode);
    let mut out = Vec::with_capacity(poly.len() + 4);
    while mask != 0 && poly.len() >= 3 {
        let k = mask.trailing_zeros() as usize;
        mask &= mask - 1;
        out.clear();
        let n = poly.len();
        let mut prev = poly[0];
        let mut d_prev = plane_distance(planes, k, &prev);
        if !d_prev.is_finite() {
            return false;
        }
        for i in 1..=n {
            let v = poly[i % n];
            let d = plane_distance(planes, k, &v);
            if !d.is_finite() {
                return false;
            }
            if d_prev >= 0.0 {
                out.push(prev);
            }
            if d * d_prev <= 0.0 && d - d_prev != 0.0 {
                let new = if d < 0.0 {
                    // Leaving: the next edge runs along the plane, a
                    // boundary edge only for a user plane (Mesa follows NVIDIA).
                    ClipVertex { edge_flag: k >= 6, ..cut(d / (d - d_prev), &v, &prev) }
                } else {
                    // Entering: the rest of the edge prev→v.
                    ClipVertex { edge_flag: prev.edge_flag, ..cut(d_prev / (d_prev - d), &prev, &v) }
                };
                out.push(new);
            }
            prev = v;
            d_prev = d;
        }
        std::mem::swap(poly, &mut out);
    }
    poly.len() >= 3
}

/// Clips a segment like Mesa's draw module: fractions from each end, the
/// segment dropped when they meet, each new end interpolated from its own end.
fn clip_line(planes: &ClipPlanes, a: &ClipVertex, b: &ClipVertex, codes: (u32, u32)) -> Option<(ClipVertex, ClipVertex)> {
    let mut mask = draw_module_mask(codes.0 | codes.1);
    let (mut t0, mut t1) = (0.0f32, 0.0f32);
    while mask != 0 {
        let k = mask.trailing_zeros() as usize;
        mask &= mask - 1;
        let (d0, d1) = (plane_distance(planes, k, a), plane_distance(planes, k, b));
        if !(d0.is_finite() && d1.is_finite()) {
            return None;
        }
        if d1 < 0.0 {
            t1 = t1.max(d1 / (d1 - d0));
        }
        if d0 < 0.0 {
            t0 = t0.max(d0 / (d0 - d1));
        }
        if t0 + t1 >= 1.0 {
            return None;
        }
    }
    let start = if codes.0 != 0 { cut(t0, a, b) } else { *a };
    let end = if codes.1 != 0 { cut(t1, b, a) } else { *b };
    Some((start, end))
}

/// Mesa's test for a clipped fan triangle of no area (the cross product of
/// two window-space edges, z included, is zero).
fn is_null(a: &WindowPoint, b: &WindowPoint, c: &WindowPoint) -> bool {
    let (x1, y1, z1) = (b.x - a.x, b.y - a.y, b.z - a.z);
    let (x2, y2, z2) = (c.x - a.x, c.y - a.y, c.z - a.z);
    let (vx, vy, vz) = (y1 * z2 - z1 * y2, x1 * z2 - z1 * x2, x1 * y2 - y1 * x2);
    vx * vx + vy * vy + vz * vz == 0.0
}

impl Context {
    /// glRenderMode: ends the current mode (its value is returned, its
    /// records go to the application's buffer) and starts `mode`. Entering
    /// GL_SELECT or GL_FEEDBACK before glSelectBuffer / glFeedbackBuffer is
    /// INVALID_OPERATION and changes nothing (Mesa enters the mode anyway).
    pub fn render_mode(&mut self, mode: u32) -> GlResult<RenderModeExit> {
        self.require_outside_begin_end()?;
        let new = RenderMode::try_from(mode)?;
        let ready = match new {
            RenderMode::Render => true,
            RenderMode::Select => self.render.select.buffer.is_set(),
            RenderMode::Feedback => self.render.feedback.buffer.is_set(),
        };
        if !ready {
            return Err(GlError::InvalidOperation);
        }
        self.flush_vertices();
        let exit = match self.render.mode {
            RenderMode::Render => RenderModeExit::default(),
            RenderMode::Select => self.render.select.finish(),
            RenderMode::Feedback => self.render.feedback.finish(),
        };
        self.render.mode = new;
        Ok(exit)
    }

    /// Whether draws reach the framebuffer (GL_RENDER).
    #[inline]
    pub fn render_mode_draws(&self) -> bool {
        self.render.mode == RenderMode::Render
    }

    /// A draw in GL_SELECT or GL_FEEDBACK: its primitives after clipping,
    /// culling and polygon mode go to the mode's recorder.
    pub fn record_primitives(&mut self, mode: PrimitiveMode, vertices: &[ClipVertex]) {
        let state = SetupState::new(self);
        let height = self.framebuffer.shape().map_or(0, |fb| fb.height);
        match self.render.mode {
            RenderMode::Render => {}
            RenderMode::Select => Unrasterized::new(&state, height, vertices, &mut self.render.select).assemble(mode),
            RenderMode::Feedback => Unrasterized::new(&state, height, vertices, &mut self.render.feedback).assemble(mode),
        }
    }

    /// The buffer pointers of glGetPointerv(GL_SELECTION_BUFFER_POINTER /
    /// GL_FEEDBACK_BUFFER_POINTER).
    pub fn render_buffer_pointer(&self, pname: u32) -> Option<ClientPointer> {
        match pname {
            crate::consts::GL_SELECTION_BUFFER_POINTER => Some(self.render.select.buffer.pointer()),
            crate::consts::GL_FEEDBACK_BUFFER_POINTER => Some(self.render.feedback.buffer.pointer()),
            _ => None,
        }
    }

    /// The pnames of the render mode, selection and feedback.
    pub fn query_render_mode(&self, pname: u32) -> Option<crate::query::Value> {
        use crate::consts::*;
        use crate::query::Value;
        let r = &self.render;
        Some(match pname {
            GL_RENDER_MODE => Value::enum_(r.mode.to_gl()),
            GL_NAME_STACK_DEPTH => Value::int(r.select.names.len() as i64),
            GL_SELECTION_BUFFER_SIZE => Value::int(r.select.buffer.size() as i64),
            GL_FEEDBACK_BUFFER_SIZE => Value::int(r.feedback.buffer.size() as i64),
            GL_FEEDBACK_BUFFER_TYPE => Value::enum_(r.feedback.kind.to_gl()),
            _ => return None,
        })
    }
}

/// A clipped polygon's triangle: three vertices and which of its edges
/// (v0→v1, v1→v2, v2→v0) are boundary edges.
struct Piece {
    v: [usize; 3],
    boundary: [bool; 3],
}

/// Assembles, clips, culls and decomposes one draw for a [`Recorder`].
struct Unrasterized<'a, R: Recorder> {
    state: &'a SetupState,
    vertices: &'a [ClipVertex],
    outcodes: Vec<u32>,
    out: &'a mut R,
    /// The stipple counter was reset and no segment has been reported since.
    reset_pending: bool,
    polygon: Vec<ClipVertex>,
    window: Vec<WindowPoint>,
    /// The framebuffer's height (for Mesa's y flip).
    height: f32,
}

impl<'a, R: Recorder> Unrasterized<'a, R> {
    fn new(state: &'a SetupState, height: usize, vertices: &'a [ClipVertex], out: &'a mut R) -> Self {
        let outcodes = vertices
            .iter()
            .map(|v| if v.clip.is_finite() && v.eye.is_finite() { state.planes.outcode(v) } else { u32::MAX })
            .collect();
        Self { state, vertices, outcodes, out, reset_pending: false, polygon: Vec::new(), window: Vec::new(), height: height as f32 }
    }

    /// The primitives of `mode`, in Mesa's draw-module order (module doc).
    fn assemble(&mut self, mode: PrimitiveMode) {
        let n = self.vertices.len();
        let flag = |i: usize| self.vertices[i].edge_flag;
        match mode {
            PrimitiveMode::Points => (0..n).for_each(|i| self.point(i)),
            PrimitiveMode::Lines => {
                for i in (0..n / 2 * 2).step_by(2) {
                    self.line(i, i + 1, i + 1, true);
                }
            }
            PrimitiveMode::LineStrip | PrimitiveMode::LineLoop => {
                for i in 0..n.saturating_sub(1) {
                    self.line(i, i + 1, i + 1, i == 0);
                }
                if mode == PrimitiveMode::LineLoop && n >= 2 {
                    self.line(n - 1, 0, 0, false);
                }
            }
            PrimitiveMode::Triangles => {
                for i in (0..n / 3 * 3).step_by(3) {
                    let boundary = [flag(i), flag(i + 1), flag(i + 2)];
                    self.triangle([i, i + 1, i + 2], i + 2, boundary, true);
                }
            }
            PrimitiveMode::TriangleStrip => {
                for i in 0..n.saturating_sub(2) {
                    let v = if i % 2 == 0 { [i, i + 1, i + 2] } else { [i + 1, i, i + 2] };
                    self.triangle(v, i + 2, [true; 3], true);
                }
            }
            PrimitiveMode::TriangleFan => {
                for i in 1..n.saturating_sub(1) {
                    self.triangle([0, i, i + 1], i + 1, [true; 3], true);
                }
            }
            PrimitiveMode::Quads => {
                for q in (0..n / 4 * 4).step_by(4) {
                    let e = |k: usize| flag(q + k);
                    let (e0, e1, e2, e3) = (e(0), e(1), e(2), e(3));
                    self.triangle([q, q + 1, q + 3], q + 3, [e0, false, e3], true);
                    self.triangle([q + 1, q + 2, q + 3], q + 3, [e1, e2, false], false);
                }
            }
            PrimitiveMode::QuadStrip => {
                let mut i = 0;
                while i + 3 < n {
                    self.triangle([i + 2, i, i + 3], i + 3, [true, false, true], true);
                    self.triangle([i, i + 1, i + 3], i + 3, [true, true, false], false);
                    i += 2;
                }
            }
            PrimitiveMode::Polygon => {
                for i in 1..n.saturating_sub(1) {
                    let boundary = [flag(i), i + 1 == n - 1 && flag(n - 1), i == 1 && flag(0)];
                    self.triangle([i, i + 1, 0], 0, boundary, i == 1);
                }
            }
        }
    }

    fn window_point(&self, v: &ClipVertex, back: bool) -> Option<WindowPoint> {
        if !(v.clip.w > 0.0) {
            return None;
        }
        let (x, _, z, inv_w) = to_window(v.clip, &self.state.viewport, self.state.depth_range);
        // Mesa's draw module maps y into its top-down framebuffer and
        // feedback maps it back: y = H − (−y_ndc·h/2 + (H − (y_vp + h/2))),
        // which rounds differently from y_ndc·h/2 + y_vp + h/2 (measured).
        let vp = &self.state.viewport;
        let half_h = vp.height as f32 * 0.5;
        let top_down = v.clip.y * inv_w * -half_h + (self.height - (vp.y as f32 + half_h));
        let y = self.height - top_down;
        if !(x.is_finite() && y.is_finite() && inv_w.is_finite()) {
            return None;
        }
        let color = if back { v.vec4(attr::BACK_COLOR) } else { v.vec4(attr::COLOR) };
        Some(WindowPoint { x, y, z, w: 1.0 / inv_w, color, tex: v.vec4(attr::TEX), y_down: top_down })
    }

    /// Vertex `index` with the provoking vertex's colours when shading is flat.
    fn shaded(&self, index: usize, provoking: usize) -> ClipVertex {
        let mut v = self.vertices[index];
        if self.state.flat && index != provoking {
            let colours = attr::COLOR..attr::FOG;
            v.attrs[colours.clone()].copy_from_slice(&self.vertices[provoking].attrs[colours]);
        }
        v
    }

    fn point(&mut self, i: usize) {
        if self.outcodes[i] != 0 {
            return;
        }
        if let Some(p) = self.window_point(&self.vertices[i], false) {
            self.out.point(&p);
        }
    }

    fn line(&mut self, a: usize, b: usize, provoking: usize, reset: bool) {
        self.reset_pending |= reset;
        let codes = (self.outcodes[a], self.outcodes[b]);
        if codes.0 & codes.1 != 0 || codes.0 == u32::MAX || codes.1 == u32::MAX {
            return;
        }
        let (va, vb) = (self.shaded(a, provoking), self.shaded(b, provoking));
        let (va, vb) = if codes.0 | codes.1 == 0 {
            (va, vb)
        } else {
            match clip_line(&self.state.planes, &va, &vb, codes) {
                Some(segment) => segment,
                None => return,
            }
        };
        if let (Some(pa), Some(pb)) = (self.window_point(&va, false), self.window_point(&vb, false)) {
            self.emit_line(&pa, &pb);
        }
    }

    fn emit_line(&mut self, a: &WindowPoint, b: &WindowPoint) {
        let reset = std::mem::take(&mut self.reset_pending);
        self.out.line(a, b, reset);
    }

    /// One triangle of the assembly; `starts_polygon`: the first triangle of
    /// a GL polygon (where the stipple counter restarts for its edges).
    fn triangle(&mut self, v: [usize; 3], provoking: usize, boundary: [bool; 3], starts_polygon: bool) {
        let codes = v.map(|i| self.outcodes[i]);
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
        let any_out = codes[0] | codes[1] | codes[2];
        if any_out == 0 {
            self.piece(&polygon, &Piece { v: [0, 1, 2], boundary }, starts_polygon);
        } else if clip_polygon(&self.state.planes, &mut polygon, any_out) {
            // The fan (p[i−1], p[i], p0); after a triangle with area, or
            // another without, triangles without area are skipped (as Mesa).
            let n = polygon.len();
            let (mut had_area, mut last_null) = (false, false);
            for i in 2..n {
                let piece = Piece {
                    v: [i - 1, i, 0],
                    boundary: [polygon[i - 1].edge_flag, i == n - 1 && polygon[i].edge_flag, i == 2 && polygon[0].edge_flag],
                };
                let project = |k: usize| self.window_point(&polygon[k], false);
                let null = match (project(i - 1), project(i), project(0)) {
                    (Some(a), Some(b), Some(c)) => is_null(&a, &b, &c),
                    _ => false,
                };
                if null && (had_area || last_null) {
                    last_null = true;
                    continue;
                }
                last_null = null;
                had_area |= !null;
                // A clipped triangle's fan restarts the stipple counter.
                self.piece(&polygon, &piece, i == 2);
            }
        }
        self.polygon = polygon;
    }

    /// Culls one triangle of a (clipped) polygon and reports it in its face's
    /// polygon mode; `reset`: the stipple counter restarts at its edges.
    fn piece(&mut self, polygon: &[ClipVertex], piece: &Piece, reset: bool) {
        let [a, b, c] = piece.v.map(|k| &polygon[k]);
        let project = |v: &ClipVertex| self.window_point(v, false);
        let (Some(pa), Some(pb), Some(pc)) = (project(a), project(b), project(c)) else {
            return;
        };
        // Facing as Mesa's cull stage decides it: the determinant in its
        // top-down coordinates (negative: counter-clockwise in GL's), zero
        // area counting as a back face for culling and polygon mode but
        // keeping the front colours.
        let (ex, ey) = (pa.x - pc.x, pa.y_down - pc.y_down);
        let (fx, fy) = (pb.x - pc.x, pb.y_down - pc.y_down);
        let det = ex * fy - ey * fx;
        let front_ccw = self.state.front_face == FrontFace::Ccw;
        let front = det != 0.0 && (det < 0.0) == front_ccw;
        let (cull_front, cull_back) = self.state.cull;
        if (cull_front || cull_back) && if front { cull_front } else { cull_back } {
            return;
        }
        let back_colours = self.state.two_sided && det != 0.0 && !front;
        let mode = if (det < 0.0) == front_ccw { self.state.polygon_mode.0 } else { self.state.polygon_mode.1 };
        let mut window = std::mem::take(&mut self.window);
        window.clear();
        for v in [a, b, c] {
            window.push(self.window_point(v, back_colours).expect("projected above"));
        }
        let e = piece.boundary;
        match mode {
            PolygonMode::Fill => self.out.triangle([&window[0], &window[1], &window[2]]),
            PolygonMode::Line => {
                self.reset_pending |= reset;
                for (from, to, edge) in [(2, 0, e[2]), (0, 1, e[0]), (1, 2, e[1])] {
                    if edge {
                        let (p, q) = (window[from], window[to]);
                        self.emit_line(&p, &q);
                    }
                }
            }
            PolygonMode::Point => {
                for k in 0..3 {
                    if e[k] {
                        self.out.point(&window[k]);
                    }
                }
            }
        }
        self.window = window;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::consts::*;
    use crate::context::Visual;
    use crate::framebuffer::{ColorFormat, ColorLayout};

    fn context() -> Context {
        let mut c = Context::new(Visual { format: ColorFormat::Rgba, depth_bits: 24, stencil_bits: 8, accum_bits: 0 });
        let layout = ColorLayout { format: ColorFormat::Rgba, width: 64, height: 64, row_length: 64, y_up: true };
        assert!(c.attach_drawable(Box::new(vec![0u8; 64 * 64 * 4]), layout));
        c
    }

    fn draw(c: &mut Context, mode: PrimitiveMode, points: &[[f32; 4]]) {
        c.begin(mode).unwrap();
        for p in points {
            c.vertex(Vec4::from_array(*p)).unwrap();
        }
        c.end().unwrap();
    }

    const WILD: [f32; 7] = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e30, -1e30, 1e-30, 0.5];

    /// Every combination of wild coordinates in every mode: no panic, and
    /// every value fed back is finite, every window coordinate inside the
    /// window but for rounding (the primitives were clipped) and every depth
    /// in [0, 1].
    #[test]
    fn wild_coordinates_feed_back_only_finite_values_inside_the_window() {
        let mut c = context();
        c.feedback_buffer(1 << 20, GL_4D_COLOR_TEXTURE, ClientPointer::from_addr(16)).unwrap();
        c.render_mode(GL_FEEDBACK).unwrap();
        for (i, &x) in WILD.iter().enumerate() {
            for &y in &WILD[i..] {
                for &w in &[1.0, -1.0, 1e-30, 1e30, f32::NAN] {
                    let quad = [[x, y, 0.0, w], [0.5, -0.5, x, 1.0], [y, 0.5, 0.0, 1.0], [-0.5, x, y, w]];
                    for &mode in PrimitiveMode::ALL {
                        draw(&mut c, mode, &quad);
                    }
                }
            }
        }
        let exit = c.render_mode(GL_RENDER).unwrap();
        let BufferContents::Feedback(_, values) = exit.contents else { panic!("feedback values") };
        assert!(exit.result > 0 && values.len() == exit.result as usize);
        assert!(values.iter().all(|v| v.is_finite()), "a value fed back is not finite");
        // Walk the records: x and y inside the window, z in [0, 1].
        let mut i = 0;
        while i < values.len() {
            let token = values[i] as u32;
            i += 1;
            let n = match token {
                GL_POINT_TOKEN => 1,
                GL_LINE_TOKEN | GL_LINE_RESET_TOKEN => 2,
                GL_POLYGON_TOKEN => {
                    i += 1;
                    3
                }
                _ => panic!("unexpected token {token}"),
            };
            for _ in 0..n {
                let v = &values[i..i + 12];
                // Clipping in f32 may leave a vertex a little outside (as Mesa's).
                let near_window = |c: f32| (-0.01..=64.01).contains(&c);
                assert!(near_window(v[0]) && near_window(v[1]), "outside the window: {v:?}");
                assert!((0.0..=1.0).contains(&v[2]) && v[3] > 0.0, "depth or w: {v:?}");
                i += 12;
            }
        }
    }

    #[test]
    fn wild_coordinates_select_depths_in_range() {
        let mut c = context();
        c.select_buffer(1 << 16, ClientPointer::from_addr(16)).unwrap();
        c.render_mode(GL_SELECT).unwrap();
        c.push_name(1).unwrap();
        for &x in &WILD {
            draw(&mut c, PrimitiveMode::Triangles, &[[x, 0.0, 0.0, 1.0], [0.5, x, 0.3, 1.0], [0.0, 0.5, x, 1.0]]);
            draw(&mut c, PrimitiveMode::Lines, &[[x, x, x, 1.0], [0.5, 0.5, 0.5, 1.0]]);
            c.load_name(2).unwrap();
        }
        let exit = c.render_mode(GL_RENDER).unwrap();
        let BufferContents::Select(_, records) = exit.contents else { panic!("hit records") };
        assert!(exit.result > 0);
        assert_eq!(records.len(), exit.result as usize * 4);
        for record in records.chunks(4) {
            assert_eq!(record[0], 1);
            assert!(record[1] <= record[2]);
        }
    }

    #[test]
    fn render_mode_errors_change_nothing() {
        let mut c = context();
        assert_eq!(c.render_mode(GL_SELECT), Err(GlError::InvalidOperation));
        assert_eq!(c.render_mode(GL_FEEDBACK), Err(GlError::InvalidOperation));
        assert_eq!(c.render_mode(GL_POINT), Err(GlError::InvalidEnum));
        assert_eq!(c.render.mode, RenderMode::Render);
        c.feedback_buffer(4, GL_2D, ClientPointer::from_addr(16)).unwrap();
        assert_eq!(c.feedback_buffer(-1, GL_2D, ClientPointer::from_addr(16)), Err(GlError::InvalidValue));
        assert_eq!(c.feedback_buffer(4, GL_RGBA, ClientPointer::from_addr(16)), Err(GlError::InvalidEnum));
        assert_eq!(c.feedback_buffer(4, GL_2D, ClientPointer::NULL), Err(GlError::InvalidValue));
        assert_eq!(c.select_buffer(4, ClientPointer::NULL), Err(GlError::InvalidValue));
        assert_eq!(c.render.feedback.buffer.size(), 4);
        c.render_mode(GL_FEEDBACK).unwrap();
        assert_eq!(c.feedback_buffer(4, GL_2D, ClientPointer::from_addr(16)), Err(GlError::InvalidOperation));
        assert_eq!(c.render_mode(GL_RENDER).unwrap().result, 0);
    }
}
