/* lit_flat_strips: lighting under glShadeModel(GL_FLAT). Each vertex has its
 * own normal, so the colour of a flat face shows which vertex provoked it:
 *   top left     GL_TRIANGLE_STRIP: a curved ribbon (vertex i+2 provokes)
 *   top right    GL_TRIANGLE_FAN: a cone (vertex i+2; the apex never does)
 *   bottom left  GL_QUADS: a cylinder band (the 4th vertex of each quad)
 *                and GL_QUAD_STRIP band (vertex 2i+4)
 *   bottom right GL_POLYGON: a disc whose normals tilt outward (the FIRST
 *                vertex provokes), plus lit GL_TRIANGLES with smooth
 *                per-vertex normals drawn flat (the last vertex). */
#include <GL/glut.h>
#include <math.h>

static void ribbon(void)
{
    int i;
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= 12; i++) {
        float a = -1.2 + 2.4 * i / 12.0;
        glNormal3f(sin(a), 0.3 * (i % 2), cos(a));
        glVertex3f(1.2 * sin(a), (i % 2) ? -0.6 : 0.6, 1.2 * cos(a) - 1.2);
    }
    glEnd();
}

static void cone(void)
{
    int i;
    glBegin(GL_TRIANGLE_FAN);
    glNormal3f(0.0, 1.0, 0.0);
    glVertex3f(0.0, 0.8, 0.0);
    for (i = 0; i <= 10; i++) {
        float a = -2.0 * M_PI * i / 10.0;
        glNormal3f(cos(a), 0.5, sin(a));
        glVertex3f(0.8 * cos(a), -0.6, 0.8 * sin(a));
    }
    glEnd();
}

static void bands(void)
{
    int i;
    glBegin(GL_QUADS);
    for (i = 0; i < 10; i++) {
        float a0 = M_PI * i / 10.0, a1 = M_PI * (i + 1) / 10.0;
        glNormal3f(-cos(a0), 0.0, sin(a0)); glVertex3f(-cos(a0), 0.1, sin(a0) - 0.5);
        glNormal3f(-cos(a1), 0.0, sin(a1)); glVertex3f(-cos(a1), 0.1, sin(a1) - 0.5);
        glNormal3f(-cos(a1), 0.6, sin(a1)); glVertex3f(-cos(a1), 0.7, sin(a1) - 0.5);
        glNormal3f(-cos(a0), 0.6, sin(a0)); glVertex3f(-cos(a0), 0.7, sin(a0) - 0.5);
    }
    glEnd();
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 10; i++) {
        float a = M_PI * i / 10.0;
        glNormal3f(-cos(a), 0.2, sin(a));  glVertex3f(-cos(a), -0.1, sin(a) - 0.5);
        glNormal3f(-cos(a), -0.5, sin(a)); glVertex3f(-cos(a), -0.7, sin(a) - 0.5);
    }
    glEnd();
}

static void polygons(void)
{
    int i;
    glBegin(GL_POLYGON);
    for (i = 0; i < 7; i++) {
        float a = 2.0 * M_PI * i / 7.0;
        glNormal3f(cos(a), sin(a), 0.7);
        glVertex3f(-0.35 + 0.45 * cos(a), 0.35 + 0.45 * sin(a), 0.0);
    }
    glEnd();
    glBegin(GL_TRIANGLES);
    glNormal3f(0.0, 0.0, 1.0);  glVertex3f(0.1, -0.8, 0.0);
    glNormal3f(1.0, 0.0, 0.3);  glVertex3f(0.8, -0.8, 0.0);
    glNormal3f(-0.5, 0.9, 0.2); glVertex3f(0.45, 0.0, 0.0);
    glNormal3f(0.3, 0.3, 1.0);  glVertex3f(-0.8, -0.8, 0.0);
    glNormal3f(0.0, -1.0, 0.4); glVertex3f(-0.1, -0.8, 0.0);
    glNormal3f(0.7, 0.7, 0.4);  glVertex3f(-0.45, -0.1, 0.0);
    glEnd();
}

static void cell(int x, int y, float tilt)
{
    glViewport(x, y, 128, 128);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glRotatef(tilt, 1.0, 0.0, 0.0);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 10.0);

    cell(0, 128, 10.0);
    ribbon();
    cell(128, 128, 25.0);
    cone();
    cell(0, 0, 20.0);
    bands();
    cell(128, 0, 0.0);
    polygons();
    glutSwapBuffers();
}

static void init(void)
{
    static const GLfloat position[] = { 1.0, 1.0, 2.0, 0.0 };
    static const GLfloat front[] = { 0.9, 0.6, 0.2, 1.0 };
    static const GLfloat back[] = { 0.3, 0.5, 0.9, 1.0 };
    static const GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 15.0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glEnable(GL_NORMALIZE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("lit flat strips");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
