//! The tessellator's general path (several contours, crossings, holes,
//! concave contours): SGI's triangles are its own, so these tests check the
//! region instead — every sample point away from the edges is covered by
//! exactly one output triangle when the winding rule puts it inside and by
//! none otherwise, the triangles' total area is the region's, triangles face
//! the normal, COMBINE is called for crossings, edge flags mark exactly the
//! boundary edges. Plus robustness: NaN, infinities, huge and degenerate
//! input, thousands of vertices, random self-intersecting contours.

use GLU::tess::*;

type Primitive = (u32, Vec<(usize, Option<bool>)>);

/// Records the output; vertex data are 1-based indices into `pts`
/// (0 is NULL), combined vertices are appended.
#[derive(Default)]
struct Rec {
    pts: Vec<[f64; 3]>,
    /// Primitives: mode, then each vertex with the edge flag current at it.
    prims: Vec<Primitive>,
    errors: Vec<u32>,
    combines: Vec<([usize; 4], [f32; 4])>,
    refuse_combine: bool,
    edge: Option<bool>,
    open: bool,
}

impl Callbacks for Rec {
    fn begin(&mut self, mode: u32, _: usize) {
        assert!(!self.open, "begin inside begin/end");
        self.open = true;
        self.prims.push((mode, Vec::new()));
    }
    fn vertex(&mut self, data: usize, _: usize) {
        assert!(self.open, "vertex outside begin/end");
        assert!(data >= 1 && data <= self.pts.len(), "vertex data {data} is not a vertex");
        let e = self.edge;
        self.prims.last_mut().unwrap().1.push((data, e));
    }
    fn end(&mut self, _: usize) {
        assert!(self.open, "end without begin");
        self.open = false;
    }
    fn edge_flag(&mut self, boundary: bool, _: usize) {
        self.edge = Some(boundary);
    }
    fn error(&mut self, code: u32, _: usize) {
        self.errors.push(code);
    }
    fn combine(&mut self, coords: [f64; 3], data: [usize; 4], weights: [f32; 4], _: usize) -> usize {
        self.combines.push((data, weights));
        if self.refuse_combine {
            return 0;
        }
        self.pts.push(coords);
        self.pts.len()
    }
}

struct Setup {
    rule: Winding,
    normal: [f64; 3],
    boundary_only: bool,
    edge_flags: bool,
    refuse_combine: bool,
}

const PLAIN: Setup = Setup { rule: Winding::Odd, normal: [0.0; 3], boundary_only: false, edge_flags: false, refuse_combine: false };

fn run(contours: &[Vec<[f64; 3]>], setup: &Setup) -> Rec {
    let mut rec = Rec { refuse_combine: setup.refuse_combine, ..Rec::default() };
    let mut t = Tess::default();
    let mut errors = Vec::new();
    t.winding = setup.rule;
    t.normal = setup.normal;
    t.boundary_only = setup.boundary_only;
    t.flag_boundary = setup.edge_flags;
    t.begin_polygon(0, &mut errors);
    for c in contours {
        t.begin_contour(&mut errors);
        for p in c {
            rec.pts.push(*p);
            t.vertex(*p, rec.pts.len(), &mut errors);
        }
        t.end_contour(&mut errors);
    }
    let job = t.end_polygon(&mut errors);
    rec.errors.extend(errors.iter().map(|e| e.0));
    job.run(&mut rec);
    assert!(!rec.open, "begin without end");
    rec
}

fn xy(c: &[[f64; 2]]) -> Vec<[f64; 3]> {
    c.iter().map(|p| [p[0], p[1], 0.0]).collect()
}

type Tri = [[f64; 2]; 3];

