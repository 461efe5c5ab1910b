//! Clipping in homogeneous clip space.
//!
//! In: a polygon (from one triangle) or a segment of [`ClipVertex`]es, the
//! view volume −w ≤ x, y, z ≤ w, and the enabled user clip planes (eye space).
//! Out: the part inside all of them, every attribute interpolated linearly in
//! clip space (so perspective-correct once divided). Outcodes come first: a
//! primitive wholly inside never enters the clipper, one wholly outside a
//! single plane is dropped.
//!
//! Each intersection is computed from the inside vertex towards the outside
//! one, so an edge shared by two primitives is cut at the same point for both.
//!
//! Triangles with coordinates beyond [`EXACT_XY_ABOVE`] are cut by the four
//! x/y planes in a different way first ([`clip_xy_exact`]): in f64, each new
//! vertex the intersection of two planes through the eye, so that its window
//! position is accurate whatever the magnitude of the input (an edge between
//! two vertices at 1e30 that crosses the window is placed to 1e-16 of its
//! length, where the f32 cut is off by 1e23). Below the threshold the f32
//! cuts stay (Mesa's llvmpipe clips in f32: ordinary scenes match it).

use glam::{DVec3, Vec4};

use crate::vertex::ClipVertex;

/// Planes of the view volume, as dot products with clip coordinates.
const VIEW_PLANES: [Vec4; 6] = [
    Vec4::new(1.0, 0.0, 0.0, 1.0),
    Vec4::new(-1.0, 0.0, 0.0, 1.0),
    Vec4::new(0.0, 1.0, 0.0, 1.0),
    Vec4::new(0.0, -1.0, 0.0, 1.0),
    Vec4::new(0.0, 0.0, 1.0, 1.0),
    Vec4::new(0.0, 0.0, -1.0, 1.0),
];

/// The view-volume outcode of the x, y, z lanes outside from below (bits
/// 0–2 of the index: planes 0, 2, 4) and from above (bits 3–5: planes 1,
/// 3, 5): one look-up for two vector compares.
const VIEW_OUTCODES: [u32; 64] = {
    let mut table = [0u32; 64];
    let mut i = 0;
    while i < 64 {
        let mut lane = 0;
        while lane < 3 {
            table[i] |= ((i as u32 >> lane) & 1) << (2 * lane) | ((i as u32 >> (lane + 3)) & 1) << (2 * lane + 1);
            lane += 1;
        }
        i += 1;
    }
    table
};

/// Outcode bits of the view volume's planes.
const VIEW_PLANE_BITS: u32 = 0x3f;

/// Moves a clipped vertex onto the view volume where rounding left it
/// outside. Every vertex the clipper returns is inside in exact arithmetic,
/// but an f32 intersection carries an error relative to the *input's*
/// magnitude: cutting an edge from 1e30 to the origin can leave a vertex with
/// w ≈ 1e-30 and x ≈ 1e23, which the perspective divide would send 1e53
/// pixels away (found by tests/stress.rs, "huge-coordinates": an i64 overflow
/// in the rasterizer's edge functions). Clamping only removes rounding error.
fn into_view_volume(v: &mut ClipVertex) {
    let w = v.clip.w.max(0.0);
    v.clip = Vec4::new(v.clip.x.max(-w).min(w), v.clip.y.max(-w).min(w), v.clip.z.max(-w).min(w), w);
}

/// Most vertices a clipped triangle can have: 3 + one per plane.
pub const MAX_CLIPPED_VERTICES: usize = 3 + 12;

/// A triangle whose largest |x|, |y| or |w| in clip space exceeds this is cut
/// by the x/y planes with [`clip_xy_exact`]. The f32 cut's error is about
/// 6e-8 of that magnitude in clip units: below 2^12 it stays under 2.5e-4,
/// 0.06 px on a 512-pixel viewport, as llvmpipe's does.
pub const EXACT_XY_ABOVE: f32 = 4096.0;

