//! The small-triangle path of triangle rasterization.
//!
//! In: a triangle's [`Coverage`] at most 8 columns wide and
//! [`SMALL_EXTENT`] in extent, with at most `M` − 2 interpolated
//! attributes. Out: one span a row (at most 8 fragments, one group of
//! lanes), filled from planes set up and evaluated together in f64 lanes
//! ([`SmallPlanes`]), handed to the per-fragment operations or stored
//! directly ([`small`]); or, for draws whose fragments need only the
//! colour sum and fog before they are stored ([`batches`]), one span for
//! the whole triangle, its lanes filled row by row, whose colour stages
//! run once and whose colours are then stored row by row
//! ([`small_batched`]). The fragments are bit for bit those of the edge
//! walk ([`super::scan`]).

use super::{plane_lanes, stipple_span, first_lanes, Coverage, Edge, Plane, RasterTarget, WindowVertex, STEPS_F32, STEPS_F64};
use crate::fragment::{lanes, Span, LANES, SPAN_MAX};
use crate::framebuffer::quantize_depth;
use crate::vertex::attr;
use glam::Vec4;

/// The largest extent (fixed point, either axis) of a triangle whose rows
/// [`SmallRows`] may scan: 8 pixels keeps every edge function value it
/// computes below 2^24 in magnitude (|dx·(py − ay)| ≤ 2^22, |dy·(px − ax)|
/// ≤ 2^11·(2^11 + 7·2^8)), so f32 lanes hold them, and their sums, exactly.
pub(super) const SMALL_EXTENT: i64 = 8 << crate::state::SUBPIXEL_BITS;

/// Coverage of a small triangle (at most 8 columns wide, extent at most
/// [`SMALL_EXTENT`]) row by row, by evaluating the three edge functions at
/// all its columns at once, in two groups of four f32 lanes (glam's SIMD
/// `Vec4`, whose comparison gives a bit mask): a row is ~20 instructions
/// and the setup has no division, where three [`EdgeWalk`]s cost six
/// 64-bit divisions a triangle and ~50 instructions a row. The values are
/// the integers [`Edge::value`] gives, so the pixels are the same (unit
/// test below).
pub(super) struct SmallRows {
    /// Edge k's function at columns col_lo + 0..4 and col_lo + 4..8 of the
    /// current row.
    e: [[Vec4; 2]; 3],
    /// dx·ONE of each edge, in every lane: the change from row to row.
    step: [Vec4; 3],
    /// Bit j set for the columns col_lo + j ≤ col_hi.
    columns: u32,
}

impl SmallRows {
    /// The rows of `edges` from `row` on, columns col_lo ..= col_hi (at most 8).
    #[inline(always)]
    pub(super) fn new(edges: &[Edge; 3], row: i64, col_lo: i64, col_hi: i64) -> Self {
        const ONE: i64 = 1 << crate::state::SUBPIXEL_BITS;
        let columns = (1u32 << (col_hi - col_lo + 1)) - 1;
        let mut rows = SmallRows { e: [[Vec4::ZERO; 2]; 3], step: [Vec4::ZERO; 3], columns };
        for (k, edge) in edges.iter().enumerate() {
            let base = (edge.dx * (row * ONE - edge.ay) - edge.dy * (col_lo * ONE - edge.ax) + edge.bias) as f32;
            let dy = (edge.dy * ONE) as f32;
            rows.e[k] = [
                Vec4::splat(base) - Vec4::new(0.0, 1.0, 2.0, 3.0) * dy,
                Vec4::splat(base) - Vec4::new(4.0, 5.0, 6.0, 7.0) * dy,
            ];
            rows.step[k] = Vec4::splat((edge.dx * ONE) as f32);
        }
        rows
    }

    /// The columns (bit j: col_lo + j) of the current row inside all three
    /// edges; then steps to the next row.
    #[inline(always)]
    pub(super) fn next_row(&mut self) -> u32 {
        let e = &mut self.e;
        let low = e[0][0].min(e[1][0]).min(e[2][0]).cmpge(Vec4::ZERO).bitmask();
        let high = e[0][1].min(e[1][1]).min(e[2][1]).cmpge(Vec4::ZERO).bitmask();
        for (e, &step) in e.iter_mut().zip(&self.step) {
            e[0] += step;
            e[1] += step;
        }
        (low | high << 4) & self.columns
    }
}

