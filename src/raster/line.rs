//! Line rasterization (non-antialiased, any width), as llvmpipe draws lines.
//!
//! In: the two [`WindowVertex`]es of a clipped segment (GL window
//! coordinates), the line width and the framebuffer height. Out: fragments,
//! one span per row.
//!
//! llvmpipe draws a line as a parallelogram: two long edges parallel to the
//! line, `round_half_away(width)` whole pixels apart across the minor axis
//! (so wide lines are the GL spec's column/row spans, not rotated
//! rectangles), and two end edges perpendicular to the major axis. Each end
//! edge sits at its endpoint, or is moved along the line onto the boundary
//! of the endpoint's pixel when the spec's diamond-exit rule says that pixel
//! must (start) or must not (end) be drawn but the plain endpoint would say
//! otherwise. The four corners are snapped to 1/256 pixel and the pixels
//! whose centres pass all four edge functions (ties by llvmpipe's fill
//! rule) are lit. All of this is done in gallium's window space, whose y
//! axis points down (`y_g = height − y`), because the tie rules are written
//! there. Measured against llvmpipe (docs/MESA-RASTER.md §5–§6,
//! `scripts/probes/p12_linemodel.c`): 0–0.09 % of lit pixels differ on
//! random lines; what remains are exact ties on slanted long edges.
//!
//! Attributes follow llvmpipe's "wide-line formula": they vary along the
//! major axis only (the value at a pixel is the value where the line crosses
//! the pixel centre's column, for x-major lines, or row), perspective-correct,
//! and are evaluated as planes in f32 like llvmpipe's. The constant (flat)
//! attributes come from the provoking vertex `b`.

use super::triangle::Plane as WindowPlane;
use crate::texture::TexPlanes;
use super::{RasterTarget, WindowVertex};
use crate::fragment::SPAN_MAX;
use crate::framebuffer::quantize_depth;
use crate::vertex::attr;

/// Sub-pixel units per pixel.
const ONE: i64 = 1 << crate::state::SUBPIXEL_BITS;

/// The parallelogram of a line in gallium fixed-point window coordinates,
/// relative to pixel centres (pixel (i, j)'s centre is at (ONE·i, ONE·j)).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct LineQuad {
    pub x: [i64; 4],
    pub y: [i64; 4],
}

/// llvmpipe's snap of a window coordinate, pixel-centre relative: 256·(v − 0.5)
/// rounded half away from zero by adding ±0.5 in f32 and truncating (its
/// `util_iround` on x86-64).
#[inline]
fn snap(v: f32) -> i64 {
    let f = (v - 0.5) * ONE as f32;
    (if f >= 0.0 { f + 0.5 } else { f - 0.5 }) as i64
}

/// The sign test llvmpipe's diamond rule uses: "is v ≥ 0".
#[inline]
fn nonneg(v: f32) -> bool {
    v >= 0.0
}

/// The offset of v from its pixel's centre, in [−0.5, 0.5).
#[inline]
fn centre_offset(v: f32) -> f32 {
    v - v.floor() - 0.5
}

/// The whole width of a line: round half away from zero, at least 1.
pub fn whole_width(width: f32) -> i64 {
    (width.max(1.0) + 0.5).floor() as i64
}