/// Outcode bits of the x and y planes of the view volume.
const XY_PLANE_BITS: u32 = 0xf;

/// The x/y planes of the view volume as normals in (x, y, w): inside when n·(x, y, w) ≥ 0.
const XY_PLANES: [DVec3; 4] = [
    DVec3::new(1.0, 0.0, 1.0),
    DVec3::new(-1.0, 0.0, 1.0),
    DVec3::new(0.0, 1.0, 1.0),
    DVec3::new(0.0, -1.0, 1.0),
];

/// A clip vertex's (x, y, w) in f64.
fn xyw(v: &ClipVertex) -> DVec3 {
    DVec3::new(v.clip.x as f64, v.clip.y as f64, v.clip.w as f64)
}

/// Whether a primitive has a coordinate beyond [`EXACT_XY_ABOVE`].
fn is_huge(v: &ClipVertex) -> bool {
    v.clip.x.abs().max(v.clip.y.abs()).max(v.clip.w.abs()) > EXACT_XY_ABOVE
}

/// Where segment a–b meets x/y plane `k` of the view volume, as (x/w, y/w):
/// the ray on both the segment's plane through the eye (a × b) and the view
/// plane, as in [`clip_xy_exact`]. None when a × b vanishes (the segment
/// points at the eye) or the ray is not in front.
fn line_cut_xy(a: &ClipVertex, b: &ClipVertex, k: usize) -> Option<(f64, f64)> {
    let (p, q) = (xyw(a), xyw(b));
    let plane = XY_PLANES[k];
    let mut cut = p.cross(q).cross(plane);
    let (dp, dq) = (plane.dot(p), plane.dot(q));
    let between = if dp >= 0.0 { q * dp - p * dq } else { p * dq - q * dp };
    if cut.dot(between) < 0.0 {
        cut = -cut;
    }
    (cut.z > 0.0 && cut.is_finite()).then(|| (cut.x / cut.z, cut.y / cut.z))
}

