//! The GL vocabulary every layer may use: the C types and enum values of the headers, the
//! conversions GL defines between C scalars and floats, and the once-only diagnostics glint
//! prints on stderr. It depends on nothing else of glint.

pub mod convert;
pub mod diag;
pub mod enum_names;
pub mod enums;
pub mod types;

pub use diag::{guarded, report_once};
