//! State queries: glGet{Boolean,Integer,Float,Double}v and glIsEnabled.
//!
//! In: a pname. Out: a [`Value`], which the C layer converts to the type the
//! application asked for with the spec's rules (§6.1.2): integers round from
//! floats, and colours, normals and depth values are mapped linearly from
//! [−1, 1] onto the whole integer range.
//!
//! Subsystems added later answer their own pnames through the chain in
//! [`Context::query`].

use crate::consts::*;
use crate::context::Context;
use crate::enums::{Capability, HintMode, MatrixMode};
use crate::error::{GlError, GlResult};
use crate::state::{MAX_CLIP_PLANES, MAX_LINE_WIDTH, MAX_POINT_SIZE, MAX_VIEWPORT_DIM, SUBPIXEL_BITS};

/// The value of a piece of state, in its natural kind.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Bools(Vec<bool>),
    Ints(Vec<i64>),
    /// Ordinary floats: integers are rounded from them.
    Floats(Vec<f64>),
    /// Colours, normals, depth values: integers are mapped from [−1, 1].
    Normalized(Vec<f64>),
}

impl Value {
    pub fn int(v: i64) -> Self {
        Value::Ints(vec![v])
    }
    pub fn enum_(v: u32) -> Self {
        Value::Ints(vec![v as i64])
    }
    pub fn bool(v: bool) -> Self {
        Value::Bools(vec![v])
    }
    pub fn float(v: f64) -> Self {
        Value::Floats(vec![v])
    }

    pub fn as_bools(&self) -> Vec<bool> {
        match self {
            Value::Bools(v) => v.clone(),
            Value::Ints(v) => v.iter().map(|&x| x != 0).collect(),
            Value::Floats(v) | Value::Normalized(v) => v.iter().map(|&x| x != 0.0).collect(),
        }
    }

    pub fn as_ints(&self) -> Vec<i32> {
        match self {
            Value::Bools(v) => v.iter().map(|&b| b as i32).collect(),
            Value::Ints(v) => v.iter().map(|&x| x.clamp(i32::MIN as i64, i32::MAX as i64) as i32).collect(),
            Value::Floats(v) => v.iter().map(|&x| round_to_int(x)).collect(),
            Value::Normalized(v) => v.iter().map(|&x| normalized_to_int(x)).collect(),
        }
    }

    pub fn as_doubles(&self) -> Vec<f64> {
        match self {
            Value::Bools(v) => v.iter().map(|&b| b as i32 as f64).collect(),
            Value::Ints(v) => v.iter().map(|&x| x as f64).collect(),
            Value::Floats(v) | Value::Normalized(v) => v.clone(),
        }
    }
}

fn round_to_int(x: f64) -> i32 {
    if x.is_nan() {
        0
    } else {
        x.round().clamp(i32::MIN as f64, i32::MAX as f64) as i32
    }
}

/// [−1, 1] → [−2³¹, 2³¹ − 1], as the spec maps colours to integers (0 stays 0).
fn normalized_to_int(x: f64) -> i32 {
    if x.is_nan() {
        return 0;
    }
    let x = x.clamp(-1.0, 1.0);
    let scaled = if x >= 0.0 { x * i32::MAX as f64 } else { -x * i32::MIN as f64 };
    scaled.round().clamp(i32::MIN as f64, i32::MAX as f64) as i32
}

fn matrix(m: glam::DMat4) -> Value {
    Value::Floats(m.to_cols_array().to_vec())
}

fn hint(mode: HintMode) -> Value {
    Value::enum_(mode.to_gl())
}