/// The line's parallelogram from `a` to `b` (gallium coordinates: y down).
/// `None` for a zero-length line, which draws nothing.
pub fn setup(a: (f32, f32), b: (f32, f32), width: f32) -> Option<LineQuad> {
    let (dx, dy) = (a.0 - b.0, a.1 - b.1);
    if dx * dx + dy * dy == 0.0 || !(dx.is_finite() && dy.is_finite()) {
        return None;
    }
    let (x1d, y1d) = (centre_offset(a.0), centre_offset(a.1));
    let (mut x2d, mut y2d) = (centre_offset(b.0), centre_offset(b.1));
    let half = whole_width(width) * ONE / 2;
    // Offsets that move the start (at v1) and end (at v2) planes.
    let (mut off1, mut off2) = ((0.0f32, 0.0f32), (0.0f32, 0.0f32));
    let (v1, v2);
    if dx.abs() >= dy.abs() {
        let k = dy / dx;
        if y2d == -0.5 && dy < 0.0 {
            y2d = 0.5;
        }
        // Diamond-exit rule: is the start pixel drawn, the end pixel drawn?
        let draw_start = if x1d.abs() + y1d.abs() < 0.5 {
            true
        } else if nonneg(x1d) == nonneg(-dx) {
            false
        } else if nonneg(-y1d) != nonneg(dy) {
            true
        } else {
            let cross = (a.1 - a.1.floor()) + x1d * k;
            cross < 1.0 && cross > 0.0
        };
        let draw_end = if x2d.abs() + y2d.abs() < 0.5 {
            false
        } else if nonneg(x2d) != nonneg(-dx) {
            false
        } else if nonneg(-y2d) == nonneg(dy) {
            true
        } else {
            let cross = (b.1 - b.1.floor()) + x2d * k;
            cross < 1.0 && cross > 0.0
        };
        if dx < 0.0 {
            // a is left of b: v1 (the right end) is b.
            (v1, v2) = (b, a);
            if (x1d <= 0.0) != draw_start {
                let o = -x1d - 0.5;
                off2 = (o, o * k);
            }
            if (x2d > 0.0) != draw_end {
                let o = -x2d - 0.5;
                off1 = (o, o * k);
            }
        } else {
            (v1, v2) = (a, b);
            if (x1d > 0.0) != draw_start {
                let o = -x1d + 0.5;
                off1 = (o, o * k);
            }
            if (x2d <= 0.0) != draw_end {
                let o = -x2d + 0.5;
                off2 = (o, o * k);
            }
        }
        let (x1, x2) = (snap(v1.0 + off1.0), snap(v2.0 + off2.0));
        let (y1, y2) = (snap(v1.1 + off1.1), snap(v2.1 + off2.1));
        Some(LineQuad { x: [x1, x2, x2, x1], y: [y1 - half, y2 - half, y2 + half, y1 + half] })
    } else {
        let k = dx / dy;
        if x2d == -0.5 && dx < 0.0 {
            x2d = 0.5;
        }
        let draw_start = if x1d.abs() + y1d.abs() < 0.5 {
            true
        } else if nonneg(-y1d) == nonneg(dy) {
            false
        } else if nonneg(x1d) != nonneg(-dx) {
            true
        } else {
            let cross = (a.0 - a.0.floor()) + y1d * k;
            cross < 1.0 && cross > 0.0
        };
        let draw_end = if x2d.abs() + y2d.abs() < 0.5 {
            false
        } else if nonneg(-y2d) != nonneg(dy) {
            false
        } else if nonneg(x2d) == nonneg(-dx) {
            true
        } else {
            let cross = (b.0 - b.0.floor()) + y2d * k;
            cross < 1.0 && cross >= 0.0
        };
        // GL's bottom-left fill convention (y down: "bottom" is larger y).
        if dy > 0.0 {
            // a is below b on screen (larger y): v1 (the top end) is b.
            (v1, v2) = (b, a);
            if (y1d >= 0.0) != draw_start {
                let o = -y1d + 0.5;
                off2 = (o * k, o);
            }
            if (y2d < 0.0) != draw_end {
                let o = -y2d + 0.5;
                off1 = (o * k, o);
            }
        } else {
            (v1, v2) = (a, b);
            if (y1d < 0.0) != draw_start {
                let o = -y1d - 0.5;
                off1 = (o * k, o);
            }
            if (y2d >= 0.0) != draw_end {
                let o = -y2d - 0.5;
                off2 = (o * k, o);
            }
        }
        let (x1, x2) = (snap(v1.0 + off1.0), snap(v2.0 + off2.0));
        let (y1, y2) = (snap(v1.1 + off1.1), snap(v2.1 + off2.1));
        Some(LineQuad { x: [x1 - half, x2 - half, x2 + half, x1 + half], y: [y1, y2, y2, y1] })
    }
}

impl LineQuad {
    /// Edge k as (a, b, c): pixel (i, j) is inside the edge iff
    /// `c − a·ONE·i + b·ONE·j > 0`, with `c` biased by one for the edges
    /// that own their ties (llvmpipe's fill rule for lines).
    fn edge(&self, k: usize) -> (i64, i64, i64) {
        let l = (k + 1) & 3;
        let a = self.y[k] - self.y[l];
        let b = self.x[k] - self.x[l];
        let own = a < 0 || (a == 0 && b < 0);
        (a, b, a * self.x[k] - b * self.y[k] + own as i64)
    }

