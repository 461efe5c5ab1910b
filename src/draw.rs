//! A draw: glBegin/glEnd and the vertex commands, and the path of a batch of
//! vertices through the pipeline.
//!
//! In: glBegin, glVertex and the current-attribute commands (glColor,
//! glNormal, glTexCoord, glEdgeFlag...), glRect. Out: at glEnd, the batch is
//! transformed and lit (`transform`, `lighting`), assembled (`primitive`),
//! set up and clipped (`setup`, `clip`) and rasterized (`raster`) into the
//! per-fragment operations (`fragment`). Everything a draw needs from the
//! state is read once, here, before the first vertex is processed.
//!
//! Consecutive glBegin(GL_QUADS)/glEnd blocks are merged into one draw and
//! drawn when a state change (or a read, flush, or another primitive type)
//! comes, as Mesa's vbo module merges them: whether a draw needs Mesa's draw
//! pipeline decides which diagonal splits its quads, so the merged draw is
//! what has to be judged (`primitive::QuadDiagonal`). Quads from a display
//! list or an indexed array draw are split on v1–v3 whatever the draw needs
//! (Mesa makes indexed triangles of them; `c-tests/arrays/quads_split.c`), so
//! quads from a list and from outside one are never merged.

use glam::{Vec3A, Vec4};

use crate::context::Context;
use crate::enums::{Capability, PolygonMode, PrimitiveMode, ShadeModel};
use crate::error::{GlError, GlResult};
use crate::fragment::FragmentOps;
use crate::primitive::{self, QuadDiagonal};
use crate::raster::{bands, RasterTarget, Varyings};
use crate::setup::{Setup, SetupOutput, SetupState, TriangleList};
use crate::state::Rect;
use crate::transform::VertexTransform;
use crate::vertex::{attr, ClipVertex, OpenPrimitive, SubmittedVertex};

/// How a draw's vertices become primitives, beyond what their mode says.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
enum Assembly {
    /// As the mode says; independent quads are split on v0–v2 unless the
    /// draw needs Mesa's draw pipeline.
    Mode,
    /// A glEvalMesh2 row (`primitive::assemble_mesh_row`).
    MeshRow,
    /// Independent quads split on v1–v3 (display lists, indexed draws).
    QuadsOnV1V3,
}

impl Context {
    /// glBegin.
    pub fn begin(&mut self, mode: PrimitiveMode) -> GlResult {
        // No flush: a glBegin(GL_QUADS) joins the quads waiting to be drawn.
        self.require_outside_begin_end()?;
        self.lighting_begin();
        let slots = std::mem::take(&mut self.open_slots);
        self.open_primitive = Some(OpenPrimitive::new(mode, slots));
        Ok(())
    }

    /// glEnd: draws the primitive (independent quads wait for the next flush).
    pub fn end(&mut self) -> GlResult {
        let open = self.open_primitive.take().ok_or(GlError::InvalidOperation)?;
        self.draw_open(open.mode, open.vertices());
        self.open_slots = open.into_slots();
        Ok(())
    }

    /// Draws vertices of the open primitive: at glEnd, or a run of them
    /// while a long primitive is still being specified.
    fn draw_open(&mut self, mode: PrimitiveMode, vertices: &[SubmittedVertex]) {
        let listed = self.lists.is_executing();
        // Quads that changed the material mid-primitive are drawn at once:
        // their vertices refer to this primitive's material snapshots.
        if mode == PrimitiveMode::Quads && self.lighting.material_log.is_empty() {
            if listed != self.deferred_quads_listed {
                self.flush_deferred_quads();
                self.deferred_quads_listed = listed;
            }
            let whole = vertices.len() / 4 * 4;
            self.deferred_quads.extend_from_slice(&vertices[..whole]);
            if self.deferred_quads.len() >= RUN_VERTICES {
                self.flush_deferred_quads();
            }
        } else {
            self.flush_deferred_quads();
            let assembly = if listed { Assembly::QuadsOnV1V3 } else { Assembly::Mode };
            self.draw_assembled(mode, vertices, assembly);
        }
    }

