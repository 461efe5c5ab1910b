//! Vertex arrays and immediate mode with the same data make identical pictures.
//!
//! A mesh (partly outside the view volume, so clipping and the quad split are
//! exercised, with depth test and both shade models) is drawn with
//! glBegin/glEnd, then with glDrawArrays, glDrawElements, glArrayElement,
//! glInterleavedArrays and a display list holding glDrawArrays; every picture
//! must equal the immediate-mode one byte for byte. Also the error codes of
//! the array entry points.

#[path = "support/pixels.rs"]
#[allow(dead_code)]
mod pixels;

use fixedgl::arrays::{ArrayBatch, ClientArray, ClientMemory, ClientPointer};
use fixedgl::consts::*;
use fixedgl::context::{Context, Visual};
use fixedgl::display_list::ListMode;
use fixedgl::enums::{Capability, CompareFunc, PrimitiveMode, ShadeModel};
use fixedgl::error::GlError;
use fixedgl::framebuffer::{ColorFormat, ColorLayout};
use glam::{DVec3, Vec3, Vec4};

const W: usize = 96;
const H: usize = 80;

/// Client memory for the test: one arena; address = 1 + byte offset.
struct Arena(Vec<u8>);

impl Arena {
    fn push<T: Copy>(&mut self, values: &[T], to_bytes: impl Fn(T) -> Vec<u8>) -> ClientPointer {
        while !self.0.len().is_multiple_of(8) {
            self.0.push(0);
        }
        let at = self.0.len();
        for &v in values {
            self.0.extend(to_bytes(v));
        }
        ClientPointer::from_addr(at + 1)
    }
}

impl ClientMemory for Arena {
    fn bytes(&self, pointer: ClientPointer, offset: usize, len: usize) -> Option<&[u8]> {
        let start = pointer.addr().checked_sub(1)?.checked_add(offset)?;
        self.0.get(start..start.checked_add(len)?)
    }
    fn offset(&self, pointer: ClientPointer, offset: usize) -> ClientPointer {
        ClientPointer::from_addr(pointer.addr() + offset)
    }
}

fn f32s(v: f32) -> Vec<u8> {
    v.to_ne_bytes().to_vec()
}

/// A 6×5 grid of vertices, bent in z, sticking out of the frustum on the left.
struct Mesh {
    positions: Vec<[f32; 3]>,
    colors: Vec<[u8; 4]>,
    normals: Vec<[f32; 3]>,
}

fn mesh() -> Mesh {
    let mut m = Mesh { positions: vec![], colors: vec![], normals: vec![] };
    for j in 0..5 {
        for i in 0..6 {
            let (x, y) = (-1.9 + 0.62 * i as f32 + 0.03 * j as f32, -1.1 + 0.55 * j as f32);
            m.positions.push([x, y, -0.3 * (x * 1.3).sin() + 0.2 * y]);
            m.colors.push([(40 * i + 30) as u8, (60 * j) as u8, (255 - 37 * i - 11 * j) as u8, 255]);
            m.normals.push([0.1 * i as f32, 0.2, 1.0]);
        }
    }
    m
}

/// Quad-strip order (two rows at a time) as a list of indices.
fn strip_indices() -> Vec<u32> {
    let mut v = vec![];
    for j in 0..4u32 {
        for i in 0..6u32 {
            v.push(j * 6 + i);
            v.push((j + 1) * 6 + i);
        }
    }
    v
}

/// Independent quads of the grid.
fn quad_indices() -> Vec<u32> {
    let mut v = vec![];
    for j in 0..4u32 {
        for i in 0..5u32 {
            v.extend([j * 6 + i, j * 6 + i + 1, (j + 1) * 6 + i + 1, (j + 1) * 6 + i]);
        }
    }
    v
}

fn context() -> Context {
    let mut c = Context::new(Visual { format: ColorFormat::Rgba, depth_bits: 24, stencil_bits: 8, accum_bits: 0 });
    let layout = ColorLayout { format: ColorFormat::Rgba, width: W, height: H, row_length: W, y_up: true };
    assert!(c.attach_drawable(Box::new(vec![0u8; W * H * 4]), layout));
    c.matrix_mode(fixedgl::enums::MatrixMode::Projection).unwrap();
    c.frustum(-1.0, 1.0, -0.8, 0.8, 1.5, 10.0).unwrap();
    c.matrix_mode(fixedgl::enums::MatrixMode::Modelview).unwrap();
    c.translate(DVec3::new(0.0, 0.0, -3.0)).unwrap();
    c.rotate(25.0, DVec3::new(1.0, 0.4, 0.0)).unwrap();
    c.set_capability(Capability::DepthTest, true).unwrap();
    c.depth_func(CompareFunc::Lequal).unwrap();
    c.clear_color(Vec4::new(0.1, 0.1, 0.1, 1.0)).unwrap();
    c
}

