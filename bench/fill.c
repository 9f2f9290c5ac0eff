/* fill: 1280x960, 20 near-full-screen quads with a colour per corner (GL_SMOOTH), drawn back
 * to front with the depth test on, so every quad passes it and every pixel is written 20 times:
 * a test of fill rate alone (80 triangles a frame). It redraws forever; glint's GLUT stops
 * after --frames frames. */
#include <GL/glut.h>

static int frame = 0;

static void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (i = 0; i < 20; i++) {
        float z = 0.9f - 0.09f * i;           /* back to front: each quad is nearer */
        float s = 0.97f - 0.002f * ((i + frame) % 7);
        float t = 0.05f * i;
        glBegin(GL_QUADS);
        glColor3f(1.0f - t, t, 0.5f);
        glVertex3f(-s, -s, z);
        glColor3f(t, 1.0f - t, 0.2f);
        glVertex3f(s, -s, z);
        glColor3f(0.3f, t, 1.0f - t);
        glVertex3f(s, s, z);
        glColor3f(0.9f, 0.9f - t, t);
        glVertex3f(-s, s, z);
        glEnd();
    }
    glutSwapBuffers();
    frame++;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(1280, 960);
    glutCreateWindow("fill");
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
