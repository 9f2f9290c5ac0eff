/* glut_exit_in_display: the display callback draws and calls exit(0) before it
 * returns, so nothing was presented and the frame is read from the window at
 * exit (the "press a key to quit" programs end the same way from a callback). */
#include <GL/glut.h>
#include <stdlib.h>

static void display(void)
{
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glRectf(-0.5, -0.5, 0.5, 0.5);
    glColor3f(0.0, 1.0, 0.0);
    glBegin(GL_LINES);
    glVertex2f(-0.9, -0.9); glVertex2f(0.9, 0.9);
    glEnd();
    glFlush();
    exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(128, 128);
    glutCreateWindow("exit in display");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
