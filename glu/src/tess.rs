//! Polygon tessellation (gluNewTess … gluTessEndPolygon): contours of 3D
//! vertices with the caller's data pointers come in; triangles (or boundary
//! loops) go out through the caller's callbacks, as vertex data pointers.
//!
//! The stages, in order:
//! 1. the GLU state machine ([`Tess`]): out-of-order calls are repaired the
//!    way SGI's libGLU repairs them, reporting MISSING_BEGIN_POLYGON etc.
//!    (an abandoned polygon is dropped); coordinates beyond ±[`MAX_COORD`]
//!    (infinities too) are clamped and reported as COORD_TOO_LARGE, as SGI
//!    does; a NaN coordinate is reported the same way and the vertex is
//!    dropped (SGI has no defined behaviour there). Bad property values give
//!    GLU_INVALID_VALUE and change nothing — also for a whole number that is
//!    no winding rule, which SGI ignores while turning BOUNDARY_ONLY on, and
//!    for a NaN tolerance, which SGI stores. A normal with NaN or infinity in
//!    it counts as (0, 0, 0): computed.
//! 2. SGI's fast path (`fan_path`): one contour of at most 100 vertices
//!    (no edge-flag callback) whose fan triangles from the first vertex all
//!    have one orientation goes out as one GL_TRIANGLE_FAN (GL_TRIANGLES for
//!    three vertices, GL_LINE_LOOP for boundaries), in the given order or
//!    v0, vn-1 … v1, and only if the winding rule accepts its sign — exactly
//!    SGI's calls (glu/tests/sgi_compare.rs), so smooth-coloured convex
//!    polygons render as they do over SGI's GLU. Like SGI, a contour whose
//!    fan agrees in orientation but overlaps itself is drawn as that fan.
//! 3. otherwise the general path (`general_path`): projection onto the
//!    plane (dropping the normal's largest axis; with a computed normal the
//!    sign makes the contours' total area positive, as SGI orients it),
//!    merging of points at equal positions (COMBINE is offered the pair,
//!    need not answer), splitting of edges at crossings (new points through
//!    COMBINE; no answer means NEED_COMBINE_CALLBACK and no output) and at
//!    vertices on them, winding numbers of the faces, the edges between
//!    inside and outside traced into loops with the inside on the left,
//!    holes bridged into their outer loops, ear clipping. The output is one
//!    GL_TRIANGLES primitive (edge flags, when asked, only where they change,
//!    as SGI) or one GL_LINE_LOOP per loop. The triangles are not SGI's (SGI
//!    makes fans and strips of monotone pieces) but cover the same region;
//!    tests/tess_region.rs checks the region, not the triangles, and
//!    tests/sgi_compare.rs samples it against SGI's for random polygons.
//!
//! Rounding: points a crossing makes within a 1e-10 part of the extent of
//! an existing point are that point, and a point that close to an edge is on
//! it; otherwise three concurrent lines leave tiny edges that cross in
//! inconsistent ways. Ear tests use the same margin.
//!
//! Costs: crossings are found pairwise with a sort-and-sweep on the s
//! extent; winding numbers walk the faces once and cast one O(n) ray per
//! connected piece; ear clipping is O(n²) per face. Measured (release, on
//! the shared 2-core machine, so noisy): a 10 000-vertex contour 0.3–0.6 s,
//! 3000 vertices with a hole 20–60 ms, 2000 with 100 holes 0.2 s, the star
//! polygon {501/250} (125 000 crossings) 3 s (when winding numbers came from
//! one ray per edge it took 235 s). Output grows with the crossings (n² for
//! such stars), memory too. Every loop is bounded by a count: no input may
//! panic or loop forever.

#![forbid(unsafe_code)]

use std::collections::HashMap;

pub const BEGIN: u32 = 100100;
pub const VERTEX: u32 = 100101;
pub const END: u32 = 100102;
pub const ERROR: u32 = 100103;
pub const EDGE_FLAG: u32 = 100104;
pub const COMBINE: u32 = 100105;
pub const BEGIN_DATA: u32 = 100106;
pub const VERTEX_DATA: u32 = 100107;
pub const END_DATA: u32 = 100108;
pub const ERROR_DATA: u32 = 100109;
pub const EDGE_FLAG_DATA: u32 = 100110;
pub const COMBINE_DATA: u32 = 100111;

pub const WINDING_RULE: u32 = 100140;
pub const BOUNDARY_ONLY: u32 = 100141;
pub const TOLERANCE: u32 = 100142;

pub const WINDING_ODD: u32 = 100130;
pub const WINDING_NONZERO: u32 = 100131;
pub const WINDING_POSITIVE: u32 = 100132;
pub const WINDING_NEGATIVE: u32 = 100133;
pub const WINDING_ABS_GEQ_TWO: u32 = 100134;

pub const MISSING_BEGIN_POLYGON: u32 = 100151;
pub const MISSING_BEGIN_CONTOUR: u32 = 100152;
pub const MISSING_END_POLYGON: u32 = 100153;
pub const MISSING_END_CONTOUR: u32 = 100154;
pub const COORD_TOO_LARGE: u32 = 100155;
pub const NEED_COMBINE_CALLBACK: u32 = 100156;
pub const INVALID_ENUM: u32 = 100900;
pub const INVALID_VALUE: u32 = 100901;

pub const MAX_COORD: f64 = 1.0e150;

pub const GL_LINE_LOOP: u32 = 0x0002;
pub const GL_TRIANGLES: u32 = 0x0004;
pub const GL_TRIANGLE_FAN: u32 = 0x0006;

/// SGI's vertex cache: a single contour up to this size may take the fan path.
const FAN_PATH_MAX: usize = 100;
/// Rounds of edge splitting: crossings of the pieces made by rounding are
/// looked for again, a bounded number of times.
const SPLIT_ROUNDS: usize = 4;

