//! glutInit's command line: the X11 options GLUT accepts are removed from argv, as freeglut does,
//! so that the program sees only its own arguments.

/// What the standard options asked for.
#[derive(Debug, Default, PartialEq)]
pub struct StandardOptions {
    pub geometry: Option<Geometry>,
}

#[derive(Debug, Default, PartialEq)]
pub struct Geometry {
    pub size: Option<(i32, i32)>,
    pub position: Option<(i32, i32)>,
}

/// Splits `args` (without argv[0]) into the standard options and the arguments to keep.
pub fn strip_standard_options(args: &[String]) -> (StandardOptions, Vec<usize>) {
    let mut options = StandardOptions::default();
    let mut keep = Vec::new();
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "-display" | "-geometry" if i + 1 < args.len() => {
                if args[i] == "-geometry" {
                    options.geometry = Some(parse_geometry(&args[i + 1]));
                }
                i += 2;
                continue;
            }
            "-iconic" | "-indirect" | "-direct" | "-gldebug" | "-sync" => {}
            _ => keep.push(i),
        }
        i += 1;
    }
    (options, keep)
}

/// Parses X11 geometry: WxH, +X+Y, or WxH+X+Y (signs allowed on X and Y).
pub fn parse_geometry(spec: &str) -> Geometry {
    let mut g = Geometry::default();
    let (size_part, pos_part) = match spec.find(['+', '-']) {
        Some(at) => spec.split_at(at),
        None => (spec, ""),
    };
    if let Some((w, h)) = size_part.split_once(['x', 'X']) {
        if let (Ok(w), Ok(h)) = (w.parse(), h.parse()) {
            g.size = Some((w, h));
        }
    }
    let signed: Vec<i32> = split_signed(pos_part);
    if signed.len() == 2 {
        g.position = Some((signed[0], signed[1]));
    }
    g
}

fn split_signed(s: &str) -> Vec<i32> {
    let mut out = Vec::new();
    let mut start = 0;
    for (i, c) in s.char_indices().skip(1) {
        if c == '+' || c == '-' {
            out.push(&s[start..i]);
            start = i;
        }
    }
    if !s.is_empty() {
        out.push(&s[start..]);
    }
    out.iter().filter_map(|p| p.parse().ok()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn geometry_and_flags_are_removed() {
        let args: Vec<String> = ["-geometry", "640x480+10+20", "mine", "-iconic", "-x"].map(String::from).to_vec();
        let (opts, keep) = strip_standard_options(&args);
        assert_eq!(keep, vec![2, 4]);
        let g = opts.geometry.unwrap();
        assert_eq!(g.size, Some((640, 480)));
        assert_eq!(g.position, Some((10, 20)));
    }
}