    /// A long primitive between glBegin and glEnd is drawn a run at a time
    /// as its vertices arrive, so they are still in the cache when drawn;
    /// the vertices the next run shares stay.
    #[cold]
    fn draw_open_run(&mut self) {
        let Some(mut open) = self.open_primitive.take() else { return };
        if let Some(overlap) = run_split(open.mode) {
            self.draw_open(open.mode, open.vertices());
            open.keep_last(overlap);
        }
        self.open_primitive = Some(open);
    }

    /// Finishes all deferred drawing: the deferred quads, then the
    /// triangles waiting to be rasterized on all cores. Reads, flushes and
    /// context switches call this first (`ffi::immediate`, OSMesa).
    pub fn flush_vertices(&mut self) {
        self.flush_deferred_quads();
        self.rasterize_pending();
    }

    /// Draws the deferred quads, if any (their triangles may in turn wait in
    /// the pending batch).
    pub fn flush_deferred_quads(&mut self) {
        if self.deferred_quads.is_empty() {
            return;
        }
        let quads = std::mem::take(&mut self.deferred_quads);
        let assembly = if self.deferred_quads_listed { Assembly::QuadsOnV1V3 } else { Assembly::Mode };
        self.draw_assembled(PrimitiveMode::Quads, &quads, assembly);
        self.deferred_quads = quads;
        self.deferred_quads.clear();
    }

    /// glVertex: outside glBegin/glEnd it does nothing (the spec leaves it undefined).
    #[inline]
    pub fn vertex(&mut self, position: Vec4) -> GlResult {
        // The open primitive first, then the vertex (fewer moves a glVertex).
        if let Some(open) = self.open_primitive.as_mut() {
            match open.next_slot() {
                // Field by field: a whole SubmittedVertex went through a
                // stack temporary.
                Some(slot) => {
                    slot.position = position;
                    slot.attribs = self.current;
                }
                None => open.push(SubmittedVertex { position, attribs: self.current }),
            }
            if open.len() >= RUN_VERTICES && run_split(open.mode).is_some() {
                self.draw_open_run();
            }
        }
        Ok(())
    }

    /// Adds a vertex to the open primitive, if any (glVertex, glEvalCoord).
    #[inline]
    pub fn push_vertex(&mut self, vertex: SubmittedVertex) {
        if let Some(open) = self.open_primitive.as_mut() {
            match open.next_slot() {
                Some(slot) => *slot = vertex,
                None => open.push(vertex),
            }
            if open.len() >= RUN_VERTICES && run_split(open.mode).is_some() {
                self.draw_open_run();
            }
        }
    }

    #[inline]
    pub fn color(&mut self, color: Vec4) -> GlResult {
        self.current.color = color;
        Ok(())
    }

    #[inline]
    pub fn normal(&mut self, normal: impl Into<Vec3A>) -> GlResult {
        self.current.normal = normal.into();
        Ok(())
    }

    /// glTexCoord: unit 0's coordinates.
    #[inline]
    pub fn tex_coord(&mut self, coord: Vec4) -> GlResult {
        self.current.tex_coords[0] = coord;
        Ok(())
    }

    #[inline]
    pub fn edge_flag(&mut self, flag: bool) -> GlResult {
        self.current.edge_flag = flag;
        Ok(())
    }

    #[inline]
    pub fn fog_coord(&mut self, coord: f32) -> GlResult {
        self.current.fog_coord = coord;
        Ok(())
    }

    #[inline]
    pub fn secondary_color(&mut self, color: impl Into<Vec3A>) -> GlResult {
        self.current.secondary_color = color.into().extend(1.0);
        Ok(())
    }