/// Lanes of [`SmallPlanes`]: depth, 1/w, then the interpolated attributes.
const DEPTH: usize = 0;
const INV_W: usize = 1;
const ATTRS: usize = 2;

/// The planes of a small triangle: its depth, 1/w and interpolated
/// attributes (each divided by w) in one set of `M` lanes, set up and
/// evaluated together in vector lanes. Per lane the arithmetic of
/// [`Plane::through`] and [`Plane::at`] (and of [`AttrPlanes`]), so the
/// values are the bits the edge-walk path computes.
struct SmallPlanes<const M: usize> {
    c: [f64; M],
    dx: [f64; M],
    dy: [f64; M],
    /// `dx` in f32: the step from fragment to fragment along a row.
    dx32: [f32; M],
}

impl<const M: usize> SmallPlanes<M> {
    /// The planes through the three vertices (`p`: their positions) of
    /// depth, 1/w and `attrs[slots[j]]·(1/w)`; lanes past the draw's
    /// attributes repeat attribute `slots[j]` = 0, computed and never read.
    #[inline(always)]
    fn through(slots: &[u8; attr::COUNT], w: [&WindowVertex; 3], p: [(f64, f64); 3], inv_area2: f64) -> Self {
        let mut a = [[0.0f64; M]; 3];
        for (a, w) in a.iter_mut().zip(w) {
            let iw = w.inv_w as f64;
            a[DEPTH] = w.z as f64;
            a[INV_W] = iw;
            for j in ATTRS..M {
                let k = (slots[j - ATTRS] as usize).min(attr::COUNT - 1);
                a[j] = w.attrs[k] as f64 * iw;
            }
        }
        let (c, dx, dy, dx32) = plane_lanes(p, a, inv_area2);
        SmallPlanes { c, dx, dy, dx32 }
    }

    /// Every plane at (x, y), in f64 (as [`Plane::at`]).
    #[inline(always)]
    fn at(&self, x: f64, y: f64) -> [f64; M] {
        let mut out = [0.0f64; M];
        for j in 0..M {
            out[j] = self.c[j] + self.dx[j] * x + self.dy[j] * y;
        }
        out
    }
}

/// The texture-coordinate planes for λ, from a small triangle's planes
/// (out of line: rare, and its table of planes would enlarge the small
/// path's stack frame).
#[inline(never)]
fn set_small_tex_planes<const M: usize>(span: &mut Span, planes: &SmallPlanes<M>, slots: &[u8; attr::COUNT], n: usize) {
    let plane = |j: usize| Plane { c: planes.c[j], dx: planes.dx[j], dy: planes.dy[j] };
    let mut by_attr = [Plane::ZERO; attr::COUNT];
    for j in 0..n.min(M - ATTRS) {
        by_attr[slots[j] as usize] = plane(ATTRS + j);
    }
    span.tex_planes.set(&plane(INV_W), &by_attr);
}

/// The planes of a small triangle with vertices `w` through its unsnapped
/// positions, and how many of the draw's attributes they hold; `None` when
/// its area there is zero or not finite.
#[inline(always)]
fn small_planes<const M: usize>(target: &RasterTarget, w: [&WindowVertex; 3]) -> Option<(SmallPlanes<M>, usize)> {
    let pos = [(w[0].x as f64, w[0].y as f64), (w[1].x as f64, w[1].y as f64), (w[2].x as f64, w[2].y as f64)];
    let float_area2 = (pos[1].0 - pos[0].0) * (pos[2].1 - pos[0].1) - (pos[2].0 - pos[0].0) * (pos[1].1 - pos[0].1);
    if float_area2 == 0.0 || !float_area2.is_finite() {
        return None;
    }
    let planes = SmallPlanes::<M>::through(&target.slots, w, pos, 1.0 / float_area2);
    Some((planes, target.interpolated.len().min(M - ATTRS)))
}

/// Whether 1/w varies: w = 1 at all three vertices (orthographic views)
/// needs no divide per fragment.
#[inline(always)]
fn perspective(w: [&WindowVertex; 3]) -> bool {
    !(w[0].inv_w == 1.0 && w[1].inv_w == 1.0 && w[2].inv_w == 1.0)
}

