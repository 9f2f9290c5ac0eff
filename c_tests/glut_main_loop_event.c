/* glut_main_loop_event: a program that runs its own loop on glutMainLoopEvent (text mode).
 * Each call is one iteration of freeglut's loop without idle: the input that came, the timers
 * due, then the redisplays asked for; the idle callback never runs. glut_main_loop_event.input
 * types 'a' (which sets a timer of 0 ms, whose callback posts a redisplay) before frame 2 and
 * 'q' (which ends the loop) before frame 3. */
#include <GL/freeglut.h>
#include <stdio.h>

static int frames, done;

static void display(void)
{
    frames++;
    printf("display %d\n", frames);
    glClearColor(0.0f, 0.2f * frames, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

static void timer(int value)
{
    printf("timer %d\n", value);
    glutPostRedisplay();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    printf("key %c\n", key);
    if (key == 'q')
        done = 1;
    else
        glutTimerFunc(0, timer, key);
}

static void idle(void)
{
    printf("idle, which glutMainLoopEvent never runs\n");
}

int main(int argc, char **argv)
{
    int calls = 0;
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(64, 48);
    glutCreateWindow("glut_main_loop_event");
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutIdleFunc(idle);
    glutTimerFunc(0, timer, 1);
    while (!done && calls < 50) {
        calls++;
        printf("call %d\n", calls);
        glutMainLoopEvent();
    }
    printf("left after %d calls and %d frames\n", calls, frames);
    fflush(stdout);
    return 0;
}
