//! The lighting commands and queries: glLight, glMaterial (also between
//! glBegin and glEnd, as snapshots in `material_log`), glLightModel,
//! glColorMaterial, glGetLight, glGetMaterial and the lighting pnames of
//! glGet. In: the command's arguments; out: `state::lighting` changed, or
//! the value asked for. The equation that uses the state: `lighting/mod.rs`.

use glam::Vec4;

use crate::consts::*;
use crate::context::Context;
use crate::enums::Face;
use crate::error::{GlError, GlResult};
use crate::query::Value;
use crate::state::lighting::*;

impl Context {
    /// While GL_COLOR_MATERIAL is on, the tracked material properties are
    /// the current colour: draws and glGetMaterial apply it on the fly, and
    /// this stores it when tracking starts or stops (glEnable/glDisable,
    /// glColorMaterial), so the last tracked value stays afterwards.
    pub fn sync_color_material(&mut self) {
        if let Some((face, mode)) = self.color_material() {
            for &f in faces(face) {
                mode.apply(&mut self.lighting.materials[f], self.current.color);
            }
        }
    }

    /// glBegin: no vertex refers to an earlier material snapshot any more.
    pub fn lighting_begin(&mut self) {
        self.lighting.material_log.clear();
        self.current.material = 0;
    }

    // Commands.

    /// glLight{f,i}v: `values` holds `param.count()` floats.
    pub fn light(&mut self, light: u32, param: LightParam, values: &[f32]) -> GlResult {
        self.state_change()?;
        let index = light.wrapping_sub(GL_LIGHT0) as usize;
        if index >= MAX_LIGHTS {
            return Err(GlError::InvalidEnum);
        }
        let v4 = |d: f32| Vec4::new(values[0], values.get(1).copied().unwrap_or(d), values.get(2).copied().unwrap_or(d), values.get(3).copied().unwrap_or(d));
        let non_negative = |x: f32| if x >= 0.0 { Ok(x) } else { Err(GlError::InvalidValue) };
        let mv = *self.transform.modelview.top();
        let l = &mut self.lighting.lights[index];
        match param {
            LightParam::Ambient => l.ambient = v4(0.0),
            LightParam::Diffuse => l.diffuse = v4(0.0),
            LightParam::Specular => l.specular = v4(0.0),
            LightParam::Position => {
                let p = mv * v4(0.0).as_dvec4();
                l.position = p.as_vec4();
            }
            LightParam::SpotDirection => {
                let d = glam::DMat3::from_mat4(mv) * v4(0.0).truncate().as_dvec3();
                l.spot_direction = d.as_vec3();
            }
            LightParam::SpotExponent => {
                let e = values[0];
                if !(0.0..=MAX_EXPONENT).contains(&e) {
                    return Err(GlError::InvalidValue);
                }
                l.spot_exponent = e;
            }
            LightParam::SpotCutoff => {
                let c = values[0];
                if !((0.0..=90.0).contains(&c) || c == 180.0) {
                    return Err(GlError::InvalidValue);
                }
                l.spot_cutoff = c;
            }
            LightParam::ConstantAttenuation => l.attenuation[0] = non_negative(values[0])?,
            LightParam::LinearAttenuation => l.attenuation[1] = non_negative(values[0])?,
            LightParam::QuadraticAttenuation => l.attenuation[2] = non_negative(values[0])?,
        }
        Ok(())
    }

    /// glMaterial{f,i}v. Between glBegin and glEnd it applies to the
    /// vertices that follow (a snapshot per change, see `material_log`).
    pub fn material(&mut self, face: Face, param: MaterialParam, values: &[f32]) -> GlResult {
        if param == MaterialParam::Shininess && !(0.0..=MAX_EXPONENT).contains(&values[0]) {
            return Err(GlError::InvalidValue);
        }
        let inside = self.inside_begin_end();
        if inside {
            // Waiting quads were specified under the material before this change.
            self.flush_deferred_quads();
            if self.lighting.material_log.is_empty() {
                self.lighting.material_log.push(self.lighting.materials);
            }
        } else {
            self.flush_deferred_quads();
            self.lighting.material_log.clear();
            self.current.material = 0;
        }
        let color = Vec4::new(values[0], values.get(1).copied().unwrap_or(0.0), values.get(2).copied().unwrap_or(0.0), values.get(3).copied().unwrap_or(0.0));
        for &f in faces(face) {
            let m = &mut self.lighting.materials[f];
            match param {
                MaterialParam::Ambient => m.ambient = color,
                MaterialParam::Diffuse => m.diffuse = color,
                MaterialParam::AmbientAndDiffuse => {
                    m.ambient = color;
                    m.diffuse = color;
                }
                MaterialParam::Specular => m.specular = color,
                MaterialParam::Emission => m.emission = color,
                MaterialParam::Shininess => m.shininess = values[0],
                MaterialParam::ColorIndexes => m.color_indexes = [values[0], values[1], values[2]],
            }
        }
        if inside {
            self.lighting.material_log.push(self.lighting.materials);
            self.current.material = (self.lighting.material_log.len() - 1) as u32;
        }
        Ok(())
    }

