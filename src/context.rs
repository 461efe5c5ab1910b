//! The GL context: all state of one OSMesa context, and which one is current.
//!
//! A [`Context`] owns its GL state, its display lists and the framebuffer it
//! draws into. Commands are methods on it, spread over the files of the
//! subsystems they belong to (`transform.rs` has the matrix commands, ...).
//!
//! The current context is per thread. While current, a context lives in its
//! thread's slot, so a GL call reaches it without a lock; when released it is
//! parked back in its [`ContextCell`], where another thread can take it. One
//! thread's slot is also reachable without the thread-local lookup
//! ([`CurrentSlot`], [`FAST_SLOT`]).

use std::cell::{Cell, RefCell};
use std::sync::atomic::{AtomicPtr, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

use crate::arrays::{ClientArray, ClientArrays};
use crate::attrib::AttribStacks;
use crate::display_list::DisplayLists;
use crate::enums::{Capability, CapabilitySet, HintMode, HintTarget, StringName};
use crate::error::{GlError, GlResult};
use crate::framebuffer::{ColorFormat, ColorLayout, Framebuffer, PixelMemory};
use crate::state::{FragmentState, Hints, PixelStore, RasterState, TransformState, Viewport};
use crate::vertex::{CurrentAttribs, OpenPrimitive, SubmittedVertex};

/// The visual a context was created with (OSMesaCreateContextExt's arguments).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Visual {
    pub format: ColorFormat,
    pub depth_bits: u32,
    pub stencil_bits: u32,
    pub accum_bits: u32,
}

/// All state of one GL context.
pub struct Context {
    pub visual: Visual,
    /// The first error not yet read by glGetError.
    pub error: Option<GlError>,
    pub enabled: CapabilitySet,
    pub transform: TransformState,
    pub raster: RasterState,
    pub fragment: FragmentState,
    pub fog: crate::fog::FogState,
    /// glFogCoordPointer (for the vertex arrays).
    pub hints: Hints,
    pub lighting: crate::state::lighting::LightingState,
    pub pixel_store: PixelStore,
    /// glPixelTransfer, glPixelMap and glPixelZoom state.
    pub pixel_transfer: crate::pixels::transfer::PixelTransfer,
    /// The current raster position (glRasterPos, glWindowPos, glBitmap).
    pub raster_pos: crate::raster_pos::RasterPos,
    /// Texture units and objects.
    pub texture: crate::state::texture::TextureState,
    /// Evaluator maps and grids.
    pub eval: crate::state::eval::EvalState,
    pub current: CurrentAttribs,
    /// The primitive between glBegin and glEnd, if any.
    pub open_primitive: Option<OpenPrimitive>,
    /// Vertex storage reused from one array draw to the next.
    pub vertex_pool: Vec<SubmittedVertex>,
    /// The open primitive's vertex slots between primitives (`OpenPrimitive`).
    pub open_slots: Vec<SubmittedVertex>,
    /// Vertices of glBegin(GL_QUADS) blocks not drawn yet (see `draw`).
    pub deferred_quads: Vec<SubmittedVertex>,
    /// The deferred quads came from a display list (they split on v1–v3).
    pub deferred_quads_listed: bool,
    /// The transformed vertices of the last run drawn, kept for their memory.
    pub clip_pool: Vec<crate::vertex::ClipVertex>,
    /// The last draw's matrices in f32, with the ids of the matrices they
    /// were made from (`Context::draw_transform`).
    pub draw_transform: Cell<Option<(crate::transform::MatrixIds, crate::transform::VertexTransform)>>,
    pub setup_buffers: crate::setup::SetupBuffers,
    /// Drawn triangle lists kept for their memory (`Context::recycle_lists`).
    pub spare_lists: Vec<crate::setup::TriangleList>,
    /// The span of the last draw rasterized at once, kept for its memory.
    pub span_pool: Option<Box<crate::fragment::Span>>,
    /// Set-up triangles of recent draws waiting to be rasterized, a batch
    /// per fragment state, oldest first (`raster::bands::PendingTriangles`);
    /// they go to the raster worker a chunk at a time (`Context::draw`).
    pub pending_raster: Vec<crate::raster::bands::PendingTriangles>,
    pub lists: DisplayLists,
    /// Vertex-array state (client state, with the arrays' enables).
    pub arrays: ClientArrays,
    /// glPushAttrib / glPushClientAttrib stacks.
    pub attrib: AttribStacks,
    /// glRenderMode, selection and feedback.
    pub render: crate::render_mode::RenderModeState,
    /// The accumulation buffer and glClearAccum's value.
    pub accum: crate::accum::Accum,
    /// The framebuffer (none until the context is first made current),
    /// here or away at the raster worker (`raster::worker`).
    pub framebuffer: crate::raster::worker::Drawable,
    /// Whether the viewport and scissor were sized to a drawable yet.
    sized_to_drawable: bool,
    /// OSMESA_ROW_LENGTH (0: the drawable's width) and OSMESA_Y_UP.
    pub osmesa_row_length: usize,
    pub osmesa_y_up: bool,
}

