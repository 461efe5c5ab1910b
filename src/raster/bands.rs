//! Rasterizing set-up triangles on several threads.
//!
//! In: the `setup::TriangleList`s of one or more draws (filled triangles
//! only, set up once on the calling thread) and the fragment state they are
//! drawn with. Out: their fragments in the framebuffer, on as many threads
//! as their summed area is worth ([`threads_for_triangles`]).
//!
//! The framebuffer's rows are cut into ranges of bands of 2^[`BAND_SHIFT`]
//! rows, of about equal work, and each triangle's bands found; each range
//! is a view of its own (`Framebuffer::range_views`, disjoint slices);
//! threads take ranges from a shared queue and rasterize the triangles
//! reaching into each, in order, with the bounds cut to its rows. Each pixel sees
//! exactly the fragments, in the order, it would see with one thread: the
//! picture does not depend on the thread count. Consecutive draws with the
//! same fragment state wait together ([`PendingTriangles`]) so that meshes
//! drawn strip by strip are shared out as a whole.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Mutex, OnceLock};

use crate::fragment::{FragmentOps, Span};
use crate::framebuffer::{Framebuffer, FramebufferView};
use crate::raster::triangle::PolygonFill;
use crate::raster::{RasterTarget, Varyings};
use crate::setup::TriangleList;
use crate::state::Rect;
use crate::texture::Texturing;

/// Rows per band: 16. Small enough to share a scene's rows fairly between two
/// threads wherever its geometry lies, large enough that a triangle's rows
/// stay in few bands.
pub const BAND_SHIFT: u32 = 4;

/// Batches covering fewer pixels than this stay on one thread: binning and
/// waking the kept threads cost little (~25 µs), but when the other cores
/// are busy a woken thread can wait a scheduler slice (measured with
/// threads started per batch: a 0.05 ms scene took 4 ms a frame with a
/// compiler running), so only batches worth a millisecond or so are shared.
const MIN_PARALLEL_PIXELS: f64 = 65536.0;

/// Set-up batches whose triangles cover fewer pixels on average than this
/// stay on one thread: their time goes to per-triangle work, which every
/// thread repeats for the triangles that reach into its rows. With 16-row
/// bands that was most triangles (measured, CPU time of all threads, 2
/// against 1: +57 % for the 8-light tori, +70 % for the tiny triangles), so
/// the bar was 16; with row ranges of equal work only triangles crossing a
/// cut are repeated: tori_8lights (~4 pixels a triangle) gained and
/// tiny_triangles (~2) stayed even in wall time.
const MIN_PIXELS_PER_TRIANGLE: f64 = 1.0;

/// Threads fixedgl may rasterize on: `FIXEDGL_THREADS` if set (≥ 1),
/// otherwise the machine's available parallelism, at most 8.
pub fn max_threads() -> usize {
    static THREADS: OnceLock<usize> = OnceLock::new();
    *THREADS.get_or_init(|| {
        let configured = std::env::var("FIXEDGL_THREADS").ok().and_then(|v| v.trim().parse::<usize>().ok());
        let available = std::thread::available_parallelism().map_or(1, |n| n.get());
        configured.unwrap_or(available).clamp(1, 8)
    })
}

/// `FIXEDGL_BAND_EVERY_DRAW=1`, a testing aid: every draw is split into bands
/// whatever its size (the conformance suite checks that pictures do not
/// depend on it).
fn band_every_draw() -> bool {
    static EVERY: OnceLock<bool> = OnceLock::new();
    *EVERY.get_or_init(|| std::env::var("FIXEDGL_BAND_EVERY_DRAW").is_ok_and(|v| v.trim() == "1"))
}

/// How many threads set-up triangles are worth: `area`, their summed area
/// in pixels (`TriangleList::area`), against their number.
pub fn threads_for_triangles(area: f64, triangles: usize) -> usize {
    threads_worth(area, triangles, MIN_PIXELS_PER_TRIANGLE)
}

