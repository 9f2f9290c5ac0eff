/* lit_local_viewer: GL_LIGHT_MODEL_LOCAL_VIEWER off (left) and on (right).
 * A wide-angle view of shiny spheres in a row and a tessellated floor under a
 * directional light: with an infinite viewer every vertex uses the eye
 * direction (0,0,1) for the half vector, with a local viewer the true
 * direction to the eye, so highlights move on the spheres at the sides and
 * across the floor. */
#include <GL/glut.h>

static void floor_grid(void)
{
    int i, j;
    glNormal3f(0.0, 1.0, 0.0);
    for (i = 0; i < 30; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 30; j++) {
            glVertex3f(-3.0 + j * 0.2, -1.0, -3.0 + i * 0.2);
            glVertex3f(-3.0 + j * 0.2, -1.0, -3.0 + (i + 1) * 0.2);
        }
        glEnd();
    }
}

static void view(int x, GLint local)
{
    static const GLfloat direction[] = { 0.3, 0.6, -1.0, 0.0 };
    static const GLfloat fill_direction[] = { -1.0, 0.5, 1.0, 0.0 };
    static const GLfloat fill_diffuse[] = { 0.5, 0.5, 0.5, 1.0 };
    static const GLfloat floor_color[] = { 0.3, 0.3, 0.35, 1.0 };
    static const GLfloat sphere_color[] = { 0.8, 0.2, 0.2, 1.0 };
    static const GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };
    int i;

    glViewport(x, 0, 200, 200);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.5, 3.0, 0.0, -0.5, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, direction);
    glLightfv(GL_LIGHT1, GL_POSITION, fill_direction);  /* diffuse only */
    glLightfv(GL_LIGHT1, GL_DIFFUSE, fill_diffuse);

    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_color);
    floor_grid();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, sphere_color);
    for (i = -2; i <= 2; i++) {
        glPushMatrix();
        glTranslatef(i * 0.8, -0.6, -0.2 * (i * i) - 0.3);
        glutSolidSphere(0.38, 32, 24);
        glPopMatrix();
    }
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(80.0, 1.0, 0.5, 20.0);
    view(0, GL_FALSE);
    view(200, GL_TRUE);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 200);
    glutCreateWindow("local viewer");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
