//! A draw: glBegin/glEnd, primitive assembly, clipping and facing.
//!
//! In: the processed vertices of one draw (`vertex.rs`). Out: window-space
//! triangles, lines and points handed to `raster.rs`.
//!
//! Decomposition is the one fixedgl uses (docs/MESA-RASTER.md §2,
//! src/primitive.rs), written again here: quads split on v0–v2, or on v1–v3
//! when any vertex of the draw lies outside a clip plane (Mesa's draw
//! pipeline); quad strips as the quad 2i, 2i+1, 2i+3, 2i+2 split on 2i–2i+3;
//! polygons and fans around v0; odd strip triangles re-wound. Consecutive
//! glBegin(GL_QUADS) blocks are one draw. Provoking vertices: GL 2.1 table 2.12.
//!
//! Clipping is Sutherland–Hodgman in homogeneous coordinates, f64, each
//! intersection computed from the inside vertex towards the outside one.

use crate::context::{Context, DrawParams, GlResult};
use crate::gl;
use crate::raster::{self, Target, WinVertex};
use crate::vertex::{clip_planes, Plane, Vertex};

impl Context {
    /// glBegin: does not draw waiting quads (a GL_QUADS block may join them).
    pub fn begin(&mut self, mode: u32) -> GlResult {
        if self.open.is_some() {
            return Err(gl::INVALID_OPERATION);
        }
        if mode > gl::POLYGON {
            return Err(gl::INVALID_ENUM);
        }
        self.material_in_block = false;
        self.open = Some(crate::context::Open { mode, vertices: Vec::new() });
        Ok(())
    }

    /// glEnd: draws the block, or for GL_QUADS adds it to the waiting quads
    /// when the state is the one they are drawn under.
    pub fn end(&mut self) -> GlResult {
        let Some(open) = self.open.take() else { return Err(gl::INVALID_OPERATION) };
        let params = self.params();
        if self.pending_params.as_ref().is_some_and(|p| *p != params) || open.mode != gl::QUADS || self.material_in_block {
            self.flush_quads();
        }
        if open.mode == gl::QUADS && !self.material_in_block {
            let whole = open.vertices.len() / 4 * 4;
            self.pending_quads.extend_from_slice(&open.vertices[..whole]);
            self.pending_params = Some(params);
        } else {
            self.draw(open.mode, &open.vertices, &params);
        }
        self.material_in_block = false;
        Ok(())
    }

    /// Draws the waiting quads under the state they were collected with.
    pub fn flush_quads(&mut self) {
        if let Some(params) = self.pending_params.take() {
            let quads = std::mem::take(&mut self.pending_quads);
            self.draw(gl::QUADS, &quads, &params);
        }
    }

    /// glRect: a polygon (x1,y1)(x2,y1)(x2,y2)(x1,y2).
    pub fn rect(&mut self, x1: f64, y1: f64, x2: f64, y2: f64) -> GlResult {
        self.begin(gl::POLYGON)?;
        for (x, y) in [(x1, y1), (x2, y1), (x2, y2), (x1, y2)] {
            self.vertex([x, y, 0.0, 1.0]);
        }
        self.end()
    }

