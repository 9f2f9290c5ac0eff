/* list_material: glMaterial recorded in display lists. List 1 only sets a material (red
 * diffuse, white specular, shininess 40); the sphere drawn after calling it is red, and so is
 * the next one (material state persists). List 2 draws a quad with glMaterialfv between
 * glBegin and glEnd (a different diffuse per vertex) and a trailing glMaterial for the front
 * emission. List 3 switches on GL_COLOR_MATERIAL with glColorMaterial(GL_FRONT, GL_DIFFUSE)
 * and draws two glColor'd triangles; it is called twice, then disabled. List 4 sets GL_BACK
 * materials and two-sided lighting for an open cylinder. */
#include <GL/glut.h>

static GLUquadricObj *quadric;

static void build_lists(void)
{
    static const GLfloat red[] = { 0.8, 0.1, 0.1, 1.0 };
    static const GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };
    static const GLfloat black[] = { 0.0, 0.0, 0.0, 1.0 };
    static const GLfloat glow[] = { 0.0, 0.15, 0.25, 1.0 };
    static const GLfloat c[4][4] = { { 1, 0, 0, 1 }, { 0, 1, 0, 1 }, { 0, 0, 1, 1 }, { 1, 1, 0, 1 } };
    static const GLint back_int[] = { 0x7fffffff, 0x3fffffff, 0, 0x7fffffff };
    int i;

    glNewList(1, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0);
    glEndList();

    glNewList(2, GL_COMPILE);
    glBegin(GL_QUADS);
    glNormal3f(0.0, 0.0, 1.0);
    for (i = 0; i < 4; i++) {
        static const float v[4][2] = { { -0.7, -0.6 }, { 0.7, -0.6 }, { 0.7, 0.6 }, { -0.7, 0.6 } };
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c[i]);
        glVertex2fv(v[i]);
    }
    glEnd();
    glMaterialfv(GL_FRONT, GL_EMISSION, glow);
    glEndList();

    glNewList(3, GL_COMPILE);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glBegin(GL_TRIANGLES);
    glNormal3f(0.0, 0.0, 1.0);
    glColor3f(0.2, 0.9, 0.3); glVertex2f(-0.6, -0.5); glVertex2f(0.0, -0.5);
    glColor3f(0.9, 0.9, 0.2); glVertex2f(-0.3, 0.5);
    glColor3f(0.3, 0.3, 1.0); glVertex2f(0.0, -0.5); glVertex2f(0.6, -0.5); glVertex2f(0.3, 0.5);
    glEnd();
    glEndList();

    glNewList(4, GL_COMPILE);
    glMaterialiv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back_int);
    glMaterialfv(GL_BACK, GL_EMISSION, black);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glEndList();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glPushMatrix();
    glTranslatef(-1.6, 1.1, 0.0);
    glCallList(1);
    gluSphere(quadric, 0.7, 24, 16);
    glTranslatef(1.6, 0.0, 0.0);
    glScalef(0.7, 0.7, 0.7);
    gluSphere(quadric, 0.7, 24, 16);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.6, 1.1, 0.0);
    glCallList(2);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-1.5, -1.0, 0.0);
    glCallList(3);
    glTranslatef(0.5, -0.7, 0.5);
    glScalef(0.6, 0.6, 0.6);
    glCallList(3);
    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);

    glPushMatrix();
    glCallList(4);
    glTranslatef(1.5, -1.2, 0.0);
    glRotatef(-65.0, 1.0, 0.0, 0.0);
    glRotatef(20.0, 0.0, 1.0, 0.0);
    gluCylinder(quadric, 0.5, 0.5, 1.2, 20, 2);
    glPopMatrix();
    glutSwapBuffers();
}

static void init(void)
{
    static const GLfloat position[] = { 3.0, 4.0, 5.0, 1.0 };
    quadric = gluNewQuadric();
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    build_lists();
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
    glutInitWindowSize(320, 240);
    glutCreateWindow("list material");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