fn pixels(c: &mut Context) -> Vec<u8> {
    pixels::read_rgba(c, W, H)
}

fn clear(c: &mut Context) {
    c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
}

fn immediate(c: &mut Context, m: &Mesh, mode: PrimitiveMode, indices: &[u32]) {
    c.begin(mode).unwrap();
    for &i in indices {
        let i = i as usize;
        let col = m.colors[i];
        c.color(Vec4::new(col[0] as f32 / 255.0, col[1] as f32 / 255.0, col[2] as f32 / 255.0, 1.0)).unwrap();
        c.normal(Vec3::from_array(m.normals[i])).unwrap();
        let p = m.positions[i];
        c.vertex(Vec4::new(p[0], p[1], p[2], 1.0)).unwrap();
    }
    c.end().unwrap();
}

/// Sets up the three arrays from the arena; returns it.
fn arrays(c: &mut Context, m: &Mesh) -> Arena {
    let mut arena = Arena(Vec::new());
    let flat: Vec<f32> = m.positions.iter().flatten().copied().collect();
    let pos = arena.push(&flat, f32s);
    let col: Vec<u8> = m.colors.iter().flatten().copied().collect();
    let colp = arena.push(&col, |b| vec![b]);
    let nrm: Vec<f32> = m.normals.iter().flatten().copied().collect();
    let nrmp = arena.push(&nrm, f32s);
    c.array_pointer(ClientArray::Vertex, 3, GL_FLOAT, 0, pos).unwrap();
    c.array_pointer(ClientArray::Color, 4, GL_UNSIGNED_BYTE, 0, colp).unwrap();
    c.array_pointer(ClientArray::Normal, 3, GL_FLOAT, 12, nrmp).unwrap();
    for a in [ClientArray::Vertex, ClientArray::Color, ClientArray::Normal] {
        c.client_state(a, true).unwrap();
    }
    arena
}

/// glDrawElements(GL_UNSIGNED_SHORT) as the C layer runs it: read now, then drawn.
fn elements_batch(c: &Context, arena: &Arena, mode: u32, indices: &[u32]) -> ArrayBatch {
    let mut idx = Arena(arena.0.clone());
    let p = idx.push(&indices.iter().map(|&i| i as u16).collect::<Vec<_>>(), |v| v.to_ne_bytes().to_vec());
    c.fetch_draw_elements(mode, indices.len() as i32, GL_UNSIGNED_SHORT, p, &idx).unwrap().unwrap()
}

#[test]
fn every_array_path_matches_immediate_mode() {
    let m = mesh();
    for shade in [ShadeModel::Smooth, ShadeModel::Flat] {
        for (mode, gl_mode, indices) in [
            (PrimitiveMode::QuadStrip, GL_QUAD_STRIP, strip_indices()),
            (PrimitiveMode::Quads, GL_QUADS, quad_indices()),
            (PrimitiveMode::TriangleStrip, GL_TRIANGLE_STRIP, strip_indices()),
            (PrimitiveMode::LineStrip, GL_LINE_STRIP, strip_indices()),
        ] {
            let what = format!("{mode:?} {shade:?}");
            let mut c = context();
            c.shade_model(shade).unwrap();
            clear(&mut c);
            immediate(&mut c, &m, mode, &indices);
            let reference = pixels(&mut c);
            assert!(reference.chunks(4).filter(|p| p[0] != 26).count() > 500, "{what}: the mesh covers the picture");

            // glDrawElements.
            let mut c = context();
            c.shade_model(shade).unwrap();
            let arena = arrays(&mut c, &m);
            clear(&mut c);
            let batch = elements_batch(&c, &arena, gl_mode, &indices);
            c.draw_array_batch_now(batch.clone()).unwrap();
            assert!(pixels(&mut c) == reference, "{what}: glDrawElements differs");
            clear(&mut c);
            c.draw_array_batch(&batch).unwrap();
            assert!(pixels(&mut c) == reference, "{what}: glDrawElements (as from a list) differs");

            // glArrayElement between glBegin and glEnd.
            clear(&mut c);
            c.begin(mode).unwrap();
            for &i in &indices {
                let (v, mask) = c.fetch_element(i as i32, &arena).unwrap();
                c.array_element(&v, mask).unwrap();
            }
            c.end().unwrap();
            assert!(pixels(&mut c) == reference, "{what}: glArrayElement differs");

            // A display list holding the draw, run after the arrays changed.
            clear(&mut c);
            c.new_list(1, ListMode::Compile).unwrap();
            let batch = elements_batch(&c, &arena, gl_mode, &indices);
            c.submit(move |c| c.draw_array_batch(&batch));
            c.end_list().unwrap();
            c.client_state(ClientArray::Color, false).unwrap();
            c.call_list(1).unwrap();
            assert!(pixels(&mut c) == reference, "{what}: the display list differs");
        }
    }
}

