//! Rasterizing batches on a thread of their own, while the calling thread
//! transforms, lights and sets up the draws that follow.
//!
//! In: batches of set-up triangles ([`PendingTriangles`]) and the context's
//! framebuffer, both moved to the context's raster worker thread. Out: the
//! framebuffer, back with the batches' fragments in it, and their triangle
//! lists for reuse.
//!
//! A large glClear goes to the worker too ([`Drawable::clear`]): the worker
//! clears while the calling thread transforms the frame's first draws.
//!
//! [`Drawable`] is where a context's framebuffer lives: here, or away at the
//! worker. Everything that touches pixels asks for it with
//! [`Drawable::get`], which first waits for the worker, so the worker can
//! only ever be ahead of the calling thread by the batches it was sent, and
//! batches are rasterized one after the other in the order they were sent:
//! every pixel sees its fragments in the order of the GL commands. What the
//! draws need to know while the framebuffer is away (its size and depth and
//! stencil bits) is kept in a [`Shape`].
//!
//! Everything here is safe Rust: the framebuffer (and the application's
//! colour memory it writes) changes hands by value through channels.
//!
//! After fork() the child has the context but not its worker thread. The C
//! layer waits for the current context's worker before a fork and counts
//! forks in the child ([`note_fork_in_child`]); a worker started before the
//! last fork is then forgotten, never waited for, and a new one starts when
//! needed. A framebuffer that was away at a worker at the fork (a context
//! current on another thread) stays lost to the child.

use std::panic::AssertUnwindSafe;
use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::sync::Arc;
use std::sync::mpsc;
use std::thread::JoinHandle;

use crate::framebuffer::{Framebuffer, Rgba8};
use crate::raster::bands::PendingTriangles;
use crate::setup::TriangleList;
use crate::state::Rect;

/// What draws need to know of the framebuffer, even while it is away.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Shape {
    pub width: usize,
    pub height: usize,
    pub depth_bits: u32,
    pub stencil_bits: u32,
}

impl Shape {
    fn of(fb: &Framebuffer) -> Shape {
        Shape { width: fb.width, height: fb.height, depth_bits: fb.depth_bits, stencil_bits: fb.stencil_bits }
    }

    /// The whole framebuffer as a rectangle.
    pub fn bounds(&self) -> Rect {
        Rect { x: 0, y: 0, width: self.width as i32, height: self.height as i32 }
    }
}

/// How many times this process is a fork's child of a process that may
/// have had workers.
static FORKS: AtomicU32 = AtomicU32::new(0);

/// Called in the child after fork() (pthread_atfork, from the C layer).
pub fn note_fork_in_child() {
    FORKS.fetch_add(1, Ordering::Relaxed);
}

/// A glClear of the framebuffer's buffers within `rect`: the colour
/// (value, channel write mask), depth and stencil (value, write mask)
/// that are to be cleared.
#[derive(Copy, Clone, Debug)]
pub struct Clear {
    pub rect: Rect,
    pub color: Option<(Rgba8, [bool; 4])>,
    pub depth: Option<u32>,
    pub stencil: Option<(u8, u8)>,
}

impl Clear {
    pub fn apply(&self, fb: &mut Framebuffer) {
        if let Some((value, mask)) = self.color {
            fb.clear_color(self.rect, value, mask);
        }
        if let Some(value) = self.depth {
            fb.clear_depth(self.rect, value);
        }
        if let Some((value, mask)) = self.stencil {
            fb.clear_stencil(self.rect, value, mask);
        }
    }
}

/// Clears smaller than this many pixels are done at once on the calling
/// thread: sending one costs a wake-up of the worker (~25 µs) that a later
/// framebuffer access may wait for, and such a clear takes less.
const MIN_SENT_CLEAR_PIXELS: i64 = 1 << 16;

/// Work for the worker: `clear` (if any), then rasterize `batches` in order
/// into `fb`, each on at most `threads` threads.
struct Job {
    fb: Framebuffer,
    clear: Option<Clear>,
    batches: Vec<PendingTriangles>,
    threads: usize,
}

/// A finished job: the framebuffer, the batch's lists and, when the job
/// was called back ([`Drawable::call_back`]), the batches it did not
/// rasterize.
struct Done {
    fb: Framebuffer,
    lists: Vec<TriangleList>,
    rest: Vec<PendingTriangles>,
}

