/* lit_two_side: open geometry whose inside is visible: a half-cylinder
 * trough and a bowl (hemisphere), built from quad strips with outward
 * normals, with a yellow front material and a blue back material.
 * Left: GL_LIGHT_MODEL_TWO_SIDE off, so the inside uses the front material
 * and the outward normal (dark, lit from the wrong side). Right: two-sided
 * on, so back faces use the back material and the flipped normal. */
#include <GL/glut.h>
#include <math.h>

static void trough(void)
{
    int i;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 24; i++) {
        float a = M_PI + M_PI * i / 24.0;      /* lower half of a circle */
        float y = sin(a), z = cos(a);
        glNormal3f(0.0, y, z);
        glVertex3f(-1.0, y * 0.6, z * 0.6);
        glVertex3f(1.0, y * 0.6, z * 0.6);
    }
    glEnd();
}

static void bowl(void)
{
    int i, j;
    const int rings = 12, slices = 24;
    for (i = 0; i < rings; i++) {
        float p0 = -M_PI / 2 + (M_PI / 2) * i / rings;
        float p1 = -M_PI / 2 + (M_PI / 2) * (i + 1) / rings;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            float t = 2.0 * M_PI * j / slices;
            /* lower ring first: the outside winds counter-clockwise */
            glNormal3f(cos(p0) * cos(t), sin(p0), cos(p0) * sin(t));
            glVertex3f(cos(p0) * cos(t), sin(p0), cos(p0) * sin(t));
            glNormal3f(cos(p1) * cos(t), sin(p1), cos(p1) * sin(t));
            glVertex3f(cos(p1) * cos(t), sin(p1), cos(p1) * sin(t));
        }
        glEnd();
    }
}

static void view(int x, GLint two_side)
{
    static const GLfloat position[] = { 1.0, 2.0, 3.0, 1.0 };
    glViewport(x, 0, 200, 200);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two_side);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 2.2, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);

    glPushMatrix();
    glTranslatef(0.0, 0.3, 0.9);
    glRotatef(-20.0, 0.0, 1.0, 0.0);
    trough();
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.0, 0.2, -0.8);
    glScalef(0.8, 0.8, 0.8);
    bowl();
    glPopMatrix();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 20.0);
    view(0, GL_FALSE);
    view(200, GL_TRUE);
    glutSwapBuffers();
}

static void init(void)
{
    static const GLfloat front[] = { 0.9, 0.8, 0.1, 1.0 };
    static const GLfloat back[] = { 0.2, 0.4, 1.0, 1.0 };
    static const GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };
    static const GLfloat pink[] = { 1.0, 0.5, 0.5, 1.0 };

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialfv(GL_BACK, GL_SPECULAR, pink);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
    glMaterialf(GL_BACK, GL_SHININESS, 8.0);
    glEnable(GL_NORMALIZE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 200);
    glutCreateWindow("two-sided lighting");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
