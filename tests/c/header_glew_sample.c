/* Compiled by tests/headers.rs against glint's include/: a program that finds GL through GLEW,
   as loader-based code does. glew.h comes first (it refuses a gl.h included before it) and
   stands in for gl.h; glint's glut.h must then build on it without declaring anything twice. */
#include <GL/glew.h>
#include <GL/glut.h>

static void display(void)
{
    GLuint buffer;
    glClear(GL_COLOR_BUFFER_BIT);
    if (GLEW_VERSION_1_5) {
        glGenBuffers(1, &buffer);
        glBindBuffer(GL_ARRAY_BUFFER, buffer);
    }
    if (GLEW_EXT_blend_minmax)
        glBlendEquationEXT(GL_MAX_EXT);
    glutSolidTeapot(1.0);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutCreateWindow("glew");
    if (glewInit() != GLEW_OK)
        return 1;
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