/// Rasterizes the job's batches in order; once `stop` is set, the batch in
/// hand stops after its current list (when it is rasterized on one thread)
/// and it and the batches after it are given back untouched.
fn run_job(fb: &mut Framebuffer, batches: Vec<PendingTriangles>, threads: usize, stop: &AtomicBool) -> (Vec<TriangleList>, Vec<PendingTriangles>) {
    let mut lists = Vec::new();
    let mut rest = Vec::new();
    for batch in batches {
        if !rest.is_empty() || stop.load(Ordering::Relaxed) {
            rest.push(batch);
        } else if threads > 1 {
            lists.extend(batch.rasterize_on(fb, threads));
        } else {
            let (done, left) = batch.rasterize_until(fb, stop);
            lists.extend(done);
            rest.extend(left);
        }
    }
    (lists, rest)
}

/// The worker thread and its two channels.
struct Worker {
    jobs: mpsc::Sender<Job>,
    done: mpsc::Receiver<Done>,
    thread: JoinHandle<()>,
    /// Set to call the job in hand back (`Drawable::call_back`).
    stop: Arc<AtomicBool>,
    /// `FORKS` when it started: the thread exists only in that process.
    generation: u32,
}

impl Worker {
    fn start() -> Option<Worker> {
        let (jobs, job_queue) = mpsc::channel::<Job>();
        let (done_queue, done) = mpsc::channel::<Done>();
        let stop = Arc::new(AtomicBool::new(false));
        let stop_here = Arc::clone(&stop);
        let thread = std::thread::Builder::new()
            .name("fixedgl-raster".into())
            .spawn(move || {
                while let Ok(Job { mut fb, clear, batches, threads }) = job_queue.recv() {
                    // The framebuffer goes back even if rasterizing panicked
                    // (it never should): the context keeps its drawable.
                    let rasterize = || {
                        if let Some(clear) = clear {
                            clear.apply(&mut fb);
                        }
                        run_job(&mut fb, batches, threads, &stop_here)
                    };
                    let (lists, rest) = std::panic::catch_unwind(AssertUnwindSafe(rasterize)).unwrap_or_default();
                    if done_queue.send(Done { fb, lists, rest }).is_err() {
                        break;
                    }
                }
            })
            .ok()?;
        Some(Worker { jobs, done, thread, stop, generation: FORKS.load(Ordering::Relaxed) })
    }
}

/// The framebuffer of a context: here, or away at its raster worker.
#[derive(Default)]
pub struct Drawable {
    here: Option<Framebuffer>,
    shape: Option<Shape>,
    /// A job was sent and its `Done` not received yet.
    away: bool,
    worker: Option<Worker>,
    /// Triangle lists the worker gave back, for the context to reuse.
    pub returned: Vec<TriangleList>,
    /// Batches a called-back job did not rasterize (`call_back`).
    called_back: Vec<PendingTriangles>,
}

impl Drawable {
    /// The framebuffer's shape, `None` until one is attached. Never waits.
    pub fn shape(&self) -> Option<Shape> {
        self.shape
    }

    /// The framebuffer, once the worker has finished with it.
    pub fn get(&mut self) -> Option<&mut Framebuffer> {
        self.wait();
        self.here.as_mut()
    }

    /// The framebuffer if it is here, without waiting: for readers that
    /// come after a [`Drawable::get`] (every pixel read follows
    /// `Context::framebuffer_access`, which waits).
    pub fn here(&self) -> Option<&Framebuffer> {
        self.here.as_ref()
    }

    /// Replaces the framebuffer (after the worker has finished with the
    /// old one), giving the old one back.
    pub fn replace(&mut self, fb: Framebuffer) -> Option<Framebuffer> {
        self.wait();
        self.shape = Some(Shape::of(&fb));
        self.here.replace(fb)
    }

    /// Forgets a worker of the parent process (after fork(): its thread is
    /// not in this one). Its channels are not dropped, as their locks may be
    /// held by a thread that is not here; a framebuffer it had is lost.
    fn forget_parents_worker(&mut self) {
        if self.worker.as_ref().is_some_and(|w| w.generation != FORKS.load(Ordering::Relaxed)) {
            std::mem::forget(self.worker.take());
            if self.away {
                self.lose_worker();
            }
        }
    }

