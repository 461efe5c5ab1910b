//! The lighting equation of GL 2.1 §2.14.1, in f64, exactly as written.
//!
//! In: the light, material and light-model state, a vertex in eye coordinates
//! and its eye-space normal. Out: the primary and secondary colour of one face,
//! clamped to [0, 1] (§2.14.8).
//!
//! c = e_cm + a_cm·a_cs + Σ att_i·spot_i·[a_cm·a_cli + (n⊙VP_i)·d_cm·d_cli + f_i·(n⊙ĥ_i)^s_rm·s_cm·s_cli]
//! with u⊙v = max(u·v, 0). Spec semantics where Mesa differs (see
//! /work/shared/MESA-NOTES.md): a spot light includes the cone's edge
//! (spot dot ≥ cos cutoff), and shininess 0 gives (n⊙ĥ)^0 = 1 for every light.

use crate::math::{dot3, length3, normalize3, Vec3, Vec4};

#[derive(Clone, Copy, Debug)]
pub struct Light {
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    /// In eye coordinates (transformed by the modelview when specified).
    pub position: Vec4,
    /// In eye coordinates (upper 3×3 of the modelview when specified).
    pub spot_direction: Vec3,
    pub spot_exponent: f64,
    pub spot_cutoff: f64,
    pub attenuation: [f64; 3],
}

impl Light {
    pub fn default_for(index: usize) -> Light {
        let bright = if index == 0 { [1.0, 1.0, 1.0, 1.0] } else { [0.0, 0.0, 0.0, 1.0] };
        Light {
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: bright,
            specular: bright,
            position: [0.0, 0.0, 1.0, 0.0],
            spot_direction: [0.0, 0.0, -1.0],
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }
}

#[derive(Clone, Copy, Debug)]
pub struct Material {
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    pub emission: Vec4,
    pub shininess: f64,
}

impl Default for Material {
    fn default() -> Material {
        Material {
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
        }
    }
}

#[derive(Clone, Copy, Debug)]
pub struct LightModel {
    pub ambient: Vec4,
    pub local_viewer: bool,
    pub two_side: bool,
    pub separate_specular: bool,
}

impl Default for LightModel {
    fn default() -> LightModel {
        LightModel { ambient: [0.2, 0.2, 0.2, 1.0], local_viewer: false, two_side: false, separate_specular: false }
    }
}

/// Primary and secondary colour of one face, each clamped to [0, 1].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FaceColor {
    pub primary: Vec4,
    pub secondary: Vec4,
}

fn clamp01(v: f64) -> f64 {
    if v.is_nan() {
        0.0
    } else {
        v.clamp(0.0, 1.0)
    }
}

/// cos of a cutoff in degrees, exact at 90° (where f64 cos gives 6e-17).
fn cos_degrees(deg: f64) -> f64 {
    if deg == 90.0 {
        0.0
    } else {
        deg.to_radians().cos()
    }
}

