//! Primitive assembly: the ten glBegin modes as points, lines and triangles.
//!
//! In: a primitive mode and the vertices of one glBegin/glEnd (or one array
//! draw), by index. Out: calls on a [`PrimitiveSink`], each naming the
//! provoking vertex (GL 2.1 table 2.12, the one flat shading uses) and, for
//! triangles, which edges are polygon boundary (for glPolygonMode LINE/POINT).
//!
//! Quads, quad strips and polygons are split into triangles the way Mesa's
//! draw module splits them, so that smooth colours match llvmpipe's: a quad
//! strip's quad is the outline 2i, 2i+1, 2i+3, 2i+2 split on 2i–2i+3, a
//! polygon becomes a fan around its first vertex (measured: docs/MESA-RASTER.md
//! §2). Independent quads are split on v0–v2, except in draws that Mesa sends
//! through its draw pipeline (some vertex needs clipping, unfilled polygon
//! mode, polygon stipple) and in indexed array draws and display lists,
//! which split them on v1–v3 ([`QuadDiagonal`]; the draw decides). Incomplete primitives (too few vertices) are dropped, as the spec says.

use crate::enums::PrimitiveMode;

/// Which diagonal splits the independent quads of a draw.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum QuadDiagonal {
    /// (0,1,2), (0,2,3): llvmpipe's direct path.
    V0V2,
    /// (0,1,3), (1,2,3): Mesa's draw pipeline.
    V1V3,
}

/// Receives assembled primitives; indices are into the batch's vertices.
pub trait PrimitiveSink {
    fn point(&mut self, v: usize);
    fn line(&mut self, a: usize, b: usize, provoking: usize);
    /// `boundary[i]` is true when the edge from `v[i]` to `v[(i + 1) % 3]` is
    /// an edge of the original polygon and its edge flag was set.
    fn triangle(&mut self, v: [usize; 3], provoking: usize, boundary: [bool; 3]);
}

/// Assembles `count` vertices of `mode`. `edge_flag(i)` is vertex i's edge flag,
/// honoured for independent triangles, quads and polygons only (strips and fans
/// have no edge flags in GL: every edge of their triangles is drawn).
pub fn assemble(
    mode: PrimitiveMode,
    count: usize,
    diagonal: QuadDiagonal,
    edge_flag: impl Fn(usize) -> bool,
    sink: &mut impl PrimitiveSink,
) {
    match mode {
        PrimitiveMode::Points => (0..count).for_each(|i| sink.point(i)),
        PrimitiveMode::Lines => {
            for i in (0..count / 2 * 2).step_by(2) {
                sink.line(i, i + 1, i + 1);
            }
        }
        PrimitiveMode::LineStrip | PrimitiveMode::LineLoop => {
            if count < 2 {
                return;
            }
            for i in 0..count - 1 {
                sink.line(i, i + 1, i + 1);
            }
            if mode == PrimitiveMode::LineLoop {
                sink.line(count - 1, 0, 0);
            }
        }
        PrimitiveMode::Triangles => {
            for i in (0..count / 3 * 3).step_by(3) {
                let e = [edge_flag(i), edge_flag(i + 1), edge_flag(i + 2)];
                sink.triangle([i, i + 1, i + 2], i + 2, e);
            }
        }
        PrimitiveMode::TriangleStrip => {
            for i in 0..count.saturating_sub(2) {
                // Odd triangles swap their first two vertices to keep the winding.
                let v = if i % 2 == 0 { [i, i + 1, i + 2] } else { [i + 1, i, i + 2] };
                sink.triangle(v, i + 2, [true; 3]);
            }
        }
        PrimitiveMode::TriangleFan => {
            for i in 1..count.saturating_sub(1) {
                sink.triangle([0, i, i + 1], i + 1, [true; 3]);
            }
        }
        PrimitiveMode::Quads => {
            for q in (0..count / 4 * 4).step_by(4) {
                let e = |k: usize| edge_flag(q + k);
                let edges = [e(0), e(1), e(2), e(3)];
                match diagonal {
                    QuadDiagonal::V0V2 => quad(sink, [q, q + 1, q + 2, q + 3], q + 3, edges),
                    QuadDiagonal::V1V3 => {
                        // The same split, starting from the quad's second vertex.
                        let rotated = [edges[1], edges[2], edges[3], edges[0]];
                        quad(sink, [q + 1, q + 2, q + 3, q], q + 3, rotated)
                    }
                }
            }
        }
        PrimitiveMode::QuadStrip => {
            let mut i = 0;
            while i + 3 < count {
                // The quad's outline runs i, i+1, i+3, i+2.
                quad(sink, [i, i + 1, i + 3, i + 2], i + 3, [true; 4]);
                i += 2;
            }
        }
        PrimitiveMode::Polygon => {
            if count < 3 {
                return;
            }
            for i in 1..count - 1 {
                let boundary = [
                    i == 1 && edge_flag(0),
                    edge_flag(i),
                    i == count - 2 && edge_flag(count - 1),
                ];
                sink.triangle([0, i, i + 1], 0, boundary);
            }
        }
    }
}

