/* sec_fog_state: the state of the secondary colour and the fog coordinate (GL 1.4) as softpipe
 * records it: the current values (initial, after each form, in glGetFloatv and glGetIntegerv),
 * GL_COLOR_SUM, GL_FOG_COORDINATE_SOURCE (its values and a bad one), both arrays (their
 * defaults, every size and type and the errors of bad ones, in Mesa's order, pointers, buffer
 * bindings, enables by glEnableClientState and glEnable), what glPushAttrib(GL_CURRENT_BIT) and
 * glPushClientAttrib restore, the raster distance, a list that sets them, the pointer calls between glBegin and
 * glEnd, and the extension names. (glGetIntegerv of colours is left out: GL's conversion and
 * Mesa's differ at 0.) Each call is followed by glGetError.
 * Text mode: the lines must equal softpipe's. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>
#include <stdio.h>
#include <string.h>

static int n;
static GLfloat data[64];
#define REPORT(what) printf("%3d %-72s 0x%04X\n", ++n, what, glGetError())
#define CHECK(call) do { call; REPORT(#call); } while (0)

static void current(const char *when)
{
    GLfloat c[4] = {-7, -7, -7, -7}, f = -7;
    GLint i = -7;
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, c);
    glGetFloatv(GL_CURRENT_FOG_COORDINATE, &f);
    glGetIntegerv(GL_CURRENT_FOG_COORDINATE, &i);
    printf("    %s: secondary %.4f %.4f %.4f %.4f, fog coord %g / %d (error 0x%04X)\n", when, c[0], c[1], c[2], c[3], f, i,
           glGetError());
}

static void enables(const char *when)
{
    GLint source = -7;
    glGetIntegerv(GL_FOG_COORDINATE_SOURCE, &source);
    printf("    %s: color sum %d, fog source 0x%04X, secondary array %d, fog array %d (error 0x%04X)\n", when,
           glIsEnabled(GL_COLOR_SUM), source, glIsEnabled(GL_SECONDARY_COLOR_ARRAY), glIsEnabled(GL_FOG_COORDINATE_ARRAY),
           glGetError());
}

/* A pointer into `data` as its offset there (addresses change from run to run), a buffer
 * offset as it is. */
static long where(const GLvoid *p)
{
    const char *c = (const char *)p, *d = (const char *)data;
    return c >= d && c < d + sizeof data ? 1000 + (long)(c - d) : (long)(unsigned long)p;
}

static void arrays(const char *when)
{
    GLint size = -7, type = -7, stride = -7, buffer = -7, ftype = -7, fstride = -7, fbuffer = -7;
    GLvoid *p = (GLvoid *)1, *fp = (GLvoid *)1;
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_SIZE, &size);
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_TYPE, &type);
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_STRIDE, &stride);
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, &buffer);
    glGetPointerv(GL_SECONDARY_COLOR_ARRAY_POINTER, &p);
    glGetIntegerv(GL_FOG_COORDINATE_ARRAY_TYPE, &ftype);
    glGetIntegerv(GL_FOG_COORDINATE_ARRAY_STRIDE, &fstride);
    glGetIntegerv(GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING, &fbuffer);
    glGetPointerv(GL_FOG_COORDINATE_ARRAY_POINTER, &fp);
    printf("    %s: secondary size %d type 0x%04X stride %d buffer %d pointer %ld; fog type 0x%04X stride %d buffer %d pointer %ld (error 0x%04X)\n",
           when, size, type, stride, buffer, where(p), ftype, fstride, fbuffer, where(fp), glGetError());
}

static void values(void)
{
    static const GLbyte bv[3] = {127, -128, 64};
    static const GLuint uiv[3] = {4294967295u, 0, 2147483648u};
    static const GLdouble dv[3] = {1.5, -0.25, 0.5};
    printf("-- current values\n");
    current("initial");
    CHECK(glSecondaryColor3f(0.25f, 0.5f, 0.75f));
    current("3f");
    CHECK(glSecondaryColor3ub(255, 128, 0));
    current("3ub");
    CHECK(glSecondaryColor3bv(bv));
    current("3bv");
    CHECK(glSecondaryColor3uiv(uiv));
    current("3uiv");
    CHECK(glSecondaryColor3s(-32768, 16384, 32767));
    current("3s");
    CHECK(glSecondaryColor3dv(dv));
    current("3dv (unclamped)");
    CHECK(glFogCoordf(-3.5f));
    current("fog -3.5");
    CHECK(glFogCoordd(1e6));
    current("fog 1e6");
    CHECK(glFogCoordd(-2.5));
    current("fog -2.5");
}

