//! Pixel transfer: glPixelTransfer, glPixelMap, glPixelZoom state, and the
//! operations it asks for.
//!
//! In: RGBA groups (floats), depth values and colour/stencil indices on their
//! way between client memory and the framebuffer (GL 2.1 §3.6.5, §4.3.2).
//! Out: the same after scale and bias, index shift and offset, and the
//! lookups of the ten pixel maps.

use crate::consts::*;
use crate::error::{GlError, GlResult};

/// GL_MAX_PIXEL_MAP_TABLE.
pub const MAX_PIXEL_MAP: usize = 256;

/// The ten pixel maps, in the order of their GLenums (I_TO_I = 0x0C70 ...).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum MapId {
    IToI,
    SToS,
    IToR,
    IToG,
    IToB,
    IToA,
    RToR,
    GToG,
    BToB,
    AToA,
}

impl MapId {
    pub const ALL: [MapId; 10] =
        [Self::IToI, Self::SToS, Self::IToR, Self::IToG, Self::IToB, Self::IToA, Self::RToR, Self::GToG, Self::BToB, Self::AToA];

    pub fn decode(raw: u32) -> GlResult<Self> {
        if (GL_PIXEL_MAP_I_TO_I..=GL_PIXEL_MAP_A_TO_A).contains(&raw) {
            Ok(Self::ALL[(raw - GL_PIXEL_MAP_I_TO_I) as usize])
        } else {
            Err(GlError::InvalidEnum)
        }
    }

    /// Maps indexed by a colour or stencil index need a power-of-two size.
    pub fn indexed_by_index(self) -> bool {
        matches!(self, Self::IToI | Self::SToS | Self::IToR | Self::IToG | Self::IToB | Self::IToA)
    }

    /// Maps whose values are indices (integers), not colour components.
    pub fn holds_indices(self) -> bool {
        matches!(self, Self::IToI | Self::SToS)
    }
}

/// glPixelTransfer state plus the maps and the zoom.
#[derive(Clone, Debug)]
pub struct PixelTransfer {
    pub map_color: bool,
    pub map_stencil: bool,
    pub index_shift: i32,
    pub index_offset: i32,
    /// RED, GREEN, BLUE, ALPHA scale, then DEPTH scale.
    pub scale: [f32; 5],
    pub bias: [f32; 5],
    pub maps: [Vec<f32>; 10],
    pub zoom: (f32, f32),
}

impl Default for PixelTransfer {
    fn default() -> Self {
        Self {
            map_color: false,
            map_stencil: false,
            index_shift: 0,
            index_offset: 0,
            scale: [1.0; 5],
            bias: [0.0; 5],
            maps: std::array::from_fn(|_| vec![0.0]),
            zoom: (1.0, 1.0),
        }
    }
}

impl PixelTransfer {
    pub fn map(&self, id: MapId) -> &[f32] {
        &self.maps[id as usize]
    }

    /// Whether scale and bias change RGBA values.
    pub fn color_scale_bias(&self) -> bool {
        self.scale[..4] != [1.0; 4] || self.bias[..4] != [0.0; 4]
    }

    /// Scale, bias and (MAP_COLOR) the R→R … A→A lookups of RGBA groups,
    /// then the clamp to [0, 1] (§3.6.5). Decided once per call.
    pub fn rgba(&self, pixels: &mut [[f64; 4]]) {
        if self.color_scale_bias() {
            for p in pixels.iter_mut() {
                for ((v, &s), &b) in p.iter_mut().zip(&self.scale[..4]).zip(&self.bias[..4]) {
                    *v = *v * s as f64 + b as f64;
                }
            }
        }
        if self.map_color {
            let maps = [self.map(MapId::RToR), self.map(MapId::GToG), self.map(MapId::BToB), self.map(MapId::AToA)];
            for p in pixels.iter_mut() {
                for c in 0..4 {
                    p[c] = lookup_by_value(maps[c], p[c]);
                }
            }
        }
        for p in pixels.iter_mut() {
            for c in p.iter_mut() {
                *c = clamp01_f64(*c);
            }
        }
    }

    /// Depth scale and bias, clamped to [0, 1].
    pub fn depth(&self, values: &mut [f64]) {
        let (s, b) = (self.scale[4] as f64, self.bias[4] as f64);
        for d in values.iter_mut() {
            *d = clamp01_f64(*d * s + b);
        }
    }

    /// Index shift and offset (§3.6.5: arithmetic shift left for positive
    /// shifts, right for negative).
    pub fn shift_offset(&self, index: i64) -> i64 {
        let shifted = if self.index_shift >= 0 {
            index.wrapping_shl(self.index_shift.min(63) as u32)
        } else {
            index >> (-(self.index_shift as i64)).min(63)
        };
        shifted.wrapping_add(self.index_offset as i64)
    }

    /// A colour index to RGBA through the I_TO_R … I_TO_A maps (RGBA mode
    /// always uses them).
    pub fn index_to_rgba(&self, index: i64) -> [f64; 4] {
        let maps = [self.map(MapId::IToR), self.map(MapId::IToG), self.map(MapId::IToB), self.map(MapId::IToA)];
        maps.map(|m| clamp01(lookup_by_index(m, index)) as f64)
    }

