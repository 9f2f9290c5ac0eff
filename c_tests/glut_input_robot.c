/* glut_input_robot: the Red Book's robot arm moved by input (glut_input_robot.input): 's'/'S'
 * turn the shoulder, 'e'/'E' the elbow, LEFT/RIGHT turn the base, a left-button drag turns the
 * view, the wheel zooms, and the right button's menu (with a submenu) picks the arm's colour
 * and solid or wire cubes. The frame written is the pose the script's input gives, compared
 * with OSMesa given the same script. */
#include <GL/freeglut.h>

static int shoulder = 0, elbow = 0, base = 0;
static int view_x = 20, view_y = -30, drag_x, drag_y, dragging;
static float distance = 7.0f;
static int wire = 0;
static const GLfloat colours[3][4] = {{0.9f, 0.3f, 0.2f, 1.0f}, {0.2f, 0.7f, 0.3f, 1.0f}, {0.3f, 0.4f, 0.9f, 1.0f}};
static int colour = 0;

static void cube(void)
{
    if (wire)
        glutWireCube(1.0);
    else
        glutSolidCube(1.0);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -distance);
    glRotatef((GLfloat)view_x, 1.0f, 0.0f, 0.0f);
    glRotatef((GLfloat)view_y, 0.0f, 1.0f, 0.0f);
    glColor3f(0.6f, 0.6f, 0.6f);
    glPushMatrix();
    glScalef(3.0f, 0.2f, 3.0f);
    glutSolidCube(1.0);
    glPopMatrix();
    glRotatef((GLfloat)base, 0.0f, 1.0f, 0.0f);
    glColor4fv(colours[colour]);
    glTranslatef(-1.0f, 0.1f, 0.0f);
    glRotatef((GLfloat)shoulder, 0.0f, 0.0f, 1.0f);
    glTranslatef(1.0f, 0.0f, 0.0f);
    glPushMatrix();
    glScalef(2.0f, 0.4f, 1.0f);
    cube();
    glPopMatrix();
    glTranslatef(1.0f, 0.0f, 0.0f);
    glRotatef((GLfloat)elbow, 0.0f, 0.0f, 1.0f);
    glTranslatef(1.0f, 0.0f, 0.0f);
    glPushMatrix();
    glScalef(2.0f, 0.4f, 1.0f);
    cube();
    glPopMatrix();
    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLdouble)w / (GLdouble)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 's': shoulder = (shoulder + 5) % 360; break;
    case 'S': shoulder = (shoulder - 5) % 360; break;
    case 'e': elbow = (elbow + 5) % 360; break;
    case 'E': elbow = (elbow - 5) % 360; break;
    default: return;
    }
    glutPostRedisplay();
}

static void special(int key, int x, int y)
{
    (void)x;
    (void)y;
    /* With shift, the base turns in bigger steps. */
    int step = glutGetModifiers() & GLUT_ACTIVE_SHIFT ? 30 : 10;
    if (key == GLUT_KEY_LEFT)
        base -= step;
    else if (key == GLUT_KEY_RIGHT)
        base += step;
    glutPostRedisplay();
}

static void mouse(int button, int state, int x, int y)
{
    if (button == GLUT_LEFT_BUTTON) {
        dragging = state == GLUT_DOWN;
        drag_x = x;
        drag_y = y;
    } else if (state == GLUT_DOWN && (button == 3 || button == 4)) {
        distance += button == 3 ? -0.5f : 0.5f;
        glutPostRedisplay();
    }
}

static void motion(int x, int y)
{
    if (!dragging)
        return;
    view_y += x - drag_x;
    view_x += y - drag_y;
    drag_x = x;
    drag_y = y;
    glutPostRedisplay();
}

static void choose(int value)
{
    if (value < 3)
        colour = value;
    else
        wire = value == 4;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    static const GLfloat light[] = {0.4f, 1.0f, 0.8f, 0.0f};
    int look;
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("glut_input_robot");
    glClearColor(0.1f, 0.1f, 0.15f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    look = glutCreateMenu(choose);
    glutAddMenuEntry("Solid", 3);
    glutAddMenuEntry("Wire", 4);
    glutCreateMenu(choose);
    glutAddMenuEntry("Red", 0);
    glutAddMenuEntry("Green", 1);
    glutAddMenuEntry("Blue", 2);
    glutAddSubMenu("Look", look);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    glutMainLoop();
    return 0;
}
