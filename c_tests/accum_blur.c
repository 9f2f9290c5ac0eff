/* accum_blur: the accumulation buffer as lecture code uses it. Left half: motion blur, a
 * square drawn at 8 positions, each frame added with glAccum(GL_ACCUM, 1/8), then GL_RETURN.
 * Right half: jittered antialiasing of a lit sphere (8 sub-pixel offsets of the projection).
 * Then, under the scissor box, GL_MULT darkens a band and GL_ADD brightens another; glClearAccum
 * with a negative value and GL_RETURN 2.0 (saturating) fill the bottom strip, and the last
 * return writes only green (glColorMask). */
#include <GL/glut.h>

#define W 240
#define H 160

static const float jitter[8][2] = {
    {0.5625f, 0.4375f}, {0.0625f, 0.9375f}, {0.3125f, 0.6875f}, {0.6875f, 0.8125f},
    {0.8125f, 0.1875f}, {0.9375f, 0.5625f}, {0.4375f, 0.0625f}, {0.1875f, 0.3125f},
};

static void motion_blur_frame(int i)
{
    glViewport(0, 0, W / 2, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W / 2, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_LIGHTING);
    glColor3f(1.0f, 0.6f + 0.05f * i, 0.2f);
    glRectf(15.0f + 7.0f * i, 60.0f, 45.0f + 7.0f * i, 100.0f);
    glColor3f(0.2f, 0.4f, 1.0f);
    glBegin(GL_TRIANGLES);
    glVertex2f(20.0f, 110.0f + 3.0f * i);
    glVertex2f(100.0f, 115.0f + 3.0f * i);
    glVertex2f(60.0f, 140.0f + 3.0f * i);
    glEnd();
}

static void jittered_sphere_frame(int i)
{
    GLfloat position[] = { 1.0f, 1.0f, 2.0f, 0.0f };
    GLfloat diffuse[] = { 0.9f, 0.5f, 0.2f, 1.0f };
    double dx = (jitter[i][0] - 0.5) * 2.0 / (W / 2), dy = (jitter[i][1] - 0.5) * 2.0 / H;
    glViewport(W / 2, 0, W / 2, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glTranslated(dx, dy, 0.0);
    gluPerspective(40.0, (double)(W / 2) / H, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glutSolidSphere(1.0, 16, 12);
    glDisable(GL_LIGHTING);
}

static void display(void)
{
    int i;
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < 8; i++) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        motion_blur_frame(i);
        jittered_sphere_frame(i);
        glAccum(GL_ACCUM, 1.0f / 8.0f);
    }
    glAccum(GL_RETURN, 1.0f);

    /* GL_MULT and GL_ADD on bands, through the scissor box */
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 20, W, 15);
    glAccum(GL_MULT, 0.5f);
    glAccum(GL_RETURN, 1.0f);
    glScissor(0, 40, W, 15);
    glAccum(GL_ADD, 0.3f);
    glAccum(GL_RETURN, 1.0f);
    /* GL_LOAD of what is on screen, returned brighter */
    glScissor(60, 0, 60, 60);
    glAccum(GL_LOAD, 0.9f);
    glAccum(GL_RETURN, 1.5f);
    /* a negative clear value, then a saturating return of the bottom strip */
    glScissor(0, 0, W, 10);
    glClearAccum(-0.5f, 0.4f, 0.75f, 1.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_ADD, 0.2f);
    glAccum(GL_RETURN, 2.0f);
    /* the colour mask applies to GL_RETURN */
    glScissor(0, 10, W, 8);
    glClearAccum(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    glAccum(GL_RETURN, 1.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_ACCUM);
    glutInitWindowSize(W, H);
    glutCreateWindow("accum_blur");
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
