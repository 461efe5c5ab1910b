//! The GLUT shapes, with freeglut 3.x's vertices, normals, winding and
//! primitive types. `data` holds the tables extracted from freeglut; the
//! generators are ours.

mod data;
pub mod polyhedra;
pub mod round;
pub mod submit;
pub mod teapot;
