/*
 * Records the exact meshes the system's freeglut draws, for glint's shape digests.
 *
 * freeglut 3.4 draws every shape with client arrays (glVertexPointer/glNormalPointer/
 * glTexCoordPointer + glDrawArrays/glDrawElements). This program defines those entry points
 * itself, so the dynamic linker binds libglut's calls to them instead of libGL's, and writes
 * what each draw call would send as a flat stream of primitives:
 *   per primitive: u32 mode, u32 vertex count, u32 has_tex_coords;
 *   per vertex:    f32 normal[3], f32 tex_coord[2] (only if has_tex_coords), f32 position[3]
 * (little-endian IEEE bits). glint's src/glut/shapes_digests.rs holds the FNV-1a 64 digest of
 * each case's stream, and its tests rebuild the same stream from glint's shape code.
 *
 * Manual check (needs an X server because glutInit opens a display):
 *   gcc -O1 -Wl,--export-dynamic tests/freeglut_capture/capture.c -o /tmp/capture -lglut -lGL
 *   xvfb-run -a /tmp/capture [dump-dir]
 * It prints one "name digest primitives vertices" line per case; with dump-dir it also writes
 * each stream to dump-dir/name.bin.
 */
#include <GL/freeglut.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static const GLfloat *vertex_ptr, *normal_ptr, *tex_ptr;
static int vertex_on, normal_on, tex_on;
static uint64_t digest;
static long primitives, vertices;
static FILE *dump;

static void put_bytes(const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++) {
        digest ^= b[i];
        digest *= 0x100000001b3ULL;
    }
    if (dump)
        fwrite(p, 1, n, dump);
}

static void put_u32(uint32_t v) { put_bytes(&v, 4); }

static void put_vertex(unsigned i)
{
    put_bytes(normal_ptr + 3 * i, 12);
    if (tex_on)
        put_bytes(tex_ptr + 2 * i, 8);
    put_bytes(vertex_ptr + 3 * i, 12);
}

static void begin_primitive(GLenum mode, GLsizei count)
{
    if (!vertex_on || !normal_on)
        fprintf(stderr, "unexpected: draw without vertex+normal arrays\n");
    put_u32(mode);
    put_u32((uint32_t)count);
    put_u32(tex_on ? 1 : 0);
    primitives++;
    vertices += count;
}

static void set_client_state(GLenum array, int on)
{
    if (array == GL_VERTEX_ARRAY) vertex_on = on;
    else if (array == GL_NORMAL_ARRAY) normal_on = on;
    else if (array == GL_TEXTURE_COORD_ARRAY) tex_on = on;
    else fprintf(stderr, "unexpected client state 0x%x\n", array);
}

void glEnableClientState(GLenum array) { set_client_state(array, 1); }
void glDisableClientState(GLenum array) { set_client_state(array, 0); }

void glVertexPointer(GLint size, GLenum type, GLsizei stride, const void *p)
{
    if (size != 3 || type != GL_FLOAT || stride != 0) fprintf(stderr, "unexpected vertex layout\n");
    vertex_ptr = p;
}
void glNormalPointer(GLenum type, GLsizei stride, const void *p)
{
    if (type != GL_FLOAT || stride != 0) fprintf(stderr, "unexpected normal layout\n");
    normal_ptr = p;
}
void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void *p)
{
    if (size != 2 || type != GL_FLOAT || stride != 0) fprintf(stderr, "unexpected texcoord layout\n");
    tex_ptr = p;
}

void glDrawArrays(GLenum mode, GLint first, GLsizei count)
{
    begin_primitive(mode, count);
    for (GLsizei i = 0; i < count; i++)
        put_vertex((unsigned)(first + i));
}

void glDrawElements(GLenum mode, GLsizei count, GLenum type, const void *indices)
{
    if (type != GL_UNSIGNED_SHORT) fprintf(stderr, "unexpected index type\n");
    begin_primitive(mode, count);
    for (GLsizei i = 0; i < count; i++)
        put_vertex(((const GLushort *)indices)[i]);
}

static const char *dump_dir;

static void start(const char *name)
{
    digest = 0xcbf29ce484222325ULL;
    primitives = vertices = 0;
    if (dump_dir) {
        char path[512];
        snprintf(path, sizeof path, "%s/%s.bin", dump_dir, name);
        dump = fopen(path, "wb");
    }
}

