/* core_colors: every common glColor form and its integer normalisation, one
 * flat swatch per call in an 8x4 grid: unsigned types map [0, max] to
 * [0, 1]; signed types map to [-1, 1] and negative results clamp to 0 at
 * rasterization; floats outside [0, 1] clamp too. Values like 128/255,
 * 0.5 and 0.3 land on the half-way points where rounding to 8 bits matters. */
#include <GL/glut.h>

static int cell_index;

static void swatch(void)
{
    int col = cell_index % 8, row = cell_index / 8;
    float x = col * 32.0, y = 128.0 - (row + 1) * 32.0;
    glRectf(x + 2.0, y + 2.0, x + 30.0, y + 30.0);
    cell_index++;
}

static void display(void)
{
    static const GLubyte ubv[3] = { 255, 128, 1 };
    static const GLbyte bv[3] = { 127, -128, 64 };
    static const GLushort usv[3] = { 65535, 32768, 257 };
    static const GLshort sv[3] = { 32767, 16384, -5 };
    static const GLuint uiv[3] = { 4294967295u, 2147483648u, 16777216u };
    static const GLint iv[3] = { 2147483647, 1073741824, -2147483647 };
    static const GLfloat fv[3] = { 0.3f, 0.5f, 0.7f };
    static const GLdouble dv[3] = { 0.1, 0.9, 1.0 / 3.0 };
    static const GLfloat f4v[4] = { 0.2f, 0.4f, 0.6f, 0.8f };
    static const GLdouble d4v[4] = { 0.95, 0.05, 0.55, 1.0 };
    static const GLubyte ub4v[4] = { 10, 200, 100, 50 };

    glClear(GL_COLOR_BUFFER_BIT);
    cell_index = 0;

    glColor3ub(255, 128, 0); swatch();
    glColor3ub(127, 1, 254); swatch();
    glColor4ub(64, 192, 32, 0); swatch();
    glColor3ubv(ubv); swatch();
    glColor3b(127, 64, 0); swatch();
    glColor3b(-128, 100, -1); swatch();          /* negatives clamp to 0 */
    glColor3bv(bv); swatch();
    glColor4b(10, 20, 30, 127); swatch();

    glColor3us(65535, 32768, 0); swatch();
    glColor3us(257, 32767, 49151); swatch();
    glColor3usv(usv); swatch();
    glColor3s(32767, 8192, 0); swatch();
    glColor3s(-32768, 24576, 12288); swatch();
    glColor3sv(sv); swatch();
    glColor3ui(4294967295u, 0u, 2147483648u); swatch();
    glColor3uiv(uiv); swatch();

    glColor3i(2147483647, 1073741824, 0); swatch();
    glColor3i(-2147483647, 536870912, 1610612736); swatch();
    glColor3iv(iv); swatch();
    glColor4i(0, 2147483647, 0, 2147483647); swatch();
    glColor3f(0.3, 0.5, 0.7); swatch();
    glColor3f(1.5, -0.5, 0.5); swatch();         /* clamped */
    glColor3fv(fv); swatch();
    glColor4fv(f4v); swatch();

    glColor3d(0.2, 0.6, 1.0); swatch();
    glColor4d(0.75, 0.25, 0.125, 0.5); swatch();
    glColor3dv(dv); swatch();
    glColor4dv(d4v); swatch();
    glColor4f(2.5 / 255.0, 1.5 / 255.0, 0.5 / 255.0, 1.0); swatch();
    glColor3f(127.5 / 255.0, 128.5 / 255.0, 0.9999); swatch();
    glColor4ubv(ub4v); swatch();
    glColor4us(0, 0, 65535, 65535); swatch();

    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 256.0, 0.0, 128.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(256, 128);
    glutCreateWindow("colors");
    glClearColor(0.5, 0.5, 0.5, 1.0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
