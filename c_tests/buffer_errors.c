/* buffer_errors: the errors and state of GL 1.5's buffer objects, each call followed by
 * glGetError: names, bindings, glBufferData/glBufferSubData/glGetBufferSubData ranges, mapping,
 * glGetBufferParameteriv and glGetBufferPointerv, deleting bound and mapped buffers, the array
 * bindings glVertexPointer takes, glPushClientAttrib, the ARB names, and the element limits.
 * Text mode: the printed lines must be identical on glint and on OSMesa. */
#include <GL/glut.h>
#include <stdio.h>
#include <string.h>

static int line_number;

static void report(const char *what)
{
    GLenum e = glGetError();
    printf("%3d %-70s 0x%04X\n", ++line_number, what, e);
}

#define CHECK(call) do { call; report(#call); } while (0)

static void print_int(const char *name, GLenum pname)
{
    GLint v = -7;
    glGetIntegerv(pname, &v);
    printf("    %s = %d (error 0x%04X)\n", name, v, glGetError());
}

static void print_buffer(const char *name, GLenum target)
{
    GLint size = -7, usage = -7, access = -7, mapped = -7;
    void *pointer = (void *)1;
    glGetBufferParameteriv(target, GL_BUFFER_SIZE, &size);
    glGetBufferParameteriv(target, GL_BUFFER_USAGE, &usage);
    glGetBufferParameteriv(target, GL_BUFFER_ACCESS, &access);
    glGetBufferParameteriv(target, GL_BUFFER_MAPPED, &mapped);
    glGetBufferPointerv(target, GL_BUFFER_MAP_POINTER, &pointer);
    printf("    %s: size %d, usage 0x%04X, access 0x%04X, mapped %d, pointer %s (error 0x%04X)\n", name, size, usage,
           access, mapped, pointer ? "set" : "NULL", glGetError());
}

static void names(void)
{
    GLuint b[3] = { 0, 0, 0 };
    printf("-- names and bindings\n");
    CHECK(glGenBuffers(-1, b));
    CHECK(glGenBuffers(3, b));
    printf("    names %u %u %u, glIsBuffer(first) before binding = %d\n", b[0], b[1], b[2], glIsBuffer(b[0]));
    CHECK(glBindBuffer(GL_ARRAY_BUFFER, b[0]));
    printf("    glIsBuffer(first) after binding = %d, glIsBuffer(0) = %d\n", glIsBuffer(b[0]), glIsBuffer(0));
    CHECK(glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]));
    CHECK(glBindBuffer(GL_TEXTURE_2D, b[1]));
    CHECK(glBindBuffer(GL_ARRAY_BUFFER, 55));
    printf("    glIsBuffer(55) = %d\n", glIsBuffer(55));
    print_int("GL_ARRAY_BUFFER_BINDING", GL_ARRAY_BUFFER_BINDING);
    print_int("GL_ELEMENT_ARRAY_BUFFER_BINDING", GL_ELEMENT_ARRAY_BUFFER_BINDING);
    print_buffer("fresh buffer 55", GL_ARRAY_BUFFER);
    CHECK(glDeleteBuffers(-1, b));
    CHECK(glDeleteBuffers(1, b + 1));
    print_int("GL_ELEMENT_ARRAY_BUFFER_BINDING after deleting it", GL_ELEMENT_ARRAY_BUFFER_BINDING);
    printf("    glIsBuffer(deleted) = %d\n", glIsBuffer(b[1]));
    CHECK(glGenBuffers(1, b + 1));
    printf("    a new name after deleting: %u\n", b[1]);
    CHECK(glDeleteBuffers(3, b));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
}