/// Lights one face. `eye` is the vertex in eye coordinates (homogeneous),
/// `n` the normal to use for this face (already negated for a back face).
pub fn shade(lights: &[&Light], model: &LightModel, m: &Material, eye: Vec4, n: Vec3) -> FaceColor {
    // The vertex as a point; w = 0 would be a point at infinity, for which
    // GL gives no meaning: treat its direction as the position.
    let w = if eye[3] != 0.0 { eye[3] } else { 1.0 };
    let v = [eye[0] / w, eye[1] / w, eye[2] / w];
    let mut rgb = [0.0; 3];
    let mut spec = [0.0; 3];
    for c in 0..3 {
        rgb[c] = m.emission[c] + m.ambient[c] * model.ambient[c];
    }
    for light in lights {
        let p = light.position;
        let (vp, att) = if p[3] != 0.0 {
            let to_light = [p[0] / p[3] - v[0], p[1] / p[3] - v[1], p[2] / p[3] - v[2]];
            let d = length3(to_light);
            let [k0, k1, k2] = light.attenuation;
            (normalize3(to_light), 1.0 / (k0 + k1 * d + k2 * d * d))
        } else {
            (normalize3([p[0], p[1], p[2]]), 1.0)
        };
        let spot = if light.spot_cutoff == 180.0 {
            1.0
        } else {
            let s = normalize3(light.spot_direction);
            let d = dot3([-vp[0], -vp[1], -vp[2]], s).max(0.0);
            if d >= cos_degrees(light.spot_cutoff) {
                d.powf(light.spot_exponent)
            } else {
                0.0
            }
        };
        let n_vp = dot3(n, vp).max(0.0);
        let eye_dir = if model.local_viewer { normalize3([-v[0], -v[1], -v[2]]) } else { [0.0, 0.0, 1.0] };
        let h = normalize3([vp[0] + eye_dir[0], vp[1] + eye_dir[1], vp[2] + eye_dir[2]]);
        let f = if n_vp != 0.0 { 1.0 } else { 0.0 };
        let n_h = dot3(n, h).max(0.0);
        // (n⊙ĥ)^s with 0^0 = 1 (powf gives that).
        let spec_factor = f * n_h.powf(m.shininess);
        let k = att * spot;
        for c in 0..3 {
            rgb[c] += k * (m.ambient[c] * light.ambient[c] + n_vp * m.diffuse[c] * light.diffuse[c]);
            spec[c] += k * spec_factor * m.specular[c] * light.specular[c];
        }
    }
    let alpha = clamp01(m.diffuse[3]);
    if model.separate_specular {
        FaceColor {
            primary: [clamp01(rgb[0]), clamp01(rgb[1]), clamp01(rgb[2]), alpha],
            secondary: [clamp01(spec[0]), clamp01(spec[1]), clamp01(spec[2]), 0.0],
        }
    } else {
        FaceColor {
            primary: [clamp01(rgb[0] + spec[0]), clamp01(rgb[1] + spec[1]), clamp01(rgb[2] + spec[2]), alpha],
            secondary: [0.0; 4],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_light0_on_a_facing_normal() {
        let l = Light::default_for(0);
        let c = shade(&[&l], &LightModel::default(), &Material::default(), [0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0]);
        // 0.2·0.2 (scene ambient) + 1·0.8 (diffuse); specular material is black.
        assert!((c.primary[0] - 0.84).abs() < 1e-15);
        assert_eq!(c.primary[3], 1.0); // the diffuse alpha
    }

    #[test]
    fn shininess_zero_gives_full_specular_even_with_a_spot() {
        let mut l = Light::default_for(0);
        l.position = [0.0, 0.0, 5.0, 1.0];
        l.spot_cutoff = 30.0;
        let m = Material { specular: [1.0; 4], diffuse: [0.0, 0.0, 0.0, 1.0], ambient: [0.0, 0.0, 0.0, 1.0], ..Material::default() };
        let model = LightModel { separate_specular: true, ..LightModel::default() };
        let c = shade(&[&l], &model, &m, [0.3, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0]);
        assert_eq!(c.secondary[0], 1.0);
    }

    #[test]
    fn spot_cone_includes_its_edge() {
        // The vertex lies exactly on a 45° cone from a light at the origin.
        let mut l = Light::default_for(0);
        l.position = [0.0, 0.0, 0.0, 1.0];
        l.spot_direction = [0.0, 0.0, -1.0];
        l.spot_cutoff = 90.0;
        let m = Material { ambient: [0.0, 0.0, 0.0, 1.0], ..Material::default() };
        let model = LightModel { ambient: [0.0; 4], ..LightModel::default() };
        // Light behind-perpendicular: spot dot = 0 = cos 90°, inside; n·VP = 1.
        let c = shade(&[&l], &model, &m, [1.0, 0.0, 0.0, 1.0], [-1.0, 0.0, 0.0]);
        assert!((c.primary[0] - 0.8).abs() < 1e-15);
    }
}
