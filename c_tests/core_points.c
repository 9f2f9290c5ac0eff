/* core_points: GL_POINTS at glPointSize 1 to 6, each size on a row of points
 * placed on pixel centres, on pixel corners and in between, with a different
 * colour per point (points are never interpolated). */
#include <GL/glut.h>

static void display(void)
{
    int size, i;
    glClear(GL_COLOR_BUFFER_BIT);
    for (size = 1; size <= 6; size++) {
        float y = 15.0 + (size - 1) * 22.0;
        glPointSize((float)size);
        glBegin(GL_POINTS);
        for (i = 0; i < 12; i++) {
            /* offsets cycle 0.5 (centre), 0.0 (corner), 0.25, 0.75 */
            float frac = (i % 4 == 0) ? 0.5 : (i % 4 == 1) ? 0.0 : (i % 4 == 2) ? 0.25 : 0.75;
            glColor3f(i / 11.0, size / 6.0, 1.0 - i / 11.0);
            glVertex2f(10.0 + i * 20.0 + frac, y + frac);
        }
        glEnd();
    }
    /* a dense dotted diagonal of size-1 points */
    glPointSize(1.0);
    glBegin(GL_POINTS);
    for (i = 0; i < 100; i++) {
        glColor3f(1.0, 1.0, (i % 2) ? 1.0 : 0.0);
        glVertex2f(20.0 + i * 2.1, 145.0 + i * 1.05);
    }
    glEnd();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, w, 0.0, h);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("points");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
