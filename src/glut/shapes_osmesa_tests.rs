//! Shapes drawn on Mesa's OSMesa (softpipe), through the same GL function table glint's GLUT
//! uses: the GL state they leave behind, and (manually, against pictures rendered by the real
//! freeglut) the pixels they produce.

#[cfg(test)]
mod tests {
    use crate::gl::enums::*;
    use crate::gl::types::*;
    use crate::glut::gl_api::GlApi;
    use crate::glut::shapes::{self, Mesh};
    use crate::glut::shapes_polyhedra::*;
    use crate::glut::teapot::{teaset_mesh, Teaset};
    use crate::reference::osmesa::MesaOsmesa;
    use std::ffi::{CStr, CString};

    const SIZE: i32 = 160;

    /// An OSMesa context of Mesa's (found by path), current on this thread, drawing into
    /// `pixels`.
    struct OsMesa {
        mesa: &'static MesaOsmesa,
        _pixels: Vec<u8>,
    }

    impl OsMesa {
        fn new() -> OsMesa {
            // softpipe is the driver glint is compared with; respect an explicit choice.
            if std::env::var_os("GALLIUM_DRIVER").is_none() {
                std::env::set_var("GALLIUM_DRIVER", "softpipe");
            }
            let mesa = crate::reference::osmesa::private().expect("Mesa's libOSMesa.so.8 is needed (Debian: libosmesa6)");
            let mut pixels = vec![0; (SIZE * SIZE * 4) as usize];
            let context = mesa.create_context(GL_RGBA, 24, 8, 0).unwrap();
            // SAFETY: the buffer holds SIZE x SIZE RGBA8 pixels and lives as long as `OsMesa`.
            unsafe { mesa.make_current(context, pixels.as_mut_ptr(), SIZE, SIZE).unwrap() };
            OsMesa { mesa, _pixels: pixels }
        }

        /// A symbol as a function pointer of type `F`.
        ///
        /// # Safety
        /// `F` must be the C signature of the symbol `name`.
        unsafe fn function<F: Copy>(&self, name: &str) -> F {
            let c_name = CString::new(name).unwrap();
            unsafe { self.mesa.library().function(&c_name) }.unwrap()
        }

        fn api(&self) -> GlApi {
            GlApi::resolve(&|name: &CStr| self.mesa.library().symbol(name)).unwrap()
        }
    }

    /// The GL 1.0 calls the test scene needs beyond GLUT's table.
    struct SceneGl {
        matrix_mode: unsafe extern "C" fn(GLenum),
        load_identity: unsafe extern "C" fn(),
        ortho: unsafe extern "C" fn(f64, f64, f64, f64, f64, f64),
        enable: unsafe extern "C" fn(GLenum),
        enable_client_state: unsafe extern "C" fn(GLenum),
        is_enabled: unsafe extern "C" fn(GLenum) -> GLboolean,
        lightfv: unsafe extern "C" fn(GLenum, GLenum, *const f32),
        clear_color: unsafe extern "C" fn(f32, f32, f32, f32),
        clear: unsafe extern "C" fn(GLbitfield),
    }

    impl SceneGl {
        fn new(mesa: &OsMesa) -> SceneGl {
            unsafe {
                SceneGl {
                    matrix_mode: mesa.function("glMatrixMode"),
                    load_identity: mesa.function("glLoadIdentity"),
                    ortho: mesa.function("glOrtho"),
                    enable: mesa.function("glEnable"),
                    enable_client_state: mesa.function("glEnableClientState"),
                    is_enabled: mesa.function("glIsEnabled"),
                    lightfv: mesa.function("glLightfv"),
                    clear_color: mesa.function("glClearColor"),
                    clear: mesa.function("glClear"),
                }
            }
        }

