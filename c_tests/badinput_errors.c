/* badinput_errors: a long list of calls GL must refuse, each followed by glGetError, and
 * state read back after refused calls to show they had no other effect. Text mode: the
 * printed lines must be identical on glint and on OSMesa (badinput_errors.expected).
 *
 * Covered: bad enums (GL_INVALID_ENUM), bad values (GL_INVALID_VALUE), calls between
 * glBegin and glEnd, glEnd without glBegin and nested glBegin (GL_INVALID_OPERATION),
 * matrix stack overflow and underflow on every stack, glGetError keeping only the first
 * error, and the calls that ARE allowed between glBegin and glEnd (no error). */
#include <GL/glut.h>
#include <stdio.h>
#include <math.h>

static int line_number;

static void report(const char *what)
{
    GLenum e = glGetError();
    printf("%3d %-58s 0x%04X\n", ++line_number, what, e);
}

/* CHECK(call): make the call, print the error it left. */
#define CHECK(call) do { call; report(#call); } while (0)
/* INSIDE(call): the call between glBegin and glEnd, then the error once outside. */
#define INSIDE(call) do { glBegin(GL_POINTS); call; glEnd(); report("inside: " #call); } while (0)

static void print_ints(const char *name, GLenum pname, int n)
{
    GLint v[4] = { -7, -7, -7, -7 };
    int i;
    glGetIntegerv(pname, v);
    printf("    %s =", name);
    for (i = 0; i < n; i++)
        printf(" %d", v[i]);
    printf("  (error 0x%04X)\n", glGetError());
}

static void print_floats(const char *name, GLenum pname, int n)
{
    GLfloat v[16];
    int i;
    for (i = 0; i < 16; i++)
        v[i] = -7.0f;
    glGetFloatv(pname, v);
    printf("    %s =", name);
    for (i = 0; i < n; i++)
        printf(" %g", v[i]);
    printf("  (error 0x%04X)\n", glGetError());
}

static void bad_enums(void)
{
    GLint dummy[16];
    printf("-- bad enums\n");
    CHECK(glEnable(0x1234));
    CHECK(glDisable(0xFFFF));
    CHECK(glIsEnabled(0x0001));
    CHECK(glEnable(GL_TRIANGLES));
    CHECK(glEnableClientState(GL_DEPTH_TEST));
    CHECK(glDisableClientState(0));
    CHECK(glBegin(0x000F));
    CHECK(glBegin(0xFFFF));
    CHECK(glMatrixMode(GL_MODELVIEW + 3));
    CHECK(glMatrixMode(GL_COLOR));
    CHECK(glDepthFunc(GL_NEVER - 1));
    CHECK(glDepthFunc(GL_ALWAYS + 1));
    CHECK(glCullFace(GL_FRONT_LEFT));
    CHECK(glCullFace(GL_CW));
    CHECK(glFrontFace(GL_FRONT));
    CHECK(glShadeModel(GL_SMOOTH + 1));
    CHECK(glShadeModel(0));
    CHECK(glHint(GL_FOG, GL_NICEST));
    CHECK(glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FOG_HINT));
    CHECK(glHint(GL_LINE_SMOOTH_HINT, 0));
    CHECK(glGetIntegerv(0x0001, dummy));
    CHECK(glGetIntegerv(GL_LIGHT0, dummy));
    CHECK(glGetFloatv(GL_TRIANGLES, (GLfloat *)dummy));
    CHECK(glGetBooleanv(0xBEEF, (GLboolean *)dummy));
    CHECK(glGetDoublev(0xBEEF, (GLdouble *)dummy));
    CHECK(printf("    glGetString(GL_FOG) is %s\n", glGetString(GL_FOG) ? "not NULL" : "NULL"));
    CHECK(glPixelStorei(GL_DEPTH_TEST, 1));
    CHECK(glPixelStorei(0, 1));
    CHECK(glReadPixels(0, 0, 1, 1, GL_TRIANGLES, GL_UNSIGNED_BYTE, dummy));
    CHECK(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_RGBA, dummy));
    printf("   state after the refused calls:\n");
    print_ints("GL_MATRIX_MODE", GL_MATRIX_MODE, 1);
    print_ints("GL_DEPTH_FUNC", GL_DEPTH_FUNC, 1);
    print_ints("GL_CULL_FACE_MODE", GL_CULL_FACE_MODE, 1);
    print_ints("GL_FRONT_FACE", GL_FRONT_FACE, 1);
    print_ints("GL_SHADE_MODEL", GL_SHADE_MODEL, 1);
    print_ints("GL_LINE_SMOOTH_HINT", GL_LINE_SMOOTH_HINT, 1);
}