/// Cuts triangle `tri` by the x/y planes of the view volume named in
/// `outcodes`, exactly enough for any magnitude; false (and `tri` untouched)
/// when the triangle's (x, y, w) are linearly dependent or not finite, which
/// the ordinary clipper handles.
///
/// In (x, y, w) the triangle is the cone of positive combinations of its
/// vertices a, b, c, and each plane of the view volume passes through the
/// origin. Every vertex of the clipped polygon is a ray on two planes — an
/// edge plane (a × b, …) or a view plane — so it is computed as the cross
/// product of their normals: the edge normals are 2×2 determinants of f32
/// values (products exact in f64, one rounding), the view normals are exact,
/// and nothing is ever computed as a far vertex plus a long step towards
/// another. The attributes are then interpolated with the ray's barycentric
/// weights (n_bc·r, n_ca·r, n_ab·r), and the clip position is the ray itself
/// scaled by their sum, so that x/w and y/w keep the ray's accuracy.
fn clip_xy_exact(tri: &mut Vec<ClipVertex>, outcodes: u32, clip_edge_flag: bool) -> bool {
    let (a, b, c) = (xyw(&tri[0]), xyw(&tri[1]), xyw(&tri[2]));
    let det = a.dot(b.cross(c));
    if !(det.is_finite() && det != 0.0) {
        return false;
    }
    // Edge normals with the triangle on their positive side.
    let sign = det.signum();
    let (n_ab, n_bc, n_ca) = (a.cross(b) * sign, b.cross(c) * sign, c.cross(a) * sign);
    // The polygon: rays, the normal of the plane of the edge leaving each, its edge flag.
    const MAX: usize = 3 + 4;
    let mut rays = [(DVec3::ZERO, DVec3::ZERO, false); MAX];
    rays[..3].copy_from_slice(&[(a, n_ab, tri[0].edge_flag), (b, n_bc, tri[1].edge_flag), (c, n_ca, tri[2].edge_flag)]);
    let mut n = 3;
    let mut next = rays;
    for (k, plane) in XY_PLANES.iter().enumerate() {
        if outcodes & (1 << k) == 0 {
            continue;
        }
        let mut m = 0;
        for i in 0..n {
            let (r, edge, flag) = rays[i];
            let s = rays[(i + 1) % n].0;
            let (dr, ds) = (plane.dot(r), plane.dot(s));
            let (r_in, s_in) = (dr >= 0.0, ds >= 0.0);
            // A convex polygon gains at most one vertex a plane; rays so
            // nearly dependent that rounding makes it cross a plane more
            // often are left to the ordinary clipper (`tri` is untouched).
            if m + usize::from(r_in) + usize::from(r_in != s_in) > MAX {
                return false;
            }
            if r_in {
                next[m] = rays[i];
                m += 1;
            }
            if r_in != s_in {
                // On both the edge's plane and the view plane; oriented to lie
                // between r and s (a positive combination of them).
                let mut cut = edge.cross(*plane);
                let between = if r_in { s * dr - r * ds } else { r * ds - s * dr };
                if cut.dot(between) < 0.0 {
                    cut = -cut;
                }
                // Leaving: the next edge runs along the view plane.
                next[m] = if r_in { (cut, *plane, clip_edge_flag) } else { (cut, edge, flag) };
                m += 1;
            }
        }
        n = m;
        rays = next;
        if n < 3 {
            tri.clear();
            return true;
        }
    }
    let (va, vb, vc) = (tri[0], tri[1], tri[2]);
    tri.clear();
    for &(r, _, flag) in &rays[..n] {
        let weights = [n_bc.dot(r).max(0.0), n_ca.dot(r).max(0.0), n_ab.dot(r).max(0.0)];
        let sum = weights[0] + weights[1] + weights[2];
        if !(sum > 0.0 && sum.is_finite()) {
            continue;
        }
        let [wa, wb, wc] = weights.map(|w| w / sum);
        let mix = |p: f32, q: f32, s: f32| (wa * p as f64 + wb * q as f64 + wc * s as f64) as f32;
        let mut v = ClipVertex::ZERO;
        for i in 0..v.attrs.len() {
            v.attrs[i] = mix(va.attrs[i], vb.attrs[i], vc.attrs[i]);
        }
        for i in 0..4 {
            v.eye[i] = mix(va.eye[i], vb.eye[i], vc.eye[i]);
        }
        // The ray is the clip-space (x, y, w) times `sum / |det|`.
        let scale = det.abs() / sum;
        v.clip = Vec4::new(
            (r.x * scale) as f32,
            (r.y * scale) as f32,
            mix(va.clip.z, vb.clip.z, vc.clip.z),
            (r.z * scale) as f32,
        );
        v.edge_flag = flag;
        tri.push(v);
    }
    if tri.len() < 3 {
        tri.clear();
    }
    true
}

/// The clip planes of one draw: the view volume plus the enabled user planes.
#[derive(Clone, Debug, Default)]
pub struct ClipPlanes {
    /// Enabled user planes in eye coordinates.
    pub user: Vec<Vec4>,
}

impl ClipPlanes {
    fn count(&self) -> usize {
        6 + self.user.len()
    }

    /// Signed distance of `v` to plane `k` (≥ 0 is inside).
    #[inline]
    fn distance(&self, k: usize, v: &ClipVertex) -> f32 {
        if k < 6 {
            VIEW_PLANES[k].dot(v.clip)
        } else {
            self.user[k - 6].dot(v.eye)
        }
    }

    /// Bit k set when `v` is outside plane k (NaN counts as outside).
    #[inline]
    pub fn outcode(&self, v: &ClipVertex) -> u32 {
        // The six view-volume distances as two vector compares: w + c has
        // planes 0, 2, 4 (x, y, z from below), w − c planes 1, 3, 5.
        let (c, w) = (v.clip, glam::Vec4::splat(v.clip.w));
        let outside_low = !(w + c).cmpge(glam::Vec4::ZERO).bitmask() & 7;
        let outside_high = !(w - c).cmpge(glam::Vec4::ZERO).bitmask() & 7;
        let mut code = VIEW_OUTCODES[(outside_low | outside_high << 3) as usize];
        for (k, plane) in self.user.iter().enumerate() {
            code |= ((!(plane.dot(v.eye) >= 0.0)) as u32) << (6 + k);
        }
        code
    }

