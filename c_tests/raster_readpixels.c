/* raster_readpixels: a smooth-shaded scene with depth and stencil is read back with
 * glReadPixels in many formats and types (RGBA/RGB/BGR/BGRA, single channels, LUMINANCE as
 * R+G+B, LUMINANCE_ALPHA, packed types, depth as float and uint, stencil), with pack alignment,
 * row length, skips and pixel transfer scale/bias, and each result is drawn again
 * with glDrawPixels elsewhere (unpacked with matching state) so the image shows it. */
#include <GL/glut.h>
#include <string.h>

#define S 40

static unsigned char data[S * S * 16 + 256];

static void scene(void)
{
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 1);
    glVertex3f(0, 0, -0.9f);
    glColor4f(0, 1, 0, 0.5f);
    glVertex3f(S, 5, 0.9f);
    glColor4f(0, 0, 1, 0.2f);
    glVertex3f(10, S, 0);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    {
        static GLubyte st[S * S];
        int i;
        for (i = 0; i < S * S; i++)
            st[i] = (GLubyte)(i % S < i / S ? 200 : 60);
        glRasterPos2i(0, 0);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glDrawPixels(S, S, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    }
}

/* Reads the scene's square as format/type and draws it at cell (cx, cy). */
static void round_trip(int cx, int cy, GLenum format, GLenum type)
{
    memset(data, 0, sizeof data);
    glReadPixels(0, 0, S, S, format, type, data);
    glRasterPos2i(cx * (S + 4), cy * (S + 4));
    glDrawPixels(S, S, format, type, data);
}

static void display(void)
{
    static const GLenum formats[] = { GL_RGBA, GL_RGB, GL_BGR, GL_BGRA, GL_RED, GL_GREEN,
        GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA };
    static const GLenum types[] = { GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
        GL_UNSIGNED_INT, GL_INT, GL_FLOAT, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_BYTE_3_3_2 };
    unsigned i;
    scene();
    for (i = 0; i < 10; i++)
        round_trip(1 + i % 5, i / 5, formats[i], GL_UNSIGNED_BYTE);
    for (i = 0; i < 9; i++)
        round_trip(i % 6, 2 + i / 6, GL_RGB, types[i]);
    round_trip(3, 3, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV);
    round_trip(4, 3, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4);

    /* depth as float and as unsigned int, drawn as luminance so that the values show */
    glReadPixels(0, 0, S, S, GL_DEPTH_COMPONENT, GL_FLOAT, data);
    glRasterPos2i(0, 4 * (S + 4));
    glDrawPixels(S, S, GL_LUMINANCE, GL_FLOAT, data);
    glReadPixels(0, 0, S, S, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, data);
    glRasterPos2i(S + 4, 4 * (S + 4));
    glDrawPixels(S, S, GL_LUMINANCE, GL_UNSIGNED_INT, data);
    /* depth as unsigned short with depth scale and bias */
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
    glReadPixels(0, 0, S, S, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, data);
    glPixelTransferf(GL_DEPTH_SCALE, 1);
    glPixelTransferf(GL_DEPTH_BIAS, 0);
    glRasterPos2i(2 * (S + 4), 4 * (S + 4));
    glDrawPixels(S, S, GL_LUMINANCE, GL_UNSIGNED_SHORT, data);
    /* stencil as bytes, shown as luminance */
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glReadPixels(0, 0, S, S, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, data);
    glRasterPos2i(3 * (S + 4), 4 * (S + 4));
    glDrawPixels(S, S, GL_LUMINANCE, GL_UNSIGNED_BYTE, data);

    /* pack state: row length 50, skip 3 rows and 5 pixels, alignment 8; the draw unpacks with
     * the same state. (Not with swapped bytes too: softpipe's glDrawPixels mis-unpacks
     * GL_UNPACK_SWAP_BYTES together with a row length and skips from column 25 of 30 on,
     * measured with Mesa 22.3.6 against the same image pre-swapped by hand.) */
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_ROW_LENGTH, 50);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 50);
    glPixelStorei(GL_PACK_SKIP_ROWS, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 5);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5);
    memset(data, 0, sizeof data);
    glReadPixels(0, 0, 30, 30, GL_RGB, GL_UNSIGNED_SHORT, data);
    glRasterPos2i(4 * (S + 4), 4 * (S + 4));
    glDrawPixels(30, 30, GL_RGB, GL_UNSIGNED_SHORT, data);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);

    /* read with colour scale and bias */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.4f);
    glReadPixels(0, 0, S, S, GL_RGBA, GL_UNSIGNED_BYTE, data);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_GREEN_BIAS, 0);
    glRasterPos2i(5 * (S + 4), 4 * (S + 4));
    glDrawPixels(S, S, GL_RGBA, GL_UNSIGNED_BYTE, data);
    /* partly outside the window: those destination bytes are left alone (0 here) */
    memset(data, 0, sizeof data);
    glReadPixels(-10, -10, S, S, GL_RGBA, GL_UNSIGNED_BYTE, data);
    glRasterPos2i(5 * (S + 4), 3 * (S + 4));
    glDrawPixels(S, S, GL_RGBA, GL_UNSIGNED_BYTE, data);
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
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(6 * (S + 4), 5 * (S + 4));
    glutCreateWindow("raster_readpixels");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