/// Where the tessellator's output goes. `poly` is the data pointer given to
/// gluTessBeginPolygon (for the _DATA callbacks), as an integer.
pub trait Callbacks {
    fn begin(&mut self, mode: u32, poly: usize);
    fn vertex(&mut self, data: usize, poly: usize);
    fn end(&mut self, poly: usize);
    fn edge_flag(&mut self, boundary: bool, poly: usize);
    fn error(&mut self, code: u32, poly: usize);
    /// A new vertex at `coords` mixing `data` with `weights`; 0 (NULL) means
    /// the caller made none.
    fn combine(&mut self, coords: [f64; 3], data: [usize; 4], weights: [f32; 4], poly: usize) -> usize;
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Winding {
    Odd,
    NonZero,
    Positive,
    Negative,
    AbsGeqTwo,
}

impl Winding {
    pub fn from_enum(e: u32) -> Option<Winding> {
        Some(match e {
            WINDING_ODD => Winding::Odd,
            WINDING_NONZERO => Winding::NonZero,
            WINDING_POSITIVE => Winding::Positive,
            WINDING_NEGATIVE => Winding::Negative,
            WINDING_ABS_GEQ_TWO => Winding::AbsGeqTwo,
            _ => return None,
        })
    }
    pub fn to_enum(self) -> u32 {
        match self {
            Winding::Odd => WINDING_ODD,
            Winding::NonZero => WINDING_NONZERO,
            Winding::Positive => WINDING_POSITIVE,
            Winding::Negative => WINDING_NEGATIVE,
            Winding::AbsGeqTwo => WINDING_ABS_GEQ_TWO,
        }
    }
    pub fn inside(self, w: i64) -> bool {
        match self {
            Winding::Odd => w % 2 != 0,
            Winding::NonZero => w != 0,
            Winding::Positive => w > 0,
            Winding::Negative => w < 0,
            Winding::AbsGeqTwo => w.abs() >= 2,
        }
    }
}

#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Debug)]
enum State {
    Dormant,
    InPolygon,
    InContour,
}

#[derive(Clone, Copy, Debug)]
pub struct Vertex {
    pub coords: [f64; 3],
    pub data: usize,
}

/// Errors to report, each with the polygon data current when it arose; the
/// C layer delivers them after it has let go of the tessellator, so a
/// callback may call GLU again.
pub type Errors = Vec<(u32, usize)>;

/// The GLU tessellator object: properties and the polygon being collected.
pub struct Tess {
    state: State,
    pub normal: [f64; 3],
    pub winding: Winding,
    pub boundary_only: bool,
    pub tolerance: f64,
    /// Whether an edge-flag callback is set (SGI then emits separate
    /// triangles and never takes the fan path).
    pub flag_boundary: bool,
    polygon_data: usize,
    contours: Vec<Vec<Vertex>>,
}

impl Default for Tess {
    fn default() -> Self {
        Tess {
            state: State::Dormant,
            normal: [0.0; 3],
            winding: Winding::Odd,
            boundary_only: false,
            tolerance: 0.0,
            flag_boundary: false,
            polygon_data: 0,
            contours: Vec::new(),
        }
    }
}

/// One polygon ready to be tessellated, detached from its [`Tess`].
pub struct Job {
    pub contours: Vec<Vec<Vertex>>,
    pub normal: [f64; 3],
    pub winding: Winding,
    pub boundary_only: bool,
    pub flag_boundary: bool,
    pub poly: usize,
}

impl Tess {
    pub fn polygon_data(&self) -> usize {
        self.polygon_data
    }

    /// Steps to `target` one level at a time, repairing what is missing
    /// (SGI's order of errors; an unfinished polygon is dropped, not drawn).
    fn require(&mut self, target: State, errors: &mut Errors) {
        let mut steps = 0;
        while self.state != target && steps < 4 {
            steps += 1;
            let poly = self.polygon_data;
            match (self.state < target, self.state) {
                (true, State::Dormant) => {
                    errors.push((MISSING_BEGIN_POLYGON, poly));
                    self.start_polygon(0);
                }
                (true, _) => {
                    errors.push((MISSING_BEGIN_CONTOUR, poly));
                    self.start_contour();
                }
                (false, State::InContour) => {
                    errors.push((MISSING_END_CONTOUR, poly));
                    self.state = State::InPolygon;
                }
                (false, _) => {
                    errors.push((MISSING_END_POLYGON, poly));
                    self.contours.clear();
                    self.state = State::Dormant;
                }
            }
        }
    }

    fn start_polygon(&mut self, data: usize) {
        self.state = State::InPolygon;
        self.polygon_data = data;
        self.contours.clear();
    }

    fn start_contour(&mut self) {
        self.state = State::InContour;
        self.contours.push(Vec::new());
    }

    pub fn begin_polygon(&mut self, data: usize, errors: &mut Errors) {
        self.require(State::Dormant, errors);
        self.start_polygon(data);
    }

    pub fn begin_contour(&mut self, errors: &mut Errors) {
        self.require(State::InPolygon, errors);
        self.start_contour();
    }

    pub fn vertex(&mut self, coords: [f64; 3], data: usize, errors: &mut Errors) {
        self.require(State::InContour, errors);
        let mut clamped = coords;
        let mut bad = false;
        for c in &mut clamped {
            if c.is_nan() {
                bad = true;
            } else if c.abs() > MAX_COORD {
                *c = c.clamp(-MAX_COORD, MAX_COORD);
                bad = true;
            }
        }
        if bad {
            errors.push((COORD_TOO_LARGE, self.polygon_data));
        }
        if clamped.iter().any(|c| c.is_nan()) {
            return;
        }
        if let Some(c) = self.contours.last_mut() {
            c.push(Vertex { coords: clamped, data });
        }
    }

    pub fn end_contour(&mut self, errors: &mut Errors) {
        self.require(State::InContour, errors);
        self.state = State::InPolygon;
    }

    /// Ends the polygon; the returned job is run with [`Job::run`].
    pub fn end_polygon(&mut self, errors: &mut Errors) -> Job {
        self.require(State::InPolygon, errors);
        self.state = State::Dormant;
        // A normal with NaN or infinity in it is no direction: computed instead.
        let normal = if self.normal.iter().all(|c| c.is_finite()) { self.normal } else { [0.0; 3] };
        let job = Job {
            contours: std::mem::take(&mut self.contours),
            normal,
            winding: self.winding,
            boundary_only: self.boundary_only,
            flag_boundary: self.flag_boundary,
            poly: self.polygon_data,
        };
        self.polygon_data = 0;
        job
    }

    /// gluDeleteTess ends what is open first, with SGI's errors.
    pub fn delete(&mut self, errors: &mut Errors) {
        self.require(State::Dormant, errors);
    }