static void bad_values(void)
{
    GLubyte pixel[64];
    printf("-- bad values\n");
    CHECK(glViewport(0, 0, -1, 10));
    CHECK(glViewport(0, 0, 10, -1));
    CHECK(glViewport(-5, -5, 0, 0));
    print_ints("GL_VIEWPORT", GL_VIEWPORT, 4);
    CHECK(glViewport(0, 0, 1 << 30, 1 << 30));
    print_ints("GL_VIEWPORT", GL_VIEWPORT, 4);
    print_ints("GL_MAX_VIEWPORT_DIMS", GL_MAX_VIEWPORT_DIMS, 2);
    CHECK(glViewport(0, 0, 64, 64));
    CHECK(glScissor(0, 0, -1, 1));
    CHECK(glScissor(0, 0, 1, -1));
    CHECK(glScissor(-10, -10, 5, 5));
    print_ints("GL_SCISSOR_BOX", GL_SCISSOR_BOX, 4);
    CHECK(glScissor(0, 0, 64, 64));
    CHECK(glLineWidth(0.0f));
    CHECK(glLineWidth(-1.0f));
    CHECK(glLineWidth(1e38f));
    print_floats("GL_LINE_WIDTH", GL_LINE_WIDTH, 1);
    CHECK(glLineWidth(1.0f));
    CHECK(glPointSize(0.0f));
    CHECK(glPointSize(-3.0f));
    CHECK(glPointSize(1e38f));
    print_floats("GL_POINT_SIZE", GL_POINT_SIZE, 1);
    CHECK(glPointSize(1.0f));
    CHECK(glClear(0x00000001));
    CHECK(glClear(0xFFFFFFFF));
    CHECK(glClear(0));
    CHECK(glPixelStorei(GL_UNPACK_ALIGNMENT, 3));
    CHECK(glPixelStorei(GL_PACK_ALIGNMENT, 0));
    CHECK(glPixelStorei(GL_PACK_ALIGNMENT, 16));
    CHECK(glPixelStorei(GL_PACK_ROW_LENGTH, -1));
    CHECK(glPixelStorei(GL_PACK_SKIP_ROWS, -2));
    print_ints("GL_PACK_ALIGNMENT", GL_PACK_ALIGNMENT, 1);
    print_ints("GL_UNPACK_ALIGNMENT", GL_UNPACK_ALIGNMENT, 1);
    CHECK(glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel));
    CHECK(glReadPixels(0, 0, 1, -1, GL_RGBA, GL_UNSIGNED_BYTE, pixel));
    CHECK(glReadPixels(-100, -100, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixel));
    CHECK(glReadPixels(100000, 100000, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixel));
    CHECK(glFrustum(-1, 1, -1, 1, 0, 10));
    CHECK(glFrustum(-1, 1, -1, 1, -1, 10));
    CHECK(glFrustum(-1, 1, -1, 1, 1, -10));
    CHECK(glFrustum(-1, 1, -1, 1, 1, 1));
    CHECK(glFrustum(1, 1, -1, 1, 1, 10));
    CHECK(glFrustum(-1, 1, 2, 2, 1, 10));
    CHECK(glOrtho(1, 1, -1, 1, -1, 1));
    CHECK(glOrtho(-1, 1, 3, 3, -1, 1));
    CHECK(glOrtho(-1, 1, -1, 1, 5, 5));
    CHECK(glOrtho(-1, 1, -1, 1, 1, -1));
    print_floats("GL_MODELVIEW_MATRIX", GL_MODELVIEW_MATRIX, 16);
    CHECK(glLoadIdentity());
    CHECK(glDepthRange(-1.0, 2.0));
    print_floats("GL_DEPTH_RANGE", GL_DEPTH_RANGE, 2);
    CHECK(glDepthRange(1.0, 0.0));
    print_floats("GL_DEPTH_RANGE", GL_DEPTH_RANGE, 2);
    CHECK(glDepthRange(0.0, 1.0));
    CHECK(glClearColor(-1.0f, 2.0f, 0.5f, 1e38f));
    print_floats("GL_COLOR_CLEAR_VALUE", GL_COLOR_CLEAR_VALUE, 4);
    CHECK(glClearColor(0.0f, 0.0f, 0.0f, 0.0f));
    CHECK(glClearDepth(-5.0));
    print_floats("GL_DEPTH_CLEAR_VALUE", GL_DEPTH_CLEAR_VALUE, 1);
    CHECK(glClearDepth(7.0));
    print_floats("GL_DEPTH_CLEAR_VALUE", GL_DEPTH_CLEAR_VALUE, 1);
    CHECK(glClearDepth(1.0));
    /* degenerate but legal */
    CHECK(glRotatef(30.0f, 0.0f, 0.0f, 0.0f));
    CHECK(glScalef(0.0f, 0.0f, 0.0f));
    CHECK(glLoadIdentity());
    CHECK(glTranslatef(1e38f, -1e38f, 0.0f));
    CHECK(glLoadIdentity());
}

