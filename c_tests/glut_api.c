/* glut_api: the GLUT and GLU calls course programs make around their drawing: menus, the input
 * callbacks, glutGet, window calls (title, position, current window, a subwindow created and
 * destroyed), glDrawBuffer, glNormal3fv/glTexCoord2fv/glTexCoord2i, gluErrorString and the GLU
 * tessellator filling a concave polygon. What the calls return steers what is drawn, so a wrong
 * answer shows in the image. */
#include <GL/glut.h>
#include <string.h>

#ifndef CALLBACK
#define CALLBACK
#endif

static int main_window;
static int menu_choice;

static void menu(int value) { menu_choice = value; }
static void keyboard(unsigned char key, int x, int y) { (void)key; (void)x; (void)y; }
static void special(int key, int x, int y) { (void)key; (void)x; (void)y; }
static void mouse(int b, int s, int x, int y) { (void)b; (void)s; (void)x; (void)y; }
static void motion(int x, int y) { (void)x; (void)y; }
static void visible(int state) { if (state == GLUT_VISIBLE) menu_choice += 1; }

static void CALLBACK tess_vertex(void *data) { glVertex3dv((const GLdouble *)data); }
static void CALLBACK tess_begin(GLenum type) { glBegin(type); }
static void CALLBACK tess_end(void) { glEnd(); }

/* A concave "arrow" polygon, filled by the GLU tessellator. */
static void tessellated_arrow(void)
{
    static GLdouble points[7][3] = {
        {-0.9, -0.2, 0}, {-0.2, -0.2, 0}, {-0.2, -0.6, 0}, {0.6, 0.0, 0},
        {-0.2, 0.6, 0}, {-0.2, 0.2, 0}, {-0.9, 0.2, 0}};
    GLUtesselator *tess = gluNewTess();
    int i;
    gluTessCallback(tess, GLU_TESS_BEGIN, (void (CALLBACK *)(void))tess_begin);
    gluTessCallback(tess, GLU_TESS_VERTEX, (void (CALLBACK *)(void))tess_vertex);
    gluTessCallback(tess, GLU_TESS_END, (void (CALLBACK *)(void))tess_end);
    gluTessBeginPolygon(tess, NULL);
    gluTessBeginContour(tess);
    for (i = 0; i < 7; i++)
        gluTessVertex(tess, points[i], points[i]);
    gluTessEndContour(tess);
    gluTessEndPolygon(tess);
    gluDeleteTess(tess);
}

static void display(void)
{
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    static const GLfloat up[3] = {0, 0, 1};
    static const GLfloat st[2] = {0.5f, 0.5f};
    const char *message = (const char *)gluErrorString(GL_INVALID_ENUM);

    glDrawBuffer(glutGet(GLUT_WINDOW_DOUBLEBUFFER) ? GL_BACK : GL_FRONT);
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    /* Left half: the tessellated arrow, coloured by what glutGet and the menu said. */
    glViewport(0, 0, w / 2, h);
    glNormal3fv(up);
    glTexCoord2fv(st);
    glTexCoord2i(1, 1);
    glColor3f(menu_choice == 1 ? 0.2f : 1.0f, glutGetWindow() == main_window ? 0.8f : 0.0f, 0.3f);
    tessellated_arrow();

    /* Right half: one bar per answer, its height the answer scaled. */
    glViewport(w / 2, 0, w - w / 2, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, 6, 0, 1);
    glMatrixMode(GL_MODELVIEW);
    glColor3f(0.9f, 0.7f, 0.2f);
    glRectf(0.1f, 0, 0.9f, glutGet(GLUT_WINDOW_WIDTH) / 400.0f);
    glRectf(1.1f, 0, 1.9f, glutGet(GLUT_WINDOW_HEIGHT) / 400.0f);
    glRectf(2.1f, 0, 2.9f, glutGet(GLUT_WINDOW_DEPTH_SIZE) / 32.0f);
    glRectf(3.1f, 0, 3.9f, glutGet(GLUT_WINDOW_DOUBLEBUFFER) ? 0.9f : 0.1f);
    glRectf(4.1f, 0, 4.9f, (message && strlen(message) > 4) ? 0.7f : 0.05f);
    glRectf(5.1f, 0, 5.9f, glutGet(GLUT_ELAPSED_TIME) < 1000 ? 0.5f : 0.95f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    int sub, submenu;
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 200);
    glutInitWindowPosition(40, 40);
    main_window = glutCreateWindow("glut api");
    glutSetWindowTitle("glut api (renamed)");
    glutPositionWindow(60, 60);
    sub = glutCreateSubWindow(main_window, 0, 0, 50, 50);
    glutDestroyWindow(sub);
    glutSetWindow(main_window);

    submenu = glutCreateMenu(menu);
    glutAddMenuEntry("one", 1);
    glutCreateMenu(menu);
    glutAddMenuEntry("two", 2);
    glutAddSubMenu("more", submenu);
    glutAttachMenu(GLUT_RIGHT_BUTTON);

    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutVisibilityFunc(visible);
    glutMainLoop();
    return 0;
}
