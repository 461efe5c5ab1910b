//! Transform: the matrix commands, and object → eye → clip coordinates.
//!
//! In: matrix commands (glLoadMatrix, glRotate, glFrustum, ...) that edit the
//! stacks, and at draw time the submitted vertices. Out: per vertex its eye
//! position, clip position and eye-space normal, computed with f32 copies of
//! the f64 matrices taken once per draw.

use glam::{DMat4, DVec3, DVec4, Mat3, Mat4, Vec3, Vec4};

use crate::context::Context;
use crate::enums::{Capability, MatrixMode};
use crate::error::{GlError, GlResult};
use crate::state::matrix;
use crate::state::texture::MAX_TEXTURE_UNITS;
use crate::state::{Viewport, MAX_CLIP_PLANES, MAX_VIEWPORT_DIM, VIEWPORT_BOUNDS};

/// The matrices of one draw, in f32.
#[derive(Copy, Clone, Debug)]
pub struct VertexTransform {
    pub modelview: Mat4,
    pub modelview_projection: Mat4,
    /// Inverse transpose of the modelview's upper 3×3.
    pub normal: Mat3,
    /// Texture matrix of each unit, `None` where it is the identity.
    pub texture: [Option<Mat4>; MAX_TEXTURE_UNITS],
}

/// The ids of the matrices a [`VertexTransform`] is made from: modelview,
/// projection and each unit's texture matrix (`MatrixStack::top_id`).
pub type MatrixIds = [u64; 2 + MAX_TEXTURE_UNITS];

impl VertexTransform {
    /// What [`VertexTransform::new`] would read, as ids: equal ids, equal
    /// transforms.
    pub fn ids(ctx: &Context) -> MatrixIds {
        let t = &ctx.transform;
        let mut ids = [0; 2 + MAX_TEXTURE_UNITS];
        (ids[0], ids[1]) = (t.modelview.top_id(), t.projection.top_id());
        for (id, stack) in ids[2..].iter_mut().zip(&t.texture) {
            *id = stack.top_id();
        }
        ids
    }

    pub fn new(ctx: &Context) -> Self {
        let mv = *ctx.transform.modelview.top();
        let p = *ctx.transform.projection.top();
        Self {
            modelview: mv.as_mat4(),
            modelview_projection: (p * mv).as_mat4(),
            normal: normal_matrix(&mv),
            texture: std::array::from_fn(|u| {
                let m = *ctx.transform.texture[u].top();
                (m != DMat4::IDENTITY).then(|| m.as_mat4())
            }),
        }
    }

    #[inline]
    pub fn eye(&self, object: Vec4) -> Vec4 {
        self.modelview * object
    }

    #[inline]
    pub fn clip(&self, object: Vec4) -> Vec4 {
        self.modelview_projection * object
    }

    /// Unit `u`'s texture matrix applied to `coord`.
    #[inline]
    pub fn texture_coord(&self, u: usize, coord: Vec4) -> Vec4 {
        match &self.texture[u] {
            Some(m) => *m * coord,
            None => coord,
        }
    }

    #[inline]
    pub fn eye_normal(&self, normal: Vec3) -> Vec3 {
        self.normal * normal
    }
}

/// The matrix that takes object normals to eye space: the inverse transpose of
/// the modelview's upper 3×3 (zero when the modelview is singular).
pub fn normal_matrix(modelview: &DMat4) -> Mat3 {
    let upper = glam::DMat3::from_mat4(*modelview);
    let det = upper.determinant();
    if det == 0.0 || !det.is_finite() {
        return Mat3::ZERO;
    }
    upper.inverse().transpose().as_mat3()
}

/// Window coordinates of a clip-space position (perspective divide + viewport).
#[inline]
/// All in f32, multiplying by 1/w, as llvmpipe does: exact ties then snap alike.
pub fn to_window(clip: Vec4, viewport: &Viewport, depth_range: (f64, f64)) -> (f32, f32, f32, f32) {
    let inv_w = 1.0 / clip.w;
    let half_w = viewport.width as f32 * 0.5;
    let half_h = viewport.height as f32 * 0.5;
    let x = clip.x * inv_w * half_w + (viewport.x as f32 + half_w);
    let y = clip.y * inv_w * half_h + (viewport.y as f32 + half_h);
    let (n, f) = (depth_range.0 as f32, depth_range.1 as f32);
    let z = clip.z * inv_w * ((f - n) * 0.5) + (n + f) * 0.5;
    (x, y, z.clamp(0.0, 1.0), inv_w)
}

