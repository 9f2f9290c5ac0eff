/* raster_fragment_ops: pixel rectangles through the per-fragment operations: glDrawPixels with
 * additive blending and with the alpha test, glBitmap through the
 * stencil test (stencil drawn as GL_STENCIL_INDEX under a stencil write mask), glCopyPixels
 * with modulating blending and with a logic op, and the scissor box. */
#include <GL/glut.h>

#define W 32
#define H 24

static GLubyte image[H][W][4];
static const GLubyte ring[16] = { 0x3C, 0x00, 0x42, 0x00, 0x81, 0x00, 0x81, 0x00, 0x81, 0x00, 0x81, 0x00, 0x42, 0x00, 0x3C, 0x00 };

static void display(void)
{
    static GLubyte stencil[H][W];
    int x, y, i;
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            image[y][x][0] = (GLubyte)(x * 8);
            image[y][x][1] = (GLubyte)(y * 10);
            image[y][x][2] = 200;
            image[y][x][3] = (GLubyte)(x * 255 / (W - 1));
            stencil[y][x] = (GLubyte)((x / 4 + y / 4) % 2 ? 0xFF : 0x0F);
        }
    glClearColor(0.8f, 0.3f, 0.1f, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    glRasterPos2i(4, 4);
    glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, image);
    /* (additive, not SRC_ALPHA blending: glint's blend rounding of SRC_ALPHA differs from
     * softpipe by one for some values, for glRect as much as for glDrawPixels; that belongs
     * to the blending tests) */
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glRasterPos2i(40, 4);
    glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glDisable(GL_BLEND);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glRasterPos2i(76, 4);
    glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glDisable(GL_ALPHA_TEST);

    /* stencil: a checkerboard of 0xFF / 0x0F, written through mask 0x3C */
    glStencilMask(0x3C);
    glRasterPos2i(4, 40);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glDrawPixels(W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glStencilMask(0xFF);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0x3C, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glColor3f(1, 1, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    for (i = 0; i < 4; i++) {
        glRasterPos2i(4 + i * 7, 42 + i * 5);
        glBitmap(8, 8, 0, 0, 0, 0, ring);
    }
    /* the incremented stencil is now 0x3D under the rings: draw where it is */
    glStencilFunc(GL_EQUAL, 0x3D, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(0, 0, 1);
    glRecti(0, 36, 60, 70);
    glDisable(GL_STENCIL_TEST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);

    /* copies with blending (destination times source colour) and with XOR */
    glEnable(GL_BLEND);
    glBlendFunc(GL_ZERO, GL_SRC_COLOR);
    glRasterPos2i(70, 40);
    glCopyPixels(4, 4, W, H, GL_COLOR);
    glDisable(GL_BLEND);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glRasterPos2i(70, 70);
    glCopyPixels(40, 4, W, H, GL_COLOR);
    glDisable(GL_COLOR_LOGIC_OP);

    /* scissor cuts a zoomed image */
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 80, 30, 15);
    glPixelZoom(2, 2);
    glRasterPos2i(4, 74);
    glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glPixelZoom(1, 1);
    glDisable(GL_SCISSOR_TEST);
    glFlush();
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
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGBA | GLUT_STENCIL);
    glutInitWindowSize(112, 100);
    glutCreateWindow("raster_fragment_ops");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