/// A small triangle ([`Coverage::small`]) with at most `M` − 2 interpolated
/// attributes: each row's coverage from [`SmallRows`], its one span (at
/// most 8 fragments, one group of lanes) filled from [`SmallPlanes`] and
/// handed on. The fragments are those [`scan`] makes: the same values at
/// the same places (each span's values from its first fragment's centre,
/// stepped along the row).
#[inline(always)]
pub(super) fn small<const M: usize>(target: &mut RasterTarget, t: &Coverage) {
    let Coverage { w, first, edges, row_lo, row_hi, col_lo, col_hi, .. } = *t;
    let Some((planes, n)) = small_planes::<M>(target, w) else { return };
    if target.varyings.tex_lod {
        set_small_tex_planes(&mut target.span, &planes, &target.slots, n);
    }
    let perspective = perspective(w);
    let depth_bits = target.fb.depth_bits;
    let stipple = target.polygon.stipple.as_ref();
    // A stipple kills fragments after the span is filled: no early test then.
    let early_depth = target.early_depth.filter(|_| stipple.is_none());
    let direct_write =
        target.plain_rgba && target.texturing.is_none() && stipple.is_none() && (target.ops.depth.is_none() || early_depth.is_some());
    // Only depth tests read a fragment's depth.
    let needs_depth = target.ops.depth.is_some();

    target.rows_visited += (row_hi - row_lo + 1) as u64;
    let (span, fb) = (&mut *target.span, &mut target.fb);
    let (slots, constant, ops, texturing) = (&target.slots, &target.constant, &target.ops, target.texturing.as_ref());
    let mut rows = SmallRows::new(&edges, row_lo, col_lo, col_hi);
    let mut memory = fb.rows(row_lo as usize, row_hi as usize);
    for y in row_lo..=row_hi {
        let mask = rows.next_row();
        if mask == 0 {
            continue;
        }
        let Some(mut row) = memory.row(y as usize) else { continue };
        // A row of a triangle is one run of columns.
        let lo = col_lo + mask.trailing_zeros() as i64;
        let len = (32 - mask.leading_zeros() - mask.trailing_zeros()) as usize;
        span.reset(lo as usize, y as usize, len);
        let at = planes.at(lo as f64 + 0.5, y as f64 + 0.5);
        if needs_depth {
            // black_box: as in `fill_span` (there against hoisting); here
            // without it the eight lanes were vectorized in pieces, partly
            // scalar (~80 instructions, not ~20).
            let (z0, dz) = (at[DEPTH], std::hint::black_box(planes.dx[DEPTH]));
            let z = |i: usize| (z0 + STEPS_F64[i] * dz) as f32;
            // The depth size decided outside the loop, so it is branch-free.
            // (`lanes` over the one group, as `fill_span`: as a loop it is
            // vectorized whole; unrolled as eight lanes, in pieces.)
            let groups = len.div_ceil(LANES);
            if depth_bits <= 24 {
                lanes(&mut span.depth, groups, |i| quantize_depth(z(i), depth_bits));
            } else {
                lanes(&mut span.depth, groups, |i| quantize_depth(z(i), depth_bits));
            }
            if let Some(test) = early_depth {
                crate::fragment::depth_test(row.depth_span(lo as usize, len), span, test);
                span.depth_tested = true;
                if !span.any_alive() {
                    span.len = 0;
                    continue;
                }
            }
        }
        if perspective {
            let (iw0, diw) = (at[INV_W] as f32, planes.dx32[INV_W]);
            let mut w = [0.0f32; LANES];
            for (i, w) in w.iter_mut().enumerate() {
                *w = 1.0 / (iw0 + STEPS_F32[i] * diw);
            }
            for j in 0..n {
                let (a, da) = (at[ATTRS + j] as f32, planes.dx32[ATTRS + j]);
                first_lanes(&mut span.attrs[slots[j] as usize], |i| (a + STEPS_F32[i] * da) * w[i]);
            }
        } else {
            for j in 0..n {
                let (a, da) = (at[ATTRS + j] as f32, planes.dx32[ATTRS + j]);
                first_lanes(&mut span.attrs[slots[j] as usize], |i| a + STEPS_F32[i] * da);
            }
        }
        for &k in constant {
            let value = first.attrs[k];
            first_lanes(&mut span.attrs[k], |_| value);
        }
        if direct_write {
            crate::fragment::write_plain_rgba(&mut row, span);
        } else {
            if let Some(rows) = stipple {
                stipple_span(span, rows);
            }
            ops.process_row(&mut row, span, texturing);
        }
        span.len = 0;
    }
}

