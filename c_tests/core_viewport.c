/* core_viewport: several glViewport calls in one frame (square, wide,
 * tall, offset, partly outside the window) drawing the same smooth scene,
 * and glDepthRange: two interpenetrating squares drawn with swapped depth
 * ranges so the one in front changes. */
#include <GL/glut.h>

static void scene(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.0, 0.0); glVertex2f(-1.0, -1.0);
    glColor3f(0.0, 1.0, 0.0); glVertex2f(1.0, -1.0);
    glColor3f(0.0, 0.0, 1.0); glVertex2f(0.0, 1.0);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glColor3f(1.0, 1.0, 1.0);
    glVertex2f(-0.99, -0.99); glVertex2f(0.99, -0.99);
    glVertex2f(0.99, 0.99); glVertex2f(-0.99, 0.99);
    glEnd();
}

static void square(float r, float g, float b, float x, float z)
{
    glColor3f(r, g, b);
    glBegin(GL_QUADS);
    glVertex3f(x - 0.6, -0.6, z); glVertex3f(x + 0.6, -0.6, z);
    glVertex3f(x + 0.6, 0.6, z);  glVertex3f(x - 0.6, 0.6, z);
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glViewport(0, 0, 100, 100);
    scene();
    glViewport(100, 0, 180, 60);
    scene();
    glViewport(280, 0, 40, 150);
    scene();
    glViewport(10, 110, 64, 64);
    scene();
    glViewport(-40, 180, 100, 100);   /* partly outside, bottom-left */
    scene();
    glViewport(290, 210, 80, 80);     /* partly outside, top-right */
    scene();

    /* depth range: the red square at z=0.5 normally lies behind the green
     * one at z=-0.5; mapping it into [0, 0.2] brings it in front */
    glEnable(GL_DEPTH_TEST);
    glViewport(90, 70, 180, 160);
    glDepthRange(0.0, 1.0);
    square(0.0, 0.8, 0.0, -0.3, -0.5);
    glDepthRange(0.0, 0.2);
    square(0.8, 0.0, 0.0, 0.3, 0.5);
    glDepthRange(0.6, 1.0);
    square(0.0, 0.0, 0.9, 0.0, -0.9);  /* behind both */
    glDepthRange(0.0, 1.0);
    glDisable(GL_DEPTH_TEST);

    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("viewports");
    glClearColor(0.25, 0.25, 0.25, 1.0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
