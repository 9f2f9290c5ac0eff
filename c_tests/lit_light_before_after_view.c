/* lit_light_before_after_view: light positions are transformed by the
 * modelview matrix current when glLightfv is called. The camera looks at the
 * scene from an oblique position. Left: the light (a positional light at
 * (0,0,1) and a spotlight) is set BEFORE gluLookAt, under the identity, so
 * it sits at the eye, like a head lamp. Right: the same values set AFTER
 * gluLookAt, so they are fixed in the world. The floor and spheres are the
 * same in both; only where the light lands differs. */
#include <GL/glut.h>

static void floor_grid(void)
{
    int i, j;
    glNormal3f(0.0, 1.0, 0.0);
    for (i = 0; i < 24; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 24; j++) {
            glVertex3f(-3.0 + j * 0.25, -1.0, -3.0 + i * 0.25);
            glVertex3f(-3.0 + j * 0.25, -1.0, -3.0 + (i + 1) * 0.25);
        }
        glEnd();
    }
}

static void set_lights(void)
{
    static const GLfloat lamp_position[] = { 0.0, 0.0, 1.0, 1.0 };
    static const GLfloat spot_position[] = { 1.0, 1.0, 0.0, 1.0 };
    static const GLfloat spot_direction[] = { -0.5, -1.0, -1.0 };
    glLightfv(GL_LIGHT0, GL_POSITION, lamp_position);
    glLightfv(GL_LIGHT1, GL_POSITION, spot_position);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, spot_direction);
}

static void scene(void)
{
    static const GLfloat floor_color[] = { 0.7, 0.7, 0.7, 1.0 };
    static const GLfloat sphere_color[] = { 0.3, 0.9, 0.4, 1.0 };
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_color);
    floor_grid();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, sphere_color);
    glPushMatrix();
    glTranslatef(-0.8, -0.4, 0.5);
    glutSolidSphere(0.6, 32, 24);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.0, -0.5, -1.0);
    glutSolidSphere(0.5, 32, 24);
    glPopMatrix();
}

static void look(void)
{
    gluLookAt(3.0, 2.5, 3.5, 0.0, -0.5, 0.0, 0.0, 1.0, 0.0);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);

    glViewport(0, 0, 200, 200);
    glLoadIdentity();
    set_lights();            /* before the view: moves with the eye */
    look();
    scene();

    glViewport(200, 0, 200, 200);
    glLoadIdentity();
    look();
    set_lights();            /* after the view: fixed in the world */
    scene();

    glutSwapBuffers();
}

static void init(void)
{
    static const GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };
    static const GLfloat warm[] = { 1.0, 0.7, 0.3, 1.0 };
    static const GLfloat half[] = { 0.6, 0.6, 0.6, 1.0 };
    glLightfv(GL_LIGHT0, GL_DIFFUSE, half);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT1, GL_SPECULAR, warm);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 35.0);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 4.0);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 200);
    glutCreateWindow("light before and after the view");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
