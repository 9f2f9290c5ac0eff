/* lit_gluquadrics: GLU quadrics under lighting (GLU issues its geometry
 * through the GL it is linked with). gluSphere with GLU_SMOOTH and
 * GLU_FLAT normals (the latter under GL_FLAT), gluCylinder (open tube, two-sided lighting shows the
 * inside) and a cone made with gluCylinder(top radius 0), gluDisk with a
 * hole, gluPartialDisk, and a sphere with GLU_INSIDE orientation. */
#include <GL/glut.h>

static GLUquadricObj *quadric;

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 2.0, 8.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    gluQuadricOrientation(quadric, GLU_OUTSIDE);
    gluQuadricNormals(quadric, GLU_SMOOTH);
    glPushMatrix();
    glTranslatef(-2.4, 1.2, 0.0);
    gluSphere(quadric, 0.9, 24, 16);
    glPopMatrix();

    /* faceted: one normal per face, drawn with flat shading */
    gluQuadricNormals(quadric, GLU_FLAT);
    glShadeModel(GL_FLAT);
    glPushMatrix();
    glTranslatef(0.0, 1.2, 0.0);
    glRotatef(-60.0, 1.0, 0.0, 0.0);
    gluSphere(quadric, 0.9, 12, 8);
    glPopMatrix();
    glShadeModel(GL_SMOOTH);

    gluQuadricNormals(quadric, GLU_SMOOTH);
    glPushMatrix();
    glTranslatef(2.4, 0.6, 0.0);
    glRotatef(-70.0, 1.0, 0.0, 0.0);
    gluCylinder(quadric, 0.7, 0.7, 1.4, 20, 3);     /* open tube */
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-2.4, -1.6, 0.0);
    glRotatef(-90.0, 1.0, 0.0, 0.0);
    gluCylinder(quadric, 0.8, 0.0, 1.5, 20, 4);     /* cone */
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.0, -1.1, 0.0);
    glRotatef(-50.0, 1.0, 0.0, 0.0);
    gluDisk(quadric, 0.3, 0.9, 24, 3);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(2.4, -1.3, 0.0);
    glRotatef(-40.0, 1.0, 0.0, 0.0);
    gluPartialDisk(quadric, 0.2, 0.9, 20, 2, 30.0, 240.0);
    glPopMatrix();

    /* normals pointing inward: lit as if from inside */
    gluQuadricOrientation(quadric, GLU_INSIDE);
    glPushMatrix();
    glTranslatef(0.0, -2.3, 1.2);
    gluSphere(quadric, 0.4, 16, 12);
    glPopMatrix();
    gluQuadricOrientation(quadric, GLU_OUTSIDE);

    glutSwapBuffers();
}

static void init(void)
{
    static const GLfloat position[] = { 3.0, 4.0, 5.0, 1.0 };
    static const GLfloat front[] = { 0.9, 0.7, 0.3, 1.0 };
    static const GLfloat back[] = { 0.3, 0.5, 0.9, 1.0 };
    static const GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };

    quadric = gluNewQuadric();
    gluQuadricDrawStyle(quadric, GLU_FILL);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLfloat)w / (GLfloat)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 320);
    glutCreateWindow("glu quadrics");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
