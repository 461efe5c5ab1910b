//! The teapot, teacup and teaspoon: bicubic Bézier patches evaluated on a
//! fixed grid (8×8 samples per patch when solid, 10×10 when wire), in the
//! float arithmetic and order freeglut 3.x uses, so vertices and normals are
//! the same bits.
//!
//! The original 270° x-rotation, ½ scale and z-offset are folded into the
//! control points. The first six teapot/teacup patches are copied to the other
//! three quadrants by 90° rotations about y, the rest mirrored in z (rows
//! reversed to keep the winding). Normals come from the cross product of the
//! two tangents; two teapot patches (lid top, bottom centre) have a degenerate
//! first row whose normals are replaced by ±y.
//!
//! Like freeglut, normals (and indices, texture coordinates) are made on the
//! first call and kept; later calls with another size only re-evaluate the
//! vertices. So the normals always come from the size of the first call.

use super::data::*;
use super::submit::{self, Mesh};
use crate::gl;
use std::sync::Mutex;

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Set {
    Teapot,
    Teacup,
    Teaspoon,
}

struct Spec {
    cp: &'static [[f32; 3]],
    patches: &'static [[u16; 16]],
    normal_fix: bool,
    rot_flip: bool,
    z_offset: f32,
}

fn spec(set: Set) -> Spec {
    match set {
        Set::Teapot => Spec { cp: &TEAPOT_CP, patches: &TEAPOT_PATCHES, normal_fix: true, rot_flip: true, z_offset: 1.575 },
        Set::Teacup => Spec { cp: &TEACUP_CP, patches: &TEACUP_PATCHES, normal_fix: false, rot_flip: true, z_offset: 1.5121 },
        Set::Teaspoon => Spec { cp: &TEASPOON_CP, patches: &TEASPOON_PATCHES, normal_fix: false, rot_flip: false, z_offset: -0.0315 },
    }
}

/// Bernstein basis of degree 3 and its derivative at x, for basis i.
fn bernstein3(i: usize, x: f32) -> (f32, f32) {
    let inv = 1.0f32 - x;
    match i {
        0 => {
            let t = inv * inv;
            (inv * t, -3.0 * t)
        }
        1 => {
            let t = inv * inv;
            (3.0 * x * t, 3.0 * t - 6.0 * x * inv)
        }
        2 => {
            let t = x * x;
            (3.0 * t * inv, 6.0 * x * inv - 3.0 * t)
        }
        3 => {
            let t = x * x;
            (x * t, 3.0 * t)
        }
        _ => (0.0, 0.0),
    }
}

fn basis(n: usize) -> (Vec<[f32; 4]>, Vec<[f32; 4]>) {
    let mut b0 = vec![[0.0f32; 4]; n];
    let mut b1 = vec![[0.0f32; 4]; n];
    for s in 0..n {
        let x = s as f32 / (n as f32 - 1.0);
        for i in 0..4 {
            (b0[s][i], b1[s][i]) = bernstein3(i, x);
        }
    }
    (b0, b1)
}

/// Appends the rotated (copies = 4) or mirrored (copies = 2) versions of the
/// last patch's `n`×`n` values to `vals`.
fn replicate(copies: usize, n: usize, vals: &mut Vec<[f32; 3]>) {
    let start = vals.len() - n * n;
    let patch: Vec<[f32; 3]> = vals[start..].to_vec();
    match copies {
        4 => {
            vals.extend(patch.iter().map(|p| [p[2], p[1], -p[0]]));
            vals.extend(patch.iter().map(|p| [-p[0], p[1], -p[2]]));
            vals.extend(patch.iter().map(|p| [-p[2], p[1], p[0]]));
        }
        2 => {
            for u in 0..n {
                let row = &patch[(n - u - 1) * n..(n - u) * n];
                vals.extend(row.iter().map(|p| [p[0], p[1], -p[2]]));
            }
        }
        _ => {}
    }
}

/// Evaluates one patch on the n×n grid: positions, and normals when asked.
fn eval_patch(cp: &[[[f32; 3]; 4]; 4], b0: &[[f32; 4]], b1: &[[f32; 4]], with_normals: bool) -> (Vec<[f32; 3]>, Vec<[f32; 3]>) {
    let n = b0.len();
    let mut verts = Vec::with_capacity(n * n);
    let mut norms = Vec::with_capacity(if with_normals { n * n } else { 0 });
    for u in 0..n {
        for v in 0..n {
            let mut p = [0.0f32; 3];
            let mut tan1 = [0.0f32; 3];
            let mut tan2 = [0.0f32; 3];
            for i in 0..4 {
                let mut v0 = [0.0f32; 3];
                let mut v1 = [0.0f32; 3];
                for j in 0..4 {
                    for k in 0..3 {
                        v0[k] += b0[v][j] * cp[i][j][k];
                        v1[k] += b1[v][j] * cp[i][j][k];
                    }
                }
                for k in 0..3 {
                    p[k] += b0[u][i] * v0[k];
                    tan1[k] += b0[u][i] * v1[k];
                    tan2[k] += b1[u][i] * v0[k];
                }
            }
            verts.push(p);
            if with_normals {
                let mut nn = [
                    tan1[1] * tan2[2] - tan1[2] * tan2[1],
                    tan1[2] * tan2[0] - tan1[0] * tan2[2],
                    tan1[0] * tan2[1] - tan1[1] * tan2[0],
                ];
                let len = ((nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]) as f64).sqrt() as f32;
                for c in &mut nn {
                    *c /= len;
                }
                norms.push(nn);
            }
        }
    }
    (verts, norms)
}

