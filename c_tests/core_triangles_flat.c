/* core_triangles_flat: GL_TRIANGLES under GL_FLAT. Every vertex has its own
 * colour; the whole triangle must take the colour of its LAST vertex (the
 * provoking vertex), whatever its winding. Double-buffered. */
#include <GL/glut.h>

static void triangle(float x0, float y0, float x1, float y1, float x2, float y2)
{
    glColor3f(1.0, 0.0, 0.0); glVertex2f(x0, y0);
    glColor3f(0.0, 1.0, 0.0); glVertex2f(x1, y1);
    glColor3f(0.0, 0.0, 1.0); glVertex2f(x2, y2);  /* provoking: blue */
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);

    glBegin(GL_TRIANGLES);
    triangle(-0.9, -0.9, -0.1, -0.9, -0.5, -0.1);   /* counter-clockwise */
    triangle(0.1, -0.1, 0.9, -0.9, 0.1, -0.9);      /* clockwise */
    glEnd();

    /* the last vertex of each triangle carries a different colour */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 1.0, 0.0); glVertex2f(-0.9, 0.1);
    glColor3f(0.0, 1.0, 1.0); glVertex2f(-0.1, 0.1);
    glColor3f(1.0, 0.0, 1.0); glVertex2f(-0.5, 0.9);

    glColor3f(0.2, 0.4, 0.6); glVertex2f(0.1, 0.1);
    glColor3f(0.6, 0.4, 0.2); glVertex2f(0.9, 0.5);
    glColor3f(0.9, 0.6, 0.3); glVertex2f(0.3, 0.9);
    /* overlapping the previous one, drawn on top */
    glColor3f(0.0, 0.0, 0.0); glVertex2f(0.2, 0.8);
    glColor3f(1.0, 1.0, 1.0); glVertex2f(0.5, 0.2);
    glColor3f(0.3, 0.8, 0.3); glVertex2f(0.8, 0.8);
    glEnd();

    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("flat triangles");
    glClearColor(0.1, 0.1, 0.1, 1.0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