fn triangles(rec: &Rec) -> Vec<Tri> {
    let p = |d: usize| [rec.pts[d - 1][0], rec.pts[d - 1][1]];
    let mut out = Vec::new();
    for (mode, vs) in &rec.prims {
        let v: Vec<[f64; 2]> = vs.iter().map(|x| p(x.0)).collect();
        match *mode {
            GL_TRIANGLES => {
                assert_eq!(v.len() % 3, 0, "GL_TRIANGLES with {} vertices", v.len());
                out.extend(v.chunks(3).map(|c| [c[0], c[1], c[2]]));
            }
            GL_TRIANGLE_FAN => out.extend((2..v.len()).map(|i| [v[0], v[i - 1], v[i]])),
            m => panic!("unexpected primitive {m:#x}"),
        }
    }
    out
}

fn cross(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

fn area(t: &Tri) -> f64 {
    0.5 * cross(t[0], t[1], t[2])
}

/// Winding number of the contours (in xy) around `p`.
fn winding(contours: &[Vec<[f64; 2]>], p: [f64; 2]) -> i64 {
    let mut w = 0;
    for c in contours {
        for i in 0..c.len() {
            let (a, b) = (c[i], c[(i + 1) % c.len()]);
            if (a[1] > p[1]) != (b[1] > p[1]) {
                let x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
                if x > p[0] {
                    w += if b[1] > a[1] { 1 } else { -1 };
                }
            }
        }
    }
    w
}

fn signed_area(contours: &[Vec<[f64; 2]>]) -> f64 {
    contours.iter().map(|c| (0..c.len()).map(|i| 0.5 * cross([0.0, 0.0], c[i], c[(i + 1) % c.len()])).sum::<f64>()).sum()
}

fn dist_to_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let u = if len2 > 0.0 { (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0) } else { 0.0 };
    ((p[0] - a[0] - u * dx).powi(2) + (p[1] - a[1] - u * dy).powi(2)).sqrt()
}

fn contains(t: &Tri, p: [f64; 2]) -> bool {
    let s = area(t).signum();
    (0..3).all(|i| s * cross(t[i], t[(i + 1) % 3], p) > 0.0)
}