    /// glRect: a polygon (x1,y1), (x2,y1), (x2,y2), (x1,y2) at z = 0.
    pub fn rect(&mut self, x1: f32, y1: f32, x2: f32, y2: f32) -> GlResult {
        self.state_change()?;
        let vertex = |x, y| SubmittedVertex { position: Vec4::new(x, y, 0.0, 1.0), attribs: self.current };
        let quad = [vertex(x1, y1), vertex(x2, y1), vertex(x2, y2), vertex(x1, y2)];
        self.draw(PrimitiveMode::Polygon, &quad);
        Ok(())
    }

    /// Runs `vertices` of `mode` through the pipeline.
    pub fn draw(&mut self, mode: PrimitiveMode, vertices: &[SubmittedVertex]) {
        self.draw_assembled(mode, vertices, Assembly::Mode)
    }

    /// [`Context::draw`] of an indexed array draw or a display list's:
    /// independent quads are split on v1–v3.
    pub fn draw_quads_on_v1v3(&mut self, mode: PrimitiveMode, vertices: &[SubmittedVertex]) {
        self.draw_assembled(mode, vertices, Assembly::QuadsOnV1V3)
    }

    /// Draws one row of glEvalMesh2(GL_FILL): a quad strip whose quads are
    /// split as Mesa's triangle strips split them (`primitive::assemble_mesh_row`).
    pub fn draw_mesh_row(&mut self, vertices: &[SubmittedVertex]) {
        self.draw_assembled(PrimitiveMode::QuadStrip, vertices, Assembly::MeshRow)
    }

    fn draw_assembled(&mut self, mode: PrimitiveMode, vertices: &[SubmittedVertex], assembly: Assembly) {
        if vertices.is_empty() || self.framebuffer.shape().is_none() {
            return;
        }
        match run_split(mode).filter(|_| assembly != Assembly::MeshRow && vertices.len() > RUN_VERTICES) {
            None => self.draw_run(mode, vertices, assembly),
            Some(overlap) => {
                let mut start = 0;
                loop {
                    let end = (start + RUN_VERTICES).min(vertices.len());
                    self.draw_run(mode, &vertices[start..end], assembly);
                    if end == vertices.len() {
                        break;
                    }
                    start = end - overlap;
                }
            }
        }
    }

    /// Transforms, lights, sets up and rasterizes (or records) one run of a draw.
    fn draw_run(&mut self, mode: PrimitiveMode, vertices: &[SubmittedVertex], assembly: Assembly) {
        let mut processed = std::mem::take(&mut self.clip_pool);
        let mut buffers = std::mem::take(&mut self.setup_buffers);
        let outside = self.process_vertices(vertices, &mut processed, buffers.outcodes_for(vertices.len()));
        self.setup_buffers = buffers;
        if outside != Outside::All {
            self.draw_processed(mode, &processed, assembly, outside == Outside::Some);
        }
        self.clip_pool = processed;
    }

