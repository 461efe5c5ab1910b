//! Rasterizing set-up triangles on several threads.
//!
//! In: the `setup::TriangleList`s of one or more draws (filled triangles
//! only, set up once on the calling thread) and the fragment state they are
//! drawn with. Out: their fragments in the framebuffer, on as many threads
//! as their summed area is worth ([`threads_for_triangles`]).
//!
//! The triangles are binned by band of 2^[`BAND_SHIFT`] rows; the
//! framebuffer is cut into one view per band (`Framebuffer::band_views`,
//! disjoint slices); threads take bands from a shared queue and rasterize
//! each band's bin in order with the bounds cut to its rows. Each pixel sees
//! exactly the fragments, in the order, it would see with one thread: the
//! picture does not depend on the thread count. Consecutive draws with the
//! same fragment state wait together ([`PendingTriangles`]) so that meshes
//! drawn strip by strip are shared out as a whole.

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

/// Batches covering fewer pixels than this stay on one thread. A
/// thread start costs about as much as filling 10 000 pixels on a quiet
/// machine, but when the other cores are busy the new thread can wait a
/// scheduler slice (measured: a 0.05 ms scene took 4 ms a frame with a
/// compiler running), so only batches worth several milliseconds are shared.
const MIN_PARALLEL_PIXELS: f64 = 65536.0;

/// Set-up batches whose triangles cover fewer pixels on average than this
/// stay on one thread: their time goes to per-triangle work, which every
/// thread repeats for the triangles that reach into its bands. Measured (CPU time of all
/// threads, 2 threads against 1): +57 % for the 8-light tori (about 4 pixels
/// a triangle), +70 % for the tiny triangles (1), +22 % for the 64 × 64
/// sphere (35, which still gains in wall time), +1 % for full-screen quads.
const MIN_PIXELS_PER_TRIANGLE: f64 = 16.0;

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
        Self { key, texturing, lists: Vec::new(), area: 0.0, triangles: 0, vertices: 0 }
    }

    pub fn add(&mut self, list: TriangleList, vertices: usize) {
        self.area += list.area;
        self.triangles += list.tris.len();
        self.vertices += vertices;
        self.lists.push(list);
    }

    /// The set-up vertices the batch holds.
    pub fn vertices(&self) -> usize {
        self.vertices
    }
}

impl PendingTriangles {
    /// Rasterizes every list in order, on as many threads as the batch is
    /// worth; gives the lists back for reuse. On several threads the
    /// triangles are first binned by band (`bin_by_band`), and the threads
    /// take bands one at a time from a shared queue, each band's triangles
    /// in batch order: a thread the scheduler delays holds up one band, not
    /// half the picture, and no thread looks at triangles outside its band.
    pub fn rasterize(self, fb: &mut Framebuffer) -> Vec<TriangleList> {
        self.rasterize_on(fb, max_threads())
    }

    /// [`PendingTriangles::rasterize`] on at most `threads` threads.
    pub fn rasterize_on(self, fb: &mut Framebuffer, threads: usize) -> Vec<TriangleList> {
        let threads = threads_for_triangles(self.area, self.triangles).min(threads.max(1));
        let (key, texturing) = (self.key, &self.texturing);
        rasterize_lists(fb, &self.lists, threads, |view, span| {
            let mut target = RasterTarget::with_span(view, key.ops, key.bounds, key.varyings, span);
            target.polygon = key.polygon;
            target.texturing = texturing.clone();
            target
        });
        self.lists
    }
}

/// Rasterizes `lists` in order into `fb` on `threads` threads, into targets
/// `make_target` makes from a view and a span. On one thread: one target
/// over the whole framebuffer. On several: the triangles are binned by band
/// (`bin_by_band`) and the threads take bands one at a time from a shared
/// queue, each band's triangles in list order, the target's bounds cut to
/// the band's rows: a thread the scheduler delays holds up one band, not a
/// share of the picture, and no thread walks rows or triangles outside the
/// band it holds.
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
    let bins = bin_by_band(lists, fb.height);
    let width = fb.width as i32;
    let (first, others) = fb.band_views(BAND_SHIFT, bins.len());
    let queue = Mutex::new(std::iter::once(first).chain(others).zip(&bins).enumerate());
    let work = || {
        let mut span = Box::default();
        let mut v = [crate::raster::WindowVertex::ZERO; 3];
        // A poisoned queue means another thread panicked: stop too.
        while let Some((band, (view, bin))) = queue.lock().ok().and_then(|mut q| q.next()) {
            let mut target = make_target(view, span);
            let rows = Rect { x: 0, y: (band << BAND_SHIFT) as i32, width, height: 1 << BAND_SHIFT };
            target.bounds = crate::draw::intersect(target.bounds, rows);
            for &(list, tri) in bin {
                if lists[list as usize].unpack_triangle(tri as usize, &mut v) {
                    crate::raster::triangle::rasterize(&mut target, [&v[0], &v[1], &v[2]]);
                }
            }
            span = target.into_span();
        }
    };
    std::thread::scope(|scope| {
        for _ in 1..threads {
            scope.spawn(work);
        }
        work();
    });
}

/// Per band of 2^`BAND_SHIFT` rows of a framebuffer `height` rows high: the
/// (list, triangle) pairs whose rows reach into it, in batch order. A
/// triangle's rows are taken from its vertices' window y, one row wider on
/// each side than any pixel centre or pixel square it can cover.
fn bin_by_band(lists: &[TriangleList], height: usize) -> Vec<Vec<(u32, u32)>> {
    let bands = height.div_ceil(1 << BAND_SHIFT).max(1);
    let mut bins = vec![Vec::new(); bands];
    for (l, list) in lists.iter().enumerate() {
        for t in 0..list.tris.len() {
            let Some(y) = list.triangle_ys(t) else { continue };
            let lo = y[0].min(y[1]).min(y[2]) - 1.0;
            let hi = y[0].max(y[1]).max(y[2]) + 1.0;
            // Saturating casts: window coordinates are finite here.
            let (lo, hi) = ((lo.max(0.0) as usize) >> BAND_SHIFT, (hi.max(0.0) as usize) >> BAND_SHIFT);
            for bin in &mut bins[lo.min(bands - 1)..=hi.min(bands - 1)] {
                bin.push((l as u32, t as u32));
            }
        }
    }
    bins
}
