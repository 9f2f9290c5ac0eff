/* raster_copy_depth_stencil: glCopyPixels(GL_DEPTH_STENCIL) copies depth and
 * stencil together (GL_EXT_packed_depth_stencil). The left half gets a depth
 * ramp and a stencil pattern; it is copied to the right half in two parts,
 * and both buffers are shown afterwards: depth by quads drawn at several
 * depths with GL_LESS, stencil by quads that pass where it equals 1, 2 or 3.
 * The copies are made with the depth test on as GL_ALWAYS and the colour
 * masked: there GL's rule (depth fragments through the fragment operations)
 * and Mesa's blit of the two buffers agree (README: where they differ). */
#include <GL/glut.h>

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    glEnd();
}

static void display(void)
{
    int i;
    glClearColor(0, 0, 0, 1);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 128, 0, 128, 1, -1);  /* z is depth: -1 near, 1 far */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    /* A depth ramp in bands and stencil values 1-3 in the left half. */
    for (i = 0; i < 8; i++) {
        glStencilFunc(GL_ALWAYS, 1 + i % 3, 0xFF);
        glColor3f(0.1f * i, 0.2f, 0.5f);
        quad(4, 4 + 15 * i, 60, 18 + 15 * i, -0.9f + 0.24f * i);
    }
    glDisable(GL_STENCIL_TEST);
    /* Copy it to the right half in two parts, the lower one shifted by a few pixels. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glColor3f(1, 1, 1);
    glRasterPos2i(64, 3);
    glCopyPixels(0, 0, 64, 64, GL_DEPTH_STENCIL);
    glRasterPos2i(64, 64);
    glCopyPixels(0, 64, 64, 64, GL_DEPTH_STENCIL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    /* Show the depth: grey quads at rising depths pass where the stored depth is farther. */
    glDepthFunc(GL_LESS);
    for (i = 0; i < 4; i++) {
        glColor3f(0.25f + 0.25f * i, 0.25f + 0.25f * i, 0.25f + 0.25f * i);
        quad(64 + 16 * i, 0, 80 + 16 * i, 128, -0.6f + 0.4f * i);
    }
    glDisable(GL_DEPTH_TEST);
    /* Show the stencil: a colour per value, over the right half. */
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (i = 1; i <= 3; i++) {
        glStencilFunc(GL_EQUAL, i, 0xFF);
        glColor3f(i == 1, i == 2, i == 3);
        quad(66 + 20 * (i - 1), 0, 78 + 20 * (i - 1), 128, 0.0f);
    }
    glDisable(GL_STENCIL_TEST);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(128, 128);
    glutCreateWindow("copy depth stencil");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