impl Context {
    pub fn new(visual: Visual) -> Self {
        Self {
            visual,
            error: None,
            enabled: CapabilitySet::initial(),
            transform: TransformState::new(0, 0),
            raster: RasterState::default(),
            fragment: FragmentState::new(0, 0),
            fog: crate::fog::FogState::default(),
            hints: Hints::default(),
            lighting: Default::default(),
            pixel_store: PixelStore::default(),
            pixel_transfer: Default::default(),
            raster_pos: Default::default(),
            texture: Default::default(),
            eval: Default::default(),
            current: CurrentAttribs::default(),
            open_primitive: None,
            vertex_pool: Vec::new(),
            open_slots: Vec::new(),
            deferred_quads: Vec::new(),
            deferred_quads_listed: false,
            clip_pool: Vec::new(),
            draw_transform: Cell::new(None),
            setup_buffers: Default::default(),
            spare_lists: Vec::new(),
            span_pool: None,
            pending_raster: Vec::new(),
            lists: DisplayLists::default(),
            arrays: ClientArrays::default(),
            attrib: AttribStacks::default(),
            render: Default::default(),
            accum: Default::default(),
            framebuffer: Default::default(),
            sized_to_drawable: false,
            osmesa_row_length: 0,
            osmesa_y_up: true,
        }
    }

    /// Records `result`'s error unless one is already pending.
    pub fn record(&mut self, result: GlResult) {
        if let Err(e) = result {
            self.error.get_or_insert(e);
        }
    }

    /// glGetError: returns and clears the pending error (0 for none).
    pub fn take_error(&mut self) -> u32 {
        if self.inside_begin_end() {
            // Not allowed between glBegin and glEnd: the call itself is the
            // error, reported by the next glGetError (as Mesa does).
            self.record(Err(GlError::InvalidOperation));
            return 0;
        }
        self.error.take().map_or(0, GlError::code)
    }

    pub fn inside_begin_end(&self) -> bool {
        self.open_primitive.is_some()
    }

    /// INVALID_OPERATION between glBegin and glEnd, where most commands are not allowed.
    pub fn require_outside_begin_end(&self) -> GlResult {
        if self.inside_begin_end() {
            Err(GlError::InvalidOperation)
        } else {
            Ok(())
        }
    }

    /// Every command that changes state calls this first: INVALID_OPERATION
    /// between glBegin and glEnd, and the deferred quads are drawn before
    /// the state they were specified under changes. Triangles already set up
    /// may keep waiting in the pending batch: it holds the fragment state
    /// they were made with (`raster::bands::BatchKey`).
    pub fn state_change(&mut self) -> GlResult {
        self.require_outside_begin_end()?;
        self.flush_deferred_quads();
        Ok(())
    }

    /// Every command that reads or writes the framebuffer outside a draw
    /// (glClear, glAccum, glDrawPixels, glReadPixels, glCopyPixels,
    /// glBitmap, glCopyTex*) calls this first: [`Context::state_change`],
    /// then the pending triangles are rasterized.
    pub fn framebuffer_access(&mut self) -> GlResult {
        self.state_change()?;
        self.rasterize_pending();
        Ok(())
    }

    /// Waits until the raster worker has given the framebuffer back (before
    /// fork(): the child has no worker to wait for). Draws nothing new.
    pub fn settle_raster_work(&mut self) {
        self.framebuffer.get();
    }

    /// Binds the application's colour memory as this context's drawable.
    /// The first time, the viewport and scissor box take its size, as GL says.
    pub fn attach_drawable(&mut self, memory: Box<dyn PixelMemory>, layout: ColorLayout) -> bool {
        let Some(fb) = Framebuffer::new(memory, layout, self.visual.depth_bits, self.visual.stencil_bits) else {
            return false;
        };
        if !self.sized_to_drawable {
            let (w, h) = (layout.width as i32, layout.height as i32);
            self.transform.viewport = Viewport { x: 0, y: 0, width: w, height: h };
            self.fragment.scissor = crate::state::Rect { x: 0, y: 0, width: w, height: h };
            self.sized_to_drawable = true;
        }
        self.accum.resize(self.visual.accum_bits > 0, layout.width, layout.height);
        // Keep depth and stencil contents when the same-sized drawable is rebound.
        let mut fb = fb;
        if let Some(old) = self.framebuffer.get() {
            if old.width == fb.width && old.height == fb.height {
                fb.depth = std::mem::take(&mut old.depth);
                fb.stencil = std::mem::take(&mut old.stencil);
            }
        }
        self.framebuffer.replace(fb);
        true
    }

