/* lit_spot: four spotlights pointing down at a finely tessellated floor, one
 * per quadrant, with different GL_SPOT_CUTOFF (15, 30, 45, 60 degrees) and
 * GL_SPOT_EXPONENT (0, 2, 10, 50). Everything outside a cone, ambient
 * included, must be dark; the cone edge follows the vertex grid (lighting is
 * per vertex). A sphere under the widest spot shows the cutoff on a curved
 * surface. */
#include <GL/glut.h>

static void floor_grid(void)
{
    int i, j;
    const int n = 60;
    const float step = 6.0 / n;
    glNormal3f(0.0, 1.0, 0.0);
    for (i = 0; i < n; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= n; j++) {
            glVertex3f(-3.0 + j * step, 0.0, -3.0 + i * step);
            glVertex3f(-3.0 + j * step, 0.0, -3.0 + (i + 1) * step);
        }
        glEnd();
    }
}

static void spot(GLenum id, GLfloat x, GLfloat z, GLfloat cutoff, GLfloat exponent,
                 GLfloat r, GLfloat g, GLfloat b)
{
    GLfloat position[4], color[4];
    static const GLfloat down[] = { 0.0, -1.0, 0.0 };
    static const GLfloat ambient[] = { 0.2, 0.2, 0.2, 1.0 };
    position[0] = x; position[1] = 2.0; position[2] = z; position[3] = 1.0;
    color[0] = r; color[1] = g; color[2] = b; color[3] = 1.0;
    glLightfv(id, GL_POSITION, position);
    glLightfv(id, GL_SPOT_DIRECTION, down);
    glLightf(id, GL_SPOT_CUTOFF, cutoff);
    glLightf(id, GL_SPOT_EXPONENT, exponent);
    glLightfv(id, GL_DIFFUSE, color);
    glLightfv(id, GL_SPECULAR, color);
    glLightfv(id, GL_AMBIENT, ambient);    /* cut off outside the cone too */
    glEnable(id);
}

static void display(void)
{
    static const GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };
    static const GLfloat shininess[] = { 10.0 };
    static const GLfloat no_ambient[] = { 0.0, 0.0, 0.0, 1.0 };

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, no_ambient);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 5.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    spot(GL_LIGHT0, -1.5, -1.5, 15.0, 0.0, 1.0, 0.3, 0.3);
    spot(GL_LIGHT1, 1.5, -1.5, 30.0, 2.0, 0.3, 1.0, 0.3);
    spot(GL_LIGHT2, -1.5, 1.5, 45.0, 10.0, 0.3, 0.3, 1.0);
    spot(GL_LIGHT3, 1.5, 1.5, 60.0, 50.0, 1.0, 1.0, 0.5);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, white);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess);
    floor_grid();

    glPushMatrix();
    glTranslatef(1.5, 0.5, 1.5);
    glutSolidSphere(0.5, 32, 24);
    glPopMatrix();

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (GLfloat)w / (GLfloat)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("spot lights");
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
