/* glew_loader: a program written against GLEW, built the way such programs are
 * (`gcc prog.c -lGLEW -lglut -lGLU -lGL`, see glew_loader.libs). glewInit must succeed, GLEW must
 * see GL 1.5 and the extensions the program tests for, and the functions it loads must draw:
 * a vertex buffer drawn through GLEW's glGenBuffers/glBufferData pointers (ARB names too),
 * glDrawRangeElements and glMultiDrawArrays. Each check is a square, green when it holds and
 * red when not, so the image shows what the loader saw; glutExtensionSupported answers too. */
#include <GL/glew.h>
#include <GL/glut.h>
#include <stdio.h>

static const GLfloat fan[] = {
    0.0f, 0.0f, 1, 1, 1,
    0.6f, 0.0f, 1, 0, 0,
    0.3f, 0.5f, 1, 1, 0,
    -0.3f, 0.5f, 0, 1, 0,
    -0.6f, 0.0f, 0, 1, 1,
    -0.3f, -0.5f, 0, 0, 1,
    0.3f, -0.5f, 1, 0, 1,
    0.6f, 0.0f, 1, 0, 0,
};

static GLenum init_result = 1;

static void check_square(int i, int ok)
{
    float x = -0.95f + 0.15f * i;
    glColor3f(ok ? 0.1f : 1.0f, ok ? 0.9f : 0.1f, 0.1f);
    glRectf(x, 0.8f, x + 0.12f, 0.95f);
}

static void display(void)
{
    static const GLint firsts[2] = { 0, 4 };
    static const GLsizei counts[2] = { 3, 3 };
    static const GLushort indices[] = { 0, 1, 2, 3, 4, 5, 6, 7 };
    GLuint buffers[2] = { 0, 0 };
    int i = 0;

    glClearColor(0.15f, 0.15f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    check_square(i++, init_result == GLEW_OK);
    check_square(i++, GLEW_VERSION_1_2 && GLEW_VERSION_1_3 && GLEW_VERSION_1_4 && GLEW_VERSION_1_5);
    check_square(i++, GLEW_ARB_vertex_buffer_object);
    check_square(i++, GLEW_EXT_multi_draw_arrays && GLEW_EXT_draw_range_elements);
    check_square(i++, GLEW_EXT_blend_minmax && GLEW_EXT_blend_subtract && GLEW_EXT_blend_color);
    check_square(i++, glewIsSupported("GL_VERSION_1_5 GL_ARB_transpose_matrix"));
    check_square(i++, glGenBuffers != NULL && glGenBuffersARB != NULL && glMultiDrawArrays != NULL);
    check_square(i++, glutExtensionSupported("GL_ARB_vertex_buffer_object"));
    check_square(i++, !glutExtensionSupported("GL_ARB_vertex") && !glutExtensionSupported("GL_NOT_AN_extension"));
    check_square(i++, glewGetExtension("GL_EXT_stencil_wrap"));

    if (glGenBuffers && glGenBuffersARB) {
        glGenBuffers(1, &buffers[0]);
        glGenBuffersARB(1, &buffers[1]);
        glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
        glBufferData(GL_ARRAY_BUFFER, sizeof fan, fan, GL_STATIC_DRAW);
        glVertexPointer(2, GL_FLOAT, 5 * sizeof(GLfloat), (const GLvoid *)0);
        glColorPointer(3, GL_FLOAT, 5 * sizeof(GLfloat), (const GLvoid *)(2 * sizeof(GLfloat)));
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        glBindBufferARB(GL_ELEMENT_ARRAY_BUFFER_ARB, buffers[1]);
        glBufferDataARB(GL_ELEMENT_ARRAY_BUFFER_ARB, sizeof indices, indices, GL_STATIC_DRAW_ARB);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);

        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslatef(-0.5f, 0.1f, 0);
        glDrawRangeElements(GL_TRIANGLE_FAN, 0, 7, 8, GL_UNSIGNED_SHORT, (const GLvoid *)0);
        glLoadIdentity();
        glTranslatef(0.5f, 0.1f, 0);
        glMultiDrawArrays(GL_TRIANGLES, firsts, counts, 2);
        glLoadIdentity();
        glTranslatef(0.0f, -0.5f, 0);
        glScalef(0.6f, 0.6f, 1);
        glDrawElements(GL_LINE_LOOP, 7, GL_UNSIGNED_SHORT, (const GLvoid *)(1 * sizeof(GLushort)));

        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_COLOR_ARRAY);
        glBindBufferARB(GL_ELEMENT_ARRAY_BUFFER_ARB, 0);
        glDeleteBuffers(2, buffers);
    }
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(200, 200);
    glutCreateWindow("glew_loader");
    init_result = glewInit();
    if (init_result != GLEW_OK)
        fprintf(stderr, "glewInit: %s\n", glewGetErrorString(init_result));
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
