/* Shared by the lit_attenuation_*.c programs: a positional light just above a long tessellated
 * floor with a row of spheres receding from it, in three views side by side that differ only in
 * the light's attenuation. Each program defines, before including this file, ATTENUATION_LEFT,
 * ATTENUATION_MIDDLE and ATTENUATION_RIGHT (each "k_c, k_l, k_q") and WINDOW_TITLE. */
#include <GL/glut.h>

static void floor_grid(void)
{
    int i, j;
    glNormal3f(0.0, 1.0, 0.0);
    for (i = 0; i < 40; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 16; j++) {
            glVertex3f(-2.0 + j * 0.25, -1.0, 2.0 - i * 0.25);
            glVertex3f(-2.0 + j * 0.25, -1.0, 2.0 - (i + 1) * 0.25);
        }
        glEnd();
    }
}

static void view(int index, GLfloat constant, GLfloat linear, GLfloat quadratic)
{
    static const GLfloat position[] = { 0.0, 0.0, 1.5, 1.0 };
    static const GLfloat ambient[] = { 0.1, 0.1, 0.1, 1.0 };
    static const GLfloat floor_color[] = { 0.6, 0.6, 0.6, 1.0 };
    static const GLfloat sphere_color[] = { 0.3, 0.7, 1.0, 1.0 };
    static const GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };
    int i;

    glViewport(index * 160, 0, 160, 200);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.0, 4.0, 0.0, -0.5, -2.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, constant);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, linear);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, quadratic);

    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_color);
    floor_grid();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, sphere_color);
    for (i = 0; i < 5; i++) {
        glPushMatrix();
        glTranslatef((i % 2) ? 0.8 : -0.8, -0.6, 1.0 - i * 1.9);
        glutSolidSphere(0.4, 24, 16);
        glPopMatrix();
    }
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 160.0 / 200.0, 1.0, 20.0);
    view(0, ATTENUATION_LEFT);
    view(1, ATTENUATION_MIDDLE);
    view(2, ATTENUATION_RIGHT);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 200);
    glutCreateWindow(WINDOW_TITLE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
