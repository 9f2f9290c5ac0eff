/* clip_planes: glClipPlane with GL_CLIP_PLANE0..5. A lit sphere cut in half
 * by a plane set under a rotated modelview (planes are fixed at call time:
 * the rotation after it does not move the cut), a smooth quad clipped by
 * two oblique planes, a wire torus inside a box of four planes, lines cut by
 * a plane, and glGetClipPlane read back into the colour of a last square. */
#include <GL/glut.h>

static void display(void)
{
    GLdouble half[4] = { 1.0, 0.0, 0.0, 0.0 };
    GLdouble diag1[4] = { 1.0, 1.0, 0.0, 0.3 };
    GLdouble diag2[4] = { -1.0, 2.0, 0.0, 0.5 };
    GLdouble box[4][4] = { { 1, 0, 0, 0.5 }, { -1, 0, 0, 0.5 }, { 0, 1, 0, 0.4 }, { 0, -1, 0, 0.4 } };
    GLdouble got[4];
    GLfloat pos[4] = { 1.0, 2.0, 3.0, 0.0 };
    int i;

    glClearColor(0.1, 0.1, 0.1, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_LIGHT0);

    /* top left: half a sphere, the cut plane rotated by 30 degrees */
    glPushMatrix();
    glTranslatef(-1.0, 1.0, 0.0);
    glRotatef(30.0, 0.0, 0.0, 1.0);
    glClipPlane(GL_CLIP_PLANE0, half);
    glRotatef(60.0, 1.0, 1.0, 0.0);
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_LIGHTING);
    glutSolidSphere(0.8, 32, 24);
    glDisable(GL_LIGHTING);
    glDisable(GL_CLIP_PLANE0);
    glPopMatrix();

    /* top right: a smooth quad cut by two planes */
    glPushMatrix();
    glTranslatef(1.0, 1.0, 0.0);
    glClipPlane(GL_CLIP_PLANE1, diag1);
    glClipPlane(GL_CLIP_PLANE2, diag2);
    glEnable(GL_CLIP_PLANE1);
    glEnable(GL_CLIP_PLANE2);
    glBegin(GL_QUADS);
    glColor3f(1.0, 0.0, 0.0); glVertex2f(-0.9, -0.9);
    glColor3f(0.0, 1.0, 0.0); glVertex2f(0.9, -0.9);
    glColor3f(0.0, 0.0, 1.0); glVertex2f(0.9, 0.9);
    glColor3f(1.0, 1.0, 0.0); glVertex2f(-0.9, 0.9);
    glEnd();
    glDisable(GL_CLIP_PLANE1);
    glDisable(GL_CLIP_PLANE2);
    glPopMatrix();

    /* bottom left: a wire torus in a box of four planes */
    glPushMatrix();
    glTranslatef(-1.0, -1.0, 0.0);
    for (i = 0; i < 4; i++) {
        glClipPlane(GL_CLIP_PLANE2 + i, box[i]);
        glEnable(GL_CLIP_PLANE2 + i);
    }
    glRotatef(50.0, 1.0, 0.3, 0.0);
    glColor3f(0.3, 0.9, 1.0);
    glutWireTorus(0.25, 0.6, 16, 24);
    glColor3f(0.9, 0.5, 0.1);
    glutSolidTorus(0.1, 0.75, 8, 24);
    for (i = 0; i < 4; i++)
        glDisable(GL_CLIP_PLANE2 + i);
    glPopMatrix();

    /* bottom right: lines and points cut by one plane */
    glPushMatrix();
    glTranslatef(1.0, -1.0, 0.0);
    glClipPlane(GL_CLIP_PLANE5, diag2);
    glEnable(GL_CLIP_PLANE5);
    glBegin(GL_LINES);
    for (i = 0; i < 9; i++) {
        glColor3f(1.0, 0.1f * i, 0.0);
        glVertex2f(-0.9, -0.9 + 0.2f * i);
        glColor3f(0.0, 0.5, 1.0);
        glVertex2f(0.9, -0.5 + 0.1f * i);
    }
    glEnd();
    glPointSize(4.0);
    glBegin(GL_POINTS);
    for (i = 0; i < 9; i++) {
        glColor3f(1.0, 1.0, 1.0);
        glVertex2f(-0.75 + 0.2f * i, -0.8 + 0.15f * i);   /* none exactly on the plane */
    }
    glEnd();
    glDisable(GL_CLIP_PLANE5);
    glGetClipPlane(GL_CLIP_PLANE5, got);
    glColor3f(got[0] < 0.0 ? 1.0 : 0.0, got[1] > 1.5 ? 1.0 : 0.0, got[3] == 0.5 ? 1.0 : 0.0);
    glRectf(0.7, 0.7, 0.95, 0.95);
    glPopMatrix();
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("clip planes");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
