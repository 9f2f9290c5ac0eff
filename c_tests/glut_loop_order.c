/* glut_loop_order: the order of freeglut's main loop (text mode). Each iteration delivers the
 * input, then fires the timers due, then redisplays, then runs idle; a timer set with delay 0
 * by a timer waits for the next iteration. glutLeaveMainLoop from idle still lets the next
 * iteration's redisplay run before glutMainLoop returns (freeglut checks after the events).
 *
 * display 1 sets a timer of 0 ms and posts a redisplay: the timer fires first. It sets
 * another (display waits for no timer), which posts the third redisplay; display 3 sets idle
 * and posts once more; idle runs in that same iteration, leaves the loop, and display 4 still
 * comes. The same trace is printed by the program built against freeglut (tests/window.rs). */
#include <GL/freeglut.h>
#include <stdio.h>

static int frames;

static void idle(void);

static void timer(int value)
{
    printf("timer %d\n", value);
    if (value == 1)
        glutTimerFunc(0, timer, 2);
}

static void display(void)
{
    frames++;
    printf("display %d\n", frames);
    glClearColor(0.1f * frames, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
    if (frames == 1) {
        glutTimerFunc(0, timer, 1);
        glutPostRedisplay();
    } else if (frames == 2) {
        glutIdleFunc(idle);
        glutPostRedisplay();
    }
}

static void idle(void)
{
    printf("idle after display %d\n", frames);
    glutIdleFunc(NULL);
    glutLeaveMainLoop();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(64, 48);
    glutCreateWindow("glut_loop_order");
    glutDisplayFunc(display);
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    glutMainLoop();
    printf("main loop returned after display %d\n", frames);
    fflush(stdout);
    return 0;
}
