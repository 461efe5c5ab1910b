//! The direct path of triangle rasterization.
//!
//! In: a triangle's [`Coverage`] (not small) whose fragments only need
//! their colour stored once its early depth test is done
//! ([`super::direct_writes`]). Out: its depths and colours written into the
//! framebuffer's memory, a group of [`LANES`] fragments at a time, with no
//! [`crate::fragment::Span`] between: the values [`super::scan`] and the
//! per-fragment operations would store (each span's planes at its first
//! fragment's centre, stepped along the row).
//!
//! Each row's columns come from two edge walks, one a side
//! ([`DirectWalks`]), stepped a batch of rows at a time apart from the
//! spans; a batch's leading rows that fail the depth test whole by the
//! triangle's depth bounds ([`depth_bounds`]) are skipped before any of
//! their fragments is made. Measured (callgrind, 1 thread, 2 frames, total
//! with the harness): sphere_1light 92.8 → 87.8 M instructions
//! (`direct_rows` 32.1 → 24.3 M), clipped 702 → 417 M, overdraw_flat
//! 291 → 287 M.

use super::{
    fails_whole, flat_edge_rows, plane_lanes, Coverage, Edge, EdgeWalk, Plane, RasterTarget, WindowVertex, STEPS_F32, STEPS_F64, WHOLE_TEST_MIN,
    WHOLE_TEST_MISSES,
};
use crate::enums::CompareFunc;
use crate::fragment::{lanes, DepthTest, LANES, SPAN_MAX};
use crate::framebuffer::{quantize_depth, FramebufferRow, ViewRows};
use crate::vertex::attr;

/// The setup of a triangle ([`Coverage`], not small) whose fragments only
/// need their colour stored, after the early depth test if there is one
/// ([`direct_writes`]): its planes as [`DirectSource`], the walks of its
/// edges from its first row and its rows; `None` when it has none.
/// [`DirectSource::rows`] then makes and stores its fragments.
#[inline(always)]
pub(super) fn direct_setup(target: &mut RasterTarget, t: &Coverage) -> Option<(DirectSource, DirectWalks)> {
    let Coverage { w, first, edges, row_lo, row_hi, col_lo, col_hi, .. } = *t;
    let pos = [(w[0].x as f64, w[0].y as f64), (w[1].x as f64, w[1].y as f64), (w[2].x as f64, w[2].y as f64)];
    let float_area2 = (pos[1].0 - pos[0].0) * (pos[2].1 - pos[0].1) - (pos[2].0 - pos[0].0) * (pos[1].1 - pos[0].1);
    if float_area2 == 0.0 || !float_area2.is_finite() {
        return None;
    }
    let inv_area2 = 1.0 / float_area2;
    let depth = Plane::through(pos, [w[0].z as f64, w[1].z as f64, w[2].z as f64], inv_area2);
    let iw = [w[0].inv_w as f64, w[1].inv_w as f64, w[2].inv_w as f64];
    let inv_w = Plane::through(pos, iw, inv_area2);
    let perspective = !(iw[0] == 1.0 && iw[1] == 1.0 && iw[2] == 1.0);
    // The colour planes, as `AttrPlanes` makes them (only the colour
    // reaches the buffer), or the one word a flat colour rounds to.
    let c = attr::COLOR;
    let colour = |v: &WindowVertex, k: usize| {
        [v.attrs[c] as f64 * iw[k], v.attrs[c + 1] as f64 * iw[k], v.attrs[c + 2] as f64 * iw[k], v.attrs[c + 3] as f64 * iw[k]]
    };
    let (cc, cdx, cdy, cdx32) = plane_lanes(pos, [colour(w[0], 0), colour(w[1], 1), colour(w[2], 2)], inv_area2);
    let flat = (!target.varyings.smooth).then(|| {
        let q = |k: usize| channel_bits(first.attrs[c + k]);
        q(0) | q(1) << 8 | q(2) << 16 | q(3) << 24
    });
    let test = target.early_depth;
    let source = DirectSource {
        depth,
        inv_w,
        c: cc,
        dx: cdx,
        dy: cdy,
        dx32: cdx32,
        flat,
        depth_bits: target.fb.depth_bits,
        test,
        outcomes: test.map_or([0; 3], |t| compare_outcomes(t.func)),
        whole_tests: std::cell::Cell::new(match test.map(|d| d.func) {
            Some(CompareFunc::Less | CompareFunc::Lequal | CompareFunc::Greater | CompareFunc::Gequal | CompareFunc::Never) => WHOLE_TEST_MISSES,
            _ => 0,
        }),
        perspective,
        // Triangles whose box `occlusion::hidden` searched, and found not
        // hidden whole, have few rows that are (sphere_1light: −1.6 M
        // instructions without their search, 2 frames).
        bounds: test
            .filter(|t| matches!(t.func, CompareFunc::Less | CompareFunc::Lequal | CompareFunc::Greater | CompareFunc::Gequal | CompareFunc::Never))
            .filter(|t| t.func == CompareFunc::Never || !super::occlusion::searches((col_hi - col_lo + 1) * (row_hi - row_lo + 1)))
            .and_then(|_| depth_bounds(&depth, [row_lo, row_hi, col_lo, col_hi], target.fb.depth_bits)),
    };
    target.rows_visited += (row_hi - row_lo + 1) as u64;
    let (mut row_lo, mut row_hi) = (row_lo, row_hi);
    for e in &edges {
        if e.dy == 0 {
            let (lo, hi) = flat_edge_rows(e);
            (row_lo, row_hi) = (row_lo.max(lo), row_hi.min(hi));
        }
    }
    if row_lo > row_hi {
        return None;
    }
    Some((source, DirectWalks::new(&edges, [row_lo, row_hi, col_lo, col_hi])))
}