static void sources(void)
{
    printf("-- color sum and fog source\n");
    enables("initial");
    CHECK(glEnable(GL_COLOR_SUM));
    CHECK(glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE));
    enables("set");
    CHECK(glFogi(GL_FOG_COORDINATE_SOURCE, GL_EYE_PLANE));
    CHECK(glFogf(GL_FOG_COORDINATE_SOURCE, (GLfloat)GL_FRAGMENT_DEPTH));
    enables("fragment depth (float)");
    CHECK(glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE));
    CHECK(glDisable(GL_COLOR_SUM));
}

static void pointers(void)
{
    GLuint buffer = 0;
    static const GLenum types[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
                                   GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE, GL_BGRA, GL_2_BYTES};
    unsigned k;
    char what[64];
    printf("-- arrays\n");
    arrays("initial");
    for (k = 0; k < sizeof types / sizeof types[0]; k++) {
        glSecondaryColorPointer(3, types[k], 0, data);
        glFogCoordPointer(types[k], 0, data);
        snprintf(what, sizeof what, "type 0x%04X", types[k]);
        printf("    %s: secondary 0x%04X", what, glGetError());
        glFogCoordPointer(types[k], 0, data);
        printf(", fog 0x%04X\n", glGetError());
    }
    arrays("after the types");
    CHECK(glSecondaryColorPointer(2, GL_FLOAT, 0, data));
    CHECK(glSecondaryColorPointer(0, GL_FLOAT, 0, data));
    CHECK(glSecondaryColorPointer(3, GL_INT, 0, data));
    CHECK(glSecondaryColorPointer(2, GL_BGRA, 0, data));
    CHECK(glSecondaryColorPointer(3, GL_FLOAT, -4, data));
    CHECK(glFogCoordPointer(GL_FLOAT, -4, data));
    /* Mesa's order: the stride, then the type, then the size (every pointer call). */
    CHECK(glSecondaryColorPointer(5, GL_BGRA, -1, data));
    CHECK(glFogCoordPointer(GL_BGRA, -1, data));
    CHECK(glColorPointer(2, GL_BGRA, 0, data));
    CHECK(glColorPointer(3, GL_BGRA, -1, data));
    CHECK(glVertexPointer(1, GL_BYTE, 0, data));
    CHECK(glTexCoordPointer(5, GL_UNSIGNED_BYTE, 0, data));
    CHECK(glSecondaryColorPointer(3, GL_SHORT, 12, data + 1));
    CHECK(glFogCoordPointer(GL_DOUBLE, 16, data + 2));
    arrays("client memory");
    CHECK(glGenBuffers(1, &buffer));
    CHECK(glBindBuffer(GL_ARRAY_BUFFER, buffer));
    CHECK(glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 4, (const GLvoid *)8));
    CHECK(glFogCoordPointer(GL_FLOAT, 0, (const GLvoid *)12));
    CHECK(glBindBuffer(GL_ARRAY_BUFFER, 0));
    arrays("in a buffer");
    CHECK(glEnableClientState(GL_SECONDARY_COLOR_ARRAY));
    CHECK(glEnable(GL_FOG_COORDINATE_ARRAY));
    enables("arrays enabled");
    CHECK(glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT));
    CHECK(glDisableClientState(GL_SECONDARY_COLOR_ARRAY));
    CHECK(glDisable(GL_FOG_COORDINATE_ARRAY));
    CHECK(glSecondaryColorPointer(3, GL_FLOAT, 0, data));
    CHECK(glFogCoordPointer(GL_DOUBLE, 0, data));
    arrays("changed");
    CHECK(glPopClientAttrib());
    enables("popped");
    arrays("popped");
    CHECK(glDeleteBuffers(1, &buffer));
    arrays("buffer deleted");
    CHECK(glDisableClientState(GL_SECONDARY_COLOR_ARRAY));
    CHECK(glDisableClientState(GL_FOG_COORDINATE_ARRAY));
    /* Between glBegin and glEnd (no glGetError there: it is an error itself). */
    glBegin(GL_POINTS);
    glSecondaryColorPointer(3, GL_FLOAT, 0, data);
    glEnd();
    REPORT("glSecondaryColorPointer inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glFogCoordPointer(GL_FLOAT, 0, data);
    glEnd();
    REPORT("glFogCoordPointer inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glSecondaryColor3f(0.5f, 0.5f, 0.5f);
    glFogCoordf(1.0f);
    glEnd();
    REPORT("glSecondaryColor3f and glFogCoordf inside glBegin/glEnd");
    current("set inside glBegin/glEnd");
}

static void attributes(void)
{
    printf("-- attribute stacks\n");
    CHECK(glSecondaryColor3f(0.1f, 0.2f, 0.3f));
    CHECK(glFogCoordf(4.0f));
    CHECK(glPushAttrib(GL_CURRENT_BIT));
    CHECK(glSecondaryColor3f(0.9f, 0.8f, 0.7f));
    CHECK(glFogCoordf(-1.0f));
    current("changed");
    CHECK(glPopAttrib());
    current("GL_CURRENT_BIT popped");
    /* GL_FOG_BIT and GL_ENABLE_BIT are left out: GL saves GL_COLOR_SUM with both and
     * GL_FOG_COORDINATE_SOURCE with the first, and Mesa restores none of them (README). */
}

static void raster_distance(const char *when)
{
    GLfloat d = -7;
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &d);
    printf("    %s: raster distance %g (error 0x%04X)\n", when, d, glGetError());
}

