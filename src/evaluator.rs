//! Evaluators: Bézier curves and surfaces turned into vertices (GL 2.1 §5.1).
//!
//! In: glMap1/glMap2 (control points, copied when the command is called, so
//! a display list keeps them), glMapGrid, the GL_MAP*/GL_AUTO_NORMAL enables,
//! and glEvalCoord, glEvalPoint, glEvalMesh. Out: [`SubmittedVertex`]es, the
//! same a glVertex makes, with the evaluated colour, normal and texture
//! coordinate in place of the current ones (which evaluation never changes).
//! They join the open glBegin/glEnd (glEvalCoord, glEvalPoint) or are drawn
//! as the primitives the spec names (glEvalMesh), so lighting, clipping and
//! rasterization are the ordinary draw path's.
//!
//! Which maps count: GL_MAP*_VERTEX_4 over VERTEX_3 (no vertex map, no
//! vertex), the highest enabled texture-coordinate map, GL_MAP*_COLOR_4,
//! GL_MAP*_NORMAL; GL_MAP*_INDEX is kept but has no effect in RGBA. With
//! GL_AUTO_NORMAL a surface's normal is ∂p/∂u × ∂p/∂v normalized (for
//! VERTEX_4 maps the derivatives of p/w, taken as w·∂p − p·∂w, the same
//! direction), and it wins over a MAP2_NORMAL map. The derivatives are with
//! respect to glEvalCoord's u and v, so a map whose u or v domain runs
//! backwards (u2 < u1) turns that partial round; Mesa differentiates by the
//! map's unit parameters and does not (docs/MESA-DIFFERENCES.md).
//!
//! Arithmetic, chosen to agree with Mesa: the parameter is mapped to
//! (u − u1)·(1/(u2 − u1)) with the reciprocal kept in f32; points come from
//! the Bernstein form evaluated by Horner's rule in f32 (a surface as a curve
//! of curves, reduced first along the direction of the smaller order), and
//! auto normals from de Casteljau steps that give the point and both partial
//! derivative directions (their positive degree factors are left out: only
//! the direction counts). Unit tests below hold both against an f64
//! evaluation of the spec's sums. It matters a little: on a 41 × 41 grid of
//! the Red Book's net, f32 evaluation (either way) snaps 3 of 1681 vertices
//! to another 1/256 pixel than the f64 value would at 256 and 512 pixels, 15
//! at 2048; doing what Mesa does, every eval c-test matches it to the pixel.
//! The control points are padded to `Vec4` when the map is made, so each
//! step works on a whole point (lane by lane the scalar arithmetic): a
//! 100 × 100 lit mesh at 512 × 512 spends 4 % of its frame in de Casteljau's
//! steps (23 % one component at a time from the f32 array) and takes about
//! 5 ms a frame against llvmpipe's 6.4 (minimum of 150 frames each, shared machine).
//!
//! glEvalMesh2(GL_FILL) draws the spec's quad strip per row. The spec leaves
//! the split of a quad free; each quad is split on the diagonal from
//! (i, j+1) to (i+1, j), which is where the triangle strips Mesa draws split
//! it, so filled surfaces shade alike (`Context::draw_mesh_row`).

use std::sync::Arc;

use glam::{Vec3, Vec4};

use crate::consts::*;
use crate::context::Context;
use crate::enums::{Capability as C, Map1Target, Map2Target, MapQuery, MeshMode1, PolygonMode, PrimitiveMode};
use crate::error::{GlError, GlResult};
use crate::query::Value;
use crate::state::eval::{Grid1, Grid2, Map, MapKind, MAX_EVAL_ORDER};
use crate::vertex::SubmittedVertex;

/// The most points one glEvalMesh evaluates; a larger mesh draws nothing
/// (2^20 points take about a second; INT_MIN..INT_MAX would take years).
pub const MAX_MESH_POINTS: i64 = 1 << 20;

/// The number of values glMap reads for `order` points of `k` values spaced
/// `stride` apart, after checking order and stride (INVALID_VALUE).
pub fn map_extent(k: usize, order: i32, stride: i32) -> GlResult<usize> {
    if order < 1 || order as usize > MAX_EVAL_ORDER || stride < k as i32 {
        return Err(GlError::InvalidValue);
    }
    Ok((order as usize - 1) * stride as usize + k)
}