static void data(void)
{
    static const GLubyte bytes[16] = { 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16 };
    GLubyte back[16];
    GLuint b = 0;
    int i;
    printf("-- data\n");
    CHECK(glBufferData(GL_ARRAY_BUFFER, 16, bytes, GL_STATIC_DRAW));
    CHECK(glBufferSubData(GL_ARRAY_BUFFER, 0, 4, bytes));
    CHECK(glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, back));
    print_buffer("buffer 0 bound", GL_ARRAY_BUFFER);
    glGenBuffers(1, &b);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    CHECK(glBufferData(GL_ARRAY_BUFFER, -1, bytes, GL_STATIC_DRAW));
    CHECK(glBufferData(GL_ARRAY_BUFFER, 16, bytes, GL_TEXTURE_2D));
    CHECK(glBufferData(GL_ARRAY_BUFFER, -1, bytes, GL_TEXTURE_2D));
    CHECK(glBufferData(GL_TEXTURE_2D, 16, bytes, GL_STATIC_DRAW));
    CHECK(glBufferData(GL_ARRAY_BUFFER, 16, bytes, GL_STREAM_READ));
    print_buffer("after glBufferData(16, GL_STREAM_READ)", GL_ARRAY_BUFFER);
    CHECK(glBufferData(GL_ARRAY_BUFFER, 16, bytes, GL_DYNAMIC_COPY));
    CHECK(glBufferSubData(GL_ARRAY_BUFFER, 12, 4, bytes));
    CHECK(glBufferSubData(GL_ARRAY_BUFFER, 13, 4, bytes));
    CHECK(glBufferSubData(GL_ARRAY_BUFFER, -1, 4, bytes));
    CHECK(glBufferSubData(GL_ARRAY_BUFFER, 0, -1, bytes));
    CHECK(glBufferSubData(GL_ARRAY_BUFFER, 16, 0, bytes));
    CHECK(glBufferSubData(GL_TEXTURE_2D, 0, 4, bytes));
    memset(back, 0, sizeof back);
    CHECK(glGetBufferSubData(GL_ARRAY_BUFFER, 0, 16, back));
    printf("    read back:");
    for (i = 0; i < 16; i++)
        printf(" %d", back[i]);
    printf("\n");
    CHECK(glGetBufferSubData(GL_ARRAY_BUFFER, 8, 9, back));
    CHECK(glGetBufferSubData(GL_ARRAY_BUFFER, -2, 4, back));
    CHECK(glGetBufferSubData(GL_ARRAY_BUFFER, 0, -4, back));
    CHECK(glBufferData(GL_ARRAY_BUFFER, 0, NULL, GL_STATIC_DRAW));
    print_buffer("after glBufferData(0, NULL)", GL_ARRAY_BUFFER);
    CHECK(glBufferData(GL_ARRAY_BUFFER, 8, NULL, GL_STREAM_DRAW));
    print_buffer("after glBufferData(8, NULL)", GL_ARRAY_BUFFER);
    CHECK(glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_TEXTURE_2D, &i));
    CHECK(glGetBufferParameteriv(GL_TEXTURE_2D, GL_BUFFER_SIZE, &i));
    CHECK(glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, (void **)&i));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &b);
}

static void mapping(void)
{
    static const GLfloat floats[4] = { 0.5f, 1.5f, 2.5f, 3.5f };
    GLfloat back[4] = { 0, 0, 0, 0 };
    GLuint b = 0;
    GLfloat *p;
    GLboolean unmapped;
    printf("-- mapping\n");
    glGenBuffers(1, &b);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    p = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE);
    report("glMapBuffer of a buffer with no data store");
    printf("    pointer %s\n", p ? "set" : "NULL");
    if (p)
        glUnmapBuffer(GL_ARRAY_BUFFER);
    glGetError();
    glBufferData(GL_ARRAY_BUFFER, sizeof floats, floats, GL_DYNAMIC_DRAW);
    CHECK(glMapBuffer(GL_ARRAY_BUFFER, GL_TEXTURE_2D));
    CHECK(glMapBuffer(GL_TEXTURE_2D, GL_READ_ONLY));
    p = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE);
    report("glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE)");
    printf("    mapped: %s, values %g %g %g %g, aligned %d\n", p ? "set" : "NULL", p ? p[0] : -1, p ? p[1] : -1,
           p ? p[2] : -1, p ? p[3] : -1, p ? (int)(((size_t)p & 15) == 0) : -1);
    print_buffer("mapped", GL_ARRAY_BUFFER);
    CHECK(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY));
    CHECK(glBufferSubData(GL_ARRAY_BUFFER, 0, 4, floats));
    CHECK(glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, back));
    if (p)
        p[1] = 42.0f;
    unmapped = glUnmapBuffer(GL_ARRAY_BUFFER);
    report("glUnmapBuffer(GL_ARRAY_BUFFER)");
    printf("    returned %d\n", unmapped);
    unmapped = glUnmapBuffer(GL_ARRAY_BUFFER);
    report("glUnmapBuffer(GL_ARRAY_BUFFER) again");
    printf("    returned %d\n", unmapped);
    CHECK(glUnmapBuffer(GL_TEXTURE_2D));
    CHECK(glGetBufferSubData(GL_ARRAY_BUFFER, 0, sizeof back, back));
    printf("    after writing through the map: %g %g %g %g\n", back[0], back[1], back[2], back[3]);
    p = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    report("glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY)");
    CHECK(glBufferData(GL_ARRAY_BUFFER, 8, floats, GL_STATIC_DRAW));
    print_buffer("glBufferData while mapped", GL_ARRAY_BUFFER);
    p = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
    report("glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY)");
    CHECK(glDeleteBuffers(1, &b));
    print_int("GL_ARRAY_BUFFER_BINDING after deleting the mapped buffer", GL_ARRAY_BUFFER_BINDING);
    (void)p;
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    CHECK(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY));
    CHECK(glUnmapBuffer(GL_ARRAY_BUFFER));
}

