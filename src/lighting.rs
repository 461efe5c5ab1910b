//! Lighting: the colour of each vertex.
//!
//! In: per vertex the eye position, eye normal and current attributes; the
//! lighting state. Out: front and back primary (and secondary) colours,
//! clamped to [0, 1], written into the vertex's attributes.
//!
//! Until the lighting equation lands, only the unlit path exists: the current
//! colour, clamped, is the primary colour of both faces.

use glam::Vec4;

use crate::vertex::{attr, ClipVertex, SubmittedVertex};

/// Unlit colouring: the vertex's colour, clamped to [0, 1].
#[inline]
pub fn shade_unlit(input: &SubmittedVertex, out: &mut ClipVertex) {
    let color = input.attribs.color.clamp(Vec4::ZERO, Vec4::ONE);
    out.set_vec4(attr::COLOR, color);
    out.set_vec4(attr::BACK_COLOR, color);
    let secondary = input.attribs.secondary_color.clamp(Vec4::ZERO, Vec4::ONE);
    out.set_vec4(attr::SPECULAR, secondary);
    out.set_vec4(attr::BACK_SPECULAR, secondary);
}
