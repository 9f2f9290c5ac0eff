//! Paths as one place sees another: a report's images from the report, glint's libraries
//! from a program (`$ORIGIN`).

use std::path::{Component, Path, PathBuf};

/// `path` as seen from the directory `base`, both absolute: `../shard-2/0007-spin`. A `..`
/// in `path` (a merged report's row pointing into a shard beside it) is resolved first.
pub fn relative_path(path: &Path, base: &Path) -> String {
    let path = without_dot_dots(path);
    let base = without_dot_dots(base);
    let common = path.iter().zip(&base).take_while(|(a, b)| a == b).count();
    let mut relative = PathBuf::new();
    for _ in common..base.len() {
        relative.push("..");
    }
    for component in &path[common..] {
        relative.push(component);
    }
    if relative.as_os_str().is_empty() {
        ".".to_string()
    } else {
        relative.to_string_lossy().into_owned()
    }
}

/// The components of an absolute path with each `..` taking away the one before it. Lexical:
/// callers pass paths from `canonicalize`, so no symbolic link is undone.
fn without_dot_dots(path: &Path) -> Vec<Component<'_>> {
    let mut kept = Vec::new();
    for component in path.components() {
        match component {
            Component::ParentDir if matches!(kept.last(), Some(Component::Normal(_))) => {
                kept.pop();
            }
            Component::CurDir => {}
            other => kept.push(other),
        }
    }
    kept
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_paths() {
        assert_eq!(relative_path(Path::new("/a/b/c"), Path::new("/a")), "b/c");
        assert_eq!(relative_path(Path::new("/a/b"), Path::new("/a/c/d")), "../../b");
        assert_eq!(relative_path(Path::new("/a"), Path::new("/a")), ".");
        assert_eq!(relative_path(Path::new("/r/all/../s1/./x"), Path::new("/r")), "s1/x");
    }
}
