//! glint: OpenGL 1.x on the CPU, with a headless GLUT, checked against Mesa's OSMesa.
//!
//! The layers, in the order a vertex meets them:
//! - [`abi`]: the exported C entry points (`gl*`, `glut*`) and the header types and enums;
//! - [`context`]: GL state, errors and the immediate-mode front end;
//! - [`vertex`]: the vertex stages (transform, normals, lighting, clipping, viewport);
//! - [`raster`]: the rasterizer and framebuffer, which know nothing of GL;
//! - [`gl`]: the GL vocabulary at the bottom (types, enums, conversions, diagnostics);
//! - [`glut`]: the headless window system and frame capture;
//! - [`image`], [`reference`], [`cli`]: image files and diffs, the OSMesa reference backend,
//!   and the `glint` command;
//! - [`dynlib`]: the process's dynamic symbol lookup (dlopen, dlsym, dladdr).

pub mod abi;
pub mod cli;
pub mod context;
pub mod demo;
pub mod dynlib;
pub mod gl;
pub mod glut;
pub mod image;
pub mod raster;
pub mod reference;
pub mod vertex;
