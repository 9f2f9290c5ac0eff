//! The OSMesa preload mechanism, end to end in a real C process: a program linked against
//! libglint (as its libGL) is restarted by libglint's constructor with libOSMesa preloaded when
//! `GLINT_BACKEND=osmesa`, so its own gl* calls, and libGLU's, reach OSMesa.
//!
//! The C program stands in for a GLUT program plus glint's GLUT: it creates the OSMesa context
//! itself through `dlsym(RTLD_DEFAULT)` (as glint's GLUT backend does), then calls GL directly.
//! Its gl* references are weak, so it links whatever libglint exports today; it reports where
//! each one resolved. libglint exports the OSMesa API as well, so under glint the program draws
//! with glint's OSMesa, and under the reference backend with Mesa's, preloaded by its path.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

mod common;
use common::{cargo_output_dir, library as fresh_libglint};

const PROGRAM: &str = r#"
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef unsigned int GLenum;
#pragma weak glClear
#pragma weak glClearColor
#pragma weak glReadPixels
void glClear(unsigned int mask);
void glClearColor(float r, float g, float b, float a);
void glReadPixels(int x, int y, int w, int h, GLenum format, GLenum type, void *pixels);
#pragma weak glGetFloatv
void glGetFloatv(GLenum pname, float *values);
/* libGLU's own GL calls must reach OSMesa too */
void gluOrtho2D(double left, double right, double bottom, double top);

static const char *library_of(void *address)
{
    Dl_info info;
    if (address == NULL) return "unresolved";
    if (!dladdr(address, &info) || info.dli_fname == NULL) return "unknown";
    return strstr(info.dli_fname, "libOSMesa") ? "osmesa" : "other";
}

int main(int argc, char **argv)
{
    const char *preload = getenv("LD_PRELOAD");
    for (int i = 0; i < argc; i++) printf("argv[%d]=%s\n", i, argv[i]);
    printf("LD_PRELOAD=%s\n", preload ? preload : "(unset)");
    printf("marker=%s\n", getenv("GLINT_OSMESA_RESTARTED") ? "set" : "unset");
    printf("glClear: %s\n", library_of((void *)glClear));
    printf("dlsym glReadPixels: %s\n", library_of(dlsym(RTLD_DEFAULT, "glReadPixels")));

    typedef void *(*create_fn)(GLenum, int, int, int, void *);
    typedef unsigned char (*current_fn)(void *, void *, GLenum, int, int);
    create_fn create = (create_fn)dlsym(RTLD_DEFAULT, "OSMesaCreateContextExt");
    current_fn make_current = (current_fn)dlsym(RTLD_DEFAULT, "OSMesaMakeCurrent");
    /* glint exports the OSMesa API too: under glint, these are glint's. */
    printf("OSMesaCreateContextExt: %s\n", library_of((void *)create));
    if (!create || !make_current || !glClear) { printf("no OSMesa\n"); return 0; }
    static unsigned char buffer[8 * 8 * 4];
    void *ctx = create(0x1908 /* OSMESA_RGBA */, 24, 8, 16, NULL);
    if (!ctx || !make_current(ctx, buffer, 0x1401 /* GL_UNSIGNED_BYTE */, 8, 8)) return 3;
    unsigned char pixel[4] = {0};
    glClearColor(1.0f, 0.5f, 0.0f, 1.0f);
    glClear(0x4000 /* GL_COLOR_BUFFER_BIT */);
    glReadPixels(3, 3, 1, 1, 0x1908 /* GL_RGBA */, 0x1401, pixel);
    printf("pixel=%d,%d,%d,%d\n", pixel[0], pixel[1], pixel[2], pixel[3]);
    float matrix[16] = {0};
    gluOrtho2D(0.0, 4.0, 0.0, 4.0);
    glGetFloatv(0x0BA6 /* GL_MODELVIEW_MATRIX */, matrix);
    printf("after gluOrtho2D m[0]=%g\n", matrix[0]);
    return 0;
}
"#;

