//! Reference digests of the meshes freeglut 3.4 draws, and the test that glint builds the same.
//!
//! Measured from Debian bookworm's freeglut (libglut.so.3.12, 3.4.0-1) with
//! tests/freeglut_capture/capture.c, which intercepts freeglut's client-array draw calls and
//! hashes the primitives they send (mode, vertex count, then each vertex's normal, texture
//! coordinate and position bits) with FNV-1a 64; see that file for how to run it. The same
//! calls, made in the same order, are rebuilt here from glint's meshes; a digest match means
//! every primitive type, vertex order and float bit is the same.

#[cfg(test)]
mod tests {
    use crate::glut::shapes::*;
    use crate::glut::shapes_polyhedra::*;
    use crate::glut::teapot::{teaset_mesh, Teaset};

    /// Serialises primitives exactly as capture.c does, hashing as it goes.
    struct StreamRecorder {
        bytes: Vec<u8>,
        primitives: usize,
        vertices: usize,
        /// Where the current primitive's header goes: its vertex count and texture flag are
        /// only known at its end.
        header_at: usize,
        count: u32,
        has_tex_coords: bool,
    }

    impl StreamRecorder {
        fn new() -> Self {
            StreamRecorder {
                bytes: Vec::new(),
                primitives: 0,
                vertices: 0,
                header_at: 0,
                count: 0,
                has_tex_coords: false,
            }
        }
        fn put_floats(&mut self, values: &[f32]) {
            for v in values {
                self.bytes.extend_from_slice(&v.to_bits().to_le_bytes());
            }
        }
        fn digest(&self) -> u64 {
            self.bytes.iter().fold(0xcbf29ce484222325, |h, &b| {
                (h ^ u64::from(b)).wrapping_mul(0x100000001b3)
            })
        }
    }

    impl PrimitiveSink for StreamRecorder {
        fn begin(&mut self, mode: u32) {
            self.header_at = self.bytes.len();
            self.bytes.extend_from_slice(&mode.to_le_bytes());
            self.bytes.extend_from_slice(&[0; 8]);
            self.count = 0;
            self.has_tex_coords = false;
        }
        fn vertex(&mut self, normal: &[f32; 3], tex_coord: Option<&[f32; 2]>, position: &[f32; 3]) {
            self.put_floats(normal);
            if let Some(t) = tex_coord {
                self.has_tex_coords = true;
                self.put_floats(t);
            }
            self.put_floats(position);
            self.count += 1;
        }
        fn end(&mut self) {
            let at = self.header_at + 4;
            self.bytes[at..at + 4].copy_from_slice(&self.count.to_le_bytes());
            self.bytes[at + 4..at + 8]
                .copy_from_slice(&u32::from(self.has_tex_coords).to_le_bytes());
            self.primitives += 1;
            self.vertices += self.count as usize;
        }
    }

    const SPONGE_OFFSET: [f64; 3] = [0.1, -0.2, 0.3];

    fn teaset(set: Teaset, wire: bool, size: f64, first_size: f64) -> Option<Mesh> {
        Some(teaset_mesh(
            set,
            wire,
            set.scale_for_size(size),
            set.scale_for_size(first_size),
        ))
    }