/// The walks that bound a triangle's rows: one left and one right edge a
/// row, where [`super::scan`] clips by all three edges.
///
/// A triangle has a horizontal edge (bounding rows, not columns) and one
/// edge a side, or two edges on one side that meet at its middle vertex V.
/// On a row whose centre is below V, the side's upper edge bounds nothing
/// the other two do not: the points inside both other edges but outside it
/// lie at or above V (past the segment, between the rays from its ends
/// away from the opposite vertex), so its integer edge function is ≥ 1
/// there and no bias changes the row's columns; likewise the lower edge
/// above V. Only a row whose centre is at V's height exactly (`tie`) is
/// clipped by both.
#[derive(Copy, Clone)]
pub(super) struct DirectWalks {
    /// A left and a right edge's walks from row_lo.
    left: EdgeWalk,
    right: EdgeWalk,
    /// The upper edge of the side with two, walked from row `switch`,
    /// where it takes the lower one's place (`switch` past row_hi: never).
    next: EdgeWalk,
    switch: i64,
    /// `next` is a left edge (else a right one).
    next_left: bool,
    /// Row `switch`'s centre is V's height: clipped by both of the side's edges.
    tie: bool,
    /// row_lo, row_hi, col_lo, col_hi.
    rows: [i64; 4],
}

impl DirectWalks {
    /// The walks of `edges` (counter-clockwise, at most one horizontal)
    /// for rows `rows` (row_lo ≤ row_hi, as [`DirectWalks::rows`]).
    #[inline(always)]
    fn new(edges: &[Edge; 3], rows: [i64; 4]) -> DirectWalks {
        const ONE: i64 = 1 << crate::state::SUBPIXEL_BITS;
        let [row_lo, row_hi, ..] = rows;
        let more_rows = row_hi > row_lo;
        let walk = |e: &Edge| EdgeWalk::new(e, row_lo, more_rows);
        let never = |left: EdgeWalk, right: EdgeWalk| DirectWalks { left, right, next: left, switch: i64::MAX, next_left: true, tie: false, rows };
        // The edge alone on its side (or horizontal), then the two others
        // in counter-clockwise order.
        let sign = |e: &Edge| e.dy.signum();
        let k = if sign(&edges[0]) == sign(&edges[1]) {
            2
        } else if sign(&edges[1]) == sign(&edges[2]) {
            0
        } else if sign(&edges[2]) == sign(&edges[0]) {
            1
        } else {
            // One edge a side and a horizontal one.
            let left = edges.iter().find(|e| e.dy < 0).unwrap_or(&edges[0]);
            let right = edges.iter().find(|e| e.dy > 0).unwrap_or(&edges[0]);
            return never(walk(left), walk(right));
        };
        let (lone, a, b) = (&edges[k], &edges[(k + 1) % 3], &edges[(k + 2) % 3]);
        // The side's edges below and above V, where a ends and b starts.
        let (lower, upper) = if a.dy > 0 { (a, b) } else { (b, a) };
        let v = b.ay;
        let next_left = lone.dy > 0;
        let m = -((-v).div_euclid(ONE));
        let tie = m * ONE == v;
        let side = |walk: EdgeWalk| if next_left { (walk, EdgeWalk::new(lone, row_lo, more_rows)) } else { (EdgeWalk::new(lone, row_lo, more_rows), walk) };
        if m > row_hi {
            let (left, right) = side(walk(lower));
            never(left, right)
        } else if m < row_lo || (m == row_lo && !tie) {
            let (left, right) = side(walk(upper));
            never(left, right)
        } else {
            let (left, right) = side(walk(lower));
            let next = EdgeWalk::new(upper, m, m < row_hi);
            DirectWalks { left, right, next, switch: m, next_left, tie, rows }
        }
    }

