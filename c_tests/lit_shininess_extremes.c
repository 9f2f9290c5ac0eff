/* lit_shininess_extremes: GL_SHININESS at its limits. Spheres (top) and a
 * tessellated floor patch (bottom) per column, shininess 0, 1, 5, 128.
 * With 0 the specular term is 1 wherever the face is lit at all
 * (0^0 = 1), so the whole lit side turns white, and stops sharply at the
 * terminator (no highlight on the unlit side); 128 gives a pinpoint. */
#include <GL/glut.h>

static void patch(void)
{
    int i, j;
    glNormal3f(0.0, 0.0, 1.0);
    for (i = 0; i < 10; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 10; j++) {
            glVertex3f(-0.8 + j * 0.16, -0.8 + (i + 1) * 0.16, 0.0);
            glVertex3f(-0.8 + j * 0.16, -0.8 + i * 0.16, 0.0);
        }
        glEnd();
    }
}

static void display(void)
{
    static const GLfloat shininess[4] = { 0.0, 1.0, 5.0, 128.0 };
    int col;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    for (col = 0; col < 4; col++) {
        glMaterialf(GL_FRONT, GL_SHININESS, shininess[col]);
        glPushMatrix();
        glTranslatef(-3.3 + col * 2.2, 1.1, 0.0);
        glutSolidSphere(0.95, 40, 30);
        glPopMatrix();
        glPushMatrix();
        glTranslatef(-3.3 + col * 2.2, -1.3, 0.0);
        glRotatef(-30.0, 1.0, 0.0, 0.0);
        patch();
        glPopMatrix();
    }
    glutSwapBuffers();
}

static void init(void)
{
    static const GLfloat position[] = { 2.0, 2.0, 3.0, 1.0 };
    static const GLfloat diffuse[] = { 0.6, 0.1, 0.3, 1.0 };
    static const GLfloat specular[] = { 0.8, 0.8, 0.6, 1.0 };
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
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
    glutInitWindowSize(320, 200);
    glutCreateWindow("shininess extremes");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