static void stack_limits(GLenum mode, const char *name, GLenum depth_pname, GLenum max_pname)
{
    GLint max = 0, i;
    printf("-- %s stack\n", name);
    CHECK(glMatrixMode(mode));
    print_ints("max depth", max_pname, 1);
    glGetIntegerv(max_pname, &max);
    CHECK(glPopMatrix());
    print_ints("depth", depth_pname, 1);
    for (i = 1; i < max; i++)
        glPushMatrix();
    report("push to the limit");
    print_ints("depth", depth_pname, 1);
    CHECK(glPushMatrix());
    CHECK(glPushMatrix());
    print_ints("depth", depth_pname, 1);
    for (i = 1; i < max; i++)
        glPopMatrix();
    report("pop back to 1");
    CHECK(glPopMatrix());
    CHECK(glPopMatrix());
    print_ints("depth", depth_pname, 1);
    CHECK(glMatrixMode(GL_MODELVIEW));
}

static void begin_end_rules(void)
{
    GLint v[4];
    GLfloat m[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    printf("-- glBegin/glEnd\n");
    CHECK(glEnd());
    CHECK(glBegin(GL_TRIANGLES); glBegin(GL_LINES); glEnd());
    CHECK(glEnd());
    CHECK(glBegin(GL_TRIANGLES); glBegin(0xFFFF); glEnd());
    CHECK(glBegin(GL_POINTS); printf("    glGetError inside glBegin: 0x%04X\n", glGetError()); glEnd());
    INSIDE(glEnable(GL_DEPTH_TEST));
    INSIDE(glDisable(GL_DEPTH_TEST));
    INSIDE(glIsEnabled(GL_DEPTH_TEST));
    INSIDE(glEnable(0x1234));
    INSIDE(glMatrixMode(GL_PROJECTION));
    INSIDE(glLoadIdentity());
    INSIDE(glLoadMatrixf(m));
    INSIDE(glMultMatrixf(m));
    INSIDE(glPushMatrix());
    INSIDE(glPopMatrix());
    INSIDE(glTranslatef(1, 2, 3));
    INSIDE(glRotatef(10, 0, 0, 1));
    INSIDE(glScalef(2, 2, 2));
    INSIDE(glFrustum(-1, 1, -1, 1, 1, 10));
    INSIDE(glFrustum(-1, 1, -1, 1, 0, 10));
    INSIDE(glOrtho(-1, 1, -1, 1, -1, 1));
    INSIDE(glOrtho(1, 1, -1, 1, -1, 1));
    INSIDE(glViewport(0, 0, 10, 10));
    INSIDE(glViewport(0, 0, -10, 10));
    INSIDE(glScissor(0, 0, 10, 10));
    INSIDE(glDepthRange(0.2, 0.8));
    INSIDE(glDepthFunc(GL_LEQUAL));
    INSIDE(glDepthFunc(0));
    INSIDE(glDepthMask(GL_FALSE));
    INSIDE(glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE));
    INSIDE(glCullFace(GL_FRONT));
    INSIDE(glFrontFace(GL_CW));
    INSIDE(glShadeModel(GL_FLAT));
    INSIDE(glLineWidth(2.0f));
    INSIDE(glLineWidth(-2.0f));
    INSIDE(glPointSize(2.0f));
    INSIDE(glHint(GL_FOG_HINT, GL_NICEST));
    INSIDE(glClearColor(1, 0, 0, 1));
    INSIDE(glClearDepth(0.5));
    INSIDE(glClear(GL_COLOR_BUFFER_BIT));
    INSIDE(glClear(0x1));
    INSIDE(glRectf(0, 0, 1, 1));
    INSIDE(glGetIntegerv(GL_VIEWPORT, v));
    INSIDE(glGetIntegerv(0x0001, v));
    INSIDE(glGetString(GL_VENDOR));
    INSIDE(glPixelStorei(GL_PACK_ALIGNMENT, 1));
    INSIDE(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, v));
    INSIDE(glFlush());
    INSIDE(glFinish());
    INSIDE(glEnableClientState(GL_VERTEX_ARRAY));
    INSIDE(glDisableClientState(GL_VERTEX_ARRAY));
    printf("   state after the refused calls:\n");
    print_ints("GL_MATRIX_MODE", GL_MATRIX_MODE, 1);
    print_ints("GL_VIEWPORT", GL_VIEWPORT, 4);
    print_ints("GL_DEPTH_FUNC", GL_DEPTH_FUNC, 1);
    print_ints("GL_SHADE_MODEL", GL_SHADE_MODEL, 1);
    print_ints("GL_DEPTH_WRITEMASK", GL_DEPTH_WRITEMASK, 1);
    print_ints("GL_COLOR_WRITEMASK", GL_COLOR_WRITEMASK, 4);
    print_ints("GL_MODELVIEW_STACK_DEPTH", GL_MODELVIEW_STACK_DEPTH, 1);
    print_floats("GL_LINE_WIDTH", GL_LINE_WIDTH, 1);
    print_floats("GL_COLOR_CLEAR_VALUE", GL_COLOR_CLEAR_VALUE, 4);
    print_floats("GL_MODELVIEW_MATRIX", GL_MODELVIEW_MATRIX, 16);
    print_ints("GL_VERTEX_ARRAY", GL_VERTEX_ARRAY, 1);
    printf("   allowed between glBegin and glEnd:\n");
    INSIDE(glVertex3f(0, 0, 0));
    INSIDE(glColor3f(1, 0, 0));
    INSIDE(glColor4ub(1, 2, 3, 4));
    INSIDE(glNormal3f(0, 0, 1));
    INSIDE(glTexCoord2f(0, 0));
    INSIDE(glVertex4f(NAN, INFINITY, -INFINITY, 0));
    INSIDE(glColor4f(NAN, INFINITY, -INFINITY, 1e38f));
    INSIDE(glNormal3f(NAN, INFINITY, 1e38f));
    printf("   outside glBegin/glEnd:\n");
    CHECK(glVertex3f(0, 0, 0));
    CHECK(glColor3f(0.25f, 0.5f, 0.75f));
    print_floats("GL_CURRENT_COLOR", GL_CURRENT_COLOR, 4);
    CHECK(glNormal3f(0, 1, 0));
    print_floats("GL_CURRENT_NORMAL", GL_CURRENT_NORMAL, 3);
    CHECK(glRectf(0, 0, 1, 1));
}

static void first_error_kept(void)
{
    printf("-- only the first error is kept\n");
    glEnable(0x1234);
    glViewport(0, 0, -1, -1);
    glPopMatrix();
    glEnd();
    report("INVALID_ENUM, then VALUE, UNDERFLOW, OPERATION");
    report("then nothing");
    glViewport(0, 0, -1, -1);
    glEnable(0x1234);
    report("INVALID_VALUE, then ENUM");
    report("then nothing");
}

static void display(void)
{
    bad_enums();
    bad_values();
    stack_limits(GL_MODELVIEW, "modelview", GL_MODELVIEW_STACK_DEPTH, GL_MAX_MODELVIEW_STACK_DEPTH);
    stack_limits(GL_PROJECTION, "projection", GL_PROJECTION_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH);
    stack_limits(GL_TEXTURE, "texture", GL_TEXTURE_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH);
    begin_end_rules();
    first_error_kept();
    fflush(stdout);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(64, 64);
    glutCreateWindow("bad input: errors");
    report("after window creation");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