    /// The columns of rows y0 .. y0 + n, n ≤ ROWS (the walks on row y0, then
    /// past them): each row's lowest in `lo`, highest in `hi` (lo > hi
    /// where it has none). A function of its own, one side at a time, so
    /// that each walk stays in registers (inside the spans' loop, all three
    /// were kept in memory: ~70 instructions a row).
    #[inline(never)]
    fn columns(&mut self, y0: i64, n: usize, lo: &mut [i64; ROWS], hi: &mut [i64; ROWS]) {
        let n = n.min(ROWS);
        let [_, _, col_lo, col_hi] = self.rows;
        // The row of the switch in this batch, if any.
        let k = self.switch.wrapping_sub(y0) as u64;
        if k >= n as u64 {
            side::<true>(&mut self.left, &mut lo[..n], col_lo);
            side::<false>(&mut self.right, &mut hi[..n], col_hi);
            return;
        }
        let k = k as usize;
        let (chain, bound, out) = if self.next_left { (&mut self.left, col_lo, &mut *lo) } else { (&mut self.right, col_hi, &mut *hi) };
        let (before, after) = out[..n].split_at_mut(k);
        if self.next_left {
            side::<true>(chain, before, bound);
        } else {
            side::<false>(chain, before, bound);
        }
        // The lower edge's bound on row `switch` (where it now is).
        let lower = chain.q;
        *chain = self.next;
        if self.next_left {
            side::<true>(chain, after, bound);
            if self.tie {
                after[0] = after[0].max(-lower);
            }
            side::<false>(&mut self.right, &mut hi[..n], col_hi);
        } else {
            side::<false>(chain, after, bound);
            if self.tie {
                after[0] = after[0].min(lower);
            }
            side::<true>(&mut self.left, &mut lo[..n], col_lo);
        }
        self.switch = i64::MIN;
    }
}

/// Rows of a batch of [`DirectWalks::columns`].
const ROWS: usize = 32;

/// One side's bound on the columns of successive rows: `LEFT`, the lowest
/// (no lower than `bound`), else the highest (no higher); `walk` from the
/// first row, then past the last.
#[inline(always)]
fn side<const LEFT: bool>(walk: &mut EdgeWalk, out: &mut [i64], bound: i64) {
    let mut w = *walk;
    for o in out.iter_mut() {
        *o = if LEFT { bound.max(-w.q) } else { bound.min(w.q) };
        w.next_row();
    }
    *walk = w;
}

/// Bounds on the quantized depths of the fragments within rows and
/// columns `rows` of plane `depth`: the plane's least and greatest value
/// at the corners of their centres, widened by far more than the rounding
/// of the f64 evaluation and stepping that make each fragment's value
/// (`DirectSource::row`), then rounded as they are (f32, quantized): every
/// step is monotonic, so no fragment's stored depth lies outside. `None`
/// when the plane is not finite.
fn depth_bounds(depth: &Plane, [row_lo, row_hi, col_lo, col_hi]: [i64; 4], bits: u32) -> Option<(u32, u32)> {
    let (x0, x1) = (col_lo as f64 + 0.5, col_hi as f64 + 0.5);
    let (y0, y1) = (row_lo as f64 + 0.5, row_hi as f64 + 0.5);
    let (ax0, ax1, ay0, ay1) = (depth.dx * x0, depth.dx * x1, depth.dy * y0, depth.dy * y1);
    let (lo, hi) = (depth.c + ax0.min(ax1) + ay0.min(ay1), depth.c + ax0.max(ax1) + ay0.max(ay1));
    // Each value is a sum of terms no larger than these, each rounded
    // (relative error 2^-53) a few times.
    let scale = depth.c.abs() + depth.dx.abs() * (x0.abs().max(x1.abs()) + SPAN_MAX as f64) + depth.dy.abs() * y0.abs().max(y1.abs());
    let margin = scale * (1.0 / (1u64 << 46) as f64);
    if !(lo.is_finite() && hi.is_finite() && margin.is_finite()) {
        return None;
    }
    Some((quantize_depth((lo - margin) as f32, bits), quantize_depth((hi + margin) as f32, bits)))
}

