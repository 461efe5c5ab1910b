//! Camera and projection helpers, computed as SGI's GLU computes them
//! (the same precision at each step: gluLookAt works in float, the rest in
//! double), so the matrices handed to the GL are the same bits.

use crate::gl;

/// Column-major 4×4 matrices, as GL stores them.
pub type Mat4 = [f64; 16];

pub fn perspective_matrix(fovy: f64, aspect: f64, near: f64, far: f64) -> Option<Mat4> {
    let radians = fovy / 2.0 * std::f64::consts::PI / 180.0;
    let dz = far - near;
    let sine = radians.sin();
    if dz == 0.0 || sine == 0.0 || aspect == 0.0 {
        return None;
    }
    let cot = radians.cos() / sine;
    let mut m = identity();
    m[0] = cot / aspect;
    m[5] = cot;
    m[10] = -(far + near) / dz;
    m[11] = -1.0;
    m[14] = -2.0 * near * far / dz;
    m[15] = 0.0;
    Some(m)
}

pub fn perspective(fovy: f64, aspect: f64, near: f64, far: f64) {
    if let Some(m) = perspective_matrix(fovy, aspect, near, far) {
        gl::mult_matrixd(&m);
    }
}

pub fn identity() -> Mat4 {
    let mut m = [0.0; 16];
    for i in 0..4 {
        m[i * 5] = 1.0;
    }
    m
}

fn normalize(v: &mut [f32; 3]) {
    let r = ((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) as f64).sqrt() as f32;
    if r == 0.0 {
        return;
    }
    for c in v.iter_mut() {
        *c /= r;
    }
}

fn cross(a: &[f32; 3], b: &[f32; 3]) -> [f32; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// The rotation part of gluLookAt (float, column-major).
pub fn look_at_matrix(eye: [f64; 3], center: [f64; 3], up: [f64; 3]) -> [f32; 16] {
    let mut f = [(center[0] - eye[0]) as f32, (center[1] - eye[1]) as f32, (center[2] - eye[2]) as f32];
    let up = [up[0] as f32, up[1] as f32, up[2] as f32];
    normalize(&mut f);
    let mut s = cross(&f, &up);
    normalize(&mut s);
    let u = cross(&s, &f);
    let mut m = [0.0f32; 16];
    m[15] = 1.0;
    for i in 0..3 {
        m[i * 4] = s[i];
        m[i * 4 + 1] = u[i];
        m[i * 4 + 2] = -f[i];
    }
    m
}

pub fn look_at(eye: [f64; 3], center: [f64; 3], up: [f64; 3]) {
    gl::mult_matrixf(&look_at_matrix(eye, center, up));
    gl::translated(-eye[0], -eye[1], -eye[2]);
}

pub fn ortho2d(l: f64, r: f64, b: f64, t: f64) {
    gl::ortho(l, r, b, t, -1.0, 1.0);
}

pub fn pick_matrix(x: f64, y: f64, dx: f64, dy: f64, vp: [i32; 4]) {
    if dx <= 0.0 || dy <= 0.0 {
        return;
    }
    let (vx, vy, vw, vh) = (vp[0] as f64, vp[1] as f64, vp[2] as f64, vp[3] as f64);
    gl::translatef(((vw - 2.0 * (x - vx)) / dx) as f32, ((vh - 2.0 * (y - vy)) / dy) as f32, 0.0);
    gl::scalef((vw / dx) as f32, (vh / dy) as f32, 1.0);
}

fn mul_vec(m: &Mat4, v: [f64; 4]) -> [f64; 4] {
    let mut out = [0.0; 4];
    for (i, o) in out.iter_mut().enumerate() {
        *o = v[0] * m[i] + v[1] * m[4 + i] + v[2] * m[8 + i] + v[3] * m[12 + i];
    }
    out
}

/// r = a·b in GLU's convention (rows of the C arrays), i.e. the matrix
/// that applies `a` first when used on column vectors... as SGI computes it.
fn mul_mat(a: &Mat4, b: &Mat4) -> Mat4 {
    let mut r = [0.0; 16];
    for i in 0..4 {
        for j in 0..4 {
            r[i * 4 + j] = a[i * 4] * b[j] + a[i * 4 + 1] * b[4 + j] + a[i * 4 + 2] * b[8 + j] + a[i * 4 + 3] * b[12 + j];
        }
    }
    r
}

/// Inverse by cofactors (the expansion SGI's GLU uses); `None` when singular.
pub fn invert(m: &Mat4) -> Option<Mat4> {
    let mut inv = [0.0f64; 16];
    inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] + m[9] * m[7] * m[14] + m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
    inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] - m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
    inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] + m[8] * m[7] * m[13] + m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
    inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] - m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
    inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] - m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
    inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] + m[8] * m[3] * m[14] + m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
    inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] - m[8] * m[3] * m[13] - m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
    inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] + m[8] * m[2] * m[13] + m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
    inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] + m[5] * m[3] * m[14] + m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
    inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] - m[4] * m[3] * m[14] - m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
    inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] + m[4] * m[3] * m[13] + m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
    inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] - m[4] * m[2] * m[13] - m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
    inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] - m[5] * m[3] * m[10] - m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
    inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] + m[4] * m[3] * m[10] + m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
    inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] - m[4] * m[3] * m[9] - m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
    inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] + m[4] * m[2] * m[9] + m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
    let det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
    if det == 0.0 {
        return None;
    }
    let det = 1.0 / det;
    Some(inv.map(|x| x * det))
}

