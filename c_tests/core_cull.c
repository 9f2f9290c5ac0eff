/* core_cull: face culling. Each quadrant draws one counter-clockwise
 * (warm colours) and one clockwise (cool colours) triangle plus a line and
 * points, which are never culled:
 *   top left   glCullFace(GL_BACK)            -> only CCW triangle
 *   top right  glCullFace(GL_FRONT)           -> only CW triangle
 *   bottom left glCullFace(GL_FRONT_AND_BACK) -> no triangles, line and points
 *   bottom right glFrontFace(GL_CW), GL_BACK  -> only CW triangle */
#include <GL/glut.h>

static void both_windings(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.0, 0.0); glVertex2f(-0.9, -0.7);     /* CCW */
    glColor3f(1.0, 1.0, 0.0); glVertex2f(-0.1, -0.7);
    glColor3f(1.0, 0.5, 0.0); glVertex2f(-0.5, 0.8);

    glColor3f(0.0, 0.0, 1.0); glVertex2f(0.1, 0.8);       /* CW */
    glColor3f(0.0, 1.0, 1.0); glVertex2f(0.9, 0.8);
    glColor3f(0.0, 1.0, 0.0); glVertex2f(0.5, -0.7);
    glEnd();

    /* a strip: GL reverses every odd triangle's order, so the whole strip
     * has one winding (CCW here) and is culled as a unit */
    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(1.0, 0.0, 1.0); glVertex2f(-0.9, -0.8);
    glColor3f(1.0, 1.0, 1.0); glVertex2f(-0.9, -0.95);
    glColor3f(1.0, 0.0, 1.0); glVertex2f(-0.3, -0.8);
    glColor3f(1.0, 1.0, 1.0); glVertex2f(-0.3, -0.95);
    glEnd();

    glBegin(GL_LINES);
    glColor3f(1.0, 1.0, 1.0); glVertex2f(-0.9, 0.9);
    glColor3f(0.5, 0.5, 0.5); glVertex2f(0.9, 0.9);
    glEnd();
    glPointSize(3.0);
    glBegin(GL_POINTS);
    glColor3f(1.0, 1.0, 1.0);
    glVertex2f(0.0, 0.0);
    glVertex2f(0.5, -0.9);
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_CULL_FACE);

    glViewport(0, 128, 128, 128);
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
    both_windings();

    glViewport(128, 128, 128, 128);
    glCullFace(GL_FRONT);
    both_windings();

    glViewport(0, 0, 128, 128);
    glCullFace(GL_FRONT_AND_BACK);
    both_windings();

    glViewport(128, 0, 128, 128);
    glFrontFace(GL_CW);
    glCullFace(GL_BACK);
    both_windings();

    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("cull");
    glClearColor(0.2, 0.2, 0.2, 1.0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