/// A colour channel as [`crate::framebuffer::quantize_channel`] rounds
/// it, as a u32: c·255 is at most 255, so the rounding is always the
/// add-2^23 one (no select, as the general function needs).
#[inline(always)]
pub(super) fn channel_bits(c: f32) -> u32 {
    (clamp01(c) * 255.0 + 8388608.0).to_bits() - 0x4b00_0000
}

/// `c.max(0.0).min(1.0)` (NaN to 0; ±0 may differ in sign, which no
/// rounding above sees), written as the two compares x86's maxps and
/// minps make, so that lanes of it vectorize whole.
#[inline(always)]
fn clamp01(c: f32) -> f32 {
    let c = if c > 0.0 { c } else { 0.0 };
    if c < 1.0 {
        c
    } else {
        1.0
    }
}

/// Per lane masks of the lanes below n, n = 0 ..= LANES.
const VALID: [[u32; LANES]; LANES + 1] = {
    let mut t = [[0u32; LANES]; LANES + 1];
    let mut n = 0;
    while n <= LANES {
        let mut j = 0;
        while j < n {
            t[n][j] = !0;
            j += 1;
        }
        n += 1;
    }
    t
};

/// Masks (all ones or zero) of whether `func` passes when the fragment's
/// depth is less than, equal to, greater than the stored one: one
/// branch-free test for every function (GL's compare functions are these
/// three bits). A `match` per function split the lanes of the test.
pub(super) fn compare_outcomes(func: CompareFunc) -> [u32; 3] {
    use CompareFunc as F;
    let mask = |b: bool| if b { !0 } else { 0 };
    [
        mask(matches!(func, F::Less | F::Lequal | F::Notequal | F::Always)),
        mask(matches!(func, F::Equal | F::Lequal | F::Gequal | F::Always)),
        mask(matches!(func, F::Greater | F::Gequal | F::Notequal | F::Always)),
    ]
}

/// What the direct path makes a triangle's spans from.
pub(super) struct DirectSource {
    depth: Plane,
    inv_w: Plane,
    /// The colour planes (each channel divided by w), as [`AttrPlanes`].
    c: [f64; 4],
    dx: [f64; 4],
    dy: [f64; 4],
    dx32: [f32; 4],
    /// The packed colour (bytes R, G, B, A) when it is constant.
    flat: Option<u32>,
    depth_bits: u32,
    test: Option<DepthTest>,
    /// [`compare_outcomes`] of the test's function.
    outcomes: [u32; 3],
    /// As [`SpanSource::whole_tests`].
    whole_tests: std::cell::Cell<u32>,
    perspective: bool,
    /// The least and the greatest quantized depth any of its fragments
    /// can have ([`depth_bounds`]), when its test function may reject a
    /// row whole by them.
    bounds: Option<(u32, u32)>,
}

/// A group's lanes kept in memory between the steps of [`DirectSource::group`]:
/// each step then vectorizes as one whole tree of LANES lanes (let the
/// compiler see them all at once and it split them into pieces, partly
/// scalar: ~50 instructions a group more).
struct Lanes {
    /// The span's quantized depths.
    z: [u32; SPAN_MAX],
    live: [u32; LANES],
}

impl DirectSource {
    /// Rows row_lo ..= row_hi of the triangle, columns within col_lo ..=
    /// col_hi bounded by its edges (`walks`).
    #[inline(always)]
    pub(super) fn rows(&self, fb: &mut crate::framebuffer::FramebufferView, walks: &DirectWalks) {
        let mut walks = *walks;
        let [row_lo, row_hi, ..] = walks.rows;
        let mut lanes = Lanes { z: [0; SPAN_MAX], live: [0; LANES] };
        let mut memory = fb.rows(row_lo as usize, row_hi as usize);
        // The columns of ROWS rows at a time, then their spans: apart, the
        // walks stay in registers (inside the spans' loop they were kept
        // in memory, ~40 instructions a row).
        let (mut lo, mut hi) = ([0i64; ROWS], [0i64; ROWS]);
        let mut y0 = row_lo;
        while y0 <= row_hi {
            let n = ((row_hi - y0 + 1) as usize).min(ROWS);
            walks.columns(y0, n, &mut lo, &mut hi);
            let first = self.failing_rows(&mut memory, y0, &lo[..n], &hi[..n]);
            for (i, (&lo, &hi)) in lo[..n].iter().zip(&hi[..n]).enumerate().skip(first) {
                let y = y0 + i as i64;
                if lo > hi {
                    continue;
                }
                let Some(mut row) = memory.row(y as usize) else { continue };
                self.row(&mut lanes, &mut row, y, lo, hi);
            }
            y0 += n as i64;
        }
    }