/// One curve of `order` points, point i at `points[i·stride]`, at parameter
/// t, by Horner's rule: ((C(n,0)·s·P0 + C(n,1)·t·P1)·s + C(n,2)·t²·P2)·s ...
/// with s = 1 − t and the binomial coefficients built as
/// C(n,i) = C(n,i−1)·(n−i+1)/i. Each lane is one component, computed as the
/// scalar formula would be.
pub fn bezier_curve(points: &[Vec4], stride: usize, order: usize, t: f32) -> Vec4 {
    if order < 2 {
        return points[0];
    }
    let s = 1.0 - t;
    let mut binomial = (order - 1) as f32;
    let mut out = s * points[0] + binomial * t * points[stride];
    let mut power = t * t;
    for i in 2..order {
        binomial *= (order - i) as f32;
        binomial *= 1.0 / i as f32;
        out = s * out + binomial * power * points[i * stride];
        power *= t;
    }
    out
}

/// A tensor-product surface at (u, v), `points` laid out as in [`Map`]:
/// curves along the direction of the smaller order are evaluated first, then
/// one curve through their points.
pub fn bezier_surface(points: &[Vec4], uorder: usize, vorder: usize, u: f32, v: f32) -> Vec4 {
    let mut curve = [Vec4::ZERO; MAX_EVAL_ORDER];
    if vorder > uorder {
        // For each j, the point at u of the curve along i; then along j at v.
        for (j, c) in curve.iter_mut().enumerate().take(vorder) {
            *c = bezier_curve(&points[j..], vorder, uorder, u);
        }
        bezier_curve(&curve, 1, vorder, v)
    } else {
        for (i, c) in curve.iter_mut().enumerate().take(uorder) {
            *c = bezier_curve(&points[i * vorder..], 1, vorder, v);
        }
        bezier_curve(&curve, 1, uorder, u)
    }
}

/// A point on a surface and the directions of ∂p/∂u and ∂p/∂v there (each
/// short of its positive factor, the order minus one), by de Casteljau's
/// algorithm: each column of the net is reduced along u to two points, the
/// two rows they form along v to two, and the bilinear step on those 2 × 2
/// (or fewer, for order 1) gives the point and both differences.
pub fn bezier_surface_partials(points: &[Vec4], uorder: usize, vorder: usize, u: f32, v: f32) -> [Vec4; 3] {
    let (us, vs) = (1.0 - u, 1.0 - v);
    let mut column = [Vec4::ZERO; MAX_EVAL_ORDER];
    let mut row0 = [Vec4::ZERO; MAX_EVAL_ORDER];
    let mut row1 = [Vec4::ZERO; MAX_EVAL_ORDER];
    for j in 0..vorder {
        for (i, c) in column.iter_mut().enumerate().take(uorder) {
            *c = points[i * vorder + j];
        }
        for n in (3..=uorder).rev() {
            for i in 0..n - 1 {
                column[i] = us * column[i] + u * column[i + 1];
            }
        }
        row0[j] = column[0];
        row1[j] = column[1];
    }
    for m in (3..=vorder).rev() {
        for j in 0..m - 1 {
            row0[j] = vs * row0[j] + v * row0[j + 1];
            row1[j] = vs * row1[j] + v * row1[j + 1];
        }
    }
    let (n00, n01, n10, n11) = (row0[0], row0[1], row1[0], row1[1]);
    match (uorder.min(2), vorder.min(2)) {
        (2, 2) => [
            us * (vs * n00 + v * n01) + u * (vs * n10 + v * n11),
            vs * (n10 - n00) + v * (n11 - n01),
            us * (n01 - n00) + u * (n11 - n10),
        ],
        (1, 2) => [vs * n00 + v * n01, Vec4::ZERO, n01 - n00],
        (2, 1) => [us * n00 + u * n10, n10 - n00, Vec4::ZERO],
        _ => [n00, Vec4::ZERO, Vec4::ZERO],
    }
}

/// The normal GL_AUTO_NORMAL gives a point with partials `du`, `dv`
/// (`components` 4: homogeneous, the derivatives of p/w up to the factor w²).
pub fn auto_normal(point: Vec4, mut du: Vec4, mut dv: Vec4, components: usize) -> Vec3 {
    if components == 4 {
        let w = point.w;
        du = du * w - du.w * point;
        dv = dv * w - dv.w * point;
    }
    let n = du.truncate().cross(dv.truncate());
    let length = n.length();
    if length != 0.0 {
        n * (1.0 / length)
    } else {
        n
    }
}

/// A map's values at u (and v), the rest of four as (0, 0, 0, 1).
fn eval_map1(map: &Map, kind: MapKind, u: f32) -> Vec4 {
    let t = (u - map.u1) * map.inv_du;
    with_defaults(bezier_curve(&map.net, 1, map.uorder, t), kind.components())
}

fn eval_map2(map: &Map, kind: MapKind, u: f32, v: f32) -> Vec4 {
    let (s, t) = map_params(map, u, v);
    with_defaults(bezier_surface(&map.net, map.uorder, map.vorder, s, t), kind.components())
}

