/* glut_input_trace: every input callback GLUT has, driven by glut_input_trace.input, printing
 * each call with its arguments, the window it runs in and glutGetModifiers (text mode: the
 * trace under glint must equal the trace under OSMesa, and glut_input_trace.expected).
 *
 * A 200x150 top window with a 60x50 subwindow at (120, 80). Keyboard, key-up, special and
 * special-up keys with modifiers; mouse buttons (the wheel as buttons 3 and 4 in the top
 * window, glutMouseWheelFunc in the subwindow); motion while a button is held (the window it
 * was pressed in keeps the events) and passive motion; entry as the pointer crosses into the
 * subwindow; reshape from the script; timers firing in time order (and same-time ones in the
 * order set); glutIgnoreKeyRepeat; a menu with a submenu on the right button, changed,
 * shortened and counted with glutGet(GLUT_MENU_NUM_ITEMS), with the menu status callback;
 * glutDetachMenu; and the window system's close button with GLUT_ACTION_GLUTMAINLOOP_RETURNS. */
#include <GL/freeglut.h>
#include <stdio.h>

static int top, sub, main_menu, colour_menu;
static int frames;

static const char *window_name(void)
{
    int w = glutGetWindow();
    return w == top ? "top" : w == sub ? "sub" : "none";
}

static void say(const char *what)
{
    printf("%-6s %-4s %s\n", "", window_name(), what);
}

static void keyboard(unsigned char key, int x, int y)
{
    printf("key    %-4s %d at %d,%d mods %d\n", window_name(), key, x, y, glutGetModifiers());
    if (key == 'r')
        glutIgnoreKeyRepeat(1);
    if (key == 'd')
        glutDetachMenu(GLUT_RIGHT_BUTTON);
    glutPostRedisplay();
}

static void keyboard_up(unsigned char key, int x, int y)
{
    printf("keyup  %-4s %d at %d,%d mods %d\n", window_name(), key, x, y, glutGetModifiers());
}

static void special(int key, int x, int y)
{
    printf("spec   %-4s %d at %d,%d mods %d\n", window_name(), key, x, y, glutGetModifiers());
}

static void special_up(int key, int x, int y)
{
    printf("specup %-4s %d at %d,%d mods %d\n", window_name(), key, x, y, glutGetModifiers());
}

static void mouse(int button, int state, int x, int y)
{
    printf("mouse  %-4s button %d %s at %d,%d mods %d\n", window_name(), button, state == GLUT_DOWN ? "down" : "up", x, y,
           glutGetModifiers());
}

static void wheel(int wheel_number, int direction, int x, int y)
{
    printf("wheel  %-4s %d dir %d at %d,%d\n", window_name(), wheel_number, direction, x, y);
}

static void motion(int x, int y)
{
    printf("motion %-4s %d,%d\n", window_name(), x, y);
}

static void passive(int x, int y)
{
    printf("pass   %-4s %d,%d\n", window_name(), x, y);
}

static void entry(int state)
{
    printf("entry  %-4s %s\n", window_name(), state == GLUT_ENTERED ? "entered" : "left");
}

static void visibility(int state)
{
    printf("visib  %-4s %d\n", window_name(), state);
}

static void reshape(int w, int h)
{
    printf("reshap %-4s %dx%d\n", window_name(), w, h);
    glViewport(0, 0, w, h);
}

static void display(void)
{
    frames++;
    printf("displ  %-4s frame %d size %dx%d\n", window_name(), frames, glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

static void display_sub(void)
{
    printf("displ  %-4s\n", window_name());
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

static void timer(int value)
{
    printf("timer  %-4s %d at %d ms\n", window_name(), value, glutGet(GLUT_ELAPSED_TIME));
}

static void choose(int value)
{
    printf("menu   %-4s value %d, current menu %s\n", window_name(), value,
           glutGetMenu() == main_menu ? "main" : glutGetMenu() == colour_menu ? "colour" : "other");
    if (value == 2) {
        /* Change the menu after a choice: entry 1 becomes 'Red' (value 5), entry 2 goes. */
        glutSetMenu(main_menu);
        glutChangeToMenuEntry(1, "Red", 5);
        glutRemoveMenuItem(2);
        printf("menu   items now %d\n", glutGet(GLUT_MENU_NUM_ITEMS));
    }
}

static void menu_status(int status, int x, int y)
{
    printf("mstat  %-4s %s at %d,%d\n", window_name(), status == GLUT_MENU_IN_USE ? "in use" : "not in use", x, y);
}

static void close_window(void)
{
    say("close");
}

static void set_input_callbacks(void)
{
    glutKeyboardFunc(keyboard);
    glutKeyboardUpFunc(keyboard_up);
    glutSpecialFunc(special);
    glutSpecialUpFunc(special_up);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutPassiveMotionFunc(passive);
    glutEntryFunc(entry);
    glutVisibilityFunc(visibility);
    glutReshapeFunc(reshape);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(200, 150);
    top = glutCreateWindow("glut_input_trace");
    set_input_callbacks();
    glutDisplayFunc(display);
    glutCloseFunc(close_window);
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);

    colour_menu = glutCreateMenu(choose);
    glutAddMenuEntry("Blue", 3);
    glutAddMenuEntry("Green", 4);
    main_menu = glutCreateMenu(choose);
    glutAddMenuEntry("Spin", 1);
    glutAddMenuEntry("Stop", 2);
    glutAddSubMenu("Colour", colour_menu);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    glutMenuStatusFunc(menu_status);
    printf("menus  main has %d items\n", glutGet(GLUT_MENU_NUM_ITEMS));

    sub = glutCreateSubWindow(top, 120, 80, 60, 50);
    set_input_callbacks();
    glutMouseWheelFunc(wheel);
    glutDisplayFunc(display_sub);
    printf("sub    parent %d, top has %d child\n", glutGet(GLUT_WINDOW_PARENT), 1);

    glutSetWindow(top);
    glutTimerFunc(30, timer, 2);
    glutTimerFunc(10, timer, 1);
    glutTimerFunc(30, timer, 3);
    glutGetModifiers();
    glutMainLoop();
    printf("main loop returned, window %d\n", glutGetWindow());
    return 0;
}