impl Context {
    /// The value of `pname`, or INVALID_ENUM.
    pub fn query(&self, pname: u32) -> GlResult<Value> {
        self.require_outside_begin_end()?;
        if let Ok(cap) = Capability::try_from(pname) {
            return Ok(Value::bool(self.is_enabled(cap)));
        }
        self.query_core(pname)
            .or_else(|| self.query_lighting(pname))
            .or_else(|| self.query_fragment(pname))
            .or_else(|| self.query_arrays(pname))
            .or_else(|| self.query_pixels(pname))
            .or_else(|| self.query_texture_units(pname))
            .or_else(|| self.query_texture_objects(pname))
            .or_else(|| self.query_render_mode(pname))
            .or_else(|| self.query_accum(pname))
            .or_else(|| self.query_eval(pname))
            .ok_or(GlError::InvalidEnum)
    }

    fn query_core(&self, pname: u32) -> Option<Value> {
        let t = &self.transform;
        let r = &self.raster;
        let f = &self.fragment;
        let c = &self.current;
        let fb = self.framebuffer.shape();
        let has_alpha = self.visual.format.offsets().1.is_some();
        let pack = &self.pixel_store.pack;
        let unpack = &self.pixel_store.unpack;
        Some(match pname {
            GL_VIEWPORT => Value::Ints(vec![t.viewport.x as i64, t.viewport.y as i64, t.viewport.width as i64, t.viewport.height as i64]),
            GL_DEPTH_RANGE => Value::Normalized(vec![t.depth_range.0, t.depth_range.1]),
            GL_MATRIX_MODE => Value::enum_(t.matrix_mode.to_gl()),
            GL_MODELVIEW_MATRIX => matrix(self.matrix(MatrixMode::Modelview)),
            GL_PROJECTION_MATRIX => matrix(self.matrix(MatrixMode::Projection)),
            GL_TEXTURE_MATRIX => matrix(self.matrix(MatrixMode::Texture)),
            GL_MODELVIEW_STACK_DEPTH => Value::int(t.modelview.depth() as i64),
            GL_PROJECTION_STACK_DEPTH => Value::int(t.projection.depth() as i64),
            GL_TEXTURE_STACK_DEPTH => Value::int(t.texture[self.texture.active_unit].depth() as i64),
            GL_MAX_MODELVIEW_STACK_DEPTH => Value::int(t.modelview.depth_limit() as i64),
            GL_MAX_PROJECTION_STACK_DEPTH => Value::int(t.projection.depth_limit() as i64),
            GL_MAX_TEXTURE_STACK_DEPTH => Value::int(t.texture[0].depth_limit() as i64),
            GL_MAX_VIEWPORT_DIMS => Value::Ints(vec![MAX_VIEWPORT_DIM as i64; 2]),
            GL_MAX_CLIP_PLANES => Value::int(MAX_CLIP_PLANES as i64),
            GL_MAX_LIST_NESTING => Value::int(crate::display_list::MAX_LIST_NESTING as i64),
            GL_MAX_ATTRIB_STACK_DEPTH | GL_MAX_CLIENT_ATTRIB_STACK_DEPTH => Value::int(crate::attrib::MAX_ATTRIB_STACK_DEPTH as i64),
            GL_MAX_NAME_STACK_DEPTH => Value::int(64),
            GL_MAX_PIXEL_MAP_TABLE => Value::int(256),
            GL_MAX_ELEMENTS_VERTICES | GL_MAX_ELEMENTS_INDICES => Value::int(3000),
            GL_SUBPIXEL_BITS => Value::int(SUBPIXEL_BITS as i64),
            GL_CURRENT_COLOR => Value::Normalized(c.color.as_dvec4().to_array().to_vec()),
            GL_CURRENT_SECONDARY_COLOR => Value::Normalized(c.secondary_color.as_dvec4().to_array().to_vec()),
            GL_CURRENT_NORMAL => Value::Normalized(c.normal.as_dvec3().to_array().to_vec()),
            GL_CURRENT_TEXTURE_COORDS => Value::Floats(c.tex_coords[self.texture.active_unit].as_dvec4().to_array().to_vec()),
            GL_CURRENT_FOG_COORD => Value::float(c.fog_coord as f64),
            GL_CURRENT_INDEX => Value::float(c.index as f64),
            GL_EDGE_FLAG => Value::bool(c.edge_flag),
            GL_POINT_SIZE => Value::float(r.point_size as f64),
            GL_LINE_WIDTH => Value::float(r.line_width as f64),
            GL_POINT_SIZE_RANGE | GL_ALIASED_POINT_SIZE_RANGE => Value::Floats(vec![1.0, MAX_POINT_SIZE as f64]),
            GL_LINE_WIDTH_RANGE | GL_ALIASED_LINE_WIDTH_RANGE => Value::Floats(vec![1.0, MAX_LINE_WIDTH as f64]),
            GL_POINT_SIZE_GRANULARITY | GL_LINE_WIDTH_GRANULARITY => Value::float(0.1),
            GL_CULL_FACE_MODE => Value::enum_(r.cull_face.to_gl()),
            GL_FRONT_FACE => Value::enum_(r.front_face.to_gl()),
            GL_POLYGON_MODE => Value::Ints(vec![r.polygon_mode_front.to_gl() as i64, r.polygon_mode_back.to_gl() as i64]),
            GL_SHADE_MODEL => Value::enum_(r.shade_model.to_gl()),
            GL_LINE_STIPPLE_REPEAT => Value::int(r.line_stipple.0 as i64),
            GL_LINE_STIPPLE_PATTERN => Value::int(r.line_stipple.1 as i64),
            GL_POLYGON_OFFSET_FACTOR => Value::float(r.polygon_offset.0 as f64),
            GL_POLYGON_OFFSET_UNITS => Value::float(r.polygon_offset.1 as f64),
            GL_DEPTH_FUNC => Value::enum_(f.depth_func.to_gl()),
            GL_DEPTH_WRITEMASK => Value::bool(f.depth_mask),
            GL_COLOR_WRITEMASK => Value::Bools(f.color_mask.to_vec()),
            GL_COLOR_CLEAR_VALUE => Value::Normalized(f.clear_color.as_dvec4().to_array().to_vec()),
            GL_DEPTH_CLEAR_VALUE => Value::Normalized(vec![f.clear_depth]),
            GL_STENCIL_CLEAR_VALUE => Value::int(f.clear_stencil as i64),
            GL_SCISSOR_BOX => Value::Ints(vec![f.scissor.x as i64, f.scissor.y as i64, f.scissor.width as i64, f.scissor.height as i64]),
            GL_RED_BITS | GL_GREEN_BITS | GL_BLUE_BITS => Value::int(8),
            GL_ALPHA_BITS => Value::int(if has_alpha { 8 } else { 0 }),
            GL_DEPTH_BITS => Value::int(fb.map_or(self.visual.depth_bits, |fb| fb.depth_bits) as i64),
            GL_STENCIL_BITS => Value::int(self.visual.stencil_bits as i64),
            GL_INDEX_BITS | GL_AUX_BUFFERS => Value::int(0),
            GL_RGBA_MODE => Value::bool(true),
            GL_INDEX_MODE | GL_DOUBLEBUFFER | GL_STEREO => Value::bool(false),
            GL_DRAW_BUFFER => Value::enum_(f.draw_buffer),
            GL_READ_BUFFER => Value::enum_(f.read_buffer),
            GL_INDEX_WRITEMASK => Value::int(f.index_mask as i32 as i64),
            GL_INDEX_CLEAR_VALUE => Value::float(f.clear_index as f64),
            GL_SAMPLE_COVERAGE_VALUE => Value::float(f.sample_coverage.0 as f64),
            GL_SAMPLE_COVERAGE_INVERT => Value::bool(f.sample_coverage.1),
            GL_SAMPLE_BUFFERS | GL_SAMPLES => Value::int(0),
            GL_POINT_SIZE_MIN => Value::float(r.point_size_min as f64),
            GL_POINT_SIZE_MAX => Value::float(r.point_size_max as f64),
            GL_POINT_FADE_THRESHOLD_SIZE => Value::float(r.point_fade_threshold as f64),
            GL_POINT_DISTANCE_ATTENUATION => Value::Floats(r.point_attenuation.map(|x| x as f64).to_vec()),
            GL_PERSPECTIVE_CORRECTION_HINT => hint(self.hints.perspective_correction),
            GL_POINT_SMOOTH_HINT => hint(self.hints.point_smooth),
            GL_LINE_SMOOTH_HINT => hint(self.hints.line_smooth),
            GL_POLYGON_SMOOTH_HINT => hint(self.hints.polygon_smooth),
            GL_FOG_HINT => hint(self.hints.fog),
            GL_GENERATE_MIPMAP_HINT => hint(self.hints.generate_mipmap),
            GL_TEXTURE_COMPRESSION_HINT => hint(self.hints.texture_compression),
            GL_PHONG_HINT_WIN => hint(self.hints.phong),
            GL_ATTRIB_STACK_DEPTH => Value::int(self.attrib.depth() as i64),
            GL_CLIENT_ATTRIB_STACK_DEPTH => Value::int(self.attrib.client_depth() as i64),
            GL_LIST_BASE => Value::int(self.lists.base as i64),
            GL_LIST_INDEX => Value::int(self.lists.compiling_list().map_or(0, |l| l.0) as i64),
            GL_LIST_MODE => Value::enum_(match self.lists.compiling_list() {
                Some((_, crate::display_list::ListMode::CompileAndExecute)) => GL_COMPILE_AND_EXECUTE,
                Some(_) => GL_COMPILE,
                None => 0,
            }),
            GL_PACK_SWAP_BYTES => Value::bool(pack.swap_bytes),
            GL_PACK_LSB_FIRST => Value::bool(pack.lsb_first),
            GL_PACK_ROW_LENGTH => Value::int(pack.row_length as i64),
            GL_PACK_IMAGE_HEIGHT => Value::int(pack.image_height as i64),
            GL_PACK_SKIP_ROWS => Value::int(pack.skip_rows as i64),
            GL_PACK_SKIP_PIXELS => Value::int(pack.skip_pixels as i64),
            GL_PACK_SKIP_IMAGES => Value::int(pack.skip_images as i64),
            GL_PACK_ALIGNMENT => Value::int(pack.alignment as i64),
            GL_UNPACK_SWAP_BYTES => Value::bool(unpack.swap_bytes),
            GL_UNPACK_LSB_FIRST => Value::bool(unpack.lsb_first),
            GL_UNPACK_ROW_LENGTH => Value::int(unpack.row_length as i64),
            GL_UNPACK_IMAGE_HEIGHT => Value::int(unpack.image_height as i64),
            GL_UNPACK_SKIP_ROWS => Value::int(unpack.skip_rows as i64),
            GL_UNPACK_SKIP_PIXELS => Value::int(unpack.skip_pixels as i64),
            GL_UNPACK_SKIP_IMAGES => Value::int(unpack.skip_images as i64),
            GL_UNPACK_ALIGNMENT => Value::int(unpack.alignment as i64),
            _ => return None,
        })
    }

    /// glGetClipPlane: the plane in eye coordinates.
    pub fn get_clip_plane(&self, index: usize) -> GlResult<[f64; 4]> {
        self.require_outside_begin_end()?;
        if index >= MAX_CLIP_PLANES {
            return Err(GlError::InvalidEnum);
        }
        Ok(self.transform.clip_planes[index].to_array())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_follow_the_spec() {
        assert_eq!(Value::Normalized(vec![1.0, -1.0, 0.0]).as_ints(), vec![i32::MAX, i32::MIN, 0]);
        assert_eq!(Value::Floats(vec![2.5, -0.4, f64::NAN]).as_ints(), vec![3, 0, 0]);
        assert_eq!(Value::Ints(vec![0, 7]).as_bools(), vec![false, true]);
        assert_eq!(Value::Bools(vec![true]).as_doubles(), vec![1.0]);
    }
}
