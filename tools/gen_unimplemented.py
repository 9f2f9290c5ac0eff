#!/usr/bin/env python3
"""Writes glint's stubs for every GL 1.0-1.3 entry point that nothing implements yet (GLUT's come
from src/glut/glut.api now).

A program must never fail to link or load against glint, so each entry point of the API glint
claims is exported even before it works. The API is read from the system headers (facts of the
ABI: names and C signatures):
  - GL: /usr/include/GL/gl.h, from the top to the end of its GL_ARB_multitexture block
    (GL 1.0-1.3 core, GL_ARB_imaging, GL_ARB_multitexture);
  - GLUT: /usr/include/GL/freeglut_std.h and the commonly used part of freeglut_ext.h.
Every `fn glXxx` / `fn glutXxx` defined anywhere else under src/abi/ counts as implemented and
gets no stub.

Outputs (all generated; edit this script, not them):
  src/abi/gl/unimplemented.rs    #[no_mangle] stubs for missing gl* functions
  src/abi/gl/proc_types.rs       PFNGL...PROC typedefs for the GL 1.2/1.3/ARB_imaging functions
                                 (gl.h defines GL_VERSION_1_2/1_3, so glext.h skips its own)
  src/abi/glut_unimplemented.rs  #[no_mangle] stubs for missing glut* functions
  tools/abi/gl.txt, glut.txt     every function name glint must export (read by tests/exports.rs)

Usage:
  python3 tools/gen_unimplemented.py          # rewrite the outputs (run after implementing any
                                              # gl*/glut* function, then `cargo build`)
  python3 tools/gen_unimplemented.py --check  # exit 1 if an output is out of date
"""

import os
import re
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GL_H = "/usr/include/GL/gl.h"
GLEXT_H = "/usr/include/GL/glext.h"
FREEGLUT_STD_H = "/usr/include/GL/freeglut_std.h"
FREEGLUT_EXT_H = "/usr/include/GL/freeglut_ext.h"

GL_STUBS = "src/abi/gl/unimplemented.rs"
GL_PROC_TYPES = "src/abi/gl/proc_types.rs"
GLUT_STUBS = "src/abi/glut_unimplemented.rs"
GL_NAMES = "tools/abi/gl.txt"
GLUT_NAMES = "tools/abi/glut.txt"
GENERATED = {GL_STUBS, GL_PROC_TYPES, GLUT_STUBS}

# glext.h blocks that gl.h's version macros switch off, so gl.h must carry their PFN typedefs.
GLEXT_BLOCKS_SUPPRESSED = ["GL_VERSION_1_2", "GL_VERSION_1_3", "GL_ARB_imaging"]

# freeglut_ext.h functions left out: the joystick calls carry no FGAPI in freeglut's own header,
# and the error/warning callbacks take a va_list, which has no faithful Rust spelling for cbindgen.
GLUT_SKIPPED = {"glutInitErrorFunc", "glutInitWarningFunc"}

RUST_KEYWORDS = set(
    "as break const continue crate else enum extern false fn for if impl in let loop match mod "
    "move mut pub ref return self static struct super trait true type unsafe use where while "
    "async await dyn abstract become box do final macro override priv typeof unsized virtual "
    "yield try".split()
)

C_BASE_TYPES = {
    "void": "c_void",
    "int": "c_int",
    "unsigned int": "c_uint",
    "unsigned": "c_uint",
    "unsigned char": "c_uchar",
    "char": "c_char",
    "float": "c_float",
    "double": "c_double",
}


class Proto:
    def __init__(self, name, ret, params, section=""):
        self.name = name
        self.ret = ret  # Rust type or None for void
        self.params = params  # list of (rust_name, rust_type)
        self.section = section


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def strip_comments(text):
    return re.sub(r"/\*.*?\*/", " ", text, flags=re.S)