    fn draw(&mut self, mode: u32, vs: &[Vertex], params: &DrawParams) {
        if vs.is_empty() || self.width == 0 {
            return;
        }
        let planes = clip_planes(params);
        let codes: Vec<u32> = vs.iter().map(|v| v.outcode(&planes)).collect();
        let v1v3 = codes.iter().any(|&c| c != 0);
        let state = DrawState {
            planes,
            flat: params.flat,
            two_side: params.two_side,
            cull: params.cull,
            front_ccw: params.front_ccw,
            viewport: params.viewport.map(f64::from),
            depth_range: params.depth_range,
        };
        let mut target = Target::new(self, params);
        let n = vs.len();
        let tri = |t: &mut Target, a: usize, b: usize, c: usize, p: usize| {
            state.triangle(t, [&vs[a], &vs[b], &vs[c]], &vs[p], codes[a] | codes[b] | codes[c])
        };
        let line = |t: &mut Target, a: usize, b: usize, p: usize| {
            state.line(t, &vs[a], &vs[b], &vs[p], codes[a] | codes[b])
        };
        match mode {
            gl::POINTS => (0..n).filter(|&i| codes[i] == 0).for_each(|i| state.point(&mut target, &vs[i])),
            gl::LINES => (0..n / 2).for_each(|i| line(&mut target, 2 * i, 2 * i + 1, 2 * i + 1)),
            gl::LINE_STRIP | gl::LINE_LOOP if n >= 2 => {
                (0..n - 1).for_each(|i| line(&mut target, i, i + 1, i + 1));
                if mode == gl::LINE_LOOP {
                    line(&mut target, n - 1, 0, 0);
                }
            }
            gl::TRIANGLES => (0..n / 3).for_each(|i| tri(&mut target, 3 * i, 3 * i + 1, 3 * i + 2, 3 * i + 2)),
            gl::TRIANGLE_STRIP => (0..n.saturating_sub(2)).for_each(|i| {
                if i % 2 == 0 {
                    tri(&mut target, i, i + 1, i + 2, i + 2)
                } else {
                    tri(&mut target, i + 1, i, i + 2, i + 2)
                }
            }),
            gl::TRIANGLE_FAN => (1..n.saturating_sub(1)).for_each(|i| tri(&mut target, 0, i, i + 1, i + 1)),
            gl::QUADS => (0..n / 4).for_each(|q| {
                let b = 4 * q;
                // Outline rotated to start at v1 in draws that need clipping.
                let o = if v1v3 { [b + 1, b + 2, b + 3, b] } else { [b, b + 1, b + 2, b + 3] };
                tri(&mut target, o[0], o[1], o[2], b + 3);
                tri(&mut target, o[0], o[2], o[3], b + 3);
            }),
            gl::QUAD_STRIP => {
                let mut i = 0;
                while i + 3 < n {
                    let o = [i, i + 1, i + 3, i + 2];
                    tri(&mut target, o[0], o[1], o[2], i + 3);
                    tri(&mut target, o[0], o[2], o[3], i + 3);
                    i += 2;
                }
            }
            gl::POLYGON => (1..n.saturating_sub(1)).for_each(|i| tri(&mut target, 0, i, i + 1, 0)),
            _ => {}
        }
        target.finish(self);
    }
}

/// What a draw reads from the state, once.
struct DrawState {
    planes: Vec<Plane>,
    flat: bool,
    two_side: bool,
    cull: Option<u32>,
    front_ccw: bool,
    viewport: [f64; 4],
    depth_range: (f64, f64),
}

impl DrawState {
    fn window(&self, v: &Vertex) -> Option<WinVertex> {
        let w = v.clip[3];
        if !(w > 0.0) || !v.clip.iter().all(|c| c.is_finite()) {
            return None;
        }
        let [vx, vy, vw, vh] = self.viewport;
        let (n, f) = self.depth_range;
        let ndc = [v.clip[0] / w, v.clip[1] / w, v.clip[2] / w];
        Some(WinVertex {
            x: (ndc[0] + 1.0) * 0.5 * vw + vx,
            y: (ndc[1] + 1.0) * 0.5 * vh + vy,
            z: ndc[2] * 0.5 * (f - n) + 0.5 * (n + f),
            inv_w: 1.0 / w,
            attrs: v.attrs,
        })
    }

