/* core_quads: GL_QUADS with smooth colour where only one or two vertices
 * differ, so the diagonal along which each quad is split into triangles is
 * visible. Includes a non-convex-looking skewed quad, a clockwise quad and a
 * flat-shaded row (provoking vertex = the 4th vertex of each quad). */
#include <GL/glut.h>

static void quad_one_red(float x, float y, float w, float h)
{
    glColor3f(0.0, 0.0, 0.0); glVertex2f(x, y);
    glColor3f(1.0, 0.0, 0.0); glVertex2f(x + w, y);
    glColor3f(0.0, 0.0, 0.0); glVertex2f(x + w, y + h);
    glColor3f(0.0, 0.0, 0.0); glVertex2f(x, y + h);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);

    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    quad_one_red(-0.95, 0.35, 0.55, 0.55);

    /* opposite corners bright: the split diagonal decides the middle */
    glColor3f(0.0, 1.0, 0.0); glVertex2f(-0.3, 0.35);
    glColor3f(0.0, 0.0, 0.2); glVertex2f(0.25, 0.35);
    glColor3f(0.0, 1.0, 0.0); glVertex2f(0.25, 0.9);
    glColor3f(0.0, 0.0, 0.2); glVertex2f(-0.3, 0.9);

    /* a skewed quad, clockwise */
    glColor3f(1.0, 1.0, 0.0); glVertex2f(0.35, 0.3);
    glColor3f(0.0, 0.0, 1.0); glVertex2f(0.45, 0.95);
    glColor3f(1.0, 0.0, 1.0); glVertex2f(0.95, 0.85);
    glColor3f(0.0, 1.0, 1.0); glVertex2f(0.75, 0.4);

    /* a big one with four distinct colours */
    glColor3f(1.0, 0.0, 0.0); glVertex2f(-0.9, -0.3);
    glColor3f(0.0, 1.0, 0.0); glVertex2f(0.1, -0.2);
    glColor3f(0.0, 0.0, 1.0); glVertex2f(0.2, 0.25);
    glColor3f(1.0, 1.0, 1.0); glVertex2f(-0.8, 0.2);

    /* a trapezoid */
    glColor3f(1.0, 0.5, 0.0); glVertex2f(0.3, -0.3);
    glColor3f(0.0, 0.0, 0.0); glVertex2f(0.95, -0.3);
    glColor3f(0.0, 0.5, 1.0); glVertex2f(0.8, 0.2);
    glColor3f(0.0, 0.0, 0.0); glVertex2f(0.45, 0.2);
    glEnd();

    /* flat: each quad must take its 4th vertex's colour */
    glShadeModel(GL_FLAT);
    glBegin(GL_QUADS);
    glColor3f(1.0, 0.0, 0.0); glVertex2f(-0.9, -0.9);
    glColor3f(0.0, 1.0, 0.0); glVertex2f(-0.4, -0.9);
    glColor3f(0.0, 0.0, 1.0); glVertex2f(-0.4, -0.45);
    glColor3f(1.0, 1.0, 0.0); glVertex2f(-0.9, -0.45);   /* yellow */

    glColor3f(1.0, 0.0, 0.0); glVertex2f(-0.3, -0.9);
    glColor3f(0.0, 1.0, 0.0); glVertex2f(0.2, -0.9);
    glColor3f(0.0, 0.0, 1.0); glVertex2f(0.2, -0.45);
    glColor3f(0.0, 1.0, 1.0); glVertex2f(-0.3, -0.45);   /* cyan */

    glColor3f(1.0, 0.0, 0.0); glVertex2f(0.9, -0.9);     /* clockwise */
    glColor3f(0.0, 1.0, 0.0); glVertex2f(0.3, -0.9);
    glColor3f(0.0, 0.0, 1.0); glVertex2f(0.3, -0.45);
    glColor3f(1.0, 0.0, 1.0); glVertex2f(0.9, -0.45);    /* magenta */
    glEnd();

    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("quads");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