    /// Whether the centre of gallium pixel (i, j) is covered.
    pub fn covers(&self, i: i64, j: i64) -> bool {
        (0..4).all(|k| {
            let (a, b, c) = self.edge(k);
            c - a * ONE * i + b * ONE * j > 0
        })
    }

    /// The gallium rows the quad may cover (inclusive).
    fn rows(&self) -> (i64, i64) {
        let lo = *self.y.iter().min().unwrap_or(&0);
        let hi = *self.y.iter().max().unwrap_or(&0);
        (lo.div_euclid(ONE), hi.div_euclid(ONE) + 1)
    }

    /// The pixels of gallium row j that are covered, as an inclusive range
    /// of columns (empty when first > last). Exact: each edge bounds i
    /// from one side, solved in integers.
    pub fn row_span(&self, j: i64) -> (i64, i64) {
        let (mut first, mut last) = (i64::MIN, i64::MAX);
        for k in 0..4 {
            let (a, b, c) = self.edge(k);
            // Need a·ONE·i < c + b·ONE·j, i.e. a·ONE·i ≤ r with r = c + b·ONE·j − 1.
            let r = c + b * ONE * j - 1;
            let s = a * ONE;
            if s == 0 {
                if r < 0 {
                    return (1, 0);
                }
            } else if s > 0 {
                last = last.min(r.div_euclid(s));
            } else {
                // (−s)·i ≥ −r
                first = first.max(ceil_div(-r, -s));
            }
        }
        (first, last)
    }
}

#[inline]
fn ceil_div(n: i64, d: i64) -> i64 {
    -((-n).div_euclid(d))
}

/// An attribute plane along the major axis: value at major pixel index m
/// is `a0 + d·m` (llvmpipe's a0/dadx, evaluated at pixel centres).
#[derive(Copy, Clone, Default)]
struct Plane {
    a0: f32,
    d: f32,
}

impl Plane {
    /// Through value `va` at major coordinate `ma` (window units) and `vb`
    /// at `mb`, as llvmpipe: d = (va − vb)·D/(dx² + dy²) with
    /// D = d_major·(1 + slope²).
    fn new(va: f32, vb: f32, ma: f32, scale: f32) -> Self {
        let d = (va - vb) * scale;
        Plane { a0: va - d * (ma - 0.5), d }
    }

    #[inline]
    fn at(&self, m: f32) -> f32 {
        self.a0 + self.d * m
    }
}

/// The texture λ of segment a→b (GL 1.4 §3.8.8: for a line, ρ is the rate
/// of change of the texel coordinates along it, per window unit of length).
/// Each texture coordinate·(1/w) and 1/w become window planes that vary
/// along the major axis only, through the endpoints' values, as the aliased
/// segment interpolates them; the texturing stage differences them over a
/// quad (per major-axis pixel), and ρ² is scaled by (Δmajor / length)² to
/// make that the derivative along the line. Smooth and wide lines get the
/// same λ: the spec's ρ does not depend on the width. (llvmpipe takes ρ per
/// major-axis pixel, up to ½ in λ more on diagonals: docs/MESA-DIFFERENCES.md.)
fn set_lod_planes(target: &mut RasterTarget, a: &WindowVertex, b: &WindowVertex) {
    // A triangle's planes must never leak into this primitive.
    target.span.tex_planes.valid = false;
    if target.varyings.tex_lod {
        lod_planes(a, b, &mut target.span.tex_planes);
    }
}

/// [`set_lod_planes`]' planes of segment a→b into `planes`; left invalid
/// (ρ = 1) for a segment of no length or beyond f64.
pub(crate) fn lod_planes(a: &WindowVertex, b: &WindowVertex, planes: &mut TexPlanes) {
    let (dx, dy) = (b.x as f64 - a.x as f64, b.y as f64 - a.y as f64);
    let x_major = dx.abs() >= dy.abs();
    let (major, from) = if x_major { (dx, a.x as f64) } else { (dy, a.y as f64) };
    let length2 = dx * dx + dy * dy;
    if !(major != 0.0) || !length2.is_finite() {
        return;
    }
    let inv_major = 1.0 / major;
    // The plane through value `va` at a and `vb` at b, along the major axis.
    let along = |va: f64, vb: f64| {
        let d = (vb - va) * inv_major;
        let c = va - d * from;
        if x_major {
            WindowPlane { c, dx: d, dy: 0.0 }
        } else {
            WindowPlane { c, dx: 0.0, dy: d }
        }
    };
    let (wa, wb) = (a.inv_w as f64, b.inv_w as f64);
    let inv_w = along(wa, wb);
    let tex = |i: usize| along(a.attrs[attr::TEX + i] as f64 * wa, b.attrs[attr::TEX + i] as f64 * wb);
    planes.set_line(inv_w, tex, (major * major / length2) as f32);
}

