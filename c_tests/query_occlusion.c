/* query_occlusion: GL_SAMPLES_PASSED occlusion queries (GL 1.5 and ARB names).
 * Text mode: every count and error is printed, and must equal softpipe's
 * (query_occlusion.expected). The counts are exact: fragments that pass the
 * scissor, alpha, stencil and depth tests, from triangles, lines, points,
 * glBitmap, glDrawPixels and a many-triangled sphere (drawn in bands on
 * several threads), whatever the colour and depth masks; none while no query
 * is active. The errors are Mesa's: names, targets, the active query, pnames,
 * negative counts; a list compiles glBeginQuery and glEndQuery. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>
#include <stdio.h>

static int line_number;

static void report(const char *what)
{
    printf("%3d %-60s 0x%04X\n", ++line_number, what, glGetError());
}

#define CHECK(call) do { call; report(#call); } while (0)

static void result(const char *what, GLuint q)
{
    GLuint count = 12345, available = 7;
    GLint icount = -1;
    glGetQueryObjectuiv(q, GL_QUERY_RESULT_AVAILABLE, &available);
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &count);
    glGetQueryObjectiv(q, GL_QUERY_RESULT, &icount);
    printf("%3d %-40s available %u samples %u (as int %d) error 0x%04X\n", ++line_number, what, available, count, icount, glGetError());
}

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    glEnd();
}

/* Counts what `draw` passes, with query `q`. */
static void counted(const char *what, GLuint q, void (*draw)(void))
{
    glBeginQuery(GL_SAMPLES_PASSED, q);
    draw();
    glEndQuery(GL_SAMPLES_PASSED);
    result(what, q);
}

/* Pixel coordinates: an orthographic projection onto the 128x128 window. */
static void big_quad(void) { quad(10, 10, 60, 50, 0); }
static void odd_triangle(void)
{
    glBegin(GL_TRIANGLES);
    glVertex2f(3.3f, 7.1f); glVertex2f(97.6f, 20.4f); glVertex2f(41.2f, 88.8f);
    glEnd();
}
static void behind(void) { quad(0, 0, 128, 128, 0.5f); }        /* behind the grey quad */
static void in_front(void) { quad(20, 20, 40, 30, -0.5f); }
static void masked_writes(void)
{
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    quad(70, 70, 100, 90, -0.9f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
}
static void scissored(void)
{
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 30, 128);
    quad(10, 100, 50, 120, -0.9f);
    glDisable(GL_SCISSOR_TEST);
}
static void alpha_tested(void)
{
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glBegin(GL_QUADS);
    glColor4f(1, 1, 1, 0); glVertex3f(0, 100, -0.9f);
    glColor4f(1, 1, 1, 1); glVertex3f(128, 100, -0.9f);
    glColor4f(1, 1, 1, 1); glVertex3f(128, 110, -0.9f);
    glColor4f(1, 1, 1, 0); glVertex3f(0, 110, -0.9f);
    glEnd();
    glDisable(GL_ALPHA_TEST);
}
static void stencilled(void)
{
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    quad(0, 0, 128, 128, -0.95f);
    glDisable(GL_STENCIL_TEST);
}
static void lines_and_points(void)
{
    int i;
    glBegin(GL_LINES);
    glVertex3f(5.5f, 120.5f, -0.99f); glVertex3f(120.5f, 122.5f, -0.99f);
    glVertex3f(124.5f, 2.5f, -0.99f); glVertex3f(124.5f, 90.5f, -0.99f);
    glEnd();
    glLineWidth(3.0f);
    glBegin(GL_LINE_STRIP);
    glVertex3f(2, 2, -0.99f); glVertex3f(60, 30, -0.99f); glVertex3f(90, 5, -0.99f);
    glEnd();
    glLineWidth(1.0f);
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 10; i++)
        glVertex3f(8.0f + 11.0f * i, 60.0f, -0.99f);
    glEnd();
    glPointSize(1.0f);
}
static void pixel_rectangles(void)
{
    static GLubyte bits[8 * 2];
    static GLubyte pixels[16 * 12 * 4];
    int i;
    for (i = 0; i < 16; i++)
        bits[i] = (GLubyte)(0x81 | (i << 2));
    glRasterPos3f(30.0f, 60.0f, -0.99f);
    glBitmap(16, 8, 0, 0, 0, 0, bits);
    glRasterPos3f(80.0f, 70.0f, 0.9f);   /* behind the grey quad where they overlap */
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glPixelZoom(2.0f, 1.5f);
    glRasterPos3f(100.0f, 100.0f, -0.99f);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glPixelZoom(1.0f, 1.0f);
}
static void sphere(void)
{
    glPushMatrix();
    glTranslatef(64, 64, 0);
    glScalef(50, 50, 0.5f);
    glutSolidSphere(1.0, 40, 30);
    glPopMatrix();
}
static void nothing(void) {}

