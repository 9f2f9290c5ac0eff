/* core_clip_sides: smooth triangles that cross the left, right, top, bottom
 * and far planes (and corners, where two planes clip the same triangle),
 * under a glFrustum perspective, with a large triangle that covers the
 * whole view and is clipped on all sides at once. */
#include <GL/glut.h>

static void tri(float ax, float ay, float az, float bx, float by, float bz,
                float cx, float cy, float cz)
{
    glColor3f(1.0, 0.0, 0.0); glVertex3f(ax, ay, az);
    glColor3f(0.0, 1.0, 0.0); glVertex3f(bx, by, bz);
    glColor3f(0.0, 0.0, 1.0); glVertex3f(cx, cy, cz);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glBegin(GL_TRIANGLES);
    /* behind everything: a huge triangle larger than the view volume */
    glColor3f(0.2, 0.2, 0.2); glVertex3f(-40.0, -30.0, -9.0);
    glColor3f(0.6, 0.6, 0.2); glVertex3f(40.0, -30.0, -9.0);
    glColor3f(0.2, 0.6, 0.6); glVertex3f(0.0, 40.0, -9.0);

    tri(-5.0, 0.5, -4.0, -1.0, -0.5, -4.0, -1.0, 1.0, -4.0);   /* left */
    tri(5.0, -0.5, -4.0, 1.0, 0.5, -4.0, 1.0, -1.0, -4.0);     /* right */
    tri(-0.5, 4.0, -4.0, 0.5, 1.0, -4.0, -0.2, 0.5, -4.0);     /* top */
    tri(0.5, -4.0, -4.0, -0.5, -1.0, -4.0, 0.2, -0.5, -4.0);   /* bottom */
    tri(3.0, 3.0, -4.0, 1.2, 0.4, -3.0, 0.4, 1.2, -3.0);       /* corner */
    /* through the far plane (far = 10): receding into the distance */
    tri(-0.8, -0.3, -3.0, 0.8, -0.3, -3.0, 0.0, 0.1, -30.0);
    glEnd();

    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("clip sides");
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