/// Rasterizes the segment a→b of width `width` into a framebuffer of
/// `height` rows. The constant (flat) attributes come from `b`, the
/// provoking vertex.
pub fn rasterize(target: &mut RasterTarget, a: &WindowVertex, b: &WindowVertex, width: f32) {
    set_lod_planes(target, a, b);
    let height = target.fb.height as f32;
    let (ga, gb) = ((a.x, height - a.y), (b.x, height - b.y));
    let Some(quad) = setup(ga, gb, width) else { return };
    let (dx, dy) = (ga.0 - gb.0, ga.1 - gb.1);
    let x_major = dx.abs() >= dy.abs();
    // llvmpipe's interpolation scale: d_major·(1 + slope²) / (dx² + dy²).
    let area = dx * dx + dy * dy;
    let (scale, a_major) = if x_major {
        let k = dy / dx;
        (dx * (1.0 + k * k) * (1.0 / area), ga.0)
    } else {
        let k = dx / dy;
        (dy * (1.0 + k * k) * (1.0 / area), ga.1)
    };
    // Planes: depth (linear), 1/w, and each interpolated attribute times 1/w.
    let z_plane = Plane::new(a.z, b.z, a_major, scale);
    let w_plane = Plane::new(a.inv_w, b.inv_w, a_major, scale);
    let mut planes = [Plane::default(); attr::COUNT];
    for &k in &target.interpolated {
        planes[k] = Plane::new(a.attrs[k] * a.inv_w, b.attrs[k] * b.inv_w, a_major, scale);
    }
    let depth_bits = target.fb.depth_bits;
    let fragment = |target: &mut RasterTarget, i: usize, m: f32| {
        let inv_w = w_plane.at(m);
        target.set_fragment(i, b, |k| planes[k].at(m) / inv_w);
        let z = z_plane.at(m);
        target.span.depth[i] = quantize_depth(if z.is_nan() { 0.0 } else { z.clamp(0.0, 1.0) }, depth_bits);
    };

    let bounds = target.bounds;
    let fb_h = target.fb.height as i64;
    // GL row y is gallium row fb_h − 1 − y.
    let (rows_lo, rows_hi) = quad.rows();
    let j_lo = rows_lo.max(fb_h - (bounds.y as i64 + bounds.height as i64));
    let j_hi = rows_hi.min(fb_h - 1 - bounds.y as i64);
    let (x_lo, x_hi) = (bounds.x as i64, bounds.x as i64 + bounds.width as i64 - 1);
    for j in j_lo..=j_hi {
        let (first, last) = quad.row_span(j);
        let (first, last) = (first.max(x_lo), last.min(x_hi));
        if first > last {
            continue;
        }
        let y = (fb_h - 1 - j) as usize;
        let mut x = first;
        while x <= last {
            let len = ((last - x + 1) as usize).min(SPAN_MAX);
            target.span.reset(x as usize, y, len);
            if x_major {
                for i in 0..len {
                    fragment(target, i, (x + i as i64) as f32);
                }
            } else {
                fragment(target, 0, j as f32);
                for i in 1..len {
                    for attr in target.span.attrs.iter_mut() {
                        attr[i] = attr[0];
                    }
                    target.span.depth[i] = target.span.depth[0];
                }
            }
            target.flush_span();
            x += len as i64;
        }
    }
}

/// How one segment is drawn, chosen once per draw: [`rasterize`] (aliased)
/// or [`rasterize_smooth`] (GL_LINE_SMOOTH).
pub type LineFn = fn(&mut RasterTarget, &WindowVertex, &WindowVertex, f32);