    /// `any_outside`: some vertex has a non-zero outcode.
    fn draw_processed(&mut self, mode: PrimitiveMode, processed: &[ClipVertex], assembly: Assembly, any_outside: bool) {
        if !self.render_mode_draws() {
            self.record_primitives(mode, processed);
            return;
        }
        let mut setup_state = SetupState::new(self);
        setup_state.stipple_restarts_per_line = !matches!(mode, PrimitiveMode::LineStrip | PrimitiveMode::LineLoop);
        if matches!(mode, PrimitiveMode::Points | PrimitiveMode::Lines | PrimitiveMode::LineStrip | PrimitiveMode::LineLoop) {
            setup_state.copy_free_fill = false;
        }
        let ops = self.fragment_ops();
        let bounds = self.fragment_bounds();
        let mut varyings = self.varyings();
        // The texturing holds the texture images it samples (shared, and
        // copied if changed later), so a batch may outlive this state.
        let texturing = crate::texture::Texturing::for_draw(&self.texture, processed);
        if let Some(t) = &texturing {
            (varyings.tex, varyings.tex_lod) = t.varyings();
        }
        setup_state.live_attrs = crate::setup::LiveAttrs::for_varyings(&varyings);
        setup_state.packed_layout = crate::setup::PackedLayout::for_varyings(&varyings);
        let unfilled = setup_state.polygon_mode != (PolygonMode::Fill, PolygonMode::Fill);
        let stippled = self.enabled.contains(Capability::PolygonStipple);
        let polygon_fill = crate::raster::triangle::PolygonFill::for_draw(self);
        let makes_only_triangles = !unfilled && !matches!(mode, PrimitiveMode::Points | PrimitiveMode::Lines | PrimitiveMode::LineStrip | PrimitiveMode::LineLoop);
        let key = bands::BatchKey { ops, bounds, varyings, polygon: polygon_fill };
        // With a raster worker, filled triangles are set up here and
        // rasterized there while this thread goes on with the next draws.
        let batched = makes_only_triangles && bands::max_threads() > 1;
        let v1v3 = any_outside || unfilled || stippled || assembly == Assembly::QuadsOnV1V3;
        let diagonal = if v1v3 { QuadDiagonal::V1V3 } else { QuadDiagonal::V0V2 };
        let assemble = |setup: &mut Setup| {
            if assembly == Assembly::MeshRow {
                primitive::assemble_mesh_row(processed.len(), setup);
            } else {
                // No bounds-check panic: the flags are only read for the
                // triangles that need them, after inlining.
                let edge_flag = |i: usize| processed.get(i).is_some_and(|v| v.edge_flag);
                primitive::assemble(mode, processed.len(), diagonal, edge_flag, setup);
            }
        };
        if !batched {
            // Drawn now, in order after whatever waits.
            self.rasterize_pending();
            let Some(fb) = self.framebuffer.get() else { return };
            let span = self.span_pool.take().unwrap_or_default();
            let mut target = RasterTarget::with_span(fb.view(), ops, bounds, varyings, span);
            target.polygon = polygon_fill;
            target.texturing = texturing;
            let buffers = std::mem::take(&mut self.setup_buffers);
            let mut setup = Setup::new(setup_state, processed, SetupOutput::Raster(&mut target), buffers);
            assemble(&mut setup);
            self.setup_buffers = setup.finish();
            self.span_pool = Some(target.into_span());
            return;
        }
        // Setup now, on this thread; the triangles join the pending batch of
        // their fragment state, and the batches go to the raster worker a
        // chunk at a time: at once when it is idle, or when they are too big
        // to wait any longer.
        let list = self.set_up_into_list(setup_state, processed, assemble);
        match self.pending_raster.last_mut() {
            Some(pending) if pending.key == key && pending.texturing == texturing => pending.add(list, processed.len()),
            _ => {
                let mut pending = bands::PendingTriangles::new(key, texturing);
                pending.add(list, processed.len());
                self.pending_raster.push(pending);
            }
        }
        let waiting: usize = self.pending_raster.iter().map(|p| p.vertices()).sum();
        if waiting >= bands::MAX_PENDING_VERTICES || (waiting >= DISPATCH_VERTICES && !self.framebuffer.busy()) {
            self.dispatch_pending();
        }
    }

    /// Sends the pending batches to the raster worker, which splits them
    /// over every thread but this one (this one goes on with the draws that
    /// follow). What the worker has not rasterized when the picture is
    /// needed comes back and is shared out over all threads
    /// (`rasterize_pending`).
    fn dispatch_pending(&mut self) {
        let batches = std::mem::take(&mut self.pending_raster);
        let threads = (bands::max_threads() - 1).max(1);
        if let Err(batches) = self.framebuffer.send(batches, threads) {
            self.rasterize_here(batches);
        }
        self.reuse_returned_lists();
    }

