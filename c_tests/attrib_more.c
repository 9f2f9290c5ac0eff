/* attrib_more: the newer state in glPushAttrib/glPopAttrib and glPushClientAttrib groups. Each
 * panel sets a state, pushes its group, changes the state (and often draws with the change, to
 * show it took), pops, and draws again: the second drawing must use the state from before the
 * push.
 *   row 0: GL_POLYGON_BIT (polygon mode and offset), GL_LINE_BIT (stipple pattern, repeat and
 *          enable), GL_PIXEL_MODE_BIT (zoom and red scale), GL_CURRENT_BIT (raster position,
 *          raster colour, raster validity, current colour)
 *   row 1: GL_EVAL_BIT (grid and map enable; the control points are in no group, so the map
 *          defined inside the push stays), GL_ENABLE_BIT (line stipple, polygon offset
 *          and map enables), GL_ACCUM_BUFFER_BIT (accum clear value), GL_CLIENT_VERTEX_ARRAY_BIT
 *          (array pointers, sizes, strides and enables)
 *   row 2: GL_CLIENT_PIXEL_STORE_BIT (unpack row length and skip pixels), a push/pop that does
 *          not name GL_POLYGON_BIT (the mode stays changed), GL_ALL_ATTRIB_BITS over a
 *          display list that changes them all */
#include <GL/glut.h>

#define W 256
#define H 192

static const GLubyte arrow[8] = { 0x18, 0x18, 0x18, 0x18, 0xFF, 0x7E, 0x3C, 0x18 };
static GLubyte image[8][16][3];
static const GLfloat strip_a[8] = { 8, 8, 24, 8, 8, 40, 24, 40 };
static const GLfloat strip_b[12] = { 40, 8, 0, 56, 8, 0, 40, 56, 0, 56, 56, 0 };
static const GLfloat cols_a[12] = { 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0 };
static const GLfloat patch_a[12] = { 6, 6, 0, 6, 30, 0, 30, 6, 0, 30, 30, 0 };
static const GLfloat patch_b[12] = { 34, 34, 0, 34, 58, 0, 58, 34, 0, 50, 60, 0 };

static void at(int x, int y)
{
    glLoadIdentity();
    glTranslatef(64.0f * x, 64.0f * y, 0.0f);
}

static void polygon_bit(void)
{
    at(0, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPushAttrib(GL_POLYGON_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glPolygonOffset(4.0f, 8.0f);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glColor3f(1, 0, 0);
    glRectf(4.5f, 4.5f, 28.5f, 58.5f);
    glPopAttrib();
    glColor3f(0, 1, 0);
    glRectf(34, 4, 58, 58);
}

static void line_bit(void)
{
    at(1, 0);
    glLineStipple(2, 0x0F0F);
    glEnable(GL_LINE_STIPPLE);
    glPushAttrib(GL_LINE_BIT);
    glLineStipple(1, 0x5555);
    glDisable(GL_LINE_STIPPLE);
    glColor3f(1, 1, 0);
    glBegin(GL_LINES);
    glVertex2f(4.5f, 10.5f);
    glVertex2f(60.5f, 10.5f);
    glEnd();
    glPopAttrib();
    glColor3f(0, 1, 1);
    glBegin(GL_LINES);
    glVertex2f(4.5f, 30.5f);
    glVertex2f(60.5f, 30.5f);
    glVertex2f(4.5f, 40.5f);
    glVertex2f(60.5f, 58.5f);
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    glLineStipple(1, 0xFFFF);
}

static void pixel_mode_bit(void)
{
    at(2, 0);
    glPixelZoom(2.0f, 2.0f);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPixelZoom(1.0f, 3.0f);
    glPixelTransferf(GL_RED_SCALE, 0.0f);
    glRasterPos2i(4, 4);
    glDrawPixels(16, 8, GL_RGB, GL_UNSIGNED_BYTE, image);
    glPopAttrib();
    glRasterPos2i(24, 30);
    glDrawPixels(16, 8, GL_RGB, GL_UNSIGNED_BYTE, image);
    glPixelZoom(1.0f, 1.0f);
}

static void current_bit(void)
{
    at(3, 0);
    glColor3f(1, 0.5f, 0);
    glRasterPos2i(6, 6);
    glPushAttrib(GL_CURRENT_BIT);
    glColor3f(0, 0, 1);
    glRasterPos2i(40, 40);
    glBitmap(8, 8, 0, 0, 0, 0, arrow);
    glRasterPos2i(1000, 1000); /* invalid */
    glPopAttrib();
    /* raster position (6, 6), orange, valid; the current colour orange */
    glBitmap(8, 8, 0, 0, 12, 0, arrow);
    glBitmap(8, 8, 0, 0, 0, 0, arrow);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    glVertex2f(10.5f, 24.5f);
    glVertex2f(50.5f, 24.5f);
    glVertex2f(30.5f, 36.5f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

static void eval_bit(void)
{
    at(0, 1);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, patch_a);
    glMapGrid2f(4, 0, 1, 4, 0, 1);
    glEnable(GL_MAP2_VERTEX_3);
    glPushAttrib(GL_EVAL_BIT);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, patch_b);
    glMapGrid2f(2, 0, 1, 2, 0, 1);
    glColor3f(1, 0, 1);
    glEvalMesh2(GL_LINE, 0, 2, 0, 2);
    glDisable(GL_MAP2_VERTEX_3);
    glPopAttrib();
    glColor3f(1, 1, 1);
    glEvalMesh2(GL_LINE, 0, 4, 0, 4); /* patch_b's map on patch_a's grid */
    glDisable(GL_MAP2_VERTEX_3);
}

static void enable_bit(void)
{
    at(1, 1);
    glLineStipple(1, 0x00FF);
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_LINE_STIPPLE);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    glPopAttrib();
    glColor3f(0.5f, 1, 0.5f);
    glBegin(GL_LINES); /* solid: the stipple was off */
    glVertex2f(4.5f, 20.5f);
    glVertex2f(60.5f, 20.5f);
    glEnd();
    glEvalMesh2(GL_FILL, 0, 4, 0, 4); /* draws nothing: the map is off again */
    glLineStipple(1, 0xFFFF);
}

static void accum_bit(void)
{
    at(2, 1);
    glClearAccum(0.25f, 0.5f, 0.75f, 1.0f);
    glPushAttrib(GL_ACCUM_BUFFER_BIT);
    glClearAccum(1.0f, 0.0f, 0.0f, 1.0f);
    glPopAttrib();
    glEnable(GL_SCISSOR_TEST);
    glScissor(128 + 8, 64 + 8, 48, 48);
    glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_RETURN, 1.0f);
    glDisable(GL_SCISSOR_TEST);
}

