/* core_depth: the depth buffer. Top left: two smooth triangles that
 * interpenetrate under GL_LESS, so the intersection line shows. The other
 * quadrants change glDepthFunc (GL_GREATER against a tilted wall, GL_LEQUAL and
 * GL_EQUAL on coplanar redraws, GL_ALWAYS, GL_NEVER, GL_NOTEQUAL) and
 * glDepthMask(GL_FALSE). The projection is the identity, so z is NDC depth. */
#include <GL/glut.h>

static void interpenetrating(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.0, 0.0); glVertex3f(-0.9, -0.8, -0.9);
    glColor3f(1.0, 1.0, 0.0); glVertex3f(0.9, -0.6, 0.9);
    glColor3f(1.0, 0.5, 0.0); glVertex3f(0.0, 0.9, 0.0);

    glColor3f(0.0, 0.0, 1.0); glVertex3f(-0.9, 0.6, 0.8);
    glColor3f(0.0, 1.0, 1.0); glVertex3f(0.9, 0.8, -0.8);
    glColor3f(0.0, 1.0, 0.0); glVertex3f(0.0, -0.9, 0.1);
    glEnd();
}

static void tilted_wall(float r, float g, float b)
{
    glBegin(GL_QUADS);
    glColor3f(r, g, b);
    glVertex3f(-1.0, -1.0, -0.8);
    glVertex3f(1.0, -1.0, 0.8);
    glVertex3f(1.0, 1.0, 0.8);
    glVertex3f(-1.0, 1.0, -0.8);
    glEnd();
}

static void flat_square(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    /* top left: GL_LESS */
    glViewport(0, 128, 128, 128);
    glDepthFunc(GL_LESS);
    interpenetrating();

    /* top right: a wall written with GL_ALWAYS, then triangles with GL_GREATER
     * appear only where they are BEHIND the wall */
    glViewport(128, 128, 128, 128);
    glDepthFunc(GL_ALWAYS);
    tilted_wall(0.3, 0.3, 0.3);
    glDepthFunc(GL_GREATER);
    interpenetrating();

    /* bottom left: coplanar redraws. LEQUAL lets the second draw win,
     * LESS keeps the first, EQUAL passes on the exact same depth. */
    glViewport(0, 0, 128, 128);
    glDepthFunc(GL_LESS);
    glColor3f(0.8, 0.0, 0.0);
    flat_square(-0.9, -0.9, 0.9, 0.9, 0.25);
    glDepthFunc(GL_LEQUAL);
    glColor3f(0.0, 0.8, 0.0);
    flat_square(-0.9, 0.1, -0.1, 0.9, 0.25);
    glDepthFunc(GL_LESS);
    glColor3f(0.0, 0.0, 0.8);                /* rejected: same depth */
    flat_square(0.1, 0.1, 0.9, 0.9, 0.25);
    glDepthFunc(GL_EQUAL);
    glColor3f(1.0, 1.0, 0.0);
    flat_square(-0.9, -0.9, -0.1, -0.1, 0.25);
    glDepthFunc(GL_NEVER);
    glColor3f(1.0, 1.0, 1.0);                /* never drawn */
    flat_square(-0.5, -0.5, 0.5, 0.5, -0.9);
    glDepthFunc(GL_NOTEQUAL);
    glColor3f(0.0, 1.0, 1.0);                /* only outside the squares */
    flat_square(-1.0, -1.0, 1.0, -0.6, 0.25);

    /* bottom right: glDepthMask(GL_FALSE). The near square does not write
     * depth, so the far triangle drawn after it paints over it. */
    glViewport(128, 0, 128, 128);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_FALSE);
    glColor3f(1.0, 0.0, 1.0);
    flat_square(-0.8, -0.8, 0.4, 0.4, -0.5);
    glDepthMask(GL_TRUE);
    glColor3f(0.0, 0.6, 1.0);
    flat_square(-0.6, -0.6, 0.8, 0.0, 0.5);
    glColor3f(1.0, 0.6, 0.0);                /* hidden by the blue one */
    flat_square(0.0, -0.9, 0.9, 0.9, 0.7);

    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("depth");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
