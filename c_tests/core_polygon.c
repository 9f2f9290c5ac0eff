/* core_polygon: GL_POLYGON, smooth on the left and flat on the right.
 * The flat polygons must take the colour of their FIRST vertex (GL_POLYGON's
 * provoking vertex), unlike every other primitive. Smooth polygons show how
 * the polygon is split into triangles. */
#include <GL/glut.h>
#include <math.h>

static void ngon(float cx, float cy, float r, int n, float phase)
{
    int i;
    glBegin(GL_POLYGON);
    for (i = 0; i < n; i++) {
        float a = phase + 2.0 * M_PI * i / n;
        if (i == 0)
            glColor3f(1.0, 1.0, 1.0);
        else
            glColor3f(0.5 + 0.5 * cos(a), 0.5 + 0.5 * sin(a), (float)i / n);
        glVertex2f(cx + r * cos(a), cy + r * sin(a));
    }
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);

    glShadeModel(GL_SMOOTH);
    ngon(-0.5, 0.5, 0.4, 5, 0.3);
    ngon(-0.5, -0.5, 0.4, 8, 0.0);

    glShadeModel(GL_FLAT);
    ngon(0.5, 0.5, 0.4, 6, 0.1);   /* must be white: first vertex */
    ngon(0.5, -0.5, 0.4, 3, 1.0);

    /* a clockwise flat quad-shaped polygon whose first vertex is orange */
    glBegin(GL_POLYGON);
    glColor3f(1.0, 0.5, 0.0); glVertex2f(0.1, -0.05);
    glColor3f(0.0, 0.0, 1.0); glVertex2f(0.3, 0.15);
    glColor3f(0.0, 1.0, 0.0); glVertex2f(0.5, -0.05);
    glColor3f(1.0, 0.0, 0.0); glVertex2f(0.3, -0.2);
    glEnd();

    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("polygon");
    glClearColor(0.15, 0.15, 0.2, 1.0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
