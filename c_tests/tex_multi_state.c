/* tex_multi_state: multitexture state through glGet, text mode. The limits; glActiveTexture
 * and glClientActiveTexture with their errors (a unit beyond GL_MAX_TEXTURE_UNITS on the
 * client side; the server side is left out: GL 1.3 refuses GL_TEXTURE8 and beyond, Mesa
 * takes its 128 image units); each unit's binding, enables (glIsEnabled and glGet),
 * environment, texgen mode, texture matrix and stack depth, current coordinates, raster
 * position coordinates, and coordinate array state, set differently per unit and read back
 * unit by unit; glMultiTexCoord with a target beyond the units (GL names no error; the unit
 * is the target's low bits, as Mesa takes it); display lists recording glActiveTexture and
 * glMultiTexCoord; glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib of the
 * active units. The printed lines must be identical on glint and on OSMesa. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>

static int line_number;

static void report(const char *what)
{
    GLenum e = glGetError();
    printf("%3d %-66s 0x%04X\n", ++line_number, what, e);
}

#define CHECK(call) do { call; report(#call); } while (0)

static void print_int(const char *name, GLenum pname)
{
    GLint v = -7;
    glGetIntegerv(pname, &v);
    printf("    %s = %d (0x%04X)\n", name, v, glGetError());
}

#define INT(pname) print_int(#pname, pname)

static void print_unit(int unit)
{
    GLint binding = -7, mode = -7, gen = -7, depth = -7, size = -7, stride = -7, type = -7;
    GLfloat m[16], cur[4], raster[4];
    GLboolean array = 7, t2d = 7;
    glActiveTexture(GL_TEXTURE0 + unit);
    glClientActiveTexture(GL_TEXTURE0 + unit);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &binding);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
    glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &gen);
    glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &depth);
    glGetFloatv(GL_TEXTURE_MATRIX, m);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, cur);
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, raster);
    glGetBooleanv(GL_TEXTURE_COORD_ARRAY, &array);
    glGetBooleanv(GL_TEXTURE_2D, &t2d);
    glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE, &size);
    glGetIntegerv(GL_TEXTURE_COORD_ARRAY_STRIDE, &stride);
    glGetIntegerv(GL_TEXTURE_COORD_ARRAY_TYPE, &type);
    printf("    unit %d: binding %d 2D %d/%d gen_s %d mode 0x%04X gen 0x%04X depth %d m[0] %g m[12] %g\n", unit, binding,
           glIsEnabled(GL_TEXTURE_2D), t2d, glIsEnabled(GL_TEXTURE_GEN_S), mode, gen, depth, m[0], m[12]);
    printf("            coords (%g %g %g %g) raster (%g %g %g %g) array %d/%d size %d stride %d type 0x%04X (0x%04X)\n",
           cur[0], cur[1], cur[2], cur[3], raster[0], raster[1], raster[2], raster[3], array,
           glIsEnabled(GL_TEXTURE_COORD_ARRAY), size, stride, type, glGetError());
}

static void print_units(const char *when)
{
    GLint active = -7, client = -7;
    int unit;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &client);
    printf("  %s: active 0x%04X client 0x%04X\n", when, active, client);
    for (unit = 0; unit < 8; unit++)
        print_unit(unit);
    glActiveTexture(active);
    glClientActiveTexture(client);
}

static GLfloat arrays[8][4];

static void set_unit(int unit)
{
    static const GLenum modes[4] = { GL_MODULATE, GL_ADD, GL_DECAL, GL_REPLACE };
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, 10 + unit);
    if (unit % 2)
        glEnable(GL_TEXTURE_2D);
    if (unit % 3 == 0)
        glEnable(GL_TEXTURE_GEN_S);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modes[unit % 4]);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, unit % 2 ? GL_OBJECT_LINEAR : GL_SPHERE_MAP);
    glMatrixMode(GL_TEXTURE);
    glTranslatef((float)unit, 0.0f, 0.0f);
    glScalef(unit + 1.0f, 1.0f, 1.0f);
    if (unit == 5)
        glPushMatrix();
    glMatrixMode(GL_MODELVIEW);
    glMultiTexCoord4f(GL_TEXTURE0 + unit, unit * 0.5f, 1.0f - unit, 2.0f, 1.0f + unit);
    glClientActiveTexture(GL_TEXTURE0 + unit);
    glTexCoordPointer(1 + unit % 4, GL_FLOAT, 4 * unit, arrays);
    if (unit % 2 == 0)
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
}

static void display(void)
{
    GLuint list;
    int unit;
    glClear(GL_COLOR_BUFFER_BIT);
    INT(GL_MAX_TEXTURE_UNITS);
    INT(GL_MAX_TEXTURE_STACK_DEPTH);
    INT(GL_ACTIVE_TEXTURE);
    INT(GL_CLIENT_ACTIVE_TEXTURE);
    CHECK(glActiveTexture(GL_TEXTURE7));
    INT(GL_ACTIVE_TEXTURE);
    CHECK(glActiveTexture(GL_TEXTURE0 - 1));
    CHECK(glActiveTexture(0));
    INT(GL_ACTIVE_TEXTURE);
    CHECK(glClientActiveTexture(GL_TEXTURE7));
    CHECK(glClientActiveTexture(GL_TEXTURE8));
    CHECK(glClientActiveTexture(GL_TEXTURE0 + 31));
    CHECK(glClientActiveTexture(GL_TEXTURE0 - 1));
    INT(GL_CLIENT_ACTIVE_TEXTURE);
    CHECK(glActiveTextureARB(GL_TEXTURE0_ARB));
    CHECK(glClientActiveTextureARB(GL_TEXTURE0_ARB));
    print_units("initial");
    for (unit = 0; unit < 8; unit++)
        set_unit(unit);
    glActiveTexture(GL_TEXTURE3);
    glClientActiveTexture(GL_TEXTURE6);
    glRasterPos3f(0.25f, 0.5f, -0.5f);
    print_units("each unit set");
    /* A target beyond the units: no error, the unit its low three bits name. */
    CHECK(glMultiTexCoord2f(GL_TEXTURE0 + 9, 7.0f, 8.0f));
    CHECK(glMultiTexCoord2f(GL_TEXTURE0 + 12, 5.0f, 6.0f));
    CHECK(glMultiTexCoord3fARB(GL_TEXTURE2_ARB, 1.5f, 2.5f, 3.5f));
    print_units("after glMultiTexCoord beyond the units");
    /* Compiled: glActiveTexture and glMultiTexCoord run when the list is called. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glActiveTexture(GL_TEXTURE5);
    glMultiTexCoord2f(GL_TEXTURE4, -1.0f, -2.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    glEndList();
    INT(GL_ACTIVE_TEXTURE);
    glCallList(list);
    report("glCallList");
    print_units("after the list");
    /* The attribute stacks. */
    glPushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT | GL_CURRENT_BIT | GL_TRANSFORM_BIT);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    for (unit = 0; unit < 8; unit++) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_2D, 0);
        glDisable(GL_TEXTURE_2D);
        glEnable(GL_TEXTURE_GEN_S);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
        glMultiTexCoord1f(GL_TEXTURE0 + unit, 9.0f);
        glClientActiveTexture(GL_TEXTURE0 + unit);
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(4, GL_SHORT, 0, arrays);
    }
    glActiveTexture(GL_TEXTURE1);
    glClientActiveTexture(GL_TEXTURE2);
    print_units("changed under the stacks");
    glPopClientAttrib();
    glPopAttrib();
    report("pops");
    print_units("popped");
    /* Unit 5's stack was pushed once: popping it is fine, twice underflows. */
    glActiveTexture(GL_TEXTURE5);
    glMatrixMode(GL_TEXTURE);
    CHECK(glPopMatrix());
    CHECK(glPopMatrix());
    glActiveTexture(GL_TEXTURE4);
    CHECK(glPopMatrix());
    glMatrixMode(GL_MODELVIEW);
    glActiveTexture(GL_TEXTURE0);
    CHECK(glBegin(GL_POINTS); glMultiTexCoord2f(GL_TEXTURE1, 3, 4); glEnd());
    print_unit(1);
    glFlush();
    exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(32, 32);
    glutCreateWindow("tex_multi_state");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
