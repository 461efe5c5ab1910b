//! GLUT display-mode bits and query enums (values as in GLUT/freeglut headers).
pub const INDEX: u32 = 0x0001;
pub const DOUBLE: u32 = 0x0002;
pub const ACCUM: u32 = 0x0004;
pub const ALPHA: u32 = 0x0008;
pub const DEPTH: u32 = 0x0010;
pub const STENCIL: u32 = 0x0020;
pub const MULTISAMPLE: u32 = 0x0080;
pub const STEREO: u32 = 0x0100;
pub const SRGB: u32 = 0x1000;