/// The first k lanes of `value`, then (0, 0, 0, 1)'s.
fn with_defaults(value: Vec4, k: usize) -> Vec4 {
    let mut out = [0.0, 0.0, 0.0, 1.0];
    out[..k].copy_from_slice(&value.to_array()[..k]);
    Vec4::from_array(out)
}

fn map_params(map: &Map, u: f32, v: f32) -> (f32, f32) {
    ((u - map.u1) * map.inv_du, (v - map.v1) * map.inv_dv)
}

/// The grid coordinate of step i of n over [a, b]: i·((b − a)/n) + a, and
/// exactly b at i = n (GL 2.1 §5.1).
fn grid_coord(i: i64, n: i32, a: f32, b: f32) -> f32 {
    if i == n as i64 {
        b
    } else {
        i as f32 * ((b - a) / n as f32) + a
    }
}

/// The texture-coordinate map that counts: the highest enabled one.
fn texture_map(enabled: impl Fn(usize) -> bool) -> Option<MapKind> {
    [MapKind::TexCoord4, MapKind::TexCoord3, MapKind::TexCoord2, MapKind::TexCoord1]
        .into_iter()
        .zip([3, 2, 1, 0])
        .find(|&(_, slot)| enabled(slot))
        .map(|(kind, _)| kind)
}

const MAP1_TEXTURE: [C; 4] = [C::Map1TextureCoord1, C::Map1TextureCoord2, C::Map1TextureCoord3, C::Map1TextureCoord4];
const MAP2_TEXTURE: [C; 4] = [C::Map2TextureCoord1, C::Map2TextureCoord2, C::Map2TextureCoord3, C::Map2TextureCoord4];

impl Context {
    // Commands that define maps and grids.

    /// glMap1: `points` holds `order` points of the target's components.
    pub fn map1(&mut self, target: Map1Target, u1: f32, u2: f32, order: usize, points: Arc<[f32]>) -> GlResult {
        self.check_map(u1 == u2)?;
        let kind = MapKind::from(target);
        self.eval.set_map1(kind, Map::new(u1, u2, 0.0, 1.0, order, 1, kind.components(), points));
        Ok(())
    }

    /// glMap2: `points` holds uorder × vorder points, v varying fastest.
    #[expect(clippy::too_many_arguments, reason = "GL's own parameter list")]
    pub fn map2(&mut self, target: Map2Target, u1: f32, u2: f32, uorder: usize, v1: f32, v2: f32, vorder: usize, points: Arc<[f32]>) -> GlResult {
        self.check_map(u1 == u2 || v1 == v2)?;
        let kind = MapKind::from(target);
        self.eval.set_map2(kind, Map::new(u1, u2, v1, v2, uorder, vorder, kind.components(), points));
        Ok(())
    }

    /// The errors glMap checks when it runs: an empty domain, and (for every
    /// target, as GL 2.1 §5.1 and Mesa have it) a texture unit other than 0.
    fn check_map(&mut self, empty_domain: bool) -> GlResult {
        self.state_change()?;
        if empty_domain {
            return Err(GlError::InvalidValue);
        }
        if self.texture.active_unit != 0 {
            return Err(GlError::InvalidOperation);
        }
        Ok(())
    }

    /// glMapGrid1.
    pub fn map_grid1(&mut self, segments: i32, u1: f32, u2: f32) -> GlResult {
        self.state_change()?;
        if segments < 1 {
            return Err(GlError::InvalidValue);
        }
        self.eval.grid1 = Grid1 { segments, u1, u2 };
        Ok(())
    }

    /// glMapGrid2.
    pub fn map_grid2(&mut self, u_segments: i32, u1: f32, u2: f32, v_segments: i32, v1: f32, v2: f32) -> GlResult {
        self.state_change()?;
        if u_segments < 1 || v_segments < 1 {
            return Err(GlError::InvalidValue);
        }
        self.eval.grid2 = Grid2 { u_segments, u1, u2, v_segments, v1, v2 };
        Ok(())
    }

    // Evaluation.

    /// The vertex map that counts: VERTEX_4 over VERTEX_3.
    fn vertex_map(&self, vertex4: C, vertex3: C) -> Option<MapKind> {
        if self.enabled.contains(vertex4) {
            Some(MapKind::Vertex4)
        } else if self.enabled.contains(vertex3) {
            Some(MapKind::Vertex3)
        } else {
            None
        }
    }

