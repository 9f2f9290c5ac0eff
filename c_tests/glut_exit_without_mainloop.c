/* glut_exit_without_mainloop: a program that draws straight after creating its
 * window and returns from main without ever entering glutMainLoop, as quick
 * "does GL work" programs do. The frame written is what the window holds when
 * the program ends; on the OSMesa backend it is read before Mesa's own exit
 * handlers tear its screen down. */
#include <GL/glut.h>

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(160, 120);
    glutCreateWindow("exit without main loop");

    glClearColor(0.2, 0.3, 0.4, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.8, 0.0); glVertex2f(-0.8, -0.7);
    glColor3f(0.0, 0.8, 1.0); glVertex2f(0.8, -0.6);
    glColor3f(1.0, 0.0, 0.5); glVertex2f(0.0, 0.8);
    glEnd();
    glFlush();
    return 0;
}
