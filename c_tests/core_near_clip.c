/* core_near_clip: clipping against the near plane under gluPerspective.
 * A checkered floor runs from behind the eye to far away, so the near plane
 * cuts through it; a smooth triangle has one vertex behind the eye (crossing
 * the eye plane z = 0), which only correct homogeneous clipping draws
 * properly; a wall pokes through the near plane at an angle. Depth tested. */
#include <GL/glut.h>

static void floor_grid(void)
{
    int i, j;
    glBegin(GL_QUADS);
    for (i = -6; i < 6; i++) {
        for (j = -12; j < 4; j++) {
            if ((i + j) & 1)
                glColor3f(0.9, 0.9, 0.9);
            else
                glColor3f(0.1, 0.3, 0.6);
            glVertex3f(i, -1.0, j);
            glVertex3f(i + 1, -1.0, j);
            glVertex3f(i + 1, -1.0, j + 1);
            glVertex3f(i, -1.0, j + 1);
        }
    }
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();

    floor_grid();

    /* a triangle with its apex behind the eye */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.0, 0.0); glVertex3f(0.2, -0.9, -4.0);
    glColor3f(0.0, 1.0, 0.0); glVertex3f(2.0, 1.2, -6.0);
    glColor3f(0.0, 0.0, 1.0); glVertex3f(0.8, 0.1, 1.0);
    glEnd();

    /* a wall at an angle that passes through the near plane on the left */
    glBegin(GL_QUADS);
    glColor3f(1.0, 1.0, 0.0); glVertex3f(-1.2, -1.0, 0.5);
    glColor3f(1.0, 0.0, 1.0); glVertex3f(-0.6, -1.0, -3.0);
    glColor3f(0.0, 1.0, 1.0); glVertex3f(-0.6, 1.0, -3.0);
    glColor3f(1.0, 1.0, 1.0); glVertex3f(-1.2, 1.0, 0.5);
    glEnd();

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (double)w / h, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("near clip");
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.3, 0.0, 0.3, 1.0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
