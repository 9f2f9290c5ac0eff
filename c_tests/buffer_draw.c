/* buffer_draw: vertex arrays read from buffer objects (GL 1.5), pointers as offsets. A 4x4
 * grid of cells: glDrawArrays of interleaved colour + position from one buffer; glDrawElements
 * with ubyte, ushort and uint indices in an element buffer (at offsets); glDrawRangeElements;
 * glMultiDrawArrays and glMultiDrawElements (client indices, then offsets into the element
 * buffer); vertices written through glMapBuffer; a glBufferSubData update between two draws;
 * colours from client memory with positions from a buffer; glInterleavedArrays at an offset;
 * glArrayElement in glBegin/glEnd; a display list compiled from a buffer that changes
 * afterwards; glPushClientAttrib restoring the binding and the pointer; a lit fan with normals
 * from the buffer; the ARB names; a 0-offset pointer into a buffer (not NULL). */
#include <GL/glut.h>
#include <string.h>
#include <math.h>

#define OFFSET(bytes) ((const GLvoid *)(size_t)(bytes))

/* A cell's square, centred at (0, 0), half-size 0.8; colour then position. */
static const GLfloat interleaved[] = {
    1, 0, 0, -0.8f, -0.8f,
    0, 1, 0, 0.8f, -0.8f,
    0, 0, 1, 0.8f, 0.8f,
    1, 1, 0, -0.8f, 0.8f,
    1, 0, 1, 0.0f, 0.0f,
    0, 1, 1, 0.0f, -0.9f,
};
#define STRIDE (5 * sizeof(GLfloat))

static GLuint buffers[6];

static void cell(int i)
{
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(-0.75f + 0.5f * (i % 4), 0.75f - 0.5f * (i / 4), 0);
    glScalef(0.22f, 0.22f, 1);
}

static void interleaved_arrays(void)
{
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glColorPointer(3, GL_FLOAT, STRIDE, OFFSET(0));
    glVertexPointer(2, GL_FLOAT, STRIDE, OFFSET(3 * sizeof(GLfloat)));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);
}

static void draws(void)
{
    static const GLubyte ubytes[] = { 9, 9, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4 };
    static const GLushort ushorts[] = { 0, 1, 2, 0, 2, 3 };
    static const GLuint uints[] = { 7, 5, 4, 1, 0, 3, 2 };
    static const GLint firsts[] = { 0, 2 };
    static const GLsizei counts[] = { 3, 3 };
    static const GLubyte lower[] = { 0, 1, 4 }, upper[] = { 2, 3, 4 };
    const GLvoid *client_lists[] = { lower, upper };
    const GLvoid *offsets[] = { OFFSET(4), OFFSET(8) };
    GLsizei twos[] = { 3, 3 };

    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof ubytes, ubytes, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof ushorts + sizeof uints, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, sizeof ushorts, ushorts);
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, sizeof ushorts, sizeof uints, uints);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);

    interleaved_arrays();
    cell(0);
    glDrawArrays(GL_QUADS, 0, 4);
    cell(1);
    glDrawArrays(GL_TRIANGLE_FAN, 4, 2); /* too few: nothing */
    glDrawArrays(GL_TRIANGLES, 3, 3);

    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    cell(2);
    glDrawElements(GL_TRIANGLES, 12, GL_UNSIGNED_BYTE, OFFSET(2));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
    cell(3);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, OFFSET(0));
    cell(4);
    glDrawRangeElements(GL_LINE_LOOP, 0, 7, 6, GL_UNSIGNED_INT, OFFSET(sizeof ushorts + sizeof(GLuint)));
    glDrawRangeElements(GL_POINTS, 0, 4, 1, GL_UNSIGNED_INT, OFFSET(sizeof ushorts + 2 * sizeof(GLuint)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);

    cell(5);
    glMultiDrawArrays(GL_TRIANGLES, firsts, counts, 2);
    cell(6);
    glMultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_BYTE, client_lists, 2);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    cell(7);
    glMultiDrawElements(GL_TRIANGLES, twos, GL_UNSIGNED_BYTE, offsets, 2);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
}