/// A row of glEvalMesh2(GL_FILL): the quad strip of GL 2.1 §5.1, each quad
/// (2i, 2i+1, 2i+3, 2i+2) split on 2i+1–2i+2 into (2i, 2i+1, 2i+2) and
/// (2i+2, 2i+1, 2i+3), the triangles, vertex order and diagonal of the
/// triangle strip Mesa draws for it; the provoking vertex and the boundary
/// edges (the diagonal is not one) are the quad strip's.
pub fn assemble_mesh_row(count: usize, sink: &mut impl PrimitiveSink) {
    let mut i = 0;
    while i + 3 < count {
        sink.triangle([i, i + 1, i + 2], i + 3, [true, false, true]);
        sink.triangle([i + 2, i + 1, i + 3], i + 3, [false, true, true]);
        i += 2;
    }
}

/// Splits the quad with outline `v` (in order) into (0,1,2) and (0,2,3);
/// `edges[k]` is the boundary flag of the edge from `v[k]` to `v[k+1]`.
fn quad(sink: &mut impl PrimitiveSink, v: [usize; 4], provoking: usize, edges: [bool; 4]) {
    sink.triangle([v[0], v[1], v[2]], provoking, [edges[0], edges[1], false]);
    sink.triangle([v[0], v[2], v[3]], provoking, [false, edges[2], edges[3]]);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Default)]
    struct Recorder {
        points: Vec<usize>,
        lines: Vec<(usize, usize, usize)>,
        triangles: Vec<([usize; 3], usize, [bool; 3])>,
    }

    impl PrimitiveSink for Recorder {
        fn point(&mut self, v: usize) {
            self.points.push(v);
        }
        fn line(&mut self, a: usize, b: usize, p: usize) {
            self.lines.push((a, b, p));
        }
        fn triangle(&mut self, v: [usize; 3], p: usize, e: [bool; 3]) {
            self.triangles.push((v, p, e));
        }
    }

    fn run(mode: PrimitiveMode, n: usize) -> Recorder {
        let mut r = Recorder::default();
        assemble(mode, n, QuadDiagonal::V0V2, |_| true, &mut r);
        r
    }

    /// 1-based provoking vertices of GL 2.1 table 2.12, checked per mode.
    #[test]
    fn provoking_vertex_of_every_mode() {
        assert_eq!(run(PrimitiveMode::Points, 3).points, vec![0, 1, 2]);
        let lines: Vec<usize> = run(PrimitiveMode::Lines, 5).lines.iter().map(|l| l.2).collect();
        assert_eq!(lines, vec![1, 3]); // 2i
        let strip: Vec<usize> = run(PrimitiveMode::LineStrip, 4).lines.iter().map(|l| l.2).collect();
        assert_eq!(strip, vec![1, 2, 3]); // i+1
        let lp = run(PrimitiveMode::LineLoop, 3).lines;
        assert_eq!(lp, vec![(0, 1, 1), (1, 2, 2), (2, 0, 0)]); // closing segment: vertex 1
        let tris: Vec<usize> = run(PrimitiveMode::Triangles, 7).triangles.iter().map(|t| t.1).collect();
        assert_eq!(tris, vec![2, 5]); // 3i
        let ts: Vec<usize> = run(PrimitiveMode::TriangleStrip, 5).triangles.iter().map(|t| t.1).collect();
        assert_eq!(ts, vec![2, 3, 4]); // i+2
        let tf: Vec<usize> = run(PrimitiveMode::TriangleFan, 5).triangles.iter().map(|t| t.1).collect();
        assert_eq!(tf, vec![2, 3, 4]); // i+2
        let q: Vec<usize> = run(PrimitiveMode::Quads, 9).triangles.iter().map(|t| t.1).collect();
        assert_eq!(q, vec![3, 3, 7, 7]); // 4i
        let qs: Vec<usize> = run(PrimitiveMode::QuadStrip, 7).triangles.iter().map(|t| t.1).collect();
        assert_eq!(qs, vec![3, 3, 5, 5]); // 2i+2
        let p: Vec<usize> = run(PrimitiveMode::Polygon, 5).triangles.iter().map(|t| t.1).collect();
        assert_eq!(p, vec![0, 0, 0]); // 1
    }

    #[test]
    fn strips_keep_their_winding() {
        let ts = run(PrimitiveMode::TriangleStrip, 4).triangles;
        assert_eq!(ts[0].0, [0, 1, 2]);
        assert_eq!(ts[1].0, [2, 1, 3]);
    }

    #[test]
    fn polygon_edge_flags_mark_only_the_outline() {
        let mut r = Recorder::default();
        assemble(PrimitiveMode::Polygon, 5, QuadDiagonal::V0V2, |i| i != 2, &mut r);
        // Outline edges: 0-1, 1-2, 2-3 (flag of vertex 2 is off), 3-4, 4-0.
        let boundary: Vec<[bool; 3]> = r.triangles.iter().map(|t| t.2).collect();
        assert_eq!(boundary, vec![[true, true, false], [false, false, false], [false, true, true]]);
        let mut q = Recorder::default();
        assemble(PrimitiveMode::Quads, 4, QuadDiagonal::V0V2, |_| true, &mut q);
        assert_eq!(q.triangles[0], ([0, 1, 2], 3, [true, true, false]));
        assert_eq!(q.triangles[1], ([0, 2, 3], 3, [false, true, true]));
        let mut q = Recorder::default();
        assemble(PrimitiveMode::Quads, 4, QuadDiagonal::V1V3, |_| true, &mut q);
        assert_eq!(q.triangles[0], ([1, 2, 3], 3, [true, true, false]));
        assert_eq!(q.triangles[1], ([1, 3, 0], 3, [false, true, true]));
    }

    #[test]
    fn incomplete_primitives_are_dropped() {
        assert!(run(PrimitiveMode::Lines, 1).lines.is_empty());
        assert!(run(PrimitiveMode::Triangles, 2).triangles.is_empty());
        assert!(run(PrimitiveMode::Quads, 3).triangles.is_empty());
        assert!(run(PrimitiveMode::Polygon, 2).triangles.is_empty());
        assert!(run(PrimitiveMode::LineLoop, 1).lines.is_empty());
    }

    #[test]
    fn mesh_rows_are_quad_strips_split_like_mesa_triangle_strips() {
        let mut r = Recorder::default();
        assemble_mesh_row(6, &mut r);
        assert_eq!(
            r.triangles,
            vec![
                ([0, 1, 2], 3, [true, false, true]),
                ([2, 1, 3], 3, [false, true, true]),
                ([2, 3, 4], 5, [true, false, true]),
                ([4, 3, 5], 5, [false, true, true]),
            ]
        );
        let mut odd = Recorder::default();
        assemble_mesh_row(3, &mut odd);
        assert!(odd.triangles.is_empty());
    }
}
