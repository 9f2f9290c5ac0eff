/* marks: a scene that draws alike on every GL, unless asked to mark one. With
 * `--mark VENDOR` it covers the upper right quarter with a magenta square when
 * glGetString(GL_VENDOR) starts with VENDOR, so that `glint diff` of
 * `marks --mark glint` is beyond tolerance on purpose (tests/batch_diff.rs). */
#include <GL/glut.h>
#include <stdlib.h>
#include <string.h>

static const char *marked_vendor;

static void display(void)
{
    const char *vendor = (const char *)glGetString(GL_VENDOR);
    glClearColor(0.1, 0.2, 0.3, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.8, 0.0); glVertex2f(-0.9, -0.9);
    glColor3f(0.0, 0.8, 0.4); glVertex2f(0.9, -0.9);
    glColor3f(0.2, 0.4, 1.0); glVertex2f(0.0, 0.9);
    glEnd();
    if (marked_vendor && vendor && strncmp(vendor, marked_vendor, strlen(marked_vendor)) == 0) {
        glColor3f(1.0, 0.0, 1.0);
        glRectf(0.0, 0.0, 1.0, 1.0);
    }
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    if (argc == 3 && strcmp(argv[1], "--mark") == 0)
        marked_vendor = argv[2];
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(200, 160);
    glutCreateWindow("marks");
    glutDisplayFunc(display);
    glutMainLoop();
    return EXIT_SUCCESS;
}
