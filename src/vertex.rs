//! Vertex assembly: the current attributes and the vertices of a glBegin/glEnd.
//!
//! In: glVertex/glColor/glNormal/... calls. Out: a batch of
//! [`SubmittedVertex`] (object-space position plus a copy of the current
//! attributes), handed to the transform and lighting stages at glEnd, and the
//! [`ClipVertex`] layout those stages produce for clipping and rasterization.

use glam::{Vec3A, Vec4};

use crate::enums::PrimitiveMode;

/// The current values that glVertex copies into each vertex.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct CurrentAttribs {
    pub color: Vec4,
    pub secondary_color: Vec4,
    /// Sixteen bytes, stored and loaded whole: as a `Vec3` glNormal3f
    /// stored it as 8 + 4 bytes, and glVertex's 16-byte load of it then
    /// waited for both stores to retire (a failed store-to-load forward,
    /// the half of glVertex3f's time in a perf profile of sphere_1light).
    pub normal: Vec3A,
    /// Texture coordinates of each texture unit (glMultiTexCoord; glTexCoord is unit 0).
    pub tex_coords: [Vec4; crate::state::texture::MAX_TEXTURE_UNITS],
    pub fog_coord: f32,
    /// glIndex: stored (and pushed with GL_CURRENT_BIT); an RGBA context draws no indices.
    pub index: f32,
    pub edge_flag: bool,
    /// Which material snapshot lights this vertex (`LightingState::material_log`).
    pub material: u32,
}

impl Default for CurrentAttribs {
    fn default() -> Self {
        Self {
            color: Vec4::ONE,
            secondary_color: Vec4::new(0.0, 0.0, 0.0, 1.0),
            normal: Vec3A::Z,
            tex_coords: [Vec4::new(0.0, 0.0, 0.0, 1.0); crate::state::texture::MAX_TEXTURE_UNITS],
            fog_coord: 0.0,
            index: 1.0,
            edge_flag: true,
            material: 0,
        }
    }
}

/// A vertex as the application gave it.
#[derive(Copy, Clone, Debug)]
pub struct SubmittedVertex {
    pub position: Vec4,
    pub attribs: CurrentAttribs,
}

/// Offsets of the interpolated attributes in [`ClipVertex::attrs`].
pub mod attr {
    /// Front primary colour, RGBA.
    pub const COLOR: usize = 0;
    /// Back primary colour (two-sided lighting), RGBA.
    pub const BACK_COLOR: usize = 4;
    /// Front secondary (separate specular) colour, RGB + unused.
    pub const SPECULAR: usize = 8;
    /// Back secondary colour.
    pub const BACK_SPECULAR: usize = 12;
    /// Fog coordinate (eye distance or glFogCoord).
    pub const FOG: usize = 16;
    /// Texture coordinates STRQ after the texture matrix, four floats per
    /// texture unit: unit u at `TEX + 4·u`.
    pub const TEX: usize = 17;
    /// Eye-space normal (per-fragment lighting).
    pub const NORMAL: usize = TEX + 4 * crate::state::texture::MAX_TEXTURE_UNITS;
    /// Eye-space position xyz (per-fragment lighting).
    pub const EYE: usize = NORMAL + 3;
    /// Number of attribute floats.
    pub const COUNT: usize = EYE + 3;
}

/// A transformed and lit vertex: what clipping and rasterization consume.
#[derive(Copy, Clone, Debug)]
pub struct ClipVertex {
    /// Clip coordinates.
    pub clip: Vec4,
    /// Eye coordinates (for user clip planes).
    pub eye: Vec4,
    pub attrs: [f32; attr::COUNT],
    /// Whether the edge that starts at this vertex is a boundary edge.
    pub edge_flag: bool,
}

impl ClipVertex {
    pub const ZERO: ClipVertex = ClipVertex {
        clip: Vec4::ZERO,
        eye: Vec4::ZERO,
        attrs: [0.0; attr::COUNT],
        edge_flag: true,
    };

    /// `a + t·(b − a)` for position and every attribute.
    pub fn lerp(a: &ClipVertex, b: &ClipVertex, t: f32) -> ClipVertex {
        let mut attrs = [0.0; attr::COUNT];
        for (i, out) in attrs.iter_mut().enumerate() {
            *out = a.attrs[i] + t * (b.attrs[i] - a.attrs[i]);
        }
        ClipVertex {
            clip: a.clip + t * (b.clip - a.clip),
            eye: a.eye + t * (b.eye - a.eye),
            attrs,
            edge_flag: a.edge_flag,
        }
    }

    /// The four floats at `offset`.
    #[inline]
    pub fn vec4(&self, offset: usize) -> Vec4 {
        Vec4::from_slice(&self.attrs[offset..offset + 4])
    }

    #[inline]
    pub fn set_vec4(&mut self, offset: usize, value: Vec4) {
        self.attrs[offset..offset + 4].copy_from_slice(&value.to_array());
    }
}

/// The primitive being specified between glBegin and glEnd.
///
/// Its vertices are `slots[..len]`; the slots after them hold stale
/// vertices of earlier primitives and are overwritten in place, so that a
/// glVertex stores the current attributes straight into its slot (with
/// `Vec::push` they went through the stack first: the possible reallocation
/// comes between reading them and storing them).
#[derive(Debug)]
pub struct OpenPrimitive {
    pub mode: PrimitiveMode,
    slots: Vec<SubmittedVertex>,
    len: usize,
}

impl OpenPrimitive {
    /// An empty primitive reusing `slots`' memory and stale vertices.
    pub fn new(mode: PrimitiveMode, slots: Vec<SubmittedVertex>) -> Self {
        Self { mode, slots, len: 0 }
    }

    /// The vertices given so far.
    #[inline]
    pub fn vertices(&self) -> &[SubmittedVertex] {
        self.slots.get(..self.len).unwrap_or(&[])
    }

    #[inline]
    pub fn len(&self) -> usize {
        self.len
    }

    #[inline]
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The slot of a new vertex, to be written; `None` when every slot is
    /// taken (then [`OpenPrimitive::push`] it).
    #[inline(always)]
    pub fn next_slot(&mut self) -> Option<&mut SubmittedVertex> {
        let slot = self.slots.get_mut(self.len)?;
        self.len += 1;
        Some(slot)
    }

    /// Adds a vertex past the slots there are.
    #[cold]
    pub fn push(&mut self, vertex: SubmittedVertex) {
        self.slots.truncate(self.len);
        self.slots.push(vertex);
        self.len = self.slots.len();
    }

    /// Keeps only the last `n` vertices, as the first ones.
    pub fn keep_last(&mut self, n: usize) {
        let start = self.len.saturating_sub(n);
        self.slots.copy_within(start..self.len, 0);
        self.len -= start;
    }

    /// The slots, for the next primitive.
    pub fn into_slots(self) -> Vec<SubmittedVertex> {
        self.slots
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lerp_interpolates_every_attribute() {
        let mut a = ClipVertex::ZERO;
        let mut b = ClipVertex::ZERO;
        a.clip = Vec4::new(0.0, 0.0, 0.0, 1.0);
        b.clip = Vec4::new(2.0, 4.0, 6.0, 3.0);
        for i in 0..attr::COUNT {
            a.attrs[i] = i as f32;
            b.attrs[i] = 3.0 * i as f32;
        }
        let m = ClipVertex::lerp(&a, &b, 0.5);
        assert_eq!(m.clip, Vec4::new(1.0, 2.0, 3.0, 2.0));
        for i in 0..attr::COUNT {
            assert_eq!(m.attrs[i], 2.0 * i as f32);
        }
    }
}