static void finish(const char *name)
{
    printf("%s %016llx %ld %ld\n", name, (unsigned long long)digest, primitives, vertices);
    if (dump) fclose(dump);
    dump = NULL;
}

#define CASE(name, call) do { start(name); call; finish(name); } while (0)

int main(int argc, char **argv)
{
    static double sponge_offset[3] = { 0.1, -0.2, 0.3 };
    static double origin[3] = { 0, 0, 0 };
    dump_dir = argc > 1 ? argv[1] : NULL;
    glutInit(&argc, argv);

    CASE("solid_sphere_1_16_12", glutSolidSphere(1.0, 16, 12));
    CASE("wire_sphere_1_16_12", glutWireSphere(1.0, 16, 12));
    CASE("solid_sphere_0.7_7_2", glutSolidSphere(0.7, 7, 2));
    CASE("wire_sphere_0.7_7_2", glutWireSphere(0.7, 7, 2));
    CASE("solid_sphere_1.3_40_30", glutSolidSphere(1.3, 40, 30));
    CASE("solid_sphere_1_0_5", glutSolidSphere(1.0, 0, 5));
    CASE("solid_cone_1_2_16_5", glutSolidCone(1.0, 2.0, 16, 5));
    CASE("wire_cone_1_2_16_5", glutWireCone(1.0, 2.0, 16, 5));
    CASE("solid_cone_0.5_1.5_7_1", glutSolidCone(0.5, 1.5, 7, 1));
    CASE("wire_cone_0.5_1.5_7_1", glutWireCone(0.5, 1.5, 7, 1));
    CASE("solid_cylinder_0.8_1.5_12_4", glutSolidCylinder(0.8, 1.5, 12, 4));
    CASE("wire_cylinder_0.8_1.5_12_4", glutWireCylinder(0.8, 1.5, 12, 4));
    CASE("solid_cylinder_1_1_3_1", glutSolidCylinder(1.0, 1.0, 3, 1));
    CASE("solid_torus_0.3_1_10_20", glutSolidTorus(0.3, 1.0, 10, 20));
    CASE("wire_torus_0.3_1_10_20", glutWireTorus(0.3, 1.0, 10, 20));
    CASE("solid_torus_0.2_0.8_3_5", glutSolidTorus(0.2, 0.8, 3, 5));
    CASE("solid_torus_0.2_0.8_1_5", glutSolidTorus(0.2, 0.8, 1, 5));
    CASE("solid_cube_1", glutSolidCube(1.0));
    CASE("wire_cube_1", glutWireCube(1.0));
    CASE("solid_cube_2.5", glutSolidCube(2.5));
    CASE("wire_cube_0.3", glutWireCube(0.3));
    CASE("solid_tetrahedron", glutSolidTetrahedron());
    CASE("wire_tetrahedron", glutWireTetrahedron());
    CASE("solid_octahedron", glutSolidOctahedron());
    CASE("wire_octahedron", glutWireOctahedron());
    CASE("solid_icosahedron", glutSolidIcosahedron());
    CASE("wire_icosahedron", glutWireIcosahedron());
    CASE("solid_dodecahedron", glutSolidDodecahedron());
    CASE("wire_dodecahedron", glutWireDodecahedron());
    CASE("solid_rhombic_dodecahedron", glutSolidRhombicDodecahedron());
    CASE("wire_rhombic_dodecahedron", glutWireRhombicDodecahedron());
    CASE("solid_sponge_0", glutSolidSierpinskiSponge(0, origin, 1.0));
    CASE("wire_sponge_2", glutWireSierpinskiSponge(2, sponge_offset, 1.5));
    CASE("solid_sponge_3", glutSolidSierpinskiSponge(3, sponge_offset, 0.7));
    /* The teapot keeps the normals of its first call: the second size reuses them. */
    CASE("solid_teapot_1", glutSolidTeapot(1.0));
    CASE("solid_teapot_0.5", glutSolidTeapot(0.5));
    CASE("wire_teapot_0.75", glutWireTeapot(0.75));
    CASE("wire_teapot_1", glutWireTeapot(1.0));
    CASE("solid_teacup_1", glutSolidTeacup(1.0));
    CASE("wire_teacup_1", glutWireTeacup(1.0));
    CASE("solid_teaspoon_1", glutSolidTeaspoon(1.0));
    CASE("wire_teaspoon_1", glutWireTeaspoon(1.0));
    return 0;
}
