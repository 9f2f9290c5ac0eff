/* core_quad_strip: GL_QUAD_STRIP, smooth in the upper half (a wavy ribbon
 * with colours changing along it) and flat in the lower half, where each quad
 * must take the colour of vertex 2i+4 (the last of its four vertices). */
#include <GL/glut.h>
#include <math.h>

static void ribbon(float y0, float height)
{
    int i;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 8; i++) {
        float x = -0.9 + i * 0.225;
        float wave = 0.08 * sin(i * 1.3);
        glColor3f(i / 8.0, 0.2, 1.0 - i / 8.0);
        glVertex2f(x, y0 + wave);
        glColor3f((i % 2) ? 1.0 : 0.0, 1.0 - i / 8.0, (i % 3) / 2.0);
        glVertex2f(x + 0.05 * (i % 2), y0 + height + wave);
    }
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    ribbon(0.2, 0.6);
    glShadeModel(GL_FLAT);
    ribbon(-0.85, 0.6);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(-1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("quad strip");
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