/// A corner of the antialiased line's rectangle: window position and the
/// coverage coordinates (`s` across the line, `t` along it).
#[derive(Copy, Clone)]
struct AaCorner {
    x: f32,
    y: f32,
    s: f32,
    t: f32,
}

/// An antialiased (GL_LINE_SMOOTH) segment a→b, as Mesa's draw module
/// ("aaline" stage) has llvmpipe draw it — measured equal to llvmpipe
/// (docs/MESA-RASTER.md §6b, `scripts/probes/p15_smooth.c`: 0 footprint
/// differences and alpha within rounding on 4304 pixels).
///
/// The segment becomes a rectangle: half-width `hw` (1 for widths ≤ 1, else
/// width/2 + 1/2) either side of the line, and extended by 1/2 pixel beyond
/// each endpoint. It is drawn as two triangles (corners c2 c1 c0 and c3 c1 c2,
/// c0/c1 at the start, c2/c3 at the end) with the triangle fill rule. Each
/// fragment's alpha is multiplied by the coverage
/// `clamp(hw − |s|, 0, 1) · clamp(hl − |t|, 0, 1)`, where `s` runs from −hw
/// to hw across the rectangle and `t` from −hl to hl along it, with
/// hl = length/2 + 1/2 (for segments shorter than 1 pixel, hl = length, so
/// a vanishing segment fades out). The attributes of `a` hold at the start
/// corners and those of `b` at the end corners, interpolated over each
/// triangle perspective-correctly; flat attributes come from `b`.
pub fn rasterize_smooth(target: &mut RasterTarget, a: &WindowVertex, b: &WindowVertex, width: f32) {
    set_lod_planes(target, a, b);
    // Mesa builds the rectangle in gallium's window space (y down); which
    // diagonal splits it matters under perspective.
    let height = target.fb.height as f32;
    let (ga, gb) = ((a.x, height - a.y), (b.x, height - b.y));
    let (dx, dy) = (gb.0 - ga.0, gb.1 - ga.1);
    let length = (dx * dx + dy * dy).sqrt();
    if !(length > 0.0) || !length.is_finite() {
        return;
    }
    let (c, s) = (dx / length, dy / length);
    let half = 0.5 * length;
    let hl = if half < 0.5 { 2.0 * half } else { half + 0.5 };
    let hw = if width <= 1.0 { 1.0 } else { 0.5 * width + 0.5 };
    let (tl, tw) = (0.5f32, hw);
    let corner = |g: (f32, f32), along: f32, across: f32, cs: f32, ct: f32| AaCorner {
        x: g.0 + (along * c - across * s),
        y: height - (g.1 + (along * s + across * c)),
        s: cs,
        t: ct,
    };
    let corners = [
        corner(ga, -tl, tw, -hw, -hl),
        corner(ga, -tl, -tw, hw, -hl),
        corner(gb, tl, tw, -hw, hl),
        corner(gb, tl, -tw, hw, hl),
    ];
    let owner = [a, a, b, b];
    for tri in [[2usize, 1, 0], [3, 1, 2]] {
        smooth_triangle(target, tri.map(|i| corners[i]), tri.map(|i| owner[i]), b, hw, hl);
    }
}