static void arrays(void)
{
    static const GLfloat floats[8] = { 0 };
    GLuint b[2] = { 0, 0 };
    void *pointer = NULL;
    printf("-- array bindings\n");
    glGenBuffers(2, b);
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof floats, floats, GL_STATIC_DRAW);
    CHECK(glVertexPointer(2, GL_FLOAT, 0, (void *)8));
    glBindBuffer(GL_ARRAY_BUFFER, b[1]);
    CHECK(glColorPointer(4, GL_UNSIGNED_BYTE, 0, (void *)4));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    CHECK(glNormalPointer(GL_FLOAT, 0, floats));
    print_int("GL_VERTEX_ARRAY_BUFFER_BINDING", GL_VERTEX_ARRAY_BUFFER_BINDING);
    print_int("GL_COLOR_ARRAY_BUFFER_BINDING", GL_COLOR_ARRAY_BUFFER_BINDING);
    print_int("GL_NORMAL_ARRAY_BUFFER_BINDING", GL_NORMAL_ARRAY_BUFFER_BINDING);
    print_int("GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING", GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING);
    print_int("GL_INDEX_ARRAY_BUFFER_BINDING", GL_INDEX_ARRAY_BUFFER_BINDING);
    print_int("GL_EDGE_FLAG_ARRAY_BUFFER_BINDING", GL_EDGE_FLAG_ARRAY_BUFFER_BINDING);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &pointer);
    printf("    GL_VERTEX_ARRAY_POINTER = %ld\n", (long)(size_t)pointer);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glBindBuffer(GL_ARRAY_BUFFER, b[1]);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[0]);
    glVertexPointer(3, GL_FLOAT, 0, (void *)0);
    print_int("GL_ARRAY_BUFFER_BINDING inside the push", GL_ARRAY_BUFFER_BINDING);
    print_int("GL_VERTEX_ARRAY_BUFFER_BINDING inside the push", GL_VERTEX_ARRAY_BUFFER_BINDING);
    glPopClientAttrib();
    print_int("GL_ARRAY_BUFFER_BINDING after the pop", GL_ARRAY_BUFFER_BINDING);
    print_int("GL_ELEMENT_ARRAY_BUFFER_BINDING after the pop", GL_ELEMENT_ARRAY_BUFFER_BINDING);
    print_int("GL_VERTEX_ARRAY_BUFFER_BINDING after the pop", GL_VERTEX_ARRAY_BUFFER_BINDING);
    print_int("GL_VERTEX_ARRAY_SIZE after the pop", GL_VERTEX_ARRAY_SIZE);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glBindBuffer(GL_ARRAY_BUFFER, b[1]);
    glPopClientAttrib();
    print_int("GL_ARRAY_BUFFER_BINDING after a pixel-store pop", GL_ARRAY_BUFFER_BINDING);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    CHECK(glDeleteBuffers(1, b));
    print_int("GL_VERTEX_ARRAY_BUFFER_BINDING after deleting its buffer", GL_VERTEX_ARRAY_BUFFER_BINDING);
    print_int("GL_COLOR_ARRAY_BUFFER_BINDING", GL_COLOR_ARRAY_BUFFER_BINDING);
    glDeleteBuffers(1, b + 1);
    print_int("GL_COLOR_ARRAY_BUFFER_BINDING after deleting its buffer", GL_COLOR_ARRAY_BUFFER_BINDING);
    glVertexPointer(4, GL_FLOAT, 0, NULL);
    glColorPointer(4, GL_FLOAT, 0, NULL);
    glNormalPointer(GL_FLOAT, 0, NULL);
}

