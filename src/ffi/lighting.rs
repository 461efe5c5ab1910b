//! Lighting entry points: glLight, glMaterial, glLightModel, glColorMaterial
//! and their queries.
//!
//! In: the C arguments. Out: calls on `crate::lighting`'s commands. The
//! number of values a vector form reads depends on its pname, so the pname
//! is decoded before the array is read (an unknown pname reads nothing and
//! records INVALID_ENUM). Integer colours are mapped to [−1, 1] as GL's
//! table 2.9 says; other integers are taken as they are.

use super::{command, out_slice, query, read, state_command};
use crate::enums::Face;
use crate::error::GlError;
use crate::query::Value;
use crate::state::lighting::{ColorMaterialMode, LightModelParam, LightParam, MaterialParam};

type GLenum = u32;
type GLint = i32;
type GLfloat = f32;

/// A signed 32-bit colour component as a float: (2c + 1) / (2³² − 1).
fn int_color(c: GLint) -> f32 {
    ((2.0 * c as f64 + 1.0) / u32::MAX as f64) as f32
}

/// Reads up to 4 values from `p` (the count `count` says) as floats.
unsafe fn read_floats(p: *const GLfloat, count: usize) -> Option<[f32; 4]> {
    let mut out = [0.0; 4];
    for (i, slot) in out.iter_mut().enumerate().take(count) {
        *slot = unsafe { read::<GLfloat, 1>(if p.is_null() { p } else { p.add(i) }) }?[0];
    }
    Some(out)
}

unsafe fn read_ints(p: *const GLint, count: usize, color: bool) -> Option<[f32; 4]> {
    let mut out = [0.0; 4];
    for (i, slot) in out.iter_mut().enumerate().take(count) {
        let v = unsafe { read::<GLint, 1>(if p.is_null() { p } else { p.add(i) }) }?[0];
        *slot = if color { int_color(v) } else { v as f32 };
    }
    Some(out)
}

fn light(light: GLenum, pname: GLenum, values: Result<[f32; 4], GlError>) {
    state_command(move |c| {
        let param = LightParam::try_from(pname)?;
        c.light(light, param, &values?[..param.count()])
    })
}

fn light_scalar(l: GLenum, pname: GLenum, value: f32) {
    let values = match LightParam::try_from(pname) {
        Ok(p) if p.count() == 1 => Ok([value, 0.0, 0.0, 0.0]),
        _ => Err(GlError::InvalidEnum),
    };
    light(l, pname, values)
}

#[no_mangle]
pub extern "C" fn glLightf(l: GLenum, pname: GLenum, param: GLfloat) {
    light_scalar(l, pname, param)
}

#[no_mangle]
pub extern "C" fn glLighti(l: GLenum, pname: GLenum, param: GLint) {
    light_scalar(l, pname, param as f32)
}

#[no_mangle]
pub unsafe extern "C" fn glLightfv(l: GLenum, pname: GLenum, params: *const GLfloat) {
    let values = match LightParam::try_from(pname) {
        Ok(p) => unsafe { read_floats(params, p.count()) }.ok_or(GlError::InvalidValue),
        Err(e) => Err(e),
    };
    light(l, pname, values)
}

#[no_mangle]
pub unsafe extern "C" fn glLightiv(l: GLenum, pname: GLenum, params: *const GLint) {
    let values = match LightParam::try_from(pname) {
        Ok(p) => unsafe { read_ints(params, p.count(), p.is_color()) }.ok_or(GlError::InvalidValue),
        Err(e) => Err(e),
    };
    light(l, pname, values)
}

/// glMaterial is allowed between glBegin and glEnd, so it is a plain command.
fn material(face: GLenum, pname: GLenum, values: Result<[f32; 4], GlError>) {
    command(move |c| {
        let face = Face::try_from(face)?;
        let param = MaterialParam::try_from(pname)?;
        c.material(face, param, &values?[..param.count()])
    })
}

fn material_scalar(face: GLenum, pname: GLenum, value: f32) {
    let values = match MaterialParam::try_from(pname) {
        Ok(MaterialParam::Shininess) => Ok([value, 0.0, 0.0, 0.0]),
        _ => Err(GlError::InvalidEnum),
    };
    material(face, pname, values)
}