/// One triangle of an antialiased line (see [`rasterize_smooth`]): the
/// triangle rasterizer's snapping and fill rule, attribute planes through the
/// unsnapped corners, alpha scaled by the coverage.
fn smooth_triangle(
    target: &mut RasterTarget,
    p: [AaCorner; 3],
    v: [&WindowVertex; 3],
    provoking: &WindowVertex,
    hw: f32,
    hl: f32,
) {
    let snapped = p.map(|c| (super::snap(c.x), super::snap(c.y)));
    let area2 = (snapped[1].0 - snapped[0].0) * (snapped[2].1 - snapped[0].1)
        - (snapped[2].0 - snapped[0].0) * (snapped[1].1 - snapped[0].1);
    if area2 == 0 {
        return;
    }
    let order = if area2 > 0 { [0, 1, 2] } else { [0, 2, 1] };
    let sn = order.map(|i| snapped[i]);
    let (p, v) = (order.map(|i| p[i]), order.map(|i| v[i]));
    // Edges of the counter-clockwise triangle: (a, d, bias), inside when
    // d.x·(Y − a.y) − d.y·(X − a.x) + bias ≥ 0; left and bottom edges (y up)
    // own the centres on them.
    let edges: [((i64, i64), (i64, i64), i64); 3] = std::array::from_fn(|k| {
        let (a, b) = (sn[k], sn[(k + 1) % 3]);
        let d = (b.0 - a.0, b.1 - a.1);
        let owned = d.1 < 0 || (d.1 == 0 && d.0 > 0);
        (a, d, if owned { 0 } else { -1 })
    });

    let pos = p.map(|c| (c.x as f64, c.y as f64));
    let fa = (pos[1].0 - pos[0].0) * (pos[2].1 - pos[0].1) - (pos[2].0 - pos[0].0) * (pos[1].1 - pos[0].1);
    if fa == 0.0 || !fa.is_finite() {
        return;
    }
    let inv = 1.0 / fa;
    use super::triangle::Plane as TriPlane;
    let plane = |vals: [f64; 3]| TriPlane::through(pos, vals, inv);
    let w = v.map(|v| v.inv_w as f64);
    let depth = plane(v.map(|v| v.z as f64));
    let inv_w = plane(w);
    let cov_s = plane([p[0].s as f64 * w[0], p[1].s as f64 * w[1], p[2].s as f64 * w[2]]);
    let cov_t = plane([p[0].t as f64 * w[0], p[1].t as f64 * w[1], p[2].t as f64 * w[2]]);
    let mut planes = [TriPlane { c: 0.0, dx: 0.0, dy: 0.0 }; attr::COUNT];
    for &k in &target.interpolated {
        planes[k] = plane([0, 1, 2].map(|i| v[i].attrs[k] as f64 * w[i]));
    }

    let bounds = target.bounds;
    let min_y = sn.iter().map(|q| q.1).min().unwrap_or(0);
    let max_y = sn.iter().map(|q| q.1).max().unwrap_or(0);
    let row_lo = ceil_div(min_y, ONE).max(bounds.y as i64);
    let row_hi = max_y.div_euclid(ONE).min((bounds.y + bounds.height) as i64 - 1);
    let (col_lo, col_hi) = (bounds.x as i64, (bounds.x + bounds.width) as i64 - 1);
    let depth_bits = target.fb.depth_bits;
    for y in row_lo..=row_hi {
        let py = y * ONE;
        let (mut lo, mut hi) = (col_lo, col_hi);
        for &(a, d, bias) in &edges {
            // d.x·(py − a.y) + d.y·a.x + bias − d.y·ONE·x ≥ 0
            let offset = d.0 * (py - a.1) + d.1 * a.0 + bias;
            let step = -d.1 * ONE;
            if step > 0 {
                lo = lo.max(ceil_div(-offset, step));
            } else if step < 0 {
                hi = hi.min(offset.div_euclid(-step));
            } else if offset < 0 {
                hi = lo - 1;
            }
        }
        let fy = y as f64 + 0.5;
        let mut x = lo;
        while x <= hi {
            let len = ((hi - x + 1) as usize).min(SPAN_MAX);
            target.span.reset(x as usize, y as usize, len);
            // Coverage multiplies alpha after texturing and fog (GL 1.4 §3.12).
            target.span.has_coverage = true;
            for i in 0..len {
                let fx = (x + i as i64) as f64 + 0.5;
                let z = depth.at(fx, fy) as f32;
                target.span.depth[i] = quantize_depth(if z.is_nan() { 0.0 } else { z.clamp(0.0, 1.0) }, depth_bits);
                let ww = 1.0 / inv_w.at(fx, fy);
                target.set_fragment(i, provoking, |k| (planes[k].at(fx, fy) * ww) as f32);
                let (cs, ct) = ((cov_s.at(fx, fy) * ww) as f32, (cov_t.at(fx, fy) * ww) as f32);
                let coverage = (hw - cs.abs()).clamp(0.0, 1.0) * (hl - ct.abs()).clamp(0.0, 1.0);
                target.span.coverage[i] = if coverage.is_nan() { 0.0 } else { coverage };
            }
            target.flush_span();
            x += len as i64;
        }
    }
}