    /// glLightModel{f,i}v.
    pub fn light_model(&mut self, param: LightModelParam, values: &[f32]) -> GlResult {
        self.state_change()?;
        let m = &mut self.lighting.model;
        match param {
            LightModelParam::Ambient => m.ambient = Vec4::new(values[0], values[1], values[2], values[3]),
            LightModelParam::LocalViewer => m.local_viewer = values[0] != 0.0,
            LightModelParam::TwoSide => m.two_side = values[0] != 0.0,
            LightModelParam::ColorControl => {
                m.separate_specular = if values[0] == GL_SINGLE_COLOR as f32 {
                    false
                } else if values[0] == GL_SEPARATE_SPECULAR_COLOR as f32 {
                    true
                } else {
                    return Err(GlError::InvalidEnum);
                }
            }
        }
        Ok(())
    }

    /// glColorMaterial.
    pub fn color_material_mode(&mut self, face: Face, mode: ColorMaterialMode) -> GlResult {
        self.state_change()?;
        self.sync_color_material();
        self.lighting.color_material_face = face;
        self.lighting.color_material_mode = mode;
        self.sync_color_material();
        Ok(())
    }

    // Queries.

    /// glGetLight: the value in eye coordinates for positions and directions.
    pub fn get_light(&self, light: u32, param: LightParam) -> GlResult<Value> {
        self.require_outside_begin_end()?;
        let index = light.wrapping_sub(GL_LIGHT0) as usize;
        let l = self.lighting.lights.get(index).ok_or(GlError::InvalidEnum)?;
        let v4 = |v: Vec4| v.as_dvec4().to_array().to_vec();
        Ok(match param {
            LightParam::Ambient => Value::Normalized(v4(l.ambient)),
            LightParam::Diffuse => Value::Normalized(v4(l.diffuse)),
            LightParam::Specular => Value::Normalized(v4(l.specular)),
            LightParam::Position => Value::Floats(v4(l.position)),
            LightParam::SpotDirection => Value::Floats(l.spot_direction.as_dvec3().to_array().to_vec()),
            LightParam::SpotExponent => Value::Floats(vec![l.spot_exponent as f64]),
            LightParam::SpotCutoff => Value::Floats(vec![l.spot_cutoff as f64]),
            LightParam::ConstantAttenuation => Value::Floats(vec![l.attenuation[0] as f64]),
            LightParam::LinearAttenuation => Value::Floats(vec![l.attenuation[1] as f64]),
            LightParam::QuadraticAttenuation => Value::Floats(vec![l.attenuation[2] as f64]),
        })
    }

    /// glGetMaterial (GL_FRONT or GL_BACK). With colour material on, the
    /// tracked properties are the current colour.
    pub fn get_material(&self, face: Face, param: MaterialParam) -> GlResult<Value> {
        self.require_outside_begin_end()?;
        let f = match face {
            Face::Front => 0,
            Face::Back => 1,
            Face::FrontAndBack => return Err(GlError::InvalidEnum),
        };
        let mut m = self.lighting.materials[f];
        if let Some((cm_face, mode)) = self.color_material() {
            if faces(cm_face).contains(&f) {
                mode.apply(&mut m, self.current.color);
            }
        }
        let v4 = |v: Vec4| Value::Normalized(v.as_dvec4().to_array().to_vec());
        Ok(match param {
            MaterialParam::Ambient => v4(m.ambient),
            MaterialParam::Diffuse => v4(m.diffuse),
            MaterialParam::Specular => v4(m.specular),
            MaterialParam::Emission => v4(m.emission),
            MaterialParam::Shininess => Value::Floats(vec![m.shininess as f64]),
            MaterialParam::ColorIndexes => Value::Floats(m.color_indexes.map(|x| x as f64).to_vec()),
            MaterialParam::AmbientAndDiffuse => return Err(GlError::InvalidEnum),
        })
    }

    /// glGet of the lighting pnames (None: not a lighting pname).
    pub fn query_lighting(&self, pname: u32) -> Option<Value> {
        let m = &self.lighting.model;
        Some(match pname {
            GL_LIGHT_MODEL_AMBIENT => Value::Normalized(m.ambient.as_dvec4().to_array().to_vec()),
            GL_LIGHT_MODEL_LOCAL_VIEWER => Value::Bools(vec![m.local_viewer]),
            GL_LIGHT_MODEL_TWO_SIDE => Value::Bools(vec![m.two_side]),
            GL_LIGHT_MODEL_COLOR_CONTROL => {
                Value::Ints(vec![if m.separate_specular { GL_SEPARATE_SPECULAR_COLOR } else { GL_SINGLE_COLOR } as i64])
            }
            GL_COLOR_MATERIAL_FACE => Value::Ints(vec![self.lighting.color_material_face.to_gl() as i64]),
            GL_COLOR_MATERIAL_PARAMETER => Value::Ints(vec![self.lighting.color_material_mode.to_gl() as i64]),
            GL_MAX_LIGHTS => Value::Ints(vec![MAX_LIGHTS as i64]),
            _ => return None,
        })
    }
}