    pub fn set_property(&mut self, which: u32, value: f64, errors: &mut Errors) {
        let poly = self.polygon_data;
        match which {
            TOLERANCE if (0.0..=1.0).contains(&value) => self.tolerance = value,
            TOLERANCE => errors.push((INVALID_VALUE, poly)),
            WINDING_RULE => {
                let rule = (value == value.trunc() && value.abs() < 1e10).then(|| Winding::from_enum(value as u32)).flatten();
                match rule {
                    Some(w) => self.winding = w,
                    None => errors.push((INVALID_VALUE, poly)),
                }
            }
            BOUNDARY_ONLY => self.boundary_only = value != 0.0,
            _ => errors.push((INVALID_ENUM, poly)),
        }
    }

    pub fn get_property(&self, which: u32, errors: &mut Errors) -> f64 {
        match which {
            TOLERANCE => self.tolerance,
            WINDING_RULE => self.winding.to_enum() as f64,
            BOUNDARY_ONLY => self.boundary_only as u8 as f64,
            _ => {
                errors.push((INVALID_ENUM, self.polygon_data));
                0.0
            }
        }
    }
}

impl Job {
    pub fn run(&self, cb: &mut dyn Callbacks) {
        let nonempty: Vec<&Vec<Vertex>> = self.contours.iter().filter(|c| !c.is_empty()).collect();
        if !self.flag_boundary && nonempty.len() <= 1 {
            let single: &[Vertex] = nonempty.first().map_or(&[], |c| c.as_slice());
            if single.len() <= FAN_PATH_MAX && fan_path(self, single, cb) {
                return;
            }
        }
        general_path(self, cb);
    }
}

// ---- the fan path -------------------------------------------------------

/// SGI's sum-of-triangles normal of the fan from v0 (`check` false), or the
/// orientation of every fan triangle against `norm` (`check` true): 1, -1,
/// 0 when all are degenerate, 2 when they disagree.
fn fan_normal(v: &[Vertex], norm: &mut [f64; 3], check: bool) -> i32 {
    if !check {
        *norm = [0.0; 3];
    }
    let v0 = v[0].coords;
    let d = |i: usize| [v[i].coords[0] - v0[0], v[i].coords[1] - v0[1], v[i].coords[2] - v0[2]];
    let mut c = d(1);
    let mut sign = 0;
    for i in 2..v.len() {
        let p = c;
        c = d(i);
        let n = [p[1] * c[2] - p[2] * c[1], p[2] * c[0] - p[0] * c[2], p[0] * c[1] - p[1] * c[0]];
        let dot = n[0] * norm[0] + n[1] * norm[1] + n[2] * norm[2];
        if !check {
            // Back-facing triangles count reversed, so a self-intersecting
            // contour still gets a usable normal.
            let k = if dot >= 0.0 { 1.0 } else { -1.0 };
            for j in 0..3 {
                norm[j] += k * n[j];
            }
        } else if dot != 0.0 {
            let s = if dot > 0.0 { 1 } else { -1 };
            if sign == -s {
                return 2;
            }
            sign = s;
        }
    }
    sign
}

/// Emits a single contour as SGI's fan, or returns false when the fan's
/// triangles disagree in orientation (the general path then runs).
fn fan_path(job: &Job, v: &[Vertex], cb: &mut dyn Callbacks) -> bool {
    if v.len() < 3 {
        return true;
    }
    let mut norm = job.normal;
    if norm == [0.0; 3] {
        fan_normal(v, &mut norm, false);
    }
    let sign = match fan_normal(v, &mut norm, true) {
        2 => return false,
        0 => return true,
        s => s,
    };
    let accepted = match job.winding {
        Winding::Odd | Winding::NonZero => true,
        Winding::Positive => sign > 0,
        Winding::Negative => sign < 0,
        Winding::AbsGeqTwo => false,
    };
    if !accepted {
        return true;
    }
    let mode = if job.boundary_only {
        GL_LINE_LOOP
    } else if v.len() > 3 {
        GL_TRIANGLE_FAN
    } else {
        GL_TRIANGLES
    };
    cb.begin(mode, job.poly);
    cb.vertex(v[0].data, job.poly);
    if sign > 0 {
        v[1..].iter().for_each(|x| cb.vertex(x.data, job.poly));
    } else {
        v[1..].iter().rev().for_each(|x| cb.vertex(x.data, job.poly));
    }
    cb.end(job.poly);
    true
}

// ---- the general path: projection -----------------------------------------

/// A vertex of the plane graph: projected position, 3D position, data.
#[derive(Clone, Copy, Debug)]
struct Pt {
    s: f64,
    t: f64,
    coords: [f64; 3],
    data: usize,
}

fn long_axis(n: [f64; 3]) -> usize {
    let mut i = 0;
    if n[1].abs() > n[0].abs() {
        i = 1;
    }
    if n[2].abs() > n[i].abs() {
        i = 2;
    }
    i
}

/// A plane normal for the vertices (sign arbitrary): the two extreme
/// vertices along the widest axis and the vertex farthest from their line.
fn computed_normal(v: &[Vertex]) -> [f64; 3] {
    let (mut lo, mut hi) = ([0usize; 3], [0usize; 3]);
    for (k, x) in v.iter().enumerate() {
        for i in 0..3 {
            if x.coords[i] < v[lo[i]].coords[i] {
                lo[i] = k;
            }
            if x.coords[i] > v[hi[i]].coords[i] {
                hi[i] = k;
            }
        }
    }
    let ext = |i: usize| v[hi[i]].coords[i] - v[lo[i]].coords[i];
    let mut i = 0;
    if ext(1) > ext(0) {
        i = 1;
    }
    if ext(2) > ext(i) {
        i = 2;
    }
    if ext(i).is_nan() || ext(i) <= 0.0 {
        return [0.0, 0.0, 1.0];
    }
    let (a, b) = (v[lo[i]].coords, v[hi[i]].coords);
    let d1 = [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let mut best = [0.0; 3];
    let mut best_len = 0.0;
    for x in v {
        let d2 = [x.coords[0] - b[0], x.coords[1] - b[1], x.coords[2] - b[2]];
        let n = [d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]];
        let len = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
        if len > best_len {
            best_len = len;
            best = n;
        }
    }
    if best_len > 0.0 {
        best
    } else {
        // Collinear: any normal across the line does.
        let mut n = [0.0; 3];
        let short = if d1[0].abs() <= d1[1].abs() && d1[0].abs() <= d1[2].abs() {
            0
        } else if d1[1].abs() <= d1[2].abs() {
            1
        } else {
            2
        };
        n[short] = 1.0;
        n
    }
}

fn orient(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> f64 {
    (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
}

/// Twice the signed area of a loop of points (positive counter-clockwise).
fn loop_area(p: &[Pt], ids: impl Iterator<Item = usize> + Clone) -> f64 {
    let first = ids.clone().next();
    let mut area = 0.0;
    let mut prev = None;
    for i in ids.chain(first) {
        if let Some(j) = prev {
            let (a, b): (&Pt, &Pt) = (&p[j], &p[i]);
            area += (a.s - b.s) * (a.t + b.t);
        }
        prev = Some(i);
    }
    area
}

// ---- the general path -------------------------------------------------------

struct Graph<'a> {
    pts: Vec<Pt>,
    /// Directed contour edges (with repeats).
    edges: Vec<(usize, usize)>,
    /// Exact positions of the points, to reuse a point that already exists.
    at: HashMap<(u64, u64), usize>,
    cb: &'a mut dyn Callbacks,
    poly: usize,
    /// The projection: s is coordinate `axis + 1`, t is `tsign` times
    /// coordinate `axis + 2` (mod 3).
    axis: usize,
    tsign: f64,
    /// Points closer than this (a 1e-10 part of the extent) are one point
    /// when a crossing makes them, and a point this close to an edge is on
    /// it: rounding would otherwise leave tiny edges that three concurrent
    /// lines cross in inconsistent ways.
    eps: f64,
    /// The points by cells of size `eps`, from `origin`.
    grid: HashMap<(i64, i64), Vec<usize>>,
    origin: (f64, f64),
}

fn key(s: f64, t: f64) -> (u64, u64) {
    // +0.0 turns -0.0 into 0.0: equal positions, one key.
    ((s + 0.0).to_bits(), (t + 0.0).to_bits())
}

fn general_path(job: &Job, cb: &mut dyn Callbacks) {
    let all: Vec<Vertex> = job.contours.iter().flatten().copied().collect();
    if all.is_empty() {
        return;
    }
    let user = job.normal;
    let computed = user == [0.0; 3];
    let norm = if computed { computed_normal(&all) } else { user };
    let i = long_axis(norm);
    let flip = if norm[i] > 0.0 { 1.0 } else { -1.0 };
    let project = |v: &Vertex| Pt { s: v.coords[(i + 1) % 3], t: flip * v.coords[(i + 2) % 3], coords: v.coords, data: v.data };
    let mut pts: Vec<Pt> = all.iter().map(project).collect();
    let mut edges = Vec::new();
    let mut start = 0;
    for c in &job.contours {
        let n = c.len();
        if n >= 2 {
            for k in 0..n {
                edges.push((start + k, start + (k + 1) % n));
            }
        }
        start += n;
    }
    let mut tsign = flip;
    if computed {
        let area: f64 = edges.iter().map(|&(a, b)| (pts[a].s - pts[b].s) * (pts[a].t + pts[b].t)).sum();
        if area < 0.0 {
            pts.iter_mut().for_each(|p| p.t = -p.t);
            tsign = -flip;
        }
    }
    let (mut lo, mut hi) = ((f64::MAX, f64::MAX), (f64::MIN, f64::MIN));
    for p in &pts {
        lo = (lo.0.min(p.s), lo.1.min(p.t));
        hi = (hi.0.max(p.s), hi.1.max(p.t));
    }
    let eps = 1e-10 * (hi.0 - lo.0).max(hi.1 - lo.1);
    let mut g = Graph {
        pts: Vec::new(),
        edges: Vec::new(),
        at: HashMap::new(),
        cb,
        poly: job.poly,
        axis: i,
        tsign,
        eps,
        grid: HashMap::new(),
        origin: lo,
    };
    g.merge_coincident(pts, edges);
    if !g.split_edges() {
        g.cb.error(NEED_COMBINE_CALLBACK, g.poly);
        return;
    }
    let boundary = g.boundary_edges(job.winding);
    let loops = trace_loops(&g.pts, &boundary);
    if job.boundary_only {
        for l in &loops {
            g.cb.begin(GL_LINE_LOOP, g.poly);
            l.iter().for_each(|&v| g.cb.vertex(g.pts[v].data, g.poly));
            g.cb.end(g.poly);
        }
        return;
    }
    let triangles = triangulate(&g.pts, &loops, g.eps);
    if triangles.is_empty() {
        return;
    }
    g.cb.begin(GL_TRIANGLES, g.poly);
    let mut state = None;
    for tri in &triangles {
        for &(v, edge) in tri {
            if job.flag_boundary && state != Some(edge) {
                state = Some(edge);
                g.cb.edge_flag(edge, g.poly);
            }
            g.cb.vertex(g.pts[v].data, g.poly);
        }
    }
    g.cb.end(g.poly);
}

impl Graph<'_> {
    /// Makes one point of each set of points at the same projected position
    /// (COMBINE is offered the pair, SGI's way, but need not answer).
    fn merge_coincident(&mut self, pts: Vec<Pt>, edges: Vec<(usize, usize)>) {
        let mut map = vec![0; pts.len()];
        for (k, p) in pts.iter().enumerate() {
            match self.at.get(&key(p.s, p.t)) {
                Some(&j) => {
                    map[k] = j;
                    let rep = self.pts[j];
                    let d = self.cb.combine(rep.coords, [rep.data, p.data, 0, 0], [0.5, 0.5, 0.0, 0.0], self.poly);
                    if d != 0 {
                        self.pts[j].data = d;
                    }
                }
                None => {
                    map[k] = self.pts.len();
                    self.at.insert(key(p.s, p.t), self.pts.len());
                    self.add(*p);
                }
            }
        }
        self.edges = edges.into_iter().map(|(a, b)| (map[a], map[b])).filter(|(a, b)| a != b).collect();
    }

    fn cell(&self, s: f64, t: f64) -> (i64, i64) {
        if self.eps > 0.0 {
            (((s - self.origin.0) / self.eps) as i64, ((t - self.origin.1) / self.eps) as i64)
        } else {
            (0, 0)
        }
    }

    fn add(&mut self, p: Pt) -> usize {
        let id = self.pts.len();
        let c = self.cell(p.s, p.t);
        self.grid.entry(c).or_default().push(id);
        self.pts.push(p);
        id
    }

    /// The nearest point within `eps` of (s, t), if any.
    fn near(&self, s: f64, t: f64) -> Option<usize> {
        let (cx, cy) = self.cell(s, t);
        let mut best = None;
        for dx in -1..=1 {
            for dy in -1..=1 {
                for &j in self.grid.get(&(cx.saturating_add(dx), cy.saturating_add(dy))).into_iter().flatten() {
                    let d = (self.pts[j].s - s).abs().max((self.pts[j].t - t).abs());
                    if d <= self.eps && best.is_none_or(|(bd, _)| d < bd) {
                        best = Some((d, j));
                    }
                }
            }
        }
        best.map(|b| b.1)
    }

    fn st(&self, v: usize) -> (f64, f64) {
        (self.pts[v].s, self.pts[v].t)
    }

    /// Splits edges where they cross (new points through COMBINE) and where
    /// a vertex lies on them. False when a crossing needed a new vertex and
    /// COMBINE gave none.
    fn split_edges(&mut self) -> bool {
        for _ in 0..SPLIT_ROUNDS {
            let mut splits: Vec<Vec<(f64, usize)>> = vec![Vec::new(); self.edges.len()];
            let mut order: Vec<usize> = (0..self.edges.len()).collect();
            let smin = |g: &Self, e: usize| g.pts[g.edges[e].0].s.min(g.pts[g.edges[e].1].s);
            order.sort_by(|&x, &y| smin(self, x).total_cmp(&smin(self, y)));
            let mut any = false;
            for (oi, &e) in order.iter().enumerate() {
                let (a, b) = self.edges[e];
                let (pa, pb) = (self.st(a), self.st(b));
                let smax = pa.0.max(pb.0);
                let (tlo, thi) = (pa.1.min(pb.1), pa.1.max(pb.1));
                for &f in &order[oi + 1..] {
                    // Boxes widened by eps: a vertex that close to an edge is on it.
                    if smin(self, f) > smax + self.eps {
                        break;
                    }
                    let (c, d) = self.edges[f];
                    let (pc, pd) = (self.st(c), self.st(d));
                    if pc.1.max(pd.1) < tlo - self.eps || pc.1.min(pd.1) > thi + self.eps {
                        continue;
                    }
                    // Vertices lying inside the other edge.
                    for (v, pv, (x, y), edge) in [(c, pc, (a, b), e), (d, pd, (a, b), e), (a, pa, (c, d), f), (b, pb, (c, d), f)] {
                        if v == x || v == y {
                            continue;
                        }
                        let (px, py) = (self.st(x), self.st(y));
                        let len = (py.0 - px.0).abs().max((py.1 - px.1).abs());
                        if orient(px, py, pv).abs() <= self.eps * len {
                            if let Some(u) = param_on(px, py, pv) {
                                if u * len > self.eps && (1.0 - u) * len > self.eps {
                                    splits[edge].push((u, v));
                                    any = true;
                                }
                            }
                        }
                    }
                    if a == c || a == d || b == c || b == d {
                        continue;
                    }
                    let (o1, o2) = (orient(pa, pb, pc), orient(pa, pb, pd));
                    let (o3, o4) = (orient(pc, pd, pa), orient(pc, pd, pb));
                    let opposite = |x: f64, y: f64| (x > 0.0 && y < 0.0) || (x < 0.0 && y > 0.0);
                    if !(opposite(o1, o2) && opposite(o3, o4)) {
                        continue;
                    }
                    let lam = (o3 / (o3 - o4)).clamp(0.0, 1.0);
                    let mu = (o1 / (o1 - o2)).clamp(0.0, 1.0);
                    let Some(v) = self.crossing([a, b, c, d], lam, mu) else { return false };
                    for (edge, u) in [(e, lam), (f, mu)] {
                        splits[edge].push((u, v));
                    }
                    any = true;
                }
            }
            if !any {
                return true;
            }
            let mut edges = Vec::with_capacity(self.edges.len());
            for (k, &(a, b)) in self.edges.iter().enumerate() {
                let s = &mut splits[k];
                s.sort_by(|x, y| x.0.total_cmp(&y.0));
                let mut prev = a;
                for &(_, v) in s.iter().chain(std::iter::once(&(1.0, b))) {
                    if v != prev {
                        edges.push((prev, v));
                        prev = v;
                    }
                }
            }
            self.edges = edges;
        }
        true
    }

    /// The point where edge a→b (at `lam`) crosses c→d (at `mu`): the
    /// weighted mean of the four end points (the weights COMBINE gets), its
    /// plane position the projection of that, so the triangles' geometry is
    /// the geometry tessellated.
    fn crossing(&mut self, v: [usize; 4], lam: f64, mu: f64) -> Option<usize> {
        let p = v.map(|i| self.pts[i]);
        let w = [0.5 * (1.0 - lam), 0.5 * lam, 0.5 * (1.0 - mu), 0.5 * mu];
        let mut coords = [0.0; 3];
        for k in 0..4 {
            for (c, x) in coords.iter_mut().zip(p[k].coords) {
                *c += w[k] * x;
            }
        }
        let (s, t) = (coords[(self.axis + 1) % 3], self.tsign * coords[(self.axis + 2) % 3]);
        if let Some(j) = self.near(s, t) {
            return Some(j);
        }
        let weights = w.map(|x| x as f32);
        let data = self.cb.combine(coords, p.map(|x| x.data), weights, self.poly);
        if data == 0 {
            return None;
        }
        Some(self.add(Pt { s, t, coords, data }))
    }

    /// The edges between an inside and an outside region, directed with the
    /// inside on their left. The faces of the plane graph are walked once
    /// (half-edges, the next one first clockwise from the way back); one ray
    /// cast per connected piece gives a face's winding number, and crossing
    /// an edge changes it by the edge's net count, so the cost is one
    /// O(n) ray per piece instead of one per edge.
    fn boundary_edges(&self, rule: Winding) -> Vec<(usize, usize)> {
        // Group the contour edges by their end points: net count from the
        // lower-numbered end.
        let mut net: HashMap<(usize, usize), i64> = HashMap::new();
        for &(a, b) in &self.edges {
            let (k, w) = if a < b { ((a, b), 1) } else { ((b, a), -1) };
            *net.entry(k).or_insert(0) += w;
        }
        let mut groups: Vec<((usize, usize), i64)> = net.into_iter().filter(|&(_, w)| w != 0).collect();
        groups.sort_unstable();
        let segs: Vec<Seg> =
            groups.iter().map(|&((a, b), w)| (self.st(a), self.st(b), w)).collect();
        // Half-edge h runs along group h / 2, forwards when h is even.
        let n = 2 * groups.len();
        let from = |h: usize| if h & 1 == 0 { groups[h / 2].0 .0 } else { groups[h / 2].0 .1 };
        let angle = |h: usize| {
            let (p, q) = (self.st(from(h)), self.st(from(h ^ 1)));
            (q.1 - p.1).atan2(q.0 - p.0)
        };
        let mut around: HashMap<usize, Vec<usize>> = HashMap::new();
        for h in 0..n {
            around.entry(from(h)).or_default().push(h);
        }
        let mut rank = vec![0; n];
        for list in around.values_mut() {
            // Clockwise: decreasing angle.
            list.sort_by(|&x, &y| angle(y).total_cmp(&angle(x)));
            for (r, &h) in list.iter().enumerate() {
                rank[h] = r;
            }
        }
        let next = |h: usize| {
            let list = &around[&from(h ^ 1)];
            list[(rank[h ^ 1] + 1) % list.len()]
        };
        let mut face = vec![usize::MAX; n];
        let mut faces = 0;
        for h in 0..n {
            if face[h] != usize::MAX {
                continue;
            }
            let mut k = h;
            for _ in 0..n {
                face[k] = faces;
                k = next(k);
                if face[k] != usize::MAX {
                    break;
                }
            }
            faces += 1;
        }
        // Neighbouring faces: the left face of group g's forward half-edge
        // winds w more than its right face.
        let mut across: Vec<Vec<(usize, i64)>> = vec![Vec::new(); faces];
        for (g, &(_, w)) in groups.iter().enumerate() {
            let (l, r) = (face[2 * g], face[2 * g + 1]);
            across[r].push((l, w));
            across[l].push((r, -w));
        }
        let mut winding: Vec<Option<i64>> = vec![None; faces];
        let mut queue = Vec::new();
        for g in 0..groups.len() {
            if winding[face[2 * g]].is_some() {
                continue;
            }
            let (left, right) = side_windings(&segs, g);
            winding[face[2 * g]] = Some(left);
            queue.push(face[2 * g]);
            if winding[face[2 * g + 1]].is_none() {
                winding[face[2 * g + 1]] = Some(right);
                queue.push(face[2 * g + 1]);
            }
            while let Some(f) = queue.pop() {
                let wf = winding[f].unwrap_or(0);
                for &(o, d) in &across[f] {
                    if winding[o].is_none() {
                        winding[o] = Some(wf + d);
                        queue.push(o);
                    }
                }
            }
        }
        let mut out = Vec::new();
        for (g, &((a, b), _)) in groups.iter().enumerate() {
            let left = winding[face[2 * g]].unwrap_or(0);
            let right = winding[face[2 * g + 1]].unwrap_or(0);
            match (rule.inside(left), rule.inside(right)) {
                (true, false) => out.push((a, b)),
                (false, true) => out.push((b, a)),
                _ => {}
            }
        }
        out
    }
}

/// A grouped edge: its ends in the plane and its net count.
type Seg = ((f64, f64), (f64, f64), i64);

/// The winding numbers left and right of segment `gi` (from its first end
/// to its second, with net count w), by a ray from its midpoint across its
/// longer extent, the segment itself left out.
fn side_windings(segs: &[Seg], gi: usize) -> (i64, i64) {
    let (pa, pb, w) = segs[gi];
    let m = (0.5 * pa.0 + 0.5 * pb.0, 0.5 * pa.1 + 0.5 * pb.1);
    // Across the longer extent, the ray starts well inside the segment's
    // span even when the segment is nearly flat.
    if (pb.1 - pa.1).abs() >= (pb.0 - pa.0).abs() {
        // The winding just beyond the segment in +s (a ray along +s).
        let mut beyond = 0;
        for (k, &(p, q, wk)) in segs.iter().enumerate() {
            if k != gi && (p.1 > m.1) != (q.1 > m.1) {
                let x = p.0 + (m.1 - p.1) * (q.0 - p.0) / (q.1 - p.1);
                if x > m.0 {
                    beyond += if q.1 > p.1 { wk } else { -wk };
                }
            }
        }
        if pb.1 > pa.1 {
            (beyond + w, beyond)
        } else {
            (beyond, beyond - w)
        }
    } else {
        // Mostly horizontal: the winding just beyond it in +t.
        let mut above = 0;
        for (k, &(p, q, wk)) in segs.iter().enumerate() {
            if k != gi && (p.0 > m.0) != (q.0 > m.0) {
                let y = p.1 + (m.0 - p.0) * (q.1 - p.1) / (q.0 - p.0);
                if y > m.1 {
                    above += if q.0 < p.0 { wk } else { -wk };
                }
            }
        }
        if pb.0 > pa.0 {
            (above, above - w)
        } else {
            (above + w, above)
        }
    }
}

/// Where `p` (on the line x→y) lies strictly inside the segment, as a
/// parameter in (0, 1).
fn param_on(x: (f64, f64), y: (f64, f64), p: (f64, f64)) -> Option<f64> {
    let (dx, dy) = (y.0 - x.0, y.1 - x.1);
    let u = if dx.abs() >= dy.abs() { (p.0 - x.0) / dx } else { (p.1 - x.1) / dy };
    (u > 0.0 && u < 1.0).then_some(u)
}

/// Follows the boundary edges into closed loops, each the boundary of one
/// inside face walked with the face on the left: at a vertex, the next edge
/// is the first clockwise from the way back, so regions that only touch at a
/// vertex come out as separate loops. Loops that do not close are dropped.
fn trace_loops(pts: &[Pt], edges: &[(usize, usize)]) -> Vec<Vec<usize>> {
    let mut out_of: HashMap<usize, Vec<usize>> = HashMap::new();
    for (k, &(a, _)) in edges.iter().enumerate() {
        out_of.entry(a).or_default().push(k);
    }
    let angle = |a: usize, b: usize| (pts[b].t - pts[a].t).atan2(pts[b].s - pts[a].s);
    let next = |k: usize| -> Option<usize> {
        let (a, b) = edges[k];
        let back = angle(b, a);
        let tau = std::f64::consts::TAU;
        out_of.get(&b)?.iter().copied().min_by(|&x, &y| {
            let cw = |e: usize| {
                let d = (back - angle(b, edges[e].1)).rem_euclid(tau);
                if d <= 0.0 { tau } else { d }
            };
            cw(x).total_cmp(&cw(y))
        })
    };
    let mut used = vec![false; edges.len()];
    let mut loops = Vec::new();
    for first in 0..edges.len() {
        if used[first] {
            continue;
        }
        let mut l = Vec::new();
        let mut k = first;
        let mut closed = false;
        for _ in 0..edges.len() {
            used[k] = true;
            l.push(edges[k].0);
            match next(k) {
                Some(n) if n == first => {
                    closed = true;
                    break;
                }
                Some(n) if !used[n] => k = n,
                _ => break,
            }
        }
        if closed && l.len() >= 3 {
            loops.push(l);
        }
    }
    loops
}

// ---- faces into triangles ---------------------------------------------------

/// A corner of a ring: the vertex, and whether the edge to the next corner
/// is on the polygon's boundary (bridges and diagonals are not).
type Corner = (usize, bool);

/// Triangles (counter-clockwise corners) covering the faces the loops bound:
/// outer loops (positive area) with the holes (negative area) inside them.
fn triangulate(pts: &[Pt], loops: &[Vec<usize>], eps: f64) -> Vec<[Corner; 3]> {
    let area = |l: &Vec<usize>| loop_area(pts, l.iter().copied());
    let mut outers: Vec<(usize, f64, Vec<usize>)> = Vec::new();
    let mut holes: Vec<usize> = Vec::new();
    for (k, l) in loops.iter().enumerate() {
        let a = area(l);
        if a > 0.0 {
            outers.push((k, a, Vec::new()));
        } else if a < 0.0 {
            holes.push(k);
        }
    }
    for h in holes {
        let l = &loops[h];
        let (p, q) = (&pts[l[0]], &pts[l[1]]);
        let m = (0.5 * p.s + 0.5 * q.s, 0.5 * p.t + 0.5 * q.t);
        let best = outers
            .iter_mut()
            .filter(|o| winding_of(pts, &loops[o.0], m) != 0)
            .min_by(|x, y| x.1.total_cmp(&y.1));
        if let Some(o) = best {
            o.2.push(h);
        }
    }
    let mut tris = Vec::new();
    for (k, _, hs) in outers {
        let mut ring: Vec<Corner> = loops[k].iter().map(|&v| (v, true)).collect();
        let mut hole_rings: Vec<Vec<Corner>> = hs.iter().map(|&h| loops[h].iter().map(|&v| (v, true)).collect()).collect();
        // Rightmost holes first: their bridges reach the outer ring or a hole
        // already bridged.
        let right = |r: &Vec<Corner>| r.iter().map(|c| pts[c.0].s).fold(f64::NEG_INFINITY, f64::max);
        hole_rings.sort_by(|x, y| right(y).total_cmp(&right(x)));
        for hole in &hole_rings {
            ring = bridge(pts, ring, hole, loops, eps);
        }
        ear_clip(pts, &ring, eps, &mut tris);
    }
    tris
}

/// The winding number of the loop around the point.
fn winding_of(pts: &[Pt], l: &[usize], m: (f64, f64)) -> i64 {
    let mut w = 0;
    for k in 0..l.len() {
        let (p, q) = (&pts[l[k]], &pts[l[(k + 1) % l.len()]]);
        if (p.t > m.1) != (q.t > m.1) {
            let x = p.s + (m.1 - p.t) * (q.s - p.s) / (q.t - p.t);
            if x > m.0 {
                w += if q.t > p.t { 1 } else { -1 };
            }
        }
    }
    w
}

fn pos(pts: &[Pt], v: usize) -> (f64, f64) {
    (pts[v].s, pts[v].t)
}

/// Whether direction `d` from corner `o` (previous `p`, next `n`) points into
/// the interior wedge (left of the ring, strictly).
fn in_wedge(p: (f64, f64), o: (f64, f64), n: (f64, f64), d: (f64, f64)) -> bool {
    let cross = |a: (f64, f64), b: (f64, f64)| a.0 * b.1 - a.1 * b.0;
    let a = (n.0 - o.0, n.1 - o.1);
    let b = (p.0 - o.0, p.1 - o.1);
    let d = (d.0 - o.0, d.1 - o.1);
    if cross(a, b) > 0.0 {
        cross(a, d) > 0.0 && cross(d, b) > 0.0
    } else {
        !(cross(b, d) >= 0.0 && cross(d, a) >= 0.0)
    }
}

/// Joins a hole to the ring with a bridge (two coincident edges, there and
/// back) from the hole's rightmost vertex to the nearest visible ring vertex:
/// one that crosses no edge of the ring (its bridges included) nor of any
/// loop — other holes, and islands inside holes.
fn bridge(pts: &[Pt], ring: Vec<Corner>, hole: &[Corner], loops: &[Vec<usize>], eps: f64) -> Vec<Corner> {
    if hole.is_empty() || ring.is_empty() {
        return ring;
    }
    let hi = (0..hole.len())
        .max_by(|&x, &y| {
            let (a, b) = (pos(pts, hole[x].0), pos(pts, hole[y].0));
            a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1))
        })
        .unwrap_or(0);
    let h = hole[hi].0;
    let ph = pos(pts, h);
    // A hole that touches itself passes its rightmost vertex more than once:
    // the bridge must leave from the pass whose corner it leaves into.
    let passes: Vec<usize> = (0..hole.len()).filter(|&j| hole[j].0 == h).collect();
    let dist = |v: usize| {
        let p = pos(pts, v);
        (p.0 - ph.0).abs() + (p.1 - ph.1).abs()
    };
    let mut candidates: Vec<usize> = (0..ring.len()).collect();
    candidates.sort_by(|&x, &y| dist(ring[x].0).total_cmp(&dist(ring[y].0)));
    let n = ring.len();
    let m = hole.len();
    let ring_ids: Vec<usize> = ring.iter().map(|c| c.0).collect();
    let visible = |i: usize, j: usize| {
        let o = ring[i].0;
        let po = pos(pts, o);
        if !in_wedge(pos(pts, ring[(i + n - 1) % n].0), po, pos(pts, ring[(i + 1) % n].0), ph)
            || !in_wedge(pos(pts, hole[(j + m - 1) % m].0), ph, pos(pts, hole[(j + 1) % m].0), po)
        {
            return false;
        }
        for r in std::iter::once(&ring_ids).chain(loops) {
            for k in 0..r.len() {
                let (x, y) = (r[k], r[(k + 1) % r.len()]);
                if blocks(pos(pts, x), pos(pts, y), [x, y], po, ph, [o, h], eps) {
                    return false;
                }
            }
        }
        true
    };
    let (i, hi) = candidates
        .iter()
        .find_map(|&i| passes.iter().find(|&&j| visible(i, j)).map(|&j| (i, j)))
        .unwrap_or((candidates[0], hi));
    let mut out = Vec::with_capacity(ring.len() + hole.len() + 2);
    out.extend_from_slice(&ring[..i]);
    out.push((ring[i].0, false));
    for k in 0..hole.len() {
        out.push(hole[(hi + k) % hole.len()]);
    }
    out.push((h, false));
    out.push(ring[i]);
    out.extend_from_slice(&ring[i + 1..]);
    out
}