#[no_mangle]
pub extern "C" fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) {
    material_scalar(face, pname, param)
}

#[no_mangle]
pub extern "C" fn glMateriali(face: GLenum, pname: GLenum, param: GLint) {
    material_scalar(face, pname, param as f32)
}

#[no_mangle]
pub unsafe extern "C" fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) {
    let values = match MaterialParam::try_from(pname) {
        Ok(p) => unsafe { read_floats(params, p.count()) }.ok_or(GlError::InvalidValue),
        Err(e) => Err(e),
    };
    material(face, pname, values)
}

#[no_mangle]
pub unsafe extern "C" fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) {
    let values = match MaterialParam::try_from(pname) {
        Ok(p) => unsafe { read_ints(params, p.count(), p.is_color()) }.ok_or(GlError::InvalidValue),
        Err(e) => Err(e),
    };
    material(face, pname, values)
}

fn light_model(pname: GLenum, values: Result<[f32; 4], GlError>) {
    state_command(move |c| {
        let param = LightModelParam::try_from(pname)?;
        c.light_model(param, &values?[..param.count()])
    })
}

fn light_model_scalar(pname: GLenum, value: f32) {
    let values = match LightModelParam::try_from(pname) {
        Ok(p) if p.count() == 1 => Ok([value, 0.0, 0.0, 0.0]),
        _ => Err(GlError::InvalidEnum),
    };
    light_model(pname, values)
}

#[no_mangle]
pub extern "C" fn glLightModelf(pname: GLenum, param: GLfloat) {
    light_model_scalar(pname, param)
}

#[no_mangle]
pub extern "C" fn glLightModeli(pname: GLenum, param: GLint) {
    light_model_scalar(pname, param as f32)
}

#[no_mangle]
pub unsafe extern "C" fn glLightModelfv(pname: GLenum, params: *const GLfloat) {
    let values = match LightModelParam::try_from(pname) {
        Ok(p) => unsafe { read_floats(params, p.count()) }.ok_or(GlError::InvalidValue),
        Err(e) => Err(e),
    };
    light_model(pname, values)
}

#[no_mangle]
pub unsafe extern "C" fn glLightModeliv(pname: GLenum, params: *const GLint) {
    let values = match LightModelParam::try_from(pname) {
        Ok(p) => unsafe { read_ints(params, p.count(), p == LightModelParam::Ambient) }.ok_or(GlError::InvalidValue),
        Err(e) => Err(e),
    };
    light_model(pname, values)
}

#[no_mangle]
pub extern "C" fn glColorMaterial(face: GLenum, mode: GLenum) {
    state_command(move |c| c.color_material_mode(Face::try_from(face)?, ColorMaterialMode::try_from(mode)?))
}

/// Writes a lighting query's value: floats, or ints by the spec's conversions.
unsafe fn write_value<T: Copy>(value: Option<Value>, params: *mut T, convert: impl FnOnce(&Value) -> Vec<T>) {
    if let Some(value) = value {
        let values = convert(&value);
        if let Some(out) = unsafe { out_slice(params, values.len()) } {
            out.copy_from_slice(&values);
        }
    }
}

fn get_light(l: GLenum, pname: GLenum) -> Option<Value> {
    query(|c| c.get_light(l, LightParam::try_from(pname)?).map(Some))
}

fn get_material(face: GLenum, pname: GLenum) -> Option<Value> {
    query(|c| c.get_material(Face::try_from(face)?, MaterialParam::try_from(pname)?).map(Some))
}

#[no_mangle]
pub unsafe extern "C" fn glGetLightfv(l: GLenum, pname: GLenum, params: *mut GLfloat) {
    unsafe { write_value(get_light(l, pname), params, |v| v.as_doubles().into_iter().map(|d| d as f32).collect()) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetLightiv(l: GLenum, pname: GLenum, params: *mut GLint) {
    unsafe { write_value(get_light(l, pname), params, Value::as_ints) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut GLfloat) {
    unsafe { write_value(get_material(face, pname), params, |v| v.as_doubles().into_iter().map(|d| d as f32).collect()) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetMaterialiv(face: GLenum, pname: GLenum, params: *mut GLint) {
    unsafe { write_value(get_material(face, pname), params, Value::as_ints) }
}
