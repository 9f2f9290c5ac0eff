/* poly_stipple: glPolygonStipple with GL_POLYGON_STIPPLE. A fly-like pattern
 * and a checker fill smooth triangles and quads; the pattern is fixed to the
 * window (a moved polygon shows the same dots), lines and points are never
 * stippled, and GL_UNPACK_LSB_FIRST mirrors each byte. */
#include <GL/glut.h>

static GLubyte pattern[128], checker[128];

static void make_patterns(void)
{
    int i;
    for (i = 0; i < 128; i++) {
        int row = i / 4, col = i % 4;
        pattern[i] = (GLubyte)((row * 37 + col * 11) ^ (row << 3) ^ 0x5A);
        checker[i] = (row / 2) % 2 ? 0xCC : 0x33;
    }
    pattern[0] = 0x80;   /* one lone bit in the bottom-left corner */
}

static void tri(float x, float y)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.2, 0.2); glVertex2f(x, y);
    glColor3f(0.2, 1.0, 0.2); glVertex2f(x + 0.9f, y);
    glColor3f(0.2, 0.4, 1.0); glVertex2f(x + 0.45f, y + 0.9f);
    glEnd();
}

static void display(void)
{
    make_patterns();
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_POLYGON_STIPPLE);
    glPolygonStipple(pattern);
    tri(-0.95, 0.05);
    tri(-0.7, 0.1);
    glPolygonStipple(checker);
    glColor3f(1.0, 1.0, 0.0);
    glRectf(0.05, 0.05, 0.95, 0.95);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPolygonStipple(pattern);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    tri(-0.95, -0.95);
    glLineWidth(2.0);
    glBegin(GL_LINES);
    glColor3f(1.0, 1.0, 1.0); glVertex2f(0.1, -0.9); glVertex2f(0.9, -0.1);
    glEnd();
    glPointSize(6.0);
    glBegin(GL_POINTS);
    glVertex2f(0.2, -0.3); glVertex2f(0.7, -0.7);
    glEnd();
    glDisable(GL_POLYGON_STIPPLE);
    glColor3f(0.5, 0.5, 0.5);
    glRectf(0.5, -0.9, 0.9, -0.8);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("polygon stipple");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