    /// Rasterizes all pending triangles, with what the raster worker was
    /// sent and has not rasterized yet (called back, [`Drawable::call_back`])
    /// first: afterwards the framebuffer holds every fragment drawn so far.
    ///
    /// [`Drawable::call_back`]: crate::raster::worker::Drawable::call_back
    pub fn rasterize_pending(&mut self) {
        // The worker's unfinished job comes first; batches of equal state
        // join, so that each is shared out over the threads once.
        let mut batches = self.framebuffer.call_back();
        for pending in std::mem::take(&mut self.pending_raster) {
            let Some(last) = batches.last_mut() else {
                batches.push(pending);
                continue;
            };
            if let Err(pending) = last.append(pending) {
                batches.push(pending);
            }
        }
        self.rasterize_here(batches);
        self.reuse_returned_lists();
    }

    /// Keeps the lists the raster worker gave back.
    fn reuse_returned_lists(&mut self) {
        let returned = std::mem::take(&mut self.framebuffer.returned);
        self.recycle_lists(returned);
    }

    /// Rasterizes `batches` on this thread and as many more as each is worth.
    fn rasterize_here(&mut self, batches: Vec<bands::PendingTriangles>) {
        let Some(fb) = self.framebuffer.get() else { return };
        let mut lists = Vec::new();
        for batch in batches {
            lists.extend(batch.rasterize(fb));
        }
        self.recycle_lists(lists);
    }

    /// Sets up `processed` (primitives as `assemble` makes them) into a
    /// triangle list, a kept one when there is one.
    fn set_up_into_list(&mut self, state: SetupState, processed: &[ClipVertex], assemble: impl Fn(&mut Setup)) -> TriangleList {
        let mut list = self.spare_lists.pop().unwrap_or_default();
        let buffers = std::mem::take(&mut self.setup_buffers);
        let mut setup = Setup::new(state, processed, SetupOutput::Record(&mut list), buffers);
        assemble(&mut setup);
        self.setup_buffers = setup.finish();
        list
    }

    /// Keeps drawn triangle lists for their memory: a run's list holds a few
    /// hundred kilobytes, and allocating them anew cost a page fault per
    /// 4 KB touched (170 000 a tiny-triangles frame).
    fn recycle_lists(&mut self, lists: impl IntoIterator<Item = TriangleList>) {
        for mut list in lists {
            if self.spare_lists.len() >= MAX_SPARE_LISTS {
                break;
            }
            list.clear();
            self.spare_lists.push(list);
        }
    }

    /// The attributes the rasterizers interpolate for the next draw.
    pub fn varyings(&self) -> Varyings {
        let phong = self.phong_lighting();
        Varyings {
            smooth: self.raster.shade_model != ShadeModel::Flat,
            specular: self.color_sum() && !phong,
            phong,
            fog: self.enabled.contains(Capability::Fog),
            ..Varyings::default()
        }
    }

    /// Transform and lighting of a batch, into `processed` (cleared first),
    /// and each vertex's clip outcode (`ClipPlanes::checked_outcode`) into
    /// `outcodes`, while its positions are at hand; which are outside. When
    /// all are outside one plane the vertices are not lit: nothing of the
    /// run is drawn.
    fn process_vertices(&self, vertices: &[SubmittedVertex], processed: &mut Vec<ClipVertex>, outcodes: &mut [u32]) -> Outside {
        let xf = self.draw_transform();
        let coords = crate::texture::texturing::CoordSetup::for_draw(self, &xf);
        let fog_from_coord = self.fog.source == crate::fog::FogSource::FogCoord;
        let planes = crate::clip::ClipPlanes { user: self.enabled_clip_planes() };
        // Every field is overwritten in place: a ClipVertex built on the
        // stack and moved in (or a zero one cloned in) costs a 192-byte
        // memcpy call a vertex, a third of the time of a draw whose vertices
        // are all clipped away. The array only grows here.
        if processed.len() < vertices.len() {
            processed.resize(vertices.len(), ClipVertex::ZERO);
        }
        processed.truncate(vertices.len());
        let eye = self.lighting_enabled()
            || self.enabled.contains(Capability::Fog)
            || !planes.user.is_empty()
            || coords.is_some()
            || self.raster.point_attenuation != [1.0, 0.0, 0.0];
        let outside = transform_vertices(&xf, coords.as_ref(), fog_from_coord, eye, &planes, vertices, processed, outcodes);
        if outside != Outside::All {
            self.shade_vertices(&xf, vertices, processed);
        }
        outside
    }

