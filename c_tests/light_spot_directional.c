/* light_spot_directional: a directional light (w = 0) with a spot cutoff
 * other than 180 still has its spot factor, the same at every vertex, with
 * -P (the light's direction) as the vector from the light to the vertex.
 * Spheres under a directional light whose spot direction lies inside the
 * cone (with exponents 0, 2 and 20), on its edge and outside it (where even
 * the light's ambient is cut off); then a spot light of each kind with
 * GL_COLOR_MATERIAL and two-sided lighting, and a second light with
 * neither, which lights every sphere the same. */
#include <GL/glut.h>

static void sphere_at(float x, float y)
{
    glPushMatrix();
    glTranslatef(x, y, 0.0f);
    glutSolidSphere(0.28, 24, 16);
    glPopMatrix();
}

static void spot(float dx, float dy, float dz, float cutoff, float exponent)
{
    GLfloat dir[3] = {dx, dy, dz};
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent);
}

static void display(void)
{
    static const GLfloat pos0[4] = {0.3f, 0.5f, 0.8f, 0.0f};
    static const GLfloat pos1[4] = {-1.0f, 0.0f, 0.2f, 0.0f};
    static const GLfloat ambient[4] = {0.3f, 0.2f, 0.1f, 1.0f};
    static const GLfloat dim[4] = {0.2f, 0.2f, 0.5f, 1.0f};
    static const GLfloat grey[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glClearColor(0.05, 0.05, 0.1, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos0);
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, grey);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    /* Row 1: -P is (-0.3, -0.5, -0.8) (normalized by GL); a direction along it is inside. */
    spot(-0.3f, -0.5f, -0.8f, 180.0f, 0.0f); sphere_at(-0.7f, 0.7f);
    spot(-0.3f, -0.5f, -0.8f, 10.0f, 0.0f); sphere_at(0.0f, 0.7f);
    spot(-0.2f, -0.5f, -0.8f, 10.0f, 2.0f); sphere_at(0.7f, 0.7f);
    /* Row 2: more off the axis, a wider cone and a larger exponent; outside the cone. */
    spot(0.0f, -0.3f, -1.0f, 30.0f, 20.0f); sphere_at(-0.7f, 0.0f);
    spot(0.0f, 0.0f, -1.0f, 30.0f, 1.0f); sphere_at(0.0f, 0.0f);
    spot(1.0f, 0.0f, 0.0f, 45.0f, 0.0f); sphere_at(0.7f, 0.0f);
    /* Row 3: colour material (a path of its own), two-sided, and a second light. */
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.9f, 0.4f, 0.2f);
    spot(-0.25f, -0.5f, -0.8f, 25.0f, 4.0f); sphere_at(-0.7f, -0.7f);
    glDisable(GL_COLOR_MATERIAL);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    spot(-0.3f, -0.4f, -0.8f, 15.0f, 8.0f); sphere_at(0.0f, -0.7f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightfv(GL_LIGHT1, GL_POSITION, pos1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, dim);
    glEnable(GL_LIGHT1);
    spot(0.5f, 0.0f, -0.8f, 20.0f, 0.0f); sphere_at(0.7f, -0.7f);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("directional spot");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
