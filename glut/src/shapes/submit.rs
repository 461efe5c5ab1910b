//! How a shape reaches the GL.
//!
//! freeglut 3.x (fixed-function path) puts vertices and normals in client
//! arrays and calls glDrawArrays/glDrawElements. We submit the very same
//! vertices, in the same order, with the same primitive types, through
//! glBegin/glNormal/glVertex/glEnd instead: the GL turns both into the same
//! primitives, and immediate mode is the first thing any GL 1.x
//! implementation (fixedgl included) can draw.
//!
//! Two side effects are reproduced so the state after a shape matches
//! freeglut on Mesa: the current normal (and texture coordinate, for the
//! teapot set) is what it was before the call (Mesa does not update current
//! values from arrays), and the vertex, normal (and texture-coordinate)
//! arrays are left disabled, as freeglut's glDisableClientState calls leave
//! them. While a display list is being compiled the restore is skipped
//! (a glGet is not compiled, so its value would be frozen into the list).

use crate::gl;

const LIST_INDEX: u32 = 0x0B33;

/// Vertex data of one shape: positions, normals and optional texture coordinates.
#[derive(Default, Clone, Debug)]
pub struct Mesh {
    pub verts: Vec<[f32; 3]>,
    pub norms: Vec<[f32; 3]>,
    pub texcs: Option<Vec<[f32; 2]>>,
}

impl Mesh {
    pub fn push(&mut self, v: [f32; 3], n: [f32; 3]) {
        self.verts.push(v);
        self.norms.push(n);
    }

    fn emit(&self, i: usize) {
        let (Some(v), Some(n)) = (self.verts.get(i), self.norms.get(i)) else { return };
        if let Some(t) = self.texcs.as_ref().and_then(|t| t.get(i)) {
            gl::tex_coord2(t);
        }
        gl::normal3(n);
        gl::vertex3(v);
    }

    fn run(&self, mode: u32, indices: impl Iterator<Item = usize>) {
        gl::begin(mode);
        for i in indices {
            self.emit(i);
        }
        gl::end();
    }
}

/// Keeps the current normal/texcoord across a shape, and leaves the client
/// arrays disabled afterwards (see the module doc).
fn preserving_state(textured: bool, draw: impl FnOnce()) {
    let compiling = gl::get_float4(LIST_INDEX)[0] != 0.0;
    let normal = (!compiling).then(|| gl::get_float4(gl::CURRENT_NORMAL));
    let texc = (!compiling && textured).then(|| gl::get_float4(gl::CURRENT_TEXTURE_COORDS));
    draw();
    if let Some(n) = normal {
        gl::normal3(&[n[0], n[1], n[2]]);
    }
    gl::disable_client_state(gl::VERTEX_ARRAY);
    gl::disable_client_state(gl::NORMAL_ARRAY);
    if textured {
        gl::disable_client_state(gl::TEXTURE_COORD_ARRAY);
        if let Some(t) = texc {
            gl::tex_coord2(&[t[0], t[1]]);
        }
    }
}

/// Filled shape. Without indices, all vertices as GL_TRIANGLES; with
/// indices, `parts` triangle strips of `per_part` indices, or one
/// GL_TRIANGLES list when `parts` is 1.
pub fn solid(mesh: &Mesh, indices: Option<&[u16]>, parts: usize, per_part: usize) {
    preserving_state(mesh.texcs.is_some(), || match indices {
        None => mesh.run(gl::TRIANGLES, 0..mesh.verts.len()),
        Some(idx) if parts > 1 => {
            for part in idx.chunks(per_part.max(1)).take(parts) {
                mesh.run(gl::TRIANGLE_STRIP, part.iter().map(|&i| i as usize));
            }
        }
        Some(idx) => mesh.run(gl::TRIANGLES, idx.iter().take(per_part).map(|&i| i as usize)),
    });
}

/// Wire shape: `parts` primitives of `per_part` vertices in `mode` (taken in
/// order, or through `indices`), then optionally a second family of line
/// loops through `indices2`.
pub fn wire(
    mesh: &Mesh,
    indices: Option<&[u16]>,
    parts: usize,
    per_part: usize,
    mode: u32,
    second: Option<(&[u16], usize, usize)>,
) {
    preserving_state(false, || {
        for p in 0..parts {
            let range = p * per_part..(p + 1) * per_part;
            match indices {
                None => mesh.run(mode, range),
                Some(idx) => mesh.run(mode, idx[range].iter().map(|&i| i as usize)),
            }
        }
        if let Some((idx2, parts2, per2)) = second {
            for p in 0..parts2 {
                mesh.run(gl::LINE_LOOP, idx2[p * per2..(p + 1) * per2].iter().map(|&i| i as usize));
            }
        }
    });
}