    /// (case, digest, primitives, vertices) as capture.c printed them, and glint's same call.
    /// The teapots keep the normals of their first call, so the second ones pass that size.
    type Case = (&'static str, u64, usize, usize, fn() -> Option<Mesh>);
    const CASES: &[Case] = &[
        ("solid_sphere_1_16_12", 0x3dfd4cd449a262fd, 12, 408, || {
            sphere(1.0, 16, 12, false)
        }),
        ("wire_sphere_1_16_12", 0xb6ea0dee44558be7, 27, 384, || {
            sphere(1.0, 16, 12, true)
        }),
        ("solid_sphere_0.7_7_2", 0x23106ae1936674e9, 2, 32, || {
            sphere(0.7, 7, 2, false)
        }),
        ("wire_sphere_0.7_7_2", 0x798488c45654ee20, 8, 28, || {
            sphere(0.7, 7, 2, true)
        }),
        (
            "solid_sphere_1.3_40_30",
            0x03672c9aff41db2d,
            30,
            2460,
            || sphere(1.3, 40, 30, false),
        ),
        ("solid_sphere_1_0_5", 0xcbf29ce484222325, 0, 0, || {
            sphere(1.0, 0, 5, false)
        }),
        ("solid_cone_1_2_16_5", 0xb60ac5412d33b264, 6, 204, || {
            cone(1.0, 2.0, 16, 5, false)
        }),
        ("wire_cone_1_2_16_5", 0x8d365dc02b73fac7, 6, 112, || {
            cone(1.0, 2.0, 16, 5, true)
        }),
        ("solid_cone_0.5_1.5_7_1", 0x410f3d7286828d1d, 2, 32, || {
            cone(0.5, 1.5, 7, 1, false)
        }),
        ("wire_cone_0.5_1.5_7_1", 0x804e68f7c93bbd32, 2, 21, || {
            cone(0.5, 1.5, 7, 1, true)
        }),
        (
            "solid_cylinder_0.8_1.5_12_4",
            0x3ff3c3fc59c09840,
            6,
            156,
            || cylinder(0.8, 1.5, 12, 4, false),
        ),
        (
            "wire_cylinder_0.8_1.5_12_4",
            0x5120ef8b0ab9af1e,
            6,
            84,
            || cylinder(0.8, 1.5, 12, 4, true),
        ),
        ("solid_cylinder_1_1_3_1", 0xe3f90d6b64ac6ae8, 3, 24, || {
            cylinder(1.0, 1.0, 3, 1, false)
        }),
        (
            "solid_torus_0.3_1_10_20",
            0x8e64701494b0c85d,
            10,
            420,
            || torus(0.3, 1.0, 10, 20, false),
        ),
        (
            "wire_torus_0.3_1_10_20",
            0xd1f289ca89e28705,
            30,
            400,
            || torus(0.3, 1.0, 10, 20, true),
        ),
        ("solid_torus_0.2_0.8_3_5", 0xb594201cd9c6dbe0, 3, 36, || {
            torus(0.2, 0.8, 3, 5, false)
        }),
        ("solid_torus_0.2_0.8_1_5", 0xcbf29ce484222325, 0, 0, || {
            torus(0.2, 0.8, 1, 5, false)
        }),
        ("solid_cube_1", 0x5c7ce4e91b7aa8f5, 1, 36, || {
            Some(CUBE.mesh(Some(1.0), false))
        }),
        ("wire_cube_1", 0xea73e7f07a415b25, 6, 24, || {
            Some(CUBE.mesh(Some(1.0), true))
        }),
        ("solid_cube_2.5", 0x885aff17ab83caf5, 1, 36, || {
            Some(CUBE.mesh(Some(2.5), false))
        }),
        ("wire_cube_0.3", 0xacb2338632b3a385, 6, 24, || {
            Some(CUBE.mesh(Some(0.3), true))
        }),
        ("solid_tetrahedron", 0xdddf0a0de016aa69, 1, 12, || {
            Some(TETRAHEDRON.mesh(None, false))
        }),
        ("wire_tetrahedron", 0x660646c7973c0059, 4, 12, || {
            Some(TETRAHEDRON.mesh(None, true))
        }),
        ("solid_octahedron", 0x5bfa7c462c7f75d9, 1, 24, || {
            Some(OCTAHEDRON.mesh(None, false))
        }),
        ("wire_octahedron", 0x3530675eb00748a5, 8, 24, || {
            Some(OCTAHEDRON.mesh(None, true))
        }),
        ("solid_icosahedron", 0xaf0b4e15fd7293d5, 1, 60, || {
            Some(ICOSAHEDRON.mesh(None, false))
        }),
        ("wire_icosahedron", 0x2bdf7c9fff7a604d, 20, 60, || {
            Some(ICOSAHEDRON.mesh(None, true))
        }),
        ("solid_dodecahedron", 0x8a5381b85be0730d, 1, 108, || {
            Some(DODECAHEDRON.mesh(None, false))
        }),
        ("wire_dodecahedron", 0xee6c971b3fbbbf05, 12, 60, || {
            Some(DODECAHEDRON.mesh(None, true))
        }),
        (
            "solid_rhombic_dodecahedron",
            0x705a2c084d5714e9,
            1,
            72,
            || Some(RHOMBIC_DODECAHEDRON.mesh(None, false)),
        ),
        (
            "wire_rhombic_dodecahedron",
            0x756686c6e1ee9725,
            12,
            48,
            || Some(RHOMBIC_DODECAHEDRON.mesh(None, true)),
        ),
        ("solid_sponge_0", 0xdddf0a0de016aa69, 1, 12, || {
            sierpinski_sponge(0, [0.0; 3], 1.0, false)
        }),
        ("wire_sponge_2", 0x92959f5eae778dbe, 64, 192, || {
            sierpinski_sponge(2, SPONGE_OFFSET, 1.5, true)
        }),
        ("solid_sponge_3", 0x62921463b997daa3, 1, 768, || {
            sierpinski_sponge(3, SPONGE_OFFSET, 0.7, false)
        }),
        ("solid_teapot_1", 0xd1f54ab6af60683d, 1, 9408, || {
            teaset(Teaset::Teapot, false, 1.0, 1.0)
        }),
        ("solid_teapot_0.5", 0x73f2a88e65628f1b, 1, 9408, || {
            teaset(Teaset::Teapot, false, 0.5, 1.0)
        }),
        ("wire_teapot_0.75", 0x30bcbd16da000ef9, 640, 6400, || {
            teaset(Teaset::Teapot, true, 0.75, 0.75)
        }),
        ("wire_teapot_1", 0x62238da829f47dd5, 640, 6400, || {
            teaset(Teaset::Teapot, true, 1.0, 0.75)
        }),
        ("solid_teacup_1", 0x6c7bab7fb55c7842, 1, 7644, || {
            teaset(Teaset::Teacup, false, 1.0, 1.0)
        }),
        ("wire_teacup_1", 0x2347f8185c1f7495, 520, 5200, || {
            teaset(Teaset::Teacup, true, 1.0, 1.0)
        }),
        ("solid_teaspoon_1", 0xa93c0e4f7bf0f77a, 1, 4704, || {
            teaset(Teaset::Teaspoon, false, 1.0, 1.0)
        }),
        ("wire_teaspoon_1", 0x519e0b2a733c5a39, 320, 3200, || {
            teaset(Teaset::Teaspoon, true, 1.0, 1.0)
        }),
    ];

    #[test]
    fn meshes_match_freeglut_bit_for_bit() {
        let dump_dir = std::env::var_os("GLINT_SHAPES_DUMP_DIR");
        let mut mismatches = Vec::new();
        for (name, digest, primitives, vertices, build) in CASES {
            let mut recorder = StreamRecorder::new();
            if let Some(mesh) = build() {
                mesh.emit(&mut recorder);
            }
            if let Some(dir) = &dump_dir {
                std::fs::write(
                    std::path::Path::new(dir).join(format!("{name}.bin")),
                    &recorder.bytes,
                )
                .unwrap();
            }
            let got = (recorder.digest(), recorder.primitives, recorder.vertices);
            if got != (*digest, *primitives, *vertices) {
                mismatches.push(format!(
                    "{name}: got {:016x} {} {}, freeglut {digest:016x} {primitives} {vertices}",
                    got.0, got.1, got.2
                ));
            }
        }
        assert!(
            mismatches.is_empty(),
            "meshes differing from freeglut:\n{}",
            mismatches.join("\n")
        );
    }
}