    /// glEnable / glDisable.
    /// Like Mesa, a call that changes nothing does not end a merged draw.
    pub fn set_capability(&mut self, cap: Capability, on: bool) -> GlResult {
        self.require_outside_begin_end()?;
        if let Some(array) = ClientArray::from_capability(cap) {
            return self.client_state(array, on);
        }
        if let Some(result) = self.set_unit_capability(cap, on) {
            return result;
        }
        if self.enabled.contains(cap) == on {
            return Ok(());
        }
        self.flush_deferred_quads();
        if cap == Capability::ColorMaterial {
            self.sync_color_material();
        }
        self.enabled.set(cap, on);
        if cap == Capability::ColorMaterial {
            self.sync_color_material();
        }
        Ok(())
    }

    /// glIsEnabled.
    pub fn is_enabled(&self, cap: Capability) -> bool {
        if let Some(array) = ClientArray::from_capability(cap) {
            return self.arrays.is_enabled(array);
        }
        if let Some(on) = self.unit_capability(cap) {
            return on;
        }
        self.enabled.contains(cap)
    }

    /// glHint.
    pub fn hint(&mut self, target: HintTarget, mode: HintMode) -> GlResult {
        self.state_change()?;
        let h = &mut self.hints;
        let slot = match target {
            HintTarget::PerspectiveCorrection => &mut h.perspective_correction,
            HintTarget::PointSmooth => &mut h.point_smooth,
            HintTarget::LineSmooth => &mut h.line_smooth,
            HintTarget::PolygonSmooth => &mut h.polygon_smooth,
            HintTarget::Fog => &mut h.fog,
            HintTarget::GenerateMipmap => &mut h.generate_mipmap,
            HintTarget::TextureCompression => &mut h.texture_compression,
            HintTarget::PhongWin => &mut h.phong,
        };
        *slot = mode;
        Ok(())
    }

    /// glFlush / glFinish: all deferred drawing is done (the deferred quads
    /// and the pending triangles); then the framebuffer holds the picture.
    pub fn finish(&mut self) -> GlResult {
        self.framebuffer_access()
    }

    /// glGetString.
    pub fn string(&self, name: StringName) -> &'static str {
        match name {
            StringName::Vendor => "fixedgl\0",
            StringName::Renderer => "fixedgl software rasterizer\0",
            StringName::Version => "1.4 fixedgl 0.1\0",
            StringName::Extensions => "GL_WIN_phong_shading GL_EXT_fog_coord\0",
        }
    }
}

/// Where a context waits while no thread has it current.
pub struct ContextCell {
    parked: Mutex<Option<Box<Context>>>,
}

impl ContextCell {
    pub fn new(context: Context) -> Arc<Self> {
        Arc::new(Self { parked: Mutex::new(Some(Box::new(context))) })
    }

    fn take(&self) -> Option<Box<Context>> {
        self.parked.lock().unwrap_or_else(|e| e.into_inner()).take()
    }

    fn park(&self, context: Box<Context>) {
        *self.parked.lock().unwrap_or_else(|e| e.into_inner()) = Some(context);
    }

    /// Runs `f` on the context if it is parked (not current anywhere).
    pub fn with_parked<R>(&self, f: impl FnOnce(&mut Context) -> R) -> Option<R> {
        let mut guard = self.parked.lock().unwrap_or_else(|e| e.into_inner());
        guard.as_mut().map(|c| f(c))
    }
}

struct Current {
    cell: Arc<ContextCell>,
    context: Box<Context>,
}

/// A thread's slot for its current context.
///
/// One thread at a time may also be reached without the thread-local lookup
/// (which in a shared library is a `__tls_get_addr` call, ~15 instructions
/// of a glColor's ~50): [`FAST_SLOT`] holds its key (what `ffi` reads from
/// the thread pointer, unique among live threads) and the address of its
/// slot. Only the thread that claims them writes its own key there; it
/// clears it when it drops its current context and when it exits (this
/// slot's `Drop`, before its key can be a new thread's), and a fork's child
/// clears the key of a thread other than the forking one (gone in the
/// child). So a key read there that equals the reader's own is its own, and
/// the slot address beside it is its live slot (`tests/c/current_threads.c`).
pub struct CurrentSlot {
    current: RefCell<Option<Current>>,
    /// This slot is the one in [`FAST_SLOT`].
    fast: Cell<bool>,
}

/// The thread whose slot GL calls may reach without the thread-local lookup.
pub struct FastSlot {
    /// Its key; 0 for none, or [`CLAIMING`] while a thread claims the slot.
    pub thread: AtomicUsize,
    /// Its slot.
    pub slot: AtomicPtr<CurrentSlot>,
}