    /// The vertex glEvalCoord1(u) stands for; `None` without a vertex map.
    pub fn evaluate1(&self, u: f32) -> Option<SubmittedVertex> {
        let on = |cap| self.enabled.contains(cap);
        let vertex = self.vertex_map(C::Map1Vertex4, C::Map1Vertex3)?;
        let mut attribs = self.current;
        if on(C::Map1Color4) {
            attribs.color = eval_map1(self.eval.map1(MapKind::Color4), MapKind::Color4, u);
        }
        if on(C::Map1Normal) {
            attribs.normal = eval_map1(self.eval.map1(MapKind::Normal), MapKind::Normal, u).truncate().into();
        }
        if let Some(kind) = texture_map(|slot| on(MAP1_TEXTURE[slot])) {
            attribs.tex_coords[0] = eval_map1(self.eval.map1(kind), kind, u);
        }
        let position = eval_map1(self.eval.map1(vertex), vertex, u);
        Some(SubmittedVertex { position, attribs })
    }

    /// The vertex glEvalCoord2(u, v) stands for; `None` without a vertex map.
    pub fn evaluate2(&self, u: f32, v: f32) -> Option<SubmittedVertex> {
        let on = |cap| self.enabled.contains(cap);
        let vertex = self.vertex_map(C::Map2Vertex4, C::Map2Vertex3)?;
        let mut attribs = self.current;
        if on(C::Map2Color4) {
            attribs.color = eval_map2(self.eval.map2(MapKind::Color4), MapKind::Color4, u, v);
        }
        if on(C::Map2Normal) {
            attribs.normal = eval_map2(self.eval.map2(MapKind::Normal), MapKind::Normal, u, v).truncate().into();
        }
        if let Some(kind) = texture_map(|slot| on(MAP2_TEXTURE[slot])) {
            attribs.tex_coords[0] = eval_map2(self.eval.map2(kind), kind, u, v);
        }
        let map = self.eval.map2(vertex);
        let k = vertex.components();
        let position = if on(C::AutoNormal) {
            let (s, t) = map_params(map, u, v);
            let [point, du, dv] = bezier_surface_partials(&map.net, map.uorder, map.vorder, s, t);
            // ∂p/∂u = ∂p/∂u'·(1/(u2 − u1)): a reversed domain turns its partial round.
            let flip = (map.inv_du < 0.0) != (map.inv_dv < 0.0);
            let n = auto_normal(point, du, dv, k);
            attribs.normal = if flip { -n } else { n }.into();
            with_defaults(point, k)
        } else {
            eval_map2(map, vertex, u, v)
        };
        Some(SubmittedVertex { position, attribs })
    }

    /// glEvalCoord1: a vertex of the open primitive (nothing outside one, as glVertex).
    pub fn eval_coord1(&mut self, u: f32) -> GlResult {
        if self.inside_begin_end() {
            if let Some(v) = self.evaluate1(u) {
                self.push_vertex(v);
            }
        }
        Ok(())
    }

    /// glEvalCoord2.
    pub fn eval_coord2(&mut self, u: f32, v: f32) -> GlResult {
        if self.inside_begin_end() {
            if let Some(vertex) = self.evaluate2(u, v) {
                self.push_vertex(vertex);
            }
        }
        Ok(())
    }

    /// glEvalPoint1: glEvalCoord1 at grid step i.
    pub fn eval_point1(&mut self, i: i32) -> GlResult {
        let g = self.eval.grid1;
        self.eval_coord1(grid_coord(i as i64, g.segments, g.u1, g.u2))
    }

    /// glEvalPoint2.
    pub fn eval_point2(&mut self, i: i32, j: i32) -> GlResult {
        let g = self.eval.grid2;
        self.eval_coord2(grid_coord(i as i64, g.u_segments, g.u1, g.u2), grid_coord(j as i64, g.v_segments, g.v1, g.v2))
    }

    /// glEvalMesh1: points or one line strip through grid steps i1..=i2.
    pub fn eval_mesh1(&mut self, mode: MeshMode1, i1: i32, i2: i32) -> GlResult {
        self.state_change()?;
        let count = i2 as i64 - i1 as i64 + 1;
        if count <= 0 || count > MAX_MESH_POINTS || self.vertex_map(C::Map1Vertex4, C::Map1Vertex3).is_none() {
            return Ok(());
        }
        let g = self.eval.grid1;
        let vertices: Vec<SubmittedVertex> =
            (i1 as i64..=i2 as i64).filter_map(|i| self.evaluate1(grid_coord(i, g.segments, g.u1, g.u2))).collect();
        let primitive = match mode {
            MeshMode1::Point => PrimitiveMode::Points,
            MeshMode1::Line => PrimitiveMode::LineStrip,
        };
        self.lighting_begin();
        self.draw(primitive, &vertices);
        Ok(())
    }

