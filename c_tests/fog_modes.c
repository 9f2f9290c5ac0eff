/* fog_modes: GL_LINEAR, GL_EXP and GL_EXP2 fog on three rows of lit spheres
 * receding from the eye under gluPerspective, with a fog colour, a smooth
 * unlit wall strip on the left of each row (flat-shaded in the EXP2 row: fog is still
 * interpolated), and fogged lines. */
#include <GL/glut.h>

static void row(GLenum mode, float y)
{
    int i;
    GLfloat fog_color[4] = { 0.6, 0.65, 0.7, 1.0 };
    glFogi(GL_FOG_MODE, mode);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogf(GL_FOG_DENSITY, mode == GL_EXP ? 0.12 : 0.09);
    glFogf(GL_FOG_START, 3.0);
    glFogf(GL_FOG_END, 18.0);
    glEnable(GL_LIGHTING);
    for (i = 0; i < 6; i++) {
        glPushMatrix();
        glTranslatef(-3.0 + 1.3f * i, y, -4.0 - 3.0f * i);
        glutSolidSphere(0.6, 24, 16);
        glPopMatrix();
    }
    glDisable(GL_LIGHTING);
    glShadeModel(mode == GL_EXP2 ? GL_FLAT : GL_SMOOTH);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 8; i++) {
        glColor3f(0.9, 0.4 + 0.06f * i, 0.2);
        glVertex3f(-4.5, y - 0.7f, -2.0 - 2.5f * i);
        glColor3f(0.3, 0.8, 0.1 * i);
        glVertex3f(-4.5, y + 0.7f, -2.0 - 2.5f * i);
    }
    glEnd();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_LINES);
    glColor3f(1.0, 1.0, 1.0);
    glVertex3f(-4.0, y + 0.8f, -2.0); glVertex3f(6.0, y + 0.8f, -25.0);
    glEnd();
}

static void display(void)
{
    GLfloat pos[4] = { 2.0, 5.0, 3.0, 1.0 };
    GLfloat diffuse[4] = { 0.9, 0.3, 0.2, 1.0 };
    GLfloat specular[4] = { 1.0, 1.0, 1.0, 1.0 };
    glClearColor(0.6, 0.65, 0.7, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1.0, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_FOG);
    row(GL_LINEAR, 2.2);
    row(GL_EXP, 0.0);
    row(GL_EXP2, -2.2);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("fog");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