        /// The scene of tests/freeglut_capture/render.c, call for call.
        fn set_up(&self, api: &GlApi) {
            const GL_LIGHT0: GLenum = 0x4000;
            const GL_LIGHTING: GLenum = 0x0B50;
            const GL_DEPTH_TEST: GLenum = 0x0B71;
            const GL_POSITION: GLenum = 0x1203;
            const GL_PROJECTION: GLenum = 0x1701;
            const GL_MODELVIEW: GLenum = 0x1700;
            unsafe {
                (api.viewport)(0, 0, SIZE, SIZE);
                (self.matrix_mode)(GL_PROJECTION);
                (self.load_identity)();
                (self.ortho)(-2.0, 2.0, -2.0, 2.0, -10.0, 10.0);
                (self.matrix_mode)(GL_MODELVIEW);
                (self.load_identity)();
                (api.rotatef)(30.0, 1.0, 0.0, 0.0);
                (api.rotatef)(40.0, 0.0, 1.0, 0.0);
                (self.enable)(GL_DEPTH_TEST);
                (self.enable)(GL_LIGHTING);
                (self.enable)(GL_LIGHT0);
                (self.lightfv)(GL_LIGHT0, GL_POSITION, [1.0f32, 2.0, 3.0, 0.0].as_ptr());
                (self.clear_color)(0.1, 0.1, 0.2, 1.0);
                (self.clear)(0x4000 | 0x0100);
            }
        }
    }

    /// A triangle with no normal of its own, lit by whatever normal the shape left current.
    fn draw_probe_triangle(api: &GlApi) {
        unsafe {
            (api.begin)(GL_TRIANGLES);
            (api.vertex3f)(1.5, 1.5, 0.0);
            (api.vertex3f)(1.9, 1.5, 0.0);
            (api.vertex3f)(1.9, 1.9, 0.0);
            (api.end)();
        }
    }

    fn read_rgb(api: &GlApi) -> Vec<u8> {
        let mut rgb = vec![0u8; (SIZE * SIZE * 3) as usize];
        unsafe {
            (api.finish)();
            (api.pixel_storei)(0x0D05, 1); // GL_PACK_ALIGNMENT
            (api.read_pixels)(
                0,
                0,
                SIZE,
                SIZE,
                0x1907,
                GL_UNSIGNED_BYTE,
                rgb.as_mut_ptr().cast(),
            );
        }
        rgb
    }

    #[test]
    fn shapes_leave_gl_state_as_freeglut_arrays_do() {
        let mesa = OsMesa::new();
        let api = mesa.api();
        let scene = SceneGl::new(&mesa);
        let mut normal = [0.0f32; 4];
        let mut tex_coord = [0.0f32; 4];
        unsafe {
            (api.normal3f)(0.0, 0.6, 0.8);
            (api.tex_coord4fv)([0.25f32, 0.5, 0.0, 1.0].as_ptr());
            (scene.enable_client_state)(GL_VERTEX_ARRAY);
            (scene.enable_client_state)(GL_NORMAL_ARRAY);
            (scene.enable_client_state)(GL_TEXTURE_COORD_ARRAY);
        }
        shapes::draw_with(&api, &teaset_mesh(Teaset::Teapot, false, 1.0, 1.0));
        unsafe {
            (api.get_floatv)(GL_CURRENT_NORMAL, normal.as_mut_ptr());
            (api.get_floatv)(GL_CURRENT_TEXTURE_COORDS, tex_coord.as_mut_ptr());
            // freeglut draws from arrays, which leave the current normal and texture coordinate
            // alone (Mesa), and disables the arrays it used afterwards.
            assert_eq!(&normal[..3], &[0.0, 0.6, 0.8]);
            assert_eq!(tex_coord, [0.25, 0.5, 0.0, 1.0]);
            assert_eq!((scene.is_enabled)(GL_VERTEX_ARRAY), 0);
            assert_eq!((scene.is_enabled)(GL_NORMAL_ARRAY), 0);
            assert_eq!((scene.is_enabled)(GL_TEXTURE_COORD_ARRAY), 0);
        }
    }

    fn teaset(set: Teaset, wire: bool, size: f64) -> Option<Mesh> {
        let scale = set.scale_for_size(size);
        Some(teaset_mesh(set, wire, scale, scale))
    }

