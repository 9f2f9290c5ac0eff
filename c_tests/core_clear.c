/* core_clear: glClearColor with values whose 8-bit conversion is a rounding
 * tie or near one (0.3 -> 76.5 before rounding, 0.5 -> 127.5), glColorMask
 * applied to a second clear (only red and blue change) and to drawing (only
 * green written), and glClearDepth(0.5): a tilted square spanning the whole
 * depth range shows only where it is nearer than 0.5. */
#include <GL/glut.h>

static void display(void)
{
    glClearColor(0.3, 0.5, 0.7, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);

    /* second clear with red and blue only: green stays 0.5 */
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glClearColor(0.1, 0.9, 0.5 / 255.0 + 0.2, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    /* a square from depth 0 (left) to 1 (right): the left half survives */
    glBegin(GL_QUADS);
    glColor3f(1.0, 1.0, 0.0); glVertex3f(-0.9, 0.1, -1.0);
    glColor3f(1.0, 0.0, 0.0); glVertex3f(0.9, 0.1, 1.0);
    glColor3f(1.0, 0.0, 1.0); glVertex3f(0.9, 0.9, 1.0);
    glColor3f(1.0, 1.0, 1.0); glVertex3f(-0.9, 0.9, -1.0);
    glEnd();

    /* drawing through a colour mask: only green is written */
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 1.0, 1.0); glVertex3f(-0.8, -0.9, -0.5);
    glColor3f(1.0, 0.0, 1.0); glVertex3f(0.8, -0.9, -0.5);
    glColor3f(0.0, 0.3, 0.0); glVertex3f(0.0, -0.1, -0.5);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    glDisable(GL_DEPTH_TEST);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("clear");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