    /// How many of the rows from y0 with columns `lo` ..= `hi` (lo > hi:
    /// none), from the first on, fail the depth test at every fragment by
    /// the triangle's depth `bounds` ([`fails_whole`]): a back face's rows
    /// behind a front face then cost a compare of their stored depths, not
    /// their spans' fragments. Stops at the first row that may pass.
    #[inline(always)]
    fn failing_rows(&self, memory: &mut ViewRows, y0: i64, lo: &[i64], hi: &[i64]) -> usize {
        let (Some((near, far)), Some(test)) = (self.bounds, self.test) else { return 0 };
        let mut first = 0;
        for (i, (&lo, &hi)) in lo.iter().zip(hi).enumerate() {
            if lo <= hi {
                if let Some(mut row) = memory.row((y0 + i as i64) as usize) {
                    if !fails_whole(row.depth_span(lo as usize, (hi - lo + 1) as usize), near, far, test.func) {
                        break;
                    }
                }
            }
            first = i + 1;
        }
        first
    }

    /// The spans of columns lo ..= hi of row y (whose memory is `row`),
    /// each of at most SPAN_MAX fragments, as `fill_span` makes them.
    #[inline(always)]
    fn row(&self, lanes_: &mut Lanes, row: &mut FramebufferRow, y: i64, lo: i64, hi: i64) {
        let py = y as f64 + 0.5;
        let mut x = lo;
        while x <= hi {
            let len = ((hi - x + 1) as usize).min(SPAN_MAX);
            let px = x as f64 + 0.5;
            let z0 = self.depth.at(px, py);
            if len >= WHOLE_TEST_MIN && self.whole_tests.get() > 0 {
                if let Some(test) = self.test.filter(|_| z0.is_finite() && self.depth.dx.is_finite()) {
                    let z = |i: usize| quantize_depth((z0 + STEPS_F64[i] * self.depth.dx) as f32, self.depth_bits);
                    if fails_whole(row.depth_span(x as usize, len), z(0), z(len - 1), test.func) {
                        x += len as i64;
                        self.whole_tests.set(WHOLE_TEST_MISSES);
                        continue;
                    }
                }
                self.whole_tests.set(self.whole_tests.get() - 1);
            }
            let mut a0 = [0.0f32; 4];
            for j in 0..4 {
                a0[j] = (self.c[j] + self.dx[j] * px + self.dy[j] * py) as f32;
            }
            let iw0 = if self.perspective { self.inv_w.at(px, py) as f32 } else { 1.0 };
            let groups = len.div_ceil(LANES);
            if self.test.is_some() {
                // As `fill_span`, whose loop over the groups keeps each
                // group's lanes whole (in the group's own steps they were
                // split, partly scalar).
                let (dz, bits) = (std::hint::black_box(self.depth.dx), self.depth_bits);
                let z = |i: usize| (z0 + STEPS_F64[i] * dz) as f32;
                if bits <= 24 {
                    lanes(&mut lanes_.z, groups, |i| quantize_depth(z(i), bits));
                } else {
                    lanes(&mut lanes_.z, groups, |i| quantize_depth(z(i), bits));
                }
            }
            match row.groups(x as usize, groups, self.test.is_some()) {
                Some((Some(depth), color)) => {
                    for (g, (stored, pixels)) in depth.iter_mut().zip(color.iter_mut()).enumerate() {
                        let k0 = g * LANES;
                        self.group(lanes_, stored, pixels, k0, (len - k0).min(LANES), &a0, iw0);
                    }
                }
                Some((None, color)) => {
                    for (g, pixels) in color.iter_mut().enumerate() {
                        let k0 = g * LANES;
                        self.group(lanes_, &mut [0; LANES], pixels, k0, (len - k0).min(LANES), &a0, iw0);
                    }
                }
                None => {
                    let (depth, color) = row.spans(x as usize, len, self.test.is_some());
                    let mut k0 = 0;
                    while k0 < len {
                        self.group_copied(lanes_, depth, color, k0, (len - k0).min(LANES), &a0, iw0);
                        k0 += LANES;
                    }
                }
            }
            x += len as i64;
        }
    }

