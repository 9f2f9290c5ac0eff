/* lit_rescale_normal: GL_RESCALE_NORMAL (GL 1.2) under uniform scaling. Top row
 * without it, middle row with GL_RESCALE_NORMAL, bottom row with GL_NORMALIZE.
 * Columns: glScalef(2), glScalef(0.5) and glScalef(1.5, 0.6, 1); a unit,
 * unscaled sphere on the right is the reference. Rescaling uses one factor
 * from the modelview, so it is exact for the uniform scales and not for the
 * non-uniform one (where it differs from GL_NORMALIZE). */
#include <GL/glut.h>

#ifndef GL_RESCALE_NORMAL
#define GL_RESCALE_NORMAL 0x803A
#endif

static void row(float y)
{
    glPushMatrix();
    glTranslatef(-3.0, y, 0.0);
    glScalef(2.0, 2.0, 2.0);
    glutSolidSphere(0.4, 32, 24);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-1.0, y, 0.0);
    glScalef(0.5, 0.5, 0.5);
    glutSolidSphere(1.6, 32, 24);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.0, y, 0.0);
    glScalef(1.5, 0.6, 1.0);
    glutSolidSphere(0.7, 32, 24);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(3.0, y, 0.0);
    glutSolidSphere(0.8, 32, 24);
    glPopMatrix();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 11.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    row(1.9);
    glEnable(GL_RESCALE_NORMAL);
    row(0.0);
    glDisable(GL_RESCALE_NORMAL);
    glEnable(GL_NORMALIZE);
    row(-1.9);
    glDisable(GL_NORMALIZE);
    glutSwapBuffers();
}

static void init(void)
{
    static const GLfloat position[] = { -2.0, 3.0, 4.0, 0.0 };
    static const GLfloat diffuse[] = { 0.2, 0.6, 0.9, 1.0 };
    static const GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLfloat)w / (GLfloat)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("rescale normal");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
