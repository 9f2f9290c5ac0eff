/* core_rect: glRectf, glRecti, glRectd, glRects and the vector forms
 * glRectfv/glRectiv, in a pixel-exact glOrtho, including rectangles with
 * swapped corners (which wind clockwise, and so are culled when back-face
 * culling is on, shown in the right half). */
#include <GL/glut.h>

static void rects(void)
{
    static const GLfloat a[2] = { 10.0, 150.0 }, b[2] = { 60.0, 200.0 };
    static const GLint c[2] = { 70, 150 }, d[2] = { 110, 230 };

    glColor3f(1.0, 0.0, 0.0);
    glRectf(10.5, 10.5, 60.5, 60.5);          /* edges on pixel centres */
    glColor3f(0.0, 1.0, 0.0);
    glRecti(70, 10, 110, 60);
    glColor3f(0.0, 0.0, 1.0);
    glRectd(10.25, 70.75, 60.75, 140.25);
    glColor3f(1.0, 1.0, 0.0);
    glRects(70, 70, 110, 140);
    glColor3f(1.0, 0.0, 1.0);
    glRectfv(a, b);
    glColor3f(0.0, 1.0, 1.0);
    glRectiv(c, d);
    /* both corners swapped: still counter-clockwise, never culled */
    glColor3f(1.0, 0.5, 0.0);
    glRectf(60.0, 240.0, 10.0, 210.0);
    /* only x or only y swapped: clockwise, culled on the right */
    glColor3f(0.5, 0.5, 1.0);
    glRecti(110, 238, 70, 250);
    glColor3f(1.0, 1.0, 1.0);
    glRectf(115.0, 250.0, 125.0, 150.0);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);

    glDisable(GL_CULL_FACE);
    glLoadIdentity();
    rects();

    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glTranslatef(128.0, 0.0, 0.0);
    rects();
    glDisable(GL_CULL_FACE);

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, w, 0.0, h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("rects");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