/// Most rows a small triangle has: its extent is at most [`SMALL_EXTENT`]
/// (8 pixels), so pixel centres lie on at most 9 rows.
const SMALL_ROWS: usize = 9;

/// One row of a batch: its fragments are columns `lo .. lo + len` of row
/// `y`, in lanes `at .. at + len`.
#[derive(Copy, Clone, Default)]
struct BatchRow {
    y: usize,
    lo: usize,
    len: usize,
    at: usize,
}

/// What [`finish_batch`] needs besides the span and the rows' memory.
struct BatchSource<'s> {
    constant: &'s [usize],
    first: &'s WindowVertex,
    ops: &'s crate::fragment::FragmentOps,
}

/// Whether [`small_batched`] takes a draw's small triangles: their
/// fragments need the colour sum or fog, and nothing else but storing,
/// once the early depth test is done
/// ([`crate::fragment::FragmentOps::only_colour_stages`]; no texturing or
/// stipple). Those that only need storing (`plain_rgba`) do not: there a
/// batch costs more than it saves (tiny_triangles: 476 → 525 M
/// instructions). `plain_rgba` first: the draws [`small`] takes ask one
/// test a triangle.
#[inline(always)]
pub(super) fn batches(target: &RasterTarget) -> bool {
    !target.plain_rgba
        && target.texturing.is_none()
        && target.polygon.stipple.is_none()
        && (target.ops.depth.is_none() || target.early_depth.is_some())
        && target.ops.only_colour_stages(&target.fb)
}

