/* A GLUT program driven from the window system (tests/window.rs): it prints each input
 * callback it gets, one line each, and fills its window with the colour its keys and menu
 * chose. Escape ends it. Keys w, f, l and c warp the pointer to (10, 20), go full screen,
 * leave it, and set the crosshair cursor; with the argument "screen" it also prints passive
 * motion. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static float colour[3] = {1, 0, 0};
static const char *colour_name = "red";

static void set_colour(float r, float g, float b, const char *name) {
    colour[0] = r;
    colour[1] = g;
    colour[2] = b;
    colour_name = name;
    glutPostRedisplay();
}

static void display(void) {
    glClearColor(colour[0], colour[1], colour[2], 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
    printf("drew %s\n", colour_name);
    fflush(stdout);
}

static void reshape(int w, int h) {
    glViewport(0, 0, w, h);
    printf("reshape %d %d\n", w, h);
    fflush(stdout);
}

static void keyboard(unsigned char key, int x, int y) {
    printf("key %d %d %d modifiers %d\n", key, x, y, glutGetModifiers());
    fflush(stdout);
    if (key == 27) {
        printf("bye\n");
        exit(0);
    }
    if (key == 'g')
        set_colour(0, 1, 0, "green");
    if (key == 'w')
        glutWarpPointer(10, 20);
    if (key == 'f' || key == 'l') {
        if (key == 'f')
            glutFullScreen();
        else
            glutLeaveFullScreen();
        printf("full-screen %d\n", glutGet(GLUT_FULL_SCREEN));
    }
    if (key == 'c') {
        glutSetCursor(GLUT_CURSOR_CROSSHAIR);
        printf("cursor %d\n", glutGet(GLUT_WINDOW_CURSOR));
    }
    fflush(stdout);
}

static void keyboard_up(unsigned char key, int x, int y) {
    printf("key-up %d %d %d\n", key, x, y);
    fflush(stdout);
}

static void special(int key, int x, int y) {
    printf("special %d %d %d\n", key, x, y);
    fflush(stdout);
}

static void mouse(int button, int state, int x, int y) {
    printf("mouse %d %d %d %d\n", button, state, x, y);
    fflush(stdout);
}

static void motion(int x, int y) {
    printf("motion %d %d\n", x, y);
    fflush(stdout);
}

static void passive(int x, int y) {
    printf("passive %d %d\n", x, y);
    fflush(stdout);
}

static void menu(int value) {
    printf("menu %d\n", value);
    fflush(stdout);
    if (value == 3)
        set_colour(0, 0, 1, "blue");
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(200, 150);
    glutInitWindowPosition(0, 0);
    glutCreateWindow("glint window test");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutKeyboardUpFunc(keyboard_up);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    if (argc > 1 && !strcmp(argv[1], "screen"))
        glutPassiveMotionFunc(passive);
    glutCreateMenu(menu);
    glutAddMenuEntry("Red", 1);
    glutAddMenuEntry("Green", 2);
    glutAddMenuEntry("Blue", 3);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    glutMainLoop();
    return 0;
}