/// glLineStipple state during one draw: the pattern and the running counter.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Stipple {
    /// Repeat factor, 1..=256.
    pub factor: i32,
    pub pattern: u16,
    /// Major-axis steps taken since the last reset.
    pub counter: i64,
    /// Measure a segment by its Euclidean length instead of its major-axis
    /// extent: what llvmpipe does for smooth lines (measured: a stippled
    /// smooth line (4.3, 18.2)→(54.6, 25.1), factor 2, 0x33FF, matches on
    /// every pixel with the Euclidean length and differs on 8 with the major
    /// extent; aliased lines match only with the major extent).
    pub euclidean: bool,
}

impl Stipple {
    pub fn new(factor: i32, pattern: u16) -> Self {
        Stipple { factor: factor.clamp(1, 256), pattern, counter: 0, euclidean: false }
    }

    #[inline]
    fn on(&self, n: i64) -> bool {
        (self.pattern >> ((n / self.factor as i64) & 15)) & 1 != 0
    }
}

/// The vertex a fraction `t` of the way from `a` to `b`, every value
/// linear in window space.
fn lerp_vertex(a: &WindowVertex, b: &WindowVertex, t: f32) -> WindowVertex {
    let l = |p: f32, q: f32| p + t * (q - p);
    let mut attrs = a.attrs;
    for (k, v) in attrs.iter_mut().enumerate() {
        *v = l(a.attrs[k], b.attrs[k]);
    }
    WindowVertex { x: l(a.x, b.x), y: l(a.y, b.y), z: l(a.z, b.z), inv_w: l(a.inv_w, b.inv_w), attrs, edge_flag: a.edge_flag }
}

/// A stippled line, as Mesa's draw module stipples before llvmpipe
/// rasterizes: the segment's length is its major-axis extent in window
/// units (its Euclidean length for smooth lines, [`Stipple::euclidean`]);
/// step i (0 ≤ i < length) is on when bit ((counter + i) / factor)
/// mod 16 of the pattern is set; each run of "on" steps [s, e) is drawn as
/// its own line from a + s/length·(b − a) to a + e/length·(b − a) with the
/// ordinary rule (so its ends follow the diamond-exit rule); the counter
/// then grows by the number of steps, ⌈length⌉ (measured: a strip
/// 2.3 → 12.8 → 40.1 with pattern 0x00FF lights x 17..24 on its second
/// segment, which a counter grown by the length 10.5 would put at 18..25). Attributes of the new ends are interpolated
/// linearly in window space.
pub fn rasterize_stippled(
    target: &mut RasterTarget,
    a: &WindowVertex,
    b: &WindowVertex,
    width: f32,
    stipple: &mut Stipple,
    draw: LineFn,
) {
    let (dx, dy) = (a.x - b.x, a.y - b.y);
    let length = if stipple.euclidean { (dx * dx + dy * dy).sqrt() } else { dx.abs().max(dy.abs()) };
    if !length.is_finite() {
        return;
    }
    let base = stipple.counter;
    let mut run_start: Option<f32> = None;
    let mut i = 0i64;
    while (i as f32) < length {
        let on = stipple.on(base + i);
        match (on, run_start) {
            (true, None) => run_start = Some(i as f32),
            (false, Some(s)) => {
                draw_part(target, a, b, width, s / length, i as f32 / length, draw);
                run_start = None;
            }
            _ => {}
        }
        i += 1;
    }
    if let Some(s) = run_start {
        draw_part(target, a, b, width, s / length, 1.0, draw);
    }
    stipple.counter = stipple.counter.saturating_add(i);
}

fn draw_part(target: &mut RasterTarget, a: &WindowVertex, b: &WindowVertex, width: f32, t0: f32, t1: f32, draw: LineFn) {
    let p = if t0 > 0.0 { lerp_vertex(a, b, t0) } else { *a };
    let mut q = if t1 < 1.0 { lerp_vertex(a, b, t1) } else { *b };
    // The flat attributes stay those of the provoking vertex.
    for &k in &target.constant {
        q.attrs[k] = b.attrs[k];
    }
    draw(target, &p, &q, width);
}

