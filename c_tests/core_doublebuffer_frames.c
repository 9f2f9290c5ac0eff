/* core_doublebuffer_frames: the classic animation loop. glutIdleFunc bumps a
 * frame counter and calls glutPostRedisplay; display draws a rotating,
 * depth-tested pair of squares whose angle and colour depend only on the
 * counter (never on time), then swaps. The image after N frames is fixed:
 * frame 1 is drawn with counter 0. */
#include <stdlib.h>
#include <GL/glut.h>

static int frame;

static void display(void)
{
    float t = frame * 7.0;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glPushMatrix();
    glRotatef(t + 20.0, 0.0, 0.0, 1.0);
    glBegin(GL_QUADS);
    glColor3f(1.0, 0.0, 0.0); glVertex3f(-0.6, -0.6, 0.2);
    glColor3f(1.0, 1.0, 0.0); glVertex3f(0.6, -0.6, 0.2);
    glColor3f(0.0, 1.0, 0.0); glVertex3f(0.6, 0.6, -0.2);
    glColor3f(0.0, (frame % 10) / 9.0, 1.0); glVertex3f(-0.6, 0.6, -0.2);
    glEnd();
    glPopMatrix();

    glRotatef(-2.0 * t, 0.0, 0.0, 1.0);
    glColor3f(1.0, 1.0, 1.0);
    glRectf(-0.1, -0.9, 0.1, 0.9);

    glutSwapBuffers();
}

static void idle(void)
{
    frame++;
    glutPostRedisplay();
}

static void keyboard(unsigned char key, int x, int y)
{
    if (key == 27 || key == 'q')
        exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("double buffer frames");
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutIdleFunc(idle);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