/// Checks that the triangles cover exactly what `rule` selects, with
/// `orientation` the sign the triangles must have (+1 counter-clockwise in
/// xy); returns the covered area.
fn check_region(name: &str, contours: &[Vec<[f64; 2]>], rule: Winding, rec: &Rec, orientation: f64, grid: usize) -> f64 {
    let tris = triangles(rec);
    let flip = if orientation < 0.0 { -1 } else { 1 };
    let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
    for p in contours.iter().flatten() {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    for t in &tris {
        assert!(area(t) * orientation >= 0.0, "{name}: triangle {t:?} faces the wrong way");
    }
    let edges: Vec<([f64; 2], [f64; 2])> =
        contours.iter().flat_map(|c| (0..c.len()).map(move |i| (c[i], c[(i + 1) % c.len()]))).collect();
    let margin = 1e-7 * (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-300);
    let mut inside_area = 0.0;
    let cell = [(hi[0] - lo[0]) / grid as f64, (hi[1] - lo[1]) / grid as f64];
    for i in 0..grid {
        for j in 0..grid {
            // Irrational-ish offsets keep samples off grid lines and vertices.
            let p = [lo[0] + (i as f64 + 0.3137) * cell[0], lo[1] + (j as f64 + 0.5821) * cell[1]];
            // Samples on an input edge or a triangle's side say nothing.
            if edges.iter().any(|&(a, b)| dist_to_segment(p, a, b) < margin)
                || tris.iter().any(|t| (0..3).any(|k| dist_to_segment(p, t[k], t[(k + 1) % 3]) < margin))
            {
                continue;
            }
            let inside = rule.inside(flip * winding(contours, p));
            let covered = tris.iter().filter(|t| contains(t, p)).count();
            assert_eq!(covered, inside as usize, "{name}: sample {p:?} covered {covered} times, inside = {inside}");
            inside_area += inside as u8 as f64;
        }
    }
    let total: f64 = tris.iter().map(|t| area(t).abs()).sum();
    let expected = inside_area * cell[0] * cell[1];
    let scale = (hi[0] - lo[0]) * (hi[1] - lo[1]);
    // The sampled area is an estimate; the exact figures are checked per case.
    assert!((total - expected).abs() <= 0.05 * scale.max(1e-300), "{name}: area {total}, sampled {expected}");
    total
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

fn star() -> Vec<[f64; 2]> {
    (0..5)
        .map(|i| {
            let a = std::f64::consts::FRAC_PI_2 + (i * 2) as f64 * 2.0 * std::f64::consts::PI / 5.0;
            [a.cos(), a.sin()]
        })
        .collect()
}

const RULES: [Winding; 5] = [Winding::Odd, Winding::NonZero, Winding::Positive, Winding::Negative, Winding::AbsGeqTwo];

#[test]
fn star_under_each_winding_rule() {
    let s = star();
    // The pentagram: five points (winding 1) around a pentagon (winding 2).
    let whole_pent = |r: f64| 2.5 * r * r * (2.0 * std::f64::consts::PI / 5.0).sin();
    // Inner pentagon radius of a unit pentagram: cos(72°)/cos(36°).
    let ri = (0.4 * std::f64::consts::PI).cos() / (0.2 * std::f64::consts::PI).cos();
    let center = whole_pent(ri);
    // Each point is a triangle: base = inner pentagon side, apex at radius 1.
    let side = 2.0 * ri * (0.2 * std::f64::consts::PI).sin();
    let apothem = ri * (0.2 * std::f64::consts::PI).cos();
    let points = 5.0 * 0.5 * side * (1.0 - apothem);
    for rule in RULES {
        let rec = run(&[xy(&s)], &Setup { rule, ..PLAIN });
        assert!(rec.errors.is_empty(), "{rule:?}: errors {:?}", rec.errors);
        let crossing_combines = rec.combines.iter().filter(|c| c.0.iter().all(|&d| d != 0)).count();
        assert!(crossing_combines >= 5, "{rule:?}: COMBINE called {crossing_combines} times for the 5 crossings");
        for (_, w) in &rec.combines {
            assert!((w.iter().sum::<f32>() - 1.0).abs() < 1e-6, "weights {w:?} do not sum to 1");
        }
        let got = check_region(&format!("star {rule:?}"), std::slice::from_ref(&s), rule, &rec, 1.0, 60);
        let want = match rule {
            Winding::Odd => points,
            Winding::NonZero | Winding::Positive => points + center,
            Winding::Negative => 0.0,
            Winding::AbsGeqTwo => center,
        };
        assert!(close(got, want), "star {rule:?}: area {got}, exact {want}");
    }
    // With the normal pointing away (-z) the windings are negative.
    let rec = run(&[xy(&s)], &Setup { rule: Winding::Negative, normal: [0.0, 0.0, -1.0], ..PLAIN });
    let got = check_region("star NEGATIVE, normal -z", std::slice::from_ref(&s), Winding::Negative, &rec, -1.0, 60);
    assert!(close(got, points + center));
    let rec = run(&[xy(&s)], &Setup { rule: Winding::Positive, normal: [0.0, 0.0, -1.0], ..PLAIN });
    assert!(triangles(&rec).is_empty(), "POSITIVE with the normal reversed selects nothing");
}

fn square(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<[f64; 2]> {
    vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
}

fn reversed(mut c: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    c.reverse();
    c
}

#[test]
fn square_with_a_hole() {
    let outer = square(0.0, 0.0, 4.0, 3.0);
    let tri_hole = vec![[1.0, 1.0], [2.0, 2.0], [3.0, 1.0]]; // clockwise
    for rule in [Winding::Odd, Winding::NonZero, Winding::Positive] {
        let c = vec![outer.clone(), tri_hole.clone()];
        let rec = run(&c.iter().map(|c| xy(c)).collect::<Vec<_>>(), &Setup { rule, ..PLAIN });
        assert!(rec.errors.is_empty());
        assert!(rec.combines.is_empty(), "no crossings, no coincident vertices: no COMBINE");
        let got = check_region(&format!("hole {rule:?}"), &c, rule, &rec, 1.0, 50);
        assert!(close(got, 12.0 - 1.0), "{rule:?}: {got}");
    }
    // The hole given counter-clockwise: ODD still makes a hole, NONZERO fills
    // it, ABS_GEQ_TWO keeps only it.
    let c = vec![outer.clone(), reversed(tri_hole.clone())];
    let cc: Vec<_> = c.iter().map(|c| xy(c)).collect();
    for (rule, want) in [(Winding::Odd, 11.0), (Winding::NonZero, 12.0), (Winding::AbsGeqTwo, 1.0)] {
        let rec = run(&cc, &Setup { rule, ..PLAIN });
        let got = check_region(&format!("ccw hole {rule:?}"), &c, rule, &rec, 1.0, 50);
        assert!(close(got, want), "{rule:?}: {got}");
    }
    // Boundary only: two loops, the outer counter-clockwise, the hole clockwise.
    let c = [outer, tri_hole];
    let rec = run(&c.iter().map(|c| xy(c)).collect::<Vec<_>>(), &Setup { boundary_only: true, ..PLAIN });
    assert_eq!(rec.prims.len(), 2);
    let mut areas: Vec<f64> = rec
        .prims
        .iter()
        .map(|(mode, vs)| {
            assert_eq!(*mode, GL_LINE_LOOP);
            let l: Vec<[f64; 2]> = vs.iter().map(|v| [rec.pts[v.0 - 1][0], rec.pts[v.0 - 1][1]]).collect();
            signed_area(&[l])
        })
        .collect();
    areas.sort_by(f64::total_cmp);
    assert!(close(areas[0], -1.0) && close(areas[1], 12.0), "loop areas {areas:?}");
}

#[test]
fn two_overlapping_contours() {
    let a = square(0.0, 0.0, 2.0, 2.0);
    let b = square(1.0, 1.0, 3.0, 3.0);
    let c = vec![a, b];
    let cc: Vec<_> = c.iter().map(|c| xy(c)).collect();
    for (rule, want) in [(Winding::Odd, 6.0), (Winding::NonZero, 7.0), (Winding::AbsGeqTwo, 1.0), (Winding::Negative, 0.0)] {
        let rec = run(&cc, &Setup { rule, ..PLAIN });
        assert!(rec.combines.iter().filter(|c| c.0.iter().all(|&d| d != 0)).count() >= 2);
        let got = check_region(&format!("overlap {rule:?}"), &c, rule, &rec, 1.0, 40);
        assert!(close(got, want), "{rule:?}: {got}");
    }
    // Without a combine callback the crossings cannot be made: an error and
    // no output, as the specification says.
    let rec = run(&cc, &Setup { refuse_combine: true, ..PLAIN });
    assert_eq!(rec.errors, [NEED_COMBINE_CALLBACK]);
    assert!(rec.prims.is_empty());
}

#[test]
fn touching_contours_and_shared_edges() {
    // Corner to corner.
    let c = vec![square(0.0, 0.0, 1.0, 1.0), square(1.0, 1.0, 2.0, 2.0)];
    let cc: Vec<_> = c.iter().map(|c| xy(c)).collect();
    for rule in RULES {
        let rec = run(&cc, &Setup { rule, ..PLAIN });
        assert!(rec.errors.is_empty());
        check_region(&format!("corners {rule:?}"), &c, rule, &rec, 1.0, 40);
    }
    // Side by side, sharing an edge (and half an edge: T-junctions).
    let c = vec![square(0.0, 0.0, 1.0, 1.0), square(1.0, 0.5, 2.0, 1.5), square(0.0, 1.0, 1.0, 2.0)];
    let cc: Vec<_> = c.iter().map(|c| xy(c)).collect();
    for rule in RULES {
        let rec = run(&cc, &Setup { rule, ..PLAIN });
        let got = check_region(&format!("sides {rule:?}"), &c, rule, &rec, 1.0, 40);
        let want = match rule {
            Winding::Odd | Winding::NonZero | Winding::Positive => 3.0,
            _ => 0.0,
        };
        assert!(close(got, want), "sides {rule:?}: {got}");
    }
    // The same square twice: winding 2 everywhere.
    let c = vec![square(0.0, 0.0, 1.0, 1.0), square(0.0, 0.0, 1.0, 1.0)];
    let cc: Vec<_> = c.iter().map(|c| xy(c)).collect();
    for (rule, want) in [(Winding::Odd, 0.0), (Winding::NonZero, 1.0), (Winding::AbsGeqTwo, 1.0)] {
        let rec = run(&cc, &Setup { rule, ..PLAIN });
        let got = check_region(&format!("twice {rule:?}"), &c, rule, &rec, 1.0, 20);
        assert!(close(got, want), "twice {rule:?}: {got}");
        assert!(rec.combines.iter().all(|c| c.0[2] == 0 && c.1 == [0.5, 0.5, 0.0, 0.0]), "merges offer pairs");
    }
}

#[test]
fn collinear_points_duplicates_and_concave_contours() {
    // A comb: concave, with collinear points along its spine and duplicates.
    let mut comb = vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [2.0, 0.0], [3.0, 0.0], [4.0, 0.0], [4.0, 3.0]];
    for k in (0..4).rev() {
        let x = k as f64;
        comb.extend([[x + 0.75, 3.0], [x + 0.5, 1.0], [x + 0.25, 3.0], [x, 3.0]]);
    }
    comb.push([0.0, 1.5]);
    let exact = signed_area(&[comb.clone()]);
    for rule in [Winding::Odd, Winding::NonZero, Winding::Positive] {
        let rec = run(&[xy(&comb)], &Setup { rule, ..PLAIN });
        let got = check_region(&format!("comb {rule:?}"), &[comb.clone()], rule, &rec, 1.0, 80);
        assert!(close(got, exact), "comb {rule:?}: {got} vs {exact}");
        // Every input vertex position is used (no T-junctions left open).
        for p in &comb {
            assert!(
                triangles(&rec).iter().flatten().any(|q| q == p),
                "comb {rule:?}: vertex {p:?} is in no triangle"
            );
        }
    }
    // The same clockwise: with a computed normal the triangles keep the
    // contour's orientation, and POSITIVE still selects it (SGI orients the
    // computed normal so that the area is positive).
    let cw = reversed(comb.clone());
    let rec = run(&[xy(&cw)], &Setup { rule: Winding::Positive, ..PLAIN });
    let got = check_region("comb clockwise", std::slice::from_ref(&cw), Winding::Positive, &rec, -1.0, 80);
    assert!(close(got, exact));
}

#[test]
fn edge_flags_mark_the_boundary() {
    let c = [square(0.0, 0.0, 4.0, 3.0), vec![[1.0, 1.0], [2.0, 2.0], [3.0, 1.0]]];
    let cc: Vec<_> = c.iter().map(|c| xy(c)).collect();
    let on_boundary = |a: [f64; 2], b: [f64; 2]| {
        c.iter().any(|l| {
            (0..l.len()).any(|i| {
                let (p, q) = (l[i], l[(i + 1) % l.len()]);
                cross(p, q, a) == 0.0 && cross(p, q, b) == 0.0 && dist_to_segment(a, p, q) == 0.0 && dist_to_segment(b, p, q) == 0.0
            })
        })
    };
    let rec = run(&cc, &Setup { edge_flags: true, ..PLAIN });
    assert_eq!(rec.prims.len(), 1, "one GL_TRIANGLES primitive");
    let (mode, vs) = &rec.prims[0];
    assert_eq!(*mode, GL_TRIANGLES);
    let mut boundary_edges = 0;
    for t in vs.chunks(3) {
        for i in 0..3 {
            let (a, b) = (t[i], t[(i + 1) % 3]);
            let pa = [rec.pts[a.0 - 1][0], rec.pts[a.0 - 1][1]];
            let pb = [rec.pts[b.0 - 1][0], rec.pts[b.0 - 1][1]];
            let flag = a.1.expect("an edge flag before the first vertex");
            assert_eq!(flag, on_boundary(pa, pb), "edge {pa:?}-{pb:?} flagged {flag}");
            boundary_edges += flag as usize;
        }
    }
    assert_eq!(boundary_edges, 7, "4 outer and 3 hole edges");
    // A convex polygon with an edge-flag callback leaves the fan path too.
    let rec = run(&[xy(&square(0.0, 0.0, 1.0, 1.0))], &Setup { edge_flags: true, ..PLAIN });
    assert_eq!(rec.prims.len(), 1);
    assert_eq!(rec.prims[0].0, GL_TRIANGLES);
    assert_eq!(rec.prims[0].1.len(), 6);
}

#[test]
fn polygons_off_the_xy_plane() {
    // A hexagon with a hole in the plane x + y + z = 1: triangles cover it
    // (areas compared in the xy projection).
    let hex: Vec<[f64; 2]> = (0..6).map(|i| {
        let a = i as f64 * std::f64::consts::PI / 3.0;
        [2.0 * a.cos(), 2.0 * a.sin()]
    }).collect();
    let hole = reversed(square(-0.5, -0.5, 0.5, 0.5));
    let lift = |c: &Vec<[f64; 2]>| c.iter().map(|p| [p[0], p[1], 1.0 - p[0] - p[1]]).collect::<Vec<_>>();
    let c = vec![hex.clone(), hole.clone()];
    let rec = run(&[lift(&hex), lift(&hole)], &PLAIN);
    let got = check_region("tilted", &c, Winding::Odd, &rec, 1.0, 50);
    assert!(close(got, signed_area(&c)), "{got}");
    // The same in the yz plane (x dropped).
    let yz = |c: &Vec<[f64; 2]>| c.iter().map(|p| [3.0, p[0], p[1]]).collect::<Vec<_>>();
    let rec = run(&[yz(&hex), yz(&hole)], &PLAIN);
    let tris: Vec<Tri> = triangles(&rec);
    let total: f64 = tris.iter().map(|t| area(t).abs()).sum();
    assert_eq!(total, 0.0, "in x,y the triangles are flat");
    assert!(rec.prims.iter().all(|p| p.0 == GL_TRIANGLES) && !rec.prims.is_empty());
}

#[test]
fn thousands_of_vertices() {
    // A wobbly 3000-vertex contour with a 1000-vertex hole.
    let n = 3000;
    let outer: Vec<[f64; 2]> = (0..n).map(|i| {
        let a = i as f64 * std::f64::consts::TAU / n as f64;
        let r = 10.0 + (a * 37.0).sin();
        [r * a.cos(), r * a.sin()]
    }).collect();
    let hole: Vec<[f64; 2]> = (0..1000).rev().map(|i| {
        let a = i as f64 * std::f64::consts::TAU / 1000.0;
        [4.0 * a.cos(), 4.0 * a.sin()]
    }).collect();
    let c = vec![outer, hole];
    let rec = run(&c.iter().map(|c| xy(c)).collect::<Vec<_>>(), &PLAIN);
    let got = check_region("big", &c, Winding::Odd, &rec, 1.0, 60);
    assert!(close(got, signed_area(&c)), "{got} vs {}", signed_area(&c));
}

/// A small deterministic generator (the tests must not depend on a crate).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        self.0 >> 33
    }
}