/// Builds the program against a libGL.so.1 that is libglint, once per test process.
fn build_program() -> PathBuf {
    let dir = cargo_output_dir().join("osmesa_preload_test");
    std::fs::create_dir_all(&dir).unwrap();
    let libglint = fresh_libglint();
    // The names glint run's library directory provides (libGLU NEEDs libOpenGL.so.0).
    for name in ["libGL.so", "libGL.so.1", "libOpenGL.so.0"] {
        let link = dir.join(name);
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink(&libglint, &link).unwrap();
    }
    let source = dir.join("preload_probe.c");
    std::fs::write(&source, PROGRAM).unwrap();
    let exe = dir.join("preload_probe");
    let status = Command::new("gcc")
        .arg(&source)
        .arg("-o")
        .arg(&exe)
        .arg(format!("-L{}", dir.display()))
        .args(["-Wl,--no-as-needed", "-lGLU", "-lGL", "-ldl"])
        .status()
        .unwrap();
    assert!(status.success(), "gcc failed");
    exe
}

fn run(exe: &Path, env: &[(&str, &str)]) -> (Output, String) {
    let mut command = Command::new(exe);
    let lib_dir = exe.parent().unwrap();
    command.args(["first arg", "--second"]).env_remove("LD_PRELOAD").env_remove("GLINT_BACKEND");
    command.env("LD_LIBRARY_PATH", lib_dir);
    for (name, value) in env {
        command.env(name, value);
    }
    let output = command.output().unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout).into_owned();
    (output, stdout)
}

#[test]
fn preload_mechanism() {
    let exe = build_program();

    // glint: no restart, and every symbol, OSMesa's included, is glint's.
    let (output, stdout) = run(&exe, &[]);
    assert!(output.status.success(), "{stdout}");
    assert!(stdout.contains("LD_PRELOAD=(unset)\n"), "{stdout}");
    assert!(stdout.contains("glClear: other\ndlsym glReadPixels: other\nOSMesaCreateContextExt: other\n"), "{stdout}");
    assert!(stdout.contains("pixel=255,128,0,255\n") && stdout.contains("after gluOrtho2D m[0]=0.5\n"), "{stdout}");
    let (_, explicit_glint) = run(&exe, &[("GLINT_BACKEND", "glint")]);
    assert_eq!(explicit_glint, stdout, "GLINT_BACKEND=glint is the same as unset");

    // osmesa: restarted with the same argv, environment restored, every gl* symbol is OSMesa's.
    let (output, stdout) = run(&exe, &[("GLINT_BACKEND", "osmesa"), ("GALLIUM_DRIVER", "softpipe")]);
    assert!(output.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&output.stderr));
    assert!(output.stderr.is_empty(), "{}", String::from_utf8_lossy(&output.stderr));
    let expected_args = format!("argv[0]={}\nargv[1]=first arg\nargv[2]=--second\n", exe.display());
    assert!(stdout.starts_with(&expected_args), "{stdout}");
    assert!(stdout.contains("LD_PRELOAD=(unset)\nmarker=unset\n"), "{stdout}");
    assert!(stdout.contains("glClear: osmesa\ndlsym glReadPixels: osmesa\nOSMesaCreateContextExt: osmesa\n"), "{stdout}");
    // 0.5 * 255 = 127.5 rounds to 128 in softpipe (measured; GL allows either).
    assert!(stdout.contains("pixel=255,128,0,255\n"), "{stdout}");
    assert!(stdout.contains("after gluOrtho2D m[0]=0.5\n"), "GLU's glOrtho went elsewhere: {stdout}");

    // The program's own LD_PRELOAD survives (libc.so.6 is already loaded, so preloading it is inert).
    let (output, stdout) = run(&exe, &[("GLINT_BACKEND", "osmesa"), ("LD_PRELOAD", "libc.so.6")]);
    assert!(output.status.success());
    assert!(stdout.contains("LD_PRELOAD=libc.so.6\n") && stdout.contains("glClear: osmesa\n"), "{stdout}");

    // The loop guard: a marker without OSMesa in scope means the preload failed; no second restart.
    let (output, _) = run(&exe, &[("GLINT_BACKEND", "osmesa"), ("GLINT_OSMESA_RESTARTED", "1")]);
    assert_eq!(output.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("could not be preloaded"), "{stderr}");
}
