//! Headless GLUT (placeholder until the GLUT/GLU issue lands).