    /// [`DirectSource::group`] through copies of the span's memory `depth`
    /// and `color` (which end within the group: the end of the band).
    #[allow(clippy::too_many_arguments)]
    #[inline(never)]
    fn group_copied(&self, lanes: &mut Lanes, depth: &mut [u32], color: &mut [u8], k0: usize, n: usize, a0: &[f32; 4], iw0: f32) {
        let (mut s, mut p) = ([0u32; LANES], [0u8; 4 * LANES]);
        // The group's part of each (none of an absent depth span).
        let depth = depth.get_mut(k0..).unwrap_or_default();
        let color = color.get_mut(4 * k0..).unwrap_or_default();
        let (dn, cn) = (depth.len().min(LANES), (color.len() / 4).min(LANES));
        s[..dn].copy_from_slice(&depth[..dn]);
        p[..4 * cn].copy_from_slice(&color[..4 * cn]);
        self.group(lanes, &mut s, &mut p, k0, n, a0, iw0);
        depth[..dn].copy_from_slice(&s[..dn]);
        color[..4 * cn].copy_from_slice(&p[..4 * cn]);
    }

    /// Fragments k0 .. k0 + n (n ≤ LANES) of the span whose depths are in
    /// `lanes.z` and that starts at colour `a0`, 1/w `iw0`: their depth
    /// tested against `stored` (and written), their colour stored in
    /// `pixels`; lanes from n on and those that fail are stored back as
    /// they were.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn group(&self, lanes: &mut Lanes, stored: &mut [u32; LANES], pixels: &mut [u8; 4 * LANES], k0: usize, n: usize, a0: &[f32; 4], iw0: f32) {
        let live = if let Some(test) = self.test {
            let z = &lanes.z.as_chunks::<LANES>().0[k0 / LANES];
            let valid = &VALID[n.min(LANES)];
            let [lt_passes, eq_passes, gt_passes] = self.outcomes;
            let old = *stored;
            for j in 0..LANES {
                let lt = ((z[j] < old[j]) as u32).wrapping_neg();
                let eq = ((z[j] == old[j]) as u32).wrapping_neg();
                let gt = !(lt | eq);
                lanes.live[j] = ((lt & lt_passes) | (eq & eq_passes) | (gt & gt_passes)) & valid[j];
            }
            std::hint::black_box(&mut lanes.live);
            if test.write {
                let mut new = [0u32; LANES];
                for j in 0..LANES {
                    new[j] = (z[j] & lanes.live[j]) | (old[j] & !lanes.live[j]);
                }
                *stored = new;
            }
            if lanes.live == [0; LANES] {
                return;
            }
            &lanes.live
        } else {
            &VALID[n.min(LANES)]
        };
        let mut word = [0u32; LANES];
        match self.flat {
            Some(w) => word = [w; LANES],
            None => {
                let steps = &STEPS_F32.as_chunks::<LANES>().0[k0 / LANES];
                // One channel at a time (see `lanes_update`).
                if self.perspective {
                    let diw = self.inv_w.dx as f32;
                    let mut w = [0.0f32; LANES];
                    for j in 0..LANES {
                        w[j] = 1.0 / (iw0 + steps[j] * diw);
                    }
                    let (a, da) = (a0[0], self.dx32[0]);
                    for j in 0..LANES {
                        word[j] = channel_bits((a + steps[j] * da) * w[j]);
                    }
                    let (a, da) = (a0[1], self.dx32[1]);
                    for j in 0..LANES {
                        word[j] |= channel_bits((a + steps[j] * da) * w[j]) << 8;
                    }
                    let (a, da) = (a0[2], self.dx32[2]);
                    for j in 0..LANES {
                        word[j] |= channel_bits((a + steps[j] * da) * w[j]) << 16;
                    }
                    let (a, da) = (a0[3], self.dx32[3]);
                    for j in 0..LANES {
                        word[j] |= channel_bits((a + steps[j] * da) * w[j]) << 24;
                    }
                } else {
                    let (a, da) = (a0[0], self.dx32[0]);
                    for j in 0..LANES {
                        word[j] = channel_bits(a + steps[j] * da);
                    }
                    let (a, da) = (a0[1], self.dx32[1]);
                    for j in 0..LANES {
                        word[j] |= channel_bits(a + steps[j] * da) << 8;
                    }
                    let (a, da) = (a0[2], self.dx32[2]);
                    for j in 0..LANES {
                        word[j] |= channel_bits(a + steps[j] * da) << 16;
                    }
                    let (a, da) = (a0[3], self.dx32[3]);
                    for j in 0..LANES {
                        word[j] |= channel_bits(a + steps[j] * da) << 24;
                    }
                }
            }
        }
        // Old and new words whole, then stored whole: a select per pixel
        // was stored pixel by pixel.
        let px = pixels.as_chunks_mut::<4>().0;
        let mut old = [0u32; LANES];
        for j in 0..LANES {
            old[j] = u32::from_le_bytes(px[j]);
        }
        let mut new = [0u32; LANES];
        for j in 0..LANES {
            new[j] = (word[j] & live[j]) | (old[j] & !live[j]);
        }
        for j in 0..LANES {
            px[j] = new[j].to_le_bytes();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{div_ceil, div_floor};
    use super::*;

    #[test]
    fn two_walks_give_the_columns_of_three() {
        // Random triangles (with horizontal edges, vertices at pixel-centre
        // heights, rows and columns narrower than their boxes): the columns
        // `DirectWalks` gives against those of all three edges' walks.
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = |n: i64| {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((state >> 33) as i64).rem_euclid(n)
        };
        let unit = 1i64 << crate::state::SUBPIXEL_BITS;
        for case in 0..20000 {
            let span = if case % 3 == 0 { 80 * unit } else { 12 * unit };
            let mut p = [(next(span), next(span)), (next(span), next(span)), (next(span), next(span))];
            match case % 5 {
                0 => p[1].1 = p[0].1,
                1 | 2 => {
                    for v in &mut p {
                        v.1 -= v.1 % unit;
                    }
                }
                _ => {}
            }
            let area2 = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
            if area2 == 0 {
                continue;
            }
            if area2 < 0 {
                p.swap(1, 2);
            }
            let edges = [Edge::new(p[0], p[1]), Edge::new(p[1], p[2]), Edge::new(p[2], p[0])];
            let (min_y, max_y) = (p[0].1.min(p[1].1).min(p[2].1), p[0].1.max(p[1].1).max(p[2].1));
            let (min_x, max_x) = (p[0].0.min(p[1].0).min(p[2].0), p[0].0.max(p[1].0).max(p[2].0));
            let (mut row_lo, mut row_hi) = (div_ceil(min_y, unit), div_floor(max_y, unit));
            let (mut col_lo, mut col_hi) = (div_ceil(min_x, unit), div_floor(max_x, unit));
            if case % 7 == 0 {
                row_lo += next(4);
                row_hi -= next(4);
                col_lo += next(3);
                col_hi -= next(3);
            }
            for e in &edges {
                if e.dy == 0 {
                    let (lo, hi) = flat_edge_rows(e);
                    (row_lo, row_hi) = (row_lo.max(lo), row_hi.min(hi));
                }
            }
            if row_lo > row_hi {
                continue;
            }
            let mut three = edges.map(|e| EdgeWalk::new(&e, row_lo, true));
            let mut walks = DirectWalks::new(&edges, [row_lo, row_hi, col_lo, col_hi]);
            let (mut lo, mut hi) = ([0i64; ROWS], [0i64; ROWS]);
            let mut y0 = row_lo;
            while y0 <= row_hi {
                let n = ((row_hi - y0 + 1) as usize).min(ROWS);
                walks.columns(y0, n, &mut lo, &mut hi);
                for i in 0..n {
                    let (mut rlo, mut rhi) = (col_lo, col_hi);
                    for w in &mut three {
                        (rlo, rhi) = w.clip(rlo, rhi);
                        w.next_row();
                    }
                    let y = y0 + i as i64;
                    if rlo <= rhi {
                        assert_eq!((lo[i], hi[i]), (rlo, rhi), "triangle {p:?} row {y}");
                    } else {
                        assert!(lo[i] > hi[i], "triangle {p:?} row {y}: {:?}, none expected", (lo[i], hi[i]));
                    }
                }
                y0 += n as i64;
            }
        }
    }
}
