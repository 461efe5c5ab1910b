//! Lighting state as plain data: the eight lights, the front and back
//! materials, the light model and glColorMaterial, with the spec's initial
//! values (GL 2.1 tables 6.9–6.11).
//!
//! In: nothing but the values the commands in `crate::lighting` store. Out:
//! what `crate::lighting::LightingSetup` reads once per draw and what
//! glGetLight/glGetMaterial/glGet return. Positions and spot directions are
//! kept in eye coordinates, as the spec stores them.
//!
//! Also the typed parameter names of glLight, glMaterial, glLightModel and
//! glColorMaterial (decoded at the boundary, INVALID_ENUM otherwise).

use glam::{Vec3, Vec4};

use crate::consts::*;
use crate::enums::Face;
use crate::error::GlError;

/// GL_MAX_LIGHTS.
pub const MAX_LIGHTS: usize = 8;
/// Largest GL_SHININESS and GL_SPOT_EXPONENT.
pub const MAX_EXPONENT: f32 = 128.0;

/// One light source.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Light {
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    /// Eye coordinates; w = 0 is a directional light.
    pub position: Vec4,
    /// Eye coordinates (not normalised: the equation normalises it).
    pub spot_direction: Vec3,
    pub spot_exponent: f32,
    /// Degrees: [0, 90] or 180.
    pub spot_cutoff: f32,
    /// Constant, linear, quadratic.
    pub attenuation: [f32; 3],
}

impl Light {
    /// The initial state of light `i`: LIGHT0 has white diffuse and specular.
    pub fn initial(i: usize) -> Self {
        let white = if i == 0 { Vec4::ONE } else { Vec4::new(0.0, 0.0, 0.0, 1.0) };
        Self {
            ambient: Vec4::new(0.0, 0.0, 0.0, 1.0),
            diffuse: white,
            specular: white,
            position: Vec4::new(0.0, 0.0, 1.0, 0.0),
            spot_direction: Vec3::new(0.0, 0.0, -1.0),
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }
}

/// A material (one face).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Material {
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    pub emission: Vec4,
    pub shininess: f32,
    /// Colour-index lighting indexes (stored and returned only: RGBA contexts).
    pub color_indexes: [f32; 3],
}

impl Default for Material {
    fn default() -> Self {
        Self {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            diffuse: Vec4::new(0.8, 0.8, 0.8, 1.0),
            specular: Vec4::new(0.0, 0.0, 0.0, 1.0),
            emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
            shininess: 0.0,
            color_indexes: [0.0, 1.0, 1.0],
        }
    }
}

/// glLightModel state.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct LightModel {
    pub ambient: Vec4,
    pub local_viewer: bool,
    pub two_side: bool,
    /// GL_SEPARATE_SPECULAR_COLOR (else GL_SINGLE_COLOR).
    pub separate_specular: bool,
}

impl Default for LightModel {
    fn default() -> Self {
        Self { ambient: Vec4::new(0.2, 0.2, 0.2, 1.0), local_viewer: false, two_side: false, separate_specular: false }
    }
}

/// The material property glColorMaterial makes track the current colour.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum ColorMaterialMode {
    Emission,
    Ambient,
    Diffuse,
    Specular,
    AmbientAndDiffuse,
}

impl TryFrom<u32> for ColorMaterialMode {
    type Error = GlError;
    fn try_from(raw: u32) -> Result<Self, GlError> {
        Ok(match raw {
            GL_EMISSION => Self::Emission,
            GL_AMBIENT => Self::Ambient,
            GL_DIFFUSE => Self::Diffuse,
            GL_SPECULAR => Self::Specular,
            GL_AMBIENT_AND_DIFFUSE => Self::AmbientAndDiffuse,
            _ => return Err(GlError::InvalidEnum),
        })
    }
}

impl ColorMaterialMode {
    pub const fn to_gl(self) -> u32 {
        match self {
            Self::Emission => GL_EMISSION,
            Self::Ambient => GL_AMBIENT,
            Self::Diffuse => GL_DIFFUSE,
            Self::Specular => GL_SPECULAR,
            Self::AmbientAndDiffuse => GL_AMBIENT_AND_DIFFUSE,
        }
    }

    /// Writes `color` into the properties this mode tracks.
    pub fn apply(self, m: &mut Material, color: Vec4) {
        match self {
            Self::Emission => m.emission = color,
            Self::Ambient => m.ambient = color,
            Self::Diffuse => m.diffuse = color,
            Self::Specular => m.specular = color,
            Self::AmbientAndDiffuse => {
                m.ambient = color;
                m.diffuse = color;
            }
        }
    }
}

/// glLight parameter names.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum LightParam {
    Ambient,
    Diffuse,
    Specular,
    Position,
    SpotDirection,
    SpotExponent,
    SpotCutoff,
    ConstantAttenuation,
    LinearAttenuation,
    QuadraticAttenuation,
}