static void begin_end_and_aliases(void)
{
    GLuint b = 0;
    printf("-- inside glBegin/glEnd, ARB names, limits\n");
    glBegin(GL_POINTS);
    glGenBuffers(1, &b);
    glEnd();
    report("glGenBuffers inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glEnd();
    report("glBindBuffer inside glBegin/glEnd");
    CHECK(glGenBuffersARB(1, &b));
    CHECK(glBindBufferARB(GL_ARRAY_BUFFER_ARB, b));
    CHECK(glBufferDataARB(GL_ARRAY_BUFFER_ARB, 4, NULL, GL_STATIC_DRAW_ARB));
    printf("    glIsBufferARB = %d\n", glIsBufferARB(b));
    CHECK(glDeleteBuffersARB(1, &b));
    print_int("GL_MAX_ELEMENTS_VERTICES", GL_MAX_ELEMENTS_VERTICES);
    print_int("GL_MAX_ELEMENTS_INDICES", GL_MAX_ELEMENTS_INDICES);
    CHECK(glDrawRangeElements(GL_POINTS, 2, 1, 0, GL_UNSIGNED_BYTE, NULL));
    CHECK(glMultiDrawArrays(GL_POINTS, NULL, NULL, -1));
    {
        static const GLubyte elements[3] = { 0, 1, 2 };
        GLint first[2] = { 0, 0 };
        GLsizei count[2] = { 3, -1 };
        GLsizei none[2] = { 0, 0 };
        const GLvoid *indices[2] = { elements, elements };
        static const GLfloat points[6] = { 0, 0, 0.5f, 0, 0, 0.5f };
        /* Mesa skips every draw silently while no vertex array is on. */
        glVertexPointer(2, GL_FLOAT, 0, points);
        glEnableClientState(GL_VERTEX_ARRAY);
        CHECK(glMultiDrawArrays(GL_POINTS, first, count, 2));
        CHECK(glMultiDrawArrays(0x1234, first, count, 1));
        CHECK(glMultiDrawArrays(0x1234, first, none, 1));
        CHECK(glMultiDrawArrays(GL_POINTS, first, count, 0));
        CHECK(glDrawArrays(0x1234, 0, 0));
        CHECK(glDrawArrays(0x1234, 0, 3));
        CHECK(glMultiDrawElements(GL_POINTS, count, GL_UNSIGNED_BYTE, indices, -1));
        CHECK(glMultiDrawElements(GL_POINTS, count, GL_UNSIGNED_BYTE, indices, 2));
        CHECK(glMultiDrawElements(GL_POINTS, count, GL_FLOAT, indices, 1));
        CHECK(glMultiDrawElements(GL_POINTS, none, GL_FLOAT, indices, 1));
        CHECK(glMultiDrawElements(0x1234, count, GL_UNSIGNED_BYTE, indices, 1));
        CHECK(glMultiDrawElements(0x1234, none, GL_UNSIGNED_BYTE, indices, 1));
        CHECK(glDrawElements(0x1234, 0, GL_UNSIGNED_BYTE, elements));
        CHECK(glDrawElements(GL_POINTS, 3, GL_FLOAT, elements));
        CHECK(glDrawRangeElements(0x1234, 0, 2, 3, GL_UNSIGNED_BYTE, elements));
        CHECK(glDrawRangeElements(GL_POINTS, 0, 2, -1, GL_UNSIGNED_BYTE, elements));
        glNewList(1, GL_COMPILE);
        glMultiDrawArrays(GL_TRIANGLES, first, count, 1);
        glEndList();
        report("glMultiDrawArrays compiled");
        glCallList(1);
        report("the list called");
        glBegin(GL_POINTS);
        glMultiDrawArrays(GL_POINTS, first, count, 1);
        glEnd();
        report("glMultiDrawArrays inside glBegin/glEnd");
        glDisableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(4, GL_FLOAT, 0, NULL);
    }
}

static void display(void)
{
    report("after window creation");
    names();
    data();
    mapping();
    arrays();
    begin_end_and_aliases();
    fflush(stdout);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    setvbuf(stdout, NULL, _IOLBF, 0);
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(64, 64);
    glutCreateWindow("buffer_errors");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