impl crate::context::Context {
    /// glLineStipple: the factor is clamped to [1, 256].
    pub fn line_stipple(&mut self, factor: i32, pattern: u16) -> crate::error::GlResult {
        self.state_change()?;
        self.raster.line_stipple = (factor.clamp(1, 256), pattern);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// GL pixels (x, y) lit by a line in a framebuffer `h` rows high.
    fn lit(a: (f32, f32), b: (f32, f32), width: f32, h: i64) -> Vec<(i64, i64)> {
        let hf = h as f32;
        let Some(q) = setup((a.0, hf - a.1), (b.0, hf - b.1), width) else { return vec![] };
        let mut out = Vec::new();
        for y in 0..h {
            let j = h - 1 - y;
            let (f, l) = q.row_span(j);
            for x in f.max(0)..=l.min(h - 1) {
                out.push((x, y));
            }
        }
        out.sort();
        out
    }

    #[test]
    fn row_spans_equal_the_edge_functions() {
        let cases = [((2.3, 4.7), (13.2, 9.1), 1.0), ((5.5, 2.0), (7.25, 14.5), 3.0), ((9.0, 9.0), (1.5, 3.25), 4.5)];
        for (a, b, w) in cases {
            let q = setup(a, b, w).unwrap();
            for j in -2..20 {
                let (f, l) = q.row_span(j);
                for i in -2..20 {
                    assert_eq!(q.covers(i, j), i >= f && i <= l, "{a:?} {b:?} w{w} pixel ({i},{j})");
                }
            }
        }
    }

    #[test]
    fn endpoints_at_centres_omit_the_last_pixel() {
        let row: Vec<_> = (2..=7).map(|x| (x, 2)).collect();
        assert_eq!(lit((2.5, 2.5), (8.5, 2.5), 1.0, 16), row);
        let row: Vec<_> = (3..=8).map(|x| (x, 2)).collect();
        assert_eq!(lit((8.5, 2.5), (2.5, 2.5), 1.0, 16), row);
        let col: Vec<_> = (2..=7).map(|y| (2, y)).collect();
        assert_eq!(lit((2.5, 2.5), (2.5, 8.5), 1.0, 16), col);
    }

    #[test]
    fn lines_on_pixel_boundaries() {
        let row: Vec<_> = (2..=7).map(|x| (x, 1)).collect();
        assert_eq!(lit((2.0, 2.0), (8.0, 2.0), 1.0, 16), row);
        let diag: Vec<_> = (2..=7).map(|i| (i, i)).collect();
        assert_eq!(lit((2.0, 2.0), (8.0, 8.0), 1.0, 16), diag);
        assert_eq!(lit((8.0, 8.0), (2.0, 2.0), 1.0, 16), diag);
    }

    #[test]
    fn short_lines_inside_one_diamond_draw_nothing() {
        assert!(lit((2.2, 2.5), (2.8, 2.5), 1.0, 16).is_empty());
        assert!(lit((2.3, 2.3), (2.7, 2.7), 1.0, 16).is_empty());
        assert!(lit((2.5, 2.5), (2.5, 2.5), 1.0, 16).is_empty());
        assert_eq!(lit((2.9, 2.5), (3.1, 2.5), 1.0, 16), vec![(2, 2)]);
        assert_eq!(lit((2.0, 2.5), (3.0, 2.5), 1.0, 16), vec![(2, 2)]);
        assert_eq!(lit((3.0, 2.5), (2.0, 2.5), 1.0, 16), vec![(2, 2)]);
    }

    #[test]
    fn wide_lines_round_half_away() {
        assert_eq!(whole_width(1.4), 1);
        assert_eq!(whole_width(1.6), 2);
        assert_eq!(whole_width(2.5), 3);
        assert_eq!(whole_width(4.5), 5);
        assert_eq!(whole_width(0.2), 1);
        // Width 4.5 at y = 3.5 lights rows 1..5.
        let rows: Vec<i64> = lit((2.5, 3.5), (8.5, 3.5), 4.5, 16).iter().filter(|p| p.0 == 4).map(|p| p.1).collect();
        assert_eq!(rows, vec![1, 2, 3, 4, 5]);
    }

    #[test]
    fn huge_and_degenerate_inputs_do_not_panic() {
        assert!(setup((f32::NAN, 1.0), (2.0, 3.0), 1.0).is_none());
        assert!(setup((f32::INFINITY, 1.0), (2.0, 3.0), 1.0).is_none());
        let q = setup((-30000.0, 5.0), (30000.0, 7.0), 255.0).unwrap();
        let _ = q.row_span(6);
    }
}
