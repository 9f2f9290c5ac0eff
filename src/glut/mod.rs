//! Headless GLUT (skeleton).
pub mod backend;
pub mod gl_api;
