/* array_draw: glDrawArrays, glDrawElements (ubyte, ushort and uint indices) and glArrayElement
 * inside glBegin/glEnd, with colour and normal arrays of several types and strides, lit with
 * GL_COLOR_MATERIAL, plus an unlit row using the current colour for a disabled colour array. */
#include <GL/glut.h>

/* a 4x4 grid of vertices: x, y, z as floats with a padding float (stride 16 bytes) */
static GLfloat grid[16][4];
static GLubyte grid_colors[16][4];
static GLbyte grid_normals[16][3];
static GLshort strip[10][2];
static GLdouble strip_colors[10][3];

static void build(void)
{
    int i, j;
    for (j = 0; j < 4; j++)
        for (i = 0; i < 4; i++) {
            int k = j * 4 + i;
            grid[k][0] = i * 0.4f - 0.6f;
            grid[k][1] = j * 0.4f - 0.6f;
            grid[k][2] = (i == 1 || i == 2) && (j == 1 || j == 2) ? 0.3f : 0.0f;
            grid[k][3] = 99.0f; /* skipped by the stride */
            grid_colors[k][0] = (GLubyte)(60 * i + 40);
            grid_colors[k][1] = (GLubyte)(60 * j + 40);
            grid_colors[k][2] = (GLubyte)(200 - 40 * i);
            grid_colors[k][3] = 255;
            grid_normals[k][0] = (GLbyte)((i - 1) * 40);
            grid_normals[k][1] = (GLbyte)((j - 2) * 30);
            grid_normals[k][2] = 100;
        }
    for (i = 0; i < 10; i++) {
        strip[i][0] = (GLshort)(10 + i * 12);
        strip[i][1] = (GLshort)(i % 2 ? 40 : 10);
        strip_colors[i][0] = i / 9.0;
        strip_colors[i][1] = 1.0 - i / 9.0;
        strip_colors[i][2] = 0.5;
    }
}

static void lit_grid(void)
{
    static const GLubyte quads8[] = { 0, 1, 5, 4, 1, 2, 6, 5, 2, 3, 7, 6 };
    static const GLushort quads16[] = { 4, 5, 9, 8, 5, 6, 10, 9, 6, 7, 11, 10 };
    static const GLuint tris32[] = { 8, 9, 13, 8, 13, 12, 9, 10, 14, 9, 14, 13, 10, 11, 15, 10, 15, 14 };
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_DEPTH_TEST);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 4 * sizeof(GLfloat), grid);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, grid_colors);
    glNormalPointer(GL_BYTE, 0, grid_normals);
    glDrawElements(GL_QUADS, 12, GL_UNSIGNED_BYTE, quads8);
    glDrawElements(GL_QUADS, 12, GL_UNSIGNED_SHORT, quads16);
    glDrawElements(GL_TRIANGLES, 18, GL_UNSIGNED_INT, tris32);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
}

static void unlit(void)
{
    int i;
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glDisableClientState(GL_NORMAL_ARRAY);
    /* a smooth strip from short vertices and double colours */
    glVertexPointer(2, GL_SHORT, 0, strip);
    glColorPointer(3, GL_DOUBLE, 0, strip_colors);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 10);
    /* the same strip shifted up, through glArrayElement */
    glTranslatef(0, 40, 0);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 9; i >= 0; i--)
        glArrayElement(i);
    glEnd();
    /* colour array off: the current colour (set by the last glArrayElement) is used */
    glDisableClientState(GL_COLOR_ARRAY);
    glTranslatef(130, -40, 0);
    glDrawArrays(GL_LINE_STRIP, 0, 10);
    glColor3f(1, 1, 0);
    glTranslatef(0, 40, 0);
    glDrawArrays(GL_POINTS, 2, 7);
    /* signed byte and short colours (x / 127 and x / 32767 in softpipe's array fetch), drawn
     * by glDrawArrays and, above, through glArrayElement */
    {
        static const GLbyte bcol[4][3] = { { 64, 0, 127 }, { 100, 33, 0 }, { 1, 127, 77 }, { 50, 50, 50 } };
        static const GLshort scol[4][4] = { { 16384, 0, 32767, 32767 }, { 1000, 20000, 300, 32767 },
            { 32767, 12345, 0, 32767 }, { 8191, 8191, 8191, 32767 } };
        static const GLint quad[4][2] = { { 0, 0 }, { 20, 0 }, { 20, 20 }, { 0, 20 } };
        glLoadIdentity();
        glTranslatef(10, 200, 0);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(2, GL_INT, 0, quad);
        glColorPointer(3, GL_BYTE, 0, bcol);
        glDrawArrays(GL_QUADS, 0, 4);
        glTranslatef(0, 25, 0);
        glBegin(GL_QUADS);
        for (i = 0; i < 4; i++)
            glArrayElement(i);
        glEnd();
        glTranslatef(30, -25, 0);
        glColorPointer(4, GL_SHORT, 0, scol);
        glDrawArrays(GL_QUADS, 0, 4);
        glTranslatef(0, 25, 0);
        glBegin(GL_QUADS);
        for (i = 0; i < 4; i++)
            glArrayElement(i);
        glEnd();
        glDisableClientState(GL_COLOR_ARRAY);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0, 0.25f, 0);
    glRotatef(-25, 1, 0, 0);
    lit_grid();
    unlit();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("array_draw");
    build();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