    /// [`outcode`](Self::outcode), or all bits for a vertex with a
    /// non-finite clip or eye position.
    #[inline(always)]
    #[allow(clippy::eq_op)] // x − x on purpose: see below
    pub fn checked_outcode(&self, v: &ClipVertex) -> u32 {
        // x − x is 0 exactly for finite x (NaN for ±∞ and NaN), and a sum
        // with a NaN is NaN: one vector compare for both positions.
        if ((v.clip - v.clip) + (v.eye - v.eye)).cmpeq(Vec4::ZERO).all() {
            self.outcode(v)
        } else {
            u32::MAX
        }
    }

    /// Clips the convex polygon `poly` in place. Edge flags follow the edges:
    /// the part of an original edge keeps its flag; an edge made by a clip
    /// plane gets `clip_edge_flag`.
    pub fn clip_polygon(&self, poly: &mut Vec<ClipVertex>, mut outcodes: u32, clip_edge_flag: bool) {
        let view_cut = outcodes & VIEW_PLANE_BITS != 0;
        if outcodes & XY_PLANE_BITS != 0
            && poly.len() == 3
            && poly.iter().any(is_huge)
            && clip_xy_exact(poly, outcodes, clip_edge_flag)
        {
            if poly.is_empty() {
                return;
            }
            outcodes &= !XY_PLANE_BITS;
            if outcodes == 0 {
                poly.iter_mut().for_each(into_view_volume);
                return;
            }
        }
        let mut scratch = Vec::with_capacity(MAX_CLIPPED_VERTICES);
        for k in 0..self.count() {
            if outcodes & (1 << k) == 0 {
                continue;
            }
            scratch.clear();
            let n = poly.len();
            for i in 0..n {
                let a = &poly[i];
                let b = &poly[(i + 1) % n];
                let da = self.distance(k, a);
                let db = self.distance(k, b);
                let a_in = da >= 0.0;
                let b_in = db >= 0.0;
                if a_in {
                    scratch.push(*a);
                }
                if a_in != b_in {
                    let mut cut = if a_in {
                        ClipVertex::lerp(a, b, da / (da - db))
                    } else {
                        ClipVertex::lerp(b, a, db / (db - da))
                    };
                    // Leaving: the next edge runs along the plane. Entering:
                    // the next edge is the rest of the original edge a→b.
                    cut.edge_flag = if a_in { clip_edge_flag } else { a.edge_flag };
                    scratch.push(cut);
                }
            }
            std::mem::swap(poly, &mut scratch);
            if poly.len() < 3 {
                poly.clear();
                return;
            }
        }
        if view_cut {
            poly.iter_mut().for_each(into_view_volume);
        }
    }

    /// Clips the segment a–b; `None` when nothing is left.
    /// Clips the segment a–b; `None` when nothing is left.
    pub fn clip_line(&self, a: &ClipVertex, b: &ClipVertex, outcodes: u32) -> Option<(ClipVertex, ClipVertex)> {
        if is_huge(a) || is_huge(b) {
            return self.clip_huge_line(a, b, outcodes);
        }
        let (mut t0, mut t1) = (0.0f32, 1.0f32);
        for k in 0..self.count() {
            if outcodes & (1 << k) == 0 {
                continue;
            }
            let da = self.distance(k, a);
            let db = self.distance(k, b);
            if da < 0.0 && db < 0.0 {
                return None;
            }
            if da < 0.0 {
                t0 = t0.max(da / (da - db));
            } else if db < 0.0 {
                t1 = t1.min(da / (da - db));
            }
        }
        if !(t0 <= t1) {
            return None;
        }
        let mut start = if t0 > 0.0 { ClipVertex::lerp(a, b, t0) } else { *a };
        let mut end = if t1 < 1.0 { ClipVertex::lerp(a, b, t1) } else { *b };
        if outcodes & VIEW_PLANE_BITS != 0 {
            into_view_volume(&mut start);
            into_view_volume(&mut end);
        }
        Some((start, end))
    }

