/* core_triangle_strip: GL_TRIANGLE_STRIP, a zig-zag band smooth shaded in the
 * upper half and flat in the lower half (triangle i takes vertex i+2's
 * colour); strip triangles alternate winding, which must not matter. */
#include <GL/glut.h>

static void band(float y0)
{
    int i;
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 12; i++) {
        float x = -0.9 + i * 0.16;
        float y = y0 + ((i % 2) ? 0.55 : 0.0) + 0.03 * (i % 3);
        glColor3f((i % 3) == 0, (i % 3) == 1, (i % 3) == 2);
        if (i == 5) glColor3f(1.0, 1.0, 1.0);
        glVertex2f(x, y);
    }
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    band(0.25);
    glShadeModel(GL_FLAT);
    band(-0.8);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("triangle strip");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
