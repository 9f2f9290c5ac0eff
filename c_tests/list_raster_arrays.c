/* list_raster_arrays: calls that read client memory or set newer state, compiled into display
 * lists. Every list is compiled in the first display call after the clear (GL_COMPILE draws
 * nothing), and then the memory it read is overwritten and the pixel-store and array state
 * changed, so the lists must draw what the memory held at compile time:
 * - glRasterPos + glBitmap (unpack alignment 1, LSB first at compile time), called three times
 *   under different translations and colours (the raster position is transformed when the list
 *   runs);
 * - glDrawPixels of an RGB image read through a row length and skip pixels, with glPixelZoom
 *   in the same list;
 * - glDrawArrays and glDrawElements of coloured vertex arrays (a colour and vertex array, an
 *   index array), the arrays and the indices rewritten and disabled afterwards;
 * - glPolygonMode(GL_LINE) with glPolygonOffset and glEdgeFlag, glLineStipple with
 *   GL_LINE_STIPPLE, restored to the defaults at the end of the list;
 * - glMap2f + glMapGrid2f + glEvalMesh2 of a coloured bilinear patch, the control points
 *   overwritten afterwards, the map itself redefined outside the list before it is called. */
#include <GL/glut.h>
#include <string.h>

#define W 256
#define H 256

enum { BITMAP_LIST = 1, PIXELS_LIST, ARRAYS_LIST, ELEMENTS_LIST, MODES_LIST, EVAL_LIST };

/* 16x8 glyph, two bytes a row, bits in LSB-first order */
static GLubyte glyph[16];
/* a 24-pixel-wide RGB image of which columns 4..19 of 10 rows are drawn */
static GLubyte image[10][24][3];
static GLfloat colors[6][3];
static GLfloat vertices[6][2];
static GLubyte indices[6];
static GLfloat patch[2][2][3];
static GLfloat patch_colors[2][2][4];

static void fill_data(int after)
{
    int i, j, k;
    for (i = 0; i < 16; i++)
        glyph[i] = after ? 0xFF : (GLubyte)(0x81 | (i * 37 & 0x7E));
    for (i = 0; i < 10; i++)
        for (j = 0; j < 24; j++)
            for (k = 0; k < 3; k++)
                image[i][j][k] = after ? 255 : (GLubyte)((i * 25 + j * 10 + k * 80) & 0xFF);
    for (i = 0; i < 6; i++) {
        colors[i][0] = after ? 1.0f : (i % 3 == 0);
        colors[i][1] = after ? 1.0f : (i % 3 == 1);
        colors[i][2] = after ? 1.0f : (i % 3 == 2);
        vertices[i][0] = after ? 0.0f : 8.0f + 20.0f * (i / 2) + 6.0f * (i % 2);
        vertices[i][1] = after ? 0.0f : 8.0f + 40.0f * (i % 2) + 4.0f * i;
        indices[i] = after ? 0 : (GLubyte)(5 - i);
    }
    for (i = 0; i < 2; i++)
        for (j = 0; j < 2; j++) {
            patch[i][j][0] = after ? 0.0f : 10.0f + 50.0f * i + 10.0f * j;
            patch[i][j][1] = after ? 0.0f : 10.0f + 50.0f * j;
            patch[i][j][2] = 0.0f;
            patch_colors[i][j][0] = after ? 1.0f : (float)i;
            patch_colors[i][j][1] = after ? 1.0f : (float)j;
            patch_colors[i][j][2] = after ? 1.0f : 0.5f;
            patch_colors[i][j][3] = 1.0f;
        }
}

static void compile_lists(void)
{
    fill_data(0);

    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glNewList(BITMAP_LIST, GL_COMPILE);
    glRasterPos2i(8, 8);
    glBitmap(16, 8, 0, 0, 20, 2, glyph);
    glBitmap(16, 8, 0, 0, 0, 0, glyph);
    glEndList();
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);

    glPixelStorei(GL_UNPACK_ROW_LENGTH, 24);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 4);
    glNewList(PIXELS_LIST, GL_COMPILE);
    glPixelZoom(2.0f, 3.0f);
    glRasterPos2i(70, 10);
    glDrawPixels(16, 10, GL_RGB, GL_UNSIGNED_BYTE, image);
    glPixelZoom(1.0f, 1.0f);
    glEndList();
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);

    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);
    glColorPointer(3, GL_FLOAT, 0, colors);
    glVertexPointer(2, GL_FLOAT, 0, vertices);
    glNewList(ARRAYS_LIST, GL_COMPILE);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 6);
    glEndList();
    glNewList(ELEMENTS_LIST, GL_COMPILE);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, indices);
    glEndList();
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);

    glNewList(MODES_LIST, GL_COMPILE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glPolygonOffset(1.0f, 2.0f);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glBegin(GL_QUADS);
    glVertex2f(10.5f, 10.5f);
    glEdgeFlag(GL_FALSE);
    glVertex2f(50.5f, 10.5f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(50.5f, 40.5f);
    glVertex2f(10.5f, 40.5f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glLineStipple(3, 0x33FF);
    glEnable(GL_LINE_STIPPLE);
    glBegin(GL_LINES);
    glVertex2f(5.5f, 50.5f);
    glVertex2f(60.5f, 50.5f);
    glVertex2f(5.5f, 56.5f);
    glVertex2f(60.5f, 60.5f);
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    glLineStipple(1, 0xFFFF);
    glEndList();

    glNewList(EVAL_LIST, GL_COMPILE);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, &patch[0][0][0]);
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, &patch_colors[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glMapGrid2f(6, 0, 1, 5, 0, 1);
    glEvalMesh2(GL_FILL, 0, 6, 0, 5);
    glDisable(GL_MAP2_COLOR_4);
    glDisable(GL_MAP2_VERTEX_3);
    glEndList();

    /* everything the lists read is gone or changed now */
    fill_data(1);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, &patch[0][0][0]);
}

static void at(int panel_x, int panel_y)
{
    glLoadIdentity();
    glTranslatef(64.0f * panel_x, 64.0f * panel_y, 0.0f);
}

static void display(void)
{
    static int compiled;
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    if (!compiled) {
        compile_lists();
        compiled = 1;
    }
    glColor3f(1, 1, 0);
    at(0, 0);
    glCallList(BITMAP_LIST);
    glColor3f(0, 1, 1);
    at(0, 1);
    glCallList(BITMAP_LIST);
    glColor3f(1, 0.5f, 0.25f);
    glTranslatef(3.0f, 20.0f, 0.0f);
    glCallList(BITMAP_LIST);

    at(0, 2);
    glCallList(PIXELS_LIST);

    at(2, 0);
    glCallList(ARRAYS_LIST);
    at(3, 0);
    glCallList(ELEMENTS_LIST);
    /* a second call elsewhere draws the same vertices */
    at(3, 3);
    glCallList(ARRAYS_LIST);

    glColor3f(1, 1, 1);
    at(2, 1);
    glCallList(MODES_LIST);
    /* after the list: filled, unstippled */
    at(2, 2);
    glRectf(10, 10, 30, 30);
    glBegin(GL_LINES);
    glVertex2f(5.5f, 50.5f);
    glVertex2f(60.5f, 50.5f);
    glEnd();

    at(1, 3);
    glCallList(EVAL_LIST);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(W, H);
    glutCreateWindow("list_raster_arrays");
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
