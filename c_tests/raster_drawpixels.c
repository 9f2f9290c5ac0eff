/* raster_drawpixels: glDrawPixels of one 12x10 test image in every colour format (RGBA, RGB,
 * BGR, BGRA, LUMINANCE, LUMINANCE_ALPHA, ALPHA, RED, GREEN, BLUE) and type (ubyte, byte, ushort,
 * short, uint, int, float and the packed types), with unpack alignment 1/2/8, row length and
 * skips, swap bytes, glPixelZoom (integer, fractional, negative), a fractional raster position,
 * glPixelTransfer scale and bias, and DEPTH_COMPONENT drawn behind and in front of a square. */
#include <GL/glut.h>
#include <string.h>

#define W 12
#define H 10

static float image[H][W][4];

static void build(void)
{
    int x, y;
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            image[y][x][0] = x / (W - 1.0f);
            image[y][x][1] = y / (H - 1.0f);
            image[y][x][2] = ((x + y) % 3) / 2.0f;
            image[y][x][3] = (x % 4) / 3.0f;
        }
}

static unsigned char buffer[W * H * 16 + 64];

static void put(float x, float y, GLenum format, GLenum type, const void *data)
{
    glRasterPos2f(x, y);
    glDrawPixels(W, H, format, type, data);
}

static void convert_and_draw(float x, float y, GLenum format, GLenum type)
{
    /* glReadPixels of the reference image (drawn at the bottom left) gives the data */
    glReadPixels(0, 0, W, H, format, type, buffer);
    put(x, y, format, type, buffer);
}

static void display(void)
{
    static const GLenum formats[] = { GL_RGBA, GL_RGB, GL_BGR, GL_BGRA, GL_LUMINANCE,
        GL_LUMINANCE_ALPHA, GL_ALPHA, GL_RED, GL_GREEN, GL_BLUE };
    static const GLenum types[] = { GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
        GL_UNSIGNED_INT, GL_INT, GL_FLOAT };
    static const GLenum packed3[] = { GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV,
        GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_5_6_5_REV };
    static const GLenum packed4[] = { GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_4_4_4_4_REV,
        GL_UNSIGNED_SHORT_5_5_5_1, GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_INT_8_8_8_8,
        GL_UNSIGNED_INT_8_8_8_8_REV, GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV };
    static GLubyte rgb_odd[H][W * 3 + 5];
    unsigned i;
    int x, y;

    glClearColor(0.1f, 0.1f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* the reference: the float image at the origin */
    put(0, 0, GL_RGBA, GL_FLOAT, image);

    /* row 1: formats as unsigned bytes, alignment 4 */
    for (i = 0; i < sizeof formats / sizeof formats[0]; i++)
        convert_and_draw(16 + 16 * i, 0, formats[i], GL_UNSIGNED_BYTE);
    /* row 2: RGB in every scalar type */
    for (i = 0; i < sizeof types / sizeof types[0]; i++)
        convert_and_draw(16 * i, 14, GL_RGB, types[i]);
    /* LUMINANCE_ALPHA as short, alignment 8 */
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    convert_and_draw(16 * 7, 14, GL_LUMINANCE_ALPHA, GL_SHORT);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    /* row 3: packed types */
    for (i = 0; i < 4; i++)
        convert_and_draw(16 * i, 28, GL_RGB, packed3[i]);
    for (i = 0; i < 8; i++)
        convert_and_draw(64 + 16 * i, 28, i % 2 ? GL_BGRA : GL_RGBA, packed4[i]);

    /* alignment 1 with an odd row, row length, skip pixels and rows */
    for (y = 0; y < H; y++)
        for (x = 0; x < W * 3 + 5; x++)
            rgb_odd[y][x] = (GLubyte)((x * 7 + y * 31) & 0xFF);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, W + 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glRasterPos2i(0, 44);
    glDrawPixels(W - 2, H - 3, GL_RGB, GL_UNSIGNED_BYTE, rgb_odd);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    /* swap bytes of unsigned shorts */
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_SHORT, buffer);
    for (i = 0; i < W * H * 4; i++) {
        unsigned char t = buffer[2 * i];
        buffer[2 * i] = buffer[2 * i + 1];
        buffer[2 * i + 1] = t;
    }
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    put(16, 44, GL_RGBA, GL_UNSIGNED_SHORT, buffer);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);

    /* zoom: 2x3, 0.4, -1 (mirrored from the raster position leftwards and down), 1.6 x 2.2
     * (zooms that put no pixel centre exactly on a boundary between image pixels: there
     * softpipe's pick depends on the last bits of its texture interpolation) */
    glPixelZoom(2, 3);
    put(40, 60, GL_RGBA, GL_FLOAT, image);
    glPixelZoom(0.4f, 0.4f);
    put(70, 60, GL_RGBA, GL_FLOAT, image);
    glPixelZoom(-1, -1);
    put(100, 80, GL_RGBA, GL_FLOAT, image);
    glPixelZoom(1.6f, 2.2f);
    put(110, 60, GL_RGBA, GL_FLOAT, image);
    glPixelZoom(1, 1);
    /* fractional raster positions (not at .5, where a pixel centre sits exactly on the
     * image's edge and softpipe's choice depends on rounding noise in its quad setup) */
    put(140.3f, 60.7f, GL_RGBA, GL_FLOAT, image);
    put(156.4f, 60.6f, GL_RGBA, GL_FLOAT, image);
    put(172.7f, 60.2f, GL_RGBA, GL_FLOAT, image);

    /* pixel transfer: scale red by 0.5, bias blue by 0.25 */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_BLUE_BIAS, 0.25f);
    put(190, 60, GL_RGBA, GL_FLOAT, image);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_BLUE_BIAS, 0);

    /* depth: a grey square at z = 0, then depth images (raster colour) in front and behind */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.5f, 0.5f, 0.5f);
    glRectf(10, 100, 60, 130);
    {
        static GLfloat depth[H][W];
        for (y = 0; y < H; y++)
            for (x = 0; x < W; x++)
                depth[y][x] = x < W / 2 ? 0.2f : 0.8f;
        glColor3f(1, 0, 0);
        glRasterPos2i(20, 110);
        glDrawPixels(W, H, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
        glColor3f(0, 1, 0);
        glRasterPos2i(40, 110);
        glDrawPixels(W, H, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    }
    /* a colour image behind the square (raster z = 0.75) is hidden */
    glRasterPos3f(5, 95, -0.5f);
    glDrawPixels(W, H, GL_RGBA, GL_FLOAT, image);
    glDisable(GL_DEPTH_TEST);
    /* colour mask: only green */
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    put(80, 110, GL_RGBA, GL_FLOAT, image);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    /* an invalid raster position draws nothing */
    glRasterPos2i(-5, 100);
    glDrawPixels(W, H, GL_RGBA, GL_FLOAT, image);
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
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(224, 144);
    glutCreateWindow("raster_drawpixels");
    build();
    memset(buffer, 0, sizeof buffer);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