static void draw_tests(void)
{
    GLuint q[8];
    int i;
    glGenQueries(8, q);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 128, 0, 128, 1, -1);  /* z is the window depth, -1 near */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    counted("quad, no depth test", q[0], big_quad);
    counted("odd triangle", q[1], odd_triangle);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.5f, 0.5f, 0.5f);
    quad(0, 0, 64, 128, 0.0f);           /* the grey quad: not counted */
    counted("behind, half hidden", q[2], behind);
    counted("in front", q[3], in_front);
    counted("colour and depth masked", q[4], masked_writes);
    counted("scissored", q[5], scissored);
    counted("alpha tested", q[6], alpha_tested);
    /* Stencil 1 in a rectangle, then a quad that passes only there. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDisable(GL_DEPTH_TEST);
    quad(33, 17, 77, 49, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    counted("stencil equal 1", q[7], stencilled);
    counted("lines and points", q[0], lines_and_points);
    counted("bitmap and pixels", q[1], pixel_rectangles);
    glClear(GL_DEPTH_BUFFER_BIT);
    counted("sphere", q[2], sphere);
    counted("sphere again, depth GL_LESS", q[3], sphere);
    glDepthFunc(GL_LEQUAL);
    counted("sphere again, depth GL_LEQUAL", q[4], sphere);
    glDepthFunc(GL_LESS);
    counted("nothing drawn", q[5], nothing);
    glDisable(GL_DEPTH_TEST);
    /* Drawing with no query active counts nowhere: the last result stays. */
    big_quad();
    result("q[5] after drawing outside", q[5]);
    /* A list compiles glBeginQuery and glEndQuery. */
    glNewList(1, GL_COMPILE);
    glBeginQuery(GL_SAMPLES_PASSED, q[6]);
    big_quad();
    glEndQuery(GL_SAMPLES_PASSED);
    glEndList();
    report("after compiling the list");
    result("q[6] before the list runs", q[6]);
    glCallList(1);
    result("q[6] from the list", q[6]);
    /* The ARB names. */
    glBeginQueryARB(GL_SAMPLES_PASSED_ARB, q[7]);
    odd_triangle();
    glEndQueryARB(GL_SAMPLES_PASSED_ARB);
    {
        GLuint n = 0;
        glGetQueryObjectuivARB(q[7], GL_QUERY_RESULT_ARB, &n);
        printf("%3d ARB: samples %u, is query %d error 0x%04X\n", ++line_number, n, glIsQueryARB(q[7]), glGetError());
    }
    for (i = 0; i < 8; i++)
        printf("    name %d = %u\n", i, q[i]);
    glDeleteQueries(8, q);
}

static void error_tests(void)
{
    GLuint q[3], more[2];
    GLint v = -7;
    GLuint uv = 77;
    CHECK(glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &v));
    printf("    counter bits %d\n", v);
    CHECK(glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v));
    printf("    current %d\n", v);
    CHECK(glGetQueryiv(GL_TEXTURE_2D, GL_CURRENT_QUERY, &v));
    CHECK(glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &v));
    CHECK(glGenQueries(-1, q));
    CHECK(glGenQueries(0, q));
    CHECK(glGenQueries(3, q));
    printf("    names %u %u %u\n", q[0], q[1], q[2]);
    printf("    is query before begin: %d (error 0x%04X)\n", glIsQuery(q[0]), glGetError());
    CHECK(glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &uv));
    CHECK(glBeginQuery(GL_SAMPLES_PASSED, 0));
    CHECK(glBeginQuery(GL_TEXTURE_2D, q[0]));
    CHECK(glEndQuery(GL_SAMPLES_PASSED));
    CHECK(glBeginQuery(GL_SAMPLES_PASSED, q[0]));
    printf("    is query while active: %d (error 0x%04X)\n", glIsQuery(q[0]), glGetError());
    CHECK(glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v));
    printf("    current %d (q[0] %u)\n", v, q[0]);
    CHECK(glBeginQuery(GL_SAMPLES_PASSED, q[0]));
    CHECK(glBeginQuery(GL_SAMPLES_PASSED, q[1]));
    CHECK(glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &uv));
    CHECK(glGetQueryObjectuiv(q[0], GL_QUERY_RESULT_AVAILABLE, &uv));
    CHECK(glEndQuery(GL_TEXTURE_2D));
    glBegin(GL_POINTS);
    glEndQuery(GL_SAMPLES_PASSED);
    glEnd();
    report("glEndQuery between glBegin and glEnd");
    CHECK(glEndQuery(GL_SAMPLES_PASSED));
    CHECK(glEndQuery(GL_SAMPLES_PASSED));
    printf("    is query after end: %d (error 0x%04X)\n", glIsQuery(q[0]), glGetError());
    CHECK(glGetQueryObjectuiv(q[0], GL_CURRENT_QUERY, &uv));
    CHECK(glGetQueryObjectiv(q[0], GL_QUERY_COUNTER_BITS, &v));
    CHECK(glGetQueryObjectuiv(q[1], GL_QUERY_RESULT, &uv));
    CHECK(glGetQueryObjectuiv(999, GL_QUERY_RESULT, &uv));
    CHECK(glGetQueryObjectuiv(0, GL_QUERY_RESULT, &uv));
    /* A name never generated is a query once begun (compatibility contexts). */
    CHECK(glBeginQuery(GL_SAMPLES_PASSED, 50));
    CHECK(glEndQuery(GL_SAMPLES_PASSED));
    printf("    is query 50: %d (error 0x%04X)\n", glIsQuery(50), glGetError());
    CHECK(glGenQueries(2, more));
    printf("    names after 50: %u %u\n", more[0], more[1]);
    /* Deleting the active query ends it. */
    CHECK(glBeginQuery(GL_SAMPLES_PASSED, q[2]));
    CHECK(glDeleteQueries(1, &q[2]));
    CHECK(glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v));
    printf("    current after deleting it %d\n", v);
    printf("    is query after delete: %d (error 0x%04X)\n", glIsQuery(q[2]), glGetError());
    CHECK(glEndQuery(GL_SAMPLES_PASSED));
    CHECK(glDeleteQueries(-1, q));
    CHECK(glDeleteQueries(2, q));
    CHECK(glDeleteQueries(2, more));
    CHECK(glGenQueries(2, more));
    printf("    names after deleting: %u %u\n", more[0], more[1]);
    printf("    is query 0: %d (error 0x%04X)\n", glIsQuery(0), glGetError());
    glDeleteQueries(2, more);
}

static void display(void)
{
    error_tests();
    draw_tests();
    fflush(stdout);
    exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(128, 128);
    glutCreateWindow("occlusion query");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
