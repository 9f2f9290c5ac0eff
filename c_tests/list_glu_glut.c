/* list_glu_glut: geometry from GLU quadrics and GLUT shapes compiled into display lists (they
 * are plain GL calls, so they are recorded like any other) and each list drawn twice, lit,
 * under different transforms: gluSphere, gluCylinder (a cone), gluDisk, glutSolidTorus,
 * glutSolidTeapot and glutWireCube. One list is built by calling the others (nesting). */
#include <GL/glut.h>

enum { SPHERE = 1, CONE, DISK, TORUS, TEAPOT, CUBE, ALL };

static void build_lists(void)
{
    GLUquadricObj *q = gluNewQuadric();
    glNewList(SPHERE, GL_COMPILE);
    gluSphere(q, 0.5, 20, 14);
    glEndList();
    glNewList(CONE, GL_COMPILE);
    gluCylinder(q, 0.45, 0.0, 0.9, 18, 3);
    glEndList();
    glNewList(DISK, GL_COMPILE);
    gluDisk(q, 0.15, 0.5, 20, 2);
    glEndList();
    gluDeleteQuadric(q);
    glNewList(TORUS, GL_COMPILE);
    glutSolidTorus(0.15, 0.4, 12, 24);
    glEndList();
    glNewList(TEAPOT, GL_COMPILE);
    glutSolidTeapot(0.4);
    glEndList();
    glNewList(CUBE, GL_COMPILE);
    glDisable(GL_LIGHTING);
    glColor3f(1.0, 1.0, 0.6);
    glutWireCube(0.8);
    glEnable(GL_LIGHTING);
    glEndList();
    glNewList(ALL, GL_COMPILE);
    glPushMatrix();
    glCallList(SPHERE);
    glTranslatef(1.2, 0.0, 0.0);
    glCallList(CONE);
    glTranslatef(1.2, 0.0, 0.0);
    glCallList(DISK);
    glTranslatef(-2.4, -1.2, 0.0);
    glCallList(TORUS);
    glTranslatef(1.2, 0.0, 0.0);
    glCallList(TEAPOT);
    glTranslatef(1.2, 0.0, 0.0);
    glCallList(CUBE);
    glPopMatrix();
    glEndList();
}

static void display(void)
{
    static const GLfloat gold[] = { 0.8, 0.6, 0.2, 1.0 };
    static const GLfloat teal[] = { 0.2, 0.6, 0.7, 1.0 };
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
    glPushMatrix();
    glTranslatef(-3.3, 1.6, 0.0);
    glRotatef(-30.0, 1.0, 0.0, 0.0);
    glCallList(ALL);
    glPopMatrix();

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, teal);
    glPushMatrix();
    glTranslatef(0.9, 0.4, 0.0);
    glRotatef(40.0, 0.0, 1.0, 0.0);
    glRotatef(20.0, 1.0, 0.0, 0.0);
    glScalef(0.8, 0.8, 0.8);
    glCallList(ALL);
    glPopMatrix();
    glutSwapBuffers();
}

static void init(void)
{
    static const GLfloat position[] = { 2.0, 5.0, 6.0, 1.0 };
    static const GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    build_lists();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLfloat)w / (GLfloat)h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 300);
    glutCreateWindow("list glu glut");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