def rust_base_type(words):
    name = " ".join(words)
    if name in C_BASE_TYPES:
        return C_BASE_TYPES[name]
    if re.fullmatch(r"GL\w+|GLUTproc", name):
        return name
    raise ValueError(f"unknown C type {name!r}")


def rust_type(ctype):
    """C type text without a name ('const GLfloat *', 'GLvoid **') -> Rust type."""
    segments = ctype.replace("*", " * ").split("*")
    base_words = [w for w in segments[0].split() if w != "const"]
    pointee_const = "const" in segments[0].split()
    if base_words == ["void"] and len(segments) == 1:
        return None
    rust = rust_base_type(base_words)
    for level, after_star in enumerate(segments[1:]):
        rust = f"*{'const' if pointee_const else 'mut'} {rust}"
        # A `const` after this star qualifies the pointer itself, i.e. the next level's pointee.
        pointee_const = "const" in after_star.split()
    return rust


def rust_fn_pointer(ret, args):
    arg_types = [rust_type(split_param(a)[1]) for a in split_args(args)]
    arg_types = [t for t in arg_types if t is not None]
    ret_type = rust_type(ret)
    arrow = f" -> {ret_type}" if ret_type else ""
    return f"Option<unsafe extern \"C\" fn({', '.join(arg_types)}){arrow}>"


def split_args(args):
    """Splits a parameter list at its top-level commas (callback parameters have their own)."""
    args = args.strip()
    if args in ("", "void"):
        return []
    parts, depth, current = [], 0, ""
    for ch in args:
        depth += {"(": 1, ")": -1}.get(ch, 0)
        if ch == "," and depth == 0:
            parts.append(current.strip())
            current = ""
        else:
            current += ch
    return parts + [current.strip()]


def split_param(param):
    """'const GLfloat *v' -> ('v', 'const GLfloat *'); 'int' -> ('', 'int')."""
    param = param.strip()
    array = re.fullmatch(r"(.*?)(\w+)\s*\[\s*\d*\s*\]", param)
    if array:
        return array.group(2), array.group(1) + " *"
    m = re.fullmatch(r"(.*?[\s*])(\w+)", param)
    if m and m.group(2) not in ("int", "char", "float", "double", "void", "unsigned") and not m.group(2).startswith("GL"):
        return m.group(2), m.group(1)
    return "", param


def rust_param(param, index):
    fn_ptr = re.fullmatch(r"(.*?)\(\s*\*\s*(\w*)\s*\)\s*\((.*)\)", param.strip(), flags=re.S)
    if fn_ptr:
        name, rtype = fn_ptr.group(2), rust_fn_pointer(fn_ptr.group(1), fn_ptr.group(3))
    else:
        name, ctype = split_param(param)
        rtype = rust_type(ctype)
    name = name or f"arg{index}"
    if name in RUST_KEYWORDS:
        name += "_"
    return name, rtype


def parse_protos(text, prefix, entry, keep=lambda name: True):
    """Finds the `PREFIX <ret> ENTRY name( params );` declarations whose name `keep` accepts."""
    protos = []
    pattern = rf"\b{prefix}\s+([^;{{}}]*?)\s*\b{entry}\s+(\w+)\s*\((.*?)\)\s*;"
    for m in re.finditer(pattern, text, flags=re.S):
        ret, name, args = m.group(1), m.group(2), " ".join(m.group(3).split())
        if not keep(name):
            continue
        try:
            params = [rust_param(p, i) for i, p in enumerate(split_args(args))]
            protos.append(Proto(name, rust_type(ret), params))
        except ValueError as e:
            raise ValueError(f"{name}: {e}") from None
    return protos


def gl_sections(text):
    """Splits gl.h (up to the end of GL_ARB_multitexture) into (section title, text) pieces."""
    end = text.index("#endif /* GL_ARB_multitexture */")
    text = text[:end]
    marks = [(m.start(), m.group(1)) for m in re.finditer(
        r"^ \* (OpenGL 1\.2|GL_ARB_imaging|OpenGL 1\.3|GL_ARB_multitexture)\b", text, flags=re.M)]
    bounds = [(0, "OpenGL 1.0/1.1")] + marks + [(len(text), "")]
    return [(title, text[start:bounds[i + 1][0]]) for i, (start, title) in enumerate(bounds[:-1])]