    type Picture = (&'static str, fn() -> Option<Mesh>);
    /// The shapes of tests/freeglut_capture/render.c, in its order and with its arguments.
    const PICTURES: &[Picture] = &[
        ("solid_sphere", || shapes::sphere(1.2, 16, 12, false)),
        ("wire_sphere", || shapes::sphere(1.2, 16, 12, true)),
        ("solid_cone", || shapes::cone(0.8, 1.6, 14, 4, false)),
        ("wire_cone", || shapes::cone(0.8, 1.6, 14, 4, true)),
        ("solid_cylinder", || {
            shapes::cylinder(0.7, 1.4, 12, 3, false)
        }),
        ("wire_cylinder", || shapes::cylinder(0.7, 1.4, 12, 3, true)),
        ("solid_torus", || shapes::torus(0.3, 0.9, 12, 24, false)),
        ("wire_torus", || shapes::torus(0.3, 0.9, 12, 24, true)),
        ("solid_cube", || Some(CUBE.mesh(Some(1.4), false))),
        ("wire_cube", || Some(CUBE.mesh(Some(1.4), true))),
        ("solid_tetrahedron", || Some(TETRAHEDRON.mesh(None, false))),
        ("wire_tetrahedron", || Some(TETRAHEDRON.mesh(None, true))),
        ("solid_octahedron", || Some(OCTAHEDRON.mesh(None, false))),
        ("wire_octahedron", || Some(OCTAHEDRON.mesh(None, true))),
        ("solid_icosahedron", || Some(ICOSAHEDRON.mesh(None, false))),
        ("wire_icosahedron", || Some(ICOSAHEDRON.mesh(None, true))),
        ("solid_dodecahedron", || {
            Some(DODECAHEDRON.mesh(None, false))
        }),
        ("wire_dodecahedron", || Some(DODECAHEDRON.mesh(None, true))),
        ("solid_rhombic_dodecahedron", || {
            Some(RHOMBIC_DODECAHEDRON.mesh(None, false))
        }),
        ("wire_rhombic_dodecahedron", || {
            Some(RHOMBIC_DODECAHEDRON.mesh(None, true))
        }),
        ("solid_sponge", || {
            sierpinski_sponge(3, [0.0; 3], 1.2, false)
        }),
        ("wire_sponge", || sierpinski_sponge(3, [0.0; 3], 1.2, true)),
        ("solid_teapot", || teaset(Teaset::Teapot, false, 0.9)),
        ("wire_teapot", || teaset(Teaset::Teapot, true, 0.9)),
        ("solid_teacup", || teaset(Teaset::Teacup, false, 1.5)),
        ("wire_teacup", || teaset(Teaset::Teacup, true, 1.5)),
        ("solid_teaspoon", || teaset(Teaset::Teaspoon, false, 1.5)),
        ("wire_teaspoon", || teaset(Teaset::Teaspoon, true, 1.5)),
    ];

    /// The RGB bytes of a binary PPM as render.c writes it.
    fn read_ppm(path: &std::path::Path) -> Vec<u8> {
        let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let header = format!("P6\n{SIZE} {SIZE}\n255\n");
        assert!(
            bytes.starts_with(header.as_bytes()),
            "{}: unexpected header",
            path.display()
        );
        bytes[header.len()..].to_vec()
    }

    /// Manual: compares with pictures the real freeglut drew on Mesa softpipe under Xvfb (see
    /// tests/freeglut_capture/render.c for how to make them), counting differing pixels.
    #[test]
    #[ignore = "needs GLINT_FREEGLUT_PPM_DIR with pictures rendered by the real freeglut"]
    fn freeglut_pictures_match() {
        let dir = std::env::var_os("GLINT_FREEGLUT_PPM_DIR").expect("set GLINT_FREEGLUT_PPM_DIR");
        let dir = std::path::PathBuf::from(dir);
        let mesa = OsMesa::new();
        let api = mesa.api();
        let scene = SceneGl::new(&mesa);
        let mut failures = Vec::new();
        for (name, build) in PICTURES {
            scene.set_up(&api);
            if let Some(mesh) = build() {
                shapes::draw_with(&api, &mesh);
            }
            draw_probe_triangle(&api);
            let ours = read_rgb(&api);
            let theirs = read_ppm(&dir.join(format!("{name}.ppm")));
            let differing = ours
                .chunks(3)
                .zip(theirs.chunks(3))
                .filter(|(a, b)| a != b)
                .count();
            let background = [ours[0], ours[1], ours[2]];
            let covered = ours.chunks(3).filter(|p| *p != background).count();
            println!(
                "{name}: {differing} of {} pixels differ ({covered} covered)",
                SIZE * SIZE
            );
            if differing != 0 {
                failures.push(*name);
            }
        }
        assert!(
            failures.is_empty(),
            "pictures differing from freeglut's: {failures:?}"
        );
    }
}