/// A small triangle of a draw [`batches`] holds for: the fragments of all
/// its rows go into one span, a batch of lanes from several rows (most
/// small triangles: one group of 8 or fewer). Each row's depths are tested
/// as the row is found (a row that fails whole takes no lanes), its
/// attributes computed as [`small`] computes them (the planes at its first
/// fragment, stepped along the row: the same bits) and stored at the
/// row's lanes; the constant attributes, the colour stages and the
/// conversion then run once for the batch, not once a row
/// ([`finish_batch`]), and the colours are stored row by row.
/// Measured (callgrind, 1 thread, 2 frames): tori_8lights (fog, separate
/// specular; ~2 fragments a row, 2–3 rows a triangle, 1.7 of them
/// surviving the depth test) 363.8 → 354.0 M instructions: the colour
/// stages and the call into them once a triangle, not once a row, for
/// ~1.7 rows' worth of other work (the rows' stores, their lanes).
#[inline(always)]
pub(super) fn small_batched<const M: usize>(target: &mut RasterTarget, t: &Coverage) {
    let Coverage { w, first, edges, row_lo, row_hi, col_lo, col_hi, .. } = *t;
    let Some((planes, n)) = small_planes::<M>(target, w) else { return };
    // No texture planes: `batches` holds only without texturing.
    let perspective = perspective(w);
    // `batches`: no stipple, so the depth test (if any) is early.
    let early_depth = target.early_depth;
    let depth_bits = target.fb.depth_bits;
    let (span, fb) = (&mut *target.span, &mut target.fb);
    let slots = &target.slots;
    let source = BatchSource { constant: &target.constant, first, ops: &target.ops };
    let mut rows = SmallRows::new(&edges, row_lo, col_lo, col_hi);
    let mut memory = fb.rows(row_lo as usize, row_hi as usize);
    let mut batch = [BatchRow::default(); SMALL_ROWS];
    // `next`: the lanes filled so far.
    let (mut next, mut count) = (0usize, 0usize);
    for y in row_lo..=row_hi {
        let mask = rows.next_row();
        if mask == 0 {
            continue;
        }
        if next + LANES > SPAN_MAX || count == SMALL_ROWS {
            // Never for a triangle of [`SMALL_EXTENT`]; kept for safety.
            span.len = next;
            finish_batch(span, &mut memory, &batch[..count], &source);
            (next, count) = (0, 0);
        }
        // (`next` ≤ SPAN_MAX − LANES here: said again, so that the
        // row's lanes below need no bounds checks.)
        let filled = next.min(SPAN_MAX - LANES);
        let Some(mut row) = memory.row(y as usize) else { continue };
        let lo = col_lo + mask.trailing_zeros() as i64;
        let len = (32 - mask.leading_zeros() - mask.trailing_zeros()) as usize;
        let at = planes.at(lo as f64 + 0.5, y as f64 + 0.5);
        if let Some(test) = early_depth {
            // As the row-by-row path (black_box and `groups`, not 1: see
            // there), into the first group of `span.depth`: nothing reads
            // them after the test.
            let (z0, dz) = (at[DEPTH], std::hint::black_box(planes.dx[DEPTH]));
            let z = |i: usize| (z0 + STEPS_F64[i] * dz) as f32;
            let groups = len.div_ceil(LANES);
            if depth_bits <= 24 {
                lanes(&mut span.depth, groups, |i| quantize_depth(z(i), depth_bits));
            } else {
                lanes(&mut span.depth, groups, |i| quantize_depth(z(i), depth_bits));
            }
            let alive = span.alive.get_mut(filled..).unwrap_or_default();
            if !crate::fragment::depth_test_lanes(row.depth_span(lo as usize, len), &span.depth, alive, test) {
                continue;
            }
        } else if let Some(alive) = span.alive.get_mut(filled..).and_then(|a| a.first_chunk_mut::<LANES>()) {
            *alive = [true; LANES];
        }
        // The row's lanes: a whole group from `filled` (the next row's
        // lanes overwrite what lies past this row's end).
        if perspective {
            let (iw0, diw) = (at[INV_W] as f32, planes.dx32[INV_W]);
            let mut w = [0.0f32; LANES];
            for (i, w) in w.iter_mut().enumerate() {
                *w = 1.0 / (iw0 + STEPS_F32[i] * diw);
            }
            for j in 0..n {
                let (a, da) = (at[ATTRS + j] as f32, planes.dx32[ATTRS + j]);
                if let Some(out) = lanes_from(&mut span.attrs[slots[j] as usize], filled) {
                    for (i, o) in out.iter_mut().enumerate() {
                        *o = (a + STEPS_F32[i] * da) * w[i];
                    }
                }
            }
        } else {
            for j in 0..n {
                let (a, da) = (at[ATTRS + j] as f32, planes.dx32[ATTRS + j]);
                if let Some(out) = lanes_from(&mut span.attrs[slots[j] as usize], filled) {
                    for (i, o) in out.iter_mut().enumerate() {
                        *o = a + STEPS_F32[i] * da;
                    }
                }
            }
        }
        if let Some(b) = batch.get_mut(count) {
            *b = BatchRow { y: y as usize, lo: lo as usize, len, at: filled };
        }
        count += 1;
        next = filled + len;
    }
    target.rows_visited += (row_hi - row_lo + 1) as u64;
    if next > 0 {
        span.len = next;
        finish_batch(span, &mut memory, &batch[..count.min(SMALL_ROWS)], &source);
    }
}

/// The rest of a batch of `span.len` fragments ([`small_batched`]): the
/// constant attributes, the colour stages, the conversion, the stores row
/// by row. A function of its own, compiled for baseline x86-64 and AVX2
/// like `process_span`: inlined into the rasterizer, its lane loops
/// stayed scalar and the fog's closure was a call per fragment.
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
fn finish_batch(span: &mut Span, memory: &mut crate::framebuffer::ViewRows, batch: &[BatchRow], source: &BatchSource) {
    let groups = span.len.min(SPAN_MAX).div_ceil(LANES);
    for &k in source.constant {
        let value = source.first.attrs[k];
        if let Some(a) = span.attrs.get_mut(k) {
            lanes(a, groups, |_| value);
        }
    }
    source.ops.colour_stages(span);
    let words = crate::fragment::rgba_words(span, groups);
    for b in batch {
        let Some(mut row) = memory.row(b.y) else { continue };
        if let (Some(words), Some(alive)) = (words.get(b.at..), span.alive.get(b.at..)) {
            crate::fragment::store_rgba_lanes(&mut row, b.lo, b.len, words, alive);
        }
    }
    span.len = 0;
}

/// The group of [`LANES`] lanes of `a` from lane `at` (`None` past the end).
#[inline(always)]
fn lanes_from(a: &mut [f32; SPAN_MAX], at: usize) -> Option<&mut [f32; LANES]> {
    a.get_mut(at..).and_then(|a| a.first_chunk_mut::<LANES>())
}