def gl_protos():
    protos = []
    for title, text in gl_sections(read(GL_H)):
        for p in parse_protos(strip_comments(text), "GLAPI", "GLAPIENTRY"):
            p.section = title
            protos.append(p)
    return protos


def glext_suppressed_pfn_names():
    """Function names whose PFN typedef lives in a glext.h block that glint's gl.h switches off."""
    text = read(GLEXT_H)
    names = set()
    for block in GLEXT_BLOCKS_SUPPRESSED:
        m = re.search(rf"#ifndef {block}\n(.*?)#endif /\* {block} \*/", text, flags=re.S)
        if not m:
            raise ValueError(f"{GLEXT_H} has no {block} block")
        names |= {n for n in re.findall(r"\bPFN(GL\w+)PROC\b", m.group(1))}
    return names


def is_wanted_glut_function(name):
    # __glut*WithExit are Windows-only CRT workarounds.
    return name.startswith("glut") and name not in GLUT_SKIPPED


def glut_protos():
    protos = []
    for path in (FREEGLUT_STD_H, FREEGLUT_EXT_H):
        text = strip_comments(read(path))
        protos += parse_protos(text, "FGAPI", "FGAPIENTRY", keep=is_wanted_glut_function)
    return protos


def implemented_names():
    """Every gl*/glut* function defined by hand under src/abi/ (generated files excluded)."""
    names = set()
    root = os.path.join(REPO, "src", "abi")
    for dirpath, _, files in os.walk(root):
        for f in files:
            path = os.path.join(dirpath, f)
            if f.endswith(".rs") and os.path.relpath(path, REPO) not in GENERATED:
                names |= set(re.findall(r"\bfn\s+(gl\w+)\s*\(", read(path)))
    return names


def default_value(rtype):
    if rtype.startswith("*const"):
        return "std::ptr::null()"
    if rtype.startswith("*mut"):
        return "std::ptr::null_mut()"
    if rtype.startswith("Option<") or rtype == "GLUTproc":
        return "None"
    if rtype in ("GLfloat", "GLdouble", "GLclampf", "GLclampd", "c_float", "c_double"):
        return "0.0"
    return "0"


def rust_stub(p, helper):
    args = ", ".join(f"{n}: {t}" for n, t in p.params)
    ret = f" -> {p.ret}" if p.ret else ""
    body = [f'    {helper}("{p.name}");']
    if p.ret:
        body.append(f"    {default_value(p.ret)}")
    return "\n".join(["#[no_mangle]", f'pub extern "C" fn {p.name}({args}){ret} {{', *body, "}"])


HEADER_NOTE = """\
// GENERATED by tools/gen_unimplemented.py from {source}; do not edit.
// Regenerate after implementing any of these functions elsewhere under src/abi/:
//     python3 tools/gen_unimplemented.py && cargo build
"""

GL_STUBS_PRELUDE = """\
//! Exported stubs for the GL 1.0-1.3 entry points glint does not implement yet.
//!
//! A program built for GL 1.3 must link and load; calling one of these prints the function's
//! name once on stderr, records GL_INVALID_OPERATION and returns 0 / null.
#![allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
// Once every function is implemented the helper and imports below go unused.
#![allow(dead_code, unused_imports)]

use crate::abi::dispatch::{report_once, with_context};
use crate::gl::enums::GL_INVALID_OPERATION;
use crate::gl::types::*;

/// What every unimplemented gl* call does: says so once, and flags a GL error.
fn unimplemented_call(name: &str) {
    report_once(&format!("{name} is not implemented yet"));
    with_context(|ctx| ctx.record_error(GL_INVALID_OPERATION));
}
"""