#[test]
fn random_self_intersecting_contours_cover_their_region() {
    // Integer coordinates on a small grid: many collinear points, vertices on
    // edges, shared vertices, crossings through vertices. Two contours at
    // least: a single one may take SGI's fan path, which draws the fan of a
    // contour whose fan triangles agree in orientation even when they
    // overlap (SGI does the same).
    let mut rng = Lcg(7);
    for case in 0..300 {
        let contours: Vec<Vec<[f64; 2]>> = (0..2 + rng.next() % 3)
            .map(|_| (0..3 + rng.next() % 9).map(|_| [(rng.next() % 9) as f64, (rng.next() % 7) as f64]).collect())
            .collect();
        let cc: Vec<_> = contours.iter().map(|c| xy(c)).collect();
        for rule in RULES {
            let rec = run(&cc, &Setup { rule, normal: [0.0, 0.0, 1.0], ..PLAIN });
            check_region(&format!("random {case} {rule:?} {contours:?}"), &contours, rule, &rec, 1.0, 45);
        }
    }
}

#[test]
fn hostile_input_never_panics() {
    let inf = f64::INFINITY;
    let nan = f64::NAN;
    // NaN: reported, the vertex dropped; the rest tessellates.
    let rec = run(&[vec![[0.0, 0.0, 0.0], [nan, 1.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]]], &PLAIN);
    assert_eq!(rec.errors, [COORD_TOO_LARGE]);
    assert_eq!(triangles(&rec).iter().map(area).sum::<f64>(), 1.0);
    // Infinities and huge values: clamped to ±GLU_TESS_MAX_COORD, reported.
    let rec = run(&[vec![[-inf, -inf, 0.0], [inf, -1e300, 0.0], [1e300, inf, 0.0], [-1e151, 1e149, 0.0]]], &PLAIN);
    assert_eq!(rec.errors, [COORD_TOO_LARGE; 4]);
    assert!(!rec.prims.is_empty());
    // Crossing contours at the coordinate limit.
    let m = MAX_COORD;
    let c = vec![vec![[-m, -m, 0.0], [m, m, 0.0], [m, -m, 0.0], [-m, m, 0.0]], vec![[0.0, -m, 0.0], [m, 0.0, 0.0], [0.0, m, 0.0], [-m, 0.0, 0.0]]];
    for rule in RULES {
        let _ = run(&c, &Setup { rule, ..PLAIN });
    }
    // Degenerate: empty, a point, a segment, all the same point, all on a line.
    for c in [vec![], vec![[1.0, 2.0, 3.0]], vec![[0.0; 3], [1.0; 3]], vec![[2.0; 3]; 50], (0..200).map(|i| [i as f64, 2.0 * i as f64, 0.0]).collect()] {
        for rule in RULES {
            let rec = run(&[c.clone(), c.clone()], &Setup { rule, ..PLAIN });
            assert!(triangles(&rec).iter().all(|t| area(t) == 0.0), "degenerate input gave area");
        }
    }
    // Random garbage: wild magnitudes, repeated points, many contours.
    let mut rng = Lcg(99);
    let wild = |r: &mut Lcg| match r.next() % 8 {
        0 => 0.0,
        1 => 1e150 * if r.next().is_multiple_of(2) { 1.0 } else { -1.0 },
        2 => (r.next() % 5) as f64 * 1e-300,
        3 => (r.next() % 3) as f64,
        4 => f64::from_bits(r.next() << 31 | r.next()) % 1e10,
        _ => (r.next() % 1000) as f64 / 7.0,
    };
    for _ in 0..200 {
        let c: Vec<Vec<[f64; 3]>> = (0..1 + rng.next() % 4)
            .map(|_| (0..rng.next() % 12).map(|_| [wild(&mut rng), wild(&mut rng), wild(&mut rng)]).collect())
            .collect();
        for (k, rule) in RULES.into_iter().enumerate() {
            let normal = [[0.0; 3], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0], [nan, 0.0, 1.0], [inf, 0.0, 0.0]][k];
            let _ = run(&c, &Setup { rule, normal, edge_flags: k % 2 == 0, boundary_only: k == 3, ..PLAIN });
        }
    }
}

