//! fixedgl: OpenGL 1.x fixed-function in software.