static void client_vertex_array_bit(void)
{
    at(3, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, strip_a);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glVertexPointer(3, GL_FLOAT, 0, strip_b);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(3, GL_FLOAT, 0, cols_a);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glPopClientAttrib();
    glColor3f(0.6f, 0.6f, 0.6f);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4); /* strip_a, grey: the colour array is off again */
    glDisableClientState(GL_VERTEX_ARRAY);
}

static void client_pixel_store_bit(void)
{
    at(0, 2);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 16);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 8);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glRasterPos2i(4, 4);
    glDrawPixels(8, 8, GL_RGB, GL_UNSIGNED_BYTE, image);
    glPopClientAttrib();
    glRasterPos2i(30, 30);
    glDrawPixels(16, 8, GL_RGB, GL_UNSIGNED_BYTE, image);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

static void unnamed_group_stays(void)
{
    at(1, 2);
    glPushAttrib(GL_LINE_BIT | GL_CURRENT_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glPopAttrib();
    glColor3f(1, 0.3f, 0.3f);
    glRectf(8.5f, 8.5f, 56.5f, 40.5f); /* outlined: GL_POLYGON_BIT was not pushed */
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

static void all_bits_over_list(void)
{
    at(2, 2);
    glNewList(1, GL_COMPILE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glLineStipple(1, 0x0101);
    glEnable(GL_LINE_STIPPLE);
    glPixelZoom(4.0f, 4.0f);
    glColor3f(0, 0, 1);
    glRasterPos2i(50, 50);
    glEndList();
    glColor3f(1, 1, 1);
    glRasterPos2i(4, 40);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glCallList(1);
    glPopAttrib();
    glDrawPixels(16, 8, GL_RGB, GL_UNSIGNED_BYTE, image);
    glRectf(4, 4, 30, 30);
    glBegin(GL_LINES);
    glVertex2f(34.5f, 10.5f);
    glVertex2f(60.5f, 30.5f);
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    polygon_bit();
    line_bit();
    pixel_mode_bit();
    current_bit();
    eval_bit();
    enable_bit();
    accum_bit();
    client_vertex_array_bit();
    client_pixel_store_bit();
    unnamed_group_stays();
    all_bits_over_list();
    glFlush();
}

int main(int argc, char **argv)
{
    int i, j, k;
    for (i = 0; i < 8; i++)
        for (j = 0; j < 16; j++)
            for (k = 0; k < 3; k++)
                image[i][j][k] = (GLubyte)(40 + i * 25 + j * 9 * (k + 1));
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM);
    glutInitWindowSize(W, H);
    glutCreateWindow("attrib_more");
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