/* The raster distance is the fog coordinate under GL_FOG_COORDINATE_SOURCE GL_FOG_COORDINATE. */
static void raster(void)
{
    printf("-- raster distance\n");
    CHECK(glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH));
    CHECK(glFogCoordf(-6.5f));
    CHECK(glMatrixMode(GL_MODELVIEW));
    CHECK(glTranslatef(0.0f, 0.0f, -0.5f));
    CHECK(glRasterPos3f(0.3f, 0.4f, 0.0f));
    raster_distance("glRasterPos, fragment depth");
    CHECK(glWindowPos2i(3, 4));
    raster_distance("glWindowPos, fragment depth");
    CHECK(glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE));
    CHECK(glRasterPos3f(0.3f, 0.4f, 0.0f));
    raster_distance("glRasterPos, fog coordinate");
    CHECK(glFogCoordf(2.0f));
    CHECK(glWindowPos2i(3, 4));
    raster_distance("glWindowPos, fog coordinate");
    CHECK(glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH));
    CHECK(glLoadIdentity());
}

static void lists(void)
{
    printf("-- display lists\n");
    CHECK(glNewList(5, GL_COMPILE));
    CHECK(glSecondaryColor3ub(51, 102, 204));
    CHECK(glFogCoordf(2.5f));
    CHECK(glFogi(GL_FOG_COORDINATE_SOURCE, 0x1234));
    CHECK(glEndList());
    current("compiled, not run");
    CHECK(glCallList(5));
    current("called");
}

static void extensions(void)
{
    const char *e = (const char *)glGetString(GL_EXTENSIONS);
    printf("-- extensions\n");
    printf("    GL_EXT_secondary_color %s, GL_EXT_fog_coord %s\n", strstr(e, "GL_EXT_secondary_color ") ? "yes" : "no",
           strstr(e, "GL_EXT_fog_coord ") ? "yes" : "no");
}

static void display(void)
{
    values();
    sources();
    pointers();
    attributes();
    raster();
    lists();
    extensions();
    printf("final error 0x%04X\n", glGetError());
    fflush(stdout);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(32, 32);
    glutCreateWindow("secondary colour and fog coordinate state");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
