/* list_compile_and_execute: GL_COMPILE_AND_EXECUTE draws while it records. The left column is
 * drawn by compiling (list A: smooth triangle, list B: a strip with state changes inside), the
 * right column by calling the same lists again under a translation. A GL_COMPILE list built
 * in between (list C, a big magenta quad over everything) must NOT appear in the left column,
 * and is called only over the bottom-right corner. State set inside a list (glShadeModel,
 * glLineWidth, glColor) persists after it, as the last strip shows. */
#include <GL/glut.h>

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.9, 0.2);
    glColor3f(0, 1, 0); glVertex2f(-0.1, 0.2);
    glColor3f(0, 0, 1); glVertex2f(-0.5, 0.9);
    glEnd();
    glEndList();

    glNewList(3, GL_COMPILE);
    glColor3f(1, 0, 1);
    glRectf(-1.0, -1.0, 1.0, 1.0);
    glEndList();

    glNewList(2, GL_COMPILE_AND_EXECUTE);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(1, 1, 0); glVertex2f(-0.9, -0.2);
    glColor3f(0, 1, 1); glVertex2f(-0.9, -0.6);
    glColor3f(1, 0.5, 0); glVertex2f(-0.5, -0.1);
    glColor3f(0.5, 0, 1); glVertex2f(-0.5, -0.7);
    glColor3f(0.2, 0.8, 0.2); glVertex2f(-0.1, -0.2);
    glEnd();
    glLineWidth(3.0);
    glBegin(GL_LINES);
    glColor3f(1, 1, 1); glVertex2f(-0.9, -0.8); glVertex2f(-0.1, -0.95);
    glEnd();
    glEndList();

    /* state left by list 2: flat shading, 3-pixel lines, white */
    glBegin(GL_LINE_STRIP);
    glVertex2f(-0.95, 0.0); glVertex2f(-0.05, 0.05);
    glColor3f(0.3, 0.3, 1.0); glVertex2f(-0.05, 0.15);
    glEnd();

    glShadeModel(GL_SMOOTH);
    glLineWidth(1.0);
    glPushMatrix();
    glTranslatef(1.0, 0.0, 0.0);
    glCallList(1);
    glCallList(2);
    glPopMatrix();

    glShadeModel(GL_SMOOTH);
    glPushMatrix();
    glTranslatef(0.75, -0.75, 0.0);
    glScalef(0.2, 0.2, 1.0);
    glCallList(3);
    glPopMatrix();
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("list compile and execute");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