#[test]
fn draw_arrays_and_interleaved_match_immediate_mode() {
    let m = mesh();
    let order = strip_indices();
    let mut c = context();
    clear(&mut c);
    immediate(&mut c, &m, PrimitiveMode::TriangleStrip, &order);
    let reference = pixels(&mut c);

    // The vertices laid out in drawing order, then glDrawArrays.
    let mut c = context();
    let mut arena = Arena(Vec::new());
    let mut c4ub_v3f = Vec::new();
    for &i in &order {
        c4ub_v3f.extend(m.colors[i as usize]);
        for f in m.positions[i as usize] {
            c4ub_v3f.extend(f.to_ne_bytes());
        }
    }
    let p = arena.push(&c4ub_v3f, |b| vec![b]);
    c.interleaved_arrays(GL_C4UB_V3F, 0, p, &arena).unwrap();
    assert!(c.is_enabled(Capability::ColorArray) && !c.is_enabled(Capability::NormalArray));
    clear(&mut c);
    let batch = c.fetch_draw_arrays(GL_TRIANGLE_STRIP, 0, order.len() as i32, &arena).unwrap().unwrap();
    c.draw_array_batch_now(batch).unwrap();
    assert!(pixels(&mut c) == reference, "glInterleavedArrays(GL_C4UB_V3F) + glDrawArrays differs");
}