    /// [`clip_line`](Self::clip_line) beyond [`EXACT_XY_ABOVE`], in f64. Each
    /// cut's parameter is measured from the end inside its plane (an entering
    /// plane's as 1 − t from b: 1e-15 from a far end, which rounds t itself
    /// to 1 and would pick the wrong plane), and an end cut by an x/y plane
    /// gets its window position from [`line_cut_xy`]; the attributes
    /// interpolate with the parameter.
    fn clip_huge_line(&self, a: &ClipVertex, b: &ClipVertex, outcodes: u32) -> Option<(ClipVertex, ClipVertex)> {
        // Entering: the smallest 1 − t; leaving: the smallest t; with their planes.
        let (mut s0, mut t1) = (1.0f64, 1.0f64);
        let (mut k0, mut k1) = (None, None);
        for k in 0..self.count() {
            if outcodes & (1 << k) == 0 {
                continue;
            }
            let (da, db) = if k < 6 {
                let p = VIEW_PLANES[k].as_dvec4();
                (p.dot(a.clip.as_dvec4()), p.dot(b.clip.as_dvec4()))
            } else {
                let p = self.user[k - 6].as_dvec4();
                (p.dot(a.eye.as_dvec4()), p.dot(b.eye.as_dvec4()))
            };
            if !(da >= 0.0) && !(db >= 0.0) {
                return None;
            }
            if !(da >= 0.0) {
                let s = db / (db - da);
                if s < s0 {
                    (s0, k0) = (s, Some(k));
                }
            } else if !(db >= 0.0) {
                let t = da / (da - db);
                if t < t1 {
                    (t1, k1) = (t, Some(k));
                }
            }
        }
        let t0 = 1.0 - s0;
        if !(t0 <= t1) {
            return None;
        }
        let end_at = |t: f64, k: Option<usize>, whole: &ClipVertex| {
            let Some(k) = k else { return *whole };
            let mut v = ClipVertex::lerp(a, b, t as f32);
            if k < 4 {
                if let Some((x, y)) = line_cut_xy(a, b, k) {
                    let w = v.clip.w as f64;
                    v.clip.x = (x * w) as f32;
                    v.clip.y = (y * w) as f32;
                }
            }
            v
        };
        let mut start = end_at(t0, k0, a);
        let mut end = end_at(t1, k1, b);
        if outcodes & VIEW_PLANE_BITS != 0 {
            into_view_volume(&mut start);
            into_view_volume(&mut end);
        }
        Some((start, end))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vertex::attr;

    #[test]
    fn outcodes_follow_the_six_inequalities() {
        let values = [0.0f32, -0.0, 1.0, -1.0, 0.5, -2.0, 3.0, 1e30, -1e30, f32::INFINITY, f32::NEG_INFINITY, f32::NAN];
        let planes = ClipPlanes { user: vec![] };
        let mut checked = 0;
        for (i, &x) in values.iter().enumerate() {
            for (j, &y) in values.iter().enumerate() {
                for &z in &values[(i + j) % 4..(i + j) % 4 + 4] {
                    for &w in &[1.0f32, 0.5, 0.0, -1.0, f32::NAN, 2.0] {
                        let mut v = ClipVertex::ZERO;
                        v.clip = Vec4::new(x, y, z, w);
                        let d = [x + w, w - x, y + w, w - y, z + w, w - z];
                        let want = d.iter().enumerate().fold(0u32, |code, (k, d)| code | (((!(*d >= 0.0)) as u32) << k));
                        assert_eq!(planes.outcode(&v), want, "{:?}", v.clip);
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked > 3000);
    }

    fn vertex(x: f32, y: f32, z: f32, w: f32, color: f32) -> ClipVertex {
        let mut v = ClipVertex::ZERO;
        v.clip = Vec4::new(x, y, z, w);
        v.eye = v.clip;
        v.attrs[attr::COLOR] = color;
        v
    }

    fn inside_all(planes: &ClipPlanes, v: &ClipVertex, eps: f32) -> bool {
        (0..planes.count()).all(|k| planes.distance(k, v) >= -eps)
    }

    #[test]
    fn triangle_crossing_one_side_is_cut_and_colour_interpolated() {
        let planes = ClipPlanes::default();
        let tri = [vertex(0.0, 0.0, 0.0, 1.0, 0.0), vertex(3.0, 0.0, 0.0, 1.0, 1.0), vertex(0.0, 0.5, 0.0, 1.0, 0.0)];
        let code = tri.iter().fold(0, |c, v| c | planes.outcode(v));
        assert_eq!(code, 0b10);
        let mut poly = tri.to_vec();
        planes.clip_polygon(&mut poly, code, true);
        assert_eq!(poly.len(), 4);
        for v in &poly {
            assert!(inside_all(&planes, v, 1e-6));
        }
        // The cut on the x axis is at x = 1, a third of the way: colour 1/3.
        let cut = poly.iter().find(|v| (v.clip.x - 1.0).abs() < 1e-6 && v.clip.y == 0.0).unwrap();
        assert!((cut.attrs[attr::COLOR] - 1.0 / 3.0).abs() < 1e-6);
    }

    #[test]
    fn clipping_leaves_no_vertex_behind_the_eye() {
        let planes = ClipPlanes::default();
        let mut poly = vec![vertex(0.0, 0.0, 0.5, 1.0, 0.0), vertex(0.2, 0.0, -3.0, -1.0, 0.0), vertex(0.0, 0.3, 0.5, 1.0, 0.0)];
        let code = poly.iter().fold(0, |c, v| c | planes.outcode(v));
        planes.clip_polygon(&mut poly, code, true);
        assert!(poly.len() >= 3);
        for v in &poly {
            assert!(v.clip.w > 0.0);
            assert!(inside_all(&planes, v, 1e-5));
        }
    }

    #[test]
    fn user_plane_clips_in_eye_space() {
        let planes = ClipPlanes { user: vec![Vec4::new(-1.0, 0.0, 0.0, 0.0)] }; // keep x ≤ 0
        let a = vertex(-0.5, 0.0, 0.0, 1.0, 0.0);
        let b = vertex(0.5, 0.0, 0.0, 1.0, 1.0);
        let code = planes.outcode(&a) | planes.outcode(&b);
        let (s, e) = planes.clip_line(&a, &b, code).unwrap();
        assert_eq!(s.clip.x, -0.5);
        assert!(e.clip.x.abs() < 1e-6);
        assert!((e.attrs[attr::COLOR] - 0.5).abs() < 1e-6);
        let c = vertex(0.7, 0.0, 0.0, 1.0, 0.0);
        assert!(planes.clip_line(&b, &c, planes.outcode(&b) | planes.outcode(&c)).is_none());
    }

    #[test]
    fn edge_flags_mark_clip_edges() {
        let planes = ClipPlanes::default();
        let mut poly = vec![vertex(0.0, 0.0, 0.0, 1.0, 0.0), vertex(3.0, 0.0, 0.0, 1.0, 0.0), vertex(0.0, 0.5, 0.0, 1.0, 0.0)];
        let code = poly.iter().fold(0, |c, v| c | planes.outcode(v));
        planes.clip_polygon(&mut poly, code, false);
        let flags: Vec<bool> = poly.iter().map(|v| v.edge_flag).collect();
        assert_eq!(flags.iter().filter(|f| !**f).count(), 1);
    }
}