struct Cache {
    scale: f32,
    mesh: Mesh,
    indices: Vec<u16>,
}

static CACHES: Mutex<[Option<Cache>; 6]> = Mutex::new([None, None, None, None, None, None]);

/// Builds the set's mesh at `scale`; normals only when `normals` is set.
fn evaluate(set: Set, scale: f32, n: usize, normals: bool) -> Mesh {
    let s = spec(set);
    let (b0, b1) = basis(n);
    let mut mesh = Mesh::default();
    for (p, patch) in s.patches.iter().enumerate() {
        let copies = if s.rot_flip { if p < 6 { 4 } else { 2 } } else { 1 };
        let fix = match (s.normal_fix, p) {
            (true, 3) => 1,
            (true, 5) => 2,
            _ => 0,
        };
        let mut cp = [[[0.0f32; 3]; 4]; 4];
        for (i, &ci) in patch.iter().enumerate() {
            let c = s.cp[ci as usize];
            cp[i / 4][i % 4] = [c[0] * scale / 2.0, (c[2] - s.z_offset) * scale / 2.0, -c[1] * scale / 2.0];
        }
        let (v, mut nn) = eval_patch(&cp, &b0, &b1, normals);
        if normals && fix != 0 {
            for x in nn.iter_mut().take(n) {
                *x = [0.0, if fix == 1 { 1.0 } else { -1.0 }, 0.0];
            }
        }
        mesh.verts.extend(v);
        replicate(copies, n, &mut mesh.verts);
        if normals {
            mesh.norms.extend(nn);
            replicate(copies, n, &mut mesh.norms);
        }
    }
    mesh
}

fn build(set: Set, scale: f32, wire: bool) -> Cache {
    let n = if wire { 10 } else { 8 };
    let mut mesh = evaluate(set, scale, n, true);
    let patches = mesh.verts.len() / (n * n);
    let mut indices = Vec::new();
    if wire {
        for p in 0..patches {
            for c in 0..n {
                indices.extend((0..n).map(|r| (n * n * p + r * n + c) as u16));
            }
        }
        for p in 0..patches {
            for r in 0..n {
                indices.extend((0..n).map(|c| (n * n * p + r * n + c) as u16));
            }
        }
    } else {
        let one: Vec<[f32; 2]> = (0..n)
            .flat_map(|r| (0..n).map(move |c| [r as f32 / (n as f32 - 1.0), c as f32 / (n as f32 - 1.0)]))
            .collect();
        mesh.texcs = Some((0..patches).flat_map(|_| one.iter().copied()).collect());
        for p in 0..patches {
            for r in 0..n - 1 {
                for c in 0..n - 1 {
                    let row1 = n * n * p + r * n + c;
                    let row2 = row1 + n;
                    indices.extend([row1, row2, row2 + 1, row1, row2 + 1, row1 + 1].map(|i| i as u16));
                }
            }
        }
    }
    Cache { scale, mesh, indices }
}

pub fn draw(set: Set, size: f32, wire: bool) {
    let scale = match set {
        Set::Teapot => size,
        _ => size / 2.5,
    };
    let slot = set as usize * 2 + wire as usize;
    let mut caches = CACHES.lock().unwrap_or_else(|e| e.into_inner());
    match &mut caches[slot] {
        Some(c) if c.scale == scale => {}
        Some(c) => {
            let n = if wire { 10 } else { 8 };
            c.mesh.verts = evaluate(set, scale, n, false).verts;
            c.scale = scale;
        }
        empty => *empty = Some(build(set, scale, wire)),
    }
    let c = caches[slot].as_ref().expect("cache filled above");
    let n = if wire { 10 } else { 8 };
    let patches = c.mesh.verts.len() / (n * n);
    if wire {
        submit::wire(&c.mesh, Some(&c.indices), patches * n * 2, n, gl::LINE_STRIP, None);
    } else {
        submit::solid(&c.mesh, Some(&c.indices), 1, c.indices.len());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn teapot_has_32_patches_and_unit_normals() {
        let c = build(Set::Teapot, 1.0, false);
        assert_eq!(c.mesh.verts.len(), 32 * 64);
        assert_eq!(c.indices.len(), 32 * 49 * 6);
        for n in &c.mesh.norms {
            let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            assert!((l - 1.0).abs() < 1e-4 || l.is_nan(), "{n:?}");
        }
        let w = build(Set::Teapot, 1.0, true);
        assert_eq!(w.mesh.verts.len(), 32 * 100);
        assert_eq!(w.indices.len(), 32 * 100 * 2);
    }

    #[test]
    fn teapot_is_mirror_symmetric_in_z() {
        let c = build(Set::Teapot, 1.0, false);
        let max_z = c.mesh.verts.iter().map(|v| v[2]).fold(f32::MIN, f32::max);
        let min_z = c.mesh.verts.iter().map(|v| v[2]).fold(f32::MAX, f32::min);
        assert!((max_z + min_z).abs() < 1e-5, "{min_z} {max_z}");
    }

    #[test]
    fn teacup_and_teaspoon_patch_counts() {
        assert_eq!(build(Set::Teacup, 1.0, false).mesh.verts.len(), 26 * 64);
        assert_eq!(build(Set::Teaspoon, 1.0, true).mesh.verts.len(), 16 * 100);
    }
}
