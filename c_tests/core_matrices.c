/* core_matrices: the matrix stack. Six viewports, each with a different
 * projection (glOrtho, glFrustum, gluPerspective + gluLookAt, glLoadMatrixd)
 * and modelview built from glPushMatrix/glPopMatrix, glRotatef/glRotated,
 * glScalef/glScaled, glTranslatef/glTranslated and glMultMatrixf, drawing
 * a small smooth "arrow" shape so orientation errors show. */
#include <GL/glut.h>

static void arrow(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.0, 0.0); glVertex3f(-0.5, -0.5, 0.0);
    glColor3f(0.0, 1.0, 0.0); glVertex3f(0.5, -0.5, 0.0);
    glColor3f(0.0, 0.0, 1.0); glVertex3f(0.0, 0.8, 0.0);
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(1.0, 1.0, 0.0);
    glVertex3f(-0.15, -0.5, 0.0); glVertex3f(-0.15, -0.9, 0.0);
    glVertex3f(0.15, -0.9, 0.0);  glVertex3f(0.15, -0.5, 0.0);
    glEnd();
}

static void cube_edges(void)
{
    glutWireCube(1.0);
}

static void cell(int col, int row)
{
    glViewport(col * 120, row * 120, 120, 120);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
}

static void display(void)
{
    /* a shear matrix in column-major order, for glMultMatrixf */
    static const GLfloat shear[16] = {
        1.0, 0.0, 0.0, 0.0,
        0.6, 1.0, 0.0, 0.0,
        0.0, 0.0, 1.0, 0.0,
        0.0, 0.0, 0.0, 1.0 };
    /* an ortho projection written out by hand, for glLoadMatrixd:
     * glOrtho(-2, 2, -1, 3, -1, 1) */
    static const GLdouble ortho[16] = {
        0.5, 0.0, 0.0, 0.0,
        0.0, 0.5, 0.0, 0.0,
        0.0, 0.0, -1.0, 0.0,
        0.0, -0.5, 0.0, 1.0 };
    int i;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* 0,1: glOrtho, nested push/pop with rotations and translations */
    cell(0, 1);
    glOrtho(-2.0, 2.0, -2.0, 2.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (i = 0; i < 4; i++) {
        glPushMatrix();
        glRotatef(90.0 * i + 15.0, 0.0, 0.0, 1.0);
        glTranslatef(1.1, 0.0, 0.0);
        glPushMatrix();
        glScalef(0.7, 0.7, 1.0);
        arrow();
        glPopMatrix();
        glPopMatrix();
    }
    arrow();

    /* 1,1: glRotated about a skew axis, glScaled non-uniform */
    cell(1, 1);
    glOrtho(-1.5, 1.5, -1.5, 1.5, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotated(35.0, 1.0, 1.0, 0.0);
    glScaled(1.2, 0.6, 1.0);
    arrow();

    /* 2,1: glMultMatrixf (shear), glTranslated */
    cell(2, 1);
    glOrtho(-1.5, 1.5, -1.5, 1.5, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslated(-0.4, 0.1, 0.0);
    glMultMatrixf(shear);
    arrow();

    /* 0,0: glFrustum with a rotated wire cube and arrow */
    cell(0, 0);
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -3.0);
    glRotatef(30.0, 1.0, 0.0, 0.0);
    glRotatef(40.0, 0.0, 1.0, 0.0);
    glColor3f(1.0, 1.0, 1.0);
    cube_edges();
    arrow();

    /* 1,0: gluPerspective + gluLookAt from an oblique eye */
    cell(1, 0);
    gluPerspective(45.0, 1.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(2.0, 1.5, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glColor3f(0.5, 1.0, 0.5);
    cube_edges();
    arrow();

    /* 2,0: glLoadMatrixd on the projection, pushed/popped projection stack */
    cell(2, 0);
    glLoadMatrixd(ortho);
    glPushMatrix();
    glScalef(2.0, 2.0, 1.0);        /* undone by the pop below */
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 1.0, 0.0);
    glRotatef(-20.0, 0.0, 0.0, 1.0);
    arrow();

    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(360, 240);
    glutCreateWindow("matrices");
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.15, 0.15, 0.15, 1.0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
