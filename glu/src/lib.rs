//! GLU (placeholder until the GLUT/GLU issue lands).
