//! Exported glut* entry points.
