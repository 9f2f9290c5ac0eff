/* core_vertex_forms: the same triangle drawn with every glVertex form
 * (2s/2i/2f/2d, 3s/3i/3f/3d, 4s/4i/4f/4d and their v variants), one per
 * grid cell, in a glOrtho where integer coordinates are meaningful. The 4D
 * forms use w = 2 with doubled coordinates, which must give the same place. */
#include <GL/glut.h>

#define CELL 40

static int cell_index;

static void next_cell(void)
{
    glLoadIdentity();
    glTranslatef((cell_index % 6) * CELL, (cell_index / 6) * CELL, 0.0);
    glColor3f((cell_index % 3) / 2.0, 1.0 - (cell_index % 4) / 3.0, 0.3 + (cell_index % 5) * 0.15);
    cell_index++;
}

static void display(void)
{
    static const GLshort s2[3][2] = { { 4, 4 }, { 36, 6 }, { 16, 35 } };
    static const GLint i2[3][2] = { { 4, 4 }, { 36, 6 }, { 16, 35 } };
    static const GLfloat f2[3][2] = { { 4.5f, 4.5f }, { 36.5f, 6.5f }, { 16.5f, 35.5f } };
    static const GLdouble d2[3][2] = { { 4.25, 4.25 }, { 36.25, 6.25 }, { 16.25, 35.25 } };
    static const GLshort s3[3][3] = { { 4, 4, 0 }, { 36, 6, 0 }, { 16, 35, 0 } };
    static const GLint i3[3][3] = { { 4, 4, 0 }, { 36, 6, 0 }, { 16, 35, 0 } };
    static const GLfloat f3[3][3] = { { 4.5f, 4.5f, 0 }, { 36.5f, 6.5f, 0 }, { 16.5f, 35.5f, 0 } };
    static const GLdouble d3[3][3] = { { 4.75, 4.75, 0 }, { 36.75, 6.75, 0 }, { 16.75, 35.75, 0 } };
    static const GLshort s4[3][4] = { { 8, 8, 0, 2 }, { 72, 12, 0, 2 }, { 32, 70, 0, 2 } };
    static const GLint i4[3][4] = { { 8, 8, 0, 2 }, { 72, 12, 0, 2 }, { 32, 70, 0, 2 } };
    static const GLfloat f4[3][4] = { { 9, 9, 0, 2 }, { 73, 13, 0, 2 }, { 33, 71, 0, 2 } };
    static const GLdouble d4[3][4] = { { 9, 9, 0, 2 }, { 73, 13, 0, 2 }, { 33, 71, 0, 2 } };
    int k;

    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    cell_index = 0;

    next_cell(); glBegin(GL_TRIANGLES);
    glVertex2s(4, 4); glVertex2s(36, 6); glVertex2s(16, 35); glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    glVertex2i(4, 4); glVertex2i(36, 6); glVertex2i(16, 35); glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    glVertex2f(4.5, 4.5); glVertex2f(36.5, 6.5); glVertex2f(16.5, 35.5); glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    glVertex2d(4.25, 4.25); glVertex2d(36.25, 6.25); glVertex2d(16.25, 35.25); glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    glVertex3s(4, 4, 0); glVertex3s(36, 6, 0); glVertex3s(16, 35, 0); glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    glVertex3i(4, 4, 0); glVertex3i(36, 6, 0); glVertex3i(16, 35, 0); glEnd();

    next_cell(); glBegin(GL_TRIANGLES);
    glVertex3f(4.5, 4.5, 0.0); glVertex3f(36.5, 6.5, 0.0); glVertex3f(16.5, 35.5, 0.0); glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    glVertex3d(4.75, 4.75, 0.0); glVertex3d(36.75, 6.75, 0.0); glVertex3d(16.75, 35.75, 0.0); glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    glVertex4s(8, 8, 0, 2); glVertex4s(72, 12, 0, 2); glVertex4s(32, 70, 0, 2); glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    glVertex4i(8, 8, 0, 2); glVertex4i(72, 12, 0, 2); glVertex4i(32, 70, 0, 2); glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    glVertex4f(9, 9, 0, 2); glVertex4f(73, 13, 0, 2); glVertex4f(33, 71, 0, 2); glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    glVertex4d(9, 9, 0, 2); glVertex4d(73, 13, 0, 2); glVertex4d(33, 71, 0, 2); glEnd();

    next_cell(); glBegin(GL_TRIANGLES);
    for (k = 0; k < 3; k++) glVertex2sv(s2[k]);
    glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    for (k = 0; k < 3; k++) glVertex2iv(i2[k]);
    glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    for (k = 0; k < 3; k++) glVertex2fv(f2[k]);
    glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    for (k = 0; k < 3; k++) glVertex2dv(d2[k]);
    glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    for (k = 0; k < 3; k++) glVertex3sv(s3[k]);
    glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    for (k = 0; k < 3; k++) glVertex3iv(i3[k]);
    glEnd();

    next_cell(); glBegin(GL_TRIANGLES);
    for (k = 0; k < 3; k++) glVertex3fv(f3[k]);
    glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    for (k = 0; k < 3; k++) glVertex3dv(d3[k]);
    glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    for (k = 0; k < 3; k++) glVertex4sv(s4[k]);
    glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    for (k = 0; k < 3; k++) glVertex4iv(i4[k]);
    glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    for (k = 0; k < 3; k++) glVertex4fv(f4[k]);
    glEnd();
    next_cell(); glBegin(GL_TRIANGLES);
    for (k = 0; k < 3; k++) glVertex4dv(d4[k]);
    glEnd();

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 6 * CELL, 0.0, 4 * CELL, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(6 * CELL, 4 * CELL);
    glutCreateWindow("vertex forms");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
