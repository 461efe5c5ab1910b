//! f64 4×4 matrices (column-major, as GL stores them) and small vector helpers.
//!
//! In: matrix commands' arguments. Out: products, inverses, transformed points.
//! Everything is f64; nothing is rounded to f32 anywhere in the reference.

pub type Vec3 = [f64; 3];
pub type Vec4 = [f64; 4];

/// Column-major: element (row r, column c) is `m[c * 4 + r]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mat4(pub [f64; 16]);

impl Mat4 {
    pub const IDENTITY: Mat4 =
        Mat4([1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]);

    #[inline]
    pub fn at(&self, r: usize, c: usize) -> f64 {
        self.0[c * 4 + r]
    }

    /// `self * rhs`.
    pub fn mul(&self, rhs: &Mat4) -> Mat4 {
        let mut out = [0.0; 16];
        for c in 0..4 {
            for r in 0..4 {
                out[c * 4 + r] = (0..4).map(|k| self.at(r, k) * rhs.at(k, c)).sum();
            }
        }
        Mat4(out)
    }

    /// `self * v`.
    pub fn transform(&self, v: Vec4) -> Vec4 {
        let mut out = [0.0; 4];
        for (r, o) in out.iter_mut().enumerate() {
            *o = (0..4).map(|k| self.at(r, k) * v[k]).sum();
        }
        out
    }

    /// The upper-left 3×3 times `v`.
    pub fn transform3(&self, v: Vec3) -> Vec3 {
        let mut out = [0.0; 3];
        for (r, o) in out.iter_mut().enumerate() {
            *o = (0..3).map(|k| self.at(r, k) * v[k]).sum();
        }
        out
    }

    /// `v` as a row vector times the upper-left 3×3 (how GL transforms
    /// normals by the inverse modelview).
    pub fn row_transform3(&self, v: Vec3) -> Vec3 {
        let mut out = [0.0; 3];
        for (c, o) in out.iter_mut().enumerate() {
            *o = (0..3).map(|k| v[k] * self.at(k, c)).sum();
        }
        out
    }

    /// The inverse by cofactors; `None` when singular.
    pub fn inverse(&self) -> Option<Mat4> {
        let m = |r: usize, c: usize| self.at(r, c);
        // 3×3 minor determinant without row r and column c.
        let minor = |r: usize, c: usize| {
            let rows: Vec<usize> = (0..4).filter(|&i| i != r).collect();
            let cols: Vec<usize> = (0..4).filter(|&i| i != c).collect();
            let e = |i: usize, j: usize| m(rows[i], cols[j]);
            e(0, 0) * (e(1, 1) * e(2, 2) - e(1, 2) * e(2, 1)) - e(0, 1) * (e(1, 0) * e(2, 2) - e(1, 2) * e(2, 0))
                + e(0, 2) * (e(1, 0) * e(2, 1) - e(1, 1) * e(2, 0))
        };
        let mut cof = [[0.0; 4]; 4];
        for (r, row) in cof.iter_mut().enumerate() {
            for (c, v) in row.iter_mut().enumerate() {
                let sign = if (r + c) % 2 == 0 { 1.0 } else { -1.0 };
                *v = sign * minor(r, c);
            }
        }
        let det: f64 = (0..4).map(|c| m(0, c) * cof[0][c]).sum();
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        // inverse(r, c) = cof(c, r) / det
        let mut out = [0.0; 16];
        for r in 0..4 {
            for c in 0..4 {
                out[c * 4 + r] = cof[c][r] / det;
            }
        }
        Some(Mat4(out))
    }

    pub fn translate(x: f64, y: f64, z: f64) -> Mat4 {
        let mut m = Mat4::IDENTITY;
        m.0[12] = x;
        m.0[13] = y;
        m.0[14] = z;
        m
    }

    pub fn scale(x: f64, y: f64, z: f64) -> Mat4 {
        let mut m = Mat4::IDENTITY;
        m.0[0] = x;
        m.0[5] = y;
        m.0[10] = z;
        m
    }

    /// glRotate: `angle` degrees about the axis (x, y, z), normalised first.
    pub fn rotate(angle: f64, x: f64, y: f64, z: f64) -> Mat4 {
        let len = (x * x + y * y + z * z).sqrt();
        if len == 0.0 || !len.is_finite() {
            return Mat4::IDENTITY;
        }
        let (x, y, z) = (x / len, y / len, z / len);
        let a = angle.to_radians();
        let (s, c) = a.sin_cos();
        let t = 1.0 - c;
        // Rows of the GL 2.1 §2.11.2 rotation matrix.
        let rows = [
            [x * x * t + c, x * y * t - z * s, x * z * t + y * s],
            [y * x * t + z * s, y * y * t + c, y * z * t - x * s],
            [x * z * t - y * s, y * z * t + x * s, z * z * t + c],
        ];
        let mut m = Mat4::IDENTITY;
        for (r, row) in rows.iter().enumerate() {
            for (col, v) in row.iter().enumerate() {
                m.0[col * 4 + r] = *v;
            }
        }
        m
    }

    pub fn frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Mat4 {
        let mut m = [0.0; 16];
        m[0] = 2.0 * n / (r - l);
        m[5] = 2.0 * n / (t - b);
        m[8] = (r + l) / (r - l);
        m[9] = (t + b) / (t - b);
        m[10] = -(f + n) / (f - n);
        m[11] = -1.0;
        m[14] = -2.0 * f * n / (f - n);
        Mat4(m)
    }

    pub fn ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Mat4 {
        let mut m = Mat4::IDENTITY;
        m.0[0] = 2.0 / (r - l);
        m.0[5] = 2.0 / (t - b);
        m.0[10] = -2.0 / (f - n);
        m.0[12] = -(r + l) / (r - l);
        m.0[13] = -(t + b) / (t - b);
        m.0[14] = -(f + n) / (f - n);
        m
    }
}

pub fn dot3(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub fn length3(a: Vec3) -> f64 {
    dot3(a, a).sqrt()
}

/// `a / |a|`, or zero for a zero (or non-finite) vector.
pub fn normalize3(a: Vec3) -> Vec3 {
    let l = length3(a);
    if l > 0.0 && l.is_finite() {
        [a[0] / l, a[1] / l, a[2] / l]
    } else {
        [0.0; 3]
    }
}

pub fn dot4(a: Vec4, b: Vec4) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_of_a_product_undoes_it() {
        let m = Mat4::translate(1.0, -2.0, 3.0).mul(&Mat4::rotate(33.0, 1.0, 2.0, 3.0)).mul(&Mat4::scale(2.0, 0.5, 4.0));
        let p = m.mul(&m.inverse().unwrap());
        for r in 0..4 {
            for c in 0..4 {
                let want = if r == c { 1.0 } else { 0.0 };
                assert!((p.at(r, c) - want).abs() < 1e-14, "({r},{c}) = {}", p.at(r, c));
            }
        }
        assert!(Mat4::scale(1.0, 0.0, 1.0).inverse().is_none());
    }

    #[test]
    fn rotation_about_z_by_90_maps_x_to_y() {
        let v = Mat4::rotate(90.0, 0.0, 0.0, 2.0).transform([1.0, 0.0, 0.0, 1.0]);
        assert!((v[0]).abs() < 1e-15 && (v[1] - 1.0).abs() < 1e-15);
    }
}
