//! Long draws are drawn in runs (`draw.rs`, `RUN_VERTICES`): the picture of a
//! draw with thousands of vertices must equal the picture of the same
//! primitives drawn one glBegin/glEnd each. Strips are checked with flat
//! shading (each triangle's colour is its provoking vertex's) and back faces
//! culled (a triangle given the wrong winding at a run boundary vanishes).

#[path = "support/pixels.rs"]
mod pixels;

use fixedgl::consts::*;
use fixedgl::context::Context;
use fixedgl::enums::{Capability, PrimitiveMode, ShadeModel};
use glam::Vec4;

const W: usize = 200;
const H: usize = 160;

fn context() -> Context {
    let mut c = pixels::window_context(W, H);
    c.shade_model(ShadeModel::Flat).unwrap();
    c.set_capability(Capability::CullFace, true).unwrap();
    c.clear(GL_COLOR_BUFFER_BIT).unwrap();
    c
}

fn pixels(c: &mut Context) -> Vec<u8> {
    pixels::read_rgba(c, W, H)
}

/// Vertex `i` of a long zig-zag: two rows of points wandering over the
/// window, each with its own colour.
fn vertex(i: usize) -> (Vec4, Vec4) {
    let column = (i / 2) as f32;
    let x = 5.0 + (column * 0.37) % (W as f32 - 10.0);
    let row = ((column * 0.37) / (W as f32 - 10.0)).floor();
    let y = 6.0 + (row * 9.0) % (H as f32 - 20.0) + if i % 2 == 0 { 0.0 } else { 7.5 };
    let color = Vec4::new((i % 7) as f32 / 6.0, (i % 11) as f32 / 10.0, (i % 13) as f32 / 12.0, 1.0);
    (Vec4::new(x, y, 0.0, 1.0), color)
}

fn emit(c: &mut Context, i: usize) {
    let (p, color) = vertex(i);
    c.color(color).unwrap();
    c.vertex(p).unwrap();
}

fn one_draw(mode: PrimitiveMode, n: usize) -> Vec<u8> {
    let mut c = context();
    c.begin(mode).unwrap();
    (0..n).for_each(|i| emit(&mut c, i));
    c.end().unwrap();
    pixels(&mut c)
}

/// The same primitives, each in a glBegin/glEnd of its own (`prims` lists
/// each primitive's vertices in drawing order).
fn separate(mode: PrimitiveMode, prims: impl Iterator<Item = Vec<usize>>) -> Vec<u8> {
    let mut c = context();
    for prim in prims {
        c.begin(mode).unwrap();
        prim.into_iter().for_each(|i| emit(&mut c, i));
        c.end().unwrap();
    }
    pixels(&mut c)
}

fn assert_same(a: &[u8], b: &[u8], what: &str) {
    let differing = a.chunks(4).zip(b.chunks(4)).filter(|(x, y)| x != y).count();
    assert_eq!(differing, 0, "{what}: {differing} pixels differ");
    // The picture is not empty: the comparison means something.
    assert!(a.chunks(4).filter(|p| p[..3] != [0, 0, 0]).count() > 1000, "{what}: nothing drawn");
}

#[test]
fn long_strips_equal_their_triangles() {
    let n = 5001;
    let strip = one_draw(PrimitiveMode::TriangleStrip, n);
    // Triangle i of a strip: (i, i+1, i+2), the odd ones reversed to keep the winding.
    let tris = (0..n - 2).map(|i| if i % 2 == 0 { vec![i, i + 1, i + 2] } else { vec![i + 1, i, i + 2] });
    assert_same(&strip, &separate(PrimitiveMode::Triangles, tris), "triangle strip");

    let quad_strip = one_draw(PrimitiveMode::QuadStrip, n - 1);
    // Each quad alone: a strip of four vertices (provoking vertex 2q + 3).
    let quads = (0..(n - 1) / 2 - 1).map(|q| (2 * q..2 * q + 4).collect());
    assert_same(&quad_strip, &separate(PrimitiveMode::QuadStrip, quads), "quad strip");
}

#[test]
fn long_lists_equal_their_primitives() {
    for (mode, per) in [(PrimitiveMode::Triangles, 3), (PrimitiveMode::Quads, 4), (PrimitiveMode::Lines, 2), (PrimitiveMode::Points, 1)] {
        // Not a multiple of the primitive size: the incomplete last one is dropped.
        let n = 4000 * per + per - 1;
        let whole = one_draw(mode, n);
        let prims = (0..n / per).map(|p| (p * per..p * per + per).collect());
        assert_same(&whole, &separate(mode, prims), &format!("{mode:?}"));
    }
}