pub fn project(obj: [f64; 3], model: &Mat4, proj: &Mat4, vp: [i32; 4]) -> Option<[f64; 3]> {
    let eye = mul_vec(model, [obj[0], obj[1], obj[2], 1.0]);
    let mut c = mul_vec(proj, eye);
    if c[3] == 0.0 {
        return None;
    }
    for i in 0..3 {
        c[i] /= c[3];
        c[i] = c[i] * 0.5 + 0.5;
    }
    Some([c[0] * vp[2] as f64 + vp[0] as f64, c[1] * vp[3] as f64 + vp[1] as f64, c[2]])
}

pub fn unproject4(win: [f64; 4], model: &Mat4, proj: &Mat4, vp: [i32; 4], range: Option<(f64, f64)>) -> Option<[f64; 4]> {
    let m = invert(&mul_mat(model, proj))?;
    let mut v = win;
    v[0] = (v[0] - vp[0] as f64) / vp[2] as f64;
    v[1] = (v[1] - vp[1] as f64) / vp[3] as f64;
    if let Some((n, f)) = range {
        v[2] = (v[2] - n) / (f - n);
    }
    for c in v.iter_mut().take(3) {
        *c = *c * 2.0 - 1.0;
    }
    let out = mul_vec(&m, v);
    (out[3] != 0.0).then_some(out)
}

pub fn unproject(win: [f64; 3], model: &Mat4, proj: &Mat4, vp: [i32; 4]) -> Option<[f64; 3]> {
    let o = unproject4([win[0], win[1], win[2], 1.0], model, proj, vp, None)?;
    Some([o[0] / o[3], o[1] / o[3], o[2] / o[3]])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn project_then_unproject_round_trips() {
        let proj = perspective_matrix(60.0, 1.5, 1.0, 100.0).unwrap();
        let mut model = identity();
        model[14] = -5.0;
        let vp = [0, 0, 300, 200];
        let w = project([0.3, -0.2, 0.5], &model, &proj, vp).unwrap();
        let o = unproject(w, &model, &proj, vp).unwrap();
        for (a, b) in o.iter().zip([0.3, -0.2, 0.5]) {
            assert!((a - b).abs() < 1e-9, "{o:?}");
        }
        assert!((w[0] - 150.0).abs() < 60.0 && w[2] > 0.0 && w[2] < 1.0);
    }

    #[test]
    fn perspective_rejects_degenerate_input_and_inverse_of_identity() {
        assert!(perspective_matrix(60.0, 0.0, 1.0, 10.0).is_none());
        assert!(perspective_matrix(60.0, 1.0, 2.0, 2.0).is_none());
        assert_eq!(invert(&identity()), Some(identity()));
        assert!(invert(&[0.0; 16]).is_none());
    }

    #[test]
    fn look_at_down_negative_z_is_identity() {
        let m = look_at_matrix([0.0; 3], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]);
        let id: Vec<f32> = identity().iter().map(|&x| x as f32).collect();
        assert_eq!(&m[..], &id[..]);
    }
}
