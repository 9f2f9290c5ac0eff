/* lit_separate_specular: GL_LIGHT_MODEL_COLOR_CONTROL. Left:
 * GL_SINGLE_COLOR (default): diffuse + specular are summed and clamped per
 * vertex, then interpolated. Right: GL_SEPARATE_SPECULAR_COLOR: the specular
 * part goes into a secondary colour, interpolated separately and added per
 * pixel. With no texture the two differ only where the per-vertex sum
 * saturated, which these bright, coarsely tessellated spheres and the large
 * floor quads (few vertices, big highlight) make visible. */
#include <GL/glut.h>

#ifndef GL_LIGHT_MODEL_COLOR_CONTROL
#define GL_LIGHT_MODEL_COLOR_CONTROL 0x81F8
#endif
#ifndef GL_SINGLE_COLOR
#define GL_SINGLE_COLOR 0x81F9
#endif
#ifndef GL_SEPARATE_SPECULAR_COLOR
#define GL_SEPARATE_SPECULAR_COLOR 0x81FA
#endif

static void floor_quads(void)
{
    int i, j;
    glNormal3f(0.0, 1.0, 0.0);
    glBegin(GL_QUADS);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            float x = -1.5 + j, z = -1.5 + i;
            glVertex3f(x, -1.0, z + 1.0);
            glVertex3f(x + 1.0, -1.0, z + 1.0);
            glVertex3f(x + 1.0, -1.0, z);
            glVertex3f(x, -1.0, z);
        }
    glEnd();
}

static void view(int x, GLint control)
{
    static const GLfloat position[] = { 0.5, 2.0, 2.0, 1.0 };
    static const GLfloat sphere_color[] = { 0.9, 0.5, 0.1, 1.0 };
    static const GLfloat floor_color[] = { 0.2, 0.4, 0.8, 1.0 };

    glViewport(x, 0, 200, 200);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, control);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.2, 3.5, 0.0, -0.3, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_color);
    floor_quads();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, sphere_color);
    glPushMatrix();
    glTranslatef(-0.6, -0.3, 0.0);
    glutSolidSphere(0.6, 10, 8);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.8, -0.5, 0.3);
    glutSolidSphere(0.45, 24, 16);
    glPopMatrix();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 20.0);
    view(0, GL_SINGLE_COLOR);
    view(200, GL_SEPARATE_SPECULAR_COLOR);
    glutSwapBuffers();
}

static void init(void)
{
    static const GLfloat specular[] = { 0.9, 0.9, 0.9, 1.0 };
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 8.0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 200);
    glutCreateWindow("separate specular");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
