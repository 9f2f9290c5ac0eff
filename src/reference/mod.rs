//! The reference backend: the same unchanged program, rendered by Mesa's OSMesa instead of
//! glint's rasterizer, through glint's own GLUT (same window sizes, same frame capture).
//!
//! How every gl* call reaches OSMesa: `GLINT_BACKEND=osmesa` makes libglint's load-time
//! constructor ([`preload`]) restart the program with Mesa's libOSMesa preloaded by its full
//! path. libOSMesa exports the whole GL API, and a preloaded library comes before libglint in
//! the global symbol scope, so the program's own gl* calls and libGLU's land in OSMesa; glint's
//! GLUT calls Mesa through the library's own handle ([`osmesa::preloaded`]), and GLUT's OSMesa
//! backend (`crate::glut::osmesa_backend`) gives each window an OSMesa context drawing into a
//! heap buffer of the window's size.
//!
//! Mesa's library is always found by path ([`crate::dynlib::mesa_osmesa_path`]), never by the
//! name libOSMesa.so.8, which glint answers to as well: a comparison can never compare glint
//! with itself. libOSMesa is only ever loaded at run time; glint has no link-time dependency
//! on it.

pub mod osmesa;
pub mod preload;

/// The environment variable that selects the GL behind GLUT windows.
pub const BACKEND_VAR: &str = "GLINT_BACKEND";
/// The environment variable that selects OSMesa's gallium driver.
pub const DRIVER_VAR: &str = "GALLIUM_DRIVER";

/// Which GL renders GLUT windows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BackendKind {
    /// glint's own rasterizer (`GLINT_BACKEND` unset, empty or `glint`).
    Glint,
    /// Mesa's OSMesa (`GLINT_BACKEND=osmesa`).
    Osmesa,
}

impl BackendKind {
    /// Parses a `GLINT_BACKEND` value; `None` stands for the variable being unset.
    pub fn parse(value: Option<&str>) -> Result<BackendKind, String> {
        match value {
            None | Some("") | Some("glint") => Ok(BackendKind::Glint),
            Some("osmesa") => Ok(BackendKind::Osmesa),
            Some(other) => Err(format!("{BACKEND_VAR}={other} is not a backend (use glint or osmesa)")),
        }
    }

    /// The backend chosen by `GLINT_BACKEND`.
    pub fn from_env() -> Result<BackendKind, String> {
        let value = std::env::var_os(BACKEND_VAR);
        BackendKind::parse(value.as_ref().map(|v| v.to_str().unwrap_or("?")))
    }
}

/// The OSMesa driver name for messages: `GALLIUM_DRIVER`, or llvmpipe, which OSMesa picks
/// when the variable is unset.
pub fn osmesa_driver_name() -> String {
    match std::env::var(DRIVER_VAR) {
        Ok(driver) if !driver.is_empty() => driver,
        _ => "llvmpipe".to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn backend_names_parse() {
        assert_eq!(BackendKind::parse(None), Ok(BackendKind::Glint));
        assert_eq!(BackendKind::parse(Some("")), Ok(BackendKind::Glint));
        assert_eq!(BackendKind::parse(Some("glint")), Ok(BackendKind::Glint));
        assert_eq!(BackendKind::parse(Some("osmesa")), Ok(BackendKind::Osmesa));
        let error = BackendKind::parse(Some("OSMesa")).unwrap_err();
        assert!(error.contains("GLINT_BACKEND=OSMesa"), "{error}");
    }
}
