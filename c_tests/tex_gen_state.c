/* tex_gen_state: texture coordinate generation state. The initial modes and planes of s, t, r
 * and q; the errors of glTexGen and glGetTexGen (a bad coordinate, pname or mode, the sphere
 * map on r and q, the reflection and normal maps on q), each followed by glGetError; eye planes
 * taken to eye space by the modelview of the moment they are given; the integer query's
 * rounding; the enables through glIsEnabled and glGet; glPushAttrib(GL_TEXTURE_BIT) and
 * (GL_ENABLE_BIT); glTexGen compiled into a display list and run under another modelview.
 * The scalar forms given a plane are left out: GL refuses them (GL_INVALID_ENUM, as glint
 * does), Mesa takes the value as the plane's first coefficient.
 * Text mode: the printed lines must be identical on glint and on OSMesa. */
#include <GL/glut.h>
#include <stdio.h>

static int line_number;

static void report(const char *what)
{
    GLenum e = glGetError();
    printf("%3d %-66s 0x%04X\n", ++line_number, what, e);
}

#define CHECK(call) do { call; report(#call); } while (0)

static const char *coord_name(GLenum coord)
{
    switch (coord) {
    case GL_S: return "s";
    case GL_T: return "t";
    case GL_R: return "r";
    default: return "q";
    }
}

static void print_coord(GLenum coord)
{
    GLint mode = -7, iplane[4] = { -7, -7, -7, -7 };
    GLfloat object[4] = { -7, -7, -7, -7 }, eye[4] = { -7, -7, -7, -7 };
    GLdouble deye[4] = { -7, -7, -7, -7 };
    glGetTexGeniv(coord, GL_TEXTURE_GEN_MODE, &mode);
    glGetTexGenfv(coord, GL_OBJECT_PLANE, object);
    glGetTexGenfv(coord, GL_EYE_PLANE, eye);
    glGetTexGendv(coord, GL_EYE_PLANE, deye);
    glGetTexGeniv(coord, GL_EYE_PLANE, iplane);
    printf("    %s: mode 0x%04X object (%g %g %g %g) eye (%g %g %g %g)\n", coord_name(coord), mode,
           object[0], object[1], object[2], object[3], eye[0], eye[1], eye[2], eye[3]);
    printf("       eye as doubles (%.6f %.6f %.6f %.6f) as integers (%d %d %d %d) (error 0x%04X)\n",
           deye[0], deye[1], deye[2], deye[3], iplane[0], iplane[1], iplane[2], iplane[3], glGetError());
}

static void print_enables(const char *when)
{
    GLboolean b[4] = { 7, 7, 7, 7 };
    GLint i = -7;
    glGetBooleanv(GL_TEXTURE_GEN_S, &b[0]);
    glGetBooleanv(GL_TEXTURE_GEN_T, &b[1]);
    glGetBooleanv(GL_TEXTURE_GEN_R, &b[2]);
    glGetIntegerv(GL_TEXTURE_GEN_Q, &i);
    printf("    enables %s: glIsEnabled %d %d %d %d, glGet %d %d %d %d (error 0x%04X)\n", when,
           glIsEnabled(GL_TEXTURE_GEN_S), glIsEnabled(GL_TEXTURE_GEN_T), glIsEnabled(GL_TEXTURE_GEN_R),
           glIsEnabled(GL_TEXTURE_GEN_Q), b[0], b[1], b[2], i, glGetError());
}

static void defaults(void)
{
    printf("-- initial state\n");
    print_coord(GL_S);
    print_coord(GL_T);
    print_coord(GL_R);
    print_coord(GL_Q);
    print_enables("initially");
}