static void mapped_and_updated(void)
{
    GLfloat *p;
    int k;
    glBindBuffer(GL_ARRAY_BUFFER, buffers[3]);
    glBufferData(GL_ARRAY_BUFFER, 16 * 2 * sizeof(GLfloat), NULL, GL_DYNAMIC_DRAW);
    p = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    if (p) {
        for (k = 0; k < 16; k++) {
            p[2 * k] = 0.85f * cosf(k * 0.3927f) * (k & 1 ? 0.5f : 1.0f);
            p[2 * k + 1] = 0.85f * sinf(k * 0.3927f) * (k & 1 ? 0.5f : 1.0f);
        }
    }
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glVertexPointer(2, GL_FLOAT, 0, OFFSET(0));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(1.0f, 0.6f, 0.2f);
    cell(8);
    glDrawArrays(GL_POLYGON, 0, 16);

    {
        static const GLfloat moved[4] = { -0.2f, -0.2f, 0.2f, 0.2f };
        glColor3f(0.2f, 0.4f, 1.0f);
        cell(9);
        glDrawArrays(GL_LINE_LOOP, 0, 16);
        glBindBuffer(GL_ARRAY_BUFFER, buffers[3]);
        glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof moved, moved);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        glColor3f(1, 1, 1);
        glDrawArrays(GL_LINE_STRIP, 0, 4);
    }

    {
        static const GLubyte colours[16 * 3] = {
            255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0, 255, 0, 255, 0, 255, 255, 128, 128, 128, 255, 128, 0,
            255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0, 255, 0, 255, 0, 255, 255, 128, 128, 128, 255, 128, 0,
        };
        glColorPointer(3, GL_UNSIGNED_BYTE, 0, colours);
        glEnableClientState(GL_COLOR_ARRAY);
        glShadeModel(GL_SMOOTH);
        cell(10);
        glDrawArrays(GL_TRIANGLE_FAN, 0, 16);
    }
}

static void interleaved_list_and_attrib(void)
{
    GLuint list = glGenLists(1);
    int k;
    glBindBuffer(GL_ARRAY_BUFFER, buffers[4]);
    glBufferData(GL_ARRAY_BUFFER, 8 + sizeof interleaved, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 8, sizeof interleaved, interleaved);
    glInterleavedArrays(GL_C3F_V3F, 0, OFFSET(8)); /* reads 6 floats a vertex: colour, then xyz */
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    cell(11);
    glDrawArrays(GL_TRIANGLES, 0, 3);

    interleaved_arrays();
    cell(12);
    glBegin(GL_TRIANGLE_STRIP);
    for (k = 0; k < 4; k++)
        glArrayElement(k ^ (k >> 1));
    glEnd();

    glNewList(list, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEndList();
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    {
        static const GLfloat far[2] = { 5.0f, 5.0f };
        glBufferSubData(GL_ARRAY_BUFFER, 3 * sizeof(GLfloat), sizeof far, far);
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    cell(13);
    glCallList(list); /* the compile-time vertices */
    glDrawArrays(GL_POINTS, 1, 3);

    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[3]);
    glVertexPointer(2, GL_FLOAT, 0, OFFSET(0));
    glDisableClientState(GL_COLOR_ARRAY);
    glPopClientAttrib();
    cell(14);
    glDrawArrays(GL_TRIANGLES, 1, 3); /* the interleaved buffer again, with colours */
    glDeleteLists(list, 1);
}

static void lit_fan(void)
{
    GLfloat data[10 * 6];
    GLfloat light[4] = { 0.3f, 0.5f, 1.0f, 0.0f };
    int k;
    for (k = 0; k < 10; k++) {
        float a = k * 0.6981f;
        data[6 * k + 0] = 0.6f * cosf(a);
        data[6 * k + 1] = 0.6f * sinf(a);
        data[6 * k + 2] = 0.8f;
        data[6 * k + 3] = 0.9f * cosf(a);
        data[6 * k + 4] = 0.9f * sinf(a);
        data[6 * k + 5] = 0.0f;
    }
    data[0] = 0; data[1] = 0; data[2] = 1; data[3] = 0; data[4] = 0;
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, buffers[5]);
    glBufferDataARB(GL_ARRAY_BUFFER_ARB, sizeof data, data, GL_STATIC_DRAW_ARB);
    glNormalPointer(GL_FLOAT, 6 * sizeof(GLfloat), OFFSET(0));
    glVertexPointer(3, GL_FLOAT, 6 * sizeof(GLfloat), OFFSET(3 * sizeof(GLfloat)));
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, 0);
    glDisableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    cell(15);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 10);
    glDisable(GL_LIGHTING);
    glDisableClientState(GL_NORMAL_ARRAY);
}

static void display(void)
{
    glClearColor(0.1f, 0.1f, 0.12f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(4);
    glGenBuffers(6, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof interleaved, interleaved, GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    draws();
    mapped_and_updated();
    interleaved_list_and_attrib();
    lit_fan();
    glDeleteBuffers(6, buffers);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("buffer_draw");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
