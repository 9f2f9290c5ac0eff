/*
 * Renders each GLUT shape with the system's real freeglut, for a pixel comparison with glint's
 * shapes drawn on OSMesa (src/glut/shapes_osmesa_tests.rs, `freeglut_pictures_match`).
 *
 * Manual check (needs an X server; softpipe so both sides rasterize with the same Mesa driver):
 *   gcc -O1 tests/freeglut_capture/render.c -o /tmp/render -lglut -lGL
 *   LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=softpipe xvfb-run -a -s '-screen 0 640x480x24' /tmp/render /tmp/fg_ppm
 *   GLINT_FREEGLUT_PPM_DIR=/tmp/fg_ppm GALLIUM_DRIVER=softpipe cargo test --lib freeglut_pictures -- --ignored --nocapture
 * The scene set-up here and in that test must stay the same call for call.
 */
#include <GL/freeglut.h>
#include <stdio.h>

#define SIZE 160

static const char *out_dir;

static void set_up_scene(void)
{
    static const GLfloat light_position[4] = { 1.0f, 2.0f, 3.0f, 0.0f };
    glViewport(0, 0, SIZE, SIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* A triangle with no glNormal of its own: lit with whatever normal the shape left current. */
static void draw_probe_triangle(void)
{
    glBegin(GL_TRIANGLES);
    glVertex3f(1.5f, 1.5f, 0.0f);
    glVertex3f(1.9f, 1.5f, 0.0f);
    glVertex3f(1.9f, 1.9f, 0.0f);
    glEnd();
}

static void save(const char *name)
{
    static unsigned char pixels[SIZE * SIZE * 3];
    char path[512];
    FILE *f;
    glFinish();
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, SIZE, SIZE, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    snprintf(path, sizeof path, "%s/%s.ppm", out_dir, name);
    f = fopen(path, "wb");
    if (!f) { perror(path); return; }
    fprintf(f, "P6\n%d %d\n255\n", SIZE, SIZE);
    fwrite(pixels, 1, sizeof pixels, f);
    fclose(f);
}

#define SHAPE(name, call) do { set_up_scene(); call; draw_probe_triangle(); save(name); } while (0)

int main(int argc, char **argv)
{
    static double origin[3] = { 0, 0, 0 };
    glutInit(&argc, argv);
    if (argc < 2) { fprintf(stderr, "usage: render OUT_DIR\n"); return 2; }
    out_dir = argv[1];
    /* With a stencil buffer the X visual has the 24-bit depth buffer OSMesa gets (without, 32). */
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(SIZE, SIZE);
    glutCreateWindow("shapes");
    {
        GLint depth_bits, stencil_bits;
        glGetIntegerv(GL_DEPTH_BITS, &depth_bits);
        glGetIntegerv(GL_STENCIL_BITS, &stencil_bits);
        printf("%s, depth %d bits, stencil %d bits\n", (const char *)glGetString(GL_RENDERER), depth_bits, stencil_bits);
    }

    SHAPE("solid_sphere", glutSolidSphere(1.2, 16, 12));
    SHAPE("wire_sphere", glutWireSphere(1.2, 16, 12));
    SHAPE("solid_cone", glutSolidCone(0.8, 1.6, 14, 4));
    SHAPE("wire_cone", glutWireCone(0.8, 1.6, 14, 4));
    SHAPE("solid_cylinder", glutSolidCylinder(0.7, 1.4, 12, 3));
    SHAPE("wire_cylinder", glutWireCylinder(0.7, 1.4, 12, 3));
    SHAPE("solid_torus", glutSolidTorus(0.3, 0.9, 12, 24));
    SHAPE("wire_torus", glutWireTorus(0.3, 0.9, 12, 24));
    SHAPE("solid_cube", glutSolidCube(1.4));
    SHAPE("wire_cube", glutWireCube(1.4));
    SHAPE("solid_tetrahedron", glutSolidTetrahedron());
    SHAPE("wire_tetrahedron", glutWireTetrahedron());
    SHAPE("solid_octahedron", glutSolidOctahedron());
    SHAPE("wire_octahedron", glutWireOctahedron());
    SHAPE("solid_icosahedron", glutSolidIcosahedron());
    SHAPE("wire_icosahedron", glutWireIcosahedron());
    SHAPE("solid_dodecahedron", glutSolidDodecahedron());
    SHAPE("wire_dodecahedron", glutWireDodecahedron());
    SHAPE("solid_rhombic_dodecahedron", glutSolidRhombicDodecahedron());
    SHAPE("wire_rhombic_dodecahedron", glutWireRhombicDodecahedron());
    SHAPE("solid_sponge", glutSolidSierpinskiSponge(3, origin, 1.2));
    SHAPE("wire_sponge", glutWireSierpinskiSponge(3, origin, 1.2));
    SHAPE("solid_teapot", glutSolidTeapot(0.9));
    SHAPE("wire_teapot", glutWireTeapot(0.9));
    SHAPE("solid_teacup", glutSolidTeacup(1.5));
    SHAPE("wire_teacup", glutWireTeacup(1.5));
    SHAPE("solid_teaspoon", glutSolidTeaspoon(1.5));
    SHAPE("wire_teaspoon", glutWireTeaspoon(1.5));
    return 0;
}