    fn triangle(&self, t: &mut Target, v: [&Vertex; 3], provoking: &Vertex, codes: u32) {
        let mut poly: Vec<Vertex> = v.iter().map(|&&x| x).collect();
        if self.flat {
            poly.iter_mut().for_each(|x| x.take_colors(provoking));
        }
        if codes != 0 {
            for (k, plane) in self.planes.iter().enumerate() {
                if codes & (1 << k) != 0 {
                    poly = clip_polygon(&poly, plane);
                    if poly.len() < 3 {
                        return;
                    }
                }
            }
        }
        let Some(win) = poly.iter().map(|x| self.window(x)).collect::<Option<Vec<_>>>() else { return };
        // Facing from the signed area of the polygon in window coordinates
        // (GL 2.1 §2.14.1, eq. 2.6).
        let n = win.len();
        let area: f64 = (0..n).map(|i| win[i].x * win[(i + 1) % n].y - win[(i + 1) % n].x * win[i].y).sum::<f64>() * 0.5;
        let front = if self.front_ccw { area > 0.0 } else { area < 0.0 };
        if let Some(cull) = self.cull {
            if cull == gl::FRONT_AND_BACK || (cull == gl::FRONT) == front {
                return;
            }
        }
        let back = self.two_side && !front;
        for i in 1..n - 1 {
            raster::triangle(t, [&win[0], &win[i], &win[i + 1]], back);
        }
    }

    fn line(&self, t: &mut Target, a: &Vertex, b: &Vertex, provoking: &Vertex, codes: u32) {
        let (mut a, mut b) = (*a, *b);
        if self.flat {
            a.take_colors(provoking);
            b.take_colors(provoking);
        }
        if codes != 0 {
            let (mut t0, mut t1) = (0.0f64, 1.0f64);
            for (k, plane) in self.planes.iter().enumerate() {
                if codes & (1 << k) == 0 {
                    continue;
                }
                let (da, db) = (plane.distance(&a), plane.distance(&b));
                if da < 0.0 && db < 0.0 {
                    return;
                }
                if da < 0.0 {
                    t0 = t0.max(da / (da - db));
                } else if db < 0.0 {
                    t1 = t1.min(da / (da - db));
                }
            }
            if !(t0 < t1) {
                return;
            }
            let (a0, b0) = (a, b);
            if t0 > 0.0 {
                a = Vertex::lerp(&a0, &b0, t0);
            }
            if t1 < 1.0 {
                b = Vertex::lerp(&a0, &b0, t1);
            }
        }
        if let (Some(wa), Some(wb)) = (self.window(&a), self.window(&b)) {
            raster::line(t, &wa, &wb);
        }
    }

    fn point(&self, t: &mut Target, v: &Vertex) {
        if let Some(w) = self.window(v) {
            raster::point(t, &w);
        }
    }
}

/// The part of the convex polygon `poly` on the inside of `plane`.
fn clip_polygon(poly: &[Vertex], plane: &Plane) -> Vec<Vertex> {
    let mut out = Vec::with_capacity(poly.len() + 1);
    let n = poly.len();
    for i in 0..n {
        let (a, b) = (&poly[i], &poly[(i + 1) % n]);
        let (da, db) = (plane.distance(a), plane.distance(b));
        let (a_in, b_in) = (da >= 0.0, db >= 0.0);
        if a_in {
            out.push(*a);
        }
        if a_in != b_in {
            // From the inside vertex towards the outside one.
            let (inside, outside, di, d_o) = if a_in { (a, b, da, db) } else { (b, a, db, da) };
            out.push(Vertex::lerp(inside, outside, di / (di - d_o)));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64) -> Vertex {
        Vertex { eye: [x, y, 0.0, 1.0], clip: [x, y, 0.0, 1.0], attrs: [x; crate::vertex::ATTRS] }
    }

    #[test]
    fn clipping_a_triangle_at_x_le_w_interpolates_attributes() {
        let poly = [v(0.0, 0.0), v(2.0, 0.0), v(0.0, 1.0)];
        let out = clip_polygon(&poly, &Plane::Clip([-1.0, 0.0, 0.0, 1.0]));
        assert_eq!(out.len(), 4);
        for x in &out {
            assert!(x.clip[0] <= 1.0);
            assert_eq!(x.attrs[0], x.clip[0]);
        }
    }
}