    /// glEvalMesh2: points (rows of i inside j), line strips along each row
    /// then each column, or one quad strip per row.
    pub fn eval_mesh2(&mut self, mode: PolygonMode, i1: i32, i2: i32, j1: i32, j2: i32) -> GlResult {
        self.state_change()?;
        let columns = i2 as i64 - i1 as i64 + 1;
        let rows = j2 as i64 - j1 as i64 + 1;
        if columns <= 0 || rows <= 0 || columns.saturating_mul(rows) > MAX_MESH_POINTS || self.vertex_map(C::Map2Vertex4, C::Map2Vertex3).is_none() {
            return Ok(());
        }
        let g = self.eval.grid2;
        let u_at = |i: i64| grid_coord(i, g.u_segments, g.u1, g.u2);
        let v_at = |j: i64| grid_coord(j, g.v_segments, g.v1, g.v2);
        let (i_range, j_range) = (i1 as i64..=i2 as i64, j1 as i64..=j2 as i64);
        // Evaluated a row (or column) at a time, so memory stays one row long.
        let row = |c: &Context, j: i64| -> Vec<SubmittedVertex> { i_range.clone().filter_map(|i| c.evaluate2(u_at(i), v_at(j))).collect() };
        self.lighting_begin();
        match mode {
            // One glBegin(GL_POINTS) in the spec; points are independent, so rows are drawn apart.
            PolygonMode::Point => {
                for j in j_range.clone() {
                    let points = row(self, j);
                    self.draw(PrimitiveMode::Points, &points);
                }
            }
            PolygonMode::Line => {
                for j in j_range.clone() {
                    let strip = row(self, j);
                    self.draw(PrimitiveMode::LineStrip, &strip);
                }
                for i in i_range.clone() {
                    let strip: Vec<SubmittedVertex> = j_range.clone().filter_map(|j| self.evaluate2(u_at(i), v_at(j))).collect();
                    self.draw(PrimitiveMode::LineStrip, &strip);
                }
            }
            PolygonMode::Fill => {
                let mut lower = row(self, j1 as i64);
                let mut strip = Vec::with_capacity(2 * lower.len());
                for j in j1 as i64..j2 as i64 {
                    let upper = row(self, j + 1);
                    strip.clear();
                    for (a, b) in lower.iter().zip(&upper) {
                        strip.push(*a);
                        strip.push(*b);
                    }
                    self.draw_mesh_row(&strip);
                    lower = upper;
                }
            }
        }
        Ok(())
    }

    // Queries.

    /// glGetMap{f,d,i}v.
    pub fn get_map(&self, target: u32, query: MapQuery) -> GlResult<Value> {
        self.require_outside_begin_end()?;
        let (map, two_d) = match Map1Target::try_from(target) {
            Ok(t) => (self.eval.map1(t.into()), false),
            Err(_) => (self.eval.map2(Map2Target::try_from(target)?.into()), true),
        };
        let floats = |v: &[f32]| Value::Floats(v.iter().map(|&x| x as f64).collect());
        Ok(match (query, two_d) {
            (MapQuery::Coeff, _) => floats(&map.points),
            (MapQuery::Order, false) => Value::int(map.uorder as i64),
            (MapQuery::Order, true) => Value::Ints(vec![map.uorder as i64, map.vorder as i64]),
            (MapQuery::Domain, false) => floats(&[map.u1, map.u2]),
            (MapQuery::Domain, true) => floats(&[map.u1, map.u2, map.v1, map.v2]),
        })
    }