/// One static for both (one address to load in a GL call).
pub static FAST_SLOT: FastSlot = FastSlot { thread: AtomicUsize::new(0), slot: AtomicPtr::new(std::ptr::null_mut()) };
/// [`FastSlot::thread`] while a thread is claiming (no thread's key: keys are addresses).
pub const CLAIMING: usize = 1;

impl CurrentSlot {
    /// Runs `f` on the slot's context; `None` when there is none (or the
    /// slot is in use: a GL call from inside one).
    #[inline(always)]
    pub fn with<R>(&self, f: impl FnOnce(&mut Context) -> R) -> Option<R> {
        let mut slot = self.current.try_borrow_mut().ok()?;
        slot.as_mut().map(|current| f(&mut current.context))
    }

    /// Gives up [`FAST_SLOT`] if this slot has it.
    fn release_fast(&self) {
        if self.fast.replace(false) {
            FAST_SLOT.thread.store(0, Ordering::Release);
        }
    }
}

impl Drop for CurrentSlot {
    fn drop(&mut self) {
        // Before the thread's key can be a new thread's.
        self.release_fast();
    }
}

thread_local! {
    static CURRENT: CurrentSlot = const { CurrentSlot { current: RefCell::new(None), fast: Cell::new(false) } };
}

/// Runs `f` on this thread's current context; `None` when there is none.
#[inline]
pub fn with_current<R>(f: impl FnOnce(&mut Context) -> R) -> Option<R> {
    CURRENT.with(|slot| slot.with(f))
}

/// Makes this thread, whose key is `key` (non-zero, never [`CLAIMING`],
/// unique among live threads), the one in [`FAST_SLOT`] if no thread is
/// and it has a current context.
pub fn claim_fast_slot(key: usize) {
    debug_assert!(key > CLAIMING);
    CURRENT.with(|slot| {
        if slot.fast.get() || slot.current.try_borrow().map_or(true, |c| c.is_none()) {
            return;
        }
        if FAST_SLOT.thread.compare_exchange(0, CLAIMING, Ordering::Acquire, Ordering::Relaxed).is_ok() {
            FAST_SLOT.slot.store(slot as *const CurrentSlot as *mut CurrentSlot, Ordering::Relaxed);
            slot.fast.set(true);
            FAST_SLOT.thread.store(key, Ordering::Release);
        }
    })
}

/// In a fork's child (only the forking thread, key `key`, lives on): a
/// [`FAST_SLOT`] of another thread names none any more.
pub fn fast_slot_after_fork(key: usize) {
    if FAST_SLOT.thread.load(Ordering::Acquire) != key {
        FAST_SLOT.thread.store(0, Ordering::Release);
    }
}

/// The cell of this thread's current context.
pub fn current_cell() -> Option<Arc<ContextCell>> {
    CURRENT.with(|slot| slot.current.borrow().as_ref().map(|c| c.cell.clone()))
}

/// Releases this thread's current context, parking it in its cell.
pub fn release_current() {
    CURRENT.with(|slot| {
        if let Some(mut current) = slot.current.borrow_mut().take() {
            current.context.flush_vertices();
            current.cell.park(current.context);
        }
        slot.release_fast();
    });
}

/// Makes `cell`'s context current on this thread with `drawable` attached.
/// Fails (changing nothing) when the context is current on another thread or
/// the drawable is unusable.
pub fn make_current(cell: &Arc<ContextCell>, memory: Box<dyn PixelMemory>, layout: ColorLayout) -> bool {
    CURRENT.with(|slot| {
        let mut slot = slot.current.borrow_mut();
        let already = slot.as_ref().is_some_and(|c| Arc::ptr_eq(&c.cell, cell));
        if already {
            let current = slot.as_mut().expect("checked above");
            current.context.flush_vertices();
            return current.context.attach_drawable(memory, layout);
        }
        let Some(mut context) = cell.take() else {
            return false;
        };
        if !context.attach_drawable(memory, layout) {
            cell.park(context);
            return false;
        }
        if let Some(mut previous) = slot.take() {
            previous.context.flush_vertices();
            previous.cell.park(previous.context);
        }
        *slot = Some(Current { cell: cell.clone(), context });
        true
    })
}

/// Drops this thread's current context if it is `cell`'s (OSMesaDestroyContext).
pub fn release_if_current(cell: &Arc<ContextCell>) {
    CURRENT.with(|slot| {
        let mut current = slot.current.borrow_mut();
        if current.as_ref().is_some_and(|c| Arc::ptr_eq(&c.cell, cell)) {
            if let Some(mut current) = current.take() {
                current.context.flush_vertices();
            }
            drop(current);
            slot.release_fast();
        }
    });
}