static void errors(void)
{
    static const GLfloat plane[4] = { 1, 2, 3, 4 };
    static const GLint iplane[4] = { 5, -6, 7, -8 };
    static const GLdouble dplane[4] = { 0.25, 0.5, 0.75, 1.0 };
    GLfloat f[4] = { -7, -7, -7, -7 };
    printf("-- glTexGen and glGetTexGen errors\n");
    CHECK(glTexGeni(GL_S + 4, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR));
    CHECK(glTexGeni(GL_S, GL_TEXTURE_GEN_MODE + 3, GL_OBJECT_LINEAR));
    CHECK(glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR));
    CHECK(glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
    CHECK(glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
    CHECK(glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP));
    CHECK(glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP));
    CHECK(glTexGenfv(GL_T, GL_TEXTURE_GEN_MODE + 7, plane));
    CHECK(glTexGenfv(GL_T, GL_EYE_PLANE, plane));
    CHECK(glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
    CHECK(glTexGenf(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
    CHECK(glTexGend(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP));
    CHECK(glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR));
    CHECK(glTexGenfv(GL_S, GL_OBJECT_PLANE, plane));
    CHECK(glTexGeniv(GL_T, GL_OBJECT_PLANE, iplane));
    CHECK(glTexGendv(GL_R, GL_OBJECT_PLANE, dplane));
    CHECK(glTexGeniv(GL_R, GL_TEXTURE_GEN_MODE, iplane));
    CHECK(glGetTexGenfv(GL_Q + 1, GL_TEXTURE_GEN_MODE, f));
    CHECK(glGetTexGenfv(GL_S, GL_TEXTURE_GEN_MODE + 3, f));
    CHECK(glGetTexGenfv(GL_S, GL_TEXTURE_GEN_MODE, f));
    printf("    s mode as a float: %g\n", f[0]);
    print_coord(GL_S);
    print_coord(GL_T);
    print_coord(GL_R);
    print_coord(GL_Q);
}

static void eye_planes(void)
{
    static const GLfloat x_plane[4] = { 1, 0, 0, 0 };
    static const GLfloat slanted[4] = { 1, 1, 1, 2.7f };
    /* A quarter turn about z with exact entries (glRotatef's cosine of 90 degrees is not 0). */
    static const GLfloat quarter_turn[16] = { 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    printf("-- eye planes under the modelview\n");
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(3.0f, -1.5f, -2.0f);
    CHECK(glTexGenfv(GL_S, GL_EYE_PLANE, x_plane));
    glMultMatrixf(quarter_turn);
    glScalef(2.0f, 2.0f, 2.0f);
    CHECK(glTexGenfv(GL_T, GL_EYE_PLANE, slanted));
    glLoadIdentity();
    CHECK(glTexGenfv(GL_R, GL_EYE_PLANE, slanted));
    glScalef(-1.0f, 1.0f, 1.0f);
    CHECK(glTexGenfv(GL_Q, GL_EYE_PLANE, slanted));
    print_coord(GL_S);
    print_coord(GL_T);
    print_coord(GL_R);
    print_coord(GL_Q);
    glLoadIdentity();
}

static void enables_and_stacks(void)
{
    static const GLfloat plane[4] = { 9, 8, 7, 6 };
    printf("-- enables, glPushAttrib, display lists\n");
    CHECK(glEnable(GL_TEXTURE_GEN_S));
    CHECK(glEnable(GL_TEXTURE_GEN_Q));
    print_enables("after enabling s and q");
    CHECK(glPushAttrib(GL_TEXTURE_BIT));
    CHECK(glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR));
    CHECK(glTexGenfv(GL_S, GL_OBJECT_PLANE, plane));
    CHECK(glDisable(GL_TEXTURE_GEN_S));
    CHECK(glEnable(GL_TEXTURE_GEN_T));
    print_coord(GL_S);
    CHECK(glPopAttrib());
    print_coord(GL_S);
    print_enables("after popping GL_TEXTURE_BIT");
    CHECK(glPushAttrib(GL_ENABLE_BIT));
    CHECK(glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP));
    CHECK(glDisable(GL_TEXTURE_GEN_Q));
    CHECK(glEnable(GL_TEXTURE_GEN_R));
    CHECK(glPopAttrib());
    print_enables("after popping GL_ENABLE_BIT");
    print_coord(GL_S);
    CHECK(glPushAttrib(GL_LIGHTING_BIT));
    CHECK(glDisable(GL_TEXTURE_GEN_S));
    CHECK(glPopAttrib());
    print_enables("after popping GL_LIGHTING_BIT");

    {
        static const GLfloat list_plane[4] = { 0, 1, 0, 0.5f };
        GLuint list = glGenLists(1);
        CHECK(glNewList(list, GL_COMPILE));
        CHECK(glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR));
        CHECK(glTexGenfv(GL_T, GL_EYE_PLANE, list_plane));
        CHECK(glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP + 5));
        CHECK(glEnable(GL_TEXTURE_GEN_T));
        CHECK(glEndList());
        print_coord(GL_T);
        print_enables("after compiling");
        glTranslatef(0.0f, 4.0f, 0.0f);
        CHECK(glCallList(list));
        glLoadIdentity();
        print_coord(GL_T);
        print_enables("after calling the list");
    }
    printf("-- between glBegin and glEnd\n");
    glBegin(GL_POINTS);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glEnd();
    report("glTexGeni between glBegin and glEnd");
    print_coord(GL_S);
}

static void display(void)
{
    report("after window creation");
    defaults();
    errors();
    eye_planes();
    enables_and_stacks();
    fflush(stdout);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(64, 64);
    glutCreateWindow("tex_gen_state");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