    /// Whether the worker is still rasterizing a batch. Never waits.
    pub fn busy(&mut self) -> bool {
        self.forget_parents_worker();
        if !self.away {
            return false;
        }
        let Some(worker) = &self.worker else { return false };
        match worker.done.try_recv() {
            Ok(done) => {
                self.receive(done);
                false
            }
            Err(mpsc::TryRecvError::Empty) => true,
            Err(mpsc::TryRecvError::Disconnected) => {
                self.lose_worker();
                false
            }
        }
    }

    /// Sends `batches` to the worker (once it is done with what it has), to
    /// be rasterized in order, each on at most `threads` threads. Gives them
    /// back when there is no worker or framebuffer to do it with: the caller
    /// then rasterizes them itself.
    pub fn send(&mut self, batches: Vec<PendingTriangles>, threads: usize) -> Result<(), Vec<PendingTriangles>> {
        self.send_job(None, batches, threads)
    }

    /// Clears the framebuffer: at the worker when there is one and the
    /// clear is large (the calling thread goes on meanwhile), otherwise
    /// here and now. Either way, after everything sent before and before
    /// everything sent or done after.
    pub fn clear(&mut self, clear: Clear) {
        let pixels = clear.rect.width.max(0) as i64 * clear.rect.height.max(0) as i64;
        if pixels >= MIN_SENT_CLEAR_PIXELS && crate::raster::bands::max_threads() > 1 && self.send_job(Some(clear), Vec::new(), 1).is_ok() {
            return;
        }
        if let Some(fb) = self.get() {
            clear.apply(fb);
        }
    }

    /// Sends `clear` and `batches` as one job (see [`Drawable::send`]);
    /// gives the batches back, the clear undone, when it cannot.
    fn send_job(&mut self, clear: Option<Clear>, batches: Vec<PendingTriangles>, threads: usize) -> Result<(), Vec<PendingTriangles>> {
        self.wait();
        if self.worker.is_none() {
            self.worker = Worker::start();
        }
        let (Some(worker), Some(fb)) = (&self.worker, self.here.take()) else {
            return Err(batches);
        };
        match worker.jobs.send(Job { fb, clear, batches, threads }) {
            Ok(()) => {
                self.away = true;
                Ok(())
            }
            Err(mpsc::SendError(job)) => {
                self.here = Some(job.fb);
                self.worker = None;
                Err(job.batches)
            }
        }
    }

    /// Calls the worker's job back: it stops after the list in hand, and
    /// the batches it had not rasterized yet come back, to be rasterized
    /// (before anything drawn later) on every thread, not the worker's one
    /// alone. Afterwards the framebuffer is here.
    pub fn call_back(&mut self) -> Vec<PendingTriangles> {
        let Some(worker) = self.worker.as_ref().filter(|_| self.away) else {
            self.wait();
            return Vec::new();
        };
        worker.stop.store(true, Ordering::Relaxed);
        self.wait();
        // The next job is sent after this (the channel orders the two).
        if let Some(worker) = &self.worker {
            worker.stop.store(false, Ordering::Relaxed);
        }
        std::mem::take(&mut self.called_back)
    }

    /// Waits until the framebuffer is back from the worker.
    fn wait(&mut self) {
        self.forget_parents_worker();
        if !self.away {
            return;
        }
        let Some(worker) = &self.worker else {
            self.away = false;
            return;
        };
        match worker.done.recv() {
            Ok(done) => self.receive(done),
            Err(mpsc::RecvError) => self.lose_worker(),
        }
    }

    fn receive(&mut self, done: Done) {
        self.away = false;
        self.here = Some(done.fb);
        self.returned.extend(done.lists);
        self.called_back.extend(done.rest);
    }

    /// The worker thread ended without giving the framebuffer back (it cannot,
    /// short of an abort): the context has no drawable any more.
    fn lose_worker(&mut self) {
        self.away = false;
        self.worker = None;
        self.shape = None;
    }
}

impl Drop for Drawable {
    /// The worker finishes with the application's memory before the context
    /// goes: its queue is closed and the thread joined.
    fn drop(&mut self) {
        self.wait();
        if let Some(Worker { jobs, done, thread, .. }) = self.worker.take() {
            drop(jobs);
            drop(done);
            let _ = thread.join();
        }
    }
}
