/* lit_emission_ambient: the terms that need no light direction. A 4x3 grid
 * of spheres: columns vary GL_EMISSION (none, dim red, green, bright white
 * that saturates), rows vary the global GL_LIGHT_MODEL_AMBIENT (black,
 * default 0.2 grey, strong blue) with a material ambient different from
 * its diffuse. Light 0 is a weak side light with a red ambient term, so
 * light ambient, global ambient and emission all add up. */
#include <GL/glut.h>

static void display(void)
{
    static const GLfloat emissions[4][4] = {
        { 0.0, 0.0, 0.0, 1.0 }, { 0.3, 0.0, 0.0, 1.0 },
        { 0.0, 0.4, 0.1, 1.0 }, { 0.9, 0.9, 0.9, 1.0 } };
    static const GLfloat ambients[3][4] = {
        { 0.0, 0.0, 0.0, 1.0 }, { 0.2, 0.2, 0.2, 1.0 }, { 0.1, 0.2, 0.8, 1.0 } };
    static const GLfloat mat_ambient[] = { 1.0, 0.8, 0.3, 1.0 };
    static const GLfloat mat_diffuse[] = { 0.3, 0.5, 0.9, 1.0 };
    static const GLfloat light_ambient[] = { 0.2, 0.0, 0.0, 1.0 };
    static const GLfloat light_diffuse[] = { 0.6, 0.6, 0.6, 1.0 };
    static const GLfloat light_position[] = { -3.0, 2.0, 2.0, 0.0 };
    int row, col;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    gluLookAt(0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glMaterialfv(GL_FRONT, GL_AMBIENT, mat_ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
    for (row = 0; row < 3; row++) {
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambients[row]);
        for (col = 0; col < 4; col++) {
            glMaterialfv(GL_FRONT, GL_EMISSION, emissions[col]);
            glPushMatrix();
            glTranslatef(-3.3 + col * 2.2, 2.2 - row * 2.2, 0.0);
            glutSolidSphere(0.9, 24, 18);
            glPopMatrix();
        }
    }
    glutSwapBuffers();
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
    glutCreateWindow("emission and ambient");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
