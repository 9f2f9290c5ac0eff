/* raster_state (text mode): the raster position state read back with glGet after glRasterPos
 * (window coordinates, validity when clipped, the current and the lit raster colour, what
 * glBitmap's move does), glPixelZoom/glPixelTransfer values, the vertex array state and
 * glGetPointerv, and the GL errors of bad array, pixel and raster calls. Printed under glint
 * and under OSMesa; the two outputs must be equal. */
#include <GL/glut.h>
#include <stdio.h>

static void print_raster(const char *what)
{
    GLfloat pos[4], color[4];
    GLboolean valid;
    glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
    glGetFloatv(GL_CURRENT_RASTER_COLOR, color);
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    printf("%-28s valid %d pos %.4f %.4f %.4f %.4f color %.3f %.3f %.3f %.3f\n", what, valid,
        pos[0], pos[1], pos[2], pos[3], color[0], color[1], color[2], color[3]);
}

static void print_error(const char *what)
{
    printf("%-28s error 0x%04X\n", what, glGetError());
}

static void display(void)
{
    static GLfloat verts[12];
    static const GLfloat light_pos[4] = { 0, 0, 1, 0 };
    GLvoid *p = NULL;
    GLint i[4];
    GLfloat f[2];
    print_raster("initial");
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 100, 0, 80, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glColor3f(0.25f, 0.5f, 0.75f);
    glRasterPos2i(10, 20);
    print_raster("glRasterPos2i(10, 20)");
    glRasterPos3f(12.5f, 30.25f, 0.5f);
    print_raster("glRasterPos3f z 0.5");
    glRasterPos4f(20, 20, 0, 2);
    print_raster("glRasterPos4f w 2");
    glBitmap(0, 0, 0, 0, 7.5f, -3.25f, NULL);
    print_raster("after glBitmap move");
    glRasterPos2i(-5, 10);
    print_raster("clipped");
    glBitmap(0, 0, 0, 0, 7.5f, -3.25f, NULL);
    print_raster("clipped, after move");
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glNormal3f(0, 0.6f, 0.8f);
    glRasterPos2i(50, 50);
    print_raster("lit");
    glDisable(GL_LIGHTING);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(3, 4, 0);
    glRasterPos2i(50, 50);
    print_raster("translated");
    glLoadIdentity();

    glPixelZoom(2, -1.5f);
    glGetFloatv(GL_ZOOM_X, f);
    glGetFloatv(GL_ZOOM_Y, f + 1);
    printf("zoom %.2f %.2f\n", f[0], f[1]);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferi(GL_INDEX_SHIFT, 2);
    glGetFloatv(GL_RED_SCALE, f);
    glGetIntegerv(GL_INDEX_SHIFT, i);
    printf("red scale %.2f index shift %d\n", f[0], i[0]);
    glPixelZoom(1, 1);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferi(GL_INDEX_SHIFT, 0);

    glVertexPointer(3, GL_FLOAT, 16, verts);
    glGetIntegerv(GL_VERTEX_ARRAY_SIZE, i);
    glGetIntegerv(GL_VERTEX_ARRAY_TYPE, i + 1);
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, i + 2);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    printf("vertex array size %d type 0x%04X stride %d pointer ok %d\n", i[0], i[1], i[2], p == (GLvoid *)verts);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, verts);
    glGetIntegerv(GL_COLOR_ARRAY_SIZE, i);
    glGetIntegerv(GL_COLOR_ARRAY_TYPE, i + 1);
    printf("color array size %d type 0x%04X\n", i[0], i[1]);
    glInterleavedArrays(GL_C4F_N3F_V3F, 0, verts);
    printf("interleaved: vertex %d normal %d color %d texcoord %d\n", glIsEnabled(GL_VERTEX_ARRAY),
        glIsEnabled(GL_NORMAL_ARRAY), glIsEnabled(GL_COLOR_ARRAY), glIsEnabled(GL_TEXTURE_COORD_ARRAY));
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, i);
    glGetIntegerv(GL_COLOR_ARRAY_STRIDE, i + 1);
    glGetPointerv(GL_NORMAL_ARRAY_POINTER, &p);
    printf("interleaved strides %d %d normal offset %d\n", i[0], i[1], (int)((char *)p - (char *)verts));
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    print_error("no error so far");

    /* the current colour and normal after array draws: glDrawArrays leaves them, while
     * glArrayElement is the glColor/glNormal calls it stands for */
    {
        static const GLfloat pts[2][2] = { { 10, 10 }, { 20, 10 } };
        static const GLubyte cols[2][4] = { { 255, 0, 0, 255 }, { 0, 255, 0, 255 } };
        static const GLfloat norms[2][3] = { { 1, 0, 0 }, { 0, 1, 0 } };
        GLfloat c[4], n[3];
        glColor4f(0.25f, 0.25f, 0.25f, 1);
        glNormal3f(0, 0, 1);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glVertexPointer(2, GL_FLOAT, 0, pts);
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, cols);
        glNormalPointer(GL_FLOAT, 0, norms);
        glDrawArrays(GL_POINTS, 0, 2);
        glGetFloatv(GL_CURRENT_COLOR, c);
        glGetFloatv(GL_CURRENT_NORMAL, n);
        printf("after glDrawArrays: color %.3f %.3f %.3f normal %.1f %.1f %.1f\n", c[0], c[1], c[2], n[0], n[1], n[2]);
        glBegin(GL_POINTS);
        glArrayElement(1);
        glEnd();
        glGetFloatv(GL_CURRENT_COLOR, c);
        glGetFloatv(GL_CURRENT_NORMAL, n);
        printf("after glArrayElement: color %.3f %.3f %.3f normal %.1f %.1f %.1f\n", c[0], c[1], c[2], n[0], n[1], n[2]);
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_COLOR_ARRAY);
        glDisableClientState(GL_NORMAL_ARRAY);
    }

    glVertexPointer(1, GL_FLOAT, 0, verts);
    print_error("glVertexPointer size 1");
    glVertexPointer(3, GL_UNSIGNED_BYTE, 0, verts);
    print_error("glVertexPointer ubyte");
    glColorPointer(3, GL_FLOAT, -4, verts);
    print_error("glColorPointer stride -4");
    glDrawArrays(GL_TRIANGLES, 0, -1);
    print_error("glDrawArrays count -1");
    glDrawArrays(0x1234, 0, 3);
    print_error("glDrawArrays bad mode");
    glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, verts);
    print_error("glDrawElements float");
    glInterleavedArrays(GL_RGB, 0, verts);
    print_error("glInterleavedArrays GL_RGB");
    glDrawPixels(1, 1, GL_RGB, GL_BITMAP, verts);
    print_error("glDrawPixels RGB BITMAP");
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, verts);
    print_error("glDrawPixels RGBA 565");
    glDrawPixels(-1, 1, GL_RGB, GL_UNSIGNED_BYTE, verts);
    print_error("glDrawPixels width -1");
    glReadPixels(0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, verts);
    print_error("glReadPixels bad format");
    glCopyPixels(0, 0, 1, 1, GL_RGB);
    print_error("glCopyPixels GL_RGB");
    glBitmap(-1, 1, 0, 0, 0, 0, NULL);
    print_error("glBitmap width -1");
    glPixelTransferf(GL_ZOOM_X, 1);
    print_error("glPixelTransfer GL_ZOOM_X");
    glBegin(GL_POINTS);
    glRasterPos2i(1, 1);
    glEnd();
    print_error("glRasterPos in glBegin");
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(100, 80);
    glutCreateWindow("raster_state");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