    /// The f32 matrices of the next draw: the last draw's while the
    /// matrices are the same ones (tori_8lights: 48 draws a modelview),
    /// else made anew (~530 instructions: f64 products and the inverse).
    fn draw_transform(&self) -> VertexTransform {
        let ids = VertexTransform::ids(self);
        match self.draw_transform.get() {
            Some((kept, xf)) if kept == ids => xf,
            _ => {
                let xf = VertexTransform::new(self);
                self.draw_transform.set(Some((ids, xf)));
                xf
            }
        }
    }

    /// The per-fragment operations of the next draw.
    pub fn fragment_ops(&self) -> FragmentOps {
        crate::fragment::FragmentOps::for_draw(self)
    }

    /// The rectangle fragments may be written in: the framebuffer, cut by the scissor box.
    pub fn fragment_bounds(&self) -> Rect {
        let Some(fb) = self.framebuffer.shape() else {
            return Rect { x: 0, y: 0, width: 0, height: 0 };
        };
        let full = fb.bounds();
        if !self.enabled.contains(Capability::ScissorTest) {
            return full;
        }
        intersect(full, self.fragment.scissor)
    }
}

/// Which vertices of a run are outside the clip volume.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
enum Outside {
    None,
    Some,
    /// Every vertex is outside one same plane (or has no position): so is
    /// every primitive made of them, and the run draws nothing (Mesa's
    /// trivial reject of a whole vertex buffer).
    All,
}

/// The transform loop of `Context::process_vertices`: positions, fog
/// coordinate, texture coordinates and outcode of each vertex; which are
/// outside. Functions of their own, one without texture
/// coordinates: inlined into the draw, or with the texture coordinates'
/// code in it, the loop kept its matrices and counters on the stack.
/// `eye`: some stage of the draw reads eye coordinates (lighting, fog,
/// user clip planes, texture-coordinate generation, point attenuation);
/// without, they are not computed (zero) — the clip coordinates come from
/// the combined matrix either way.
fn transform_vertices(
    xf: &VertexTransform,
    coords: Option<&crate::texture::texturing::CoordSetup>,
    fog_from_coord: bool,
    eye: bool,
    planes: &crate::clip::ClipPlanes,
    vertices: &[SubmittedVertex],
    processed: &mut [ClipVertex],
    outcodes: &mut [u32],
) -> Outside {
    match (coords, eye) {
        (None, false) => transform_loop::<false, false>(xf, None, fog_from_coord, planes, vertices, processed, outcodes),
        (None, true) => transform_loop::<false, true>(xf, None, fog_from_coord, planes, vertices, processed, outcodes),
        (Some(_), _) => transform_loop::<true, true>(xf, coords, fog_from_coord, planes, vertices, processed, outcodes),
    }
}

