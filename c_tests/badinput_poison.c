/* badinput_poison: an ordinary lit and unlit scene with poisoned primitives drawn between its
 * parts: NaN, infinite and 1e38 vertices, normals and colours, NaN and infinite matrices
 * (inside glPushMatrix/glPopMatrix), NaN light and material parameters (on a light that is
 * then switched off, a material that is then set back). GL leaves what a poisoned primitive
 * draws undefined; the rest of the frame must be drawn as it would have been, with no crash
 * and no hang. Compared with softpipe like every other program. */
#include <GL/glut.h>
#include <math.h>

static const GLfloat white[] = { 1, 1, 1, 1 };
static const GLfloat blue[] = { 0.2f, 0.4f, 0.9f, 1 };
static const GLfloat light_position[] = { -2, 3, 4, 1 };

static void material(const GLfloat *diffuse, const GLfloat *specular, GLfloat shininess)
{
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
}

static void clean_triangle(float x, float y)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(x - 0.4f, y - 0.3f, 0);
    glColor3f(0, 1, 0); glVertex3f(x + 0.4f, y - 0.3f, 0);
    glColor3f(0, 0, 1); glVertex3f(x, y + 0.4f, 0);
    glEnd();
}

static void poisoned_vertices(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0);
    glVertex3f(NAN, 0, 0); glVertex3f(0.5f, 0, 0); glVertex3f(0, 0.5f, 0);
    glVertex3f(INFINITY, 0, 0); glVertex3f(0.5f, 0.2f, 0); glVertex3f(0, 0.7f, 0);
    glVertex3f(-INFINITY, -INFINITY, 0); glVertex3f(0.5f, 0.4f, 0); glVertex3f(0.1f, 0.7f, 0);
    glVertex4f(0.2f, 0.2f, 0, NAN); glVertex3f(0.6f, 0.2f, 0); glVertex3f(0.2f, 0.6f, 0);
    glEnd();
    /* Beyond the 2^32 GL requires positions to reach: exactly, this triangle covers the whole
     * window, but f32 clipping cannot find its edges (glint draws a quadrant, softpipe
     * nothing). Drawn with colour and depth writes off: it must only not crash. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glBegin(GL_TRIANGLES);
    glVertex3f(1e38f, 1e38f, 0); glVertex3f(-1e38f, 1e38f, 0); glVertex3f(0, -1e38f, 0);
    glVertex3f(1e38f, 0, 0); glVertex3f(0.5f, 0, 0); glVertex3f(0, 0.5f, 0);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glBegin(GL_LINES);
    glVertex3f(NAN, NAN, 0); glVertex3f(0.3f, 0.3f, 0);
    glVertex3f(INFINITY, 0.1f, 0); glVertex3f(0.3f, 0.1f, 0);
    glEnd();
    glBegin(GL_POINTS);
    glVertex3f(NAN, 0, 0); glVertex3f(INFINITY, INFINITY, 0);
    glEnd();
}

static void poisoned_colours(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(NAN, 0.5f, 0.5f); glVertex3f(-0.9f, -0.9f, 0);
    glColor3f(INFINITY, -INFINITY, 1e38f); glVertex3f(-0.5f, -0.9f, 0);
    glColor4f(0.5f, NAN, 1, NAN); glVertex3f(-0.7f, -0.5f, 0);
    glEnd();
}

static void poisoned_matrices(void)
{
    static const GLfloat nan_matrix[16] = { NAN, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    static const GLfloat inf_matrix[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, INFINITY, 0, 0, 1 };
    glPushMatrix();
    glMultMatrixf(nan_matrix);
    clean_triangle(0.5f, -0.5f);
    glPopMatrix();
    glPushMatrix();
    glLoadMatrixf(inf_matrix);
    clean_triangle(0.5f, -0.5f);
    glPopMatrix();
    glPushMatrix();
    glScalef(1e38f, 1e38f, 1e38f);
    glScalef(1e38f, 1e38f, 1e38f);
    clean_triangle(0.5f, -0.5f);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glRotatef(NAN, 0, 0, 1);
    clean_triangle(0.5f, -0.5f);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
}

static void poisoned_lighting(void)
{
    static const GLfloat nan4[] = { NAN, NAN, NAN, NAN };
    static const GLfloat inf4[] = { INFINITY, -INFINITY, INFINITY, 1 };
    glEnable(GL_LIGHTING);
    /* a poisoned second light, on for one sphere only */
    glLightfv(GL_LIGHT1, GL_POSITION, nan4);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, inf4);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, NAN);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, NAN);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, INFINITY);
    glEnable(GL_LIGHT1);
    glPushMatrix();
    glTranslatef(-0.5f, 0.55f, 0);
    glutSolidSphere(0.2, 16, 12);
    glPopMatrix();
    glDisable(GL_LIGHT1);
    /* poisoned materials and normals, then the material set back */
    material(nan4, inf4, NAN);
    glMaterialf(GL_FRONT, GL_SHININESS, 1e38f);
    glBegin(GL_TRIANGLES);
    glNormal3f(NAN, 0, 1); glVertex3f(0.1f, 0.1f, 0);
    glNormal3f(INFINITY, 0, 1); glVertex3f(0.3f, 0.1f, 0);
    glNormal3f(1e38f, 1e38f, 1e38f); glVertex3f(0.2f, 0.3f, 0);
    glEnd();
    material(blue, white, 40);
    glNormal3f(0, 0, 1);
    glDisable(GL_LIGHTING);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    clean_triangle(-0.5f, -0.5f);
    poisoned_vertices();
    poisoned_colours();
    clean_triangle(0.5f, 0.5f);
    poisoned_matrices();
    clean_triangle(0.5f, -0.5f);
    poisoned_lighting();
    glEnable(GL_LIGHTING);
    glPushMatrix();
    glTranslatef(-0.5f, 0.1f, 0);
    glutSolidSphere(0.3, 24, 16);
    glPopMatrix();
    glDisable(GL_LIGHTING);
    glColor3f(1, 1, 1);
    glRectf(0.8f, 0.8f, 0.95f, 0.95f);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(200, 200);
    glutCreateWindow("bad input: poisoned values");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    material(blue, white, 40);
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
