/* glut_two_windows: two GLUT windows, each with a GL context of its own (as freeglut gives):
 * their own clear colour, lighting, viewport and display list 1, defined differently in each.
 * The first window's display draws its list, then switches to the second window, draws there
 * (a red clear and a yellow quad over everything) and switches back. Only the first window is
 * captured: a second window sharing its context would turn the picture red and yellow. The
 * squares along the bottom show what the first window's context answers after the switch. */
#include <GL/glut.h>
#include <math.h>

static int first, second;

/* A lit ring of quads. */
static void define_ring(void)
{
    int i;
    glNewList(1, GL_COMPILE);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 40; i++) {
        float a = (float)i / 40.0f * 6.2831853f;
        float c = (float)cos(a), s = (float)sin(a);
        glNormal3f(c, s, 0.7f);
        glVertex3f(0.35f * c, 0.35f * s + 0.15f, 0.0f);
        glNormal3f(c, s, -0.2f);
        glVertex3f(0.75f * c, 0.75f * s + 0.15f, 0.0f);
    }
    glEnd();
    glEndList();
}

/* A flat yellow quad over the whole window, and a list 2 the first window never defines. */
static void define_cover(void)
{
    glNewList(1, GL_COMPILE);
    glColor3f(1.0f, 1.0f, 0.0f);
    glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
    glEndList();
    glNewList(2, GL_COMPILE);
    glEndList();
}

/* A square at the bottom, green when `ok`, black when not. */
static void verdict(int slot, int ok)
{
    float x = -0.95f + 0.2f * (float)slot;
    glColor3f(0.0f, ok ? 0.9f : 0.0f, 0.0f);
    glRectf(x, -0.95f, x + 0.15f, -0.8f);
}

static void display_second(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(1);
}

static void display(void)
{
    GLint viewport[4];
    GLfloat clear[4];
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glCallList(1);

    glutSetWindow(second);
    display_second();
    glutSetWindow(first);

    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
    glDisable(GL_LIGHTING);
    verdict(0, glutGetWindow() == first);
    verdict(1, viewport[2] == 240 && viewport[3] == 180);
    verdict(2, clear[2] > 0.5f && clear[0] < 0.5f);
    verdict(3, !glIsList(2));
    verdict(4, glGetError() == GL_NO_ERROR);
    glEnable(GL_LIGHTING);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    static const GLfloat light[] = {0.3f, 0.6f, 1.0f, 0.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(240, 180);
    first = glutCreateWindow("glut_two_windows: first");
    glClearColor(0.1f, 0.15f, 0.6f, 1.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_COLOR_MATERIAL);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glColor3f(0.8f, 0.5f, 0.2f);
    define_ring();
    glutDisplayFunc(display);

    glutInitWindowSize(100, 80);
    second = glutCreateWindow("glut_two_windows: second");
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glShadeModel(GL_FLAT);
    define_cover();
    glutDisplayFunc(display_second);

    glutSetWindow(first);
    glutMainLoop();
    return 0;
}
