/* hostile_values: huge, infinite and NaN values a GL must draw as Mesa draws them, pixel
 * rectangles reaching far outside the window, and the error codes of calls students get
 * wrong. Text mode: each line counts the lit pixels of a 64x64 window and prints the GL error;
 * the stdout measured from softpipe is in hostile_values.expected.
 *
 * Left out because softpipe is wrong there (glint keeps GL's rule, see the README): triangles
 * reaching 1e10 and rectangles reaching 1e30 under a window-sized viewport (softpipe clips them
 * in f32 and loses part of the window). Left out because softpipe does not survive them:
 * glReadPixels(INT_MAX, 0, INT_MAX, 1) (a crash) and glGenLists(INT_MAX) (it reserves every
 * name one by one); tests/fuzz_abi.rs runs both on glint. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <float.h>
#include <limits.h>

#define SIZE 64

static GLubyte frame[SIZE * SIZE * 4];

/* Pixels whose red or green is not 0. */
static int lit(void)
{
    int i, n = 0;
    glReadPixels(0, 0, SIZE, SIZE, GL_RGBA, GL_UNSIGNED_BYTE, frame);
    for (i = 0; i < SIZE * SIZE; i++)
        n += frame[4 * i] != 0 || frame[4 * i + 1] != 0;
    return n;
}

static void fresh(void)
{
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glViewport(0, 0, SIZE, SIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelZoom(1, 1);
    glPointSize(1);
    glLineWidth(1);
    glRasterPos2f(0, 0);
}

static void report(const char *what)
{
    int n = lit();
    printf("%-44s lit %4d  error 0x%04X\n", what, n, glGetError());
}

static void huge_geometry(void)
{
    fresh();
    glViewport(0, 0, 1000, 1000);
    glRectf(-1e10f, -1e10f, 1e10f, 1e10f);
    report("viewport 1000, rectangle to 1e10");
    fresh();
    glRectf(-1e6f, -1e6f, 1e6f, 1e6f);
    report("rectangle to 1e6");
    fresh();
    glViewport(0, 0, 1000, 1000);
    glBegin(GL_LINES);
    glVertex2f(-1e10f, -1e10f);
    glVertex2f(1e10f, 1e10f);
    glEnd();
    report("viewport 1000, line to 1e10");
}

static void point(float size)
{
    glPointSize(size);
    glBegin(GL_POINTS);
    glVertex2f(0, 0);
    glEnd();
}

static void line(float width)
{
    glLineWidth(width);
    glBegin(GL_LINES);
    glVertex2f(-0.5f, 0);
    glVertex2f(0.5f, 0);
    glEnd();
}

static void sizes(void)
{
    GLfloat range[2], value;
    glGetFloatv(GL_POINT_SIZE_RANGE, range);
    printf("point size range %g %g\n", range[0], range[1]);
    glGetFloatv(GL_LINE_WIDTH_RANGE, range);
    printf("line width range %g %g\n", range[0], range[1]);
    fresh();
    point(FLT_MAX);
    glGetFloatv(GL_POINT_SIZE, &value);
    printf("GL_POINT_SIZE after FLT_MAX: %g\n", value);
    report("point of size FLT_MAX");
    fresh();
    point(INFINITY);
    report("point of size infinity");
    fresh();
    point(NAN);
    report("point of size NaN");
    fresh();
    point(40);
    report("point of size 40");
    fresh();
    point(0);
    report("point of size 0");
    fresh();
    line(INFINITY);
    glGetFloatv(GL_LINE_WIDTH, &value);
    printf("GL_LINE_WIDTH after infinity: %g\n", value);
    report("line of width infinity");
    fresh();
    line(FLT_MAX);
    report("line of width FLT_MAX");
    fresh();
    line(NAN);
    report("line of width NaN");
    fresh();
    line(-1);
    report("line of width -1");
}

static void zooms(void)
{
    static GLubyte image[8 * 8 * 4];
    const float zoom[] = { NAN, INFINITY, -INFINITY, 1e30f, -1e30f, 1e10f, 0, 1e-30f, -1 };
    const char *name[] = { "NaN", "infinity", "-infinity", "1e30", "-1e30", "1e10", "0", "1e-30", "-1" };
    char what[64];
    int i;
    for (i = 0; i < (int)sizeof image; i++)
        image[i] = 255;
    for (i = 0; i < (int)(sizeof zoom / sizeof zoom[0]); i++) {
        fresh();
        glPixelZoom(zoom[i], zoom[i]);
        glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, image);
        sprintf(what, "glDrawPixels zoomed %s", name[i]);
        report(what);
        fresh();
        glPixelZoom(2, zoom[i]);
        glBitmap(0, 0, 0, 0, 0, 0, NULL);
        glCopyPixels(0, 0, 8, 8, GL_COLOR);
        sprintf(what, "glCopyPixels zoomed 2, %s", name[i]);
        report(what);
    }
}

