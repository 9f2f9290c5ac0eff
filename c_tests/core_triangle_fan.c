/* core_triangle_fan: GL_TRIANGLE_FAN, a smooth shaded disc with a white centre
 * (left) and a flat shaded fan (right) where fan triangle i takes the colour
 * of vertex i+2; the first vertex (centre) never provokes. */
#include <GL/glut.h>
#include <math.h>

static void fan(float cx, float cy, float r, int n)
{
    int i;
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0, 1.0, 1.0);
    glVertex2f(cx, cy);
    for (i = 0; i <= n; i++) {
        float a = 2.0 * M_PI * i / n;
        glColor3f(0.5 + 0.5 * cos(a), 0.5 + 0.5 * sin(a), 0.5 - 0.5 * cos(a));
        glVertex2f(cx + r * cos(a), cy + r * 0.8 * sin(a));
    }
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    fan(-0.45, 0.0, 0.5, 16);
    glShadeModel(GL_FLAT);
    fan(0.5, 0.0, 0.45, 7);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(320, 240);
    glutCreateWindow("triangle fan");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
