/* frag_scissor: the scissor test on drawing and on glClear. Several boxes
 * (one partly outside the window, one empty) cut a smooth triangle, wide
 * lines and big points; a scissored clear paints a sub-rectangle. */
#include <GL/glut.h>

static void scene(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.0, 0.0); glVertex2f(-0.9, -0.9);
    glColor3f(0.0, 1.0, 0.0); glVertex2f(0.9, -0.7);
    glColor3f(0.0, 0.0, 1.0); glVertex2f(0.0, 0.95);
    glEnd();
    glLineWidth(3.0);
    glBegin(GL_LINES);
    glColor3f(1.0, 1.0, 1.0); glVertex2f(-1.0, 0.3); glVertex2f(1.0, -0.2);
    glEnd();
    glPointSize(7.0);
    glBegin(GL_POINTS);
    glColor3f(1.0, 1.0, 0.0); glVertex2f(-0.5, 0.5); glVertex2f(0.5, 0.5); glVertex2f(0.0, -0.3);
    glEnd();
}

static void display(void)
{
    glClearColor(0.1, 0.1, 0.2, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(20, 30, 100, 90);
    glClearColor(0.3, 0.0, 0.3, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    scene();
    glScissor(150, 140, 200, 200);        /* partly outside the window */
    scene();
    glScissor(140, 10, 0, 50);            /* empty */
    scene();
    glScissor(130, 20, 40, 100);
    glPushMatrix();
    glRotatef(30.0, 0.0, 0.0, 1.0);
    scene();
    glPopMatrix();
    glDisable(GL_SCISSOR_TEST);
    glColor3f(0.5, 0.5, 0.5);
    glRectf(-1.0, 0.9, -0.8, 1.0);        /* not scissored */
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("scissor");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
