/* Frames as a display shows them, for tests/glut_frames.rs. argv[1] picks the case:
 *   marker  64x48, double buffered, clear alpha 0: a left click draws a 4x4 white square with
 *           its top-left corner at the pointer (window pixels, top-left origin); key 'g' turns
 *           the background green; each event posts one redisplay.
 *   loop    one display callback that swaps in a loop until 200 ms of GLUT_ELAPSED_TIME have
 *           passed, the grey level going up 10 each swap, then exits.
 *   never   double buffered, draws red but never swaps.
 *   two     two top-level windows, red 40x30 and blue 20x10.
 *   single  single buffered: clears red, glFlush, then draws a blue square it never flushes.
 *   unflushed  single buffered: clears red and never flushes.
 *   size W H   a blue window of W x H.
 *   grow W H   a blue window of 64x48 reshaped to W x H before the main loop. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int marks[16][2], mark_count;
static int green;

static void pixel_ortho(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, h, 0, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void marker_display(void)
{
    int i;
    glClearColor(0.0f, green ? 0.5f : 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    for (i = 0; i < mark_count; i++)
        glRecti(marks[i][0], marks[i][1], marks[i][0] + 4, marks[i][1] + 4);
    glutSwapBuffers();
}

static void marker_mouse(int button, int state, int x, int y)
{
    if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN && mark_count < 16) {
        marks[mark_count][0] = x;
        marks[mark_count][1] = y;
        mark_count++;
        glutPostRedisplay();
    }
}

static void marker_keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == 'g') {
        green = 1;
        glutPostRedisplay();
    }
}

static void loop_display(void)
{
    int start = glutGet(GLUT_ELAPSED_TIME), level = 0;
    while (glutGet(GLUT_ELAPSED_TIME) - start < 200) {
        level += 10;
        glClearColor(level / 255.0f, level / 255.0f, level / 255.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glutSwapBuffers();
    }
    exit(0);
}

static void never_display(void)
{
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

static void single_display(void)
{
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
    glColor3f(0.0f, 0.0f, 1.0f);
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
}

static void red_display(void)
{
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

static void blue_display(void)
{
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

/* Draws its frame, then destroys its window: with GLUT_ACTION_CONTINUE_EXECUTION glutMainLoop
 * returns once the last window is gone, as freeglut's does. */
static void gone_display(void)
{
    blue_display();
    glutDestroyWindow(glutGetWindow());
}

int main(int argc, char **argv)
{
    const char *mode;
    glutInit(&argc, argv);
    mode = argc > 1 ? argv[1] : "marker";
    glutInitDisplayMode(strncmp(mode, "single", 6) && strcmp(mode, "unflushed") ? GLUT_DOUBLE | GLUT_RGBA : GLUT_SINGLE | GLUT_RGBA);
    if ((!strcmp(mode, "size") || !strcmp(mode, "grow")) && argc > 3) {
        int grow = !strcmp(mode, "grow");
        glutInitWindowSize(grow ? 64 : atoi(argv[2]), grow ? 48 : atoi(argv[3]));
        glutCreateWindow(mode);
        if (grow)
            glutReshapeWindow(atoi(argv[2]), atoi(argv[3]));
        glutDisplayFunc(blue_display);
        glutMainLoop();
        return 0;
    }
    if (!strcmp(mode, "gone")) {
        glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_CONTINUE_EXECUTION);
        glutInitWindowSize(20, 10);
        glutCreateWindow(mode);
        glutDisplayFunc(gone_display);
        glutMainLoop();
        printf("glutMainLoop returned\n");
        return 3;
    }
    if (!strcmp(mode, "two")) {
        glutInitWindowSize(40, 30);
        glutCreateWindow("red");
        glutDisplayFunc(red_display);
        glutInitWindowSize(20, 10);
        glutCreateWindow("blue");
        glutDisplayFunc(blue_display);
        glutMainLoop();
        return 0;
    }
    glutInitWindowSize(64, 48);
    glutCreateWindow(mode);
    if (!strcmp(mode, "loop")) {
        glutDisplayFunc(loop_display);
    } else if (!strcmp(mode, "never") || !strcmp(mode, "unflushed")) {
        glutDisplayFunc(never_display);
    } else if (!strcmp(mode, "single")) {
        glutDisplayFunc(single_display);
    } else {
        glutDisplayFunc(marker_display);
        glutReshapeFunc(pixel_ortho);
        glutMouseFunc(marker_mouse);
        glutKeyboardFunc(marker_keyboard);
    }
    glutMainLoop();
    return 0;
}