/// [`to_window`] for one draw's viewport and depth range, in vector lanes:
/// the same values (each lane does the same f32 operations in the same
/// order), where the scalar form cost setup ~25 instructions a vertex.
#[derive(Copy, Clone, Debug)]
pub struct WindowTransform {
    scale: Vec4,
    offset: Vec4,
}

impl WindowTransform {
    pub fn new(viewport: &Viewport, depth_range: (f64, f64)) -> Self {
        let half_w = viewport.width as f32 * 0.5;
        let half_h = viewport.height as f32 * 0.5;
        let (n, f) = (depth_range.0 as f32, depth_range.1 as f32);
        Self {
            scale: Vec4::new(half_w, half_h, (f - n) * 0.5, 0.0),
            offset: Vec4::new(viewport.x as f32 + half_w, viewport.y as f32 + half_h, (n + f) * 0.5, 0.0),
        }
    }

    /// Window (x, y, z, 1/w) of a clip-space position, z clamped to [0, 1].
    #[inline(always)]
    pub fn apply(&self, clip: Vec4) -> Vec4 {
        let inv_w = 1.0 / clip.w;
        let p = clip * inv_w * self.scale + self.offset;
        Vec4::new(p.x, p.y, p.z.clamp(0.0, 1.0), inv_w)
    }
}

impl Context {
    /// glMatrixMode.
    pub fn matrix_mode(&mut self, mode: MatrixMode) -> GlResult {
        self.state_change()?;
        self.transform.matrix_mode = mode;
        Ok(())
    }

    fn edit_matrix(&mut self, edit: impl FnOnce(&mut DMat4)) -> GlResult {
        self.state_change()?;
        edit(self.transform.current_stack_mut(self.texture.active_unit).top_mut());
        Ok(())
    }

    /// glLoadIdentity.
    pub fn load_identity(&mut self) -> GlResult {
        self.edit_matrix(|m| *m = DMat4::IDENTITY)
    }

    /// glLoadMatrix (column-major, as GL stores it).
    pub fn load_matrix(&mut self, m: DMat4) -> GlResult {
        self.edit_matrix(|top| *top = m)
    }

    /// glMultMatrix and the other commands that post-multiply the current matrix.
    pub fn mult_matrix(&mut self, m: DMat4) -> GlResult {
        self.edit_matrix(|top| *top *= m)
    }

    pub fn translate(&mut self, v: DVec3) -> GlResult {
        self.mult_matrix(DMat4::from_translation(v))
    }

    pub fn scale(&mut self, v: DVec3) -> GlResult {
        self.mult_matrix(DMat4::from_scale(v))
    }

    pub fn rotate(&mut self, angle_degrees: f64, axis: DVec3) -> GlResult {
        self.mult_matrix(matrix::rotation(angle_degrees, axis))
    }

