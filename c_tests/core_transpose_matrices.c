/* core_transpose_matrices: GL 1.3's glLoadTransposeMatrixf/d and glMultTransposeMatrixf/d.
 * Each column of the window draws the same three arrows twice: on the left with glLoadMatrix
 * and glMultMatrix of column-major arrays, on the right with the transpose calls given the
 * same matrices written row by row. Top row: the calls made directly; bottom row: the same
 * calls compiled into a display list and called. Both halves must match, and match softpipe. */
#include <GL/glut.h>

/* A perspective projection (glFrustum(-1, 1, -1, 1, 1.5, 10)), column-major and row-major. */
static const GLdouble frustum_columns[16] = {
    1.5, 0.0, 0.0, 0.0,
    0.0, 1.5, 0.0, 0.0,
    0.0, 0.0, -11.5 / 8.5, -1.0,
    0.0, 0.0, -30.0 / 8.5, 0.0 };
static const GLdouble frustum_rows[16] = {
    1.5, 0.0, 0.0, 0.0,
    0.0, 1.5, 0.0, 0.0,
    0.0, 0.0, -11.5 / 8.5, -30.0 / 8.5,
    0.0, 0.0, -1.0, 0.0 };

/* A shear with a translation, column-major and row-major. */
static const GLfloat shear_columns[16] = {
    1.0, 0.2, 0.0, 0.0,
    0.5, 1.0, 0.0, 0.0,
    0.0, 0.3, 1.0, 0.0,
    0.1, -0.2, -4.0, 1.0 };
static const GLfloat shear_rows[16] = {
    1.0, 0.5, 0.0, 0.1,
    0.2, 1.0, 0.3, -0.2,
    0.0, 0.0, 1.0, -4.0,
    0.0, 0.0, 0.0, 1.0 };

/* A rotation by 30 degrees about z with a scale, column-major and row-major. */
static const GLdouble turn_columns[16] = {
    0.7794228634, 0.45, 0.0, 0.0,
    -0.45, 0.7794228634, 0.0, 0.0,
    0.0, 0.0, 0.9, 0.0,
    0.0, 0.0, 0.0, 1.0 };
static const GLdouble turn_rows[16] = {
    0.7794228634, -0.45, 0.0, 0.0,
    0.45, 0.7794228634, 0.0, 0.0,
    0.0, 0.0, 0.9, 0.0,
    0.0, 0.0, 0.0, 1.0 };

static void arrow(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.0, 0.0); glVertex3f(-0.5, -0.5, 0.0);
    glColor3f(0.0, 1.0, 0.0); glVertex3f(0.5, -0.5, 0.0);
    glColor3f(0.0, 0.0, 1.0); glVertex3f(0.0, 0.8, 0.0);
    glEnd();
}

static void arrows(int transposed)
{
    glMatrixMode(GL_PROJECTION);
    if (transposed)
        glLoadTransposeMatrixd(frustum_rows);
    else
        glLoadMatrixd(frustum_columns);
    glMatrixMode(GL_MODELVIEW);
    if (transposed)
        glLoadTransposeMatrixf(shear_rows);
    else
        glLoadMatrixf(shear_columns);
    arrow();
    glTranslatef(0.8, 0.6, 0.0);
    if (transposed)
        glMultTransposeMatrixd(turn_rows);
    else
        glMultMatrixd(turn_columns);
    arrow();
    glTranslatef(-1.4, 0.2, 0.0);
    if (transposed)
        glMultTransposeMatrixf(shear_rows);
    else
        glMultMatrixf(shear_columns);
    arrow();
}

static void display(void)
{
    int transposed;
    glClear(GL_COLOR_BUFFER_BIT);
    for (transposed = 0; transposed < 2; transposed++) {
        glViewport(transposed * 160, 120, 160, 120);
        arrows(transposed);
        glViewport(transposed * 160, 0, 160, 120);
        glCallList(1 + transposed);
    }
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    int transposed;
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(320, 240);
    glutCreateWindow("transpose matrices");
    glClearColor(0.15, 0.15, 0.15, 1.0);
    for (transposed = 0; transposed < 2; transposed++) {
        glNewList(1 + transposed, GL_COMPILE);
        arrows(transposed);
        glEndList();
    }
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