/* The window holds a coordinate image (red 4x, green 4y) in its lower left quarter; a
 * rectangle of it is copied to (dx, dy); prints how many pixels came from the image, and the
 * source of the first and last of them. */
static void copy(int x, int y, int width, int height, int dx, int dy)
{
    static GLubyte image[32 * 32 * 4];
    int i, j, n = 0, first = -1, last = -1;
    for (j = 0; j < 32; j++)
        for (i = 0; i < 32; i++) {
            GLubyte *p = image + 4 * (j * 32 + i);
            p[0] = 4 * i, p[1] = 4 * j, p[2] = 0, p[3] = 255;
        }
    fresh();
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, SIZE, 0, SIZE, -1, 1);
    glRasterPos2i(0, 0);
    glDrawPixels(32, 32, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glRasterPos2i(dx, dy);
    glCopyPixels(x, y, width, height, GL_COLOR);
    printf("glCopyPixels(%d, %d, %d, %d) to (%d, %d): error 0x%04X", x, y, width, height, dx, dy, glGetError());
    glReadPixels(0, 0, SIZE, SIZE, GL_RGBA, GL_UNSIGNED_BYTE, frame);
    for (i = 0; i < SIZE * SIZE; i++)
        if (frame[4 * i + 2] == 0 && (i % SIZE >= 32 || i / SIZE >= 32)) {
            n++;
            last = i;
            if (first < 0)
                first = i;
        }
    printf(", %d pixels copied", n);
    if (n > 0)
        printf(", (%d, %d) from (%d, %d), (%d, %d) from (%d, %d)", first % SIZE, first / SIZE, frame[4 * first] / 4,
               frame[4 * first + 1] / 4, last % SIZE, last / SIZE, frame[4 * last] / 4, frame[4 * last + 1] / 4);
    printf("\n");
}

static void pixel_rectangles(void)
{
    static GLubyte bits[100000 / 8 * 2];
    int i;
    copy(-10, -10, 20, 20, 40, 40);
    copy(20, 20, 40, 40, 36, 0);
    copy(0, 0, 100, 100, 40, 40);
    copy(0, 0, 100000, 100000, 40, 40);
    copy(-100000, -100000, 100050, 100050, 40, 40);
    copy(-10, -10, 16500, 20, 40, 40);
    copy(0, 0, INT_MAX, INT_MAX, 36, 36);
    fresh();
    glCopyPixels(100000, 100000, 100000, 100000, GL_DEPTH);
    report("glCopyPixels 100000 far away, depth");
    fresh();
    glCopyPixels(-INT_MAX, -INT_MAX, INT_MAX, INT_MAX, GL_STENCIL);
    report("glCopyPixels INT_MAX, stencil");
    for (i = 0; i < (int)sizeof bits; i++)
        bits[i] = 0xFF;
    fresh();
    glRasterPos2f(-1, -1);
    glBitmap(100000, 2, 0, 0, 0, 0, bits);
    report("glBitmap 100000 x 2");
    fresh();
    /* Rows of 2 bits take 4 bytes each (GL_UNPACK_ALIGNMENT 4). */
    glBitmap(2, (int)sizeof bits / 4, 50000, 0, 0, 0, bits);
    report("glBitmap 2 x 6250 far left");
    fresh();
    glReadPixels(-100000, -100000, 100000 + 2, 100000 + 2, GL_RGBA, GL_FLOAT, NULL);
    report("glReadPixels of 100002 x 100002 into NULL");
}