    /// The glGet pnames of the evaluators (GL_AUTO_NORMAL and the map enables are capabilities).
    pub fn query_eval(&self, pname: u32) -> Option<Value> {
        let floats = |v: &[f32]| Value::Floats(v.iter().map(|&x| x as f64).collect());
        let (g1, g2) = (&self.eval.grid1, &self.eval.grid2);
        Some(match pname {
            GL_MAX_EVAL_ORDER => Value::int(MAX_EVAL_ORDER as i64),
            GL_MAP1_GRID_DOMAIN => floats(&[g1.u1, g1.u2]),
            GL_MAP1_GRID_SEGMENTS => Value::int(g1.segments as i64),
            GL_MAP2_GRID_DOMAIN => floats(&[g2.u1, g2.u2, g2.v1, g2.v2]),
            GL_MAP2_GRID_SEGMENTS => Value::Ints(vec![g2.u_segments as i64, g2.v_segments as i64]),
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::eval::pad_points;

    fn binomial(n: usize, i: usize) -> f64 {
        (0..i).fold(1.0, |acc, m| acc * (n - m) as f64 / (m + 1) as f64)
    }

    /// B_i^n(t) = C(n, i) t^i (1 − t)^(n − i), with 0^0 = 1.
    fn bernstein(n: usize, i: usize, t: f64) -> f64 {
        binomial(n, i) * t.powi(i as i32) * (1.0 - t).powi((n - i) as i32)
    }

    /// d/dt B_i^n(t) = n (B_{i−1}^{n−1}(t) − B_i^{n−1}(t)).
    fn bernstein_derivative(n: usize, i: usize, t: f64) -> f64 {
        if n == 0 {
            return 0.0;
        }
        let lower = |m: isize| if m < 0 || m as usize > n - 1 { 0.0 } else { bernstein(n - 1, m as usize, t) };
        n as f64 * (lower(i as isize - 1) - lower(i as isize))
    }

    /// A deterministic pseudo-random net in [−10, 10].
    fn net(count: usize, seed: u32) -> Vec<f32> {
        let mut x = seed.wrapping_mul(2654435761).wrapping_add(1);
        (0..count)
            .map(|_| {
                x ^= x << 13;
                x ^= x >> 17;
                x ^= x << 5;
                (x % 20001) as f32 / 1000.0 - 10.0
            })
            .collect()
    }

    /// Σ_i Σ_j B_i(u) B_j(v) P_ij in f64, with the u and v derivatives.
    fn surface_f64(points: &[f32], k: usize, uo: usize, vo: usize, u: f64, v: f64) -> [Vec<f64>; 3] {
        let mut out = [vec![0.0; k], vec![0.0; k], vec![0.0; k]];
        for i in 0..uo {
            for j in 0..vo {
                let p = &points[(i * vo + j) * k..];
                let (bu, bv) = (bernstein(uo - 1, i, u), bernstein(vo - 1, j, v));
                let (du, dv) = (bernstein_derivative(uo - 1, i, u), bernstein_derivative(vo - 1, j, v));
                for c in 0..k {
                    out[0][c] += bu * bv * p[c] as f64;
                    out[1][c] += du * bv * p[c] as f64;
                    out[2][c] += bu * dv * p[c] as f64;
                }
            }
        }
        out
    }

    const PARAMS: [f32; 7] = [0.0, 0.1, 0.25, 0.5, 0.7, 0.9, 1.0];

    #[test]
    fn curves_match_the_bernstein_sum() {
        for order in 1..=MAX_EVAL_ORDER {
            let k = 3;
            let points = net(order * k, order as u32);
            let padded = pad_points(&points, k);
            for &t in &PARAMS {
                let out = bezier_curve(&padded, 1, order, t).to_array();
                let exact = surface_f64(&points, k, order, 1, t as f64, 0.0);
                for c in 0..k {
                    // Horner's rule loses some digits at high orders: relative to the
                    // net's size (10), well under a 1/256 pixel of a 512-pixel view.
                    let tolerance = if order <= 10 { 1e-5 } else { 1e-3 };
                    assert!((out[c] as f64 - exact[0][c]).abs() <= tolerance * 10.0, "order {order} t {t}: {} vs {}", out[c], exact[0][c]);
                }
            }
        }
    }

    #[test]
    fn curve_end_points_are_the_end_control_points() {
        let points = pad_points(&net(4 * 6, 7), 4);
        assert_eq!(bezier_curve(&points, 1, 6, 0.0), points[0]);
        // t = 1: only the last term survives; the binomial arithmetic ends at 1 exactly.
        assert_eq!(bezier_curve(&points, 1, 6, 1.0), points[5]);
    }

    #[test]
    fn surfaces_and_partials_match_the_bernstein_sums() {
        for (uo, vo) in [(1, 1), (1, 4), (4, 1), (2, 2), (2, 3), (3, 2), (4, 4), (3, 6), (7, 2), (5, 5)] {
            for k in [1, 3, 4] {
                let points = net(uo * vo * k, (uo * 31 + vo * 7 + k) as u32);
                let padded = pad_points(&points, k);
                for &u in &PARAMS {
                    for &v in &PARAMS {
                        let exact = surface_f64(&points, k, uo, vo, u as f64, v as f64);
                        let horner = bezier_surface(&padded, uo, vo, u, v).to_array();
                        let [point, du, dv] = bezier_surface_partials(&padded, uo, vo, u, v).map(|x| x.to_array());
                        for c in 0..k {
                            assert!((horner[c] as f64 - exact[0][c]).abs() < 1e-4, "{uo}x{vo} horner at ({u},{v})");
                            assert!((point[c] as f64 - exact[0][c]).abs() < 1e-4, "{uo}x{vo} de Casteljau at ({u},{v})");
                            // Directions without the degree factor: scale the exact ones back.
                            let scale_u = (uo - 1).max(1) as f64;
                            let scale_v = (vo - 1).max(1) as f64;
                            assert!((du[c] as f64 - exact[1][c] / scale_u).abs() < 1e-4, "{uo}x{vo} du at ({u},{v})");
                            assert!((dv[c] as f64 - exact[2][c] / scale_v).abs() < 1e-4, "{uo}x{vo} dv at ({u},{v})");
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn auto_normal_of_a_plane_and_of_a_rational_patch() {
        // The plane z = 0 over u → x, v → y: normal +z.
        let plane = [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0];
        let [p, du, dv] = bezier_surface_partials(&pad_points(&plane, 3), 2, 2, 0.3, 0.6);
        assert_eq!(auto_normal(p, du, dv, 3), Vec3::Z);
        // The same plane with every point scaled by its weight: p/w is the plane,
        // so the normal stays +z whatever the weights.
        let weights = [1.0f32, 2.0, 3.0, 0.5];
        let mut rational = [0.0f32; 16];
        for q in 0..4 {
            for c in 0..3 {
                rational[q * 4 + c] = plane[q * 3 + c] * weights[q];
            }
            rational[q * 4 + 3] = weights[q];
        }
        let [p, du, dv] = bezier_surface_partials(&pad_points(&rational, 4), 2, 2, 0.3, 0.6);
        let n = auto_normal(p, du, dv, 4);
        assert!((n - Vec3::Z).length() < 1e-6, "{n}");
    }

    #[test]
    fn grid_steps_end_exactly_on_the_domain() {
        assert_eq!(grid_coord(0, 3, 0.1, 0.7), 0.1);
        assert_eq!(grid_coord(3, 3, 0.1, 0.7), 0.7);
        assert!((grid_coord(1, 3, 0.1, 0.7) - 0.3).abs() < 1e-7);
    }

    #[test]
    fn map_extent_checks_order_and_stride() {
        assert_eq!(map_extent(3, 4, 3), Ok(12));
        assert_eq!(map_extent(3, 2, 5), Ok(8));
        assert_eq!(map_extent(3, 0, 3), Err(GlError::InvalidValue));
        assert_eq!(map_extent(3, 31, 3), Err(GlError::InvalidValue));
        assert_eq!(map_extent(3, 2, 2), Err(GlError::InvalidValue));
        assert_eq!(map_extent(1, i32::MAX, i32::MAX), Err(GlError::InvalidValue));
        assert_eq!(map_extent(4, 30, i32::MAX), Ok(29 * i32::MAX as usize + 4));
    }

    fn context() -> Context {
        use crate::context::Visual;
        use crate::framebuffer::ColorFormat;
        Context::new(Visual { format: ColorFormat::Rgba, depth_bits: 24, stencil_bits: 8, accum_bits: 0 })
    }

    fn patch(k: usize) -> Arc<[f32]> {
        net(2 * 2 * k, k as u32).into()
    }

    #[test]
    fn evaluation_leaves_the_current_values_alone() {
        let mut c = context();
        c.map2(Map2Target::Vertex3, 0.0, 1.0, 2, 0.0, 1.0, 2, patch(3)).unwrap();
        c.map2(Map2Target::Color4, 0.0, 1.0, 2, 0.0, 1.0, 2, patch(4)).unwrap();
        c.map2(Map2Target::Normal, 0.0, 1.0, 2, 0.0, 1.0, 2, patch(3)).unwrap();
        c.map2(Map2Target::TextureCoord2, 0.0, 1.0, 2, 0.0, 1.0, 2, patch(2)).unwrap();
        for cap in [C::Map2Vertex3, C::Map2Color4, C::Map2Normal, C::Map2TextureCoord2, C::Lighting, C::ColorMaterial] {
            c.set_capability(cap, true).unwrap();
        }
        c.color(Vec4::new(0.3, 0.3, 0.3, 1.0)).unwrap();
        c.tex_coord(Vec4::new(0.5, 0.25, 0.0, 1.0)).unwrap();
        let before = c.current;
        c.eval_mesh2(PolygonMode::Fill, 0, 1, 0, 1).unwrap();
        c.set_capability(C::AutoNormal, true).unwrap();
        c.eval_mesh2(PolygonMode::Fill, 0, 1, 0, 1).unwrap();
        c.begin(PrimitiveMode::Points).unwrap();
        c.eval_coord2(0.5, 0.5).unwrap();
        c.eval_point2(1, 1).unwrap();
        let evaluated = c.open_primitive.as_ref().unwrap().vertices().to_vec();
        c.end().unwrap();
        assert_eq!(c.current, before);
        // The vertices carry the evaluated values instead.
        assert_eq!(evaluated.len(), 2);
        assert_ne!(evaluated[0].attribs.color, before.color);
        assert_ne!(evaluated[0].attribs.tex_coords[0], before.tex_coords[0]);
    }

    #[test]
    fn maps_need_texture_unit_0_and_a_domain() {
        let mut c = context();
        c.texture.active_unit = 1;
        assert_eq!(c.map1(Map1Target::TextureCoord2, 0.0, 1.0, 2, patch(1)), Err(GlError::InvalidOperation));
        assert_eq!(c.map2(Map2Target::Vertex3, 0.0, 1.0, 2, 0.0, 1.0, 2, patch(3)), Err(GlError::InvalidOperation));
        assert!(c.get_map(GL_MAP1_VERTEX_3, MapQuery::Order).is_ok());
        c.texture.active_unit = 0;
        assert_eq!(c.map1(Map1Target::Vertex3, 2.0, 2.0, 2, patch(1)), Err(GlError::InvalidValue));
        assert_eq!(c.map2(Map2Target::Vertex3, 0.0, 1.0, 2, 3.0, 3.0, 2, patch(3)), Err(GlError::InvalidValue));
        assert_eq!(c.get_map(GL_MAP1_VERTEX_3, MapQuery::Order), Ok(Value::int(1)));
    }

    #[test]
    fn vertex_4_wins_and_no_vertex_map_means_no_vertex() {
        let mut c = context();
        assert!(c.evaluate1(0.5).is_none());
        c.map1(Map1Target::Vertex3, 0.0, 1.0, 2, vec![0.0, 0.0, 0.0, 2.0, 2.0, 2.0].into()).unwrap();
        c.map1(Map1Target::Vertex4, 0.0, 1.0, 2, vec![0.0, 0.0, 0.0, 1.0, 4.0, 4.0, 4.0, 1.0].into()).unwrap();
        c.set_capability(C::Map1Vertex3, true).unwrap();
        assert_eq!(c.evaluate1(0.5).unwrap().position, Vec4::new(1.0, 1.0, 1.0, 1.0));
        c.set_capability(C::Map1Vertex4, true).unwrap();
        assert_eq!(c.evaluate1(0.5).unwrap().position, Vec4::new(2.0, 2.0, 2.0, 1.0));
        // The highest texture-coordinate map counts; missing components are (0, 0, 0, 1).
        c.map1(Map1Target::TextureCoord1, 0.0, 1.0, 1, vec![0.75].into()).unwrap();
        c.map1(Map1Target::TextureCoord3, 0.0, 1.0, 1, vec![0.1, 0.2, 0.3].into()).unwrap();
        c.set_capability(C::Map1TextureCoord1, true).unwrap();
        assert_eq!(c.evaluate1(0.5).unwrap().attribs.tex_coords[0], Vec4::new(0.75, 0.0, 0.0, 1.0));
        c.set_capability(C::Map1TextureCoord3, true).unwrap();
        assert_eq!(c.evaluate1(0.5).unwrap().attribs.tex_coords[0], Vec4::new(0.1, 0.2, 0.3, 1.0));
    }

    #[test]
    fn huge_and_empty_meshes_draw_nothing_quickly() {
        let mut c = context();
        c.map2(Map2Target::Vertex3, 0.0, 1.0, 2, 0.0, 1.0, 2, patch(3)).unwrap();
        c.set_capability(C::Map2Vertex3, true).unwrap();
        c.map1(Map1Target::Vertex3, f32::NAN, 1.0, 2, patch(3)).unwrap();
        c.set_capability(C::Map1Vertex3, true).unwrap();
        let start = std::time::Instant::now();
        c.eval_mesh2(PolygonMode::Fill, i32::MIN, i32::MAX, i32::MIN, i32::MAX).unwrap();
        c.eval_mesh1(MeshMode1::Line, i32::MIN, i32::MAX).unwrap();
        c.eval_mesh2(PolygonMode::Line, 5, 4, 0, 1).unwrap();
        c.eval_mesh1(MeshMode1::Point, 0, 3).unwrap();
        assert!(start.elapsed().as_secs() < 5);
    }

    #[test]
    fn a_reversed_domain_turns_the_auto_normal_round() {
        // The plane z = 0, u → x, v → y: normal +z over [0, 1]²; u over [1, 0] mirrors
        // the parameterisation, so ∂p/∂u and the normal change sign.
        let plane: Arc<[f32]> = vec![0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0].into();
        let mut c = context();
        c.set_capability(C::Map2Vertex3, true).unwrap();
        c.set_capability(C::AutoNormal, true).unwrap();
        c.map2(Map2Target::Vertex3, 0.0, 1.0, 2, 0.0, 1.0, 2, plane.clone()).unwrap();
        assert_eq!(c.evaluate2(0.5, 0.5).unwrap().attribs.normal, glam::Vec3A::Z);
        c.map2(Map2Target::Vertex3, 1.0, 0.0, 2, 0.0, 1.0, 2, plane.clone()).unwrap();
        assert_eq!(c.evaluate2(0.5, 0.5).unwrap().attribs.normal, -glam::Vec3A::Z);
        c.map2(Map2Target::Vertex3, 1.0, 0.0, 2, 1.0, 0.0, 2, plane).unwrap();
        assert_eq!(c.evaluate2(0.5, 0.5).unwrap().attribs.normal, glam::Vec3A::Z);
    }
}
