//! Headless GLUT (skeleton).
pub mod backend;
pub mod gl_api;
pub mod shapes;
pub mod shapes_digests;
pub mod shapes_osmesa_tests;
pub mod shapes_polyhedra;
pub mod shapes_teaset_data;
pub mod teapot;
