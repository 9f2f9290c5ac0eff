/* frag_stencil: the stencil buffer. Left: a classic mask - a star written
 * into the stencil with glColorMask off, then a striped scene drawn only where
 * stencil == 1 and a second one where it is not. Right: a reflection-style
 * floor - the floor marks stencil 1 (GL_REPLACE on depth pass), a mirrored
 * object is drawn only on the floor, then the real object; GL_INCR/GL_DECR,
 * GL_INVERT, a write mask and a value mask count overlaps; depth-fail ops. */
#include <GL/glut.h>

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    glEnd();
}

static void star(float cx, float cy, float r)
{
    glBegin(GL_TRIANGLES);
    glVertex2f(cx, cy + r); glVertex2f(cx - 0.87f * r, cy - 0.5f * r); glVertex2f(cx + 0.87f * r, cy - 0.5f * r);
    glVertex2f(cx, cy - r); glVertex2f(cx + 0.87f * r, cy + 0.5f * r); glVertex2f(cx - 0.87f * r, cy + 0.5f * r);
    glEnd();
}

static void stripes(float x0, float x1, float y0, float y1)
{
    int i;
    for (i = 0; i < 10; i++) {
        float a = y0 + (y1 - y0) * i / 10.0f;
        glColor3f(i & 1 ? 1.0 : 0.2, 0.3 + 0.07f * i, i & 1 ? 0.2 : 0.9);
        quad(x0, a, x1, a + (y1 - y0) / 10.0f, 0.0);
    }
}

static void object(float cx, float cy, float s)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.8, 0.0); glVertex2f(cx - s, cy);
    glColor3f(1.0, 0.2, 0.0); glVertex2f(cx + s, cy);
    glColor3f(0.8, 0.0, 0.8); glVertex2f(cx, cy + 1.6f * s);
    glEnd();
}

static void display(void)
{
    int i;
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);

    /* top left: mask */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    star(-0.5, 0.5, 0.42);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    stripes(-1.0, 0.0, 0.0, 1.0);
    glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
    glColor3f(0.15, 0.15, 0.3);
    quad(-0.95, 0.05, -0.05, 0.95, 0.0);

    /* top right: reflection */
    glEnable(GL_DEPTH_TEST);
    glStencilFunc(GL_ALWAYS, 2, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColor3f(0.3, 0.3, 0.4);
    quad(0.1, 0.1, 0.9, 0.5, 0.5);
    glStencilFunc(GL_EQUAL, 2, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glDisable(GL_DEPTH_TEST);
    glPushMatrix();
    glTranslatef(0.0, 1.0, 0.0);
    glScalef(1.0, -1.0, 1.0);
    object(0.5, 0.5, 0.22);           /* mirrored into the floor */
    glPopMatrix();
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    object(0.5, 0.5, 0.22);

    /* bottom left: counting overlaps with GL_INCR, shown by GL_EQUAL */
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    for (i = 0; i < 4; i++)
        quad(-0.95 + 0.12f * i, -0.95 + 0.1f * i, -0.45 + 0.12f * i, -0.35 + 0.1f * i, 0.0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (i = 1; i <= 4; i++) {
        glStencilFunc(GL_EQUAL, i, 0xFF);
        glColor3f(0.25f * i, 1.0 - 0.25f * i, 0.5);
        quad(-1.0, -1.0, 0.0, 0.0, 0.0);
    }
    /* GL_DECR, then GL_INVERT through a write mask, tested with a value mask */
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    quad(-0.6, -0.6, -0.1, -0.1, 0.0);
    glStencilMask(0x80);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
    quad(-0.3, -0.9, -0.05, -0.05, 0.0);
    glStencilMask(0xFF);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_EQUAL, 0x80, 0x80);
    glColor3f(1.0, 1.0, 1.0);
    quad(-1.0, -1.0, 0.0, 0.0, 0.0);

    /* bottom right: depth-fail and stencil-fail ops */
    glEnable(GL_DEPTH_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(0.4, 0.2, 0.1);
    quad(0.1, -0.9, 0.6, -0.1, -0.5);   /* near wall */
    glStencilFunc(GL_ALWAYS, 5, 0xFF);
    glStencilOp(GL_KEEP, GL_REPLACE, GL_ZERO);
    glColor3f(0.1, 0.3, 0.4);
    quad(0.3, -0.7, 0.9, -0.3, 0.2);    /* behind: depth fail writes 5 */
    glDisable(GL_DEPTH_TEST);
    glStencilFunc(GL_EQUAL, 5, 0xFF);
    glStencilOp(GL_INCR, GL_KEEP, GL_KEEP);
    glColor3f(0.0, 1.0, 0.3);
    quad(0.05, -0.95, 0.95, -0.05, 0.0);
    glStencilFunc(GL_EQUAL, 1, 0xFF);   /* stencil-fail incremented 0 -> 1 */
    glColor3f(0.9, 0.9, 0.0);
    quad(0.05, -0.5, 0.95, -0.45, 0.0);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(256, 256);
    glutCreateWindow("stencil");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