impl TryFrom<u32> for LightParam {
    type Error = GlError;
    fn try_from(raw: u32) -> Result<Self, GlError> {
        Ok(match raw {
            GL_AMBIENT => Self::Ambient,
            GL_DIFFUSE => Self::Diffuse,
            GL_SPECULAR => Self::Specular,
            GL_POSITION => Self::Position,
            GL_SPOT_DIRECTION => Self::SpotDirection,
            GL_SPOT_EXPONENT => Self::SpotExponent,
            GL_SPOT_CUTOFF => Self::SpotCutoff,
            GL_CONSTANT_ATTENUATION => Self::ConstantAttenuation,
            GL_LINEAR_ATTENUATION => Self::LinearAttenuation,
            GL_QUADRATIC_ATTENUATION => Self::QuadraticAttenuation,
            _ => return Err(GlError::InvalidEnum),
        })
    }
}

impl LightParam {
    /// How many values the parameter has.
    pub const fn count(self) -> usize {
        match self {
            Self::Ambient | Self::Diffuse | Self::Specular | Self::Position => 4,
            Self::SpotDirection => 3,
            _ => 1,
        }
    }

    /// Whether integer forms map the values as colours ([-1, 1] ↔ full range).
    pub const fn is_color(self) -> bool {
        matches!(self, Self::Ambient | Self::Diffuse | Self::Specular)
    }
}

/// glMaterial parameter names.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum MaterialParam {
    Ambient,
    Diffuse,
    AmbientAndDiffuse,
    Specular,
    Emission,
    Shininess,
    ColorIndexes,
}

impl TryFrom<u32> for MaterialParam {
    type Error = GlError;
    fn try_from(raw: u32) -> Result<Self, GlError> {
        Ok(match raw {
            GL_AMBIENT => Self::Ambient,
            GL_DIFFUSE => Self::Diffuse,
            GL_AMBIENT_AND_DIFFUSE => Self::AmbientAndDiffuse,
            GL_SPECULAR => Self::Specular,
            GL_EMISSION => Self::Emission,
            GL_SHININESS => Self::Shininess,
            GL_COLOR_INDEXES => Self::ColorIndexes,
            _ => return Err(GlError::InvalidEnum),
        })
    }
}

impl MaterialParam {
    pub const fn count(self) -> usize {
        match self {
            Self::Shininess => 1,
            Self::ColorIndexes => 3,
            _ => 4,
        }
    }

    pub const fn is_color(self) -> bool {
        !matches!(self, Self::Shininess | Self::ColorIndexes)
    }
}

/// glLightModel parameter names.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum LightModelParam {
    Ambient,
    LocalViewer,
    TwoSide,
    ColorControl,
}

impl TryFrom<u32> for LightModelParam {
    type Error = GlError;
    fn try_from(raw: u32) -> Result<Self, GlError> {
        Ok(match raw {
            GL_LIGHT_MODEL_AMBIENT => Self::Ambient,
            GL_LIGHT_MODEL_LOCAL_VIEWER => Self::LocalViewer,
            GL_LIGHT_MODEL_TWO_SIDE => Self::TwoSide,
            GL_LIGHT_MODEL_COLOR_CONTROL => Self::ColorControl,
            _ => return Err(GlError::InvalidEnum),
        })
    }
}

impl LightModelParam {
    pub const fn count(self) -> usize {
        match self {
            Self::Ambient => 4,
            _ => 1,
        }
    }
}

/// All lighting state of a context.
#[derive(Clone, Debug, PartialEq)]
pub struct LightingState {
    pub lights: [Light; MAX_LIGHTS],
    /// Front, back.
    pub materials: [Material; 2],
    pub model: LightModel,
    pub color_material_face: Face,
    pub color_material_mode: ColorMaterialMode,
    /// Materials in effect for the vertices of the open glBegin/glEnd, when
    /// glMaterial was called inside it: entry k is what vertices whose
    /// `CurrentAttribs::material` is k use (empty: all use `materials`).
    pub material_log: Vec<[Material; 2]>,
}

impl Default for LightingState {
    fn default() -> Self {
        Self {
            lights: std::array::from_fn(Light::initial),
            materials: [Material::default(); 2],
            model: LightModel::default(),
            color_material_face: Face::FrontAndBack,
            color_material_mode: ColorMaterialMode::AmbientAndDiffuse,
            material_log: Vec::new(),
        }
    }
}

impl LightingState {
    /// The material pair vertex attribute `index` refers to.
    #[inline]
    pub fn materials_at(&self, index: u32) -> &[Material; 2] {
        self.material_log.get(index as usize).unwrap_or(&self.materials)
    }
}

/// Which of [front, back] a face selects.
pub fn faces(face: Face) -> &'static [usize] {
    match face {
        Face::Front => &[0],
        Face::Back => &[1],
        Face::FrontAndBack => &[0, 1],
    }
}