/// Whether edge x–y gets in the way of the bridge o–h: crosses it, or has an
/// end point on it or within `eps` of it (other than the bridge's own ends).
fn blocks(px: (f64, f64), py: (f64, f64), xy: [usize; 2], po: (f64, f64), ph: (f64, f64), oh: [usize; 2], eps: f64) -> bool {
    let len = (ph.0 - po.0).abs().max((ph.1 - po.1).abs());
    let on = |v: usize, p: (f64, f64)| {
        !oh.contains(&v) && orient(po, ph, p).abs() <= eps * len && param_on(po, ph, p).is_some()
    };
    if on(xy[0], px) || on(xy[1], py) {
        return true;
    }
    if xy.iter().any(|v| oh.contains(v)) {
        return false;
    }
    let opposite = |a: f64, b: f64| (a > 0.0 && b < 0.0) || (a < 0.0 && b > 0.0);
    opposite(orient(po, ph, px), orient(po, ph, py)) && opposite(orient(px, py, po), orient(px, py, ph))
}

/// Ear clipping of a weakly simple ring (bridges repeat vertices): a corner
/// is an ear when it turns left and no other vertex lies in or on its
/// triangle (within `eps` of it: crossings are rounded, and a vertex that
/// should lie on the new side must block it). When rounding leaves no ear,
/// the most convex corner is clipped (or a flat one dropped), so the loop
/// always ends.
fn ear_clip(pts: &[Pt], ring: &[Corner], eps: f64, out: &mut Vec<[Corner; 3]>) {
    let mut ring: Vec<Corner> = ring.to_vec();
    ring.dedup_by(|later, earlier| {
        let same = later.0 == earlier.0;
        if same {
            earlier.1 = later.1;
        }
        same
    });
    while ring.len() > 1 && ring[0].0 == ring[ring.len() - 1].0 {
        ring.pop();
    }
    let n = ring.len();
    if n < 3 {
        return;
    }
    let mut next: Vec<usize> = (0..n).map(|i| (i + 1) % n).collect();
    let mut prev: Vec<usize> = (0..n).map(|i| (i + n - 1) % n).collect();
    let mut flag: Vec<bool> = ring.iter().map(|c| c.1).collect();
    let v = |i: usize| ring[i].0;
    let p = |i: usize| pos(pts, ring[i].0);
    let mut left = n;
    let mut cur = 0;
    let mut tried = 0;
    while left > 3 {
        let (a, b, c) = (prev[cur], cur, next[cur]);
        let turn = orient(p(a), p(b), p(c));
        // The new side a–c must leave a and c into the ring's own corners
        // there (at a vertex the ring passes twice, the other pass's edges
        // may cross the triangle without a vertex in it).
        let mut ear = turn > 0.0
            && in_wedge(p(prev[a]), p(a), p(b), p(c))
            && in_wedge(p(b), p(c), p(next[c]), p(a));
        if ear {
            let (pa, pb, pc) = (p(a), p(b), p(c));
            let len = |x: (f64, f64), y: (f64, f64)| -eps * (y.0 - x.0).abs().max((y.1 - x.1).abs());
            let (lab, lbc, lca) = (len(pa, pb), len(pb, pc), len(pc, pa));
            let mut k = next[c];
            while k != a {
                let id = v(k);
                if id != v(a) && id != v(b) && id != v(c) {
                    let q = p(k);
                    if orient(pa, pb, q) >= lab && orient(pb, pc, q) >= lbc && orient(pc, pa, q) >= lca {
                        ear = false;
                        break;
                    }
                }
                k = next[k];
            }
        }
        let spike = |k: usize| {
            let (a, b, c) = (p(prev[k]), p(k), p(next[k]));
            orient(a, b, c) == 0.0 && (a.0 - b.0) * (c.0 - b.0) + (a.1 - b.1) * (c.1 - b.1) > 0.0
        };
        let clip = if ear {
            Some((b, true))
        } else if spike(b) {
            // The ring goes out and back along one line: nothing to cover.
            Some((b, false))
        } else if tried >= left {
            // No ear in a whole turn (rounding): drop a flat corner if
            // there is one, else clip the most convex corner.
            let mut best = (f64::NEG_INFINITY, b);
            let mut k = b;
            for _ in 0..left {
                let t = orient(p(prev[k]), p(k), p(next[k]));
                let score = if t == 0.0 { f64::INFINITY } else { t };
                if score > best.0 {
                    best = (score, k);
                }
                k = next[k];
            }
            Some((best.1, best.0 > 0.0 && best.0.is_finite()))
        } else {
            None
        };
        match clip {
            Some((b, emit)) => {
                let (a, c) = (prev[b], next[b]);
                if emit {
                    out.push([(v(a), flag[a]), (v(b), flag[b]), (v(c), false)]);
                }
                flag[a] = false;
                next[a] = c;
                prev[c] = a;
                left -= 1;
                cur = a;
                tried = 0;
                if v(a) == v(c) && left > 1 {
                    // A spike closed up: drop the repeated corner.
                    let c2 = next[c];
                    flag[a] = flag[c];
                    next[a] = c2;
                    prev[c2] = a;
                    left -= 1;
                }
            }
            None => {
                cur = next[cur];
                tried += 1;
            }
        }
    }
    if left == 3 {
        let (a, b, c) = (prev[cur], cur, next[cur]);
        if orient(p(a), p(b), p(c)) > 0.0 {
            out.push([(v(a), flag[a]), (v(b), flag[b]), (v(c), flag[c])]);
        }
    }
}
