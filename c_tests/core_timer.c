/* core_timer: animation driven by glutTimerFunc instead of idle. Each timer
 * tick advances a step counter, posts a redisplay and re-arms the timer;
 * the picture depends only on the step count, so frame N is fixed. The
 * first frame is drawn with step 0: a smooth fan with one lit-up sector. */
#include <GL/glut.h>
#include <math.h>

#define SECTORS 12

static int step;

static void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < SECTORS; i++) {
        float a0 = 2.0 * M_PI * i / SECTORS, a1 = 2.0 * M_PI * (i + 1) / SECTORS;
        int lit = (i == step % SECTORS);
        glColor3f(0.2, 0.2, 0.2);
        glVertex2f(0.0, 0.0);
        glColor3f(lit ? 1.0 : 0.1, lit ? 0.9 : 0.3, lit ? 0.0 : 0.6);
        glVertex2f(0.9 * cos(a0), 0.9 * sin(a0));
        glVertex2f(0.9 * cos(a1), 0.9 * sin(a1));
    }
    glEnd();
    glutSwapBuffers();
}

static void tick(int value)
{
    step = value + 1;
    glutPostRedisplay();
    glutTimerFunc(40, tick, step);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(200, 200);
    glutCreateWindow("timer");
    glutDisplayFunc(display);
    glutTimerFunc(40, tick, 0);
    glutMainLoop();
    return 0;
}