GLUT_STUBS_PRELUDE = """\
//! Exported stubs for the GLUT (freeglut) entry points glint does not implement yet.
//!
//! A program built against freeglut must link and load; calling one of these prints the
//! function's name once on stderr and returns 0 / null.
#![allow(non_snake_case, unused_variables, clippy::too_many_arguments)]
// Once every function is implemented the helper and imports below go unused.
#![allow(dead_code, unused_imports)]

use crate::abi::dispatch::report_once;
{glutproc_import}use crate::gl::types::*;
{raw_imports}
/// What every unimplemented glut* call does: says so once.
fn unimplemented_glut_call(name: &str) {
    report_once(&format!("{name} is not implemented yet"));
}
"""

PROC_TYPES_PRELUDE = """\
//! Function pointer types (PFNGL...PROC) for the GL 1.2, 1.3 and ARB_imaging functions.
//!
//! glint's gl.h defines GL_VERSION_1_2, GL_VERSION_1_3 and GL_ARB_imaging, which makes the
//! system glext.h skip its blocks for them, typedefs included; cbindgen writes these instead.
#![allow(clippy::upper_case_acronyms)]

use crate::gl::types::*;
"""


def gl_stubs_file(protos, implemented):
    missing = [p for p in protos if p.name not in implemented]
    parts = [HEADER_NOTE.format(source=GL_H), GL_STUBS_PRELUDE]
    section = None
    for p in missing:
        if p.section != section:
            section = p.section
            parts.append(f"// --- {section} ---\n")
        parts.append(rust_stub(p, "unimplemented_call") + "\n")
    return "\n".join(parts)


def glut_stubs_file(protos, implemented):
    missing = [p for p in protos if p.name not in implemented]
    stubs = [rust_stub(p, "unimplemented_glut_call") + "\n" for p in missing]
    code = "".join(stubs)
    glutproc = "use crate::abi::glut_enums::GLUTproc;\n" if "GLUTproc" in code else ""
    prelude = GLUT_STUBS_PRELUDE.replace("{raw_imports}", raw_imports(code))
    prelude = prelude.replace("{glutproc_import}", glutproc)
    parts = [HEADER_NOTE.format(source="freeglut_std.h and freeglut_ext.h"), prelude] + stubs
    return "\n".join(parts)


def raw_imports(code):
    """The `use std::os::raw::...` line for the C types `code` mentions (none: no line)."""
    used = sorted({t for t in C_BASE_TYPES.values() if re.search(rf"\b{t}\b", code)})
    return f"use std::os::raw::{{{', '.join(used)}}};\n" if used else ""


def proc_types_file(protos):
    wanted = glext_suppressed_pfn_names()
    parts = [HEADER_NOTE.format(source=f"{GL_H} and {GLEXT_H}"), PROC_TYPES_PRELUDE]
    for p in protos:
        key = p.name.upper()
        if key in wanted:
            args = ", ".join(t for _, t in p.params)
            ret = f" -> {p.ret}" if p.ret else ""
            parts.append(f'pub type PFN{key}PROC = Option<unsafe extern "C" fn({args}){ret}>;')
    return "\n".join(parts) + "\n"


def names_file(protos):
    return "".join(f"{p.name}\n" for p in protos)


def outputs():
    gl = gl_protos()
    implemented = implemented_names()
    return {
        GL_STUBS: gl_stubs_file(gl, implemented),
        GL_PROC_TYPES: proc_types_file(gl),
        GL_NAMES: names_file(gl),
    }


def main():
    check = "--check" in sys.argv[1:]
    stale = []
    for rel, text in outputs().items():
        path = os.path.join(REPO, rel)
        old = read(path) if os.path.exists(path) else None
        if old == text:
            continue
        stale.append(rel)
        if not check:
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
    verb = "out of date" if check else "written"
    for rel in stale:
        print(f"{verb}: {rel}")
    return 1 if check and stale else 0


if __name__ == "__main__":
    sys.exit(main())