#[inline(never)]
fn transform_loop<const TEX: bool, const EYE: bool>(
    xf: &VertexTransform,
    coords: Option<&crate::texture::texturing::CoordSetup>,
    fog_from_coord: bool,
    planes: &crate::clip::ClipPlanes,
    vertices: &[SubmittedVertex],
    processed: &mut [ClipVertex],
    outcodes: &mut [u32],
) -> Outside {
    let (mut any_outside, mut all_outside) = (0, !0);
    for ((v, out), code) in vertices.iter().zip(processed.iter_mut()).zip(outcodes.iter_mut()) {
        let eye = if EYE { xf.eye(v.position) } else { Vec4::ZERO };
        // The colours before the fog coordinate are all written by
        // `shade_vertices`; the rest is zero unless written below.
        out.attrs[attr::FOG..].fill(0.0);
        out.clip = xf.clip(v.position);
        out.eye = eye;
        out.edge_flag = v.attribs.edge_flag;
        out.attrs[attr::FOG] = if fog_from_coord { v.attribs.fog_coord } else { eye.z.abs() };
        if let (true, Some(coords)) = (TEX, coords) {
            coords.apply(xf, v, eye, out);
        }
        *code = planes.checked_outcode(out);
        any_outside |= *code;
        all_outside &= *code;
    }
    match (any_outside, all_outside) {
        (0, _) => Outside::None,
        (_, 0) => Outside::Some,
        _ => Outside::All,
    }
}

/// Most vertices one pass through the pipeline takes: longer draws (a long
/// glBegin/glEnd, display list or array draw) go through in runs of this
/// many, so a run's transformed and projected vertices stay in the cache
/// (the 393 216-vertex tiny-triangles frame spent a third of its time in page
/// faults and copies of whole-draw buffers). A multiple of 2, 3 and 4.
/// Mesa splits long draws too (its vertex buffer wraps); like it, the quad
/// diagonal (`primitive::QuadDiagonal`) is then chosen per run.
const RUN_VERTICES: usize = 1020;

/// Set-up vertices that wait for an idle raster worker: about one run, so
/// the worker starts soon after the first draws of a frame and reads lists
/// still in the cache; while it is busy, batches keep growing, so handing
/// them over (a channel message, a thread wake-up) costs little. Measured
/// against 2048, 4096 and 16 384 (minimum of 5 × 10 frames, noisy machine):
/// sphere_1light 2.41 against 2.57–3.08 ms, tori_8lights 14.4 against
/// 15.0–20.3, textured_lit_mipmap 13.2 against 13.6–17.7, tiny_triangles and
/// overdraw_smooth within the noise.
const DISPATCH_VERTICES: usize = 1024;

/// Triangle lists kept for reuse: enough for the largest pending batch
/// (`bands::MAX_PENDING_VERTICES` / `RUN_VERTICES` = 128 runs).
const MAX_SPARE_LISTS: usize = 128;

/// How many vertices consecutive runs of a draw of `mode` share, or `None`
/// when the mode is drawn whole (fans, polygons and line strips and loops,
/// whose primitives or stipple counter depend on vertices far back).
/// Strips share their last two vertices and every run starts at an even
/// vertex, so each triangle keeps its winding.
fn run_split(mode: PrimitiveMode) -> Option<usize> {
    match mode {
        PrimitiveMode::Points | PrimitiveMode::Lines | PrimitiveMode::Triangles | PrimitiveMode::Quads => Some(0),
        PrimitiveMode::TriangleStrip | PrimitiveMode::QuadStrip => Some(2),
        PrimitiveMode::LineStrip | PrimitiveMode::LineLoop | PrimitiveMode::TriangleFan | PrimitiveMode::Polygon => None,
    }
}

