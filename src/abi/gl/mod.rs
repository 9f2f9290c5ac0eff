//! Exported gl* entry points.