#[test]
fn state_machine_and_properties() {
    let mut t = Tess::default();
    let mut e = Vec::new();
    // An unknown winding rule is an invalid value and changes nothing (SGI
    // silently turns BOUNDARY_ONLY on there).
    t.set_property(WINDING_RULE, 100135.0, &mut e);
    t.set_property(WINDING_RULE, f64::NAN, &mut e);
    t.set_property(WINDING_RULE, 1e300, &mut e);
    t.set_property(TOLERANCE, f64::NAN, &mut e);
    t.set_property(TOLERANCE, 2.0, &mut e);
    assert_eq!(e.iter().map(|x| x.0).collect::<Vec<_>>(), [INVALID_VALUE; 5]);
    assert!(!t.boundary_only);
    assert_eq!(t.winding, Winding::Odd);
    assert_eq!(t.get_property(TOLERANCE, &mut e), 0.0);
    e.clear();
    t.set_property(12, 1.0, &mut e);
    assert_eq!(t.get_property(13, &mut e), 0.0);
    assert_eq!(e.iter().map(|x| x.0).collect::<Vec<_>>(), [INVALID_ENUM; 2]);
    // Errors carry the polygon data current at the time.
    e.clear();
    t.begin_polygon(42, &mut e);
    t.vertex([0.0; 3], 1, &mut e);
    t.begin_polygon(43, &mut e);
    assert_eq!(e, [(MISSING_BEGIN_CONTOUR, 42), (MISSING_END_CONTOUR, 42), (MISSING_END_POLYGON, 42)]);
    let job = t.end_polygon(&mut e);
    assert_eq!(job.poly, 43);
    assert!(job.contours.is_empty(), "the abandoned polygon is dropped");
}