/// All threads when `area` is at least `MIN_PARALLEL_PIXELS` and
/// `min_pixels_each` per item, else one.
fn threads_worth(area: f64, items: usize, min_pixels_each: f64) -> usize {
    let threads = max_threads();
    if threads == 1 || items == 0 {
        return 1;
    }
    if band_every_draw() {
        return threads;
    }
    if area >= MIN_PARALLEL_PIXELS && area >= items as f64 * min_pixels_each {
        threads
    } else {
        1
    }
}

/// What must be equal for consecutive draws to share a batch: the state
/// their fragments are rasterized and processed with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BatchKey {
    pub ops: FragmentOps,
    pub bounds: Rect,
    pub varyings: Varyings,
    pub polygon: PolygonFill,
}

/// Filled triangles of consecutive draws with equal fragment state and
/// texturing, set up and waiting to be rasterized together (by the raster
/// worker, or by `Context::rasterize_pending`): strips of a mesh drawn one
/// glBegin/glEnd at a time are too small to share out alone. The batch
/// holds the state its triangles are drawn with (texture images included:
/// they are shared, and copied if changed meanwhile), and whatever touches
/// the framebuffer rasterizes it first, so deferring changes no picture.
pub struct PendingTriangles {
    pub key: BatchKey,
    pub texturing: Option<Texturing>,
    lists: Vec<TriangleList>,
    /// The set-up vertices of each list.
    list_vertices: Vec<usize>,
    /// The lists' summed triangle area and triangle count.
    area: f64,
    triangles: usize,
    vertices: usize,
}

/// Pending batches go to the raster worker, waiting for it if it is busy,
/// once they hold this many set-up vertices (about 17 MB), so deferred
/// memory stays bounded.
pub const MAX_PENDING_VERTICES: usize = 1 << 17;

impl PendingTriangles {
    pub fn new(key: BatchKey, texturing: Option<Texturing>) -> Self {
        Self { key, texturing, lists: Vec::new(), list_vertices: Vec::new(), area: 0.0, triangles: 0, vertices: 0 }
    }

    pub fn add(&mut self, list: TriangleList, vertices: usize) {
        self.area += list.area;
        self.triangles += list.tris.len();
        self.vertices += vertices;
        self.lists.push(list);
        self.list_vertices.push(vertices);
    }

    /// The set-up vertices the batch holds.
    pub fn vertices(&self) -> usize {
        self.vertices
    }
}

impl PendingTriangles {
    /// Rasterizes every list in order, on as many threads as the batch is
    /// worth; gives the lists back for reuse (see [`rasterize_lists`]).
    pub fn rasterize(self, fb: &mut Framebuffer) -> Vec<TriangleList> {
        self.rasterize_on(fb, max_threads())
    }

    /// [`PendingTriangles::rasterize`] on at most `threads` threads.
    pub fn rasterize_on(self, fb: &mut Framebuffer, threads: usize) -> Vec<TriangleList> {
        let threads = threads_for_triangles(self.area, self.triangles).min(threads.max(1));
        rasterize_lists(fb, &self.lists, threads, |view, span| self.target(view, span));
        self.lists
    }

    /// Rasterizes the lists in order on this thread until `stop` is set
    /// (looked at before each list). Gives back the rasterized lists and,
    /// when it stopped early, the rest as a batch of its own.
    pub fn rasterize_until(mut self, fb: &mut Framebuffer, stop: &AtomicBool) -> (Vec<TriangleList>, Option<PendingTriangles>) {
        let mut done = 0;
        {
            let mut target = self.target(fb.view(), Box::default());
            for list in &self.lists {
                if stop.load(Ordering::Relaxed) {
                    break;
                }
                list.rasterize(&mut target);
                done += 1;
            }
        }
        if done == self.lists.len() {
            return (self.lists, None);
        }
        let rest = self.take_back(done);
        (self.lists, Some(rest))
    }