    /// A stencil index after shift, offset and (MAP_STENCIL) the S→S lookup.
    pub fn stencil(&self, index: i64) -> i64 {
        let i = self.shift_offset(index);
        if self.map_stencil {
            lookup_by_index(self.map(MapId::SToS), i) as i64
        } else {
            i
        }
    }

    /// glPixelTransfer{i,f}.
    pub fn set(&mut self, pname: u32, value: f64) -> GlResult {
        if value.is_nan() {
            return Err(GlError::InvalidValue);
        }
        let int = value.round().clamp(i32::MIN as f64, i32::MAX as f64) as i32;
        match pname {
            GL_MAP_COLOR => self.map_color = value != 0.0,
            GL_MAP_STENCIL => self.map_stencil = value != 0.0,
            GL_INDEX_SHIFT => self.index_shift = int,
            GL_INDEX_OFFSET => self.index_offset = int,
            _ => {
                let slot = scale_bias_slot(pname).ok_or(GlError::InvalidEnum)?;
                let v = value as f32;
                match slot {
                    (k, true) => self.scale[k] = v,
                    (k, false) => self.bias[k] = v,
                }
            }
        }
        Ok(())
    }

    /// glPixelMap: INVALID_VALUE for a size out of [1, MAX] or, for the
    /// maps indexed by an index, not a power of two.
    pub fn set_map(&mut self, id: MapId, values: Vec<f32>) -> GlResult {
        let n = values.len();
        if !(1..=MAX_PIXEL_MAP).contains(&n) || (id.indexed_by_index() && !n.is_power_of_two()) {
            return Err(GlError::InvalidValue);
        }
        let values = if id.holds_indices() { values } else { values.into_iter().map(clamp01).collect() };
        self.maps[id as usize] = values;
        Ok(())
    }
}

/// (component, is_scale) of a RED_SCALE … DEPTH_BIAS pname.
pub fn scale_bias_slot(pname: u32) -> Option<(usize, bool)> {
    Some(match pname {
        GL_RED_SCALE => (0, true),
        GL_GREEN_SCALE => (1, true),
        GL_BLUE_SCALE => (2, true),
        GL_ALPHA_SCALE => (3, true),
        GL_DEPTH_SCALE => (4, true),
        GL_RED_BIAS => (0, false),
        GL_GREEN_BIAS => (1, false),
        GL_BLUE_BIAS => (2, false),
        GL_ALPHA_BIAS => (3, false),
        GL_DEPTH_BIAS => (4, false),
        _ => return None,
    })
}

#[inline]
pub fn clamp01(v: f32) -> f32 {
    if v.is_nan() {
        0.0
    } else {
        v.clamp(0.0, 1.0)
    }
}

#[inline]
pub fn clamp01_f64(v: f64) -> f64 {
    if v.is_nan() {
        0.0
    } else {
        v.clamp(0.0, 1.0)
    }
}

/// A colour-indexed lookup: the value clamped to [0, 1] selects entry
/// round(v · (size − 1)) (§3.6.5).
fn lookup_by_value(map: &[f32], v: f64) -> f64 {
    let last = (map.len() - 1) as f64;
    let i = (clamp01_f64(v) * last).round() as usize;
    map[i.min(map.len() - 1)] as f64
}

/// An index lookup: the index masked to the (power-of-two) size.
fn lookup_by_index(map: &[f32], index: i64) -> f32 {
    map[(index & (map.len() as i64 - 1)) as usize]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scale_bias_then_map_then_clamp() {
        let mut t = PixelTransfer::default();
        t.set(GL_RED_SCALE, 2.0).unwrap();
        t.set(GL_GREEN_BIAS, -0.25).unwrap();
        let mut px = [[0.4f64, 0.5, 0.1, 1.0]];
        t.rgba(&mut px);
        assert_eq!(px[0], [0.8, 0.25, 0.1, 1.0]);
        t.set_map(MapId::RToR, vec![0.0, 0.5, 1.0]).unwrap();
        t.set(GL_MAP_COLOR, 1.0).unwrap();
        let mut px = [[0.4f64, 0.5, 0.1, 1.0]];
        t.rgba(&mut px);
        // 0.8 selects entry round(0.8 · 2) = 2 of the three.
        assert_eq!(px[0][0], 1.0);
    }

    #[test]
    fn index_maps_need_powers_of_two() {
        let mut t = PixelTransfer::default();
        assert_eq!(t.set_map(MapId::IToR, vec![0.0; 3]), Err(GlError::InvalidValue));
        assert_eq!(t.set_map(MapId::RToR, vec![0.0; 3]), Ok(()));
        assert_eq!(t.set_map(MapId::SToS, vec![]), Err(GlError::InvalidValue));
        t.set(GL_INDEX_SHIFT, -1.0).unwrap();
        t.set(GL_INDEX_OFFSET, 3.0).unwrap();
        assert_eq!(t.shift_offset(8), 7);
        assert_eq!(t.set(0x1234, 1.0), Err(GlError::InvalidEnum));
    }
}
