/* select_pick: GL_SELECT mode and gluPickMatrix, the way lecture picking code does it.
 * A scene of named objects (nested names, a perspective view, objects crossing the pick
 * region so that they are clipped) is drawn in selection mode around several cursor
 * positions; every hit record is printed (name-stack depth, min and max window z as the
 * unsigned integers GL stores, the names). The harness compares this stdout with OSMesa
 * softpipe's, so the integer depths must match exactly. Name-stack errors and buffer overflow
 * are printed too. */
#include <GL/glut.h>
#include <stdio.h>

#define BUFSIZE 512
static GLuint buffer[BUFSIZE];

static void print_hits(GLint hits)
{
    GLint i, k = 0;
    printf("  hits %d\n", hits);
    for (i = 0; i < hits && k < BUFSIZE; i++) {
        GLuint depth = buffer[k], n;
        printf("   depth %u z %u..%u names", depth, buffer[k + 1], buffer[k + 2]);
        for (n = 0; n < depth; n++)
            printf(" %u", buffer[k + 3 + n]);
        printf("\n");
        k += 3 + depth;
    }
}

static void projection(int pick, double x, double y, double size)
{
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (pick)
        gluPickMatrix(x, y, size, size, viewport);
    gluPerspective(50.0, 1.0, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(1.0, 2.0, 8.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void square(float x, float y, float z, float half)
{
    glBegin(GL_QUADS);
    glVertex3f(x - half, y - half, z);
    glVertex3f(x + half, y - half, z + 0.5f);
    glVertex3f(x + half, y + half, z);
    glVertex3f(x - half, y + half, z - 0.5f);
    glEnd();
}

static void scene(void)
{
    int i;
    glInitNames();
    glPushName(0);
    for (i = 0; i < 4; i++) { /* a row of squares, one name each */
        glLoadName(10 + i);
        square(-3.0f + 2.0f * i, 0.0f, -1.0f * i, 0.8f);
    }
    glLoadName(20); /* a group with nested names */
    glPushName(1);
    glPushMatrix();
    glTranslatef(0.0f, 2.0f, 0.0f);
    glutSolidSphere(0.7, 12, 8);
    glLoadName(2);
    glTranslatef(1.5f, 0.0f, 1.0f);
    glutSolidCube(0.8);
    glPopMatrix();
    glPopName();
    glLoadName(30); /* lines and points */
    glBegin(GL_LINES);
    glVertex3f(-4.0f, -2.0f, 0.0f);
    glVertex3f(4.0f, -1.5f, -2.0f);
    glEnd();
    glLoadName(31);
    glBegin(GL_POINTS);
    glVertex3f(0.0f, -1.0f, 1.0f);
    glEnd();
    glLoadName(32); /* a big triangle behind everything, reaching past the far plane */
    glBegin(GL_TRIANGLES);
    glVertex3f(-20.0f, -10.0f, -10.0f);
    glVertex3f(20.0f, -10.0f, -10.0f);
    glVertex3f(0.0f, 20.0f, -40.0f);
    glEnd();
    glPopName();
    glPushName(99); /* drawn with nothing on screen: no hit */
    glBegin(GL_TRIANGLES);
    glVertex3f(100.0f, 100.0f, 0.0f);
    glVertex3f(101.0f, 100.0f, 0.0f);
    glVertex3f(100.0f, 101.0f, 0.0f);
    glEnd();
    glPopName();
}

static void pick(const char *title, int pick_region, double x, double y, double size)
{
    GLint hits;
    printf("== %s\n", title);
    glSelectBuffer(BUFSIZE, buffer);
    glRenderMode(GL_SELECT);
    projection(pick_region, x, y, size);
    scene();
    hits = glRenderMode(GL_RENDER);
    print_hits(hits);
    printf("  error 0x%x\n", glGetError());
}

static void window_z_extremes(void)
{
    GLint hits;
    printf("== window z 0 and 1 (ortho points on the near and far planes)\n");
    glSelectBuffer(BUFSIZE, buffer);
    glRenderMode(GL_SELECT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 100.0, 0.0, 100.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glInitNames();
    glPushName(1);
    glBegin(GL_POINTS);
    glVertex3f(10.0f, 10.0f, 1.0f); /* window z 0 */
    glEnd();
    glLoadName(2);
    glBegin(GL_POINTS);
    glVertex3f(10.0f, 10.0f, -1.0f); /* window z 1 */
    glEnd();
    glLoadName(3);
    glBegin(GL_POINTS);
    glVertex3f(10.0f, 10.0f, 0.0f);
    glVertex3f(10.0f, 10.0f, 0.25f);
    glVertex3f(10.0f, 10.0f, -0.3f);
    glEnd();
    glLoadName(4);
    glRectf(20.0f, 20.0f, 40.0f, 30.0f);
    hits = glRenderMode(GL_RENDER);
    print_hits(hits);
}

static void errors_and_overflow(void)
{
    int i;
    GLint depth, hits;
    printf("== name stack outside selection mode is ignored\n");
    glPushName(5);
    glLoadName(6);
    glPopName();
    glInitNames();
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    printf("  error 0x%x depth %d\n", glGetError(), depth);

    printf("== name stack errors in selection mode\n");
    glSelectBuffer(BUFSIZE, buffer);
    glRenderMode(GL_SELECT);
    glLoadName(1);
    printf("  glLoadName on an empty stack: 0x%x\n", glGetError());
    glPopName();
    printf("  glPopName on an empty stack: 0x%x\n", glGetError());
    for (i = 0; i < 64; i++)
        glPushName(i);
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    printf("  64 pushes: 0x%x depth %d\n", glGetError(), depth);
    glPushName(64);
    printf("  the 65th push: 0x%x\n", glGetError());
    glSelectBuffer(BUFSIZE, buffer);
    printf("  glSelectBuffer in selection mode: 0x%x\n", glGetError());
    glBegin(GL_POINTS);
    glPushName(1);
    glEnd();
    printf("  glPushName inside glBegin: 0x%x\n", glGetError());
    hits = glRenderMode(GL_RENDER);
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    printf("  hits %d, depth after leaving selection mode %d\n", hits, depth);

    printf("== overflow: 3 hits into a buffer of 10\n");
    for (i = 0; i < BUFSIZE; i++)
        buffer[i] = 0xDEAD;
    glSelectBuffer(10, buffer);
    glRenderMode(GL_SELECT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 100.0, 0.0, 100.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glInitNames();
    for (i = 0; i < 3; i++) {
        glPushName(100 + i);
        glPushName(200 + i);
        glRectf(10.0f, 10.0f, 20.0f, 20.0f);
        glPopName();
        glPopName();
    }
    hits = glRenderMode(GL_RENDER);
    printf("  returned %d:", hits);
    for (i = 0; i < 12; i++)
        printf(" %u", buffer[i]);
    printf("\n");
    glRenderMode(GL_SELECT);
    printf("  glRenderMode(GL_SELECT) again: %d\n", glRenderMode(GL_RENDER));
}

static void display(void)
{
    GLint mode;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glGetIntegerv(GL_RENDER_MODE, &mode);
    printf("render mode 0x%x\n", mode);
    pick("whole view (no pick matrix)", 0, 0, 0, 0);
    pick("pick at the centre, 5x5", 1, 100.0, 100.0, 5.0);
    pick("pick the left square, 3x3", 1, 40.0, 95.0, 3.0);
    pick("pick the sphere and the cube, 40x20", 1, 110.0, 140.0, 40.0);
    pick("pick the line, 4x4", 1, 30.0, 60.0, 4.0);
    pick("pick empty space, 2x2", 1, 5.0, 195.0, 2.0);
    pick("pick a corner region, 30x30", 1, 185.0, 15.0, 30.0);
    window_z_extremes();
    errors_and_overflow();
    fflush(stdout);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(200, 200);
    glutCreateWindow("select_pick");
    glViewport(0, 0, 200, 200);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
