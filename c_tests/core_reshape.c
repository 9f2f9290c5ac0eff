/* core_reshape: the reshape callback sets the viewport and a gluPerspective
 * whose aspect follows the window, and the program asks for a different
 * window size with glutReshapeWindow right after creating the window, so the
 * first frame must be drawn at 320x200 with an undistorted (round) scene. */
#include <GL/glut.h>

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glColor3f(0.9, 0.6, 0.1);
    glutWireSphere(1.0, 20, 14);
    glPushMatrix();
    glTranslatef(2.3, 0.0, 0.0);
    glColor3f(0.2, 0.7, 1.0);
    glutSolidCube(1.0);
    glPopMatrix();
    glBegin(GL_LINE_LOOP);      /* a unit square: must look square */
    glColor3f(1.0, 1.0, 1.0);
    glVertex2f(-2.9, -0.7); glVertex2f(-1.5, -0.7);
    glVertex2f(-1.5, 0.7); glVertex2f(-2.9, 0.7);
    glEnd();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    if (h == 0)
        h = 1;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLfloat)w / (GLfloat)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("reshape");
    glutReshapeWindow(320, 200);
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