#[test]
fn random_contours_in_general_position() {
    // Real coordinates: crossings anywhere, long contours.
    let mut rng = Lcg(2024);
    for case in 0..60 {
        let contours: Vec<Vec<[f64; 2]>> = (0..2 + rng.next() % 2)
            .map(|_| (0..3 + rng.next() % 30).map(|_| [(rng.next() % 100000) as f64 / 997.0, (rng.next() % 100000) as f64 / 1009.0]).collect())
            .collect();
        let cc: Vec<_> = contours.iter().map(|c| xy(c)).collect();
        for rule in RULES {
            let rec = run(&cc, &Setup { rule, normal: [0.0, 0.0, 1.0], ..PLAIN });
            check_region(&format!("general {case} {rule:?}"), &contours, rule, &rec, 1.0, 50);
        }
    }
}

#[test]
fn many_crossings_finish() {
    // The star polygon {151/75}: 151 edges, about 11 000 crossings. Under
    // NONZERO it covers the disc inside its innermost crossings; under ODD
    // a ring of alternating cells.
    let n = 151;
    let c: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let a = (i * 75) as f64 * std::f64::consts::TAU / n as f64;
            [a.cos(), a.sin()]
        })
        .collect();
    for rule in [Winding::NonZero, Winding::Odd] {
        let rec = run(&[xy(&c)], &Setup { rule, ..PLAIN });
        assert!(rec.errors.is_empty());
        assert!(rec.combines.len() > 10_000, "{} crossings", rec.combines.len());
        let got = check_region(&format!("{{151/75}} {rule:?}"), std::slice::from_ref(&c), rule, &rec, 1.0, 40);
        assert!(got > 0.0 && got < std::f64::consts::PI, "{rule:?}: area {got}");
    }
}