#[test]
fn array_errors() {
    let mut c = context();
    let arena = Arena(vec![0; 64]);
    let p = ClientPointer::from_addr(1);
    assert_eq!(c.array_pointer(ClientArray::Vertex, 1, GL_FLOAT, 0, p), Err(GlError::InvalidValue));
    assert_eq!(c.array_pointer(ClientArray::Vertex, 3, GL_UNSIGNED_BYTE, 0, p), Err(GlError::InvalidEnum));
    assert_eq!(c.array_pointer(ClientArray::Vertex, 3, GL_FLOAT, -4, p), Err(GlError::InvalidValue));
    assert_eq!(c.array_pointer(ClientArray::Normal, 3, GL_UNSIGNED_SHORT, 0, p), Err(GlError::InvalidEnum));
    assert_eq!(c.array_pointer(ClientArray::Color, 2, GL_FLOAT, 0, p), Err(GlError::InvalidValue));
    assert_eq!(c.array_pointer(ClientArray::SecondaryColor, 4, GL_FLOAT, 0, p), Err(GlError::InvalidValue));
    assert_eq!(c.array_pointer(ClientArray::TexCoord, 5, GL_FLOAT, 0, p), Err(GlError::InvalidValue));
    assert_eq!(c.array_pointer(ClientArray::TexCoord, 2, GL_BYTE, 0, p), Err(GlError::InvalidEnum));
    assert_eq!(c.array_pointer(ClientArray::FogCoord, 1, GL_INT, 0, p), Err(GlError::InvalidEnum));
    assert_eq!(c.array_pointer(ClientArray::Index, 1, GL_BYTE, 0, p), Err(GlError::InvalidEnum));
    assert_eq!(c.array_pointer(ClientArray::EdgeFlag, 1, 0, -1, p), Err(GlError::InvalidValue));
    assert_eq!(c.array_pointer(ClientArray::Color, 4, GL_UNSIGNED_INT, 0, p), Ok(()));
    assert_eq!(c.query_arrays(GL_COLOR_ARRAY_TYPE), Some(fixedgl::query::Value::Ints(vec![GL_UNSIGNED_INT as i64])));
    // A failed call changes nothing.
    assert_eq!(c.arrays.get(ClientArray::Vertex).size, 4);
    assert_eq!(ClientArray::from_gl(GL_LIGHTING), Err(GlError::InvalidEnum));
    assert_eq!(ClientArray::from_gl(GL_FOG_COORD_ARRAY), Ok(ClientArray::FogCoord));

    assert_eq!(c.interleaved_arrays(GL_FLOAT, 0, p, &arena), Err(GlError::InvalidEnum));
    assert_eq!(c.interleaved_arrays(GL_V3F, -1, p, &arena), Err(GlError::InvalidValue));
    assert_eq!(c.array_pointer_value(GL_VERTEX_ARRAY), Err(GlError::InvalidEnum));

    let none = |r: Result<Option<fixedgl::arrays::ArrayBatch>, GlError>| r.map(|b| b.is_some());
    assert_eq!(none(c.fetch_draw_arrays(0x7777, 0, 3, &arena)), Err(GlError::InvalidEnum));
    assert_eq!(none(c.fetch_draw_arrays(GL_TRIANGLES, 0, -1, &arena)), Err(GlError::InvalidValue));
    assert_eq!(none(c.fetch_draw_arrays(GL_TRIANGLES, -1, 3, &arena)), Err(GlError::InvalidValue));
    // The vertex array is disabled: nothing to draw, no error.
    assert_eq!(none(c.fetch_draw_arrays(GL_TRIANGLES, 0, 3, &arena)), Ok(false));
    assert_eq!(none(c.fetch_draw_elements(GL_TRIANGLES, 3, GL_FLOAT, p, &arena)), Err(GlError::InvalidEnum));
    assert_eq!(none(c.fetch_draw_elements(GL_TRIANGLES, -3, GL_UNSIGNED_BYTE, p, &arena)), Err(GlError::InvalidValue));
    assert_eq!(none(c.fetch_draw_elements(0x7777, 3, GL_UNSIGNED_BYTE, p, &arena)), Err(GlError::InvalidEnum));
    assert_eq!(c.fetch_multi_draw_arrays(GL_POINTS, &[0, 1], &[1, -1], &arena).err(), Some(GlError::InvalidValue));
    assert_eq!(c.fetch_multi_draw_elements(GL_POINTS, &[1], GL_SHORT, &[p], &arena).err(), Some(GlError::InvalidEnum));
    assert_eq!(c.fetch_element(-1, &arena).err(), Some(GlError::InvalidValue));

    // An enabled array with a null pointer: nothing drawn, INVALID_OPERATION.
    c.array_pointer(ClientArray::Vertex, 3, GL_FLOAT, 0, ClientPointer::NULL).unwrap();
    c.client_state(ClientArray::Vertex, true).unwrap();
    assert_eq!(none(c.fetch_draw_arrays(GL_TRIANGLES, 0, 3, &arena)), Err(GlError::InvalidOperation));
    assert_eq!(none(c.fetch_draw_arrays(GL_TRIANGLES, 0, 0, &arena)), Ok(true));

    // Between glBegin and glEnd only glArrayElement is allowed.
    c.begin(PrimitiveMode::Points).unwrap();
    assert_eq!(none(c.fetch_draw_arrays(GL_TRIANGLES, 0, 0, &arena)), Err(GlError::InvalidOperation));
    assert_eq!(c.client_state(ClientArray::Color, true), Err(GlError::InvalidOperation));
    assert_eq!(c.array_pointer(ClientArray::Vertex, 3, GL_FLOAT, 0, p), Err(GlError::InvalidOperation));
    assert_eq!(c.push_client_attrib(GL_CLIENT_ALL_ATTRIB_BITS), Err(GlError::InvalidOperation));
    assert_eq!(c.push_attrib(GL_ALL_ATTRIB_BITS), Err(GlError::InvalidOperation));
    c.end().unwrap();
}

#[test]
fn enable_and_enable_client_state_are_one_switch() {
    let mut c = context();
    c.set_capability(Capability::VertexArray, true).unwrap();
    assert!(c.arrays.is_enabled(ClientArray::Vertex));
    c.client_state(ClientArray::Vertex, false).unwrap();
    assert!(!c.is_enabled(Capability::VertexArray));
    // Client arrays are client state: GL_ENABLE_BIT leaves them, the client stack restores them.
    c.push_attrib(GL_ENABLE_BIT).unwrap();
    c.push_client_attrib(GL_CLIENT_VERTEX_ARRAY_BIT).unwrap();
    c.client_state(ClientArray::Normal, true).unwrap();
    c.pop_attrib().unwrap();
    assert!(c.is_enabled(Capability::NormalArray));
    c.pop_client_attrib().unwrap();
    assert!(!c.is_enabled(Capability::NormalArray));
}
