/* glut_subwindows: a tutor in the style of Nate Robins' lightmaterial: a top window with grey
 * labels and three subwindows, each with a GL context of its own (its own clear colour,
 * lighting, projection and display list 1). The frame written is what a screen shows: the top
 * window with its subwindows on top (the last created over the others where they overlap).
 * glut_subwindows.input drags in the command subwindow, which changes the world subwindow's
 * shininess and light (glutPostWindowRedisplay), and hides the overlapping badge subwindow
 * with a key; a further subwindow nested in the screen subwindow shows nesting. */
#include <GL/glut.h>
#include <stdio.h>

static int top, world, screen, command, badge, nested;
static float shininess = 8.0f;
static float light_x = 1.0f;
static int drag_y, drag_x;

static void text(float x, float y, const char *s)
{
    glRasterPos2f(x, y);
    while (*s)
        glutBitmapCharacter(GLUT_BITMAP_HELVETICA_12, *s++);
}

static void ortho(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, w, h, 0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void top_display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.35f, 0.35f, 0.35f);
    text(10, 296, "World space view");
    text(220, 296, "Screen space view");
    glutSwapBuffers();
}

static void top_reshape(int w, int h)
{
    ortho(w, h);
}

static void world_display(void)
{
    GLfloat position[] = {light_x, 1.0f, 1.0f, 0.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
    glCallList(1);
    glutSwapBuffers();
}

static void world_reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)w / h, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 0, 4, 0, 0, 0, 0, 1, 0);
}

static void screen_display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(1);
    glutSwapBuffers();
}

static void command_display(void)
{
    char line[64];
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    snprintf(line, sizeof line, "GL_SHININESS %.0f", shininess);
    text(10, 20, line);
    snprintf(line, sizeof line, "light x %.2f", light_x);
    text(10, 40, line);
    glutSwapBuffers();
}

static void command_mouse(int button, int state, int x, int y)
{
    (void)button;
    if (state == GLUT_DOWN) {
        drag_x = x;
        drag_y = y;
    }
}

static void command_motion(int x, int y)
{
    shininess += (float)(drag_y - y);
    if (shininess < 0.0f)
        shininess = 0.0f;
    if (shininess > 128.0f)
        shininess = 128.0f;
    light_x += (float)(x - drag_x) * 0.02f;
    drag_x = x;
    drag_y = y;
    glutPostRedisplay();
    glutPostWindowRedisplay(world);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == 'h') {
        glutSetWindow(badge);
        glutHideWindow();
    }
}

static void badge_display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

static void nested_display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 0.0f);
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(360, 310);
    top = glutCreateWindow("glut_subwindows");
    glClearColor(0.8f, 0.8f, 0.8f, 1.0f);
    glutDisplayFunc(top_display);
    glutReshapeFunc(top_reshape);
    glutKeyboardFunc(keyboard);

    world = glutCreateSubWindow(top, 8, 8, 200, 200);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glNewList(1, GL_COMPILE);
    glutSolidTorus(0.3, 0.7, 24, 32);
    glEndList();
    glutDisplayFunc(world_display);
    glutReshapeFunc(world_reshape);
    glutKeyboardFunc(keyboard);

    screen = glutCreateSubWindow(top, 216, 8, 136, 200);
    glClearColor(0.1f, 0.2f, 0.5f, 1.0f);
    glNewList(1, GL_COMPILE);
    glColor3f(0.9f, 0.6f, 0.1f);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.8f, -0.8f);
    glVertex2f(0.8f, -0.8f);
    glVertex2f(0.0f, 0.8f);
    glEnd();
    glEndList();
    glutDisplayFunc(screen_display);

    nested = glutCreateSubWindow(screen, -10, -10, 40, 30);
    glClearColor(0.5f, 0.0f, 0.5f, 1.0f);
    glutDisplayFunc(nested_display);

    command = glutCreateSubWindow(top, 8, 216, 344, 60);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glutDisplayFunc(command_display);
    glutReshapeFunc(ortho);
    glutMouseFunc(command_mouse);
    glutMotionFunc(command_motion);
    glutKeyboardFunc(keyboard);

    badge = glutCreateSubWindow(top, 180, 180, 60, 50);
    glClearColor(0.0f, 0.8f, 0.3f, 1.0f);
    glutDisplayFunc(badge_display);

    glutMainLoop();
    return 0;
}
