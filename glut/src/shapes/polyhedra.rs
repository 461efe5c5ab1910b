//! The platonic solids and the rhombic dodecahedron, with freeglut's tables:
//! every face gets its own copies of its corners carrying the face normal.
//! Triangular faces are drawn in order as GL_TRIANGLES; quads and pentagons
//! are split into triangles by a fixed fan-like pattern; wire faces are
//! GL_LINE_LOOPs.

use super::data::*;
use super::submit::{self, Mesh};
use crate::gl;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Solid {
    Cube,
    Dodecahedron,
    Icosahedron,
    Octahedron,
    RhombicDodecahedron,
    Tetrahedron,
}

/// Triangle corners for one quad / pentagon face (indices into the face's corners).
const QUAD_TRIS: [u16; 6] = [0, 1, 2, 0, 2, 3];
const PENTAGON_TRIS: [u16; 9] = [0, 1, 2, 0, 2, 4, 4, 2, 3];

struct Table {
    verts: &'static [[f32; 3]],
    norms: &'static [[f32; 3]],
    faces: Vec<&'static [u8]>,
}

fn table(s: Solid) -> Table {
    fn t<const E: usize>(v: &'static [[f32; 3]], n: &'static [[f32; 3]], f: &'static [[u8; E]]) -> Table {
        Table { verts: v, norms: n, faces: f.iter().map(|x| &x[..]).collect() }
    }
    match s {
        Solid::Cube => t(&CUBE_V, &CUBE_N, &CUBE_FACES),
        Solid::Dodecahedron => t(&DODECAHEDRON_V, &DODECAHEDRON_N, &DODECAHEDRON_FACES),
        Solid::Icosahedron => t(&ICOSAHEDRON_V, &ICOSAHEDRON_N, &ICOSAHEDRON_FACES),
        Solid::Octahedron => t(&OCTAHEDRON_V, &OCTAHEDRON_N, &OCTAHEDRON_FACES),
        Solid::RhombicDodecahedron => t(&RHOMBICDODECAHEDRON_V, &RHOMBICDODECAHEDRON_N, &RHOMBICDODECAHEDRON_FACES),
        Solid::Tetrahedron => t(&TETRAHEDRON_V, &TETRAHEDRON_N, &TETRAHEDRON_FACES),
    }
}

/// Per-face vertices and normals, and the triangle indices when faces have
/// more than three corners. Returns (mesh, corners per face, triangle indices).
pub fn build(s: Solid) -> (Mesh, usize, Option<Vec<u16>>) {
    let t = table(s);
    let edges = t.faces[0].len();
    let mut mesh = Mesh::default();
    for (f, face) in t.faces.iter().enumerate() {
        for &vi in face.iter() {
            mesh.push(t.verts[vi as usize], t.norms[f]);
        }
    }
    let pattern: &[u16] = match edges {
        4 => &QUAD_TRIS,
        5 => &PENTAGON_TRIS,
        _ => &[],
    };
    let tris = (!pattern.is_empty()).then(|| {
        (0..t.faces.len())
            .flat_map(|f| pattern.iter().map(move |&k| (f * edges) as u16 + k))
            .collect()
    });
    (mesh, edges, tris)
}

pub fn draw(s: Solid, scale: f32, wire: bool) {
    let (mut mesh, edges, tris) = build(s);
    if scale != 1.0 {
        for v in &mut mesh.verts {
            *v = [scale * v[0], scale * v[1], scale * v[2]];
        }
    }
    let faces = mesh.verts.len() / edges;
    if wire {
        submit::wire(&mesh, None, faces, edges, gl::LINE_LOOP, None);
    } else {
        let n = tris.as_ref().map_or(mesh.verts.len(), |t| t.len());
        submit::solid(&mesh, tris.as_deref(), 1, n);
    }
}

/// Sierpinski sponge: `levels` recursive subdivisions of the tetrahedron,
/// offset and scale as freeglut computes them (offsets in double, vertices
/// in float).
pub fn sponge(levels: i32, offset: [f64; 3], scale: f32, wire: bool) {
    if levels < 0 {
        return;
    }
    let mut mesh = Mesh::default();
    sponge_into(levels, offset, scale, &mut mesh);
    if wire {
        submit::wire(&mesh, None, mesh.verts.len() / 3, 3, gl::LINE_LOOP, None);
    } else {
        submit::solid(&mesh, None, 1, 0);
    }
}

fn sponge_into(levels: i32, offset: [f64; 3], scale: f32, mesh: &mut Mesh) {
    if levels == 0 {
        for (f, face) in TETRAHEDRON_FACES.iter().enumerate() {
            for &vi in face {
                let v = TETRAHEDRON_V[vi as usize];
                let p = [
                    offset[0] as f32 + scale * v[0],
                    offset[1] as f32 + scale * v[1],
                    offset[2] as f32 + scale * v[2],
                ];
                mesh.push(p, TETRAHEDRON_N[f]);
            }
        }
        return;
    }
    let half = (scale as f64 / 2.0) as f32;
    for v in TETRAHEDRON_V.iter() {
        let local = [
            offset[0] + (half * v[0]) as f64,
            offset[1] + (half * v[1]) as f64,
            offset[2] + (half * v[2]) as f64,
        ];
        sponge_into(levels - 1, local, half, mesh);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn face_counts_and_triangulation() {
        let cases = [
            (Solid::Cube, 6, 4, 36),
            (Solid::Dodecahedron, 12, 5, 108),
            (Solid::Icosahedron, 20, 3, 60),
            (Solid::Octahedron, 8, 3, 24),
            (Solid::RhombicDodecahedron, 12, 4, 72),
            (Solid::Tetrahedron, 4, 3, 12),
        ];
        for (s, faces, edges, tri_corners) in cases {
            let (mesh, e, tris) = build(s);
            assert_eq!(e, edges, "{s:?}");
            assert_eq!(mesh.verts.len(), faces * edges, "{s:?}");
            assert_eq!(tris.map_or(mesh.verts.len(), |t| t.len()), tri_corners, "{s:?}");
        }
    }

    /// Every triangle winds counter-clockwise seen from outside: its
    /// geometric normal points along the face normal.
    #[test]
    fn triangles_face_outwards() {
        for s in [Solid::Cube, Solid::Dodecahedron, Solid::Icosahedron, Solid::Octahedron,
                  Solid::RhombicDodecahedron, Solid::Tetrahedron] {
            let (mesh, _, tris) = build(s);
            let idx: Vec<usize> = tris.map_or((0..mesh.verts.len()).collect(), |t| t.iter().map(|&i| i as usize).collect());
            for t in idx.chunks(3) {
                let [a, b, c] = [mesh.verts[t[0]], mesh.verts[t[1]], mesh.verts[t[2]]];
                let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
                let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
                let g = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
                let n = mesh.norms[t[0]];
                assert!(g[0] * n[0] + g[1] * n[1] + g[2] * n[2] > 0.0, "{s:?} triangle {t:?}");
            }
        }
    }

    #[test]
    fn sponge_has_four_to_the_levels_tetrahedra() {
        let mut m = Mesh::default();
        sponge_into(2, [0.0; 3], 1.0, &mut m);
        assert_eq!(m.verts.len(), 16 * 12);
    }
}
