//! What fixedgl keeps between draws for its memory (the span of the last
//! draw rasterized at once, transformed and projected vertices, triangle
//! lists) changes no picture: a scene drawn after a different one (and a
//! clear) equals the same scene drawn in a fresh context, byte for byte.
//! The earlier scene leaves behind what it can: a minified, mipmapped
//! textured triangle (its texture planes stay in the kept span), fog, a
//! smooth polygon (coverage); the later one draws textured lines and points
//! (whose rasterizers must not use those planes) and an untextured triangle.

#[path = "support/pixels.rs"]
mod pixels;

use fixedgl::consts::*;
use fixedgl::context::Context;
use fixedgl::enums::{Capability, PrimitiveMode};
use fixedgl::state::PixelStoreModes;
use fixedgl::texture::object::TexParam;
use fixedgl::texture::specify::TexImageArgs;
use glam::Vec4;

const W: usize = 64;
const H: usize = 48;

fn context() -> Context {
    let mut c = pixels::window_context(W, H);
    // A 16 × 16 texture with all its levels, each level its own colours.
    let modes = PixelStoreModes::default();
    let mut size = 16;
    for level in 0..5 {
        let texels: Vec<u8> = (0..size * size).flat_map(|i| [(i * 37 + level * 60) as u8, (i * 11) as u8, (200 - level * 40) as u8, 255]).collect();
        let a = TexImageArgs { dims: 2, target: GL_TEXTURE_2D, level: level as i32, internal_format: GL_RGBA as i32, width: size as i32, height: size as i32, depth: 1, border: 0, format: GL_RGBA, ty: GL_UNSIGNED_BYTE };
        c.tex_image(&a, Some(&texels), &modes).unwrap();
        size /= 2;
    }
    c.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, TexParam::Scalar(GL_LINEAR_MIPMAP_LINEAR as f64)).unwrap();
    c
}

fn vertex(c: &mut Context, x: f32, y: f32, s: f32, t: f32) {
    c.tex_coord(Vec4::new(s, t, 0.0, 1.0)).unwrap();
    c.vertex(Vec4::new(x, y, 0.0, 1.0)).unwrap();
}

/// Leaves state behind: a minified textured triangle, fog, a smooth polygon.
fn earlier_scene(c: &mut Context) {
    c.set_capability(Capability::Texture2D, true).unwrap();
    c.set_capability(Capability::Fog, true).unwrap();
    c.begin(PrimitiveMode::Triangles).unwrap();
    vertex(c, 2.0, 2.0, 0.0, 0.0);
    vertex(c, 60.0, 4.0, 9.0, 0.0);
    vertex(c, 30.0, 44.0, 4.0, 7.0);
    c.end().unwrap();
    c.set_capability(Capability::Texture2D, false).unwrap();
    c.set_capability(Capability::PolygonSmooth, true).unwrap();
    c.begin(PrimitiveMode::Triangles).unwrap();
    vertex(c, 5.0, 40.0, 0.0, 0.0);
    vertex(c, 50.0, 30.5, 0.0, 0.0);
    vertex(c, 20.3, 10.7, 0.0, 0.0);
    c.end().unwrap();
    c.set_capability(Capability::PolygonSmooth, false).unwrap();
    c.set_capability(Capability::Fog, false).unwrap();
    c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
}

/// Textured lines and points (no texture planes of their own), then an
/// untextured triangle.
fn later_scene(c: &mut Context) -> Vec<u8> {
    c.set_capability(Capability::Texture2D, true).unwrap();
    c.begin(PrimitiveMode::Lines).unwrap();
    for k in 0..12 {
        let y = 3.0 + 3.5 * k as f32;
        vertex(c, 1.0, y, 0.0, k as f32 * 0.3);
        vertex(c, 63.0, y + 2.0, 5.0 + k as f32, k as f32 * 0.3);
    }
    c.end().unwrap();
    c.begin(PrimitiveMode::Points).unwrap();
    for k in 0..40 {
        vertex(c, 1.5 + 1.5 * k as f32, 46.5, k as f32 * 0.77, 0.5);
    }
    c.end().unwrap();
    c.set_capability(Capability::Texture2D, false).unwrap();
    c.color(Vec4::new(0.2, 0.9, 0.4, 1.0)).unwrap();
    c.begin(PrimitiveMode::Triangles).unwrap();
    vertex(c, 40.0, 2.0, 0.0, 0.0);
    vertex(c, 63.0, 20.0, 0.0, 0.0);
    vertex(c, 44.0, 30.0, 0.0, 0.0);
    c.end().unwrap();
    pixels::read_rgba(c, W, H)
}

#[test]
fn a_scene_does_not_depend_on_what_was_drawn_before() {
    let fresh = later_scene(&mut context());
    let mut c = context();
    earlier_scene(&mut c);
    let after = later_scene(&mut c);
    let differing = fresh.chunks(4).zip(after.chunks(4)).filter(|(a, b)| a != b).count();
    assert_eq!(differing, 0, "{differing} pixels differ");
    assert!(fresh.chunks(4).filter(|p| p[..3] != [0, 0, 0]).count() > 300, "nothing drawn");
}