static void index_images(void)
{
    static GLubyte indices[64];
    GLubyte read[16];
    int i, changed;
    for (i = 0; i < 64; i++)
        indices[i] = 255;
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glRasterPos2f(0, 0);
    glDrawPixels(8, 8, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, indices);
    printf("glDrawPixels GL_COLOR_INDEX, GL_UNSIGNED_BYTE: error 0x%04X", glGetError());
    glRasterPos2f(-0.5f, -0.5f);
    glDrawPixels(8, 8, GL_COLOR_INDEX, GL_BITMAP, indices);
    printf(", GL_BITMAP: error 0x%04X", glGetError());
    glReadPixels(0, 0, SIZE, SIZE, GL_RGBA, GL_UNSIGNED_BYTE, frame);
    for (i = 0, changed = 0; i < SIZE * SIZE; i++)
        changed += frame[4 * i] != 255 || frame[4 * i + 3] != 255;
    printf(", %d pixels changed, the first (%d, %d, %d, %d)\n", changed, frame[4 * 2080], frame[4 * 2080 + 1],
           frame[4 * 2080 + 2], frame[4 * 2080 + 3]);
    glDrawPixels(1, 1, GL_COLOR_INDEX, GL_FLOAT, indices);
    printf("glDrawPixels GL_COLOR_INDEX, GL_FLOAT: error 0x%04X\n", glGetError());
    glDrawPixels(1, 1, GL_COLOR_INDEX, GL_UNSIGNED_SHORT_5_6_5, indices);
    printf("glDrawPixels GL_COLOR_INDEX, GL_UNSIGNED_SHORT_5_6_5: error 0x%04X\n", glGetError());
    glDrawPixels(1, 1, GL_RGBA, GL_BITMAP, indices);
    printf("glDrawPixels GL_RGBA, GL_BITMAP: error 0x%04X\n", glGetError());
    glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, read);
    printf("glReadPixels GL_COLOR_INDEX, GL_UNSIGNED_BYTE: error 0x%04X\n", glGetError());
    glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_BITMAP, read);
    printf("glReadPixels GL_COLOR_INDEX, GL_BITMAP: error 0x%04X\n", glGetError());
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_BITMAP, read);
    printf("glReadPixels GL_RGBA, GL_BITMAP: error 0x%04X\n", glGetError());
}

static void errors(void)
{
    static const GLfloat points[12] = { 0, 0, 0, 1, 1, 0, 1, 0, 0, 0, 1, 0 };
    fresh();
    glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, points);
    printf("glMap1f(GL_MAP2_VERTEX_3): error 0x%04X\n", glGetError());
    glMap2f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, points);
    printf("glMap2f(GL_MAP1_VERTEX_3): error 0x%04X\n", glGetError());
    glMap1f(GL_MAP2_VERTEX_3, 0, 0, 1, 50, NULL);
    printf("glMap1f(GL_MAP2_VERTEX_3) with every other argument wrong: error 0x%04X\n", glGetError());
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1, 1, -1, 1, 1e-300, 10);
    printf("glFrustum near 1e-300: error 0x%04X\n", glGetError());
    glFrustum(-1, 1, -1, 1, 1, 1 + 1e-12);
    printf("glFrustum far 1 + 1e-12 of near 1: error 0x%04X\n", glGetError());
    glOrtho(-1, 1, -1, 1, 1e-300, 2e-300);
    printf("glOrtho near 1e-300 far 2e-300: error 0x%04X\n", glGetError());
    glOrtho(1, 1 + 1e-12, -1, 1, -1, 1);
    printf("glOrtho left 1 right 1 + 1e-12: error 0x%04X\n", glGetError());
    glMatrixMode(GL_MODELVIEW);
}

static void display(void)
{
    printf("-- huge geometry\n");
    huge_geometry();
    printf("-- point sizes and line widths\n");
    sizes();
    printf("-- pixel zoom\n");
    zooms();
    printf("-- pixel rectangles far outside\n");
    pixel_rectangles();
    printf("-- colour-index images in an RGBA window\n");
    index_images();
    printf("-- errors\n");
    errors();
    exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(SIZE, SIZE);
    glutCreateWindow("hostile_values");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