/// The intersection of two rectangles (empty ones have zero size).
pub fn intersect(a: Rect, b: Rect) -> Rect {
    let x0 = a.x.max(b.x);
    let y0 = a.y.max(b.y);
    let x1 = (a.x as i64 + a.width as i64).min(b.x as i64 + b.width as i64);
    let y1 = (a.y as i64 + a.height as i64).min(b.y as i64 + b.height as i64);
    Rect { x: x0, y: y0, width: (x1 - x0 as i64).max(0) as i32, height: (y1 - y0 as i64).max(0) as i32 }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::Visual;
    use crate::framebuffer::ColorFormat;

    /// The kept f32 matrices (`Context::draw_transform`) are the ones made
    /// anew after every kind of matrix change: each stack and texture unit,
    /// loads, products, pushes and pops, and a pop back to a matrix kept
    /// from before.
    #[test]
    fn kept_draw_transform_follows_every_matrix_change() {
        use crate::enums::MatrixMode;
        use glam::{DMat4, DVec3};
        let mut c = Context::new(Visual { format: ColorFormat::Rgba, depth_bits: 24, stencil_bits: 8, accum_bits: 0 });
        let check = |c: &Context, what: &str| {
            let (kept, fresh) = (c.draw_transform(), VertexTransform::new(c));
            assert_eq!(kept.modelview, fresh.modelview, "{what}");
            assert_eq!(kept.modelview_projection, fresh.modelview_projection, "{what}");
            assert_eq!(kept.normal, fresh.normal, "{what}");
            assert_eq!(kept.texture, fresh.texture, "{what}");
        };
        check(&c, "initial");
        let edits: [(&str, fn(&mut Context) -> GlResult); 9] = [
            ("translate", |c| c.translate(DVec3::new(1.0, 2.0, 3.0))),
            ("rotate", |c| c.rotate(30.0, DVec3::new(0.0, 1.0, 0.0))),
            ("scale", |c| c.scale(DVec3::new(2.0, 0.5, 1.0))),
            ("load", |c| c.load_matrix(DMat4::from_scale(DVec3::splat(3.0)))),
            ("mult", |c| c.mult_matrix(DMat4::from_translation(DVec3::X))),
            ("frustum", |c| c.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0)),
            ("ortho", |c| c.ortho(-2.0, 2.0, -1.0, 1.0, -1.0, 1.0)),
            ("push and change", |c| c.push_matrix().and_then(|_| c.translate(DVec3::Y))),
            ("pop", |c| c.pop_matrix()),
        ];
        for mode in [MatrixMode::Modelview, MatrixMode::Projection, MatrixMode::Texture] {
            for unit in [0, 2] {
                c.active_texture(crate::consts::GL_TEXTURE0 + unit).unwrap();
                c.matrix_mode(mode).unwrap();
                for (what, edit) in edits {
                    edit(&mut c).unwrap();
                    check(&c, &format!("{mode:?} unit {unit}: {what}"));
                }
                c.load_identity().unwrap();
                check(&c, &format!("{mode:?} unit {unit}: identity"));
            }
        }
    }

    /// A run is `All` outside only when every vertex is outside one same
    /// plane (then no primitive of it can show), lit or not.
    #[test]
    fn runs_outside_one_plane_are_rejected_whole() {
        let mut c = Context::new(Visual { format: ColorFormat::Rgba, depth_bits: 24, stencil_bits: 8, accum_bits: 0 });
        let at = |x: f32, y: f32| SubmittedVertex { position: Vec4::new(x, y, 0.0, 1.0), attribs: c.current };
        let right = [at(2.0, 0.0), at(3.0, 0.5), at(2.5, -0.5)];
        let right_and_left = [at(2.0, 0.0), at(-3.0, 0.5), at(2.5, -0.5)];
        let one_inside = [at(2.0, 0.0), at(0.0, 0.5), at(2.5, -0.5)];
        let inside = [at(0.0, 0.0), at(0.5, 0.5), at(-0.5, 0.0)];
        let no_position = [at(f32::NAN, 0.0), at(2.0, f32::INFINITY)];
        let cases: [(&[SubmittedVertex], Outside); 5] = [
            (&right, Outside::All),
            // Outside the right and the left plane: a triangle of them crosses the view.
            (&right_and_left, Outside::Some),
            (&one_inside, Outside::Some),
            (&inside, Outside::None),
            (&no_position, Outside::All),
        ];
        for lighting in [false, true] {
            c.set_capability(Capability::Lighting, lighting).unwrap();
            for (vertices, expected) in cases {
                let (mut processed, mut outcodes) = (Vec::new(), vec![0; vertices.len()]);
                assert_eq!(c.process_vertices(vertices, &mut processed, &mut outcodes), expected, "{vertices:?}");
            }
        }
    }
}
