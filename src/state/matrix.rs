//! Matrix stacks and the matrix commands' math.
//!
//! Matrices are kept in f64 so that long chains of glRotate/glTranslate drift
//! less than GL's f32; the pipeline takes f32 copies once per draw.

use std::sync::atomic::{AtomicU64, Ordering};

use glam::{DMat4, DVec3};

use crate::error::{GlError, GlResult};

/// One of GL's matrix stacks; the top is the current matrix.
///
/// Each entry has an id that names its contents: two entries (of any
/// stacks or contexts) with the same id hold the same matrix. `top_mut`
/// gives the top a fresh id, so a draw may keep what it derived from the
/// matrices (`Context::draw_transform`) while the ids are the same.
#[derive(Clone, Debug)]
pub struct MatrixStack {
    entries: Vec<DMat4>,
    /// `ids[i]` names `entries[i]`; 0 is the identity the stacks start with.
    ids: Vec<u64>,
    depth_limit: usize,
}

/// The next fresh matrix id (shared by all stacks: ids are never reused).
static NEXT_ID: AtomicU64 = AtomicU64::new(1);

impl MatrixStack {
    pub fn new(depth_limit: usize) -> Self {
        let mut entries = Vec::with_capacity(depth_limit);
        entries.push(DMat4::IDENTITY);
        let mut ids = Vec::with_capacity(depth_limit);
        ids.push(0);
        Self { entries, ids, depth_limit }
    }

    pub fn top(&self) -> &DMat4 {
        self.entries.last().expect("a matrix stack is never empty")
    }

    /// The top, to be changed: it gets a fresh id.
    pub fn top_mut(&mut self) -> &mut DMat4 {
        if let Some(id) = self.ids.last_mut() {
            *id = NEXT_ID.fetch_add(1, Ordering::Relaxed);
        }
        self.entries.last_mut().expect("a matrix stack is never empty")
    }

    /// The id of the top's contents (see [`MatrixStack`]).
    pub fn top_id(&self) -> u64 {
        self.ids.last().copied().unwrap_or(u64::MAX)
    }

    /// Number of matrices on the stack (GL_*_STACK_DEPTH).
    pub fn depth(&self) -> usize {
        self.entries.len()
    }

    pub fn depth_limit(&self) -> usize {
        self.depth_limit
    }

    pub fn push(&mut self) -> GlResult {
        if self.entries.len() >= self.depth_limit {
            return Err(GlError::StackOverflow);
        }
        let top = *self.top();
        self.entries.push(top);
        self.ids.push(self.top_id());
        Ok(())
    }

    pub fn pop(&mut self) -> GlResult {
        if self.entries.len() <= 1 {
            return Err(GlError::StackUnderflow);
        }
        self.entries.pop();
        self.ids.pop();
        Ok(())
    }
}

/// glRotate's matrix: `angle` in degrees about `axis` (normalized here).
/// A zero axis leaves the matrix unchanged, as Mesa does.
pub fn rotation(angle_degrees: f64, axis: DVec3) -> DMat4 {
    let length = axis.length();
    if !(length > 0.0) || !length.is_finite() {
        return DMat4::IDENTITY;
    }
    DMat4::from_axis_angle(axis / length, angle_degrees.to_radians())
}

/// glFrustum's matrix, or INVALID_VALUE for the spec's forbidden arguments.
pub fn frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult<DMat4> {
    if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
        return Err(GlError::InvalidValue);
    }
    Ok(DMat4::from_cols_array(&[
        2.0 * n / (r - l), 0.0, 0.0, 0.0,
        0.0, 2.0 * n / (t - b), 0.0, 0.0,
        (r + l) / (r - l), (t + b) / (t - b), -(f + n) / (f - n), -1.0,
        0.0, 0.0, -2.0 * f * n / (f - n), 0.0,
    ]))
}

/// glOrtho's matrix, or INVALID_VALUE when a pair of planes coincides.
pub fn ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult<DMat4> {
    if l == r || b == t || n == f {
        return Err(GlError::InvalidValue);
    }
    Ok(DMat4::from_cols_array(&[
        2.0 / (r - l), 0.0, 0.0, 0.0,
        0.0, 2.0 / (t - b), 0.0, 0.0,
        0.0, 0.0, -2.0 / (f - n), 0.0,
        -(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n), 1.0,
    ]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec4;

    #[test]
    fn stack_overflow_and_underflow_are_errors_that_change_nothing() {
        let mut stack = MatrixStack::new(2);
        assert_eq!(stack.pop(), Err(GlError::StackUnderflow));
        *stack.top_mut() = DMat4::from_scale(DVec3::splat(2.0));
        stack.push().unwrap();
        assert_eq!(stack.depth(), 2);
        assert_eq!(stack.push(), Err(GlError::StackOverflow));
        assert_eq!(stack.depth(), 2);
        *stack.top_mut() = DMat4::IDENTITY;
        stack.pop().unwrap();
        assert_eq!(*stack.top(), DMat4::from_scale(DVec3::splat(2.0)));
    }

    #[test]
    fn rotation_follows_the_right_hand_rule() {
        let m = rotation(90.0, DVec3::new(0.0, 0.0, 2.0));
        let v = m * DVec4::new(1.0, 0.0, 0.0, 1.0);
        assert!((v - DVec4::new(0.0, 1.0, 0.0, 1.0)).length() < 1e-12);
        assert_eq!(rotation(30.0, DVec3::ZERO), DMat4::IDENTITY);
    }

    #[test]
    fn frustum_maps_near_and_far_to_the_depth_range() {
        let m = frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
        let near = m * DVec4::new(1.0, 1.0, -1.0, 1.0);
        let far = m * DVec4::new(10.0, 10.0, -10.0, 1.0);
        assert!((near.z / near.w + 1.0).abs() < 1e-12);
        assert!((far.z / far.w - 1.0).abs() < 1e-12);
        assert!((near.x / near.w - 1.0).abs() < 1e-12);
        assert_eq!(frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0), Err(GlError::InvalidValue));
        assert_eq!(frustum(1.0, 1.0, -1.0, 1.0, 1.0, 10.0), Err(GlError::InvalidValue));
    }

    #[test]
    fn ortho_maps_the_box_to_the_unit_cube() {
        let m = ortho(0.0, 4.0, 0.0, 2.0, -1.0, 1.0).unwrap();
        let v = m * DVec4::new(4.0, 2.0, -1.0, 1.0);
        assert!((v - DVec4::new(1.0, 1.0, 1.0, 1.0)).length() < 1e-12);
        assert_eq!(ortho(0.0, 1.0, 0.0, 1.0, 1.0, 1.0), Err(GlError::InvalidValue));
    }
}
