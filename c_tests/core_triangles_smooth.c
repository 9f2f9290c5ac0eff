/* core_triangles_smooth: independent GL_TRIANGLES with a different colour at
 * every vertex under GL_SMOOTH, so Gouraud interpolation, edge coverage and
 * overlapping (painter's order, no depth test) all show. */
#include <GL/glut.h>

static void display(void)
{
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);

    glBegin(GL_TRIANGLES);
    /* a big triangle spanning most of the window */
    glColor3f(1.0, 0.0, 0.0); glVertex2f(-0.9, -0.9);
    glColor3f(0.0, 1.0, 0.0); glVertex2f(0.9, -0.8);
    glColor3f(0.0, 0.0, 1.0); glVertex2f(0.0, 0.9);

    /* a second one overlapping it, drawn later so it wins */
    glColor3f(1.0, 1.0, 0.0); glVertex2f(-0.7, 0.6);
    glColor3f(0.0, 1.0, 1.0); glVertex2f(0.2, -0.5);
    glColor3f(1.0, 0.0, 1.0); glVertex2f(0.8, 0.7);

    /* a thin sliver and a tiny triangle: edge cases of coverage */
    glColor3f(1.0, 1.0, 1.0); glVertex2f(-0.95, 0.95);
    glColor3f(0.5, 0.5, 0.5); glVertex2f(-0.2, 0.93);
    glColor3f(0.0, 0.0, 0.0); glVertex2f(-0.95, 0.90);

    glColor3f(1.0, 0.5, 0.0); glVertex2f(0.85, -0.95);
    glColor3f(0.0, 0.5, 1.0); glVertex2f(0.95, -0.95);
    glColor3f(0.5, 1.0, 0.5); glVertex2f(0.90, -0.85);
    glEnd();

    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutInitWindowPosition(100, 100);
    glutCreateWindow("smooth triangles");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