    pub fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        self.state_change()?;
        let m = matrix::frustum(l, r, b, t, n, f)?;
        self.mult_matrix(m)
    }

    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        self.state_change()?;
        let m = matrix::ortho(l, r, b, t, n, f)?;
        self.mult_matrix(m)
    }

    pub fn push_matrix(&mut self) -> GlResult {
        self.state_change()?;
        self.transform.current_stack_mut(self.texture.active_unit).push()
    }

    pub fn pop_matrix(&mut self) -> GlResult {
        self.state_change()?;
        self.transform.current_stack_mut(self.texture.active_unit).pop()
    }

    /// glViewport; the size is clamped to GL_MAX_VIEWPORT_DIMS and the origin
    /// to Mesa's viewport bounds.
    pub fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32) -> GlResult {
        self.state_change()?;
        if width < 0 || height < 0 {
            return Err(GlError::InvalidValue);
        }
        self.transform.viewport = Viewport {
            x: x.clamp(VIEWPORT_BOUNDS.0, VIEWPORT_BOUNDS.1),
            y: y.clamp(VIEWPORT_BOUNDS.0, VIEWPORT_BOUNDS.1),
            width: width.min(MAX_VIEWPORT_DIM),
            height: height.min(MAX_VIEWPORT_DIM),
        };
        Ok(())
    }

    /// glDepthRange (both values clamped to [0, 1]).
    pub fn depth_range(&mut self, near: f64, far: f64) -> GlResult {
        self.state_change()?;
        let clamp = |v: f64| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
        self.transform.depth_range = (clamp(near), clamp(far));
        Ok(())
    }

    /// glClipPlane: the plane is stored in eye coordinates, transformed by the
    /// inverse of the modelview current at the time of the call.
    pub fn clip_plane(&mut self, index: usize, plane: DVec4) -> GlResult {
        self.state_change()?;
        if index >= MAX_CLIP_PLANES {
            return Err(GlError::InvalidEnum);
        }
        let mv = *self.transform.modelview.top();
        let inverse = mv.inverse();
        let eye = if inverse.is_finite() { inverse.transpose() * plane } else { DVec4::ZERO };
        self.transform.clip_planes[index] = eye;
        Ok(())
    }

    /// The enabled user clip planes (eye space, f32) for one draw.
    pub fn enabled_clip_planes(&self) -> Vec<Vec4> {
        (0..MAX_CLIP_PLANES)
            .filter(|&i| self.enabled.contains(Capability::clip_plane(i)))
            .map(|i| self.transform.clip_planes[i].as_vec4())
            .collect()
    }

    /// The current matrix of `mode` (for glGet).
    pub fn matrix(&self, mode: MatrixMode) -> DMat4 {
        match mode {
            MatrixMode::Modelview => *self.transform.modelview.top(),
            MatrixMode::Projection => *self.transform.projection.top(),
            MatrixMode::Texture => *self.transform.texture[self.texture.active_unit].top(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_matrix_undoes_non_uniform_scale() {
        let mv = DMat4::from_scale(DVec3::new(2.0, 1.0, 1.0));
        let n = normal_matrix(&mv) * Vec3::new(1.0, 1.0, 0.0);
        // A plane x + y = c scaled by 2 in x has normal (1/2, 1, 0).
        assert!((n - Vec3::new(0.5, 1.0, 0.0)).length() < 1e-6);
        assert_eq!(normal_matrix(&DMat4::ZERO), Mat3::ZERO);
    }

    #[test]
    fn window_transform_matches_to_window() {
        let mut bits = 0x9e37_79b9u32;
        let mut next = || {
            bits ^= bits << 13;
            bits ^= bits >> 17;
            bits ^= bits << 5;
            (bits % 2_000_001) as f32 / 1000.0 - 1000.0
        };
        for (vp, range) in [
            (Viewport { x: 0, y: 0, width: 512, height: 512 }, (0.0, 1.0)),
            (Viewport { x: -7, y: 13, width: 333, height: 91 }, (0.25, 0.6)),
            (Viewport { x: 5, y: 0, width: 1, height: 4096 }, (1.0, 0.0)),
        ] {
            let xf = WindowTransform::new(&vp, range);
            for _ in 0..5000 {
                let clip = Vec4::new(next(), next(), next(), next());
                let (x, y, z, inv_w) = to_window(clip, &vp, range);
                let p = xf.apply(clip);
                assert_eq!(p.to_array().map(f32::to_bits), [x, y, z, inv_w].map(f32::to_bits), "{clip:?}");
            }
        }
    }

    #[test]
    fn viewport_maps_ndc_to_pixels() {
        let vp = Viewport { x: 10, y: 20, width: 100, height: 50 };
        let (x, y, z, inv_w) = to_window(Vec4::new(-2.0, 2.0, 0.0, 2.0), &vp, (0.0, 1.0));
        assert_eq!((x, y, z, inv_w), (10.0, 70.0, 0.5, 0.5));
        let (_, _, z, _) = to_window(Vec4::new(0.0, 0.0, -1.0, 1.0), &vp, (0.25, 0.75));
        assert_eq!(z, 0.25);
    }
}
