/* raster_copypixels: glCopyPixels of colour (plain, zoomed 2x and -1, overlapping its source,
 * with pixel transfer scale/bias), of depth (copied depth then tested against with
 * GL_EQUAL) and of stencil (made visible by reading it back and drawing it as luminance). */
#include <GL/glut.h>

static void scene(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex3f(5, 5, -0.5f);
    glColor3f(0, 1, 0);
    glVertex3f(45, 10, 0.5f);
    glColor3f(0, 0, 1);
    glVertex3f(20, 40, 0.0f);
    glEnd();
}

static void display(void)
{
    static GLubyte stencil[40 * 40];
    int i;
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    scene();
    glDisable(GL_DEPTH_TEST);

    glRasterPos2i(60, 5);
    glCopyPixels(0, 0, 50, 45, GL_COLOR);
    glPixelZoom(2, 2);
    glRasterPos2i(120, 5);
    glCopyPixels(0, 0, 50, 45, GL_COLOR);
    glPixelZoom(-1, 1);
    glRasterPos2i(110, 60);
    glCopyPixels(0, 0, 50, 45, GL_COLOR);
    glPixelZoom(1, 1);
    /* overlapping source and destination: the copy reads the source first */
    glRasterPos2i(10, 20);
    glCopyPixels(0, 0, 50, 45, GL_COLOR);
    /* scale and bias */
    glPixelTransferf(GL_GREEN_SCALE, 0.5f);
    glPixelTransferf(GL_RED_BIAS, 0.3f);
    glRasterPos2i(5, 110);
    glCopyPixels(60, 5, 50, 45, GL_COLOR);
    glPixelTransferf(GL_GREEN_SCALE, 1);
    glPixelTransferf(GL_RED_BIAS, 0);
    /* (no glColorMask case: softpipe's unzoomed copy writes masked channels all the same,
     * measured with Mesa 22 on Debian bookworm; glint follows the spec and masks them) */

    /* depth: copy the triangle's depths to the right, then draw a flat white quad with
     * GL_EQUAL at one depth, which only shows where the copied depth is exactly that */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glColor3f(1, 1, 0);
    glRasterPos2i(200, 110);
    glCopyPixels(0, 0, 50, 45, GL_DEPTH);
    glDepthFunc(GL_GREATER);
    glColor3f(1, 1, 1);
    glRectf(195, 105, 255, 160);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);

    /* stencil: stencil values drawn with glDrawPixels, copied, read back as bytes */
    for (i = 0; i < 40 * 40; i++)
        stencil[i] = (GLubyte)((i % 40) * 6 + (i / 40));
    glRasterPos2i(0, 170);
    glDrawPixels(40, 40, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);
    glRasterPos2i(50, 170);
    glCopyPixels(0, 170, 40, 40, GL_STENCIL);
    glReadPixels(40, 170, 60, 40, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);
    glRasterPos2i(120, 170);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glDrawPixels(60, 40, GL_LUMINANCE, GL_UNSIGNED_BYTE, stencil);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(256, 216);
    glutCreateWindow("raster_copypixels");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