    /// Keeps the first `count` lists and gives the others as a batch.
    fn take_back(&mut self, count: usize) -> PendingTriangles {
        let mut rest = PendingTriangles::new(self.key, self.texturing.clone());
        let lists = self.lists.split_off(count);
        let vertices = self.list_vertices.split_off(count);
        for (list, v) in lists.into_iter().zip(vertices) {
            rest.add(list, v);
        }
        rest
    }

    /// Appends `other`'s lists when it is drawn with the same state; gives
    /// it back otherwise.
    pub fn append(&mut self, mut other: PendingTriangles) -> Result<(), PendingTriangles> {
        if other.key != self.key || other.texturing != self.texturing {
            return Err(other);
        }
        for (list, v) in other.lists.drain(..).zip(other.list_vertices.drain(..)) {
            self.add(list, v);
        }
        Ok(())
    }

    /// A raster target over `view` with the batch's state.
    fn target<'fb>(&self, view: FramebufferView<'fb>, span: Box<Span>) -> RasterTarget<'fb> {
        let key = self.key;
        let mut target = RasterTarget::with_span(view, key.ops, key.bounds, key.varyings, span);
        target.polygon = key.polygon;
        target.texturing = self.texturing.clone();
        target
    }
}

/// Rasterizes `lists` in order into `fb` on `threads` threads, into targets
/// `make_target` makes from a view and a span. On one thread: one target
/// over the whole framebuffer. On several: the rows are cut into
/// `RANGES_PER_THREAD` ranges a thread of about equal work, each
/// triangle's bands found (`bin_by_range`), and the threads take ranges one
/// at a time from a shared queue, each range's triangles (those reaching
/// into its bands) in list order, the
/// target's bounds cut to the range's rows: a thread the scheduler delays
/// holds up one range, not a share of the picture, and only triangles that
/// cross a cut are set up twice.
pub fn rasterize_lists<'fb, F>(fb: &'fb mut Framebuffer, lists: &[TriangleList], threads: usize, make_target: F)
where
    F: Fn(FramebufferView<'fb>, Box<Span>) -> RasterTarget<'fb> + Sync,
{
    if threads <= 1 {
        let mut target = make_target(fb.view(), Box::default());
        for list in lists {
            list.rasterize(&mut target);
        }
        return;
    }
    let (cuts, reach) = bin_by_range(lists, fb.height, threads * RANGES_PER_THREAD);
    let width = fb.width as i32;
    let views = fb.range_views(BAND_SHIFT, &cuts);
    let queue = Mutex::new(views.into_iter().zip(cuts.windows(2)));
    let work = || {
        let mut span = Box::default();
        let mut v = [crate::raster::WindowVertex::ZERO; 3];
        // A poisoned queue means another thread panicked: stop too.
        while let Some((view, cut)) = queue.lock().ok().and_then(|mut q| q.next()) {
            if cut[0] == cut[1] {
                continue;
            }
            let mut target = make_target(view, span);
            let rows = Rect { x: 0, y: (cut[0] << BAND_SHIFT) as i32, width, height: ((cut[1] - cut[0]) << BAND_SHIFT) as i32 };
            target.bounds = crate::draw::intersect(target.bounds, rows);
            // The triangles whose bands reach into the range's, in order.
            let (first, end) = (cut[0] as u32, cut[1] as u32);
            let mut reaches = reach.iter();
            for list in lists {
                for (t, &r) in reaches.by_ref().take(list.tris.len()).enumerate() {
                    if r & 0xffff < end && r >> 16 >= first && list.unpack_triangle(t, &mut v) {
                        crate::raster::triangle::rasterize(&mut target, [&v[0], &v[1], &v[2]]);
                    }
                }
            }
            span = target.into_span();
        }
    };
    match helper_pool() {
        Some(pool) => pool.in_place_scope(|scope| {
            for _ in 1..threads {
                scope.spawn(|_| work());
            }
            work();
        }),
        None => work(),
    }
}

/// The threads that rasterize with the calling one: `max_threads() - 1`,
/// started once and kept. A thread started per batch cost more than it
/// saved: on this kind of machine (a 2-core VM) a new thread first runs on
/// its parent's busy core and waits 3–4 ms for the scheduler to move it
/// (measured: /tmp-style probe, pthread_create while the parent computes),
/// where waking a kept thread takes ~25 µs. `None` when none could start:
/// the calling thread then takes every range itself.
fn helper_pool() -> Option<&'static rayon_core::ThreadPool> {
    static POOL: OnceLock<Option<rayon_core::ThreadPool>> = OnceLock::new();
    POOL.get_or_init(|| {
        rayon_core::ThreadPoolBuilder::new()
            .num_threads(max_threads().saturating_sub(1).max(1))
            .thread_name(|i| format!("fixedgl-band-{i}"))
            .build()
            .ok()
    })
    .as_ref()
}

/// Row ranges a rasterizing thread's share is cut into: with 4, a thread
/// delayed by the scheduler holds up a quarter of the picture on two
/// threads, and few triangles cross a cut.
const RANGES_PER_THREAD: usize = 4;

/// A triangle's set-up, unpacking and row walk cost about as much as
/// filling this many pixels (sphere_1light: ~500 instructions a triangle
/// against ~20 a fragment).
const TRIANGLE_COST: f64 = 24.0;

/// Cuts the bands of 2^`BAND_SHIFT` rows of a framebuffer `height` rows
/// high into `ranges` ranges of consecutive bands of about equal work (each
/// triangle's pixels and set-up, shared out over the bands it reaches).
/// Gives the cuts (range r is bands `cuts[r] .. cuts[r + 1]`, possibly
/// empty) and, triangle by triangle of the lists in order, the first and
/// last band it reaches (`first | last << 16`): each range's thread picks
/// its triangles from those, so nothing is binned on this thread but the
/// bands (binning them into a list a range had cost ~190 instructions a
/// triangle here, ~11 M a frame of tori_8lights in the worst case). A
/// triangle's rows are taken from its vertices' window y, one row wider on
/// each side than any pixel centre or pixel square it can cover.
fn bin_by_range(lists: &[TriangleList], height: usize, ranges: usize) -> (Vec<usize>, Vec<u32>) {
    let bands = height.div_ceil(1 << BAND_SHIFT).max(1);
    let ranges = ranges.max(1);
    let triangles: usize = lists.iter().map(|l| l.tris.len()).sum();
    let mut reach: Vec<u32> = Vec::with_capacity(triangles);
    // The change of the work per band from band b − 1 to band b: a
    // triangle's work is shared out evenly over the bands it reaches.
    let mut cost_step = vec![0.0f32; bands + 1];
    let last_band = (bands - 1).min(u16::MAX as usize) as i32;
    // In integers: a float's saturating conversion to usize branched.
    let band_of = |y: f32| ((y as i32).max(0) >> BAND_SHIFT).min(last_band) as usize;
    for list in lists {
        let each = (TRIANGLE_COST + list.area / list.tris.len().max(1) as f64) as f32;
        list.for_each_y_extent(|lo, hi| {
            // Window coordinates are finite here (a NaN band would be 0).
            let (lo, hi) = (band_of(lo - 1.0), band_of(hi + 1.0));
            let hi = hi.max(lo);
            reach.push(lo as u32 | (hi as u32) << 16);
            let share = each / (hi - lo + 1) as f32;
            cost_step[lo] += share;
            cost_step[hi + 1] -= share;
        });
    }
    let mut cost = Vec::with_capacity(bands);
    let mut per_band = 0.0f32;
    for step in &cost_step[..bands] {
        per_band += step;
        cost.push(per_band.max(0.0));
    }
    let total: f32 = cost.iter().sum();
    let mut cuts = Vec::with_capacity(ranges + 1);
    cuts.push(0);
    let mut done = 0.0;
    for (band, c) in cost.iter().enumerate() {
        done += c;
        if cuts.len() < ranges && done >= total * cuts.len() as f32 / ranges as f32 {
            cuts.push(band + 1);
        }
    }
    cuts.resize(ranges + 1, bands);
    cuts[ranges] = bands;
    (cuts, reach)
}
